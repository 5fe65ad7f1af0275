"""Hidden tests of Chapter 2's exercises: they grade ``impl.ch02`` (a submission or the solutions).

Expected values are derived here, independently of ``solutions/ch02.py``: from the book's
equations written out again (Eq. 2.9) or from the closed form of the answer. Every message says
what was checked and in which case, never the expected value. Each exercise's tests are a
self-contained block; other exercises' blocks are added below without touching these.
"""
import numpy as np
import pytest

from _expect import array, close, number

# ---------------------------------------------------------------------------------------------
# Exercise 2.1 - binocular range
# ---------------------------------------------------------------------------------------------
F_EYE, D_EYE = 0.05, 0.05          # f = 50 mm, d = 5 cm (the book's values)


def _disparity_2_9(z, f, d):
    """Eq. (2.9) solved for x'' - x', written out independently of the solution."""
    return 2 * d * f / (f - np.asarray(z, dtype=float))


@pytest.mark.points(3)
def test_ex2_1_disparity_matches_eq_2_9(impl):
    """disparity(z, f, d) follows Eq. (2.9) for many depths and cameras."""
    z = -np.logspace(-1, 3, 50)
    got = impl.ch02.disparity(z, F_EYE, D_EYE)
    close(got, _disparity_2_9(z, F_EYE, D_EYE),
          "disparity(z, f=0.05, d=0.05) for 50 depths z from -0.1 m to -1000 m", rtol=1e-12)
    for f, d, z in [(0.035, 0.032, -2.5), (1.0, 0.3, -40.0)]:
        close(impl.ch02.disparity(z, f, d), _disparity_2_9(z, f, d),
              f"disparity(z={z}, f={f}, d={d}) for a single depth", rtol=1e-12)


@pytest.mark.points(1)
def test_ex2_1_disparity_keeps_the_shape_of_z(impl):
    """disparity returns one value per depth, in the shape of z."""
    z = -np.linspace(1.0, 10.0, 12).reshape(3, 4)
    got = impl.ch02.disparity(z, F_EYE, D_EYE)
    array(got, "disparity of a 3 x 4 array of depths", shape=(3, 4))


@pytest.mark.points(1)
def test_ex2_1_disparity_falls_with_distance_to_zero(impl):
    """disparity falls strictly with distance and tends to 0."""
    z = -np.logspace(-1, 6, 80)
    got = np.asarray(array(impl.ch02.disparity(z, F_EYE, D_EYE),
                           "disparity for depths from -0.1 m to -10^6 m", shape=z.shape), float)
    if not np.all(np.diff(got) < 0):
        pytest.fail("disparity for depths from -0.1 m to -10^6 m: it must decrease strictly as "
                    "the point moves away (as -z grows)", pytrace=False)
    if not (0 < got[-1] < 1e-6):
        pytest.fail("disparity of a point 10^6 m away: it must be positive and tend to 0 as "
                    "z goes to minus infinity", pytrace=False)


@pytest.mark.points(3)
def test_ex2_1_useful_range_for_the_book_values(impl):
    """useful_range for the book's eye (f = 50 mm, d = 5 cm, 50 lp/mm)."""
    # one line pair at 50 lp/mm is 0.02 mm; Eq. (2.9): -z = 2df / (x'' - x') - f
    expected = 2 * D_EYE * F_EYE / (1e-3 / 50) - F_EYE
    close(impl.ch02.useful_range(F_EYE, D_EYE, 50), expected,
          "useful_range(f=0.05, d=0.05, lp_per_mm=50) (metres)", rtol=1e-6)


@pytest.mark.points(2)
def test_ex2_1_useful_range_is_where_disparity_reaches_the_resolution(impl):
    """useful_range is where the disparity falls to one line pair, for other eyes."""
    for f, d, lp in [(0.05, 0.025, 50), (0.05, 0.05, 25), (0.017, 0.032, 120), (2.0, 0.5, 10)]:
        case = f"useful_range(f={f}, d={d}, lp_per_mm={lp})"
        reach = number(impl.ch02.useful_range(f, d, lp), case)
        # at the range the disparity (2.9) is exactly one line pair, 1/lp mm
        resolved = _disparity_2_9(-reach, f, d)
        close(resolved, 1e-3 / lp, f"{case}: the disparity at that distance should be one line "
              "pair", rtol=1e-6)


# ---------------------------------------------------------------------------------------------
# Exercise 2.7 - convolution of two Rect functions
# ---------------------------------------------------------------------------------------------
def _triangle(x):
    """Rect * Rect for Rect = 1 on (0, 1): the unit triangle on [0, 2] peaking at x = 1."""
    return np.clip(1.0 - np.abs(np.asarray(x, dtype=float) - 1.0), 0.0, None)


@pytest.mark.points(2)
def test_ex2_7_integration_limits(impl):
    """rect_conv_limits gives the overlap interval, and an empty one outside."""
    x = np.linspace(0.01, 1.99, 45)
    lo, hi = impl.ch02.rect_conv_limits(x)
    close(lo, np.maximum(0, x - 1), "rect_conv_limits(x) for 0 < x < 2: the lower limit lo",
          rtol=1e-12, atol=1e-12)
    close(hi, np.minimum(1, x), "rect_conv_limits(x) for 0 < x < 2: the upper limit hi",
          rtol=1e-12, atol=1e-12)
    out = np.array([-1.5, -0.2, 2.3, 4.0])
    lo, hi = impl.ch02.rect_conv_limits(out)
    lo = array(lo, "rect_conv_limits(x) where the Rects do not overlap: lo", shape=out.shape)
    hi = array(hi, "rect_conv_limits(x) where the Rects do not overlap: hi", shape=out.shape)
    if not np.all(hi <= lo):
        pytest.fail("rect_conv_limits(x) for x < 0 and x > 2: the interval must be empty "
                    "(hi <= lo)", pytrace=False)


@pytest.mark.points(4)
def test_ex2_7_closed_form(impl):
    """rect_conv(x) equals Rect * Rect everywhere."""
    x = np.linspace(-1.0, 3.0, 401)
    close(impl.ch02.rect_conv(x), _triangle(x), "rect_conv(x) on 401 points of -1 <= x <= 3",
          rtol=1e-12, atol=1e-12)
    close(impl.ch02.rect_conv(0.25), 0.25, "rect_conv(0.25) for a single number", rtol=1e-12)


@pytest.mark.points(3)
def test_ex2_7_numeric_convolution_matches_the_closed_form(impl):
    """numeric_rect_conv approximates Rect * Rect within 2 dx, with area 1."""
    for dx in (1e-3, 1e-2):
        case = f"numeric_rect_conv(dx={dx})"
        out = impl.ch02.numeric_rect_conv(dx)
        if not (isinstance(out, (tuple, list)) and len(out) == 2):
            pytest.fail(f"{case}: expected a pair (x, h)", pytrace=False)
        x = np.asarray(array(out[0], f"{case}: x"), float)
        h = np.asarray(array(out[1], f"{case}: h", shape=x.shape), float)
        if x.ndim != 1 or not np.all(np.diff(x) > 0):
            pytest.fail(f"{case}: x must be 1-D and increasing", pytrace=False)
        if x[0] > 0.01 or x[-1] < 1.99:
            pytest.fail(f"{case}: x must cover 0 < x < 2", pytrace=False)
        err = np.max(np.abs(h - _triangle(x)))
        if not err <= 2 * dx:
            pytest.fail(f"{case}: h differs from the exact convolution by {err:.3g}, more than "
                        f"2 dx", pytrace=False)
        close(np.trapezoid(h, x), 1.0, f"{case}: the area under h (the product of the two "
              "Rects' areas)", rtol=3 * dx)

"""Public self-checks of Chapter 2's exercises: ``cvlib.check("2.1")`` in ``exercises/ch02.ipynb``.

Properties and sanity ranges only (shapes, signs, monotonicity, limiting cases, symmetry); the
hidden tests' inputs and answers are not here. Each exercise's checks are a self-contained block.
"""
import numpy as np

from . import public_check

# --- Exercise 2.1: binocular range ------------------------------------------------------------


@public_check("2.1", hint="disparity(z, f, d) must work on a whole array of depths at once: "
                          "use numpy operations, not a Python loop or math.* functions.")
def _disparity_is_vectorised(ch02):
    """disparity accepts an array of depths and returns one value per depth"""
    z = -np.linspace(0.5, 20.0, 7)
    out = np.asarray(ch02.disparity(z, 0.02, 0.1))
    assert out.shape == z.shape, f"for 7 depths it returned shape {out.shape}"
    assert np.all(np.isfinite(out)), "some values are NaN or infinite"


@public_check("2.1", hint="In Fig. 2.3 the scene is at z < 0: a far point has a very negative z. "
                          "Eq. (2.9) relates z to the disparity x'' - x'.")
def _disparity_positive_and_falling(ch02):
    """disparity is positive and falls towards 0 as the point moves away"""
    z = -np.logspace(-1, 5, 30)
    out = np.asarray(ch02.disparity(z, 0.05, 0.05), dtype=float)
    assert np.all(out > 0), "some disparities are zero or negative"
    assert np.all(np.diff(out) < 0), "it does not decrease as -z grows"
    assert out[-1] < 1e-3 * out[0], "it does not tend to 0 for very distant points"


@public_check("2.1", hint="A point in the plane z = 0 is one focal length in front of both "
                          "viewpoints; the two rays to it are 2d apart at the viewpoints.")
def _disparity_at_z0_is_the_baseline(ch02):
    """at z = 0 the disparity equals the baseline (a limiting case of Eq. 2.9)"""
    for f, d in [(0.05, 0.05), (0.2, 0.01)]:
        out = float(np.asarray(ch02.disparity(0.0, f, d)))
        assert np.isclose(out, 2 * d), f"with f={f}, d={d} it gives {out:.4g} m at z = 0"


@public_check("2.1", hint="The smallest resolvable disparity is one line pair: 1/lp_per_mm "
                          "millimetres. Mind the units: f and d are in metres.")
def _useful_range_is_sensible(ch02):
    """useful_range gives a positive distance that grows with the eye's resolution"""
    r50 = float(np.asarray(ch02.useful_range(0.05, 0.05, 50)))
    r100 = float(np.asarray(ch02.useful_range(0.05, 0.05, 100)))
    assert r50 > 0, f"the range for the book's eye is {r50:.4g} m, not a positive distance"
    assert r100 > r50, "a sharper eye (100 lp/mm instead of 50) should see depth farther away"
    assert 10 < r50 < 10_000, (f"for the book's eye it is {r50:.4g} m: check the units "
                               "(metres, and line pairs per millimetre)")


# --- Exercise 2.7: convolution of two Rect functions ------------------------------------------


@public_check("2.7", hint="Rect(t) Rect(x - t) is 1 only where 0 < t < 1 and 0 < x - t < 1: "
                          "intersect the two intervals.")
def _limits_are_an_interval_inside_0_1(ch02):
    """rect_conv_limits gives an interval inside 0 < t < 1 where the Rects overlap"""
    x = np.linspace(0.05, 1.95, 9)
    lo, hi = (np.asarray(a, dtype=float) for a in ch02.rect_conv_limits(x))
    assert lo.shape == hi.shape == x.shape, "lo and hi must have the shape of x"
    assert np.all(lo < hi), "the interval is empty somewhere in 0 < x < 2"
    assert np.all((lo >= 0) & (hi <= 1)), "the interval leaves 0 <= t <= 1, where Rect(t) is 0"


@public_check("2.7", hint="Outside the overlap the integrand is zero; the result is symmetric "
                          "about the midpoint of the two supports.")
def _rect_conv_support_and_symmetry(ch02):
    """rect_conv is 0 outside 0 <= x <= 2, and symmetric about x = 1"""
    outside = np.asarray(ch02.rect_conv(np.array([-3.0, -0.5, 2.5, 7.0])), dtype=float)
    assert np.allclose(outside, 0), "it is not zero outside 0 <= x <= 2"
    s = np.linspace(0.0, 1.0, 11)
    left = np.asarray(ch02.rect_conv(1 - s), dtype=float)
    right = np.asarray(ch02.rect_conv(1 + s), dtype=float)
    assert np.allclose(left, right), "h(1 - s) differs from h(1 + s)"


@public_check("2.7", hint="The area of a convolution is the product of the areas of the two "
                          "functions.")
def _rect_conv_area(ch02):
    """the area under rect_conv is the product of the two Rects' areas"""
    x = np.linspace(-1.0, 3.0, 4001)
    area = np.trapezoid(np.asarray(ch02.rect_conv(x), dtype=float), x)
    assert np.isclose(area, 1.0, atol=1e-3), f"the area is {area:.4g}"


@public_check("2.7", hint="np.convolve of two length-n arrays has length 2n - 1; multiply by dx "
                          "and work out where each output sample sits.")
def _numeric_rect_conv_shape(ch02):
    """numeric_rect_conv returns x and h of equal length, x increasing over 0 < x < 2"""
    x, h = ch02.numeric_rect_conv(0.05)
    x, h = np.asarray(x, dtype=float), np.asarray(h, dtype=float)
    assert x.ndim == 1 and x.shape == h.shape, f"x has shape {x.shape}, h has {h.shape}"
    assert np.all(np.diff(x) > 0), "x is not increasing"
    assert x[0] <= 0.05 and x[-1] >= 1.95, "x does not cover 0 < x < 2"
    assert abs(np.sum(h) * 0.05 - 1) < 0.1, "the sum of h times dx (its area) is far from 1"

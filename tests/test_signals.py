"""Image-function layouts, delta sequences and the elementary signals (§2.2.1)."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import integrate
from skimage import util

from cvlib.imaging import signals


def test_image_axes_and_float_conversion_match_skimage():
    assert signals.image_axes(np.zeros((2, 4, 5)), "sequence") == {"t": 2, "y": 4, "x": 5}
    assert signals.image_axes(np.zeros((6, 4, 5)), "volume") == {"z": 6, "y": 4, "x": 5}
    u8 = np.arange(256, dtype=np.uint8).reshape(16, 16)
    assert np.allclose(signals.as_float(u8), util.img_as_float(u8), rtol=1e-15, atol=0)
    u16 = np.array([0, 1000, 65535], dtype=np.uint16)
    assert np.allclose(signals.as_float(u16), util.img_as_float(u16))
    x = np.linspace(0, 1, 101)
    assert np.array_equal(signals.as_ubyte(x), util.img_as_ubyte(x))


def test_delta_n_has_unit_area_and_shrinking_support():
    for n in (1, 3.5, 40):
        area, _ = integrate.quad(lambda x: float(signals.delta_n(np.array(x), n)), -1, 1,
                                 points=[-1 / (2 * n), 1 / (2 * n)])
        assert np.isclose(area, 1.0, rtol=1e-9)
    assert signals.delta_n([0.51], 1)[0] == 0


@settings(max_examples=30, deadline=None)
@given(k=st.floats(0.1, 5), a=st.floats(-2, 2), n=st.floats(1, 50))
def test_sifting_equals_the_box_average_of_a_cosine(k, a, n):
    got = signals.sift(lambda x: np.cos(2 * np.pi * k * x), a, n, num=20001)
    assert np.isclose(got, np.cos(2 * np.pi * k * a) * np.sinc(k / n), atol=1e-8)


def test_sifting_error_shrinks_like_second_derivative_over_24n2():
    f = np.exp  # f'' = exp
    for n in (10, 100, 1000):
        err = signals.sift(f, 0.3, n, num=2001) - np.exp(0.3)
        assert np.isclose(err, signals.sift_error_bound(np.exp(0.3), n), rtol=1e-2)


def test_rect_tri_step_against_definitions():
    x = np.linspace(-2, 2, 401)
    assert np.array_equal(signals.rect(x), np.where(abs(x) < .5, 1, np.where(abs(x) == .5, .5, 0)))
    # tri = rect * rect (midpoint-sampled convolution)
    dx = 1e-3
    xs = (np.arange(-1000, 1000) + 0.5) * dx
    conv = np.convolve(signals.rect(xs), signals.rect(xs), mode="same") * dx
    assert np.allclose(conv, signals.tri(xs - dx / 2), atol=2 * dx)
    assert signals.step([0.0])[0] == 0.5 and signals.step([1e-300])[0] == 1


@pytest.mark.parametrize("call, match", [
    (lambda: signals.image_axes(np.zeros((3, 3)), "volume"), "`img` must be 3-D"),
    (lambda: signals.image_axes(np.zeros((3, 3)), "colour"), "`kind` must be one of"),
    (lambda: signals.as_float("x"), "`img` must be an array"),
    (lambda: signals.as_float(np.zeros(3, complex)), "`img` must have a numeric dtype"),
    (lambda: signals.as_ubyte([2.0]), r"`img` must lie in \[0, 1\]"),
    (lambda: signals.rect("a"), "`x` must be an array"),
    (lambda: signals.tri([np.nan]), "`x` must be finite"),
    (lambda: signals.step(None), "`x` must be an array"),
    (lambda: signals.delta_n([0.0], 0), "`n` must be > 0"),
    (lambda: signals.sift(3.0, 0.0, 1), "`f` must be a function"),
    (lambda: signals.sift(np.cos, 0.0, 1, num=0), "`num` must be >= 1"),
    (lambda: signals.sift_error_bound(1.0, -2), "`n` must be > 0"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_tri_of_width_is_the_transform_of_w_sinc_squared():
    # the continuous transform of W sinc^2(W x), by quadrature, against tri(u / W)
    width = 0.8
    F = signals.tri_of_width(width)
    x = np.linspace(-400, 400, 800001)
    f = width * np.sinc(width * x) ** 2
    for u in (0.0, 0.3, 0.55, 0.79, 1.1):
        numeric = np.trapezoid(f * np.cos(2 * np.pi * u * x), x)
        assert abs(numeric - F(u)) < 2e-3
    assert np.array_equal(F([-2.0, 2.0]), [0.0, 0.0])


def test_cosines_matches_the_written_out_sum():
    f = signals.cosines(0.5, [0.25, 0.15], [1.3, 3.1], [-np.pi / 2, 0.4])
    x = np.random.default_rng(2).uniform(-3, 3, 50)
    written = 0.5 + 0.25 * np.sin(2 * np.pi * 1.3 * x) + 0.15 * np.cos(2 * np.pi * 3.1 * x + 0.4)
    assert np.allclose(f(x), written, rtol=0, atol=1e-14)
    assert f(np.zeros((2, 3))).shape == (2, 3)


@pytest.mark.parametrize("call, match", [
    (lambda: signals.tri_of_width(0), "`half_width` must be > 0"),
    (lambda: signals.cosines(0, [1.0, 2.0], [1.0], [0.0, 0.0]), "`frequencies` must have shape"),
    (lambda: signals.cosines(0, [1.0], [1.0], [0.0, 0.0]), "`phases` must have shape"),
])
def test_factories_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_plane_wave_matches_the_written_out_cosine():
    f = signals.plane_wave(1 / 20, 1 / 40, 0.3)
    x, y = np.meshgrid(np.arange(6.0), np.arange(4.0))
    assert np.allclose(f(x, y), np.cos(2 * np.pi * (x / 20 + y / 40) + 0.3), rtol=0, atol=1e-14)
    assert np.allclose(signals.plane_wave(0.25, 0)(np.arange(4.0), 0), [1, 0, -1, 0], atol=1e-15)
    with pytest.raises(TypeError, match="`ux`"):
        signals.plane_wave("a", 0)

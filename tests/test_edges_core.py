"""The core edge operators against scipy.ndimage / scikit-image, with conventions reconciled."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi
from skimage import filters

from cvlib import edges


@pytest.fixture
def img():
    return np.random.default_rng(0).uniform(0, 255, (20, 23))


def test_sobel_and_prewitt_equal_scipy(img):
    gx, gy = edges.sobel(img)
    assert np.allclose(gx, ndi.sobel(img, axis=1)) and np.allclose(gy, ndi.sobel(img, axis=0))
    gx, gy = edges.prewitt(img)
    assert np.allclose(gx, ndi.prewitt(img, axis=1)) and np.allclose(gy, ndi.prewitt(img, axis=0))


def test_sobel_matches_skimage_scaling(img):
    gx, gy = edges.sobel(img)
    assert np.allclose(filters.sobel(img, axis=1), gx / 4)
    mag, _ = edges.magnitude_direction(gx, gy)
    inner = (slice(1, -1), slice(1, -1))
    assert np.allclose(filters.sobel(img)[inner], (mag / (4 * np.sqrt(2)))[inner])


def test_roberts_equals_skimage_diagonals(img):
    mag, _ = edges.roberts(img)
    d1 = filters.roberts_pos_diag(img)[:-1, :-1]
    d2 = filters.roberts_neg_diag(img)[:-1, :-1]
    assert np.allclose(mag, np.hypot(d1, d2))


@settings(max_examples=40, deadline=None)
@given(a=st.floats(-5, 5), b=st.floats(-5, 5))
def test_ramp_gives_exact_gradient_and_direction(a, b):
    rows, cols = np.mgrid[0:9, 0:9].astype(float)
    f = a * cols + b * rows
    inner = (slice(1, -1), slice(1, -1))
    for op in ("sobel", "prewitt"):
        mag, phi = edges.gradient(f, op)
        assert np.allclose(mag[inner], np.hypot(a, b), atol=1e-9)
        if np.hypot(a, b) > 1e-6:
            assert np.allclose(np.cos(phi[inner] - np.arctan2(b, a)), 1)
    mag, phi = edges.roberts(f)
    assert np.allclose(mag, np.sqrt(2) * np.hypot(a, b), atol=1e-9)
    if np.hypot(a, b) > 1e-6:
        assert np.allclose(np.cos(phi - np.arctan2(b, a)), 1)


def test_direction_convention():
    rows, cols = np.mgrid[0:5, 0:5].astype(float)
    _, phi = edges.gradient(cols)
    assert np.isclose(phi[2, 2], 0)
    _, phi = edges.gradient(rows)
    assert np.isclose(phi[2, 2], np.pi / 2)  # toward +row: clockwise on screen
    _, phi_up = edges.magnitude_direction(np.array([0.0]), np.array([1.0]), y_up=True)
    assert np.isclose(phi_up[0], -np.pi / 2)


def test_bad_input():
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        edges.sobel(np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match="at least"):
        edges.roberts(np.zeros((1, 5)))
    with pytest.raises(ValueError, match="`operator` must be one of"):
        edges.gradient(np.zeros((4, 4)), "canny")
    with pytest.raises(ValueError, match="same shape"):
        edges.magnitude_direction(np.zeros(3), np.zeros(4))
    with pytest.raises(TypeError, match="`normalize` must be True or False"):
        edges.sobel(np.zeros((4, 4)), normalize="yes")

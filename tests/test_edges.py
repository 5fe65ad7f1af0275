"""The extended gradient operators of §3.3.1-§3.3.2 (difference gradient, crack edges, Laplacian,
thresholds) against numpy/scipy/scikit-image and closed forms."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi
from skimage import filters

from cvlib import edges


@settings(max_examples=40, deadline=None)
@given(a=st.floats(-5, 5), b=st.floats(-5, 5), n=st.integers(1, 4))
def test_difference_gradient_on_a_ramp(a, b, n):
    rows, cols = np.mgrid[0:9, 0:10].astype(float)
    mag, phi = edges.difference_gradient(a * cols + b * rows + 3, span=n)
    assert mag.shape == (9 - n, 10 - n)
    assert np.allclose(mag, n * np.hypot(a, b), atol=1e-9)      # not divided by the span
    if np.hypot(a, b) > 1e-6:
        assert np.allclose(np.cos(phi - np.arctan2(b, a)), 1)


def test_difference_gradient_equals_numpy_differences():
    f = np.random.default_rng(0).normal(size=(7, 8))
    mag, phi = edges.difference_gradient(f, span=2)
    d1 = f[:-2, 2:] - f[:-2, :-2]
    d2 = f[2:, :-2] - f[:-2, :-2]
    assert np.allclose(mag, np.sqrt(d1 ** 2 + d2 ** 2)) and np.allclose(phi, np.arctan2(d2, d1))


def test_crack_edges_equal_numpy_diff_and_do_not_wrap_uint8():
    f = np.array([[0, 200, 10], [255, 0, 3]], dtype=np.uint8)
    Hc, Vc = edges.crack_edges(f)
    g = f.astype(float)
    assert np.array_equal(Hc, np.abs(np.diff(g, axis=0)))
    assert np.array_equal(Vc, np.abs(np.diff(g, axis=1)))
    sH, sV = edges.crack_edges(f, signed=True)
    assert sH[0, 1] == -200 and sV[0, 0] == 200


def test_render_cracks_draws_each_crack_on_its_lattice_line():
    f = np.zeros((3, 4))
    f[:, 2:] = 1.0                        # vertical boundary between columns 1 and 2
    Hc, Vc = edges.crack_edges(f)
    img = edges.render_cracks(Hc, Vc, scale=3)
    assert img.shape == (10, 13)
    assert np.all(img[:, 6] == 1) and np.count_nonzero(img) == 10   # the line x = 2 (col 6)


def test_laplacian_equals_scipy_and_skimage_scaled():
    f = np.random.default_rng(1).uniform(0, 1, (15, 17))
    L = edges.laplacian_bb(f)
    assert np.allclose(L, -0.25 * ndi.laplace(f), atol=1e-12)
    assert np.allclose(L, 0.25 * filters.laplace(f), atol=1e-12)


def test_laplacian_noise_gain_and_step_response():
    rng = np.random.default_rng(0)
    noise = rng.normal(size=(512, 512))
    assert abs(edges.laplacian_bb(noise)[2:-2, 2:-2].std() - np.sqrt(1 + 4 / 16)) < 0.02
    first_diff = edges.crack_edges(noise, signed=True)[1]
    assert abs(first_diff.std() - np.sqrt(2)) < 0.02       # more raw noise than L ...
    step = np.zeros((5, 8))
    step[:, 4:] = 1.0
    L = edges.laplacian_bb(step)[2]
    assert L.max() == 0.25 and L[4] == 0.25 and L[3] == -0.25   # bright side positive
    # ... but per unit of step response L is ~3.2x noisier (the first difference gives h = 1)
    per_unit_L = edges.laplacian_bb(noise)[2:-2, 2:-2].std() / L.max()
    per_unit_d = first_diff.std() / edges.crack_edges(step)[1].max()
    assert 3.0 < per_unit_L / per_unit_d < 3.4


def test_gradient_laplacian_rules():
    f = np.zeros((7, 10))
    f[:, 5:] = 8.0
    book = edges.gradient_laplacian_edges(f, 1.0, 0.5)
    both = edges.gradient_laplacian_edges(f, 1.0, 0.5, rule="abs")
    zc = edges.gradient_laplacian_edges(f, 1.0, 0.5, rule="zero_crossing")
    assert np.array_equal(np.flatnonzero(book[3]), [5])             # bright side only
    assert np.array_equal(np.flatnonzero(both[3]), [4, 5])
    assert np.array_equal(np.flatnonzero(zc[3]), [5])
    assert not edges.gradient_laplacian_edges(f, 100.0, 0.5).any()


def test_threshold_absolute_and_percentile():
    mag = np.arange(100.0).reshape(10, 10)
    assert edges.threshold(mag, T=89.5).sum() == 10
    assert edges.threshold(mag, percentile=90).sum() == 10


def test_prewitt_and_roberts_magnitude_match_skimage_scaling():
    f = np.random.default_rng(4).uniform(0, 1, (14, 15))
    gx, gy = edges.prewitt(f)
    assert np.allclose(filters.prewitt(f, axis=1), gx / 3) and np.allclose(filters.prewitt(f, axis=0), gy / 3)
    inner = (slice(1, -1), slice(1, -1))
    mag, _ = edges.magnitude_direction(gx, gy)
    assert np.allclose(filters.prewitt(f)[inner], (mag / (3 * np.sqrt(2)))[inner])
    rmag, _ = edges.roberts(f)
    assert np.allclose(filters.roberts(f)[:-1, :-1], rmag / np.sqrt(2))


def _nms_brute_force(mag, phi, T):
    """Pixel by pixel: the neighbours along the gradient direction rounded to 45 degrees."""
    keep = np.zeros(mag.shape, bool)
    M, N = mag.shape
    at = lambda r, c: mag[r, c] if 0 <= r < M and 0 <= c < N else 0.0  # noqa: E731
    for r in range(M):
        for c in range(N):
            a = np.round(np.degrees(phi[r, c]) / 45.0) * 45.0 % 180.0    # 0, 45, 90 or 135
            dr, dc = int(np.rint(np.sin(np.radians(a)))), int(np.rint(np.cos(np.radians(a))))
            keep[r, c] = (mag[r, c] > T and mag[r, c] >= at(r + dr, c + dc)
                          and mag[r, c] > at(r - dr, c - dc))
    return keep


@pytest.mark.parametrize("seed", range(3))
def test_nonmax_suppression_agrees_with_a_pixel_loop(seed):
    rng = np.random.default_rng(seed)
    f = ndi.gaussian_filter(rng.random((24, 30)), 1.5)
    mag, phi = edges.magnitude_direction(*edges.sobel(f))
    T = np.percentile(mag, 30)
    assert np.array_equal(edges.nonmax_suppression(mag, phi, T), _nms_brute_force(mag, phi, T))


def test_nonmax_suppression_leaves_a_one_pixel_line_on_a_blurred_oblique_step():
    rows, cols = np.mgrid[0:60, 0:60].astype(float)
    f = ndi.gaussian_filter(((cols - 30) * np.cos(0.3) + (rows - 30) * np.sin(0.3) > 0) * 1.0, 2)
    mag, phi = edges.magnitude_direction(*edges.sobel(f))
    thin = edges.nonmax_suppression(mag, phi, 0.2 * mag.max())[5:-5, 5:-5]
    assert np.all(thin.sum(axis=1) == 1)                     # one pixel per row across the edge
    d = ((cols - 30) * np.cos(0.3) + (rows - 30) * np.sin(0.3))[5:-5, 5:-5][thin]
    assert np.max(np.abs(d)) <= 1.0                          # on the step, within a pixel


def test_bad_input():
    with pytest.raises(ValueError, match="`mode` must be one of"):
        edges.prewitt(np.zeros((3, 3)), mode="same")
    with pytest.raises(ValueError, match="`span` must be <="):
        edges.difference_gradient(np.zeros((3, 3)), span=3)
    with pytest.raises(TypeError, match="`signed`"):
        edges.crack_edges(np.zeros((3, 3)), signed=None)
    with pytest.raises(ValueError, match="must come from one image"):
        edges.render_cracks(np.zeros((2, 3)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="`scale` must be >= 2"):
        edges.render_cracks(np.zeros((2, 3)), np.zeros((3, 2)), scale=1)
    with pytest.raises(ValueError, match="`mode` must be one of"):
        edges.laplacian_bb(np.zeros((3, 3)), mode="same")
    with pytest.raises(ValueError, match="`rule` must be one of"):
        edges.gradient_laplacian_edges(np.zeros((3, 3)), 1, 1, rule="marr")
    with pytest.raises(TypeError, match="`T1` must be a number"):
        edges.gradient_laplacian_edges(np.zeros((3, 3)), None, 1)
    with pytest.raises(ValueError, match="exactly one of `T` and `percentile`"):
        edges.threshold(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`percentile` must be in"):
        edges.threshold(np.zeros((3, 3)), percentile=120)
    with pytest.raises(ValueError, match="must have the same shape"):
        edges.nonmax_suppression(np.zeros((3, 3)), np.zeros((3, 4)))
    with pytest.raises(TypeError, match="`T` must be a number"):
        edges.nonmax_suppression(np.zeros((3, 3)), np.zeros((3, 3)), T="x")

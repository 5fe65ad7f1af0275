"""Background models (§3.2.3) against numpy least squares, scipy.ndimage and known backgrounds."""
import numpy as np
import pytest
from scipy import ndimage as ndi

import cvlib
from cvlib.filtering import background as bg


def plane_with_disc(centre=(64, 64), radius=8):
    rows, cols = np.mgrid[0:128, 0:128].astype(float)
    plane = 0.3 * cols - 0.2 * rows + 10
    disc = (rows - centre[0]) ** 2 + (cols - centre[1]) ** 2 <= radius ** 2
    mask = (rows - centre[0]) ** 2 + (cols - centre[1]) ** 2 > (radius + 2) ** 2
    return plane + 5.0 * disc, plane, mask


def test_plane_fit_recovers_the_plane_when_the_blob_is_masked():
    f, plane, mask = plane_with_disc()
    coeffs, fb = bg.fit_plane(f, mask=mask)
    assert np.allclose(coeffs, [0.3, -0.2, 10.0], atol=1e-9)
    assert np.max(np.abs(fb - plane)) < 1e-9
    _, fb_all = bg.fit_plane(f)      # unmasked, the blob leaks into the fit
    assert np.max(np.abs(fb_all - plane)) > 1e3 * np.max(np.abs(fb - plane))


def test_plane_fit_equals_numpy_lstsq_on_noise():
    f = np.random.default_rng(0).normal(size=(9, 11))
    rows, cols = np.mgrid[0:9, 0:11]
    A = np.stack([cols.ravel(), rows.ravel(), np.ones(99)], axis=1)
    expected = np.linalg.lstsq(A, f.ravel(), rcond=None)[0]
    assert np.allclose(bg.fit_plane(f)[0], expected)


def test_constant_background_and_subtraction():
    f = np.array([[1.0, 2.0], [3.0, 10.0]])
    assert np.all(bg.fit_constant(f) == 4.0)
    assert np.all(bg.fit_constant(f, mask=f < 5) == 2.0)
    fn = bg.subtract_background(f, bg.fit_constant(f))
    assert np.allclose(fn, f) and np.allclose(bg.subtract_background(f, f, 0), 0)


def test_gaussian_lowpass_equals_a_wraparound_gaussian_blur():
    f = cvlib.data.camera().astype(float)
    cutoff = 0.02
    expected = ndi.gaussian_filter(f, 1 / (2 * np.pi * cutoff), mode="wrap", truncate=8)
    assert np.max(np.abs(bg.fit_lowpass(f, cutoff) - expected)) < 1e-4 * f.max()


def test_ideal_lowpass_keeps_exactly_the_low_frequencies():
    rows, cols = np.mgrid[0:64, 0:64]
    low = np.cos(2 * np.pi * 2 * cols / 64)            # 0.031 cycles/pixel
    high = np.cos(2 * np.pi * 16 * rows / 64)          # 0.25 cycles/pixel
    assert np.allclose(bg.fit_lowpass(low + high, 0.1, kind="ideal"), low)


def test_robust_spline_recovers_the_background_under_strokes():
    page = cvlib.data.stroked_page()
    f, truth, ink = page["image"], page["background"], page["strokes"]
    span = np.ptp(truth)
    rms = lambda fb: np.sqrt(np.mean((fb - truth)[~ink] ** 2)) / span
    assert rms(bg.fit_spline(f)) < 0.02
    assert rms(bg.fit_spline(f, robust_iters=0)) > 0.05   # the strokes pull a plain fit down
    assert rms(bg.fit_spline(f, mask=~ink, robust_iters=0)) < 0.01


def test_spline_is_spatially_variant_where_a_plane_is_not():
    rows, cols = np.mgrid[0:64, 0:96] / 64.0
    f = np.where(cols < 0.75, 1.0 + 0.2 * cols, 1.15 + 0.8 * (cols - 0.75) ** 2 * 4)
    spline_err = np.abs(bg.fit_spline(f, robust_iters=0, knots=(2, 6)) - f).max()
    plane_err = np.abs(bg.fit_plane(f)[1] - f).max()
    assert spline_err < plane_err / 5


def test_bad_input():
    f = np.zeros((10, 10))
    with pytest.raises(ValueError, match="`statistic` must be one of"):
        bg.fit_constant(f, "mode")
    with pytest.raises(ValueError, match="`mask` must have shape"):
        bg.fit_plane(f, mask=np.ones((3, 3), bool))
    with pytest.raises(TypeError, match="`mask` must have a numeric dtype \\(bool\\)"):
        bg.fit_plane(f, mask=np.ones((10, 10)))
    with pytest.raises(ValueError, match="`mask` must select at least one pixel"):
        bg.fit_plane(f, mask=np.zeros((10, 10), bool))
    with pytest.raises(ValueError, match="`cutoff` must be > 0"):
        bg.fit_lowpass(f, 0)
    with pytest.raises(ValueError, match="`kind` must be one of"):
        bg.fit_lowpass(f, kind="butterworth")
    with pytest.raises(ValueError, match="`knots` must be >= 0"):
        bg.fit_spline(f, knots=(-1, 2))
    with pytest.raises(ValueError, match="`foreground` must be one of"):
        bg.fit_spline(f, foreground="grey")
    with pytest.raises(ValueError, match="`f` must be at least"):
        bg.fit_spline(np.zeros((4, 20)))
    with pytest.raises(ValueError, match="`f` and `fb` must have the same shape"):
        bg.subtract_background(f, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="`offset` must be one of"):
        bg.subtract_background(f, f, offset="median")

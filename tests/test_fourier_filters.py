"""Frequency-domain filters and PSFs (§2.2.4, Fig. 2.5) against scipy.ndimage."""
import numpy as np
import pytest
from scipy import ndimage, special

import cvlib
from cvlib.fourier import filters as ff


@pytest.fixture(scope="module")
def cam():
    return cvlib.data.camera().astype(float)[::2, ::2]


def test_radial_frequency_matches_fftfreq():
    rho = ff.radial_frequency((6, 8))
    assert np.isclose(rho[1, 0], 1 / 6) and np.isclose(rho[0, 4], 0.5) and rho[0, 0] == 0


@pytest.mark.parametrize("sigma", [2.0, 3.5])
def test_gaussian_lowpass_equals_fourier_gaussian_and_gaussian_filter(cam, sigma):
    c = 1 / (2 * np.pi * sigma)
    ref = np.fft.ifft2(ndimage.fourier_gaussian(np.fft.fft2(cam), sigma)).real
    assert np.allclose(ff.lowpass(cam, c), ref, atol=1e-9)
    assert np.allclose(ff.lowpass(cam, c) / 255, ndimage.gaussian_filter(cam, sigma, mode="wrap") / 255,
                       atol=1e-4)


def test_power_spectrum_symmetry_and_parseval(cam):
    p = ff.power_spectrum(cam, log=False, shift=False)
    k0, k1 = np.meshgrid(np.arange(cam.shape[0]), np.arange(cam.shape[1]), indexing="ij")
    assert np.allclose(p, p[-k0 % cam.shape[0], -k1 % cam.shape[1]])
    assert np.isclose(p.sum() / cam.size, np.sum(cam ** 2))
    centred = ff.power_spectrum(cam)
    assert np.unravel_index(np.argmax(centred), centred.shape) == (128, 128)


def test_rotating_the_image_rotates_the_spectrum():
    img = np.zeros((128, 128))
    img[:, 60:68] = 1.0  # vertical bar: its energy lies along the u axis
    p = ff.power_spectrum(img, log=False)
    q = ff.power_spectrum(img.T, log=False)
    assert np.allclose(q, p.T)
    assert p[64, 70] > 1e3 * p[70, 64]


def test_highpass_lowpass_partition_and_high_emphasis(cam):
    for kind in ("gaussian", "ideal", "butterworth"):
        lo, hi = ff.lowpass(cam, 0.1, kind), ff.highpass(cam, 0.1, kind)
        assert np.allclose(lo + hi, cam)
        assert np.allclose(ff.high_emphasis(cam, 0.1, 3.0, kind), cam + 3 * hi)
    h = ff.transfer_function((64, 64), 0.1, "butterworth", 3)
    assert np.isclose(h[0, 0], 1) and np.isclose(ff.transfer_function((1, 10), 0.1, "butterworth")[0, 1], 0.5)


def test_lowpass_removes_energy_above_cutoff(cam):
    rho = ff.radial_frequency(cam.shape)
    out = ff.lowpass(cam, 0.05, "ideal")
    assert np.abs(np.fft.fft2(out))[rho > 0.05].max() < 1e-6 * np.abs(np.fft.fft2(cam)).max()


def test_gaussian_blur_equals_gaussian_filter(cam):
    sigma = 1.5
    size = 2 * int(4 * sigma + 0.5) + 1
    got = ff.blur(cam, ff.gaussian_psf(size, sigma))
    assert np.allclose(got, ndimage.gaussian_filter(cam, sigma, mode="constant"), atol=1e-9)
    got = ff.blur(cam, ff.gaussian_psf(size, sigma), mode="wrap")
    assert np.allclose(got, ndimage.gaussian_filter(cam, sigma, mode="wrap"), atol=1e-9)


def test_airy_psf_profile():
    psf = ff.airy_psf(41, 5.0)
    kr = special.jn_zeros(1, 1)[0] * 3 / 5.0
    assert np.isclose(psf[20, 23] / psf[20, 20], (2 * special.j1(kr) / kr) ** 2)
    assert psf[20, 25] < 1e-30 + 1e-12 * psf.max()
    assert np.isclose(psf.sum(), 1)


def test_orientation_energy_follows_rotation():
    from skimage import transform
    img = np.zeros((256, 256))
    img[80:180, 100:160] = 1.0
    for angle in (0, 30, 60):
        rot = ndimage.gaussian_filter(transform.rotate(img, angle, order=1), 1.0)
        a, e = ff.orientation_energy(rot, 180, rho_min=0.05)
        d = lambda t: np.abs((a - t + 90) % 180 - 90)
        assert min(d(angle)[np.argmax(e)], d(angle + 90)[np.argmax(e)]) < 1.5
        assert e[(d(angle) < 5) | (d(angle + 90) < 5)].sum() > 0.5


@pytest.mark.parametrize("call, match", [
    (lambda: ff.orientation_energy(np.ones((4, 4)), 1), "`n_bins` must be >= 2"),
    (lambda: ff.radial_frequency((0, 3)), r"`shape\[0\]` must be >= 1"),
    (lambda: ff.power_spectrum(np.ones(3)), "`img` must be 2-D"),
    (lambda: ff.power_spectrum(np.ones((3, 3)), log=1), "`log` must be True or False"),
    (lambda: ff.transfer_function((4, 4), 0.0), "`cutoff` must be in"),
    (lambda: ff.transfer_function((4, 4), 0.1, "box"), "`kind` must be one of"),
    (lambda: ff.lowpass(np.ones((4, 4)), 0.1, "butterworth", 0), "`order` must be >= 1"),
    (lambda: ff.highpass("img"), "`img` must be an array"),
    (lambda: ff.high_emphasis(np.ones((4, 4)), k=-1), "`k` must be >= 0"),
    (lambda: ff.gaussian_psf(4, 1.0), "`size` must be odd"),
    (lambda: ff.airy_psf(5, 0), "`first_zero_radius` must be > 0"),
    (lambda: ff.blur(np.ones((5, 5)), np.ones((2, 2))), "odd sizes"),
    (lambda: ff.blur(np.ones((5, 5)), np.ones((3, 3)), "reflect"), "`mode` must be one of"),
    (lambda: ff.blur(np.ones((3, 3)), np.ones((5, 5)), "wrap"), "must not be larger"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

"""Tomography (§2.3.3) against skimage.transform.radon/iradon and closed forms."""
import numpy as np
import pytest
from skimage import transform

import cvlib
from cvlib import tomography as tm

TH = np.arange(180.0)


@pytest.fixture(scope="module")
def phantom():
    return transform.resize(cvlib.data.shepp_logan_phantom(), (128, 128), order=1,
                            anti_aliasing=False)


@pytest.fixture(scope="module")
def blobs():
    """An asymmetric, off-centre image (three Gaussian blobs) that detects orientation errors."""
    y, x = np.mgrid[0:128, 0:128] - 64.0
    g = lambda r, c, s: np.exp(-((y - r) ** 2 + (x - c) ** 2) / (2 * s ** 2))
    img = g(-20, 10, 6) + 0.6 * g(15, -25, 4) + 0.3 * g(25, 20, 9)
    return np.where(x ** 2 + y ** 2 <= 64 ** 2, img, 0.0)


def test_radon_equals_skimage(phantom):
    assert np.allclose(tm.radon(phantom, TH), transform.radon(phantom, TH, circle=True), atol=1e-9)
    odd = np.pad(phantom, ((0, 1), (0, 1)))
    assert np.allclose(tm.radon(odd, [0.0, 33.0]), transform.radon(odd, [0.0, 33.0]), atol=1e-9)
    square = phantom[20:100, 10:90]
    assert np.allclose(tm.radon(square, [10.0, 75.0], circle=False),
                       transform.radon(square, [10.0, 75.0], circle=False), atol=1e-9)


def test_radon_equals_skimage_on_an_image_non_zero_up_to_its_circle():
    # pixels on the inscribed circle touch the border (odd side: skimage's rays are the same);
    # bilinear samples there fall off to zero as skimage's do, in both rotations of a pair
    n = 65
    rr, cc = np.mgrid[:n, :n] - n // 2
    img = np.random.default_rng(4).random((n, n)) * (rr ** 2 + cc ** 2 <= (n // 2) ** 2)
    theta = np.concatenate([TH, [12.5, 200.0]])         # 180 in pairs, two without a partner
    ours = tm.radon(img, theta)
    assert np.abs(ours - transform.radon(img, theta)).max() < 1e-12 * ours.max()


def test_radon_orientation_and_mass(phantom):
    g = tm.radon(phantom, [0.0, 90.0])
    assert np.allclose(g[:, 0], phantom.sum(0)) and np.allclose(g[:, 1], np.roll(phantom.sum(1)[::-1], 1))
    g = tm.radon(phantom, TH[::7])
    assert np.allclose(g.sum(0), phantom.sum(), rtol=1e-2)


def test_disk_projection_is_a_half_ellipse():
    n, R, sub = 128, 30.0, 8
    y, x = (np.mgrid[0:n * sub, 0:n * sub] + 0.5) / sub - 0.5 - n // 2
    disk = (x ** 2 + y ** 2 <= R ** 2).reshape(n, sub, n, sub).mean((1, 3))
    s = np.arange(n) - n // 2
    inner = np.abs(s) <= R - 2
    for th in (0.0, 37.0, 90.0):
        g = tm.radon(disk, [th])[:, 0]
        assert np.allclose(g[inner], 2 * np.sqrt(R ** 2 - s[inner] ** 2), atol=0.02 * 2 * R)


def test_backprojection_matches_unfiltered_iradon_up_to_scale(phantom):
    g = tm.radon(phantom, TH)
    res = tm.compare(tm.backproject(g, TH), transform.iradon(g, TH, filter_name=None))
    assert res["correlation"] > 0.999 and np.isclose(res["scale"], 0.5, rtol=1e-6)


def test_backprojection_of_a_point_falls_off_as_one_over_r():
    img = np.zeros((128, 128))
    img[64, 64] = 1.0
    bp = tm.backproject(tm.radon(img, TH), TH)
    r = np.arange(3, 40)
    prof = bp[64, 64 + r]
    slope = np.polyfit(np.log(r), np.log(prof), 1)[0]
    assert abs(slope + 1) < 0.1


def test_book_kernel_is_ram_lak_and_its_response_is_the_ramp():
    for tau in (0.5, 1.0, 2.0):
        assert np.allclose(tm.book_filter_kernel(200, tau), tm.ramlak_kernel(200, tau), atol=1e-16)
    h = tm.book_filter_kernel(4000)
    u = np.linspace(-0.5, 0.5, 41)
    k = np.arange(-4000, 4001)
    resp = (h[None, :] * np.cos(2 * np.pi * u[:, None] * k[None, :])).sum(1)
    assert np.allclose(resp, np.abs(u), atol=3e-4)
    assert np.allclose(tm.book_filter(u, 0.5), np.abs(u))


def test_fbp_matches_iradon_ramp_in_absolute_scale(phantom):
    g = tm.radon(phantom, TH)
    ours = tm.fbp(g, TH)
    ref = transform.iradon(g, TH, filter_name="ramp")
    res = tm.compare(ours, ref)
    assert res["correlation"] > 0.999 and abs(res["scale"] - 1) < 0.01
    ref_sl = transform.iradon(g, TH, filter_name="shepp-logan")
    assert tm.compare(tm.fbp(g, TH, kernel="shepp-logan"), ref_sl)["correlation"] > 0.99


@pytest.mark.parametrize("n_angles", [180, 90, 60])
def test_fbp_reconstructs_the_phantom(phantom, n_angles):
    th = np.linspace(0, 180, n_angles, endpoint=False)
    assert tm.compare(tm.fbp(tm.radon(phantom, th), th), phantom)["correlation"] > 0.95


def test_direct_fourier_reconstructs_the_phantom(phantom):
    g = tm.radon(phantom, TH)
    assert tm.compare(tm.direct_fourier(g, TH), phantom)["correlation"] > 0.9


def test_polar_and_triangulated_interpolation_agree():
    img = transform.resize(cvlib.data.shepp_logan_phantom(), (64, 64), order=1,
                           anti_aliasing=False)
    th = np.arange(0.0, 180.0, 3.0)
    g = tm.radon(img, th)
    a, b = tm.direct_fourier(g, th), tm.direct_fourier(g, th, interp="griddata")
    assert tm.compare(a, b)["correlation"] > 0.999
    uneven = np.sort(np.random.default_rng(0).uniform(0, 180, 40))
    rec = tm.direct_fourier(tm.radon(img, uneven), uneven, interp="griddata")
    assert tm.compare(rec, img)["correlation"] > 0.8


def test_fourier_slice_exact_at_0_and_90_degrees(blobs):
    F = np.fft.fft2(blobs)
    assert np.allclose(np.fft.fft(blobs.sum(0)), F[0], rtol=1e-9)
    assert np.allclose(np.fft.fft(blobs.sum(1)), F[:, 0], rtol=1e-9)
    w, a, b = tm.fourier_slice(blobs, 0.0)
    assert np.allclose(a, b, atol=1e-8 * np.abs(a).max())


@pytest.mark.parametrize("theta", [30.0, 60.0, 125.0])
def test_fourier_slice_at_other_angles(blobs, theta):
    w, a, b = tm.fourier_slice(blobs, theta)
    low = np.abs(w) < 0.25
    z1, z2 = np.r_[a[low].real, a[low].imag], np.r_[b[low].real, b[low].imag]
    assert np.corrcoef(z1, z2)[0, 1] > 0.99
    # a y-down convention (the wrong sign of v: the line at -theta) does not pass
    _, _, wrong = tm.fourier_slice(blobs, -theta)
    z3 = np.r_[wrong[low].real, wrong[low].imag]
    assert np.corrcoef(z1, z3)[0, 1] < 0.9


def test_more_views_reduce_the_error(phantom):
    errs = []
    for n in (10, 30, 90):
        th = np.linspace(0, 180, n, endpoint=False)
        errs.append(tm.compare(tm.fbp(tm.radon(phantom, th), th), phantom)["rmse"])
    assert errs[0] > errs[1] > errs[2]


@pytest.mark.parametrize("call, match", [
    (lambda: tm.radon(np.ones((4, 5))), "`img` must be square"),
    (lambda: tm.radon(np.ones((5, 5))), "zero outside its inscribed circle"),
    (lambda: tm.radon(np.zeros((5, 5)), "x"), "`theta_deg` must"),
    (lambda: tm.backproject(np.ones((5, 3)), [0.0, 1.0]), "one angle per sinogram column"),
    (lambda: tm.backproject(np.ones((5, 1)), [0.0], normalize="skimage"), "`normalize` must be one of"),
    (lambda: tm.fourier_slice(np.zeros((8, 8)), 0.0, pad=0), "`pad` must be >= 1"),
    (lambda: tm.direct_fourier(np.ones(5), [0.0]), "`sino` must be 2-D"),
    (lambda: tm.direct_fourier(np.ones((5, 2)), [0.0, 7.0]), "evenly spaced"),
    (lambda: tm.direct_fourier(np.ones((5, 2)), [0.0, 90.0], interp="nearest"), "`interp` must be one of"),
    (lambda: tm.book_filter([0.1], 0), "`omega_m` must be > 0"),
    (lambda: tm.book_filter_kernel(-1), "`n` must be >= 0"),
    (lambda: tm.ramlak_kernel(3, tau=0), "`tau` must be > 0"),
    (lambda: tm.shepp_logan_kernel(2.5), "`n` must be an integer"),
    (lambda: tm.filter_projections(np.ones((4, 2)), "hann"), "`kernel` must be one of"),
    (lambda: tm.fbp(np.ones((4, 2)), [0.0]), "one angle per sinogram column"),
    (lambda: tm.compare(np.ones((3, 3)), np.ones((4, 4))), "same shape"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


@pytest.mark.parametrize("n", [81, 35])
def test_radon_unpadded_odd_size_centred_like_skimage(phantom, n):
    """circle=False pads odd images so the centre pixel n // 2 is the rotation centre."""
    img = phantom[64 - n // 2:64 - n // 2 + n, 60 - n // 2:60 - n // 2 + n]
    th = [0.0, 30.0, 90.0, 135.0]
    assert np.allclose(tm.radon(img, th, circle=False),
                       transform.radon(img, th, circle=False), atol=1e-9)


@pytest.mark.parametrize("theta", [0.0, 90.0, 180.0])
def test_fourier_slice_exact_on_the_axes_including_nyquist(phantom, theta):
    """On the axes the slice is exact: the 1-D DFT of the projection (numpy's FFT of the
    column/row sums) equals the 2-D DFT's central line at every sample, -0.5 cycles/px too."""
    img = phantom[::4, ::4]                       # 32 x 32, zero outside the inscribed circle
    omega, S, F = tm.fourier_slice(img, theta)
    assert omega[0] == -0.5
    assert np.allclose(F, S, atol=1e-8 * np.abs(S).max())

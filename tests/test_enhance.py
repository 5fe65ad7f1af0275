"""Fourier emphasis, density and homomorphic filtering, Horn's lightness (§3.2, §3.2.4): closed
forms on synthetic input and scenes with known illumination and reflectance."""
import numpy as np
import pytest
from scipy import ndimage as ndi

import cvlib
from cvlib.filtering import enhance


def test_radial_frequency_matches_fftfreq():
    rho = enhance.radial_frequency((6, 8))
    u, w = np.fft.fftfreq(6)[:, None], np.fft.fftfreq(8)[None, :]
    assert np.allclose(rho, np.sqrt(u ** 2 + w ** 2))


@pytest.mark.parametrize("kind", ["gaussian", "ideal"])
def test_emphasis_scales_a_constant_by_alpha_and_a_cosine_by_h(kind):
    assert np.allclose(enhance.high_emphasis(np.full((32, 32), 7.0), kind=kind), 0.3 * 7.0)
    rows, cols = np.mgrid[0:64, 0:64]
    for k, l in [(3, 0), (5, 7), (0, 20)]:
        wave = np.cos(2 * np.pi * (k * rows + l * cols) / 64)
        rho = np.hypot(k, l) / 64
        h = enhance.emphasis_response(rho, kind=kind)
        assert np.allclose(enhance.high_emphasis(wave, kind=kind), h * wave, atol=1e-9)


def test_ideal_emphasis_rings_and_gaussian_does_not():
    step = np.zeros((64, 64))
    step[:, 32:] = 1.0
    ideal = enhance.high_emphasis(step, kind="ideal", rho0=0.15, pad=True)[32]
    smooth = enhance.high_emphasis(step, rho0=0.15, pad=True)[32]
    # away from the edge (columns 2-25, flat 0 in the input) the sharp cut-off leaves ripples
    assert np.abs(ideal[2:26]).max() > 0.01 and np.abs(smooth[2:26]).max() < 1e-3
    assert np.count_nonzero(np.diff(np.sign(ideal[2:26]))) >= 4


def test_frequency_filter_is_convolution_by_the_inverse_transform():
    rng = np.random.default_rng(0)
    f = rng.normal(size=(16, 16))
    kernel = np.zeros((16, 16))
    kernel[0, 0], kernel[0, 1], kernel[1, 0] = 0.5, 0.25, 0.25
    out = enhance.frequency_filter(f, np.fft.fft2(kernel))
    # multiplying transforms = circular convolution: out[r, c] = .5 f[r, c] + .25 f[r, c-1]
    # + .25 f[r-1, c], i.e. a correlation with the mask below
    mask = np.array([[0, 0.25, 0], [0.25, 0.5, 0], [0, 0, 0]])
    assert np.allclose(out, ndi.correlate(f, mask, mode="wrap"))


def test_density_is_the_log_and_its_default_eps_depends_on_the_range():
    assert np.allclose(enhance.density(np.array([0.0, 254.0])), np.log([1.0, 255.0]))
    assert np.allclose(enhance.density(np.array([0.0, 1.0])), np.log([1e-3, 1.001]))
    f = np.array([2.0, 3.0])
    e, r = np.array([4.0, 0.5]), np.array([0.25, 6.0])
    assert np.allclose(enhance.density(e * r, eps=0), enhance.density(e, 0) + enhance.density(r, 0))


def test_homomorphic_identity_round_trip():
    f = cvlib.data.camera().astype(float)[:64, :64]
    assert np.max(np.abs(enhance.homomorphic(f, 1.0, 1.0) - f)) < 1e-9


def cell_contrast(g, cells, cell=32):
    q = cell // 4
    means = [g[r * cell + q:r * cell + 3 * q, c * cell + q:c * cell + 3 * q].mean() for r, c in cells]
    return abs(means[0] - means[1])


def centre_to_corner(g):
    return cell_contrast(g, [(3, 3), (3, 4)]) / cell_contrast(g, [(0, 0), (0, 1)])


def test_homomorphic_filter_evens_out_the_illumination():
    f = cvlib.data.shaded_checkerboard()["image"]
    before = centre_to_corner(f)
    after = centre_to_corner(enhance.homomorphic(f, 0.25, 1.5, 0.02, eps=0))
    assert before > 3.5 and after < 2.2
    # a fixed eps = 1 on [0, 1] data linearises the log and loses most of the effect
    assert centre_to_corner(enhance.homomorphic(f, 0.25, 1.5, 0.02, eps=1.0)) > 3.0
    # the same filter without the log cannot separate the product
    H = lambda rho: 0.25 + 1.25 * (1 - np.exp(-rho ** 2 / (2 * 0.02 ** 2)))
    linear = enhance.frequency_filter(f, H(enhance.radial_frequency(f.shape)))
    assert centre_to_corner(linear) > after + 0.5


def test_lightness_1d_recovers_reflectance_up_to_a_constant():
    s = cvlib.data.lightness_signal()
    dlogE = np.abs(np.diff(np.log(s["illumination"]))).max()
    dlogr = np.abs(np.diff(np.log(s["reflectance"])))
    assert dlogE < 0.005 and dlogr[dlogr > 0].min() > 0.3
    for tau in (0.005, 0.05, 0.3):
        err = np.log(enhance.lightness_1d(s["f"], tau)) - np.log(s["reflectance"])
        assert np.ptp(err) < 0.02
    err = np.log(enhance.lightness_1d(s["f"], 0.0)) - np.log(s["reflectance"])
    assert np.ptp(err) > 1.0                      # without the threshold the ramp stays
    assert np.isclose(enhance.lightness_1d(s["f"]).max(), 1.0)   # brightest patch = white


def test_lightness_2d_removes_a_smooth_illumination():
    d = cvlib.data.shaded_checkerboard()
    err = lambda tau: np.ptp(np.log(enhance.lightness_2d(d["image"], tau)) - np.log(d["reflectance"]))
    assert err(0.05) < 0.15 and err(0.0) > 10 * err(0.05)


def test_lightness_2d_inverts_the_reflected_laplacian():
    rng = np.random.default_rng(2)
    f = np.exp(rng.normal(size=(12, 15)))
    out = np.log(enhance.lightness_2d(f, tau=0.0))
    assert np.allclose(ndi.laplace(out, mode="reflect"), ndi.laplace(np.log(f), mode="reflect"))


def test_bad_input():
    f = np.ones((8, 8))
    with pytest.raises(ValueError, match="`H` must have shape"):
        enhance.frequency_filter(f, np.ones((4, 4)))
    with pytest.raises(TypeError, match="`shape` must be a pair"):
        enhance.radial_frequency(8)
    with pytest.raises(ValueError, match="`rho0` must be > 0"):
        enhance.high_emphasis(f, rho0=0)
    with pytest.raises(ValueError, match="`kind` must be one of"):
        enhance.emphasis_response(0.1, kind="box")
    with pytest.raises(TypeError, match="`pad`"):
        enhance.high_emphasis(f, pad=1)
    with pytest.raises(ValueError, match="`f` must be non-negative"):
        enhance.density(-f)
    with pytest.raises(ValueError, match="`eps` must be > 0 when `f` has zeros"):
        enhance.density(np.zeros(3), eps=0)
    with pytest.raises(TypeError, match="`gamma_low` must be a number"):
        enhance.homomorphic(f, gamma_low="low")
    with pytest.raises(ValueError, match="`f` must be positive"):
        enhance.lightness_1d(np.zeros(5))
    with pytest.raises(ValueError, match="`f` must be 1-D"):
        enhance.lightness_1d(f)
    with pytest.raises(ValueError, match="`anchor` must be one of"):
        enhance.lightness_2d(f, anchor="min")
    with pytest.raises(ValueError, match="`tau` must be >= 0"):
        enhance.lightness_2d(f, tau=-1)

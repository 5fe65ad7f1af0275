"""Colour measurement (§2.2.5): sensor integration, CMFs, chromaticity, against closed forms."""
import numpy as np
import pytest
from scipy import linalg
from skimage import color as skcolor

from cvlib import color

W = color.WAVELENGTHS


def test_sensor_response_is_linear_and_samples_narrow_sensors():
    rng = np.random.default_rng(0)
    s = color.cone_sensitivities(W)
    f, r1, r2 = rng.uniform(0.5, 1, W.size), rng.uniform(0, 1, W.size), rng.uniform(0, 1, W.size)
    a = color.sensor_response(W, f, 2 * r1 + 3 * r2, s)
    assert np.allclose(a, 2 * color.sensor_response(W, f, r1, s) + 3 * color.sensor_response(W, f, r2, s))
    # a very narrow sensor at 550 nm reads f(550) r(550) times its area
    fine = np.arange(400.0, 700.01, 0.05)
    h = np.exp(-0.5 * ((fine - 550) / 0.3) ** 2)[:, None]
    ff, rr = 1 + 0.001 * (fine - 550), 0.5 + 0.002 * (fine - 550)
    got = color.sensor_response(fine, ff, rr, h)[0]
    assert np.isclose(got, 1 * 0.5 * 0.3 * np.sqrt(2 * np.pi), rtol=1e-4)


def test_sensor_response_on_a_hyperspectral_cube_matches_einsum():
    rng = np.random.default_rng(1)
    cube = rng.uniform(0, 1, (4, 5, W.size))
    s, f = color.cie1931_cmf(W), np.ones(W.size)
    q = np.full(W.size, 1.0)
    q[[0, -1]] = 0.5
    assert np.allclose(color.sensor_response(W, f, cube, s), np.einsum("hwl,lk->hwk", cube * q, s))


def test_metamer_has_the_same_response_but_a_different_spectrum():
    s = color.cone_sensitivities(W)
    base = 0.5 + 0.3 * np.sin(W / 40)
    m = color.metamer(W, base, s, seed=3)
    same = lambda x: color.sensor_response(W, np.ones(W.size), x, s)
    assert np.allclose(same(m), same(base), rtol=1e-10)
    assert np.abs(m - base).max() > 0.1 and m.min() >= 0
    assert np.allclose(linalg.null_space(s.T).shape, (W.size, W.size - 3))


def test_equal_energy_white_and_cmf_peaks():
    c = color.cie1931_cmf(W)
    xyz = np.trapezoid(c, W, axis=0)
    assert np.allclose(color.rgb2chromaticity(xyz)[:2], 1 / 3, atol=0.002)
    wide = np.arange(380.0, 781.0)
    assert abs(wide[np.argmax(color.cie1931_cmf(wide)[:, 1])] - 556) <= 3  # y-bar peaks near 555


def test_chromaticity_invariances():
    rng = np.random.default_rng(2)
    rgb = rng.uniform(0.01, 1, (50, 3))
    ch = color.rgb2chromaticity(rgb)
    assert np.allclose(ch.sum(-1), 1) and np.allclose(color.rgb2chromaticity(7.5 * rgb), ch)
    assert np.isnan(color.rgb2chromaticity([0.0, 0.0, 0.0])).all()


def test_spectral_locus_is_cie_xy_and_primary_weights():
    loc = color.spectral_locus(W)
    c = color.cie1931_cmf(W)
    assert np.allclose(loc, c[:, :2] / c.sum(1, keepdims=True))
    w = color.primary_weights(W)
    for k, lam in enumerate((650, 530, 410)):
        assert np.allclose(w[W == lam][0], np.eye(3)[k], atol=1e-12)
    recon = w @ color.cie1931_cmf([650.0, 530.0, 410.0])
    assert np.allclose(recon, c, atol=1e-12)
    assert (w < -1e-3).any(axis=1).mean() > 0.5  # most spectral colours are not realisable
    # the basis does not matter: the cone basis gives the same weights
    cones = color.cone_sensitivities(W)
    assert np.allclose(color.primary_weights(W, cones), cones @ np.linalg.inv(cones[[250, 130, 10]]))


def test_xyz2srgb_matches_skimage():
    rng = np.random.default_rng(3)
    xyz = rng.uniform(0, 0.9, (100, 3))
    assert np.allclose(color.xyz2srgb(xyz), np.clip(skcolor.xyz2rgb(xyz), 0, 1), atol=2e-4)


def test_chromaticity_diagram_inside_the_locus():
    rgb, inside = color.chromaticity_diagram(120)
    assert rgb.shape == (120, 120, 3) and 0.3 < inside.mean() < 0.6
    assert rgb.min() >= 0 and rgb.max() <= 1 and (rgb[~inside] == 1).all()


@pytest.mark.parametrize("call, match", [
    (lambda: color.cone_sensitivities([500.0, 400.0]), "strictly increasing"),
    (lambda: color.cone_sensitivities(W, peaks=(1, 2)), "`peaks` must be three numbers"),
    (lambda: color.cone_sensitivities(W, widths=(1, 0, 2)), r"`widths\[1\]` must be > 0"),
    (lambda: color.cie1931_cmf("nm"), "`wavelengths` must have a numeric dtype"),
    (lambda: color.sensor_response(W, np.ones(3), np.ones(W.size), np.ones((W.size, 3))), "`illuminant` must have shape"),
    (lambda: color.sensor_response(W, np.ones(W.size), np.ones(5), np.ones((W.size, 3))), "`reflectance` must have"),
    (lambda: color.sensor_response(W, np.ones(W.size), np.ones(W.size), np.ones((5, 3))), "`sensitivities` must have shape"),
    (lambda: color.metamer(W, np.zeros(W.size), np.ones((W.size, 3))), "`spectrum` must be > 0"),
    (lambda: color.metamer(W, np.ones(W.size), np.ones((W.size, 3)), amount=1.0), "`amount` must be in"),
    (lambda: color.rgb2chromaticity([1.0, 2.0]), r"`rgb` must have shape \(..., 3\)"),
    (lambda: color.spectral_locus(W, np.ones((3, 3))), "`cmf` must have shape"),
    (lambda: color.primary_weights(W, primaries_nm=(600, 600, 600)), "not independent"),
    (lambda: color.xyz2srgb(np.ones(4)), r"`xyz` must have shape \(..., 3\)"),
    (lambda: color.chromaticity_diagram(3), "`n` must be >= 10"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

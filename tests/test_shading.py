"""Photometric stereo and shape from shading (§3.5.3-3.5.4) against the ground-truth normals
of rendered surfaces."""
import numpy as np
import pytest

from cvlib.imaging import reflectance as rf
from cvlib import shading
from cvlib.data.shaded_surfaces import (lambert_bumps, lambert_sphere, photometric_sphere,
                                        PHOTOMETRIC_SOURCES)


def _angle(a, b):
    return np.arccos(np.clip((a * b).sum(-1), -1, 1))


# --- photometric stereo -----------------------------------------------------------------------

def test_photometric_stereo_is_exact_on_a_checker_sphere():
    sc = photometric_sphere()
    albedo, normals, valid = shading.photometric_stereo(sc["images"], sc["sources"])
    assert valid.sum() > 7000 and not (valid & ~sc["mask"]).any()
    assert _angle(normals, sc["normals"])[valid].max() < 1e-6
    assert np.abs(albedo - sc["albedo"])[valid].max() < 1e-9
    assert np.isnan(albedo[~valid]).all() and np.isnan(normals[~valid]).all()


def test_photometric_stereo_with_noise_median_error():
    sc = photometric_sphere(noise=0.01, seed=0)
    _, normals, valid = shading.photometric_stereo(sc["images"], sc["sources"])
    valid &= sc["mask"]
    assert np.degrees(np.median(_angle(normals, sc["normals"])[valid])) < 4.0


def test_photometric_stereo_least_squares_with_four_sources_on_bumps():
    sources = np.array([[0, 0, -1], [-0.5, 0, -1], [0, -0.5, -1], [0.4, 0.4, -1.0]])
    images = np.stack([lambert_bumps(source=s, albedo=0.6).image for s in sources])
    truth = lambert_bumps()
    albedo, normals, valid = shading.photometric_stereo(images, sources)
    assert valid.mean() > 0.95
    assert _angle(normals, truth.normals)[valid].max() < 1e-6
    np.testing.assert_allclose(albedo[valid], 0.6, atol=1e-12)


def test_photometric_stereo_masks_shadowed_pixels():
    sc = photometric_sphere(sources=[[0, 0, -1], [-3, 0, -1], [0, -0.4, -1]])
    _, _, valid = shading.photometric_stereo(sc["images"], sc["sources"])
    x = np.arange(128) - 63.5
    assert not valid[64, x > 20].any()        # the far side of the sphere is dark under s2


# --- stereographic coordinates and the reflectance map's derivatives --------------------------

def test_stereographic_round_trip_and_limb():
    rng = np.random.default_rng(0)
    p, q = rng.uniform(-20, 20, 500), rng.uniform(-20, 20, 500)
    f, g = shading.pq_to_stereographic(p, q)
    assert np.all(f ** 2 + g ** 2 < 4)
    p2, q2 = shading.stereographic_to_pq(f, g)
    np.testing.assert_allclose(p2, p, rtol=1e-8)
    np.testing.assert_allclose(q2, q, rtol=1e-8)
    # via the normal: (f, g) = -2 (nx, ny) / (1 - nz)
    n = rf.normal_from_pq(p, q)
    np.testing.assert_allclose(f, -2 * n[:, 0] / (1 - n[:, 2]), atol=1e-12)


@pytest.mark.parametrize("coords", ["pq", "stereographic"])
def test_lambert_R_values_and_derivatives_by_finite_differences(coords):
    ps, qs = 0.3, -0.5
    R, Ra, Rb = shading.lambert_R(ps, qs, coords)
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-1.2, 1.2, 200), rng.uniform(-1.2, 1.2, 200)
    p, q = (a, b) if coords == "pq" else shading.stereographic_to_pq(a, b)
    np.testing.assert_allclose(R(a, b), rf.reflectance_map(p, q, ps, qs), atol=1e-12)
    h = 1e-6
    lit = R(a, b) > 1e-3
    np.testing.assert_allclose(Ra(a, b)[lit], ((R(a + h, b) - R(a - h, b)) / (2 * h))[lit],
                               atol=1e-7)
    np.testing.assert_allclose(Rb(a, b)[lit], ((R(a, b + h) - R(a, b - h)) / (2 * h))[lit],
                               atol=1e-7)
    assert np.all(Ra(a, b)[R(a, b) == 0] == 0)


def test_occluding_contour_normal_on_an_ellipse():
    rr, cc = np.mgrid[0:121, 0:161].astype(float)
    y, x = rr - 60, cc - 80
    a, b = 60.0, 35.0
    mask = (x / a) ** 2 + (y / b) ** 2 < 1
    contour, phi = shading.occluding_contour(mask)
    truth = np.arctan2(y / b ** 2, x / a ** 2)         # outward normal of the ellipse
    err = np.degrees(np.abs(np.angle(np.exp(1j * (phi - truth)))))[contour]
    assert contour.sum() > 200 and np.median(err) < 2 and err.max() < 8
    assert np.isnan(phi[~contour]).all()


# --- shape from shading (Algorithm 3.3) -------------------------------------------------------

@pytest.fixture(scope="module")
def sphere41():
    s = lambert_sphere((41, 41), radius=18, source=(0.3, 0.2))
    ring = s.mask & (s.radius_map >= 0.85 * 18)
    return s, ring


def _run_ring(s, ring, lam, reflectance=None, n_iter=1500):
    reflectance = reflectance or shading.lambert_R(0.3, 0.2)
    p, q, hist = shading.shape_from_shading(s.image, reflectance, ring, np.where(ring, s.p, 0),
                                            np.where(ring, s.q, 0), mask=s.mask, lam=lam,
                                            n_iter=n_iter)
    free = s.mask & ~ring
    return np.hypot(p - s.p, q - s.q)[free].mean(), hist


def test_sfs_converges_on_the_sphere(sphere41):
    err, hist = _run_ring(*sphere41, lam=0.25)
    assert err < 0.2
    assert hist["residual"][-1] < 0.02
    early, _ = _run_ring(*sphere41, lam=0.25, n_iter=20)
    assert err < early


def test_sfs_data_term_matters(sphere41):
    zero = (lambda a, b: 0 * a,) * 3          # smoothing alone: the image is ignored
    err, _ = _run_ring(*sphere41, lam=0.25, reflectance=zero)
    assert err > 0.3


def test_sfs_small_lambda_is_unstable(sphere41):
    err, _ = _run_ring(*sphere41, lam=0.05)
    assert err > 0.4


def test_sfs_from_the_occluding_contour_alone():
    """The corrected boundary condition: theta = pi/2, azimuth = outward contour normal."""
    s = lambert_sphere((64, 64), radius=28, source=(0.3, 0.2))
    contour, phi = shading.occluding_contour(s.mask)
    f0, g0 = np.where(contour, -2 * np.cos(phi), 0), np.where(contour, -2 * np.sin(phi), 0)
    f, g, hist = shading.shape_from_shading(s.image, shading.lambert_R(0.3, 0.2, "stereographic"),
                                            contour, f0, g0, mask=s.mask, lam=0.5, n_iter=3000)
    inner = s.radius_map < 0.8 * 28
    n = rf.normal_from_pq(*shading.stereographic_to_pq(f[inner], g[inner]))
    assert np.degrees(_angle(n, s.normals[inner])).mean() < 6
    assert hist["residual"][-1] < 0.01
    # the printed condition (phi = pi/2 everywhere, i.e. every limb normal pointing down) fails
    f1, g1 = np.where(contour, -2 * np.cos(np.pi / 2), 0), np.where(contour, -2.0, 0)
    f, g, _ = shading.shape_from_shading(s.image, shading.lambert_R(0.3, 0.2, "stereographic"),
                                         contour, f1, g1, mask=s.mask, lam=0.5, n_iter=3000)
    n = rf.normal_from_pq(*shading.stereographic_to_pq(np.clip(f[inner], -1.9, 1.9),
                                                       np.clip(g[inner], -1.9, 1.9)))
    assert np.degrees(_angle(n, s.normals[inner])).mean() > 15


def test_sfs_tol_stops_early(sphere41):
    s, ring = sphere41
    _, _, hist = shading.shape_from_shading(s.image, shading.lambert_R(0.3, 0.2), ring,
                                            np.where(ring, s.p, 0), np.where(ring, s.q, 0),
                                            mask=s.mask, lam=0.25, n_iter=5000, tol=1e-5)
    assert len(hist["change"]) < 5000 and hist["change"][-1] < 1e-5


# --- bad input --------------------------------------------------------------------------------

Z = np.zeros((5, 5))
RQ = shading.lambert_R(0, 0)


@pytest.mark.parametrize("call, exc, match", [
    (lambda: shading.photometric_stereo(np.ones((3, 4)), PHOTOMETRIC_SOURCES), ValueError,
     "`images` must be 3-D"),
    (lambda: shading.photometric_stereo(np.ones((3, 4, 4)), np.ones((3, 2))), ValueError,
     r"\(K, 3\)"),
    (lambda: shading.photometric_stereo(np.ones((3, 4, 4)), np.ones((4, 3))), ValueError,
     "one row per image"),
    (lambda: shading.photometric_stereo(np.ones((2, 4, 4)), np.eye(3)[:2]), ValueError,
     "at least 3"),
    (lambda: shading.photometric_stereo(np.ones((3, 4, 4)), [[1, 0, -1], [0, 1, -1], [1, 1, -2]]),
     ValueError, "linearly independent"),
    (lambda: shading.photometric_stereo(np.ones((3, 4, 4)), [[0, 0, 0], [0, 1, -1], [1, 1, -2]]),
     ValueError, "zero vector"),
    (lambda: shading.photometric_stereo(np.ones((3, 4, 4)), np.eye(3), shadow_eps=-1), ValueError,
     "`shadow_eps`"),
    (lambda: shading.stereographic_to_pq(2.0, 0.0), ValueError, "inside the circle"),
    (lambda: shading.pq_to_stereographic("p", 0), TypeError, "`p`"),
    (lambda: shading.lambert_R(0, 0, coords="polar"), ValueError, "`coords`"),
    (lambda: shading.lambert_R(0, 0, r0=-1), ValueError, "`r0`"),
    (lambda: shading.occluding_contour(np.zeros((5, 5), bool)), ValueError, "at least one"),
    (lambda: shading.occluding_contour(np.ones((5, 5))), TypeError, "`mask`"),
    (lambda: shading.occluding_contour(np.ones((5, 5), bool), sigma=0), ValueError, "`sigma`"),
    (lambda: shading.shape_from_shading(Z, RQ[0], Z > 0, Z, Z), TypeError, "`reflectance`"),
    (lambda: shading.shape_from_shading(Z, RQ, Z > 0, Z, np.zeros((5, 4))), ValueError,
     "same shape"),
    (lambda: shading.shape_from_shading(Z, RQ, Z, Z, Z), TypeError, "`fixed`"),
    (lambda: shading.shape_from_shading(Z, RQ, Z > 0, Z, Z, lam=0), ValueError, "`lam`"),
    (lambda: shading.shape_from_shading(Z, RQ, Z > 0, Z, Z, n_iter=-2), ValueError, "`n_iter`"),
    (lambda: shading.shape_from_shading(Z, RQ, Z == 0, Z, Z), ValueError, "no free pixel"),
    (lambda: shading.shape_from_shading(Z, RQ, Z > 0, Z, Z, tol=0), ValueError, "`tol`"),
    (lambda: lambert_sphere(source=(0, 0, 0)), ValueError, "`source`"),
    (lambda: lambert_sphere(radius=0), ValueError, "`radius`"),
    (lambda: photometric_sphere(sources=np.eye(2)), ValueError, "`sources`"),
    (lambda: photometric_sphere(checker=0), ValueError, "`checker`"),
    (lambda: lambert_bumps(heights=(1.0, 2.0)), ValueError, "`heights`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

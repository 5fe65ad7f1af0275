"""Public self-checks for the Chapter 3 exercises: properties only, never the hidden answers."""
import numpy as np

from . import public_check

# --- Exercises 3.4-3.7 ---


def _unit_rows(a):
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def _hemisphere(n, seed):
    """Random unit normals facing the viewer (n_z < 0)."""
    v = np.random.default_rng(seed).normal(size=(n, 3))
    v[:, 2] = -np.abs(v[:, 2])
    return _unit_rows(v)


@public_check("3.4", hint="solve n . m = I by least squares over the lit pixels; the albedo "
                          "is |m| and the source m / |m|")
def check_light_shape_and_units(ch03):
    """estimate_light returns a unit 3-vector and a positive albedo"""
    n = _hemisphere(300, 11)
    s_true = np.array([0.2, -0.5, -0.84])
    s_true /= np.linalg.norm(s_true)
    I = 0.5 * np.maximum(n @ s_true, 0)
    s, albedo = ch03.estimate_light(n, I)
    s = np.asarray(s, float)
    assert s.shape == (3,), f"the source must have shape (3,), got {s.shape}"
    assert abs(np.linalg.norm(s) - 1) < 1e-9, "the source must be a unit vector"
    assert float(albedo) > 0, "the albedo must be positive"


@public_check("3.4", hint="only pixels above tau obey I = albedo n . s")
def check_light_noise_free_and_scaling(ch03):
    """noise-free data give the source back; doubling the brightness doubles only the albedo"""
    n = _hemisphere(400, 12)
    s_true = np.array([-0.3, 0.1, -0.95])
    s_true /= np.linalg.norm(s_true)
    I = 0.7 * np.maximum(n @ s_true, 0)
    s1, a1 = ch03.estimate_light(n, I)
    s2, a2 = ch03.estimate_light(n, 2 * I)
    assert np.allclose(s1, s_true, atol=1e-6), "noise-free data: the source is not recovered"
    assert np.allclose(s1, s2, atol=1e-9), "scaling the image must not move the source"
    assert abs(float(a2) / float(a1) - 2) < 1e-6, "scaling the image must scale the albedo"


@public_check("3.4", hint="evaluate albedo * max(n(p, q) . s, 0) with n = (-p, -q, -1)/norm")
def check_calibrated_map_peak(ch03):
    """the calibrated reflectance map is brightest facing the source and 0 behind it"""
    n = _hemisphere(400, 13)
    I = 0.9 * np.maximum(n @ np.array([0.0, 0.0, -1.0]), 0)
    R = np.asarray(ch03.calibrated_reflectance_map(n, I, np.array([0.0, 5.0]),
                                                   np.array([0.0, 0.0])), float)
    assert R.shape == (2,), f"R must have the shape of p, got {R.shape}"
    assert abs(R[0] - 0.9) < 1e-6, "a surface facing a frontal source must have R = albedo"
    assert R[1] < R[0], "a steep surface must be darker under a frontal source"


@public_check("3.5", hint="a coarse pixel is two fine pixels, so the flow doubles")
def check_upsample_constant(ch03):
    """flow_upsample doubles a constant flow and has the requested shape"""
    u2, v2 = ch03.flow_upsample(np.ones((5, 4)), np.zeros((5, 4)), (10, 8))
    u2, v2 = np.asarray(u2, float), np.asarray(v2, float)
    assert u2.shape == (10, 8) and v2.shape == (10, 8), f"wrong shape {u2.shape}"
    assert np.allclose(u2, 2.0) and np.allclose(v2, 0.0), "a constant flow must double"


@public_check("3.5", hint="start at the coarsest level; at each finer level upsample, warp, "
                          "estimate the residual flow and add it")
def check_pyramid_shape_and_zero_motion(ch03):
    """horn_schunck_pyramid returns (H, W) flows, zero for two identical frames"""
    f = np.random.default_rng(14).random((32, 32))
    u, v = ch03.horn_schunck_pyramid(f, f, levels=2, n_iter=10)
    u, v = np.asarray(u, float), np.asarray(v, float)
    assert u.shape == (32, 32) and v.shape == (32, 32), f"flow shape {u.shape}, want (32, 32)"
    assert np.abs(u).max() < 1e-9 and np.abs(v).max() < 1e-9, "no motion must give zero flow"


@public_check("3.6", hint="F = F0 + (1 - F0)(1 - cos i)^5")
def check_fresnel_limits(ch03):
    """F equals F0 at normal incidence, 1 at grazing incidence, and lies in between"""
    F = np.asarray(ch03.fresnel_weight(np.array([1.0, 0.5, 0.0]), F0=0.1), float)
    assert abs(F[0] - 0.1) < 1e-12 and abs(F[2] - 1) < 1e-12, "wrong values at the ends"
    assert 0.1 < F[1] < 1, "F must lie between F0 and 1"


@public_check("3.6", hint="clip C at 0 before raising it to the power n")
def check_grazing_range(ch03):
    """grazing_reflectance stays in [0, 1] and is never NaN"""
    n = _hemisphere(50, 16)
    s, w = _hemisphere(50, 17), _hemisphere(50, 18)        # real geometries, some back-lit
    ci, ce, cg = (n * s).sum(1), (n * w).sum(1), (s * w).sum(1)
    L = np.asarray(ch03.grazing_reflectance(ci, ce, cg, F0=0.2, n=3), float)
    assert np.all(np.isfinite(L)), "NaN in the radiance"
    assert L.min() >= 0 and L.max() <= 1 + 1e-12, "radiance outside [0, 1]"


@public_check("3.7", hint="sum (I - R)^2 over [2:-2, 2:-2] plus lam times the smoothness sums")
def check_energy_zero_for_a_consistent_flat_field(ch03):
    """a constant field whose shading equals the image has zero energy"""
    p, q = np.full((9, 9), 0.2), np.full((9, 9), -0.1)
    R = ch03.lambert_map(p, q, 0.3, 0.2)[0]
    for smooth in ("gradient", "laplacian"):
        e = float(ch03.sfs_total_energy(p, q, R, 0.7, 0.3, 0.2, smooth=smooth))
        assert abs(e) < 1e-12, f"{smooth}: energy {e:.3g} instead of 0"


@public_check("3.7", hint="the frame is fixed: its derivative is 0 and the update leaves it")
def check_frame_is_fixed(ch03):
    """the gradient is 0 on the 2-pixel frame and the update does not change it"""
    rng = np.random.default_rng(15)
    p, q, I = rng.uniform(-0.3, 0.3, (10, 10)), rng.uniform(-0.3, 0.3, (10, 10)), \
        rng.uniform(0.7, 1.0, (10, 10))
    frame = np.ones((10, 10), bool)
    frame[2:-2, 2:-2] = False
    for smooth in ("gradient", "laplacian"):
        gp, gq = ch03.sfs_energy_grad(p, q, I, 0.5, 0.3, 0.2, smooth=smooth)
        assert np.all(np.asarray(gp)[frame] == 0) and np.all(np.asarray(gq)[frame] == 0), \
            f"{smooth}: the gradient is not 0 on the frame"
        pn, qn = ch03.sfs_total_update(p, q, I, 0.5, 0.3, 0.2, smooth=smooth)
        assert np.array_equal(np.asarray(pn)[frame], p[frame]), \
            f"{smooth}: the update changed the fixed frame"


@public_check("3.7", hint="at a minimum the gradient is zero, so the update must not move it")
def check_consistent_field_is_a_fixed_point(ch03):
    """a constant field that explains the image is left unchanged by the update"""
    p, q = np.full((9, 9), -0.25), np.full((9, 9), 0.15)
    R = ch03.lambert_map(p, q, 0.3, 0.2)[0]
    for smooth in ("gradient", "laplacian"):
        pn, qn = ch03.sfs_total_update(p, q, R, 0.4, 0.3, 0.2, smooth=smooth)
        assert np.allclose(pn, p, atol=1e-12) and np.allclose(qn, q, atol=1e-12), \
            f"{smooth}: a solution of the problem is not a fixed point of your update"

"""Public self-checks for the Chapter 3 exercises: properties only, never the hidden answers."""
import numpy as np

from . import public_check
from ._diagnose import assert_close

# --- Exercises 3.1-3.3 ---


@public_check("3.1", hint="each column of the 3 x 3 window is h times the fraction of its pixels "
                          "right of the edge; Delta_x weighs the right column by 1+2+1 and the "
                          "left by -(1+2+1)")
def check_step_response_symmetry_and_scaling(ch03):
    """sobel_step_response is even in d, proportional to h and zero far from the edge"""
    d = np.array([0.13, 0.61, 1.22, 3.0])
    r = np.asarray(ch03.sobel_step_response(d, 1.0), float)
    assert r.shape == d.shape, f"for an array of offsets of shape {d.shape} return the same " \
                               f"shape, got {r.shape}"
    assert np.allclose(np.asarray(ch03.sobel_step_response(-d, 1.0), float), r), \
        "moving the edge left by d or right by d must give the same response"
    assert np.allclose(np.asarray(ch03.sobel_step_response(d, 3.0), float), 3 * r), \
        "the response must be proportional to the step height h"
    assert abs(r[-1]) < 1e-12, "an edge 3 pixels away does not touch the window: response 0"


@public_check("3.1", hint="render the window from sub-pixel samples, then correlate it with "
                          "SOBEL_X at the centre")
def check_numeric_agrees_with_closed_form(ch03):
    """sobel_step_response_numeric agrees with sobel_step_response"""
    d = np.random.default_rng(1).uniform(-2, 2, 7)
    exact = np.asarray(ch03.sobel_step_response(d, 1.0), float)
    num = np.asarray(ch03.sobel_step_response_numeric(d, 1.0, 32), float)
    assert num.shape == d.shape, f"expected shape {d.shape}, got {num.shape}"
    assert np.max(np.abs(num - exact)) <= 4 / 32, \
        "with 32 samples per pixel the two versions should agree to 4h/32"


@public_check("3.1", hint="with point sampling a pixel is h, h/2 or 0 depending on where its "
                          "centre lies")
def check_point_variant_is_even(ch03):
    """sobel_step_response_point is even in d and zero far away"""
    d = np.array([0.3, 1.4, 2.5])
    r = np.asarray(ch03.sobel_step_response_point(d, 1.0), float)
    assert np.allclose(np.asarray(ch03.sobel_step_response_point(-d, 1.0), float), r), \
        "the response must not depend on the side the edge is moved to"
    assert abs(r[-1]) < 1e-12, "an edge 2.5 pixels away gives response 0"


@public_check("3.2", hint="offsets run from -size//2 to size//2 along each axis; g1 = x / r and "
                          "the centre is 0")
def check_kernel_structure(ch03):
    """zh_kernel has the right shape, a zero centre and is odd in x"""
    k = np.asarray(ch03.zh_kernel(5), float)
    assert k.shape == (5, 5, 5), f"zh_kernel(5) must have shape (5, 5, 5), got {k.shape}"
    assert k[2, 2, 2] == 0, "the centre voxel (r = 0) must be 0"
    assert np.allclose(k[::-1], -k), "g1 = x / r must change sign when x does"
    assert np.all(np.abs(k) <= 1 + 1e-12), "|x / r| can never exceed 1"


@public_check("3.2", hint="project the volume on g1, g2, g3; g2 and g3 are g1 with axes "
                          "exchanged")
def check_normal_direction(ch03):
    """zh_normal points toward increasing values"""
    for axis in range(3):
        vol = np.zeros((3, 3, 3))
        idx = [slice(None)] * 3
        idx[axis] = 2
        vol[tuple(idx)] = 1.0
        n = np.asarray(ch03.zh_normal(vol), float)
        assert n.shape == (3,), f"zh_normal must return 3 numbers, got shape {n.shape}"
        others = [i for i in range(3) if i != axis]
        assert n[axis] > 0 and np.allclose(n[others], 0), \
            f"a step rising along axis {axis} must give a normal along +axis {axis}"


@public_check("3.3", hint="the neighbour closest to direction theta, and the two 45 degrees "
                          "either side; behind is the same around theta + pi")
def check_end_neighbours(ch03):
    """end_neighbours gives three 8-neighbours ahead and their mirror images behind"""
    for theta in (0.3, 1.9, -2.4):
        ahead, behind = (np.asarray(x) for x in ch03.end_neighbours(theta))
        assert ahead.shape == (3, 2) and behind.shape == (3, 2), \
            "return two (3, 2) arrays of (drow, dcol)"
        assert np.all(np.abs(ahead) <= 1) and not np.any(np.all(ahead == 0, axis=1)), \
            "the offsets must be 8-neighbours (not the pixel itself)"
        assert {tuple(p) for p in -ahead} == {tuple(p) for p in behind}, \
            "the neighbours behind must be those ahead, reflected through the pixel"


@public_check("3.3", hint="a pixel with no compatible neighbours is type 0 at both ends, so "
                          "Table 3.1 decrements it")
def check_relaxation_basics(ch03):
    """relax_gradient_edges keeps confidences in [0, 1] and weakens an isolated pixel"""
    mag = np.zeros((7, 7))
    mag[3, 3] = 1.0
    C = np.asarray(ch03.relax_gradient_edges(mag, np.zeros((7, 7)), 0.2, 0.1, 1), float)
    assert C.shape == (7, 7), f"return one confidence per pixel, got shape {C.shape}"
    assert C.min() >= 0 and C.max() <= 1, "confidences must stay within [0, 1]"
    assert C[3, 3] < 1.0, "an isolated edge pixel must lose confidence"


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
    assert abs(F[0] - 0.1) < 1e-6 and abs(F[2] - 1) < 1e-6, "wrong values at the ends"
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


# --- exact values at inputs of the checks' own (never the hidden tests') ----------------------


@public_check("3.6", hint="the weight depends on the angle of incidence: F(i) = F0 + (1 - F0) "
                          "(1 - cos i)^5, not a constant")
def check_weight_and_mixture_values(ch03):
    """F(i) and the mixed reflectance at a few geometries, from the formulas in the docstring"""
    ci = np.array([0.9, 0.6, 0.3, 0.1])
    ce = np.array([0.8, 0.7, 0.5, 0.2])
    cg = np.array([0.5, 0.4, -0.2, 0.1])
    F = 0.15 + 0.85 * (1 - ci) ** 5
    assert_close(ch03.fresnel_weight(ci, F0=0.15), F, "fresnel_weight at four angles, F0=0.15")
    C = np.maximum(2 * ci * ce - cg, 0)
    assert_close(ch03.grazing_reflectance(ci, ce, cg, F0=0.15, n=4), F * C ** 4 + (1 - F) * ci,
                 "grazing_reflectance at four geometries, F0=0.15, n=4")


@public_check("3.7", hint="the neighbour combination must reproduce a linear field: its "
                          "weights sum to 1 and are symmetric")
def check_update_keeps_a_linear_field_when_smoothness_dominates(ch03):
    """with a huge lam the update leaves a linear field p = a x + b y + c unchanged"""
    r, c = np.mgrid[0:10, 0:11].astype(float)
    p, q = 0.03 * r - 0.02 * c + 0.1, -0.01 * r + 0.04 * c - 0.2
    I = np.full(p.shape, 0.9)
    for smooth in ("gradient", "laplacian"):
        pn, qn = ch03.sfs_total_update(p, q, I, 1e12, 0.3, 0.2, smooth=smooth)
        assert_close(pn, p, f"{smooth}: p of a linear field after one update (lam = 1e12)",
                     rtol=1e-9, scale=1.0)
        assert_close(qn, q, f"{smooth}: q of a linear field after one update (lam = 1e12)",
                     rtol=1e-9, scale=1.0)


@public_check("3.2", hint="K[x, y, z] = x / r at offsets -size//2 .. size//2; 0 at the centre")
def check_zh_kernel_corner(ch03):
    """zh_kernel(7) at a corner and on the axis"""
    k = np.asarray(ch03.zh_kernel(7), float)
    assert k.shape == (7, 7, 7), f"expected shape (7, 7, 7), got {k.shape}"
    assert_close([k[6, 6, 6], k[6, 3, 3], k[0, 3, 3], k[3, 3, 3]],
                 [1 / np.sqrt(3), 1.0, -1.0, 0.0], "zh_kernel(7) at a corner, on the x axis "
                 "and at the centre", rtol=1e-9, scale=1.0)


# --- properties the first checks left open (found with a corpus of class-style wrong answers) --


@public_check("3.1", hint="an edge within half a pixel of the centre leaves the left column "
                          "dark and the right one bright: Delta_x = 4h; beyond, one column is "
                          "partly covered")
def check_step_response_values(ch03):
    """sobel_step_response at a few offsets, from the pixels' covered fractions"""
    d = np.array([0.0, 0.3, 0.75, 1.2, -0.9])
    # right column x = +1 covers clip(1.5 - d, 0, 1) of h, left column x = -1 clip(-0.5 - d)
    exact = 4 * 2.0 * (np.clip(1.5 - d, 0, 1) - np.clip(-0.5 - d, 0, 1))
    assert_close(ch03.sobel_step_response(d, 2.0), exact, "sobel_step_response at five "
                 "offsets, h = 2", rtol=1e-9, scale=1.0)
    num = np.asarray(ch03.sobel_step_response_numeric(d, 2.0, 32), float)
    assert_close(num, exact, "sobel_step_response_numeric at the same offsets, h = 2, "
                 "32 samples per pixel", rtol=0, atol=8 * 2.0 / 32)


@public_check("3.2", hint="a = sum g1 f, b = sum g2 f, c = sum g3 f: the projections on the "
                          "three basis functions, pointing toward increasing f")
def check_normal_values(ch03):
    """zh_normal of a random 5 x 5 x 5 volume is its projection on x/r, y/r and z/r"""
    f = np.random.default_rng(21).random((5, 5, 5))
    x, y, z = np.meshgrid(*[np.arange(-2.0, 3.0)] * 3, indexing="ij")
    r = np.linalg.norm(np.stack([x, y, z]), axis=0)
    r[2, 2, 2] = 1.0                                # x = y = z = 0 there: g = 0 whatever r
    exact = [np.sum(x / r * f), np.sum(y / r * f), np.sum(z / r * f)]
    assert_close(ch03.zh_normal(f), exact, "zh_normal of a random 5 x 5 x 5 volume",
                 rtol=1e-9, scale=1.0)


@public_check("3.3", hint="direction theta from a pixel points to (drow, dcol) = (sin theta, "
                          "cos theta), rounded: row first, and +row is down")
def check_end_neighbours_central(ch03):
    """the central neighbour ahead points along theta, the one behind against it"""
    thetas = np.arange(8) * np.pi / 4 + 0.1
    want = np.column_stack([np.rint(np.sin(thetas)), np.rint(np.cos(thetas))])
    ahead = np.array([np.asarray(ch03.end_neighbours(t)[0])[0] for t in thetas])
    behind = np.array([np.asarray(ch03.end_neighbours(t)[1])[0] for t in thetas])
    assert_close(ahead, want, "the central neighbour ahead, for eight directions theta",
                 rtol=0, atol=1e-9)
    assert_close(behind, -want, "the central neighbour behind, for eight directions theta",
                 rtol=0, atol=1e-9)


@public_check("3.3", hint="repeat the update exactly n_iter times: with n_iter = 0 nothing is "
                          "updated")
def check_relaxation_iterations(ch03):
    """with n_iter = 0 the confidences are the normalised magnitudes"""
    rng = np.random.default_rng(22)
    mag, theta = rng.random((6, 7)), rng.uniform(-np.pi, np.pi, (6, 7))
    assert_close(ch03.relax_gradient_edges(mag, theta, 0.2, 0.1, 0), mag / mag.max(),
                 "relax_gradient_edges with n_iter = 0", rtol=1e-12, scale=1.0)


@public_check("3.4", hint="the least-squares m = albedo * s: the albedo is its length, not the "
                          "brightest pixel (which is albedo * cos of its angle)")
def check_albedo_value(ch03):
    """noise-free data give the albedo back"""
    n = _hemisphere(400, 23)
    s = np.array([0.5, -0.2, -0.84])
    s /= np.linalg.norm(s)
    _, albedo = ch03.estimate_light(n, 0.55 * np.maximum(n @ s, 0))
    assert_close(float(albedo), 0.55, "the albedo of noise-free data made with albedo 0.55",
                 rtol=1e-6)


@public_check("3.4", hint="a surface facing away from the source gets no light: R = albedo * "
                          "max(n . s, 0), never negative")
def check_calibrated_map_is_not_negative(ch03):
    """the calibrated reflectance map is 0, not negative, where the surface faces away"""
    n = _hemisphere(400, 24)
    s = np.array([0.6, 0.0, -0.8])
    R = np.asarray(ch03.calibrated_reflectance_map(n, 0.8 * np.maximum(n @ s, 0),
                                                   np.array([10.0, -10.0]), np.zeros(2)), float)
    assert R.min() >= 0, "R is negative for a surface turned away from the source"


@public_check("3.5", hint="fine pixel r sits at coarse coordinate (r + 0.5) / 2 - 0.5; "
                          "interpolate there and double")
def check_upsample_ramp(ch03):
    """flow_upsample of a ramp and of a constant flow, inside the image"""
    u = np.tile(np.arange(6.0), (5, 1))                    # u = column index
    u2, v2 = ch03.flow_upsample(u, np.full((5, 6), 0.5), (10, 12))
    cols = np.arange(12.0)
    exact = np.tile(2 * ((cols + 0.5) / 2 - 0.5), (10, 1))
    inner = (slice(1, -1), slice(1, -1))
    assert_close(np.asarray(u2, float)[inner], exact[inner], "flow_upsample of u = column "
                 "index, away from the border", rtol=1e-9, scale=1.0)
    assert_close(np.asarray(v2, float), np.ones((10, 12)), "flow_upsample of v = 0.5 "
                 "everywhere", rtol=1e-9)


@public_check("3.5", hint="u is along the columns (x), v along the rows (y); warp the second "
                          "frame toward the first by the flow so far: f1(row + v, col + u)")
def check_pyramid_recovers_a_shift(ch03):
    """horn_schunck_pyramid finds the direction of a small shift of a smooth texture"""
    from scipy import ndimage as ndi
    f0 = ndi.gaussian_filter(np.random.default_rng(25).random((40, 40)), 2.0)
    f0 = (f0 - f0.min()) / np.ptp(f0)
    f1 = ndi.shift(f0, (-0.6, 0.9), order=3, mode="nearest")  # moves 0.9 right, 0.6 up
    u, v = ch03.horn_schunck_pyramid(f0, f1, levels=2, lam=0.1, n_iter=60)
    inner = (slice(8, -8), slice(8, -8))
    mu, mv = float(np.mean(np.asarray(u)[inner])), float(np.mean(np.asarray(v)[inner]))
    assert 0.5 < mu < 1.3 and -1.0 < mv < -0.2, ("a texture moved 0.9 px right (+col) and "
                                                 "0.6 px up (-row) gives a mean flow "
                                                 f"u = {mu:.2f}, v = {mv:.2f}")


def _sfs_field(seed):
    rng = np.random.default_rng(seed)
    p, q = rng.uniform(-0.3, 0.3, (9, 10)), rng.uniform(-0.3, 0.3, (9, 10))
    return p, q, rng.uniform(0.7, 1.0, (9, 10))


@public_check("3.7", hint="data = sum of (I - R)^2 over [2:-2, 2:-2]; gradient smoothness = "
                          "lam times the sum of the squared differences of p and q along both "
                          "axes")
def check_energy_value(ch03):
    """sfs_total_energy of a random field, from its definition"""
    p, q, I = _sfs_field(26)
    R = ch03.lambert_map(p, q, 0.3, 0.2)[0]
    data = np.sum(((I - R) ** 2)[2:-2, 2:-2])
    smooth = sum(np.sum(np.diff(a, axis=ax) ** 2) for a in (p, q) for ax in (0, 1))
    assert_close(float(ch03.sfs_total_energy(p, q, I, 0.6, 0.3, 0.2)), data + 0.6 * smooth,
                 "sfs_total_energy of a random 9 x 10 field, lam = 0.6", rtol=1e-9)


@public_check("3.7", hint="the derivative of your energy: compare with (E(p + h) - E(p - h)) "
                          "/ 2h; the update sets it to 0, p = p - grad / (8 lam) (gradient "
                          "smoothness) or p - grad / (40 lam) (Laplacian)")
def check_gradient_and_update_agree(ch03):
    """sfs_energy_grad is the derivative of sfs_total_energy, and the update zeroes it"""
    p, q, I = _sfs_field(27)
    lam, h = 0.6, 1e-6
    for smooth, k in (("gradient", 8.0), ("laplacian", 40.0)):
        gp, gq = (np.asarray(g, float) for g in ch03.sfs_energy_grad(p, q, I, lam, 0.3, 0.2,
                                                                     smooth=smooth))
        numeric = []
        for r, c in ((3, 4), (5, 6), (4, 2)):
            up, down = p.copy(), p.copy()
            up[r, c] += h
            down[r, c] -= h
            e_up = float(ch03.sfs_total_energy(up, q, I, lam, 0.3, 0.2, smooth=smooth))
            e_down = float(ch03.sfs_total_energy(down, q, I, lam, 0.3, 0.2, smooth=smooth))
            numeric.append((e_up - e_down) / (2 * h))
        assert_close([gp[3, 4], gp[5, 6], gp[4, 2]], numeric, f"{smooth}: dE/dp at three "
                     "pixels against a difference quotient of your energy", rtol=1e-5)
        pn, qn = ch03.sfs_total_update(p, q, I, lam, 0.3, 0.2, smooth=smooth)
        inner = (slice(2, -2), slice(2, -2))
        assert_close(np.asarray(pn, float)[inner], (p - gp / (k * lam))[inner],
                     f"{smooth}: the update of p against p - grad / ({k:g} lam)", rtol=1e-9,
                     scale=1.0)

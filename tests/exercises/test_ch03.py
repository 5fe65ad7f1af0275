"""Hidden tests of the Chapter 3 exercises (graded against ``impl.ch03``)."""
import numpy as np
import pytest

# --- Exercises 3.1-3.3 ---
from _expect import array, close, reference, is_seq, fail

import cvlib
from cvlib.data.step_edges import step_edge, step_volume


def _sobel_x_centre(window):
    """Unnormalised Sobel Delta_x at the centre of a 3 x 3 window (cvlib, independent)."""
    return float(cvlib.edges.sobel(window)[0][1, 1])


def _area_sampled_reference(d, h):
    """Sobel on an exactly area-sampled vertical step (bright on the right) at offset d."""
    return np.array(_area_sampled_values(tuple(float(x) for x in np.ravel(d)), float(h)))


@reference
def _area_sampled_values(offsets, h):
    return tuple(_sobel_x_centre(step_edge((3, 3), 0.0, x, h)) for x in offsets)


def _point_sampled_reference(d, h):
    cols = np.arange(3) - 1.0
    out = []
    for x in np.ravel(d):
        row = np.where(cols > x, h, np.where(cols == x, h / 2, 0.0))
        out.append(_sobel_x_centre(np.tile(row, (3, 1))))
    return np.array(out)


@pytest.mark.points(1)
def test_ex3_1_step_response_at_zero_offset(impl):
    for h in (1.0, 2.5):
        close(impl.ch03.sobel_step_response(0.0, h), _sobel_x_centre(step_edge((3, 3), 0.0, 0.0, h)),
              f"sobel_step_response(0, h={h})", atol=1e-9)


@pytest.mark.points(3)
def test_ex3_1_step_response_closed_form(impl):
    d = np.linspace(-2, 2, 81)
    for h in (1.0, 2.5):
        got = array(impl.ch03.sobel_step_response(d, h), f"sobel_step_response on 81 offsets, h={h}",
                    shape=d.shape)
        close(got, _area_sampled_reference(d, h), f"sobel_step_response on 81 offsets in [-2, 2], "
              f"h={h}", rtol=0, atol=1e-9)


@pytest.mark.points(1)
def test_ex3_1_step_response_keeps_the_shape(impl):
    d = np.array([[-1.2, -0.3, 0.0, 0.7], [1.4, 1.5, 1.9, -0.5], [0.25, -0.75, 1.0, -1.0]])
    got = array(impl.ch03.sobel_step_response(d, 1.5), "sobel_step_response on a 3 x 4 array",
                shape=d.shape)
    close(got, _area_sampled_reference(d, 1.5).reshape(d.shape), "sobel_step_response on a 3 x 4 "
          "array", rtol=0, atol=1e-9)


@pytest.mark.points(2)
def test_ex3_1_numeric_matches_the_closed_form(impl):
    d = np.linspace(-2, 2, 41)
    for h, s in ((1.0, 64), (2.5, 64), (1.0, 8)):
        got = array(impl.ch03.sobel_step_response_numeric(d, h, s),
                    f"sobel_step_response_numeric(h={h}, supersample={s})", shape=d.shape)
        close(got, _area_sampled_reference(d, h), f"sobel_step_response_numeric with h={h}, "
              f"supersample={s}", rtol=0, atol=4 * h / s)


@pytest.mark.points(2)
def test_ex3_1_point_sampled_variant(impl):
    d = np.array([0.0, 0.5, -0.99, 0.99, 1.0, -1.0, 1.01, 1.7, -2.0])
    for h in (1.0, 3.0):
        got = array(impl.ch03.sobel_step_response_point(d, h),
                    f"sobel_step_response_point(h={h})", shape=d.shape)
        close(got, _point_sampled_reference(d, h), f"sobel_step_response_point at nine offsets, "
              f"h={h}", rtol=0, atol=1e-9)


@pytest.mark.points(1)
def test_ex3_2_kernel_shape_and_centre(impl):
    k = array(impl.ch03.zh_kernel(5), "zh_kernel(5)", shape=(5, 5, 5))
    close(k[2, 2, 2], 0.0, "zh_kernel(5) at the centre", atol=1e-12)


@pytest.mark.points(2)
def test_ex3_2_kernel_values(impl):
    k = array(impl.ch03.zh_kernel(5), "zh_kernel(5)", shape=(5, 5, 5))
    for idx in [(4, 2, 2), (4, 3, 2), (3, 4, 4), (4, 4, 4), (0, 1, 3), (3, 2, 0)]:
        o = np.array(idx) - 2.0
        close(k[idx], o[0] / np.linalg.norm(o), f"zh_kernel(5) at index {idx}", rtol=0, atol=1e-12)
    for size in (7, 9):
        k = array(impl.ch03.zh_kernel(size), f"zh_kernel({size})", shape=(size,) * 3)
        o = np.indices((size,) * 3) - size // 2.0
        r = np.sqrt((o ** 2).sum(axis=0))
        expected = np.divide(o[0], r, out=np.zeros_like(r), where=r > 0)
        close(k, expected, f"zh_kernel({size})", rtol=1e-12, scale=1.0)


@pytest.mark.points(1)
def test_ex3_2_kernel_symmetries(impl):
    k = array(impl.ch03.zh_kernel(5), "zh_kernel(5)", shape=(5, 5, 5))
    close(k[::-1], -k, "zh_kernel(5) reflected in x (it must change sign)", rtol=0, atol=1e-12)
    close(k[:, ::-1], k, "zh_kernel(5) reflected in y", rtol=0, atol=1e-12)
    close(np.transpose(k, (0, 2, 1)), k, "zh_kernel(5) with y and z exchanged", rtol=0, atol=1e-12)
    close(k.sum(), 0.0, "the sum of zh_kernel(5)", rtol=0, atol=1e-12)


@pytest.mark.points(1)
def test_ex3_2_size_3_is_fig_3_17(impl):
    k = array(impl.ch03.zh_kernel(3), "zh_kernel(3)", shape=(3, 3, 3))
    close(k, cvlib.edges.zucker_hummel_kernels(3)[0], "zh_kernel(3)", rtol=0, atol=1e-12)


@pytest.mark.points(1)
def test_ex3_2_normal_of_a_unit_step(impl):
    vol = np.zeros((3, 3, 3))
    vol[2] = 1.0
    n = array(impl.ch03.zh_normal(vol), "zh_normal of a unit step", shape=(3,))
    close(n, cvlib.edges.surface_normals(np.pad(vol, 1, mode="edge"))[:, 2, 2, 2],
          "zh_normal of the 3 x 3 x 3 unit step f = [x > 0]", rtol=0, atol=1e-9)


@pytest.mark.points(2)
def test_ex3_2_normal_of_any_volume(impl):
    """zh_normal is the three projections of Eq. 3.32 (correlation form) on any volume."""
    rng = np.random.default_rng(32)
    for size in (3, 5, 7):
        f = rng.normal(size=(size,) * 3)
        o = np.indices((size,) * 3) - size // 2.0
        r = np.sqrt((o ** 2).sum(axis=0))
        r[(size // 2,) * 3] = np.inf
        expected = np.array([np.sum(o[k] / r * f) for k in range(3)])
        n = array(impl.ch03.zh_normal(f.copy()), f"zh_normal of a random {size}^3 volume",
                  shape=(3,))
        close(n, expected, f"zh_normal of a random {size}^3 volume", rtol=1e-9,
              scale=np.abs(f).sum())


@reference
def _planar_steps():
    """20 random unit normals per size (3 and 5) with their supersampled steps: the scenes do
    not depend on the submission, so they are built once per grading process."""
    rng = np.random.default_rng(7)
    out = []
    for size in (3, 5):
        steps = []
        for trial in range(20):
            normal = rng.normal(size=3)
            normal /= np.linalg.norm(normal)
            steps.append((normal, step_volume(normal, size=size, supersample=12)))
        out.append((size, tuple(steps)))
    return tuple(out)


@pytest.mark.points(2)
def test_ex3_2_normals_of_planar_steps(impl):
    for size, steps in _planar_steps():
        worst = 0.0
        for normal, volume in steps:
            n = array(impl.ch03.zh_normal(volume.copy()),
                      f"zh_normal on a {size}^3 planar step", shape=(3,))
            if not np.linalg.norm(n) > 0:
                fail(f"zh_normal returned a zero vector on a {size}^3 planar step")
            worst = max(worst, np.degrees(np.arccos(np.clip(n @ normal / np.linalg.norm(n), -1, 1))))
        if worst >= 7.0:
            fail(f"zh_normal on 20 random planar steps ({size}^3): the angle to the true "
                        f"normal reached {worst:.1f} degrees (must stay below 7)")


def _offsets(result, case):
    if not is_seq(result) or len(result) != 2:
        fail(f"{case}: end_neighbours must return (ahead, behind)")
    return [array(r, f"{case}, {name}", shape=(3, 2)) for r, name in zip(result, ("ahead", "behind"))]


@pytest.mark.points(1)
def test_ex3_3_end_neighbours_horizontal(impl):
    ahead, behind = _offsets(impl.ch03.end_neighbours(0.0), "end_neighbours(0)")
    # compared as (drow, dcol) vectors, so that (dcol, drow) or ahead for behind is diagnosed
    close(ahead[0], [0, 1], "end_neighbours(0): the central neighbour ahead", rtol=0, atol=1e-9)
    close(behind[0], [0, -1], "end_neighbours(0): the central neighbour behind", rtol=0,
          atol=1e-9)
    if {tuple(p) for p in ahead} != {(0, 1), (-1, 1), (1, 1)} or \
            {tuple(p) for p in behind} != {(0, -1), (-1, -1), (1, -1)}:
        fail("end_neighbours(0): the three neighbours at an end are wrong")


@pytest.mark.points(1)
def test_ex3_3_end_neighbours_diagonal_and_vertical(impl):
    ahead, behind = _offsets(impl.ch03.end_neighbours(np.pi / 4), "end_neighbours(pi/4)")
    if tuple(ahead[0]) != (1, 1) or {tuple(p) for p in ahead} != {(1, 1), (0, 1), (1, 0)}:
        fail("end_neighbours(pi/4) (down-right on screen): the neighbours ahead are wrong")
    if {tuple(p) for p in behind} != {(-1, -1), (0, -1), (-1, 0)}:
        fail("end_neighbours(pi/4): the neighbours behind are wrong")
    ahead, behind = _offsets(impl.ch03.end_neighbours(-np.pi / 2), "end_neighbours(-pi/2)")
    if tuple(ahead[0]) != (-1, 0) or tuple(behind[0]) != (1, 0):
        fail("end_neighbours(-pi/2) (up on screen): the central neighbours are wrong")


def _line_scene():
    mag = np.zeros((11, 16))
    theta = np.zeros((11, 16))
    mag[5] = 1.0
    return mag, theta


@pytest.mark.points(2)
def test_ex3_3_gap_in_a_line_fills(impl):
    mag, theta = _line_scene()
    mag[5, 7:9] = 0.15
    C = array(impl.ch03.relax_gradient_edges(mag, theta, 0.2, 0.1, 5),
              "relax_gradient_edges on a line with a two-pixel gap", shape=mag.shape)
    if not (C[5, 7] >= 0.9 and C[5, 8] >= 0.9):
        fail("relax_gradient_edges: a two-pixel weak gap in a strong straight line was "
                    "not filled in after 5 iterations")
    if not np.all(C[5, :7] >= 0.99):
        fail("relax_gradient_edges: the strong line itself lost confidence")


@pytest.mark.points(1)
def test_ex3_3_isolated_pixel_dies(impl):
    mag, theta = _line_scene()
    mag[1, 12] = 0.3
    theta[1, 12] = 0.4
    C = array(impl.ch03.relax_gradient_edges(mag, theta, 0.2, 0.1, 2),
              "relax_gradient_edges with an isolated pixel", shape=mag.shape)
    close(C[1, 12], 0.0, "relax_gradient_edges: an isolated pixel of confidence 0.3 after two "
          "iterations with delta 0.2", rtol=0, atol=1e-9)


@pytest.mark.points(2)
def test_ex3_3_perpendicular_neighbour_is_not_reinforced(impl):
    mag, theta = _line_scene()
    mag[6, 8] = 0.2
    theta[6, 8] = np.pi / 2
    C = array(impl.ch03.relax_gradient_edges(mag, theta, 0.2, 0.1, 1),
              "relax_gradient_edges with a perpendicular weak pixel", shape=mag.shape)
    if C[6, 8] > 0.2 + 1e-9:
        fail("relax_gradient_edges: a weak pixel beside a line, but at right angles to "
                    "it, was incremented")
    aligned = mag.copy()
    aligned[5, 8] = 0.2                      # the same weak value, but part of the line
    C2 = array(impl.ch03.relax_gradient_edges(aligned, theta, 0.2, 0.1, 1),
               "relax_gradient_edges with a weak pixel inside the line", shape=mag.shape)
    close(C2[5, 8], 0.4, "relax_gradient_edges: a weak pixel inside a straight line after one "
          "iteration", rtol=0, atol=1e-9)


@pytest.mark.points(2)
def test_ex3_3_parallel_row_beside_a_line_does_not_grow(impl):
    mag, theta = _line_scene()
    mag[5, 7:9] = 0.15
    C = array(impl.ch03.relax_gradient_edges(mag, theta, 0.2, 0.1, 5),
              "relax_gradient_edges on a line with a gap", shape=mag.shape)
    if np.any(C[4] > 1e-9) or np.any(C[6] > 1e-9):
        fail("relax_gradient_edges: the empty rows beside a strong line gained confidence "
                    "(a neighbour beside the edge is not a continuation of it)")


@pytest.mark.points(1)
def test_ex3_3_diagonal_gap_fills(impl):
    mag = np.eye(12)
    mag[5, 5] = mag[6, 6] = 0.15
    C = array(impl.ch03.relax_gradient_edges(mag, np.full((12, 12), np.pi / 4), 0.2, 0.1, 5),
              "relax_gradient_edges on a diagonal line with a gap", shape=(12, 12))
    if not (C[5, 5] >= 0.9 and C[6, 6] >= 0.9):
        fail("relax_gradient_edges: a gap in a diagonal line (theta = pi/4) was not "
                    "filled in after 5 iterations")


def _relax_reference(mag, theta, delta, q, n_iter):
    """Prager's relaxation for pixel edges as the docstring states it, one pixel at a time."""
    C = mag / mag.max()
    H, W = C.shape
    step = lambda k: (int(round(np.sin(k * np.pi / 4))), int(round(np.cos(k * np.pi / 4))))
    table = {(0, 0): -1, (0, 2): -1, (0, 3): -1, (1, 1): 1, (1, 2): 1, (1, 3): 1}
    for _ in range(n_iter):
        new = C.copy()
        for i in range(H):
            for j in range(W):
                t = theta[i, j]
                base = int(np.round(t / (np.pi / 4)))
                types = []
                for dirs in ((base, base - 1, base + 1), (base + 4, base + 3, base + 5)):
                    vals = []
                    for k in dirs:
                        dr, dc = step(k % 8)
                        r, c = i + dr, j + dc
                        if not (0 <= r < H and 0 <= c < W):
                            vals.append(0.0)
                            continue
                        tn = theta[r, c]
                        w = abs(np.cos(tn - t)) * max(0.0, 1 - abs(dr * np.cos(tn) - dc * np.sin(tn)))
                        vals.append(C[r, c] * w)
                    a, b, cc = sorted(vals, reverse=True)
                    m = max(a, q)
                    conf = [(m - a) * (m - b) * (m - cc), a * (m - b) * (m - cc),
                            a * b * (m - cc), a * b * cc]
                    types.append(int(np.argmax(conf)))
                key = tuple(sorted(types))
                new[i, j] = min(1.0, max(0.0, C[i, j] + delta * table.get(key, 0)))
        C = new
    return C


@reference
def _relaxation_cases():
    """(shape, delta, q, n_iter, mag, theta, the reference's C): a few noisy lines in random
    directions plus clutter; the pixel-by-pixel reference is computed once per grading process."""
    rng = np.random.default_rng(33)
    out = []
    for shape, delta, q, n_iter in [((9, 12), 0.2, 0.1, 3), ((10, 8), 0.15, 0.05, 2)]:
        mag = 0.3 * rng.random(shape)
        theta = rng.uniform(-np.pi, np.pi, shape)
        r0 = shape[0] // 2
        mag[r0, :] = 0.8 + 0.2 * rng.random(shape[1])
        theta[r0, :] = rng.normal(0, 0.1, shape[1])
        mag[:, 2] = 0.7
        theta[:, 2] = np.pi / 2 + rng.normal(0, 0.1, shape[0])
        out.append((shape, delta, q, n_iter, mag, theta,
                    _relax_reference(mag, theta, delta, q, n_iter)))
    return tuple(out)


@pytest.mark.points(3)
def test_ex3_3_relaxation_at_ordinary_inputs(impl):
    for shape, delta, q, n_iter, mag, theta, expected in _relaxation_cases():
        C = array(impl.ch03.relax_gradient_edges(mag.copy(), theta.copy(), delta, q, n_iter),
                  f"relax_gradient_edges on a {shape} image", shape=shape)
        close(C, expected,
              f"relax_gradient_edges on a {shape[0]} x {shape[1]} image of lines and clutter, "
              f"delta={delta}, q={q}, {n_iter} iterations", rtol=1e-9, scale=1.0)


@pytest.mark.points(1)
def test_ex3_3_output_range_and_shape(impl):
    rng = np.random.default_rng(3)
    mag, theta = rng.random((9, 12)), rng.uniform(-np.pi, np.pi, (9, 12))
    C = array(impl.ch03.relax_gradient_edges(mag, theta, 0.3, 0.1, 4),
              "relax_gradient_edges on random data", shape=(9, 12))
    if not (np.all(np.isfinite(C)) and C.min() >= 0 and C.max() <= 1):
        fail("relax_gradient_edges: confidences must stay within [0, 1]")


# --- Exercises 3.4-3.7 ---
from scipy import ndimage as ndi
from scipy import optimize

import cvlib

from _expect import array, close, number


def _sphere(source, albedo=0.8, noise=0.0, seed=0):
    s = cvlib.data.lambert_sphere(shape=(128, 128), radius=50, source=source, albedo=albedo,
                                  noise=noise, seed=seed)
    return s.normals[s.mask], s.image[s.mask]


def _angle_deg(a, b):
    a = np.asarray(a, float)
    return float(np.degrees(np.arccos(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)),
                                              -1, 1))))


def _light(impl, normals, intensities, case, **kw):
    result = impl.ch03.estimate_light(normals, intensities, **kw)
    if not is_seq(result) or len(result) != 2:
        fail(f"{case}: estimate_light must return (source, albedo)")
    return array(result[0], case + ", source", shape=(3,)), number(result[1], case + ", albedo")


@pytest.mark.points(2)
@pytest.mark.parametrize("ps, qs", [(0.0, 0.0), (0.7, 0.2), (-0.4, 0.9)],
                         ids=["first", "second", "third"])
def test_ex3_4_light_exact_without_noise(impl, ps, qs):
    normals, intensities = _sphere((ps, qs), albedo=0.6)
    case = "a noise-free calibration sphere"
    s, albedo = _light(impl, normals, intensities, case)
    close(s, cvlib.imaging.source_direction(ps, qs), case + ", source direction", atol=1e-6)
    close(albedo, 0.6, case + ", albedo", rtol=1e-6)


@pytest.mark.points(3)
@pytest.mark.parametrize("seed", [0, 3])
def test_ex3_4_light_with_noise_excludes_shadow(impl, seed):
    """The terminator region is part of the data: a fit over every pixel is off by ~1.9 deg."""
    normals, intensities = _sphere((0.5, -0.3), noise=0.01, seed=seed)
    case = f"noisy sphere (sigma 0.01, seed {seed}) with its self-shadowed part"
    s, albedo = _light(impl, normals, intensities, case, tau=0.03)
    err = _angle_deg(s, cvlib.imaging.source_direction(0.5, -0.3))
    if not err < 0.5:
        fail(f"{case}: the source direction is off by {err:.2f} degrees (allowed 0.5)")
    close(albedo, 0.8, case + ", albedo", rtol=0.01)


@pytest.mark.points(2)
def test_ex3_4_calibrated_reflectance_map(impl):
    normals, intensities = _sphere((0.3, 0.6), albedo=0.9, noise=0.005, seed=1)
    P, Q = cvlib.imaging.gradient_grid(2.0, 21)
    R = impl.ch03.calibrated_reflectance_map(normals, intensities, P, Q)
    truth = 0.9 * cvlib.imaging.reflectance_map(P, Q, 0.3, 0.6)
    close(R, truth, "reflectance map from a calibration sphere, on a 21 x 21 gradient grid",
          rtol=0, atol=0.01)


@pytest.mark.points(2)
def test_ex3_5_flow_upsample(impl):
    u, v = np.full((8, 6), 1.5), np.full((8, 6), -0.5)
    u2, v2 = impl.ch03.flow_upsample(u, v, (16, 12))
    close(u2, np.full((16, 12), 3.0), "a constant flow of (1.5, -0.5) carried to 16 x 12, u")
    close(v2, np.full((16, 12), -1.0), "a constant flow of (1.5, -0.5) carried to 16 x 12, v")
    rows, cols = np.mgrid[0:8, 0:8].astype(float)
    u2, v2 = impl.ch03.flow_upsample(0.1 * cols, 0.05 * rows, (16, 16))
    fr, fc = np.mgrid[0:16, 0:16].astype(float)
    inner = (slice(2, -2), slice(2, -2))
    close(np.asarray(u2)[inner], (2 * 0.1 * ((fc + 0.5) / 2 - 0.5))[inner],
          "a linear flow field carried down one level, u (interior)", atol=1e-9)
    close(np.asarray(v2)[inner], (2 * 0.05 * ((fr + 0.5) / 2 - 0.5))[inner],
          "a linear flow field carried down one level, v (interior)", atol=1e-9)
    # an ordinary field and an odd target size: bilinear at (r + 0.5) / 2 - 0.5, doubled
    from scipy.interpolate import RegularGridInterpolator
    rng = np.random.default_rng(35)
    u, v = rng.normal(size=(7, 9)), rng.normal(size=(7, 9))
    u2, v2 = impl.ch03.flow_upsample(u.copy(), v.copy(), (13, 18))
    fr, fc = np.mgrid[0:13, 0:18].astype(float)
    pts = np.column_stack([((fr + 0.5) / 2 - 0.5).ravel(), ((fc + 0.5) / 2 - 0.5).ravel()])
    inside = (pts[:, 0] >= 0) & (pts[:, 0] <= 6) & (pts[:, 1] >= 0) & (pts[:, 1] <= 8)
    for got, a, name in ((u2, u, "u"), (v2, v, "v")):
        ref = 2 * RegularGridInterpolator((np.arange(7.0), np.arange(9.0)), a)(pts[inside])
        got = array(got, f"a random 7 x 9 flow carried to 13 x 18, {name}", shape=(13, 18))
        close(got.ravel()[inside], ref, f"a random 7 x 9 flow carried to 13 x 18, {name} "
              "(where the sample positions fall inside the coarse grid)", rtol=1e-9, scale=1.0)


_BIG = 96       # 96 x 96 (was 128): half the pyramid's cost, one level still 4x worse


@reference
def _big_motion(u=4.0, v=-3.0):
    tex = ndi.gaussian_filter(np.random.default_rng(0).normal(size=(_BIG, _BIG)), 3)
    tex = (tex - tex.min()) / (tex.max() - tex.min())
    return tex, ndi.shift(tex, (v, u), order=3, mode="wrap")


@reference
def _single_level_error(u=4.0, v=-3.0):
    """Mean flow error of plain (one-level) Horn-Schunck on the large motion (interior)."""
    f0, f1 = _big_motion(u, v)
    us, vs = cvlib.flow.horn_schunck(f0, f1, lam=0.1, n_iter=300)
    inner = (slice(16, -16), slice(16, -16))
    return float(np.hypot(us - u, vs - v)[inner].mean())


@pytest.mark.points(4)
@pytest.mark.parametrize("motion", [(4.0, -3.0), (-2.5, 3.5)], ids=["first", "second"])
def test_ex3_5_pyramid_recovers_a_large_motion(impl, motion):
    mu, mv = motion
    f0, f1 = (a.copy() for a in _big_motion(mu, mv))
    # 40 sweeps per level (was 100): the pyramid's flow is as good, and a flow not doubled at
    # the finer level no longer converges back to the motion within 10%
    result = impl.ch03.horn_schunck_pyramid(f0, f1, levels=3, lam=0.1, n_iter=40)
    case = "coarse-to-fine flow of a texture moving by several pixels"
    u = array(result[0], case + ", u", shape=(_BIG, _BIG))
    v = array(result[1], case + ", v", shape=(_BIG, _BIG))
    inner = (slice(16, -16), slice(16, -16))
    close(u[inner].mean(), mu, case + ", mean u over the interior", rtol=0.1)
    close(v[inner].mean(), mv, case + ", mean v over the interior", rtol=0.1)
    pyramid_error = np.hypot(u - mu, v - mv)[inner].mean()
    single_error = _single_level_error(mu, mv)
    if not single_error >= 2 * pyramid_error:
        fail(f"{case}: the pyramid is not clearly better than one level (its mean error "
                    "is more than half that of plain Horn-Schunck)")


@pytest.mark.points(1)
def test_ex3_5_one_level_is_plain_horn_schunck_on_small_motion(impl):
    frames = cvlib.data.translating_pattern(shape=(48, 56), n_frames=2, velocity=(0.3, 0.2),
                                            kind="texture")    # not square: rows and columns
    # 200 sweeps: converged (the same mean flow as 400)
    u, v = impl.ch03.horn_schunck_pyramid(frames[0], frames[1], levels=1, lam=0.05, n_iter=200)
    inner = (slice(8, -8), slice(8, -8))
    close(np.asarray(u)[inner].mean(), 0.3, "one level, a small motion, mean u", rtol=0.1)
    close(np.asarray(v)[inner].mean(), 0.2, "one level, a small motion, mean v", rtol=0.1)


def _random_triples(n, seed):
    rng = np.random.default_rng(seed)
    unit = lambda a: a / np.linalg.norm(a, axis=1, keepdims=True)
    N, L, V = (unit(rng.normal(size=(n, 3))) for _ in range(3))
    flip = lambda a: np.where((a * N).sum(1, keepdims=True) < 0, -a, a)
    L, V = flip(L), flip(V)                        # source and viewer in front of the surface
    return (N * L).sum(1), (N * V).sum(1), (L * V).sum(1)


@pytest.mark.points(2)
def test_ex3_6_grazing_reflectance_range(impl):
    ci, ce, cg = _random_triples(500, 0)
    for F0, n in ((0.04, 20), (0.5, 3)):
        L = array(impl.ch03.grazing_reflectance(ci, ce, cg, F0=F0, n=n),
                  f"500 random geometries, F0={F0}, n={n}", shape=(500,))
        if not (np.all(np.isfinite(L)) and L.min() >= -1e-12 and L.max() <= 1 + 1e-12):
            fail(f"500 random geometries, F0={F0}, n={n}: radiance outside [0, 1]")


@pytest.mark.points(2)
def test_ex3_6_fresnel_weight_grows_toward_grazing(impl):
    i = np.radians(np.linspace(0, 90, 91))
    F = array(impl.ch03.fresnel_weight(np.cos(i), F0=0.04), "F(i) for i = 0..90 degrees",
              shape=(91,))
    close(F[0], 0.04, "F at normal incidence", rtol=1e-9)
    close(F[-1], 1.0, "F at grazing incidence", atol=1e-9)
    # strictly from 20 degrees on: below, (1 - cos i)^5 < 1e-6 and its steps are under
    # float32's resolution at F0 (a float32 answer is right)
    if not (np.all(np.diff(F) >= 0) and np.all(np.diff(F[20:]) > 0)):
        fail("F(i) for i = 0..90 degrees: not increasing")


@pytest.mark.points(3)
def test_ex3_6_exact_values_at_ordinary_geometries(impl):
    """Schlick's weight and the mixed reflectance against the formulas, at random geometries
    (where F(i) differs from any constant: the weight must depend on the angle)."""
    ci, ce, cg = _random_triples(300, 2)
    # some back-lit geometries (cos i < 0) and exactly grazing ones (cos i = 0) too
    ci = np.r_[ci, -np.abs(ci[:40]), np.zeros(5)]
    ce, cg = np.r_[ce, ce[:40], ce[:5]], np.r_[cg, -np.abs(cg[:40]), -np.abs(cg[:5])]
    for F0, n in ((0.04, 20), (0.25, 3), (0.6, 8)):
        F = F0 + (1 - F0) * (1 - np.clip(ci, 0, 1)) ** 5
        close(impl.ch03.fresnel_weight(ci.copy(), F0=F0), F,
              f"fresnel_weight at 345 random incidence angles, F0={F0}", rtol=1e-9, scale=1.0)
        C = np.where(ci > 0, np.maximum(2 * ci * ce - cg, 0), 0)
        L = F * C ** n + (1 - F) * np.maximum(ci, 0)
        # rtol 1e-6 of scale 1: a step computed in float32 inside (F(i), say) is right, and a
        # wrong formula is off by far more
        close(impl.ch03.grazing_reflectance(ci.copy(), ce.copy(), cg.copy(), F0=F0, n=n), L,
              f"grazing_reflectance at 345 random geometries (some back-lit), F0={F0}, n={n}",
              rtol=1e-6, scale=1.0)


@pytest.mark.points(2)
def test_ex3_6_limits(impl):
    ci, ce, cg = _random_triples(200, 1)
    C = np.where(ci > 0, np.maximum(2 * ci * ce - cg, 0), 0)
    close(impl.ch03.grazing_reflectance(ci, ce, cg, F0=1.0, n=7), C ** 7,
          "F0 = 1: a pure mirror-like lobe", atol=1e-12)
    close(impl.ch03.grazing_reflectance(1.0, 1.0, 1.0, F0=0.0, n=5), 1.0,
          "F0 = 0, everything aligned", atol=1e-12)


@pytest.mark.points(2)
def test_ex3_6_specular_share_increases_at_the_mirror(impl):
    i = np.radians(np.linspace(0, 85, 18))
    ci, cg = np.cos(i), np.cos(2 * i)              # viewer on the mirror direction: C = 1
    L = np.asarray(impl.ch03.grazing_reflectance(ci, ci, cg, F0=0.04, n=20), float)
    F = np.asarray(impl.ch03.fresnel_weight(ci, F0=0.04), float)
    share = F / L
    if not (np.all(np.diff(share) > 0) and share[-1] > 0.5):
        fail("mirror geometry, incidence 0..85 degrees: the specular share of the "
                    "radiance does not grow toward grazing incidence")


# Exercise 3.7: a reference energy and gradient, written independently of the solution: the
# smoothness terms as sparse difference operators D, so that S = |D p|^2 + |D q|^2 and
# dS/dp = 2 D^T D p.

@reference
def _operators(n, smooth):
    from scipy import sparse
    idx = np.arange(n * n).reshape(n, n)
    rows, cols, vals, k = [], [], [], 0
    if smooth == "gradient":
        stencils = [[((0, 0), -1.0), ((0, 1), 1.0)], [((0, 0), -1.0), ((1, 0), 1.0)]]
        positions = [[(i, j) for i in range(n) for j in range(n - 1)],
                     [(i, j) for i in range(n - 1) for j in range(n)]]
    else:
        stencils = [[((0, 0), -4.0), ((1, 0), 1.0), ((-1, 0), 1.0), ((0, 1), 1.0), ((0, -1), 1.0)]]
        positions = [[(i, j) for i in range(1, n - 1) for j in range(1, n - 1)]]
    for stencil, where in zip(stencils, positions):
        for (i, j) in where:
            for (di, dj), w in stencil:
                rows.append(k)
                cols.append(idx[i + di, j + dj])
                vals.append(w)
            k += 1
    D = sparse.csr_matrix((vals, (rows, cols)), shape=(k, n * n))
    for part in (D.data, D.indices, D.indptr):  # shared by every call: read-only
        part.setflags(write=False)
    return D


def _ref_energy(p, q, I, lam, ps, qs, smooth):
    R = cvlib.shading.lambert_R(ps, qs)[0](p, q)
    D = _operators(p.shape[0], smooth)
    S = np.sum((D @ p.ravel()) ** 2) + np.sum((D @ q.ravel()) ** 2)
    return float(((I - R) ** 2)[2:-2, 2:-2].sum() + lam * S)


def _ref_grad(p, q, I, lam, ps, qs, smooth):
    R, Rp, Rq = (f(p, q) for f in cvlib.shading.lambert_R(ps, qs))
    D = _operators(p.shape[0], smooth)
    out = []
    for a, Ra in ((p, Rp), (q, Rq)):
        g = -2 * (I - R) * Ra + lam * 2 * (D.T @ (D @ a.ravel())).reshape(a.shape)
        frame = np.ones(a.shape, bool)
        frame[2:-2, 2:-2] = False
        g[frame] = 0.0
        out.append(g)
    return out


def _field(seed, n=12):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-0.5, 0.5, (n, n)), rng.uniform(-0.5, 0.5, (n, n)),
            rng.uniform(0.6, 1.0, (n, n)))


def _interior(n=12):
    inside = np.zeros((n, n), bool)
    inside[2:-2, 2:-2] = True
    return inside


@pytest.mark.points(2)
@pytest.mark.parametrize("smooth", ["gradient", "laplacian"])
def test_ex3_7_energy(impl, smooth):
    p, q, I = _field(0)
    for lam in (0.1, 1.0):
        close(impl.ch03.sfs_total_energy(p, q, I, lam, 0.3, 0.2, smooth=smooth),
              _ref_energy(p, q, I, lam, 0.3, 0.2, smooth),
              f"energy of a random 12 x 12 field, {smooth} smoothness, lam={lam}", rtol=1e-9)


def _with_interior(p, q, x):
    """Copies of p and q whose interiors hold the two halves of x (p's, then q's)."""
    inside = _interior()
    pp, qq = p.copy(), q.copy()
    pp[inside], qq[inside] = np.split(x, 2)
    return pp, qq


@reference
def _numeric_grad(smooth):
    """Finite differences of the reference energy on field 1 over the interior (p then q)."""
    p, q, I = _field(1)
    inside = _interior()

    def energy(x):
        return _ref_energy(*_with_interior(p, q, x), I, 0.5, 0.3, 0.2, smooth)
    return optimize.approx_fprime(np.concatenate([p[inside], q[inside]]), energy, 1e-7)


@pytest.mark.points(3)
@pytest.mark.parametrize("smooth", ["gradient", "laplacian"])
def test_ex3_7_gradient_matches_finite_differences(impl, smooth):
    p, q, I = _field(1)
    inside = _interior()
    case = f"gradient of the energy, random 12 x 12 field, {smooth} smoothness"
    gp, gq = impl.ch03.sfs_energy_grad(p, q, I, 0.5, 0.3, 0.2, smooth=smooth)
    gp = array(gp, case + ", dE/dp", shape=p.shape)
    gq = array(gq, case + ", dE/dq", shape=p.shape)
    close(np.concatenate([gp[~inside], gq[~inside]]), np.zeros(2 * (~inside).sum()),
          case + ", on the fixed frame", atol=0)
    numeric = _numeric_grad(smooth)
    got = np.concatenate([gp[inside], gq[inside]])
    rel = np.linalg.norm(got - numeric) / np.linalg.norm(numeric)
    if not rel < 1e-5:
        fail(f"{case}: relative difference {rel:.1e} from finite differences "
                    "(allowed 1e-5)")


_DESCENT_STEPS = 30      # a sandbox round trip each (100 before)


def _descent_step(lam):
    return 0.01 / (1 + 64 * lam)


@reference
def _ref_descent_energies(lam, smooth):
    """The reference energy along the same descent on field 2 with the reference gradient."""
    p, q, I = _field(2)
    energies = [_ref_energy(p, q, I, lam, 0.3, 0.2, smooth)]
    for _ in range(_DESCENT_STEPS):
        gp, gq = _ref_grad(p, q, I, lam, 0.3, 0.2, smooth)
        p, q = p - _descent_step(lam) * gp, q - _descent_step(lam) * gq
        energies.append(_ref_energy(p, q, I, lam, 0.3, 0.2, smooth))
    return np.array(energies)


@pytest.mark.points(2)
@pytest.mark.parametrize("lam", [0.1, 1.0])
def test_ex3_7_gradient_descent_decreases_the_energy(impl, lam):
    p, q, I = _field(2)
    step = _descent_step(lam)
    for smooth in ("gradient", "laplacian"):
        pp, qq = p.copy(), q.copy()
        energies = [_ref_energy(pp, qq, I, lam, 0.3, 0.2, smooth)]
        for _ in range(_DESCENT_STEPS):
            gp, gq = impl.ch03.sfs_energy_grad(pp, qq, I, lam, 0.3, 0.2, smooth=smooth)
            pp, qq = pp - step * np.asarray(gp, float), qq - step * np.asarray(gq, float)
            energies.append(_ref_energy(pp, qq, I, lam, 0.3, 0.2, smooth))
        where = f"{_DESCENT_STEPS} gradient-descent steps with your gradient ({smooth}, lam={lam})"
        if not np.all(np.diff(energies) < 0):
            fail(f"{where}: the energy does not decrease at every step")
        # a short descent may go down along a merely downhill direction (a random positive
        # field does): it must also go down about as far as the true gradient takes it
        ref = _ref_descent_energies(lam, smooth)
        if not energies[0] - energies[-1] >= 0.9 * (ref[0] - ref[-1]):
            fail(f"{where}: the energy decreases by less than 90% of what the true gradient "
                 "achieves in as many steps")


@reference
def _minimiser(smooth):
    """The minimiser of the reference energy on field 3 (computed once per grading process)."""
    p, q, I = _field(3)
    inside = _interior()

    def fun(x):
        pp, qq = _with_interior(p, q, x)
        gp, gq = _ref_grad(pp, qq, I, 0.5, 0.3, 0.2, smooth)
        return _ref_energy(pp, qq, I, 0.5, 0.3, 0.2, smooth), np.concatenate([gp[inside],
                                                                               gq[inside]])
    x0 = np.concatenate([p[inside], q[inside]])
    res = optimize.minimize(fun, x0, jac=True, method="L-BFGS-B",
                            options={"gtol": 1e-10, "ftol": 1e-15, "maxiter": 20000,
                                     "maxcor": 30})
    return (I, *_with_interior(p, q, res.x))


@pytest.fixture(scope="module", params=["gradient", "laplacian"])
def minimiser(request):
    smooth = request.param
    return smooth, *(a.copy() for a in _minimiser(smooth))


@pytest.mark.points(3)
def test_ex3_7_minimiser_is_a_fixed_point_of_the_update(impl, minimiser):
    smooth, I, pstar, qstar = minimiser
    case = f"the minimiser of the total energy ({smooth} smoothness), one update"
    p_new, q_new = impl.ch03.sfs_total_update(pstar, qstar, I, 0.5, 0.3, 0.2, smooth=smooth)
    close(array(p_new, case + ", p", shape=pstar.shape), pstar, case + ", p", rtol=0, atol=1e-5)
    close(array(q_new, case + ", q", shape=qstar.shape), qstar, case + ", q", rtol=0, atol=1e-5)


def _ref_update(p, q, I, lam, ps, qs, smooth):
    """Solve dE/dp_ij = 0 for p_ij with R, R_p, R_q frozen at the current field:
    (D^T D p)_ij = (I - R) R_p / lam, i.e. p_ij = ((I - R) R_p / lam - off-diagonal) / diagonal."""
    R, Rp, Rq = (f(p, q) for f in cvlib.shading.lambert_R(ps, qs))
    D = _operators(p.shape[0], smooth)
    M = (D.T @ D).tocsr()
    diag = M.diagonal().reshape(p.shape)
    out = []
    for a, Ra in ((p, Rp), (q, Rq)):
        off = (M @ a.ravel()).reshape(a.shape) - diag * a
        b = a.copy()
        inside = _interior(a.shape[0])
        with np.errstate(divide="ignore", invalid="ignore"):   # diag is 0 only on the frame
            b[inside] = (((I - R) * Ra / lam - off) / diag)[inside]
        out.append(b)
    return out


@pytest.mark.points(3)
@pytest.mark.parametrize("smooth", ["gradient", "laplacian"])
def test_ex3_7_update_at_ordinary_inputs(impl, smooth):
    """The update itself, away from the minimum: a wrong step size or neighbour weights would
    still leave the minimiser fixed, so the minimiser alone does not judge it."""
    for seed, lam in ((4, 0.5), (5, 0.07)):
        p, q, I = _field(seed)
        case = f"one update of a random 12 x 12 field ({smooth} smoothness, lam={lam})"
        p_new, q_new = impl.ch03.sfs_total_update(p.copy(), q.copy(), I.copy(), lam, 0.3, -0.2,
                                                  smooth=smooth)
        ep, eq = _ref_update(p, q, I, lam, 0.3, -0.2, smooth)
        close(array(p_new, case + ", p", shape=p.shape), ep, case + ", p", rtol=1e-9, scale=1.0)
        close(array(q_new, case + ", q", shape=q.shape), eq, case + ", q", rtol=1e-9, scale=1.0)


@pytest.mark.points(1)
def test_ex3_7_update_is_not_a_plain_average(impl, minimiser):
    """A field away from the minimum must move (guards against returning the input)."""
    smooth, I, pstar, qstar = minimiser
    p0, q0, _ = _field(4)
    p_new, _ = impl.ch03.sfs_total_update(p0, q0, I, 0.5, 0.3, 0.2, smooth=smooth)
    p_new = np.asarray(p_new, float)
    if np.allclose(p_new[2:-2, 2:-2], p0[2:-2, 2:-2]):
        fail(f"update of a random field ({smooth}): nothing changed")
    close(p_new[~_interior()], p0[~_interior()], f"update ({smooth}): the fixed frame", atol=0)

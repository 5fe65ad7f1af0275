"""Hidden tests of the Chapter 3 exercises (graded against ``impl.ch03``)."""
import numpy as np
import pytest

# --- Exercises 3.1-3.3 ---
from _expect import array, close

import cvlib
from cvlib.data.step_edges import step_edge, step_volume


def _sobel_x_centre(window):
    """Unnormalised Sobel Delta_x at the centre of a 3 x 3 window (cvlib, independent)."""
    return float(cvlib.edges.sobel(window)[0][1, 1])


def _area_sampled_reference(d, h):
    """Sobel on an exactly area-sampled vertical step (bright on the right) at offset d."""
    return np.array([_sobel_x_centre(step_edge((3, 3), 0.0, float(x), h)) for x in np.ravel(d)])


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
    close(k, cvlib.edges3d.zucker_hummel_kernels(3)[0], "zh_kernel(3)", rtol=0, atol=1e-12)


@pytest.mark.points(1)
def test_ex3_2_normal_of_a_unit_step(impl):
    vol = np.zeros((3, 3, 3))
    vol[2] = 1.0
    n = array(impl.ch03.zh_normal(vol), "zh_normal of a unit step", shape=(3,))
    close(n, cvlib.edges3d.surface_normals(np.pad(vol, 1, mode="edge"))[:, 2, 2, 2],
          "zh_normal of the 3 x 3 x 3 unit step f = [x > 0]", rtol=0, atol=1e-9)


@pytest.mark.points(2)
def test_ex3_2_normals_of_planar_steps(impl):
    rng = np.random.default_rng(7)
    for size in (3, 5):
        worst = 0.0
        for trial in range(20):
            normal = rng.normal(size=3)
            normal /= np.linalg.norm(normal)
            n = array(impl.ch03.zh_normal(step_volume(normal, size=size, supersample=12)),
                      f"zh_normal on a {size}^3 planar step", shape=(3,))
            if not np.linalg.norm(n) > 0:
                pytest.fail(f"zh_normal returned a zero vector on a {size}^3 planar step",
                            pytrace=False)
            worst = max(worst, np.degrees(np.arccos(np.clip(n @ normal / np.linalg.norm(n), -1, 1))))
        if worst >= 7.0:
            pytest.fail(f"zh_normal on 20 random planar steps ({size}^3): the angle to the true "
                        f"normal reached {worst:.1f} degrees (must stay below 7)", pytrace=False)


def _offsets(result, case):
    if not isinstance(result, (tuple, list)) or len(result) != 2:
        pytest.fail(f"{case}: end_neighbours must return (ahead, behind)", pytrace=False)
    return [array(r, f"{case}, {name}", shape=(3, 2)) for r, name in zip(result, ("ahead", "behind"))]


@pytest.mark.points(1)
def test_ex3_3_end_neighbours_horizontal(impl):
    ahead, behind = _offsets(impl.ch03.end_neighbours(0.0), "end_neighbours(0)")
    if tuple(ahead[0]) != (0, 1) or tuple(behind[0]) != (0, -1):
        pytest.fail("end_neighbours(0): the central neighbours ahead/behind are wrong",
                    pytrace=False)
    if {tuple(p) for p in ahead} != {(0, 1), (-1, 1), (1, 1)} or \
            {tuple(p) for p in behind} != {(0, -1), (-1, -1), (1, -1)}:
        pytest.fail("end_neighbours(0): the three neighbours at an end are wrong", pytrace=False)


@pytest.mark.points(1)
def test_ex3_3_end_neighbours_diagonal_and_vertical(impl):
    ahead, behind = _offsets(impl.ch03.end_neighbours(np.pi / 4), "end_neighbours(pi/4)")
    if tuple(ahead[0]) != (1, 1) or {tuple(p) for p in ahead} != {(1, 1), (0, 1), (1, 0)}:
        pytest.fail("end_neighbours(pi/4) (down-right on screen): the neighbours ahead are wrong",
                    pytrace=False)
    if {tuple(p) for p in behind} != {(-1, -1), (0, -1), (-1, 0)}:
        pytest.fail("end_neighbours(pi/4): the neighbours behind are wrong", pytrace=False)
    ahead, behind = _offsets(impl.ch03.end_neighbours(-np.pi / 2), "end_neighbours(-pi/2)")
    if tuple(ahead[0]) != (-1, 0) or tuple(behind[0]) != (1, 0):
        pytest.fail("end_neighbours(-pi/2) (up on screen): the central neighbours are wrong",
                    pytrace=False)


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
        pytest.fail("relax_gradient_edges: a two-pixel weak gap in a strong straight line was "
                    "not filled in after 5 iterations", pytrace=False)
    if not np.all(C[5, :7] >= 0.99):
        pytest.fail("relax_gradient_edges: the strong line itself lost confidence", pytrace=False)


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
        pytest.fail("relax_gradient_edges: a weak pixel beside a line, but at right angles to "
                    "it, was incremented", pytrace=False)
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
        pytest.fail("relax_gradient_edges: the empty rows beside a strong line gained confidence "
                    "(a neighbour beside the edge is not a continuation of it)", pytrace=False)


@pytest.mark.points(1)
def test_ex3_3_diagonal_gap_fills(impl):
    mag = np.eye(12)
    mag[5, 5] = mag[6, 6] = 0.15
    C = array(impl.ch03.relax_gradient_edges(mag, np.full((12, 12), np.pi / 4), 0.2, 0.1, 5),
              "relax_gradient_edges on a diagonal line with a gap", shape=(12, 12))
    if not (C[5, 5] >= 0.9 and C[6, 6] >= 0.9):
        pytest.fail("relax_gradient_edges: a gap in a diagonal line (theta = pi/4) was not "
                    "filled in after 5 iterations", pytrace=False)


@pytest.mark.points(1)
def test_ex3_3_output_range_and_shape(impl):
    rng = np.random.default_rng(3)
    mag, theta = rng.random((9, 12)), rng.uniform(-np.pi, np.pi, (9, 12))
    C = array(impl.ch03.relax_gradient_edges(mag, theta, 0.3, 0.1, 4),
              "relax_gradient_edges on random data", shape=(9, 12))
    if not (np.all(np.isfinite(C)) and C.min() >= 0 and C.max() <= 1):
        pytest.fail("relax_gradient_edges: confidences must stay within [0, 1]", pytrace=False)

"""Ray casting of polygon scenes against analytic intersections."""
import numpy as np
import pytest

from cvlib.ranging import raycast as rc


def test_plane_of_polygon_and_box_normals_point_outward():
    faces = rc.box([0, 0, -3], [1, 2, -1])
    n, c = rc.polygon_planes(faces)
    centre = np.array([0.5, 1.0, -2.0])
    for p, nn in zip(faces, n):
        assert (p.mean(0) - centre) @ nn > 0
    assert np.allclose(np.abs(n).sum(1), 1)


def test_cast_hits_nearest_face_with_analytic_distance():
    faces = rc.box([-1, -1, -6], [1, 1, -4])
    rng = np.random.default_rng(0)
    d = np.column_stack([rng.uniform(-0.1, 0.1, 200), rng.uniform(-0.1, 0.1, 200), -np.ones(200)])
    t, face = rc.cast([0, 0, 0], d, faces)
    assert np.all(face == 1)                         # the z = -4 face
    assert np.allclose(t, 4.0)                       # z component of d is -1
    miss_t, miss = rc.cast([0, 0, 0], [[0, 0, 1.0], [5, 0, -1.0]], faces)
    assert np.all(miss == -1) and np.all(np.isinf(miss_t))


def test_cast_agrees_with_a_generic_line_plane_solve():
    tri = np.array([[0, 0, -5], [4, 0, -6], [0, 4, -7]], float)
    o = np.array([0.5, 0.5, 1.0])
    d = np.array([[0.1, 0.2, -1.0]])
    t, face = rc.cast(o, d, [tri])
    a = np.column_stack([tri[1] - tri[0], tri[2] - tri[0], -d[0]])
    uvt = np.linalg.solve(a, o - tri[0])
    assert face[0] == 0 and np.isclose(t[0], uvt[2]) and uvt[0] >= 0 and uvt[1] >= 0


def test_camera_rays_follow_the_book_frame():
    o, d = rc.camera_rays((3, 5), 2.0, 0.1)
    assert np.allclose(o, [0, 0, 2]) and d.shape == (15, 3)
    assert np.allclose(d[0], [-0.2, 0.1, -2]) and np.allclose(d[7], [0, 0, -2])
    assert np.allclose(rc.pixel_to_image((3, 5), 0.1)[2, 4], [0.2, -0.1])


@pytest.mark.parametrize("call, match", [
    (lambda: rc.polygon_planes([]), "non-empty list"),
    (lambda: rc.polygon_planes([np.zeros((2, 3))]), r"shape \(k >= 3, 3\)"),
    (lambda: rc.polygon_planes([[[0, 0, 0], [1, 0, 0], [2, 0, 0]]]), "collinear"),
    (lambda: rc.polygon_planes([[[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]]]), "not planar"),
    (lambda: rc.cast([0, 0, 0], [[0, 0]], [np.eye(3)]), r"`directions` must have shape \(N, 3\)"),
    (lambda: rc.pixel_to_image((2, 2), 0), "`pixel_size` must be > 0"),
    (lambda: rc.camera_rays((2, 2), -1, 1), "`f` must be > 0"),
    (lambda: rc.quad([0, 0], [1, 0, 0], [0, 1, 0]), r"`corner` must have shape \(3,\)"),
    (lambda: rc.box([0, 0, 0], [1, 1, 0]), "`hi` must exceed `lo`"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

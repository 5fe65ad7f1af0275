"""Light striping (§2.3.2): triangulation, stripe rendering, segmentation, surfaces."""
import numpy as np
import pytest

import cvlib
from cvlib import imaging, ranging


def test_triangulation_inverts_projection_exactly():
    rng = np.random.default_rng(0)
    f = 0.8
    n, c = np.array([0.3, 0.9, 0.4]), -2.5
    pts = rng.uniform(-3, 3, (100, 3))
    pts[:, 2] = -rng.uniform(2, 9, 100)
    # move each point into the plane along y, then project with the camera model
    pts[:, 1] = (c - n[0] * pts[:, 0] - n[2] * pts[:, 2]) / n[1]
    xy = imaging.project(pts, f)
    assert np.allclose(ranging.stripe_triangulate(xy, f, n, c), pts, atol=1e-9)


def test_triangulation_matches_generic_line_plane_solve():
    n, c, f = np.array([1.0, 0.0, 0.5]), -1.0, 1.0
    p = np.array([0.2, -0.1])
    V = np.array([0, 0, f])
    d = np.array([*p, -f])
    A = np.array([[*n, 0], [1, 0, 0, -d[0]], [0, 1, 0, -d[1]], [0, 0, 1, -d[2]]])
    X = np.linalg.solve(A, [c, *V])[:3]
    assert np.allclose(ranging.stripe_triangulate(p, f, n, c), X)
    # a line of sight parallel to the plane has no intersection
    assert np.isnan(ranging.stripe_triangulate([2.0, 0.0], 1.0, [1, 0, 2.0], -3.0)).all()


@pytest.fixture(scope="module")
def wedge():
    w = cvlib.data.stripe_scene()
    ren = ranging.render_stripes(w["polygons"], w["f"], w["shape"], w["pixel_size"],
                                 w["plane_n"], w["offsets"], w["light_dir"], w["width"])
    rc, ids = ranging.stripe_centres(ren["stripe"])
    pts = ranging.stripe_points(rc, ids, w["shape"], w["f"], w["pixel_size"], w["plane_n"],
                                w["offsets"])
    return w, ren, rc, ids, pts


def test_rendered_stripes_lie_in_their_light_planes(wedge):
    w, ren, *_ = wedge
    on = ren["stripe"] >= 0
    s = ren["points"][on] @ w["plane_n"]
    assert np.all(np.abs(s - w["offsets"][ren["stripe"][on]]) < w["width"] / 2)
    assert len(np.unique(ren["stripe"][on])) == len(w["offsets"])


def test_recovered_points_lie_on_the_true_surfaces(wedge):
    w, _, _, _, pts = wedge
    dist = np.min(np.abs(pts @ w["surface_n"].T - w["surface_c"]), axis=1)
    assert np.median(dist) < 0.01 and np.max(dist) < 0.15


def test_segmentation_and_grouping_recover_the_two_faces(wedge):
    w, ren, rc, ids, pts = wedge
    pieces = ranging.segment_stripes(ren["stripe"], rc, ids, pts, tol=0.15)
    for k in np.unique(pieces):                     # each piece lies on one face
        truth = np.argmin(np.abs(pts[pieces == k] @ w["surface_n"].T - w["surface_c"]), axis=1)
        assert np.mean(truth == np.bincount(truth).argmax()) > 0.9
    surf = ranging.group_surfaces(pts, pieces, ids)
    truth = np.argmin(np.abs(pts @ w["surface_n"].T - w["surface_c"]), axis=1)
    assert set(np.unique(surf)) <= {-1, 0, 1}
    agree = max(np.mean(truth == surf), np.mean(truth == 1 - surf))
    assert agree > 0.98


def test_fit_plane_against_lstsq():
    rng = np.random.default_rng(1)
    xy = rng.uniform(-1, 1, (50, 2))
    z = 0.3 * xy[:, 0] - 0.7 * xy[:, 1] + 2
    n, c, rms = ranging.fit_plane(np.column_stack([xy, z]))
    coef = np.linalg.lstsq(np.column_stack([xy, np.ones(50)]), z, rcond=None)[0]
    assert np.allclose(-n[:2] / n[2], coef[:2]) and np.isclose(c / n[2], coef[2]) and rms < 1e-12


def test_shadowed_points_are_not_striped():
    from cvlib.ranging import box, quad
    floor = quad([-5, -1, -2], [10, 0, 0], [0, 0, -10])
    scene = [floor] + box([-0.5, -1, -5], [0.5, 0.2, -4])
    ren = ranging.render_stripes(scene, 1.0, (80, 80), 1 / 80, [0, 0.8, 0.6],
                                 np.linspace(-4, 0, 30), [0, 0.6, -0.8], 0.1)
    assert ren["shadow"].sum() > 20
    assert np.all(ren["stripe"][ren["shadow"]] == -1)


@pytest.mark.parametrize("call, match", [
    (lambda: ranging.stripe_triangulate([1.0, 2.0, 3.0], 1, [0, 0, 1], 0), r"`img_pts` must have shape"),
    (lambda: ranging.stripe_triangulate([0, 0], 1, [0, 0, 0], 0), "nonzero vector"),
    (lambda: ranging.stripe_triangulate([0, 0], 1, [0, 0, 1], 1.0), "viewpoint lies in the light plane"),
    (lambda: ranging.render_stripes([np.eye(3)], 1, (4, 4), 1, [0, 0, 1], [0], [0, 0, -1]), "must lie in the light planes"),
    (lambda: ranging.stripe_centres(np.zeros((2, 2), int), "diag"), "`along` must be one of"),
    (lambda: ranging.stripe_centres(np.zeros((2, 2))), "`stripe` must have a numeric dtype"),
    (lambda: ranging.stripe_points([[0, 0]], [3], (2, 2), 1, 1, [1, 0, 0], [0.0]), "must index"),
    (lambda: ranging.segment_stripes(np.zeros((2, 2), int), [[0, 0]], [0], np.zeros((2, 3))), "one row per centre"),
    (lambda: ranging.fit_plane([[0, 0, 0], [1, 1, 1]]), "at least 3 point"),
    (lambda: ranging.group_surfaces(np.zeros((3, 3)), [0, 0], [0, 0, 0]), r"`pieces` must have shape"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

"""Perspective and stereo geometry (§2.2.1-2.2.2) against closed forms."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from cvlib import imaging


@pytest.fixture
def pts():
    rng = np.random.default_rng(1)
    return np.column_stack([rng.uniform(-2, 2, 50), rng.uniform(-2, 2, 50),
                            -rng.uniform(0.5, 50, 50)])


def test_perspective_equals_homogeneous_matrix_path(pts):
    m = imaging.perspective_matrix(1.7)
    h = np.einsum("ij,nj->ni", m, np.column_stack([pts, np.ones(len(pts))]))
    assert np.allclose(imaging.perspective(pts, 1.7), h[:, :3] / h[:, 3:], rtol=1e-12, atol=0)


def test_perspective_similar_triangles_and_limits(pts):
    f = 0.05
    xy = imaging.project(pts, f)
    # (2.4): y / (f - z) = y' / f
    assert np.allclose(pts[:, 1] / (f - pts[:, 2]), xy[:, 1] / f, rtol=1e-12)
    # orthographic limit
    assert np.allclose(imaging.project(pts, 1e9), pts[:, :2], rtol=1e-6)
    # depth order preserved, far plane at z' = -f
    z = -np.logspace(-2, 8, 30)
    zp = imaging.perspective(np.column_stack([0 * z, 0 * z, z]), f)[:, 2]
    assert np.all(np.diff(zp) < 0) and np.isclose(zp[-1], -f, rtol=1e-6)


def test_points_behind_the_viewpoint_are_nan():
    out = imaging.perspective([[0, 0, 1.0], [0, 0, 2.0], [0, 0, -1.0]], f=1.0)
    assert np.isnan(out[:2]).all() and np.isfinite(out[2]).all()


def test_vanishing_point_is_the_limit_of_far_points():
    rng = np.random.default_rng(2)
    for _ in range(5):
        direction = rng.normal(size=3)
        direction[2] = -abs(direction[2]) - 0.1
        start = rng.normal(size=3) - [0, 0, 5]
        far = start + 1e9 * direction
        assert np.allclose(imaging.project(far, 2.0), imaging.vanishing_point(direction, 2.0),
                           atol=1e-6)
    assert imaging.vanishing_point([0, 0, -1], 3.0).tolist() == [0.0, 0.0]


def test_stereo_round_trip_relative(pts):
    f, d = 0.05, 0.05
    far = pts.copy()
    far[:, 2] *= 20  # down to -1000
    xp, xpp, yp = np.moveaxis(imaging.stereo_project(far, f, d), -1, 0)
    back = imaging.triangulate_parallel(xp, xpp, yp, f, d)
    assert np.allclose(back[:, 2], far[:, 2], rtol=1e-12, atol=0)
    assert np.allclose(back[:, :2], far[:, :2], rtol=1e-9, atol=1e-12)


def test_disparity_matches_modern_form_and_sensitivity(pts):
    f, d = 0.05, 0.05
    xp, xpp, _ = np.moveaxis(imaging.stereo_project(pts, f, d), -1, 0)
    disp = imaging.disparity(pts[:, 2], f, d)
    assert np.allclose(xpp - xp, disp, rtol=1e-12)
    Z = imaging.to_camera_depth(pts[:, 2], f)
    assert np.allclose(Z, 2 * d * f / disp, rtol=1e-12)  # Z = B f / disparity
    # sensitivity: numerical derivative of z(disparity)
    h = 1e-9 * disp
    num = (imaging.depth_from_disparity(0 * disp, disp + h, f, d)
           - imaging.depth_from_disparity(0 * disp, disp - h, f, d)) / (2 * h)
    assert np.allclose(num, imaging.depth_sensitivity(pts[:, 2], f, d), rtol=1e-5)


def test_converged_round_trip_and_zero_angle_limit(pts):
    f, d = 0.05, 0.1
    for theta in (0.0, 0.05, 0.3):
        x1, x2 = np.moveaxis(imaging.stereo_project_converged(pts, f, d, theta), -1, 0)
        z, x = imaging.triangulate_converged(x1, x2, f, d, theta)
        assert np.allclose(z, pts[:, 2], rtol=1e-9) and np.allclose(x, pts[:, 0], atol=1e-9)
    x1, x2 = np.moveaxis(imaging.stereo_project_converged(pts, f, d, 0.0), -1, 0)
    assert np.allclose(imaging.triangulate_converged(x1, x2, f, d, 0.0)[0],
                       imaging.depth_from_disparity(x1, x2, f, d), rtol=1e-12)


@settings(max_examples=30, deadline=None)
@given(theta=st.floats(0.01, 1.4), d=st.floats(0.01, 2.0))
def test_fixation_point_images_at_both_origins(theta, d):
    f = 0.05
    z = imaging.fixation_depth(f, d, theta)
    r = d / np.sin(theta)
    assert np.isclose(z, f - r * np.cos(theta))
    assert np.allclose(imaging.stereo_project_converged([0, 0, z], f, d, theta), 0, atol=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda: imaging.perspective([[1, 2]]), r"`points` must have shape \(..., 3\)"),
    (lambda: imaging.perspective([[1, 2, 3]], f=0), "`f` must be > 0"),
    (lambda: imaging.project([[1, 2, 3]], model="weak"), "`model` must be one of"),
    (lambda: imaging.perspective_matrix(-1), "`f` must be > 0"),
    (lambda: imaging.vanishing_point([1, 0, 0]), "nonzero z component"),
    (lambda: imaging.to_camera_depth("z"), "`z` must be an array"),
    (lambda: imaging.stereo_project([[0, 0, 2.0]], 1.0, 0.5), "in front of the viewpoints"),
    (lambda: imaging.stereo_project([[0, 0, -2.0]], 1.0, 0), "`d` must be > 0"),
    (lambda: imaging.disparity([2.0], 1.0, 0.5), "`z` must be < f"),
    (lambda: imaging.depth_from_disparity([0.3], [0.1], 1.0, 0.5), "must be > 0"),
    (lambda: imaging.triangulate_parallel([0.0], [0.1], "y", 1.0, 0.5), "`y_prime`"),
    (lambda: imaging.depth_sensitivity([1.0], 1.0, -1), "`d` must be > 0"),
    (lambda: imaging.stereo_project_converged([[0, 0, -1.0]], 1, 1, 2.0), "`theta` must be in"),
    (lambda: imaging.triangulate_converged([0.2], [-0.2], 1, 1, 0.0), "do not meet"),
    (lambda: imaging.fixation_depth(1, 1, 0.0), "`theta` must be in"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

"""Plane geometry (§6.5): slant/tilt, vanishing-point planes, warps and rectification."""
import numpy as np
import pytest
from skimage.measure import label, regionprops

from cvlib.texture import plane as pp
from cvlib.data.perspective import facade, perspective_texels


def test_slant_tilt_round_trip():
    for s in np.radians([0.0, 10, 45, 80]):
        for t in np.radians([-170.0, -30, 0, 90, 179]):
            n = pp.normal_from_slant_tilt(s, t)
            s2, t2 = pp.slant_tilt(n)
            assert s2 == pytest.approx(s) and (s == 0 or abs(np.sin(t2 - t)) < 1e-9)
            assert pp.slant_tilt(-n)[0] == pytest.approx(s)


def test_plane_basis_is_orthonormal_and_in_the_plane():
    n = pp.normal_from_slant_tilt(0.7, 2.0)
    e1, e2 = pp.plane_basis(n)
    M = np.array([e1, e2, n])
    assert np.allclose(M @ M.T, np.eye(3), atol=1e-12)


@pytest.mark.parametrize("yaw,pitch", [(35, 0), (35, 10), (-25, -8)])
def test_plane_from_the_facades_vanishing_points(yaw, pitch):
    out = facade(yaw=np.radians(yaw), pitch=np.radians(pitch))
    res = pp.plane_from_vanishing_points(out["vanishing_points"][0], out["vanishing_points"][1],
                                         out["focal"], at_infinity=tuple(out["at_infinity"]))
    assert np.allclose(res["normal"], out["normal"], atol=1e-9)
    # the horizon passes through both finite vanishing points
    for vp, inf in zip(out["vanishing_points"], out["at_infinity"]):
        h = np.array(res["horizon"])
        assert abs(h[:2] @ vp + (0 if inf else h[2])) < 1e-6 * np.linalg.norm(h)
    assert res["distance"] == pytest.approx(out["focal"] / np.tan(res["slant"]), rel=1e-9)
    if pitch != 0:
        f = pp.focal_from_orthogonal_vps(*out["vanishing_points"])
        assert f == pytest.approx(out["focal"], rel=1e-9)


def test_vanishing_line_agrees_with_the_size_gradient_horizon():
    img, truth = perspective_texels()
    res = pp.plane_from_vanishing_points(truth["vp_cols"], [*truth["e1"][:2]], truth["focal"],
                                         at_infinity=(False, True))
    h1, h2 = np.array(res["horizon"]), np.array(truth["horizon"])
    assert np.degrees(np.arccos(abs(h1 @ h2) / np.linalg.norm(h1) / np.linalg.norm(h2))) < 1e-6


def test_homography_maps_plane_points_to_their_projections():
    n = pp.normal_from_slant_tilt(0.8, -1.2)
    M = pp.plane_homography(n, 400.0, (200, 300), (64, 64), scale=0.05, d=3.0)
    e1, e2 = pp.plane_basis(n)
    X0 = np.array([0, 0, 3.0 / n[2]])
    for c, r in [(0, 0), (10, 50), (63, 7)]:
        X = X0 + 0.05 * ((c - 32) * e1 - (r - 32) * e2)
        x, y = 400 * X[:2] / X[2]
        p = M @ [c, r, 1.0]
        assert np.allclose(p[:2] / p[2], [x + 149.5, 99.5 - y])


def test_rectifying_the_circle_grid_makes_texels_equal_circles():
    img, truth = perspective_texels(slant=np.radians(60), tilt=np.radians(20))
    n, f, depth = truth["normal"], truth["focal"], truth["depth"]
    # the plane n . X = depth n_z; output pixels 1/1.4 of the image's at the optical axis
    rect = pp.rectify_plane(img, n, f, (480, 480), d=depth * n[2], scale=depth / f / 1.4)
    props = [p for p in regionprops(label(rect > 0.5))
             if p.area > 30 and min(p.bbox[:2]) > 2 and max(p.bbox[2:]) < 478]
    areas = np.array([p.area for p in props])
    ratio = np.array([p.axis_minor_length / p.axis_major_length for p in props])
    assert len(props) >= 60
    assert areas.std() / areas.mean() < 0.05 and ratio.mean() > 0.95 and ratio.min() > 0.88


def test_warp_then_rectify_is_the_identity_inside():
    tex = np.zeros((256, 256))
    tex[100:110, 50:60] = tex[150:158, 180:200] = 1.0
    n = pp.normal_from_slant_tilt(np.radians(40), np.radians(-90))
    img = pp.warp_to_plane(tex, n, 300.0, (256, 256), scale=0.004)
    back = pp.rectify_plane(img, n, 300.0, (256, 256), scale=0.004)
    for blob in label(tex > 0.5), label(back > 0.5):
        assert blob.max() == 2
    c_tex = [p.centroid for p in regionprops(label(tex > 0.5))]
    c_back = [p.centroid for p in regionprops(label(back > 0.5))]
    assert np.allclose(c_tex, c_back, atol=0.5)


def test_bad_inputs():
    with pytest.raises(ValueError, match="`slant`"):
        pp.normal_from_slant_tilt(2.0, 0.0)
    with pytest.raises(ValueError, match="non-zero"):
        pp.slant_tilt([0, 0, 0])
    with pytest.raises(ValueError, match="same direction"):
        pp.plane_from_vanishing_points([1.0, 2.0], [1.0, 2.0], 100.0)
    with pytest.raises(ValueError, match="v1 . v2 < 0"):
        pp.focal_from_orthogonal_vps([1.0, 0.0], [2.0, 0.0])
    with pytest.raises(ValueError, match="n_z > 0"):
        pp.plane_homography([1.0, 0, 0], 100.0, (10, 10), (10, 10), 1.0)
    with pytest.raises(ValueError, match="`normal`"):
        pp.plane_basis([1.0, 0])
    with pytest.raises(ValueError, match="`texture` must be 2-D"):
        pp.warp_to_plane(np.zeros(3), [0, 0, 1.0], 100.0, (8, 8))
    with pytest.raises(ValueError, match="`focal`"):
        pp.rectify_plane(np.zeros((8, 8)), [0, 0, 1.0], 0.0, (8, 8))
    with pytest.raises(TypeError, match="`at_infinity"):
        pp.plane_from_vanishing_points([1.0, 2.0], [3.0, 2.0], 100.0, at_infinity=(1, 0))

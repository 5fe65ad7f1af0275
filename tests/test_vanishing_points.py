"""The two-stage Hough for vanishing points (§6.5, Eqs. 6.14-6.19): analytic planes."""
import numpy as np
import pytest
from skimage.draw import line as draw_line
from skimage.transform import hough_line, hough_line_peaks

from cvlib.texture import plane as pp
from cvlib.texture import vanishing as vp
from cvlib.data.perspective import facade


def _lines_through(xv, n, rng, box=240):
    """n segments on random lines through xv, each with its centre inside the box."""
    out = []
    while len(out) < n:
        p = rng.uniform(-box, box, 2)
        d = p - xv
        if np.linalg.norm(d) < 1:
            continue
        d /= np.linalg.norm(d)
        g = np.array([-d[1], d[0]]) * rng.uniform(10, 30)
        out.append([*p, *g])
    return np.array(out)


def test_rtheta_and_foot_point_identities():
    rng = np.random.default_rng(0)
    xv = np.array([300.0, -120.0])
    seg = _lines_through(xv, 50, rng)
    r, theta, a = vp.segments_to_rtheta(seg)
    assert np.all((theta >= 0) & (theta < np.pi))
    assert np.allclose(a, r[:, None] * np.column_stack([np.cos(theta), np.sin(theta)]))
    # lines through x_v: a on the circle with diameter 0-x_v
    assert np.max(np.abs(np.sum(a * (a - xv), axis=1))) < 1e-7
    # after inversion: on the straight line b . x_v = k
    k = 1e5
    b = vp.invert_rtheta(a, k)
    assert np.max(np.abs(b @ xv - k)) / k < 1e-9
    # scaling or negating the gradient changes nothing
    seg2 = seg.copy()
    seg2[:, 2:] *= -3.0
    assert np.allclose(vp.segments_to_rtheta(seg2)[2], a)


def test_first_stage_agrees_with_skimage_hough_on_a_raster_line():
    img = np.zeros((200, 200), bool)
    # the line col cos 30 + row sin 30 = 60 (skimage's frame: x = col, y = row down)
    t = np.radians(30)
    rows = np.arange(200)
    cols = (60 - rows * np.sin(t)) / np.cos(t)
    ok = (cols >= 0) & (cols < 199)
    for r0, c0, r1, c1 in zip(rows[ok][:-1], cols[ok][:-1], rows[ok][1:], cols[ok][1:]):
        rr, cc = draw_line(int(r0), int(round(c0)), int(r1), int(round(c1)))
        img[rr, cc] = True
    h, angles, dists = hough_line(img, theta=np.linspace(-np.pi / 2, np.pi / 2, 360,
                                                         endpoint=False))
    _, ang, dist = hough_line_peaks(h, angles, dists, num_peaks=1)
    # the same line as one of our segments, in skimage's top-left y-down frame mapped to ours
    # (x = col, y = -row): normal (cos t, -sin t) in y-up, through the point (60 / cos t, 0);
    # folded into [0, pi) that is theta = 180 - 30 degrees with r = -60.
    seg = np.array([[60 / np.cos(t), 0.0, np.cos(t), -np.sin(t)]])
    r, theta, _ = vp.segments_to_rtheta(seg)
    assert abs(np.degrees(ang[0]) - 30) < 1 and abs(dist[0] - 60) < 1.5
    assert r[0] == pytest.approx(-dist[0], abs=1.5)
    assert np.degrees(theta[0]) == pytest.approx(180 - np.degrees(ang[0]), abs=1)


@pytest.mark.parametrize("seed", range(10))
def test_two_vanishing_points_recovered_within_one_percent(seed):
    rng = np.random.default_rng(seed)
    v1, v2 = np.array([300.0, -120.0]), np.array([-250.0, -90.0])
    seg = np.concatenate([_lines_through(v1, 20, rng), _lines_through(v2, 15, rng)])
    clutter = np.column_stack([rng.uniform(-240, 240, (4, 2)), rng.normal(0, 20, (4, 2))])
    out = vp.vanishing_points(np.concatenate([seg, clutter]), k=(512 * np.sqrt(2) / 2) ** 2)
    assert not out["at_infinity"].any()
    found = out["points"]
    for true in (v1, v2):
        err = np.min(np.linalg.norm(found - true, axis=1)) / np.linalg.norm(true)
        assert err < 0.01


def test_parallel_lines_give_a_direction_at_infinity():
    rng = np.random.default_rng(3)
    u = np.array([np.cos(0.4), np.sin(0.4)])
    g = np.array([-u[1], u[0]])
    pts = rng.uniform(-200, 200, (20, 2))
    seg = np.column_stack([pts, np.outer(rng.uniform(5, 20, 20), g)])
    out = vp.vanishing_points(seg, n_peaks=1)
    assert out["at_infinity"][0]
    assert abs(out["peaks"][0, 0]) <= out["rs"][1] - out["rs"][0]
    assert np.degrees(np.arccos(abs(out["points"][0] @ u))) < 0.2


@pytest.mark.parametrize("yaw,pitch", [(35, 0), (35, 10), (-25, -8)])
def test_facade_plane_from_hough_vanishing_points_within_a_degree(yaw, pitch):
    out = facade(yaw=np.radians(yaw), pitch=np.radians(pitch))
    res = vp.vanishing_points(out["segments"], k=(512 * np.sqrt(2) / 2) ** 2)
    plane = pp.plane_from_vanishing_points(res["points"][0], res["points"][1], out["focal"],
                                           at_infinity=tuple(res["at_infinity"]))
    err = np.degrees(np.arccos(np.clip(plane["normal"] @ out["normal"], -1, 1)))
    assert err < 1.0
    assert res["at_infinity"].tolist().count(True) == int(pitch == 0)


def test_segments_from_edges_find_the_window_edges():
    out = facade((256, 256), depth=50, n_rows=3, n_cols=4)
    seg = vp.segments_from_edges(out["image"], min_len=6)
    exact = out["segments"]
    # every exact window edge has an edge-derived segment near its centre, similar normal
    hits = 0
    for s in exact:
        d = np.linalg.norm(seg[:, :2] - s[:2], axis=1)
        j = np.argmin(d)
        cosang = abs(seg[j, 2:] @ s[2:]) / np.linalg.norm(seg[j, 2:]) / np.linalg.norm(s[2:])
        hits += d[j] < 3 and cosang > np.cos(np.radians(10))
    assert hits >= 0.8 * len(exact)


def test_hough_points_votes_along_the_sinusoid():
    acc, thetas, rs = vp.hough_points([[10.0, 0.0]], n_theta=4, n_r=21, r_max=10)
    # x cos t + y sin t at t = 0, 45, 90, 135 degrees: 10, 7.07, 0, -7.07
    assert [rs[np.argmax(acc[:, j])] for j in range(4)] == pytest.approx([10, 7, 0, -7])
    assert acc.sum() == 4


def test_bad_inputs():
    with pytest.raises(ValueError, match="shape \\(N, 4\\)"):
        vp.segments_to_rtheta(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="zero gradient"):
        vp.segments_to_rtheta([[1.0, 2.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="origin"):
        vp.invert_rtheta([[0.0, 0.0]], 1.0)
    with pytest.raises(ValueError, match="`k`"):
        vp.invert_rtheta([[1.0, 0.0]], -1.0)
    with pytest.raises(ValueError, match="`n_r` must be odd"):
        vp.hough_points([[1.0, 0.0]], n_r=400)
    with pytest.raises(ValueError, match="one entry per point"):
        vp.hough_points([[1.0, 0.0]], weights=[1.0, 2.0])
    with pytest.raises(ValueError, match="fewer than two segments"):
        vp.vanishing_points([[0.0, 0.0, 1.0, 0.0], [1.0, 5.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match="`n_peaks`"):
        vp.vanishing_points(np.ones((3, 4)), n_peaks=0)
    with pytest.raises(ValueError, match="`threshold`"):
        vp.segments_from_edges(np.zeros((8, 8)), threshold=2)
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        vp.segments_from_edges(np.zeros(8))
    with pytest.raises(ValueError, match="`segments` must be 2-D"):
        vp.segment_endpoints(np.zeros(4))

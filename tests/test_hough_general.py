"""The generalised Hough transform (Algorithm 4.3, Table 4.1) against analytic placements."""
import numpy as np
import pytest
from scipy import ndimage as ndi

import cvlib
from cvlib import hough
from cvlib.data.shapes import pond_scene, polygon_mask


@pytest.fixture(scope="module")
def pond_table():
    model = pond_scene((100, 100), (50, 50), sigma=1)
    return model, hough.build_rtable(model["image"], n_bins=64)


def test_rtable_reference_is_the_area_centroid_and_bins_cover_the_outline(pond_table):
    model, table = pond_table
    assert np.allclose(table.ref, model["reference"], atol=0.1)
    assert table.counts().sum() == len(table.points)
    # every stored displacement points from a boundary point to the reference
    k = int(np.argmax(table.counts()))
    pts = table.points[hough.orientation_bin(cvlib.edges.gradient(model["image"])[1][
        tuple(table.points.astype(int).T)], 64) == k]
    assert np.allclose(np.sort(table.ref - pts, axis=0), np.sort(table.entries[k], axis=0))
    rows = table.as_table(n_show=2)
    assert len(rows) == int((table.counts() > 0).sum()) and all(len(r) == 3 for r in rows)


def test_dark_shapes_get_the_same_reference_and_opposite_orientations(pond_table):
    model, table = pond_table
    dark = hough.build_rtable(1 - model["image"], n_bins=64)
    assert np.allclose(dark.ref, table.ref)
    k = np.flatnonzero(table.counts())[0]
    assert len(dark.entries[(k + 32) % 64]) > 0          # phi + pi: the opposite bin


def test_unrotated_accumulator_is_a_sum_of_per_orientation_correlations(pond_table):
    """With theta = 0, S = 1: A = sum_k E_k convolved with the kernel of bin k's displacements."""
    _, table = pond_table
    scene = pond_scene((120, 140), (60, 75), sigma=1)
    s, phi = cvlib.edges.gradient(scene["image"])
    thr = 0.3 * s.max()
    A = hough.generalized_hough(s, phi, table, mag_thresh=thr)[0, 0]
    bins = hough.orientation_bin(phi, 64)
    ref = np.zeros_like(A)
    for k, d in enumerate(table.entries):
        if len(d) == 0:
            continue
        off = (np.sign(d) * np.floor(np.abs(d) + 0.5)).astype(int)   # halves away from zero
        R = int(np.abs(off).max())
        K = np.zeros((2 * R + 1, 2 * R + 1))
        np.add.at(K, (off[:, 0] + R, off[:, 1] + R), 1)
        E = ((s > thr) & (bins == k)).astype(float)
        ref += ndi.convolve(E, K, mode="constant")
    assert np.allclose(A, ref)


def _one_vote_at_a_time(s, phi, table, thr, scales, rotations, tol_bins, weights=None):
    """Algorithm 4.3 as printed: every edge point, rotation, scale and table entry in turn."""
    M, N = s.shape
    n = table.n_bins
    A = np.zeros((len(scales), len(rotations), M, N))
    for r, c in zip(*np.nonzero(s > thr)):
        for j, theta in enumerate(rotations):
            k0 = int(np.floor((phi[r, c] - theta + np.pi) / (2 * np.pi) * n)) % n
            ks = {(k0 + t) % n for t in range(-tol_bins, tol_bins + 1)}
            for k in ks:
                for dr, dc in table.entries[k]:
                    # d rotated by theta in the (x = col, y = row) plane
                    rr = np.sin(theta) * dc + np.cos(theta) * dr
                    rc = np.cos(theta) * dc - np.sin(theta) * dr
                    for i, S in enumerate(scales):
                        tr, tc = r + S * rr, c + S * rc
                        vr = int(np.sign(tr) * np.floor(abs(tr) + 0.5))   # halves away from 0
                        vc = int(np.sign(tc) * np.floor(abs(tc) + 0.5))
                        if 0 <= vr < M and 0 <= vc < N:
                            A[i, j, vr, vc] += 1.0 if weights is None else weights[r, c]
    return A


@pytest.mark.parametrize("tol_bins, n_bins", [(0, 16), (1, 16), (3, 6)])
def test_accumulator_equals_voting_one_entry_at_a_time(tol_bins, n_bins):
    # rotations, scales, neighbouring bins (all of them, each once, when 2 tol + 1 > n_bins)
    model = pond_scene((24, 24), (12, 12), scale=0.15, sigma=1)
    table = hough.build_rtable(model["image"], n_bins=n_bins)
    scene = pond_scene((30, 36), (14, 19), scale=0.15, rotation=0.5, sigma=1)
    s, phi = cvlib.edges.gradient(scene["image"])
    thr = 0.4 * s.max()
    scales, rotations = (0.8, 1.25), (0.0, -0.7)
    A = hough.generalized_hough(s, phi, table, mag_thresh=thr, scales=scales,
                                rotations=rotations, tol_bins=tol_bins)
    expected = _one_vote_at_a_time(s, phi, table, thr, scales, rotations, tol_bins)
    assert A.sum() > 0 and np.array_equal(A, expected)
    w = np.random.default_rng(1).random(s.shape)
    Aw = hough.generalized_hough(s, phi, table, mag_thresh=thr, scales=scales,
                                 rotations=rotations, tol_bins=tol_bins, weights=w)
    expected = _one_vote_at_a_time(s, phi, table, thr, scales, rotations, tol_bins, w)
    assert np.allclose(Aw, expected, rtol=1e-12, atol=1e-12)


def test_pond_rotated_and_scaled_is_found_at_the_true_pose(pond_table):
    _, table = pond_table
    scene = pond_scene((200, 260), (100, 130), scale=1.2, rotation=np.deg2rad(20), sigma=1)
    s, phi = cvlib.edges.gradient(scene["image"])
    rotations = np.deg2rad(np.arange(0, 45, 5))
    scales = [0.8, 1.0, 1.2]
    A = hough.generalized_hough(s, phi, table, mag_thresh=0.3 * s.max(), scales=scales,
                                rotations=rotations, tol_bins=1)
    i, j, r, c = np.unravel_index(np.argmax(A), A.shape)
    assert scales[i] == 1.2 and np.isclose(rotations[j], np.deg2rad(20))
    assert np.hypot(r - scene["reference"][0], c - scene["reference"][1]) <= 1.0
    # the model drawn at the found pose lies on the scene's outline
    placed = hough.place_model(table, (r, c), scales[i], rotations[j])
    dist = ndi.distance_transform_edt(~(s > 0.3 * s.max()))
    inside = np.all((placed >= 0) & (placed < np.array(s.shape) - 1), axis=1)
    assert np.median(dist[tuple(np.round(placed[inside]).astype(int).T)]) <= 1.0


def test_unrotated_copy_found_within_a_pixel(pond_table):
    _, table = pond_table
    scene = pond_scene((160, 200), (70, 120), sigma=1, noise=0.02, seed=3)
    s, phi = cvlib.edges.gradient(scene["image"])
    A = hough.generalized_hough(s, phi, table, mag_thresh=0.3 * s.max())
    r, c = np.unravel_index(np.argmax(A[0, 0]), A.shape[2:])
    assert np.hypot(r - scene["reference"][0], c - scene["reference"][1]) <= 1.0


def test_reading_the_table_at_phi_instead_of_phi_minus_theta_fails(pond_table):
    """The book's extended step 2.2a reads r(phi); only phi - theta finds a rotated shape."""
    _, table = pond_table
    scene = pond_scene((200, 260), (100, 130), rotation=np.deg2rad(40), sigma=1)
    s, phi = cvlib.edges.gradient(scene["image"])
    theta = np.deg2rad(40)
    right = hough.generalized_hough(s, phi, table, mag_thresh=0.3 * s.max(), rotations=[theta],
                                    tol_bins=1)[0, 0]
    # the printed reading: look up phi itself (rotate the gradients back first, then rotate d)
    wrong = hough.generalized_hough(s, phi + theta, table, mag_thresh=0.3 * s.max(),
                                    rotations=[theta], tol_bins=1)[0, 0]
    assert right.max() > 2 * wrong.max()


def test_exact_hexagon_normals_fill_six_bins():
    L = 15.0
    corners = np.array([[L * np.sin(t), L * np.cos(t)] for t in np.arange(6) * np.pi / 3])
    pts, phis = [], []
    for k in range(6):
        p, q = corners[k], corners[(k + 1) % 6]
        mid = (p + q) / 2
        for t in np.linspace(0.05, 0.95, 10):
            pts.append(p + t * (q - p))
            phis.append(np.arctan2(-mid[0], -mid[1]))   # inward normal (bright interior)
    table = hough.build_rtable(points=np.array(pts), phi=np.array(phis), ref=[0, 0], n_bins=72)
    assert int((table.counts() > 0).sum()) == 6


@pytest.mark.parametrize("call, exc, match", [
    (lambda: hough.build_rtable(), ValueError, "exactly one of `model`"),
    (lambda: hough.build_rtable(np.zeros((5, 5))), ValueError, "constant"),
    (lambda: hough.build_rtable(points=[[0, 0]]), ValueError, "`phi` is needed"),
    (lambda: hough.build_rtable(points=[[0, 0]], phi=[0, 1]), ValueError, "`phi` must have one"),
    (lambda: hough.build_rtable(np.eye(5), n_bins=0), ValueError, "`n_bins`"),
    (lambda: hough.build_rtable(np.eye(5), mag_frac=1.5), ValueError, "`mag_frac`"),
    (lambda: hough.build_rtable(points=[[0, 0]], phi=[0], ref=[1, 2, 3]), ValueError, "`ref`"),
    (lambda: hough.generalized_hough(np.ones((4, 4)), np.ones((4, 4)), "table"), TypeError,
     "`rtable` must be an RTable"),
    (lambda: hough.generalized_hough(np.ones((4, 4)), np.ones((4, 4)),
                                     hough.build_rtable(points=[[0, 0]], phi=[0]), scales=[0]),
     ValueError, "`scales` must be > 0"),
    (lambda: hough.generalized_hough(np.ones((4, 4)), np.ones((4, 4)),
                                     hough.build_rtable(points=[[0, 0]], phi=[0]), tol_bins=-1),
     ValueError, "`tol_bins`"),
    (lambda: hough.place_model("t", (0, 0)), TypeError, "`rtable`"),
    (lambda: hough.orientation_bin([0.0], 0), ValueError, "`n_bins`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_polygon_mask_matches_area():
    sq = polygon_mask((20, 20), [[2.5, 2.5], [2.5, 12.5], [12.5, 12.5], [12.5, 2.5]])
    assert sq.sum() == 100

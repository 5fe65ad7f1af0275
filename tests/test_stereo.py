"""Stereo (§3.4): triangulation against known geometry, area matching and cooperative stereo
against the known disparities of random-dot stereograms."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import cvlib
from cvlib import stereo
from cvlib.data.random_dots import random_dot_stereogram


# --- triangulation ----------------------------------------------------------------------------

def test_triangulate_parallel_inverts_projection():
    rng = np.random.default_rng(0)
    P = rng.uniform([-2, -1, 3], [2, 1, 10], size=(50, 3))
    f, B = 700.0, 0.12
    xl, y = f * P[:, 0] / P[:, 2], f * P[:, 1] / P[:, 2]
    xr = f * (P[:, 0] - B) / P[:, 2]          # right camera at (B, 0, 0)
    X, Y, Z = stereo.triangulate_parallel(xl, xr, y, f, B)
    np.testing.assert_allclose(np.column_stack([X, Y, Z]), P, rtol=1e-12)


def _project(P, center, rot, f):
    cam = (P - center) @ rot.T
    return f * cam[:, :2] / cam[:, 2:3]


def test_general_two_camera_triangulation_recovers_points():
    rng = np.random.default_rng(1)
    P = rng.uniform([-1, -1, 4], [1, 1, 8], size=(40, 3))
    f = 500.0
    c1, R1 = np.zeros(3), np.eye(3)
    c2 = np.array([0.5, 0.1, -0.2])
    R2 = Rotation.from_euler("xyz", [2.0, -6.0, 1.5], degrees=True).as_matrix()
    o1, d1 = stereo.line_of_sight(_project(P, c1, R1, f), f, c1, R1)
    o2, d2 = stereo.line_of_sight(_project(P, c2, R2, f), f, c2, R2)
    point, gap = stereo.triangulate_rays(o1, d1, o2, d2)
    assert np.abs(point - P).max() < 1e-9
    assert gap.max() < 1e-9


def test_triangulation_agrees_with_opencv():
    cv2 = pytest.importorskip("cv2")
    rng = np.random.default_rng(2)
    P = rng.uniform([-1, -1, 4], [1, 1, 8], size=(10, 3))
    f = 400.0
    c2, R2 = np.array([0.3, 0.0, 0.0]), Rotation.from_euler("y", -4, degrees=True).as_matrix()
    K = np.diag([f, f, 1.0])
    M1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    M2 = K @ np.hstack([R2, (-R2 @ c2)[:, None]])
    x1, x2 = _project(P, np.zeros(3), np.eye(3), f), _project(P, c2, R2, f)
    X = cv2.triangulatePoints(M1, M2, x1.T.copy(), x2.T.copy())
    theirs = (X[:3] / X[3]).T
    ours, _ = stereo.triangulate_rays(*stereo.line_of_sight(x1, f), *stereo.line_of_sight(x2, f, c2, R2))
    np.testing.assert_allclose(ours, theirs, atol=1e-6)


def test_ray_plane_finds_ground_points():
    rng = np.random.default_rng(3)
    P = np.column_stack([rng.uniform(-3, 3, 20), np.full(20, 1.6), rng.uniform(2, 20, 20)])
    f = 300.0
    xy = f * P[:, :2] / P[:, 2:]
    c, d = stereo.line_of_sight(xy, f)
    np.testing.assert_allclose(stereo.ray_plane(c, d, [0, 1, 0], 1.6), P, atol=1e-9)
    with pytest.raises(ValueError, match="behind"):
        stereo.ray_plane([0, 0, 0], [0, -1, 1], [0, 1, 0], 1.6)


@settings(max_examples=30, deadline=None)
@given(st.floats(-5, 5), st.floats(0.1, 3.0), st.floats(0.0, 2.0))
def test_skew_lines_gap_is_their_distance(z_offset, gap_true, x0):
    """Line 1 along x at height 0; line 2 along y at height `gap_true`: closest points known."""
    point, gap = stereo.triangulate_rays([x0, 0, z_offset], [1, 0, 0],
                                         [0, 1, z_offset + gap_true], [0, 1, 0])
    assert gap[0] == pytest.approx(gap_true, rel=1e-9)
    np.testing.assert_allclose(point[0], [0, 0, z_offset + gap_true / 2], atol=1e-9)


# --- random-dot stereograms -------------------------------------------------------------------

def test_random_dot_stereogram_is_a_shifted_copy_with_fresh_strip():
    s = random_dot_stereogram()
    assert s.left.dtype == bool and abs(s.left.mean() - 0.5) < 0.02
    np.testing.assert_array_equal(s.right[32:96, 28:92], s.left[32:96, 32:96])  # patch moved
    np.testing.assert_array_equal(s.right[:32], s.left[:32])                    # background
    assert np.all(s.disparity[32:96, 32:96] == 4) and s.disparity.sum() == 4 * 64 * 64
    occ_r, occ_c = np.nonzero(s.occluded)  # background columns hidden behind the square
    assert np.array_equal(np.unique(occ_c), np.arange(28, 32)) and len(occ_r) == 64 * 4
    # the uncovered strip is not the background it replaced
    assert not np.array_equal(s.right[32:96, 92:96], s.left[32:96, 92:96])
    assert cvlib.data.random_dot_stereogram(seed=0).left.tobytes() == s.left.tobytes()


def test_nested_stereogram_visible_pixels_match_at_their_disparity():
    s = random_dot_stereogram(regions=[((32, 96, 32, 96), 2), ((48, 80, 48, 80), 4)], seed=3)
    r, c = np.nonzero(~s.occluded)
    np.testing.assert_array_equal(s.left[r, c], s.right[r, c - s.disparity[r, c]])


# --- area correlation -------------------------------------------------------------------------

@pytest.mark.parametrize("metric", ["ncc", "ssd"])
def test_block_match_recovers_rds_disparity(metric):
    s = random_dot_stereogram()
    d = stereo.block_match(s.left, s.right, window=7, d_min=0, d_max=16, metric=metric)
    keep = ~s.occluded
    keep[:3], keep[-3:], keep[:, :19], keep[:, -3:] = False, False, False, False
    assert (d == s.disparity)[keep].mean() >= 0.95


def test_block_match_ncc_equals_brute_force_at_sample_pixels():
    rng = np.random.default_rng(4)
    left, right = rng.random((20, 30)), rng.random((20, 30))
    d = stereo.block_match(left, right, window=5, d_min=0, d_max=6, metric="ncc")
    for (r, c) in [(10, 12), (5, 20), (14, 8)]:
        a = left[r - 2:r + 3, c - 2:c + 3].ravel()
        scores = [np.corrcoef(a, right[r - 2:r + 3, c - k - 2:c - k + 3].ravel())[0, 1]
                  for k in range(7)]
        assert d[r, c] == int(np.argmax(scores))


def test_block_match_agrees_with_opencv_stereobm_on_rds():
    cv2 = pytest.importorskip("cv2")
    s = random_dot_stereogram()
    bm = cv2.StereoBM_create(numDisparities=16, blockSize=15)
    theirs = bm.compute((s.left * 255).astype(np.uint8), (s.right * 255).astype(np.uint8)) / 16
    ours = stereo.block_match(s.left, s.right, window=15, d_max=15)
    assert np.median(theirs[40:88, 40:88]) == np.median(ours[40:88, 40:88]) == 4


def test_block_match_on_motorcycle_beats_chance():
    l, r, truth = cvlib.data.stereo_motorcycle()
    grey = lambda im: im[::2, ::2] @ np.array([0.2125, 0.7154, 0.0721])
    d = stereo.block_match(grey(l), grey(r), window=7, d_max=32)
    ok = np.isfinite(truth[::2, ::2])
    bad = np.mean(np.abs(d - truth[::2, ::2] / 2)[ok] > 1)
    assert bad < 0.3   # a constant guess at the median disparity is wrong on ~90%


def test_candidate_matches_fig_3_24():
    pairs, d, counts = stereo.candidate_matches([0, 2, 5, 6], [-2, 0, 3, 4])
    assert len(pairs) == 16 and counts[2.0] == 4
    assert all(n < 4 for k, n in counts.items() if k != 2.0)


# --- cooperative stereo -----------------------------------------------------------------------

def _brute_force_update(C, C0, eps, T, rule):
    """One update of Eq. 3.34 written straight from the set definitions, node by node."""
    D, H, W = C.shape
    new = np.zeros_like(C)
    for d in range(D):
        for y in range(H):
            for x in range(W):
                s = th = 0
                for dp in range(D):
                    for yp in range(H):
                        for xp in range(W):
                            in_s, in_t = rule(x, y, d, xp, yp, dp)
                            s += in_s * C[dp, yp, xp]
                            th += in_t * C[dp, yp, xp]
                new[d, y, x] = s - eps * th + C0[d, y, x] > T
    return new


RULES = {
    "corrected": lambda x, y, d, xp, yp, dp: (
        abs(x - xp) <= 1 and abs(y - yp) <= 1 and d == dp and (x, y) != (xp, yp),
        abs(x - xp) <= 1 and y == yp and abs(d - dp) == 1),
    "printed": lambda x, y, d, xp, yp, dp: (
        abs(x - xp) <= 1 and y == yp and d == dp,
        abs(x - xp) <= 1 and y == yp and abs(d - dp) == 1),
    "lines_of_sight": lambda x, y, d, xp, yp, dp: (
        abs(x - xp) <= 2 and abs(y - yp) <= 2 and d == dp and (x, y) != (xp, yp),
        y == yp and dp != d and (x == xp or xp - dp == x - d)),
}


@pytest.mark.parametrize("variant", sorted(RULES))
def test_one_update_equals_the_set_definitions(variant):
    rng = np.random.default_rng(5)
    left, right = rng.random((6, 7)) < 0.5, rng.random((6, 7)) < 0.5
    _, _, hist = stereo.marr_poggio(left, right, d_range=(-1, 2), variant=variant, eps=1.5,
                                    T=2.0, n_iter=2, return_history=True)
    C0 = hist[0]
    # C0 from its definition: left(y, x) == right(y, x - d), 0 outside
    for k, d in enumerate(range(-1, 3)):
        for y in range(6):
            for x in range(7):
                expect = 0 <= x - d < 7 and left[y, x] == right[y, x - d]
                assert C0[k, y, x] == expect
    for n in (1, 2):
        np.testing.assert_array_equal(
            hist[n], _brute_force_update(hist[n - 1], C0, 1.5, 2.0, RULES[variant]))


@pytest.fixture(scope="module")
def rds64():
    return random_dot_stereogram((64, 64), [((16, 48, 16, 48), 2)], seed=0)


def test_marr_poggio_corrected_reaches_spec_accuracy_and_improves(rds64):
    s = rds64
    _, C, hist = stereo.marr_poggio(s.left, s.right, (-3, 3), return_history=True)
    scores = [stereo.unique_correct_fraction(c, s.disparity, (-3, 3)) for c in hist]
    assert scores[10] >= 0.85
    assert scores[10] >= scores[3]
    assert all(b >= a for a, b in zip(scores, scores[1:]))   # monotone, as the spec measured
    assert scores[0] < 0.05                                   # C0 alone is ambiguous


@pytest.mark.parametrize("kwargs", [dict(variant="printed"), dict(eps=0.0), dict(T=3.0),
                                    dict(T=5.0), dict(match="dots"),
                                    dict(variant="lines_of_sight", eps=2.0, T=3.0)])
def test_marr_poggio_wrong_parameters_fail(rds64, kwargs):
    _, C = stereo.marr_poggio(rds64.left, rds64.right, (-3, 3), **kwargs)
    assert stereo.unique_correct_fraction(C, rds64.disparity, (-3, 3)) < 0.85


def test_marr_poggio_printed_variant_goes_dark(rds64):
    _, C = stereo.marr_poggio(rds64.left, rds64.right, (-3, 3), variant="printed", n_iter=1)
    assert not C.any()


def test_marr_poggio_dots_matching_needs_lower_threshold(rds64):
    _, C = stereo.marr_poggio(rds64.left, rds64.right, (-3, 3), match="dots", T=3.0)
    assert stereo.unique_correct_fraction(C, rds64.disparity, (-3, 3)) > 0.8


def test_marr_poggio_disparity_readout_and_early_stop(rds64):
    disp, C, hist = stereo.marr_poggio(rds64.left, rds64.right, (-3, 3), n_iter=40,
                                       min_changes=60, return_history=True)
    assert len(hist) < 41
    inner = disp[20:44, 20:44]
    assert np.mean(inner == 2) > 0.95
    assert np.mean(disp[3:12, 3:60] == 0) > 0.9
    np.testing.assert_array_equal(stereo.read_disparity(C, (-3, 3)), disp)
    first = stereo.read_disparity(hist[1], (-3, 3))
    assert np.mean(first[20:44, 20:44] == 2) < np.mean(inner == 2)


def test_wedding_cake_fig_3_26():
    s = random_dot_stereogram(regions=[((32, 96, 32, 96), 2), ((48, 80, 48, 80), 4)])
    _, C = stereo.marr_poggio(s.left, s.right, (-1, 6))
    assert stereo.unique_correct_fraction(C, s.disparity, (-1, 6)) > 0.9


# --- bad input --------------------------------------------------------------------------------

B = np.zeros((8, 8), bool)


@pytest.mark.parametrize("call, exc, match", [
    (lambda: stereo.triangulate_parallel(1.0, 2.0, 0.0, 100.0, 0.1), ValueError, "disparity"),
    (lambda: stereo.triangulate_parallel(2.0, 1.0, 0.0, -1.0, 0.1), ValueError, "`f` must be > 0"),
    (lambda: stereo.triangulate_parallel(2.0, 1.0, 0.0, 1.0, 0.0), ValueError, "`baseline`"),
    (lambda: stereo.triangulate_parallel([2, 3], [1, 1, 1], 0, 1.0, 1.0), ValueError, "broadcast"),
    (lambda: stereo.triangulate_parallel("a", 1.0, 0.0, 1.0, 1.0), TypeError, "`xl`"),
    (lambda: stereo.line_of_sight([1, 2, 3], 1.0), ValueError, "`xy`"),
    (lambda: stereo.line_of_sight([1, 2], 1.0, rotation=2 * np.eye(3)), ValueError, "orthonormal"),
    (lambda: stereo.line_of_sight([1, 2], 1.0, center=[0, 0]), ValueError, "`center`"),
    (lambda: stereo.ray_plane([0, 0, 0], [1, 0, 0], [0, 1, 0], 1.0), ValueError, "parallel"),
    (lambda: stereo.ray_plane([0, 0, 0], [1, 0, 0], [0, 0, 0], 1.0), ValueError, "`normal`"),
    (lambda: stereo.ray_plane([0, 0, 0], [1, 0, 0], [0, 1, 0], "a"), TypeError, "`offset`"),
    (lambda: stereo.triangulate_rays([0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]), ValueError,
     "parallel"),
    (lambda: stereo.triangulate_rays([0, 0], [1, 0, 0], [0, 1, 0], [0, 1, 0]), ValueError, "`c1`"),
    (lambda: stereo.block_match(np.ones((8, 8)), np.ones((8, 9))), ValueError, "same shape"),
    (lambda: stereo.block_match(np.ones((8, 8)), np.ones((8, 8)), window=4), ValueError, "odd"),
    (lambda: stereo.block_match(np.ones((8, 8)), np.ones((8, 8)), d_min=3, d_max=1), ValueError,
     "`d_max`"),
    (lambda: stereo.block_match(np.ones((8, 8)), np.ones((8, 8)), d_max=8), ValueError, "width"),
    (lambda: stereo.block_match(np.ones((8, 8)), np.ones((8, 8)), d_max=2, metric="sad"), ValueError,
     "`metric`"),
    (lambda: stereo.candidate_matches([[1, 2]], [1]), ValueError, "`xl` must be 1-D"),
    (lambda: stereo.cooperative_sets("book"), ValueError, "`variant`"),
    (lambda: stereo.marr_poggio(B, B, d_range=(2, 1)), ValueError, "`d_range`"),
    (lambda: stereo.marr_poggio(B, B, d_range=(0, 9)), ValueError, "width"),
    (lambda: stereo.marr_poggio(B, np.ones((8, 8), float)), TypeError, "`right`"),
    (lambda: stereo.marr_poggio(B, B, eps=-1), ValueError, "`eps`"),
    (lambda: stereo.marr_poggio(B, B, n_iter=-1), ValueError, "`n_iter`"),
    (lambda: stereo.marr_poggio(B, B, match="dot"), ValueError, "`match`"),
    (lambda: stereo.marr_poggio(B, B, min_changes=1.5), TypeError, "`min_changes`"),
    (lambda: stereo.unique_correct_fraction(np.zeros((3, 8, 8), bool), np.zeros((8, 8), int),
                                            (0, 3)), ValueError, "`d_range`"),
    (lambda: stereo.unique_correct_fraction(np.zeros((3, 8, 8), bool), np.zeros((8, 7), int),
                                            (0, 2)), ValueError, "`truth`"),
    (lambda: stereo.unique_correct_fraction(np.zeros((3, 8, 8), bool), np.zeros((8, 8), int),
                                            (0, 2), margin=4), ValueError, "`margin`"),
    (lambda: stereo.read_disparity(np.zeros((3, 4, 4), bool), (0, 1)), ValueError, "`d_range`"),
    (lambda: stereo.read_disparity(np.zeros((4, 4), bool), (0, 1)), ValueError, "`C` must be 3-D"),
    (lambda: random_dot_stereogram(density=1.0), ValueError, "`density`"),
    (lambda: random_dot_stereogram(regions=[((0, 200, 0, 10), 2)]), ValueError, "inside"),
    (lambda: random_dot_stereogram(regions=[(0, 10)]), TypeError, "regions"),
    (lambda: random_dot_stereogram(shape=(1, 5)), ValueError, "`shape"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

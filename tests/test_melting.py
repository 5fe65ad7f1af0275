"""cvlib.regions.melting: the supergrid, directed cracks, merge/split, boundary melting (§5.4.2)."""
from collections import Counter

import numpy as np
import pytest
import skimage.segmentation
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

import cvlib
from cvlib.regions import melting as M
from cvlib import regions as R


def edge_set(arr):
    return Counter(tuple(map(tuple, e)) for e in np.asarray(arr).tolist())


def shoelace(edges):
    """Signed area in the frame x = j, y = -i, summed over directed unit edges."""
    e = np.asarray(edges, float)
    x0, y0, x1, y1 = e[:, 0, 1], -e[:, 0, 0], e[:, 1, 1], -e[:, 1, 0]
    return 0.5 * np.sum(x0 * y1 - x1 * y0)


def with_hole():
    lab = np.ones((7, 8), int)
    lab[2:5, 3:6] = 2
    lab[:, 7] = 3
    return lab


@pytest.mark.parametrize("labels", [with_hole(), cvlib.data.voronoi_labels(shape=(24, 30), n=9)])
def test_supergrid_cracks_match_find_boundaries(labels):
    S = M.supergrid(labels)
    assert S.shape == (2 * labels.shape[0] + 1, 2 * labels.shape[1] + 1)
    sub = skimage.segmentation.find_boundaries(labels, mode="subpixel")
    crack = np.zeros(sub.shape, bool)
    crack[0::2, 1::2] = crack[1::2, 0::2] = True           # (even, odd) and (odd, even)
    inner = S[1:-1, 1:-1]
    assert np.array_equal((inner == M.CRACK_BOUNDARY) & crack, sub & crack)
    assert np.all(S[1::2, 1::2] == M.PIXEL) and np.all(S[::2, ::2] == M.VERTEX)
    assert np.all(S[0, 1::2] == M.CRACK_BOUNDARY) and np.all(S[1::2, -1] == M.CRACK_BOUNDARY)


@pytest.mark.parametrize("labels", [with_hole(), cvlib.data.voronoi_labels(shape=(24, 30), n=9),
                                    np.random.default_rng(0).integers(1, 4, (9, 9))])
def test_directed_cracks_are_closed_loops_with_pixel_count_area(labels):
    cracks = M.directed_cracks(labels)
    for k, e in cracks.items():
        outdeg = Counter(map(tuple, e[:, 0].tolist()))
        indeg = Counter(map(tuple, e[:, 1].tolist()))
        assert outdeg == indeg
        assert np.all(np.abs(e[:, 0] - e[:, 1]).sum(1) == 1)
        assert shoelace(e) == np.sum(labels == k)
        # in (col, row) coordinates the same loops have negative signed area
        xy = e[..., ::-1].astype(float)
        assert 0.5 * np.sum(xy[:, 0, 0] * xy[:, 1, 1] - xy[:, 1, 0] * xy[:, 0, 1]) < 0
    assert sum(len(e) for e in cracks.values()) == sum(R.crack_perimeters(labels).values())


def test_hole_has_one_positive_and_one_negative_loop():
    lab = with_hole()
    e = M.directed_cracks(lab)[1]
    inner = [x for x in e.tolist() if 2 <= min(x[0][0], x[1][0]) and max(x[0][0], x[1][0]) <= 5
             and 3 <= min(x[0][1], x[1][1]) and max(x[0][1], x[1][1]) <= 6]
    assert len(inner) == 12 and shoelace(inner) == -9


def test_outside_region_gets_the_reversed_border():
    lab = with_hole()
    out = M.directed_cracks(lab, outside=-1)[-1]
    assert len(out) == 2 * (7 + 8) and shoelace(out) == -lab.size


@pytest.mark.parametrize("seed", range(3))
def test_merge_equals_rebuild_from_relabelled_image(seed):
    lab = cvlib.data.voronoi_labels(shape=(20, 20), n=8, seed=seed)
    cb = M.CrackBoundary(lab)
    rng = np.random.default_rng(seed)
    for _ in range(4):
        i, j = list(R.common_boundaries(cb.to_labels()))[rng.integers(len(
            R.common_boundaries(cb.to_labels())))]
        I = R.common_boundaries(cb.to_labels())[(i, j)]
        assert cb.merge(i, j) == I
        rebuilt = M.directed_cracks(cb.to_labels())
        assert set(rebuilt) == set(cb.edges)
        for k in rebuilt:
            assert edge_set(rebuilt[k]) == Counter(cb.edges[k])


def test_split_inserts_opposite_pairs():
    lab = np.ones((6, 6), int)
    cb = M.CrackBoundary(lab)
    path = [(0, 3), (1, 3), (2, 3), (3, 3), (3, 4), (4, 4), (5, 4), (6, 4)]   # top to bottom
    new = cb.split(1, path)
    expect = lab.copy()
    expect[:3, 3:] = 2
    expect[3:, 4:] = 2
    assert new == 2 and np.array_equal(cb.to_labels(), expect)
    rebuilt = M.directed_cracks(expect)
    for k in rebuilt:
        assert edge_set(rebuilt[k]) == Counter(cb.edges[k])
    cb.merge(1, 2)
    assert Counter(cb.edges[1]) == edge_set(M.directed_cracks(lab)[1])


def test_split_rejects_bad_paths():
    cb = M.CrackBoundary(np.ones((4, 4), int))
    with pytest.raises(ValueError, match="must cut region 1 in two"):
        cb.split(1, [(1, 1), (1, 2)])
    with pytest.raises(ValueError, match="one crack at a time"):
        cb.split(1, [(1, 1), (1, 3)])
    with pytest.raises(ValueError, match="is not inside region 1"):
        cb.split(1, [(0, 1), (0, 2)])
    with pytest.raises(ValueError, match="`label` must be a region label"):
        cb.split(5, [(1, 1), (1, 2)])
    with pytest.raises(ValueError, match="`i` and `j` must be different"):
        cb.merge(1, 1)
    with pytest.raises(ValueError, match="`j` must be a region label"):
        cb.merge(1, 9)


# --- boundary melting -------------------------------------------------------------------------

def test_weak_counts_by_brute_force_and_strictness():
    rng = np.random.default_rng(1)
    f = rng.integers(0, 4, (8, 9)).astype(float)
    lab = rng.integers(1, 4, (8, 9))
    expect = {}
    for r in range(8):
        for c in range(9):
            for r2, c2 in ((r + 1, c), (r, c + 1)):
                if r2 < 8 and c2 < 9 and lab[r, c] != lab[r2, c2]:
                    key = tuple(sorted((int(lab[r, c]), int(lab[r2, c2]))))
                    expect[key] = expect.get(key, 0) + (abs(f[r, c] - f[r2, c2]) < 2)
    assert M.weak_counts(f, lab, 2.0) == dict(sorted(expect.items()))


def test_literal_step_one_is_the_weak_crack_components_and_freezes_the_rest():
    f = np.random.default_rng(2).random((20, 20))
    T1 = 0.2
    h, w = f.shape
    idx = np.arange(h * w).reshape(h, w)
    a = np.r_[idx[:, :-1][np.abs(np.diff(f, axis=1)) < T1], idx[:-1][np.abs(np.diff(f, axis=0)) < T1]]
    b = np.r_[idx[:, 1:][np.abs(np.diff(f, axis=1)) < T1], idx[1:][np.abs(np.diff(f, axis=0)) < T1]]
    comp = connected_components(coo_matrix((np.ones(len(a)), (a, b)), shape=(h * w,) * 2),
                                directed=False)[1].reshape(h, w)
    labels, history = M.boundary_melting(f, T1, T0=None, return_history=True)
    assert R.same_partition(labels, comp)
    assert history == []                # W = 0 on every boundary: steps 2 and 3 never fire


def replay_and_check(f, T1, labels0, history, T2):
    """Recompute W, I and the perimeters from scratch before each recorded merge."""
    lab = labels0.copy()
    for h in history:
        i, j = h["kept"], h["removed"]
        P = R.crack_perimeters(lab)
        I = R.common_boundaries(lab)[(min(i, j), max(i, j))]
        W = M.weak_counts(f, lab, T1)[(min(i, j), max(i, j))]
        assert (h["W"], h["I"], h["P_kept"], h["P_removed"]) == (W, I, P[i], P[j])
        lab[lab == j] = i
        assert R.crack_perimeters(lab)[i] == P[i] + P[j] - 2 * I == h["P_union"]
        if h["step"] == 2:
            p_min, p_max = min(P[i], P[j]), max(P[i], P[j])
            assert W / min(P[i], P[j]) >= T2
            assert I / T2 >= W / T2 >= p_min                      # Exercise 5.2 (a)
            assert h["P_union"] <= p_max + I * (1 / T2 - 2) + 1e-9  # Exercise 5.2 (b)
    return lab


@pytest.mark.parametrize("seed", range(3))
def test_melting_bookkeeping_and_fixed_point(seed):
    rng = np.random.default_rng(seed)
    f = np.round(np.kron(rng.random((4, 4)), np.ones((6, 6))) * 4 + rng.normal(0, 0.3, (24, 24)))
    T1, T2, T3 = 1.5, 0.5, 0.75
    labels, history = M.boundary_melting(f, T1, T2, T3, return_history=True)
    labels0 = R.grey_blob_colouring(f, 0)
    final = replay_and_check(f, T1, labels0, history, T2)
    assert R.same_partition(final, labels) and R.is_partition(labels)
    W, I = M.weak_counts(f, labels, T1), R.common_boundaries(labels)
    assert all(W[p] / I[p] < T3 for p in I)                       # step 3 is a fixed point
    steps = [h["step"] for h in history]
    assert steps == sorted(steps) and 2 in steps
    only2 = M.boundary_melting(f, T1, T2, T3=1e9)                 # step 2 alone: fixed point
    P, W = R.crack_perimeters(only2), M.weak_counts(f, only2, T1)
    assert all(W[(i, j)] / min(P[i], P[j]) < T2 for i, j in W)


def naive_melting(f, T1, T2, T3, step3):
    """Algorithm 5.4 by brute force: after every merge, recount W, I and P from the label image
    and rescan every adjacent pair for the largest ratio (ties: smaller labels first)."""
    lab = R.grey_blob_colouring(f, 0)
    merges = []
    for step, T in ((2, T2), (3, T3)):
        while True:
            W, I, P = M.weak_counts(f, lab, T1), R.common_boundaries(lab), R.crack_perimeters(lab)
            if step == 2:
                ratios = {p: W[p] / min(P[p[0]], P[p[1]]) for p in I}
            else:
                ratios = {p: W[p] / I[p] if step3 == "fraction" else float(W[p]) for p in I}
            admissible = [(-r, i, j) for (i, j), r in ratios.items() if r >= T]
            if not admissible:
                break
            _, i, j = min(admissible)
            merges.append((step, i, j))
            lab[lab == j] = i
    return R.relabel_raster(lab), merges


def blocks(seed):
    rng = np.random.default_rng(seed)
    return np.round(np.kron(rng.random((5, 5)), np.ones((5, 5))) * 4 + rng.normal(0, 0.4, (25, 25)))


@pytest.mark.parametrize("f, T2, T3, step3", [
    (blocks(0), 0.5, 0.75, "fraction"), (blocks(1), 0.5, 0.75, "fraction"),
    (blocks(2), 0.5, 3, "count"),
    # pixel noise, low T2: merges that shrink P_i change the ratio of neighbours with
    # new P_i < P_k < old P_i (skipping those rescores changes the order here)
    (np.round(np.random.default_rng(8).random((16, 16)) * 3), 0.2, 0.75, "fraction")])
def test_melting_merges_as_the_brute_force_rescan(f, T2, T3, step3):
    """The queue rescores only the boundaries a merge changed: same merges, same order."""
    expected, merges = naive_melting(f, 1.5, T2, T3, step3)
    labels, history = M.boundary_melting(f, 1.5, T2, T3, step3=step3, return_history=True)
    assert [(h["step"], h["kept"], h["removed"]) for h in history] == merges
    assert len(merges) > 20 and {2, 3} <= {m[0] for m in merges}
    np.testing.assert_array_equal(labels, expected)


def test_step3_count_is_the_literal_eq_5_12():
    f = cvlib.data.camera()[200:232, 200:232].astype(float)
    labels, history = M.boundary_melting(f, 8, 0.5, 3, step3="count", return_history=True)
    W = M.weak_counts(f, labels, 8)
    assert all(n < 3 for n in W.values())
    assert all(h["W"] >= 3 for h in history if h["step"] == 3)


def test_bad_input():
    with pytest.raises(ValueError, match="`T1` must be > 0"):
        M.boundary_melting(np.zeros((3, 3)), 0)
    with pytest.raises(ValueError, match="`step3` must be one of"):
        M.boundary_melting(np.zeros((3, 3)), 1, step3="ratio")
    with pytest.raises(ValueError, match="`T0` must be >= 0"):
        M.boundary_melting(np.zeros((3, 3)), 1, T0=-1)
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        M.boundary_melting(np.zeros((3, 3, 3)), 1)
    with pytest.raises(TypeError, match="`labels`"):
        M.supergrid(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`outside` must not be a label"):
        M.directed_cracks([[1, -1]], outside=-1)
    with pytest.raises(ValueError, match="`f` and `labels` must have the same shape"):
        M.weak_counts(np.zeros((3, 3)), np.ones((2, 2), int), 1)
    with pytest.raises(ValueError, match="`crack_path` must have shape"):
        M.CrackBoundary(np.ones((3, 3), int)).split(1, [(1, 1)])

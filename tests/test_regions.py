"""cvlib.regions: blob colouring against scipy/skimage labelling, predicates, crack statistics."""
import numpy as np
import pytest
import scipy.ndimage as ndi
import skimage.graph
import skimage.measure
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from skimage.data import binary_blobs
from skimage.metrics import adapted_rand_error

import cvlib
from cvlib import regions as R


def bijective(a, b):
    """Independent of cvlib: the contingency table has one nonzero per row and per column."""
    _, ia = np.unique(a, return_inverse=True)
    _, ib = np.unique(b, return_inverse=True)
    table = np.zeros((ia.max() + 1, ib.max() + 1), int)
    np.add.at(table, (ia.ravel(), ib.ravel()), 1)
    nz = table > 0
    return bool(np.all(nz.sum(0) == 1) and np.all(nz.sum(1) == 1))


U_MASK = np.array([[1, 0, 0, 1, 0, 1],
                   [1, 0, 0, 1, 0, 0],
                   [1, 1, 1, 1, 0, 1]], bool)


# --- blob colouring ---------------------------------------------------------------------------

@pytest.mark.parametrize("k", range(20))
def test_blob_colouring_equals_scipy_label_exactly(k):
    mask = binary_blobs(64, rng=k)
    assert np.array_equal(R.blob_colouring(mask), ndi.label(mask)[0])


@pytest.mark.parametrize("k", range(5))
def test_blob_colouring_8_equals_skimage_label(k):
    mask = binary_blobs(64, volume_fraction=0.3, rng=k)
    assert np.array_equal(R.blob_colouring(mask, 8), skimage.measure.label(mask, connectivity=2))


@settings(max_examples=60, deadline=None)
@given(arrays(bool, st.tuples(st.integers(1, 9), st.integers(1, 9))), st.sampled_from([4, 8]))
def test_blob_colouring_matches_skimage_on_any_mask(mask, conn):
    ref = skimage.measure.label(mask, connectivity=1 if conn == 4 else 2)
    assert np.array_equal(R.blob_colouring(mask, conn), ref)


def test_provisional_colours_of_a_u_need_an_equivalence():
    labels, prov, eq = R.blob_colouring(U_MASK, return_provisional=True)
    u = ndi.label(U_MASK)[0] == 1
    colours = set(np.unique(prov[u]))
    assert len(colours) == 2 and tuple(sorted(colours)) in {tuple(sorted(p)) for p in eq}
    assert labels.max() == 3 and bijective(labels, ndi.label(U_MASK)[0])
    # the first scan gives a new colour to x_C (never to x_L): every 1-pixel is coloured
    assert np.all((prov > 0) == U_MASK)


@pytest.mark.parametrize("seed", range(5))
def test_grey_blob_colouring_tol0_equals_skimage_label_of_values(seed):
    f = np.random.default_rng(seed).integers(0, 3, (20, 24))
    ref = skimage.measure.label(f + 1, connectivity=1, background=0)
    assert bijective(R.grey_blob_colouring(f, 0), ref)


def _similarity_components(f, tol):
    h, w = f.shape
    idx = np.arange(h * w).reshape(h, w)
    rows, cols = [], []
    for a, b, fa, fb in [(idx[:, :-1], idx[:, 1:], f[:, :-1], f[:, 1:]),
                         (idx[:-1], idx[1:], f[:-1], f[1:])]:
        keep = np.abs(fa - fb) <= tol
        rows.append(a[keep])
        cols.append(b[keep])
    r, c = np.concatenate(rows), np.concatenate(cols)
    g = coo_matrix((np.ones(len(r)), (r, c)), shape=(h * w, h * w))
    return connected_components(g, directed=False)[1].reshape(h, w)


@pytest.mark.parametrize("seed, tol", [(0, 0.1), (1, 0.2), (2, 0.35)])
def test_grey_blob_colouring_equals_sparse_connected_components(seed, tol):
    f = np.random.default_rng(seed).random((30, 30))
    assert bijective(R.grey_blob_colouring(f, tol), _similarity_components(f, tol))


def test_colour_blob_colouring_uses_euclidean_distance_and_strictness():
    rng = np.random.default_rng(7)
    rgb = rng.random((16, 16, 3))
    h, w = 16, 16
    idx = np.arange(h * w).reshape(h, w)
    for tol, strict in ((0.4, False), (0.4, True)):
        rows, cols = [], []
        for a, b, fa, fb in [(idx[:, :-1], idx[:, 1:], rgb[:, :-1], rgb[:, 1:]),
                             (idx[:-1], idx[1:], rgb[:-1], rgb[1:])]:
            d = np.linalg.norm(fa - fb, axis=-1)
            keep = d < tol if strict else d <= tol
            rows.append(a[keep])
            cols.append(b[keep])
        r, c = np.concatenate(rows), np.concatenate(cols)
        ref = connected_components(coo_matrix((np.ones(len(r)), (r, c)), shape=(h * w,) * 2),
                                   directed=False)[1].reshape(h, w)
        assert bijective(R.grey_blob_colouring(rgb, tol, strict=strict), ref)
    f = np.array([[0.0, 0.5]])
    assert R.grey_blob_colouring(f, 0.5, strict=True).max() == 2


def test_grey_blob_colouring_drifts_along_a_ramp_but_flood_does_not():
    import skimage.segmentation
    ramp = np.tile(np.linspace(0, 1, 50), (5, 1))            # steps of 0.02
    assert R.grey_blob_colouring(ramp, 0.05).max() == 1         # one region of range 1
    flooded = skimage.segmentation.flood(ramp, (0, 0), tolerance=0.05)
    assert flooded.sum() < ramp.size / 5


def test_tol_boundary_is_inclusive():
    f = np.array([[0.0, 0.5, 1.0]])
    assert R.grey_blob_colouring(f, 0.5).max() == 1
    assert R.grey_blob_colouring(f, 0.49).max() == 3


def test_relabel_raster_matches_scipy_numbering():
    mask = binary_blobs(48, rng=3)
    ref = ndi.label(mask)[0]
    shuffled = np.r_[0, np.random.default_rng(0).permutation(ref.max()) + 10][ref]
    assert np.array_equal(R.relabel_raster(shuffled), ref)


def test_same_partition_agrees_with_adapted_rand_error():
    rng = np.random.default_rng(1)
    for _ in range(20):
        a = rng.integers(1, 4, (6, 6))
        b = rng.permutation(10)[a] + 1 if rng.random() < 0.5 else rng.integers(1, 4, (6, 6))
        assert R.same_partition(a, b) == (adapted_rand_error(a, b)[0] == 0) == bijective(a, b)


# --- partitions and predicates ----------------------------------------------------------------

def test_is_connected_diagonal_touch_and_scipy():
    diag = np.array([[1, 0], [0, 1]], bool)
    assert not R.is_connected(diag) and R.is_connected(diag, connectivity=8)
    for k in range(5):
        mask = binary_blobs(32, rng=k)
        assert R.is_connected(mask) == (ndi.label(mask)[1] == 1)
    assert not R.is_connected(np.zeros((3, 3), bool))


def test_is_partition():
    assert R.is_partition([[1, 1], [2, 2]])
    assert not R.is_partition([[1, 0], [2, 2]])                # an unlabelled pixel (5.3)
    assert not R.is_partition([[1, 2], [2, 1]])                # disconnected under 4 (5.2)
    assert R.is_partition([[1, 2], [2, 1]], connectivity=8)
    assert R.is_partition([[1, 2], [2, 1]], require_connected=False)


def test_h_pairs_against_a_brute_force_loop():
    rng = np.random.default_rng(2)
    for _ in range(30):
        f = rng.random((5, 6))
        mask = rng.random((5, 6)) < 0.6
        T = rng.uniform(0.2, 0.9)
        ok = True
        for r in range(5):
            for c in range(6):
                for dr, dc in ((0, 1), (1, 0)):
                    r2, c2 = r + dr, c + dc
                    if r2 < 5 and c2 < 6 and mask[r, c] and mask[r2, c2]:
                        ok &= abs(f[r, c] - f[r2, c2]) < T
        if mask.any():
            assert R.H_pairs(T)(f, mask) == ok
            assert R.H_pairs(T)(f, np.flatnonzero(mask)) == ok


def test_range_std_and_peak_predicates():
    x = np.array([1.0, 2.0, 3.0])
    assert R.H_range(2)(x) and not R.H_range(1.999)(x)
    assert R.H_std(x.std())(x) and not R.H_std(x.std() - 1e-9)(x)
    rng = np.random.default_rng(0)
    one = rng.normal(100, 5, 5000)
    assert R.H_peak()(one) and not R.H_peak()(np.r_[one, one + 60])
    f = np.arange(12.0).reshape(3, 4)
    assert R.H_range(3)(f, f < 4) and not R.H_range(3)(f, f < 5)


def test_check_partition_pairs_are_rag_edges():
    rng = np.random.default_rng(4)
    labels = rng.integers(1, 5, (4, 4)).repeat(3, 0).repeat(3, 1)
    labels = R.relabel_raster(ndi.label(labels == 1)[0] + 10 * labels)
    f = labels * 0.1 + rng.normal(0, 0.001, labels.shape)
    rag = skimage.graph.RAG(labels, connectivity=1)
    edges = {tuple(sorted(e)) for e in rag.edges}
    out = R.check_partition(f, labels, R.H_range(0.15))
    assert out["homogeneous"] and set(out["mergeable_pairs"]) <= edges
    expect = {(i, j) for i, j in edges
              if np.ptp(f[(labels == i) | (labels == j)]) <= 0.15}
    assert set(out["mergeable_pairs"]) == expect


def test_common_boundaries_and_perimeters_by_brute_force():
    rng = np.random.default_rng(5)
    lab = rng.integers(1, 5, (7, 8))
    h, w = lab.shape
    pairs, per = {}, {k: 0 for k in np.unique(lab)}
    for r in range(h):
        for c in range(w):
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
                r2, c2 = r + dr, c + dc
                if not (0 <= r2 < h and 0 <= c2 < w):
                    per[lab[r, c]] += 1
                elif lab[r2, c2] != lab[r, c]:
                    per[lab[r, c]] += 1
                    key = tuple(sorted((int(lab[r, c]), int(lab[r2, c2]))))
                    pairs[key] = pairs.get(key, 0) + 0.5
    assert R.common_boundaries(lab) == {k: int(n) for k, n in sorted(pairs.items())}
    assert R.crack_perimeters(lab) == per
    outside = R.common_boundaries(lab, outside=-1)
    assert sum(n for (i, _), n in outside.items() if i == -1) == 2 * (h + w)


def test_perimeter_of_union_identity():
    rng = np.random.default_rng(6)
    lab = R.grey_blob_colouring(rng.integers(0, 3, (16, 16)), 0)
    P = R.crack_perimeters(lab)
    for (i, j), I in R.common_boundaries(lab).items():
        merged = np.where(lab == j, i, lab)
        assert R.crack_perimeters(merged)[i] == P[i] + P[j] - 2 * I


# --- bad input --------------------------------------------------------------------------------

def test_bad_input():
    with pytest.raises(ValueError, match="`image` must be binary"):
        R.blob_colouring([[0, 2]])
    with pytest.raises(ValueError, match="`image` must be 2-D"):
        R.blob_colouring(np.zeros((2, 2, 2), bool))
    with pytest.raises(ValueError, match="`connectivity` must be one of 4, 8"):
        R.blob_colouring([[1]], connectivity=6)
    with pytest.raises(TypeError, match="`return_provisional`"):
        R.blob_colouring([[1]], return_provisional="yes")
    with pytest.raises(ValueError, match="`tol` must be >= 0"):
        R.grey_blob_colouring([[1.0]], -1)
    with pytest.raises(ValueError, match="`image` must be finite"):
        R.grey_blob_colouring([[np.nan]], 1)
    with pytest.raises(TypeError, match="`labels` must have a numeric dtype"):
        R.relabel_raster([[0.5]])
    with pytest.raises(ValueError, match="`a` and `b` must have the same shape"):
        R.same_partition([[1]], [[1, 2]])
    with pytest.raises(TypeError, match="`mask` must have a numeric dtype \\(bool\\)"):
        R.is_connected([[1, 0]])
    with pytest.raises(TypeError, match="`labels`"):
        R.is_partition([[1.0]])
    with pytest.raises(ValueError, match="`T` must be >= 0"):
        R.H_range(-1)
    with pytest.raises(ValueError, match="`T` must be > 0"):
        R.H_pairs(0)
    with pytest.raises(TypeError, match="needs pixel positions"):
        R.H_pairs(1)([1.0, 2.0])
    with pytest.raises(ValueError, match="`region` must hold at least one pixel"):
        R.H_std(1)(np.ones((2, 2)), np.zeros((2, 2), bool))
    with pytest.raises(ValueError, match="`nbins` must be >= 2"):
        R.H_peak(nbins=1)
    with pytest.raises(TypeError, match="`H` must be a predicate"):
        R.check_partition(np.ones((2, 2)), [[1, 1], [1, 1]], 0.5)
    with pytest.raises(ValueError, match="`f` and `labels` must have the same shape"):
        R.check_partition(np.ones((2, 2)), [[1, 1]], R.H_range(1))
    with pytest.raises(ValueError, match="`outside` must not be a label"):
        R.common_boundaries([[1, -1]], outside=-1)
    with pytest.raises(TypeError, match="`labels`"):
        R.crack_perimeters([[1.5]])


# --- the greedy pair queue ----------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(5))
def test_pair_queue_equals_brute_force_greedy_merging(seed):
    rng = np.random.default_rng(seed)
    lab = cvlib.data.voronoi_labels(shape=(40, 40), n=30, seed=seed)
    size = {int(k): int(n) for k, n in zip(*np.unique(lab, return_counts=True))}
    mean = {k: float(rng.random()) for k in size}

    def score(i, j):
        d = abs(mean[i] - mean[j])
        return d if d < 0.15 else None

    def merge(i, j):
        mean[i] = (size[i] * mean[i] + size[j] * mean[j]) / (size[i] + size[j])
        size[i] += size.pop(j)
        mean.pop(j)

    neighbours = {k: set() for k in size}
    for i, j in R.common_boundaries(lab):
        neighbours[i].add(j)
        neighbours[j].add(i)
    mean0, size0 = dict(mean), dict(size)
    got = R.PairQueue(neighbours, score).run(merge)
    # brute force: rescore every adjacent pair of the current partition after each merge
    mean, size, cur, expected = mean0, size0, lab.copy(), []
    while True:
        cands = [(score(i, j), i, j) for i, j in R.common_boundaries(cur) if score(i, j) is not None]
        if not cands:
            break
        _, i, j = min(cands)
        expected.append((i, j))
        merge(i, j)
        cur[cur == j] = i
    assert got == expected


def test_pair_queue_bad_input():
    with pytest.raises(TypeError, match="`score` must be callable"):
        R.PairQueue({1: {2}, 2: {1}}, 0.5)


@pytest.mark.parametrize("seed", range(3))
def test_boundary_stats_track_a_rebuild_from_labels(seed):
    rng = np.random.default_rng(seed)
    lab = cvlib.data.voronoi_labels(shape=(30, 30), n=15, seed=seed)
    weak = {p: int(rng.integers(0, n + 1)) for p, n in R.common_boundaries(lab).items()}
    stats = R.BoundaryStats(lab, weak)
    current = lab.copy()
    for _ in range(8):
        pairs = list(R.common_boundaries(current))
        i, j = pairs[rng.integers(len(pairs))]
        w_expected = {k: stats.W[i].get(k, 0) + stats.W[j].get(k, 0) for k in
                      set(stats.W[i]) | set(stats.W[j]) if k not in (i, j)}
        stats.merge(i, j)
        current[current == j] = i
        assert stats.perimeter == R.crack_perimeters(current)
        assert stats.I == R.BoundaryStats(current).I
        assert stats.area == {int(k): int(n) for k, n in zip(*np.unique(current,
                                                                           return_counts=True))}
        assert stats.W[i] == w_expected
        assert np.array_equal(stats.relabel(lab), current)

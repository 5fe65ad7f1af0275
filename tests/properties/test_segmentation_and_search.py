"""Properties of the Chapter 4-6 modules: references where one exists, invariants elsewhere.

Modules: regions (blob_colouring and grey_blob_colouring against scipy's label, split_and_merge
and quadtree as partitions, common_boundaries against a brute-force count), graph_search
(least_max_cost_path against networkx, astar on a grid against networkx's Dijkstra), dynprog
(dp_columns and serial_dp against brute force), threshold (otsu against scikit-image, apply),
texture (sgld against skimage's graycomatrix), contours (moore_trace against
skimage's find_boundaries), hough (hough_lines' vote count, the slope-intercept cell of points on one line).
"""
import itertools

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, strategies as st
from scipy import ndimage as ndi
from skimage import feature, filters, segmentation

from cvlib import contours, dynprog, graph_search, hough, regions, texture, threshold

from _strategies import EIGHT, FOUR, grid_digraph, images, masks, networkx_least_max


def structure(connectivity):
    return ndi.generate_binary_structure(2, 1 if connectivity == 4 else 2)


@given(images(dtypes=(np.bool_,)), st.sampled_from([4, 8]))
def test_blob_colouring_is_scipy_s_label_in_raster_order(f, connectivity):
    labels = regions.blob_colouring(f, connectivity)
    ref, _ = ndi.label(f, structure(connectivity))
    assert np.array_equal(labels, regions.relabel_raster(ref))      # ndi.label is raster order


@given(images(dtypes=(np.uint8,)), st.sampled_from([4, 8]))
def test_grey_blob_colouring_of_exact_levels_labels_each_level_s_components(f, connectivity):
    labels = regions.grey_blob_colouring(f, 0, connectivity)
    labels = labels[0] if isinstance(labels, tuple) else labels
    ref = np.zeros(f.shape, int)
    for level in np.unique(f):                      # tol 0: a region is one grey level's blob
        lab, n = ndi.label(f == level, structure(connectivity))
        ref[lab > 0] = lab[lab > 0] + ref.max()
    assert regions.same_partition(labels, ref)


@given(st.data())
def test_split_and_merge_is_a_partition_into_connected_homogeneous_regions(data):
    f = data.draw(images(dtypes=(np.uint8, np.float64, np.bool_)))
    mask = data.draw(st.one_of(st.none(), masks(f.shape)))
    T = data.draw(st.sampled_from([0.0, 0.3, 100.0]))
    x = np.asarray(f, np.float64)
    labels = regions.split_and_merge(f, T=T, mask=mask)
    inside = np.ones(f.shape, bool) if mask is None else mask
    assert np.array_equal(labels > 0, inside)
    assert set(np.unique(labels[inside])) == set(range(1, labels.max() + 1))
    for k in range(1, labels.max() + 1):
        region = labels == k
        assert ndi.label(region)[1] == 1, f"region {k} is not 4-connected"
        assert np.ptp(x[region]) <= T                              # Eq. 5.5 under H_range(T)


@given(images(max_side=7), st.sampled_from([0.0, 0.5]))
def test_quadtree_leaves_tile_the_image(f, T):
    leaves = regions.quadtree(f, T=T)
    cover = np.zeros(f.shape, int)
    for r, c, s in leaves:
        cover[r:r + s, c:c + s] += 1
        assert np.ptp(np.asarray(f, float)[r:r + s, c:c + s]) <= T or s == 1
    assert np.all(cover == 1)


@given(images(dtypes=(np.int64,), max_side=6))
def test_common_boundaries_count_the_cracks(f):
    labels = 1 + f % 3
    ref = {}
    for a, b in itertools.chain(zip(labels[:, :-1].ravel(), labels[:, 1:].ravel()),
                                zip(labels[:-1].ravel(), labels[1:].ravel())):
        if a != b:
            key = (min(a, b), max(a, b))
            ref[key] = ref.get(key, 0) + 1
    assert regions.common_boundaries(labels) == ref


@given(images(dtypes=(np.uint8,), max_side=6), st.sampled_from(["4", "8"]), st.data())
def test_least_max_cost_path_is_optimal_under_its_stated_cost(f, moves, data):
    cost = 1.0 + (np.asarray(f) % 5)
    M, N = cost.shape
    start = (data.draw(st.integers(0, M - 1)), data.draw(st.integers(0, N - 1)))
    goal = (data.draw(st.integers(0, M - 1)), data.draw(st.integers(0, N - 1)))
    path, worst, total = graph_search.least_max_cost_path(cost, start, goal, moves=moves)
    assert (worst, total) == networkx_least_max(cost, start, goal,
                                                EIGHT if moves == "8" else FOUR)
    step = np.abs(np.diff(path, axis=0))
    assert tuple(path[0]) == start and tuple(path[-1]) == goal
    assert len(path) == 1 or (step.max() <= 1 and (moves == "8" or step.sum(axis=1).max() == 1))
    assert cost[tuple(path.T)].max() == worst and cost[tuple(path.T)].sum() == total


@given(images(dtypes=(np.uint8,), max_side=6))
def test_astar_on_a_grid_is_networkx_s_dijkstra(f):
    cost = 1.0 + (np.asarray(f) % 7)
    M, N = cost.shape
    G = grid_digraph(cost, EIGHT)

    def succ(node):
        return [(m, G.edges[node, m]["weight"]) for m in G.successors(node)]
    path, c, _ = graph_search.astar(succ, (0, 0), (M - 1, N - 1))
    assert c == nx.dijkstra_path_length(G, (0, 0), (M - 1, N - 1))
    assert sum(G.edges[a, b]["weight"] for a, b in zip(path, path[1:])) == c


@given(images(max_side=5, min_side=1), st.sampled_from([0.0, -0.5, -2.0]), st.booleans())
def test_dp_columns_is_the_brute_force_best_path(f, alpha, closed):
    score = np.asarray(f, np.float64)
    R, K = score.shape
    rows, value = dynprog.dp_columns(score, alpha=alpha, closed=closed)

    def total(rs):
        pairs = list(zip(rs, rs[1:])) + ([(rs[-1], rs[0])] if closed and K > 1 else [])
        if any(abs(a - b) > 1 for a, b in pairs):
            return -np.inf
        return score[list(rs), range(K)].sum() + alpha * sum(abs(a - b) for a, b in pairs)
    best = max(total(rs) for rs in itertools.product(range(R), repeat=K))
    assert np.isclose(value, best) and np.isclose(total(tuple(rows)), best)


@given(st.lists(st.integers(1, 3), min_size=2, max_size=5), st.integers(0, 999), st.booleans())
def test_serial_dp_is_the_brute_force_optimum(sizes, seed, maximize):
    rng = np.random.default_rng(seed)
    tables = [rng.random((a, b)) for a, b in zip(sizes, sizes[1:])]
    value, x, _ = dynprog.serial_dp(tables, maximize=maximize)
    pick = max if maximize else min
    best = pick(sum(t[a, b] for t, a, b in zip(tables, xs, xs[1:]))
                for xs in itertools.product(*map(range, sizes)))
    assert np.isclose(value, best)
    assert np.isclose(sum(t[int(a), int(b)] for t, a, b in zip(tables, x, x[1:])), best)


@given(images(dtypes=(np.uint8, np.int64, np.float64, np.float32, np.bool_)))
def test_otsu_is_scikit_image_s_threshold(f):
    T = threshold.otsu(f)
    if f.dtype == bool and f.min() != f.max():
        ref = 0.0                      # bins 0 and 1 here, 256 float bins there (see Notes)
    else:
        ref = float(filters.threshold_otsu(f))
    assert np.isclose(T, ref, rtol=1e-6)
    assert np.array_equal(threshold.apply(f, T), np.asarray(f, float) > T)


@given(images(dtypes=(np.uint8,)), st.sampled_from([0, np.pi / 4, np.pi / 2, 3 * np.pi / 4]))
def test_sgld_is_skimage_s_graycomatrix(f, theta):
    q = (np.asarray(f) // 64).astype(np.uint8)                      # 4 levels
    # theta counter-clockwise with y up here, rows down there: skimage's angle is pi - theta
    ref = feature.graycomatrix(q, [1], [(np.pi - theta) % np.pi], levels=4, symmetric=True)
    ref = ref[:, :, 0, 0].astype(float)
    dr, dc = texture.sgld_offset(1, theta)
    if abs(dr) >= q.shape[0] or abs(dc) >= q.shape[1]:             # no pair fits
        assert ref.sum() == 0
        with pytest.raises(ValueError, match="`d`"):
            texture.sgld(q, 1, theta, levels=4)
        return
    assert np.allclose(texture.sgld(q, 1, theta, levels=4), ref / ref.sum())


@given(images(dtypes=(np.bool_,), min_side=1))
def test_moore_trace_visits_the_boundary_of_the_first_blob(f):
    if not f.any():
        return
    lab, _ = ndi.label(f, structure(8))
    blob = lab == lab.flat[np.flatnonzero(f)[0]]
    trace = contours.moore_trace(blob)
    inner = segmentation.find_boundaries(np.pad(blob, 1), connectivity=1, mode="inner")[1:-1, 1:-1]
    outer_edge = {tuple(p) for p in np.argwhere(inner)}
    seen = {tuple(p) for p in trace}
    assert seen <= {tuple(p) for p in np.argwhere(blob)}
    step = np.abs(np.diff(np.vstack([trace, trace[:1]]), axis=0)).max(axis=1)
    assert len(trace) == 1 or step.max() <= 1                      # a closed 8-chain
    assert seen <= outer_edge


@given(images(dtypes=(np.bool_,)))
def test_hough_lines_casts_one_vote_per_point_and_angle(f):
    H, theta, rho = hough.hough_lines(f)[:3]
    assert np.allclose(H.sum(axis=0), f.sum())


@given(st.integers(-4, 4), st.integers(-10, 10), st.sets(st.integers(0, 20), min_size=1,
                                                         max_size=12))
def test_points_on_one_line_meet_in_its_slope_intercept_cell(m0, c0, xs):
    """Points on y = m0/2 x + c0 (x, y in pixels) put all their votes in the cell (c0, m0/2)
    (Algorithm 4.1), and each point casts one vote per slope that lands on the grid."""
    m_values = np.arange(-2.0, 2.01, 0.5)
    c_values = np.arange(-60.0, 61.0)
    pts = np.array([(m0 / 2 * x + c0, x) for x in sorted(xs)])      # (row y, col x)
    A = hough.hough_line_mc(points=pts, m_values=m_values, c_values=c_values)
    j, i = int(np.flatnonzero(m_values == m0 / 2)[0]), int(np.flatnonzero(c_values == c0)[0])
    assert A[i, j] == len(pts)
    # c = y - m x is a multiple of 0.5 here; halves round away from zero, so c lands on the
    # grid -60..60 exactly when |y - m x| <= 60
    inside = [(np.abs(y - m_values * x) <= 60).sum() for y, x in pts]
    assert A.sum() == sum(inside)


@given(st.integers(1, 9), st.integers(1, 9), st.integers(0, 2), st.integers(0, 999))
def test_accumulator_peaks_is_the_brute_force_greedy_maxima(m, n, d, seed):
    """Distinct random votes: local maxima of the (2d + 1) box above the threshold, taken
    strongest first, each shutting out the cells within d of it along every axis."""
    A = np.random.default_rng(seed).permutation(m * n).reshape(m, n) / (m * n)
    threshold = 0.3
    ref = []
    for r, c in sorted(np.ndindex(m, n), key=lambda rc: -A[rc]):
        box = A[max(r - d, 0):r + d + 1, max(c - d, 0):c + d + 1]
        if A[r, c] == box.max() and A[r, c] > threshold and all(
                max(abs(r - p), abs(c - q)) > d for p, q in ref):
            ref.append((r, c))
    idx, values = hough.accumulator_peaks(A, min_distance=d, threshold=threshold)
    assert [tuple(i) for i in idx.tolist()] == ref
    assert values.tolist() == [A[p] for p in ref]


@given(st.integers(1, 12), st.integers(1, 3), st.integers(1, 4), st.integers(0, 999))
def test_kmeans_ends_at_a_lloyd_fixed_point(n, m, k, seed):
    """Every vector is nearest to its own centre; every centre is the mean of its vectors."""
    X = np.random.default_rng(seed).random((n, m))
    k = min(k, n)
    centres, labels = texture.kmeans(X, k, seed=seed)
    for x, j in zip(X, labels):
        d = [np.sqrt(np.sum((x - c) ** 2)) for c in centres]
        assert d[j] <= min(d) + 1e-12
    for j in set(labels.tolist()):
        assert np.allclose(centres[j], X[labels == j].mean(axis=0), rtol=0, atol=1e-12)


@given(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=1, max_size=30))
def test_confusion_matrix_counts_every_pair_once(pairs):
    y_true, y_pred = map(list, zip(*pairs))
    C = texture.confusion_matrix(y_true, y_pred)
    labels = sorted(set(y_true) | set(y_pred))
    for i, a in enumerate(labels):
        for j, b in enumerate(labels):
            assert C[i, j] == sum(1 for t, p in pairs if (t, p) == (a, b))

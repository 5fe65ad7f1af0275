"""Edge following as graph search (§4.4) against networkx, scipy and analytic edges."""
import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi
from skimage.measure import LineModelND

import cvlib
from cvlib import graph_search as gs
from cvlib.data.shapes import blurred_disk


def _noisy_step(seed=0, shape=(20, 24)):
    rng = np.random.default_rng(seed)
    f = np.zeros(shape)
    f[:, shape[1] // 2:] = 1.0
    f = ndi.gaussian_filter(f, 1.0) + 0.1 * rng.standard_normal(shape)
    return cvlib.edges.gradient(f)


# ---- the graph (Fig. 4.10) ---------------------------------------------------------------------

def test_front_neighbours_of_vertical_and_diagonal_steps():
    # a vertical step bright on the right: phi = 0, psi = +pi/2 (down the screen)
    assert {tuple(d) for d in gs.front_neighbors(0 + np.pi / 2)} == {(1, -1), (1, 0), (1, 1)}
    # a 45 degree step (gradient toward +col+row): psi = 135 degrees, down and to the left
    assert {tuple(d) for d in gs.front_neighbors(np.pi / 4 + np.pi / 2)} == {(1, 0), (1, -1), (0, -1)}
    four = gs.front_neighbors(np.deg2rad(20), n=4)
    assert {tuple(d) for d in four} == {(0, 1), (1, 1), (-1, 1), (1, 0)}


def test_gradient_graph_arcs_follow_the_contour_direction():
    img = blurred_disk((48, 48), (24, 24), 14, sigma=1.0)
    s, phi = cvlib.edges.gradient(img)
    G = gs.gradient_graph(s, phi, T=0.5 * s.max())
    assert G.number_of_edges() > 0
    for u, w in G.edges:
        d = np.subtract(w, u)
        assert np.abs(d).max() == 1
        psi = phi[u] + np.pi / 2
        assert d[0] * np.sin(psi) + d[1] * np.cos(psi) > 0          # forward along psi
        assert s[u] > 0.5 * s.max() and s[w] > 0.5 * s.max()
    assert max(dict(G.out_degree()).values()) <= 3


def test_angle_condition_is_recentred_across_the_cut():
    s = np.ones((3, 3))
    phi = np.full((3, 3), np.pi - 0.05)        # psi = 3 pi/2 - 0.05: up the screen
    phi[0, 1] = -np.pi + 0.05                  # the pixel in front, 0.1 rad away across +-pi
    assert {tuple(d) for d in gs.front_neighbors(phi[1, 1] + np.pi / 2)} >= {(-1, 0)}
    assert abs((phi[1, 1] - phi[0, 1]) % (2 * np.pi)) > np.pi / 2     # the printed test fails
    assert gs.arc_allowed(s, phi, (1, 1), (0, 1), 0.5)                # the re-centred one passes


def test_bridging_crosses_a_gap():
    s, phi = _noisy_step(0)
    s[8:11, :] = 0.0                                   # a gap across the edge
    T = 0.3 * s.max()
    cost = gs.make_cost(s, phi)
    plain = gs.astar(gs.pixel_successors(s, phi, T, cost=cost), (1, 12), (18, 12))
    bridged = gs.astar(gs.pixel_successors(s, phi, T, cost=cost, bridge=True, gap_cost=0.5),
                       (1, 12), (18, 12))
    assert plain[0] is None and bridged[0] is not None


# ---- costs and heuristics (§4.4.1) ----------------------------------------------------------------

def test_cost_terms():
    s = np.array([[1.0, 3.0, 2.0]])
    phi = np.array([[0.0, 0.0, np.pi]])
    k = gs.make_cost(s, phi, eps=0.0)
    assert k((0, 0), (0, 1)) == 0.0                    # M - s = 0 at the strongest pixel
    kc = gs.make_cost(s, phi, c_s=0.0, c_k=1.0, eps=0.0)
    assert kc((0, 0), (0, 1)) == 0.0 and np.isclose(kc((0, 1), (0, 2)), np.pi)
    kq = gs.make_cost(s, phi, c_s=0.0, c_k=1.0, eps=0.0, kappa="square")
    assert np.isclose(kq((0, 1), (0, 2)), np.pi ** 2)
    approx = np.array([[True, False, False]])
    kd = gs.make_cost(s, phi, c_s=0.0, c_d=2.0, approx=approx, eps=0.5)
    assert kd((0, 0), (0, 2)) == 0.5 + 2.0 * 2


def test_scaled_chebyshev_heuristic_is_consistent_on_every_arc():
    s, phi = _noisy_step(1)
    cost = gs.make_cost(s, phi, c_k=0.5)
    succ = gs.pixel_successors(s, phi, 0.2 * s.max(), cost=cost)
    h = gs.make_heuristic((18, 12), "chebyshev", scale=1e-3)
    for r in range(s.shape[0]):
        for c in range(s.shape[1]):
            for q, k in succ((r, c)):
                assert h((r, c)) - h(q) <= k + 1e-12


# ---- the A algorithm (Algorithm 4.4) --------------------------------------------------------------

@pytest.mark.parametrize("seed", range(5))
def test_astar_cost_equals_networkx_dijkstra_and_astar(seed):
    s, phi = _noisy_step(seed)
    T = 0.2 * s.max()
    cost = gs.make_cost(s, phi, c_k=0.3)
    succ = gs.pixel_successors(s, phi, T, cost=cost)
    G = gs.gradient_graph(s, phi, T, cost=cost)
    start, goal = (1, 12), (18, 12)
    ref = nx.dijkstra_path_length(G, start, goal, weight="weight")
    h = gs.make_heuristic(goal, "chebyshev", scale=1e-3)
    for heur in (None, h):
        path, c, stats = gs.astar(succ, start, goal, heur)
        assert np.isclose(c, ref, rtol=0, atol=1e-9)
        assert np.isclose(sum(G[a][b]["weight"] for a, b in zip(path, path[1:])), c)
    ref_astar = nx.astar_path(G, start, goal, heuristic=lambda u, v: h(u), weight="weight")
    assert np.isclose(nx.path_weight(G, ref_astar, "weight"), ref)
    # a consistent h expands no more nodes than h = 0 (plus ties)
    e0 = gs.astar(succ, start, goal)[2]["expanded"]
    eh = gs.astar(succ, start, goal, h)[2]["expanded"]
    assert eh <= e0


def test_inadmissible_heuristic_may_lose_optimality_but_not_validity():
    s, phi = _noisy_step(3)
    cost = gs.make_cost(s, phi, c_k=0.3)
    succ = gs.pixel_successors(s, phi, 0.2 * s.max(), cost=cost)
    opt = gs.astar(succ, (1, 12), (18, 12))[1]
    big = gs.make_heuristic((18, 12), "euclid", scale=5.0)
    path, c, _ = gs.astar(succ, (1, 12), (18, 12), big)
    assert c >= opt - 1e-12 and path[0] == (1, 12) and path[-1] == (18, 12)


def test_astar_reopens_closed_nodes_with_an_inconsistent_heuristic():
    # admissible but inconsistent h: the optimum needs a closed node to be re-opened
    arcs = {"s": [("a", 1), ("b", 4)], "a": [("c", 5)], "b": [("c", 1)], "c": [("g", 1)]}
    h = {"s": 0, "a": 0, "b": 0, "c": 5, "g": 0}.get
    path, cost, stats = gs.astar(lambda n: arcs.get(n, []), "s", "g", h)
    assert cost == 6 and path == ["s", "b", "c", "g"]


def test_astar_fails_cleanly_and_rejects_negative_costs():
    assert gs.astar(lambda n: [], 0, 1)[0] is None
    with pytest.raises(ValueError, match="nonnegative"):
        gs.astar(lambda n: [(1, -1.0)], 0, 1)


def test_search_frontier_partitions_the_recorded_search():
    s, phi = _noisy_step(0)
    succ = gs.pixel_successors(s, phi, 0.2 * s.max())
    _, _, stats = gs.astar(succ, (1, 12), (18, 12), record=True)
    closed, open_ = gs.search_frontier(stats, 10)
    assert len(closed) == 10 and not set(closed) & set(open_)


def test_edge_path_follows_a_straight_step():
    s, phi = _noisy_step(0)
    path, c, _ = gs.edge_path(s, phi, (1, 12), (18, 12), T=0.2 * s.max(), h="chebyshev")
    assert path is not None and np.abs(path[:, 1] - 11.5).max() <= 1.5


# ---- the alternatives of §4.4.3 --------------------------------------------------------------------

@pytest.fixture(scope="module")
def step_search():
    s, phi = _noisy_step(2, shape=(40, 30))
    cost = gs.make_cost(s, phi, c_k=0.3)
    succ = gs.pixel_successors(s, phi, 0.2 * s.max(), cost=cost)
    G = gs.gradient_graph(s, phi, 0.2 * s.max(), cost=cost)
    start, goal = (1, 15), (38, 15)
    return succ, G, start, goal, nx.dijkstra_path_length(G, start, goal)


def _valid(G, path, cost):
    return all(G.has_edge(a, b) for a, b in zip(path, path[1:])) and \
        np.isclose(nx.path_weight(G, path, "weight"), cost)


def test_beam_search_with_unbounded_open_is_astar(step_search):
    succ, G, start, goal, ref = step_search
    path, c, st = gs.beam_search(succ, start, goal, max_open=np.inf)
    assert np.isclose(c, ref) and _valid(G, path, c)
    for prune in ("f", "per_length"):
        path, c, st = gs.beam_search(succ, start, goal, max_open=5, prune=prune)
        assert st["max_open"] <= 5 and c >= ref - 1e-12 and _valid(G, path, c)


def test_depth_first_finds_a_valid_path_with_few_expansions(step_search):
    succ, G, start, goal, ref = step_search
    path, c, st = gs.depth_first(succ, start, goal)
    _, _, dij = gs.astar(succ, start, goal)
    assert _valid(G, path, c) and c >= ref - 1e-12
    assert st["expanded"] < dij["expanded"]


@pytest.mark.parametrize("order", ["best", "depth"])
def test_branch_and_bound_is_optimal(step_search, order):
    succ, G, start, goal, ref = step_search
    path, c, st = gs.branch_and_bound(succ, start, goal, order=order)
    assert np.isclose(c, ref) and _valid(G, path, c)
    if order == "best":
        assert st["expanded"] <= gs.astar(succ, start, goal)[2]["expanded"]


def test_negative_cost_search_terminates_with_a_simple_path(step_search):
    succ, G, start, goal, _ = step_search
    s_ref = 1.0
    neg = lambda node: [(q, k - s_ref) for q, k in succ(node)]
    path, c, st = gs.negative_cost_search(neg, start, goal)
    assert path is not None and len(set(path)) == len(path)
    assert np.isclose(c, nx.path_weight(G, path, "weight") - s_ref * (len(path) - 1))


# ---- least maximum cost (Fig. 4.14) ----------------------------------------------------------------

@settings(max_examples=20, deadline=None)
@given(st.integers(0, 10 ** 6))
def test_least_max_cost_equals_the_connectivity_threshold_and_the_mst(seed):
    rng = np.random.default_rng(seed)
    cost = rng.integers(0, 20, (15, 15)).astype(float)
    start, goal = (0, 0), (14, 14)
    path, bottleneck, total = gs.least_max_cost_path(cost, start, goal)
    assert bottleneck == cost[tuple(path.T)].max() and total == cost[tuple(path.T)].sum()
    for tau in np.unique(cost):
        lab, _ = ndi.label(cost <= tau, structure=np.ones((3, 3)))
        if lab[start] and lab[start] == lab[goal]:
            assert tau == bottleneck
            break
    G = nx.Graph()
    for (r, c) in np.ndindex(cost.shape):
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            q = (r + dr, c + dc)
            if 0 <= q[0] < 15 and 0 <= q[1] < 15:
                G.add_edge((r, c), q, weight=max(cost[r, c], cost[q]))
    T = nx.minimum_spanning_tree(G)
    mst_path = nx.shortest_path(T, start, goal)
    assert max(T[a][b]["weight"] for a, b in zip(mst_path, mst_path[1:])) == bottleneck


def test_least_max_cost_with_many_starts_and_east_moves():
    cost = np.ones((5, 6))
    cost[:, 3] = 9.0
    cost[2, 3] = 2.0
    path, worst, _ = gs.least_max_cost_path(cost, [[r, 0] for r in range(5)],
                                            [[r, 5] for r in range(5)], moves="east")
    assert worst == 2.0 and np.all(np.diff(path[:, 1]) == 1)
    assert gs.least_max_cost_path(cost, (0, 0), (4, 5), return_stats=True)[3]["expanded"] > 0


# ---- Ramer's streaks (§4.4.2) -------------------------------------------------------------------------

def _stroke_pieces(gap):
    s = np.zeros((128, 128))
    phi = np.zeros((128, 128))
    for start in (10, 10 + 30 + gap, 10 + 60 + 2 * gap):
        s[start:start + 30, 64] = 1.0          # collinear vertical pieces, phi = 0
    s[100:120, 20:50][np.eye(20, 30, dtype=bool)] = 0.8      # a separate 45 degree stroke line
    phi[100:120, 20:50][np.eye(20, 30, dtype=bool)] = -np.pi / 4
    return s, phi


def test_ramer_finds_each_piece_once_on_its_line():
    s, phi = _stroke_pieces(gap=5)
    streaks = gs.ramer_streaks(s, phi, s > 0)
    assert len(streaks) == 4
    used = np.vstack(streaks)
    assert len(np.unique(used, axis=0)) == len(used) == int((s > 0).sum())
    for st in streaks:
        model = LineModelND.from_estimate(st.astype(float))
        assert np.abs(model.residuals(st.astype(float))).max() <= 1.0


def test_prime_streak_operations():
    s, phi = _stroke_pieces(gap=5)
    streaks = gs.ramer_streaks(s, phi, s > 0)
    assert len(gs.join_collinear(streaks, gap=6)) == 2
    assert len(gs.join_collinear(streaks, gap=4)) == 4
    assert len(gs.delete_short(streaks, min_len=25)) == 3
    weak = streaks[0] + [0, 1]                          # a weaker copy one pixel aside
    s2 = s.copy()
    s2[tuple(weak.T)] = 0.3
    kept = gs.suppress_parallel(streaks + [weak], s2, parallel_dist=2.0)
    assert len(kept) == len(streaks)
    # join the three pieces (90 strokes), suppress the weak copy, delete the short diagonal
    primes = gs.prime_streaks(streaks + [weak], s2, gap=6, min_len=25)
    assert [len(p) for p in primes] == [90]


def test_ramer_on_the_blocks_world_follows_the_box_edges():
    b = cvlib.data.blocks_world()
    s, phi = cvlib.edges.gradient(b["image"])
    streaks = gs.prime_streaks(gs.ramer_streaks(s, phi, gs.stroke_mask(s, phi, 0.15 * s.max())),
                               s, min_len=8)
    pts = np.vstack(streaks).astype(float)
    d = []
    for a, e in b["segments"]:
        a, e = np.asarray(a), np.asarray(e)
        t = np.clip(((pts - a) @ (e - a)) / ((e - a) @ (e - a)), 0, 1)
        d.append(np.hypot(*(pts - (a + t[:, None] * (e - a))).T))
    assert np.min(d, axis=0).max() <= 1.5 and len(streaks) >= 9


@pytest.mark.parametrize("call, exc, match", [
    (lambda: gs.front_neighbors("a"), TypeError, "`psi`"),
    (lambda: gs.front_neighbors(0.0, n=9), ValueError, "`n`"),
    (lambda: gs.make_cost(np.ones((2, 2)), np.ones((2, 2)), c_d=1.0), ValueError, "`approx`"),
    (lambda: gs.make_cost(np.ones((2, 2)), np.ones((2, 2)), eps=-1), ValueError, "`eps`"),
    (lambda: gs.make_cost(np.ones((2, 2)), np.ones((2, 2)), kappa="cube"), ValueError, "`kappa`"),
    (lambda: gs.make_heuristic((0, 0), "hamming"), ValueError, "`kind`"),
    (lambda: gs.pixel_successors(np.ones((2, 2)), np.ones((2, 2)), cost=3), TypeError, "`cost`"),
    (lambda: gs.pixel_successors(np.ones((2, 2)), np.ones((2, 3))), ValueError, "same shape"),
    (lambda: gs.astar("succ", 0, 1), TypeError, "`successors`"),
    (lambda: gs.astar(lambda n: [], 0, 1, h=3), TypeError, "`h`"),
    (lambda: gs.astar(lambda n: [], 0, 1, max_expansions=0), ValueError, "`max_expansions`"),
    (lambda: gs.beam_search(lambda n: [], 0, 1, max_open=0), ValueError, "`max_open`"),
    (lambda: gs.beam_search(lambda n: [], 0, 1, prune="x"), ValueError, "`prune`"),
    (lambda: gs.depth_first(lambda n: [], 0, 1, rate=2), TypeError, "`rate`"),
    (lambda: gs.branch_and_bound(lambda n: [], 0, 1, order="x"), ValueError, "`order`"),
    (lambda: gs.search_frontier({}, 1), ValueError, "record=True"),
    (lambda: gs.least_max_cost_path(np.ones((3, 3)), (0, 0), (5, 5)), ValueError, "`goal`"),
    (lambda: gs.least_max_cost_path(np.ones((3, 3)), (0, 0), (2, 2), moves="x"), ValueError,
     "`moves`"),
    (lambda: gs.least_max_cost_path(np.ones((3, 3)), (2, 0), (0, 0), moves="east"), ValueError,
     "no path"),
    (lambda: gs.edge_path(np.ones((3, 3)), np.ones((3, 3)), (0, 0), (2, 2.5)), TypeError, "`goal"),
    (lambda: gs.ramer_streaks(np.ones((3, 3)), np.ones((3, 3)), np.ones((3, 4), bool)),
     ValueError, "same shape"),
    (lambda: gs.stroke_mask(np.ones((3, 3)), np.ones((3, 3)), "t"), TypeError, "`thresh`"),
    (lambda: gs.delete_short([], min_len=0), ValueError, "`min_len`"),
    (lambda: gs.join_collinear([], gap=0), ValueError, "`gap`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_corner_splitting_recovers_the_box_edges():
    b = cvlib.data.blocks_world()
    s, phi = cvlib.edges.gradient(b["image"])
    primes = gs.prime_streaks(gs.ramer_streaks(s, phi, gs.stroke_mask(s, phi, 0.15 * s.max())),
                              s, min_len=8)
    fits = gs.fit_segments(primes, tol=1.5, min_len=6)
    # every fitted segment lies along a true edge: its midpoint on it, its direction along it
    for p, q in fits:
        d, k = min((_seg_dist((p + q) / 2, a, e), k) for k, (a, e) in enumerate(b["segments"]))
        a, e = b["segments"][k]
        ang = lambda u: np.arctan2(u[0], u[1])
        assert d <= 1.5
        assert abs(np.rad2deg(cvlib.geometry.wrap_angle(ang(q - p) - ang(e - a), np.pi))) <= 10
    assert len(fits) >= 20


def _seg_dist(p, a, e):
    a, e = np.asarray(a, float), np.asarray(e, float)
    t = np.clip(((p - a) @ (e - a)) / ((e - a) @ (e - a)), 0, 1)
    return float(np.hypot(*(p - (a + t * (e - a)))))


def test_split_at_corners_on_a_polyline():
    square = np.array([[0, c] for c in range(8)] + [[r, 7] for r in range(1, 8)] +
                      [[7, c] for c in range(6, -1, -1)])
    pieces = gs.split_at_corners(square, tol=0.5)
    assert [len(p) for p in pieces] == [8, 8, 8]
    straight = np.column_stack([np.arange(20), np.arange(20) // 2])
    assert len(gs.split_at_corners(straight, tol=1.0)) == 1


@pytest.mark.parametrize("method", ["minimax", "sum"])
def test_polar_boundary_closes_around_each_cell(method):
    cells = cvlib.data.cells_scene(seed=0)
    for k in (1, 3, 4):
        out = gs.polar_boundary(cells["image"], cells["centres"][k], 24, method=method)
        rim = cells["labels"] == k + 1
        edge = rim ^ ndi.binary_erosion(rim)
        d = ndi.distance_transform_edt(~edge)[tuple(np.round(out["points"]).astype(int).T)]
        assert np.mean(d <= 1.5) >= 0.95
        assert abs(out["radii"][0] - out["radii"][-1]) <= 1.0 + 1e-9


def test_depth_first_rates_successors_by_arc_cost_plus_h():
    # Hand-checked: rated by arc cost alone, node 1 (cost 1) is tried before node 2 (cost 2)
    # and the search ends 0-1-3 (cost 6); with h(1) = 10 node 2 is rated 2 < 11 and wins.
    grid = {0: [(1, 1.0), (2, 2.0)], 1: [(3, 5.0)], 2: [(3, 1.0)]}
    assert gs.depth_first(grid.get, 0, 3)[:2] == ([0, 1, 3], 6.0)
    h = {0: 0.0, 1: 10.0, 2: 0.0, 3: 0.0}.get
    assert gs.depth_first(grid.get, 0, 3, h=h)[:2] == ([0, 2, 3], 3.0)
    with pytest.raises(TypeError, match="`h`"):
        gs.depth_first(grid.get, 0, 3, h=3)


def test_negative_cost_search_offset_subtracts_from_every_arc():
    # Hand-checked: with offset 1.5 the arcs cost -0.5 (0-1), +0.5 (0-2), -0.5 (1-3), -0.5
    # (2-3): 0-1-3 costs -1.0, 0-2-3 costs 0.0.
    grid = {0: [(1, 1.0), (2, 2.0)], 1: [(3, 1.0)], 2: [(3, 1.0)]}
    path, cost, _ = gs.negative_cost_search(grid.get, 0, 3, offset=1.5)
    assert path == [0, 1, 3] and cost == pytest.approx(-1.0)
    assert gs.negative_cost_search(grid.get, 0, 3)[1] == pytest.approx(2.0)
    with pytest.raises(TypeError, match="`offset`"):
        gs.negative_cost_search(grid.get, 0, 3, offset="1")

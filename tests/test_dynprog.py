"""Dynamic programming (§4.5) against brute force, skimage's MCP and analytic boundaries."""
import itertools

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from skimage.graph import MCP

import cvlib
from cvlib import dynprog as dp
from cvlib.contours import MOORE_CW
from cvlib.geometry import angdiff


# ---- serial DP and Tables 4.2 / 4.3 -----------------------------------------------------------------

def test_book_example_table_4_3():
    h, doms = dp.BOOK_TABLE_4_2["h"], dp.BOOK_TABLE_4_2["domains"]
    assert h[0][0, 0] == 5                                  # h1(0, 1) = 5: rows are x1
    value, x, stages = dp.serial_dp(h, doms)
    assert value == 22 and [int(a) for a in x] == [1, 3, -1, 2]
    assert stages[0]["f"].tolist() == [6, 7, 8] and stages[0]["arg"].tolist() == [2, 0, 1]
    assert stages[1]["sum"].tolist() == [[7, 13, 7], [8, 8, 10], [13, 14, 10]]
    assert stages[1]["f"].tolist() == [13, 14, 10] and stages[1]["ties"].tolist() == [1, 1, 2]
    assert stages[2]["sum"].tolist() == [[20, 22, 21], [16, 17, 20], [15, 14, 11]]
    assert stages[2]["f"].tolist() == [20, 22, 21] and stages[2]["arg"].tolist() == [0, 0, 0]
    # unique optimum: the next best assignment scores 21
    scores = sorted(h[0][a, b] + h[1][b, c] + h[2][c, d]
                    for a, b, c, d in itertools.product(range(3), repeat=4))
    assert scores[-1] == 22 and scores[-2] == 21


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10 ** 6), st.booleans())
def test_serial_dp_equals_brute_force(seed, maximize):
    rng = np.random.default_rng(seed)
    sizes = rng.integers(2, 5, 6)
    tables = [rng.integers(-9, 10, (sizes[k], sizes[k + 1])).astype(float) for k in range(5)]
    value, x, _ = dp.serial_dp(tables, maximize=maximize)
    ref = max if maximize else min
    brute = ref(sum(t[idx[k], idx[k + 1]] for k, t in enumerate(tables))
                for idx in itertools.product(*[range(n) for n in sizes]))
    assert value == brute
    assert sum(t[x[k], x[k + 1]] for k, t in enumerate(tables)) == value
    assert dp.brute_force(tables, maximize=maximize)[0] == brute


def test_parts_and_relations_equals_brute_force():
    rng = np.random.default_rng(0)
    unary = [rng.random(5) for _ in range(5)]
    pair = [rng.random((5, 5)) for _ in range(4)]
    value, idx = dp.parts_and_relations(unary, pair)
    brute = max(sum(unary[k][c[k]] for k in range(5)) + sum(pair[k][c[k], c[k + 1]] for k in range(4))
                for c in itertools.product(range(5), repeat=5))
    assert np.isclose(value, brute)
    assert np.isclose(sum(unary[k][idx[k]] for k in range(5)) +
                      sum(pair[k][idx[k], idx[k + 1]] for k in range(4)), value)


# ---- non-serial interaction graphs (Fig. 4.18) --------------------------------------------------------

def _book_18b(rng, K=3):
    return [(("x1", "x2"), rng.integers(0, 10, (K, K)).astype(float)),
            (("x2", "x3", "x4"), rng.integers(0, 10, (K,) * 3).astype(float)),
            (("x3", "x4", "x5", "x6"), rng.integers(0, 10, (K,) * 4).astype(float))]


@pytest.mark.parametrize("seed", range(5))
def test_elimination_equals_brute_force_and_reports_table_sizes(seed):
    rng = np.random.default_rng(seed)
    factors = _book_18b(rng)
    doms = {f"x{k}": 3 for k in range(1, 7)}
    value, assign, biggest = dp.eliminate(factors, doms, ["x1", "x2", "x3", "x4", "x5", "x6"])
    brute = max(sum(t[tuple(a[int(vn[1]) - 1] for vn in vs)] for vs, t in factors)
                for a in itertools.product(range(3), repeat=6))
    assert value == brute
    assert sum(t[tuple(assign[vn] for vn in vs)] for vs, t in factors) == value
    assert biggest == 3 ** 4          # eliminating x3 couples x3, x4, x5, x6
    worse = dp.eliminate(factors, doms, ["x4", "x1", "x2", "x3", "x5", "x6"])
    assert worse[0] == value and worse[2] >= biggest


def test_elimination_of_a_chain_is_serial_dp():
    rng = np.random.default_rng(1)
    tables = [rng.random((3, 4)), rng.random((4, 2)), rng.random((2, 3))]
    factors = [((f"x{k}", f"x{k + 1}"), t) for k, t in enumerate(tables)]
    doms = {"x0": 3, "x1": 4, "x2": 2, "x3": 3}
    value, assign, _ = dp.eliminate(factors, doms, ["x0", "x1", "x2", "x3"])
    ref, x, _ = dp.serial_dp(tables)
    assert np.isclose(value, ref) and [assign[f"x{k}"] for k in range(4)] == list(x)


def test_interaction_graphs_of_fig_4_18():
    chain = dp.interaction_graph([((f"x{k}", f"x{k + 1}"), None) for k in range(1, 6)])
    assert sorted(d for _, d in chain.degree()) == [1, 1, 2, 2, 2, 2]
    G = dp.interaction_graph(_book_18b(np.random.default_rng(0)))
    assert G.has_edge("x3", "x6") and not G.has_edge("x1", "x3")


# ---- Algorithm 4.5 (Eqs. 4.16-4.22) -------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(5))
def test_dp_edge_without_curvature_matches_skimage_mcp(seed):
    rng = np.random.default_rng(seed)
    s = rng.random((7, 9))
    phi = rng.uniform(-np.pi, np.pi, s.shape)
    path, score = dp.dp_edge(s, phi, 9, alpha=0.0, successors="east")
    M = s.max()
    mcp = MCP(M - s, offsets=[(-1, 1), (0, 1), (1, 1)])
    costs, _ = mcp.find_costs([(r, 0) for r in range(7)], [(r, 8) for r in range(7)])
    assert np.isclose(score, 9 * M - costs[:, 8].min(), atol=1e-9)
    assert np.isclose(s[tuple(path.T)].sum(), score)


def _exhaustive(s, phi, N, alpha, successors):
    allowed = dp.allowed_steps(phi, successors)
    best = -np.inf
    H, W = s.shape

    def rec(p, k, val):
        nonlocal best
        if k == N:
            best = max(best, val)
            return
        for c, d in enumerate(MOORE_CW):
            q = (p[0] + d[0], p[1] + d[1])
            if allowed[c][p] and 0 <= q[0] < H and 0 <= q[1] < W:
                rec(q, k + 1, val + s[q] + alpha * abs(angdiff(phi[p], phi[q])))
    for p in np.ndindex(H, W):
        rec(p, 1, s[p])
    return best


def _h(s, phi, path, alpha):
    q = np.abs(angdiff(phi[tuple(path[:-1].T)], phi[tuple(path[1:].T)]))
    return s[tuple(path.T)].sum() + alpha * q.sum()


@pytest.mark.parametrize("seed", range(6))
def test_dp_edge_with_curvature_equals_exhaustive_search(seed):
    rng = np.random.default_rng(seed)
    s = rng.random((4, 5))
    phi = rng.uniform(-np.pi, np.pi, s.shape)
    for successors in ("front3", "8", "east"):
        path, score = dp.dp_edge(s, phi, 4, alpha=-0.7, successors=successors)
        assert np.isclose(score, _exhaustive(s, phi, 4, -0.7, successors))
        assert np.isclose(_h(s, phi, path, -0.7), score)
        steps = np.diff(path, axis=0)
        assert np.all(np.abs(steps).max(axis=1) == 1)       # Eq. 4.17: grid neighbours
    dbl, dscore = dp.dp_edge(s, phi, 4, alpha=-0.7, join="doubling")
    assert len(dbl) == 4 and np.isclose(_h(s, phi, dbl, -0.7), dscore)
    assert dscore <= _exhaustive(s, phi, 4, -0.7, "front3") + 1e-12


def test_dp_edge_follows_a_curved_edge_and_reports_stages():
    img = cvlib.data.blurred_disk(shape=(40, 40), center=(20, 20), radius=12, sigma=1.0)
    s, phi = cvlib.edges.gradient(img)
    path, score, stages = dp.dp_edge(s, phi, 16, alpha=-1.0, T=0.3 * s.max(),
                                     return_stages=True)
    r = np.hypot(path[:, 0] - 20, path[:, 1] - 20)
    assert np.abs(r - 12.5).max() <= 1.5 and len(stages["F"]) == 16
    assert np.isclose(stages["F"][-1].max(), score)
    p2, s2 = dp.dp_edge(s, phi, 16, alpha=-1.0, T=0.3 * s.max(), join="doubling")
    assert np.abs(np.hypot(p2[:, 0] - 20, p2[:, 1] - 20) - 12.5).max() <= 1.5
    assert s2 <= score + 1e-9


# ---- closed contours in polar coordinates (Fig. 4.16) ---------------------------------------------------

@pytest.mark.parametrize("seed", range(3))
def test_closed_contour_around_a_lobulated_tumour(seed):
    t = cvlib.data.tumour(background="flat", seed=seed)
    pts, radii = dp.dp_closed_contour(t["image"], (50, 46), 32)       # an off-centre cue
    theta = np.arctan2(pts[:, 0] - 48, pts[:, 1] - 48)
    rho = np.hypot(pts[:, 0] - 48, pts[:, 1] - 48)
    assert np.sqrt(np.mean((rho - (20 + 3 * np.sin(3 * theta))) ** 2)) <= 1.0
    assert abs(radii[0] - radii[-1]) <= 1.0


def test_dp_columns_equals_brute_force_open_and_closed():
    rng = np.random.default_rng(0)
    S = rng.random((4, 5))
    for closed in (False, True):
        rows, val = dp.dp_columns(S, alpha=-0.3, closed=closed)
        best = -np.inf
        for r in itertools.product(range(4), repeat=5):
            d = np.abs(np.diff(r))
            if d.max() > 1 or (closed and abs(r[0] - r[-1]) > 1):
                continue
            v = S[list(r), range(5)].sum() - 0.3 * (d.sum() + (abs(r[0] - r[-1]) if closed else 0))
            best = max(best, v)
        assert np.isclose(val, best)


def test_polar_unwrap_samples_circles():
    rr, cc = np.mgrid[:41, :41]
    f = np.hypot(rr - 20.0, cc - 20.0)
    P, r, theta = dp.polar_unwrap(f, (20, 20), 15, n_theta=36)
    assert P.shape == (16, 36) and np.allclose(P, r[:, None], atol=0.3)


# ---- parts and relations: the lung key points (Fig. 4.17) --------------------------------------------------

@pytest.fixture(scope="module")
def lung_model():
    train = [cvlib.data.chest_radiograph(seed=s) for s in range(1, 6)]
    models = []
    for lung in (0, 1):
        kps = [t["keypoints"][lung] for t in train]
        T = dp.keypoint_templates([t["image"] for t in train], kps, size=15)
        regions = [(r - 25, r + 26, c - 25, c + 26) for r, c in np.mean(kps, axis=0)]
        models.append((T, dp.relation_angles(kps), regions))
    return models


@pytest.mark.parametrize("seed", [10, 11, 12])
def test_lung_key_points_are_found(lung_model, seed):
    test = cvlib.data.chest_radiograph(seed=seed)
    for lung, (T, ang, regions) in enumerate(lung_model):
        out = dp.locate_keypoints(test["image"], T, ang, L=5, lam=1.0, regions=regions)
        err = np.hypot(*(out["points"] - test["keypoints"][lung]).T)
        assert err.max() <= 5.0
        # the DP optimum is the best of all L^5 candidate combinations
        pair = [-np.abs(angdiff(ang[k], np.arctan2(*(out["candidates"][k + 1][None] -
                                                      out["candidates"][k][:, None]).transpose(2, 0, 1))))
                for k in range(4)]
        brute = max(sum(out["scores"][k][c[k]] for k in range(5)) +
                    sum(pair[k][c[k], c[k + 1]] for k in range(4))
                    for c in itertools.product(*[range(len(x)) for x in out["scores"]]))
        assert np.isclose(out["value"], brute)


def test_template_score_is_one_on_the_template_itself():
    rng = np.random.default_rng(0)
    f = rng.random((30, 30))
    T = f[10:17, 5:12].copy()
    for method in ("book", "centred"):
        g = dp.template_score(f, T, method)
        assert np.isclose(g[13, 8], 1.0) and g.max() <= 1 + 1e-9


@pytest.mark.parametrize("call, exc, match", [
    (lambda: dp.serial_dp([]), TypeError, "`tables`"),
    (lambda: dp.serial_dp([np.ones((2, 3)), np.ones((2, 2))]), ValueError, "share a variable"),
    (lambda: dp.serial_dp([np.ones((2, 2))], domains=[[0, 1]]), ValueError, "`domains`"),
    (lambda: dp.serial_dp([np.ones((2, 2))], maximize="yes"), TypeError, "`maximize`"),
    (lambda: dp.brute_force([np.ones(3)]), ValueError, "`tables\\[0\\]` must be 2-D"),
    (lambda: dp.parts_and_relations([[1, 2]], [[[1]]]), ValueError, "`pairwise` must have"),
    (lambda: dp.parts_and_relations([[1, 2], [1]], [np.ones((2, 2))]), ValueError, "`pairwise\\[0\\]`"),
    (lambda: dp.eliminate([], {}, []), TypeError, "`factors`"),
    (lambda: dp.eliminate([(("a",), np.ones(2))], {"a": 3}, ["a"]), ValueError, "values"),
    (lambda: dp.eliminate([(("a",), np.ones(2))], {"a": 2}, ["b"]), ValueError, "`order`"),
    (lambda: dp.eliminate([(("a",), np.ones(2))], [2], ["a"]), TypeError, "`domains`"),
    (lambda: dp.dp_edge(np.ones((3, 3)), np.ones((3, 3)), 0), ValueError, "`N`"),
    (lambda: dp.dp_edge(np.ones((3, 3)), np.ones((3, 3)), 3, join="doubling"), ValueError,
     "power of two"),
    (lambda: dp.dp_edge(np.ones((3, 3)), np.ones((3, 3)), 2, successors="west"), ValueError,
     "`successors`"),
    (lambda: dp.dp_edge(np.ones((3, 3)), np.ones((3, 3)), 5, successors="east"), ValueError,
     "no curve"),
    (lambda: dp.polar_unwrap(np.ones((5, 5)), (2, 2), 1, r_min=2), ValueError, "`r_min`"),
    (lambda: dp.dp_columns(np.ones(4)), ValueError, "`score` must be 2-D"),
    (lambda: dp.dp_closed_contour(np.ones((9, 9)), (4, 4), 3, polarity="grey"), ValueError,
     "`polarity`"),
    (lambda: dp.keypoint_templates([np.ones((5, 5))], [[[2, 2]]], size=4), ValueError, "`size`"),
    (lambda: dp.locate_keypoints(np.ones((9, 9)), np.ones((2, 3, 3)), [0, 1]), ValueError,
     "`expected_angles`"),
    (lambda: dp.template_score(np.ones((9, 9)), np.ones((3, 3)), "other"), ValueError, "`method`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_elimination_reports_per_variable_table_sizes():
    rng = np.random.default_rng(3)
    factors = _book_18b(rng)
    doms = {f"x{k}": 3 for k in range(1, 7)}
    *_, sizes = dp.eliminate(factors, doms, [f"x{k}" for k in range(1, 7)], return_sizes=True)
    assert sizes == {"x1": 9, "x2": 27, "x3": 81, "x4": 27, "x5": 9, "x6": 3}

"""Public self-checks for the Chapter 4 exercises: properties only, never the hidden answers."""
import numpy as np

from . import public_check
from ._diagnose import assert_close


@public_check("4.1", hint="arcs join lattice vertices one unit apart; cost = M - |f(p) - f(q)| + eps")
def check_crack_path_shape(ch04):
    """crack_edge_search returns a connected lattice path from start to goal and its cost"""
    f = np.random.default_rng(41).random((6, 7))
    verts, cost = ch04.crack_edge_search(f, (0, 0), (6, 7))
    verts = np.asarray(verts)
    assert verts.ndim == 2 and verts.shape[1] == 2, f"vertices must be (K, 2), got {verts.shape}"
    assert tuple(verts[0]) == (0, 0) and tuple(verts[-1]) == (6, 7), "wrong end points"
    assert np.all(np.abs(np.diff(verts, axis=0)).sum(axis=1) == 1), "steps must be single cracks"
    assert verts[:, 0].min() >= 0 and verts[:, 0].max() <= 6 and verts[:, 1].max() <= 7, \
        "vertices must lie on the (H + 1) x (W + 1) lattice"
    assert float(cost) >= 1e-3 * (len(verts) - 1) - 1e-12, "every crack costs at least eps"


@public_check("4.1", hint="on a constant image every crack costs the same")
def check_crack_flat_image(ch04):
    """on a flat image the path is a shortest lattice path"""
    verts, cost = ch04.crack_edge_search(np.ones((5, 5)), (0, 0), (3, 4), eps=0.5)
    assert len(verts) == 8, "a flat image: the path must be a shortest lattice path (7 cracks)"


@public_check("4.2", hint="x0 = x - t / (2k), y0 = y - t^2 / (4k)")
def check_parabola_shape_and_shift(ch04):
    """hough_parabola returns (K, H, W) votes, and moving the points moves the vertex"""
    x = np.linspace(10, 50, 60)
    pts = np.column_stack([20 + 0.05 * (x - 30) ** 2, x])
    t = 0.1 * (x - 30)
    A = np.asarray(ch04.hough_parabola(pts, t, [0.05, 0.1], (80, 80)), float)
    assert A.shape == (2, 80, 80), f"shape {A.shape}, want (2, 80, 80)"
    assert A.sum() <= 2 * len(x) + 1e-9, "each point votes at most once per k"
    B = np.asarray(ch04.hough_parabola(pts + [7, 3], t, [0.05, 0.1], (80, 80)), float)
    a = np.unravel_index(np.argmax(A[0]), A[0].shape)
    b = np.unravel_index(np.argmax(B[0]), B[0].shape)
    assert (b[0] - a[0], b[1] - a[1]) == (7, 3), "shifting the points must shift the vertex"


@public_check("4.3", hint="your assignment scored by the cycle's own terms must give the value "
                          "you return, wherever the cycle starts")
def check_cycle_consistency(ch04):
    """dp_cycle's value is the value of its assignment, and rotating the cycle changes nothing"""
    rng = np.random.default_rng(43)
    tables = [rng.integers(-5, 6, (3, 3)).astype(float) for _ in range(4)]
    value, x = ch04.dp_cycle(tables)
    assert len(x) == 4, "one index per variable"
    h = sum(tables[n][x[n], x[(n + 1) % 4]] for n in range(4))
    assert abs(h - float(value)) < 1e-9, "the value must equal h at the returned assignment"
    value2, _ = ch04.dp_cycle(tables[1:] + tables[:1])
    assert abs(float(value2) - float(value)) < 1e-9, "rotating the cycle must not change the optimum"


@public_check("4.4", hint="a vote at p + d for each edge pixel p and ring offset d")
def check_single_pixel_votes(ch04):
    """one edge pixel votes the template itself, and the template is point-symmetric"""
    E = np.zeros((21, 21), dtype=bool)
    E[10, 10] = True
    T = np.asarray(ch04.ring_template(5), float)
    assert T.shape == (11, 11), f"template shape {T.shape}, want (11, 11)"
    assert np.allclose(T, T[::-1, ::-1]), "the ring must be point-symmetric"
    A = np.asarray(ch04.circle_votes(E, 5), float)
    assert np.allclose(A[5:16, 5:16], T), "a single edge pixel must vote exactly the ring"
    assert A.sum() == T.sum(), "no votes outside the ring"


@public_check("4.4", hint="rho = x cos(theta) + y sin(theta), x = col, y = row")
def check_projection_total(ch04):
    """line_projection counts every edge pixel once"""
    E = np.random.default_rng(44).random((12, 15)) < 0.2
    p = np.asarray(ch04.line_projection(E, 0.3))
    D = int(np.ceil(np.hypot(12, 15)))
    assert p.shape == (2 * D + 1,), f"shape {p.shape}, want ({2 * D + 1},)"
    assert p.sum() == E.sum(), "every edge pixel must be counted once"


@public_check("4.5", hint="with theta = 0 this is the axis-aligned problem of Eqs. 4.7a-d")
def check_rotated_reduces_to_aligned(ch04):
    """theta = 0 gives the axis-aligned solution (cvlib.hough.ellipse_from_two_points)"""
    import cvlib
    pt = lambda t: np.array([40 + 10 * np.sin(t), 50 + 25 * np.cos(t)])
    ph = lambda t: float(np.arctan2(-np.sin(t) / 10, -np.cos(t) / 25))
    got = ch04.ellipse_from_two_points_rotated(pt(0.5), ph(0.5), pt(2.2), ph(2.2), 0.0)
    ref = cvlib.hough.ellipse_from_two_points(pt(0.5), ph(0.5), pt(2.2), ph(2.2))
    assert got is not None, "this pair has an ellipse (None returned)"
    assert np.allclose(np.asarray(got, float), ref, atol=1e-6), "theta = 0 must match"


@public_check("4.5", hint="rotate points by -theta about the origin, subtract theta from phi")
def check_rotated_covariance(ch04):
    """the same ellipse seen rotated by theta gives the same axes"""
    def sample(theta, t):
        u, w = 25 * np.cos(t), 10 * np.sin(t)
        p = np.array([40 + np.sin(theta) * u + np.cos(theta) * w, 50 + np.cos(theta) * u - np.sin(theta) * w])
        nu, nw = np.cos(t) / 25, np.sin(t) / 10
        g = (np.cos(theta) * nu - np.sin(theta) * nw, np.sin(theta) * nu + np.cos(theta) * nw)
        return p, float(np.arctan2(-g[1], -g[0]))
    for theta in (0.3, 1.1):
        (p1, g1), (p2, g2) = sample(theta, 0.5), sample(theta, 2.2)
        out = ch04.ellipse_from_two_points_rotated(p1, g1, p2, g2, theta)
        assert out is not None and np.allclose(out, (40, 50, 25, 10), atol=1e-6), \
            f"an exact ellipse rotated by {theta} rad is not recovered"


@public_check("4.6", hint="each side's points share one gradient direction (its inward normal)")
def check_hexagon_table_geometry(ch04):
    """the R-table's displacements reach the centre from the hexagon's sides"""
    rt = ch04.hexagon_rtable(10, n_bins=36)
    bins = np.asarray(rt["bins"])
    d = np.asarray(rt["displacements"], float)
    assert d.shape == (len(bins), 2), "one displacement per bin entry"
    assert bins.min() >= 0 and bins.max() < 36, "bins must lie in [0, n_bins)"
    r = np.hypot(*d.T)
    assert r.min() >= 10 * np.sqrt(3) / 2 - 0.5 and r.max() <= 10.5, \
        "displacements must run from the sides to the centre"


# --- exact values at inputs of the checks' own (never the hidden tests') ----------------------


@public_check("4.2", hint="each point votes once per k at the rounded vertex "
                          "(y - t^2/(4k), x - t/(2k)); votes outside the image are dropped")
def check_single_point_votes(ch04):
    """one edge point votes once per k, at the vertex the docstring's formulas give"""
    A = np.asarray(ch04.hough_parabola(np.array([[30.0, 20.0]]), np.array([1.2]),
                                       [0.25, -0.5, 0.02], (60, 40)), float)
    want = np.zeros((3, 60, 40))
    want[0, 29, 18] = want[1, 31, 21] = 1          # k = 0.02 puts the vertex outside
    assert_close(A, want, "the votes of one point (row 30, col 20) with slope 1.2", rtol=0,
                 atol=1e-9)


@public_check("4.4", hint="each edge pixel votes once, whatever its value: count pixels, do "
                          "not sum strengths")
def check_votes_ignore_strength(ch04):
    """circle_votes counts edge pixels, not their strengths"""
    E = np.zeros((30, 30))
    E[10, 12], E[20, 5] = 3.0, 0.5
    assert_close(ch04.circle_votes(E, 4), ch04.circle_votes(E != 0, 4),
                 "votes of two edge pixels of strengths 3 and 0.5", rtol=0, atol=1e-9)


# --- properties the first checks left open (found with a corpus of class-style wrong answers) --


def _crack_cost(f, a, b, eps):
    """The cost of the crack between lattice vertices a and b, from the docstring's rule."""
    H, W = f.shape
    (i, j), (k, m) = sorted([tuple(a), tuple(b)])
    if j == m:                        # down the lattice: between pixels (i, j - 1) and (i, j)
        mag = abs(f[i, j - 1] - f[i, j]) if 0 < j < W else 0.0
    else:                             # across: between pixels (i - 1, j) and (i, j)
        mag = abs(f[i - 1, j] - f[i, j]) if 0 < i < H else 0.0
    largest = max(np.abs(np.diff(f, axis=ax)).max() for ax in (0, 1))
    return largest - mag + eps


def _lattice_graph(f, eps):
    from scipy.sparse import lil_matrix
    H, W = f.shape
    n = (H + 1) * (W + 1)
    g = lil_matrix((n, n))
    idx = lambda i, j: i * (W + 1) + j
    for i in range(H + 1):
        for j in range(W + 1):
            for k, m in ((i + 1, j), (i, j + 1)):
                if k <= H and m <= W:
                    g[idx(i, j), idx(k, m)] = g[idx(k, m), idx(i, j)] = \
                        _crack_cost(f, (i, j), (k, m), eps)
    return g.tocsr(), idx


@public_check("4.1", hint="the cost is the sum of M - magnitude + eps over the path's cracks, "
                          "and the path is the cheapest one: strong edges are cheap")
def check_crack_path_cost_and_optimality(ch04):
    """the returned cost is the sum of the path's arc costs, and no path is cheaper"""
    from scipy.sparse.csgraph import dijkstra
    f = np.random.default_rng(45).integers(0, 9, (5, 6)).astype(float)
    eps = 0.01
    verts, cost = ch04.crack_edge_search(f, (0, 1), (5, 4), eps=eps)
    verts = np.asarray(verts, int)
    assert verts.ndim == 2 and verts.shape[1] == 2 and tuple(verts[0]) == (0, 1) and \
        tuple(verts[-1]) == (5, 4), "the path must run from start (0, 1) to goal (5, 4), " \
                                    "as (i, j) rows"
    total = sum(_crack_cost(f, a, b, eps) for a, b in zip(verts[:-1], verts[1:]))
    assert_close(float(cost), total, "the cost returned against the sum of the arc costs of "
                 "the path returned", rtol=1e-9)
    g, idx = _lattice_graph(f, eps)
    best = dijkstra(g, indices=idx(0, 1))[idx(5, 4)]
    assert_close(total, best, "the path's cost against the cheapest path's (Dijkstra)",
                 rtol=1e-9)


@public_check("4.3", hint="compare with trying every assignment on a small cycle: the closing "
                          "term between the last variable and the first counts too")
def check_cycle_against_brute_force(ch04):
    """dp_cycle finds the maximum that trying every assignment finds"""
    import itertools
    rng = np.random.default_rng(46)
    tables = [rng.normal(size=(3, 3)) for _ in range(5)]
    best = max(sum(tables[n][x[n], x[(n + 1) % 5]] for n in range(5))
               for x in itertools.product(range(3), repeat=5))
    value, x = ch04.dp_cycle(tables)
    assert_close(float(value), best, "dp_cycle's maximum of five random 3 x 3 tables, against "
                 "all 243 assignments", rtol=1e-9)


@public_check("4.4", hint="rho = col cos(theta) + row sin(theta), rounded half away from zero, "
                          "shifted by D = ceil(hypot(H, W)) so that index D is rho = 0")
def check_projection_values(ch04):
    """line_projection of a few edge pixels, bin by bin"""
    E = np.zeros((9, 11), bool)
    pix = [(1, 2), (4, 7), (8, 10), (6, 0), (3, 3)]
    for r, c in pix:
        E[r, c] = True
    theta = 2.2
    D = int(np.ceil(np.hypot(9, 11)))
    rho = np.array([c * np.cos(theta) + r * np.sin(theta) for r, c in pix])
    want = np.bincount((np.sign(rho) * np.floor(np.abs(rho) + 0.5)).astype(int) + D,
                       minlength=2 * D + 1)
    assert_close(np.asarray(ch04.line_projection(E, theta), float), want, "line_projection of "
                 "five edge pixels at theta = 2.2 rad", rtol=0, atol=1e-9)


def _ellipse_points(row0, col0, a, b, theta, n):
    """Points (row, col) of an ellipse (first axis at theta from +col toward +row) and the
    angles of the gradient there, pointing inward (a bright ellipse on a dark ground)."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    u, w = a * np.cos(t), b * np.sin(t)                   # along the first and second axis
    cos_t, sin_t = np.cos(theta), np.sin(theta)
    cols, rows = col0 + cos_t * u - sin_t * w, row0 + sin_t * u + cos_t * w
    gu, gw = -np.cos(t) / a, -np.sin(t) / b              # toward the centre (brighter inside)
    g_col, g_row = cos_t * gu - sin_t * gw, sin_t * gu + cos_t * gw
    return np.column_stack([rows, cols]), np.arctan2(g_row, g_col)


@public_check("4.5", hint="report the ellipse canonically: a >= b (swap the axes and turn theta "
                          "by pi/2 if needed), theta in [0, pi) and in radians")
def check_detects_an_exact_ellipse(ch04):
    """hough_ellipse_rotated finds an exact ellipse drawn with its first axis the shorter"""
    pts, phi = _ellipse_points(30.0, 34.0, 9.0, 16.0, 0.4, 48)
    got = ch04.hough_ellipse_rotated(pts, phi, np.array([0.0, 0.4, 0.8]), (64, 70),
                                     (8, 18), (8, 18), max_pairs=2000, seed=1)
    got = np.asarray(got, float)
    assert got.shape == (5,), f"expected (row0, col0, a, b, theta), got shape {got.shape}"
    assert_close(got[:4], [30.0, 34.0, 16.0, 9.0], "(row0, col0, a, b) of an ellipse with "
                 "semi-axes 9 along theta = 0.4 and 16 across", rtol=0, atol=1.01)
    assert_close(got[4], 0.4 + np.pi / 2, "its theta, canonical", rtol=0, atol=1e-6)


@public_check("4.6", hint="phi is the inward normal's angle from +col toward +row: its "
                          "direction (sin phi, cos phi) as (row, col) points from the side to "
                          "the centre")
def check_rtable_bins_match_normals(ch04):
    """every stored displacement reaches the centre along its bin's gradient direction"""
    side, n_bins = 12, 36
    rt = ch04.hexagon_rtable(side, n_bins=n_bins)
    bins = np.asarray(rt["bins"])
    d = np.asarray(rt["displacements"], float)
    phi = (bins + 0.5) * 2 * np.pi / n_bins - np.pi          # the centre of each bin
    along = d[:, 0] * np.sin(phi) + d[:, 1] * np.cos(phi)
    inradius = side * np.sqrt(3) / 2
    assert np.all(along > inradius * np.cos(np.pi / n_bins) - 0.5), \
        "some displacements do not point along their bin's gradient direction (the inward " \
        "normal of their side)"


@public_check("4.6", hint="keep the `num` strongest peaks at least 10 px apart, as [row, col, "
                          "rotation]")
def check_detects_two_hexagons(ch04):
    """detect_hexagons finds two drawn hexagons, as (row, col) and apart"""
    from skimage.draw import polygon
    img = np.zeros((90, 100))
    ang = np.arange(6) * np.pi / 3
    for r0, c0 in ((28, 30), (60, 68)):
        rr, cc = polygon(r0 + 12 * np.sin(ang), c0 + 12 * np.cos(ang), img.shape)
        img[rr, cc] = 1.0
    got = np.asarray(ch04.detect_hexagons(img, 12, np.array([0.0, 0.3]), num=2), float)
    assert got.shape == (2, 3), f"expected two rows [row, col, rotation], got {got.shape}"
    found = sorted(map(tuple, np.rint(got[:, :2]).astype(int)))
    ok = all(np.hypot(fr - r, fc - c) <= 2 for (fr, fc), (r, c) in
             zip(found, [(28, 30), (60, 68)]))
    assert ok, f"the two hexagons drawn at (28, 30) and (60, 68) were found at {found}"

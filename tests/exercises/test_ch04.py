"""Hidden tests of the Chapter 4 exercises (graded against ``impl.ch04``)."""
import itertools

import networkx as nx
import numpy as np
import pytest
from scipy import ndimage as ndi
from skimage.draw import circle_perimeter, ellipse, polygon
from skimage.feature import canny
from skimage.measure import EllipseModel
from skimage.transform import hough_circle

import cvlib

from _expect import array, close, equal, number, reference, is_seq, fail, _fail
from cvlib.checks._diagnose import _SENTENCES


def _fail(msg):
    fail(msg)


# --- Exercise 4.1 -------------------------------------------------------------------------------------

def _crack_graph(f, eps):
    """The crack graph of the exercise statement, built independently with networkx (once per
    image and grading process; frozen: no test can change it)."""
    f = np.ascontiguousarray(f, dtype=float)
    return _crack_graph_of(f.shape, f.tobytes(), float(eps))


@reference
def _crack_graph_of(shape, data, eps):
    f = np.frombuffer(data).reshape(shape)
    H, W = f.shape
    mags = {}
    for i in range(H):
        for j in range(W + 1):           # vertical cracks (i, j)-(i+1, j)
            mags[((i, j), (i + 1, j))] = abs(f[i, j - 1] - f[i, j]) if 0 < j < W else 0.0
    for i in range(H + 1):
        for j in range(W):               # horizontal cracks (i, j)-(i, j+1)
            mags[((i, j), (i, j + 1))] = abs(f[i - 1, j] - f[i, j]) if 0 < i < H else 0.0
    M = max(mags.values())
    G = nx.Graph()
    for (u, w), m in mags.items():
        G.add_edge(u, w, weight=M - m + eps)
    return nx.freeze(G)


def _step(seed, flat_rows=None, level=None):
    rng = np.random.default_rng(seed)
    f = np.zeros((20, 20))
    f[:, 10:] = 1.0
    if flat_rows is not None:
        f[flat_rows, 10:] = level
        f[flat_rows, :10] = level
    return f + 0.05 * rng.standard_normal(f.shape)


def _crack_result(impl, f, case, eps=1e-3):
    out = impl.ch04.crack_edge_search(f, (0, 10), (20, 10), eps=eps)
    if not is_seq(out) or len(out) != 2:
        _fail(f"{case}: crack_edge_search must return (vertices, cost)")
    verts = array(out[0], case + ", vertices", dtype_kind="iuf")
    if verts.ndim != 2 or verts.shape[1] != 2:
        _fail(f"{case}: the vertices must be a (K, 2) array, got shape {verts.shape}")
    return verts.astype(int), number(out[1], case + ", cost")


@pytest.mark.points(3)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_ex4_1_crack_search_follows_a_step(impl, seed):
    f = _step(seed)
    case = f"vertical step with noise (seed {seed}), vertex (0, 10) to (20, 10)"
    verts, cost = _crack_result(impl, f, case)
    straight = np.column_stack([np.arange(21), np.full(21, 10)])   # down the step's crack column
    if verts.shape == straight.shape:      # the whole path at once: (j, i) for (i, j) is named
        close(verts, straight, f"{case}: the path's vertices (i, j)", rtol=0, atol=0.5)
    if tuple(verts[0]) != (0, 10) or tuple(verts[-1]) != (20, 10):
        _fail(f"{case}: the path must start at (0, 10) and end at (20, 10)")
    if not np.all(np.abs(np.diff(verts, axis=0)).sum(axis=1) == 1):
        _fail(f"{case}: consecutive vertices must be one crack apart")
    if not np.all(verts[:, 1] == 10):
        _fail(f"{case}: the path leaves the crack column of the step")
    G = _crack_graph(f, 1e-3)
    close(cost, nx.dijkstra_path_length(G, (0, 10), (20, 10)), case + ", cost", rtol=0, atol=1e-9)
    close(cost, nx.path_weight(G, [tuple(v) for v in verts], "weight"), case + ", cost of the path",
          rtol=0, atol=1e-9)


@pytest.mark.points(2)
@pytest.mark.parametrize("level", [0.0, 0.5])
def test_ex4_1_crack_search_crosses_a_gap(impl, level):
    f = _step(4, flat_rows=slice(8, 12), level=level)
    case = f"step with rows 8-11 at constant {level} (no contrast)"
    verts, cost = _crack_result(impl, f, case)
    if not np.all(verts[:, 1] == 10):
        _fail(f"{case}: the cheapest route across the gap is straight; the path left column 10")
    close(cost, nx.dijkstra_path_length(_crack_graph(f, 1e-3), (0, 10), (20, 10)), case + ", cost",
          rtol=0, atol=1e-9)


@pytest.mark.points(3)
def test_ex4_1_crack_search_on_ordinary_images(impl):
    """Random smooth images and vertices in different rows and columns: the path bends, so
    every kind of move and crack is used; its cost is the shortest path's (networkx)."""
    rng = np.random.default_rng(41)
    for trial, (shape, start, goal) in enumerate([((12, 15), (0, 3), (12, 11)),
                                                  ((10, 10), (2, 9), (9, 1)),
                                                  ((9, 14), (9, 13), (0, 0)),
                                                  ((10, 13), (5, 0), (6, 13))]):
        f = ndi.gaussian_filter(rng.random(shape), 1.0) * 4
        if trial == 3:                    # a horizontal step: the strongest cracks horizontal
            f[5:] += 2.0
        case = f"a random smooth {shape[0]} x {shape[1]} image (trial {trial})"
        out = impl.ch04.crack_edge_search(f.copy(), start, goal, eps=0.05)
        if not is_seq(out) or len(out) != 2:
            _fail(f"{case}: crack_edge_search must return (vertices, cost)")
        verts = np.asarray(array(out[0], case + ", vertices", dtype_kind="iuf"), int)
        if verts.ndim != 2 or verts.shape[1] != 2:
            _fail(f"{case}: the vertices must be a (K, 2) array, got shape {verts.shape}")
        if tuple(verts[0]) != tuple(start) or tuple(verts[-1]) != tuple(goal):
            _fail(f"{case}: the path must start at start and end at goal")
        if not np.all(np.abs(np.diff(verts, axis=0)).sum(axis=1) == 1):
            _fail(f"{case}: consecutive vertices must be one crack apart")
        if verts.min() < 0 or np.any(verts.max(axis=0) > shape):
            _fail(f"{case}: the path leaves the lattice of pixel corners")
        G = _crack_graph(f, 0.05)
        cost = number(out[1], case + ", cost")
        close(cost, nx.dijkstra_path_length(G, start, goal), case + ", the cost (the least "
              "cost over all crack paths)", rtol=1e-9)
        close(nx.path_weight(G, [tuple(v) for v in verts], "weight"), cost,
              case + ", the cost of the returned path", rtol=1e-9)


# --- Exercise 4.2 -------------------------------------------------------------------------------------

K_GRID = np.round(np.arange(0.005, 0.0401, 0.0025), 4)


@pytest.mark.points(3)
@pytest.mark.parametrize("k, r0, c0, half", [(0.02, 40, 64, 40), (0.0325, 21, 77, 30)],
                         ids=["first", "second"])
def test_ex4_2_parabola_analytic_points(impl, k, r0, c0, half):
    x = c0 + np.linspace(-half, half, 200)
    y = r0 + k * (x - c0) ** 2
    pts, slopes = np.column_stack([y, x]), 2 * k * (x - c0)
    A = array(impl.ch04.hough_parabola(pts.copy(), slopes.copy(), K_GRID, (128, 128)),
              "200 exact points of a parabola", shape=(len(K_GRID), 128, 128))
    # the true k's plane (its votes are exact integers: no rounding ties), as an image, so that
    # (col, row) for (row, col) is named
    true_k = int(np.argmin(np.abs(K_GRID - k)))
    close(A[true_k], _votes(pts, slopes, K_GRID[true_k:true_k + 1], (128, 128))[0],
          "200 exact points of a parabola: the votes for its own k", rtol=0, atol=1e-9)
    m, r, c = np.unravel_index(np.argmax(A), A.shape)
    if (float(K_GRID[m]), int(r), int(c)) != (k, r0, c0):
        _fail("200 exact points of a parabola: the accumulator's maximum is not at the "
              "parabola's (k, vertex row, vertex col)")
    close(A.max(), 200, "exact parabola: votes at the maximum")
    # each point votes once per k: the accumulator holds one vote per point (inside) per k
    close(A.sum(axis=(1, 2)).max(), 200, "exact parabola: the most votes cast for one k")


def _votes(pts, slopes, ks, shape):
    """The parabola accumulator counted vote by vote (rounding halves up, as floor(v + 0.5))."""
    ref = np.zeros((len(ks),) + tuple(shape))
    for m, k in enumerate(ks):
        for (y, x), t in zip(pts, slopes):
            r, c = int(np.floor(y - t * t / (4 * k) + 0.5)), int(np.floor(x - t / (2 * k) + 0.5))
            if 0 <= r < shape[0] and 0 <= c < shape[1]:
                ref[m, r, c] += 1
    return ref


@pytest.mark.points(2)
def test_ex4_2_accumulator_at_ordinary_inputs(impl):
    """Random points and slopes (off the pixel grid, so no rounding ties), several k: the whole
    accumulator against votes counted one by one, including votes that fall outside."""
    rng = np.random.default_rng(42)
    pts = np.column_stack([rng.uniform(0, 40, 60), rng.uniform(0, 50, 60)])
    slopes = rng.uniform(-3, 3, 60)
    ks = np.array([0.05, 0.11, -0.08, 0.3])
    # two points whose vertex for k = -0.08 rounds to row 40 / col 50, just outside
    pts = np.r_[pts, [[39.4, 25.0], [20.0, 49.45]]]
    slopes = np.r_[slopes, np.sqrt(0.6 * 4 * 0.08) * 0.999, 2 * 0.08 * 0.55 * 1.001]
    A = array(impl.ch04.hough_parabola(pts.copy(), slopes.copy(), ks.copy(), (40, 50)),
              "votes of 62 random points", shape=(4, 40, 50))
    close(A, _votes(pts, slopes, ks, (40, 50)), "the accumulator of 62 random points with random slopes, four k (some "
          "negative), on a 40 x 50 image", rtol=0, atol=1e-9)


@pytest.mark.points(3)
def test_ex4_2_parabola_rendered_with_sobel_slopes(impl):
    img = np.zeros((128, 128))
    x = np.linspace(10, 118, 4000)
    y = 30 + 0.015 * (x - 60) ** 2
    keep = (y >= 0) & (y < 127)
    img[np.round(y[keep]).astype(int), np.round(x[keep]).astype(int)] = 1.0
    gx, gy = cvlib.edges.sobel(img)
    s = np.hypot(gx, gy)
    sel = (s > 0.3 * s.max()) & (gy != 0)
    pts = np.argwhere(sel)
    A = array(impl.ch04.hough_parabola(pts, -gx[sel] / gy[sel], K_GRID, img.shape),
              "rendered parabola", shape=(len(K_GRID), 128, 128))
    m, r, c = np.unravel_index(np.argmax(ndi.uniform_filter(A, size=(1, 3, 3))), A.shape)
    k_true = int(np.argmin(np.abs(K_GRID - 0.015)))
    if abs(m - k_true) > 1 or abs(r - 30) > 2 or abs(c - 60) > 2:
        _fail("a rendered parabola, slopes from Sobel: the smoothed accumulator's maximum is "
              "not within 1 k-bin and 2 px of the truth")


# --- Exercise 4.3 -------------------------------------------------------------------------------------

def _cycle_tables(seed):
    rng = np.random.default_rng(100 + seed)
    return [rng.integers(-9, 10, (4, 4)).astype(float) for _ in range(6)]


@reference
def _cycle_brute_force(seed):
    """The best total of the random cycle `seed`, by trying all 4^6 assignments."""
    tables = _cycle_tables(seed)
    return max(sum(tables[n][x[n], x[(n + 1) % 6]] for n in range(6))
               for x in itertools.product(range(4), repeat=6))


@pytest.mark.points(4)
@pytest.mark.parametrize("seed", range(10))
def test_ex4_3_cycle_equals_brute_force(impl, seed):
    tables = _cycle_tables(seed)
    case = f"random cycle of 6 variables with 4 values (seed {seed})"
    out = impl.ch04.dp_cycle(tables)
    if not is_seq(out) or len(out) != 2:
        _fail(f"{case}: dp_cycle must return (value, assignment)")
    value = number(out[0], case + ", value")
    assign = array(out[1], case + ", assignment", shape=(6,), dtype_kind="iu")
    close(value, _cycle_brute_force(seed), case + ", value")
    close(sum(tables[n][assign[n], assign[(n + 1) % 6]] for n in range(6)), value,
          case + ", value of the returned assignment")


@pytest.mark.points(1)
def test_ex4_3_cost_growth(impl):
    out = impl.ch04.dp_cycle_cost_exponents()
    if not isinstance(out, dict) or set(out) != {"K", "N"}:
        _fail("dp_cycle_cost_exponents must return a dict with keys 'K' and 'N'")
    equal((number(out["K"], "exponent of K"), number(out["N"], "exponent of N")), (3.0, 1.0),
          "the growth of the cycle DP's work with K and N")


# --- Exercise 4.4 -------------------------------------------------------------------------------------

@pytest.mark.points(2)
@pytest.mark.parametrize("R", [3, 7, 12])
def test_ex4_4_votes_are_a_convolution_with_the_ring(impl, R):
    rng = np.random.default_rng(R)
    E = rng.random((64, 64)) < 0.05
    case = f"random sparse edges (64 x 64, 5%), R = {R}"
    T = array(impl.ch04.ring_template(R), case + ", template", shape=(2 * R + 1, 2 * R + 1))
    A = array(impl.ch04.circle_votes(E, R), case + ", votes", shape=(64, 64))
    close(A, ndi.convolve(E.astype(float), T.astype(float), mode="constant"),
          case + ": votes against the convolution with your template", rtol=0, atol=1e-9)
    # edge strengths, on an oblong image: every edge pixel votes once, whatever its strength
    strength = np.where(rng.random((40, 70)) < 0.05, rng.uniform(0.5, 3.0, (40, 70)), 0.0)
    A = array(impl.ch04.circle_votes(strength, R), f"votes of graded edges (40 x 70), R = {R}",
              shape=(40, 70))
    close(A, ndi.convolve((strength != 0).astype(float), T.astype(float), mode="constant"),
          f"votes of an edge image of varying strengths (40 x 70), R = {R}: each edge pixel "
          "votes once", rtol=0, atol=1e-9)
    # one edge pixel: its votes are the ring around it (vote at p + d), cut at the border
    E1 = np.zeros((40, 70))
    E1[5, 60] = 1
    A = array(impl.ch04.circle_votes(E1, R), f"votes of one edge pixel, R = {R}", shape=(40, 70))
    expected = np.zeros((40 + 2 * R, 70 + 2 * R))
    expected[5:5 + 2 * R + 1, 60:60 + 2 * R + 1] = T
    close(A, expected[R:R + 40, R:R + 70], f"votes of a single edge pixel near the border, "
          f"R = {R}", rtol=0, atol=1e-9)


@pytest.mark.points(2)
@pytest.mark.parametrize("R", [3, 7, 12])
def test_ex4_4_template_is_a_digital_circle(impl, R):
    T = array(impl.ch04.ring_template(R), f"R = {R} template", shape=(2 * R + 1, 2 * R + 1))
    rr, cc = np.nonzero(T)
    d = np.hypot(rr - R, cc - R)
    if len(rr) == 0 or np.abs(d - R).max() > 1.0:
        _fail(f"R = {R}: the template's nonzero cells must lie within 1 px of a circle of radius R")
    angles = np.arctan2(rr - R, cc - R)
    if len(np.unique(np.floor((angles + np.pi) / (np.pi / 4)))) < 8:
        _fail(f"R = {R}: the ring must cover all eight octants")
    if not np.allclose(T, T[::-1, ::-1]) or not np.allclose(T, T.T):
        _fail(f"R = {R}: the ring must be symmetric (the same in every octant)")
    if len(rr) < 4 * R:
        _fail(f"R = {R}: the ring has too few pixels to be a closed digital circle")


@pytest.mark.points(1)
def test_ex4_4_votes_find_a_circle(impl):
    E = np.zeros((64, 64), dtype=bool)
    E[circle_perimeter(30, 34, 9)] = True
    A = array(impl.ch04.circle_votes(E, 9), "a digital circle of radius 9", shape=(64, 64))
    if tuple(int(i) for i in np.unravel_index(np.argmax(A), A.shape)) != (30, 34):
        _fail("a digital circle of radius 9: the maximum vote is not at its centre")


@pytest.mark.points(2)
@pytest.mark.parametrize("deg", [-90, -37, 0, 45, 89])
def test_ex4_4_line_projection(impl, deg):
    shape = (30, 40) if deg % 2 else (31, 40)        # the diagonal: an integer, or not
    E = np.random.default_rng(deg + 200).random(shape) < 0.1
    theta = np.deg2rad(deg)
    case = f"random edges {shape[0]} x {shape[1]}, theta = {deg} deg"
    D = int(np.ceil(np.hypot(*shape)))
    got = array(impl.ch04.line_projection(E, theta), case, shape=(2 * D + 1,))
    rows, cols = np.nonzero(E)
    rho = cols * np.cos(theta) + rows * np.sin(theta)
    idx = (np.sign(rho) * np.floor(np.abs(rho) + 0.5)).astype(int) + D
    close(got, np.bincount(idx, minlength=2 * D + 1), case, rtol=0, atol=0)
    # the projection is the column of the line Hough accumulator
    H, th, _ = cvlib.hough.hough_lines(E, theta=np.array([theta]))
    close(got, H[:, 0], case + ", against the line Hough accumulator", rtol=0, atol=0)


# --- Exercise 4.5 -------------------------------------------------------------------------------------

def _rotated_point(y0, x0, a, b, theta, t):
    u, w = a * np.cos(t), b * np.sin(t)
    p = np.array([y0 + np.sin(theta) * u + np.cos(theta) * w,
                  x0 + np.cos(theta) * u - np.sin(theta) * w])
    nu, nw = np.cos(t) / a, np.sin(t) / b
    gx = np.cos(theta) * nu - np.sin(theta) * nw
    gy = np.sin(theta) * nu + np.cos(theta) * nw
    return p, float(np.arctan2(-gy, -gx))


@pytest.mark.points(4)
def test_ex4_5_two_points_recover_rotated_ellipses(impl):
    rng = np.random.default_rng(7)
    checked = 0
    while checked < 20:                       # a sandbox round trip each
        y0, x0 = rng.uniform(30, 90, 2)
        a, b = rng.uniform(8, 40, 2)
        theta = rng.uniform(0, np.pi)
        t1, t2 = rng.uniform(0, 2 * np.pi, 2)
        (p1, g1), (p2, g2) = (_rotated_point(y0, x0, a, b, theta, t) for t in (t1, t2))
        if np.hypot(*(p1 - p2)) < 8 or abs(np.sin(g1 - g2)) < 0.2:
            continue
        case = f"exact points of an ellipse rotated by {np.degrees(theta):.1f} deg"
        out = impl.ch04.ellipse_from_two_points_rotated(p1, g1, p2, g2, theta)
        if out is None:
            continue                       # a degenerate pair in the rotated frame
        close(np.asarray(out, float), [y0, x0, a, b], case, rtol=0, atol=1e-6)
        checked += 1


@reference
def _rendered_ellipse(r0, c0, a0, b0, deg):
    """A rotated ellipse rendered in 160 x 160, its Canny edge points, their gradient angles and
    the centre of the ellipse fitted to them (x, y): built once per grading process."""
    img = np.zeros((160, 160))
    rr, cc = ellipse(r0, c0, b0, a0, shape=img.shape, rotation=-np.deg2rad(deg))
    img[rr, cc] = 1.0
    img = ndi.gaussian_filter(img, 1.0)
    E = canny(img, sigma=1.0)
    pts = np.argwhere(E)
    _, phi = cvlib.edges.gradient(img)
    model = EllipseModel.from_estimate(pts[:, ::-1].astype(float))
    return img.shape, pts, phi[E], tuple(float(c) for c in model.center)


@pytest.mark.points(4)
@pytest.mark.parametrize("r0, c0, a0, b0, deg, start, step", [(70, 80, 35, 20, 30, 0, 6),
                                                             (85, 70, 30, 16, 124, 4, 8)],
                         ids=["first", "second"])
def test_ex4_5_rotated_ellipse_in_an_image(impl, r0, c0, a0, b0, deg, start, step):
    shape, pts, phi_e, model_centre = _rendered_ellipse(r0, c0, a0, b0, deg)
    case = "a rendered rotated ellipse"
    # the true orientation is one of the trial angles (the second grid does not start at 0), so
    # the right bin wins by far with 1500 pairs (checked for 20 seeds of the pair sampling, as
    # with 1000) and is the only one within 0.75 steps
    out = array(impl.ch04.hough_ellipse_rotated(pts.copy(), phi_e.copy(),
                                                np.deg2rad(np.arange(start, 180, step)), shape,
                                                (25, 45), (12, 30), max_pairs=1500),
                case, shape=(5,))
    row0, col0, a, b, theta = out
    if np.hypot(row0 - r0, col0 - c0) > 1.5 or np.hypot(row0 - model_centre[1], col0 - model_centre[0]) > 1.5:
        _fail(f"{case}: the centre is more than 1.5 px off")
    if abs(a - a0) > 1.5 or abs(b - b0) > 1.5:
        _fail(f"{case}: the semi-axes (canonical a >= b) are more than 1.5 px off")
    if not 0 <= theta < np.pi:
        in_degrees = abs((theta - deg + 90) % 180 - 90) <= 1.5 * step
        _fail(f"{case}: theta must be canonical, in [0, pi)" +
              (f"; {_SENTENCES['degrees where radians are expected']}" if in_degrees else ""))
    err = abs((np.degrees(theta) - deg + 90) % 180 - 90)
    if err > 0.75 * step:
        _fail(f"{case}: the orientation is not the trial angle nearest the ellipse's (mod 180)")


# --- Exercise 4.6 -------------------------------------------------------------------------------------

HEXAGONS = {0: ((40, 40, 0.0), (85, 90, 20.0)), 1: ((90, 35, 40.0), (38, 80, 10.0))}


def _hexagons(seed=0):
    img = np.full((128, 128), 0.2)
    for r0, c0, rot in ((r, c, np.deg2rad(d)) for r, c, d in HEXAGONS[seed]):
        ang = np.arange(6) * np.pi / 3 + rot
        rr, cc = polygon(r0 + 15 * np.sin(ang), c0 + 15 * np.cos(ang), img.shape)
        img[rr, cc] = 0.8
    return ndi.gaussian_filter(img, 1.0) + 0.03 * np.random.default_rng(seed).standard_normal(img.shape)


@pytest.mark.points(2)
def test_ex4_6_hexagon_rtable_has_six_orientations(impl):
    rt = impl.ch04.hexagon_rtable(15, n_bins=72)
    if not isinstance(rt, dict) or not {"bins", "displacements"} <= set(rt):
        _fail("hexagon_rtable must return a dict with 'bins' and 'displacements'")
    bins = array(rt["bins"], "hexagon R-table bins", dtype_kind="iu")
    disp = array(rt["displacements"], "hexagon R-table displacements", shape=(len(bins), 2))
    equal(len(np.unique(bins)), 6, "side-15 hexagon, 72 bins: the number of non-empty bins")
    dist = np.hypot(*disp.T)
    if dist.min() < 15 * np.sqrt(3) / 2 - 0.5 or dist.max() > 15 + 0.5:
        _fail("side-15 hexagon: displacements must reach the centre from points on the sides")
    # bin counts whose edges do not fall on a side's normal (30 + 60 k degrees): no rounding tie
    for side, n_bins in ((8, 40), (21, 90)):
        rt = impl.ch04.hexagon_rtable(side, n_bins=n_bins)
        case = f"side-{side} hexagon, {n_bins} bins"
        bins = array(rt["bins"], case + ": bins", dtype_kind="iu")
        disp = array(rt["displacements"], case + ": displacements", shape=(len(bins), 2))
        equal(len(np.unique(bins)), 6, case + ": the number of non-empty bins")
        if bins.min() < 0 or bins.max() >= n_bins:
            _fail(f"{case}: bins must lie in 0 .. n_bins - 1")
        # each side's points reach the centre along that side's inward normal (the gradient
        # of a bright hexagon): d . n = apothem, and the bin is the normal's orientation bin
        apothem = side * np.sqrt(3) / 2
        mids = np.radians(np.arange(6) * 60 + 30)
        inward = -np.column_stack([np.sin(mids), np.cos(mids)])          # (d_row, d_col)
        phi = np.arctan2(inward[:, 0], inward[:, 1])
        want = np.floor((phi + np.pi) / (2 * np.pi) * n_bins).astype(int) % n_bins
        equal(sorted(int(b) for b in np.unique(bins)), sorted(want.tolist()),
              f"{case}: the orientation bins of the six sides")
        for b, normal in zip(want, inward):
            d = disp[bins == b]
            close(d @ normal, np.full(len(d), apothem), f"{case}: the component along the "
                  "side's inward normal of each displacement stored in its bin", rtol=1e-6)
        dist = np.hypot(*disp.T)
        if dist.min() < apothem - 0.5 or dist.max() > side + 0.5:
            _fail(f"{case}: displacements must reach the centre from points on the sides")


@pytest.mark.points(4)
@pytest.mark.parametrize("seed", [0, 1])
def test_ex4_6_two_hexagons_found_with_their_rotations(impl, seed):
    case = f"two rotated hexagons of side 15 (scene {seed})"
    out = array(impl.ch04.detect_hexagons(_hexagons(seed), 15, np.deg2rad(np.arange(0, 60, 5))),
                case, shape=(2, 3))
    for n, (r0, c0, rot) in enumerate(HEXAGONS[seed]):
        d = np.hypot(out[:, 0] - r0, out[:, 1] - c0)
        k = int(np.argmin(d))
        if d[k] > 1.0:
            _fail(f"{case}: hexagon {n + 1} of 2 is not found within 1 px of its centre")
        err = abs((np.degrees(out[k, 2]) - rot + 30) % 60 - 30)
        if err > 5:
            _fail(f"{case}: hexagon {n + 1} of 2 is found more than 5 deg from its rotation")

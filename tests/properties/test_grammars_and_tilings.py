"""Properties of the texture grammars and tilings of §6.3: closed forms and brute force.

Modules: grammars.array (the checkerboard grammar's closed-form board and step counts, the
herringbone as the tiled primitive), grammars.shape (regular_polygon's sides and angles, a
shape grammar's derivation commutes with a similarity of its start shape), grammars.hexagon
(the generated honeycomb is the connected set of lattice hexagons inside the region, found by
breadth-first search over the lattice), grammars.reptile (the derivation's row counts, and the
scales and gaps partition the interior), texture.tessellations (the tiles of an Archimedean
tiling do not overlap, cover the inside of the patch, and every interior vertex has the
configuration, counted by brute force over the polygons' corners).
"""
import numpy as np
from hypothesis import assume, given, strategies as st
from scipy.spatial import ConvexHull

from cvlib.grammars import array, hexagon, shape
from cvlib.grammars.reptile import reptile, reptile_derivation
from cvlib.texture import tessellations

sides = st.integers(1, 7)


@given(sides, sides, st.data(), st.sampled_from(["parallel", "sequential"]))
def test_checkerboard_grammar_fills_the_board_by_the_closed_form(h, w, data, mode):
    r0, c0 = data.draw(st.integers(0, h - 1)), data.draw(st.integers(0, w - 1))
    board = np.full((h, w), "b")
    board[r0, c0] = "S"
    out, steps = array.checkerboard_grammar().run(board, mode=mode)
    first = int(out[r0, c0])                 # S -> 0 is the first rule: it wins
    rr, cc = np.mgrid[0:h, 0:w]
    expected = (first + rr + cc - r0 - c0) % 2
    assert first == 0
    assert (out.astype(int) == expected).all()
    if mode == "sequential":                 # one cell per step
        assert steps == h * w
    else:                                    # a front moving one cell (4-neighbour) per step
        far = max(r0, h - 1 - r0) + max(c0, w - 1 - c0)
        assert steps == 1 + far


@given(st.integers(1, 4), st.integers(1, 4), st.data(), st.integers(2, 4), st.integers(2, 4),
       st.integers(0, 2 ** 16))
def test_herringbone_is_its_primitive_tiled(rows, cols, data, bh, bw, seed):
    start = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    block = np.random.default_rng(seed).integers(0, 2, (bh, bw)).astype(np.uint8)
    initial, terminal, final = array.herringbone((rows, cols), start, block)
    assert (initial == "S").sum() == 1 and initial[start] == "S"
    assert (terminal == "a").all()
    assert final.dtype == np.uint8
    assert np.array_equal(final, np.tile(block, (rows, cols)))


@given(st.integers(3, 12), st.floats(0.1, 10), st.floats(-np.pi, np.pi),
       st.floats(-5, 5), st.floats(-5, 5))
def test_regular_polygon_has_equal_sides_and_angles(n, edge, phase, cx, cy):
    p = shape.regular_polygon(n, (cx, cy), edge, phase)
    side = np.roll(p, -1, axis=0) - p
    assert p.shape == (n, 2)
    assert np.allclose(np.linalg.norm(side, axis=1), edge, rtol=1e-12)
    nxt = np.roll(side, -1, axis=0)
    turn = side[:, 0] * nxt[:, 1] - side[:, 1] * nxt[:, 0]     # convex, counter-clockwise
    assert (turn > 0).all()
    cos_inner = np.sum(-side * np.roll(side, -1, axis=0), axis=1) / edge ** 2
    assert np.allclose(cos_inner, np.cos(np.pi * (1 - 2 / n)), atol=1e-9)
    first = p[0] - (cx, cy)
    assert np.isclose(np.arctan2(first[1], first[0]), phase, atol=1e-9) or \
        np.isclose(abs(phase), np.pi, atol=1e-9)


@given(st.floats(0.3, 3), st.floats(-np.pi, np.pi), st.floats(-10, 10), st.floats(-10, 10),
       st.integers(0, 10))
def test_a_shape_grammar_commutes_with_a_similarity_of_its_start(s, angle, tx, ty, steps):
    # A proper similarity (no mirror): a mirrored start matches the rules without the mirror
    # too (the hexagon is symmetric) and queues its new markers in another order, so a
    # derivation stopped part-way differs - the same steps, taken in a different order.
    g = hexagon.hexagon_grammar()
    A = s * np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    t = np.array([tx, ty])
    moved = shape.ShapeGrammar(("hexagon",), ("•",), g.rules,
                               [e.transformed(A, t) for e in g.start], tol=1e-6 * s)
    here = [e.points for e in g.generate(max_steps=steps) if e.kind == "terminal"]
    there = [e.points for e in moved.generate(max_steps=steps) if e.kind == "terminal"]
    assert len(here) == len(there) >= 1 + min(steps, 6) // 2
    expected = np.array([(p @ A.T + t).mean(axis=0) for p in here])
    got = np.array([p.mean(axis=0) for p in there])
    gap = np.linalg.norm(expected[:, None] - got[None], axis=2)
    assert gap.min(axis=1).max() < 1e-6 * max(1.0, np.abs(t).max())


@given(st.floats(0.5, 2), st.floats(1, 4), st.floats(1, 4), st.floats(1, 4), st.floats(1, 4))
def test_hexagon_grammar_fills_the_connected_lattice_cells_of_the_region(edge, a, b, c, d):
    region = (-a * edge, -b * edge, c * edge, d * edge)
    got = [e.points for e in hexagon.hexagon_grammar(edge).generate(region=region)
           if e.kind == "terminal"]
    # Brute force: hexagons (a vertex at angle 0) on their lattice, inside the region,
    # connected to the first one across shared sides (breadth-first search).
    r_in = edge * np.sqrt(3) / 2
    side_dirs = np.radians(30 + 60 * np.arange(6))
    corner_dirs = np.radians(60 * np.arange(6))
    step = 2 * r_in * np.column_stack([np.cos(side_dirs), np.sin(side_dirs)])
    corner = edge * np.column_stack([np.cos(corner_dirs), np.sin(corner_dirs)])
    lo, hi = np.array(region[:2]), np.array(region[2:])
    tol = 1e-6 * edge
    found, queue = [np.zeros(2)], [np.zeros(2)]
    while queue:
        centre = queue.pop(0)
        for s in step:
            nxt = centre + s
            inside = ((nxt + corner >= lo - tol) & (nxt + corner <= hi + tol)).all()
            if inside and min(np.linalg.norm(nxt - q) for q in found) > r_in:
                found.append(nxt)
                queue.append(nxt)
    centres = np.array([p.mean(axis=0) for p in got])
    assert len(got) == len(found)
    gap = np.linalg.norm(centres[:, None] - np.array(found)[None], axis=2)
    assert gap.min(axis=0).max() < 1e-6 * edge
    assert hexagon.recognize_hexagonal(got)


@given(st.integers(1, 6), st.integers(1, 12), st.floats(0, 1), st.integers(0, 2 ** 16))
def test_reptile_derivation_adds_one_row_per_split(rows, cols, p_split, seed):
    d = reptile_derivation(rows, cols, p_split, seed)
    n_split = [sum(r == 3 for r in column) for column in d["steps"]]
    assert len(d["history"]) == len(d["steps"]) == cols
    assert n_split[0] == 0 and max(n_split) <= 1
    assert d["history"] == (rows + np.cumsum(n_split)).tolist()
    assert [len(column) + k for column, k in zip(d["steps"], n_split)] == d["history"]
    assert len(d["splits"]) == sum(n_split)
    assert all(0 <= k < d["history"][-1] for _, k in d["splits"])
    if p_split == 0:
        assert d["splits"] == []


def _inside(points, poly):
    """Points strictly inside a convex polygon (either orientation), by the edge signs."""
    e = np.roll(poly, -1, axis=0) - poly
    rel = points[:, None, :] - poly[None]
    cross = e[None, :, 0] * rel[..., 1] - e[None, :, 1] * rel[..., 0]
    return (cross > 1e-9).all(axis=1) | (cross < -1e-9).all(axis=1)


def _cover_counts(polys, points):
    return sum(_inside(points, np.asarray(p, float)).astype(int) for p in polys)


def _deep_inside(points, hull_pts, depth):
    """Points at distance > depth inside the convex hull of hull_pts."""
    hull = ConvexHull(hull_pts)
    return (points @ hull.equations[:, :2].T + hull.equations[:, 2] < -depth).all(axis=1)


@given(st.integers(5, 8), st.integers(0, 2 ** 16))
def test_reptile_scales_and_gaps_tile_the_interior(cols, seed):
    r = reptile(rows=6, cols=cols, splits=(cols / 2,))
    polys = r["scales"] + r["gaps"]
    assert all(len(g) == 3 for g in r["gaps"])
    pts = np.random.default_rng(seed).uniform(-2, cols + 2, (400, 2))
    keep = _deep_inside(pts, np.concatenate(r["scales"]), 1.5)
    assume(keep.sum() > 20)
    assert (_cover_counts(polys, pts[keep]) == 1).all()
    inner = np.array(r["sides"])[r["interior"]]
    assert set(inner.tolist()) <= {5, 6, 7} and (inner == 7).sum() == (inner == 5).sum() >= 1


@given(st.sampled_from(tessellations.ARCHIMEDEAN), st.floats(0.5, 2), st.integers(0, 2 ** 16),
       st.integers(0, 8))
def test_archimedean_tiles_partition_the_plane_with_the_stated_vertices(config, edge, seed,
                                                                         turn):
    polys = tessellations.archimedean(config, 5, 5, edge)
    assert all(np.allclose(np.linalg.norm(np.roll(p, -1, 0) - p, axis=1), edge) for p in polys)
    allpts = np.concatenate(polys)
    pts = np.random.default_rng(seed).uniform(allpts.min(0), allpts.max(0), (500, 2))
    count = _cover_counts(polys, pts)
    assert count.max() <= 1                                     # no overlaps anywhere
    deep = _deep_inside(pts, allpts, 4 * edge)
    assume(deep.sum() > 10)
    assert (count[deep] == 1).all()                             # no holes inside
    # Brute force: at each vertex deep inside, the polygons that have it as a corner.
    vertices = np.unique(np.round(allpts / edge, 6), axis=0) * edge
    vertices = vertices[_deep_inside(vertices, allpts, 4 * edge)]
    assume(len(vertices) > 0)
    confs = tessellations.vertex_configurations(polys)
    keys = np.array(list(confs))
    stated = tessellations.canonical_configuration(config)
    rotated = tuple(config[turn % len(config):] + config[:turn % len(config)])
    assert tessellations.canonical_configuration(rotated[::-1]) == stated
    assert np.isclose(tessellations.angle_sum(config), 360)
    for q in vertices:
        at = [len(p) for p in polys if np.min(np.linalg.norm(p - q, axis=1)) < 1e-6 * edge]
        assert sorted(at) == sorted(config)
        assert np.isclose(sum(np.pi * (1 - 2 / n) for n in at), 2 * np.pi)
        k = np.argmin(np.linalg.norm(keys - q, axis=1))
        assert np.linalg.norm(keys[k] - q) < 1e-6 * edge and confs[tuple(keys[k])] == stated

"""Archimedean tilings and duals (§6.3, Figs. 6.5-6.6): analytic checks and scipy.spatial."""
from collections import Counter

import numpy as np
import pytest
from matplotlib.path import Path
from scipy.spatial import Delaunay, Voronoi

from cvlib.texture import tessellations as ts


@pytest.mark.parametrize("config", ts.ARCHIMEDEAN)
def test_every_interior_vertex_has_the_tilings_configuration(config):
    confs = ts.vertex_configurations(ts.archimedean(config, 4, 4))
    assert len(confs) >= 9
    assert set(confs.values()) == {ts.canonical_configuration(config)}


@pytest.mark.parametrize("config", ts.ARCHIMEDEAN)
def test_corner_angles_sum_to_360(config):
    assert ts.angle_sum(config) == pytest.approx(360.0)


@pytest.mark.parametrize("config", ts.ARCHIMEDEAN)
def test_polygons_are_regular_with_the_given_edge_and_cover_without_overlap(config):
    edge = 1.7
    polys = ts.archimedean(config, 5, 5, edge=edge)
    for p in polys:
        sides = np.linalg.norm(np.roll(p, -1, axis=0) - p, axis=1)
        assert np.allclose(sides, edge, atol=1e-9)
        assert np.allclose(np.linalg.norm(p - p.mean(axis=0), axis=1),
                           edge / (2 * np.sin(np.pi / len(p))), atol=1e-9)
    # Sample points inside a rectangle well within the patch: each lies in exactly one polygon
    # (matplotlib's point-in-polygon is the independent judge).
    allv = np.concatenate(polys)
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    span = hi - lo
    rect_lo, rect_hi = lo + 0.35 * span, hi - 0.35 * span
    pts = np.random.default_rng(0).uniform(rect_lo, rect_hi, (3000, 2))
    inside = np.zeros(len(pts), int)
    for p in polys:
        inside += Path(p).contains_points(pts, radius=0)
    assert np.all(inside == 1)


def _clip(poly, lo, hi):
    """Sutherland-Hodgman clip of a convex polygon to a rectangle; returns its area."""
    pts = [tuple(q) for q in poly]
    for axis, bound, keep_below in ((0, lo[0], False), (0, hi[0], True), (1, lo[1], False),
                                    (1, hi[1], True)):
        out = []
        for k in range(len(pts)):
            a, b = np.array(pts[k - 1]), np.array(pts[k])
            ina = a[axis] <= bound if keep_below else a[axis] >= bound
            inb = b[axis] <= bound if keep_below else b[axis] >= bound
            if ina != inb:
                t = (bound - a[axis]) / (b[axis] - a[axis])
                out.append(tuple(a + t * (b - a)))
            if inb:
                out.append(tuple(b))
        pts = out
        if not pts:
            return 0.0
    x, y = np.array(pts).T
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


@pytest.mark.parametrize("config", ts.ARCHIMEDEAN)
def test_clipped_areas_add_up_to_the_rectangle(config):
    polys = ts.archimedean(config, 5, 5)
    allv = np.concatenate(polys)
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    rect_lo, rect_hi = lo + 0.3 * (hi - lo), hi - 0.3 * (hi - lo)
    total = sum(_clip(p, rect_lo, rect_hi) for p in polys)
    assert total == pytest.approx(np.prod(rect_hi - rect_lo), rel=1e-9)


def test_semiregular_tilings_use_more_than_one_polygon_and_4_6_12_uses_three():
    kinds = {c: {len(p) for p in ts.archimedean(c, 2, 2)} for c in ts.SEMIREGULAR}
    assert all(len(k) >= 2 for k in kinds.values())
    assert kinds[(4, 6, 12)] == {4, 6, 12}
    assert len(ts.SEMIREGULAR) == 8 and len(set(ts.SEMIREGULAR)) == 8


def test_canonical_configuration_is_invariant_to_rotation_and_reflection():
    assert ts.canonical_configuration((4, 4, 3, 3, 3)) == (3, 3, 3, 4, 4)
    assert ts.canonical_configuration((6, 3, 3, 3, 3)) == (3, 3, 3, 3, 6)
    assert ts.canonical_configuration((12, 6, 4)) == (4, 6, 12)


def test_dual_of_hexagons_is_triangles_and_of_squares_is_squares():
    nodes, edges, faces = ts.dual(ts.archimedean((6, 6, 6), 6, 6))
    degree = Counter(edges.ravel().tolist())
    assert max(degree.values()) == 6 and {len(f) for f in faces} == {3}
    nodes, edges, faces = ts.dual(ts.archimedean((4, 4, 4, 4), 6, 6))
    assert {len(f) for f in faces} == {4} and max(Counter(edges.ravel()).values()) == 4


def test_dual_of_kagome_is_the_rhombille_tiling():
    polys = ts.archimedean((3, 6, 3, 6), 6, 6)
    nodes, edges, faces = ts.dual(polys)
    assert {len(f) for f in faces} == {4}
    degree = Counter(edges.ravel().tolist())
    sides = {k: len(p) for k, p in enumerate(polys)}
    # interior triangles have degree 3, interior hexagons degree 6
    assert {degree[k] for k in degree if sides[k] == 3} <= {1, 2, 3}
    assert max(degree[k] for k in degree if sides[k] == 3) == 3
    assert max(degree[k] for k in degree if sides[k] == 6) == 6


def test_dual_edges_equal_delaunay_and_voronoi_for_interior_hexagon_centres():
    polys = ts.archimedean((6, 6, 6), 8, 8)
    nodes, edges, _ = ts.dual(polys)
    spacing = np.sqrt(3)
    tri = Delaunay(nodes)
    delaunay = set()
    for s in tri.simplices:
        for i, j in ((0, 1), (1, 2), (0, 2)):
            a, b = sorted((s[i], s[j]))
            if np.linalg.norm(nodes[a] - nodes[b]) <= 1.01 * spacing:
                delaunay.add((a, b))
    ridge = {tuple(sorted(r)) for r in Voronoi(nodes).ridge_points
             if np.linalg.norm(nodes[r[0]] - nodes[r[1]]) <= 1.01 * spacing}
    ours = {tuple(e) for e in edges.tolist()}
    assert ours == delaunay == ridge


def test_bad_inputs():
    with pytest.raises(ValueError, match="Archimedean"):
        ts.archimedean((5, 5, 5))
    with pytest.raises(ValueError, match="`config\\[...\\]` must be >= 3"):
        ts.archimedean((2, 6, 6))
    with pytest.raises(ValueError, match="`config` must list"):
        ts.canonical_configuration(())
    with pytest.raises(ValueError, match="`nx`"):
        ts.archimedean((4, 4, 4, 4), nx=0)
    with pytest.raises(ValueError, match="`edge`"):
        ts.archimedean((4, 4, 4, 4), edge=-1)
    with pytest.raises(TypeError, match="`polys`"):
        ts.vertex_configurations([])
    with pytest.raises(ValueError, match="`polys\\[0\\]`"):
        ts.dual([np.zeros((2, 2))])
    with pytest.raises(ValueError, match="`tol`"):
        ts.vertex_configurations([np.eye(3)[:, :2]], tol=0)
    with pytest.raises(TypeError, match="`config"):
        ts.angle_sum((3.5, 6))


def _hexagon_twist_deg(polys):
    """Angle (deg, mod 60) from a hexagon's corners to the direction of its nearest hexagon.

    Unchanged by rotating or translating the tiling, negated by reflecting it: a tiling whose
    value is not its own negative (mod 60) is chiral.
    """
    hexes = [p for p in polys if len(p) == 6]
    centres = np.array([p.mean(axis=0) for p in hexes])
    middle = int(np.argmin(np.linalg.norm(centres - centres.mean(axis=0), axis=1)))
    d = np.linalg.norm(centres - centres[middle], axis=1)
    d[middle] = np.inf
    towards = centres[int(np.argmin(d))] - centres[middle]
    corner = hexes[middle][0] - centres[middle]
    twist = np.degrees(np.arctan2(towards[1], towards[0]) - np.arctan2(corner[1], corner[0]))
    return float(np.mod(twist, 60.0))


def test_the_two_forms_of_3_3_3_3_6_are_mirror_images_and_not_rotations():
    # closed form: neighbouring hexagons are sqrt(7) edges apart, along (5/2, sqrt(3)/2) from
    # a hexagon with a corner on the x axis, i.e. turned by atan(sqrt(3)/5) = 19.107 deg
    expected = np.degrees(np.arctan(np.sqrt(3) / 5))
    left = ts.archimedean((3, 3, 3, 3, 6), 5, 5)
    right = ts.archimedean((3, 3, 3, 3, 6), 5, 5, mirror=True)
    assert _hexagon_twist_deg(left) == pytest.approx(expected, abs=1e-9)
    assert _hexagon_twist_deg(right) == pytest.approx(60 - expected, abs=1e-9)
    # both are the tiling (3, 3, 3, 3, 6), with counter-clockwise polygons
    for polys in (left, right):
        assert set(ts.vertex_configurations(polys).values()) == {(3, 3, 3, 3, 6)}
        areas = [0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
                 for p in polys]
        assert min(areas) > 0
    # an achiral tiling's twist is its own mirror image (mod 60): 0 or 30 deg
    for config in ((3, 6, 3, 6), (3, 4, 6, 4), (6, 6, 6)):
        twist = _hexagon_twist_deg(ts.archimedean(config, 5, 5))
        assert min(twist, 60 - twist, abs(twist - 30)) < 1e-9, config


def test_mirror_must_be_a_bool():
    with pytest.raises(TypeError, match="`mirror`"):
        ts.archimedean((4, 4, 4, 4), mirror="yes")

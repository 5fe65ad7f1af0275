"""Regular and semiregular (Archimedean) tessellations, vertex configurations, and duals (§6.3).

A highly patterned texture tiles the plane. The 3 regular tilings use one regular polygon; the 8
semiregular ones use regular polygons of more than one kind, with the *same cyclic arrangement
at every vertex*, written as the list of the polygons' side counts around a vertex, e.g.
(3, 6, 3, 6). The tiling that says where texels are placed is the *dual* of the tiling that the
texels form: one node per polygon, one edge per pair of polygons sharing a side (§5.4).

Coordinates: polygons are ``(n, 2)`` arrays of ``(x, y)`` vertices in the plane (y up),
counter-clockwise, with edge length `edge`.

Ballard & Brown §6.3, Figs. 6.5-6.6 (and Fig. 2.11).
"""
from __future__ import annotations

from collections import defaultdict

import numpy as np
from scipy.spatial import cKDTree

from .. import _validate as v

__all__ = ["REGULAR", "SEMIREGULAR", "ARCHIMEDEAN", "canonical_configuration",
           "angle_sum", "archimedean", "vertex_configurations", "dual"]

REGULAR = ((3, 3, 3, 3, 3, 3), (4, 4, 4, 4), (6, 6, 6))
SEMIREGULAR = ((3, 12, 12), (4, 6, 12), (4, 8, 8), (3, 6, 3, 6), (3, 4, 6, 4),
               (3, 3, 3, 3, 6), (3, 3, 3, 4, 4), (3, 3, 4, 3, 4))
ARCHIMEDEAN = REGULAR + SEMIREGULAR
_S3 = np.sqrt(3.0)


def canonical_configuration(config) -> tuple:
    """The lexicographically smallest rotation or reflection of a cyclic vertex configuration.

    Ballard & Brown §6.3, Fig. 6.5 (the vertex-list notation).

    Examples
    --------
    >>> canonical_configuration((6, 3, 6, 3)), canonical_configuration((4, 3, 3, 4, 3))
    ((3, 6, 3, 6), (3, 3, 4, 3, 4))
    """
    seq = [v.integer(n, "config[...]", min=3) for n in config]
    if not seq:
        raise ValueError("`config` must list at least one polygon")
    forms = []
    for s in (seq, seq[::-1]):
        forms += [tuple(s[k:] + s[:k]) for k in range(len(s))]
    return min(forms)


def angle_sum(config) -> float:
    """Sum of the interior angles ``(1 - 2/n) 180`` of the polygons at a vertex, in degrees.

    A configuration can close up around a vertex only if this is 360.
    Ballard & Brown §6.3, Fig. 6.5.

    Examples
    --------
    >>> [angle_sum(c) for c in ((4, 8, 8), (3, 4, 6, 4), (5, 5, 5))]
    [360.0, 360.0, 324.0]
    """
    return float(sum(180.0 * (1 - 2 / v.integer(n, "config[...]", min=3)) for n in config))


def _ngon(n, centre, phase):
    """Regular n-gon of edge 1, centre (x, y), first vertex at angle `phase` (degrees)."""
    R = 1 / (2 * np.sin(np.pi / n))
    t = np.radians(phase) + 2 * np.pi * np.arange(n) / n
    return np.asarray(centre, float) + R * np.column_stack([np.cos(t), np.sin(t)])


def _polar(r, deg):
    return (r * np.cos(np.radians(deg)), r * np.sin(np.radians(deg)))


def _cell(config):
    """Lattice vectors and the large polygons of one tiling (edge 1); triangles fill gaps."""
    tri = lambda s: (np.array([s, 0.0]), np.array([s / 2, s * _S3 / 2]))  # noqa: E731
    if config == (3, 3, 3, 3, 3, 3):
        a, b = tri(1.0)
        return a, b, [np.array([[0, 0], [1, 0], [0.5, _S3 / 2]]),
                      np.array([[1, 0], [1.5, _S3 / 2], [0.5, _S3 / 2]])], False
    if config == (4, 4, 4, 4):
        return np.array([1.0, 0]), np.array([0, 1.0]), [_ngon(4, (0.5, 0.5), 45)], False
    if config == (6, 6, 6):
        a, b = tri(_S3)
        return a, b, [_ngon(6, (0, 0), 30)], False
    if config == (3, 6, 3, 6):
        a, b = tri(2.0)
        return a, b, [_ngon(6, (0, 0), 0)], True
    if config == (3, 12, 12):
        a, b = tri(2 + _S3)
        return a, b, [_ngon(12, (0, 0), 15)], True
    if config == (4, 6, 12):
        s = 3 + _S3
        a, b = tri(s)
        polys = [_ngon(12, (0, 0), 15)]
        polys += [_ngon(4, _polar(s / 2, d), d + 45) for d in (0, 60, 120)]
        polys += [_ngon(6, _polar(1 + _S3, d), 0) for d in (30, 90)]
        return a, b, polys, False
    if config == (4, 8, 8):
        s = 1 + np.sqrt(2)
        return (np.array([s, 0]), np.array([0, s]),
                [_ngon(8, (0, 0), 22.5), _ngon(4, (s / 2, s / 2), 0)], False)
    if config == (3, 4, 6, 4):
        s = 1 + _S3
        a, b = tri(s)
        return a, b, [_ngon(6, (0, 0), 30)] + \
            [_ngon(4, _polar(s / 2, d), d + 45) for d in (0, 60, 120)], True
    if config == (3, 3, 3, 3, 6):
        a = np.array([2.5, _S3 / 2])                   # |a| = sqrt(7)
        c, s = np.cos(np.pi / 3), np.sin(np.pi / 3)
        return a, np.array([c * a[0] - s * a[1], s * a[0] + c * a[1]]), \
            [_ngon(6, (0, 0), 0)], True
    if config == (3, 3, 3, 4, 4):
        return np.array([1.0, 0]), np.array([0.5, 1 + _S3 / 2]), [_ngon(4, (0.5, 0.5), 45)], True
    if config == (3, 3, 4, 3, 4):
        L = np.sqrt(2 + _S3)
        return (np.array([L, 0]), np.array([0, L]),
                [_ngon(4, (0, 0), 60), _ngon(4, (L / 2, L / 2), 30)], True)
    raise ValueError(f"`config` must be one of the 11 Archimedean tilings "
                     f"{', '.join(map(str, ARCHIMEDEAN))}; got {config!r}")


def _key(p, tol):
    return tuple(np.round(np.asarray(p) / tol).astype(np.int64).tolist())


def _unit_triangles(polys):
    """The unit equilateral triangles whose vertices are vertices of `polys` (the gaps)."""
    pts = np.unique(np.round(np.concatenate(polys), 9), axis=0)
    tree = cKDTree(pts)
    pairs = {(i, j) for i, j in tree.query_pairs(1 + 1e-6) if
             abs(np.linalg.norm(pts[i] - pts[j]) - 1) < 1e-6}
    nbrs = defaultdict(set)
    for i, j in pairs:
        nbrs[i].add(j)
        nbrs[j].add(i)
    centres = np.array([p.mean(axis=0) for p in polys])
    inner = np.array([np.min(np.linalg.norm(p - p.mean(axis=0), axis=1)) for p in polys])
    out = []
    for i, j in pairs:
        for k in nbrs[i] & nbrs[j]:
            if k > max(i, j):
                t = pts[[i, j, k]]
                c = t.mean(axis=0)
                if np.all(np.linalg.norm(centres - c, axis=1) > 0.5 * inner):
                    u, w = t[1] - t[0], t[2] - t[0]
                    if u[0] * w[1] - u[1] * w[0] < 0:
                        t = t[[0, 2, 1]]
                    out.append(t)
    return out


def archimedean(config, nx: int = 6, ny: int = 6, edge: float = 1.0,
                mirror: bool = False) -> list:
    """The polygons of a regular or semiregular tiling over ``nx x ny`` unit cells.

    Ballard & Brown §6.3, Fig. 6.5 (and Fig. 2.11 for the regular ones).

    Parameters
    ----------
    config : tuple of int
        A vertex configuration, in any rotation or reflection: one of :data:`ARCHIMEDEAN`.
    nx, ny : int
        Number of unit cells along the two lattice vectors.
    edge : float
        Edge length.
    mirror : bool
        Reflect the tiling in the y axis. Only (3, 3, 3, 3, 6) is chiral: its reflection is
        the other of its two forms, congruent to it by no rotation; every other tiling's
        reflection is the same tiling turned.

    Returns
    -------
    list of (n_i, 2) ndarray
        Polygon vertices ``(x, y)``, counter-clockwise.

    Notes
    -----
    Each tiling is periodic: one unit cell (two lattice vectors and its polygons) is stored,
    translated over the patch, and duplicates are dropped. The larger polygons are placed by
    construction; the triangles of the tilings that have them are found as the gaps (unit
    triangles whose corners are vertices of the larger polygons).
    The book's definitions need correcting (§6.3): a semiregular tiling does not have "two kinds
    of polygons" at each vertex - (4, 6, 12) has three - but regular polygons of more than one
    kind with the same configuration at every vertex; a regular tiling needs congruent regular
    polygons. Fig. 6.5's scan keeps six of the eight labels; (3, 12, 12) is named in the text and
    (4, 6, 12) is missing altogether.

    Examples
    --------
    >>> polys = archimedean((3, 6, 3, 6), nx=2, ny=2)
    >>> sorted({len(p) for p in polys}), len(polys)
    ([3, 6], 12)
    """
    config = canonical_configuration(config)
    nx = v.integer(nx, "nx", min=1)
    ny = v.integer(ny, "ny", min=1)
    edge = v.positive(edge, "edge")
    if not isinstance(mirror, (bool, np.bool_)):
        raise TypeError(f"`mirror` must be True or False, got {v.describe(mirror)}")
    a, b, big, gaps = _cell(config)
    # Polygons of a 3 x 3 block of cells, so every gap triangle of the centre cell is closed.
    block = [p + i * a + j * b for p in big for i in (-1, 0, 1) for j in (-1, 0, 1)]
    if gaps:
        block += _unit_triangles(block)
    basis = np.column_stack([a, b])
    cell = [p for p in block
            if np.all((lambda u: (u >= -1e-9) & (u < 1 - 1e-9))(np.linalg.solve(basis,
                                                                               p.mean(axis=0))))]
    out = [edge * (p + i * a + j * b) for i in range(nx) for j in range(ny) for p in cell]
    if mirror:
        flip = np.array([-1.0, 1.0])          # x -> -x; reversing the order keeps them CCW
        out = [(p * flip)[::-1] for p in out]
    return out


def _vertex_table(polys, tol):
    table = defaultdict(list)      # vertex key -> [(polygon index, corner angle, point)]
    for k, p in enumerate(polys):
        n = len(p)
        for m in range(n):
            prev, cur, nxt = p[m - 1], p[m], p[(m + 1) % n]
            u, w = prev - cur, nxt - cur
            corner = np.arccos(np.clip(u @ w / (np.linalg.norm(u) * np.linalg.norm(w)), -1, 1))
            table[_key(cur, tol)].append((k, corner, cur))
    return table


def _check_polys(polys):
    if not isinstance(polys, (list, tuple)) or not polys:
        raise TypeError(f"`polys` must be a non-empty list of (n, 2) arrays, got "
                        f"{v.describe(polys)}")
    return [v.as_float_array(p, f"polys[{k}]", ndim=2, min_shape=(3, 2)) for k, p in
            enumerate(polys)]


def vertex_configurations(polys, tol: float = 1e-6) -> dict:
    """The configuration (canonical) at every vertex completely surrounded by polygons.

    Ballard & Brown §6.3, Fig. 6.5.

    Parameters
    ----------
    polys : list of (n_i, 2) array_like
    tol : float
        Vertices closer than this are the same vertex.

    Returns
    -------
    dict
        ``(x, y) -> configuration tuple`` for each interior vertex (corner angles sum to 360
        degrees); vertices on the patch's border are left out.

    Examples
    --------
    >>> confs = vertex_configurations(archimedean((4, 8, 8), 3, 3))
    >>> set(confs.values())
    {(4, 8, 8)}
    """
    polys = _check_polys(polys)
    tol = v.positive(tol, "tol")
    out = {}
    for entries in _vertex_table(polys, tol).values():
        if abs(sum(e[1] for e in entries) - 2 * np.pi) > 1e-6:
            continue
        point = entries[0][2]
        ang = [np.arctan2(*(polys[k].mean(axis=0) - point)[::-1]) for k, _, _ in entries]
        order = np.argsort(ang)
        config = tuple(len(polys[entries[i][0]]) for i in order)
        out[(float(point[0]), float(point[1]))] = canonical_configuration(config)
    return out


def dual(polys, tol: float = 1e-6):
    """The dual (placement) graph of a tiling: polygon centroids joined across shared sides.

    Ballard & Brown §6.3, Fig. 6.6 (and the dual graph of §5.4).

    Parameters
    ----------
    polys : list of (n_i, 2) array_like
    tol : float
        Vertex-matching tolerance.

    Returns
    -------
    nodes : (N, 2) ndarray
        Polygon centroids (vertex means; equal to the area centroid for regular polygons).
    edges : (E, 2) int ndarray
        Pairs of node indices whose polygons share a side.
    faces : list of int ndarray
        For each interior vertex of the tiling, the nodes around it in counter-clockwise order:
        the dual's faces (a vertex of configuration (n_1, ..., n_k) gives a k-gon).

    Examples
    --------
    >>> nodes, edges, faces = dual(archimedean((6, 6, 6), 4, 4))
    >>> {len(f) for f in faces}
    {3}
    """
    polys = _check_polys(polys)
    tol = v.positive(tol, "tol")
    nodes = np.array([p.mean(axis=0) for p in polys])
    sides = defaultdict(list)
    for k, p in enumerate(polys):
        for m in range(len(p)):
            sides[tuple(sorted((_key(p[m], tol), _key(p[(m + 1) % len(p)], tol))))].append(k)
    edges = sorted({tuple(sorted(ks)) for ks in sides.values() if len(ks) == 2})
    faces = []
    for entries in _vertex_table(polys, tol).values():
        if abs(sum(e[1] for e in entries) - 2 * np.pi) > 1e-6:
            continue
        point = entries[0][2]
        ks = np.array([e[0] for e in entries])
        ang = np.arctan2(nodes[ks, 1] - point[1], nodes[ks, 0] - point[0])
        faces.append(ks[np.argsort(ang)])
    return nodes, np.array(edges, dtype=np.int64).reshape(-1, 2), faces

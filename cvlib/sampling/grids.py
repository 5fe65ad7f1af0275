"""Pixel grids (§2.2.6): tessellations, neighbourhoods, connectivity, and distances.

Square grids use ``(row, col)`` offsets. Hexagonal grids use axial indices (q, r): the cell
centre is q (1, 0) + r (1/2, sqrt(3)/2) in (x, y) at unit spacing, so each cell has six
neighbours at distance 1; for storage in an ordinary 2-D array the "odd-r" offset layout is
used (row = r, every odd row shifted half a cell right), converted by :func:`axial_to_offset`
and :func:`offset_to_axial`. Triangular cells (i, j) point up when i + j is even.

Ballard & Brown §2.2.6, Eqs. (2.37)-(2.39), Figs. 2.11-2.13.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["neighbors", "tri_neighbors", "hex_centers", "axial_to_offset", "offset_to_axial",
           "hex_distance", "tessellation_polygons", "label", "paradox_pattern", "count_holes",
           "euler_number", "distance", "distance_map", "path_distance_map",
           "metric_axioms_hold"]

_OFFSETS = {
    "4": [(-1, 0), (0, -1), (0, 1), (1, 0)],
    "8": [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)],
    "hex6": [(1, 0), (-1, 0), (0, 1), (0, -1), (1, -1), (-1, 1)],
}


def neighbors(kind: str = "4") -> np.ndarray:
    """Neighbour offsets: '4' and '8' as (d_row, d_col); 'hex6' as axial (dq, dr).

    Ballard & Brown §2.2.6, Fig. 2.12(a, b).

    Examples
    --------
    >>> neighbors("4").tolist()
    [[-1, 0], [0, -1], [0, 1], [1, 0]]
    """
    v.choice(kind, "kind", tuple(_OFFSETS))
    return np.array(_OFFSETS[kind], dtype=int)


def tri_neighbors(i: int, j: int) -> np.ndarray:
    """The three edge-sharing neighbours of triangle (i, j) (up if i + j is even).

    Left and right along the row, and the one across the horizontal edge: below an upward
    triangle, above a downward one.

    Ballard & Brown §2.2.6, Fig. 2.11(b).

    Examples
    --------
    >>> tri_neighbors(0, 0).tolist()
    [[0, -1], [0, 1], [1, 0]]
    """
    i, j = v.integer(i, "i"), v.integer(j, "j")
    vertical = i + 1 if (i + j) % 2 == 0 else i - 1
    return np.array([[i, j - 1], [i, j + 1], [vertical, j]])


def hex_centers(q, r, spacing: float = 1.0) -> np.ndarray:
    """(x, y) centres of hexagonal cells with axial indices (q, r), y up.

    Ballard & Brown §2.2.6, Fig. 2.11(c), Exercise 2.3.

    Examples
    --------
    >>> np.round(hex_centers([1, 0], [0, 1]), 6).tolist()
    [[1.0, 0.0], [0.5, 0.866025]]
    """
    q = v.as_float_array(q, "q")
    r = v.as_float_array(r, "r")
    spacing = v.positive(spacing, "spacing")
    q, r = np.broadcast_arrays(q, r)
    return spacing * np.stack([q + r / 2, r * np.sqrt(3) / 2], axis=-1)


def axial_to_offset(q, r):
    """Axial (q, r) -> storage (row, col) in the "odd-r" layout: row = r, col = q + r // 2.

    Ballard & Brown §2.2.6, Exercise 2.3 (indexing a hexagonal array).

    Examples
    --------
    >>> [int(a) for a in axial_to_offset(-1, 3)]
    [3, 0]
    """
    q = v.as_array(q, "q", dtype_kind="iu")
    r = v.as_array(r, "r", dtype_kind="iu")
    return r, q + np.floor_divide(r, 2)


def offset_to_axial(row, col):
    """Storage (row, col) -> axial (q, r); the inverse of :func:`axial_to_offset`.

    Ballard & Brown §2.2.6, Exercise 2.3.

    Examples
    --------
    >>> [int(a) for a in offset_to_axial(3, 0)]
    [-1, 3]
    """
    row = v.as_array(row, "row", dtype_kind="iu")
    col = v.as_array(col, "col", dtype_kind="iu")
    return col - np.floor_divide(row, 2), row


def hex_distance(a, b) -> np.ndarray:
    """Euclidean distance between hexagonal cells a = (q1, r1) and b = (q2, r2), unit spacing.

    sqrt(dq^2 + dq dr + dr^2): the length of dq (1, 0) + dr (1/2, sqrt(3)/2).

    Ballard & Brown §2.2.6, Exercise 2.3.

    Examples
    --------
    >>> float(hex_distance([0, 0], [1, -1]))
    1.0
    """
    a = v.as_float_array(a, "a")
    b = v.as_float_array(b, "b")
    if a.shape[-1] != 2 or b.shape[-1] != 2:
        raise ValueError(f"`a` and `b` must have shape (..., 2), got {a.shape} and {b.shape}")
    dq, dr = np.moveaxis(b - a, -1, 0)
    return np.sqrt(dq ** 2 + dq * dr + dr ** 2)


def tessellation_polygons(kind: str, n_rows: int, n_cols: int) -> list[np.ndarray]:
    """Vertex lists ``(k, 2)`` in (x, y) of the cells of a regular tessellation (Fig. 2.11).

    'square' (unit cells), 'triangle' (unit edges, alternating up/down) or 'hex' (unit
    centre spacing, axial rows offset so the patch is rectangular). All cells of a
    tessellation are congruent.

    Ballard & Brown §2.2.6, Fig. 2.11.

    Examples
    --------
    >>> [p.shape for p in tessellation_polygons("triangle", 1, 2)]
    [(3, 2), (3, 2)]
    """
    v.choice(kind, "kind", ("square", "triangle", "hex"))
    n_rows = v.integer(n_rows, "n_rows", min=1)
    n_cols = v.integer(n_cols, "n_cols", min=1)
    out = []
    h = np.sqrt(3) / 2
    for i in range(n_rows):
        for j in range(n_cols):
            if kind == "square":
                out.append(np.array([[j, -i], [j + 1, -i], [j + 1, -i - 1], [j, -i - 1]], float))
            elif kind == "triangle":
                x0, y0 = j / 2, -i * h
                up = (i + j) % 2 == 0
                pts = [[x0, y0 - h], [x0 + 1, y0 - h], [x0 + 0.5, y0]] if up else \
                      [[x0, y0], [x0 + 1, y0], [x0 + 0.5, y0 - h]]
                out.append(np.array(pts))
            else:
                q, r = offset_to_axial(np.int64(i), np.int64(j))
                cx, cy = q + r / 2, -r * h                     # rows go down the page
                ang = np.pi / 6 + np.arange(6) * np.pi / 3
                out.append(np.column_stack([cx + np.cos(ang) / np.sqrt(3),
                                            cy + np.sin(ang) / np.sqrt(3)]))
    return out


# --- connectivity ------------------------------------------------------------------------------

def _hex_offsets(parity):
    """(d_row, d_col) of the 6 neighbours in odd-r storage for a row of this parity."""
    if parity == 0:
        return [(0, -1), (0, 1), (-1, -1), (-1, 0), (1, -1), (1, 0)]
    return [(0, -1), (0, 1), (-1, 0), (-1, 1), (1, 0), (1, 1)]


def _shifted(a, dr, dc, fill):
    out = np.full_like(a, fill)
    rows, cols = a.shape
    out[max(0, -dr):rows - max(0, dr), max(0, -dc):cols - max(0, dc)] = \
        a[max(0, dr):rows - max(0, -dr), max(0, dc):cols - max(0, -dc)]
    return out


def label(binary, connectivity: int = 4):
    """Connected components of a binary image under 4-, 8- or hexagonal 6-connectivity.

    Parameters
    ----------
    binary : (M, N) array_like of bool
    connectivity : {4, 8, 6}
        6 reads the array as a hexagonal grid in odd-r storage.

    Returns
    -------
    labels : (M, N) int ndarray
        0 for background, 1..n numbered in raster order of each component's first pixel.
    n : int

    Notes
    -----
    Label propagation: every foreground pixel starts with its own number and repeatedly takes
    the smallest number among its neighbours until nothing changes (vectorised; the number of
    sweeps is the largest component's diameter). The labelling algorithms of Chapter 5 do the
    same job in two passes.

    Ballard & Brown §2.2.6, Fig. 2.12.

    Examples
    --------
    >>> label([[1, 0], [0, 1]], 4)[1], label([[1, 0], [0, 1]], 8)[1]
    (2, 1)
    """
    img = v.as_array(binary, "binary", ndim=2, dtype_kind="buif").astype(bool)
    v.choice(connectivity, "connectivity", (4, 8, 6))
    big = img.size + 1
    lab = np.where(img, np.arange(1, img.size + 1).reshape(img.shape), big)
    if connectivity == 6:
        parity = (np.arange(img.shape[0]) % 2)[:, None] * np.ones(img.shape[1], int)
        groups = [(_hex_offsets(p), parity == p) for p in (0, 1)]
    else:
        groups = [(_OFFSETS[str(connectivity)], np.ones(img.shape, bool))]
    while True:
        new = lab.copy()
        for offsets, rows in groups:
            for dr, dc in offsets:
                nb = _shifted(lab, dr, dc, big)
                new = np.where(img & rows, np.minimum(new, nb), new)
        if np.array_equal(new, lab):
            break
        lab = new
    roots = np.unique(lab[img])
    out = np.zeros(img.shape, dtype=np.int64)
    out[img] = np.searchsorted(roots, lab[img]) + 1
    return out, int(roots.size)


def paradox_pattern(size: int = 5) -> np.ndarray:
    """The connectivity paradox of Fig. 2.12(c): a diamond ring of four pixels round a hole.

    Foreground pixels N, E, S and W of the centre of a size x size background (size odd,
    >= 3). Under 4-connectivity it is four pieces that nevertheless enclose the centre; under
    8-connectivity it is one closed ring whose centre still leaks out diagonally.

    Ballard & Brown §2.2.6, Fig. 2.12(c).

    Examples
    --------
    >>> paradox_pattern(3).astype(int).tolist()
    [[0, 1, 0], [1, 0, 1], [0, 1, 0]]
    """
    size = v.odd(size, "size", min=3)
    img = np.zeros((size, size), bool)
    c = size // 2
    img[c - 1, c] = img[c + 1, c] = img[c, c - 1] = img[c, c + 1] = True
    return img


def count_holes(binary, bg_connectivity: int = 4) -> int:
    """Background components that do not touch the image border, under `bg_connectivity`.

    Ballard & Brown §2.2.6, Fig. 2.12(c).

    Examples
    --------
    >>> count_holes(paradox_pattern(5), 4), count_holes(paradox_pattern(5), 8)
    (1, 0)
    """
    img = v.as_array(binary, "binary", ndim=2, dtype_kind="buif").astype(bool)
    lab, n = label(~img, bg_connectivity)
    border = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
    return int(n - np.count_nonzero(border))


def euler_number(binary, fg_connectivity: int = 8, bg_connectivity=None) -> int:
    """Objects minus holes. By default the background uses the opposite connectivity.

    Opposite connectivities (8 for the figure and 4 for the ground, or 4/8) are the standard
    way out of the paradox; the hexagonal grid needs none (6/6).

    Ballard & Brown §2.2.6, Fig. 2.12.

    Examples
    --------
    >>> euler_number(paradox_pattern(5), 8), euler_number(paradox_pattern(5), 8, 8)
    (0, 1)
    """
    v.choice(fg_connectivity, "fg_connectivity", (4, 8, 6))
    if bg_connectivity is None:
        bg_connectivity = {4: 8, 8: 4, 6: 6}[fg_connectivity]
    v.choice(bg_connectivity, "bg_connectivity", (4, 8, 6))
    return label(binary, fg_connectivity)[1] - count_holes(binary, bg_connectivity)


# --- distances ---------------------------------------------------------------------------------

METRICS = ("euclidean", "cityblock", "chessboard")


def distance(p, q, metric: str = "euclidean") -> np.ndarray:
    """Distance between pixels p and q, broadcasting over ``(..., 2)`` arrays.

    'euclidean' (2.37), 'cityblock' |dx| + |dy| (2.38), 'chessboard' max(|dx|, |dy|) (2.39).
    They satisfy d_ch <= d_e <= d_cb <= 2 d_ch, and their circles are a circle, a diamond and a
    square (Fig. 2.13).

    Ballard & Brown §2.2.6, Eqs. (2.37)-(2.39), Fig. 2.13.

    Examples
    --------
    >>> [float(distance([0, 0], [3, 4], m)) for m in ("euclidean", "cityblock", "chessboard")]
    [5.0, 7.0, 4.0]
    """
    v.choice(metric, "metric", METRICS)
    p = v.as_float_array(p, "p")
    q = v.as_float_array(q, "q")
    if p.shape[-1] != 2 or q.shape[-1] != 2:
        raise ValueError(f"`p` and `q` must have shape (..., 2), got {p.shape} and {q.shape}")
    d = np.abs(p - q)
    if metric == "euclidean":
        return np.hypot(d[..., 0], d[..., 1])
    if metric == "cityblock":
        return d.sum(axis=-1)
    return d.max(axis=-1)


def distance_map(shape, center, metric: str = "euclidean") -> np.ndarray:
    """The distance of every pixel of an image of `shape` from `center` (row, col).

    Ballard & Brown §2.2.6, Fig. 2.13.

    Examples
    --------
    >>> distance_map((3, 3), (1, 1), "chessboard").astype(int).tolist()
    [[1, 1, 1], [1, 0, 1], [1, 1, 1]]
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    center = v.pair(center, "center")
    grid = np.stack(np.mgrid[0:rows, 0:cols], axis=-1).astype(float)
    return distance(grid, np.array(center), metric)


def path_distance_map(shape, center, connectivity: int = 4, mask=None) -> np.ndarray:
    """Length of the shortest 4- or 8-connected path from `center` to every pixel.

    On a full grid the 4-path length is the city-block distance and the 8-path length the
    chessboard distance; with a `mask` (True = passable) it is the geodesic distance.
    Unreachable pixels are inf. Breadth-first wavefront, vectorised.

    Ballard & Brown §2.2.6, Eqs. (2.38), (2.39).

    Examples
    --------
    >>> path_distance_map((1, 4), (0, 0)).tolist()
    [[0.0, 1.0, 2.0, 3.0]]
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    r0, c0 = v.pair(center, "center", kind=lambda x, n: v.integer(x, n, min=0))
    v.choice(connectivity, "connectivity", (4, 8))
    ok = np.ones((rows, cols), bool) if mask is None else \
        v.as_array(mask, "mask", shape=(rows, cols), dtype_kind="buif").astype(bool)
    if r0 >= rows or c0 >= cols or not ok[r0, c0]:
        raise ValueError(f"`center` must be a passable pixel inside {rows, cols}, got {r0, c0}")
    dist = np.full((rows, cols), np.inf)
    frontier = np.zeros((rows, cols), bool)
    frontier[r0, c0] = True
    step = 0
    while frontier.any():
        dist[frontier] = step
        grown = frontier.copy()
        for dr, dc in _OFFSETS[str(connectivity)]:
            grown |= _shifted(frontier, dr, dc, False)
        frontier = grown & ok & np.isinf(dist)
        step += 1
    return dist


def metric_axioms_hold(points, metric: str = "euclidean", tol: float = 1e-9) -> bool:
    """Do identity, symmetry and the triangle inequality hold on all triples of `points`?

    Ballard & Brown §2.2.6 (the metric axioms before Eq. 2.37).

    Examples
    --------
    >>> metric_axioms_hold(np.random.default_rng(0).integers(0, 9, (12, 2)), "cityblock")
    True
    """
    pts = v.as_points(points, "points", min_count=2)
    d = distance(pts[:, None, :], pts[None, :, :], metric)
    same = np.all(pts[:, None, :] == pts[None, :, :], axis=-1)
    identity = np.all((d <= tol) == same)
    symmetry = np.allclose(d, d.T, atol=tol)
    triangle = np.all(d[:, :, None] + d[None, :, :] >= d[:, None, :] - tol)  # [i, j, k]
    return bool(identity and symmetry and triangle)

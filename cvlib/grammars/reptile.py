"""The reptile texture: a (3,6,3,6) tiling whose rows occasionally split (§6.3.2, Figs. 6.9-6.10).

Except where a new row of scales starts, the reptile skin is the (3,6,3,6) tiling: hexagonal
scales with small triangular gaps. A new row begins where a 7-sided scale splits into a 6- and a
5-sided one. The book handles this on the dual (placement) graph, which is made of rhombi only: a
row of diamonds splits into two, by a rule that must fire rarely (a stochastic grammar).

The seven rule drawings of Fig. 6.10 are lost. :data:`REPTILE_RULES` is our reconstruction (not
in the source), kept as data; :func:`reptile_derivation` runs it column by column and
:func:`reptile` builds the geometry: an edge dislocation (a half row of scale centres) per split,
the Voronoi honeycomb of the centres, and its medial tiling (each Voronoi cell shrinks to the
polygon through the midpoints of its sides - the scale - and each Voronoi vertex becomes the
triangle through the midpoints of its three sides - the gap). Coordinates (x, y), y up, in units
of the scale spacing s.

Ballard & Brown §6.3.2, Figs. 6.9-6.10.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import Voronoi

from .. import _validate as v

__all__ = ["REPTILE_RULES", "reptile_derivation", "reptile"]

#: The reptile grammar on the dual graph (reconstruction, not in the source). A "row marker"
#: sits at the right end of each row of diamonds; one derivation step adds one column.
REPTILE_RULES = (
    {"id": 1, "name": "start", "lhs": "S", "rhs": "R row markers in a column",
     "probability": 1.0},
    {"id": 2, "name": "continue", "lhs": "row marker",
     "rhs": "diamond + row marker (the row goes on)", "probability": "1 - p_split",
     "book": "rule (6)"},
    {"id": 3, "name": "split", "lhs": "row marker",
     "rhs": "diamond splitting into two diamonds + two row markers (a new row starts; in the "
            "scales, a 7-gon splits into a 6-gon and a 5-gon)", "probability": "p_split",
     "book": "rule (7), which must be rare"},
    {"id": 4, "name": "stop", "lhs": "row marker at the right border", "rhs": "nothing",
     "probability": 1.0},
)


def reptile_derivation(rows: int = 8, cols: int = 16, p_split: float = 0.08, seed=0):
    """Run the stochastic reptile grammar: which rows split at which columns.

    Ballard & Brown §6.3.2, Fig. 6.10 (rules (6) and (7) with probabilities).

    Parameters
    ----------
    rows, cols : int
        Rows of diamonds at the start (rule 1) and number of columns to derive.
    p_split : float
        Probability that, in a column, one row marker (chosen at random) applies the split rule
        instead of continue.
    seed : int

    Returns
    -------
    dict
        ``splits``: list of ``(column, row)`` - the new row's index counted from the bottom of
        the final texture; ``history``: the number of rows after each column; ``steps``: for
        each column, the rule id applied to each row marker (bottom to top).

    Examples
    --------
    >>> d = reptile_derivation(rows=4, cols=6, p_split=0.0)
    >>> d["splits"], d["history"][-1], d["steps"][0]
    ([], 4, [2, 2, 2, 2])
    """
    rows = v.integer(rows, "rows", min=1)
    cols = v.integer(cols, "cols", min=1)
    p_split = v.in_range(p_split, "p_split", 0, 1)
    rng = np.random.default_rng(seed)
    order = list(range(rows))          # row ids, bottom to top (rule 1)
    events, history, steps = [], [], []
    for c in range(cols):
        applied = [2] * len(order)                   # rule 2, continue, for every row ...
        if c > 0 and rng.random() < p_split:         # ... but, rarely, one row splits (rule 3)
            m = int(rng.integers(len(order)))
            applied[m] = 3
            new = ("new", len(events))
            # the new row starts just above the splitting one (below it, for the top row)
            order.insert(m + 1 if m + 1 < len(order) else m, new)
            events.append((c, new))
        steps.append(applied)
        history.append(len(order))
    splits = sorted((c, order.index(rid)) for c, rid in events)
    return {"splits": splits, "history": history, "steps": steps}


def _blend(x, c0, lam):
    return 0.5 * (1 - np.tanh((x - c0) / lam))


def _centres(rows, cols, splits, lam, margin):
    """Scale centres with one edge dislocation (a half row) per split, and their (row, col)."""
    h = np.sqrt(3) / 2
    total = rows + len(splits)
    pts, ids = [], []
    for j in range(total):
        for i in range(-margin, cols + margin):
            x = i + 0.5 * (j % 2)
            if any(j == k and x < c for c, k in splits):
                continue                         # the half row starts at its split column
            dx = dy = 0.0
            for c, k in splits:
                w = _blend(x, c, lam)
                if j > k:
                    dx, dy = dx - 0.5 * w, dy - 0.5 * h * w
                elif j < k:
                    dy = dy + 0.5 * h * w
            pts.append((x + dx, j * h + dy))
            ids.append((j, i))
    return np.array(pts), np.array(ids)


def reptile(rows: int = 8, cols: int = 16, splits=(8,), p_split=None, s: float = 1.0,
            seed=0, lam: float = 1.0) -> dict:
    """The reptile texture's polygons: scales, gaps and the rhombic dual graph (Fig. 6.9).

    Ballard & Brown §6.3.2, Figs. 6.9-6.10.

    Parameters
    ----------
    rows, cols : int
        Rows of scales before any split, and columns.
    splits : sequence
        Split columns (a new row starts there, in the middle of the texture), or
        ``(column, row)`` pairs with the new row's final index. Ignored if `p_split` is given.
    p_split : float, optional
        Derive the splits with the stochastic grammar (:func:`reptile_derivation`).
    s : float
        Scale spacing.
    seed : int
        Seed of the derivation.
    lam : float
        Width of the dislocation's blend, in spacings.

    Returns
    -------
    dict
        ``scales`` (list of (n, 2) polygons), ``sides`` (their side counts), ``gaps`` (list of
        (3, 2) triangles), ``interior`` (bool per scale: away from the first/last row and
        column), ``dual_nodes`` (scale centres then gap centres), ``dual_edges`` (scale-gap
        pairs), ``dual_faces`` (the rhombi, as 4 node indices), ``splits``.

    Notes
    -----
    Construction (ours; the book gives only the idea): (1) scale centres on a triangular
    lattice with one half row per split, the gap closed smoothly to its left by
    ``w(x) = (1 - tanh((x - c0)/lam))/2`` - rows above move by ``(-1/2, -h/2) w``, rows below by
    ``(0, h/2) w`` - which is an edge dislocation; (2) their Voronoi diagram, a honeycomb with
    one 5-gon/7-gon pair at each dislocation core; (3) the medial tiling: scales and gaps as
    described in the module docstring. The dual graph joins each scale to the gaps at its
    corners; every face is a rhombus (scale, gap, scale, gap).
    Departure from the text: the book says the dual has vertices "(4,4,4) and (4,4,4,4,4)". In
    the rhombille dual of (3,6,3,6), triangles give (4,4,4) and hexagons give
    (4,4,4,4,4,4); at a split the 7-gon and 5-gon give (4^7) and (4^5).

    Examples
    --------
    >>> r = reptile(rows=8, cols=16, splits=(8,))
    >>> sorted(set(np.array(r["sides"])[r["interior"]].tolist()))
    [5, 6, 7]
    """
    rows = v.integer(rows, "rows", min=3)
    cols = v.integer(cols, "cols", min=3)
    s = v.positive(s, "s")
    lam = v.positive(lam, "lam")
    if p_split is not None:
        splits = reptile_derivation(rows, cols, p_split, seed)["splits"]
    else:
        if isinstance(splits, (int, float)):
            splits = (splits,)
        pairs = []
        for k, sp in enumerate(splits):
            if isinstance(sp, (tuple, list)):
                pairs.append((v.number(sp[0], "splits[...]"), v.integer(sp[1], "splits[...]")))
            else:
                pairs.append((v.number(sp, "splits[...]"), rows // 2 + 2 * k))
        splits = pairs
    total = rows + len(splits)
    for c, k in splits:
        if not 0 < k < total - 1:
            raise ValueError(f"split row {k} must be inside the texture (1 .. {total - 2})")
    margin = 3
    pts, ids = _centres(rows, cols, splits, lam, margin)
    vor = Voronoi(pts)
    keep = (ids[:, 0] >= 1) & (ids[:, 0] <= total - 2) & (ids[:, 1] >= -1) & \
        (ids[:, 1] <= cols)
    scales, sides, interior, cell_of, scale_ids = [], [], [], {}, []
    for p, region_index in enumerate(vor.point_region):
        region = vor.regions[region_index]
        if not keep[p] or -1 in region or not region:
            continue
        V = vor.vertices[region]
        mids = (V + np.roll(V, -1, axis=0)) / 2
        area = np.sum(mids[:, 0] * np.roll(mids[:, 1], -1) - mids[:, 1] * np.roll(mids[:, 0], -1))
        if area < 0:
            mids = mids[::-1]
        cell_of[p] = len(scales)
        scale_ids.append(p)
        scales.append(s * mids)
        sides.append(len(region))
        interior.append(bool(2 <= ids[p, 0] <= total - 3 and 1 <= ids[p, 1] <= cols - 2))
    # Gaps: Voronoi vertices all of whose three cells are scales.
    vertex_cells: dict = {}
    for p in scale_ids:
        for q in vor.regions[vor.point_region[p]]:
            vertex_cells.setdefault(q, []).append(cell_of[p])
    ridges_at: dict = {}
    for a, b in vor.ridge_vertices:
        if a >= 0 and b >= 0:
            mid = (vor.vertices[a] + vor.vertices[b]) / 2
            ridges_at.setdefault(a, []).append(mid)
            ridges_at.setdefault(b, []).append(mid)
    gaps, gap_of = [], {}
    for q, cells in vertex_cells.items():
        if len(cells) == 3 and len(ridges_at.get(q, [])) == 3:
            t = np.array(ridges_at[q])
            u, w = t[1] - t[0], t[2] - t[0]
            if u[0] * w[1] - u[1] * w[0] < 0:
                t = t[[0, 2, 1]]
            gap_of[q] = len(gaps)
            gaps.append(s * t)
    n_s = len(scales)
    nodes = np.array([s * pts[p] for p in scale_ids] + [g.mean(axis=0) for g in gaps])
    edges = sorted({(c, n_s + gap_of[q]) for q, cells in vertex_cells.items() if q in gap_of
                    for c in cells})
    faces = []
    for (pa, pb), (a, b) in zip(vor.ridge_points, vor.ridge_vertices):
        if pa in cell_of and pb in cell_of and a in gap_of and b in gap_of:
            faces.append(np.array([cell_of[pa], n_s + gap_of[a], cell_of[pb], n_s + gap_of[b]]))
    return {"scales": scales, "sides": sides, "interior": np.array(interior), "gaps": gaps,
            "dual_nodes": nodes, "dual_edges": np.array(edges, dtype=np.int64).reshape(-1, 2),
            "dual_faces": faces, "splits": [(float(c), int(k)) for c, k in splits]}

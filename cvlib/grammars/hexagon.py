"""The hexagonal texture grammar of Eq. 6.1: generation, recognition, and the edits of Fig. 6.8.

Ballard & Brown §6.3.2, Eq. 6.1, Fig. 6.8.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .shape import Element, ShapeGrammar, _same, regular_polygon

__all__ = ["hexagon_grammar", "recognize_hexagonal", "edited_honeycomb"]


def hexagon_grammar(edge: float = 1.0) -> ShapeGrammar:
    """The hexagonal-texture grammar of Eq. 6.1 (a reconstruction of its lost rule drawing).

    V_t = {hexagon}, V_m = {marker}. Rule 1 (grow): a hexagon with a marker on one side ->
    that hexagon plus an equal hexagon across the side, with markers on the new hexagon's five
    free sides. Rule 2 (erase): a marker -> nothing (it fires only where rule 1 cannot, because
    the neighbour is taken or would leave the region). S: one hexagon with a marker on each side.

    Ballard & Brown §6.3.2, Eq. 6.1, Fig. 6.8.

    Examples
    --------
    >>> g = hexagon_grammar()
    >>> [r["name"] for r in g.rules], len(g.start)
    (['grow', 'erase'], 7)
    """
    edge = v.positive(edge, "edge")
    r_in = edge * np.sqrt(3) / 2
    hexagon = lambda c: Element("terminal", "hexagon", regular_polygon(6, c, edge))  # noqa
    marker = lambda c, ang: Element("marker", "•", np.array(  # noqa: E731
        [np.asarray(c) + r_in * np.array([np.cos(ang), np.sin(ang)]),
         edge * np.array([np.cos(ang), np.sin(ang)])]))
    sides = np.radians(30 + 60 * np.arange(6))
    c1 = 2 * r_in * np.array([np.cos(sides[0]), np.sin(sides[0])])
    grow = {"name": "grow", "probability": 1.0, "priority": 0,
            "lhs": [marker((0, 0), sides[0]), hexagon((0, 0))],
            "rhs": [hexagon((0, 0)), hexagon(c1)] + [marker(c1, a) for a in sides if
                                                     not np.isclose(a, sides[3])]}
    erase = {"name": "erase", "probability": 1.0, "priority": 1,
             "lhs": [marker((0, 0), sides[0])], "rhs": []}
    start = [hexagon((0, 0))] + [marker((0, 0), a) for a in sides]
    return ShapeGrammar(("hexagon",), ("•",), [grow, erase], start, tol=1e-6 * edge)


def _is_regular_hexagon(p, edge, tol):
    if len(p) != 6:
        return False
    sides = np.linalg.norm(np.roll(p, -1, axis=0) - p, axis=1)
    radii = np.linalg.norm(p - p.mean(axis=0), axis=1)
    return bool(np.allclose(sides, edge, atol=tol) and np.allclose(radii, edge, atol=tol))


def recognize_hexagonal(polys, tol: float = 1e-6) -> bool:
    """Recognise a hexagonal texture by running the grow rule of Eq. 6.1 backwards.

    Ballard & Brown §6.3.2, Eq. 6.1, Fig. 6.8.

    Parameters
    ----------
    polys : list of (n_i, 2) array_like
        The texture's polygons.
    tol : float
        Geometric tolerance, relative to the first polygon's side.

    Returns
    -------
    bool
        True when repeated backward steps - remove a hexagon that is an exact copy of a
        remaining one across a shared side, keeping the rest connected - leave the initial
        shape, a single hexagon.

    Notes
    -----
    Steps: every piece must be a regular hexagon of the first piece's size (the rule's two
    hexagons are similar *together*); build the graph of exact side-sharing (same orientation,
    centres sqrt(3)*edge apart); remove nodes in reverse breadth-first order from the first
    hexagon (each removal is a backward rule application, and the rest stays connected). A
    pentagon, a rescaled or rotated hexagon, or a detached patch stops the backward derivation
    (Fig. 6.8b). The book writes "until the initial shape, I, is produced"; it means S.

    Examples
    --------
    >>> honeycomb = [e.points for e in hexagon_grammar().generate(region=(-3, -3, 3, 3))
    ...              if e.kind == "terminal"]
    >>> recognize_hexagonal(honeycomb), recognize_hexagonal(edited_honeycomb(honeycomb, "rotate"))
    (True, False)
    """
    if not isinstance(polys, (list, tuple)) or not polys:
        raise TypeError(f"`polys` must be a non-empty list of (n, 2) arrays, got "
                        f"{v.describe(polys)}")
    polys = [v.as_float_array(p, f"polys[{k}]", ndim=2) for k, p in enumerate(polys)]
    p0 = polys[0]
    edge = float(np.linalg.norm(p0[1] - p0[0])) if len(p0) > 1 else 0.0
    tol = v.positive(tol, "tol") * max(edge, 1e-12) * 10
    if not all(_is_regular_hexagon(p, edge, tol) for p in polys):
        return False
    centres = np.array([p.mean(axis=0) for p in polys])
    n = len(polys)
    adjacent = [[] for _ in range(n)]
    for i in range(n):
        d = np.linalg.norm(centres - centres[i], axis=1)
        if np.any((d < tol) & (np.arange(n) != i)):
            return False  # two copies at one place
        for j in np.nonzero(np.abs(d - np.sqrt(3) * edge) < tol)[0]:
            moved = polys[i] + centres[j] - centres[i]
            if _same(Element("t", "h", moved), Element("t", "h", polys[j]), tol):
                adjacent[i].append(int(j))
    order, seen = [0], {0}
    for i in order:                      # breadth-first from the first hexagon
        for j in adjacent[i]:
            if j not in seen:
                seen.add(j)
                order.append(j)
    # Removing order[::-1][:-1] one by one is a valid backward derivation iff all were reached.
    return len(order) == n


def edited_honeycomb(polys, edit: str, index=None, seed=0):
    """A copy of a hexagonal texture with one edit of Fig. 6.8b.

    Ballard & Brown §6.3.2, Fig. 6.8.

    Parameters
    ----------
    polys : list of (6, 2) array_like
    edit : {'pentagon', 'scale', 'rotate', 'detach'}
        Replace one hexagon by a pentagon; scale one by 1.2 about its centre; rotate one by 15
        degrees; or add a second, disconnected patch (a copy shifted far away).
    index : int, optional
        Which hexagon (default: the one nearest the centroid of the texture).

    Examples
    --------
    >>> hexes = [regular_polygon(6, (0, 0)), regular_polygon(6, (1.5, np.sqrt(3) / 2))]
    >>> [len(p) for p in edited_honeycomb(hexes, "pentagon", index=1)]
    [6, 5]
    """
    if not isinstance(polys, (list, tuple)) or not polys:
        raise TypeError(f"`polys` must be a non-empty list of arrays, got {v.describe(polys)}")
    polys = [v.as_float_array(p, f"polys[{k}]", ndim=2).copy() for k, p in enumerate(polys)]
    v.choice(edit, "edit", ("pentagon", "scale", "rotate", "detach"))
    centres = np.array([p.mean(axis=0) for p in polys])
    if index is None:
        index = int(np.argmin(np.linalg.norm(centres - centres.mean(axis=0), axis=1)))
    index = v.integer(index, "index", min=0, max=len(polys) - 1)
    c, p = centres[index], polys[index]
    edge = float(np.linalg.norm(p[1] - p[0]))
    if edit == "pentagon":
        polys[index] = regular_polygon(5, c, edge, phase=np.pi / 2)
    elif edit == "scale":
        polys[index] = c + 1.2 * (p - c)
    elif edit == "rotate":
        a = np.radians(15)
        R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
        polys[index] = c + (p - c) @ R.T
    else:
        span = np.ptp(np.concatenate(polys), axis=0).max()
        polys = polys + [q + np.array([span + 3 * edge, 0.0]) for q in polys[:3]]
    return polys

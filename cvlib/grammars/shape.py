"""Shape grammars (Stiny and Gips): rewriting shapes under similarity transforms (§6.3.2).

A shape grammar is a 4-tuple <V_t, V_m, R, S>: terminal shapes, markers (non-terminal shapes),
rules u -> v, and an initial shape. A rule applies where a part of the current shape is
*geometrically similar* to u (terminals and markers in one-to-one correspondence): find the
similarity T (scale, rotation, translation, mirror) taking u onto that part, and replace the
part by T(v). Generation stops when no rule applies.

Implementable form used here: an element is a terminal polygon or a marker, which is a point
with a direction, so a single marker fixes T (up to the mirror). A derivation repeatedly picks a
marker (first-in first-out, or at random with a seed), tries the rules whose left side has that
marker's label, and applies the first that fits (or one drawn by the rule probabilities). A new
terminal must not overlap an existing one nor leave the region. Coordinates are (x, y), y up.

The hexagonal grammar of Eq. 6.1 and its recogniser are in :mod:`cvlib.grammars.hexagon`.

Ballard & Brown §6.3.2, Eq. 6.1, Fig. 6.8.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from .. import _validate as v

__all__ = ["Element", "ShapeGrammar", "regular_polygon"]


@dataclass(eq=False)
class Element:
    """A terminal shape (``points`` = (n, 2) polygon) or a marker (``points`` = [position,
    direction], shape (2, 2)), with a label. Ballard & Brown §6.3.2."""
    kind: str
    label: str
    points: np.ndarray

    def transformed(self, A, t):
        if self.kind == "marker":
            p, d = self.points
            return Element("marker", self.label, np.array([A @ p + t, A @ d]))
        return Element(self.kind, self.label, self.points @ A.T + t)


def regular_polygon(n: int, centre=(0.0, 0.0), edge: float = 1.0, phase: float = 0.0):
    """Vertices (n, 2) of a regular n-gon of side `edge`, first vertex at angle `phase` (rad).

    Ballard & Brown §6.3.2 (the terminal shapes of Eq. 6.1 and Fig. 6.8).

    Examples
    --------
    >>> np.round(regular_polygon(4, edge=np.sqrt(2), phase=0.0), 12).tolist()
    [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [-0.0, -1.0]]
    """
    n = v.integer(n, "n", min=3)
    edge = v.positive(edge, "edge")
    c = v.as_float_array(centre, "centre", shape=(2,))
    t = v.number(phase, "phase") + 2 * np.pi * np.arange(n) / n
    return c + edge / (2 * np.sin(np.pi / n)) * np.column_stack([np.cos(t), np.sin(t)])


def _similarity(p0, d0, p, d, mirror):
    """Linear part A and translation t with A d0' = d, T(p0) = p (d0' mirrored if asked)."""
    M = np.diag([1.0, -1.0]) if mirror else np.eye(2)
    d0m = M @ d0
    s = np.linalg.norm(d) / np.linalg.norm(d0m)
    ang = np.arctan2(d[1], d[0]) - np.arctan2(d0m[1], d0m[0])
    R = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    A = s * R @ M
    return A, p - A @ p0


def _same(a: Element, b: Element, tol):
    if a.kind != b.kind or a.label != b.label or a.points.shape != b.points.shape:
        return False
    if a.kind == "marker":
        return bool(np.allclose(a.points, b.points, atol=tol))
    # polygons: the same vertex set (any starting vertex, either orientation)
    d = np.linalg.norm(a.points[:, None, :] - b.points[None, :, :], axis=2)
    return bool(np.all(d.min(axis=1) < tol) and np.all(d.min(axis=0) < tol))


def _overlap(P, Q, tol):
    """Do convex polygons P and Q overlap with positive area (separating-axis test)?"""
    for poly in (P, Q):
        edges = np.roll(poly, -1, axis=0) - poly
        for nx, ny in np.column_stack([-edges[:, 1], edges[:, 0]]):
            axis = np.array([nx, ny]) / np.hypot(nx, ny)
            a, b = P @ axis, Q @ axis
            if a.max() <= b.min() + tol or b.max() <= a.min() + tol:
                return False
    return True


class ShapeGrammar:
    """A shape grammar <V_t, V_m, R, S> kept as data, with a derivation engine.

    Ballard & Brown §6.3.2, Eq. 6.1, Fig. 6.8.

    Parameters
    ----------
    terminals : tuple of str
        Labels of the terminal shapes V_t.
    markers : tuple of str
        Labels of the markers V_m (disjoint from `terminals`).
    rules : list of dict
        Each ``{"name": str, "lhs": [Element], "rhs": [Element], "probability": float,
        "priority": int}``; the left side must contain at least one marker (its first marker
        anchors the match). Of the rules that apply at a marker only those of the smallest
        `priority` (default 0) compete; among them the first wins, or, with a seed, one drawn
        by `probability` (a stochastic grammar).
    start : list of Element
        The initial shape S.
    tol : float
        Geometric tolerance, relative to the size of the start shape.

    Notes
    -----
    Rule application (the book's four steps): (1) pick a marker of the current shape with the
    label of the rule's anchor marker; (2) the similarity T taking the anchor onto it (without,
    then with a mirror); (3) check that T(u) is part of the shape, element for element; (4)
    replace T(u) by T(v), provided that the new terminals overlap nothing and stay inside the
    region. Departures from the printed definition: the book lets u consist of terminals only
    (``V_t^+``), but its application procedure matches markers too and Stiny and Gips require a
    marker on the left, so here u is terminals plus markers; "substituted in S" means in the
    current shape s.
    """

    def __init__(self, terminals, markers, rules, start, tol: float = 1e-6):
        self.terminals, self.markers = tuple(terminals), tuple(markers)
        if set(self.terminals) & set(self.markers):
            raise ValueError("`terminals` and `markers` must be disjoint, both contain "
                             f"{sorted(set(self.terminals) & set(self.markers))}")
        if not isinstance(rules, (list, tuple)) or not rules:
            raise TypeError(f"`rules` must be a non-empty list of dicts, got {v.describe(rules)}")
        for k, rule in enumerate(rules):
            if not isinstance(rule, dict) or not {"lhs", "rhs"} <= set(rule):
                raise TypeError(f"`rules[{k}]` must be a dict with 'lhs' and 'rhs'")
            if not any(e.kind == "marker" for e in rule["lhs"]):
                raise ValueError(f"`rules[{k}]` has no marker on its left side")
        self.rules = list(rules)
        self.start = list(start)
        self.tol = v.positive(tol, "tol")

    def _apply(self, shape, index, rule, marker, region):
        lhs, rhs = rule["lhs"], rule["rhs"]
        anchor = next(e for e in lhs if e.kind == "marker")
        if anchor.label != marker.label:
            return None
        for mirror in (False, True):
            A, t = _similarity(anchor.points[0], anchor.points[1], marker.points[0],
                               marker.points[1], mirror)
            scale = np.sqrt(abs(np.linalg.det(A)))
            tol = self.tol * max(scale, 1e-12) * 10
            Tu = [e.transformed(A, t) for e in lhs]
            matched = []
            for e in Tu:
                hit = next((k for k in index.near(e) if k not in matched
                            and _same(shape[k], e, tol)), None)
                if hit is None:
                    break
                matched.append(hit)
            if len(matched) != len(Tu):
                continue
            Tv = [e.transformed(A, t) for e in rhs]
            removed = [k for k in matched if not any(_same(shape[k], e, tol) for e in Tv)]
            added = [e for e in Tv if not any(_same(e, shape[k], tol) for k in matched)]
            new = [e for e in added if e.kind != "marker"]
            if region is not None and any(
                    np.any(e.points < region[:2] - tol) or np.any(e.points > region[2:] + tol)
                    for e in new):
                continue
            if any(_overlap(e.points, shape[k].points, tol) for e in new
                   for k in index.near(e) if shape[k].kind != "marker" and k not in removed):
                continue
            return added, removed
        return None

    def generate(self, max_steps: int = 1000, region=None, seed=None, order: str = "fifo"):
        """Derive a shape from S; returns the list of Elements (terminals and leftover markers).

        Parameters
        ----------
        max_steps : int
            Maximum number of rule applications.
        region : (xmin, ymin, xmax, ymax), optional
            New terminals must lie inside it.
        seed : int, optional
            Random marker order (``order='random'``) and the stochastic choice between
            applicable rules of equal priority by their ``probability``; without a seed the
            first applicable rule in list order is used.
        order : {'fifo', 'random'}
            Which marker to expand next: the oldest (growth in rings), or a random one.

        Examples
        --------
        >>> from cvlib.grammars.hexagon import hexagon_grammar
        >>> shape = hexagon_grammar().generate(region=(-3, -3, 3, 3))
        >>> sum(e.kind == "terminal" for e in shape)
        7
        """
        max_steps = v.integer(max_steps, "max_steps", min=0)
        v.choice(order, "order", ("fifo", "random"))
        if region is not None:
            region = v.as_float_array(region, "region", shape=(4,))
            if region[2] <= region[0] or region[3] <= region[1]:
                raise ValueError(f"`region` must be (xmin, ymin, xmax, ymax), got "
                                 f"{region.tolist()}")
        rng = np.random.default_rng(seed) if (seed is not None or order == "random") else None
        shape = [Element(e.kind, e.label, np.array(e.points, float)) for e in self.start]
        alive = [True] * len(shape)
        index = _Index(shape, alive)
        queue = deque(k for k, e in enumerate(shape) if e.kind == "marker")
        steps = 0
        while queue and steps < max_steps:
            if order == "random":
                queue.rotate(-int(rng.integers(len(queue))))
            k = queue.popleft()
            if not alive[k]:
                continue
            options = [(r, res) for r in self.rules
                       if (res := self._apply(shape, index, r, shape[k], region)) is not None]
            if not options:
                continue
            top = min(r.get("priority", 0) for r, _ in options)
            options = [(r, res) for r, res in options if r.get("priority", 0) == top]
            choice = 0
            if seed is not None and len(options) > 1:
                p = np.array([r.get("probability", 1.0) for r, _ in options], float)
                choice = int(rng.choice(len(options), p=p / p.sum()))
            added, removed = options[choice][1]
            for j in removed:
                alive[j] = False
                index.remove(j)
            for e in added:
                shape.append(e)
                alive.append(True)
                index.add(len(shape) - 1)
                if e.kind == "marker":
                    queue.append(len(shape) - 1)
            steps += 1
        return [e for e, a in zip(shape, alive) if a]


class _Index:
    """Spatial hash of the live elements (cell = the size of the start shape's elements)."""

    def __init__(self, shape, alive):
        self.shape, self.alive = shape, alive
        sizes = [np.ptp(e.points, axis=0).max() for e in shape if e.kind != "marker"]
        self.cell = max(sizes) if sizes else 1.0
        self.grid: dict = {}
        for k in range(len(shape)):
            self.add(k)

    def _cellof(self, e):
        c = e.points[0] if e.kind == "marker" else e.points.mean(axis=0)
        return tuple(np.floor(c / self.cell).astype(int).tolist())

    def add(self, k):
        self.grid.setdefault(self._cellof(self.shape[k]), set()).add(k)

    def remove(self, k):
        self.grid[self._cellof(self.shape[k])].discard(k)

    def near(self, e):
        i, j = self._cellof(e)
        out = []
        for di in (-2, -1, 0, 1, 2):
            for dj in (-2, -1, 0, 1, 2):
                out.extend(self.grid.get((i + di, j + dj), ()))
        return sorted(out)

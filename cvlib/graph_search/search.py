"""Heuristic search for boundaries: the A algorithm (Algorithm 4.4).

Every search takes a successor function ``succ(node) -> iterable of (node', arc cost)`` (such
as :func:`cvlib.graph_search.pixel_successors`), a start and a goal, and returns
``(path, cost, stats)``: the node list from start to goal (``None`` on failure), its summed arc
cost, and counts such as the number of expanded nodes. Ties in the OPEN list are broken by
insertion order (the heap key is ``(f, counter)``), so results are deterministic.

The alternatives of §4.4.3 are in :mod:`cvlib.graph_search.alternatives`.

Ballard & Brown §4.4, Algorithm 4.4.
"""
from __future__ import annotations

import heapq
import itertools

import numpy as np

from .. import _validate as v

__all__ = ["astar", "search_frontier", "edge_path"]

_INF = float("inf")


def _check(succ, h, max_expansions):
    if not callable(succ):
        raise TypeError(f"`successors` must be callable succ(node), got {v.describe(succ)}")
    if h is not None and not callable(h):
        raise TypeError(f"`h` must be callable h(node), got {v.describe(h)}")
    return v.integer(max_expansions, "max_expansions", min=1)


def _trace(parent, goal):
    path = [goal]
    while parent[path[-1]] is not None:
        path.append(parent[path[-1]])
    return path[::-1]


def astar(successors, start, goal, h=None, *, max_expansions=10 ** 7, record=False):
    """Algorithm 4.4, the A algorithm: least-cost path by best-first search on f = g + h.

    Ballard & Brown §4.4, Algorithm 4.4.

    Parameters
    ----------
    successors : callable
        ``successors(node)`` -> iterable of ``(node', cost)`` with cost >= 0.
    start, goal : hashable
        Nodes (for images, (row, col) tuples).
    h : callable, optional
        ``h(node)``: estimated remaining cost; default 0 (then this is Dijkstra's minimum-cost
        search).
    max_expansions : int
        Give up after this many expansions.
    record : bool
        Keep the order of expansions and pushes in ``stats`` (for :func:`search_frontier`).

    Returns
    -------
    path : list of nodes, or None
    cost : float (inf on failure)
    stats : dict
        ``expanded``, ``reopened``, ``max_open``; with `record`, ``expanded_order`` and
        ``pushed`` (node, expansion count at the push).

    Notes
    -----
    Steps (corrected and completed): (1) g(start) = 0, put start on OPEN; (2) if OPEN is
    empty, fail; (3) remove the node of least f; if it is the goal, trace the pointers back;
    if it is stale (a cheaper route to it was found since it was pushed) skip it; (4)
    otherwise expand it (CLOSED): for each successor with ``g' = g + k`` better than its best
    known g, set its pointer and push it, re-opening it if it was closed; go to 2.
    **Book issues:** the printed algorithm has no CLOSED list and no pointer update, so it can
    expand nodes again and again or return a non-optimal path; the OPEN-empty test must come
    before the removal; "h < h*" should be "h <= h*" (admissible), which gives an optimal path
    when nodes may be re-opened; the consistency condition is ``h(x_i) - h(x_j) <= k(x_i, x_j)``
    for every arc (the printed ``h*(x_i) - h*(x_j) <= k`` always holds), and it makes
    re-opening unnecessary. An inadmissible h (h > h*) can be faster but miss the optimum.

    Examples
    --------
    >>> grid = {(0, 0): [((0, 1), 1), ((1, 0), 4)], (0, 1): [((1, 1), 5)], (1, 0): [((1, 1), 1)]}
    >>> path, cost, stats = astar(lambda n: grid.get(n, []), (0, 0), (1, 1))
    >>> path, cost
    ([(0, 0), (1, 0), (1, 1)], 5.0)
    """
    max_expansions = _check(successors, h, max_expansions)
    v.boolean(record, "record")
    h = h or (lambda node: 0.0)
    counter = itertools.count()                                   # ties: first pushed first
    stats = {"expanded": 0, "reopened": 0, "max_open": 1}
    if record:
        stats["expanded_order"], stats["pushed"] = [], [(start, 0)]
    # Step 1: g(start) = 0 and start on OPEN (a heap on f = g + h); CLOSED empty.
    g = {start: 0.0}
    parent = {start: None}
    closed = {}
    heap = [(h(start), next(counter), 0.0, start)]
    while heap:                                                   # Step 2
        f, _, g_push, x = heapq.heappop(heap)                     # Step 3
        if g_push > g[x]:
            continue                                              # stale entry
        if x == goal:
            return _trace(parent, goal), float(g[x]), stats
        if x in closed and closed[x] <= g[x]:
            continue
        if stats["expanded"] >= max_expansions:
            break
        closed[x] = g[x]                                          # Step 4
        stats["expanded"] += 1
        if record:
            stats["expanded_order"].append(x)
        for y, k in successors(x):
            if k < 0:
                raise ValueError(f"arc cost {k} < 0 from {x} to {y}: the A algorithm needs "
                                 "nonnegative costs (see negative_cost_search)")
            gy = g[x] + k
            if gy < g.get(y, _INF):
                g[y], parent[y] = gy, x
                if y in closed:
                    stats["reopened"] += 1
                heapq.heappush(heap, (gy + h(y), next(counter), gy, y))
                if record:
                    stats["pushed"].append((y, stats["expanded"]))
        stats["max_open"] = max(stats["max_open"], len(heap))
    return None, _INF, stats


def search_frontier(stats, step):
    """CLOSED and OPEN after `step` expansions of a recorded search (Fig. 4.14a).

    Ballard & Brown §4.4.3, Fig. 4.14(a) ("a stage in the search process").

    Returns
    -------
    closed, open : list of nodes

    Examples
    --------
    >>> grid = {0: [(1, 1), (2, 1)], 1: [(3, 1)], 2: [(3, 5)]}
    >>> _, _, st = astar(lambda n: grid.get(n, []), 0, 3, record=True)
    >>> search_frontier(st, 1)
    ([0], [1, 2])
    """
    if not isinstance(stats, dict) or "expanded_order" not in stats:
        raise ValueError("`stats` must come from a search run with record=True")
    step = v.integer(step, "step", min=0)
    closed = stats["expanded_order"][:step]
    done = set(closed)
    seen, opened = set(), []
    for node, when in stats["pushed"]:
        if when <= step and node not in done and node not in seen:
            seen.add(node)
            opened.append(node)
    return closed, opened


def edge_path(s, phi, start, goal, *, T=0.0, cost=None, h="zero", h_scale=None, bridge=False,
              gap_cost=1.0, angle_tol=np.pi / 2, directed=True, record=False,
              max_expansions=10 ** 7):
    """Follow an edge from `start` to `goal` with the A algorithm on the gradient graph.

    Ballard & Brown §4.4, Algorithm 4.4, with the evaluation functions of §4.4.1.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Gradient magnitude and direction.
    start, goal : (2,) array_like of int
        Pixels (row, col).
    T, bridge, gap_cost, angle_tol, directed
        The graph (:func:`cvlib.graph_search.pixel_successors`).
    cost : callable, optional
        Arc cost ``cost(i, j)``; default :func:`cvlib.graph_search.make_cost` (``M - s_j``
        plus ``eps = 1e-3`` per step).
    h : {'zero', 'chebyshev', 'euclid', 'manhattan'} or callable
        The estimate of the remaining cost.
    h_scale : float, optional
        Multiplier of the distance heuristic; default ``1e-3`` (the default per-step cost,
        which makes 'chebyshev' admissible). Larger values trade optimality for speed.
    record : bool
        Record expansions (see :func:`search_frontier`).

    Returns
    -------
    path : (K, 2) ndarray of int, or None
    cost : float
    stats : dict

    Examples
    --------
    >>> f = np.zeros((12, 12)); f[:, 6:] = 1.0            # a vertical step, bright on the right
    >>> import cvlib; s, phi = cvlib.edges.gradient(f)
    >>> path, c, st = edge_path(s, phi, (1, 6), (10, 6), T=0.1)
    >>> bool(np.all(np.isin(path[:, 1], (5, 6)))), len(path)
    (True, 10)
    """
    from .graph import make_cost, make_heuristic, pixel_successors
    start = tuple(int(x) for x in v.pair(start, "start", kind=lambda x, n: v.integer(x, n, min=0)))
    goal = tuple(int(x) for x in v.pair(goal, "goal", kind=lambda x, n: v.integer(x, n, min=0)))
    shape = np.shape(s)
    for name, p in (("start", start), ("goal", goal)):
        if len(shape) == 2 and not (p[0] < shape[0] and p[1] < shape[1]):
            raise ValueError(f"`{name}` must be a pixel of `s` of shape {shape}, got {p}")
    if cost is None:
        cost = make_cost(s, phi)
    succ = pixel_successors(s, phi, T, cost=cost, angle_tol=angle_tol, bridge=bridge,
                            gap_cost=gap_cost, directed=directed)
    if not callable(h):
        h = make_heuristic(goal, h, scale=1e-3 if h_scale is None else h_scale)
    path, c, stats = astar(succ, start, goal, h, max_expansions=max_expansions, record=record)
    return (None if path is None else np.array(path, dtype=int)), c, stats

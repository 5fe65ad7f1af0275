"""Alternatives to the A algorithm (§4.4.3): cheaper or differently-scored searches.

Pruning the OPEN list, modified depth-first search, branch and bound, negative costs, and
least maximum cost. The interface is that of :func:`cvlib.graph_search.astar`: a successor
function ``succ(node) -> iterable of (node', cost)``, a start and a goal, and the result
``(path, cost, stats)``.

Ballard & Brown §4.4.3, Fig. 4.14.
"""
from __future__ import annotations

import heapq
import itertools

import numpy as np

from .. import _validate as v
from .search import _INF, _check, _trace

__all__ = ["beam_search", "depth_first", "branch_and_bound", "negative_cost_search",
           "least_max_cost_path"]


def beam_search(successors, start, goal, h=None, *, max_open=100, prune="f",
                max_expansions=10 ** 7):
    """The A algorithm with the OPEN list pruned to its `max_open` best entries (§4.4.3).

    Ballard & Brown §4.4.3, "Pruning the tree of alternatives".

    Parameters
    ----------
    max_open : int or inf
        Bound on OPEN; with ``inf`` this is :func:`astar`.
    prune : {'f', 'per_length'}
        Which entries to drop when OPEN is too long: the largest f, or the largest cost per unit
        length g/len (short, expensive paths).

    Returns
    -------
    path, cost, stats
        As :func:`astar`; ``stats['pruned']`` counts dropped entries. The path may not be the
        cheapest (a pruned branch may have held it).

    Examples
    --------
    >>> grid = {0: [(1, 1), (2, 1)], 1: [(3, 1)], 2: [(3, 5)]}
    >>> beam_search(lambda n: grid.get(n, []), 0, 3, max_open=1)[:2]
    ([0, 1, 3], 2.0)
    """
    max_expansions = _check(successors, h, max_expansions)
    if max_open != np.inf:
        max_open = v.integer(max_open, "max_open", min=1)
    v.choice(prune, "prune", ("f", "per_length"))
    h = h or (lambda node: 0.0)
    counter = itertools.count()
    g, depth, parent = {start: 0.0}, {start: 0}, {start: None}
    closed = set()
    heap = [(h(start), next(counter), 0.0, start)]
    stats = {"expanded": 0, "max_open": 1, "pruned": 0}
    while heap:
        f, _, g_push, x = heapq.heappop(heap)
        if g_push > g[x] or x in closed:
            continue
        if x == goal:
            return _trace(parent, goal), float(g[x]), stats
        if stats["expanded"] >= max_expansions:
            break
        closed.add(x)
        stats["expanded"] += 1
        for y, k in successors(x):
            gy = g[x] + k
            if y not in closed and gy < g.get(y, _INF):
                g[y], depth[y], parent[y] = gy, depth[x] + 1, x
                heapq.heappush(heap, (gy + h(y), next(counter), gy, y))
        if len(heap) > max_open:
            key = (lambda e: e[0]) if prune == "f" else (lambda e: e[2] / max(depth[e[3]], 1))
            keep = sorted(heap, key=lambda e: (key(e), e[1]))[:max_open]
            stats["pruned"] += len(heap) - len(keep)
            heap = keep
            heapq.heapify(heap)
        stats["max_open"] = max(stats["max_open"], len(heap))
    return None, _INF, stats


def depth_first(successors, start, goal, rate=None, *, h=None, max_expansions=10 ** 6):
    """Modified depth-first search: always extend the newest node by its best-rated successor.

    Ballard & Brown §4.4.3, "Modified depth-first search".

    Parameters
    ----------
    rate : callable, optional
        ``rate(node, successor, arc_cost) -> float``, lower is better; default the arc cost.
        Successors are tried best first; a dead end backtracks to the previous node.
    h : callable, optional
        ``h(node)``: with no `rate`, rate a successor by its arc cost plus ``h(successor)``.

    Returns
    -------
    path, cost, stats
        The first path found (valid, not necessarily the cheapest).

    Notes
    -----
    OPEN is a stack: the successors of the expanded node are pushed worst first, so the best
    is on top and is expanded next. A node is expanded at most once (no cycles).

    Examples
    --------
    >>> grid = {0: [(1, 1), (2, 1)], 1: [(3, 9)], 2: [(3, 1)]}
    >>> depth_first(lambda n: grid.get(n, []), 0, 3)[:2]
    ([0, 1, 3], 10.0)
    """
    max_expansions = _check(successors, None, max_expansions)
    if rate is not None and not callable(rate):
        raise TypeError(f"`rate` must be callable, got {v.describe(rate)}")
    if h is not None and not callable(h):
        raise TypeError(f"`h` must be callable, got {v.describe(h)}")
    if rate is None:
        rate = (lambda x, y, k: k) if h is None else (lambda x, y, k: k + h(y))
    stack = [(start, None, 0.0)]
    parent, g, visited = {}, {}, set()
    stats = {"expanded": 0, "max_open": 1}
    while stack:
        x, p, gx = stack.pop()
        if x in visited:
            continue
        visited.add(x)
        parent[x], g[x] = p, gx
        if x == goal:
            return _trace(parent, goal), float(gx), stats
        if stats["expanded"] >= max_expansions:
            break
        stats["expanded"] += 1
        nxt = [(rate(x, y, k), i, y, k) for i, (y, k) in enumerate(successors(x))
               if y not in visited]
        for _, _, y, k in sorted(nxt, reverse=True):      # best ends on top of the stack
            stack.append((y, x, gx + k))
        stats["max_open"] = max(stats["max_open"], len(stack))
    return None, _INF, stats


def branch_and_bound(successors, start, goal, upper=None, *, h=None, order="best",
                     max_expansions=10 ** 7):
    """Branch and bound: extend partial paths, discarding any that cannot beat the bound.

    Ballard & Brown §4.4.3, "Branch and bound" [Chien and Fu 1974].

    Parameters
    ----------
    upper : float, optional
        An upper bound on the path cost; default the cost of the modified depth-first path
        (:func:`depth_first`), i.e. of "actually generating a path".
    h : callable, optional
        An admissible lower bound on the remaining cost (default 0), used in the pruning test.
    order : {'best', 'depth'}
        Extend the cheapest partial path first, or the newest (depth-first, keeping the best
        complete path found).

    Returns
    -------
    path, cost, stats
        The cheapest path (equal to Dijkstra's for nonnegative costs); ``stats['pruned']``
        counts discarded partial paths.

    Notes
    -----
    The cost must increase monotonically along a path (nonnegative arcs). A partial path is
    discarded when ``g + h >= U`` or when a cheaper partial path to the same node is known; U is
    lowered whenever a complete path is found.

    Examples
    --------
    >>> grid = {0: [(1, 1), (2, 1)], 1: [(3, 9)], 2: [(3, 1)]}
    >>> branch_and_bound(lambda n: grid.get(n, []), 0, 3)[:2]
    ([0, 2, 3], 2.0)
    """
    max_expansions = _check(successors, h, max_expansions)
    v.choice(order, "order", ("best", "depth"))
    h = h or (lambda node: 0.0)
    best_path = None
    if upper is None:
        best_path, upper, _ = depth_first(successors, start, goal)
    U = float(upper)
    counter = itertools.count()
    g, parent = {start: 0.0}, {start: None}
    open_ = [(h(start), next(counter), 0.0, start)]
    stats = {"expanded": 0, "pruned": 0, "max_open": 1, "initial_bound": U}
    pop = heapq.heappop if order == "best" else (lambda lst: lst.pop())
    push = heapq.heappush if order == "best" else (lambda lst, item: lst.append(item))
    while open_:
        f, _, gx, x = pop(open_)
        if gx > g[x]:
            continue                                    # superseded by a cheaper partial path
        if gx + h(x) > U:
            stats["pruned"] += 1                        # cannot beat the bound
            continue
        if x == goal:
            if best_path is None or gx < U:
                U, best_path = gx, _trace(parent, goal)
            if order == "best":
                break                                   # the first goal popped is the cheapest
            continue
        if stats["expanded"] >= max_expansions:
            break
        stats["expanded"] += 1
        for y, k in successors(x):
            if k < 0:
                raise ValueError(f"arc cost {k} < 0: branch and bound needs monotone costs")
            gy = gx + k
            if gy < g.get(y, _INF) and gy + h(y) <= U:
                g[y], parent[y] = gy, x
                push(open_, (gy + h(y), next(counter), gy, y))
            else:
                stats["pruned"] += 1
        stats["max_open"] = max(stats["max_open"], len(open_))
    return best_path, (float(U) if best_path is not None else _INF), stats


def negative_cost_search(successors, start, goal, *, offset=0.0, max_expansions=10 ** 6):
    """Modified heuristic search allowing negative arc costs (good paths get cheaper).

    Ballard & Brown §4.4.3, "Modified heuristic search" [Ashkar and Modestino 1978].

    Parameters
    ----------
    offset : float
        Subtracted from every arc cost, so that nonnegative costs (such as ``M - s``) become
        negative on good arcs.

    Returns
    -------
    path, cost, stats
        A simple path (each node at most once), found best-first on g; no optimality
        guarantee.

    Notes
    -----
    With negative costs, long good paths keep getting cheaper and are pursued before the many
    short paths near the start. Dijkstra's algorithm, A* and ``skimage.graph.MCP`` are not
    valid here (MCP treats negative costs as impassable). To guarantee termination each node
    is expanded at most once, which also makes every returned path simple.

    Examples
    --------
    >>> grid = {0: [(1, -1), (2, 0.5)], 1: [(3, -1)], 2: [(3, -5)]}
    >>> negative_cost_search(lambda n: grid.get(n, []), 0, 3)[:2]
    ([0, 1, 3], -2.0)
    """
    max_expansions = _check(successors, None, max_expansions)
    offset = v.number(offset, "offset")
    counter = itertools.count()
    g, parent = {start: 0.0}, {start: None}
    expanded = set()
    heap = [(0.0, next(counter), start)]
    stats = {"expanded": 0, "max_open": 1}
    while heap:
        gx, _, x = heapq.heappop(heap)
        if x in expanded or gx > g[x]:
            continue
        if x == goal:
            return _trace(parent, goal), float(gx), stats
        if stats["expanded"] >= max_expansions:
            break
        expanded.add(x)
        stats["expanded"] += 1
        for y, k in successors(x):
            if y in expanded:
                continue
            gy = gx + k - offset
            if gy < g.get(y, _INF):
                g[y], parent[y] = gy, x
                heapq.heappush(heap, (gy, next(counter), y))
        stats["max_open"] = max(stats["max_open"], len(heap))
    return None, _INF, stats


_MOVES = {"4": [(0, 1), (1, 0), (0, -1), (-1, 0)],
          "8": [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)],
          "east": [(-1, 1), (0, 1), (1, 1)]}


def least_max_cost_path(cost, start, goal, *, moves="8", return_stats=False):
    """Least maximum cost: the path whose worst node is as good as possible (a mountain pass).

    Ballard & Brown §4.4.3, "Least maximum cost" [Lester 1978], Fig. 4.14.

    Parameters
    ----------
    cost : (M, N) array_like
        Node costs (e.g. ``M - s``).
    start, goal : (2,) or (K, 2) array_like of int
        One start (goal) pixel, or several: the path may begin (end) at any of them.
    moves : {'8', '4', 'east'}
        Allowed steps; 'east' = (-1, +1), (0, +1), (+1, +1), a path across the columns.
    return_stats : bool
        Also return ``stats`` with the expansion order and the pushes (for Fig. 4.14a, with
        :func:`cvlib.graph_search.search_frontier`).

    Returns
    -------
    path : (K, 2) ndarray of int
    bottleneck : float
        The largest node cost on the path (minimised).
    total : float
        The sum of node costs on the path (minimised among paths with that bottleneck).

    Notes
    -----
    1. Dijkstra's algorithm with the priority ``(max so far, sum so far)``: g no longer builds
       up with depth, so a good path can be followed for a long way. The bottleneck equals the
       smallest tau for which start and goal are connected in ``{cost <= tau}``.
    2. Dijkstra on the summed cost over the pixels with ``cost <= bottleneck``: the cheapest of
       the paths with that bottleneck. Step 1 alone does not give it: its labels compare the
       running maximum first, so a prefix with a lower maximum beats a cheaper prefix that is
       still under the final bottleneck. ``stats`` describe step 1.

    Examples
    --------
    >>> c = np.array([[1, 9, 1], [1, 5, 1], [1, 1, 1]], float)
    >>> path, worst, total = least_max_cost_path(c, (0, 0), (0, 2))
    >>> path.tolist(), worst, total
    ([[0, 0], [1, 0], [2, 1], [1, 2], [0, 2]], 1.0, 5.0)
    """
    cost = v.as_float_array(cost, "cost", ndim=2)
    v.choice(moves, "moves", tuple(_MOVES))
    v.boolean(return_stats, "return_stats")
    starts = v.as_array(start, "start", ndim=(1, 2), dtype_kind="iu").reshape(-1, 2)
    goals = v.as_array(goal, "goal", ndim=(1, 2), dtype_kind="iu").reshape(-1, 2)
    M, N = cost.shape
    for name, pts in (("start", starts), ("goal", goals)):
        if np.any(pts < 0) or np.any(pts[:, 0] >= M) or np.any(pts[:, 1] >= N):
            raise ValueError(f"`{name}` must lie inside the cost array of shape {cost.shape}")
    goal_set = {tuple(int(x) for x in p) for p in goals}
    # Step 1: the bottleneck, by Dijkstra on the running maximum (the expansion order is the
    # frontier of Fig. 4.14a).
    found, order, pushed = _dijkstra(cost, starts, goal_set, moves, bottleneck=True)
    if found is None:
        raise ValueError("no path joins `start` and `goal` with these moves")
    worst = found[1][0]
    # Step 2: the cheapest path through the nodes no worse than the bottleneck.
    (x, (_, total), parent), _, _ = _dijkstra(np.where(cost <= worst, cost, _INF), starts,
                                              goal_set, moves, bottleneck=False)
    path = np.array(_trace(parent, x), dtype=int)
    out = (path, float(worst), float(total))
    stats = {"expanded_order": order, "expanded": len(order), "pushed": pushed}
    return out + (stats,) if return_stats else out


def _dijkstra(cost, starts, goal_set, moves, *, bottleneck):
    """Dijkstra over the pixel grid from several starts to the first goal reached.

    The label of a node is ``(max so far, sum so far)`` if `bottleneck`, else ``(0, sum)``;
    infinite costs are walls. Returns ``((goal, label, parent) or None, order, pushed)``.
    """
    M, N = cost.shape
    counter = itertools.count()
    best, parent, heap, pushed, done, order = {}, {}, [], [], set(), []

    def push(y, key, x):
        if key < best.get(y, (_INF, _INF)):
            best[y], parent[y] = key, x
            heapq.heappush(heap, (key, next(counter), y))
            pushed.append((y, len(order)))

    for p in starts:
        p = (int(p[0]), int(p[1]))
        if cost[p] < _INF:
            push(p, (cost[p] if bottleneck else 0.0, cost[p]), None)
    while heap:
        key, _, x = heapq.heappop(heap)
        if x in done or key > best[x]:
            continue
        done.add(x)
        order.append(x)
        if x in goal_set:
            return (x, key, parent), order, pushed
        for dr, dc in _MOVES[moves]:
            y = (x[0] + dr, x[1] + dc)
            if 0 <= y[0] < M and 0 <= y[1] < N and y not in done and cost[y] < _INF:
                push(y, (max(key[0], cost[y]) if bottleneck else 0.0, key[1] + cost[y]), x)
    return None, order, pushed


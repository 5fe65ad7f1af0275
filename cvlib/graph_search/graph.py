"""The gradient image as a directed graph, and the costs and heuristics of edge following.

Nodes are pixels (row, col). An arc x_i -> x_j exists when x_j is one of the three
8-neighbours in front of the contour direction ``psi = phi + pi/2`` at x_i (the brighter side on
the left), both pixels are strong enough, and their gradient directions differ by less than
pi/2 (§4.4, Fig. 4.10). Arc costs follow §4.4.1: edge strength ``M - s``, curvature, distance
from an approximate boundary, plus a small per-step cost ``eps`` that makes distance-to-goal
heuristics admissible.

Ballard & Brown §4.4, §4.4.1, Figs. 4.10-4.11.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..contours import MOORE_CW
from ..geometry import angdiff

__all__ = ["front_neighbors", "arc_allowed", "make_cost", "make_heuristic", "pixel_successors",
           "gradient_graph"]


def front_neighbors(psi, n=3):
    """The `n` 8-neighbour offsets (d_row, d_col) nearest to direction `psi`, nearest first.

    Ballard & Brown §4.4 (three neighbours "in front of the contour direction", Fig. 4.10) and
    §4.4.2 (Ramer's four in front, Fig. 4.11b).

    Parameters
    ----------
    psi : float
        Direction in radians, measured from +col toward +row (clockwise on screen).
    n : int
        How many: 3 gives the neighbours at k-1, k, k+1 where k is psi rounded to 45 degrees;
        other n take the n smallest angular differences, ties going to the visually
        counter-clockwise side (the smaller angle).

    Examples
    --------
    >>> front_neighbors(np.pi / 2).tolist()           # heading down the screen
    [[1, 0], [1, 1], [1, -1]]
    >>> front_neighbors(np.pi / 2, n=4).tolist()      # the fourth is the east neighbour
    [[1, 0], [1, 1], [1, -1], [0, 1]]
    """
    psi = v.number(psi, "psi")
    n = v.integer(n, "n", min=1, max=8)
    angles = np.arange(8) * np.pi / 4
    if n == 3:
        k = int(np.round(psi / (np.pi / 4))) % 8
        return MOORE_CW[[k, (k - 1) % 8, (k + 1) % 8]]
    d = angdiff(angles, psi)
    order = np.lexsort((d, np.round(np.abs(d), 9)))     # |difference|, then ccw (negative) first
    return MOORE_CW[order[:n]]


def arc_allowed(s, phi, i, j, T, angle_tol=np.pi / 2):
    """Whether the arc x_i -> x_j of Fig. 4.10 exists (j must be in front of i).

    Ballard & Brown §4.4, Fig. 4.10. Conditions: x_j is one of the 3 front neighbours of x_i,
    ``s(x_i) > T``, ``s(x_j) > T`` and ``|angdiff(phi_i, phi_j)| < angle_tol``.

    Examples
    --------
    >>> s, phi = np.ones((3, 3)), np.zeros((3, 3))    # phi = 0: psi = pi/2, arcs go down
    >>> arc_allowed(s, phi, (1, 1), (2, 1), 0.5), arc_allowed(s, phi, (1, 1), (0, 1), 0.5)
    (True, False)
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    inside = lambda x, n: v.integer(x, n, min=0)
    i = v.pair(i, "i", kind=inside)
    j = v.pair(j, "j", kind=inside)
    for name, p in (("i", i), ("j", j)):
        if p[0] >= s.shape[0] or p[1] >= s.shape[1]:
            raise ValueError(f"`{name}` must be a pixel of the image of shape {s.shape}, got {p}")
    T = v.number(T, "T")
    di, dj = (j[0] - i[0], j[1] - i[1])
    front = {tuple(int(x) for x in d) for d in front_neighbors(phi[i] + np.pi / 2)}
    return bool((di, dj) in front and s[i] > T and s[j] > T
                and abs(angdiff(phi[i], phi[j])) < angle_tol)


def make_cost(s, phi, *, c_s=1.0, c_k=0.0, c_d=0.0, approx=None, eps=1e-3, kappa="abs"):
    """The arc cost of §4.4.1: ``c_s (M - s_j) + c_k kappa(|dphi|) + c_d dist(x_j, B) + eps``.

    Ballard & Brown §4.4.1 (edge strength, curvature, proximity to an approximation): the arc
    costs k of Algorithm 4.4.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Gradient magnitude and direction.
    c_s, c_k, c_d : float
        Weights (>= 0) of edge strength, curvature and distance from the approximation.
    approx : (M, N) array_like of bool, optional
        The approximate boundary B (needed when ``c_d > 0``).
    eps : float
        A per-step cost (>= 0). Without it the strongest pixels cost nothing, and no positive
        distance-to-goal heuristic is admissible.
    kappa : {'abs', 'square'}
        The monotone function of ``|angdiff(phi_i, phi_j)|`` in [0, pi].

    Returns
    -------
    cost : callable
        ``cost(i, j) -> float`` for pixels ``i = (r, c)``, ``j = (r', c')``.

    Examples
    --------
    >>> s = np.array([[0.0, 2.0]]); phi = np.array([[0.0, np.pi]])
    >>> k = make_cost(s, phi, c_k=1.0, eps=0.0)
    >>> round(k((0, 0), (0, 1)), 12), round(k((0, 1), (0, 0)), 12)     # M - s_j + |dphi|
    (3.14159265359, 5.14159265359)
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    c_s = v.positive(c_s, "c_s", strict=False)
    c_k = v.positive(c_k, "c_k", strict=False)
    c_d = v.positive(c_d, "c_d", strict=False)
    eps = v.positive(eps, "eps", strict=False)
    v.choice(kappa, "kappa", ("abs", "square"))
    M = float(s.max())
    dist = None
    if c_d > 0:
        if approx is None:
            raise ValueError("`approx` (the approximate boundary) is needed when `c_d` > 0")
        B = v.as_array(approx, "approx", ndim=2, dtype_kind="bui") != 0
        v.same_shape(("s", s), ("approx", B))
        dist = ndi.distance_transform_edt(~B)
    power = 1 if kappa == "abs" else 2

    def cost(i, j):
        k = eps + c_s * (M - s[j])
        if c_k:
            k += c_k * abs(float(angdiff(phi[i], phi[j]))) ** power
        if dist is not None:
            k += c_d * dist[j]
        return float(k)

    return cost


def make_heuristic(goal, kind="chebyshev", scale=None):
    """The distance-to-goal estimate h(x) = scale * d(x, goal) of §4.4.1, item 4.

    Ballard & Brown §4.4.1 and Algorithm 4.4 (the h in f = g + h).

    Parameters
    ----------
    goal : (2,) array_like
        The goal pixel (row, col).
    kind : {'chebyshev', 'euclid', 'manhattan', 'zero'}
        The distance. With 8-neighbour steps each costing at least ``eps``,
        ``eps * chebyshev`` is admissible and consistent.
    scale : float, optional
        Multiplier (default 1). Larger values search faster but can be inadmissible.

    Returns
    -------
    h : callable
        ``h(node) -> float``.

    Examples
    --------
    >>> h = make_heuristic((0, 0), "chebyshev", scale=0.5)
    >>> h((3, -4))
    2.0
    """
    g = v.pair(goal, "goal")
    v.choice(kind, "kind", ("chebyshev", "euclid", "manhattan", "zero"))
    scale = 1.0 if scale is None else v.positive(scale, "scale", strict=False)

    def h(node):
        dr, dc = abs(node[0] - g[0]), abs(node[1] - g[1])
        if kind == "chebyshev":
            d = max(dr, dc)
        elif kind == "euclid":
            d = float(np.hypot(dr, dc))
        elif kind == "manhattan":
            d = dr + dc
        else:
            d = 0.0
        return float(scale * d)

    return h


def pixel_successors(s, phi, T=0.0, *, cost=None, angle_tol=np.pi / 2, bridge=False,
                     gap_cost=1.0, directed=True):
    """The successor function of the gradient graph: ``succ(node) -> [(node', arc cost), ...]``.

    Ballard & Brown §4.4, Fig. 4.10 (arcs), Fig. 4.11a (bridging gaps).

    Parameters
    ----------
    s, phi : (M, N) array_like
        Gradient magnitude and direction.
    T : float
        Both ends of an arc must have ``s > T``.
    cost : callable, optional
        ``cost(i, j)``; default :func:`make_cost` with its defaults (``M - s_j + 0.001``).
    angle_tol : float
        ``|angdiff(phi_i, phi_j)|`` must be below it.
    bridge : bool
        Also allow arcs into and out of pixels with ``s <= T`` (at ``gap_cost`` extra each),
        keeping the direction of the nearest strong pixel: an edge with a direction where
        there is no grey-level change, in the spirit of Martelli's grid edges (Fig. 4.11a).
        (The book gives no construction; this one is our interpretation.)
    gap_cost : float
        Extra cost of a step into a weak pixel.
    directed : bool
        ``False`` drops the "in front of psi" rule (all 8 neighbours, either sense).

    Returns
    -------
    succ : callable

    Notes
    -----
    **Book issues:** the scan prints the strength conditions as "g(x_j) > T, g(x_j) > T"; they
    are ``s(x_i) > T`` and ``s(x_j) > T`` (g is the path cost later in the section). The
    orientation test "|[phi_i - phi_j] mod 2 pi| < pi/2" needs the difference re-centred to
    [-pi, pi) (``cvlib.geometry.angdiff``), or nearly equal angles across the +-pi cut fail.

    Examples
    --------
    >>> s, phi = np.ones((3, 3)), np.zeros((3, 3))
    >>> sorted(n for n, _ in pixel_successors(s, phi, 0.5)((1, 1)))
    [(2, 0), (2, 1), (2, 2)]
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    T = v.number(T, "T")
    angle_tol = v.in_range(angle_tol, "angle_tol", 0, np.pi)
    v.boolean(bridge, "bridge")
    v.boolean(directed, "directed")
    gap_cost = v.positive(gap_cost, "gap_cost", strict=False)
    if cost is None:
        cost = make_cost(s, phi)
    elif not callable(cost):
        raise TypeError(f"`cost` must be callable cost(i, j), got {v.describe(cost)}")
    strong = s > T
    M, N = s.shape
    direction = phi
    if bridge and strong.any() and not strong.all():
        # weak pixels take the direction of the nearest strong pixel
        _, (ri, ci) = ndi.distance_transform_edt(~strong, return_indices=True)
        direction = phi[ri, ci]
    front = [front_neighbors(a + np.pi / 2) for a in np.arange(8) * np.pi / 4]
    all8 = MOORE_CW

    def succ(node):
        r, c = node
        if not (strong[r, c] or bridge):
            return []
        if directed:
            k = int(np.round((direction[r, c] + np.pi / 2) / (np.pi / 4))) % 8
            offs = front[(k - 2) % 8]
        else:
            offs = all8
        out = []
        for dr, dc in offs:
            q = (r + int(dr), c + int(dc))
            if not (0 <= q[0] < M and 0 <= q[1] < N):
                continue
            if strong[q] and strong[r, c]:
                if abs(angdiff(phi[r, c], phi[q])) < angle_tol:
                    out.append((q, cost(node, q)))
            elif bridge:
                out.append((q, cost(node, q) + (gap_cost if not strong[q] else 0.0)))
        return out

    return succ


def gradient_graph(s, phi, T=0.0, *, cost=None, angle_tol=np.pi / 2, bridge=False, gap_cost=1.0):
    """The gradient image as a ``networkx.DiGraph`` (Fig. 4.10b): pixels, arcs and arc costs.

    Ballard & Brown §4.4, Fig. 4.10.

    Parameters
    ----------
    s, phi, T, cost, angle_tol, bridge, gap_cost
        As in :func:`pixel_successors`.

    Returns
    -------
    networkx.DiGraph
        Nodes (r, c) with attributes ``s`` and ``phi``; arcs with attribute ``weight``.

    Examples
    --------
    >>> G = gradient_graph(np.ones((3, 3)), np.zeros((3, 3)), 0.5)
    >>> G.number_of_nodes(), G.number_of_edges()
    (9, 14)
    """
    import networkx as nx
    succ = pixel_successors(s, phi, T, cost=cost, angle_tol=angle_tol, bridge=bridge,
                            gap_cost=gap_cost)
    s = np.asarray(s, dtype=float)
    phi = np.asarray(phi, dtype=float)
    G = nx.DiGraph()
    for r in range(s.shape[0]):
        for c in range(s.shape[1]):
            G.add_node((r, c), s=float(s[r, c]), phi=float(phi[r, c]))
    for node in list(G.nodes):
        for q, k in succ(node):
            G.add_edge(node, q, weight=k)
    return G

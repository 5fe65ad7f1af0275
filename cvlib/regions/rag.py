"""The region adjacency graph, its dual, and merging that keeps both consistent (§5.4.3).

The region adjacency graph (RAG, Fig. 5.8b) has a node per region, plus an artificial region
``OUT`` (-1) surrounding the image, and an arc between regions that share a boundary. Its dual
(Fig. 5.8c) is the boundary map itself: a node per *junction* (a lattice vertex where three or
more boundary cracks meet; with the surrounding region, also where a boundary meets the image
border) and an arc per *boundary segment* (a maximal chain of cracks between junctions). A
closed boundary with no junction (a region inside another) becomes a dummy node with a loop.
Algorithm 5.5 merges two regions and updates both graphs (:class:`RegionGraphs`).

Lattice vertices are (row, col) pairs, 0 <= i <= M, 0 <= j <= N; a crack is the pair of its
end vertices, sorted (the conventions of :mod:`cvlib.regions.melting`). Graphs are ``networkx`` objects.
"""
from __future__ import annotations

from collections import Counter

import networkx as nx
import numpy as np

from .. import _validate as v
from .cracks import common_boundaries

__all__ = ["OUT", "region_adjacency_graph", "boundary_cracks", "dual_graph",
           "junction_degrees", "RegionGraphs"]

#: Label of the artificial region that surrounds the image.
OUT = -1


def _labels(labels, ndim=2):
    return v.as_array(labels, "labels", ndim=ndim, dtype_kind="iu").astype(np.int64)


def _outside(outside, lab):
    if outside is None:
        return None
    outside = v.integer(outside, "outside")
    if np.any(lab == outside):
        raise ValueError(f"`outside` must not be a label of the image, got {outside}")
    return outside


def region_adjacency_graph(labels, *, outside: int | None = OUT, multigraph: bool = False,
                           f=None, T1: float | None = None):
    """The region adjacency graph of a label image, with the surrounding region.

    Ballard & Brown §5.4.3, Fig. 5.8 (b).

    Parameters
    ----------
    labels : (M, N) or (P, M, N) integer array
        A partition; volumes give the face-adjacency graph of Exercise 5.7.
    outside : int or None
        Label of the surrounding region (None: no such node).
    multigraph : bool
        One edge per separate boundary segment (the book's "an arc crossing each separate
        boundary segment"; 2-D only), each with its ``length`` and ``cracks``.
    f, T1 : array and float, optional
        With both, each edge also gets ``weak``: its cracks with |f(x_i) - f(x_j)| < T1
        (border cracks are never weak).

    Returns
    -------
    networkx.Graph or networkx.MultiGraph
        Nodes: labels, with ``area`` (pixels) and ``centroid`` (row, col) (the surrounding
        region has neither). Edges: ``length`` (shared cracks, or voxel faces) and, for a
        simple graph, ``segments`` (2-D: the number of boundary segments).

    Examples
    --------
    >>> g = region_adjacency_graph([[1, 1, 2], [3, 3, 2]])
    >>> sorted(g.edges(data="length"))
    [(1, -1, 3), (1, 2, 1), (1, 3, 2), (2, -1, 4), (2, 3, 1), (3, -1, 3)]
    """
    lab = _labels(labels, ndim=(2, 3))
    outside = _outside(outside, lab)
    v.boolean(multigraph, "multigraph")
    if multigraph and lab.ndim != 2:
        raise ValueError("`multigraph` needs 2-D `labels` (segments are boundary curves)")
    g = nx.MultiGraph() if multigraph else nx.Graph()
    values, counts = np.unique(lab, return_counts=True)
    coords = np.indices(lab.shape).reshape(lab.ndim, -1)
    for k, n in zip(values, counts):
        g.add_node(int(k), area=int(n), centroid=tuple(
            float(x) for x in coords[:, lab.ravel() == k].mean(1)))
    if outside is not None:
        g.add_node(outside)
    weak = _weak_cracks(lab, f, T1) if f is not None and T1 is not None else None
    if lab.ndim == 2:
        segments = Counter()
        sentinel = int(lab.min()) - 1 if outside is None else outside
        for _, _, d in dual_graph(lab, outside=sentinel).edges(data=True):
            a, b = d["regions"]
            if outside is None and sentinel in (a, b):
                continue
            segments[(a, b)] += 1
            if multigraph:
                extra = {} if weak is None else {"weak": sum(c in weak for c in d["cracks"])}
                g.add_edge(a, b, length=len(d["cracks"]), cracks=d["cracks"], **extra)
        if multigraph:
            return g
    for (i, j), n in common_boundaries(lab, outside=outside).items():
        attrs = {"length": n}
        if lab.ndim == 2:
            attrs["segments"] = segments[(i, j)]
        if weak is not None:
            attrs["weak"] = weak.get((i, j), 0)
        g.add_edge(i, j, **attrs)
    return g


def _weak_cracks(lab, f, T1):
    """Weak cracks: a set of sorted vertex pairs (2-D) plus their count per region pair."""
    f = v.as_image(f, "f", ndim=lab.ndim)
    v.same_shape(("f", f), ("labels", lab))
    T1 = v.positive(T1, "T1")
    if lab.ndim != 2:
        raise ValueError("`f` and `T1` are supported for 2-D `labels` only")
    weak: dict = {}
    r, c = np.nonzero((lab[:, :-1] != lab[:, 1:]) & (np.abs(f[:, :-1] - f[:, 1:]) < T1))
    cracks = [((a, b + 1), (a + 1, b + 1)) for a, b in zip(r, c)]
    pairs = list(zip(lab[r, c], lab[r, c + 1]))
    r, c = np.nonzero((lab[:-1] != lab[1:]) & (np.abs(f[:-1] - f[1:]) < T1))
    cracks += [((a + 1, b), (a + 1, b + 1)) for a, b in zip(r, c)]
    pairs += list(zip(lab[r, c], lab[r + 1, c]))
    for crack, (i, j) in zip(cracks, pairs):
        key = (int(min(i, j)), int(max(i, j)))
        weak[key] = weak.get(key, 0) + 1
        weak[tuple((int(a), int(b)) for a, b in crack)] = True
    return weak


def boundary_cracks(labels, *, outside: int = OUT) -> dict:
    """Every boundary crack (image border included) and the two regions it separates.

    Ballard & Brown §5.4.3 (the boundary map of Fig. 5.8 (c)).

    Returns
    -------
    dict
        ``{((i0, j0), (i1, j1)): (a, b)}``: the crack's end vertices (sorted) and the labels on
        its two sides (a < b), `outside` beyond the image border.

    Examples
    --------
    >>> boundary_cracks([[1, 2]])[((0, 1), (1, 1))]
    (1, 2)
    """
    lab = _labels(labels)
    outside = _outside(outside, lab)
    p = np.pad(lab, 1, constant_values=outside)
    out = {}
    r, c = np.nonzero(p[:, :-1] != p[:, 1:])            # vertical cracks, padded (r, c) left
    for a, b, x, y in zip(r - 1, c, p[r, c], p[r, c + 1]):
        out[((int(a), int(b)), (int(a) + 1, int(b)))] = (int(min(x, y)), int(max(x, y)))
    r, c = np.nonzero(p[:-1] != p[1:])                  # horizontal cracks, padded (r, c) above
    for a, b, x, y in zip(r, c - 1, p[r, c], p[r + 1, c]):
        out[((int(a), int(b)), (int(a), int(b) + 1))] = (int(min(x, y)), int(max(x, y)))
    return {k: val for k, val in sorted(out.items()) if val != (outside, outside)}


def _incidence(cracks) -> dict:
    at: dict = {}
    for crack in cracks:
        for vertex in crack:
            at.setdefault(vertex, []).append(crack)
    return at


def _trace(start, crack, at, junction):
    """Follow cracks from `start` along `crack` until a junction (or back to `start`)."""
    chain, here = [crack], crack[1] if crack[0] == start else crack[0]
    while not junction(here) and here != start:
        nxt = [c for c in at[here] if c != chain[-1]][0]
        chain.append(nxt)
        here = nxt[1] if nxt[0] == here else nxt[0]
    return chain, here


def dual_graph(labels, *, outside: int = OUT):
    """The dual of the region adjacency graph: junctions and boundary segments.

    Ballard & Brown §5.4.3, Fig. 5.8 (c).

    Parameters
    ----------
    labels : (M, N) integer array
    outside : int
        Label of the surrounding region.

    Returns
    -------
    networkx.MultiGraph
        Nodes: lattice vertices (i, j) with ``pos`` (the vertex) and ``dummy`` (True for the
        node of a closed boundary without junctions, placed at the loop's smallest vertex).
        Edges: one per boundary segment, with ``regions`` (a, b), a < b, the two labels it
        separates, and ``cracks``, its cracks in order along the chain.

    Notes
    -----
    The book builds the dual by "placing nodes in each separate region" of the adjacency
    graph: those regions are the *faces* of the planar RAG, which are the junctions. A junction
    of four regions (four boundary cracks at one vertex) is possible on a square grid. The text
    says "in Fig. 5.8b each arc ..." where the dual, Fig. 5.8c, is meant.

    Examples
    --------
    >>> d = dual_graph([[1, 2]])
    >>> sorted(d.nodes), sorted(r for _, _, r in d.edges(data="regions"))
    ([(0, 1), (1, 1)], [(-1, 1), (-1, 2), (1, 2)])
    """
    cracks = boundary_cracks(labels, outside=outside)
    at = _incidence(cracks)
    junctions = sorted(x for x, cs in at.items() if len(cs) >= 3)
    jset = set(junctions)
    d = nx.MultiGraph(outside=outside)
    used = set()
    for node in junctions:
        d.add_node(node, pos=node, dummy=False)
    for node in junctions:
        for crack in sorted(at[node]):
            if crack in used:
                continue
            chain, end = _trace(node, crack, at, jset.__contains__)
            used.update(chain)
            d.add_edge(node, end, regions=cracks[crack], cracks=tuple(chain))
    for crack in sorted(cracks):                      # closed loops without a junction
        if crack in used:
            continue
        start = crack[0]                              # sorted: the loop's smallest vertex
        chain, _ = _trace(start, sorted(at[start])[0], at, lambda x: False)
        used.update(chain)
        d.add_node(start, pos=start, dummy=True)
        d.add_edge(start, start, regions=cracks[crack], cracks=tuple(chain))
    return d


def junction_degrees(labels, *, interior_only: bool = True) -> Counter:
    """How many lattice vertices are junctions of 3 and of 4 boundary cracks.

    Ballard & Brown §5.4.3, Exercise 5.5 (why junctions tend to be trihedral).

    Parameters
    ----------
    labels : (M, N) integer array
    interior_only : bool
        Count only vertices strictly inside the image (otherwise the border, with the
        surrounding region, counts too).

    Returns
    -------
    collections.Counter
        ``{3: n3, 4: n4}`` (keys present only when nonzero).

    Examples
    --------
    >>> junction_degrees([[1, 2], [3, 4]]), junction_degrees([[1, 2], [3, 3]])
    (Counter({4: 1}), Counter({3: 1}))
    """
    lab = _labels(labels)
    v.boolean(interior_only, "interior_only")
    h, w = lab.shape
    degree = Counter()
    for crack in boundary_cracks(lab, outside=OUT):
        for i, j in crack:
            if not interior_only or (0 < i < h and 0 < j < w):
                degree[(i, j)] += 1
    return Counter(n for n in degree.values() if n >= 3)


class RegionGraphs:
    """A partition held as its region adjacency graph and its dual, merged by Algorithm 5.5.

    Ballard & Brown §5.4.3, Algorithm 5.5, Fig. 5.9.

    Parameters
    ----------
    labels : (M, N) integer array
    f, T1 : optional
        Passed to :func:`region_adjacency_graph` (weak-crack counts on the RAG's edges).

    Attributes
    ----------
    rag : networkx.Graph
        As :func:`region_adjacency_graph` (with the surrounding region :data:`OUT`).
    dual : networkx.MultiGraph
        As :func:`dual_graph`.
    log : list of dict
        Per merge: the ``deleted`` segments, the ``removed`` junctions and the ``joined``
        segments (for drawing Fig. 5.9).

    Notes
    -----
    ``merge(i, j)`` (j joins i):

    Phase 1, the RAG: connect i to every neighbour of j that is not yet its neighbour, adding
    the boundary lengths of edges that coincide; delete j (``networkx.contracted_nodes`` with
    the attributes merged).

    Phase 2, the dual:

    1. delete the segments between i and j;
    2. for each junction at an end of a deleted segment: degree 0, delete it; degree 2 with two
       different segments, delete it and join the two segments into one (both now separate i
       from the same k); degree 2 through one segment (a closed loop with no junction left),
       keep a dummy node at the loop's smallest vertex; degree >= 3, keep it. Degree 1 cannot
       occur;
    3. relabel j as i on every remaining segment.

    The book's step 2(a), "degree less than or equal to 2", lumps together the degree-0 and
    degree-2 cases, which need different treatment, and it omits step 3 for segments of j that
    do not touch a deleted junction.

    Examples
    --------
    >>> g = RegionGraphs([[1, 2, 3]])
    >>> g.merge(1, 2)
    >>> sorted(g.rag.edges), g.dual.number_of_edges()
    ([(1, -1), (1, 3), (3, -1)], 3)
    """

    def __init__(self, labels, *, f=None, T1=None):
        self._labels = _labels(labels).copy()
        self.rag = region_adjacency_graph(self._labels, f=f, T1=T1)
        self.dual = dual_graph(self._labels)
        self.log: list = []

    def labels(self) -> np.ndarray:
        """The current label image."""
        return self._labels.copy()

    def merge(self, i: int, j: int) -> None:
        """Merge region j into region i (they must be adjacent regions of the image)."""
        for name, k in (("i", i), ("j", j)):
            if k not in self.rag or k == OUT:
                raise ValueError(f"`{name}` must be a region label, got {k!r}")
        if not self.rag.has_edge(i, j):
            raise ValueError(f"`i` and `j` must be adjacent regions, got {i} and {j}")
        self._merge_rag(i, j)
        self._merge_dual(i, j)
        self._labels[self._labels == j] = i
        for k in self.rag[i]:                   # segment counts after joins in the dual
            self.rag[i][k]["segments"] = self.dual_segments(i, k)

    def dual_segments(self, a: int, b: int) -> int:
        """The number of boundary segments between regions a and b."""
        key = (min(a, b), max(a, b))
        return sum(1 for _, _, r in self.dual.edges(data="regions") if r == key)

    def _merge_rag(self, i, j):
        g = self.rag
        ni, nj = g.nodes[i], g.nodes[j]
        area = ni["area"] + nj["area"]
        ni["centroid"] = tuple((ni["area"] * a + nj["area"] * b) / area
                               for a, b in zip(ni["centroid"], nj["centroid"]))
        ni["area"] = area
        for k, attrs in list(g[j].items()):         # Phase 1, step 1
            if k == i:
                continue
            if g.has_edge(i, k):
                for key in ("length", "weak"):
                    if key in attrs:
                        g[i][k][key] += attrs[key]
            else:
                g.add_edge(i, k, **attrs)
        g.remove_node(j)                            # Phase 1, step 2

    def _merge_dual(self, i, j):
        d, pair = self.dual, (min(i, j), max(i, j))
        deleted = [(a, b, k) for a, b, k, r in d.edges(keys=True, data="regions") if r == pair]
        entry = {"deleted": [d.edges[e]["cracks"] for e in deleted], "removed": [], "joined": []}
        ends = sorted({x for a, b, _ in deleted for x in (a, b)})
        d.remove_edges_from(deleted)                # Phase 2, step 1
        relabel = lambda r: tuple(sorted(i if x == j else x for x in r))
        for node in ends:                           # Phase 2, step 2
            if node not in d:
                continue
            degree = d.degree(node)
            if degree == 0:
                d.remove_node(node)
                entry["removed"].append(node)
            elif degree == 1:
                raise RuntimeError(f"junction {node} was left with degree 1")
            elif degree == 2:
                self._join_at(node, entry)
        for a, b, k, r in list(d.edges(keys=True, data="regions")):   # Phase 2, step 3
            if j in r:
                d.edges[a, b, k]["regions"] = relabel(r)
        self.log.append(entry)

    def _join_at(self, node, entry):
        """Remove a degree-2 junction by joining its two segments (or make a loop's dummy)."""
        d = self.dual
        (_, o1, k1, e1), *rest = d.edges(node, keys=True, data=True)
        if not rest:                                # one segment leaves and returns: a loop
            cracks = e1["cracks"]
            start = min(x for crack in cracks for x in crack)
            touch = [k for k, crack in enumerate(cracks) if start in crack]
            if len(touch) == 2 and touch[1] == touch[0] + 1:
                cracks = cracks[touch[1]:] + cracks[:touch[1]]
            d.remove_node(node)
            entry["removed"].append(node)
            d.add_node(start, pos=start, dummy=True)
            d.add_edge(start, start, regions=e1["regions"], cracks=cracks)
            return
        (_, o2, k2, e2), = rest
        first = e1["cracks"] if node in e1["cracks"][-1] else e1["cracks"][::-1]
        second = e2["cracks"] if node in e2["cracks"][0] else e2["cracks"][::-1]
        d.remove_node(node)
        entry["removed"].append(node)
        d.add_edge(o1, o2, regions=e1["regions"], cracks=first + second)
        entry["joined"].append(first + second)
        if o1 == o2 and d.degree(o1) == 2:          # the joined segment is a bare loop
            self._join_at(o1, entry)

"""Figures for the region adjacency graph and its dual (§5.4.3, Figs. 5.8-5.9)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from . import PANEL, image, subplots
from .regions import label_colours, label_numbers

__all__ = ["partition", "rag", "arc_routes", "dual", "figure_5_8", "merge_before_after"]


def _margin(shape):
    return 0.07 * max(shape)                           # the OUT frame's distance from the image


def _visible(a, b, allowed, step=0.05):
    """Whether the straight segment a-b ((row, col) points) stays on pixels where the boolean
    image `allowed` is True (points beyond the image count as allowed: the OUT frame)."""
    h, w = allowed.shape
    t = np.linspace(0, 1, int(np.hypot(*(b - a)) / step) + 2)[:, None]
    rc = np.rint(a + t * (b - a)).astype(int)
    inside = (rc[:, 0] >= 0) & (rc[:, 0] < h) & (rc[:, 1] >= 0) & (rc[:, 1] < w)
    return bool(allowed[rc[inside, 0], rc[inside, 1]].all())


def _taut(path, allowed):
    """Straighten a pixel path (K, 2) (row, col) into few segments that stay on the pixels
    where `allowed` is True: Douglas-Peucker, splitting a chord at the path's farthest point
    until every chord kept is visible."""
    path = np.asarray(path, dtype=float)
    keep, stack = {0, len(path) - 1}, [(0, len(path) - 1)]
    while stack:
        i, j = stack.pop()
        if j - i < 2 or _visible(path[i], path[j], allowed):
            continue
        chord, rel = path[j] - path[i], path[i + 1:j] - path[i]
        off = np.abs(chord[0] * rel[:, 1] - chord[1] * rel[:, 0])
        k = i + 1 + int(np.argmax(off)) if np.any(chord) else (i + j) // 2
        keep.add(k)
        stack += [(i, k), (k, j)]
    return path[sorted(keep)]


def _depths(lab) -> dict:
    """Per region k: its distance-to-boundary map over its bounding box (image border
    included as boundary) and the box's corner, ``{k: (depth, (r0, c0))}``."""
    from scipy import ndimage as ndi
    out = {}
    for k, box in enumerate(ndi.find_objects(lab + 1)):      # label k is object k + 1
        if box is None:
            continue
        (r0, r1), (c0, c1) = [(max(b.start - 1, 0), b.stop + 1) for b in box]
        depth = ndi.distance_transform_edt(np.pad(lab[r0:r1, c0:c1] == k, 1))[1:-1, 1:-1]
        out[k] = (depth, (r0, c0))
    return out


def _anchors(labels, depths=None) -> dict:
    """A point (x, y) inside each region: its pixel farthest from the region's boundary (the
    first in raster order); for non-convex regions the centroid can lie outside."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    out = {}
    for k, (depth, (r0, c0)) in (_depths(lab) if depths is None else depths).items():
        r, c = np.unravel_index(np.argmax(depth), depth.shape)
        out[k] = (float(c + c0), float(r + r0))
    return out


def _neighbour_pairs(lab):
    """Every 4-adjacent pixel pair with two labels: positions (P, 2), (P, 2) and labels."""
    here, there = [], []
    for step in ((1, 0), (0, 1)):                      # the pixel below, the pixel to the right
        h, w = lab.shape[0] - step[0], lab.shape[1] - step[1]
        first = np.argwhere(lab[:h, :w] != lab[step[0]:, step[1]:])
        here.append(first)
        there.append(first + step)
    here, there = np.vstack(here), np.vstack(there)
    return here, there, lab[tuple(here.T)], lab[tuple(there.T)]


def arc_routes(labels, graph, *, outside=-1) -> dict:
    """The polyline along which :func:`rag` draws each arc, as ``{(a, b): (K, 2) (x, y)}``.

    An arc between regions a and b runs from a point inside a (its pixel farthest from its
    boundary) along a shortest path inside a to their common boundary, where the two paths
    are shortest together, and on inside b to b's point; then it is pulled straight as far
    as it can without leaving a and b. An arc to `outside` (OUT) runs inside its region to
    the image border and straight out to the frame around the image. So every arc lies in
    its own two regions: none passes over a third, and the drawing is planar like the graph.
    The shortest paths cost more near a region's boundary, so arcs keep to the middle.
    """
    from skimage.graph import MCP_Geometric
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    _graph(graph, "graph")
    h, w = lab.shape
    m = _margin(lab.shape)
    depths = _depths(lab)
    anchors = _anchors(lab, depths)
    paths = {}
    for k in graph.nodes:
        if k == outside:
            continue
        depth, corner = depths[k]
        mcp = MCP_Geometric(np.where(depth > 0, 1 + 3 / np.maximum(depth, 1), np.inf))
        x, y = anchors[k]
        dist = np.full(lab.shape, np.inf)
        dist[corner[0]:corner[0] + depth.shape[0], corner[1]:corner[1] + depth.shape[1]] = \
            mcp.find_costs([(int(y) - corner[0], int(x) - corner[1])])[0]
        paths[k] = (mcp, dist, np.array(corner))
    here, there, l_here, l_there = _neighbour_pairs(lab)
    on_border = np.zeros(lab.shape, bool)
    on_border[[0, -1], :] = on_border[:, [0, -1]] = True
    routes = {}
    for a, b in graph.edges:
        if outside in (a, b):
            node = b if a == outside else a
            mcp, dist, corner = paths[node]
            rr, cc = np.nonzero((lab == node) & on_border)
            k = int(np.argmin(dist[rr, cc]))
            path = np.array(mcp.traceback((rr[k] - corner[0], cc[k] - corner[1]))) + corner
            by, bx = path[-1]
            sides = {(by, -0.5 - m): bx, (by, w - 0.5 + m): w - 1 - bx,
                     (-0.5 - m, bx): by, (h - 0.5 + m, bx): h - 1 - by}
            end = np.array(min(sides, key=sides.get), dtype=float)
            route = np.vstack([_taut(path, lab == node), end])
        else:
            forward, backward = (l_here == a) & (l_there == b), (l_here == b) & (l_there == a)
            pa = np.vstack([here[forward], there[backward]])        # pixel pairs (in a, in b)
            pb = np.vstack([there[forward], here[backward]])
            k = int(np.argmin(paths[a][1][tuple(pa.T)] + paths[b][1][tuple(pb.T)]))
            ends = []
            for node, p in ((a, pa[k]), (b, pb[k])):
                mcp, _, corner = paths[node]
                ends.append(np.array(mcp.traceback(tuple(p - corner))) + corner)
            route = _taut(np.vstack([ends[0], ends[1][::-1]]), (lab == a) | (lab == b))
        routes[(a, b)] = route[:, ::-1]
    return routes


def _graph(g, name):
    import networkx as nx
    if not isinstance(g, nx.Graph):
        raise TypeError(f"`{name}` must be a networkx graph, got {v.describe(g)}")


def _tints(lab, background):
    """Each region's colour; the `background` region (a label, or None) in light grey."""
    colours = label_colours(lab, background=None, seed=1)
    if background is not None:
        colours[lab == background] = 0.8
    return colours


def partition(labels, ax=None, *, title="(a) partition", background=None):
    """Fig. 5.8 (a): the regions in colour, each numbered at a point inside it (the
    `background` region, a label, in light grey)."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    fig = image(_tints(lab, background), ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    for k, (x, y) in _anchors(lab).items():
        ax.text(x, y, str(k), ha="center", va="center", fontsize=11, weight="bold")
    return fig


def rag(labels, graph, ax=None, *, title="(b) region adjacency graph", highlight=None,
        outside=-1, background=None):
    """Fig. 5.8 (b): the RAG drawn over the partition: a node inside each region, the
    surrounding region OUT as a frame around the image, an arc per adjacent pair (width ~
    boundary length) drawn inside its two regions only (:func:`arc_routes`), so that no arc
    passes over a third region. The `background` region (a label) is tinted light grey."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    _graph(graph, "graph")
    anchors = _anchors(lab)
    fig = image(_tints(lab, background) * 0.5 + 0.5, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    longest = max((d.get("length", 1) for _, _, d in graph.edges(data=True)), default=1)
    routes = arc_routes(lab, graph, outside=outside)
    for a, b, d in graph.edges(data=True):
        hot = highlight is not None and {a, b} == set(highlight)
        style = dict(color="red" if hot else "black", alpha=0.8, zorder=2,
                     linewidth=0.8 + 2.5 * d.get("length", 1) / longest,
                     linestyle="--" if outside in (a, b) else "-")
        route = routes[(a, b)]
        ax.plot(route[:, 0], route[:, 1], **style)
    h, w = lab.shape
    m = _margin(lab.shape)
    if outside in graph:
        from matplotlib.patches import Rectangle
        ax.add_patch(Rectangle((-0.5 - m, -0.5 - m), w + 2 * m, h + 2 * m, fill=False,
                               linestyle="--", edgecolor="0.35", linewidth=1.2, zorder=1))
        ax.text(-0.5 - m, -0.5 - 1.3 * m, "OUT (the frame around the image)", fontsize=8,
                ha="left", va="bottom", color="0.25")
    for n in graph.nodes:
        if n == outside:
            continue
        x, y = anchors[n]
        ax.plot(x, y, "o", markersize=16, color="white", markeredgecolor="black", zorder=3)
        ax.text(x, y, str(n), ha="center", va="center", fontsize=9, zorder=4)
    ax.set_xlim(-0.5 - 1.5 * m, w - 0.5 + 1.5 * m)
    ax.set_ylim(h - 0.5 + 1.5 * m, -0.5 - 2.5 * m)
    return fig


_SEGMENT_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown",
                    "tab:pink", "tab:gray", "tab:olive", "tab:cyan")


def _chain_xy(cracks):
    """The vertices of a chain of cracks, in order, as plot coordinates (x, y)."""
    cracks = [tuple(map(tuple, c)) for c in cracks]
    if len(cracks) == 1:
        chain = list(cracks[0])
    else:
        first, second = cracks[0], cracks[1]
        chain = [first[0] if first[0] not in second else first[1]]
        for crack in cracks:
            chain.append(crack[1] if crack[0] == chain[-1] else crack[0])
    xy = np.array(chain, dtype=float)[:, ::-1] - 0.5
    return xy[:, 0], xy[:, 1]


def dual(labels, graph, ax=None, *, title="(c) dual graph",
         deleted=None, removed=None, joined=None):
    """Fig. 5.8 (c): the dual drawn on the lattice: every boundary segment along its cracks
    (each in its own colour), junctions as dots, dummy nodes of closed loops as squares.

    For Fig. 5.9: `deleted` segments (crack lists) are drawn red and dashed, `removed`
    junctions as red crosses, `joined` segments thick."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    _graph(graph, "graph")
    fig = image(np.full(lab.shape + (3,), 0.97), ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    for k, (_, _, d) in enumerate(sorted(graph.edges(data=True), key=lambda e: e[2]["cracks"])):
        thick = joined is not None and any(set(d["cracks"]) == set(j) for j in joined)
        ax.plot(*_chain_xy(d["cracks"]), color=_SEGMENT_COLOURS[k % len(_SEGMENT_COLOURS)],
                linewidth=4.5 if thick else 2)
    for cracks in deleted or []:
        ax.plot(*_chain_xy(cracks), color="red", linewidth=2.5, linestyle=(0, (2, 1.5)))
    for n, d in graph.nodes(data=True):
        i, j = d["pos"]
        ax.plot(j - 0.5, i - 0.5, "s" if d["dummy"] else "o", markersize=7,
                markerfacecolor="white" if d["dummy"] else "black", markeredgecolor="black")
    for i, j in removed or []:
        ax.plot(j - 0.5, i - 0.5, "x", color="red", markersize=10, markeredgewidth=2)
    h, w = lab.shape
    ax.set_xlim(-1.5, w + 0.5)
    ax.set_ylim(h + 0.5, -1.5)
    return fig


def figure_5_8(labels, graph, dual_graph):
    """Fig. 5.8: (a) the partition, (b) its region adjacency graph, (c) the dual."""
    fig, axes = subplots(1, 3, size=(3 * PANEL, PANEL * 1.15))
    partition(labels, axes[0])
    rag(labels, graph, axes[1])
    dual(labels, dual_graph, axes[2])
    return fig


def merge_before_after(before, after, pair):
    """Fig. 5.9: the RAG and the dual before and after merging `pair` (Algorithm 5.5).

    `before` and `after` are :class:`cvlib.regions.RegionGraphs` (a copy taken before the merge,
    and the merged one); the deleted segments, removed junctions and joined segments come
    from ``after.log[-1]``."""
    if not getattr(after, "log", None):
        raise ValueError("`after` must be a RegionGraphs that has merged at least once")
    log = after.log[-1]
    fig, axes = subplots(2, 2, size=(2 * PANEL * 1.1, 2 * PANEL * 1.1))
    rag(before.labels(), before.rag, axes[0, 0], title=f"(a) RAG before merging {pair}",
        highlight=pair)
    dual(before.labels(), before.dual, axes[1, 0], title="(a) dual before (red: to delete)",
         deleted=log["deleted"])
    rag(after.labels(), after.rag, axes[0, 1], title=f"(b) RAG after: {pair[1]} joined {pair[0]}")
    dual(after.labels(), after.dual, axes[1, 1], title="(b) dual after (x: removed, thick: "
         "joined)", removed=log["removed"], joined=log["joined"])
    return fig

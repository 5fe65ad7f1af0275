"""Figures for the region adjacency graph and its dual (§5.4.3, Figs. 5.8-5.9)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from . import PANEL, image, subplots
from .regions import label_colours, label_numbers

__all__ = ["partition", "rag", "dual", "figure_5_8", "merge_before_after"]


def _margin(shape):
    return 0.07 * max(shape)                           # the OUT frame's distance from the image


def _out_xy(labels, node, anchor):
    """Where the arc from `node` to OUT ends: on the OUT frame around the image, straight out
    from the region's border pixel nearest its anchor (so OUT arcs stay inside their region
    and the drawing stays planar)."""
    h, w = labels.shape
    m = _margin(labels.shape)
    on_border = np.zeros(labels.shape, bool)
    on_border[[0, -1], :] = on_border[:, [0, -1]] = True
    rr, cc = np.nonzero((labels == node) & on_border)
    x, y = anchor
    k = int(np.argmin((cc - x) ** 2 + (rr - y) ** 2))
    bx, by = float(cc[k]), float(rr[k])
    sides = {(bx, -0.5 - m): by, (bx, h - 0.5 + m): h - 1 - by,
             (-0.5 - m, by): bx, (w - 0.5 + m, by): w - 1 - bx}
    return (bx, by), min(sides, key=sides.get)


def _anchors(labels) -> dict:
    """A point inside each region (its pixel farthest from the region's boundary): for
    non-convex regions the centroid can lie outside."""
    from scipy import ndimage as ndi
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    out = {}
    for k in np.unique(lab):
        dist = ndi.distance_transform_edt(np.pad(lab == k, 1))[1:-1, 1:-1]
        r, c = np.unravel_index(np.argmax(dist), lab.shape)
        out[int(k)] = (float(c), float(r))
    return out


def _graph(g, name):
    import networkx as nx
    if not isinstance(g, nx.Graph):
        raise TypeError(f"`{name}` must be a networkx graph, got {v.describe(g)}")


def partition(labels, ax=None, *, title="(a) partition"):
    """Fig. 5.8 (a): the regions in colour, each numbered at a point inside it."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    fig = image(label_colours(lab, background=None, seed=1), ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    for k, (x, y) in _anchors(lab).items():
        ax.text(x, y, str(k), ha="center", va="center", fontsize=11, weight="bold")
    return fig


def rag(labels, graph, ax=None, *, title="(b) region adjacency graph", highlight=None,
        outside=-1):
    """Fig. 5.8 (b): the RAG drawn over the partition: a node inside each region, the
    surrounding region OUT as a frame around the image (each arc to it runs straight out
    through the region's border), an edge per adjacent pair (width ~ boundary length)."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    _graph(graph, "graph")
    anchors = _anchors(lab)
    fig = image(label_colours(lab, background=None, seed=1) * 0.5 + 0.5, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    longest = max((d.get("length", 1) for _, _, d in graph.edges(data=True)), default=1)
    for a, b, d in graph.edges(data=True):
        hot = highlight is not None and {a, b} == set(highlight)
        style = dict(color="red" if hot else "black", alpha=0.8, zorder=2,
                     linewidth=0.8 + 2.5 * d.get("length", 1) / longest)
        if outside in (a, b):
            node = b if a == outside else a
            (bx, by), (ox, oy) = _out_xy(lab, node, anchors[node])
            x, y = anchors[node]
            ax.plot([x, bx, ox], [y, by, oy], linestyle="--", **style)
        else:
            ax.plot([anchors[a][0], anchors[b][0]], [anchors[a][1], anchors[b][1]], **style)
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

"""Figures for §6.3: tilings and their duals, shape-grammar rules and derivations, the reptile,
tree embeddings and derivation trees, and symbol arrays of array grammars.

Polygons are (x, y) with y up; the axes are set equal-aspect.
"""
from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.patches import Rectangle

from .. import _validate as v
from . import subplots


def _mapping(value, name):
    if not isinstance(value, dict) or not value:
        raise TypeError(f"`{name}` must be a non-empty dict, got {v.describe(value)}")
    return value

SIDE_COLOURS = {3: "#f2c14e", 4: "#5b8e7d", 5: "#d1495b", 6: "#8fb8de", 7: "#6a4c93",
                8: "#e07a5f", 12: "#3d405b"}


def _ax(ax, size=(4, 4)):
    return (subplots(size=size) if ax is None else (ax.figure, ax))


def polygons(polys, ax=None, title=None, colors=None, edgecolor="k", linewidth=0.6,
             alpha=1.0):
    """Draw polygons coloured by side count (or by `colors`). Ballard & Brown §6.3, Fig. 6.5."""
    if not isinstance(polys, (list, tuple)) or not polys:
        raise TypeError(f"`polys` must be a non-empty list of (n, 2) arrays, got "
                        f"{v.describe(polys)}")
    fig, ax = _ax(ax)
    face = colors if colors is not None else [SIDE_COLOURS.get(len(p), "#cccccc") for p in polys]
    ax.add_collection(PolyCollection(polys, facecolors=face, edgecolors=edgecolor,
                                     linewidths=linewidth, alpha=alpha))
    allv = np.concatenate(polys)
    ax.set_xlim(allv[:, 0].min(), allv[:, 0].max())
    ax.set_ylim(allv[:, 1].min(), allv[:, 1].max())
    ax.set_aspect("equal")
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=10)
    return fig


def tilings(tiling_polys: dict, ncols: int = 4, half: float = 4.0):
    """Fig. 6.5: one panel per tiling, titled with its vertex configuration.

    Each panel shows the square of side ``2 * half`` (edge lengths) around its patch's centre.
    Ballard & Brown §6.3, Fig. 6.5.
    """
    n = len(_mapping(tiling_polys, "tiling_polys"))
    ncols = v.integer(ncols, "ncols", min=1)
    nrows = -(-n // ncols)
    fig, axes = subplots(nrows, ncols, size=(3.0 * ncols, 3.0 * nrows), squeeze=False)
    for ax, (config, polys) in zip(axes.ravel(), tiling_polys.items()):
        polygons(polys, ax, title=str(config))
        c = np.mean([p.mean(axis=0) for p in polys], axis=0)
        ax.set_xlim(c[0] - half, c[0] + half)
        ax.set_ylim(c[1] - half, c[1] + half)
    for ax in axes.ravel()[n:]:
        ax.set_axis_off()
    return fig


def dual_overlay(cases: dict, half: float = 5.0):
    """Fig. 6.6: primitive tilings (faint) with their dual placement graphs drawn over them.

    ``cases[title] = (polys, (nodes, edges, faces))``. Ballard & Brown §6.3, Fig. 6.6.
    """
    fig, axes = subplots(1, len(_mapping(cases, "cases")), size=(4.6 * len(cases), 4.6),
                         squeeze=False)
    for ax, (title, (polys, (nodes, edges, _))) in zip(axes[0], cases.items()):
        polygons(polys, ax, title=title, alpha=0.45, linewidth=0.4)
        ax.add_collection(LineCollection(nodes[edges], colors="#1b1b1b", linewidths=1.2))
        ax.plot(nodes[:, 0], nodes[:, 1], "o", color="#c0392b", markersize=3)
        c = nodes.mean(axis=0)
        ax.set_xlim(c[0] - half, c[0] + half)
        ax.set_ylim(c[1] - half, c[1] + half)
    return fig


def ambiguous_texture(img, period, origins, primitives):
    """Fig. 6.7: a texture with two different primitive windows outlined, and the windows.

    ``origins`` are the (row, col) corners of the two ``period x period`` windows.
    Ballard & Brown §6.3.1, Fig. 6.7.
    """
    fig, axes = subplots(1, 1 + len(primitives), size=(4.6 + 2.2 * len(primitives), 3.6),
                         width_ratios=[2.2] + [1] * len(primitives))
    axes[0].imshow(img, cmap="gray", interpolation="nearest")
    colours = ["tab:orange", "tab:cyan"]
    for (r, c), col in zip(origins, colours):
        axes[0].add_patch(Rectangle((c - 0.5, r - 0.5), period, period, fill=False, ec=col,
                                    lw=2))
    axes[0].set_title("one texture ...")
    axes[0].set_axis_off()
    for ax, (title, prim), col in zip(axes[1:], primitives.items(), colours):
        ax.imshow(prim, cmap="gray", interpolation="nearest")
        ax.set_title(title, color=col, fontsize=10)
        ax.set_axis_off()
    return fig


def shape_elements(shape, ax=None, title=None, marker_color="tab:red"):
    """Draw a shape-grammar shape: terminal polygons and markers (dots with direction ticks).

    Ballard & Brown §6.3.2, Fig. 6.8.
    """
    polys = [e.points for e in shape if e.kind != "marker"]
    fig, ax = _ax(ax)
    if polys:
        polygons(polys, ax)
    ax.set_aspect("equal")
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=10)
    for e in shape:
        if e.kind == "marker":
            p, d = e.points
            ax.plot(*p, "o", color=marker_color, markersize=4)
            ax.plot(*np.column_stack([p, p + 0.35 * d]), color=marker_color, linewidth=1)
    return fig


def shape_rules(grammar, ax_size=2.6):
    """The rules of a shape grammar drawn from its data: left side -> right side.

    Ballard & Brown §6.3.2, Eq. 6.1.
    """
    n = len(grammar.rules)
    fig, axes = subplots(n, 2, size=(2 * ax_size, ax_size * n), squeeze=False)
    for k, rule in enumerate(grammar.rules):
        for j, side in enumerate(("lhs", "rhs")):
            ax = axes[k, j]
            shape_elements(rule[side], ax, title=f"rule {k + 1} ({rule.get('name', '')}): "
                           + ("left side" if j == 0 else "right side")
                           + (" (empty)" if not rule[side] else ""))
            ax.set_xlim(-1.4, 3.2)
            ax.set_ylim(-1.4, 2.8)
            ax.set_aspect("equal")
    return fig


def recognition(cases: dict):
    """Fig. 6.8: textures titled with the recogniser's verdict.

    ``cases[title] = (polys, accepted)``. Ballard & Brown §6.3.2, Fig. 6.8.
    """
    fig, axes = subplots(1, len(_mapping(cases, "cases")), size=(3.1 * len(cases), 3.3),
                         squeeze=False)
    for ax, (title, (polys, ok)) in zip(axes[0], cases.items()):
        colors = ["#8fb8de" if len(p) == 6 else "#d1495b" for p in polys]
        polygons(polys, ax, title=f"{title}\nrecognized: {ok}", colors=colors)
    return fig


def reptile_polygons(rep, ax=None, title=None, dual=False, xmax=None):
    """Fig. 6.9b: the reptile's scales coloured by side count, gaps dark; optionally the
    rhombic dual graph, and only scales left of `xmax` (a derivation snapshot).

    Ballard & Brown §6.3.2, Figs. 6.9-6.10.
    """
    fig, ax = _ax(ax, size=(9, 4))
    keep = [k for k, p in enumerate(rep["scales"]) if xmax is None or p[:, 0].mean() < xmax]
    scales = [rep["scales"][k] for k in keep]
    colors = [SIDE_COLOURS[len(p)] if len(p) != 6 else "#dde7f0" for p in scales]
    gaps = [g for g in rep["gaps"] if xmax is None or g[:, 0].mean() < xmax]
    if scales or gaps:
        polygons(scales + gaps, ax, title=title, colors=colors + ["#333333"] * len(gaps),
                 linewidth=0.4)
    elif title:
        ax.set_title(title, fontsize=10)
    if dual:
        nodes, edges = rep["dual_nodes"], rep["dual_edges"]
        ok = np.all(nodes[edges][:, :, 0] < (np.inf if xmax is None else xmax), axis=1)
        ax.add_collection(LineCollection(nodes[edges[ok]], colors="#c0392b", linewidths=0.7))
    allv = np.concatenate([p for p, i in zip(rep["scales"], rep["interior"]) if i])
    ax.set_xlim(allv[:, 0].min(), allv[:, 0].max())
    ax.set_ylim(allv[:, 1].min(), allv[:, 1].max())
    return fig


def reptile_rules(rules, rep, split, snapshots):
    """Fig. 6.10: the reptile grammar's row rules drawn on the dual graph, above derivation
    snapshots.

    Top: rule (2) "continue" and rule (3) "split", each as the dual graph before and after one
    column is added (left and right of the arrow), cropped around the split's row; the
    probabilities come from `rules`. Bottom: the texture derived up to each column in
    `snapshots` (a tuple of x limits). `split` is ``(column, row)``.

    Ballard & Brown §6.3.2, Fig. 6.10.
    """
    by_id = {r["id"]: r for r in rules}
    c, k = split
    h = np.sqrt(3) / 2
    y0, y1 = (k - 2.2) * h, (k + 2.2) * h
    n = len(snapshots)
    fig = subplots(1, 1, size=(14.4, 3.4 + 2.2 * n))[0]
    fig.clear()
    grid = fig.add_gridspec(1 + n, 4, height_ratios=[1.5] + [1.0] * n)
    top = [fig.add_subplot(grid[0, j]) for j in range(4)]
    bottom = [fig.add_subplot(grid[1 + i, :]) for i in range(n)]   # snapshots: full width
    panels = [(2, c - 4, "before"), (2, c - 3, "after"), (3, c - 0.5, "before"),
              (3, c + 1.5, "after")]
    for ax, (rid, x, when) in zip(top, panels):
        reptile_polygons(rep, ax, dual=True, xmax=x)
        ax.set_xlim(x - 4, x + 0.8)
        ax.set_ylim(y0, y1)
        r = by_id[rid]
        ax.set_title(f"({rid}) {r['name']}, p = {r['probability']}: {when}", fontsize=9)
    for ax, x in zip(bottom, snapshots):
        reptile_polygons(rep, ax, title=f"derived up to x = {x:g}", dual=True, xmax=x)
    if bottom:                                      # the same frame for every snapshot
        xlim, ylim = bottom[-1].get_xlim(), bottom[-1].get_ylim()
        for ax in bottom:
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
    return fig


def _tree_cells(tree, mode):
    from ..grammars.tree import _child_positions
    cells, edges, stack = {}, [], [(tree, 0, 0)]
    while stack:
        (label, kids), r, c = stack.pop()
        cells[(r, c)] = label
        for kid, pos in zip(kids, _child_positions(r, c, len(kids), mode)):
            edges.append(((r, c), pos))
            stack.append((kid, *pos))
    return cells, edges


def tree_embeddings(tree, modes=("row_spine", "col_spine")):
    """Fig. 6.11: a tree embedded in an array both ways, tree edges as arrows between cells.

    Ballard & Brown §6.3.3, Fig. 6.11.
    """
    fig, axes = subplots(1, len(modes), size=(4.2 * len(modes), 4.2), squeeze=False)
    for ax, mode in zip(axes[0], modes):
        cells, edges = _tree_cells(tree, mode)
        R = 1 + max(r for r, _ in cells)
        C = 1 + max(c for _, c in cells)
        for r in range(R + 1):
            ax.plot([-0.5, C - 0.5], [r - 0.5, r - 0.5], color="#bbbbbb", linewidth=0.6)
        for c in range(C + 1):
            ax.plot([c - 0.5, c - 0.5], [-0.5, R - 0.5], color="#bbbbbb", linewidth=0.6)
        for (r0, c0), (r1, c1) in edges:
            ax.annotate("", (c1, r1), (c0, r0), arrowprops=dict(arrowstyle="->", color="#34577f"))
        for (r, c), label in cells.items():
            ax.text(c, r, label, ha="center", va="center", fontsize=9,
                    bbox=dict(fc="white", ec="none", pad=0.5))
        ax.set_xlim(-0.6, C - 0.4)
        ax.set_ylim(R - 0.4, -0.6)
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(mode.replace("_", " "))
    return fig


def derivation_tree(tree, ax=None, title=None):
    """A derivation tree drawn top-down (leaves spread evenly). Ballard & Brown §6.3.3,
    Fig. 6.12b."""
    fig, ax = _ax(ax, size=(6, 4))
    xs, pos, edges = [0], {}, []

    def place(node, depth, path):
        label, kids = node
        if not kids:
            x = xs[0]
            xs[0] += 1
        else:
            child_x = [place(k, depth + 1, path + (i,)) for i, k in enumerate(kids)]
            x = float(np.mean(child_x))
            edges.extend((path, path + (i,)) for i in range(len(kids)))
        pos[path] = (x, -depth, label)
        return x

    place(tree, 0, ())
    for a, b in edges:
        ax.plot([pos[a][0], pos[b][0]], [pos[a][1], pos[b][1]], color="#777777", linewidth=0.8)
    for x, y, label in pos.values():
        ax.text(x, y, label, ha="center", va="center", fontsize=8,
                bbox=dict(fc="#eef3fa", ec="#34577f", boxstyle="round,pad=0.2"))
    ax.set_xlim(-1, xs[0])
    ax.set_ylim(min(p[1] for p in pos.values()) - 0.7, 0.7)
    ax.set_axis_off()
    if title:
        ax.set_title(title)
    return fig


def windows(texture, labels, size, ax=None, title=None):
    """Fig. 6.12a: a texture with its window grid and each window's label.
    Ballard & Brown §6.3.3, Fig. 6.12."""
    size = v.integer(size, "size", min=1)
    lab = np.asarray(labels)
    if lab.ndim != 2 or np.shape(texture) != (lab.shape[0] * size, lab.shape[1] * size):
        raise ValueError(f"`texture` must be `labels` ({lab.shape}) times `size` ({size}), got "
                         f"shape {np.shape(texture)}")
    fig, ax = _ax(ax, size=(6, 4.2))
    ax.imshow(texture, cmap="gray", interpolation="nearest")
    R, C = lab.shape
    for r in range(R + 1):
        ax.axhline(r * size - 0.5, color="tab:red", linewidth=0.8)
    for c in range(C + 1):
        ax.axvline(c * size - 0.5, color="tab:red", linewidth=0.8)
    for (r, c), label in np.ndenumerate(np.asarray(labels)):
        ax.text(c * size + size / 2 - 0.5, r * size + size / 2 - 0.5, label, color="tab:orange",
                ha="center", va="center", fontsize=9, weight="bold")
    ax.set_axis_off()
    if title:
        ax.set_title(title)
    return fig


def symbol_grid(array, ax=None, title=None, colors=None):
    """An array of grammar symbols drawn as a table (Fig. 6.14). Ballard & Brown §6.3.4."""
    arr = np.asarray(array)
    if arr.ndim != 2 or arr.size == 0:
        raise ValueError(f"`array` must be a non-empty 2-D array of symbols, got shape "
                         f"{arr.shape}")
    fig, ax = _ax(ax, size=(0.45 * arr.shape[1] + 0.6, 0.45 * arr.shape[0] + 0.8))
    colors = colors or {"0": "#222222", "1": "#f4f4f4", "b": "#ffffff", "S": "#f2c14e",
                        "a": "#8fb8de"}
    for (r, c), s in np.ndenumerate(arr):
        ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fc=colors.get(str(s), "#dddddd"),
                               ec="#888888", lw=0.5))
        ax.text(c, r, "#" if s == "b" else str(s), ha="center", va="center", fontsize=8,
                color="white" if str(s) == "0" else "black")
    ax.set_xlim(-0.5, arr.shape[1] - 0.5)
    ax.set_ylim(arr.shape[0] - 0.5, -0.5)
    ax.set_aspect("equal")
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=10)
    return fig


def symbol_grids(arrays: dict):
    """Several symbol arrays side by side (Fig. 6.14's initial, terminal and final arrays).
    Ballard & Brown §6.3.4, Fig. 6.14."""
    widths = [np.asarray(a).shape[1] for a in _mapping(arrays, "arrays").values()]
    fig, axes = subplots(1, len(arrays), size=(0.42 * sum(widths) + 1.5 * len(arrays), 4.2),
                         squeeze=False, width_ratios=widths)
    for ax, (title, arr) in zip(axes[0], arrays.items()):
        symbol_grid(arr, ax, title)
    return fig


def reptile_figure(img, rep):
    """Fig. 6.9: (a) the rendered reptile skin, (b) its polygons by side count with the dual.
    Ballard & Brown §6.3.2, Fig. 6.9."""
    fig, axes = subplots(2, 1, size=(9, 8.4))
    axes[0].imshow(img, cmap="gray", interpolation="nearest")
    axes[0].set_title("(a) the reptile texture")
    axes[0].set_axis_off()
    reptile_polygons(rep, axes[1], title="(b) scales by side count (5 red, 7 purple), with the "
                     "rhombic dual", dual=True)
    return fig

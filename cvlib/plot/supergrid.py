"""Figures for the Brice-Fennema supergrid and boundary melting (§5.4.2, Figs. 5.6-5.7)."""
from __future__ import annotations

import numpy as np
from matplotlib.patches import FancyArrowPatch

from .. import _validate as v
from . import PANEL, subplots
from .regions import label_colours, partition

__all__ = ["as_text", "supergrid", "directed_cracks", "melting"]

_REGION_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")


def as_text(S) -> str:
    """The supergrid as characters: O pixel, + interior crack, | and - boundary cracks,
    . vertex (the book's "unassigned" sites)."""
    S = v.as_array(S, "S", ndim=2, dtype_kind="iu")
    rows = []
    for a, row in enumerate(S):
        out = []
        for b, code in enumerate(row):
            if code == 1:
                out.append("O")
            elif code == 4:
                out.append(".")
            elif code == 3:
                out.append("+")
            else:                                      # boundary crack: its direction
                out.append("|" if a % 2 == 1 else "-")
        rows.append(" ".join(out))
    return "\n".join(rows)


def supergrid(labels, ax=None, *, title="supergrid"):
    """Fig. 5.6: pixel sites (O, coloured by region), crack sites (+) and vertices (dots);
    boundary cracks drawn as thick lines between their vertices."""
    from ..regions.melting import CRACK_BOUNDARY, supergrid as grid
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    S = grid(lab)
    fig, ax = (subplots(size=(PANEL * 1.1, PANEL * 1.1)) if ax is None else (ax.figure, ax))
    values = {k: _REGION_COLOURS[n % len(_REGION_COLOURS)] for n, k in enumerate(np.unique(lab))}
    for (a, b), code in np.ndenumerate(S):
        if code == 1:
            ax.plot(b, a, "o", markersize=11, markerfacecolor="none", markeredgewidth=2,
                    color=values[lab[a // 2, b // 2]])
        elif code == 4:
            ax.plot(b, a, ".", color="0.4", markersize=4)
        else:
            ax.plot(b, a, "+", color="0.3", markersize=8)
            if code == CRACK_BOUNDARY:
                ends = ((a - 1, b), (a + 1, b)) if a % 2 == 1 else ((a, b - 1), (a, b + 1))
                ax.plot([ends[0][1], ends[1][1]], [ends[0][0], ends[1][0]], color="black",
                        linewidth=3, alpha=0.6)
    ax.set_xlim(-0.7, S.shape[1] - 0.3)
    ax.set_ylim(S.shape[0] - 0.3, -0.7)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(title)
    return fig


def _vertex_xy(vertex):
    i, j = vertex
    return j - 0.5, i - 0.5                           # lattice vertex -> pixel-centred axes


def directed_cracks(labels, edges, ax=None, *, title=None, path=None):
    """Fig. 5.7: every region's directed cracks as arrows, offset toward the region they bound.

    `edges` maps label -> directed cracks ((i0, j0), (i1, j1)) (``directed_cracks`` or
    ``CrackBoundary.edges``); `path` is a crack path (vertices) drawn dashed (a split).
    """
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    if not isinstance(edges, dict):
        raise TypeError(f"`edges` must map labels to directed cracks, got {v.describe(edges)}")
    fig, ax = (subplots(size=(PANEL, PANEL)) if ax is None else (ax.figure, ax))
    ax.imshow(label_colours(lab, background=None, seed=3) * 0.35 + 0.65,
              interpolation="nearest")
    colours = {k: _REGION_COLOURS[n % len(_REGION_COLOURS)] for n, k in enumerate(sorted(edges))}
    for k, es in edges.items():
        for p, q in (tuple(map(tuple, e)) for e in np.asarray(list(es)).reshape(-1, 2, 2)):
            (x0, y0), (x1, y1) = _vertex_xy(p), _vertex_xy(q)
            dx, dy = x1 - x0, y1 - y0
            ox, oy = 0.14 * dy, -0.14 * dx              # the left of travel, on screen
            ax.add_patch(FancyArrowPatch((x0 + 0.2 * dx + ox, y0 + 0.2 * dy + oy),
                                         (x1 - 0.2 * dx + ox, y1 - 0.2 * dy + oy),
                                         arrowstyle="-|>", mutation_scale=7, linewidth=1,
                                         color=colours[k]))
    if path is not None:
        xy = np.array([_vertex_xy(p) for p in path])
        ax.plot(xy[:, 0], xy[:, 1], "--", color="black", linewidth=1.5)
    ax.set_xlim(-0.8, lab.shape[1] - 0.2)
    ax.set_ylim(lab.shape[0] - 0.2, -0.8)
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=9)
    return fig


def melting(f, labels1, history, *, counts=None, final=None):
    """Boundary melting over its merges: after step 1, after some merges of step 2, at the end
    of step 2, and at the end of step 3 (Algorithm 5.4)."""
    lab = v.as_array(labels1, "labels1", ndim=2, dtype_kind="iu").copy()
    if not isinstance(history, list):
        raise TypeError(f"`history` must be boundary_melting's list of merges, got "
                        f"{v.describe(history)}")
    n2 = sum(1 for h in history if h["step"] == 2)
    counts = sorted({0, n2 // 2, n2, len(history)}) if counts is None else counts
    ncols = 2 if len(counts) == 4 else len(counts)
    nrows = -(-len(counts) // ncols)
    fig, axes = subplots(nrows, ncols, size=(PANEL * 1.5 * ncols, PANEL * 1.5 * nrows))
    done = 0
    for ax, upto in zip(np.ravel(axes), counts):
        for h in history[done:upto]:
            lab[lab == h["removed"]] = h["kept"]
        done = upto
        stage = "after step 1" if upto == 0 else (f"step 2, {upto} merges" if upto < n2 else
                                                  "after step 2" if upto == n2 else "after step 3")
        partition(lab, f, ax, title=f"{stage}: {len(np.unique(lab))} regions", linewidth=0.8)
    return fig

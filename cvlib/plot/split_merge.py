"""Figures for split and merge: quadtree leaves over the image, stage by stage (§5.4)."""
from __future__ import annotations

import numpy as np
from matplotlib.collections import PolyCollection

from .. import _validate as v
from . import PANEL, image, subplots

__all__ = ["quadtree", "stages", "state_space"]


def quadtree(f, leaves, ax=None, *, title=None, color="yellow", linewidth=0.6, highlight=None):
    """The image with the outline of every quadtree leaf ``(row, col, size)`` (Algorithm 5.3).

    `highlight` is a set of leaves drawn in red (e.g. the blocks made by sibling merges).
    """
    f = v.as_float_array(f, "f", ndim=2)
    if not all(len(leaf) == 3 for leaf in leaves):
        raise ValueError("`leaves` must be (row, col, size) triples")
    fig = image(f, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    h, w = f.shape
    boxes, hot = [], []
    for r, c, s in leaves:          # one polygon per leaf, clipped to the image
        x0, y0, x1, y1 = c - 0.5, r - 0.5, min(c + s, w) - 0.5, min(r + s, h) - 0.5
        boxes.append([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        hot.append(highlight is not None and (r, c, s) in highlight)
    hot = np.array(hot, bool)
    ax.add_collection(PolyCollection(boxes, facecolors="none",
                                     edgecolors=np.where(hot, "red", color).tolist(),
                                     linewidths=np.where(hot, 2 * linewidth, linewidth)))
    return fig


def stages(f, split, leaves, labels, *, suptitle=None):
    """Algorithm 5.3 stage by stage: after the splits, after the sibling merges (new blocks in
    red), and the final regions after merging neighbours of any shape."""
    from .regions import partition
    fig, axes = subplots(1, 3, size=(3 * PANEL, PANEL * 1.05))
    quadtree(f, split, axes[0], title=f"1. splits: {len(split)} blocks")
    made = set(leaves) - set(split)
    quadtree(f, leaves, axes[1], title=f"1. sibling merges: {len(leaves)} blocks", highlight=made)
    partition(labels, f, axes[2], title=f"2. merged neighbours: {int(labels.max())} regions")
    if suptitle:
        fig.suptitle(suptitle)
    return fig


def state_space(f, labels0, trace, *, n=6):
    """§5.4.1: the states a search visited (each a partition), with their objective values."""
    from .regions import partition
    from ..regions import relabel_raster
    if not trace:
        raise ValueError("`trace` must hold at least one (state, value) pair")
    steps = trace[:: max(1, len(trace) // n)][:n - 1] + [trace[-1]]
    fig, axes = subplots(1, len(steps), size=(PANEL * 0.8 * len(steps), PANEL * 0.85))
    lab0 = relabel_raster(np.asarray(labels0))
    for ax, (state, value) in zip(np.atleast_1d(axes), steps):
        labels = relabel_raster(np.asarray(state)[lab0 - 1] + 1)
        partition(labels, f, ax, title=f"{int(labels.max())} regions, E = {value:.3g}")
    return fig

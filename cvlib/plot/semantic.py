"""Figures for semantic region growing: classification trees and the four steps (§5.5)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from . import PANEL, image, subplots
from .regions import partition

__all__ = ["tree", "stages"]


def _interval(lo, hi, name):
    if np.isinf(lo):
        return f"{name}<{hi:g}"
    if np.isinf(hi):
        return f"{name}\u2265{lo:g}"
    return f"{lo:g}\u2264{name}<{hi:g}"


def _layout(node, depth, leaves, out, path=()):
    if "counts" in node:
        out[path] = (len(leaves), depth)
        leaves.append(path)
        return out[path][0]
    xs = [_layout(child, depth + 1, leaves, out, path + (k,))
          for k, child in enumerate(node["children"])]
    out[path] = (sum(xs) / len(xs), depth)
    return out[path][0]


def tree(t, ax=None, *, highlight=None, show=None, max_classes=4):
    """Figs. 5.10-5.11: a classification tree: tests at the nodes, intervals on the branches,
    class counts (and P for the highlighted leaf) at the leaves.

    `highlight` is a leaf path (tuple of child indices) or a measurement vector; `show` the
    class whose probability is printed in it (default: the most probable).
    """
    from ..semantic import ClassificationTree
    if not isinstance(t, ClassificationTree):
        raise TypeError(f"`t` must be a ClassificationTree, got {v.describe(t)}")
    if show is not None:
        v.choice(show, "show", t.classes)
    if highlight is not None and not isinstance(highlight, tuple):
        highlight = t.leaf_of(highlight)
    pos: dict = {}
    leaves: list = []
    _layout(t.root, 0, leaves, pos)
    depth = max(d for _, d in pos.values())
    fig, ax = (subplots(size=(min(13.0, max(6.0, 1.6 * len(leaves))), 1.5 + 1.5 * depth))
               if ax is None else (ax.figure, ax))
    nodes = {(): t.root}
    stack = [()]
    while stack:
        path = stack.pop()
        node = nodes[path]
        x, y = pos[path]
        hot = highlight is not None and highlight[:len(path)] == path
        if "counts" in node:
            counts = node["counts"]
            order = [k for k in np.argsort(-counts, kind="stable") if counts[k] > 0][:max_classes]
            lines = [f"{t.classes[k]}: {counts[k]:g}" for k in order] or ["(empty)"]
            if hot:
                total = counts + t.beta
                p = total / total.sum() if total.sum() > 0 else np.full(len(counts),
                                                                        1 / len(counts))
                best = int(np.argmax(p)) if show is None else t.classes.index(show)
                lines.append(f"P({t.classes[best]}) = {p[best]:.3g}")
            ax.text(x, -y, "\n".join(lines), ha="center", va="top", fontsize=7,
                    bbox=dict(boxstyle="round", facecolor="#ffe0e0" if hot else "white",
                              edgecolor="red" if hot else "0.5", linewidth=2 if hot else 1))
            continue
        ax.text(x, -y, node["feature"], ha="center", va="center", fontsize=10, weight="bold",
                bbox=dict(boxstyle="circle", facecolor="#e8f0ff",
                          edgecolor="red" if hot else "0.4", linewidth=2 if hot else 1))
        edges = np.r_[-np.inf, node["thresholds"], np.inf]
        for k, child in enumerate(node["children"]):
            nodes[path + (k,)] = child
            stack.append(path + (k,))
            cx, cy = pos[path + (k,)]
            on = highlight is not None and highlight[:len(path) + 1] == path + (k,)
            ax.plot([x, cx], [-y - 0.12, -cy + 0.08], color="red" if on else "0.5",
                    linewidth=2.5 if on else 1, zorder=0)
            ax.text(0.35 * x + 0.65 * cx, -(0.35 * y + 0.65 * cy),
                    _interval(edges[k], edges[k + 1], node["feature"]),
                    ha="center", va="center", fontsize=7, color="red" if on else "0.2",
                    bbox=dict(facecolor="white", edgecolor="none", pad=0.5))
    ax.set_xlim(-0.8, len(leaves) - 0.2)
    ax.set_ylim(-depth - 0.75, 0.35)
    ax.set_axis_off()
    return fig


def stages(rgb, log, labels, assignment, classes, colours=None):
    """Algorithm 5.6 step by step: the regions after steps 1, 2 and 3, and the interpretation."""
    rgb = v.as_image(rgb, "rgb", ndim=(2, 3))
    if not isinstance(log, dict) or len(log.get("stages", [])) != 3:
        raise ValueError("`log` must be semantic_region_growing's log (with three stages)")
    fig, axes = subplots(1, 4, size=(4 * PANEL, PANEL * 1.05))
    names = ("1. weak boundaries", "2. size and shape", "3. semantic merges")
    for ax, lab, name in zip(axes[:3], log["stages"], names):
        partition(lab, rgb, ax, title=f"{name}: {len(np.unique(lab))}", linewidth=0.8)
    palette = np.asarray(colours if colours is not None else
                         [(0.55, 0.7, 0.9), (0.25, 0.55, 0.2), (0.45, 0.45, 0.45),
                          (0.8, 0.1, 0.1), (0.9, 0.8, 0.2), (0.6, 0.3, 0.7)])
    shown = np.zeros(np.shape(labels) + (3,))
    for k, name in assignment.items():
        shown[np.asarray(labels) == k] = palette[list(classes).index(name) % len(palette)]
    image(shown, axes[3], title="4. interpretation")
    partition(labels, shown, axes[3], title="4. interpretation", boundary="white",
              linewidth=0.8)
    return fig

"""Crack edges and edge relaxation drawn on the pixel lattice (Ballard & Brown §3.3.1 Fig. 3.12,
§3.3.5 Figs. 3.20-3.22).

Pixel (r, c) is a unit square centred at (x, y) = (c, r); lattice vertex (i, j) is its top-left
corner (j - 1/2, i - 1/2). ``Hc[r, c]`` is drawn from (c - 1/2, r + 1/2) to (c + 1/2, r + 1/2) and
``Vc[r, c]`` from (c + 1/2, r - 1/2) to (c + 1/2, r + 1/2), as laid out in
:func:`cvlib.edges.crack_edges`.
"""
from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection

from .. import _validate as v
from . import image, subplots

__all__ = ["crack_segments", "cracks", "relaxation_history", "edge_notation", "vertex_types"]


def crack_segments(Hc, Vc):
    """``(K, 2, 2)`` (x, y) end points of every crack and the ``(K,)`` crack values."""
    Hc = v.as_float_array(Hc, "Hc", ndim=2)
    Vc = v.as_float_array(Vc, "Vc", ndim=2)
    hr, hc = np.mgrid[0:Hc.shape[0], 0:Hc.shape[1]]
    vr, vc = np.mgrid[0:Vc.shape[0], 0:Vc.shape[1]]
    h = np.stack([np.stack([hc - 0.5, hr + 0.5], -1), np.stack([hc + 0.5, hr + 0.5], -1)], -2)
    w = np.stack([np.stack([vc + 0.5, vr - 0.5], -1), np.stack([vc + 0.5, vr + 0.5], -1)], -2)
    return (np.concatenate([h.reshape(-1, 2, 2), w.reshape(-1, 2, 2)]),
            np.concatenate([Hc.ravel(), Vc.ravel()]))


def cracks(Hc, Vc, f=None, ax=None, *, threshold=None, title=None, color="tab:red",
           width=3.0, values=False, grid=False, fade=0.6):
    """Draw crack edges as segments between pixels, thicker for larger values.

    Parameters
    ----------
    Hc, Vc : ndarray
        Crack values (magnitudes or relaxation confidences).
    f : (H, W) array_like, optional
        Image drawn underneath (faded by `fade`, so the cracks stand out).
    threshold : float, optional
        Draw only cracks above it, all at full width (a binary edge map, as in Fig. 3.22).
    values : bool
        Write each crack's value next to it (for small images, Fig. 3.12).
    grid : bool
        Draw the pixel lattice.
    """
    segs, vals = crack_segments(Hc, Vc)
    H, W = Vc.shape[0], Hc.shape[1]
    if ax is None:
        side = min(6.0, max(4.5, 0.45 * max(H, W)))
        fig, ax = subplots(size=(side * W / max(H, W) + 0.3, side * H / max(H, W) + 0.3))
    fig = ax.figure
    if f is not None:
        g = v.as_image(f, "f")
        lo, hi = float(g.min()), float(g.max())
        g = (g - lo) / (hi - lo) if hi > lo else np.zeros_like(g)
        image(1 - fade + fade * g, ax, vmin=0, vmax=1)
    else:
        ax.set_xlim(-0.5, W - 0.5)
        ax.set_ylim(H - 0.5, -0.5)
        ax.set_aspect("equal")
        ax.set_axis_off()
    if grid:
        for x in np.arange(W + 1) - 0.5:
            ax.plot([x, x], [-0.5, H - 0.5], color="0.75", linewidth=0.5)
        for y in np.arange(H + 1) - 0.5:
            ax.plot([-0.5, W - 0.5], [y, y], color="0.75", linewidth=0.5)
    top = float(np.max(vals)) if vals.size and np.max(vals) > 0 else 1.0
    keep = vals > (0 if threshold is None else threshold)
    widths = np.full(keep.sum(), width) if threshold is not None else width * vals[keep] / top
    ax.add_collection(LineCollection(segs[keep], colors=color, linewidths=widths,
                                     capstyle="round"))
    if values:
        for (p, q), val in zip(segs, vals):
            if val:
                x, y = (p + q) / 2
                ax.text(x, y, f"{val:g}", fontsize=7, ha="center", va="center", color="navy",
                        bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))
    if title:
        ax.set_title(title)
    return fig


def relaxation_history(history, iterations=(0, 5), f=None, *, threshold=0.25, titles=None,
                       panel=3.4):
    """Crack maps (confidence > threshold) at selected iterations of edge relaxation."""
    its = [v.integer(k, "iterations", min=0, max=len(history) - 1) for k in iterations]
    fig, axes = subplots(1, len(its), size=(panel * len(its), panel), squeeze=False)
    for k, ax in zip(its, axes[0]):
        Hc, Vc = history[k]
        n = int((Hc > threshold).sum() + (Vc > threshold).sum())
        cracks(Hc, Vc, f, ax, threshold=threshold, width=1.2,
               title=(titles[its.index(k)] if titles else f"iteration {k}: {n} cracks"))
    return fig


def _crack(ax, p, q, style):
    styles = {"edge": dict(color="black", linewidth=3),
              "none": dict(color="0.7", linewidth=1, linestyle=":"),
              "update": dict(color="tab:red", linewidth=4),
              "unknown": dict(color="tab:blue", linewidth=2, linestyle="--")}
    ax.plot([p[0], q[0]], [p[1], q[1]], solid_capstyle="round", **styles[style])


def edge_notation():
    """Fig. 3.20: the symbols (a)-(d) and the configuration (e) around a central edge e.

    In (e) the horizontal crack e joins its left vertex (with cracks L, U1, D1) and its right
    vertex (R, U2, D2): the six cracks whose confidences decide e's type.
    """
    fig, axes = subplots(1, 5, size=(13, 2.8))
    names = [("none", "(a) no edge"), ("edge", "(b) edge"), ("update", "(c) edge to update"),
             ("unknown", "(d) unknown strength")]
    for ax, (style, label) in zip(axes[:4], names):
        _crack(ax, (0, 0), (1, 0), style)
        ax.set_xlim(-0.3, 1.3)
        ax.set_ylim(-0.6, 0.6)
        ax.set_title(label, fontsize=10)
    ax = axes[4]
    _crack(ax, (0, 0), (1, 0), "update")
    for p, q, name in [((-1, 0), (0, 0), "L"), ((0, -1), (0, 0), "U1"), ((0, 0), (0, 1), "D1"),
                       ((1, 0), (2, 0), "R"), ((1, -1), (1, 0), "U2"), ((1, 0), (1, 1), "D2")]:
        _crack(ax, p, q, "unknown")
        ax.text((p[0] + q[0]) / 2 + 0.12, (p[1] + q[1]) / 2 + 0.12, name, fontsize=9)
    ax.text(0.5, 0.15, "e", color="tab:red", fontsize=12, ha="center")
    ax.scatter([0, 1], [0, 0], color="black", zorder=3)
    ax.set_xlim(-1.2, 2.2)
    ax.set_ylim(1.2, -1.2)
    ax.set_title("(e) configuration around e", fontsize=10)
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_axis_off()
    return fig


def vertex_types():
    """Fig. 3.21: vertex types 0-3 of the left end of e, with every variant of each type."""
    variants = {0: [()], 1: [("L",), ("U",), ("D",)], 2: [("L", "U"), ("L", "D"), ("U", "D")],
                3: [("L", "U", "D")]}
    ends = {"L": ((-1, 0), (0, 0)), "U": ((0, -1), (0, 0)), "D": ((0, 0), (0, 1))}
    fig, axes = subplots(4, 3, size=(6.0, 7.5))
    for t, rows in variants.items():
        for k in range(3):
            ax = axes[t, k]
            ax.set_axis_off()
            if k >= len(rows):
                continue
            _crack(ax, (0, 0), (1, 0), "update")
            for name, (p, q) in ends.items():
                _crack(ax, p, q, "edge" if name in rows[k] else "none")
            ax.scatter([0], [0], color="black", zorder=3)
            ax.set_xlim(-1.3, 1.3)
            ax.set_ylim(1.3, -1.3)
            ax.set_aspect("equal")
            if k == 0:
                ax.set_title(f"type {t}", loc="left", fontsize=10)
    return fig

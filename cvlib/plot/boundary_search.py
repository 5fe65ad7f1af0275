"""Figures for searching near an approximate location (Ballard & Brown §4.1-§4.2, Figs. 4.1-4.4).

Every helper takes ``ax=None`` (or draws its own grid), returns the Figure and never shows it.
Points are (row, col).
"""
from __future__ import annotations

import numpy as np

from . import draw_points, image, subplots


def edge_elements(img, s, phi, mask, *, truth=None, step=2, length=3.0, ax=None, title=None):
    """Fig. 4.1: edge elements drawn as short needles along the contour direction.

    Ballard & Brown §4.1, Fig. 4.1. Needles (every `step`-th edge pixel) point along
    ``psi = phi + pi/2`` over the dimmed image; `truth` (a list of (K, 2) curves) is drawn in
    another colour to show edges that are missing and edges that are extra.
    """
    fig, ax = (subplots(size=(6.4, 6.4)) if ax is None else (ax.figure, ax))
    image(np.asarray(img) * 0.7, ax, vmin=0, vmax=1, title=title)
    r, c = np.nonzero(np.asarray(mask))
    keep = ((r + c) % step == 0) if step > 1 else np.ones(len(r), bool)
    r, c = r[keep], c[keep]
    psi = np.asarray(phi)[r, c] + np.pi / 2
    dr, dc = np.sin(psi) * length / 2, np.cos(psi) * length / 2
    segs = np.stack([np.column_stack([c - dc, r - dr]), np.column_stack([c + dc, r + dr])], axis=1)
    from matplotlib.collections import LineCollection
    ax.add_collection(LineCollection(segs, colors="#ffd24d", linewidths=0.6))
    for line in truth or []:
        ax.plot(line[:, 1], line[:, 0], color="tab:cyan", linewidth=0.8, alpha=0.8)
    return fig


def prior_search(img, result, prior, *, ax=None, title=None, halfwidth=None, zoom=None):
    """Fig. 4.2: the prior (dashed), its search normals, the chosen edges and the fitted curve.

    Ballard & Brown §4.2.1, Fig. 4.2. `zoom` = (r0, r1, c0, c1) shows only that window.
    """
    fig, ax = (subplots(size=(5, 5)) if ax is None else (ax.figure, ax))
    image(img, ax, title=title)
    prior = np.asarray(prior)
    ax.plot(np.r_[prior[:, 1], prior[:1, 1]], np.r_[prior[:, 0], prior[:1, 0]], "--",
            color="tab:cyan", linewidth=1.2, label="prior")
    hw = halfwidth if halfwidth is not None else 6.0
    for p, n in zip(result["samples"], result["normals"]):
        a, b = p - hw * n, p + hw * n
        ax.plot([a[1], b[1]], [a[0], b[0]], color="white", linewidth=0.6, alpha=0.7)
    draw_points(ax, result["found"], color="tab:red", marker="o", size=12, label="strongest edge")
    if result["curve"] is not None:
        ax.plot(result["curve"][:, 1], result["curve"][:, 0], color="tab:orange", linewidth=1.5,
                label="fitted curve")
    ax.legend(loc="lower right", fontsize=7, framealpha=0.8)
    if zoom is not None:
        r0, r1, c0, c1 = zoom
        ax.set_xlim(c0 - 0.5, c1 - 0.5)
        ax.set_ylim(r1 - 0.5, r0 - 0.5)
    return fig


def edge_template(offsets, orient, C, best=None, count_thresh=None, *, shape_img=None):
    """Fig. 4.3: (a) the template's beads with their orientation ticks, (b) the match counts.

    Ballard & Brown §4.2.2, Fig. 4.3.
    """
    fig, axes = subplots(1, 3 if shape_img is not None else 2, size=(10.5, 3.8))
    ax = axes[0]
    off = np.asarray(offsets, float)
    psi = np.asarray(orient) + np.pi / 2
    ax.plot(off[:, 1], off[:, 0], ".", color="k", markersize=4)
    for (r, c), p in zip(off, psi):
        ax.plot([c - 0.7 * np.cos(p), c + 0.7 * np.cos(p)], [r - 0.7 * np.sin(p), r + 0.7 * np.sin(p)],
                color="tab:red", linewidth=1.5)
    ax.plot([0], [0], "+", color="tab:blue", markersize=10)
    ax.set_aspect("equal")
    ax.invert_yaxis()
    ax.set_title(f"(a) template: {len(off)} beads")
    k = 1
    if shape_img is not None:
        image(shape_img, axes[1], title="(b) search image")
        k = 2
    im = axes[k].imshow(C, cmap="magma", interpolation="nearest")
    fig.colorbar(im, ax=axes[k], shrink=0.8)
    if count_thresh is not None:
        axes[k].contour(C, levels=[count_thresh - 0.5], colors=["cyan"], linewidths=1.6)
    if best is not None:
        axes[k].plot(best[1], best[0], "+", color="white", markersize=5, markeredgewidth=0.8)
    axes[k].set_axis_off()
    axes[k].set_title(f"({'bc'[k - 1]}) matches per position")
    return fig


def divide_conquer(img, runs, *, titles=None):
    """Fig. 4.4: divide and conquer, one panel per recursion depth: chords, searches, breaks.

    Ballard & Brown §4.2.3, Fig. 4.4. `runs` is a list of ``(points, steps)`` from
    :func:`cvlib.boundary_search.divide_and_conquer` with ``return_steps=True``.
    """
    fig, axes = subplots(1, len(runs), size=(3.4 * len(runs), 3.6))
    axes = np.atleast_1d(axes)
    for k, (pts, steps) in enumerate(runs):
        ax = axes[k]
        image(img, ax, title=None if titles is None else titles[k])
        for st in steps:
            a, b = st["A"], st["B"]
            ax.plot([a[1], b[1]], [a[0], b[0]], color="tab:cyan", linewidth=0.8, alpha=0.7)
            seg = st["segment"]
            ax.plot(seg[:, 1], seg[:, 0], "--", color="tab:red", linewidth=1.0)
        ax.plot(pts[:, 1], pts[:, 0], "-o", color="tab:orange", markersize=3, linewidth=1.2)
    return fig

"""Figures for resolution pyramids (§3.7): the pyramid, the consolidation spectra, the search."""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Rectangle

from .. import _validate as v
from .. import pyramids
from . import _target, image, subplots


def pyramid(pyr, n_show: int = 6, parent=(1, 1)):
    """Fig. 3.35: pyramid levels drawn at their true relative sizes, and one parent's children.

    The last panel draws the 2 x 2 children (level k) of one pixel of level k + 1 (`parent`,
    in row, col of the coarser of the two smallest levels shown).
    """
    if not isinstance(pyr, (list, tuple)) or not pyr:
        raise TypeError(f"`pyr` must be a non-empty list of arrays, got {v.describe(pyr)}")
    n_show = min(v.integer(n_show, "n_show", min=1), len(pyr))
    fig, axes = subplots(1, n_show + 1, size=(2.0 * (n_show + 1), 2.4))
    full = pyr[0].shape
    vmin, vmax = float(pyr[0].min()), float(pyr[0].max())
    for k in range(n_show):
        level = pyr[k]
        ax = axes[k]
        image(level, ax, vmin=vmin, vmax=vmax,
              extent=(0, level.shape[1] * 2 ** k, level.shape[0] * 2 ** k, 0))
        ax.set_xlim(0, full[1])
        ax.set_ylim(full[0], 0)
        ax.set_title(f"level {k}: {level.shape[0]}x{level.shape[1]}", fontsize=8)
    ax = axes[-1]
    k = min(n_show, len(pyr) - 1)
    child, par = pyr[k - 1], pyr[k]
    pr, pc = v.pair(parent, "parent", kind=v.integer)
    block = child[2 * pr:2 * pr + 2, 2 * pc:2 * pc + 2]
    ax.add_patch(Rectangle((0, 0), 2, 2, fill=True, color=str(np.clip(
        (par[pr, pc] - vmin) / (vmax - vmin + 1e-12), 0, 1)), ec="tab:red", lw=3))
    for i in range(2):
        for j in range(2):
            g = np.clip((block[i, j] - vmin) / (vmax - vmin + 1e-12), 0, 1)
            ax.add_patch(Rectangle((3 + j, i), 1, 1, color=str(g), ec="tab:blue", lw=1.5))
            ax.text(3.5 + j, i + 0.5, f"{block[i, j]:.0f}", ha="center", va="center",
                    fontsize=7, color="tab:red")
    ax.text(1, 1, f"{par[pr, pc]:.1f}", ha="center", va="center", fontsize=8, color="tab:blue")
    ax.annotate("", xy=(3, 1), xytext=(2, 1), arrowprops=dict(arrowstyle="<-"))
    ax.set_xlim(-0.2, 5.2)
    ax.set_ylim(2.2, -0.2)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title("parent = mean of 4 sons", fontsize=8)
    return fig


def consolidation_spectra(signal, delta: float = 1.0, ax=None):
    """Fig. 3.36: |F(u)|, the two-point average's |H(u)| = |cos(pi u / u0)|, and |H F|.

    `signal` is a 1-D signal sampled at spacing `delta`; frequencies run from 0 to the
    Nyquist frequency u0 / 2 and beyond (the half that aliases after subsampling by 2 is
    shaded).
    """
    x = v.as_float_array(signal, "signal", ndim=1, min_shape=(4,))
    x = x - x.mean()
    N = len(x)
    u = np.fft.rfftfreq(N, d=delta)
    F = np.abs(np.fft.rfft(x))
    H = np.abs(pyramids.two_point_response(u, delta))
    fig, ax = _target(ax, size=(6.0, 3.6))
    top = float(F.max())
    ax.plot(u, F / top, color="0.6", lw=0.8, label="(a) |F(u)| of the signal")
    ax.plot(u, H, color="tab:orange", lw=2, label="(b) |H(u)| = |cos(pi u / u0)|")
    ax.plot(u, H * F / top, color="tab:blue", lw=0.8, label="(c) |H(u) F(u)|, averaged")
    u0 = 1.0 / delta
    ax.axvspan(u0 / 4, u0 / 2, color="tab:red", alpha=0.08,
               label="aliases after subsampling by 2")
    ax.set_xlim(0, u0 / 2)
    ax.set_yscale("log")
    ax.set_ylim(1e-3, 1.5)
    ax.set_xlabel("spatial frequency u (cycles / sample)")
    ax.set_ylabel("magnitude (relative)")
    ax.legend(fontsize=7, loc="lower left")
    return fig


def search_trace(image_, trace, n: int, truth=None, ax=None):
    """Algorithm 3.6: the regions searched at each level, drawn on the full-resolution input;
    a second panel zooms onto the three finest levels (omitted when `ax` is given)."""
    if ax is None:
        fig, axes = subplots(1, 2, size=(10, 5))
        axes = list(axes)
    else:
        fig, axes = ax.figure, [ax]
    colours = ["tab:purple", "tab:blue", "tab:green", "tab:orange", "tab:red", "tab:pink",
               "tab:olive"]
    boxes = []
    for lvl in trace["levels"]:
        s = 2 ** lvl["level"]
        r0, c0 = lvl["region"]
        boxes.append((lvl["level"], c0 * s - 0.5, r0 * s - 0.5, 2 * n * s))
    titles = ["regions searched per level", "zoom: the three finest levels"]
    for a, title in zip(axes, titles):
        image(image_, a, title=title)
        for (k, x0, y0, w), colour in zip(boxes, colours * 3):
            a.add_patch(Rectangle((x0, y0), w, w, fill=False, ec=colour, lw=1.5,
                                  label=f"level {k}"))
        if truth is not None:
            a.plot(truth[1], truth[0], "+", color="yellow", ms=14, mew=2, label="found")
    axes[0].legend(loc="lower right", fontsize=8)
    if len(axes) > 1 and len(boxes) >= 3:
        _, x0, y0, w = boxes[-3]
        axes[1].set_xlim(x0 - 0.1 * w, x0 + 1.1 * w)
        axes[1].set_ylim(y0 + 1.1 * w, y0 - 0.1 * w)
    return fig

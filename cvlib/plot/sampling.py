"""Figures for §2.2.6: tessellations, connectivity, distance contours and the sampling theorem.

Ballard & Brown §2.2.6, Figs. 2.11-2.15.
"""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Polygon

from .. import _validate as v
from ..sampling import grids as pixel_grids, theorem as sampling_theorem
from . import subplots

__all__ = ["tessellations", "connectivity", "metric_contours", "samples_1d",
           "replicated_spectra"]


def tessellations(n_rows: int = 4, n_cols: int = 6):
    """Fig. 2.11: rectangular, triangular and hexagonal tessellations of the plane.

    Ballard & Brown §2.2.6, Fig. 2.11.
    """
    fig, axes = subplots(1, 3, size=(11, 3.4))
    for ax, kind, title in zip(axes, ("square", "triangle", "hex"),
                               ("(a) rectangular", "(b) triangular", "(c) hexagonal")):
        cols = n_cols if kind != "triangle" else 2 * n_cols
        for k, p in enumerate(pixel_grids.tessellation_polygons(kind, n_rows, cols)):
            ax.add_patch(Polygon(p, closed=True, fc=("0.85" if k % 2 else "0.95"), ec="k", lw=0.8))
            ax.plot(*p.mean(0), "k.", ms=2)
        ax.autoscale()
        ax.set_aspect("equal")
        ax.set_title(title)
        ax.set_axis_off()
    return fig


def _grid(ax, img, labels=None, title=None):
    img = np.asarray(img)
    ax.imshow(img if labels is None else np.ma.masked_equal(labels, 0),
              cmap="gray_r" if labels is None else "tab10", vmin=0,
              vmax=1 if labels is None else 10, interpolation="nearest")
    if labels is not None:
        ax.imshow(np.ma.masked_equal(img.astype(int), 1), cmap="gray_r", vmin=0, vmax=3,
                  interpolation="nearest")
    r, c = img.shape
    for k in range(r + 1):
        ax.plot([-0.5, c - 0.5], [k - 0.5, k - 0.5], color="0.3", lw=0.8)
    for k in range(c + 1):
        ax.plot([k - 0.5, k - 0.5], [-0.5, r - 0.5], color="0.3", lw=0.8)
    ax.set_xlim(-0.5, c - 0.5)
    ax.set_ylim(r - 0.5, -0.5)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=9)


def connectivity(pattern=None):
    """Fig. 2.12: (a) a pixel's 4-neighbours, (b) its 8-neighbours, (c) the paradox figure, and
    its components under 4- and under 8-connectivity with the hole counts.

    Ballard & Brown §2.2.6, Fig. 2.12.
    """
    pat = pixel_grids.paradox_pattern(5) if pattern is None else \
        v.as_array(pattern, "pattern", ndim=2, dtype_kind="buif").astype(bool)
    fig, axes = subplots(1, 5, size=(13, 3))
    for ax, kind, title in ((axes[0], "4", "(a) 4-neighbours"), (axes[1], "8", "(b) 8-neighbours")):
        g = np.zeros((3, 3))
        for dr, dc in pixel_grids.neighbors(kind):
            g[1 + dr, 1 + dc] = 0.5
        g[1, 1] = 1
        _grid(ax, g, title=title)
    _grid(axes[2], pat, title="(c) a figure with a hole?")
    for ax, conn in ((axes[3], 4), (axes[4], 8)):
        lab, n = pixel_grids.label(pat, conn)
        holes = pixel_grids.count_holes(pat, conn)
        _grid(ax, pat, lab, title=f"{conn}-connected: {n} piece(s), {holes} hole(s)")
    return fig


def metric_contours(size: int = 101, levels=(10, 20, 30, 40)):
    """Fig. 2.13: equidistant contours about the centre for the Euclidean, city-block and
    chessboard metrics: a circle, a diamond and a square.

    Ballard & Brown §2.2.6, Eqs. (2.37)-(2.39), Fig. 2.13.
    """
    size = v.odd(size, "size", min=5)
    c = size // 2
    fig, axes = subplots(1, 3, size=(11, 3.8))
    for ax, metric in zip(axes, pixel_grids.METRICS):
        d = pixel_grids.distance_map((size, size), (c, c), metric)
        cs = ax.contour(np.arange(size) - c, c - np.arange(size), d, levels=list(levels),
                        colors="k", linewidths=1)
        ax.clabel(cs, fontsize=7)
        ax.set_aspect("equal")
        ax.set_title({"euclidean": "Euclidean (2.37)", "cityblock": "city block (2.38)",
                      "chessboard": "chessboard (2.39)"}[metric])
    return fig


def samples_1d(f, x0: float, x_range=(0.0, 2.0), ax=None):
    """Fig. 2.14: a one-dimensional image and its samples at spacing x0.

    Ballard & Brown §2.2.6, Fig. 2.14.
    """
    if not callable(f):
        raise TypeError(f"`f` must be a function, got {v.describe(f)}")
    x0 = v.positive(x0, "x0")
    lo, hi = v.pair(x_range, "x_range")
    x = np.linspace(lo, hi, 2001)
    xs = np.arange(np.ceil(lo / x0), np.floor(hi / x0) + 1) * x0
    fig, ax = (subplots(size=(6.5, 3.2)) if ax is None else (ax.figure, ax))
    ax.plot(x, f(x), color="k", lw=1, label="f(x)")
    ax.stem(xs, f(xs), basefmt=" ", linefmt="tab:red", markerfmt="o", label=f"samples, x0 = {x0:g}")
    ax.set_xlabel("x")
    ax.legend(fontsize=8)
    return fig


def replicated_spectra(x0: float = 1.0, widths=(0.8, 1.6), n_copies: int = 3):
    """Fig. 2.15: (a) a triangular spectrum inside +/- 1/(2 x0): the copies made by sampling
    do not overlap; (b) a wider one: they do; (c) what ideal low-pass reconstruction
    (x0 F_s G) recovers in case (b), against the true F.

    Ballard & Brown §2.2.6, Eqs. (2.44)-(2.46), Fig. 2.15.
    """
    x0 = v.positive(x0, "x0")
    u = np.linspace(-3.2 / x0, 3.2 / x0, 2001)
    nyq = 1 / (2 * x0)
    fig, axes = subplots(3, 1, size=(7, 7), sharex=True)
    for ax, wfac, title in ((axes[0], widths[0], "(a) band-limited: no overlap"),
                            (axes[1], widths[1], "(b) not band-limited: copies overlap")):
        W = wfac * nyq
        F = lambda s, W=W: np.clip(1 - np.abs(s) / W, 0, None)
        for k in range(-n_copies, n_copies + 1):
            ax.plot(u, F(u - k / x0) / x0, color="0.6", lw=0.8, ls="--")
        ax.plot(u, sampling_theorem.replicate_spectrum(F, u, x0, n_copies), color="k",
                label="F_s(u)")
        ax.axvspan(-nyq, nyq, color="tab:blue", alpha=0.1)
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=8, loc="upper right")
    W = widths[1] * nyq
    F = lambda s: np.clip(1 - np.abs(s) / W, 0, None)
    axes[2].plot(u, F(u), color="0.5", ls="--", label="F(u)")
    axes[2].plot(u, sampling_theorem.reconstructed_spectrum(F, u, x0, n_copies), color="k",
                 label="x0 F_s(u) G(u)")
    axes[2].axvspan(-nyq, nyq, color="tab:blue", alpha=0.1)
    axes[2].set_title("(c) reconstructed transform of (b): aliased", fontsize=9)
    axes[2].legend(fontsize=8, loc="upper right")
    axes[2].set_xlabel("u (pass band |u| < 1/(2 x0) shaded)")
    return fig

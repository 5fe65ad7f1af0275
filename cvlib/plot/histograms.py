"""Histogram figures (Ballard & Brown §3.2.2, Figs. 3.5-3.6)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..filtering import histograms as hist
from . import image, subplots

__all__ = ["histogram", "with_histogram", "equalization_basis"]


def histogram(h, ax=None, *, title=None, color="0.3", cumulative=False):
    """Bar plot of a histogram h(p); with `cumulative`, C(p) on a second axis."""
    h = v.as_float_array(h, "h", ndim=1)
    fig, ax = (subplots(size=(5.0, 2.8)) if ax is None else (ax.figure, ax))
    p = np.arange(len(h))
    ax.stairs(h, np.arange(len(h) + 1) - 0.5, fill=True, color=color)
    ax.set_xlim(-0.5, len(h) - 0.5)
    ax.set_xlabel("grey level p")
    ax.set_ylabel("h(p)")
    if cumulative:
        ax2 = ax.twinx()
        ax2.plot(p, np.cumsum(h) / h.sum(), color="tab:red")
        ax2.set_ylim(0, 1.02)
        ax2.set_ylabel("C(p)", color="tab:red")
    if title:
        ax.set_title(title)
    return fig


def with_histogram(images, levels=256, titles=None):
    """Each image beside its histogram, one row per image (Figs. 3.5 and 3.6(b))."""
    images = list(images.values()) if isinstance(images, dict) else list(images)
    titles = titles or [None] * len(images)
    fig, axes = subplots(len(images), 2, size=(9.0, 3.2 * len(images)), squeeze=False,
                         width_ratios=(1, 1.6))
    for (a, b), img, title in zip(axes, images, titles):
        image(img, a, title=title, vmin=0, vmax=levels - 1)
        histogram(hist.histogram(img, levels), b, cumulative=True)
    return fig


def equalization_basis(f, levels=256, interval=None):
    """Fig. 3.6(a): h(p), the mapping q(p) = (M-1) C(p), and an interval dp carried onto dq.

    Parameters
    ----------
    f : array_like of int
        Grey levels in [0, levels-1].
    interval : (p0, p1), optional
        The interval dp to follow (default: the 10 levels around the histogram's peak).
    """
    h = hist.histogram(f, levels)
    lut = hist.equalize_map(f, levels)
    if interval is None:
        peak = int(np.argmax(h))
        interval = (max(peak - 5, 0), min(peak + 5, levels - 1))
    p0, p1 = (v.integer(x, "interval") for x in interval)
    fig, axes = subplots(1, 2, size=(10.0, 3.6))
    histogram(h, axes[0], title="input histogram h(p)")
    axes[0].axvspan(p0 - 0.5, p1 + 0.5, color="tab:orange", alpha=0.35, label="dp")
    axes[0].legend()
    ax = axes[1]
    ax.plot(np.arange(levels), lut, color="tab:red", label="q(p) = (M-1) C(p)")
    ax.plot([0, levels - 1], [0, levels - 1], color="0.6", linestyle=":", label="identity")
    ax.axvspan(p0 - 0.5, p1 + 0.5, color="tab:orange", alpha=0.35)
    ax.axhspan(lut[p0] - 0.5, lut[p1] + 0.5, color="tab:green", alpha=0.35, label="dq")
    ax.set_xlabel("input grey level p")
    ax.set_ylabel("output grey level q")
    ax.set_xlim(0, levels - 1)
    ax.set_ylim(0, levels - 1)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("the mapping: steep where h(p) is large")
    return fig

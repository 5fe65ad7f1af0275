"""Figures for regions and blob colouring (Ballard & Brown §5.1-§5.2, Fig. 5.1)."""
from __future__ import annotations

import numpy as np
from matplotlib.patches import FancyArrowPatch, Rectangle

from .. import _validate as v
from . import PANEL, image, subplots

__all__ = ["label_numbers", "template", "blob_colouring", "partition", "label_colours",
           "crack_lines"]


def label_colours(labels, background=0, seed: int = 0):
    """An RGB image giving each label a distinct random colour (background black)."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    values, inverse = np.unique(lab, return_inverse=True)
    rng = np.random.default_rng(seed)
    colours = 0.25 + 0.7 * rng.random((len(values), 3))
    colours[values == background] = 0
    return colours[inverse].reshape(lab.shape + (3,))


def label_numbers(ax, labels, *, skip=0, fontsize=8, color="white"):
    """Write each pixel's label in its cell (for small label images)."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    for (r, c), value in np.ndenumerate(lab):
        if value != skip:
            ax.text(c, r, str(value), ha="center", va="center", fontsize=fontsize, color=color)


def template(ax=None):
    """Fig. 5.1: the L-shaped template x_U, x_L, x_C and the raster scan order."""
    fig, ax = (subplots(size=(PANEL, PANEL)) if ax is None else (ax.figure, ax))
    for r in range(3):
        for c in range(3):
            ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, edgecolor="0.7"))
    for (r, c), name, colour in (((0, 1), "$x_U$", "tab:blue"), ((1, 0), "$x_L$", "tab:blue"),
                                 ((1, 1), "$x_C$", "tab:red")):
        ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, facecolor=colour, alpha=0.35,
                               edgecolor="black", linewidth=2))
        ax.text(c, r, name, ha="center", va="center", fontsize=14)
    for r in (-0.95, 2.95):
        ax.add_patch(FancyArrowPatch((-0.4, r), (2.4, r), arrowstyle="-|>", mutation_scale=12,
                                     color="0.3"))
    ax.text(1, 3.35, "scan: left to right, top to bottom", ha="center", fontsize=9)
    ax.set_xlim(-0.6, 2.6)
    ax.set_ylim(3.6, -1.2)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title("L-shaped template")
    return fig


def blob_colouring(mask, provisional, labels, equivalences, *, axes=None):
    """Fig. 5.1: the template, the first scan's colours, and the resolved labels, numbered."""
    mask = v.as_array(mask, "mask", ndim=2, dtype_kind="biu")
    provisional = v.as_array(provisional, "provisional", ndim=2, dtype_kind="iu")
    labels = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    v.same_shape(("mask", mask), ("provisional", provisional), ("labels", labels))
    if axes is None:
        fig, axes = subplots(1, 4, size=(4 * PANEL, PANEL * 0.95))
    fig = axes[0].figure
    template(axes[0])
    image(mask, axes[1], title="binary image")
    image(label_colours(provisional), axes[2],
          title=f"first scan: {int(provisional.max())} colours")
    label_numbers(axes[2], provisional)
    image(label_colours(labels), axes[3],
          title=f"after resolving {len(equivalences)} equivalence(s): {int(labels.max())} blobs")
    label_numbers(axes[3], labels)
    return fig


def crack_lines(ax, labels, *, color="yellow", linewidth=1.2):
    """Draw the boundaries of a label image along its cracks (between pixels)."""
    from matplotlib.collections import LineCollection
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    r, c = np.nonzero(lab[:, :-1] != lab[:, 1:])             # vertical cracks, right of (r, c)
    vertical = np.stack([np.c_[c + 0.5, r - 0.5], np.c_[c + 0.5, r + 0.5]], axis=1)
    r, c = np.nonzero(lab[:-1] != lab[1:])                    # horizontal cracks, below (r, c)
    horizontal = np.stack([np.c_[c - 0.5, r + 0.5], np.c_[c + 0.5, r + 0.5]], axis=1)
    ax.add_collection(LineCollection(np.concatenate([vertical, horizontal]), colors=color,
                                     linewidths=linewidth))


def partition(labels, image_=None, ax=None, *, title=None, boundary="yellow", numbers=False,
              linewidth=None):
    """A partition drawn as its region boundaries (along the cracks) over the image.

    Without an image, each region gets a random colour.
    """
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    base = label_colours(lab, background=None) if image_ is None else np.asarray(image_, float)
    fig = image(base, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    width = linewidth if linewidth is not None else float(np.clip(200 / max(lab.shape), 0.4, 1.5))
    crack_lines(ax, lab, color=boundary, linewidth=width)
    if numbers:
        label_numbers(ax, lab, skip=None)
    return fig

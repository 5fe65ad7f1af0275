"""Figures for template matching and small numeric arrays (Ballard & Brown §3.2.1, §3.3)."""
from __future__ import annotations

import numpy as np
from matplotlib import colormaps

from .. import _validate as v
from . import draw_points, image, subplots

__all__ = ["matrix", "matrices", "masks", "match_maps"]


def matrix(arr, ax=None, *, title=None, fmt="{:g}", undefined=None, cmap="Greys",
           vmin=None, vmax=None, fontsize=10):
    """A small array drawn as a grid of cells with its numbers written in them.

    Parameters
    ----------
    arr : (M, N) array_like
    undefined : (M, N) bool array_like, optional
        Cells shown as "x" (e.g. correlation offsets that are not computed, Fig. 3.4).
    fmt : str or callable
        Format of each number.
    """
    a = v.as_float_array(arr, "arr", ndim=2)
    fig, ax = (subplots(size=(0.45 * a.shape[1] + 0.8, 0.45 * a.shape[0] + 0.7))
               if ax is None else (ax.figure, ax))
    und = np.zeros(a.shape, bool) if undefined is None else \
        v.as_array(undefined, "undefined", shape=a.shape, dtype_kind="b")
    shown = np.ma.masked_array(a, und)
    lim = np.max(np.abs(a[~und])) if (~und).any() else 1.0
    if vmin is None and vmax is None:
        vmin, vmax = (-lim, lim) if a[~und].min(initial=0) < 0 else (0, lim or 1)
    ax.imshow(shown, cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
    text = fmt.format if isinstance(fmt, str) else fmt
    for (r, c), val in np.ndenumerate(a):
        label = "x" if und[r, c] else text(val)
        shade = colormaps[cmap](np.clip((val - vmin) / ((vmax - vmin) or 1.0), 0, 1))
        light = not und[r, c] and 0.299 * shade[0] + 0.587 * shade[1] + 0.114 * shade[2] < 0.5
        ax.text(c, r, label, ha="center", va="center", fontsize=fontsize,
                color="white" if light else "black")
    ax.set_xticks(np.arange(a.shape[1] + 1) - 0.5, minor=True)
    ax.set_yticks(np.arange(a.shape[0] + 1) - 0.5, minor=True)
    ax.grid(which="minor", color="0.6", linewidth=0.5)
    ax.tick_params(which="both", length=0, labelbottom=False, labelleft=False)
    if title:
        ax.set_title(title, fontsize=fontsize + 1)
    return fig


def matrices(arrays, titles=None, *, fmt="{:g}", undefined=None, ncols=None, panel=2.3,
             fontsize=10, cmap="Greys"):
    """Several small arrays side by side (a dict title -> array, or a list with `titles`).

    `undefined` may be a dict title -> mask, applied to the matching array.
    """
    if isinstance(arrays, dict):
        titles = list(arrays) if titles is None else titles
        arrays = list(arrays.values())
    n = len(arrays)
    if n == 0:
        raise ValueError("`arrays` must hold at least one array")
    ncols = min(n, 4) if ncols is None else v.integer(ncols, "ncols", min=1)
    nrows = -(-n // ncols)
    fig, axes = subplots(nrows, ncols, size=(panel * ncols, panel * nrows), squeeze=False)
    for k, ax in enumerate(axes.ravel()):
        if k >= n:
            ax.set_axis_off()
            continue
        title = None if titles is None else titles[k]
        und = undefined.get(title) if isinstance(undefined, dict) else None
        matrix(arrays[k], ax, title=title, fmt=fmt, undefined=und, fontsize=fontsize, cmap=cmap)
    return fig


def masks(kernels, titles=None, *, fmt=None, ncols=None, panel=1.9, fontsize=9):
    """Operator masks as signed heat maps with their weights (Figs. 3.10, 3.13, 3.14).

    ``fmt=None`` prints integers as integers and other weights with two decimals.
    """
    if isinstance(kernels, dict):
        titles = list(kernels) if titles is None else titles
        kernels = list(kernels.values())
    kernels = [v.as_float_array(k, "kernels", ndim=2) for k in kernels]
    if fmt is None:
        fmt = lambda x: f"{x:.0f}" if float(x).is_integer() else f"{x:.2f}"
    return matrices(kernels, titles, fmt=fmt, ncols=ncols, panel=panel, fontsize=fontsize,
                    cmap="RdBu_r")


def match_maps(img, template, maps, *, peaks=None, best=None, suptitle=None):
    """An image, its template, and match maps (e.g. NCC, correlation) with their peaks.

    Parameters
    ----------
    img : (H, W) array_like
    template : (h, w) array_like
    maps : dict
        Title -> (H-h+1, W-w+1) map; each is drawn in image coordinates (the template's
        centre), so peaks line up with the objects.
    peaks : dict, optional
        Title -> (N, 2) (row, col) peak positions in map coordinates, marked with '+'.
    best : dict, optional
        Title -> 'max' or 'min': the best entry of that map is circled.

    Each map carries its colour bar, so its values (an NCC of 1, an SSD of 0) can be read.
    """
    img = v.as_image(img, "img")
    t = v.as_image(template, "template")
    n = 2 + len(maps)
    fig, axes = subplots(1, n, size=(3.0 * n, 3.2))
    image(img, axes[0], title="image")
    image(t, axes[1], title=f"template {t.shape[0]}x{t.shape[1]}")
    oy, ox = t.shape[0] // 2, t.shape[1] // 2
    for ax, (name, m) in zip(axes[2:], maps.items()):
        m = v.as_float_array(m, f"maps[{name!r}]", ndim=2)
        ext = (ox - 0.5, ox + m.shape[1] - 0.5, oy + m.shape[0] - 0.5, oy - 0.5)
        shown = ax.imshow(m, cmap="magma", extent=ext, interpolation="nearest")
        fig.colorbar(shown, ax=ax, shrink=0.7)
        ax.set_xlim(-0.5, img.shape[1] - 0.5)
        ax.set_ylim(img.shape[0] - 0.5, -0.5)
        ax.set_title(name)
        ax.set_axis_off()
        if peaks and name in peaks:
            draw_points(ax, np.asarray(peaks[name], float) + [oy, ox], color="tab:cyan")
        if best and name in best:
            k = np.argmax(m) if best[name] == "max" else np.argmin(m)
            r, c = np.unravel_index(k, m.shape)
            ax.scatter([c + ox], [r + oy], s=300, facecolors="none", edgecolors="lime",
                       linewidths=2)
    if suptitle:
        fig.suptitle(suptitle)
    return fig

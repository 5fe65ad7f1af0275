"""Plotting helpers that keep the book's cells short.

Every helper takes ``ax=None`` (or ``axes=None``), draws, and returns the
:class:`~matplotlib.figure.Figure`; none calls ``plt.show()``. Figures are built as plain
``Figure`` objects rather than through pyplot's global state, so a notebook cell that ends with
a helper call shows the figure exactly once, and nothing accumulates in memory.

Coordinates follow the library: images are ``f[row, col]`` and every point, line end or box
given to these helpers is in ``(row, col)`` order. matplotlib wants ``(x, y) = (col, row)``; the
helpers do that swap, so callers never do.

Topic-specific figures (accumulators, graphs, quadtrees ...) live in submodules,
``cvlib.plot.<topic>``, imported on first use.
"""
from __future__ import annotations

import importlib
import pkgutil

import matplotlib.pyplot as _plt
import numpy as np
from matplotlib.figure import Figure

from .. import _validate as v

__all__ = ["subplots", "image", "images", "overlay", "compare", "surface", "curves", "table",
           "draw_points", "draw_segments", "draw_contours", "draw_labels", "draw_boxes", "Table",
           "source"]

# Resolve pyplot's backend now: in a Jupyter kernel this is what installs the inline backend's
# display hooks, so that a returned Figure is shown as an image (pyplot resolves it lazily, and
# these helpers never go through pyplot's figure manager, which would otherwise trigger it).
_plt.switch_backend(_plt.get_backend())

#: Width of one image panel in inches; figures are sized from it so they are stable.
PANEL = 3.2


def subplots(nrows: int = 1, ncols: int = 1, *, size=None, squeeze: bool = True, **kwargs):
    """A new Figure with a grid of axes, outside pyplot (``size`` in inches, ``(w, h)``).

    Returns ``(fig, axes)`` like :func:`matplotlib.pyplot.subplots`.
    """
    nrows = v.integer(nrows, "nrows", min=1)
    ncols = v.integer(ncols, "ncols", min=1)
    if size is None:
        size = (PANEL * ncols, PANEL * nrows)
    fig = Figure(figsize=size, layout=kwargs.pop("layout", "constrained"))
    axes = fig.subplots(nrows, ncols, squeeze=squeeze, **kwargs)
    return fig, axes


def _target(ax, **kwargs):
    """(fig, ax): the given axes and its figure, or a new single-panel figure."""
    if ax is None:
        fig, ax = subplots(**kwargs)
        return fig, ax
    return ax.figure, ax


def _is_rgb(img: np.ndarray) -> bool:
    return img.ndim == 3 and img.shape[-1] in (3, 4)


def image(img, ax=None, *, title=None, cmap="gray", colorbar=False, vmin=None, vmax=None,
          axis_off=True, extent=None, **imshow_kwargs) -> Figure:
    """Show one image (grey, RGB, or boolean) with an optional title and colour bar.

    Grey images are shown without rescaling when ``vmin``/``vmax`` are given; otherwise
    matplotlib's min-max scaling applies. Pixel centres fall on integer (col, row) positions.
    """
    arr = v.as_array(img, "img", ndim=(2, 3))
    if arr.ndim == 3 and not _is_rgb(arr):
        raise ValueError(f"`img` must be (M, N) or (M, N, 3|4), got shape {arr.shape}")
    if arr.dtype == bool:
        arr = arr.astype(np.uint8)
        vmin, vmax = (0, 1) if vmin is None and vmax is None else (vmin, vmax)
    fig, ax = _target(ax)
    shown = ax.imshow(arr, cmap=None if _is_rgb(arr) else cmap, vmin=vmin, vmax=vmax,
                      interpolation=imshow_kwargs.pop("interpolation", "nearest"),
                      extent=extent, **imshow_kwargs)
    if title:
        ax.set_title(title)
    if colorbar and not _is_rgb(arr):
        fig.colorbar(shown, ax=ax, shrink=0.8)
    if axis_off:
        ax.set_axis_off()
    return fig


def images(imgs, titles=None, *, ncols=None, cmap="gray", colorbar=False, vmin=None, vmax=None,
           suptitle=None, axes=None, panel=PANEL, **imshow_kwargs) -> Figure:
    """Show a list of images in a grid, each with its title (a sequence or a dict of them).

    Parameters
    ----------
    imgs : sequence of ndarray, or dict mapping title -> ndarray
    titles : sequence of str, optional
    ncols : int, optional
        Columns of the grid (default: all in one row, up to 4 per row).
    cmap, colorbar, vmin, vmax
        As in :func:`image`; ``colorbar`` may be a list of booleans, one per image.
    """
    if isinstance(imgs, dict):
        titles = list(imgs) if titles is None else titles
        imgs = list(imgs.values())
    if isinstance(imgs, np.ndarray) and imgs.ndim == 2:
        imgs = [imgs]
    imgs = list(imgs)
    if not imgs:
        raise ValueError("`imgs` must hold at least one image, got an empty sequence")
    if titles is not None and len(titles) != len(imgs):
        raise ValueError(f"`titles` must have one entry per image ({len(imgs)}), "
                         f"got {len(titles)}")
    n = len(imgs)
    ncols = min(n, 4) if ncols is None else v.integer(ncols, "ncols", min=1)
    nrows = -(-n // ncols)
    if axes is None:
        fig, axs = subplots(nrows, ncols, size=(panel * ncols, panel * nrows), squeeze=False)
        axs = axs.ravel()
    else:
        axs = np.ravel(axes)
        fig = axs[0].figure
    bars = colorbar if isinstance(colorbar, (list, tuple)) else [colorbar] * n
    for k, img in enumerate(imgs):
        image(img, axs[k], title=None if titles is None else titles[k], cmap=cmap,
              colorbar=bars[k], vmin=vmin, vmax=vmax, **imshow_kwargs)
    for ax in axs[n:]:
        ax.set_axis_off()
    if suptitle:
        fig.suptitle(suptitle)
    return fig


def draw_points(ax, points, *, color="tab:red", marker="+", size=60, label=None, **kwargs):
    """Mark ``(row, col)`` points on `ax`."""
    pts = v.as_points(points, "points", min_count=0)
    ax.scatter(pts[:, 1], pts[:, 0], c=color, marker=marker, s=size, label=label, **kwargs)


def draw_segments(ax, segments, *, color="tab:red", linewidth=1.5, **kwargs):
    """Draw line segments given as ``(K, 2, 2)``: ``[[(r0, c0), (r1, c1)], ...]``."""
    seg = v.as_float_array(segments, "segments", ndim=3, nonempty=False)
    if seg.shape[1:] != (2, 2):
        raise ValueError(f"`segments` must have shape (K, 2, 2), got shape {seg.shape}")
    for (r0, c0), (r1, c1) in seg:
        ax.plot([c0, c1], [r0, r1], color=color, linewidth=linewidth, **kwargs)


def draw_contours(ax, contours, *, color="tab:orange", linewidth=1.5, level=0.5, **kwargs):
    """Draw contours: a boolean/label mask (its outline) or a list of ``(K, 2)`` (row, col) paths."""
    if isinstance(contours, np.ndarray) and contours.ndim == 2 and contours.shape[1] != 2:
        ax.contour(contours.astype(float), levels=[level], colors=[color],
                   linewidths=linewidth, **kwargs)
        return
    for path in contours:
        p = v.as_float_array(path, "contour", ndim=2)
        ax.plot(p[:, 1], p[:, 0], color=color, linewidth=linewidth, **kwargs)


def draw_labels(ax, labels, *, alpha=0.45, cmap="tab20", background=0):
    """Colour a label image over what `ax` shows (label `background` stays transparent)."""
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="biu")
    masked = np.ma.masked_equal(lab, background)
    ax.imshow(masked, cmap=cmap, alpha=alpha, interpolation="nearest")


def draw_boxes(ax, boxes, *, color="tab:cyan", linewidth=1.5, **kwargs):
    """Draw ``(min_row, min_col, max_row, max_col)`` boxes (regionprops' ``bbox`` order)."""
    from matplotlib.patches import Rectangle
    for r0, c0, r1, c1 in np.asarray(boxes, dtype=float).reshape(-1, 4):
        ax.add_patch(Rectangle((c0 - 0.5, r0 - 0.5), c1 - c0, r1 - r0, fill=False,
                               edgecolor=color, linewidth=linewidth, **kwargs))


def overlay(img, *, points=None, segments=None, contours=None, labels=None, boxes=None,
            ax=None, title=None, cmap="gray", **image_kwargs) -> Figure:
    """An image with results drawn on it: points, segments, contours, labels and boxes.

    All coordinates are ``(row, col)``; see :func:`draw_points` and friends for the shapes.
    """
    fig = image(img, ax, title=title, cmap=cmap, **image_kwargs)
    ax = fig.axes[0] if ax is None else ax
    if labels is not None:
        draw_labels(ax, labels)
    if contours is not None:
        draw_contours(ax, contours)
    if segments is not None:
        draw_segments(ax, segments)
    if boxes is not None:
        draw_boxes(ax, boxes)
    if points is not None:
        draw_points(ax, points)
    return fig


def compare(a, b, titles=("a", "b"), *, diff=True, cmap="gray", suptitle=None) -> Figure:
    """Two images side by side, and (if `diff`) their difference ``a - b`` with a colour bar."""
    a = v.as_float_array(a, "a", ndim=(2, 3))
    b = v.as_float_array(b, "b", ndim=(2, 3))
    panels, names = [a, b], list(titles)
    if diff:
        v.same_shape(("a", a), ("b", b))
        panels.append(a - b)
        names.append(f"{titles[0]} - {titles[1]}")
    fig = images(panels, names, cmap=cmap, suptitle=suptitle)
    if diff:
        ax = fig.axes[2]
        ax.images[0].set_cmap("RdBu_r")
        lim = float(np.max(np.abs(panels[2]))) or 1.0
        ax.images[0].set_clim(-lim, lim)
        fig.colorbar(ax.images[0], ax=ax, shrink=0.8)
    return fig


def surface(z, ax=None, *, stride=1, cmap="gray", elev=55, azim=-60, title=None,
            inset=None, zlabel="grey level") -> Figure:
    """A 2-D array drawn as a surface z = f(row, col), optionally with an image inset.

    Ballard & Brown Fig. 1.3 ("height instead of light") is drawn with it.
    """
    z = v.as_float_array(z, "z", ndim=2, min_shape=(2, 2))
    stride = v.integer(stride, "stride", min=1)
    if ax is None:
        fig = Figure(figsize=(6, 5), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    rows, cols = np.mgrid[0:z.shape[0], 0:z.shape[1]]
    ax.plot_surface(cols, rows, z, rstride=stride, cstride=stride, cmap=cmap, linewidth=0,
                    antialiased=False)
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x (column)")
    ax.set_ylabel("y (row)")
    ax.set_zlabel(zlabel)
    ax.invert_yaxis()
    if title:
        ax.set_title(title)
    if inset is not None:
        inset_ax = fig.add_axes((0.0, 0.68, 0.3, 0.3))
        image(inset, inset_ax)
    return fig


def curves(x, ys, ax=None, *, xlabel=None, ylabel=None, title=None, logx=False, logy=False,
           styles=None, legend=True) -> Figure:
    """Plot one or more curves against `x`; `ys` is a dict mapping label -> values."""
    x = v.as_float_array(x, "x", ndim=1)
    if not isinstance(ys, dict):
        ys = {None: ys}
    fig, ax = _target(ax, size=(5.5, 3.6))
    for k, (label, y) in enumerate(ys.items()):
        y = v.as_float_array(y, f"ys[{label!r}]", ndim=1)
        v.same_shape(("x", x), (f"ys[{label!r}]", y))
        style = {} if styles is None else styles[k]
        ax.plot(x, y, label=label, **style)
    ax.set_xscale("log" if logx else "linear")
    ax.set_yscale("log" if logy else "linear")
    if xlabel:
        ax.set_xlabel(xlabel)
    if ylabel:
        ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if legend and any(label is not None for label in ys):
        ax.legend()
    ax.grid(alpha=0.3)
    return fig


class Table:
    """A small table that renders as HTML/Markdown in a notebook and as aligned text elsewhere.

    The plain-text form is what nbval compares, so it is deterministic.
    """

    def __init__(self, rows, header, caption=None, floatfmt="{:.4g}"):
        self.header = [str(h) for h in header]
        self.rows = [[self._fmt(c, floatfmt) for c in row] for row in rows]
        for k, row in enumerate(self.rows):
            if len(row) != len(self.header):
                raise ValueError(f"row {k} of `rows` has {len(row)} cells, "
                                 f"the header has {len(self.header)}")
        self.caption = caption

    @staticmethod
    def _fmt(cell, floatfmt):
        if isinstance(cell, (float, np.floating)):
            return floatfmt.format(cell)
        return str(cell)

    def __repr__(self):
        widths = [max(len(r[i]) for r in [self.header] + self.rows) for i in range(len(self.header))]
        line = lambda cells: "  ".join(c.ljust(w) for c, w in zip(cells, widths)).rstrip()
        out = [] if self.caption is None else [self.caption]
        out += [line(self.header), line(["-" * w for w in widths])] + [line(r) for r in self.rows]
        return "\n".join(out)

    def _repr_markdown_(self):
        esc = lambda s: s.replace("|", "\\|")
        out = [] if self.caption is None else [f"**{self.caption}**", ""]
        out.append("| " + " | ".join(map(esc, self.header)) + " |")
        out.append("|" + "---|" * len(self.header))
        out += ["| " + " | ".join(map(esc, r)) + " |" for r in self.rows]
        return "\n".join(out)


class Source:
    """The source code of a cvlib function, shown as a highlighted block in a notebook."""

    def __init__(self, obj, steps=False):
        import inspect
        self.name = f"{obj.__module__}.{obj.__qualname__}"
        self.code = inspect.getsource(obj)
        if steps:
            lines = self.code.splitlines(keepends=True)
            head = next(k for k, line in enumerate(lines) if line.rstrip().endswith(":"))
            first = next((k for k, line in enumerate(lines) if "# Step" in line), None)
            if first is None:
                raise ValueError(f"`obj` ({self.name}) has no '# Step' comment to start from")
            indent = lines[first][:len(lines[first]) - len(lines[first].lstrip())]
            skipped = f"{indent}...  # docstring and argument checks: see the module\n"
            self.code = "".join(lines[:head + 1]) + skipped + "".join(lines[first:])

    def __repr__(self):
        return f"# {self.name}\n{self.code}"

    def _repr_markdown_(self):
        return f"`{self.name}`\n```python\n{self.code}```"


def source(obj, steps: bool = False) -> Source:
    """Show the source of `obj` (a cvlib function) in a notebook, instead of pasting a copy.

    ``steps=True`` shows the signature and then the body from its first ``# Step`` comment:
    the algorithm's steps without the docstring and the argument checks.
    """
    if not callable(obj):
        raise TypeError(f"`obj` must be a function or class, got {obj!r}")
    return Source(obj, steps=bool(steps))


def table(rows, header, caption=None, floatfmt="{:.4g}") -> Table:
    """Build a :class:`Table` (rows of cells under a header) for display in a notebook."""
    return Table(rows, header, caption=caption, floatfmt=floatfmt)


def _submodules():
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


def __getattr__(name):
    if name in _submodules():
        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'cvlib.plot' has no attribute {name!r}")


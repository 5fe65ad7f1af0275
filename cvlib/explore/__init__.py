"""Interactive explorers for the book: sliders that drive a figure (ipywidgets).

An explorer is one call in a notebook cell, e.g. ``cvlib.explore.imaging.perspective()``; the
cell is tagged ``nbval-ignore-output``. Topic explorers live in ``cvlib/explore/<topic>.py`` and
are built with :func:`interact`, which redraws a figure-returning function whenever a control
moves.

Stored outputs: the box an explorer returns offers, beside the live widget, a PNG of its figure
at the default values and a one-line text (MIME types ``image/png`` and ``text/plain`` in the
same output). JupyterLab with a kernel shows the widget; a stored notebook opened without one,
nbconvert and the static site show the default figure instead of "VBox(...)".

Speed (a control step should take at most 0.3 s, ``python -m bench --interaction``): the live
view is drawn at :data:`LIVE_DPI` (the stored default figure at the figure's own dpi); the
layout is computed once, at the default values, and kept for every later step; an explorer
whose ``plot`` takes a ``fig`` argument updates that figure's artists in place instead of
building a new one; and the PNG of every combination of control values already shown is kept
(:data:`CACHE_SIZE` of them), so going back to a value costs nothing.
"""
from __future__ import annotations

import importlib
import inspect
import pkgutil
from collections import OrderedDict

#: Resolution of the live view (the figure under the controls while a kernel runs); the stored
#: default figure (the book, the site) keeps the figure's own, 100 dpi.
LIVE_DPI = 72
#: How many rendered steps an explorer keeps, newest first (a PNG is 20-150 kB).
CACHE_SIZE = 48
#: The benchmark's A/B switch: True draws as before these speed-ups (a new figure per step,
#: laid out and drawn at full resolution as the inline backend draws it, nothing cached).
REBUILD_EVERY_STEP = False


def _png_bytes(fig, tight: bool = True, dpi=None, fast: bool = False, crop=None) -> bytes:
    """The figure as PNG bytes; ``tight`` crops as the notebook's inline backend does (one
    extra draw of the figure to measure it), ``crop`` (a Bbox in inches) to a known box
    instead; ``dpi`` overrides the figure's; ``fast`` trades a larger file for less zlib
    time (the live view's PNG goes only from the kernel to the browser)."""
    import io

    buf = io.BytesIO()
    box = crop if crop is not None else "tight" if tight else None
    fig.savefig(buf, format="png", bbox_inches=box,
                dpi="figure" if dpi is None else dpi,
                pil_kwargs={"compress_level": 1} if fast else None)
    return buf.getvalue()


def _png(fig) -> str:
    """The figure as a base64 PNG, drawn as the notebook's inline backend draws it."""
    import base64

    return base64.b64encode(_png_bytes(fig)).decode("ascii")


def _structure(fig) -> tuple:
    """What a layout depends on: each axes' kind and place in its grid."""
    def place(ax):
        spec = ax.get_subplotspec() if hasattr(ax, "get_subplotspec") else None
        return None if spec is None else (spec.get_geometry(), spec.rowspan, spec.colspan)
    return tuple((type(ax).__name__, ax.get_label(), place(ax)) for ax in fig.axes)


class _Layout:
    """The layout of a figure's first draw, kept for every later figure of the same structure.

    ``savefig`` draws a laid-out figure twice (once to lay it out), and a figure cropped to its
    tight box twice too (once to measure it); a figure whose axes are placed, with its engine
    removed and a fixed crop, once. The first figure of each structure is laid out (or
    measured) and remembered; later ones of that structure get its positions and crop.
    """

    def __init__(self):
        self.known = {}

    def freeze(self, fig):
        """Place `fig`'s axes as the first figure of its structure was; return the crop
        (``bbox_inches``) to draw it with."""
        key = _structure(fig)
        engine = fig.get_layout_engine() is not None
        if key not in self.known:
            if engine:
                fig.draw_without_rendering()      # runs the layout engine
                self.known[key] = ([ax.get_position(original=True) for ax in fig.axes], None)
            else:                                 # as the inline backend crops it
                from matplotlib.backends.backend_agg import FigureCanvasAgg
                renderer = FigureCanvasAgg(fig).get_renderer()
                fig.draw(renderer)
                box = fig.get_tightbbox(renderer).padded(0.1)
                self.known[key] = (None, box)
        positions, box = self.known[key]
        if engine:
            for ax, pos in zip(fig.axes, positions):
                ax.set_position(pos)
            fig.set_layout_engine(None)
        return box


def show_images(fig, imgs, titles, **kwargs):
    """The figure of ``cvlib.plot.images(imgs, titles, **kwargs)``, updated in place.

    With `fig` None it draws it; given the figure it drew for the same number of images, it
    puts the new arrays and titles into its panels (``set_data``; the colour scale follows the
    new data unless ``vmin``/``vmax`` fix it), which is what an explorer's ``plot(..., fig)``
    returns to be redrawn without building a figure.
    """
    import numpy as np

    from ..plot import images

    panels = [] if fig is None else [ax for ax in fig.axes if ax.images]
    if len(panels) != len(imgs):
        return images(imgs, titles, **kwargs)
    fixed = kwargs.get("vmin") is not None or kwargs.get("vmax") is not None
    for ax, img, title in zip(panels, imgs, titles):
        arr = np.asarray(img)
        shown = ax.images[0]
        boolean = arr.dtype == bool
        if boolean:
            arr = arr.astype(np.uint8)          # as cvlib.plot.image shows it (0 to 1)
        if arr.shape[:2] != shown.get_array().shape[:2]:
            shown.set_extent((-0.5, arr.shape[1] - 0.5, arr.shape[0] - 0.5, -0.5))
        shown.set_data(arr)
        if not fixed and not boolean:
            shown.autoscale()
        ax.set_title(title)
    return fig


def _explorer_class():
    import ipywidgets as w

    class Explorer(w.VBox):
        """The controls above the figure; stores the default figure for readers without a kernel."""

        _default_png = None

        def _repr_mimebundle_(self, **kwargs):
            data = super()._repr_mimebundle_(**kwargs) or {}
            data["text/plain"] = ("Interactive explorer (run this cell in JupyterLab to move "
                                  "its controls); the figure shows the default values.")
            if self._default_png is not None:
                data["image/png"] = self._default_png
            return data

        def cache_clear(self) -> None:
            """Forget the rendered steps (the next change of each control is drawn afresh)."""
            self._cache.clear()

    return Explorer


def _key(values: dict):
    """A hashable key of the control values (None if one of them is not hashable)."""
    try:
        key = tuple(sorted(values.items()))
        hash(key)
    except TypeError:
        return None
    return key


def interact(plot, **controls):
    """A widget box: the `controls` (ipywidgets) above the Figure that ``plot(**values)`` returns.

    Parameters
    ----------
    plot : callable
        Takes one keyword argument per control and returns a matplotlib Figure. If it also
        takes a ``fig`` argument, it is given the figure it returned last (None the first
        time) and may update that figure's artists in place and return it (``set_data``,
        ``set_ydata``, ``set_text`` ...), which is quicker than building a new one. ``plot``
        must depend on the control values only (its results are cached per combination).
    **controls : ipywidgets.ValueWidget
        e.g. ``focal=FloatSlider(min=10, max=100, value=50, description="f (mm)")``.

    Returns
    -------
    ipywidgets.VBox
        The controls and an Output area; the figure is redrawn on every change. Displayed
        without a kernel (stored output, the site), it shows the figure at the default values.
    """
    import base64

    import ipywidgets as w
    import matplotlib.pyplot as plt
    from IPython.display import Image, display

    if not callable(plot):
        raise TypeError(f"`plot` must be callable, got {plot!r}")
    for name, c in controls.items():
        if not isinstance(c, w.ValueWidget):
            raise TypeError(f"control `{name}` must be an ipywidgets value widget, got {c!r}")
    try:
        in_place = "fig" in inspect.signature(plot).parameters
    except (TypeError, ValueError):
        in_place = False
    out = w.Output()
    layout = _Layout()
    cache: OrderedDict = OrderedDict()
    state = {"fig": None, "default": None}

    def figure(values):
        if not in_place:
            return plot(**values)
        fig = plot(fig=state["fig"], **values)
        if fig is not state["fig"] and state["fig"] is not None:
            plt.close(state["fig"])
        state["fig"] = fig
        return fig

    def render(values):
        """The live view's image of `values` (from the cache when it was shown before)."""
        if REBUILD_EVERY_STEP:
            fig = plot(fig=None, **values) if in_place else plot(**values)
            if not hasattr(fig, "savefig"):
                return fig
            shown = Image(data=_png_bytes(fig, tight=fig.get_layout_engine() is None),
                          format="png")
            plt.close(fig)
            return shown
        key = _key(values)
        if key is not None and key in cache:
            cache.move_to_end(key)
            return cache[key]
        fig = figure(values)
        if not hasattr(fig, "savefig"):
            return fig                       # not a Figure: displayed as it is
        if state["default"] is None:         # the stored figure: full resolution, as inline
            state["default"] = _png_bytes(fig, tight=fig.get_layout_engine() is None)
        crop = layout.freeze(fig)
        shown = Image(data=_png_bytes(fig, tight=False, crop=crop, dpi=LIVE_DPI, fast=True),
                      format="png")
        if not in_place:
            plt.close(fig)
        if key is not None:
            cache[key] = shown
            while len(cache) > CACHE_SIZE:
                cache.popitem(last=False)
        return shown

    def redraw(*_):
        shown = render({name: c.value for name, c in controls.items()})
        out.clear_output(wait=True)
        with out:
            display(shown)

    for c in controls.values():
        c.observe(redraw, names="value")
    redraw()
    # wrap the controls onto several rows rather than squeezing sliders to nothing
    row = w.HBox(list(controls.values()), layout=w.Layout(flex_flow="row wrap"))
    box = _explorer_class()([row, out])
    box._cache = cache
    box._default_png = (None if state["default"] is None
                        else base64.b64encode(state["default"]).decode("ascii"))
    box.add_class("cvlib-explorer")
    return box


def __getattr__(name):
    names = [m.name for m in pkgutil.iter_modules(__path__)]
    if name in names:
        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'cvlib.explore' has no attribute {name!r}")

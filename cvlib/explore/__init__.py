"""Interactive explorers for the book: sliders that drive a figure (ipywidgets).

An explorer is one call in a notebook cell, e.g. ``cvlib.explore.imaging.perspective()``; the
cell is tagged ``nbval-ignore-output``. Topic explorers live in ``cvlib/explore/<topic>.py`` and
are built with :func:`interact`, which redraws a figure-returning function whenever a control
moves.

Stored outputs: the box an explorer returns offers, beside the live widget, a PNG of its figure
at the default values and a one-line text (MIME types ``image/png`` and ``text/plain`` in the
same output). JupyterLab with a kernel shows the widget; a stored notebook opened without one,
nbconvert and the static site show the default figure instead of "VBox(...)".
"""
from __future__ import annotations

import importlib
import pkgutil


def _png_bytes(fig, tight: bool = True) -> bytes:
    """The figure as PNG bytes; ``tight`` crops as the notebook's inline backend does (one
    extra draw of the figure to measure it)."""
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight" if tight else None)
    return buf.getvalue()


def _png(fig) -> str:
    """The figure as a base64 PNG, drawn as the notebook's inline backend draws it."""
    import base64

    return base64.b64encode(_png_bytes(fig)).decode("ascii")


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

    return Explorer


def interact(plot, **controls):
    """A widget box: the `controls` (ipywidgets) above the Figure that ``plot(**values)`` returns.

    Parameters
    ----------
    plot : callable
        Takes one keyword argument per control and returns a matplotlib Figure.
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
    out = w.Output()

    last = {}

    def redraw(*_):
        fig = plot(**{name: c.value for name, c in controls.items()})
        # one draw, not the inline backend's two (it measures a tight box first): a figure
        # with a layout engine already fits its canvas; closed, so pyplot keeps no stale copies
        shown = fig
        if hasattr(fig, "savefig"):
            shown = Image(data=_png_bytes(fig, tight=fig.get_layout_engine() is None),
                          format="png")
            last["png"] = shown.data
            plt.close(fig)
        out.clear_output(wait=True)
        with out:
            display(shown)
        return fig

    for c in controls.values():
        c.observe(redraw, names="value")
    redraw()
    # wrap the controls onto several rows rather than squeezing sliders to nothing
    row = w.HBox(list(controls.values()), layout=w.Layout(flex_flow="row wrap"))
    box = _explorer_class()([row, out])
    box._default_png = (base64.b64encode(last["png"]).decode("ascii") if "png" in last
                        else None)
    box.add_class("cvlib-explorer")
    return box


def __getattr__(name):
    names = [m.name for m in pkgutil.iter_modules(__path__)]
    if name in names:
        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'cvlib.explore' has no attribute {name!r}")

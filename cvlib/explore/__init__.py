"""Interactive explorers for the book: sliders that drive a figure (ipywidgets).

An explorer is one call in a notebook cell, e.g. ``cvlib.explore.imaging.perspective()``; the
cell is tagged ``nbval-ignore-output`` and a static figure stays beside it, so the book reads
without a kernel. Topic explorers live in ``cvlib/explore/<topic>.py`` and are built with
:func:`interact`, which redraws a figure-returning function whenever a control moves.
"""
from __future__ import annotations

import importlib
import pkgutil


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
        The controls and an Output area; the figure is redrawn on every change.
    """
    import ipywidgets as w
    from IPython.display import display

    if not callable(plot):
        raise TypeError(f"`plot` must be callable, got {plot!r}")
    out = w.Output()

    def redraw(*_):
        fig = plot(**{name: c.value for name, c in controls.items()})
        out.clear_output(wait=True)
        with out:
            display(fig)

    for c in controls.values():
        c.observe(redraw, names="value")
    redraw()
    # wrap the controls onto several rows rather than squeezing sliders to nothing
    row = w.HBox(list(controls.values()), layout=w.Layout(flex_flow="row wrap"))
    box = w.VBox([row, out])
    box.add_class("cvlib-explorer")
    return box


def __getattr__(name):
    names = [m.name for m in pkgutil.iter_modules(__path__)]
    if name in names:
        module = importlib.import_module(f".{name}", __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'cvlib.explore' has no attribute {name!r}")

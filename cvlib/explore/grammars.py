"""Explorers for §6.3: step through grammar derivations (shape, reptile, array grammars)."""
from __future__ import annotations

import numpy as np

from . import interact


def hexagon_growth(region=(-1, -1, 9, 9)):
    """Step through the hexagon grammar's derivation (Eq. 6.1, Fig. 6.8): rule applications
    and the marker order (first-in first-out or random)."""
    import ipywidgets as w
    from ..grammars import hexagon_grammar
    from ..plot.grammars import shape_elements
    g = hexagon_grammar()

    def plot(steps, order, seed):
        shape = g.generate(max_steps=steps, region=region, order=order, seed=seed)
        n = sum(e.kind == "terminal" for e in shape)
        fig = shape_elements(shape, title=f"{steps} rule applications: {n} hexagons, "
                             f"{len(shape) - n} markers")
        fig.axes[0].set_xlim(region[0] - 1, region[2] + 1)
        fig.axes[0].set_ylim(region[1] - 1, region[3] + 1)
        return fig

    return interact(plot, steps=w.IntSlider(value=12, min=0, max=150, description="steps"),
                    order=w.Dropdown(options=["fifo", "random"], value="fifo",
                                     description="order"),
                    seed=w.IntSlider(value=0, min=0, max=20, description="seed"))


def reptile_growth():
    """Run the stochastic reptile grammar (Fig. 6.10): split probability and seed."""
    import ipywidgets as w
    from ..grammars import reptile, reptile_derivation
    from ..plot.grammars import reptile_polygons

    def plot(p_split, seed, cols):
        d = reptile_derivation(rows=6, cols=cols, p_split=p_split, seed=seed)
        rep = reptile(rows=6, cols=cols, splits=d["splits"])
        return reptile_polygons(rep, title=f"{len(d['splits'])} split(s): {d['splits']}",
                                dual=True)

    return interact(plot, p_split=w.FloatSlider(value=0.1, min=0, max=0.5, step=0.02,
                                                description="p_split"),
                    seed=w.IntSlider(value=0, min=0, max=30, description="seed"),
                    cols=w.IntSlider(value=14, min=4, max=24, description="columns"))


def array_grammar_steps():
    """Step through an array grammar run (§6.3.4): the checkerboard or the herringbone's
    level-1 flood, sequentially or in parallel."""
    import ipywidgets as w
    from ..grammars import checkerboard_grammar, herringbone_level1_grammar
    from ..plot.grammars import symbol_grid
    grammars = {"checkerboard": checkerboard_grammar(),
                "herringbone level 1": herringbone_level1_grammar()}

    colors = {"0": "#222222", "1": "#f4f4f4", "b": "#ffffff", "S": "#f2c14e", "a": "#8fb8de"}

    def plot(grammar, mode, steps, seed_row, seed_col, fig=None):
        arr = np.full((8, 8), "b")
        arr[seed_row, seed_col] = "S"
        out, n = grammars[grammar].run(arr, mode=mode, max_steps=steps)
        done = "done" if not grammars[grammar].occurrences(out) else "running"
        title = f"{grammar}, {mode}: {n} step(s), {done}"
        if fig is None:
            return symbol_grid(out, title=title, colors=colors)
        ax = fig.axes[0]                  # one cell and one label per symbol, in raster order
        for cell, label, s in zip(ax.patches, ax.texts, out.ravel()):
            cell.set_facecolor(colors.get(str(s), "#dddddd"))
            label.set_text("#" if s == "b" else str(s))
            label.set_color("white" if str(s) == "0" else "black")
        ax.set_title(title, fontsize=10)
        return fig

    return interact(plot, grammar=w.Dropdown(options=list(grammars), description="grammar"),
                    mode=w.Dropdown(options=["parallel", "sequential"], description="mode"),
                    steps=w.IntSlider(value=3, min=0, max=64, description="steps"),
                    seed_row=w.IntSlider(value=0, min=0, max=7, description="S row"),
                    seed_col=w.IntSlider(value=0, min=0, max=7, description="S col"))

"""Explorer for §3.5.2: move the light source in gradient space and watch R(p, q) and a sphere."""
from __future__ import annotations

import numpy as np

from ..imaging import reflectance as rf
from ..data.shaded_surfaces import lambert_sphere
from ..plot import image, subplots
from ..plot import shading as shading_plots
from . import interact


def light_source():
    """Sliders for the source gradient (ps, qs), the model and the specular parameters.

    Once a control moves, R(p, q) is contoured from 201 x 201 samples instead of the stored
    figure's 401 x 401 (the same contours at the live view's resolution, in a third of the
    time)."""
    import ipywidgets as w

    def plot(ps, qs, model, s, n, fig=None):
        sphere = lambert_sphere((96, 96), radius=44, source=(ps, qs))
        img = rf.render(sphere.normals, rf.source_direction(ps, qs),
                        mask=sphere.mask, model=model, **({"s": s, "n": n}
                                                          if model == "matte_specular" else {}))
        if fig is None:
            fig, axes = subplots(1, 2, size=(8.8, 4.2))
            image(img, axes[1], title="a sphere under this source", vmin=0, vmax=1)
        else:                             # keep the axes; redraw the contours into the left
            axes = fig.axes[:2]
            for group in ("collections", "lines", "texts"):   # a contour takes its labels
                for artist in list(getattr(axes[0], group)):
                    artist.remove()
            axes[0].get_legend().remove()
            axes[1].images[0].set_data(img)
        shading_plots.reflectance_map(ps, qs, model=model, extent=2.5, ax=axes[0], s=s, n=n,
                                      samples=401 if fig is None else 201)
        return fig

    return interact(
        plot,
        ps=w.FloatSlider(value=0.7, min=-2.0, max=2.0, step=0.1, description="p_s"),
        qs=w.FloatSlider(value=0.3, min=-2.0, max=2.0, step=0.1, description="q_s"),
        model=w.Dropdown(options=["lambert", "matte_specular"], value="lambert",
                         description="model"),
        s=w.FloatSlider(value=0.5, min=0.0, max=1.0, step=0.05, description="s"),
        n=w.IntSlider(value=10, min=1, max=60, description="n"),
    )

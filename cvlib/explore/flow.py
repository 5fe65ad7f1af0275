"""Explorer for §3.6.2: Horn-Schunck's smoothness weight and number of iterations."""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from .. import flow
from ..data.moving_patterns import rotating_sphere, translating_pattern
from ..plot import image, subplots
from ..plot import flow as flow_plots
from . import interact


@lru_cache(maxsize=2)
def _scene(name):
    if name == "rotating sphere":
        s = rotating_sphere((96, 96), radius=36, n_frames=2)
        return s["frames"], s["u_cube"], s["v_cube"], s["mask_cube"]
    frames = translating_pattern((64, 64), 2, velocity=(0.6, -0.4), kind="texture")
    shape = (63, 63)
    return frames, np.full(shape, 0.6), np.full(shape, -0.4), np.ones(shape, bool)


def horn_schunck():
    """Sliders: log10 of lambda, the number of iterations, the averaging kernel and the scene."""
    import ipywidgets as w

    def plot(log_lam, n_iter, avg, scene):
        frames, ut, vt, mask = _scene(scene)
        u, v = flow.horn_schunck(frames[0], frames[1], lam=10 ** log_lam, n_iter=n_iter,
                                 avg=avg)
        err = flow.endpoint_error(u, v, ut, vt)
        fig, axes = subplots(1, 2, size=(8.4, 4.0))
        flow_plots.flow_field(u, v, frames[0][:-1, :-1], step=5, ax=axes[0], offset=0.5,
                              title=f"lambda = {10 ** log_lam:.3g}, {n_iter} iterations")
        image(np.where(mask, err, 0), axes[1], colorbar=True, cmap="magma",
              title=f"|error|: mean {err[mask].mean():.3f} px/frame")
        return fig

    return interact(
        plot,
        log_lam=w.FloatSlider(value=-1.0, min=-2.5, max=0.5, step=0.1, description="log10 λ",
                              continuous_update=False),
        n_iter=w.IntSlider(value=100, min=0, max=600, step=10, description="iterations",
                            continuous_update=False),
        avg=w.Dropdown(options=["hs", "four"], value="hs", description="u_av kernel"),
        scene=w.Dropdown(options=["rotating sphere", "translating texture"],
                         value="rotating sphere", description="scene"),
    )

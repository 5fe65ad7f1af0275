"""Explorer for §3.7.1: pyramid levels, with and without the averaging that limits aliasing."""
from __future__ import annotations

import numpy as np

from .. import data, pyramids
from ..plot import image, subplots
from . import interact


def levels():
    """Sliders: the pyramid level and the image; consolidated vs plainly subsampled."""
    import ipywidgets as w

    def plot(level, name):
        f = np.asarray(data.load(name), float)
        if f.ndim == 3:
            f = f[..., :3] @ np.array([0.2125, 0.7154, 0.0721])
        pyr = pyramids.build(f)
        level = min(level, len(pyr) - 1)
        step = 2 ** level
        fig, axes = subplots(1, 2, size=(8.0, 4.2))
        image(pyr[level], axes[0], title=f"consolidated, level {level} "
              f"({pyr[level].shape[0]}x{pyr[level].shape[1]})")
        image(f[::step, ::step], axes[1], title="every 2^k-th pixel (no averaging): aliases")
        return fig

    return interact(
        plot,
        level=w.IntSlider(value=2, min=0, max=8, description="level k"),
        name=w.Dropdown(options=["brick", "camera", "grass", "coins", "text"], value="brick",
                        description="image"),
    )

"""Explorer: template matching on a patch you choose (Ballard & Brown §3.2.1, Figs. 3.3-3.4)."""
from __future__ import annotations

import numpy as np

from ..matching import correlation as cor
from .. import data
from ..plot.matching import match_maps
from . import interact


def template_matching(image: str = "camera", downsample: int = 2):
    """Sliders for the template's position and size; the NCC, raw-correlation and SSD maps.

    The template is cut from the image itself (so a perfect match exists); add noise or change
    the gain of the *image* to see which measures keep their peak on the right place.
    """
    import ipywidgets as w
    img = np.asarray(data.load(image), float)
    if img.ndim == 3:
        img = img[..., :3].mean(axis=2)
    img = img[::downsample, ::downsample]
    h, wd = img.shape
    noise_rng = np.random.default_rng(0).normal(size=img.shape)

    def plot(row, col, size, noise, gain_ramp):
        ramp = 1 + gain_ramp * np.linspace(-1, 1, wd)[None, :]
        scene = img * ramp + noise * noise_rng
        r, c = min(row, h - size), min(col, wd - size)
        t = img[r:r + size, c:c + size]
        maps = {"NCC": cor.ncc_map(scene, t, method="fft"),
                "raw correlation": cor.correlate_map(scene, t, method="fft"),
                "SSD": cor.ssd_map(scene, t)}
        return match_maps(scene, t, maps, best={"NCC": "max", "raw correlation": "max",
                                                "SSD": "min"},
                          suptitle=f"template at ({r}, {c}); the circles mark each map's best")

    return interact(
        plot,
        row=w.IntSlider(min=0, max=h - 8, value=100, description="row"),
        col=w.IntSlider(min=0, max=wd - 8, value=110, description="col"),
        size=w.IntSlider(min=7, max=63, step=2, value=25, description="size"),
        noise=w.FloatSlider(min=0, max=80, value=0, description="noise σ"),
        gain_ramp=w.FloatSlider(min=0, max=0.8, value=0, description="lighting ramp"))

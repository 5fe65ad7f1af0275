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

    best = {"NCC": "max", "raw correlation": "max", "SSD": "min"}

    def plot(row, col, size, noise, gain_ramp, fig=None):
        ramp = 1 + gain_ramp * np.linspace(-1, 1, wd)[None, :]
        scene = img * ramp + noise * noise_rng
        r, c = min(row, h - size), min(col, wd - size)
        t = img[r:r + size, c:c + size]
        maps = {"NCC": cor.ncc_map(scene, t, method="fft"),
                "raw correlation": cor.correlate_map(scene, t, method="fft"),
                "SSD": cor.ssd_map(scene, t)}
        suptitle = f"template at ({r}, {c}); the circles mark each map's best"
        if fig is None:
            return match_maps(scene, t, maps, best=best, suptitle=suptitle)
        axes = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
        for ax, arr in zip(axes[:2], (scene, t)):
            ax.images[0].set_data(arr)
            ax.images[0].set_extent((-0.5, arr.shape[1] - 0.5, arr.shape[0] - 0.5, -0.5))
            ax.images[0].autoscale()
        axes[1].set_title(f"template {size}x{size}")
        oy = ox = size // 2
        for ax, (name, m) in zip(axes[2:], maps.items()):
            ax.images[0].set_data(m)
            ax.images[0].set_extent((ox - 0.5, ox + m.shape[1] - 0.5, oy + m.shape[0] - 0.5,
                                     oy - 0.5))
            ax.images[0].autoscale()
            k = np.argmax(m) if best[name] == "max" else np.argmin(m)
            rr, cc = np.unravel_index(k, m.shape)
            ax.collections[0].set_offsets([[cc + ox, rr + oy]])
            ax.set_xlim(-0.5, wd - 0.5)
            ax.set_ylim(h - 0.5, -0.5)
        fig.suptitle(suptitle)
        return fig

    return interact(
        plot,
        row=w.IntSlider(min=0, max=h - 8, value=100, description="row"),
        col=w.IntSlider(min=0, max=wd - 8, value=110, description="col"),
        size=w.IntSlider(min=7, max=63, step=2, value=25, description="size"),
        noise=w.FloatSlider(min=0, max=80, value=0, description="noise σ"),
        gain_ramp=w.FloatSlider(min=0, max=0.8, value=0, description="lighting ramp"))

"""Explorers for local edges (Ballard & Brown §3.3): the operators and their thresholds, and the
iterations of edge relaxation."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import data
from ..edges import relaxation as edge_relaxation, operators as edges
from ..edges.cracks import crack_edges
from ..edges.evaluation import edge_magnitude
from ..plot.cracks import relaxation_history
from . import interact, show_images

_IMAGES = ("camera", "coins", "brick", "text", "moon")


def _grey(name, size=256):
    img = np.asarray(data.load(name), float)
    if img.ndim == 3:
        img = img[..., :3].mean(axis=2)
    return img[:size, :size]


def operators():
    """Choose an image, an operator (Figs. 3.10, 3.13, 3.14), noise and a percentile threshold
    (§3.3.2); see the magnitude and the thresholded edge map."""
    import ipywidgets as w

    def plot(image, operator, noise, percentile, fig=None):
        f = _grey(image) + noise * np.random.default_rng(0).normal(size=(256, 256))
        mag, _ = edge_magnitude(f, operator)
        edge_map = edges.threshold(mag, percentile=percentile)
        return show_images(fig, [f, mag, edge_map], [image, f"{operator} magnitude",
                           f"top {100 - percentile:.0f}% ({edge_map.sum()} px)"])

    return interact(
        plot,
        image=w.Dropdown(options=_IMAGES, value="camera"),
        operator=w.Dropdown(options=("difference", "roberts", "prewitt", "sobel", "kirsch",
                                     "frei_chen"), value="sobel", description="operator"),
        noise=w.FloatSlider(min=0, max=60, value=0, description="noise σ"),
        percentile=w.FloatSlider(min=50, max=99.5, step=0.5, value=90, description="percentile"))


def relaxation():
    """Edge relaxation (Algorithm 3.1) on the blocks scene or a coins crop: move through the
    iterations and change q, delta and the noise to see when gaps close and when texture
    grows."""
    import ipywidgets as w

    def plot(scene, noise, q, delta, iteration):
        if scene == "blocks":
            d = data.relaxation_blocks(noise=noise)
            f = d["image"]
            cracks = crack_edges(f)
        else:
            f = _grey("coins")[10:138, 10:138]
            f = ndi.gaussian_filter(f + noise * 255 * np.random.default_rng(0).normal(size=f.shape), 1)
            cracks = edge_relaxation.thin_cracks(*crack_edges(f))
        top = max(cracks[0].max(), cracks[1].max()) or 1.0
        _, _, hist = edge_relaxation.relax(cracks=(cracks[0] / top, cracks[1] / top), q=q,
                                           delta=delta, n_iter=iteration, tol=0.0,
                                           return_history=True)
        return relaxation_history(hist, (0, len(hist) - 1), f)

    return interact(
        plot,
        scene=w.Dropdown(options=("blocks", "coins"), value="blocks"),
        noise=w.FloatSlider(min=0, max=0.03, step=0.0025, value=0.005, readout_format=".4f",
                            description="noise σ"),
        q=w.FloatSlider(min=0.05, max=0.8, step=0.05, value=0.1, description="q"),
        delta=w.FloatSlider(min=0.05, max=0.5, step=0.05, value=0.2, description="δ"),
        iteration=w.IntSlider(min=0, max=10, value=5, description="iterations"))

"""Explorers for §2.2.6: spatial and grey-level resolution, and aliasing.

Ballard & Brown §2.2.6, Figs. 2.9, 2.10.
"""
from __future__ import annotations

from . import interact, show_images

__all__ = ["resolution", "aliasing"]


def resolution(img=None):
    """Choose the number of samples N, the bits per sample m and the resampling method.

    Ballard & Brown §2.2.6, Figs. 2.9 and 2.10.
    """
    import ipywidgets as w
    import numpy as np
    from .. import data
    from ..sampling import digital as sampling
    from ..plot import image
    from .. import _validate as v
    if img is not None:
        v.as_image(img, "img")                   # checked; its dtype is kept (bits)
    img = data.camera() if img is None else np.asarray(img)

    def show(N, bits, method, fig=None):
        small = sampling.resample_to(img.astype(float), N, method)
        q = sampling.quantize(small / 255.0, bits, "stretch")
        title = f"N = {N}, m = {bits} bits ({sampling.storage_bytes(N, bits)} bytes)"
        if fig is None:
            return image(q, title=title, vmin=0, vmax=1)
        return show_images(fig, [q], [title], vmin=0, vmax=1)
    return interact(show,
                    N=w.SelectionSlider(options=[16, 32, 64, 128, 256, 512], value=64,
                                        description="N"),
                    bits=w.IntSlider(value=8, min=1, max=8, description="bits m"),
                    method=w.Dropdown(options=["mean", "decimate"], value="mean",
                                      description="method"))


def aliasing():
    """Subsample a zone plate by a factor, with or without blurring first.

    Ballard & Brown §2.2.6 (aliasing and pre-blurring).
    """
    import ipywidgets as w
    from .. import data
    from ..sampling import digital as sampling
    zp = data.zone_plate(size=512)

    def show(factor, prefilter, fig=None):
        pf = None if prefilter == "none" else prefilter
        out = sampling.downsample(zp, factor, "decimate", prefilter=pf)
        return show_images(fig, [zp, sampling.replicate(out, factor)],
                           ["zone plate", f"every {factor}th sample, prefilter {prefilter}"])
    return interact(show,
                    factor=w.IntSlider(value=4, min=1, max=16, description="factor"),
                    prefilter=w.Dropdown(options=["none", "gaussian", "box"], value="none",
                                         description="prefilter"))

"""Explorer for §2.2.4: filtering an image in the Fourier domain.

Ballard & Brown §2.2.4, Fig. 2.5.
"""
from __future__ import annotations

from . import interact
from .. import _validate as _v

__all__ = ["filtering"]


def filtering(img=None):
    """Choose a filter (low-pass, high-pass, high emphasis), its kind and cut-off, and see the
    filtered image beside its log power spectrum.

    Ballard & Brown §2.2.4, Fig. 2.5.
    """
    import ipywidgets as w
    import numpy as np

    from .. import data
    from ..fourier import filters as ff
    from ..plot.fourier import spectra
    img = data.camera()[::2, ::2].astype(float) if img is None else _v.as_image(img, "img")

    def show(filter, kind, cutoff):
        if filter == "low-pass":
            out = ff.lowpass(img, cutoff, kind)
        elif filter == "high-pass":
            out = ff.highpass(img, cutoff, kind)
        else:
            out = ff.high_emphasis(img, cutoff, 3.0, kind)
        return spectra([img, out], ["image", f"{filter}, {kind}, {cutoff:.3f}"], ncols=2)
    return interact(show,
                    filter=w.Dropdown(options=["low-pass", "high-pass", "high emphasis"],
                                      value="low-pass", description="filter"),
                    kind=w.Dropdown(options=list(ff.KINDS), value="gaussian", description="kind"),
                    cutoff=w.FloatSlider(value=0.05, min=0.005, max=0.5, step=0.005,
                                         description="cut-off", readout_format=".3f"))

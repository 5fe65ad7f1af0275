"""Explorer: histogram equalisation (Ballard & Brown §3.2.2, Figs. 3.5-3.6)."""
from __future__ import annotations

import numpy as np

from .. import data
from ..filtering import histograms as hist
from ..plot.histograms import with_histogram
from . import interact


def equalization():
    """Pick an image, the number of grey levels and the mapping; see the image and histogram
    before and after equalisation."""
    import ipywidgets as w

    def plot(image, levels, method):
        img = np.asarray(data.load(image))
        if img.ndim == 3:
            img = img[..., :3].mean(axis=2).astype(np.uint8)
        f = (img.astype(int) * levels) // 256
        return with_histogram([f, hist.equalize(f, levels, method)], levels,
                              titles=[f"{image}, {levels} levels", f"equalised ({method})"])

    return interact(
        plot,
        image=w.Dropdown(options=["moon", "camera", "coins", "page", "text"], value="moon"),
        levels=w.Dropdown(options=[256, 64, 16, 4], value=256, description="levels"),
        method=w.Dropdown(options=["book", "opencv"], value="book", description="mapping"))

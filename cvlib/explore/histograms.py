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

    def plot(image, levels, method, fig=None):
        img = np.asarray(data.load(image))
        if img.ndim == 3:
            img = img[..., :3].mean(axis=2).astype(np.uint8)
        f = (img.astype(int) * levels) // 256
        shown = [f, hist.equalize(f, levels, method)]
        titles = [f"{image}, {levels} levels", f"equalised ({method})"]
        if fig is None:
            return with_histogram(shown, levels, titles=titles)
        pictures, bars, curves = fig.axes[0:4:2], fig.axes[1:4:2], fig.axes[4:6]
        for a, b, c, g, title in zip(pictures, bars, curves, shown, titles):
            a.images[0].set_data(g)
            a.images[0].set_extent((-0.5, g.shape[1] - 0.5, g.shape[0] - 0.5, -0.5))
            a.images[0].set_clim(0, levels - 1)
            a.set_title(title)
            h = hist.histogram(g, levels).astype(float)
            b.patches[0].set_data(h, np.arange(levels + 1) - 0.5)
            b.set_xlim(-0.5, levels - 0.5)
            b.set_ylim(0, 1.05 * h.max())        # as autoscaling the bars does
            c.lines[0].set_data(np.arange(levels), np.cumsum(h) / h.sum())
        return fig

    return interact(
        plot,
        image=w.Dropdown(options=["moon", "camera", "coins", "page", "text"], value="moon"),
        levels=w.Dropdown(options=[256, 64, 16, 4], value=256, description="levels"),
        method=w.Dropdown(options=["book", "opencv"], value="book", description="mapping"))

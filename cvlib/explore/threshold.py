"""Explorers for §5.3: a threshold on the histogram, and the subimage size of Chow-Kaneko."""
from __future__ import annotations

import numpy as np


def histogram_threshold(f, truth=None, *, nbins: int = 256):
    """A slider for the threshold T, drawn on the histogram, with the mask f > T beside it.

    The valley (iterated smoothing), Otsu's threshold and the two-normal crossing are marked
    for reference; with `truth`, the title gives the fraction of pixels misclassified.
    Ballard & Brown §5.3, Fig. 5.2.
    """
    import ipywidgets as w

    from cvlib import threshold as T
    from cvlib.explore import interact
    from cvlib.plot import image, subplots
    from cvlib.plot.threshold import histogram

    from cvlib import _validate as v
    f = v.as_image(f, "f")
    marks = {"valley": T.valley(f, nbins), "Otsu": T.otsu(f, nbins)}
    try:
        marks["two normals"] = T.gaussian_mixture_threshold(f, nbins)[0]
    except ValueError:
        pass

    def plot(t):
        fig, axes = subplots(1, 2, size=(10, 3.4))
        histogram(f, {"T": t, **marks}, axes[0], nbins=nbins)
        mask = f > t
        title = f"f > {t:.4g}: {mask.mean():.1%} object"
        if truth is not None:
            title += f", {np.mean(mask != truth):.1%} wrong"
        image(mask, axes[1], title=title)
        return fig

    lo, hi = float(f.min()), float(f.max())
    return interact(plot, t=w.FloatSlider(value=marks["valley"], min=lo, max=hi,
                                          step=(hi - lo) / 200, description="T"))


def chow_kaneko(f, truth=None):
    """Sliders for the subimage size and overlap of the spatially varying threshold.

    Small subimages follow the background closely but many are not bimodal (their thresholds
    are interpolated); large ones straddle too much of the background's variation. Every
    subimage's fit is kept once made (the overlaps of one block size share most subimages;
    those of the default size are fitted when the explorer is built).
    Ballard & Brown §5.3 ([Chow and Kaneko 1972]).
    """
    import ipywidgets as w

    from cvlib.explore import interact
    from cvlib.plot.threshold import varying_threshold
    from cvlib.threshold.tiles import tile_thresholds
    from cvlib.threshold.varying import _chow_kaneko

    from cvlib import _validate as v
    f = v.as_image(f, "f")
    known: dict = {}                       # (r0, c0, rows, cols) -> (threshold, bimodal)

    def fits(tiles):
        return tile_thresholds(tiles, 64)

    def run(block, overlap, interp):
        if block > min(f.shape):
            raise ValueError(f"`block` must fit in the image {f.shape}, got {block}")
        return _chow_kaneko(f, (block, block), overlap, interp, "idw", 4, fits, known)

    def plot(block, overlap, interp, fig=None):
        T_map, mask, info = run(block, overlap, interp)
        if fig is None:
            return varying_threshold(f, T_map, mask, info, truth=truth)
        c, ok = info["centers"], info["bimodal"]
        scene, surface, result = fig.axes[:3]
        scene.lines[0].set_data(c[ok][:, 1], c[ok][:, 0])
        scene.lines[1].set_data(c[~ok][:, 1], c[~ok][:, 0])
        surface.images[0].set_data(T_map)
        surface.images[0].autoscale()          # the colour bar follows its image's limits
        result.images[0].set_data(mask.astype(np.uint8))
        if truth is not None:
            result.set_title(f"f > T(r, c): {np.mean(mask != truth):.1%} wrong")
        return fig

    block = w.IntSlider(value=32, min=16, max=128, step=8, description="block",
                        continuous_update=False)
    overlap = w.FloatSlider(value=0.5, min=0, max=0.75, step=0.25, description="overlap",
                            continuous_update=False)
    for o in (0.75, 0.5, 0.25, 0.0):       # the finest grid holds most of the others
        try:
            run(block.value, o, "block")
        except ValueError:                 # too small an image: the first figure says so
            break
    return interact(plot, block=block, overlap=overlap,
                    interp=w.Dropdown(options=["bilinear", "block"], description="interp"))

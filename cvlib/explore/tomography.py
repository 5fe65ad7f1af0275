"""Explorer for §2.3.3: reconstruction against the number of views.

Ballard & Brown §2.3.3, Fig. 2.30.
"""
from __future__ import annotations

from . import interact, show_images

__all__ = ["reconstruction"]


def reconstruction(size: int = 100):
    """Choose the number of projections and the method; see the reconstruction and its error.

    Ballard & Brown §2.3.3 (summation, Fourier and convolution methods).
    """
    import ipywidgets as w
    import numpy as np
    from .. import _validate as v, data, tomography as tm
    from ..sampling import digital as sampling
    size = v.choice(size, "size", (50, 80, 100, 200, 400))   # sides that divide the phantom's
    big = data.shepp_logan_phantom()
    truth = sampling.downsample(big, big.shape[0] // size)

    def show(n_views, method, fig=None):
        th = np.linspace(0, 180, n_views, endpoint=False)
        g = tm.radon(truth, th)
        if method == "summation":
            rec = tm.backproject(g, th)
            rec = rec * tm.compare(rec, truth)["scale"]
        elif method == "direct Fourier":
            rec = tm.direct_fourier(g, th)
        else:
            rec = tm.fbp(g, th, kernel=method.split()[-1])
        err = tm.compare(rec, truth)
        return show_images(fig, [truth, rec], ["phantom", f"{method}, {n_views} views: rmse "
                                                      f"{err['rmse']:.3f}"], vmin=0, vmax=1)
    return interact(show,
                    n_views=w.IntSlider(value=30, min=2, max=180, description="views"),
                    method=w.Dropdown(options=["summation", "direct Fourier", "FBP book",
                                               "FBP shepp-logan"], value="FBP book",
                                      description="method"))

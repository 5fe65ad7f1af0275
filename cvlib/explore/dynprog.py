"""Explorer for §4.5: the smoothness weight of dynamic-programming boundaries."""
from __future__ import annotations

import numpy as np


def smoothness(img, center, r_max):
    """A slider for the DP smoothness weight alpha (and the number of angles) around a cue.

    alpha = 0 follows the strongest radial edge at every angle, however ragged; large |alpha|
    forces a circle. Ballard & Brown §4.5.2, Eq. 4.16, Fig. 4.16.
    """
    import ipywidgets as w

    from cvlib import dynprog
    from cvlib.explore import interact
    from cvlib.plot import image

    from cvlib import _validate as v
    img = v.as_image(img, "img")
    center = v.as_float_array(center, "center", shape=(2,))
    r_max = v.positive(r_max, "r_max")

    def plot(alpha, n_theta):
        pts, radii = dynprog.dp_closed_contour(img, center, r_max, alpha=alpha, n_theta=n_theta)
        fig = image(img, title=f"alpha = {alpha:.2f}: radius {radii.min():.1f}-{radii.max():.1f} px")
        fig.set_size_inches(5, 5)
        c = np.vstack([pts, pts[:1]])
        fig.axes[0].plot(c[:, 1], c[:, 0], color="tab:red")
        return fig

    return interact(
        plot,
        alpha=w.FloatSlider(value=-0.5, min=-5.0, max=0.0, step=0.1, description="alpha"),
        n_theta=w.IntSlider(value=180, min=36, max=360, step=36, description="angles"))

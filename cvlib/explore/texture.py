"""Explorers for §6.4: Laws' masks and window size, co-occurrence distance and angle."""
from __future__ import annotations

import numpy as np

from . import interact, show_images


def laws_energy(f, truth=None):
    """Laws' texture energy (Eq. 6.7): choose the mask and the averaging window and see the
    energy image; with `truth` labels, also the separation of the classes' mean energies."""
    import ipywidgets as w
    from ..texture.laws import LAWS_ZERO_SUM, laws_energy as energy, laws_mask
    from .. import _validate as v
    f = v.as_image(f, "f")

    def plot(mask, window, fig=None):
        E = energy(f, masks=(mask,), window=window)[..., 0]
        title = f"{mask} energy, window {window}"
        if truth is not None:
            means = [E[truth == k].mean() for k in np.unique(truth)]
            title += f"\nclass means {np.round(means, 1).tolist()}"
        return show_images(fig, [laws_mask(mask), E], [f"mask {mask}", title], cmap="viridis")

    return interact(plot, mask=w.Dropdown(options=list(LAWS_ZERO_SUM), value="E5L5",
                                          description="mask"),
                    window=w.IntSlider(value=15, min=3, max=45, step=2, description="window"))


def cooccurrence(f, levels: int = 8):
    """SGLD matrices (§6.4.2): distance d and direction theta, with the five features."""
    import ipywidgets as w
    from ..texture.cooccurrence import quantize, sgld, sgld_features
    from .. import _validate as v
    f = v.as_image(f, "f")
    q = quantize(f, levels, method="equalize")

    def plot(d, theta_deg, fig=None):
        P = sgld(q, d, np.radians(theta_deg), levels=levels)
        feats = sgld_features(P)
        text = ", ".join(f"{k} {x:.3f}" for k, x in feats.items())
        title = f"S(i, j | d={d}, θ={theta_deg}°)\n{text}"
        return show_images(fig, [f, P], ["texture", title], cmap="viridis", panel=4.0)

    return interact(plot, d=w.IntSlider(value=1, min=1, max=24, description="d"),
                    theta_deg=w.Dropdown(options=[0, 45, 90, 135], value=0,
                                         description="θ (deg)"))

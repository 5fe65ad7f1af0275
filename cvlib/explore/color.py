"""Explorers for §2.2.5: colour transforms of a real image, and editing hue and saturation.

Ballard & Brown §2.2.5, Fig. 2.8.
"""
from __future__ import annotations

from . import interact, show_images
from .. import _validate as _v

__all__ = ["transforms", "ihs_edit"]


def _image(img):
    import numpy as np
    from .. import data
    return data.astronaut()[::2, ::2] / 255.0 if img is None else _v.as_image(img, "img", ndim=3, channels=3)


def transforms(img=None):
    """Show the three channels of an image in the IHS, opponent or YIQ basis.

    Ballard & Brown §2.2.5 (IHS, opponent process, YIQ).
    """
    import ipywidgets as w
    from ..color import spaces as cs
    from ..plot.color import channels
    rgb = _image(img)

    def show(space, fig=None):
        if space == "IHS":
            t = cs.rgb2ihs(rgb, undefined_hue=0.0)
            names = ["intensity R+G+B", "hue (rad)", "saturation"]
        elif space.startswith("opponent"):
            t = cs.rgb2opponent(rgb, "book" if "book" in space else "rg")
            names = ["R - G", "B - Y", "W - Bk"]
        else:
            t = cs.rgb2yiq(rgb)
            names = ["Y", "I", "Q"]
        planes = [t[..., k] for k in range(3)]
        cmaps = ["hsv" if n.startswith("hue") else "RdBu_r" if k < 2 and space != "IHS"
                 else "gray" for k, n in enumerate(names)]
        if fig is None:
            return channels(planes, names, cmaps=cmaps)
        show_images(fig, planes, names)        # the colour bars follow their images
        for ax, cm in zip([ax for ax in fig.axes if ax.images], cmaps):
            ax.images[0].set_cmap(cm)
        return fig
    return interact(show, space=w.Dropdown(options=["IHS", "opponent (book)", "opponent (rg)",
                                                    "YIQ"], value="IHS", description="basis"))


def ihs_edit(img=None):
    """Rotate the hue and scale the saturation of an image, keeping its intensity.

    Ballard & Brown §2.2.5, Fig. 2.8.
    """
    import ipywidgets as w
    import numpy as np
    from ..color import spaces as cs
    rgb = _image(img)
    ihs = cs.rgb2ihs(rgb, undefined_hue=0.0)

    def show(hue_shift, saturation, fig=None):
        t = ihs.copy()
        t[..., 1] = (t[..., 1] + np.deg2rad(hue_shift)) % (2 * np.pi)
        t[..., 2] = np.clip(t[..., 2] * saturation, 0, 1)
        return show_images(fig, [rgb, np.clip(cs.ihs2rgb(t), 0, 1)],
                           ["original", "edited in IHS"])
    return interact(show,
                    hue_shift=w.FloatSlider(value=0, min=-180, max=180, step=5,
                                            description="hue shift (deg)"),
                    saturation=w.FloatSlider(value=1, min=0, max=2, step=0.05,
                                             description="saturation x"))

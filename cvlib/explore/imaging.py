"""Explorers for §2.2.2: perspective projection and stereo geometry.

Ballard & Brown §2.2.2, Figs. 2.2 and 2.3.
"""
from __future__ import annotations

from . import interact

__all__ = ["perspective", "stereo"]


def perspective():
    """Move an object toward the viewpoint and change the focal length (Fig. 2.2).

    Ballard & Brown §2.2.2, Fig. 2.2.
    """
    import ipywidgets as w
    from ..plot.imaging import viewpoint_camera
    return interact(lambda f, y, z: viewpoint_camera(y, z, f),
                    f=w.FloatSlider(value=1.0, min=0.2, max=3.0, step=0.1, description="f"),
                    y=w.FloatSlider(value=1.0, min=0.1, max=2.0, step=0.1, description="height y"),
                    z=w.FloatSlider(value=-4.0, min=-12.0, max=-0.5, step=0.25,
                                    description="depth z"))


def stereo():
    """Change the baseline, focal length and depth of a point seen by two cameras (Fig. 2.3).

    Ballard & Brown §2.2.2, Eq. (2.9), Fig. 2.3.
    """
    import ipywidgets as w
    from ..plot.imaging import stereo_rig
    return interact(lambda f, d, x, z: stereo_rig((x, 0.0, z), f, d),
                    f=w.FloatSlider(value=1.0, min=0.2, max=2.0, step=0.1, description="f"),
                    d=w.FloatSlider(value=0.5, min=0.05, max=1.5, step=0.05,
                                    description="half-baseline d"),
                    x=w.FloatSlider(value=0.3, min=-2.0, max=2.0, step=0.1, description="x"),
                    z=w.FloatSlider(value=-3.0, min=-15.0, max=-0.5, step=0.25,
                                    description="depth z"))

"""Figures for optical flow (§3.6): the constraint line and flow fields."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from . import _target, image


def constraint_line(fx: float, fy: float, ft: float, true_uv=None, ax=None, extent=1.0):
    """Fig. 3.33: the line ``fx u + fy v + ft = 0`` in velocity space and the normal flow.

    The velocity of the pixel must lie on the line; the point of the line nearest the origin
    is the normal flow ``-ft grad f / |grad f|^2``, along the gradient direction. The v axis
    points down, as rows do in the image.
    """
    fx, fy, ft = v.number(fx, "fx"), v.number(fy, "fy"), v.number(ft, "ft")
    g2 = fx * fx + fy * fy
    if g2 == 0:
        raise ValueError("`fx` and `fy` must not both be 0 (no gradient, no constraint)")
    fig, ax = _target(ax, size=(4.4, 4.2))
    normal = -ft * np.array([fx, fy]) / g2
    direction = np.array([-fy, fx]) / np.sqrt(g2)
    t = np.linspace(-3 * extent, 3 * extent, 2)
    line = normal[:, None] + direction[:, None] * t
    ax.plot(*line, color="tab:blue", lw=2, label=r"$f_x u + f_y v + f_t = 0$")
    grad = np.array([fx, fy]) / np.sqrt(g2) * 0.5 * extent
    ax.annotate("", xy=grad, xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="0.3"))
    ax.text(*(1.1 * grad), r"$\nabla f$", color="0.3")
    ax.plot(*normal, "o", color="tab:orange", ms=8, label="normal flow")
    ax.plot([0, normal[0]], [0, normal[1]], ":", color="tab:orange")
    if true_uv is not None:
        tu, tv = v.pair(true_uv, "true_uv")
        ax.plot(tu, tv, "*", color="tab:red", ms=13, label="true velocity")
    ax.axhline(0, color="0.8", lw=0.8)
    ax.axvline(0, color="0.8", lw=0.8)
    ax.set_xlim(-extent, extent)
    ax.set_ylim(extent, -extent)
    ax.set_aspect("equal")
    ax.set_xlabel("u (columns / frame)")
    ax.set_ylabel("v (rows / frame, down)")
    ax.legend(loc="lower left", fontsize=7)
    return fig


def flow_field(u, v_, background=None, step: int = 6, ax=None, title=None, scale=None,
               color="tab:red", offset: float = 0.0):
    """A flow field drawn as arrows over an image (arrows in (col, row) = (u, v)).

    ``offset`` shifts the arrows' origins by that many pixels along both axes: Horn-Schunck's
    flow lives at cube centres, half a pixel down and right of the pixel centres (0.5).
    """
    u = v.as_float_array(u, "u", ndim=2, finite=False)
    v_ = v.as_float_array(v_, "v", ndim=2, finite=False)
    v.same_shape(("u", u), ("v", v_))
    step = v.integer(step, "step", min=1)
    bg = np.zeros(u.shape) if background is None else np.nan_to_num(background)
    fig = image(bg, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    rows, cols = np.mgrid[step // 2:u.shape[0]:step, step // 2:u.shape[1]:step]
    uu, vv = u[rows, cols], v_[rows, cols]
    ok = np.isfinite(uu) & np.isfinite(vv) & (np.hypot(uu, vv) > 0)
    if scale is None:
        peak = float(np.nanmax(np.hypot(uu, vv))) if ok.any() else 1.0
        scale = peak / (0.9 * step)
    ax.quiver(cols[ok] + offset, rows[ok] + offset, uu[ok], vv[ok], color=color, angles="xy",
              scale_units="xy", scale=scale, width=0.004)
    return fig

"""Figures for §2.2.2-2.2.3: camera models, stereo geometry and the image-forming lens.

Every diagram is drawn from the model it illustrates: the image points are computed with
:mod:`cvlib.imaging` (or the radiometry functions), so changing a parameter changes the
picture. Side views are in the y-z (or x-z) plane of the book's frame: viewpoint at z = f,
image plane z = 0, scene at z < 0 (drawn to the left).
"""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Arc, Ellipse

from .. import _validate as v
from ..imaging import projection as imaging, radiometry
from . import subplots

__all__ = ["pinhole_camera", "viewpoint_camera", "railway", "stereo_rig", "disparity_curve",
           "lens_geometry", "falloff_profile", "depth_map"]


def _arrow_object(ax, z, y, color="tab:blue", label=None):
    ax.annotate("", xy=(z, y), xytext=(z, 0), arrowprops=dict(arrowstyle="-|>", color=color,
                                                              lw=2))
    if label:
        ax.text(z, y, label, ha="center", va="bottom", color=color)


def pinhole_camera(y: float = 1.0, z: float = -4.0, f: float = 1.0, ax=None):
    """Fig. 2.1: a pinhole at the origin, the image plane a distance f behind it (z = f), the
    object in front; the image of the arrow's tip is at y' = -f y / (-z): inverted.

    Ballard & Brown §2.2.2, Fig. 2.1.
    """
    y, z, f = v.number(y, "y"), v.number(z, "z"), v.positive(f, "f")
    if z >= 0:
        raise ValueError(f"`z` must be < 0 (in front of the pinhole), got {z}")
    fig, ax = (subplots(size=(6, 3)) if ax is None else (ax.figure, ax))
    yi = -f * y / (-z)
    ax.plot([z, f], [y, yi], color="tab:orange", lw=1)
    ax.plot([z, f], [0, 0], color="0.6", lw=0.8, ls=":")
    _arrow_object(ax, z, y, label="object")
    _arrow_object(ax, f, yi, color="tab:red", label=None)
    ax.text(f, yi, "  image (inverted)", va="top", color="tab:red")
    ax.plot([f, f], [-1.4 * max(abs(yi), 0.5), 1.4 * max(abs(yi), 0.5)], color="k", lw=2)
    ax.plot(0, 0, "ko")
    ax.annotate("pinhole", (0, 0), xytext=(0, 0.35 * y), ha="center")
    ax.set_xlabel("z")
    ax.set_ylabel("y")
    ax.set_title(f"pinhole camera: y' = {yi:.3f}")
    ax.set_aspect("equal", adjustable="datalim")
    return fig


def viewpoint_camera(y: float = 1.0, z: float = -4.0, f: float = 1.0, ax=None):
    """Fig. 2.2: the equivalent model, viewpoint at z = f behind the image plane z = 0, and the
    similar triangles y / (f - z) = y' / f of (2.4).

    Ballard & Brown §2.2.2, Eq. (2.4), Fig. 2.2.
    """
    y, z, f = v.number(y, "y"), v.number(z, "z"), v.positive(f, "f")
    yp = float(imaging.project([0.0, y, z], f)[1])
    fig, ax = (subplots(size=(6, 3)) if ax is None else (ax.figure, ax))
    ax.plot([z, f], [y, 0], color="tab:orange", lw=1)
    _arrow_object(ax, z, y, label="object (x, y, z)")
    _arrow_object(ax, 0, yp, color="tab:red")
    ax.text(0, yp, " y'", color="tab:red", va="bottom")
    h = 1.3 * max(abs(y), 0.3)
    ax.plot([0, 0], [-0.3 * h, h], color="k", lw=2)
    ax.text(0, -0.3 * h, "image plane z = 0", ha="center", va="top")
    ax.plot(f, 0, "ko")
    ax.text(f, 0, "  viewpoint (0, 0, f)", va="center")
    ax.plot([z, f], [0, 0], color="0.5", lw=0.8)
    ax.annotate("", (0, -0.12 * h), (f, -0.12 * h), arrowprops=dict(arrowstyle="<->"))
    ax.text(f / 2, -0.12 * h, "f", ha="center", va="top")
    ax.annotate("", (z, -0.22 * h), (f, -0.22 * h), arrowprops=dict(arrowstyle="<->"))
    ax.text((z + f) / 2, -0.22 * h, "f - z", ha="center", va="top")
    ax.set_xlim(z - 0.5, f + 2.5)
    ax.set_xlabel("z")
    ax.set_ylabel("y")
    ax.set_title(f"y / (f - z) = y' / f:  y' = {yp:.3f}")
    return fig


def railway(f: float = 1.0, gauge: float = 1.5, height: float = 1.6, n_sleepers: int = 40,
            ax=None):
    """Railway tracks along -z seen by the book's camera: the rails (parallel in 3-D) meet at
    the vanishing point (0, 0) of their direction (0, 0, -1); equal sleeper spacing shrinks.

    Ballard & Brown §2.2.2 (the railway remark after Eq. 2.6).
    """
    f = v.positive(f, "f")
    n = v.integer(n_sleepers, "n_sleepers", min=2)
    z = -np.geomspace(1.0, 2000.0, 400)
    fig, ax = (subplots(size=(4.5, 4)) if ax is None else (ax.figure, ax))
    for x in (-gauge / 2, gauge / 2):
        xy = imaging.project(np.column_stack([np.full_like(z, x), np.full_like(z, -height), z]), f)
        ax.plot(xy[:, 0], xy[:, 1], color="k")
    for zs in -1.0 - 1.5 * np.arange(n):
        ends = imaging.project([[-gauge, -height, zs], [gauge, -height, zs]], f)
        ax.plot(ends[:, 0], ends[:, 1], color="tab:brown", lw=1)
    vp = imaging.vanishing_point([0, 0, -1.0], f)
    ax.plot(*vp, "r+", ms=14)
    ax.axhline(vp[1], color="tab:red", lw=0.6, ls=":")
    ax.set_title("rails meet at the vanishing point")
    ax.set_xlabel("x'")
    ax.set_ylabel("y'")
    ax.set_aspect("equal")
    return fig


def stereo_rig(point=(0.3, 0.0, -3.0), f: float = 1.0, d: float = 0.5, ax=None):
    """Fig. 2.3: two parallel cameras at x = -d and x = +d (viewpoints at z = f) and the rays
    from a world point; x' and x'' are measured from each camera's own axis.

    Ballard & Brown §2.2.2, Eqs. (2.7)-(2.9), Fig. 2.3.
    """
    p = v.as_float_array(point, "point", shape=(3,))
    f, d = v.positive(f, "f"), v.positive(d, "d")
    x1, x2, _ = imaging.stereo_project(p, f, d)
    fig, ax = (subplots(size=(5, 5)) if ax is None else (ax.figure, ax))
    for cx, xi, name, col, up in ((d, x1, "x'", "tab:red", True),
                                  (-d, x2, "x''", "tab:green", False)):
        ax.plot([p[0], cx], [p[2], f], color=col, lw=1)
        ax.plot(cx, f, "o", color=col)
        ax.plot([cx, cx], [p[2] - 0.5, f], color="0.7", ls=":", lw=0.8)
        ax.plot([cx, cx + xi], [0, 0], color=col, lw=3)
        ax.text(cx + xi / 2, 0.06 if up else -0.06, f"{name} = {xi:+.3f}", color=col,
                ha="center", va="bottom" if up else "top")
    ax.axhline(0, color="k", lw=1.5)
    ax.plot(p[0], p[2], "ks")
    ax.text(p[0], p[2], "  (x, z)", va="center")
    ax.annotate("", (-d, f + 0.15), (d, f + 0.15), arrowprops=dict(arrowstyle="<->"))
    ax.text(0, f + 0.2, "baseline 2d", ha="center", va="bottom")
    z = imaging.depth_from_disparity(x1, x2, f, d)
    ax.set_title(f"disparity x'' - x' = {x2 - x1:.3f}\nz = f - 2df/(x'' - x') = {float(z):.3f}")
    ax.set_xlabel("x")
    ax.set_ylabel("z")
    ax.set_aspect("equal", adjustable="datalim")
    return fig


def disparity_curve(f: float, d: float, z, min_disparity=None, ax=None):
    """Disparity 2df/(f - z) against distance -z (log-log), with an optional resolution limit.

    Ballard & Brown §2.2.2, Eq. (2.9), Exercise 2.1.
    """
    z = v.as_float_array(z, "z", ndim=1)
    disp = imaging.disparity(z, f, d)
    fig, ax = (subplots(size=(5.5, 3.6)) if ax is None else (ax.figure, ax))
    ax.loglog(-z, disp, label="x'' - x'")
    if min_disparity is not None:
        ax.axhline(min_disparity, color="tab:red", ls="--", label="smallest resolvable")
    ax.set_xlabel("distance -z")
    ax.set_ylabel("disparity")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    return fig


def lens_geometry(D: float = 1.0, f_o: float = 6.0, f_p: float = 2.0, alpha_deg: float = 20.0,
                  ax=None):
    """Fig. 2.4: a lens of diameter D; an object patch dA_o at axial distance f_o seen at angle
    alpha imaged onto dA_p at f_p, with the light cone through the lens.

    Ballard & Brown §2.2.3, Eqs. (2.14)-(2.19), Fig. 2.4.
    """
    D, f_o, f_p = v.positive(D, "D"), v.positive(f_o, "f_o"), v.positive(f_p, "f_p")
    a = np.deg2rad(v.in_range(alpha_deg, "alpha_deg", 0, 80))
    fig, ax = (subplots(size=(7, 3.4)) if ax is None else (ax.figure, ax))
    ax.add_patch(Ellipse((0, 0), 0.25, D, fc="lightblue", ec="k"))
    obj = np.array([-f_o, f_o * np.tan(a)])
    img = np.array([f_p, -f_p * np.tan(a)])
    for yl in (D / 2, -D / 2):
        ax.plot([obj[0], 0, img[0]], [obj[1], yl, img[1]], color="tab:orange", lw=0.8)
    ax.plot([obj[0], img[0]], [obj[1], img[1]], color="tab:red", lw=1, ls="--")
    ax.plot([-f_o - 0.5, f_p + 0.5], [0, 0], color="0.5", lw=0.8)
    ax.plot([f_p, f_p], [-f_p * np.tan(a) - 0.6, 0.6], color="k", lw=2)
    ax.plot(*obj, "s", color="tab:blue")
    ax.plot(*img, "s", color="tab:red")
    ax.text(obj[0], obj[1], "dA_o  ", ha="right", va="center", color="tab:blue")
    ax.text(img[0], img[1], "  dA_p", va="center", color="tab:red")
    ax.add_patch(Arc((0, 0), 2.0, 2.0, theta1=180 - np.rad2deg(a), theta2=180, color="k"))
    ax.text(-1.2, 0.15, "alpha", ha="right")
    ax.text(0, D / 2 + 0.1, "D", ha="center", va="bottom")
    ax.text(-f_o / 2, -0.15, "f_o", ha="center", va="top")
    ax.text(f_p / 2, -0.15, "f_p", ha="center", va="top")
    e = radiometry.image_irradiance(1.0, D, f_p, a) / radiometry.image_irradiance(1.0, D, f_p, 0)
    ax.set_title(f"E = (pi/4)(D/f_p)^2 cos^4(alpha) L:  cos^4({np.rad2deg(a):.0f} deg) = {float(e):.3f}")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_axis_off()
    return fig


def falloff_profile(img, f_pixels: float, ax=None):
    """The centre row of an image normalised to the centre, against cos^4(alpha).

    Ballard & Brown §2.2.3, Eq. (2.19), Fig. 2.4.
    """
    img = v.as_image(img, "img")
    r = img.shape[0] // 2
    prof = img[r] / img[r, img.shape[1] // 2]
    c = np.arange(img.shape[1]) - (img.shape[1] - 1) / 2
    fig, ax = (subplots(size=(5.5, 3.6)) if ax is None else (ax.figure, ax))
    ax.plot(c, prof, lw=3, alpha=0.5, label="rendered (lens integral)")
    ax.plot(c, np.cos(np.arctan(np.abs(c) / f_pixels)) ** 4, "k--", lw=1, label="cos^4 alpha")
    ax.set_xlabel("column offset from the axis (pixels)")
    ax.set_ylabel("irradiance / on-axis")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def depth_map(values, ax=None, *, title=None, cmap="viridis", colorbar=True, label=None):
    """Show a depth, range or disparity map whose invalid pixels are NaN or inf (drawn grey).

    Ballard & Brown §2.2.2 and §2.3.2 (range images, Fig. 2.26).
    """
    arr = v.as_float_array(values, "values", ndim=2, finite=False)
    fig, ax = (subplots(size=(4.5, 3.6)) if ax is None else (ax.figure, ax))
    from matplotlib import colormaps
    shown = ax.imshow(np.ma.masked_invalid(arr), interpolation="nearest",
                      cmap=colormaps[cmap].with_extremes(bad="0.75"))
    if colorbar:
        bar = fig.colorbar(shown, ax=ax, shrink=0.8)
        if label:
            bar.set_label(label)
    if title:
        ax.set_title(title)
    ax.set_axis_off()
    return fig

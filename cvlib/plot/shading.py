"""Figures for reflectance and shading (§3.5): angles, reflectance maps, needle maps, contours."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from .. import _validate as v
from ..imaging import reflectance as rf
from . import _target, image


def reflectance_angles(incidence_deg: float = 35.0, emittance_deg: float = 25.0, ax=None):
    """Fig. 3.27: normal N, source direction L and viewer direction V with the angles i, e, g.

    Drawn in the plane containing the three vectors (L and V on opposite sides of N); the
    labels show the angles computed back from the vectors by :func:`cvlib.imaging.angles`.
    """
    i = np.radians(v.in_range(incidence_deg, "incidence_deg", 0, 90))
    e = np.radians(v.in_range(emittance_deg, "emittance_deg", 0, 90))
    fig, ax = _target(ax, size=(4.6, 3.6))
    N = np.array([0.0, 1.0])
    L = np.array([-np.sin(i), np.cos(i)])
    V = np.array([np.sin(e), np.cos(e)])
    ai, ae, ag = (np.degrees(a) for a in rf.angles(np.r_[N, 0], np.r_[L, 0], np.r_[V, 0]))
    ax.plot([-1.2, 1.2], [0, 0], color="0.3", lw=3)
    for vec, name, colour in ((N, "N (normal)", "k"), (L, "L (to source)", "tab:orange"),
                              (V, "V (to viewer)", "tab:blue")):
        ax.annotate("", xy=vec, xytext=(0, 0), arrowprops=dict(arrowstyle="->", lw=2,
                                                                color=colour))
        ax.text(*(1.12 * vec), name, ha="center", color=colour, fontsize=9)
    arc = lambda a0, a1, r: (r * np.cos(np.linspace(a0, a1, 30)), r * np.sin(np.linspace(a0, a1, 30)))
    up = np.pi / 2
    for (a0, a1, r, label, ha) in ((up, up + i, 0.35, f"i = {ai:.0f}°", "right"),
                                   (up - e, up, 0.5, f"e = {ae:.0f}°", "left"),
                                   (up - e, up + i, 0.75, f"g = {ag:.0f}°", "center")):
        ax.plot(*arc(a0, a1, r), color="0.35", lw=1)
        mid = (a0 + a1) / 2
        pad = {"right": -0.03, "left": 0.03, "center": 0.0}[ha]
        ax.text(r * np.cos(mid) + pad, r * np.sin(mid) + 0.04, label, fontsize=9, ha=ha,
                bbox=dict(fc="white", ec="none", pad=0.5))
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-0.1, 1.3)
    ax.set_aspect("equal")
    ax.set_axis_off()
    return fig


def reflectance_map(ps: float = 0.0, qs: float = 0.0, model: str = "lambert", extent: float = 3.0,
                    levels=None, ax=None, samples: int = 401, **model_kwargs):
    """Figs. 3.28, 3.29 and 3.30: contours of constant radiance R(p, q) in gradient space.

    The p axis points right and q down (as x and y in the image). The terminator
    ``1 + ps p + qs q = 0`` is drawn bold and the self-shadowed side hatched; the source
    gradient and (for specular models) the mirror gradient are marked. R is sampled on a
    `samples` x `samples` grid of gradient space.
    """
    P, Q = rf.gradient_grid(extent, v.integer(samples, "samples", min=3))
    R = rf.reflectance_map(P, Q, ps, qs, model=model, **model_kwargs)
    levels = np.round(np.arange(0.1, 1.0, 0.1), 2) if levels is None else levels
    fig, ax = _target(ax, size=(4.4, 4.2))
    cs = ax.contour(P, Q, R, levels=levels, cmap="viridis", linewidths=1.1)
    ax.clabel(cs, fontsize=7, fmt="%.1f")
    if ps or qs:
        shadow = 1 + ps * P + qs * Q <= 0
        if shadow.any():
            ax.contourf(P, Q, shadow.astype(float), levels=[0.5, 1.5], colors="none",
                        hatches=["///"])
            ax.contour(P, Q, 1 + ps * P + qs * Q, levels=[0.0], colors="k", linewidths=2.5)
    ax.plot(ps, qs, "o", color="tab:orange", ms=7, label=f"source ({ps:g}, {qs:g})")
    if model == "matte_specular":
        sp = rf.specular_peak(ps, qs)
        ax.plot(*sp, "*", color="tab:red", ms=12, label="specular peak")
        ax.plot([0, ps], [0, qs], ":", color="tab:red", lw=1)
    ax.plot(0, 0, "+", color="k", ms=10, label="facing the viewer")
    ax.set_xlim(-extent, extent)
    ax.set_ylim(extent, -extent)       # q down, like y in the image
    ax.set_aspect("equal")
    ax.set_xlabel("p")
    ax.set_ylabel("q (down)")
    ax.legend(loc="lower left", fontsize=7)
    return fig


def needle_map(normals, background=None, step: int = 8, ax=None, title=None, color="tab:red"):
    """Fig. 3.31: surface normals drawn as needles (their projection on the image plane)."""
    n = v.as_float_array(normals, "normals", ndim=3, finite=False)
    step = v.integer(step, "step", min=1)
    bg = np.zeros(n.shape[:2]) if background is None else np.nan_to_num(background)
    fig = image(bg, ax, title=title, vmin=0, vmax=max(1e-9, float(np.nanmax(bg))))
    ax = fig.axes[0] if ax is None else ax
    rows, cols = np.mgrid[step // 2:n.shape[0]:step, step // 2:n.shape[1]:step]
    nx, ny = n[rows, cols, 0], n[rows, cols, 1]
    ok = np.isfinite(nx) & np.isfinite(ny)
    ax.quiver(cols[ok], rows[ok], nx[ok], ny[ok], color=color, angles="xy", scale_units="xy",
              scale=1.0 / (0.9 * step), width=0.004, headwidth=2.5, headlength=3)
    return fig


def contour_normals(mask, contour, phi, step: int = 6, ax=None, title=None, tangent=False):
    """Fig. 3.32(a, c): a silhouette with arrows along its occluding contour.

    Arrows show the outward normal angle `phi` (the corrected boundary condition: the azimuth
    of the surface normal); with ``tangent=True`` the contour's tangent direction (what the
    printed formula tan^-1(dy/dx) gives) is drawn as well, for comparison.
    """
    step = v.integer(step, "step", min=1)
    fig, ax = _target(ax, size=(5.6, 4.2))
    image(np.asarray(mask, float) * 0.5, ax, title=title, vmin=0, vmax=1)
    r, c = np.nonzero(contour)
    order = np.argsort(np.arctan2(r - r.mean(), c - c.mean()))
    r, c = r[order][::step], c[order][::step]
    a = phi[r, c]
    scale = 1.0 / (0.12 * min(np.shape(mask)))       # arrows 12 % of the image's short side
    ax.quiver(c, r, np.cos(a), np.sin(a), color="tab:red", angles="xy", scale_units="xy",
              scale=scale, width=0.005, label="outward normal (corrected)")
    if tangent:
        t = a - np.pi / 2
        ax.quiver(c[::2], r[::2], np.cos(t[::2]), np.sin(t[::2]), color="tab:cyan",
                  angles="xy", scale_units="xy", scale=scale, width=0.008, zorder=3,
                  label="tangent (printed)")
        ax.legend(loc="lower left", fontsize=7)
    return fig


def gaussian_sphere(normal=(0.5, -0.4, -0.77)):
    """Fig. 3.32(b): the Gaussian sphere, a unit normal and the plane touching the sphere there.

    Computed in the viewer's frame (x right, y down, z into the scene; the viewer looks along
    +z) and drawn with "up" = -y and depth z going into the page, so the viewer (arrow V)
    looks at the sphere from the front.
    """
    n = v.as_float_array(normal, "normal", shape=(3,))
    n = n / np.linalg.norm(n)
    show = lambda p: (p[0], p[2], -p[1])          # (x, y, z) -> plot axes (x, depth, up)
    fig = Figure(figsize=(4.6, 4.4), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    u, w = np.mgrid[0:2 * np.pi:36j, 0:np.pi:18j]
    ball = np.stack([np.cos(u) * np.sin(w), np.sin(u) * np.sin(w), np.cos(w)])
    ax.plot_wireframe(*show(ball), color="0.8", lw=0.4)
    ax.quiver(*show(np.zeros(3)), *show(n), color="tab:red", lw=2.5, arrow_length_ratio=0.12)
    ax.text(*show(1.15 * n), "n", color="tab:red")
    a = np.cross(n, [0.0, 0.0, 1.0])
    a /= np.linalg.norm(a)
    b = np.cross(n, a)
    s, t = np.mgrid[-0.45:0.45:2j, -0.45:0.45:2j]
    plane = n[:, None, None] + a[:, None, None] * s + b[:, None, None] * t
    ax.plot_surface(*show(plane), color="tab:orange", alpha=0.45)
    ax.quiver(*show(np.array([0.0, 0.0, -2.0])), *show(np.array([0.0, 0.0, 0.7])), color="k",
              lw=1.5, arrow_length_ratio=0.2)
    ax.text(*show(np.array([0.1, 0.0, -2.0])), "V", color="k")
    theta = np.degrees(np.arccos(-n[2]))
    phi = np.degrees(np.arctan2(n[1], n[0]))
    ax.set_title(f"normal: polar angle {theta:.0f}° from the view axis, azimuth {phi:.0f}°",
                 fontsize=9)
    ax.set_xlabel("x")
    ax.set_ylabel("z (into the scene)")
    ax.set_zlabel("-y (up)")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_zticks([])
    ax.view_init(elev=18, azim=-62)
    ax.set_box_aspect((1, 1.4, 1))
    ax.set_ylim(-2, 1)
    return fig

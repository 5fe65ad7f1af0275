"""Figures for local edge operators (Ballard & Brown §3.2.4 and §3.3): stacked profiles, the
step-edge model, direction-coded edge maps, the Frei-Chen thresholding plane and 3-D normals."""
from __future__ import annotations

import numpy as np
from matplotlib.colors import hsv_to_rgb
from matplotlib.figure import Figure

from .. import _validate as v
from . import subplots

__all__ = ["stacked", "step_model", "direction_image", "subspace_plane", "normals3d"]


def stacked(x, ys, *, titles=None, styles=None, xlabel=None, size=(6.0, 1.8), sharey=False):
    """Curves in panels stacked vertically, one panel per entry of `ys` (Figs. 3.8, 3.9).

    Parameters
    ----------
    x : (N,) array_like
    ys : dict
        Panel title -> (N,) array, or -> dict of label -> (N,) array (several curves).
    """
    x = v.as_float_array(x, "x", ndim=1)
    n = len(ys)
    fig, axes = subplots(n, 1, size=(size[0], size[1] * n), squeeze=False, sharex=True,
                         sharey=sharey)
    for ax, (title, y) in zip(axes[:, 0], ys.items()):
        curves = y if isinstance(y, dict) else {None: y}
        for k, (label, yy) in enumerate(curves.items()):
            style = {} if styles is None else styles[k % len(styles)]
            ax.plot(x, v.as_float_array(yy, "ys", shape=x.shape), label=label, **style)
        ax.set_title(title, fontsize=10, loc="left")
        ax.grid(alpha=0.3)
        if any(label is not None for label in curves):
            ax.legend(fontsize=8, loc="best")
    if xlabel:
        axes[-1, 0].set_xlabel(xlabel)
    return fig


def step_model(f, phi, offset=0.0, ax=None, *, title=None):
    """A small area-sampled step image with its coverage values and the edge line (Fig. 3.11).

    Parameters
    ----------
    f : (M, N) array_like
        Pixel values (e.g. :func:`cvlib.data.step_edge`).
    phi, offset : float
        The edge's gradient direction (radians, clockwise on screen) and its offset from the
        centre pixel's centre; the line and an arrow toward the bright side are drawn.
    """
    f = v.as_image(f, "f")
    fig, ax = (subplots(size=(3.2, 3.2)) if ax is None else (ax.figure, ax))
    ax.imshow(f, cmap="gray", vmin=0, vmax=max(float(f.max()), 1e-12), interpolation="nearest")
    cy, cx = (f.shape[0] - 1) / 2, (f.shape[1] - 1) / 2
    n = np.array([np.cos(phi), np.sin(phi)])
    t = np.array([-n[1], n[0]])
    p0 = np.array([cx, cy]) + offset * n
    span = max(f.shape)
    ax.plot(*np.stack([p0 - span * t, p0 + span * t]).T, color="tab:orange", linewidth=2)
    ax.annotate("", xy=p0 + 0.9 * n, xytext=p0, arrowprops=dict(arrowstyle="->", color="tab:red",
                                                              linewidth=2))
    for (r, c), val in np.ndenumerate(f):
        ax.text(c, r, f"{val:.2f}", ha="center", va="center", fontsize=9,
                color="black" if val > 0.5 * f.max() else "white")
    ax.set_xlim(-0.5, f.shape[1] - 0.5)
    ax.set_ylim(f.shape[0] - 0.5, -0.5)
    ax.set_xticks(np.arange(f.shape[1] + 1) - 0.5, minor=True)
    ax.set_yticks(np.arange(f.shape[0] + 1) - 0.5, minor=True)
    ax.grid(which="minor", color="0.5", linewidth=0.6)
    ax.tick_params(which="both", length=0, labelbottom=False, labelleft=False)
    if title:
        ax.set_title(title)
    return fig


def direction_image(mag, direction, n_directions=8, *, gamma=0.6):
    """An RGB image coding direction as hue and magnitude as brightness (Fig. 3.13).

    Parameters
    ----------
    mag : (H, W) array_like
    direction : (H, W) array_like of int
        Direction codes 0..n_directions-1 (e.g. Kirsch's k).
    """
    mag = v.as_float_array(mag, "mag", ndim=2)
    d = v.as_array(direction, "direction", shape=mag.shape, dtype_kind="iu")
    top = float(mag.max()) or 1.0
    hsv = np.stack([d / n_directions, np.ones_like(mag), (mag / top) ** gamma], axis=-1)
    return hsv_to_rgb(np.clip(hsv, 0, 1))


def subspace_plane(points, *, T_mag, T_angle, scatter=None, ax=None, limit=None):
    """Fig. 3.15: the edge component sqrt(E) against the rest sqrt(S - E), with a magnitude
    threshold (a vertical line) and an angle threshold (a ray from the origin).

    Parameters
    ----------
    points : dict
        Label -> (edge, rest) coordinates, e.g. ``{"B1": (1.0, 2.0), "B2": (0.4, 0.1)}``.
    T_mag : float
        Gradient-magnitude threshold: edge if sqrt(E) > T_mag (right of the vertical line).
    T_angle : float
        Angle threshold (radians): edge if theta < T_angle, theta measured from the edge axis.
    scatter : (N, 2) array_like, optional
        Many (edge, rest) pairs from a real image, drawn faintly.
    """
    fig, ax = (subplots(size=(4.6, 4.2)) if ax is None else (ax.figure, ax))
    pts = {k: np.asarray(p, float) for k, p in points.items()}
    if scatter is not None:
        s = v.as_float_array(scatter, "scatter", ndim=2)
        ax.scatter(s[:, 0], s[:, 1], s=3, color="0.6", alpha=0.4, label="camera patches")
    lim = limit or 1.15 * max(max(np.max(p) for p in pts.values()), T_mag)
    ax.axvline(T_mag, color="tab:blue", label=f"magnitude = {T_mag:g}")
    ax.plot([0, lim * np.cos(T_angle)], [0, lim * np.sin(T_angle)], color="tab:green",
            label=f"angle = {np.rad2deg(T_angle):.0f} deg")
    for name, (x, y) in pts.items():
        ax.scatter([x], [y], color="tab:red", zorder=3)
        ax.annotate(name, (x, y), xytext=(5, 5), textcoords="offset points")
    ax.set_xlim(0, lim)
    ax.set_ylim(0, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("edge component sqrt(E)")
    ax.set_ylabel("non-edge component sqrt(S - E)")
    ax.legend(fontsize=8, loc="upper right")
    return fig


def normals3d(points, normals, *, length=2.0, color=None, elev=35, azim=-60, title=None):
    """Short normal vectors at surface points in 3-D (Fig. 3.18), axes in equal voxel units.

    Volume axis 0 is drawn vertical, axes 1 and 2 horizontal; the box keeps the data's
    proportions, so a torus looks like a torus.
    """
    p = v.as_float_array(points, "points", ndim=2)
    n = v.as_float_array(normals, "normals", shape=p.shape)
    fig = Figure(figsize=(6, 4.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    u = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    colours = color if color is not None else 0.5 + 0.5 * u
    ax.quiver(p[:, 1], p[:, 2], p[:, 0], u[:, 1], u[:, 2], u[:, 0], length=length,
              colors=colours, linewidth=1.0)
    ax.scatter(p[:, 1], p[:, 2], p[:, 0], s=2, color="0.3")
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("axis 1")
    ax.set_ylabel("axis 2")
    ax.set_zlabel("axis 0")
    span = np.maximum(np.ptp(p, axis=0), 1.0) + 2 * length
    ax.set_box_aspect((span[1], span[2], span[0]))
    ax.locator_params(axis="z", nbins=3)
    if title:
        ax.set_title(title)
    return fig

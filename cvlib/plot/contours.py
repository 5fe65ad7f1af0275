"""Figures for contour following (Ballard & Brown §4.6, Figs. 4.19-4.20). Points are (row, col)."""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Rectangle

from . import image, subplots


def _grid(ax, mask):
    m = np.asarray(mask, bool)
    ax.imshow(m, cmap="Greys", vmin=0, vmax=2.2, interpolation="nearest")
    for r in range(m.shape[0] + 1):
        ax.axhline(r - 0.5, color="0.75", linewidth=0.5)
    for c in range(m.shape[1] + 1):
        ax.axvline(c - 0.5, color="0.75", linewidth=0.5)
    ax.set_xticks([])
    ax.set_yticks([])


def boundary_trace(mask, trace=None, steps=None, *, ax=None, title=None):
    """Fig. 4.19: a binary region on its pixel grid, the pixels a tracer visited (coloured) and,
    for the turtle, every step as an arrow (orange over region pixels, blue over background).

    Ballard & Brown §4.6, Fig. 4.19. `trace` is (K, 2) visited pixels; `steps` the turtle's
    (S, 3) positions and headings from ``turtle_trace(..., return_steps=True)``.
    """
    fig, ax = (subplots(size=(4.2, 4.2)) if ax is None else (ax.figure, ax))
    m = np.asarray(mask, bool)
    _grid(ax, m)
    if trace is not None:
        for r, c in np.asarray(trace):
            ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, color="tab:orange", alpha=0.55))
    if steps is not None:
        st = np.asarray(steps)
        for (r0, c0, _), (r1, c1, _) in zip(st[:-1], st[1:]):
            on = 0 <= r0 < m.shape[0] and 0 <= c0 < m.shape[1] and m[r0, c0]
            ax.annotate("", xy=(c1, r1), xytext=(c0, r0),
                        arrowprops=dict(arrowstyle="->", color="tab:red" if on else "tab:blue",
                                        lw=0.9, shrinkA=2, shrinkB=2))
    elif trace is not None:
        t = np.vstack([trace, trace[:1]])
        ax.plot(t[:, 1], t[:, 0], "-", color="tab:red", linewidth=1)
    ax.set_xlim(-1.5, m.shape[1] + 0.5)
    ax.set_ylim(m.shape[0] + 0.5, -1.5)
    if title:
        ax.set_title(title, fontsize=9)
    return fig


def contour_directions(phi, *, chosen=None):
    """Fig. 4.20: at a pixel, the gradient phi, the contour directions phi +- pi/2 and the retry
    directions psi +- pi/4, with the 8-neighbour each one selects.

    Ballard & Brown §4.6.1, Fig. 4.20.
    """
    from cvlib.contours import nearest_neighbour_step
    fig, ax = subplots(size=(4.6, 4.6))
    for r in range(-1, 2):
        for c in range(-1, 2):
            ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, color="0.6"))
    psi = phi + np.pi / 2
    arrows = [(phi, "gradient phi", "k", 2.2), (psi, "psi = phi + pi/2", "tab:red", 2.0),
              (phi - np.pi / 2, "phi - pi/2", "tab:pink", 1.2),
              (psi + np.pi / 4, "psi + pi/4", "tab:blue", 1.2),
              (psi - np.pi / 4, "psi - pi/4", "tab:green", 1.2)]
    for a, label, colour, lw in arrows:
        ax.annotate("", xy=(1.25 * np.cos(a), 1.25 * np.sin(a)), xytext=(0, 0),
                    arrowprops=dict(arrowstyle="->", color=colour, lw=lw))
        ax.text(1.45 * np.cos(a), 1.45 * np.sin(a), label, color=colour, fontsize=8,
                ha="center", va="center")
        if colour != "k":
            d = nearest_neighbour_step(float(a))
            ax.add_patch(Rectangle((d[1] - 0.45, d[0] - 0.45), 0.9, 0.9, color=colour, alpha=0.25))
    ax.plot([0], [0], "ks")
    ax.set_xlim(-1.9, 1.9)
    ax.set_ylim(1.9, -1.9)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(f"phi = {np.degrees(phi):.0f} deg (clockwise from +col)", fontsize=9)
    return fig


def followed_contour(img, path, *, ax=None, title=None, start=None, tries=None):
    """A grey-level contour followed from a start point, retries (step 3) marked in cyan.

    Ballard & Brown §4.6.1 (the contour follower adapted from [Martelli 1976]).
    """
    fig = image(img, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    p = np.asarray(path, float)
    ax.plot(p[:, 1], p[:, 0], "-", color="tab:red", linewidth=1.2)
    if tries is not None and len(tries):
        retry = p[1:][np.asarray(tries) == 1]
        ax.plot(retry[:, 1], retry[:, 0], ".", color="cyan", markersize=4)
    if start is not None:
        ax.plot(start[1], start[0], "o", color="yellow", markersize=6)
    return fig


def surface_voxels(voxels, *, truth_radius=None, centre=None):
    """Surface voxels linked in 3-D data, drawn as a 3-D scatter coloured by distance from the
    centre (§4.6.2)."""
    from matplotlib.figure import Figure
    fig = Figure(figsize=(5.2, 4.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    v = np.asarray(voxels, float)
    c = v.mean(axis=0) if centre is None else np.asarray(centre, float)
    d = np.sqrt(((v - c) ** 2).sum(axis=1))
    sc = ax.scatter(v[:, 2], v[:, 1], v[:, 0], c=d, cmap="viridis", s=2)
    fig.colorbar(sc, ax=ax, shrink=0.7, label="distance from centre")
    ax.set_xlabel("col")
    ax.set_ylabel("row")
    ax.set_zlabel("plane")
    ax.set_title(f"{len(v)} surface voxels" + (f" (ball R = {truth_radius})" if truth_radius else ""))
    return fig

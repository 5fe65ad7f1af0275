"""Figures for §2.3.2: the light-striping arrangement, stripe segmentation, range images.

Ballard & Brown §2.3.2, Figs. 2.25-2.27.
"""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from .. import _validate as v
from . import subplots

__all__ = ["stripe_arrangement", "stripe_labels", "points_3d", "intensity_and_range"]


def stripe_arrangement(scene: dict, n_planes: int = 4):
    """Fig. 2.25(a): the camera's viewpoint, the scene's surfaces and a few of the parallel light
    planes (drawn where they cut the scene's bounding box), in 3-D.

    Ballard & Brown §2.3.2, Fig. 2.25(a).
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    if not isinstance(scene, dict) or "polygons" not in scene:
        raise TypeError("`scene` must be a dict from cvlib.data.stripe_scene()")
    n_planes = v.integer(n_planes, "n_planes", min=1)
    polys = [np.asarray(p, float) for p in scene["polygons"]]
    allpts = np.vstack(polys)
    lo, hi = allpts.min(0), allpts.max(0)
    fig = Figure(figsize=(6, 5), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    # matplotlib's 3-D z axis is up: show the book's y up, depth z along the view
    sw = lambda p: p[:, [0, 2, 1]]
    ax.add_collection3d(Poly3DCollection([sw(p) for p in polys], facecolor="0.8",
                                         edgecolor="k", alpha=0.6))
    n = np.asarray(scene["plane_n"], float)
    for c in np.asarray(scene["offsets"])[:: max(1, len(scene["offsets"]) // n_planes)]:
        xs = np.array([lo[0], hi[0], hi[0], lo[0]])
        zs = np.array([lo[2], lo[2], hi[2], hi[2]])
        ys = (c - n[0] * xs - n[2] * zs) / n[1]                 # plane n . X = c, solved for y
        ax.add_collection3d(Poly3DCollection([np.column_stack([xs, zs, ys])],
                                             facecolor="gold", alpha=0.25))
    f = scene["f"]
    ax.scatter([0], [f], [0], color="k", s=30)
    ax.text(0, f, 0, "  viewpoint", fontsize=8)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[2], f + 0.5)
    ax.set_zlim(lo[1], hi[1])
    ax.set_xlabel("x")
    ax.set_ylabel("z")
    ax.set_zlabel("y")
    ax.view_init(elev=20, azim=-115)
    ax.set_title("(a) light planes over a wedge, and the viewpoint")
    return fig


def stripe_labels(rc, labels, shape, ax=None, title=None):
    """Stripe centres drawn at their image positions, coloured by a label (pieces or surfaces).

    Ballard & Brown §2.3.2, Fig. 2.25(c, d).
    """
    p = v.as_points(rc, "rc")
    lab = v.as_array(labels, "labels", shape=(len(p),), dtype_kind="iu")
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    fig, ax = (subplots(size=(4, 4)) if ax is None else (ax.figure, ax))
    ax.scatter(p[:, 1], p[:, 0], c=np.where(lab < 0, -1, lab % 10), cmap="tab10", vmin=-1,
               vmax=9, s=3)
    ax.set_xlim(-0.5, cols - 0.5)
    ax.set_ylim(rows - 0.5, -0.5)
    ax.set_aspect("equal")
    if title:
        ax.set_title(title)
    ax.set_xticks([])
    ax.set_yticks([])
    return fig


def points_3d(points, labels, title=None):
    """Triangulated 3-D points coloured by surface (y up in the drawing).

    Ballard & Brown §2.3.2, Fig. 2.25(d).
    """
    X = v.as_points(points, "points", dim=3)
    lab = v.as_array(labels, "labels", shape=(len(X),), dtype_kind="iu")
    fig = Figure(figsize=(5, 4.5), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    ax.scatter(X[:, 0], X[:, 2], X[:, 1], c=lab % 10, cmap="tab10", vmin=0, vmax=9, s=2)
    ax.set_xlabel("x")
    ax.set_ylabel("z")
    ax.set_zlabel("y")
    ax.view_init(elev=25, azim=70)   # roughly from the camera side
    if title:
        ax.set_title(title)
    return fig


def intensity_and_range(intensity, rng):
    """Fig. 2.26: an intensity image and its range image side by side (no return: grey).

    Ballard & Brown §2.3.2, Fig. 2.26.
    """
    from .imaging import depth_map
    from . import image
    inten = v.as_image(intensity, "intensity")
    r = v.as_float_array(rng, "rng", ndim=2, finite=False)
    v.same_shape(("intensity", inten), ("rng", r))
    fig, (a, b) = subplots(1, 2, size=(10, 3.6))
    image(inten, a, title="(a) intensity")
    depth_map(r, b, title="(b) range (m)", label="range (m)")
    return fig

"""Synthetic microscope cells and a blocks-world scene: stand-ins for Figs. 4.13 and 4.14.

``cells_scene`` imitates the blood-cell images of Fig. 4.14 (Lester's least-maximum-cost
search): bright elliptical cells with darker nuclei, two touching, one with a weak stretch of
boundary. ``blocks_world`` imitates the polyhedral scene of Ramer's Fig. 4.13: boxes with
flat, differently lit faces. (row, col) coordinates, float64, seeded.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import rotated_coordinates
from ._registry import synthetic
from .shapes import polygon_mask

__all__ = ["cells_scene", "blocks_world"]


@synthetic
def cells_scene(shape=(128, 128), n=5, seed=0, sigma=1.5, noise=0.04):
    """Cells in a microscope image (Fig. 4.14): ellipses of 0.65 with 0.45 nuclei on 0.25.

    Cells 0 and 1 touch; cell 2 has a 60 degree arc of boundary whose contrast is reduced by
    70% (a gap that a sum-of-costs search may leak through).

    Returns
    -------
    dict
        ``image``; ``labels`` (M, N) int (0 background, k + 1 for cell k); ``centres`` (n, 2);
        ``axes`` (n, 2) semi-axes (along the cell's own axes); ``angles`` (n,) orientations;
        ``weak_arc``: (start, end) polar angles (radians, clockwise on screen) of cell 2's weak
        boundary.

    Examples
    --------
    >>> out = cells_scene()
    >>> out["image"].shape, int(out["labels"].max())
    ((128, 128), 5)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n_: v.integer(x, n_, min=64))
    n = v.integer(n, "n", min=3, max=12)
    rng = np.random.default_rng(seed)
    rr, cc = np.mgrid[:M, :N].astype(float)
    centres, axes, angles = [], [], []
    # cells 0 and 1 touch: place 1 next to 0 along a random direction
    a0 = rng.uniform(10, 16, 2)
    c0 = np.array([M * 0.3, N * 0.3]) + rng.uniform(-3, 3, 2)
    for k in range(n):
        ax = rng.uniform(10, 16, 2) if k else a0
        ang = rng.uniform(0, np.pi)
        if k == 0:
            c = c0
        elif k == 1:
            c = c0 + np.array([0.0, a0.max() + ax.max() - 2])
            ang = 0.0
            ax = np.array([ax[0], ax[1]])
        else:
            for _ in range(500):
                c = rng.uniform([20, 20], [M - 20, N - 20])
                if all(np.hypot(*(c - p)) > 34 for p in centres):
                    break
        centres.append(c)
        axes.append(ax)
        angles.append(ang)
    labels = np.zeros((M, N), dtype=int)
    img = np.full((M, N), 0.25)
    weak = np.zeros((M, N))
    arc = (np.pi / 6, np.pi / 2)
    for k, (c, ax, ang) in enumerate(zip(centres, axes, angles)):
        y, x = rr - c[0], cc - c[1]
        u, w = rotated_coordinates(rr, cc, c, ang)
        inside = (u / ax[0]) ** 2 + (w / ax[1]) ** 2 <= 1
        nucleus = (u / (0.4 * ax[0])) ** 2 + (w / (0.4 * ax[1])) ** 2 <= 1
        labels[inside & (labels == 0)] = k + 1
        img[inside] = 0.65
        img[nucleus] = 0.45
        if k == 2:
            polar = np.arctan2(y, x)
            ring = inside & ((u / ax[0]) ** 2 + (w / ax[1]) ** 2 > 0.55)
            weak[ring & (polar > arc[0]) & (polar < arc[1])] = 1.0
    # the weak arc: pull the rim of cell 2 toward the background by 70% of the contrast
    weak = ndi.gaussian_filter(weak, 1.0)
    img = img - 0.7 * (0.65 - 0.25) * np.clip(weak * 2, 0, 1)
    img = ndi.gaussian_filter(img, sigma) if sigma > 0 else img
    img = img + noise * rng.standard_normal((M, N))
    return {"image": img, "labels": labels, "centres": np.array(centres), "axes": np.array(axes),
            "angles": np.array(angles), "weak_arc": arc}


@synthetic
def blocks_world(shape=(256, 256), seed=0, noise=0.02):
    """Three boxes with flat faces (Fig. 4.13, Ramer's polyhedral scene).

    Each box is an oblique projection of a parallelepiped: a front face (0.55), a top (0.75)
    and a side (0.35) on a 0.15 background; boxes do not overlap.

    Returns
    -------
    dict
        ``image``; ``labels`` (M, N) int face labels; ``segments`` (K, 2, 2): every box edge
        ``[(r0, c0), (r1, c1)]``, 9 per box.

    Examples
    --------
    >>> out = blocks_world()
    >>> out["image"].shape, out["segments"].shape
    ((256, 256), (27, 2, 2))
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n_: v.integer(x, n_, min=64))
    rng = np.random.default_rng(seed)
    sy, sx = M / 256.0, N / 256.0
    boxes = [  # front-bottom-left corner (row, col), width, height, depth offset (d_row, d_col)
        ((110, 30), 60, 50, (-22, 30)),
        ((225, 40), 75, 60, (-18, 35)),
        ((200, 160), 55, 90, (-25, 28)),
    ]
    img = np.full((M, N), 0.15)
    labels = np.zeros((M, N), dtype=int)
    segments = []
    for k, ((r, c), w, h, (dr, dc)) in enumerate(boxes):
        r = r + rng.uniform(-3, 3)
        c = c + rng.uniform(-3, 3)
        P = {"a": (r, c), "b": (r, c + w), "c": (r - h, c + w), "d": (r - h, c),
             "e": (r - h + dr, c + dc), "f": (r - h + dr, c + w + dc), "g": (r + dr, c + w + dc)}
        P = {key: (p[0] * sy, p[1] * sx) for key, p in P.items()}
        faces = [("abcd", 0.55), ("dcfe", 0.75), ("bgfc", 0.35)]
        for j, (name, value) in enumerate(faces):
            mask = polygon_mask((M, N), [P[ch] for ch in name])
            img[mask] = value
            labels[mask] = 3 * k + j + 1
        for e in ("ab", "bc", "cd", "da", "de", "ef", "fc", "bg", "gf"):
            segments.append([P[e[0]], P[e[1]]])
    img = img + noise * rng.standard_normal((M, N))
    return {"image": img, "labels": labels, "segments": np.array(segments)}

"""Shapes with known parameters for the boundary detectors of Chapter 4.

Each generator draws a shape whose boundary is known exactly (a disk, an ellipse, the "pond"
polygon of Fig. 4.9, a small binary blob) so that a detector's answer can be checked against
the truth. Grey levels are float64, (row, col) coordinates, seeded noise.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import ellipse_mask
from ._registry import synthetic

__all__ = ["POND", "SMALL_BLOB", "polygon_mask", "blurred_disk", "ellipse_scene", "pond_scene",
           "ght_shapes", "small_blob", "oblique_step"]

#: The "pond" polygon of Fig. 4.9 (an irregular, non-convex outline), (row, col) offsets.
POND = np.array([(-30, -10), (-20, -32), (5, -38), (28, -22), (34, 4), (20, 30), (-4, 26),
                 (-24, 34), (-36, 12)], dtype=float)

#: A hand-made 12 x 12 four-connected blob with concavities (Fig. 4.19).
SMALL_BLOB = np.array([
    [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0],
    [0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0],
    [0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1, 0],
    [0, 1, 1, 1, 0, 0, 1, 1, 1, 1, 0, 0],
    [0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 0, 0],
    [0, 0, 1, 1, 1, 0, 1, 1, 1, 1, 0, 0],
    [0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 0],
    [0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0],
    [0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]], dtype=bool)


def polygon_mask(shape, vertices):
    """Pixels (row, col) whose centres lie inside the polygon `vertices` (K, 2) (row, col).

    Examples
    --------
    >>> int(polygon_mask((10, 10), [[2, 2], [2, 7], [7, 7], [7, 2]]).sum())
    36
    """
    from matplotlib.path import Path
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    verts = v.as_points(vertices, "vertices", min_count=3)
    rr, cc = np.mgrid[:M, :N]
    inside = Path(verts[:, ::-1]).contains_points(np.column_stack([cc.ravel(), rr.ravel()]),
                                                  radius=1e-9)
    return inside.reshape(M, N)


def _finish(img, sigma, noise, rng):
    img = ndi.gaussian_filter(img, sigma) if sigma > 0 else img
    return img + noise * rng.standard_normal(img.shape) if noise > 0 else img


@synthetic
def blurred_disk(shape=(128, 128), center=(64.0, 64.0), radius=30.0, inside=1.0, outside=0.0,
                 sigma=1.0, noise=0.0, seed=0):
    """A disk of known centre and radius, blurred, with noise (Figs. 4.2, 4.4, 4.6, 4.20).

    Returns
    -------
    img : (M, N) ndarray

    Examples
    --------
    >>> img = blurred_disk(sigma=0)
    >>> float(img[64, 64]), float(img[0, 0])
    (1.0, 0.0)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    r0, c0 = v.pair(center, "center")
    radius = v.positive(radius, "radius")
    rr, cc = np.mgrid[:M, :N]
    img = np.where(np.hypot(rr - r0, cc - c0) <= radius, float(inside), float(outside))
    return _finish(img, v.positive(sigma, "sigma", strict=False),
                   v.positive(noise, "noise", strict=False), np.random.default_rng(seed))


@synthetic
def ellipse_scene(shape=(128, 128), center=(64.0, 60.0), a=30.0, b=18.0, theta=0.0, inside=1.0,
                  outside=0.0, sigma=1.0, noise=0.0, seed=0):
    """An ellipse with semi-axis `a` along x = col and `b` along y = row, rotated by `theta`.

    For Algorithm 4.2 and Eqs. 4.7 (§4.3.3, Fig. 4.9's ellipse). `theta` turns the a-axis from
    +col toward +row (clockwise on screen).

    Examples
    --------
    >>> img = ellipse_scene(sigma=0)
    >>> float(img[64, 60 + 29]), float(img[64 + 19, 60])
    (1.0, 0.0)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    r0, c0 = v.pair(center, "center")
    a, b = v.positive(a, "a"), v.positive(b, "b")
    theta = v.number(theta, "theta")
    img = np.where(ellipse_mask((M, N), (r0, c0), (a, b), theta), float(inside), float(outside))
    return _finish(img, v.positive(sigma, "sigma", strict=False),
                   v.positive(noise, "noise", strict=False), np.random.default_rng(seed))


def _placed(vertices, centre, scale, rotation):
    """Polygon offsets scaled, rotated by `rotation` (clockwise on screen) and moved to `centre`."""
    c, s = np.cos(rotation), np.sin(rotation)
    dr, dc = vertices[:, 0] * scale, vertices[:, 1] * scale
    return np.column_stack([centre[0] + s * dc + c * dr, centre[1] + c * dc - s * dr])


@synthetic
def pond_scene(shape=(200, 260), center=(100.0, 130.0), scale=1.0, rotation=0.0, inside=0.8,
               outside=0.2, sigma=1.0, noise=0.0, background=None, seed=0):
    """The pond polygon of Figs. 4.8 and 4.9 at a known position, scale and rotation.

    Parameters
    ----------
    center : (float, float)
        Where the polygon's offset origin is pasted (row, col).
    scale, rotation : float
        Similarity transform of the offsets (rotation clockwise on screen, radians).
    background : (M, N) array_like, optional
        A texture to paste the pond into (Fig. 4.9d's aerial setting), instead of `outside`.

    Returns
    -------
    dict
        ``image``, ``mask``, ``vertices`` (K, 2) and ``reference``: the polygon's area centroid
        carried through the same transform (the point a generalised Hough transform built on
        the centroid should find).

    Examples
    --------
    >>> out = pond_scene(sigma=0)
    >>> out["image"].shape, bool(out["mask"][100, 130])
    ((200, 260), True)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    centre = np.array(v.pair(center, "center"))
    verts = _placed(POND, centre, v.positive(scale, "scale"), v.number(rotation, "rotation"))
    mask = polygon_mask((M, N), verts)
    if background is None:
        img = np.where(mask, float(inside), float(outside))
    else:
        img = v.as_image(background, "background").copy()[:M, :N]
        img[mask] = float(inside)
    x, y = verts[:, 1], verts[:, 0]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    area = cross.sum() / 2
    ref = np.array([((y + np.roll(y, -1)) * cross).sum(), ((x + np.roll(x, -1)) * cross).sum()])
    img = _finish(img, v.positive(sigma, "sigma", strict=False),
                  v.positive(noise, "noise", strict=False), np.random.default_rng(seed))
    return {"image": img, "mask": mask, "vertices": verts, "reference": ref / (6 * area)}


@synthetic
def ght_shapes(sigma=1.0, noise=0.0, seed=0):
    """Three shapes on a 160 x 480 canvas: an ellipse, the pond and a star (Fig. 4.9a).

    Returns
    -------
    dict
        ``image``; ``masks`` (3, 160, 480); ``centres`` (3, 2) where each shape was pasted
        (ellipse (80, 80), pond (80, 240), star (80, 400)); ``pond_reference``: the pond's
        area centroid.

    Examples
    --------
    >>> ght_shapes()["image"].shape
    (160, 480)
    """
    rng = np.random.default_rng(seed)
    shape = (160, 480)
    rr, cc = np.mgrid[:160, :480]
    ell = ((rr - 80) / 18.0) ** 2 + ((cc - 80) / 30.0) ** 2 <= 1
    pond = pond_scene(shape, (80, 240), sigma=0)
    t = np.arange(10) * np.pi / 5 - np.pi / 2
    radius = np.where(np.arange(10) % 2 == 0, 35.0, 15.0)
    star = polygon_mask(shape, np.column_stack([80 + radius * np.sin(t), 400 + radius * np.cos(t)]))
    masks = np.array([ell, pond["mask"], star])
    img = np.where(masks.any(axis=0), 0.8, 0.2)
    img = _finish(img, v.positive(sigma, "sigma", strict=False),
                  v.positive(noise, "noise", strict=False), rng)
    return {"image": img, "masks": masks, "centres": np.array([[80, 80], [80, 240], [80, 400]],
                                                              dtype=float),
            "pond_reference": pond["reference"]}


@synthetic
def small_blob():
    """The 12 x 12 four-connected blob of Fig. 4.19 (a fixed array, written out in the code).

    Examples
    --------
    >>> small_blob().shape, int(small_blob().sum())
    ((12, 12), 52)
    """
    return SMALL_BLOB.copy()


@synthetic
def oblique_step(shape=(8, 8), angle_deg=30.0, low=0.0, high=1.0, sigma=1.0, noise=0.05, seed=0):
    """A straight step edge through the image centre at `angle_deg` (Figs. 4.10, 4.11).

    The edge line runs at `angle_deg` from +col toward +row (clockwise on screen); the bright
    side is where ``-sin(a) (col - cc) + cos(a) (row - rc) > 0``, so the gradient points at
    ``angle + 90`` degrees and the contour direction ``psi = phi + 90`` runs along the edge.

    Examples
    --------
    >>> img = oblique_step(shape=(9, 9), angle_deg=0.0, sigma=0, noise=0)
    >>> float(img[0, 4]), float(img[8, 4])
    (0.0, 1.0)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=2))
    a = np.deg2rad(v.number(angle_deg, "angle_deg"))
    rr, cc = np.mgrid[:M, :N].astype(float)
    rc, ccen = (M - 1) / 2, (N - 1) / 2
    side = -np.sin(a) * (cc - ccen) + np.cos(a) * (rr - rc)
    img = np.where(side > 0, float(high), float(low))
    return _finish(img, v.positive(sigma, "sigma", strict=False),
                   v.positive(noise, "noise", strict=False), np.random.default_rng(seed))

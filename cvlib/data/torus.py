"""A solid torus in a voxel volume, for the 3-D edge operator (Ballard & Brown §3.3.3, Fig. 3.18)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ._registry import synthetic


@synthetic
def torus_volume(size: int = 64, R: float = 20.0, r: float = 8.0, blur: float = 0.7,
                 supersample: int = 2):
    """A solid torus (1 inside, 0 outside), centred, its axis along volume axis 0.

    Stands in for the synthetic torus of Fig. 3.18 (Zucker-Hummel operator).

    Parameters
    ----------
    size : int
        The volume is (size, size, size); axes (0, 1, 2) play the book's (x, y, z) roles with
        the torus's symmetry axis along axis 0.
    R, r : float
        Distance from the centre to the tube's centre line, and the tube's radius (voxels).
    blur : float
        Gaussian blur (sigma, voxels) after rendering; 0 for none.
    supersample : int
        Samples per voxel along each axis for the inside fraction.

    Returns
    -------
    dict
        ``volume`` (float), ``centre`` (3,), ``R``, ``r``.
    """
    size = v.integer(size, "size", min=8)
    R = v.positive(R, "R")
    r = v.positive(r, "r")
    k = v.integer(supersample, "supersample", min=1)
    c = (size - 1) / 2
    sub = (np.arange(k) + 0.5) / k - 0.5
    vol = np.zeros((size, size, size))
    g = np.arange(size) - c
    for s0 in sub:
        for s1 in sub:
            for s2 in sub:
                a, b, cc = np.meshgrid(g + s0, g + s1, g + s2, indexing="ij", sparse=True)
                vol += (np.hypot(b, cc) - R) ** 2 + a ** 2 <= r ** 2
    vol /= k ** 3
    if v.positive(blur, "blur", strict=False) > 0:
        vol = ndi.gaussian_filter(vol, blur)
    return {"volume": vol, "centre": np.full(3, c), "R": R, "r": r}


def torus_normal(points, centre, R):
    """Outward unit normals of the torus surface nearest to `points` ((N, 3), volume axes).

    The nearest point of the tube's centre line to p is R (0, p1, p2) / |(p1, p2)| (relative to
    the centre); the normal is the unit vector from it to p.
    """
    p = v.as_float_array(points, "points", ndim=2) - v.as_float_array(centre, "centre",
                                                                       shape=(3,))
    ring = np.hypot(p[:, 1], p[:, 2])
    core = np.zeros_like(p)
    core[:, 1:] = R * p[:, 1:] / np.maximum(ring, 1e-12)[:, None]
    d = p - core
    return d / np.maximum(np.linalg.norm(d, axis=1), 1e-12)[:, None]

"""Ideal area-sampled step edges in 2-D and 3-D (Ballard & Brown §3.3.1 Fig. 3.11, §3.3.3)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic


def _uniform_sum_cdf(x, a, b):
    """P(X + Y <= x) for X ~ U(-a/2, a/2), Y ~ U(-b/2, b/2): the area of a pixel cut by a line."""
    if min(a, b) < 1e-12:
        return np.clip(x / max(a, b, 1e-300) + 0.5, 0.0, 1.0)
    ramp2 = lambda t: np.maximum(t, 0.0) ** 2
    s, d = (a + b) / 2, (a - b) / 2
    return (ramp2(x + s) - ramp2(x + d) - ramp2(x - d) + ramp2(x - s)) / (2 * a * b)


@synthetic
def step_edge(shape=(7, 7), phi: float = 0.0, offset: float = 0.0, h: float = 1.0,
              supersample=None):
    """A step edge of height h whose bright side faces direction phi, area-sampled (Fig. 3.11).

    Stands in for the edge model of Fig. 3.11 (orientation and displacement sensitivity).

    Parameters
    ----------
    shape : (int, int)
    phi : float
        Gradient direction in radians, from +col toward +row (clockwise on screen).
    offset : float
        Signed distance (pixels) of the edge line from the centre of the middle pixel, along
        the direction phi.
    h : float
        Step height: pixels wholly on the bright side are h, wholly on the dark side 0.
    supersample : int, optional
        None: the exact covered area (closed form: the pixel's area on the bright side of a
        line is the CDF of a sum of two uniform variables). An integer n: the fraction of
        n x n sample points on the bright side.

    Returns
    -------
    (H, W) ndarray
    """
    rows, cols = v.pair(shape, "shape", v.integer)
    if rows < 1 or cols < 1:
        raise ValueError(f"`shape` must be positive, got {(rows, cols)}")
    phi = v.number(phi, "phi")
    offset = v.number(offset, "offset")
    h = v.number(h, "h")
    n = np.array([np.cos(phi), np.sin(phi)])           # (x, y) = (col, row)
    y, x = np.mgrid[0:rows, 0:cols].astype(float)
    y -= (rows - 1) / 2
    x -= (cols - 1) / 2
    d = n[0] * x + n[1] * y - offset                   # signed distance of each pixel centre
    if supersample is None:
        return h * _uniform_sum_cdf(d, abs(n[0]), abs(n[1]))
    k = v.integer(supersample, "supersample", min=1)
    sub = (np.arange(k) + 0.5) / k - 0.5
    su, sv = np.meshgrid(sub, sub)
    proj = n[0] * su.ravel() + n[1] * sv.ravel()
    return h * np.mean(d[..., None] + proj > 0, axis=-1)


@synthetic
def step_volume(normal=(1.0, 0.0, 0.0), size: int = 3, offset: float = 0.0,
                supersample: int = 16):
    """A planar 3-D step (1 on the side `normal` points to, 0 behind), voxel-area sampled.

    Stands in for the surface data of §3.3.3 (Zucker-Hummel operator, Figs. 3.17-3.18 and
    Exercise 3.2).

    Parameters
    ----------
    normal : (3,) array_like
        Direction of increasing value, in the volume's axis order (axis 0, 1, 2).
    size : int
        Edge length of the cubic volume (odd, so that a voxel sits at the centre).
    offset : float
        Signed distance of the plane from the centre voxel's centre along `normal`.
    supersample : int
        Samples per voxel along each axis.

    Returns
    -------
    (size, size, size) ndarray
        The fraction of each voxel on the bright side.
    """
    nrm = v.as_float_array(normal, "normal", shape=(3,))
    if not np.linalg.norm(nrm) > 0:
        raise ValueError("`normal` must be non-zero")
    nrm = nrm / np.linalg.norm(nrm)
    size = v.odd(size, "size")
    offset = v.number(offset, "offset")
    k = v.integer(supersample, "supersample", min=1)
    centres = np.arange(size) - size // 2
    sub = (np.arange(k) + 0.5) / k - 0.5
    c = np.einsum("i,i...->...", nrm, np.stack(np.meshgrid(centres, centres, centres,
                                                            indexing="ij")))
    s = np.einsum("i,i...->...", nrm, np.stack(np.meshgrid(sub, sub, sub, indexing="ij")))
    return np.mean((c[..., None] + s.ravel()) > offset, axis=-1)

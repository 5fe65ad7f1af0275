"""The Zucker-Hummel three-dimensional surface operator: Ballard & Brown §3.3.3, Eqs. 3.31-3.32,
Figs. 3.17-3.18.

A volume ``vol[i0, i1, i2]`` has its axes (0, 1, 2) in the roles of the book's (x, y, z); the
normal ``n = (a, b, c)`` has one component per axis, in that order, and points toward increasing
values (into a bright object).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["zucker_hummel_kernels", "surface_normals", "surface_elements"]


def zucker_hummel_kernels(size: int = 3):
    """The basis g1 = x/r, g2 = y/r, g3 = z/r sampled on a size^3 domain (Eq. 3.31, Fig. 3.17).

    Ballard & Brown §3.3.3, Eq. 3.31, Fig. 3.17.

    Parameters
    ----------
    size : int
        Odd edge length of the domain D (3 in the book; Exercise 3.2 asks for 5).

    Returns
    -------
    (3, size, size, size) ndarray
        ``K[i][o0, o1, o2] = o_i / |o|`` at voxel-centre offsets o = -(size//2)..size//2, and 0
        at the centre. For size 3, g1's slice at x = +1 holds sqrt(3)/3 at the corners,
        sqrt(2)/2 at the edge midpoints and 1 at the centre; the x = -1 slice is its negative
        (the scan kept only the 0 and +1 slices of Fig. 3.17).

    Examples
    --------
    >>> g1 = zucker_hummel_kernels()[0]
    >>> np.round(g1[2], 4).tolist()
    [[0.5774, 0.7071, 0.5774], [0.7071, 1.0, 0.7071], [0.5774, 0.7071, 0.5774]]
    """
    size = v.odd(size, "size", min=3)
    k = size // 2
    o = np.stack(np.meshgrid(*[np.arange(-k, k + 1.0)] * 3, indexing="ij"))
    r = np.sqrt(np.sum(o ** 2, axis=0))
    r[k, k, k] = 1.0                # the centre: 0 / 1 = 0
    return o / r


def surface_normals(vol, size: int = 3):
    """The unnormalised surface normal n = (a, b, c) at every voxel (Eq. 3.32).

    Ballard & Brown §3.3.3, Eq. 3.32, Fig. 3.18.

    Parameters
    ----------
    vol : (D, H, W) array_like
    size : int
        Operator size (odd).

    Returns
    -------
    (3, D, H, W) ndarray
        ``a = sum_D g1(x) f(x0 + x)`` and likewise b, c: correlations with the three kernels
        (reflected borders). |n| is the surface strength.

    Notes
    -----
    Eq. 3.32 prints f(x - x0); as a correlation at x0 it must read f(x0 + x). The printed form
    flips the normal. On a unit step f = [x > 0] sampled at voxel centres, a = 1 + 2 sqrt(2) +
    4/sqrt(3) = 6.1378 for the 3^3 operator.

    Examples
    --------
    >>> vol = np.zeros((5, 5, 5)); vol[3:] = 1.0
    >>> n = surface_normals(vol)[:, 2, 2, 2]
    >>> np.round(n, 4).tolist()
    [6.1378, 0.0, 0.0]
    """
    vol = v.as_float_array(vol, "vol", ndim=3, min_shape=(2, 2, 2))
    return np.stack([ndi.correlate(vol, g, mode="reflect") for g in zucker_hummel_kernels(size)])


def surface_elements(vol, T: float, size: int = 3):
    """Surface elements: voxels where |n| exceeds T (surface thresholding, §3.3.3).

    Ballard & Brown §3.3.3, Fig. 3.18.

    Returns
    -------
    mask : (D, H, W) bool ndarray
    normals : (3, D, H, W) ndarray
        As from :func:`surface_normals`.

    Examples
    --------
    >>> vol = np.zeros((6, 6, 6)); vol[3:] = 1.0
    >>> mask, _ = surface_elements(vol, T=3.0)
    >>> sorted(set(np.argwhere(mask)[:, 0].tolist()))
    [2, 3]
    """
    T = v.number(T, "T")
    n = surface_normals(vol, size)
    return np.sqrt(np.sum(n ** 2, axis=0)) > T, n

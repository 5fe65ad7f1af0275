"""Triangulation (§3.4, §3.4.1 steps 3-4): lines of sight, planes and their intersections.

Frames as in :mod:`cvlib.stereo`: x right, y down, z into the scene; image coordinates in pixels
relative to the principal point.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["triangulate_parallel", "line_of_sight", "ray_plane", "triangulate_rays"]

def triangulate_parallel(xl, xr, y, f: float, baseline: float):
    """3-D points from matched pixels of a rectified, parallel-axis stereo pair.

    Ballard & Brown §3.4.1 (steps 3-4 for parallel cameras; geometry of §2.2.2).

    Parameters
    ----------
    xl, xr : array_like
        Column coordinates of the match in the left and right image, relative to the principal
        point (pixels).
    y : array_like
        Row coordinate (the same in both images), relative to the principal point.
    f : float
        Focal length in pixels (> 0).
    baseline : float
        Distance between the optical centres along x (> 0); the right camera sits at
        ``(baseline, 0, 0)`` in the left camera's frame.

    Returns
    -------
    X, Y, Z : ndarray
        The point in the left camera's frame: ``Z = f B / (xl - xr)``, ``X = xl Z / f``,
        ``Y = y Z / f``.

    Notes
    -----
    Non-positive disparity means the lines of sight do not meet in front of the cameras;
    those points raise ValueError rather than returning a negative or infinite depth.

    Examples
    --------
    >>> X, Y, Z = triangulate_parallel(30.0, 10.0, -5.0, f=500.0, baseline=0.2)
    >>> float(Z), float(X), float(Y)
    (5.0, 0.3, -0.05)
    """
    xl = v.as_float_array(xl, "xl", ndim=None)
    xr = v.as_float_array(xr, "xr", ndim=None)
    y = v.as_float_array(y, "y", ndim=None)
    f = v.positive(f, "f")
    baseline = v.positive(baseline, "baseline")
    try:
        xl, xr, y = np.broadcast_arrays(xl, xr, y)
    except ValueError:
        raise ValueError(f"`xl`, `xr` and `y` must broadcast together, got shapes "
                         f"{np.shape(xl)}, {np.shape(xr)}, {np.shape(y)}") from None
    d = xl - xr
    if np.any(d <= 0):
        raise ValueError(f"disparity `xl - xr` must be > 0 everywhere, got "
                         f"{int(np.count_nonzero(d <= 0))} value(s) <= 0")
    Z = f * baseline / d
    return xl * Z / f, y * Z / f, Z


def line_of_sight(xy, f: float, center=(0.0, 0.0, 0.0), rotation=None):
    """The line of sight of image point(s): the inverse perspective transform.

    Ballard & Brown §3.4 and §3.4.1 step 3 (Appendix 1's inverse perspective).

    Parameters
    ----------
    xy : (N, 2) or (2,) array_like
        Image points ``(x, y)`` relative to the principal point, in pixels (x right, y down).
    f : float
        Focal length in pixels.
    center : (3,) array_like
        The camera's optical centre in world coordinates.
    rotation : (3, 3) array_like, optional
        World-to-camera rotation ``Rw`` (camera coordinates ``= Rw @ (P - center)``);
        identity by default.

    Returns
    -------
    c : (N, 3) ndarray
        A point on each line (the optical centre).
    d : (N, 3) ndarray
        Unit direction of each line, in world coordinates, pointing into the scene.

    Examples
    --------
    >>> c, d = line_of_sight([0.0, 0.0], f=100.0)
    >>> d.tolist()
    [[0.0, 0.0, 1.0]]
    """
    xy = v.as_points(xy, "xy")
    f = v.positive(f, "f")
    center = v.as_float_array(center, "center", shape=(3,))
    rot = np.eye(3) if rotation is None else v.as_float_array(rotation, "rotation", shape=(3, 3))
    if not np.allclose(rot @ rot.T, np.eye(3), atol=1e-9):
        raise ValueError("`rotation` must be orthonormal (R @ R.T == I)")
    rays = np.column_stack([xy, np.full(len(xy), f)]) @ rot  # = (rot.T @ ray.T).T
    d = rays / np.linalg.norm(rays, axis=1, keepdims=True)
    return np.broadcast_to(center, d.shape).copy(), d


def ray_plane(c, d, normal, offset: float):
    """Where lines of sight meet a known plane ``normal . P = offset`` (e.g. the ground).

    Ballard & Brown §3.4 (a line and a plane not containing it meet in one point).

    Parameters
    ----------
    c, d : (N, 3) or (3,) array_like
        Points on the lines and their directions (as from :func:`line_of_sight`).
    normal : (3,) array_like
        The plane's normal (any length).
    offset : float
        The plane is ``normal . P = offset``.

    Returns
    -------
    (N, 3) ndarray
        The intersection points; ValueError for a line parallel to the plane, or one that
        meets it behind its starting point (``P = c + t d`` with t < 0).

    Examples
    --------
    >>> ray_plane([0, 0, 0], [0, 1, 4], normal=[0, 1, 0], offset=1.5).tolist()  # y down
    [[0.0, 1.5, 6.0]]
    """
    c = v.as_points(c, "c", dim=3)
    d = v.as_points(d, "d", dim=3)
    nrm = v.as_float_array(normal, "normal", shape=(3,))
    if not np.linalg.norm(nrm) > 0:
        raise ValueError("`normal` must not be the zero vector")
    offset = v.number(offset, "offset")
    c, d = np.broadcast_arrays(c, d)
    denom = d @ nrm
    if np.any(np.abs(denom) < 1e-12 * np.linalg.norm(d, axis=1) * np.linalg.norm(nrm)):
        raise ValueError("`d` must not be parallel to the plane (the line never meets it)")
    t = (offset - c @ nrm) / denom
    if np.any(t < 0):
        raise ValueError(f"{int(np.sum(t < 0))} line(s) meet the plane behind the camera")
    return c + t[:, None] * d


def triangulate_rays(c1, d1, c2, d2):
    """Intersect two lines of sight: the midpoint of their common perpendicular.

    Ballard & Brown §3.4.1, step 4 ("intersect the lines").

    Parameters
    ----------
    c1, d1 : (N, 3) or (3,) array_like
        A point on each first line and its direction (need not be unit).
    c2, d2 : (N, 3) or (3,) array_like
        The same for the second lines.

    Returns
    -------
    point : (N, 3) ndarray
        The midpoint of the shortest segment joining each pair of lines.
    gap : (N,) ndarray
        Length of that segment: 0 when the lines really meet; with noisy matches it measures
        how far they miss each other.

    Notes
    -----
    With ``w = c1 - c2``, the closest points ``c1 + s d1`` and ``c2 + t d2`` solve the 2 x 2
    normal equations ``[d1.d1, -d1.d2; d1.d2, -d2.d2] (s, t) = (-d1.w, -d2.w)``. Real lines of
    sight are never exactly coplanar, which is why the book's "intersect" is done this way.
    Parallel lines have no unique closest points and raise ValueError.

    Examples
    --------
    >>> p, gap = triangulate_rays([0, 0, 0], [0, 0, 1], [1, 0, 0], [-1, 0, 4])
    >>> p.tolist(), gap.tolist()
    ([[0.0, 0.0, 4.0]], [0.0])
    """
    c1, d1, c2, d2 = (v.as_points(a, n, dim=3) for a, n in
                      ((c1, "c1"), (d1, "d1"), (c2, "c2"), (d2, "d2")))
    n = max(len(c1), len(d1), len(c2), len(d2))
    c1, d1, c2, d2 = (np.broadcast_to(a, (n, 3)) for a in (c1, d1, c2, d2))
    w = c1 - c2
    a, b, c = (d1 * d1).sum(1), (d1 * d2).sum(1), (d2 * d2).sum(1)
    dw1, dw2 = (d1 * w).sum(1), (d2 * w).sum(1)
    det = a * c - b * b
    if np.any(det <= 1e-12 * a * c):
        raise ValueError("`d1` and `d2` must not be parallel (the lines of sight never meet)")
    s = (b * dw2 - c * dw1) / det
    t = (a * dw2 - b * dw1) / det
    p1 = c1 + s[:, None] * d1
    p2 = c2 + t[:, None] * d2
    return (p1 + p2) / 2, np.linalg.norm(p1 - p2, axis=1)

"""Ray casting of scenes made of planar convex polygons, for the range sensors of §2.3.2.

A scene is a list of polygons, each a ``(k, 3)`` array of vertices in order around its boundary
(convex, planar). :func:`cast` finds where each ray first meets the scene. :func:`camera_rays`
builds the rays of the book's camera: viewpoint at ``(0, 0, f)``, image plane ``z = 0``, scene at
negative z, pixel ``(row, col)`` at ``x = (col - c0) pitch``, ``y = (r0 - row) pitch`` with
``(r0, c0)`` the image centre (y up).

Ballard & Brown §2.2.2 (the camera of Fig. 2.2), §2.3.2 (Figs. 2.25, 2.26).
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["polygon_planes", "cast", "camera_rays", "pixel_to_image", "box", "quad"]


def _polygons(polygons):
    if isinstance(polygons, np.ndarray) and polygons.ndim == 3:
        polygons = list(polygons)
    if not isinstance(polygons, (list, tuple)) or not polygons:
        raise TypeError(f"`polygons` must be a non-empty list of (k, 3) arrays, "
                        f"got {v.describe(polygons)}")
    out = []
    for i, p in enumerate(polygons):
        arr = v.as_float_array(p, f"polygons[{i}]", ndim=2)
        if arr.shape[1] != 3 or arr.shape[0] < 3:
            raise ValueError(f"`polygons[{i}]` must have shape (k >= 3, 3), got {arr.shape}")
        out.append(arr)
    return out


def polygon_planes(polygons):
    """Unit normal n and offset c (n . X = c) of each polygon's plane.

    The normal follows the right-hand rule over the vertex order.

    Returns
    -------
    normals : (P, 3) ndarray
    offsets : (P,) ndarray

    Ballard & Brown §2.3.2 (planar surfaces of the light-striping example).

    Examples
    --------
    >>> n, c = polygon_planes([[[0, 0, -1], [1, 0, -1], [0, 1, -1]]])
    >>> n.tolist(), c.tolist()
    ([[0.0, 0.0, 1.0]], [-1.0])
    """
    polys = _polygons(polygons)
    normals, offsets = [], []
    for i, p in enumerate(polys):
        n = np.cross(p[1] - p[0], p[2] - p[0])
        if np.linalg.norm(n) < 1e-12:
            raise ValueError(f"`polygons[{i}]` has collinear first vertices")
        n /= np.linalg.norm(n)
        if np.abs((p - p[0]) @ n).max() > 1e-9 * max(1.0, np.abs(p).max()):
            raise ValueError(f"`polygons[{i}]` is not planar")
        normals.append(n)
        offsets.append(n @ p[0])
    return np.array(normals), np.array(offsets)


def cast(origins, directions, polygons, t_min: float = 1e-9):
    """First intersection of each ray o + t d (t > t_min) with the scene.

    Parameters
    ----------
    origins : (3,) or (N, 3) array_like
    directions : (N, 3) array_like
        Need not be unit vectors; t is in units of |d|.
    polygons : list of (k, 3) array_like

    Returns
    -------
    t : (N,) ndarray
        inf where the ray misses everything.
    face : (N,) int ndarray
        Index of the polygon hit, -1 for a miss.

    Notes
    -----
    For each polygon: intersect the ray with its plane, then keep the hit if it lies on the
    inner side of every edge (convexity), and keep the nearest hit over all polygons (a
    z-buffer along the ray).

    Ballard & Brown §2.3.2.

    Examples
    --------
    >>> t, face = cast([0, 0, 1.0], [[0, 0, -1.0]], [[[-1, -1, -2], [1, -1, -2], [1, 1, -2], [-1, 1, -2]]])
    >>> t.tolist(), face.tolist()
    ([3.0], [0])
    """
    d = v.as_float_array(directions, "directions", ndim=2)
    if d.shape[1] != 3:
        raise ValueError(f"`directions` must have shape (N, 3), got {d.shape}")
    o = v.as_float_array(origins, "origins", ndim=(1, 2))
    o = np.broadcast_to(o, d.shape)
    polys = _polygons(polygons)
    normals, offsets = polygon_planes(polys)
    t_min = v.positive(t_min, "t_min", strict=False)
    best = np.full(d.shape[0], np.inf)
    face = np.full(d.shape[0], -1, dtype=np.int64)
    for k, (p, n, c) in enumerate(zip(polys, normals, offsets)):
        denom = d @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (c - o @ n) / denom
        ok = (np.abs(denom) > 1e-15) & (t > t_min) & (t < best)
        if not ok.any():
            continue
        x = o[ok] + t[ok, None] * d[ok]
        inside = np.ones(x.shape[0], bool)
        for a, b in zip(p, np.roll(p, -1, axis=0)):
            inside &= np.cross(b - a, x - a) @ n >= -1e-12
        idx = np.flatnonzero(ok)[inside]
        best[idx] = t[idx]
        face[idx] = k
    return best, face


def pixel_to_image(shape, pixel_size: float = 1.0):
    """Image-plane coordinates (x', y') of every pixel centre: x right, y up, origin central.

    Returns
    -------
    (M, N, 2) ndarray

    Ballard & Brown §2.2.2.

    Examples
    --------
    >>> pixel_to_image((2, 2))[0, 0].tolist()
    [-0.5, 0.5]
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    pitch = v.positive(pixel_size, "pixel_size")
    r, c = np.mgrid[0:rows, 0:cols].astype(float)
    return np.stack([(c - (cols - 1) / 2) * pitch, ((rows - 1) / 2 - r) * pitch], axis=-1)


def camera_rays(shape, f: float, pixel_size: float):
    """Rays of the book's camera through every pixel: origin (0, 0, f), direction p - V.

    Returns
    -------
    origin : (3,) ndarray
    directions : (M N, 3) ndarray
        In raster order; t = 1 at the image plane.

    Ballard & Brown §2.2.2, Fig. 2.2.

    Examples
    --------
    >>> o, d = camera_rays((1, 1), 2.0, 1.0)
    >>> o.tolist(), d.tolist()
    ([0.0, 0.0, 2.0], [[0.0, 0.0, -2.0]])
    """
    f = v.positive(f, "f")
    xy = pixel_to_image(shape, pixel_size).reshape(-1, 2)
    return np.array([0.0, 0.0, f]), np.column_stack([xy, np.full(len(xy), -f)])


def quad(corner, u, w):
    """The parallelogram corner, corner + u, corner + u + w, corner + w.

    Ballard & Brown §2.3.2 (scene building block).

    Examples
    --------
    >>> quad([0, 0, 0], [1, 0, 0], [0, 1, 0]).tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]
    """
    c = v.as_float_array(corner, "corner", shape=(3,))
    u = v.as_float_array(u, "u", shape=(3,))
    w = v.as_float_array(w, "w", shape=(3,))
    return np.array([c, c + u, c + u + w, c + w])


def box(lo, hi) -> list[np.ndarray]:
    """The six faces of an axis-aligned box, normals pointing outward.

    Ballard & Brown §2.3.2 (scene building block).

    Examples
    --------
    >>> len(box([0, 0, -2], [1, 1, -1]))
    6
    """
    lo = v.as_float_array(lo, "lo", shape=(3,))
    hi = v.as_float_array(hi, "hi", shape=(3,))
    if np.any(hi <= lo):
        raise ValueError(f"`hi` must exceed `lo` in every coordinate, got {lo} and {hi}")
    dx, dy, dz = np.diag(hi - lo)
    return [quad(lo, dy, dx), quad(hi, -dx, -dy),          # z = lo (down), z = hi (up)
            quad(lo, dx, dz), quad(hi, -dz, -dx),          # y = lo, y = hi
            quad(lo, dz, dy), quad(hi, -dy, -dz)]          # x = lo, x = hi

"""Planes seen through a pinhole camera: slant and tilt, plane axes, and plane warps (§6.5).

Frames: the camera frame of :func:`cvlib.geometry.rc_to_xy` (x right, y up, origin at the image
centre), depth Z along the optical axis, image point ``(x, y) = f (X/Z, Y/Z)`` with the focal
length f in pixels. A plane is ``n . X = d`` with unit normal n pointing away from the camera
(``n_z > 0``, d > 0). Its *slant* is the angle between n and the optical axis and its *tilt* the
image direction ``atan2(n_y, n_x)``, towards which the plane comes nearer:
``n = (sin s cos t, sin s sin t, cos s)``. (The book says "rotation about the line of sight" for
the tilt and "tilt" for the slant.)

Ballard & Brown §6.5, Figs. 6.2, 6.24.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["normal_from_slant_tilt", "slant_tilt", "plane_basis", "plane_homography",
           "warp_to_plane", "rectify_plane", "plane_from_vanishing_points",
           "focal_from_orthogonal_vps"]


def normal_from_slant_tilt(slant: float, tilt: float) -> np.ndarray:
    """Unit normal ``(sin s cos t, sin s sin t, cos s)`` (camera frame). §6.5.

    Examples
    --------
    >>> normal_from_slant_tilt(0.0, 1.0).tolist()
    [0.0, 0.0, 1.0]
    """
    s, t = v.in_range(slant, "slant", 0, np.pi / 2, hi_open=True), v.number(tilt, "tilt")
    return np.array([np.sin(s) * np.cos(t), np.sin(s) * np.sin(t), np.cos(s)])


def slant_tilt(normal) -> tuple[float, float]:
    """(slant, tilt) of a normal; the normal is flipped to ``n_z >= 0`` first. §6.5.

    Examples
    --------
    >>> np.round(slant_tilt([0, 1, 1]), 6).tolist()
    [0.785398, 1.570796]
    """
    n = v.as_float_array(normal, "normal", shape=(3,))
    if np.linalg.norm(n) == 0:
        raise ValueError("`normal` must be non-zero")
    n = n / np.linalg.norm(n) * (1 if n[2] >= 0 else -1)
    return float(np.arccos(np.clip(n[2], -1, 1))), float(np.arctan2(n[1], n[0]))


def plane_basis(normal):
    """Orthonormal in-plane axes ``(e1, e2)``: e1 horizontal-ish, perpendicular to the tilt.

    ``e1 = (-sin t, cos t, 0)`` and ``e2 = n x e1``; for a fronto-parallel plane x and y.
    Ballard & Brown §6.5.
    """
    n = v.as_float_array(normal, "normal", shape=(3,))
    n = n / np.linalg.norm(n)
    if np.hypot(n[0], n[1]) < 1e-12:
        return np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    t = np.arctan2(n[1], n[0])
    e1 = np.array([-np.sin(t), np.cos(t), 0.0])
    return e1, np.cross(n, e1)


def plane_homography(normal, focal, image_shape, plane_shape, scale, d: float = 1.0):
    """3 x 3 matrix taking plane-texture pixels (col, row) to image pixels (col, row).

    The plane ``n . X = d`` carries a texture whose pixel ``(c, r)`` is the point
    ``X0 + scale ((c - W/2) e1 - (r - H/2) e2)``, X0 = the plane point on the optical axis.
    Ballard & Brown §6.5, Fig. 6.2.
    """
    n = v.as_float_array(normal, "normal", shape=(3,))
    n = n / np.linalg.norm(n)
    if n[2] <= 1e-9:
        raise ValueError(f"`normal` must have n_z > 0 (the plane in front), got {n.tolist()}")
    focal, scale, d = v.positive(focal, "focal"), v.positive(scale, "scale"), v.positive(d, "d")
    e1, e2 = plane_basis(n)
    X0 = np.array([0.0, 0.0, d / n[2]])
    H_img, W_img = v.pair(image_shape, "image_shape", kind=lambda x, k: v.integer(x, k, min=1))
    H_pl, W_pl = v.pair(plane_shape, "plane_shape", kind=lambda x, k: v.integer(x, k, min=1))
    cr, cc = (H_img - 1) / 2, (W_img - 1) / 2
    to_pixels = np.array([[1.0, 0, cc], [0, -1.0, cr], [0, 0, 1]])
    K = np.diag([focal, focal, 1.0])
    texture = np.array([[scale, 0, -scale * W_pl / 2], [0, -scale, scale * H_pl / 2],
                        [0, 0, 1.0]])
    return to_pixels @ K @ np.column_stack([e1, e2, X0]) @ texture


def warp_to_plane(texture, normal, focal, shape, scale=None, d: float = 1.0, cval=0.0):
    """Image of a texture lying on the plane ``n . X = d`` (the receding plane of Fig. 6.2).

    Ballard & Brown §6.1, §6.5, Fig. 6.2.

    Parameters
    ----------
    texture : (h, w) array_like
    normal : (3,) array_like
    focal : float
    shape : (H, W)
        Output image shape.
    scale : float, optional
        Plane units per texture pixel (default ``Z0 / focal``: texture pixels and image pixels
        agree at the image centre).
    cval : float
        Value where the ray misses the texture (beyond its edges or above the horizon).

    Returns
    -------
    (H, W) ndarray
    """
    from skimage.transform import ProjectiveTransform, warp
    tex = v.as_image(texture, "texture")
    n = v.as_float_array(normal, "normal", shape=(3,))
    scale = (d / (n[2] / np.linalg.norm(n))) / v.positive(focal, "focal") if scale is None \
        else scale
    M = plane_homography(n, focal, shape, tex.shape, scale, d)
    return warp(tex, ProjectiveTransform(matrix=np.linalg.inv(M)), output_shape=tuple(shape),
                order=1, cval=cval)


def rectify_plane(image, normal, focal, out_shape, scale=None, d: float = 1.0, cval=0.0):
    """Undo the perspective of a plane: the fronto-parallel view of its texture (Exercise 6.7).

    Ballard & Brown §6.5, Fig. 6.2, Exercise 6.7.

    Parameters
    ----------
    image : (H, W) array_like
    normal : (3,) array_like
        The plane's normal (e.g. estimated from the texture gradient).
    focal : float
    out_shape : (h, w)
    scale : float, optional
        Plane units per output pixel (default ``Z0 / focal``).

    Returns
    -------
    (h, w) ndarray
        On the rectified plane, equal texels have equal size and circles are circles, so
        descriptions computed there no longer depend on the texture gradient.
    """
    from skimage.transform import ProjectiveTransform, warp
    img = v.as_image(image, "image")
    n = v.as_float_array(normal, "normal", shape=(3,))
    scale = (d / (n[2] / np.linalg.norm(n))) / v.positive(focal, "focal") if scale is None \
        else scale
    M = plane_homography(n, focal, img.shape, out_shape, scale, d)
    return warp(img, ProjectiveTransform(matrix=M), output_shape=tuple(out_shape), order=1,
                cval=cval)


def plane_from_vanishing_points(v1, v2, focal, at_infinity=(False, False)) -> dict:
    """Plane orientation from two vanishing points of lines on it (method 3 of §6.5).

    Ballard & Brown §6.5, Fig. 6.24c.

    Parameters
    ----------
    v1, v2 : (2,) array_like
        Vanishing points in the camera frame, or image *directions* for points at infinity.
    focal : float
        Focal length in pixels.
    at_infinity : (bool, bool)
        Which of v1, v2 are directions (a family of lines parallel in the image).

    Returns
    -------
    dict
        ``normal`` (unit, n_z >= 0), ``slant``, ``tilt``, ``horizon (n_x, n_y, f n_z)`` - the
        vanishing line ``n_x x + n_y y + f n_z = 0`` - and ``distance``, the horizon's distance
        from the principal point, ``f cot(slant)``.

    Notes
    -----
    A vanishing point v is the image of the 3-D direction ``(v_x, v_y, f)``; a point at
    infinity in image direction u is the direction ``(u_x, u_y, 0)``. Both directions lie in the
    plane, so ``n ∝ d_1 x d_2``. The book's recipe - the line through the two points gives the
    orientation, and its crossing with x = 0 the tilt - is this horizon line; its crossing with
    x = 0 equals the distance ``f cot(slant)`` only when the horizon is horizontal, so the
    distance is computed along the line's normal.

    Examples
    --------
    A ground plane receding upwards: its horizontal lines stay parallel in the image (direction
    (1, 0)), the lines running away from the viewer meet at (0, 500):

    >>> out = plane_from_vanishing_points([1.0, 0.0], [0.0, 500.0], 500.0, at_infinity=(True, False))
    >>> np.round(out["normal"], 6).tolist(), round(float(np.degrees(out["slant"])), 6)
    ([0.0, -0.707107, 0.707107], 45.0)
    """
    p1 = v.as_float_array(v1, "v1", shape=(2,))
    p2 = v.as_float_array(v2, "v2", shape=(2,))
    focal = v.positive(focal, "focal")
    inf1, inf2 = v.pair(at_infinity, "at_infinity", kind=v.boolean)
    d1 = np.append(p1, 0.0 if inf1 else focal)
    d2 = np.append(p2, 0.0 if inf2 else focal)
    n = np.cross(d1, d2)
    if np.linalg.norm(n) < 1e-12 * np.linalg.norm(d1) * np.linalg.norm(d2):
        raise ValueError("the two vanishing points give the same direction")
    n = n / np.linalg.norm(n)
    n = n if n[2] >= 0 else -n
    slant, tilt = slant_tilt(n)
    dist = abs(focal * n[2]) / max(np.hypot(n[0], n[1]), 1e-300)
    return {"normal": n, "slant": slant, "tilt": tilt,
            "horizon": (float(n[0]), float(n[1]), float(focal * n[2])), "distance": float(dist)}


def focal_from_orthogonal_vps(v1, v2) -> float:
    """Focal length from the vanishing points of two orthogonal line families: v1.v2 = -f^2.

    Not in the book; used for a façade whose windows give orthogonal directions.
    Ballard & Brown §6.5, Fig. 6.25.

    Examples
    --------
    >>> focal_from_orthogonal_vps([500.0, 0.0], [-125.0, 0.0])
    250.0
    """
    p1 = v.as_float_array(v1, "v1", shape=(2,))
    p2 = v.as_float_array(v2, "v2", shape=(2,))
    dot = float(p1 @ p2)
    if dot >= 0:
        raise ValueError(f"orthogonal directions need v1 . v2 < 0, got {dot:g} (are both "
                         "vanishing points finite, with the principal point between them?)")
    return float(np.sqrt(-dot))

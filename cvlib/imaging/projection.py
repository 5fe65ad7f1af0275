"""Imaging geometry (§2.2.2): perspective projection, parallel and convergent stereo.

The book's camera frame (Fig. 2.2) is used throughout: the viewpoint (lens centre) sits at
``(0, 0, +f)`` on the z axis, the image plane is ``z = 0``, the scene lies at **negative z**, x
points right and y up, so the image is upright. A modern camera frame (centre at the origin,
looking along +Z) is related by ``Z = f - z`` (:func:`to_camera_depth`).

Stereo (Fig. 2.3): two parallel cameras with viewpoints at ``x = +d`` and ``x = -d`` (baseline
``2d``); ``x'`` is the image coordinate in the camera at +d and ``x''`` in the camera at -d, so
the disparity ``x'' - x'`` is positive. Exercise 2.6's convergent cameras rotate each camera
about its own viewpoint by ``theta`` toward the midline.

Ballard & Brown §2.2.2.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["perspective", "project", "perspective_matrix", "vanishing_point", "to_camera_depth", "stereo_project",
           "disparity", "depth_from_disparity", "triangulate_parallel", "depth_sensitivity",
           "stereo_project_converged", "triangulate_converged", "fixation_depth"]


def _points3(points, name="points"):
    arr = v.as_float_array(points, name, ndim=None)
    if arr.ndim < 1 or arr.shape[-1] != 3:
        raise ValueError(f"`{name}` must have shape (..., 3), got shape {arr.shape}")
    return arr


def perspective(points, f: float = 1.0) -> np.ndarray:
    """Perspective distortion (2.6): (x, y, z) -> (fx, fy, fz) / (f - z).

    Parameters
    ----------
    points : (..., 3) array_like
        Scene points in the book's frame (scene at z < 0).
    f : float
        Focal length: the distance of the viewpoint behind the image plane.

    Returns
    -------
    (..., 3) ndarray
        ``(x', y', z')``. Points at or behind the viewpoint (``z >= f``) give NaN.

    Notes
    -----
    Steps: w = f - z; invalid where w <= 0; divide. The map keeps depth order
    (dz'/dz = f^2/(f - z)^2 > 0) and sends z -> -inf to the finite plane z' = -f, which is why
    parallel lines meet (:func:`vanishing_point`). As f -> inf it tends to orthographic
    projection. The equations (2.4)-(2.6) are printed correctly.

    Ballard & Brown §2.2.2, Eqs. (2.4)-(2.6), Figs. 2.1 and 2.2.

    Examples
    --------
    >>> perspective([0.5, 1.0, -1.0], f=1.0).tolist()
    [0.25, 0.5, -0.5]
    """
    pts = _points3(points)
    f = v.positive(f, "f")
    w = f - pts[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        out = f * pts / w[..., None]
    out[w <= 0] = np.nan
    return out


def project(points, f: float = 1.0, model: str = "perspective") -> np.ndarray:
    """Image coordinates (x', y') of scene points: perspective (2.4)-(2.5) or orthographic.

    Parameters
    ----------
    points : (..., 3) array_like
    f : float
    model : {'perspective', 'orthographic'}
        Orthographic projection is the f -> inf limit: (x', y') = (x, y).

    Returns
    -------
    (..., 2) ndarray

    Ballard & Brown §2.2.2, Eqs. (2.4), (2.5), Fig. 2.2.

    Examples
    --------
    >>> project([[1.0, 2.0, -3.0]], f=1.0).tolist()
    [[0.25, 0.5]]
    >>> project([[1.0, 2.0, -3.0]], model="orthographic").tolist()
    [[1.0, 2.0]]
    """
    v.choice(model, "model", ("perspective", "orthographic"))
    pts = _points3(points)
    if model == "orthographic":
        return pts[..., :2].copy()
    return perspective(pts, f)[..., :2]


def perspective_matrix(f: float = 1.0) -> np.ndarray:
    """The 4 x 4 homogeneous matrix of (2.6): M (x, y, z, 1)^T, divided by its last entry.

    Ballard & Brown §2.2.2, Eq. (2.6).

    Examples
    --------
    >>> perspective_matrix(2.0)[3].tolist()
    [0.0, 0.0, -0.5, 1.0]
    """
    f = v.positive(f, "f")
    m = np.eye(4)
    m[3, 2] = -1.0 / f
    return m


def vanishing_point(direction, f: float = 1.0) -> np.ndarray:
    """Where the images of all 3-D lines with direction (a, b, c) meet: (-fa/c, -fb/c).

    Railway tracks parallel to the z axis (a = b = 0) meet at the image origin.

    Parameters
    ----------
    direction : (3,) array_like
        Direction of the lines; c must not be 0 (lines parallel to the image plane stay
        parallel in the image).
    f : float

    Ballard & Brown §2.2.2 (the railway-track remark after Eq. 2.6).

    Examples
    --------
    >>> vanishing_point([1.0, 0.0, -1.0], f=2.0).tolist()
    [2.0, 0.0]
    """
    d = v.as_float_array(direction, "direction", shape=(3,))
    f = v.positive(f, "f")
    if d[2] == 0:
        raise ValueError(f"`direction` must have a nonzero z component, got {d.tolist()}")
    return np.array([-f * d[0] / d[2], -f * d[1] / d[2]])


def to_camera_depth(z, f: float = 1.0):
    """Depth in front of the viewpoint, Z = f - z (the modern camera's positive depth).

    Ballard & Brown §2.2.2.

    Examples
    --------
    >>> float(to_camera_depth(-9.0, f=1.0))
    10.0
    """
    return v.positive(f, "f") - v.as_float_array(z, "z", nonempty=False)


# --- parallel-axis stereo (Fig. 2.3) ------------------------------------------------------------

def stereo_project(points, f: float, d: float) -> np.ndarray:
    """Image coordinates of scene points in the two parallel cameras of Fig. 2.3.

    Parameters
    ----------
    points : (..., 3) array_like
        Scene points (x, y, z), z < f.
    f : float
        Focal length of both cameras.
    d : float
        Half the baseline: the viewpoints are at x = +d and x = -d.

    Returns
    -------
    (..., 3) ndarray
        ``(x', x'', y')`` with x' = (x - d) f/(f - z) (camera at +d), x'' = (x + d) f/(f - z)
        (camera at -d) and y' = y f/(f - z) (the same in both).

    Ballard & Brown §2.2.2, Eqs. (2.7), (2.8), Fig. 2.3.

    Examples
    --------
    >>> stereo_project([0.0, 0.0, -1.0], f=1.0, d=0.5).tolist()
    [-0.25, 0.25, 0.0]
    """
    pts = _points3(points)
    f = v.positive(f, "f")
    d = v.positive(d, "d")
    w = f - pts[..., 2]
    if np.any(w <= 0):
        raise ValueError("`points` must lie in front of the viewpoints (z < f)")
    s = f / w
    return np.stack([(pts[..., 0] - d) * s, (pts[..., 0] + d) * s, pts[..., 1] * s], axis=-1)


def disparity(z, f: float, d: float):
    """Disparity x'' - x' = 2df/(f - z) of a point at depth z (from (2.7)-(2.8)).

    Ballard & Brown §2.2.2, Eq. (2.9), Fig. 2.3.

    Examples
    --------
    >>> float(disparity(-1.0, f=1.0, d=0.5))
    0.5
    """
    z = v.as_float_array(z, "z")
    f = v.positive(f, "f")
    d = v.positive(d, "d")
    if np.any(z >= f):
        raise ValueError("`z` must be < f (in front of the viewpoints)")
    return 2 * d * f / (f - z)


def depth_from_disparity(x_prime, x_dprime, f: float, d: float):
    """Depth from matched image coordinates, z = f - 2df/(x'' - x') (2.9).

    Parameters
    ----------
    x_prime, x_dprime : array_like
        Image x coordinates in the cameras at +d and -d; their difference must be positive.

    Notes
    -----
    With Z = f - z and baseline B = 2d this is the modern Z = B f / disparity. Depth error
    grows with the square of the distance (:func:`depth_sensitivity`).

    Ballard & Brown §2.2.2, Eq. (2.9).

    Examples
    --------
    >>> float(depth_from_disparity(-0.25, 0.25, f=1.0, d=0.5))
    -1.0
    """
    x1 = v.as_float_array(x_prime, "x_prime")
    x2 = v.as_float_array(x_dprime, "x_dprime")
    f = v.positive(f, "f")
    d = v.positive(d, "d")
    disp = x2 - x1
    if np.any(disp <= 0):
        raise ValueError("the disparity `x_dprime - x_prime` must be > 0 (a point in front of "
                         "both cameras)")
    return f - 2 * d * f / disp


def triangulate_parallel(x_prime, x_dprime, y_prime, f: float, d: float) -> np.ndarray:
    """Scene points (x, y, z) from matched coordinates in the cameras of Fig. 2.3.

    z from (2.9), then x = d + x'(f - z)/f and y = y'(f - z)/f (inverting (2.7) and (2.4)).

    Returns
    -------
    (..., 3) ndarray

    Ballard & Brown §2.2.2, Eqs. (2.7)-(2.9), Fig. 2.3.

    Examples
    --------
    >>> triangulate_parallel(-0.25, 0.25, 0.0, f=1.0, d=0.5).tolist()
    [0.0, 0.0, -1.0]
    """
    z = depth_from_disparity(x_prime, x_dprime, f, d)
    y1 = v.as_float_array(y_prime, "y_prime")
    scale = (f - z) / f
    x = d + np.asarray(x_prime, dtype=float) * scale
    return np.stack(np.broadcast_arrays(x, y1 * scale, z), axis=-1)


def depth_sensitivity(z, f: float, d: float):
    """|dz/d(disparity)| = (f - z)^2 / (2df): how much depth one unit of disparity error costs.

    Ballard & Brown §2.2.2, Eq. (2.9).

    Examples
    --------
    >>> float(depth_sensitivity(-1.0, f=1.0, d=0.5))
    4.0
    """
    z = v.as_float_array(z, "z")
    return (v.positive(f, "f") - z) ** 2 / (2 * v.positive(d, "d") * f)


# --- convergent stereo (Exercise 2.6) ----------------------------------------------------------

def _theta(theta):
    return v.in_range(theta, "theta", 0, np.pi / 2, hi_open=True)


def stereo_project_converged(points, f: float, d: float, theta: float) -> np.ndarray:
    """Image x coordinates in two cameras converged by `theta` toward the midline.

    Each camera of Fig. 2.3 is rotated about its own viewpoint, in the y = 0 plane: the one at
    +d toward -x and the one at -d toward +x. With tan(beta') = (x - d)/(f - z) and
    tan(beta'') = (x + d)/(f - z) the angles of the lines of sight from the -z direction,
    x' = f tan(beta' + theta) and x'' = f tan(beta'' - theta).

    Returns
    -------
    (..., 2) ndarray
        ``(x', x'')``.

    Ballard & Brown §2.2.2, Exercise 2.6 (the model the exercise asks for).

    Examples
    --------
    >>> p = [0.0, 0.0, 1.0 - 0.5 / np.tan(0.3)]  # the fixation point
    >>> np.allclose(stereo_project_converged(p, 1.0, 0.5, 0.3), 0)
    True
    """
    pts = _points3(points)
    f = v.positive(f, "f")
    d = v.positive(d, "d")
    theta = _theta(theta)
    w = f - pts[..., 2]
    if np.any(w <= 0):
        raise ValueError("`points` must lie in front of the viewpoints (z < f)")
    b1 = np.arctan((pts[..., 0] - d) / w)
    b2 = np.arctan((pts[..., 0] + d) / w)
    return np.stack([f * np.tan(b1 + theta), f * np.tan(b2 - theta)], axis=-1)


def triangulate_converged(x_prime, x_dprime, f: float, d: float, theta: float):
    """Depth z and lateral position x from the image coordinates of two converged cameras.

    beta' = atan(x'/f) - theta, beta'' = atan(x''/f) + theta,
    z = f - 2d / (tan beta'' - tan beta'), x = d + (f - z) tan beta'.
    theta = 0 gives back (2.9).

    Returns
    -------
    (z, x) : tuple of ndarray

    Ballard & Brown §2.2.2, Exercise 2.6(b).

    Examples
    --------
    >>> z, x = triangulate_converged(0.0, 0.0, 1.0, 0.5, np.pi / 4)
    >>> round(float(z), 12), round(float(x), 12)
    (0.5, 0.0)
    """
    x1 = v.as_float_array(x_prime, "x_prime")
    x2 = v.as_float_array(x_dprime, "x_dprime")
    f = v.positive(f, "f")
    d = v.positive(d, "d")
    theta = _theta(theta)
    t1 = np.tan(np.arctan(x1 / f) - theta)
    t2 = np.tan(np.arctan(x2 / f) + theta)
    if np.any(t2 - t1 <= 0):
        raise ValueError("the lines of sight do not meet in front of the cameras "
                         "(tan beta'' - tan beta' must be > 0)")
    z = f - 2 * d / (t2 - t1)
    return z, d + (f - z) * t1


def fixation_depth(f: float, d: float, theta: float) -> float:
    """Depth of the point imaged at both origins: z = f - d cot(theta) = f - r cos(theta).

    Here r = d / sin(theta) is the distance from each viewpoint to the fixated point.

    Ballard & Brown §2.2.2, Exercise 2.6(a).

    Examples
    --------
    >>> round(fixation_depth(1.0, 0.5, np.pi / 4), 12)
    0.5
    """
    theta = v.in_range(theta, "theta", 0, np.pi / 2, lo_open=True, hi_open=True)
    return float(v.positive(f, "f") - v.positive(d, "d") / np.tan(theta))

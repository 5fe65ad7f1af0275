"""Coordinates and angles, one convention for the whole library.

* Images are ``f[row, col]``. The book's x is the column (rightward) and its y the row
  (downward), so the book's ``f(x, y)`` is ``f[y, x]``.
* Point lists are ``(N, 2)`` arrays in ``(row, col)`` order unless a function says ``xy``.
* Angles are radians. An image angle is measured from +x (the column axis) toward +y (the row
  axis, downward): clockwise on screen. ``angle = arctan2(d_row, d_col)``.
* Camera frames put x right and y *up*, with the origin at the image centre; :func:`rc_to_xy`
  and :func:`xy_to_rc` convert, and every function working in a camera frame says so.

Ballard & Brown §2.2.1 (image functions and their coordinates).
"""
from __future__ import annotations

import numpy as np

from . import _validate as v

__all__ = ["angdiff", "wrap_angle", "angle_of", "circular_mean", "round_half_away", "rc_to_xy", "xy_to_rc", "image_center",
           "similarity_matrix", "apply_matrix", "warp_nearest", "ellipse_from_moments",
           "rotated_coordinates", "ellipse_mask"]


def angdiff(a, b):
    """Signed difference of angles ``a - b`` wrapped to [-pi, pi).

    The book writes differences "mod 2 pi"; without re-centring that is wrong for small negative
    differences, so every angle comparison in cvlib goes through this function.

    Examples
    --------
    >>> round(float(angdiff(0.1, 2 * np.pi - 0.1)), 12)
    0.2
    """
    return _half_open(np.asarray(a, dtype=float) - np.asarray(b, dtype=float), 2 * np.pi)


def _half_open(a, period):
    """`a` wrapped into [-period/2, period/2): ``%`` rounds a tiny negative ``a + period/2`` up
    to `period`, which would give +period/2."""
    r = (a + period / 2) % period - period / 2
    return np.where(r >= period / 2, r - period, r)[()]


def wrap_angle(a, period: float = 2 * np.pi):
    """Wrap angles into [-period/2, period/2) (use ``period=np.pi`` for undirected lines)."""
    period = v.positive(period, "period")
    return _half_open(np.asarray(a, dtype=float), period)


def angle_of(dy, dx):
    """``arctan2(dy, dx)`` in (-pi, pi]: the -pi that numpy returns for ``dy = -0.0``, ``dx < 0``
    (and that rounding returns for tiny negative ``dy``) becomes +pi, the same direction.

    Examples
    --------
    >>> float(np.arctan2(-0.0, -1.0)), float(angle_of(-0.0, -1.0))
    (-3.141592653589793, 3.141592653589793)
    """
    phi = np.arctan2(dy, dx)
    return np.where(phi <= -np.pi, np.pi, phi)[()]


def circular_mean(a, axis=None):
    """The mean direction of angles (radians): ``atan2(mean sin a, mean cos a)``, in (-pi, pi].

    Examples
    --------
    >>> round(abs(float(np.degrees(circular_mean([np.pi - 0.1, -np.pi + 0.1])))), 9)  # not 0
    180.0
    """
    a = np.asarray(a, dtype=float)
    return angle_of(np.sin(a).mean(axis=axis), np.cos(a).mean(axis=axis))


def round_half_away(x):
    """Round to the nearest integer, halves away from zero (as scikit-image's Hough code does).

    ``np.round`` rounds halves to even; accumulators that must agree with skimage use this.

    Examples
    --------
    >>> round_half_away([-2.5, -0.5, 0.5, 1.5, 2.5]).tolist()
    [-3, -1, 1, 2, 3]
    """
    x = np.asarray(x, dtype=float)
    # add a half with the sign of x, then cut toward zero: sign(x) floor(|x| + 1/2), exactly
    return np.trunc(x + np.copysign(0.5, x)).astype(np.int64)


def image_center(shape) -> tuple[float, float]:
    """The centre ``(row, col)`` of an image of `shape`: ((M-1)/2, (N-1)/2)."""
    rows, cols = v.pair(tuple(shape)[:2], "shape", kind=lambda x, n: v.integer(x, n, min=1))
    return (rows - 1) / 2.0, (cols - 1) / 2.0


def rc_to_xy(rc, shape=None, origin: str = "center"):
    """Convert ``(row, col)`` points to camera ``(x, y)``: x right, y up.

    Parameters
    ----------
    rc : (N, 2) array_like
    shape : tuple, optional
        Image shape; needed for ``origin='center'`` (the principal point at the image centre).
    origin : {'center', 'topleft'}
        ``'topleft'`` gives x = col, y = -row.

    Examples
    --------
    >>> rc_to_xy([[0, 0], [2, 4]], shape=(3, 5)).tolist()
    [[-2.0, 1.0], [2.0, -1.0]]
    """
    pts = v.as_points(rc, "rc")
    v.choice(origin, "origin", ("center", "topleft"))
    if origin == "topleft":
        return np.column_stack([pts[:, 1], -pts[:, 0]])
    if shape is None:
        raise ValueError("`shape` is needed with origin='center'")
    cr, cc = image_center(shape)
    return np.column_stack([pts[:, 1] - cc, cr - pts[:, 0]])


def xy_to_rc(xy, shape=None, origin: str = "center"):
    """Inverse of :func:`rc_to_xy`.

    Examples
    --------
    >>> xy_to_rc([[-2.0, 1.0]], shape=(3, 5)).tolist()
    [[0.0, 0.0]]
    """
    pts = v.as_points(xy, "xy")
    v.choice(origin, "origin", ("center", "topleft"))
    if origin == "topleft":
        return np.column_stack([-pts[:, 1], pts[:, 0]])
    if shape is None:
        raise ValueError("`shape` is needed with origin='center'")
    cr, cc = image_center(shape)
    return np.column_stack([cr - pts[:, 1], pts[:, 0] + cc])


def similarity_matrix(angle_deg: float, shift_rc=(0.0, 0.0), shape=None, scale: float = 1.0):
    """A 3 x 3 similarity acting on ``(col, row, 1)``: rotate (and scale) about the image centre,
    then shift by ``(row, col)``.

    A positive angle turns +col toward +row: counter-clockwise in (col, row) coordinates, which
    is clockwise on screen (the library's image-angle convention).

    Examples
    --------
    >>> m = similarity_matrix(90, shape=(3, 3))
    >>> apply_matrix(m, [[1, 2]]).round(12).tolist()  # (row, col) = (1, 2) -> (2, 1)
    [[2.0, 1.0]]
    """
    t = np.deg2rad(v.number(angle_deg, "angle_deg"))
    dr, dc = v.pair(shift_rc, "shift_rc")
    scale = v.positive(scale, "scale")
    cr, cc = (0.0, 0.0) if shape is None else image_center(shape)
    rot = scale * np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
    centre = np.array([cc, cr])
    m = np.eye(3)
    m[:2, :2] = rot
    m[:2, 2] = centre - rot @ centre + np.array([dc, dr])
    return m


def apply_matrix(matrix, rc):
    """Map ``(row, col)`` points through a 3 x 3 matrix acting on ``(col, row, 1)``."""
    matrix = v.as_float_array(matrix, "matrix", shape=(3, 3))
    pts = v.as_points(rc, "rc")
    xy1 = np.column_stack([pts[:, 1], pts[:, 0], np.ones(len(pts))]) @ matrix.T
    return np.column_stack([xy1[:, 1], xy1[:, 0]]) / xy1[:, 2:3]


def warp_nearest(labels, matrix, shape=None):
    """Resample `labels` so that output pixel p holds ``labels[matrix^-1 p]`` (nearest neighbour).

    This is how a map is carried into an image's frame once ``matrix`` (map -> image, acting on
    ``(col, row, 1)``) is known; labels stay labels because nothing is interpolated.
    """
    from scipy import ndimage as ndi
    labels = v.as_array(labels, "labels", ndim=2)
    matrix = v.as_float_array(matrix, "matrix", shape=(3, 3))
    shape = labels.shape if shape is None else tuple(shape)
    inv = np.linalg.inv(matrix)
    rr, cc = np.mgrid[0:shape[0], 0:shape[1]]
    src = inv @ np.stack([cc.ravel(), rr.ravel(), np.ones(cc.size)])
    return ndi.map_coordinates(labels, [src[1], src[0]], order=0, mode="nearest").reshape(shape)


def ellipse_from_moments(m00, sx, sy, sxx, syy, sxy):
    """The ellipse with a point set's second moments: centre, full axes and orientation.

    The one moment ellipse of the library (Ballard & Brown Appendix 1; used for ships and organs
    in §1.1 and for region texels in §6.4.3). The moments are raw sums over the points (x, y):
    ``m00 = sum 1``, ``sx = sum x``, ``sxx = sum x^2``, ``sxy = sum x y``, ...; scalars, or arrays
    holding many regions at once (e.g. from ``np.bincount`` over a label image).

    Returns
    -------
    xbar, ybar : float or ndarray
        The centroid.
    a, b : float or ndarray
        Full major and minor axis lengths ``4 sqrt(lambda_1) >= 4 sqrt(lambda_2)``, lambda the
        eigenvalues of the covariance (as ``skimage.measure.regionprops``' ``axis_major_length``;
        a solid ellipse with semi-axes A, B gives a = 2A, b = 2B).
    theta : float or ndarray
        The major axis's angle in (-pi/2, pi/2], from the x axis toward the y axis:
        ``atan2(2 mu11, mu20 - mu02) / 2``. With x = col, y = row it is an image angle (clockwise
        on screen); in a camera frame (y up) it is counter-clockwise. A circle gives 0.

    Examples
    --------
    >>> x, y = np.array([0.0, 2.0, 4.0, 2.0]), np.array([0.0, 1.0, 2.0, 1.0])   # along y = x / 2
    >>> xbar, ybar, a, b, theta = ellipse_from_moments(4, x.sum(), y.sum(), (x * x).sum(),
    ...                                                (y * y).sum(), (x * y).sum())
    >>> float(xbar), float(ybar), round(float(b), 12), round(float(np.tan(theta)), 12)
    (2.0, 1.0, 0.0, 0.5)
    """
    xbar, ybar = sx / m00, sy / m00
    mu20, mu02, mu11 = sxx / m00 - xbar ** 2, syy / m00 - ybar ** 2, sxy / m00 - xbar * ybar
    half = np.sqrt(((mu20 - mu02) / 2) ** 2 + mu11 ** 2)
    lam1 = (mu20 + mu02) / 2 + half
    lam2 = np.maximum((mu20 + mu02) / 2 - half, 0.0)
    theta = 0.5 * np.arctan2(2 * mu11, mu20 - mu02)
    theta = np.where(theta <= -np.pi / 2 + 1e-15, theta + np.pi, theta)
    return xbar, ybar, 4 * np.sqrt(lam1), 4 * np.sqrt(lam2), theta


def rotated_coordinates(rows, cols, centre, angle: float):
    """Coordinates (along, across) of pixels in a frame at `centre` turned by an image angle.

    ``along = dc cos(angle) + dr sin(angle)`` is measured in the direction `angle` (from +col
    toward +row, clockwise on screen) and ``across = -dc sin(angle) + dr cos(angle)`` 90 degrees
    clockwise from it, with ``dr = rows - centre[0]``, ``dc = cols - centre[1]``. The synthetic
    scenes draw their ellipses (ships, organs, cells, texels) with it.

    Examples
    --------
    >>> u, w = rotated_coordinates(np.array([2.0]), np.array([1.0]), (0.0, 1.0), np.pi / 2)
    >>> round(float(u[0]), 12), round(float(w[0]), 12)
    (2.0, 0.0)
    """
    dr = np.asarray(rows, dtype=float) - centre[0]
    dc = np.asarray(cols, dtype=float) - centre[1]
    return dc * np.cos(angle) + dr * np.sin(angle), -dc * np.sin(angle) + dr * np.cos(angle)


def ellipse_mask(shape, centre, semi_axes, angle: float = 0.0) -> np.ndarray:
    """Boolean mask of the pixels inside an ellipse.

    `centre` is (row, col), ``semi_axes = (along, across)`` the semi-axis in the direction of
    the image angle `angle` and the one across it (:func:`rotated_coordinates`); with
    ``angle = 0`` the first runs along the columns.

    Examples
    --------
    >>> ellipse_mask((3, 5), (1, 2), (2, 1)).astype(int)
    array([[0, 0, 1, 0, 0],
           [1, 1, 1, 1, 1],
           [0, 0, 1, 0, 0]])
    """
    rr, cc = np.mgrid[0:shape[0], 0:shape[1]].astype(float)
    along, across = rotated_coordinates(rr, cc, centre, angle)
    return (along / semi_axes[0]) ** 2 + (across / semi_axes[1]) ** 2 <= 1.0

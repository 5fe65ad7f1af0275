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

__all__ = ["angdiff", "wrap_angle", "round_half_away", "rc_to_xy", "xy_to_rc", "image_center"]


def angdiff(a, b):
    """Signed difference of angles ``a - b`` wrapped to [-pi, pi).

    The book writes differences "mod 2 pi"; without re-centring that is wrong for small negative
    differences, so every angle comparison in cvlib goes through this function.

    Examples
    --------
    >>> round(float(angdiff(0.1, 2 * np.pi - 0.1)), 12)
    0.2
    """
    return (np.asarray(a, dtype=float) - np.asarray(b, dtype=float) + np.pi) % (2 * np.pi) - np.pi


def wrap_angle(a, period: float = 2 * np.pi):
    """Wrap angles into [-period/2, period/2) (use ``period=np.pi`` for undirected lines)."""
    period = v.positive(period, "period")
    return (np.asarray(a, dtype=float) + period / 2) % period - period / 2


def round_half_away(x):
    """Round to the nearest integer, halves away from zero (as scikit-image's Hough code does).

    ``np.round`` rounds halves to even; accumulators that must agree with skimage use this.

    Examples
    --------
    >>> round_half_away([-2.5, -0.5, 0.5, 1.5, 2.5]).tolist()
    [-3, -1, 1, 2, 3]
    """
    x = np.asarray(x, dtype=float)
    return (np.sign(x) * np.floor(np.abs(x) + 0.5)).astype(np.int64)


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

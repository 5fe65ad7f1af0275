"""Local edge operators: the difference gradients of Ballard & Brown §3.3.1.

Conventions (used by every chapter that takes a gradient):

* ``gx`` is the derivative along the columns (the book's x, rightward) and ``gy`` along the rows
  (the book's y, downward): ``(gx, gy) = sobel(f)``.
* ``(mag, phi) = magnitude_direction(gx, gy)`` with ``mag = hypot(gx, gy)`` and
  ``phi = arctan2(gy, gx)`` in (-pi, pi]: phi points toward increasing brightness and is
  measured from +col toward +row, i.e. clockwise on screen. ``f = col`` gives phi = 0 and
  ``f = row`` gives phi = +pi/2. The contour (tangent) direction is ``phi + pi/2``, which keeps
  the brighter side on the left of the direction of travel.
* Masks are **correlation** masks in (row, col) layout. Borders use ``mode="reflect"``, scipy's
  default. Nothing is rescaled: a uint8 image stays in 0-255 units (as float64).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v

__all__ = ["MASKS", "sobel", "prewitt", "roberts", "magnitude_direction", "gradient"]

#: The operators' correlation masks (row, col layout, y down). Ballard & Brown Fig. 3.10.
MASKS = {
    "roberts_d1": np.array([[-1.0, 0.0], [0.0, 1.0]]),
    "roberts_d2": np.array([[0.0, -1.0], [1.0, 0.0]]),
    "prewitt_x": np.array([[-1.0, 0.0, 1.0]] * 3),
    "prewitt_y": np.array([[-1.0, -1.0, -1.0], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]),
    "sobel_x": np.array([[-1.0, 0.0, 1.0], [-2.0, 0.0, 2.0], [-1.0, 0.0, 1.0]]),
    "sobel_y": np.array([[-1.0, -2.0, -1.0], [0.0, 0.0, 0.0], [1.0, 2.0, 1.0]]),
}


def _pair(f, name, normalize, scale, mode):
    f = v.as_image(f, "f", min_shape=(2, 2))
    v.boolean(normalize, "normalize")
    v.choice(mode, "mode", ("reflect", "nearest", "mirror", "wrap", "constant"))
    gx = ndi.correlate(f, MASKS[f"{name}_x"], mode=mode)
    gy = ndi.correlate(f, MASKS[f"{name}_y"], mode=mode)
    if normalize:
        gx /= scale
        gy /= scale
    return gx, gy


def sobel(f, normalize: bool = False, mode: str = "reflect"):
    """The Sobel operator: column and row derivatives ``(gx, gy)``.

    Ballard & Brown §3.3.1, Fig. 3.10(c).

    Parameters
    ----------
    f : (M, N) array_like
        Grey-level image (not rescaled).
    normalize : bool
        Divide by 8 so that a unit ramp gives a unit gradient (the book's masks are unscaled).
    mode : str
        Border handling, as in :func:`scipy.ndimage.correlate`.

    Returns
    -------
    gx, gy : (M, N) ndarray
        Responses of ``MASKS['sobel_x']`` and ``MASKS['sobel_y']``.

    Examples
    --------
    >>> ramp = np.add.outer(2.0 * np.arange(5), 3.0 * np.arange(6))  # f = 3 col + 2 row
    >>> gx, gy = sobel(ramp, normalize=True)
    >>> float(gx[2, 2]), float(gy[2, 2])
    (3.0, 2.0)
    """
    return _pair(f, "sobel", normalize, 8.0, mode)


def prewitt(f, normalize: bool = False, mode: str = "reflect"):
    """The Prewitt operator: ``(gx, gy)``; ``normalize`` divides by 6.

    Ballard & Brown §3.3.1, Fig. 3.10(b).
    """
    return _pair(f, "prewitt", normalize, 6.0, mode)


def roberts(f):
    """The Roberts cross: gradient magnitude and direction from the two 2 x 2 diagonal differences.

    Ballard & Brown §3.3.1, Fig. 3.10(a).

    Returns
    -------
    mag, phi : (M-1, N-1) ndarray
        ``mag = sqrt(d1**2 + d2**2)`` with ``d1 = f[r+1, c+1] - f[r, c]`` and
        ``d2 = f[r+1, c] - f[r, c+1]``; ``phi = arctan2(d2, d1) + pi/4`` (wrapped to (-pi, pi]),
        in the library's image-angle convention. The estimate sits at the centre of each 2 x 2
        block, half a pixel down and right of ``(r, c)``.

    Notes
    -----
    On a ramp the magnitude is ``sqrt(2) |grad f|`` (the diagonal step is sqrt(2) long); the book
    leaves it unscaled and so does this function.

    Examples
    --------
    >>> mag, phi = roberts(np.add.outer(np.zeros(3), np.arange(4.0)))  # f = col
    >>> bool(np.isclose(mag[0, 0], np.sqrt(2))), float(phi[0, 0])
    (True, 0.0)
    """
    f = v.as_image(f, "f", min_shape=(2, 2))
    d1 = f[1:, 1:] - f[:-1, :-1]
    d2 = f[1:, :-1] - f[:-1, 1:]
    phi = np.arctan2(d2, d1) + np.pi / 4
    phi = np.where(phi > np.pi, phi - 2 * np.pi, phi)
    return np.hypot(d1, d2), phi


def magnitude_direction(gx, gy, y_up: bool = False):
    """Gradient magnitude and direction from the two derivative images.

    Ballard & Brown §3.3.1, Eqs. 3.22-3.24.

    Returns
    -------
    mag : ndarray
        ``hypot(gx, gy)``.
    phi : ndarray
        ``arctan2(gy, gx)`` in (-pi, pi], clockwise on screen (toward +row); with
        ``y_up=True``, counter-clockwise (``-phi``), as in a y-up drawing.

    Notes
    -----
    The book writes the direction as "atan(x, y) = tan^-1(x/y)" with the numerator first, so
    its angle is ``arctan2(gy, gx)``; that is what is computed here.

    Examples
    --------
    >>> magnitude_direction(np.array([0.0]), np.array([2.0]))
    (array([2.]), array([1.57079633]))
    """
    gx = v.as_float_array(gx, "gx")
    gy = v.as_float_array(gy, "gy")
    v.same_shape(("gx", gx), ("gy", gy))
    v.boolean(y_up, "y_up")
    phi = np.arctan2(gy, gx)
    if y_up:
        phi = -phi
        phi[phi == -np.pi] = np.pi
    return np.hypot(gx, gy), phi


def gradient(f, operator: str = "sobel", normalize: bool = True):
    """Gradient magnitude and direction of `f` with a named operator.

    Ballard & Brown §3.3.1. ``operator`` is ``'sobel'``, ``'prewitt'`` or ``'roberts'``; the
    result is ``(mag, phi)``, with the shapes and conventions of the operator used (Roberts'
    output is one row and column smaller).
    """
    v.choice(operator, "operator", ("sobel", "prewitt", "roberts"))
    if operator == "roberts":
        return roberts(f)
    gx, gy = (sobel if operator == "sobel" else prewitt)(f, normalize=normalize)
    return magnitude_direction(gx, gy)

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

from .. import _validate as v
from ..geometry import angle_of, wrap_angle

__all__ = ["MASKS", "sobel", "prewitt", "roberts", "magnitude_direction", "gradient",
           "difference_gradient", "laplacian_bb",
           "gradient_laplacian_edges", "threshold", "nonmax_suppression"]

# Further operators of §3.3 live in topic modules: cvlib.edges.templates (Kirsch, compass,
# Frei-Chen), cvlib.edges.models (step-edge model, Eq. 3.25, model-directed detection),
# cvlib.edges.volume (Zucker-Hummel), cvlib.edges.evaluation (Pratt) and cvlib.edges.relaxation.

#: The operators' correlation masks (row, col layout, y down). Ballard & Brown Fig. 3.10.
MASKS = {
    "roberts_d1": np.array([[-1.0, 0.0], [0.0, 1.0]]),
    "roberts_d2": np.array([[0.0, -1.0], [1.0, 0.0]]),
    "prewitt_x": np.array([[-1.0, 0.0, 1.0]] * 3),
    "prewitt_y": np.array([[-1.0, -1.0, -1.0], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]),
    "sobel_x": np.array([[-1.0, 0.0, 1.0], [-2.0, 0.0, 2.0], [-1.0, 0.0, 1.0]]),
    "sobel_y": np.array([[-1.0, -2.0, -1.0], [0.0, 0.0, 0.0], [1.0, 2.0, 1.0]]),
    "difference_x": np.array([[-1.0, 1.0]]),
    "difference_y": np.array([[-1.0], [1.0]]),
    "laplacian_bb": np.array([[0.0, -0.25, 0.0], [-0.25, 1.0, -0.25], [0.0, -0.25, 0.0]]),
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

    Notes
    -----
    Equal to ``scipy.ndimage.sobel(f, axis=1)`` and ``axis=0`` with the same `mode`. An image
    smaller than 2 x 2 is refused, where scipy returns a result: across a single row or column
    the reflected derivative is 0 by construction, which would read as "no edge" rather than
    "no data".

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
    phi = angle_of(gy, gx)
    if y_up:
        phi = np.where(phi == np.pi, np.pi, -phi)     # -phi, with -pi turned back into pi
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


def difference_gradient(f, span: int = 1):
    """The difference gradient of span n: forward differences n pixels apart (Eqs. 3.22-3.24).

    Ballard & Brown §3.3.1, Eqs. 3.22-3.24, Fig. 3.10.

    Parameters
    ----------
    f : (H, W) array_like
    span : int
        n, the distance between the differenced pixels (>= 1).

    Returns
    -------
    mag, phi : (H-n, W-n) ndarray
        ``s = sqrt(D1^2 + D2^2)`` and ``phi = arctan2(D2, D1)`` with ``D1 = f(x+n, y) - f(x, y)``
        (along the columns) and ``D2 = f(x, y+n) - f(x, y)`` (along the rows), at ``[y, x]``.

    Notes
    -----
    The book's "atan(x, y) = tan^-1(x/y)" puts the numerator first, so phi = arctan2(D2, D1).
    The differences are not divided by n: on a ramp the magnitude grows with the span. The
    estimate belongs half a span down and right of ``[y, x]``. No padding: the output shrinks.

    Examples
    --------
    >>> f = np.add.outer(2.0 * np.arange(5), 3.0 * np.arange(6))  # f = 3x + 2y
    >>> mag, phi = difference_gradient(f, span=2)
    >>> mag.shape, round(float(mag[0, 0] ** 2), 9), bool(np.isclose(phi[0, 0], np.arctan2(2, 3)))
    ((3, 4), 52.0, True)
    """
    f = v.as_image(f, "f", min_shape=(2, 2))
    n = v.integer(span, "span", min=1, max=min(f.shape) - 1)
    base = f[:-n, :-n]
    d1 = f[:-n, n:] - base       # Eq. 3.24, Delta_1: along x (columns)
    d2 = f[n:, :-n] - base       # Delta_2: along y (rows)
    return np.hypot(d1, d2), angle_of(d2, d1)


def laplacian_bb(f, mode: str = "reflect"):
    """The book's discrete Laplacian L = f - (1/4)(sum of the 4 neighbours) (Eq. 3.26).

    Ballard & Brown §3.3.1, Eq. 3.26.

    Returns
    -------
    (H, W) ndarray
        ``MASKS['laplacian_bb']`` correlated with `f`.

    Notes
    -----
    L is -1/4 of the usual Laplacian (``scipy.ndimage.laplace``), so it is positive on the
    *bright* side of an edge. Its raw noise gain is sqrt(1 + 4/16) = 1.118 (less than a first
    difference's sqrt(2)), but on a unit step it peaks at only 1/4, against 1 for the first
    difference: per unit of edge response its noise is about 3.2 times larger. That is the
    sense in which the Laplacian "doubly enhances" noise.

    Examples
    --------
    >>> laplacian_bb(np.outer(np.ones(3), [0.0, 0.0, 4.0, 4.0]))[1].tolist()
    [0.0, -1.0, 1.0, 0.0]
    """
    f = v.as_image(f, "f")
    v.choice(mode, "mode", ("reflect", "nearest", "mirror", "wrap", "constant"))
    return ndi.correlate(f, MASKS["laplacian_bb"], mode=mode)


def gradient_laplacian_edges(f, T1: float, T2: float, rule: str = "book",
                             operator: str = "sobel"):
    """Edges where the gradient magnitude exceeds T1 and the Laplacian test passes.

    Ballard & Brown §3.3.1, Eq. 3.26 and the rule that follows it.

    Parameters
    ----------
    f : (H, W) array_like
    T1 : float
        Threshold on the (ramp-normalised) gradient magnitude of `operator`.
    T2 : float
        Threshold on L = :func:`laplacian_bb`.
    rule : {'book', 'abs', 'zero_crossing'}
        ``'book'``: L > T2, as printed (only the bright-side pixels pass, since L > 0 there);
        ``'abs'``: |L| > T2 (both sides); ``'zero_crossing'``: L > T2 and some 4-neighbour
        has L < -T2 (the bright pixel next to a sign change: one pixel per edge, not in the
        book).
    operator : {'sobel', 'prewitt'}

    Returns
    -------
    (H, W) bool ndarray

    Examples
    --------
    >>> f = np.outer(np.ones(5), [0, 0, 0, 8, 8, 8.0])
    >>> gradient_laplacian_edges(f, 1, 0.5)[2].astype(int).tolist()
    [0, 0, 0, 1, 0, 0]
    """
    v.choice(operator, "operator", ("sobel", "prewitt"))
    v.choice(rule, "rule", ("book", "abs", "zero_crossing"))
    T1 = v.number(T1, "T1")
    T2 = v.number(T2, "T2")
    mag, _ = gradient(f, operator)
    lap = laplacian_bb(f)
    if rule == "book":
        test = lap > T2
    elif rule == "abs":
        test = np.abs(lap) > T2
    else:
        neg = ndi.minimum_filter(lap, footprint=np.array([[0, 1, 0], [1, 0, 1], [0, 1, 0]]),
                                 mode="reflect")
        test = (lap > T2) & (neg < -T2)
    return (mag > T1) & test


def threshold(mag, T=None, percentile=None):
    """Edge elements where the magnitude exceeds a threshold: absolute, or a percentile.

    Ballard & Brown §3.3.2 (first paragraph).

    Parameters
    ----------
    mag : array_like
        Edge magnitudes.
    T : float, optional
        Report an edge where ``mag > T``.
    percentile : float, optional
        Instead, T = this percentile of `mag` (0-100): keeps the strongest (100 - p) %.

    Examples
    --------
    >>> threshold([[1, 5], [3, 9]], T=4).tolist()
    [[False, True], [False, True]]
    >>> threshold([[1, 5], [3, 9]], percentile=50).tolist()
    [[False, True], [False, True]]
    """
    mag = v.as_float_array(mag, "mag", ndim=(1, 2, 3))
    if (T is None) == (percentile is None):
        raise ValueError(f"give exactly one of `T` and `percentile`, got T={T!r}, "
                         f"percentile={percentile!r}")
    if percentile is not None:
        T = np.percentile(mag, v.in_range(percentile, "percentile", 0, 100))
    return mag > v.number(T, "T")


def nonmax_suppression(mag, phi, T: float = 0.0):
    """Thin a gradient image: pixels above `T` whose magnitude is a maximum across the edge.

    Ballard & Brown §3.3 (not in the book: the usual thinning of a gradient magnitude; the
    strokes of §4.4.2 and the edge segments of §6.5 use it).

    Parameters
    ----------
    mag, phi : (M, N) array_like
        Gradient magnitude and direction (:func:`magnitude_direction`).
    T : float
        Keep only ``mag > T``.

    Notes
    -----
    phi is quantised to the nearest of 0, 45, 90, 135 degrees (mod 180); a pixel is kept when
    its magnitude is >= the neighbour ahead along that direction and > the one behind (so a
    two-pixel plateau keeps one pixel). Outside the image counts as 0.

    Examples
    --------
    >>> s = np.array([[0, 1, 3, 1, 0]] * 3, float)
    >>> nonmax_suppression(s, np.zeros_like(s), 0.5)[1].tolist()
    [False, False, True, False, False]
    """
    s = v.as_float_array(mag, "mag", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("mag", s), ("phi", phi))
    T = v.number(T, "T")
    k = (np.round(wrap_angle(phi, np.pi) / (np.pi / 4)).astype(int)) % 4   # 0, 45, 90, 135 deg
    pad = np.pad(s, 1)
    keep = s > T
    for j, (dr, dc) in enumerate([(0, 1), (1, 1), (1, 0), (1, -1)]):
        ahead = pad[1 + dr:pad.shape[0] - 1 + dr, 1 + dc:pad.shape[1] - 1 + dc]
        behind = pad[1 - dr:pad.shape[0] - 1 - dr, 1 - dc:pad.shape[1] - 1 - dc]
        sel = k == j
        keep[sel] &= (s[sel] >= ahead[sel]) & (s[sel] > behind[sel])
    return keep

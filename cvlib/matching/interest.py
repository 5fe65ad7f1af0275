"""The Moravec interest operator: Ballard & Brown §3.2.1, Eqs. 3.9-3.12.

Points that are distinctive enough to match (corners, blobs, line ends) are found by comparing
each neighbourhood with its shifted copies: :func:`moravec` computes the book's and the classic
form of the operator with non-maximum suppression, :func:`interest_points` picks the strongest.
Split out of :mod:`cvlib.matching.correlation` (template matching), which re-exports both names.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["moravec", "interest_points"]


def _shifted(f, dr, dc):
    """``f[r + dr, c + dc]`` for every pixel, borders reflected (scipy's ``reflect``)."""
    p = max(abs(dr), abs(dc))
    g = np.pad(f, p, mode="symmetric")
    return g[p + dr:p + dr + f.shape[0], p + dc:p + dc + f.shape[1]]


def moravec(f, variant: str = "classic", a: int = 1, window: int = 1, suppress: bool = True):
    """The Moravec interest operator, after non-maximum suppression.

    Ballard & Brown §3.2.1, Eqs. 3.9-3.12 [Moravec 1977].

    Parameters
    ----------
    f : (H, W) array_like
        Image.
    variant : {'classic', 'book'}
        ``'book'``: Eq. 3.9's ``var = sqrt(sum_s [f(x) - f(x+s)]^2)`` over the four shifts
        s = (0, +-a), (+-a, 0), then the minimum over the 3 x 3 neighbourhood (Eq. 3.10).
        ``'classic'``: Moravec's directional variances ``V_d = sum_W [f(x+w) - f(x+w+d)]^2``
        over a (2*window+1)^2 window W for the four directions d = (0,1), (1,0), (1,1), (1,-1)
        (row, col), and their minimum.
    a : int
        Shift of the book variant (>= 1).
    window : int
        Half-size of the classic variant's window (>= 0).
    suppress : bool
        Apply the non-maximum suppression of Eq. 3.11 (corrected); False returns the interest
        values before it.

    Returns
    -------
    (H, W) ndarray
        The interest value, zero except at local maxima when `suppress`.

    Notes
    -----
    Departures from the printed text:

    * Eq. 3.10's "min over y < 1" means the 3 x 3 neighbourhood, ``||y||_inf <= 1``.
    * Eq. 3.11 as printed zeroes a value that is >= its neighbours, which deletes exactly the
      local maxima it means to keep; the condition is reversed here: a value is zeroed when
      some neighbour is strictly larger.
    * The book's var sums the four directions before any minimum is taken, so it is not
      Moravec's directional minimum. With a = 1 its 3 x 3 minimum always reaches a flat pixel
      next to a step edge, so it is 0 on a step-edged square, corners included; with a = 1 it
      responds to one-pixel lines (an isolated point has a diagonal neighbour whose var is 0)
      and, with a >= 2, along edges. The classic variant
      responds at corners and not along straight edges. Both are provided.

    Borders are reflected. ``skimage.feature.corner_moravec`` is not a reference for either
    variant: it uses the four diagonal shifts only.

    Examples
    --------
    >>> f = np.zeros((16, 16)); f[4:12, 4:12] = 1.0
    >>> r = moravec(f)
    >>> np.argwhere(r > 0).tolist()  # clusters at the four corners of the square
    [[4, 4], [4, 10], [4, 11], [10, 4], [10, 10], [11, 4]]
    >>> int(np.count_nonzero(moravec(f, variant="book")))  # Eq. 3.9 with a = 1: blind to steps
    0
    """
    f = v.as_image(f, "f", min_shape=(3, 3))
    v.choice(variant, "variant", ("classic", "book"))
    v.boolean(suppress, "suppress")
    if variant == "book":
        a = v.integer(a, "a", min=1)
        var = np.sqrt(sum((f - _shifted(f, dr, dc)) ** 2
                          for dr, dc in ((0, a), (0, -a), (a, 0), (-a, 0))))      # Eq. 3.9
        value = ndi.minimum_filter(var, size=3, mode="reflect")                   # Eq. 3.10
    else:
        window = v.integer(window, "window", min=0)
        box = np.ones((2 * window + 1, 2 * window + 1))
        value = np.min([ndi.correlate((f - _shifted(f, dr, dc)) ** 2, box, mode="reflect")
                        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1))], axis=0)
    if not suppress:
        return value
    # Eq. 3.11 (corrected): keep a value only if no neighbour is strictly larger.
    return np.where(value >= ndi.maximum_filter(value, size=3, mode="reflect"), value, 0.0)


def interest_points(response, keep_fraction: float = 0.01, T=None):
    """Candidate points: pixels whose interest value exceeds a threshold (Eq. 3.12).

    Ballard & Brown §3.2.1, Eq. 3.12.

    Parameters
    ----------
    response : (H, W) array_like
        Output of :func:`moravec`.
    keep_fraction : float
        If `T` is None, the threshold is set just below the k-th largest value,
        k = floor(keep_fraction * H * W), so that about this fraction of all pixels survives
        ("chosen empirically to produce some fraction of the total image points"); ties at
        the threshold all survive, and zeros never do.
    T : float, optional
        An absolute threshold instead.

    Returns
    -------
    (N, 2) int ndarray
        ``(row, col)`` of the candidates with ``response > T``, strongest first (ties in
        raster order).

    Examples
    --------
    >>> interest_points([[0, 5, 0], [0, 0, 2], [7, 0, 0]], T=1)
    array([[2, 0],
           [0, 1],
           [1, 2]])
    """
    r = v.as_float_array(response, "response", ndim=2)
    if T is None:
        keep_fraction = v.in_range(keep_fraction, "keep_fraction", 0, 1, lo_open=True)
        k = max(int(np.floor(keep_fraction * r.size)), 1)
        kth = np.sort(r.ravel())[::-1][k - 1]       # the k-th largest value survives
        T = max(float(np.nextafter(kth, -np.inf)), 0.0)
    else:
        T = v.number(T, "T")
    rows, cols = np.nonzero(r > T)
    order = np.lexsort((cols, rows, -r[rows, cols]))
    return np.stack([rows[order], cols[order]], axis=1).astype(int)

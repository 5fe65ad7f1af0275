"""The slope-intercept Hough transform for lines (Algorithm 4.1): every edge point (x, y) votes
for the (m, c) cells of the lines ``y = m x + c`` through it.

Conventions as in :mod:`cvlib.hough.lines`: images are ``f[row, col]``, x is the column and y
the row (downward), so a line that rises to the right on screen has a negative slope m.
The accumulator is ``A[c, m]``.

Ballard & Brown §4.3, Algorithm 4.1, Fig. 4.5.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..geometry import round_half_away
from .lines import _uniform_grid, edge_points
from .peaks import accumulator_peaks

__all__ = ["hough_line_mc", "line_mc_peaks"]

_CHUNK = 4000  # edge points per vectorised block: the N x T temporaries stay in cache (1.5x
#               faster than 20 000 at 512², measured)


def _vote_2d(shape, rows_idx, cols, w=None):
    """Votes at (rows_idx[k, t], cols[t]) of a zero array of `shape`; out-of-range rows dropped.

    `rows_idx` is (K, T), one row index per point and parameter value t = 0..T-1 (`cols`, the
    column index of each). `w` is one weight per point (K,), or None for one vote each (an
    int64 count, exact, and faster than bincount with unit weights).
    """
    flat = rows_idx * shape[1] + cols                      # the flattened bin of each vote
    if w is not None:
        w = np.broadcast_to(w[:, None], rows_idx.shape)
    if rows_idx.size and (rows_idx.min() < 0 or rows_idx.max() >= shape[0]):
        ok = (rows_idx >= 0) & (rows_idx < shape[0])       # only when some vote falls outside
        flat, w = flat[ok], None if w is None else w[ok]
    return np.bincount(flat.ravel(), weights=None if w is None else w.ravel(),
                       minlength=shape[0] * shape[1]).reshape(shape)


def hough_line_mc(edges=None, m_values=None, c_values=None, *, points=None, weights=None):
    """Algorithm 4.1: the slope-intercept accumulator ``A[c_index, m_index]``.

    Ballard & Brown §4.3, Algorithm 4.1, Fig. 4.5.

    Parameters
    ----------
    edges : (M, N) array_like, optional
        Edge image (nonzero pixels vote); or give `points`.
    m_values : (Km,) array_like
        The quantised slopes (Step 1).
    c_values : (Kc,) array_like
        The quantised intercepts: a uniform grid (its step is the bin width).
    points : (K, 2) array_like, optional
        (row, col) edge points instead of an image.
    weights : array_like, optional
        Vote weights (default 1).

    Returns
    -------
    A : (Kc, Km) ndarray
        ``A[i, j]`` counts the points with ``y - m_j x`` nearest to ``c_i`` (x = col, y = row).
        int64 without weights.

    Notes
    -----
    Steps of Algorithm 4.1: (1) quantise m and c; (2) zero the accumulator; (3) for each edge
    point (x, y) and each m, compute ``c = -m x + y``, round to the nearest c bin (halves away
    from zero), drop it if it falls outside the grid, and add the vote; (4) local maxima
    (:func:`line_mc_peaks`) are the lines. The scan prints steps 2-3 twice (an OCR artefact).
    Vertical lines have no finite m: that is why the book moves to the normal form
    (:func:`hough_lines`). Because y = row points down, a line rising to the right on screen
    has m < 0.

    Examples
    --------
    >>> pts = np.array([[2 * x + 5, x] for x in range(10)])      # y = 2x + 5, (row, col)
    >>> A = hough_line_mc(points=pts, m_values=np.arange(-3, 3.5, 0.5),
    ...                   c_values=np.arange(-20, 21))
    >>> i, j = np.unravel_index(np.argmax(A), A.shape)
    >>> int(A[i, j]), int(np.arange(-20, 21)[i]), float(np.arange(-3, 3.5, 0.5)[j])
    (10, 5, 2.0)
    """
    if m_values is None or c_values is None:
        raise TypeError("`m_values` and `c_values` are required")
    pts, w = edge_points(edges, points, weights)
    # Step 1: the quantised m and c (c a uniform grid: its step is the bin width).
    m = v.as_float_array(m_values, "m_values", ndim=1)
    c = _uniform_grid(c_values, "c_values")
    step = c[1] - c[0]
    # Step 2: a zero accumulator.
    A = np.zeros((len(c), len(m)), dtype=np.int64 if weights is None else float)
    for start in range(0, len(pts), _CHUNK):
        y, x = pts[start:start + _CHUNK, 0], pts[start:start + _CHUNK, 1]
        # Step 3: c = -m x + y for every m, to the nearest c bin.
        c_idx = round_half_away((y[:, None] - np.outer(x, m) - c[0]) / step)
        A += _vote_2d(A.shape, c_idx, np.arange(len(m)),
                      None if weights is None else w[start:start + _CHUNK])
    return A


def line_mc_peaks(A, m_values, c_values, *, min_distance=1, threshold=None, num_peaks=np.inf):
    """Local maxima of an Algorithm 4.1 accumulator: ``(votes, m, c)``, strongest first.

    Ballard & Brown §4.3, Algorithm 4.1 step 4.

    Examples
    --------
    >>> pts = np.array([[x + 1, x] for x in range(8)])
    >>> m, c = np.arange(-2, 2.5, 0.5), np.arange(-10, 11)
    >>> line_mc_peaks(hough_line_mc(points=pts, m_values=m, c_values=c), m, c, num_peaks=1)
    (array([8.]), array([1.]), array([1.]))
    """
    A = v.as_float_array(A, "A", ndim=2)
    m = v.as_float_array(m_values, "m_values", ndim=1)
    c = v.as_float_array(c_values, "c_values", ndim=1)
    if A.shape != (len(c), len(m)):
        raise ValueError(f"`A` must have shape (len(c_values), len(m_values)) = "
                         f"{(len(c), len(m))}, got shape {A.shape}")
    idx, votes = accumulator_peaks(A, min_distance=min_distance, threshold=threshold,
                                   num_peaks=num_peaks)
    return votes, m[idx[:, 1]], c[idx[:, 0]]

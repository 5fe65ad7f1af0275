"""The Hough transform for straight lines in normal form, its peaks, and the segments on a line
(the slope-intercept form of Algorithm 4.1 is :mod:`cvlib.hough.slope_intercept`).

Conventions: images are ``f[row, col]``; the book's x is the column and y the row (downward).
A line in normal form is ``rho = x cos(theta) + y sin(theta)`` with x = col, y = row, theta in
[-pi/2, pi/2) and rho in pixels (may be negative); this is the form of scikit-image and OpenCV.
The book writes ``x sin(theta) + y cos(theta) = r``, the same family with
``theta_book = pi/2 - theta`` (:func:`theta_book_to_std`). Because y points down, a line that
rises to the right on screen has a *negative* slope m in ``y = m x + c``.

Ballard & Brown §4.3, Fig. 4.5.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .peaks import candidates

__all__ = ["edge_points", "hough_lines", "line_peaks", "theta_book_to_std", "clip_line",
           "line_segments"]


def edge_points(edges=None, points=None, weights=None):
    """Edge points ``(N, 2)`` (row, col) and their weights from an edge image or a point list.

    Exactly one of `edges` (an image whose nonzero pixels are edges) and `points` must be
    given. `weights` is an image like `edges` (read at the edge pixels) or ``(N,)`` for points.

    Examples
    --------
    >>> pts, w = edge_points(np.eye(3, dtype=bool))
    >>> pts.tolist(), w.tolist()
    ([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], [1.0, 1.0, 1.0])
    """
    if (edges is None) == (points is None):
        raise ValueError("give exactly one of `edges` (an edge image) and `points` (N, 2)")
    if edges is not None:
        e = v.as_array(edges, "edges", ndim=2)
        rows, cols = np.nonzero(e)
        pts = np.column_stack([rows, cols]).astype(float)
        if weights is None:
            w = np.ones(len(pts))
        else:
            w = v.as_float_array(weights, "weights", ndim=2)
            v.same_shape(("edges", e), ("weights", w))
            w = w[rows, cols]
        return pts, w
    pts = v.as_points(points, "points", min_count=0)
    if weights is None:
        return pts, np.ones(len(pts))
    w = v.as_float_array(weights, "weights", ndim=1, nonempty=False)
    if len(w) != len(pts):
        raise ValueError(f"`weights` must have one entry per point ({len(pts)}), got {len(w)}")
    return pts, w


def _vote_1d(idx, w, n, inside):
    """Votes (one per point, or weights `w`) counted into `n` bins; indices outside 0..n-1
    dropped unless the caller knows there are none (`inside`)."""
    if not inside:
        ok = (idx >= 0) & (idx < n)
        idx, w = idx[ok], None if w is None else w[ok]
    return np.bincount(idx, weights=w, minlength=n)


def _uniform_grid(values, name):
    """A uniform increasing grid of at least two values (bin centres), checked."""
    g = v.as_float_array(values, name, ndim=1, min_shape=(2,))
    step = g[1] - g[0]
    if not step > 0 or not np.allclose(np.diff(g), step, rtol=1e-6, atol=1e-9):
        raise ValueError(f"`{name}` must be a uniform increasing grid, got steps "
                         f"{np.unique(np.round(np.diff(g), 9))[:4].tolist()}")
    return g


def hough_lines(edges=None, *, points=None, theta=None, weights=None, shape=None, rho_step=1.0,
                rho=None):
    """Hough transform for lines in normal form: ``H[rho_index, theta_index]``.

    Ballard & Brown §4.3 (the normal parameterisation after Algorithm 4.1), Fig. 4.5.

    Parameters
    ----------
    edges : (M, N) array_like, optional
        Edge image; its nonzero pixels vote.
    points : (K, 2) array_like, optional
        Instead of `edges`: (row, col) edge points (sub-pixel allowed).
    theta : (T,) array_like, optional
        Angles in radians; default ``np.linspace(-pi/2, pi/2, 180, endpoint=False)``.
    weights : array_like, optional
        Vote weights (an image like `edges`, or one per point): e.g. the gradient magnitude,
        the heuristic of §4.3.1. Default: one vote each.
    shape : (int, int), optional
        Image shape for `points` (sets the rho range); default: the points' bounding box.
    rho_step : float
        Width of the rho bins in pixels (default 1, as scikit-image).
    rho : (R,) array_like, optional
        Instead of `shape` and `rho_step`: the rho bin centres, a uniform increasing grid (for
        points that are not pixels, e.g. the second stage of
        :func:`cvlib.texture.vanishing_points`). Votes outside it are dropped.

    Returns
    -------
    H : (2D + 1, T) ndarray
        Votes (uint64 without weights, float64 with). Row ``i`` is ``rho = (i - D) rho_step``
        (with `rho` given: ``(len(rho), T)``, row ``i`` is ``rho[i]``).
    theta : (T,) ndarray
    rho : (2D + 1,) ndarray
        ``rho_step * np.linspace(-D, D, 2D + 1)`` with ``D = ceil(hypot(M, N) / rho_step)``
        (or the given `rho`).

    Notes
    -----
    Steps: (1) for every edge point and every theta, ``rho = x cos(theta) + y sin(theta)``
    (x = col, y = row); each point traces a sinusoid; (2) round rho to the nearest bin, halves
    away from zero (as scikit-image does, so the accumulators agree exactly); (3) add the vote
    with ``np.bincount`` (never ``H[idx] += 1``, which loses repeated indices).
    The book prints ``x sin(theta) + y cos(theta) = r``: the same lines, with
    ``theta_book = pi/2 - theta``.

    The loop runs over theta, one column of H at a time, all points at once: each step's
    arrays (one value per point) stay in cache and the count of one column is a small
    histogram, which measured 3-4x faster than forming the (points x angles) array of rho.
    Where every rho is >= 0 (pixel coordinates and 0 <= theta <= pi/2) the half-step of the
    rounding is the constant +1/2.
    The offset to bin indices is added after rounding, never folded into rho (adding it
    first rounds rho to a coarser grid and moves near-halves, e.g. x * 0.4999999999999999 at
    theta = 60 degrees, into the next bin).

    Examples
    --------
    >>> img = np.zeros((20, 20), dtype=bool); img[5, :] = True        # the row y = 5
    >>> H, theta, rho = hough_lines(img)
    >>> i, j = np.unravel_index(np.argmax(H), H.shape)
    >>> int(H[i, j]), round(float(np.rad2deg(theta[j]))), float(rho[i])
    (20, -90, -5.0)
    """
    pts, w = edge_points(edges, points, weights)
    if theta is None:
        theta = np.linspace(-np.pi / 2, np.pi / 2, 180, endpoint=False)
    theta = v.as_float_array(theta, "theta", ndim=1)
    if rho is not None:
        # An explicit grid: bin i is centred on rho[i]; i0 is the bin nearest rho = 0.
        rho = _uniform_grid(rho, "rho")
        rho_step = (rho[-1] - rho[0]) / (len(rho) - 1)
        i0 = int(np.argmin(np.abs(rho)))
        ref = rho[i0]
    else:
        if edges is not None:
            shape = np.shape(edges)
        elif shape is None:
            shape = (int(np.ceil(pts[:, 0].max())) + 1, int(np.ceil(pts[:, 1].max())) + 1) \
                if len(pts) else (1, 1)
        else:
            shape = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
        rho_step = v.positive(rho_step, "rho_step")
        D = int(np.ceil(np.hypot(shape[0], shape[1]) / rho_step))
        rho, i0, ref = rho_step * np.linspace(-D, D, 2 * D + 1), D, 0.0
    H = np.empty((len(rho), len(theta)), dtype=np.uint64 if weights is None else float)
    y, x = np.ascontiguousarray(pts.T)                # contiguous: 1.2x faster products
    # with x, y >= 0 (pixels) and cos, sin >= 0 every rho is >= 0: its half-step is +1/2
    first_quadrant = ref == 0.0 and x.min(initial=0.0) >= 0 and y.min(initial=0.0) >= 0
    # |rho| <= hypot(x, y): when no bin index can leave the grid, no vote needs a range test
    reach = (np.hypot(x, y).max(initial=0.0) + abs(ref)) / rho_step + 1
    inside = reach <= min(i0, len(rho) - 1 - i0)
    r, half = np.empty(len(pts)), np.empty(len(pts))
    idx = np.empty(len(pts), dtype=np.int64)
    for j, (cos_t, sin_t) in enumerate(zip(np.cos(theta), np.sin(theta))):
        # Step 1: rho of every point at this theta (in place: one buffer per quantity).
        np.multiply(x, cos_t, out=r)
        r += np.multiply(y, sin_t, out=half)
        if ref != 0.0 or rho_step != 1.0:
            r -= ref
            r /= rho_step
        # Step 2: the nearest bin, halves away from zero: trunc(r + copysign(1/2, r)).
        if first_quadrant and cos_t >= 0 and sin_t >= 0:
            r += 0.5
        else:
            r += np.copysign(0.5, r, out=half)
        idx[:] = r                                           # truncates toward zero
        idx += i0
        # Step 3: vote.
        H[:, j] = _vote_1d(idx, None if weights is None else w, len(rho), inside)
    return H, theta, rho


def line_peaks(H, theta, rho, *, min_distance=9, min_angle=10, threshold=None,
               num_peaks=np.inf):
    """Peaks of a (rho, theta) accumulator: the detected lines, strongest first.

    Ballard & Brown §4.3, Algorithm 4.1 step 4.

    Parameters
    ----------
    H : (R, T) array_like
        Accumulator from :func:`hough_lines`.
    theta : (T,) array_like
    rho : (R,) array_like
    min_distance : int
        Suppression half-width along rho, in bins (skimage's default 9).
    min_angle : int
        Suppression half-width along theta, in bins (default 10).
    threshold : float, optional
        Peaks must exceed it; default ``0.5 * H.max()``.
    num_peaks : int or inf

    Returns
    -------
    votes : (K,) ndarray
    thetas : (K,) ndarray
    rhos : (K,) ndarray

    Notes
    -----
    The procedure of :func:`cvlib.hough.accumulator_peaks`, with one twist: theta is periodic
    with period pi, and crossing it flips the sign of rho (the line ``(rho, theta)`` is the line
    ``(-rho, theta + pi)``), so suppression near theta = +-pi/2 reaches the mirrored rho bins.
    (scikit-image mirrors to ``rows - i`` instead of ``rows - 1 - i`` and skips rho index 0, an
    off-by-one that only matters for peaks at the edge of the array.)

    Examples
    --------
    >>> img = np.zeros((30, 30), dtype=bool); img[10, :] = True; img[:, 20] = True
    >>> votes, thetas, rhos = line_peaks(*hough_lines(img))
    >>> sorted(zip(np.rad2deg(thetas).round().tolist(), rhos.tolist()))
    [(-90.0, -10.0), (0.0, 20.0)]
    """
    H = v.as_float_array(H, "H", ndim=2)
    theta = v.as_float_array(theta, "theta", ndim=1)
    rho = v.as_float_array(rho, "rho", ndim=1)
    if H.shape != (len(rho), len(theta)):
        raise ValueError(f"`H` must have shape (len(rho), len(theta)) = {(len(rho), len(theta))}, "
                         f"got shape {H.shape}")
    d_rho = v.integer(min_distance, "min_distance", min=0)
    d_theta = min(v.integer(min_angle, "min_angle", min=0), len(theta))
    # Candidates: plain separable NMS (no wrap), as in Algorithm 4.1 step 4.
    if threshold is None:
        threshold = 0.5 * float(H.max())
    idx, values = candidates(H, (d_rho, d_theta), v.number(threshold, "threshold"))
    n_rho, n_theta = H.shape
    suppressed = np.zeros(H.shape, dtype=bool)
    keep = []
    dr, dt = np.mgrid[-d_rho:d_rho + 1, -d_theta:d_theta + 1]
    for k, (i, j) in enumerate(idx):
        if suppressed[i, j]:
            continue
        keep.append(k)
        ii, jj = (i + dr).ravel(), (j + dt).ravel()
        wrapped = (jj < 0) | (jj >= n_theta)
        ii = np.where(wrapped, n_rho - 1 - ii, ii)   # (rho, theta) == (-rho, theta +- pi)
        jj = jj % n_theta
        ok = (ii >= 0) & (ii < n_rho)
        suppressed[ii[ok], jj[ok]] = True
        if len(keep) >= num_peaks:
            break
    keep = np.array(keep, dtype=int)
    if len(keep) == 0:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    return values[keep], theta[idx[keep, 1]], rho[idx[keep, 0]]


def theta_book_to_std(theta_book):
    """Convert the book's line angle (``x sin t + y cos t = r``) to the standard one, pi/2 - t.

    Ballard & Brown §4.3 (the normal parameterisation). The map is its own inverse.

    Examples
    --------
    >>> float(theta_book_to_std(np.pi / 2))
    0.0
    """
    return np.pi / 2 - np.asarray(v.as_float_array(theta_book, "theta_book", ndim=(0, 1)))


def clip_line(theta, rho, shape):
    """The segment ``[[r0, c0], [r1, c1]]`` where line ``(rho, theta)`` crosses an image.

    For drawing detected lines (Ballard & Brown §4.3). Returns ``None`` if the line misses the
    image rectangle ``[0, M-1] x [0, N-1]``.

    Examples
    --------
    >>> clip_line(0.0, 3.0, (5, 8)).tolist()        # the column x = 3
    [[0.0, 3.0], [4.0, 3.0]]
    """
    theta = v.number(theta, "theta")
    rho = v.number(rho, "rho")
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    c, s = np.cos(theta), np.sin(theta)
    hits = []
    if abs(s) > 1e-12:   # crossings of the left and right borders x = 0, x = cols - 1
        for x in (0.0, cols - 1.0):
            y = (rho - x * c) / s
            if -1e-9 <= y <= rows - 1 + 1e-9:
                hits.append((y, x))
    if abs(c) > 1e-12:   # crossings of the top and bottom borders y = 0, y = rows - 1
        for y in (0.0, rows - 1.0):
            x = (rho - y * s) / c
            if -1e-9 <= x <= cols - 1 + 1e-9:
                hits.append((y, x))
    if not hits:
        return None
    hits = np.unique(np.round(np.array(hits), 9), axis=0)
    direction = np.array([c, -s])   # along the line, in (row, col)
    t = hits @ direction
    return np.array([hits[np.argmin(t)], hits[np.argmax(t)]])


def line_segments(edges, theta, rho, *, tol=1.0, max_gap=3, min_len=10):
    """Finite segments of a detected line: runs of edge pixels along it, split at gaps.

    Ballard & Brown §4.3: the transform gives an infinite line; "if a finite curve segment is
    desired, some further processing is necessary to establish end points". This is that step.

    Parameters
    ----------
    edges : (M, N) array_like
        Edge image.
    theta, rho : float
        The line, as from :func:`line_peaks`.
    tol : float
        Edge pixels within `tol` px of the line belong to it.
    max_gap : float
        A gap longer than this (px, along the line) splits a segment.
    min_len : float
        Shorter segments are dropped.

    Returns
    -------
    segments : (K, 2, 2) ndarray
        ``[[(r0, c0), (r1, c1)], ...]``: end points projected onto the line.

    Examples
    --------
    >>> img = np.zeros((10, 40), dtype=bool); img[4, 2:15] = True; img[4, 25:38] = True
    >>> line_segments(img, -np.pi / 2, -4.0).round(6).tolist()
    [[[4.0, 2.0], [4.0, 14.0]], [[4.0, 25.0], [4.0, 37.0]]]
    """
    e = v.as_array(edges, "edges", ndim=2)
    theta, rho = v.number(theta, "theta"), v.number(rho, "rho")
    tol = v.positive(tol, "tol")
    max_gap = v.positive(max_gap, "max_gap", strict=False)
    min_len = v.positive(min_len, "min_len", strict=False)
    rows, cols = np.nonzero(e)
    normal = np.array([np.sin(theta), np.cos(theta)])       # (row, col) components
    along = np.array([np.cos(theta), -np.sin(theta)])
    pts = np.column_stack([rows, cols]).astype(float)
    dist = pts @ normal - rho
    t = np.sort(pts[np.abs(dist) <= tol] @ along)
    if len(t) == 0:
        return np.zeros((0, 2, 2))
    breaks = np.flatnonzero(np.diff(t) > max_gap)
    starts = np.r_[t[0], t[breaks + 1]]
    ends = np.r_[t[breaks], t[-1]]
    foot = rho * normal
    segs = [[foot + a * along, foot + b * along] for a, b in zip(starts, ends) if b - a >= min_len]
    return np.array(segs).reshape(-1, 2, 2)

"""Peak finding in Hough accumulators: separable non-maximum suppression, plateaus, greedy picks.

One routine serves every accumulator of Chapter 4 (lines, circles, ellipses, the generalised
transform): a cell is a candidate if it equals the maximum of its neighbourhood (a box of
``2 * min_distance + 1`` cells per axis) and exceeds a threshold; a flat plateau of equal maxima
counts once, at its centroid; candidates are then taken strongest first, and each suppresses
the cells within ``min_distance`` of it. This is the procedure of
``skimage.transform.hough_line_peaks`` (``skimage.feature.peak._prominent_peaks``), written
for any number of dimensions.

Ballard & Brown §4.3 (Algorithm 4.1, step 4: "local maxima in the accumulator array").
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["accumulator_peaks"]


def _distances(min_distance, ndim):
    if np.ndim(min_distance) == 0:
        return (v.integer(min_distance, "min_distance", min=0),) * ndim
    dist = tuple(min_distance)
    if len(dist) != ndim:
        raise ValueError(f"`min_distance` must have one entry per axis ({ndim}), got {dist!r}")
    return tuple(v.integer(d, f"min_distance[{k}]", min=0) for k, d in enumerate(dist))


def candidates(A, dist, threshold, wrap_axis=None):
    """Steps 1-3 of :func:`accumulator_peaks`: plateau centres of local maxima, strongest first.

    `A` is a float array, `dist` one half-width per axis; returns ``(centres (K, d), values)``.
    """
    # Step 1: separable maximum filter.
    local_max = A
    for axis, d in enumerate(dist):
        mode = "wrap" if axis == wrap_axis else "constant"
        local_max = ndi.maximum_filter1d(local_max, 2 * d + 1, axis=axis, mode=mode, cval=0.0)
    # Step 2: candidates.
    candidate = (A == local_max) & (A > threshold)
    # Step 3: one candidate per plateau, at its centroid. Neighbours join only along axes
    # with d >= 1, where two adjacent candidates lie in each other's box and so are equal.
    structure = np.zeros((3,) * A.ndim, dtype=bool)
    structure[tuple(slice(None) if d >= 1 else slice(1, 2) for d in dist)] = True
    labels, n = ndi.label(candidate, structure=structure)
    if n == 0:
        return np.zeros((0, A.ndim), dtype=int), np.zeros(0)
    # Centroids by label counts (``ndi.center_of_mass`` of `candidate` sorts every cell of
    # `A` per call: 5x slower on a 300 x 400 accumulator); a plateau's cells are all equal,
    # so its value is that of any of them (its first, in raster order).
    flat = labels.ravel()
    inside = np.flatnonzero(flat)
    lab = flat[inside]
    count = np.bincount(lab, minlength=n + 1)[1:].astype(float)
    cells = np.unravel_index(inside, A.shape)
    centres = np.rint(np.stack([np.bincount(lab, weights=ax.astype(float), minlength=n + 1)[1:]
                                / count for ax in cells], axis=1)).astype(int).reshape(n, A.ndim)
    first = np.full(n + 1, len(inside))
    np.minimum.at(first, lab, np.arange(len(inside)))
    values = A.ravel()[inside[first[1:]]].astype(float)
    order = np.lexsort((np.ravel_multi_index(tuple(centres.T), A.shape), -values))
    return centres[order], values[order]


def accumulator_peaks(A, *, min_distance=1, threshold=None, num_peaks=np.inf, wrap_axis=None):
    """Local maxima of an accumulator, strongest first, with neighbourhood suppression.

    Ballard & Brown §4.3, Algorithm 4.1 step 4 (and the maxima of Algorithms 4.2 and 4.3).

    Parameters
    ----------
    A : (n1, ..., nd) array_like
        The accumulator (votes).
    min_distance : int or sequence of int
        Half-size of the suppression box, per axis (one value for all axes, or one per axis).
    threshold : float, optional
        Peaks must exceed this value (strictly); default ``0.5 * A.max()``.
    num_peaks : int or inf
        Return at most this many peaks (the strongest).
    wrap_axis : int, optional
        An axis along which the accumulator is periodic (e.g. an angle axis); suppression
        wraps around it. (For the (rho, theta) line accumulator, whose wrap also flips rho,
        use :func:`cvlib.hough.line_peaks`.)

    Returns
    -------
    idx : (K, d) ndarray of int
        Indices of the peaks, strongest first (ties: lowest flat index first).
    values : (K,) ndarray
        The peak values (the value of each plateau).

    Notes
    -----
    Steps: (1) separable maximum filters (``scipy.ndimage.maximum_filter1d``, zero outside);
    (2) candidates are cells equal to the filtered maximum and above the threshold;
    (3) each connected plateau of candidates is replaced by its rounded centroid (cells join
    a plateau along the axes whose ``min_distance`` is at least 1: with 0, neighbours are
    separate maxima);
    (4) candidates are visited from the strongest down; one that has not been suppressed
    becomes a peak and suppresses every cell within ``min_distance`` of it.

    Examples
    --------
    >>> A = np.zeros((7, 7)); A[1, 1] = 5; A[1, 2] = 4; A[5, 5] = 3
    >>> idx, val = accumulator_peaks(A, min_distance=1, threshold=0)
    >>> idx.tolist(), val.tolist()
    ([[1, 1], [5, 5]], [5.0, 3.0])
    """
    A = v.as_float_array(A, "A")
    dist = _distances(min_distance, A.ndim)
    if threshold is None:
        threshold = 0.5 * float(A.max())
    threshold = v.number(threshold, "threshold")
    if not (num_peaks == np.inf):
        num_peaks = v.integer(num_peaks, "num_peaks", min=1)
    if wrap_axis is not None:
        wrap_axis = v.integer(wrap_axis, "wrap_axis", min=0, max=A.ndim - 1)
    centres, values = candidates(A, dist, threshold, wrap_axis)
    # Step 4: greedy suppression, strongest first.
    suppressed = np.zeros(A.shape, dtype=bool)
    peaks = []
    for k in range(len(values)):
        c = tuple(centres[k])
        if suppressed[c]:
            continue
        peaks.append(k)
        box = []
        for axis, d in enumerate(dist):
            rng = np.arange(c[axis] - d, c[axis] + d + 1)
            if axis == wrap_axis:
                rng %= A.shape[axis]
            else:
                rng = rng[(rng >= 0) & (rng < A.shape[axis])]
            box.append(rng)
        suppressed[np.ix_(*box)] = True
        if len(peaks) >= num_peaks:
            break
    peaks = np.array(peaks, dtype=int)
    return centres[peaks], values[peaks]

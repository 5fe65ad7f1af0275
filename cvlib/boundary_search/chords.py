"""Divide-and-conquer boundary detection (§4.2.3): recursive splitting of a chord.

Ballard & Brown §4.2.3, Fig. 4.4.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["divide_and_conquer"]


def divide_and_conquer(s, A, B, *, halfwidth=None, mag_thresh=0.0, min_len=4.0, max_depth=8,
                       step=0.5, return_steps=False):
    """Boundary points between two known boundary points, by recursive chord splitting.

    Ballard & Brown §4.2.3, Fig. 4.4.

    Parameters
    ----------
    s : (M, N) array_like
        Edge strength (e.g. the gradient magnitude).
    A, B : (2,) array_like
        The known end points (row, col).
    halfwidth : float, optional
        Search half-length along each perpendicular; default ``0.35 |AB|`` of the chord being
        split (an arc's sagitta is ``tan(theta/4)/2 |AB|``, so this reaches arcs up to about
        140 degrees).
    mag_thresh : float
        A break point must be stronger than this, or the chord is kept.
    min_len : float
        Chords shorter than this (px) are not split.
    max_depth : int
        Recursion limit: at most ``2**max_depth + 1`` points.
    step : float
        Sampling step along the perpendicular (bilinear interpolation).
    return_steps : bool
        Also return every split, for drawing Fig. 4.4.

    Returns
    -------
    points : (K, 2) ndarray
        From A to B, including both.
    steps : list of dict, only with `return_steps`
        ``depth``, ``A``, ``B``, ``segment`` ((2, 2) the searched perpendicular), ``C`` (the
        break point or ``None``).

    Notes
    -----
    Steps: (1) take the perpendicular bisector of AB; (2) sample s along it over +-halfwidth
    and let C be the maximum; (3) stop if s(C) <= mag_thresh, |AB| < min_len or the depth
    limit is reached; (4) otherwise recurse on (A, C) and (C, B). The book leaves open where
    along the chord to search (here: its perpendicular bisector) and what to do when the
    maximum is not unique (here: the candidate nearest the chord's midpoint wins). Its pointer
    to "Algorithm 8.1" refers to Chapter 8's curve splitting, outside these chapters.

    Examples
    --------
    >>> rr, cc = np.mgrid[:40, :40]
    >>> s = np.exp(-(np.hypot(rr - 20, cc - 20) - 15) ** 2)         # a ring of radius 15
    >>> pts = divide_and_conquer(s, (20, 35), (5, 20), max_depth=2)
    >>> len(pts), bool(np.all(np.abs(np.hypot(pts[:, 0] - 20, pts[:, 1] - 20) - 15) < 0.6))
    (5, True)
    """
    s = v.as_float_array(s, "s", ndim=2)
    A = np.array(v.pair(A, "A"))
    B = np.array(v.pair(B, "B"))
    if halfwidth is not None:
        halfwidth = v.positive(halfwidth, "halfwidth")
    mag_thresh = v.number(mag_thresh, "mag_thresh")
    min_len = v.positive(min_len, "min_len", strict=False)
    max_depth = v.integer(max_depth, "max_depth", min=0)
    step = v.positive(step, "step")
    v.boolean(return_steps, "return_steps")
    steps = []

    def split(P, Q, depth):
        length = float(np.hypot(*(Q - P)))
        if depth >= max_depth or length < min_len or length == 0:
            return [P]
        # Step 1: the perpendicular bisector of PQ.
        mid = (P + Q) / 2
        n = np.array([-(Q - P)[1], (Q - P)[0]]) / length
        hw = 0.35 * length if halfwidth is None else halfwidth
        t = np.arange(-hw, hw + step / 2, step)
        # Step 2: the strongest point on it (ties: nearest the midpoint).
        line = mid[None, :] + t[:, None] * n[None, :]
        val = ndi.map_coordinates(s, line.T, order=1, mode="nearest")
        order = np.argsort(np.abs(t), kind="stable")
        k = order[np.argmax(val[order])]
        C = line[k]
        record = {"depth": depth, "A": P, "B": Q, "segment": line[[0, -1]], "C": None}
        steps.append(record)
        # Step 3: stop if too weak.
        if val[k] <= mag_thresh:
            return [P]
        record["C"] = C
        # Step 4: recurse on both halves.
        return split(P, C, depth + 1) + split(C, Q, depth + 1)

    pts = np.array(split(A, B, 0) + [B])
    return (pts, steps) if return_steps else pts

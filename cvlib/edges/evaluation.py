"""How good are edge operators? Pratt's figure of merit: Ballard & Brown §3.3.4, Eq. 3.33,
Fig. 3.19.

:func:`pratt_fom` scores a binary edge map against an ideal one; :func:`best_threshold_fom` finds
the threshold of a magnitude image that maximises it (as the book does for Fig. 3.19, "the
threshold ... chosen independently for each operator so as to maximize Eq. (3.33)");
:func:`fom_vs_snr` runs the experiment of Fig. 3.19 on noisy vertical steps.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from . import templates as edge_templates, operators as edges

__all__ = ["pratt_fom", "best_threshold_fom", "OPERATORS", "edge_magnitude", "ideal_step_map",
           "fom_vs_snr", "crack_precision_recall"]

#: The operators compared in :func:`fom_vs_snr`.
OPERATORS = ("difference", "roberts", "prewitt", "sobel", "kirsch", "frei_chen")


def _ideal(ideal, shape):
    ide = v.as_array(ideal, "ideal", shape=shape, dtype_kind="b")
    if not ide.any():
        raise ValueError("`ideal` must mark at least one edge pixel, got an all-False map")
    return ide


def _weights(ideal, a):
    """1 / (1 + a d^2) for every pixel, d its distance to the nearest ideal edge pixel."""
    d = ndi.distance_transform_edt(~ideal)
    return 1.0 / (1.0 + a * d ** 2)


def pratt_fom(detected, ideal, a: float = 1 / 9):
    """Pratt's figure of merit F = (1 / max(N_A, N_I)) sum_i 1 / (1 + a d_i^2) (Eq. 3.33).

    Ballard & Brown §3.3.4, Eq. 3.33, Fig. 3.19 [Pratt 1978].

    Parameters
    ----------
    detected : (H, W) bool array_like
        The N_A edge pixels an operator reported.
    ideal : (H, W) bool array_like
        The N_I true edge pixels (at least one).
    a : float
        Penalty scale for displaced edges (Pratt's 1/9; the book gives no value).

    Returns
    -------
    float
        In [0, 1]: 1 for a perfect map, 0 for an empty one.

    Notes
    -----
    d_i is the distance from detected pixel i to the nearest ideal pixel (a Euclidean distance
    transform). The book calls it the "signed separation distance ... normal to a line of ideal
    edge points"; the sign is irrelevant as d is squared, and the nearest-pixel distance
    extends the measure to curved edges. Missing edges are penalised through max(N_A, N_I),
    spurious ones through both terms.

    Examples
    --------
    >>> ideal = np.zeros((5, 5), bool); ideal[:, 2] = True
    >>> shifted = np.roll(ideal, 1, axis=1)
    >>> pratt_fom(ideal, ideal), round(pratt_fom(shifted, ideal), 4), round(pratt_fom(ideal | shifted, ideal), 4)
    (1.0, 0.9, 0.95)
    """
    det = v.as_array(detected, "detected", ndim=2, dtype_kind="b")
    ide = _ideal(ideal, det.shape)
    a = v.positive(a, "a", strict=False)
    n_a, n_i = int(det.sum()), int(ide.sum())
    if n_a == 0:
        return 0.0
    return float(np.sum(_weights(ide, a)[det]) / max(n_a, n_i))


def best_threshold_fom(mag, ideal, thresholds=None, a: float = 1 / 9):
    """The threshold T (edges where mag >= T) that maximises Pratt's F, and that F.

    Ballard & Brown §3.3.4, Eq. 3.33, Fig. 3.19.

    Parameters
    ----------
    mag : (H, W) array_like
        Edge magnitudes.
    ideal : (H, W) bool array_like
    thresholds : array_like, optional
        Candidates; by default every distinct value of `mag` is tried.
    a : float

    Returns
    -------
    T : float
    F : float

    Notes
    -----
    With every distinct value as a candidate, F is evaluated for all thresholds at once: sort
    the magnitudes in decreasing order, accumulate the weights 1 / (1 + a d^2), and divide by
    max(k, N_I) at each run end of equal values (O(N log N)). A coarse grid of thresholds
    underestimates the best F.

    Examples
    --------
    >>> ideal = np.zeros((4, 6), bool); ideal[:, 3] = True
    >>> mag = np.where(ideal, 2.0, 0.5); mag[0, 0] = 3.0
    >>> T, F = best_threshold_fom(mag, ideal)
    >>> float(T), round(F, 4)
    (2.0, 0.9)
    """
    m = v.as_float_array(mag, "mag", ndim=2)
    ide = _ideal(ideal, m.shape)
    a = v.positive(a, "a", strict=False)
    w = _weights(ide, a).ravel()
    n_i = int(ide.sum())
    if thresholds is not None:
        ts = v.as_float_array(thresholds, "thresholds", ndim=1)
        scores = [pratt_fom(m >= t, ide, a) for t in ts]
        k = int(np.argmax(scores))
        return float(ts[k]), float(scores[k])
    order = np.argsort(-m.ravel(), kind="stable")
    values = m.ravel()[order]
    cum = np.cumsum(w[order])
    ends = np.flatnonzero(np.r_[values[1:] != values[:-1], True])   # last index of each run
    f = cum[ends] / np.maximum(ends + 1, n_i)
    best = int(np.argmax(f))
    return float(values[ends[best]]), float(f[best])


def edge_magnitude(f, operator: str):
    """Edge magnitude of one of :data:`OPERATORS`, and where its samples sit.

    Ballard & Brown §3.3.4, Fig. 3.19 (the operators of §3.3.1-§3.3.2).

    Returns
    -------
    mag : ndarray
        ``difference``: span-1 difference gradient; ``roberts``; ``prewitt``, ``sobel``
        (ramp-normalised); ``kirsch`` (signed variant); ``frei_chen``: sqrt(E), the length of
        the projection onto the edge subspace (1, 2).
    offset : float
        Sample ``mag[r, c]`` estimates the edge at (r + offset, c + offset): 0.5 for the 2 x 2
        operators (difference, Roberts), 0 for the 3 x 3 ones.
    """
    v.choice(operator, "operator", OPERATORS)
    if operator == "difference":
        return edges.difference_gradient(f)[0], 0.5
    if operator == "roberts":
        return edges.roberts(f)[0], 0.5
    if operator in ("prewitt", "sobel"):
        return edges.gradient(f, operator)[0], 0.0
    if operator == "kirsch":
        return edge_templates.kirsch(f)[0], 0.0
    _, proj = edge_templates.frei_chen(f)
    return np.hypot(proj[1], proj[2]), 0.0


def ideal_step_map(shape, column: int, offset: float = 0.0):
    """Ideal edge map of a vertical step between columns `column`-1 and `column`.

    Ballard & Brown §3.3.4, Fig. 3.19.

    A sample at (r + offset, c + offset) is ideal when it lies within half a pixel of the step
    line x = column - 1/2: for 3 x 3 operators (offset 0) that is both columns next to the step,
    for 2 x 2 operators (offset 0.5) the single column whose support straddles it.
    """
    h, w = v.pair(shape, "shape", v.integer)
    column = v.integer(column, "column")
    offset = v.number(offset, "offset")
    x = np.arange(w) + offset
    ideal = np.zeros((h, w), bool)
    ideal[:, np.abs(x - (column - 0.5)) <= 0.5 + 1e-9] = True
    return ideal


def fom_vs_snr(operators=OPERATORS, snrs=(1, 2, 5, 10, 20, 50, 100), seeds=range(10),
               shape=(64, 64), column: int = 32, a: float = 1 / 9):
    """Mean best-threshold Pratt F of each operator on noisy vertical steps (Fig. 3.19).

    Ballard & Brown §3.3.4, Fig. 3.19.

    Parameters
    ----------
    operators : sequence of str
        Names from :data:`OPERATORS`.
    snrs : sequence of float
        Pratt's signal-to-noise ratios (h / sigma)^2 (the book's "divided by the standard
        deviation" should read "variance").
    seeds : iterable of int
        Noise realisations averaged over.
    shape, column
        The test image: a unit step at `column` (see :func:`cvlib.data.noisy_step`).

    Returns
    -------
    dict
        operator name -> (len(snrs),) array of mean F.

    Examples
    --------
    >>> out = fom_vs_snr(["sobel"], snrs=[100], seeds=[0])
    >>> round(float(out["sobel"][0]), 2)
    1.0
    """
    from ..data.edge_scenes import noisy_step
    ops = [v.choice(op, "operators", OPERATORS) for op in operators]
    snrs = v.as_float_array(snrs, "snrs", ndim=1)
    seeds = list(seeds)
    if not seeds:
        raise ValueError("`seeds` must hold at least one seed")
    out = {op: np.zeros(len(snrs)) for op in ops}
    for i, snr in enumerate(snrs):
        for seed in seeds:
            img = noisy_step(shape, column, 1.0, float(snr), seed)["image"]
            for op in ops:
                mag, off = edge_magnitude(img, op)
                ideal = ideal_step_map(mag.shape, column, off)
                out[op][i] += best_threshold_fom(mag, ideal, a=a)[1] / len(seeds)
    return out


def crack_precision_recall(detected, reference, tolerance: int = 1):
    """Precision and recall of a crack-edge map against a reference one, with a tolerance.

    Ballard & Brown §3.3.5, Fig. 3.22 (scoring edge relaxation against known boundaries).

    Parameters
    ----------
    detected, reference : (Hc, Vc) pairs of bool arrays
        Horizontal cracks (H-1, W) and vertical cracks (H, W-1), as from
        :func:`cvlib.edges.crack_edges` thresholded.
    tolerance : int
        A crack matches one of the same orientation displaced by up to this many cracks
        across it (the direction in which a blurred boundary spreads).

    Returns
    -------
    precision, recall : float

    Examples
    --------
    >>> ref = (np.zeros((3, 4), bool), np.zeros((4, 3), bool)); ref[1][:, 1] = True
    >>> det = (np.zeros((3, 4), bool), np.zeros((4, 3), bool)); det[1][:, 2] = True
    >>> crack_precision_recall(det, ref), crack_precision_recall(det, ref, tolerance=0)
    ((1.0, 1.0), (0.0, 0.0))
    """
    tol = v.integer(tolerance, "tolerance", min=0)
    pairs = []
    for name, pair in (("detected", detected), ("reference", reference)):
        if not isinstance(pair, (tuple, list)) or len(pair) != 2:
            raise TypeError(f"`{name}` must be a pair (Hc, Vc), got {v.describe(pair)}")
        pairs.append([v.as_array(x, name, ndim=2, dtype_kind="b") for x in pair])
    (dh, dv), (rh, rv) = pairs
    v.same_shape(("detected Hc", dh), ("reference Hc", rh))
    v.same_shape(("detected Vc", dv), ("reference Vc", rv))
    grow_h = lambda m: ndi.binary_dilation(m, np.ones((2 * tol + 1, 1), bool)) if tol else m
    grow_v = lambda m: ndi.binary_dilation(m, np.ones((1, 2 * tol + 1), bool)) if tol else m
    n_det, n_ref = int(dh.sum() + dv.sum()), int(rh.sum() + rv.sum())
    good = int((dh & grow_h(rh)).sum() + (dv & grow_v(rv)).sum())
    found = int((rh & grow_h(dh)).sum() + (rv & grow_v(dv)).sum())
    return (good / n_det if n_det else 0.0), (found / n_ref if n_ref else 0.0)

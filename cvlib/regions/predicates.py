"""Homogeneity predicates H (Eqs. 5.5-5.8) and the partition checks of Eqs. 5.5-5.6."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..filtering.histograms import histogram_modes
from .cracks import common_boundaries

__all__ = ["Predicate", "H_range", "H_std", "H_pairs", "H_peak", "check_partition"]


class Predicate:
    """A homogeneity predicate H: ``H(values)`` or ``H(f, region)`` returns True or False.

    `region` is a boolean mask of f's shape or an array of flat pixel indices. Predicates that
    need pixel positions (``spatial``) accept only the second form.

    A predicate may also carry a *summary* of a region's values that two summaries combine
    into their union's: ``summary(values)``, ``combine(s, t)`` and ``holds(s)``, so that a
    merge loop can test the union of two regions in O(1) instead of visiting their pixels
    (:func:`H_range`: the min and the max). It must give exactly the answer of ``H(values)``.
    """
    spatial = False
    summary = combine = holds = None

    def __init__(self, name: str, T: float, test):
        self.name, self.T, self._test = name, T, test

    def __repr__(self):
        return f"{self.name}(T={self.T:g})"

    def __call__(self, f, region=None) -> bool:
        f = np.asarray(f, dtype=np.float64)
        if region is None:
            if self.spatial:
                raise TypeError(f"{self!r} needs pixel positions: call it as H(f, mask)")
            return bool(self._test(f.ravel()))
        region = np.asarray(region)
        values = f[region] if region.dtype == bool else f.ravel()[region]
        if values.size == 0:
            raise ValueError("`region` must hold at least one pixel, got an empty region")
        return bool(self._test(values)) if not self.spatial else bool(self._test(f, region))


def H_range(T: float) -> Predicate:
    """H(R) is true when max f - min f <= T over R (the usual split-and-merge choice).

    Ballard & Brown §5.4 (a homogeneity predicate for Eqs. 5.5-5.6).

    Examples
    --------
    >>> H_range(2)([3, 4, 5]), H_range(1)([3, 4, 5])
    (True, False)
    """
    T = v.positive(T, "T", strict=False)
    pred = Predicate("H_range", T, lambda x: x.max() - x.min() <= T)
    # the union's min and max are the min of the mins and the max of the maxes: exact
    pred.summary = lambda x: (float(x.min()), float(x.max()))
    pred.combine = lambda s, t: (min(s[0], t[0]), max(s[1], t[1]))
    pred.holds = lambda s: s[1] - s[0] <= T
    return pred


def H_std(T: float) -> Predicate:
    """H(R) is true when the standard deviation of f over R is <= T.

    Ballard & Brown §5.4 (a homogeneity predicate for Eqs. 5.5-5.6).

    Examples
    --------
    >>> H_std(0.5)([1, 1, 2, 2])
    True
    """
    T = v.positive(T, "T", strict=False)
    return Predicate("H_std", T, lambda x: x.std() <= T)


def _pairs_test(T):
    def test(f, region):
        mask = region if region.dtype == bool else np.isin(np.arange(f.size), region).reshape(
            f.shape)
        across = [(f[:, 1:] - f[:, :-1], mask[:, 1:] & mask[:, :-1]),
                  (f[1:, :] - f[:-1, :], mask[1:, :] & mask[:-1, :])]
        return all(np.all(np.abs(d[inside]) < T) for d, inside in across)
    return test


def H_pairs(T: float) -> Predicate:
    """H(R) is true when every 4-adjacent pixel pair inside R has |f(x) - f(y)| < T (Eq. 5.7).

    Ballard & Brown §5.4, Eq. 5.7.

    Notes
    -----
    The printed Eq. 5.7 reads f(x) - f(y) < T; without the absolute value any decreasing pair
    would pass. The comparison is strict, as printed.

    Examples
    --------
    >>> f = np.array([[0., 1., 2.]])
    >>> H_pairs(1.5)(f, f >= 0), H_pairs(1.0)(f, f >= 0)
    (True, False)
    """
    T = v.positive(T, "T")
    pred = Predicate("H_pairs", T, _pairs_test(T))
    pred.spatial = True
    return pred


def H_peak(nbins: int = 64, range=None, smooth_sigma: float = 2.0,
           min_prominence: float = 0.02) -> Predicate:
    """H(R) is true when the histogram of R has a single significant peak (Eq. 5.8).

    Ballard & Brown §5.4, Eq. 5.8.

    Parameters
    ----------
    nbins, range
        The histogram of the region's values (`range` defaults to the values' min and max).
    smooth_sigma, min_prominence
        Passed to :func:`cvlib.filtering.histogram_modes`.

    Notes
    -----
    Eq. 5.8 calls R homogeneous when it "passes a bimodality or peak test"; for a predicate of
    *homogeneity* that must read: no significant second peak (a bimodal region should be split).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> one = rng.normal(0, 1, 2000)
    >>> H_peak()(one), H_peak()(np.r_[one, one + 8])
    (True, False)
    """
    nbins = v.integer(nbins, "nbins", min=2)

    def test(x):
        if np.ptp(x) == 0:
            return True
        hist, _ = np.histogram(x, bins=nbins, range=range)
        peaks, _ = histogram_modes(hist, smooth_sigma=smooth_sigma, min_prominence=min_prominence)
        return len(peaks) <= 1
    return Predicate("H_peak", min_prominence, test)


def check_partition(f, labels, H) -> dict:
    """Check Eqs. 5.5 and 5.6 for a partition: which regions fail H, which neighbours pass it.

    Ballard & Brown §5.1, Eqs. 5.5-5.6.

    Returns
    -------
    dict
        ``homogeneous``: True when every region satisfies H (5.5); ``inhomogeneous``: the
        labels that fail; ``mergeable_pairs``: the adjacent pairs (i < j) whose union still
        satisfies H, i.e. that violate (5.6).

    Notes
    -----
    (5.6) is printed for every pair i != j; it is checked only for *adjacent* pairs, since two
    separate objects of the same grey level are rightly two regions.

    Examples
    --------
    >>> f = np.array([[0., 0., 5., 5.1]])
    >>> check_partition(f, [[1, 1, 2, 3]], H_range(0.5))
    {'homogeneous': True, 'inhomogeneous': [], 'mergeable_pairs': [(2, 3)]}
    """
    f = v.as_image(f, "f")
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    v.same_shape(("f", f), ("labels", lab))
    if not callable(H):
        raise TypeError(f"`H` must be a predicate H(f, mask), got {v.describe(H)}")
    bad = [int(k) for k in np.unique(lab) if not H(f, lab == k)]
    pairs = [(i, j) for (i, j) in common_boundaries(lab) if H(f, (lab == i) | (lab == j))]
    return {"homogeneous": not bad, "inhomogeneous": bad, "mergeable_pairs": pairs}

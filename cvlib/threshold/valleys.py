"""Histograms, their peaks and valleys, and the global thresholds picked from them (§5.3)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi
from scipy.signal import find_peaks

from .. import _validate as v
from ..filtering import histograms
from ..filtering.histograms import histogram_modes

__all__ = ["histogram", "histogram_modes", "valley", "otsu", "apply"]


def histogram(f, nbins: int = 256, range=None):
    """The grey-level histogram used by every threshold here: ``(counts, bin_centers)``.

    Ballard & Brown §5.3 (the histogram of Fig. 5.2).

    Parameters
    ----------
    f : array
        Grey levels (1-D to 3-D).
    nbins : int
        Number of bins for float data; integer data get one bin per integer value.
    range : (float, float), optional
        The histogram's range (default: the data's min and max).

    Notes
    -----
    The histogram of Chapter 3, :func:`cvlib.filtering.histogram` with ``binning='data'``
    (the bins of ``skimage.exposure.histogram``), under the names Chapter 5 uses.

    Examples
    --------
    >>> histogram(np.array([0, 1, 1, 3], dtype=np.uint8))
    (array([1, 2, 0, 1]), array([0., 1., 2., 3.]))
    """
    nbins = v.integer(nbins, "nbins", min=2)
    return histograms.histogram(f, nbins, binning="data", range=range)


def _local_maxima(h: np.ndarray) -> list[int]:
    """Local maxima of a smoothed histogram; a plateau counts once, at its last bin."""
    maxima, rising = [], True
    for i in range(len(h) - 1):
        if rising and h[i + 1] < h[i]:
            maxima.append(i)
            rising = False
        elif not rising and h[i + 1] > h[i]:
            rising = True
    return maxima


def _counts(f, nbins, range):
    """(counts, centers) of an image, or of a given ``(counts, bin_centers)`` pair."""
    if isinstance(f, tuple) and len(f) == 2:
        counts = v.as_float_array(f[0], "hist[0] (counts)", ndim=1)
        centers = v.as_float_array(f[1], "hist[1] (bin centres)", ndim=1)
        v.same_shape(("counts", counts), ("bin centres", centers))
        return counts, centers
    counts, centers = histogram(f, nbins, range)
    return counts.astype(np.float64), centers


def _valley_of_counts(h, centers, smooth="iterate", sigma=2.0, max_iter=10000):
    if smooth == "gaussian":
        s = ndi.gaussian_filter1d(h, sigma, mode="nearest")
        peaks, props = find_peaks(np.r_[s.min(), s, s.min()], prominence=0)
        if len(peaks) < 2:
            raise ValueError("the histogram has fewer than two peaks after smoothing")
        lo, hi = np.sort(peaks[np.argsort(props["prominences"])[-2:]] - 1)
        return float(centers[lo + np.argmin(s[lo:hi + 1])])
    for _ in range(max_iter):
        h = ndi.uniform_filter1d(h, 3, mode="reflect")       # Step 2: one 3-bin mean
        maxima = _local_maxima(h)
        if len(maxima) < 3:
            break
    else:
        raise ValueError(f"the histogram is not bimodal after `max_iter`={max_iter} "
                         "smoothing passes")
    if len(maxima) != 2:
        raise ValueError(f"the histogram has {len(maxima)} peak(s) after smoothing, not 2")
    lo, hi = maxima
    return float(centers[lo + np.argmin(h[lo:hi + 1])])      # Step 3


def valley(f, nbins: int = 256, *, range=None, smooth: str = "iterate", sigma: float = 2.0,
           max_iter: int = 10000) -> float:
    """The threshold at the valley between the two peaks of the grey-level histogram.

    Ballard & Brown §5.3, Fig. 5.2.

    Parameters
    ----------
    f : array, or tuple (counts, bin_centers)
        Grey levels, or a histogram already computed.
    nbins, range
        The histogram (see :func:`histogram`).
    smooth : {'iterate', 'gaussian'}
        'iterate' smooths with a 3-bin mean until at most two maxima remain (the rule of
        Prewitt and Mendelsohn, as in ``skimage.filters.threshold_minimum``); 'gaussian'
        smooths once with a Gaussian of `sigma` bins and keeps the two most prominent peaks.
    max_iter : int
        Limit on the smoothing passes of 'iterate'.

    Returns
    -------
    float
        T, a bin centre: the object is ``f > T`` (:func:`apply`).

    Notes
    -----
    Steps: (1) histogram; (2) smooth; (3) T = the bin centre of the first minimum between
    the two peaks. A histogram that never becomes bimodal raises ValueError. The book only
    says that smoothing "can help but does not guarantee" the right minimum; the iterated
    smoothing stops as soon as the count of maxima drops below three, so a unimodal histogram
    whose tail keeps a spurious second bump still yields a (meaningless) threshold: use
    :func:`gaussian_mixture_threshold` to *test* bimodality. Smoothing is in float64
    (skimage smooths in float32, which can move T by a bin on ties).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> f = np.r_[rng.normal(60, 8, 4000), rng.normal(160, 10, 6000)].clip(0, 255).round()
    >>> 90 < valley(f.astype(np.uint8)) < 130
    True
    """
    v.choice(smooth, "smooth", ("iterate", "gaussian"))
    sigma = v.positive(sigma, "sigma")
    max_iter = v.integer(max_iter, "max_iter", min=1)
    h, centers = _counts(f, nbins, range)                    # Step 1
    try:
        return _valley_of_counts(h, centers, smooth, sigma, max_iter)
    except ValueError as exc:
        raise ValueError(f"`f`: {exc}") from None


def otsu(f, nbins: int = 256, *, range=None) -> float:
    """Otsu's threshold: the bin centre that maximises the between-class variance.

    Ballard & Brown §5.3 (a reference threshold for Fig. 5.2; not in the book).

    Notes
    -----
    For a split after bin k with class weights w0, w1 and means m0, m1 the between-class
    variance is w0 w1 (m0 - m1)^2; the threshold is the centre of the best bin k (the object
    is f > T).

    An image of one grey level (or a histogram with one occupied bin) has no split; its
    threshold is that value (the bin's centre), as ``skimage.filters.threshold_otsu`` returns.
    A bool image is binned as the integers 0 and 1, so T = 0; scikit-image bins it as a float
    image in [0, 1] (256 bins, T = 1/512): the object ``f > T`` is the same.

    Examples
    --------
    >>> otsu(np.array([1, 1, 2, 8, 9, 9], dtype=np.uint8))
    2.0
    >>> otsu(np.full((2, 3), 7, dtype=np.uint8))
    7.0
    """
    w, centers = _counts(f, nbins, range)
    if not isinstance(f, tuple) and range is None:
        values = np.asarray(f).ravel()
        if np.all(values == values[0]):
            return float(values[0])
    return _otsu_of_counts(w, centers)


def _otsu_of_counts(w, centers):
    occupied = np.flatnonzero(w)
    if len(occupied) <= 1:                       # nothing to split: the one value present
        return float(centers[occupied[0] if len(occupied) else 0])
    w0 = np.cumsum(w)[:-1]
    w1 = w.sum() - w0
    m0 = np.cumsum(w * centers)[:-1] / np.maximum(w0, 1e-300)
    m1 = ((w * centers).sum() - np.cumsum(w * centers)[:-1]) / np.maximum(w1, 1e-300)
    between = w0 * w1 * (m0 - m1) ** 2
    return float(centers[int(np.argmax(between))])


def apply(f, T: float) -> np.ndarray:
    """The object mask of a threshold: x is object iff f(x) > T (strict, as in the book).

    Ballard & Brown §5.3 (x is part of the object iff f(x) > T).

    ``T`` may be a number or an array of f's shape (a spatially varying threshold).

    Examples
    --------
    >>> apply(np.array([1, 2, 3]), 2)
    array([False, False,  True])
    """
    arr = v.as_float_array(f, "f", ndim=(1, 2, 3))
    if np.ndim(T) == 0:
        return arr > v.number(T, "T")
    T = v.as_float_array(T, "T")
    v.same_shape(("f", arr), ("T", T))
    return arr > T

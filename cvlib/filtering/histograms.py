"""Grey-level histograms and histogram equalisation: Ballard & Brown §3.2.2.

The one histogram and the one equalisation of the library; later chapters call them
(``cvlib.threshold.histogram`` in Chapter 5, ``cvlib.texture.equalize`` in Chapter 6).

Two binnings: ``binning='levels'`` (the book's, the default) counts integer grey levels 0..M-1
(``levels = M``, 256 for uint8); a float image must be quantised first (:func:`quantize`), so that
"grey level p" has a meaning. ``binning='data'`` uses the bins of
``skimage.exposure.histogram``: one bin per integer value from the image's minimum to its
maximum, or ``levels`` equal bins over the data's range for float images.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi
from scipy.signal import find_peaks

from .. import _validate as v

__all__ = ["quantize", "histogram", "cumulative_histogram", "equalize_map", "equalize",
           "histogram_modes"]


def _levels_image(f, levels):
    levels = v.integer(levels, "levels", min=2)
    f = v.as_array(f, "f", ndim=(1, 2, 3), dtype_kind="biu")
    if f.min() < 0 or f.max() >= levels:
        raise ValueError(f"`f` must hold grey levels in [0, {levels - 1}] for levels={levels}, "
                         f"got values in [{f.min()}, {f.max()}]")
    return f.astype(np.int64), levels


def quantize(f, levels: int = 256, value_range=None):
    """Map a float image to integer grey levels 0..levels-1 (uniform bins over `value_range`).

    Ballard & Brown §3.2.2 (grey levels "quantized from 0 to n"; quantisation itself is §2.3).

    Parameters
    ----------
    f : array_like
        Any real image.
    levels : int
        Number of grey levels M.
    value_range : (lo, hi), optional
        Values mapped to level 0 and M-1 (default: the image's min and max).

    Examples
    --------
    >>> quantize([0.0, 0.49, 0.5, 1.0], levels=2).tolist()
    [0, 0, 1, 1]
    """
    f = v.as_float_array(f, "f", ndim=(1, 2, 3))
    levels = v.integer(levels, "levels", min=2)
    lo, hi = (float(f.min()), float(f.max())) if value_range is None else \
        v.pair(value_range, "value_range")
    if not hi > lo:
        return np.zeros(f.shape, dtype=np.int64)
    q = np.floor((f - lo) / (hi - lo) * levels).astype(np.int64)
    return np.clip(q, 0, levels - 1)


def histogram(f, levels: int = 256, normalize: bool = False, *, binning: str = "levels",
              range=None):
    """The grey-level histogram h(p): how many pixels (or what fraction) have level p.

    Ballard & Brown §3.2.2, Fig. 3.5.

    Parameters
    ----------
    f : array_like
        ``binning='levels'``: integer grey levels in [0, levels-1] (bool and unsigned/signed
        integer dtypes). ``binning='data'``: any real image.
    levels : int
        M, the number of grey levels; with ``binning='data'`` the number of bins of a float
        image (or of any image when `range` is given).
    normalize : bool
        Return fractions (summing to 1) instead of counts.
    binning : {'levels', 'data'}
        ``'levels'``: one bin per grey level 0..M-1. ``'data'``: the bins of
        ``skimage.exposure.histogram`` - integer (and bool) images one bin per integer from
        their minimum to their maximum, float images `levels` equal bins over [min, max]
        (widened by 0.5 on each side when the image is constant).
    range : (float, float), optional
        Only with ``binning='data'``: the bins' range instead of the data's.

    Returns
    -------
    h : (levels,) ndarray
        With ``binning='levels'``: ``h[p]``, int64 counts or float64 fractions.
    (h, centers) : tuple of (B,) ndarrays
        With ``binning='data'``: the counts (or fractions) and the bin centres (float64).

    Examples
    --------
    >>> histogram([[0, 1, 1], [3, 3, 3]], levels=4)
    array([1, 2, 0, 3])
    >>> histogram(np.array([2, 3, 3, 5], dtype=np.uint8), binning="data")
    (array([1, 2, 0, 1]), array([2., 3., 4., 5.]))
    """
    v.choice(binning, "binning", ("levels", "data"))
    v.boolean(normalize, "normalize")
    if binning == "levels":
        if range is not None:
            raise ValueError("`range` is only for binning='data' (binning='levels' counts the "
                             f"levels 0..levels-1), got range={range!r}")
        f, levels = _levels_image(f, levels)
        h = np.bincount(f.ravel(), minlength=levels)
        return h / f.size if normalize else h
    arr = v.as_array(f, "f", ndim=(1, 2, 3), dtype_kind="buif")
    levels = v.integer(levels, "levels", min=2)
    if range is not None:
        range = v.pair(range, "range")
        if not range[0] < range[1]:
            raise ValueError(f"`range` must be increasing, got {range}")
    if arr.dtype.kind in "biu" and range is None:
        lo = int(arr.min())
        counts = np.bincount((arr.ravel().astype(np.int64) - lo))
        centers = np.arange(lo, lo + len(counts), dtype=np.float64)
    else:
        lo, hi = (float(arr.min()), float(arr.max())) if range is None else range
        if lo == hi:
            lo, hi = lo - 0.5, hi + 0.5
        counts, edges = np.histogram(arr.ravel(), bins=levels, range=(lo, hi))
        centers = (edges[:-1] + edges[1:]) / 2
    return (counts / arr.size if normalize else counts), centers


def cumulative_histogram(f, levels: int = 256):
    """The normalised cumulative histogram C(p) = (1/N_pix) sum_{s <= p} h(s).

    Ballard & Brown §3.2.2, Eq. 3.15 (corrected), Fig. 3.6(a).

    Returns
    -------
    (levels,) ndarray
        Non-decreasing, ending at 1.

    Examples
    --------
    >>> np.round(cumulative_histogram([[0, 1, 1], [3, 3, 3]], levels=4), 12).tolist()
    [0.166666666667, 0.5, 0.5, 1.0]
    """
    return np.cumsum(histogram(f, levels, normalize=True))


def equalize_map(f, levels: int = 256, method: str = "book"):
    """The histogram-equalising grey-level mapping q(p), as a lookup table.

    Ballard & Brown §3.2.2, Eqs. 3.13-3.15 (Eq. 3.15 corrected), Fig. 3.6.

    Parameters
    ----------
    f : array_like of int
        Grey levels in [0, levels-1].
    levels : int
        M.
    method : {'book', 'opencv'}
        ``'book'``: ``q(p) = round((M-1) C(p))``; ``'opencv'``: ``q(p) = round((M-1)
        (C(p) - C_min) / (1 - C_min))`` with ``C_min`` the cumulative fraction of the darkest
        level present, which sends that level to 0 (what ``cv2.equalizeHist`` does, with its
        arithmetic: a float32 scale, round half to even; an image of one grey level, where
        C_min = 1, keeps its level, the identity table, as there).

    Returns
    -------
    (levels,) int64 ndarray
        ``lut[p] = q``, non-decreasing, within [0, M-1].

    Notes
    -----
    Derivation: a small interval dp maps onto dq holding the same pixels, g(q) dq = h(p) dp
    (Eq. 3.13); a flat output histogram has g(q) = N^2/M (Eq. 3.14, printed "g(q_2)").
    Integrating gives the *mapping* ``q(p) = (M/N^2) int_0^p h(s) ds``: the normalised
    cumulative histogram scaled to the grey range. Eq. 3.15 as printed puts g(q) on the left and
    q as the upper limit, which would make the new histogram, not the new grey level, equal to
    the cumulative histogram. The discrete form scales by M-1 so that q never exceeds M-1.
    Rounding is half away from zero.

    Examples
    --------
    >>> equalize_map([[0, 0, 1, 3]], levels=4).tolist()
    [2, 2, 2, 3]
    """
    v.choice(method, "method", ("book", "opencv"))
    if method == "opencv":
        h = histogram(f, levels)
        first = int(np.flatnonzero(h)[0])
        if h[first] == h.sum():                        # one level: OpenCV keeps the image
            return np.arange(levels, dtype=np.int64)
        # OpenCV's arithmetic: a float32 scale and round half to even (cvRound)
        scale = np.float32(levels - 1) / np.float32(h.sum() - h[first])
        above = np.cumsum(h) - h[first]
        lut = np.rint(above.astype(np.float32) * scale).astype(np.int64)
        lut[:first] = 0
        return np.clip(lut, 0, levels - 1)
    c = cumulative_histogram(f, levels)
    return np.floor((levels - 1) * c + 0.5).astype(np.int64)


def equalize(f, levels: int = 256, method: str = "book"):
    """Histogram-equalise an image: every grey level is replaced by its cumulative fraction.

    Ballard & Brown §3.2.2, Fig. 3.6(b).

    Parameters
    ----------
    f : array_like
        Integer grey levels in [0, levels-1] for 'book' and 'opencv'; any real image for
        'skimage'.
    levels : int
        M (for 'skimage': the number of bins of a float image, see :func:`histogram`).
    method : {'book', 'opencv', 'skimage'}
        'book' and 'opencv': the lookup table of :func:`equalize_map`. 'skimage': the same
        mapping q(p) = C(p) unscaled and unrounded, as ``skimage.exposure.equalize_hist``: the
        cumulative histogram of the ``binning='data'`` bins, interpolated linearly between bin
        centres (for an integer image, exactly C at each level). The preprocessing of Laws'
        texture energies (§6.4.1) uses it.

    Returns
    -------
    ndarray
        'book'/'opencv': ``lut[f]``, uint8 when ``levels <= 256``, else int64. 'skimage':
        float64 in (0, 1].

    Notes
    -----
    The mapping is monotone, so the order of grey levels is kept; pixels sharing a level stay
    together, so the output histogram is only approximately flat: its cumulative histogram is
    within ``max_p h(p)/N_pix + 1/(M-1)`` of the diagonal.

    Examples
    --------
    >>> equalize([[0, 0, 1, 3]], levels=4).tolist()
    [[2, 2, 2, 3]]
    >>> equalize(np.array([[0, 0], [1, 3]], dtype=np.uint8), method="skimage").tolist()
    [[0.5, 0.5], [0.75, 1.0]]
    """
    v.choice(method, "method", ("book", "opencv", "skimage"))
    if method == "skimage":
        g = v.as_array(f, "f", ndim=(1, 2, 3), dtype_kind="buif")
        counts, centers = histogram(g, levels, binning="data")
        return np.interp(g.astype(np.float64), centers, np.cumsum(counts) / g.size)
    lut = equalize_map(f, levels, method)
    f, levels = _levels_image(f, levels)
    return lut[f].astype(np.uint8 if levels <= 256 else np.int64)


def histogram_modes(hist, *, smooth_sigma: float = 2.0, min_prominence: float = 0.02):
    """Peaks (modes) of a histogram and the valleys between consecutive peaks.

    Ballard & Brown §5.3, Exercise 5.3 (a histogram-peak finder).

    Parameters
    ----------
    hist : (B,) array
        Counts.
    smooth_sigma : float >= 0
        Gaussian smoothing of the counts, in bins, before peaks are sought.
    min_prominence : float in [0, 1]
        A peak must stand this far (a fraction of the smoothed maximum) above the higher of the
        two valleys that separate it from higher ground (``scipy.signal.find_peaks``'
        prominence).

    Returns
    -------
    peaks : (P,) int ndarray
        Bin indices, ascending.
    valleys : (P - 1,) int ndarray
        Between each pair of consecutive peaks, the bin of the smoothed minimum.

    Notes
    -----
    1. Smooth (a raw histogram has many tiny maxima).
    2. Pad both ends with the smoothed minimum, so a mode in the first or last bin counts.
    3. Keep the local maxima whose prominence reaches ``min_prominence * max``.
    4. Valleys: the first minimum of the smoothed counts between consecutive peaks.

    An exactly constant histogram has no peak.

    Examples
    --------
    >>> x = np.arange(100.0)
    >>> hist = 50 * np.exp(-(x - 20) ** 2 / 50) + 80 * np.exp(-(x - 70) ** 2 / 200)
    >>> histogram_modes(hist)
    (array([20, 70]), array([37]))
    """
    h = v.as_float_array(hist, "hist", ndim=1)
    smooth_sigma = v.positive(smooth_sigma, "smooth_sigma", strict=False)
    min_prominence = v.in_range(min_prominence, "min_prominence", 0, 1)
    s = ndi.gaussian_filter1d(h, smooth_sigma, mode="nearest") if smooth_sigma > 0 else h
    if np.ptp(s) == 0:
        return np.array([], dtype=np.int64), np.array([], dtype=np.int64)
    padded = np.r_[s.min(), s, s.min()]
    peaks, _ = find_peaks(padded, prominence=max(min_prominence * s.max(), 1e-12 * s.max()))
    peaks = peaks - 1
    valleys = [p + int(np.argmin(s[p:q + 1])) for p, q in zip(peaks[:-1], peaks[1:])]
    return peaks.astype(np.int64), np.array(valleys, dtype=np.int64)

"""Template matching and interest points: Ballard & Brown §3.2.1.

Match measures between an image ``f`` (H x W) and a template ``t`` (h x w), evaluated for every
offset of the template:

* :func:`ssd_map` - the squared Euclidean distance d^2 of Eqs. 3.1-3.2 (a minimum at a match);
* :func:`correlate_map` - the cross-correlation R_ft of Eq. 3.3, aperiodic (``"valid"``, ``"full"``)
  or periodic (``"periodic"``), computed by shift-multiply-add or through the FFT;
* :func:`ncc_map` - the normalised correlation N of Eqs. 3.4-3.6, in [-1, 1];
* :func:`expected_ncc` - the peak value N should reach under noise, Eqs. 3.7-3.8;
* the interest operator of Eqs. 3.9-3.12 is in :mod:`cvlib.matching.interest`.

Layout: entry ``[i, j]`` of a ``"valid"`` map is the offset of the template's top-left corner,
``f[i:i+h, j:j+w]`` lying under ``t``; a ``"full"`` map is ``h-1`` rows and ``w-1`` columns larger
on each side, its entry ``[i, j]`` being the offset ``(i-h+1, j-w+1)`` with the image padded by
zeros. Nothing is rescaled: uint8 data stays in 0-255 units, as float64.
"""
from __future__ import annotations

import numpy as np
from scipy import fft as sfft
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["ssd_map", "correlate_map", "ncc_map", "local_mean_std", "argbest", "best_matches",
           "expected_ncc"]

MODES = ("valid", "full", "periodic")


def _pair_args(f, t, mode, need_fit=True):
    f = v.as_image(f, "f")
    t = v.as_image(t, "t")
    v.choice(mode, "mode", MODES)
    if need_fit and mode != "full" and (t.shape[0] > f.shape[0] or t.shape[1] > f.shape[1]):
        raise ValueError(f"`t` must fit inside `f` for mode={mode!r}, got template shape "
                         f"{t.shape} and image shape {f.shape}")
    return f, t


def _shift_multiply_add(f, t, out_shape):
    """Valid correlation ``R[i, j] = sum_ab t[a, b] f[i+a, j+b]`` by one shifted add per
    template element (the book's "shift, multiply, add"; O(n^2 m^2) operations)."""
    out = np.zeros(out_shape)
    for a in range(t.shape[0]):
        for b in range(t.shape[1]):
            if t[a, b] != 0:
                out += t[a, b] * f[a:a + out_shape[0], b:b + out_shape[1]]
    return out


def _periodic_fft(f, t, shape=None):
    """Periodic correlation of `f` with `t` (both zero-padded to `shape`, default f's) through
    the FFT: F^-1[F conj(T)]. Real arrays, so the real transforms (half the spectrum)."""
    shape = f.shape if shape is None else shape
    F, T = sfft.rfft2(f, shape), sfft.rfft2(t, shape)
    return sfft.irfft2(F * np.conj(T), shape)


def correlate_map(f, t, mode: str = "valid", method: str = "direct"):
    """The cross-correlation R_ft(y) = sum_x f(x) t(x - y) for every template offset y.

    Ballard & Brown §3.2.1, Eq. 3.3, Fig. 3.4.

    Parameters
    ----------
    f : (H, W) array_like
        Image.
    t : (h, w) array_like
        Template.
    mode : {'valid', 'full', 'periodic'}
        ``'valid'``: offsets that keep the template inside the image, shape (H-h+1, W-w+1);
        ``'full'``: every offset with some overlap, shape (H+h-1, W+w-1), the image padded with
        zeros (both aperiodic); ``'periodic'``: offsets taken modulo the image size, so the
        template wraps around, shape (H, W).
    method : {'direct', 'fft'}
        Shift-multiply-add in the image domain, or multiplication of transforms.

    Returns
    -------
    (H', W') ndarray
        The correlation array; entry ``[i, j]`` is the offset of the template's top-left
        corner (shifted by ``(h-1, w-1)`` in ``'full'`` mode).

    Notes
    -----
    Correlation is convolution with the reflected template t'(x) = t(-x), so its transform
    is ``F(u) conj(T(u))``. The transform route is periodic; padding both arrays with zeros to
    (H+h-1, W+w-1) before transforming makes it aperiodic, as the book notes (here to the next
    fast FFT length above that, with real transforms: the same up to rounding). The direct
    route costs O(n^2 m^2) for an n x n image and m x m template; the FFT route O(n^2 log n).

    Examples
    --------
    The image and template of Fig. 3.4: the peak (9) is the false alarm at offset (2, 2).

    >>> f = [[1, 1, 0, 0, 0], [1, 1, 1, 0, 0], [1, 0, 1, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 8]]
    >>> correlate_map(f, np.ones((3, 3)))
    array([[7., 4., 2.],
           [5., 3., 2.],
           [2., 1., 9.]])
    """
    f, t = _pair_args(f, t, mode)
    v.choice(method, "method", ("direct", "fft"))
    h, w = t.shape
    if mode == "periodic":
        if method == "fft":
            return _periodic_fft(f, t)
        wrapped = np.pad(f, ((0, h - 1), (0, w - 1)), mode="wrap")
        return _shift_multiply_add(wrapped, t, f.shape)
    if mode == "full":
        f = np.pad(f, ((h - 1, h - 1), (w - 1, w - 1)))
    out_shape = (f.shape[0] - h + 1, f.shape[1] - w + 1)
    if method == "direct":
        return _shift_multiply_add(f, t, out_shape)
    # Aperiodic through the FFT: pad to at least (H + h - 1, W + w - 1) so nothing wraps onto
    # the result; a fast FFT length (small prime factors) at or above that does as well.
    size = [sfft.next_fast_len(n + m - 1, real=True) for n, m in zip(f.shape, t.shape)]
    return _periodic_fft(f, t, size)[:out_shape[0], :out_shape[1]]


def _box_sum(f, h, w):
    """Sums of `f` over every h x w window (valid positions), from an integral image."""
    s = np.zeros((f.shape[0] + 1, f.shape[1] + 1))
    s[1:, 1:] = f.cumsum(0).cumsum(1)
    return s[h:, w:] - s[:-h, w:] - s[h:, :-w] + s[:-h, :-w]


def ssd_map(f, t, mode: str = "valid"):
    """The squared distance d^2(y) = sum_x [f(x) - t(x - y)]^2 for every template offset y.

    Ballard & Brown §3.2.1, Eqs. 3.1-3.2, Fig. 3.4.

    Parameters
    ----------
    f : (H, W) array_like
    t : (h, w) array_like
    mode : {'valid', 'full', 'periodic'}
        As in :func:`correlate_map` (``'full'`` pads the image with zeros).

    Returns
    -------
    ndarray
        d^2 >= 0, zero where the template matches exactly; same shape as the correlation map.

    Notes
    -----
    Computed through the expansion of Eq. 3.2: ``d^2 = sum f^2 - 2 R_ft + sum t^2``, the first
    term a window sum of f^2 (an integral image), the second :func:`correlate_map`. Unlike R_ft,
    d^2 is not fooled by a bright spot: the spot raises ``sum f^2`` as much as it raises R_ft.
    The book writes the template's extent as sum over x = -M..M, y = -N..N, reusing y as both
    offset and coordinate; it means a (2M+1) x (2N+1) template.

    Examples
    --------
    >>> f = [[1, 1, 0, 0, 0], [1, 1, 1, 0, 0], [1, 0, 1, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 8]]
    >>> ssd_map(f, np.ones((3, 3)))
    array([[ 2.,  5.,  7.],
           [ 4.,  6.,  7.],
           [ 7.,  8., 56.]])
    """
    f, t = _pair_args(f, t, mode)
    h, w = t.shape
    r = correlate_map(f, t, mode=mode)
    if mode == "periodic":
        f2 = np.pad(f ** 2, ((0, h - 1), (0, w - 1)), mode="wrap")
    elif mode == "full":
        f2 = np.pad(f ** 2, ((h - 1, h - 1), (w - 1, w - 1)))
    else:
        f2 = f ** 2
    d2 = _box_sum(f2, h, w) - 2.0 * r + np.sum(t ** 2)
    return np.maximum(d2, 0.0)  # rounding can leave -1e-13 where the match is exact


def ncc_map(f, t, eps: float = 1e-12, method: str = "direct", centred: bool = True):
    """Normalised correlation N(y) of the template with every image patch (valid offsets).

    Ballard & Brown §3.2.1, Eqs. 3.4-3.6, Figs. 3.3 and 3.4.

    Parameters
    ----------
    f : (H, W) array_like
        Image.
    t : (h, w) array_like
        Template (it must not be constant: its sigma would be 0).
    eps : float
        Where ``sigma(q1) sigma(q2) < eps`` (a flat patch) the result is 0.
    method : {'direct', 'fft'}
        How the correlation in the numerator is computed (see :func:`correlate_map`).
    centred : bool
        False: the uncentred form ``E(q1 q2) / sqrt(E(q1^2) E(q2^2))`` (a cosine similarity, in
        [0, 1] for non-negative data; the template function g of §4.5.3, Fig. 4.17, as
        printed), which a bright patch can fool; `eps` then applies to the root-mean-squares.

    Returns
    -------
    (H-h+1, W-w+1) ndarray
        N = [E(q1 q2) - E(q1) E(q2)] / (sigma(q1) sigma(q2)) in [-1, 1], with q2 the template,
        q1 the image patch under it, E the mean over the patch and sigma the population
        standard deviation.

    Notes
    -----
    Steps: window means of f and f^2 from an integral image give E(q1) and sigma(q1); the
    numerator is the correlation of f with the zero-mean template divided by the number of
    pixels (subtracting E(q2) from the template removes the E(q1) E(q2) term). Dividing by the
    patch's own sigma makes N invariant to gain and offset of the image, which removes the
    bright-spot false alarm of Fig. 3.4. Only valid offsets are computed: a zero-padded patch
    has a meaningless sigma. The result equals ``skimage.feature.match_template`` wherever both
    sigmas are positive.

    Examples
    --------
    The true patch of Fig. 3.4 as a (textured) template: the peak 1.0 is at the right place.

    >>> f = [[1, 1, 0, 0, 0], [1, 1, 1, 0, 0], [1, 0, 1, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 8]]
    >>> n = ncc_map(f, [[1, 1, 0], [1, 1, 1], [1, 0, 1]])
    >>> argbest(n), round(float(n[2, 2]), 4)
    ((0, 0), 0.2143)
    """
    f, t = _pair_args(f, t, "valid")
    eps = v.positive(eps, "eps", strict=False)
    v.boolean(centred, "centred")
    h, w = t.shape
    npix = h * w
    if centred:
        f = f - f.mean()  # N is offset-invariant; centring keeps the window sums well conditioned
        tz = t - t.mean()
        mean_f = _box_sum(f, h, w) / npix
        # the integral image's round-off grows with the whole image's sum, not the window's
        var_f = _variance(_box_sum(f ** 2, h, w) / npix, mean_f, floor=np.sum(f ** 2) / npix)
    else:
        tz = t
        var_f = np.maximum(_box_sum(f ** 2, h, w) / npix, 0.0)
    sigma_t = np.sqrt(np.mean(tz ** 2))
    numerator = correlate_map(f, tz, method=method) / npix
    denom = np.sqrt(var_f) * sigma_t
    out = np.zeros_like(numerator)
    ok = denom > eps
    out[ok] = numerator[ok] / denom[ok]
    return np.clip(out, -1.0, 1.0)


def local_mean_std(f, window: int):
    """Mean and (population) standard deviation of f in the window around every pixel.

    Ballard & Brown §3.2.1 (the E(q1) and sigma(q1) of Eq. 3.5, for a window centred on each
    pixel; texture as local contrast in §1.1).

    Parameters
    ----------
    f : (H, W) array_like
    window : int
        Odd side of the square window; the image is reflected at its borders (scipy's
        ``uniform_filter``), so the maps have f's shape. (:func:`ncc_map` uses the same
        statistics at valid offsets only, from an integral image.)

    Returns
    -------
    mean, std : (H, W) ndarrays

    Notes
    -----
    ``std = sqrt(E[g^2] - E[g]^2)`` with the window means of scipy's ``uniform_filter``, where
    ``g = f - mean(f)``: without the centring, an image of values near 1e8 would lose every
    digit of its variance in the subtraction. A window whose variance is within the round-off
    of the subtraction (64 ulps of ``E[g^2] + max g^2``) is flat: its std is 0, not ~1e-6.

    Examples
    --------
    >>> mean, std = local_mean_std(np.tile([0.0, 2.0], (5, 3)), 3)     # columns 0, 2, 0, 2, ...
    >>> round(float(mean[2, 2]), 6), round(float(std[2, 2]), 6)        # window: 2, 0, 2
    (1.333333, 0.942809)
    """
    f = v.as_image(f, "f")
    window = v.odd(window, "window")
    centre = float(np.mean(f))         # the std is offset-invariant; centring keeps E[g^2] -
    g = f - centre                     # E[g]^2 from cancelling digits on a large offset
    mean = ndi.uniform_filter(g, window)
    sq = ndi.uniform_filter(g * g, window)
    # uniform_filter's running sums carry round-off from the whole line: floor at max g^2
    return mean + centre, np.sqrt(_variance(sq, mean, floor=float(np.max(g * g))))


def _variance(mean_sq, mean, floor=0.0):
    """``E[g^2] - E[g]^2``, with what lies within its round-off (a few ulps of ``E[g^2]``, or
    of `floor` where the sums came from a larger total) set to 0: a flat window has variance
    0, not the square root of a rounding error."""
    var = mean_sq - mean * mean
    return np.where(var > 64 * np.finfo(np.float64).eps * (mean_sq + floor), var, 0.0)


def argbest(score, kind: str = "max"):
    """The ``(row, col)`` of the best entry of a match map (first one on ties).

    Ballard & Brown §3.2.1: "the point of maximal match can be selected as the location".

    Parameters
    ----------
    score : (M, N) array_like
    kind : {'max', 'min'}
        ``'max'`` for correlation and NCC, ``'min'`` for SSD.

    Examples
    --------
    >>> argbest([[3, 1], [0, 2]], kind="min")
    (1, 0)
    """
    score = v.as_float_array(score, "score", ndim=2)
    v.choice(kind, "kind", ("max", "min"))
    k = int(np.argmax(score) if kind == "max" else np.argmin(score))
    r, c = np.unravel_index(k, score.shape)
    return int(r), int(c)


def best_matches(score, n: int = 5, min_distance: int = 10, kind: str = "max"):
    """The `n` best local optima of a match map, at least `min_distance` apart (Chebyshev).

    Ballard & Brown §3.2.1 (several instances of the template, Fig. 3.3).

    Returns
    -------
    (k, 2) int ndarray
        ``(row, col)`` offsets, best first (k <= n).

    Examples
    --------
    >>> m = np.zeros((20, 20)); m[3, 4], m[4, 4], m[15, 12] = 5, 4, 3
    >>> best_matches(m, n=2, min_distance=3).tolist()
    [[3, 4], [15, 12]]
    """
    score = v.as_float_array(score, "score", ndim=2)
    n = v.integer(n, "n", min=1)
    d = v.integer(min_distance, "min_distance", min=0)
    v.choice(kind, "kind", ("max", "min"))
    s = score if kind == "max" else -score
    peak = s >= ndi.maximum_filter(s, size=2 * d + 1, mode="nearest")
    rows, cols = np.nonzero(peak)
    order = np.lexsort((cols, rows, -s[rows, cols]))
    taken = []
    for k in order:
        p = (int(rows[k]), int(cols[k]))
        if all(max(abs(p[0] - q[0]), abs(p[1] - q[1])) > d for q in taken):
            taken.append(p)
        if len(taken) == n:
            break
    return np.array(taken, dtype=int).reshape(-1, 2)


def expected_ncc(sigma_f, sigma_n, reference_noisy: bool = True) -> float:
    """The peak normalised correlation expected at the true match, under additive noise.

    Ballard & Brown §3.2.1, Eqs. 3.7-3.8.

    Parameters
    ----------
    sigma_f : float
        Standard deviation of the signal (the noise-free patch), > 0.
    sigma_n : float
        Standard deviation of the uncorrelated noise, >= 0.
    reference_noisy : bool
        True: both images carry independent noise of the same sigma (Eq. 3.7,
        ``1 - sigma_n^2 / sigma^2(f+n) = sigma_f^2 / (sigma_f^2 + sigma_n^2)``);
        False: a noise-free reference against a noisy image (Eq. 3.8,
        ``sigma(f) / sigma(f+n)``).

    Notes
    -----
    A measured peak near this value is "significant" in the book's sense; a much lower one
    means the match is wrong or the systematic errors (rotation, scale) dominate.

    Examples
    --------
    >>> expected_ncc(1.0, 1.0), round(expected_ncc(1.0, 1.0, reference_noisy=False), 4)
    (0.5, 0.7071)
    """
    sigma_f = v.positive(sigma_f, "sigma_f")
    sigma_n = v.positive(sigma_n, "sigma_n", strict=False)
    v.boolean(reference_noisy, "reference_noisy")
    total = sigma_f ** 2 + sigma_n ** 2
    return float(sigma_f ** 2 / total if reference_noisy else sigma_f / np.sqrt(total))


# The interest operator lives in its own module; these names stay importable from here.

"""Texture resolution: the repeat lattice of a texture from its displacement dissimilarity.

A texture that repeats has a dissimilarity (inertia, or one minus correlation) between the
image and its shifted copy that falls to near zero at the repeat vectors; the two shortest
independent ones, reduced, span the texture's lattice.

Ballard & Brown §6.2 (texture resolution).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .cooccurrence import quantize

__all__ = ["displacement_dissimilarity", "correlation_length", "resolution_lattice",
           "reduce_lattice"]


def _correlate_fft(a, b, shape):
    """``c[d] = sum_x a(x) b(x + d)`` for all d, by zero-padded FFTs (no wrap-around)."""
    Fa = np.fft.rfft2(a, shape)
    Fb = np.fft.rfft2(b, shape)
    return np.fft.irfft2(np.conj(Fa) * Fb, shape)


def displacement_dissimilarity(f, max_shift: int = 32, method: str = "inertia",
                               levels: int = 16):
    """Dissimilarity of a texture with itself shifted by every ``(d_row, d_col)``.

    Ballard & Brown §6.2, Fig. 6.4 (Connors' search for repeating peaks).

    Parameters
    ----------
    f : (H, W) array_like
    max_shift : int
        Largest |d_row| and |d_col|.
    method : {'inertia', 'autocorr'}
        ``'inertia'``: the SGLD inertia (Eq. 6.11) at offset d of the image quantised to
        `levels` equal-population levels, i.e. the mean of ``(q(x) - q(x + d))^2`` over the
        pairs. ``'autocorr'``: ``1 - rho(d)``, rho the normalised autocorrelation of the
        mean-removed image (Wiener-Khinchin).
    levels : int
        Grey levels for ``'inertia'``.

    Returns
    -------
    D : (2 max_shift + 1, 2 max_shift + 1) ndarray
        ``D[max_shift + dr, max_shift + dc]``; small where the texture repeats.

    Notes
    -----
    Every displacement at once, by FFT correlations of zero-padded images (so pairs never wrap
    around the border), each sum divided by its own number of pairs. For the inertia,
    ``sum (a - b)^2 = sum a^2 + sum b^2 - 2 sum a b`` over the overlap.

    Examples
    --------
    >>> f = np.tile([[0.0, 1.0, 1.0]], (12, 4))            # period 3 along the columns
    >>> D = displacement_dissimilarity(f, max_shift=4, method="inertia", levels=2)
    >>> float(D[4, 4 + 3]), bool(D[4, 4 + 1] > 0)
    (0.0, True)
    """
    f = v.as_image(f, "f", min_shape=(4, 4))
    v.choice(method, "method", ("inertia", "autocorr"))
    max_shift = v.integer(max_shift, "max_shift", min=1, max=min(f.shape) - 2)
    levels = v.integer(levels, "levels", min=2)
    H, W = f.shape
    shape = (2 * H, 2 * W)
    ones = np.ones_like(f)
    n = np.rint(_correlate_fft(ones, ones, shape))
    if method == "inertia":
        q = quantize(f, levels, method="equalize").astype(float)
        s_ab = _correlate_fft(q, q, shape)
        s_aa = _correlate_fft(q ** 2, ones, shape)
        s_bb = _correlate_fft(ones, q ** 2, shape)
        D = (s_aa + s_bb - 2 * s_ab) / np.maximum(n, 1)
    else:
        g = f - f.mean()
        var = np.mean(g ** 2)
        rho = _correlate_fft(g, g, shape) / np.maximum(n, 1) / (var if var > 0 else 1.0)
        D = 1.0 - rho
    shifts = np.arange(-max_shift, max_shift + 1)
    return np.maximum(D[np.ix_(shifts % shape[0], shifts % shape[1])], 0.0)


def correlation_length(f, max_shift: int = 32, level: float = 0.5) -> float:
    """The shift at which the texture stops resembling itself: a size of its elements.

    The radial average of the normalised autocorrelation rho(d) (from
    :func:`displacement_dissimilarity`) first falls below `level` at this distance, linearly
    interpolated. A rough "pixels per texel" in the sense of §6.1: near 1 for a texture whose
    elements are about a pixel (the book's "paper"), large for coarse textures.

    Ballard & Brown §6.1-§6.2, Figs. 6.1, 6.4.

    Examples
    --------
    >>> from scipy import ndimage
    >>> noise = np.random.default_rng(0).normal(size=(128, 128))
    >>> fine = correlation_length(noise, 8)
    >>> coarse = correlation_length(ndimage.gaussian_filter(noise, 4), 16)
    >>> bool(fine < 1.0 < 4.0 < coarse)
    True
    """
    level = v.in_range(level, "level", 0, 1, lo_open=True, hi_open=True)
    rho = 1 - displacement_dissimilarity(f, max_shift, "autocorr")
    m = rho.shape[0] // 2
    r = np.hypot(*np.mgrid[-m:m + 1, -m:m + 1])
    k = np.rint(r).astype(int)
    profile = np.bincount(k.ravel(), rho.ravel()) / np.bincount(k.ravel())
    profile = profile[:m + 1]
    below = np.nonzero(profile < level)[0]
    if len(below) == 0:
        return float(m)
    j = below[0]
    return float(j - 1 + (profile[j - 1] - level) / (profile[j - 1] - profile[j]))


def reduce_lattice(t1, t2):
    """Lagrange-Gauss reduction: the shortest basis of the lattice spanned by `t1`, `t2`.

    Each vector is returned in the half plane ``d_col > 0`` or ``(d_col == 0 and d_row > 0)``,
    shortest first. Ballard & Brown §6.2, Fig. 6.4.

    Examples
    --------
    >>> [b.tolist() for b in reduce_lattice([10, 17], [0, 12])]
    [[10.0, 5.0], [0.0, 12.0]]
    """
    a = v.as_float_array(t1, "t1", shape=(2,)).copy()
    b = v.as_float_array(t2, "t2", shape=(2,)).copy()
    if abs(a[0] * b[1] - a[1] * b[0]) < 1e-12:
        raise ValueError(f"`t1` and `t2` must be independent, got {a.tolist()} and {b.tolist()}")
    while True:
        if b @ b < a @ a:
            a, b = b, a
        m = np.round((a @ b) / (a @ a))
        if m == 0:
            break
        b = b - m * a
    canon = lambda t: t if (t[1] > 0 or (t[1] == 0 and t[0] > 0)) else -t  # noqa: E731
    return canon(a), canon(b)


def resolution_lattice(f, max_shift: int = 32, method: str = "inertia", levels: int = 16):
    """The periodicity lattice of a texture: two shortest independent repeat vectors.

    Ballard & Brown §6.2, Fig. 6.4 ("examines the image for repeating peaks", [Connors 1979]).

    Parameters
    ----------
    f : (H, W) array_like
    max_shift, method, levels
        As in :func:`displacement_dissimilarity`.

    Returns
    -------
    t1, t2 : (2,) float ndarray
        Reduced basis in ``(d_row, d_col)`` pixels, shortest first.
    cell_area : float
        ``|det [t1 t2]|``, pixels per texel: the texture's "resolution".

    Notes
    -----
    The book gives only the idea; the procedure is ours: (1) dissimilarity D for every
    displacement; (2) the strict local minima of D (similarity peaks) deeper than
    ``median(D) - 2 MAD(D)`` and than 0.8 median(D) (noise has shallow chance minima); (3) t1 = the shortest, t2 = the shortest not parallel to it
    (angle > 15 degrees); (4) Lagrange-Gauss reduction (:func:`reduce_lattice`).
    Raises ValueError if fewer than two independent peaks are found (no periodicity within
    `max_shift`).

    Examples
    --------
    >>> rows, cols = np.mgrid[0:96, 0:96]
    >>> f = np.cos(2 * np.pi * cols / 8) + np.cos(2 * np.pi * rows / 6)
    >>> t1, t2, area = resolution_lattice(f, max_shift=12, method="autocorr")
    >>> t1.tolist(), t2.tolist(), area
    ([6.0, 0.0], [0.0, 8.0], 48.0)
    """
    D = displacement_dissimilarity(f, max_shift, method, levels)
    m = D.shape[0] // 2
    # Step 2: strict local minima, deep enough.
    footprint = np.ones((3, 3), bool)
    footprint[1, 1] = False
    neighbour_min = ndi.minimum_filter(D, footprint=footprint, mode="constant", cval=np.inf)
    med = np.median(D)
    mad = np.median(np.abs(D - med))
    peaks = (D < neighbour_min) & (D < min(med - 2 * mad, 0.8 * med))
    peaks[m, m] = False
    rr, cc = np.nonzero(peaks)
    cand = np.column_stack([rr - m, cc - m]).astype(float)
    cand = cand[(cand[:, 1] > 0) | ((cand[:, 1] == 0) & (cand[:, 0] > 0))]
    if len(cand) < 2:
        raise ValueError("no two independent repeating peaks within `max_shift`; the texture "
                         "is not periodic at this scale (try a larger `max_shift`)")
    # Step 3: the shortest, then the shortest not parallel to it.
    cand = cand[np.lexsort((cand[:, 0], cand[:, 1], np.hypot(cand[:, 0], cand[:, 1])))]
    t1 = cand[0]
    sines = np.abs(cand[:, 0] * t1[1] - cand[:, 1] * t1[0]) / \
        (np.hypot(*t1) * np.hypot(cand[:, 0], cand[:, 1]))
    others = cand[sines > np.sin(np.radians(15))]
    if len(others) == 0:
        raise ValueError("all repeating peaks are collinear: the texture repeats in one "
                         "direction only within `max_shift`")
    # Step 4: reduce.
    t1, t2 = reduce_lattice(t1, others[0])
    return t1, t2, float(abs(t1[0] * t2[1] - t1[1] * t2[0]))

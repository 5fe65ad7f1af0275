"""Fourier texture features: the power spectrum and its ring and sector bins (§6.4.1).

A periodic or directional texture puts its power at the frequencies of its repetitions.
Summing the power spectrum over rings measures coarseness (big texels put their power at small
radii) and summing over sectors measures directionality (lines running at angle theta put their
power around theta + pi/2). Ballard & Brown §6.4.1, Eqs. 6.5-6.6, Fig. 6.18.

Frequency frame (used by every function here): the spectrum is ``fftshift``-ed, so DC sits at
``(H//2, W//2)``; ``U = col - W//2`` and ``V = H//2 - row`` are integer frequencies in cycles per
image, with V positive *up*, so that angles ``atan2(V, U)`` run counter-clockwise on screen, like
the book's y-up drawings.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["power_spectrum", "frequency_grid", "default_radii", "default_sectors",
           "fourier_bin_masks", "fourier_ring_features", "fourier_sector_features"]


def frequency_grid(shape):
    """Integer frequencies ``(U, V)`` of an fftshift-ed spectrum of `shape` (V positive up).

    Examples
    --------
    >>> U, V = frequency_grid((4, 4))
    >>> int(U[2, 2]), int(V[2, 2]), int(U[0, 3]), int(V[0, 3])
    (0, 0, 1, 2)
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    V, U = np.meshgrid(rows // 2 - np.arange(rows), np.arange(cols) - cols // 2, indexing="ij")
    return U, V


def power_spectrum(f, window=None, remove_mean: bool = True):
    """The centred power spectrum ``P = |F|^2`` of an image, with its frequency grid.

    Ballard & Brown §6.4.1 ("the Fourier power spectrum is given by |F|^2"), Fig. 6.18.

    Parameters
    ----------
    f : (H, W) array_like
        Grey-level image (not rescaled).
    window : {None, 'hann'}
        ``'hann'`` multiplies by a separable Hann window first, which suppresses the bright
        cross on the U and V axes that the image border's discontinuity would otherwise add.
    remove_mean : bool
        Subtract the mean grey level first (puts no power at DC).

    Returns
    -------
    P : (H, W) ndarray
        ``|fftshift(fft2(f))|^2`` (numpy's unnormalised FFT, so Parseval reads
        ``P.sum() == H * W * (f**2).sum()`` without window or mean removal).
    U, V : (H, W) int ndarray
        Frequencies in cycles per image: ``U = col - W//2``, ``V = H//2 - row`` (up).

    Notes
    -----
    The book writes the power spectrum over ``0 <= u, v < n - 1`` of the unshifted DFT; here
    the DFT is shifted so that ``u^2 + v^2`` really is the squared frequency radius (see
    :func:`fourier_ring_features`).

    Examples
    --------
    >>> y, x = -np.mgrid[0:32, 0:32][0], np.mgrid[0:32, 0:32][1]
    >>> P, U, V = power_spectrum(np.cos(2 * np.pi * (4 * x + 2 * y) / 32))
    >>> r, c = np.unravel_index(np.argmax(P * (V > 0)), P.shape)
    >>> int(U[r, c]), int(V[r, c])
    (4, 2)
    """
    f = v.as_image(f, "f", min_shape=(2, 2))
    v.choice(window, "window", (None, "hann"))
    v.boolean(remove_mean, "remove_mean")
    g = f - f.mean() if remove_mean else f.copy()
    if window == "hann":
        g = g * np.outer(np.hanning(g.shape[0]), np.hanning(g.shape[1]))
    F = np.fft.fftshift(np.fft.fft2(g))
    P = F.real ** 2 + F.imag ** 2
    U, V = frequency_grid(f.shape)
    return P, U, V


def default_radii(shape):
    """Ring edges ``1, 1 + n/16, ...`` up to ``n/2``, plus a corner ring reaching ``sqrt(2) n/2``.

    ``n = min(shape)``; the last ring makes the rings cover every non-DC frequency.

    Examples
    --------
    >>> default_radii((64, 64)).round(2).tolist()[:3], float(default_radii((64, 64))[-1]) > 45
    ([1.0, 5.0, 9.0], True)
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=2))
    n = min(rows, cols)
    step = max(n // 16, 1)
    radii = np.arange(1, n // 2 + 1, step, dtype=float)
    corner = np.hypot(rows // 2 + 1, cols // 2 + 1)
    return np.append(radii, corner)


def default_sectors(n: int = 8):
    """Sector edges: `n` equal sectors covering [0, pi] (angles are folded mod pi)."""
    n = v.integer(n, "n", min=1)
    return np.linspace(0.0, np.pi, n + 1)


def _check_edges(edges, name, lo, hi):
    e = v.as_float_array(edges, name, ndim=1)
    if e.size < 2:
        raise ValueError(f"`{name}` must hold at least 2 bin edges, got {e.size}")
    if np.any(np.diff(e) <= 0):
        raise ValueError(f"`{name}` must be strictly increasing, got {e.tolist()}")
    if e[0] < lo or (hi is not None and e[-1] > hi + 1e-12):
        raise ValueError(f"`{name}` must lie in [{lo:g}, {'inf' if hi is None else f'{hi:g}'}],"
                         f" got {e[0]:g} .. {e[-1]:g}")
    return e


def fourier_bin_masks(shape, radii=None, edges=None, r_min: float = 1.0, r_max=None):
    """Boolean masks of the ring and sector bins of Fig. 6.18 over an fftshift-ed spectrum.

    Ballard & Brown §6.4.1, Fig. 6.18, Eqs. 6.5-6.6.

    Parameters
    ----------
    shape : (H, W)
        Spectrum shape.
    radii : (R + 1,) array_like, optional
        Ring edges; ring k is ``radii[k] <= sqrt(U^2 + V^2) < radii[k+1]``.
        Default :func:`default_radii`.
    edges : (S + 1,) array_like, optional
        Sector edges in [0, pi]; sector k is ``edges[k] <= atan2(V, U) mod pi < edges[k+1]``.
        Default :func:`default_sectors` (8 sectors of pi/8).
    r_min, r_max : float
        Radial range of the sectors (``r_min = 1`` leaves DC out).

    Returns
    -------
    rings, sectors : list of (H, W) bool ndarray

    Notes
    -----
    Departures from the printed limits (§6.4.1): the book writes ``0 <= u, v < n - 1`` for the
    rings and ``0 < u, v <= n - 1`` for the sectors. On an unshifted DFT u^2 + v^2 is not the
    frequency radius, and the sector limits would confine theta to [0, pi/2], so a texture and its
    mirror image could not be told apart. Here both use centred frequencies, sectors are folded
    modulo pi (``P(u, v) = P(-u, -v)`` for a real image) and use ``atan2``, and the last default
    ring reaches the corners so that the rings partition the plane.

    Examples
    --------
    >>> rings, sectors = fourier_bin_masks((16, 16), radii=[1, 4, 12], edges=[0, np.pi / 2, np.pi])
    >>> sum(int(m.sum()) for m in rings), sum(int(m.sum()) for m in sectors)  # all but DC
    (255, 255)
    """
    U, V = frequency_grid(shape)
    radii = default_radii(U.shape) if radii is None else _check_edges(radii, "radii", 0, None)
    edges = default_sectors() if edges is None else _check_edges(edges, "edges", 0, np.pi)
    r_min = v.positive(r_min, "r_min", strict=False)
    r_max = np.inf if r_max is None else v.positive(r_max, "r_max")
    if r_max <= r_min:
        raise ValueError(f"`r_max` must exceed `r_min` ({r_min:g}), got {r_max:g}")
    r = np.hypot(U, V)
    theta = np.mod(np.arctan2(V, U), np.pi)
    rings = [(r >= lo) & (r < hi) for lo, hi in zip(radii[:-1], radii[1:])]
    band = (r >= r_min) & (r < r_max)
    sectors = [band & (theta >= lo) & (theta < hi) for lo, hi in zip(edges[:-1], edges[1:])]
    return rings, sectors


def _binned(P, masks, normalize, total):
    out = np.array([P[m].sum() for m in masks])
    if normalize:
        out = out / total if total > 0 else np.zeros_like(out)
    return out


def fourier_ring_features(f, radii=None, window=None, remove_mean: bool = True,
                          normalize: bool = False):
    """Ring (radial) features: the power in each frequency ring (Eq. 6.5).

    ``v_{r1 r2} = sum of |F(u, v)|^2 over r1^2 <= u^2 + v^2 < r2^2``.
    Ballard & Brown §6.4.1, Eq. 6.5, Fig. 6.18.

    Parameters
    ----------
    f : (H, W) array_like
    radii : array_like, optional
        Ring edges in cycles per image (default :func:`default_radii`, which leaves DC out).
    window, remove_mean
        As in :func:`power_spectrum`.
    normalize : bool
        Divide by the total power (excluding DC), which makes the features contrast invariant.

    Returns
    -------
    (R,) ndarray

    Notes
    -----
    Steps: power spectrum (centred), radius of every bin, sum per ring. Corrections of the
    printed Eq. 6.5 are listed in :func:`fourier_bin_masks`. The book's "a coarse, grainy
    texture will have relatively higher values for larger radii" is loose: precisely, *larger*
    texels concentrate power at *smaller* radii, fine-grained ones at larger radii.

    Examples
    --------
    >>> y, x = -np.mgrid[0:64, 0:64][0], np.mgrid[0:64, 0:64][1]
    >>> feats = fourier_ring_features(np.cos(2 * np.pi * 10 * x / 64), radii=[1, 8, 12, 46])
    >>> (feats / feats.sum()).round(6).tolist()
    [0.0, 1.0, 0.0]
    """
    P, U, V = power_spectrum(f, window=window, remove_mean=remove_mean)
    radii = default_radii(P.shape) if radii is None else _check_edges(radii, "radii", 0, None)
    v.boolean(normalize, "normalize")
    # the rings of fourier_bin_masks, radii[k] <= r < radii[k + 1], all counted at once
    ring = np.searchsorted(radii, np.hypot(U, V), side="right") - 1
    inside = (ring >= 0) & (ring < len(radii) - 1)
    out = np.bincount(ring[inside], weights=P[inside], minlength=len(radii) - 1)
    total = P.sum() - P[U.shape[0] // 2, U.shape[1] // 2]
    if normalize:
        out = out / total if total > 0 else np.zeros_like(out)
    return out


def fourier_sector_features(f, edges=None, r_min: float = 1.0, r_max=None, window="hann",
                            remove_mean: bool = True, normalize: bool = False):
    """Sector (angular) features: the power in each wedge of directions (Eq. 6.6).

    ``v_{t1 t2} = sum of |F(u, v)|^2 over t1 <= atan2(v, u) mod pi < t2`` and
    ``r_min <= r < r_max``. Ballard & Brown §6.4.1, Eq. 6.6, Fig. 6.18.

    Parameters
    ----------
    f : (H, W) array_like
    edges : array_like, optional
        Sector edges in [0, pi] (default 8 sectors of pi/8).
    r_min, r_max : float
        Radial band (``r_min = 1`` leaves DC out).
    window : {'hann', None}
        Hann by default: without a window the border discontinuity leaks power onto the U and V
        axes, i.e. into the theta = 0 and pi/2 sectors.
    normalize : bool
        Divide by the power inside the band.

    Returns
    -------
    (S,) ndarray

    Notes
    -----
    Lines or edges running in direction theta put their power around theta + pi/2 (the wave
    vector is perpendicular to the lines). Corrections of the printed limits of Eq. 6.6 (folding
    mod pi, ``atan2``, V up) are in :func:`fourier_bin_masks`.

    Examples
    --------
    >>> y, x = -np.mgrid[0:64, 0:64][0], np.mgrid[0:64, 0:64][1]
    >>> horizontal_lines = np.cos(2 * np.pi * 8 * y / 64)   # wave vector straight up
    >>> int(np.argmax(fourier_sector_features(horizontal_lines, edges=np.linspace(0, np.pi, 5))))
    2
    """
    P, U, V = power_spectrum(f, window=window, remove_mean=remove_mean)
    _, sectors = fourier_bin_masks(P.shape, edges=edges, r_min=r_min, r_max=r_max)
    v.boolean(normalize, "normalize")
    return _binned(P, sectors, normalize, P[np.logical_or.reduce(sectors)].sum())

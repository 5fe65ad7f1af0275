"""The sampling theorem (§2.2.6): spectral replication, ideal reconstruction, aliasing.

Sampling f at spacing x0 multiplies it by a comb (2.40); its transform is then the sum of copies
of F shifted by multiples of the sampling frequency 1/x0 and scaled by 1/x0 (2.44). If F = 0 for
|u| >= 1/(2 x0) the copies do not overlap and an ideal low-pass filter recovers f; otherwise
high frequencies fold onto low ones (aliasing).

Frequencies are in cycles per unit length (cycles per sample when x0 = 1).

Ballard & Brown §2.2.6, Eqs. (2.40)-(2.46), Figs. 2.14 and 2.15.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["replicate_spectrum", "ideal_lowpass", "reconstructed_spectrum", "dtft",
           "sinc_interpolate", "fft_interpolate", "alias_frequency", "energy_above"]


def _spectrum_fn(F):
    if not callable(F):
        raise TypeError(f"`F` must be a function of u, got {v.describe(F)}")
    return F


def replicate_spectrum(F, u, x0: float, n_copies: int = 5) -> np.ndarray:
    """The spectrum of the sampled signal, F_s(u) = (1/x0) sum_n F(u - n/x0) (2.44).

    Parameters
    ----------
    F : callable
        The continuous spectrum F(u).
    u : array_like
        Where to evaluate.
    x0 : float
        Sampling interval.
    n_copies : int
        Copies n = -n_copies .. n_copies are summed.

    Ballard & Brown §2.2.6, Eqs. (2.42)-(2.44), Fig. 2.15.

    Examples
    --------
    >>> tri = lambda u: np.clip(1 - np.abs(u), 0, None)
    >>> replicate_spectrum(tri, [0.0, 1.0], 1.0, 2).tolist()
    [1.0, 1.0]
    """
    F = _spectrum_fn(F)
    u = v.as_float_array(u, "u", nonempty=False)
    x0 = v.positive(x0, "x0")
    n_copies = v.integer(n_copies, "n_copies", min=0)
    return sum(np.asarray(F(u - k / x0), dtype=float) for k in range(-n_copies, n_copies + 1)) / x0


def ideal_lowpass(u, x0: float, gain: float = 1.0) -> np.ndarray:
    """The ideal reconstruction filter G(u) of (2.45): `gain` for |u| < 1/(2 x0), else 0.

    Notes
    -----
    (2.46) as printed, f = F^-1[F_s G] with unit gain, is missing a factor x0: F_s G = F / x0 in
    the pass band. Use gain = x0 (or multiply the result by x0) to recover f.

    Ballard & Brown §2.2.6, Eqs. (2.45), (2.46).

    Examples
    --------
    >>> ideal_lowpass([0.0, 0.4, 0.6], 1.0).tolist()
    [1.0, 1.0, 0.0]
    """
    u = v.as_float_array(u, "u", nonempty=False)
    x0 = v.positive(x0, "x0")
    return np.where(np.abs(u) < 1 / (2 * x0), v.number(gain, "gain"), 0.0)


def reconstructed_spectrum(F, u, x0: float, n_copies: int = 5) -> np.ndarray:
    """What ideal reconstruction recovers: x0 F_s(u) G(u) (Fig. 2.15c; (2.46) with its x0).

    Equal to F(u) when F is band-limited below 1/(2 x0); different (aliased) otherwise.

    Ballard & Brown §2.2.6, Eq. (2.46), Fig. 2.15(c).

    Examples
    --------
    >>> tri = lambda u: np.clip(1 - np.abs(u) / 0.4, 0, None)
    >>> np.allclose(reconstructed_spectrum(tri, np.linspace(-1, 1, 9), 1.0), tri(np.linspace(-1, 1, 9)))
    True
    """
    x0 = v.positive(x0, "x0")
    return x0 * replicate_spectrum(F, u, x0, n_copies) * ideal_lowpass(u, x0)


def dtft(samples, x0: float, u, n0: int = 0) -> np.ndarray:
    """Transform of a comb-sampled signal: sum_n f_n exp(-j 2 pi u (n0 + n) x0).

    This is the continuous transform of sum_n f_n delta(x - (n0 + n) x0) (2.41), which by
    (2.44) equals (1/x0) sum_k F(u - k/x0) for f_n = f((n0 + n) x0).

    Ballard & Brown §2.2.6, Eqs. (2.41), (2.44).

    Examples
    --------
    >>> np.abs(dtft([1.0, 1.0], 1.0, [0.0, 0.5])).round(12).tolist()
    [2.0, 0.0]
    """
    f = v.as_float_array(samples, "samples", ndim=1, dtype_kind="buifc")
    x0 = v.positive(x0, "x0")
    u = v.as_float_array(u, "u", nonempty=False)
    n0 = v.integer(n0, "n0")
    x = (n0 + np.arange(f.size)) * x0
    out = np.zeros(u.shape, dtype=complex)
    for chunk in np.array_split(np.arange(f.size), max(1, f.size // 4096)):
        out += np.exp(-2j * np.pi * u[..., None] * x[chunk]) @ f[chunk]
    return out


def sinc_interpolate(samples, x0: float, x, offset: float = 0.0) -> np.ndarray:
    """Whittaker-Shannon reconstruction: f(x) = sum_n f_n sinc((x - x_n) / x0).

    The spatial form of multiplying F_s by x0 G (2.46, corrected): exact for a signal
    band-limited below 1/(2 x0) when all samples are used; a finite record leaves edge
    errors.

    Parameters
    ----------
    samples : (n,) array_like
        f_n at x_n = offset + n x0.
    x : array_like
        Where to evaluate.

    Ballard & Brown §2.2.6, Eqs. (2.45), (2.46).

    Examples
    --------
    >>> sinc_interpolate([0.0, 1.0, 0.0], 1.0, [1.0, 1.5]).round(6).tolist()
    [1.0, 0.63662]
    """
    f = v.as_float_array(samples, "samples", ndim=1)
    x0 = v.positive(x0, "x0")
    x = v.as_float_array(x, "x", nonempty=False)
    xn = v.number(offset, "offset") + np.arange(f.size) * x0
    return np.sinc((x[..., None] - xn) / x0) @ f


def fft_interpolate(samples, n_out: int) -> np.ndarray:
    """Exact interpolation of one period of a periodic band-limited signal, by zero padding.

    `samples` are n equally spaced samples over one period; the result has `n_out` samples
    over the same period. The DFT's Nyquist bin (even n) is split between +/- Nyquist, as in
    ``scipy.signal.resample``.

    Ballard & Brown §2.2.6 (the periodic image assumed in the sampling theorem).

    Examples
    --------
    >>> fft_interpolate([1.0, -1.0], 4).round(12).tolist()
    [1.0, 0.0, -1.0, 0.0]
    """
    f = v.as_float_array(samples, "samples", ndim=1)
    n_out = v.integer(n_out, "n_out", min=f.size)
    n = f.size
    F = np.fft.fft(f)
    G = np.zeros(n_out, dtype=complex)
    half = (n + 1) // 2
    G[:half] = F[:half]
    G[n_out - (n - half):] = F[half:]
    if n % 2 == 0 and n_out > n:
        G[n_out - n // 2] = F[n // 2] / 2
        G[n // 2] = F[n // 2] / 2
    return np.fft.ifft(G).real * n_out / n


def alias_frequency(u, us):
    """The frequency a sinusoid of frequency u appears at when sampled at rate us.

    u_a = |u - us round(u / us)|, in [0, us/2]. Below us/2 it is u itself.

    Ballard & Brown §2.2.6 (aliasing).

    Examples
    --------
    >>> alias_frequency([0.1, 0.6, 0.9, 1.0], 1.0).round(12).tolist()
    [0.1, 0.4, 0.1, 0.0]
    """
    u = v.as_float_array(u, "u")
    us = v.positive(us, "us")
    return np.abs(u - us * np.round(u / us))


def energy_above(img, cutoff: float) -> float:
    """Fraction of an image's (mean-removed) spectral energy above `cutoff` cycles/pixel.

    Measures how much would alias when sampling at 1/(2 cutoff) pixels: pre-blurring must
    lower it.

    Ballard & Brown §2.2.6 (blurring before sampling reduces aliasing).

    Examples
    --------
    >>> energy_above(np.ones((8, 8)), 0.25)
    0.0
    """
    img = v.as_image(img, "img")
    cutoff = v.in_range(cutoff, "cutoff", 0, 0.75)
    p = np.abs(np.fft.fft2(img - img.mean())) ** 2
    uu = np.fft.fftfreq(img.shape[1])[None, :]
    vv = np.fft.fftfreq(img.shape[0])[:, None]
    total = p.sum()
    if total == 0:
        return 0.0
    return float(p[(np.abs(uu) > cutoff) | (np.abs(vv) > cutoff)].sum() / total)

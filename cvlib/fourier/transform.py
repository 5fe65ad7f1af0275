"""The Fourier transform (§2.2.4): continuous transforms from samples, the shift and convolution
theorems. Tables 2.1 and 2.2 are checked in :mod:`cvlib.fourier.tables`.

Conventions (the book's (2.20)-(2.21)): F(u) = integral of f(x) exp(-j 2 pi u x) dx, inverse with
exp(+j 2 pi u x); u is in cycles per unit length. A function sampled at ``x_n = (n - N//2) dx``
(the origin at index ``N//2``) has the continuous transform approximated by
``dx * fftshift(fft(ifftshift(f)))`` at ``u_k = (k - N//2) / (N dx)``. Without the centring the
phase alternates in sign. In 2-D, axis 0 (rows) is y with frequency v and axis 1 (columns) is x
with frequency u.

Ballard & Brown §2.2.4, Eqs. (2.20)-(2.31).
"""
from __future__ import annotations

import numpy as np
from scipy import fft as sfft

from .. import _validate as v

__all__ = ["grid", "cft", "icft", "cft2", "shift", "convolve", "correlate"]


def grid(n: int, dx: float = 1.0) -> np.ndarray:
    """Sample positions ``(k - n//2) * dx``, k = 0..n-1: the origin sits at index n//2.

    Ballard & Brown §2.2.4.

    Examples
    --------
    >>> grid(4, 0.5).tolist()
    [-1.0, -0.5, 0.0, 0.5]
    """
    n = v.integer(n, "n", min=1)
    return (np.arange(n) - n // 2) * v.positive(dx, "dx")


def cft(f, dx: float = 1.0):
    """Continuous Fourier transform (2.20) of a function sampled on :func:`grid`.

    Parameters
    ----------
    f : (N,) array_like
        Samples f(x_n), x_n = (n - N//2) dx (real or complex).
    dx : float
        Sample spacing.

    Returns
    -------
    u : (N,) ndarray
        Frequencies (k - N//2) / (N dx), cycles per unit length.
    F : (N,) complex ndarray
        dx * DFT, centred: approximates F(u_k).

    Notes
    -----
    Exact for functions that are band-limited and negligible outside the window; for a
    Gaussian the error is ~1e-12. Use midpoint values at jumps (``signals.rect``).

    Ballard & Brown §2.2.4, Eq. (2.20).

    Examples
    --------
    >>> u, F = cft(np.exp(-np.pi * grid(256, 0.05) ** 2), 0.05)
    >>> bool(np.allclose(F, np.exp(-np.pi * u ** 2), atol=1e-12))
    True
    """
    f = v.as_float_array(f, "f", ndim=1, dtype_kind="buifc")
    dx = v.positive(dx, "dx")
    n = f.size
    F = dx * np.fft.fftshift(np.fft.fft(np.fft.ifftshift(f)))
    return (np.arange(n) - n // 2) / (n * dx), F


def icft(F, du: float = 1.0):
    """Inverse continuous transform (2.21) of a spectrum sampled at u_k = (k - N//2) du.

    Returns
    -------
    x : (N,) ndarray
        Positions (n - N//2) / (N du).
    f : (N,) complex ndarray

    Ballard & Brown §2.2.4, Eq. (2.21).

    Examples
    --------
    >>> u, F = cft(np.exp(-grid(64, 0.25) ** 2), 0.25)
    >>> x, f = icft(F, u[1] - u[0])
    >>> bool(np.allclose(f.real, np.exp(-x ** 2)))
    True
    """
    F = v.as_float_array(F, "F", ndim=1, dtype_kind="buifc")
    du = v.positive(du, "du")
    n = F.size
    f = n * du * np.fft.fftshift(np.fft.ifft(np.fft.ifftshift(F)))
    return (np.arange(n) - n // 2) / (n * du), f


def cft2(img, dx: float = 1.0, dy: float = 1.0):
    """2-D continuous transform of an image sampled with the origin at (M//2, N//2).

    Returns
    -------
    u : (N,) ndarray
        Frequencies along x (columns).
    v : (M,) ndarray
        Frequencies along y (rows; y grows with the row index here).
    F : (M, N) complex ndarray
        ``F[i, k]`` approximates F(u_k, v_i).

    Ballard & Brown §2.2.4 (the 2-D transform, coordinates (u, v)).

    Examples
    --------
    >>> u, vv, F = cft2(np.ones((4, 4)))
    >>> float(F[2, 2].real), float(abs(F).sum())
    (16.0, 16.0)
    """
    img = v.as_float_array(img, "img", ndim=2, dtype_kind="buifc")
    dx = v.positive(dx, "dx")
    dy = v.positive(dy, "dy")
    m, n = img.shape
    F = dx * dy * np.fft.fftshift(np.fft.fft2(np.fft.ifftshift(img)))
    return (np.arange(n) - n // 2) / (n * dx), (np.arange(m) - m // 2) / (m * dy), F


# --- the shift and convolution theorems ---------------------------------------------------------

def shift(f, a, dx: float = 1.0) -> np.ndarray:
    """Shift a periodic sampled signal by `a` (any real amount) with the shift theorem.

    F[f(x - a)] = exp(-j 2 pi u a) F(u): multiply the DFT by the phase ramp and invert.
    1-D: `a` is a number; 2-D: `a` is (rows, cols). Real input gives a real result.

    Ballard & Brown §2.2.4, the shift theorem (Eqs. 2.25-2.27).

    Examples
    --------
    >>> shift([1.0, 2.0, 3.0, 4.0], 1).round(12).tolist()
    [4.0, 1.0, 2.0, 3.0]
    """
    f = v.as_float_array(f, "f", ndim=(1, 2), dtype_kind="buifc")
    dx = v.positive(dx, "dx")
    amounts = (v.number(a, "a"),) if f.ndim == 1 else v.pair(a, "a")
    F = np.fft.fftn(f)
    for axis, amount in enumerate(amounts):
        k = np.fft.fftfreq(f.shape[axis], dx)
        shape = [1] * f.ndim
        shape[axis] = -1
        F = F * np.exp(-2j * np.pi * k * amount).reshape(shape)
    out = np.fft.ifftn(F)
    return out.real if f.dtype.kind != "c" else out


def _fft_conv(f, g, mode):
    axes = tuple(range(f.ndim))
    full = [a + b - 1 for a, b in zip(f.shape, g.shape)]
    real = "c" not in (f.dtype.kind, g.dtype.kind)
    if mode == "circular":
        if any(b > a for a, b in zip(f.shape, g.shape)):
            raise ValueError(f"`g` must not be larger than `f` for circular convolution, "
                             f"got {g.shape} and {f.shape}")
        size = list(f.shape)                          # periodic: the period is f's size
    else:
        # zero-padded to at least `full`, so that the circular product does not wrap; any
        # larger size does as well, and one with small prime factors transforms fastest
        size = [sfft.next_fast_len(n, real=real) for n in full]
    # real input has a Hermitian spectrum: the real transforms compute half of it
    fft, ifft = (sfft.rfftn, sfft.irfftn) if real else (sfft.fftn, sfft.ifftn)
    h = ifft(fft(f, size, axes=axes) * fft(g, size, axes=axes), size, axes=axes)   # F[f*g] = F G
    if mode == "circular":
        return h
    starts = [(fl - a) // 2 for fl, a in zip(full, f.shape)] if mode == "same" else [0] * f.ndim
    stops = [s + a for s, a in zip(starts, f.shape)] if mode == "same" else full
    return h[tuple(slice(s, e) for s, e in zip(starts, stops))]


def convolve(f, g, mode: str = "full") -> np.ndarray:
    """Convolution h = f * g (2.23) through the convolution theorem F[f * g] = F G (2.24).

    Parameters
    ----------
    f, g : (N,) or (M, N) array_like
        Same number of dimensions.
    mode : {'full', 'same', 'circular'}
        'full': linear convolution, length len(f) + len(g) - 1 (both zero-padded so the
        circular DFT product does not wrap); 'same': its centre part, of f's shape (aligned as
        ``scipy.signal.convolve(mode='same')``); 'circular': periodic, of f's shape, with g's
        origin at index 0.

    Notes
    -----
    Steps: zero-pad, FFT both, multiply, inverse FFT, keep the real part for real input, crop.
    The padded size is rounded up to a fast FFT length (``scipy.fft.next_fast_len``), and real
    input uses the real transforms (``rfftn``, half the spectrum): the result is the same up to
    rounding, 6x faster than complex FFTs at the exact size for a 512² image.
    The proof in the book ((2.28)-(2.31)) is correct apart from a misplaced dx in (2.28).

    Ballard & Brown §2.2.4, Eqs. (2.23), (2.24), (2.28)-(2.31).

    Examples
    --------
    >>> convolve([1.0, 2.0], [1.0, 1.0, 1.0]).round(12).tolist()
    [1.0, 3.0, 3.0, 2.0]
    """
    v.choice(mode, "mode", ("full", "same", "circular"))
    f = v.as_float_array(f, "f", ndim=(1, 2), dtype_kind="buifc")
    g = v.as_float_array(g, "g", ndim=(1, 2), dtype_kind="buifc")
    if f.ndim != g.ndim:
        raise ValueError(f"`f` and `g` must have the same number of dimensions, got {f.ndim} "
                         f"and {g.ndim}")
    h = _fft_conv(f, g, mode)
    return h if "c" in (f.dtype.kind, g.dtype.kind) else h.real


def correlate(f, g, mode: str = "full") -> np.ndarray:
    """Cross-correlation of f with g: convolution with g reversed and conjugated.

    Correlation is template matching (Chapter 3); 'full' output index k corresponds to the
    displacement k - (len(g) - 1), as in ``scipy.signal.correlate``.

    Ballard & Brown §2.2.4 (correlation, after the convolution theorem).

    Examples
    --------
    >>> (correlate([0.0, 1.0, 2.0, 0.0], [1.0, 2.0]).round(12) + 0.0).tolist()
    [0.0, 2.0, 5.0, 2.0, 0.0]
    """
    g = v.as_float_array(g, "g", ndim=(1, 2), dtype_kind="buifc")
    return convolve(f, np.conj(g[(slice(None, None, -1),) * g.ndim]), mode)

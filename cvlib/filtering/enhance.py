"""Grey-level filtering that keeps the image format: Ballard & Brown §3.2 and §3.2.4.

* Fourier filtering (§3.2, Fig. 3.2): :func:`radial_frequency`, :func:`frequency_filter`,
  :func:`emphasis_response`, :func:`high_emphasis`;
* reflectance models (§3.2.4, Eqs. 3.20-3.21): :func:`density`, :func:`homomorphic`,
  :func:`lightness_1d`, :func:`lightness_2d` (Horn's differentiate-threshold-integrate).

Background subtraction (§3.2.3) is in :mod:`cvlib.filtering.background`.

Coordinates: ``f[row, col]``, the book's x is the column and y the row. Frequencies are in
cycles per pixel (0 to 0.5 along each axis). Nothing is rescaled.
"""
from __future__ import annotations

import numpy as np
from scipy import fft as sfft

from .. import _validate as v

__all__ = ["radial_frequency", "frequency_filter", "emphasis_response", "high_emphasis",
           "density", "homomorphic", "lightness_1d", "lightness_2d"]


def radial_frequency(shape):
    """The radial frequency rho = sqrt(u^2 + v^2) (cycles/pixel) on the FFT grid of `shape`.

    Ballard & Brown §3.2 (Fourier filtering; the transform is §2.2.4).

    Returns
    -------
    (H, W) ndarray
        In numpy's FFT layout (zero frequency at [0, 0]), as ``np.fft.fft2`` expects.

    Examples
    --------
    >>> radial_frequency((4, 4))[0].tolist()
    [0.0, 0.25, 0.5, 0.25]
    """
    h, w = v.pair(shape, "shape", v.integer)
    if h < 1 or w < 1:
        raise ValueError(f"`shape` must be positive, got {(h, w)}")
    return np.hypot(*np.meshgrid(np.fft.fftfreq(h), np.fft.fftfreq(w), indexing="ij"))


def frequency_filter(f, H):
    """Filter `f` by multiplying its transform by `H`: ``real(ifft2(H * fft2(f)))`` (periodic).

    Ballard & Brown §3.2, Eq. 3.19.

    Parameters
    ----------
    f : (M, N) array_like
    H : (M, N) array_like
        Transfer function on the FFT grid of `f` (see :func:`radial_frequency`).

    Examples
    --------
    >>> frequency_filter(np.full((4, 4), 2.0), np.full((4, 4), 0.5))[0, 0]
    np.float64(1.0)
    """
    f = v.as_image(f, "f")
    H = v.as_float_array(H, "H", shape=f.shape, dtype_kind="buifc")
    return np.real(np.fft.ifft2(np.fft.fft2(f) * H))


def _radial_filter(f, response, pad):
    """Apply a radial transfer function ``response(rho)`` (a real FFT: H is real and even),
    optionally after symmetric padding by half the size."""
    ph, pw = (f.shape[0] // 2, f.shape[1] // 2) if pad else (0, 0)
    g = np.pad(f, ((ph, ph), (pw, pw)), mode="symmetric") if pad else f
    rho = np.hypot(*np.meshgrid(np.fft.fftfreq(g.shape[0]), np.fft.rfftfreq(g.shape[1]),
                                indexing="ij"))
    out = sfft.irfft2(sfft.rfft2(g) * response(rho), s=g.shape)
    return out[ph:ph + f.shape[0], pw:pw + f.shape[1]]


def emphasis_response(rho, alpha: float = 0.3, beta: float = 1.0, rho0: float = 0.05,
                      kind: str = "gaussian"):
    """The high-frequency-emphasis transfer function H(rho) = alpha + beta (1 - L(rho)).

    Ballard & Brown §3.2, Fig. 3.2.

    ``L`` is a Gaussian low-pass ``exp(-rho^2 / (2 rho0^2))`` or, for ``kind='ideal'``, the
    sharp cut-off ``rho <= rho0`` whose ringing the book warns about (Fig. 2.5).

    Examples
    --------
    >>> emphasis_response(np.array([0.0, 0.5]), kind="ideal").tolist()
    [0.3, 1.3]
    """
    rho = v.as_float_array(rho, "rho", ndim=(0, 1, 2))
    alpha = v.number(alpha, "alpha")
    beta = v.number(beta, "beta")
    rho0 = v.positive(rho0, "rho0")
    v.choice(kind, "kind", ("gaussian", "ideal"))
    low = np.exp(-rho ** 2 / (2 * rho0 ** 2)) if kind == "gaussian" else (rho <= rho0) * 1.0
    return alpha + beta * (1.0 - low)


def high_emphasis(f, alpha: float = 0.3, beta: float = 1.0, rho0: float = 0.05,
                  kind: str = "gaussian", pad: bool = False):
    """Attenuate low spatial frequencies and boost high ones (edge sharpening).

    Ballard & Brown §3.2, Fig. 3.2.

    Parameters
    ----------
    f : (M, N) array_like
    alpha, beta, rho0, kind
        See :func:`emphasis_response`; H(0) = alpha scales the mean brightness.
    pad : bool
        Pad symmetrically by half the size before the FFT (avoids wrap-around edges).

    Notes
    -----
    Without padding the filter is exactly periodic: a cosine on the FFT grid of frequency rho
    comes out scaled by H(rho).

    Examples
    --------
    >>> float(high_emphasis(np.full((8, 8), 10.0))[3, 3])
    3.0
    """
    f = v.as_image(f, "f")
    v.boolean(pad, "pad")
    emphasis_response(0.0, alpha, beta, rho0, kind)  # validates the parameters
    return _radial_filter(f, lambda rho: emphasis_response(rho, alpha, beta, rho0, kind), pad)


def _default_eps(f, eps):
    if eps is not None:
        return v.positive(eps, "eps", strict=False)
    return 1.0 if f.max() > 1.0 else 1e-3 * max(float(f.max()), 1e-12)


def density(f, eps=None):
    """The density (log) image log(f + eps), turning f = E r into log E + log r (Eq. 3.21).

    Ballard & Brown §3.2.4, Eqs. 3.20-3.21.

    Parameters
    ----------
    f : array_like
        Non-negative image.
    eps : float, optional
        Added before the log. Default: 1 for data on a 0-255 scale (max > 1), 1e-3 * max for
        data in [0, 1]. A fixed eps = 1 on [0, 1] data makes log(1 + f) nearly linear and
        destroys the separation of E and r.

    Notes
    -----
    The book says the log image "is positive in sign"; that holds only where f + eps > 1.
    The property that matters is additivity: log turns the product of illumination and
    reflectance into a sum that linear filters can separate.

    Examples
    --------
    >>> np.round(density([[0.0, np.e - 1]], eps=1.0), 12).tolist()
    [[0.0, 1.0]]
    """
    f = v.as_float_array(f, "f", ndim=(1, 2, 3))
    if f.min() < 0:
        raise ValueError(f"`f` must be non-negative, got minimum {f.min()!r}")
    eps = _default_eps(f, eps)
    if np.any(f + eps <= 0):
        raise ValueError("`eps` must be > 0 when `f` has zeros, got eps=0")
    return np.log(f + eps)


def homomorphic(f, gamma_low: float = 0.5, gamma_high: float = 1.5, rho0: float = 0.02,
                eps=None, pad: bool = True):
    """Homomorphic filtering: exp(H * log f) with H damping low and boosting high frequencies.

    Ballard & Brown §3.2.4, Eqs. 3.20-3.21.

    Parameters
    ----------
    f : (M, N) array_like
        Non-negative image.
    gamma_low, gamma_high : float
        H(0) and H(infinity): ``H = gamma_low + (gamma_high - gamma_low) (1 - exp(-rho^2 /
        (2 rho0^2)))``. gamma_low < 1 compresses the (slowly varying) illumination,
        gamma_high >= 1 keeps or boosts the reflectance edges.
    rho0 : float
        Transition frequency, cycles/pixel.
    eps : float, optional
        As in :func:`density`; subtracted again after the exponential.
    pad : bool
        Extend the log image symmetrically by half its size before the FFT, so that a
        non-periodic illumination does not wrap around into false edges.

    Examples
    --------
    >>> f = np.random.default_rng(0).uniform(1, 255, (16, 16))
    >>> bool(np.allclose(homomorphic(f, 1.0, 1.0), f))  # H = 1 is the identity
    True
    """
    f = v.as_image(f, "f")
    gamma_low = v.number(gamma_low, "gamma_low")
    gamma_high = v.number(gamma_high, "gamma_high")
    rho0 = v.positive(rho0, "rho0")
    v.boolean(pad, "pad")
    eps = _default_eps(f, eps)
    logf = density(f, eps)
    H = lambda rho: gamma_low + (gamma_high - gamma_low) * (1 - np.exp(-rho ** 2 / (2 * rho0 ** 2)))
    return np.exp(_radial_filter(logf, H, pad)) - eps


def _anchor(r, logf, anchor):
    v.choice(anchor, "anchor", ("max", "mean"))
    return r - r.max() if anchor == "max" else r - r.mean() + logf.mean()


def lightness_1d(f, tau: float = 0.05, anchor: str = "max"):
    """Horn's lightness in 1-D: differentiate log f, threshold, integrate (Fig. 3.8).

    Ballard & Brown §3.2.4, Fig. 3.8 [Horn 1974].

    Parameters
    ----------
    f : (N,) array_like
        Positive intensities, f = E r.
    tau : float
        Log-differences with ``|d| < tau`` are set to 0. It must exceed the largest
        per-sample change of log E and stay below the smallest reflectance step.
    anchor : {'max', 'mean'}
        The constant of integration: the brightest patch is white (r = 1), or the mean of
        log f is kept.

    Returns
    -------
    (N,) ndarray
        The recovered lightness (reflectance up to the anchor's scale).

    Notes
    -----
    Steps: (1) l = log f; (2) d = diff(l); (3) d = 0 where |d| < tau; (4) cumulative sum,
    shifted by the anchor; (5) exp. A step keeps the one sample of illumination gradient it
    straddles, so the result is exact only up to that.

    Examples
    --------
    >>> ramp = np.linspace(1.0, 1.2, 8)
    >>> r = np.r_[np.full(4, 0.2), np.full(4, 0.8)]
    >>> np.round(lightness_1d(r * ramp), 3).tolist()
    [0.244, 0.244, 0.244, 0.244, 1.0, 1.0, 1.0, 1.0]
    """
    f = v.as_float_array(f, "f", ndim=1)
    if f.min() <= 0:
        raise ValueError(f"`f` must be positive (it is logged), got minimum {f.min()!r}")
    tau = v.positive(tau, "tau", strict=False)
    logf = np.log(f)                                      # Step 1
    d = np.diff(logf)                                     # Step 2
    d[np.abs(d) < tau] = 0.0                              # Step 3
    r = np.concatenate([[0.0], np.cumsum(d)])             # Step 4
    return np.exp(_anchor(r, logf, anchor))               # Step 5


def lightness_2d(f, tau: float = 0.05, anchor: str = "max"):
    """Horn's lightness in 2-D: threshold the Laplacian of log f, then solve Poisson's equation.

    Ballard & Brown §3.2.4, Fig. 3.8 (the 2-D form of Horn 1974).

    Parameters
    ----------
    f : (M, N) array_like
        Positive intensities.
    tau : float
        Laplacian values with ``|L| < tau`` are set to 0.
    anchor : {'max', 'mean'}
        As in :func:`lightness_1d`.

    Returns
    -------
    (M, N) ndarray

    Notes
    -----
    Steps: (1) l = log f; (2) L = 5-point Laplacian of l with reflected borders; (3) zero the
    small |L|; (4) invert the Laplacian with the type-II DCT, which diagonalises it under the
    same reflected borders (eigenvalues 2 cos(pi k / N) - 2 per axis), leaving the mean free;
    (5) anchor and exponentiate. With tau = 0 the result is f itself up to a scale.

    Examples
    --------
    >>> f = np.random.default_rng(0).uniform(0.5, 2.0, (6, 7))
    >>> out = lightness_2d(f, tau=0.0)
    >>> bool(np.allclose(out / out.max(), f / f.max()))
    True
    """
    f = v.as_image(f, "f", min_shape=(2, 2))
    if f.min() <= 0:
        raise ValueError(f"`f` must be positive (it is logged), got minimum {f.min()!r}")
    tau = v.positive(tau, "tau", strict=False)
    logf = np.log(f)                                                       # Step 1
    p = np.pad(logf, 1, mode="symmetric")
    lap = (p[:-2, 1:-1] + p[2:, 1:-1] + p[1:-1, :-2] + p[1:-1, 2:] - 4 * logf)  # Step 2
    lap[np.abs(lap) < tau] = 0.0                                           # Step 3
    m, n = f.shape
    eig = (2 * np.cos(np.pi * np.arange(m) / m) - 2)[:, None] + \
        (2 * np.cos(np.pi * np.arange(n) / n) - 2)[None, :]
    coeffs = sfft.dctn(lap, type=2, norm="ortho")                          # Step 4
    eig[0, 0] = 1.0
    coeffs /= eig
    coeffs[0, 0] = 0.0
    r = sfft.idctn(coeffs, type=2, norm="ortho")
    return np.exp(_anchor(r, logf, anchor))                                # Step 5

"""Background subtraction: Ballard & Brown §3.2.3, Eqs. 3.16-3.19 and Fig. 3.7.

A slowly varying background f_b is modelled and subtracted, f_n = f - f_b (Eq. 3.16). Models, from
the simplest: a constant (Eq. 3.17), a plane (Eq. 3.18), a Fourier low-pass copy of the image
(Eq. 3.19, global and spatially invariant) and a least-squares spline (spatially variant, the one
the book recommends). Coordinates: ``f[row, col]``; the book's x is the column and y the row.
"""
from __future__ import annotations

import numpy as np
from scipy import interpolate

from .. import _validate as v
from .enhance import _radial_filter

__all__ = ["fit_constant", "fit_plane", "fit_lowpass", "fit_spline", "subtract_background"]


def _mask(mask, shape):
    if mask is None:
        return np.ones(shape, bool)
    m = v.as_array(mask, "mask", shape=shape, dtype_kind="b")
    if not m.any():
        raise ValueError("`mask` must select at least one pixel, got an all-False mask")
    return m


def fit_constant(f, statistic: str = "mean", mask=None):
    """A constant background f_b = c (Eq. 3.17), c the mean or median of the (masked) pixels.

    Ballard & Brown §3.2.3, Eq. 3.17.

    Examples
    --------
    >>> float(fit_constant([[1, 2], [3, 10]], "median")[0, 0])
    2.5
    """
    f = v.as_image(f, "f")
    v.choice(statistic, "statistic", ("mean", "median"))
    m = _mask(mask, f.shape)
    c = np.mean(f[m]) if statistic == "mean" else np.median(f[m])
    return np.full(f.shape, float(c))


def fit_plane(f, mask=None):
    """A linear background f_b(x) = m . x + c (Eq. 3.18), fitted by least squares.

    Ballard & Brown §3.2.3, Eq. 3.18.

    Parameters
    ----------
    f : (H, W) array_like
    mask : (H, W) bool array_like, optional
        The pixels known to be background (default: all).

    Returns
    -------
    coeffs : (3,) ndarray
        ``(m_x, m_y, c)``: slope along the columns (x), along the rows (y), and the value at
        pixel (0, 0).
    fb : (H, W) ndarray
        The fitted plane at every pixel.

    Notes
    -----
    The design matrix has one row ``[x, y, 1]`` per background pixel. Unmasked foreground is
    absorbed into the fit (a bright blob tilts and lifts the plane), so mask it where known.

    Examples
    --------
    >>> rows, cols = np.mgrid[0:4, 0:5]
    >>> coeffs, fb = fit_plane(0.5 * cols - 2 * rows + 7)
    >>> np.round(coeffs, 9).tolist()
    [0.5, -2.0, 7.0]
    """
    f = v.as_image(f, "f")
    m = _mask(mask, f.shape)
    rows, cols = np.mgrid[0:f.shape[0], 0:f.shape[1]].astype(float)
    design = np.stack([cols[m], rows[m], np.ones(int(m.sum()))], axis=1)
    coeffs, *_ = np.linalg.lstsq(design, f[m], rcond=None)
    return coeffs, coeffs[0] * cols + coeffs[1] * rows + coeffs[2]


def fit_lowpass(f, cutoff: float = 0.02, kind: str = "gaussian"):
    """A low-pass background f_b = F^-1[H(u) F(u)] (Eq. 3.19).

    Ballard & Brown §3.2.3, Eq. 3.19.

    Parameters
    ----------
    f : (M, N) array_like
    cutoff : float
        Gaussian: the standard deviation of H in cycles/pixel; ideal: the radius of the pass
        band.
    kind : {'gaussian', 'ideal'}

    Notes
    -----
    The filter is periodic (the FFT wraps) and spatially invariant: it treats every part of
    the image alike, which the book names as its weakness. A Gaussian H of sigma ``cutoff``
    equals a spatial Gaussian blur of sigma ``1 / (2 pi cutoff)`` with wrap-around borders.

    Examples
    --------
    >>> float(fit_lowpass(np.full((8, 8), 3.0))[2, 5])
    3.0
    """
    f = v.as_image(f, "f")
    cutoff = v.positive(cutoff, "cutoff")
    v.choice(kind, "kind", ("gaussian", "ideal"))
    if kind == "gaussian":
        return _radial_filter(f, lambda rho: np.exp(-rho ** 2 / (2 * cutoff ** 2)), False)
    return _radial_filter(f, lambda rho: (rho <= cutoff).astype(float), False)


def fit_spline(f, knots=(4, 4), robust_iters: int = 3, k_sigma: float = 2.0, mask=None,
               foreground: str = "dark"):
    """A smooth, spatially variant background: a least-squares bicubic spline with few knots.

    Ballard & Brown §3.2.3, Fig. 3.7 (splines are the subject of Chapter 8).

    Parameters
    ----------
    f : (H, W) array_like
    knots : (int, int)
        Interior knots along the rows and along the columns, evenly spaced.
    robust_iters : int
        Refits; each drops the pixels whose residual marks them as foreground.
    k_sigma : float
        A pixel is foreground when its residual is below ``-k_sigma * sigma`` (``'dark'``),
        above ``+k_sigma * sigma`` (``'bright'``) or either (``'both'``), sigma being the RMS
        residual of the pixels kept.
    mask : (H, W) bool array_like, optional
        Pixels known to be background (the starting set).
    foreground : {'dark', 'bright', 'both'}

    Returns
    -------
    (H, W) ndarray
        The fitted background.

    Notes
    -----
    Steps: (1) fit :class:`scipy.interpolate.LSQBivariateSpline` (kx = ky = 3) to the
    background pixels, (2) compute residuals, (3) drop foreground pixels and refit. A spline is
    variation diminishing (smoother than the data) and local: unlike the Fourier model it can
    follow a background that changes differently in different parts of the image.

    Examples
    --------
    >>> rows, cols = np.mgrid[0:40, 0:50] / 40.0
    >>> bg = 1 + 0.3 * rows ** 3 - 0.2 * cols ** 2 * rows
    >>> bool(np.allclose(fit_spline(bg, robust_iters=0), bg))
    True
    """
    f = v.as_image(f, "f", min_shape=(8, 8))
    kr, kc = v.pair(knots, "knots", v.integer)
    if kr < 0 or kc < 0:
        raise ValueError(f"`knots` must be >= 0, got {(kr, kc)}")
    robust_iters = v.integer(robust_iters, "robust_iters", min=0)
    k_sigma = v.positive(k_sigma, "k_sigma")
    v.choice(foreground, "foreground", ("dark", "bright", "both"))
    keep = _mask(mask, f.shape)
    rows, cols = np.mgrid[0:f.shape[0], 0:f.shape[1]].astype(float)
    bbox = [0.0, f.shape[1] - 1.0, 0.0, f.shape[0] - 1.0]
    tx = np.linspace(0, f.shape[1] - 1, kc + 2)[1:-1]
    ty = np.linspace(0, f.shape[0] - 1, kr + 2)[1:-1]
    for it in range(robust_iters + 1):
        # Step 1: least-squares spline through the pixels currently taken as background.
        spline = interpolate.LSQBivariateSpline(cols[keep], rows[keep], f[keep], tx, ty,
                                                bbox=bbox, kx=3, ky=3)
        fb = spline.ev(cols, rows)
        if it == robust_iters:
            return fb
        # Steps 2-3: residuals; drop what looks like foreground, refit.
        res = f - fb
        sigma = np.sqrt(np.mean(res[keep] ** 2))
        if sigma == 0:
            return fb
        fg = {"dark": res < -k_sigma * sigma, "bright": res > k_sigma * sigma,
              "both": np.abs(res) > k_sigma * sigma}[foreground]
        keep = keep & ~fg
    return fb  # pragma: no cover - the loop always returns


def subtract_background(f, fb, offset="mean"):
    """f_n = f - f_b (Eq. 3.16), plus an offset that keeps the result in a displayable range.

    Ballard & Brown §3.2.3, Eq. 3.16.

    Parameters
    ----------
    f, fb : (H, W) array_like
    offset : 'mean' or float
        Added back: the mean of `fb` (keeps the average brightness) or a number (0 for the
        plain difference).

    Examples
    --------
    >>> subtract_background([[5.0, 7.0]], [[4.0, 6.0]], offset=0.0).tolist()
    [[1.0, 1.0]]
    """
    f = v.as_image(f, "f")
    fb = v.as_image(fb, "fb")
    v.same_shape(("f", f), ("fb", fb))
    if isinstance(offset, str):
        v.choice(offset, "offset", ("mean",))
        offset = float(fb.mean())
    return f - fb + v.number(offset, "offset")

"""Digital images (§2.2.6): sampling, resolution, grey-level quantization and storage.

A continuous image f(x, y) is sampled on a grid with spacing (dx, dy): ``f[i, j] = f(j dx,
i dy)`` (row index <-> y, column index <-> x). Resolution is reduced by block averaging (a
finite-area detector, the default) or by point decimation (which exposes aliasing). Grey
levels are quantized to m bits.

The sampling theorem and aliasing are in :mod:`cvlib.sampling.theorem`; tessellations,
connectivity and distances in :mod:`cvlib.sampling.grids`.

Resolution pyramids (the Part I introduction) are built by :func:`cvlib.pyramids.build`.

Ballard & Brown §2.2.1 (comb sampling), §2.2.6, Figs. 2.9, 2.10, Table 2.3.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .. import _validate as v

__all__ = ["sample", "sample2d", "downsample", "replicate", "resample_to", "quantize_codes",
           "quantize", "storage_bytes"]


def _func(f):
    if not callable(f):
        raise TypeError(f"`f` must be a function, got {v.describe(f)}")
    return f


def sample(f, x0: float, n: int, offset: float = 0.0):
    """Samples of a 1-D function on a comb of spacing x0: f(offset + k x0), k = 0..n-1.

    The comb model (2.40)-(2.41): the sampled signal is sum_k f(k x0) delta(x - k x0); it is
    stored as the sample values with the spacing.

    Returns
    -------
    x : (n,) ndarray
    values : (n,) ndarray

    Ballard & Brown §2.2.1, §2.2.6, Eqs. (2.40), (2.41), Fig. 2.14.

    Examples
    --------
    >>> sample(lambda x: x ** 2, 0.5, 3)[1].tolist()
    [0.0, 0.25, 1.0]
    """
    f = _func(f)
    x0 = v.positive(x0, "x0")
    n = v.integer(n, "n", min=1)
    x = v.number(offset, "offset") + np.arange(n) * x0
    return x, np.asarray(f(x), dtype=float)


def sample2d(f, dx: float, dy: float, shape, offset=(0.0, 0.0)) -> np.ndarray:
    """Sample f(x, y) on a rectangular grid: ``img[i, j] = f(x0 + j dx, y0 + i dy)``.

    Parameters
    ----------
    f : callable
        Vectorised f(x, y).
    dx, dy : float
        Column and row spacing.
    shape : (int, int)
        (rows, cols).
    offset : (float, float)
        (x0, y0) of the first sample.

    Ballard & Brown §2.2.1 (the 2-D comb), §2.2.6.

    Examples
    --------
    >>> sample2d(lambda x, y: x + 10 * y, 1.0, 1.0, (2, 3)).tolist()
    [[0.0, 1.0, 2.0], [10.0, 11.0, 12.0]]
    """
    f = _func(f)
    dx, dy = v.positive(dx, "dx"), v.positive(dy, "dy")
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    x0, y0 = v.pair(offset, "offset")
    y, x = np.mgrid[0:rows, 0:cols].astype(float)
    return np.asarray(f(x0 + x * dx, y0 + y * dy), dtype=float)


def downsample(img, factor: int, method: str = "mean", prefilter=None,
               sigma=None) -> np.ndarray:
    """Reduce resolution by an integer factor: block means, or point decimation.

    Parameters
    ----------
    img : (M, N) or (M, N, C) array_like
        M and N are cropped to multiples of `factor`.
    factor : int
    method : {'mean', 'decimate'}
        'mean' averages each factor x factor block (a finite-area detector); 'decimate'
        keeps every factor-th sample (an ideal point sampler: aliasing shows).
    prefilter : {None, 'gaussian', 'box'}
        Blur before decimating (the anti-aliasing of §2.2.6's last paragraph). 'box'
        integrates over each sample's own cell, so it reproduces 'mean'.
    sigma : float, optional
        Gaussian pre-filter width; default (factor - 1) / 2 (as ``skimage.transform.resize``).

    Ballard & Brown §2.2.6, Fig. 2.9.

    Examples
    --------
    >>> downsample(np.arange(16.0).reshape(4, 4), 2).tolist()
    [[2.5, 4.5], [10.5, 12.5]]
    """
    img = v.as_image(img, "img", ndim=(2, 3))
    factor = v.integer(factor, "factor", min=1)
    v.choice(method, "method", ("mean", "decimate"))
    v.choice(prefilter, "prefilter", (None, "gaussian", "box"))
    if factor > min(img.shape[:2]):
        raise ValueError(f"`factor` must be <= the image size {img.shape[:2]}, got {factor}")
    m, n = (img.shape[0] // factor) * factor, (img.shape[1] // factor) * factor
    img = img[:m, :n]
    if method == "mean":
        shape = (m // factor, factor, n // factor, factor) + img.shape[2:]
        return img.reshape(shape).mean(axis=(1, 3))
    if prefilter == "gaussian":
        s = (factor - 1) / 2 if sigma is None else v.positive(sigma, "sigma", strict=False)
        img = ndimage.gaussian_filter(img, (s, s) + (0,) * (img.ndim - 2), mode="nearest")
    elif prefilter == "box":
        # the box over [i, i + factor): decimating it gives the block means exactly
        img = ndimage.uniform_filter(img, (factor, factor) + (1,) * (img.ndim - 2),
                                     mode="nearest", origin=-(factor // 2))
    return img[::factor, ::factor]


def replicate(img, factor: int) -> np.ndarray:
    """Pixel replication: each pixel becomes a factor x factor block (for display).

    Ballard & Brown §2.2.6, Fig. 2.9.

    Examples
    --------
    >>> replicate([[1, 2]], 2).tolist()
    [[1.0, 1.0, 2.0, 2.0], [1.0, 1.0, 2.0, 2.0]]
    """
    img = v.as_image(img, "img", ndim=(2, 3))
    factor = v.integer(factor, "factor", min=1)
    return np.repeat(np.repeat(img, factor, axis=0), factor, axis=1)


def resample_to(img, N: int, method: str = "mean") -> np.ndarray:
    """An N x N version of a square image, replicated back to the original size (Fig. 2.9).

    Ballard & Brown §2.2.6, Fig. 2.9 (N = 16 ... 512).

    Examples
    --------
    >>> resample_to(np.arange(16.0).reshape(4, 4), 2)[0].tolist()
    [2.5, 2.5, 4.5, 4.5]
    """
    img = v.as_image(img, "img", ndim=(2, 3))
    N = v.integer(N, "N", min=1)
    if img.shape[0] != img.shape[1] or img.shape[0] % N:
        raise ValueError(f"`img` must be square with a side divisible by N={N}, "
                         f"got shape {img.shape}")
    k = img.shape[0] // N
    return replicate(downsample(img, k, method), k)


def quantize_codes(img, bits: int) -> np.ndarray:
    """Grey-level codes with `bits` bits: uint8 input >> (8 - bits); float input in [0, 1]
    as min(floor(v 2^bits), 2^bits - 1).

    The two rules agree: the float rule applied to uint8/256 equals the bit shift.

    Returns
    -------
    uint8 ndarray (bits <= 8)

    Ballard & Brown §2.2.6, Fig. 2.10.

    Examples
    --------
    >>> quantize_codes(np.array([0, 127, 128, 255], np.uint8), 1).tolist()
    [0, 0, 1, 1]
    """
    bits = v.integer(bits, "bits", min=1, max=8)
    arr = v.as_array(img, "img", ndim=(1, 2, 3), dtype_kind="buif")
    if arr.dtype == np.uint8:
        return (arr >> (8 - bits)).astype(np.uint8)
    if arr.dtype.kind in "iu":
        raise TypeError(f"`img` must be uint8 or float in [0, 1], got dtype {arr.dtype}")
    a = arr.astype(float)
    if a.min() < 0 or a.max() > 1:
        raise ValueError(f"`img` must lie in [0, 1] for float input, got [{a.min():g}, "
                         f"{a.max():g}]")
    return np.minimum(np.floor(a * 2 ** bits), 2 ** bits - 1).astype(np.uint8)


def quantize(img, bits: int, reconstruct: str = "midpoint") -> np.ndarray:
    """Quantize grey levels to 2^bits levels and map the codes back to [0, 1].

    Parameters
    ----------
    reconstruct : {'midpoint', 'stretch'}
        'midpoint': (q + 1/2) / 2^bits, the centre of each interval (least error);
        'stretch': q / (2^bits - 1), so black and white stay 0 and 1 (for display).

    Notes
    -----
    The book defines no quantizer; these are the usual conventions. Few levels produce false
    contours on smooth shading (Fig. 2.10).

    Ballard & Brown §2.2.6, Fig. 2.10.

    Examples
    --------
    >>> quantize(np.array([0.1, 0.6]), 1).tolist()
    [0.25, 0.75]
    """
    v.choice(reconstruct, "reconstruct", ("midpoint", "stretch"))
    q = quantize_codes(img, bits).astype(float)
    levels = 2 ** v.integer(bits, "bits", min=1, max=8)
    return (q + 0.5) / levels if reconstruct == "midpoint" else q / (levels - 1)


def storage_bytes(N: int, m: int, packing: str = "whole") -> int:
    """Bytes to store an N x N image with m bits per sample (Table 2.3).

    Parameters
    ----------
    packing : {'whole', 'dense'}
        'whole' (the table's rule): samples never straddle a byte, so a byte holds
        floor(8/m) of them and the image takes ceil(N^2 / floor(8/m)) bytes (for m <= 8);
        'dense': ceil(N^2 m / 8), every bit used.

    Notes
    -----
    Dense packing gives 384 bytes for N = 32, m = 3, where the book's table says 512; the
    table's 40 entries all follow whole-sample packing. The header's "M" is the text's m.

    Ballard & Brown §2.2.6, Table 2.3.

    Examples
    --------
    >>> storage_bytes(32, 3), storage_bytes(32, 3, "dense")
    (512, 384)
    """
    N = v.integer(N, "N", min=1)
    m = v.integer(m, "m", min=1)
    v.choice(packing, "packing", ("whole", "dense"))
    if packing == "dense":
        return -(-N * N * m // 8)
    if m > 8:
        return N * N * (-(-m // 8))
    return -(-N * N // (8 // m))

"""Resolution pyramids: grey-level consolidation and the pyramids built from it (§3.7, §3.7.1).

Level conventions
-----------------
cvlib's pyramid is a list with **level 0 = full resolution**; level k is ``2**k`` times smaller
along each axis. The book's Algorithm 3.7 counts the other way (its level 0 is the 1 x 1 apex and
level k has ``2**k x 2**k`` pixels); :func:`book_order` converts a cvlib pyramid to that order.
Images are ``f[row, col]`` (the book's x is the column); nothing is rescaled.

The coarse-to-fine algorithms that use these pyramids, binary-search correlation
(Algorithm 3.6) and hierarchical edge detection (Algorithm 3.7), are in
:mod:`cvlib.matching.pyramid_search`.
"""
from __future__ import annotations

import numpy as np

from . import _validate as v

__all__ = ["consolidate", "build", "book_order", "two_point_response"]


def consolidate(f, n: int = 2, crop: bool = True) -> np.ndarray:
    """Grey-level consolidation: the mean of each n x n block, i.e. average then subsample by n.

    Ballard & Brown §3.7.1 (consolidation), Fig. 3.35.

    Parameters
    ----------
    f : (M, N) array_like
        Grey-level image (not rescaled).
    n : int
        Block size (>= 1); the result is ``n`` times smaller along each axis.
    crop : bool
        If the shape is not divisible by `n`, drop the last ``M % n`` rows and ``N % n``
        columns (True), or raise ValueError (False).

    Returns
    -------
    (M // n, N // n) ndarray
        ``out[i, j] = mean(f[n*i : n*i + n, n*j : n*j + n])``.

    Notes
    -----
    Consolidation is a box filter of width n followed by sampling every n pixels; the box filter
    is the low-pass that limits the aliasing of the subsampling (Eq. 3.63-3.64, see
    :func:`two_point_response`). ``skimage.transform.downscale_local_mean`` and
    ``skimage.measure.block_reduce(f, (n, n), np.mean)`` compute the same thing when the shape
    is divisible by n; when it is not they *pad with zeros*, which darkens the last row and
    column of blocks. cvlib crops instead, so every output pixel is a true average.

    Examples
    --------
    >>> f = np.arange(16.0).reshape(4, 4)
    >>> consolidate(f)
    array([[ 2.5,  4.5],
           [10.5, 12.5]])
    >>> consolidate(np.ones((5, 7)), 2).shape
    (2, 3)
    """
    f = v.as_image(f, "f")
    n = v.integer(n, "n", min=1)
    v.boolean(crop, "crop")
    rows, cols = f.shape
    if rows < n or cols < n:
        raise ValueError(f"`f` must be at least {n} x {n} for n = {n}, got shape {f.shape}")
    if not crop and (rows % n or cols % n):
        raise ValueError(f"`f` shape {f.shape} is not divisible by n = {n}; pass crop=True to "
                         "drop the remainder")
    g = f[:rows // n * n, :cols // n * n]
    # The mean of each n x n block is the mean of the n^2 subsampled images g[i::n, j::n]
    # (one per position inside the block): average, then subsample. Summing these strided
    # views is 20x faster than g.reshape(M // n, n, N // n, n).mean(axis=(1, 3)) (bench/).
    return sum(g[i::n, j::n] for i in range(n) for j in range(n)) / (n * n)


def build(f, levels: int | None = None, n: int = 2) -> list:
    """A consolidation pyramid: ``[f, consolidate(f), consolidate(consolidate(f)), ...]``.

    Ballard & Brown §3.7, Fig. 3.35 (pyramidal image structure).

    Parameters
    ----------
    f : (M, N) array_like
        Grey-level image (level 0, full resolution).
    levels : int, optional
        Number of levels including level 0 (>= 1). By default, halve until the smaller side
        reaches 1 pixel (``1 + floor(log_n(min(M, N)))`` levels).
    n : int
        Consolidation factor between successive levels (>= 2).

    Returns
    -------
    list of ndarray
        ``pyr[k]`` has shape ``(M // n**k, N // n**k)`` (odd remainders are cropped at each
        level, see :func:`consolidate`); ``pyr[0]`` is `f` as float64.

    Notes
    -----
    Level 0 is full resolution here (the scikit-image convention of ``pyramid_gaussian``); the
    book's Algorithm 3.7 numbers the levels from the apex instead, see :func:`book_order`.
    Every pixel of level k+1 is the mean of its 2 x 2 children at level k (its "sons" in the
    book's quadtree picture), so the mean of each level equals the mean of the image when the
    shape is a power of two.

    Examples
    --------
    >>> pyr = build(np.arange(64.0).reshape(8, 8))
    >>> [p.shape for p in pyr]
    [(8, 8), (4, 4), (2, 2), (1, 1)]
    >>> float(pyr[-1][0, 0])
    31.5
    """
    f = v.as_image(f, "f")
    n = v.integer(n, "n", min=2)
    most = 1
    size = min(f.shape)
    while size >= n:
        size //= n
        most += 1
    if levels is None:
        levels = most
    levels = v.integer(levels, "levels", min=1)
    if levels > most:
        raise ValueError(f"`levels` must be <= {most} for an image of shape {f.shape} "
                         f"(n = {n}), got {levels}")
    pyr = [f.copy()]
    for _ in range(levels - 1):
        pyr.append(consolidate(pyr[-1], n))
    return pyr


def book_order(pyramid) -> list:
    """Reorder a cvlib pyramid (level 0 = full resolution) into the book's numbering.

    Ballard & Brown §3.7.3, Algorithm 3.7 (level 0 is the 1 x 1 apex, level k has 2^k x 2^k
    pixels).

    Parameters
    ----------
    pyramid : list of 2-D ndarray
        As returned by :func:`build` with ``n = 2``, down to a 1 x 1 apex.

    Returns
    -------
    list of ndarray
        The same arrays, apex first: ``out[k]`` has shape ``(2**k, 2**k)``.

    Examples
    --------
    >>> [p.shape for p in book_order(build(np.zeros((4, 4))))]
    [(1, 1), (2, 2), (4, 4)]
    """
    if not isinstance(pyramid, (list, tuple)) or not pyramid:
        raise TypeError(f"`pyramid` must be a non-empty list of arrays, got {v.describe(pyramid)}")
    levels = [v.as_float_array(p, f"pyramid[{k}]", ndim=2) for k, p in enumerate(pyramid)]
    out = levels[::-1]
    for k, p in enumerate(out):
        if p.shape != (2 ** k, 2 ** k):
            raise ValueError(f"`pyramid` must be square with power-of-two sides down to a 1 x 1 "
                             f"apex; book level {k} has shape {p.shape}, expected "
                             f"{(2 ** k, 2 ** k)}")
    return out


def two_point_response(u, delta: float = 1.0) -> np.ndarray:
    """Transfer function of the two-point average ``f'(x) = (f(x) + f(x + delta)) / 2``.

    Ballard & Brown §3.7.1, Eq. 3.63-3.64, Fig. 3.36(b).

    Parameters
    ----------
    u : array_like
        Spatial frequencies (cycles per unit length).
    delta : float
        Sample spacing (> 0); the sampling frequency is ``u0 = 1 / delta``.

    Returns
    -------
    complex ndarray, same shape as `u`
        ``H(u) = (1 + exp(-2j pi u delta)) / 2``, whose magnitude is ``|cos(pi u / u0)|`` and
        whose phase is ``-pi u / u0`` (for |u| < u0 / 2).

    Notes
    -----
    The printed Eq. 3.64 drops the ``u`` from the exponent (``e^{-j 2 pi Delta}``) and writes the
    transfer function multiplied by F(u) as if it were H(u); the averaged signal's spectrum is
    ``F'(u) = H(u) F(u)``. H vanishes at the Nyquist frequency ``u0 / 2``: averaging before
    subsampling by two removes exactly the frequency that would alias worst.

    Examples
    --------
    >>> h = two_point_response([0.0, 0.25, 0.5])
    >>> np.round(np.abs(h), 6).tolist()
    [1.0, 0.707107, 0.0]
    """
    u = v.as_float_array(u, "u", ndim=None)
    delta = v.positive(delta, "delta")
    return 0.5 * (1.0 + np.exp(-2j * np.pi * u * delta))


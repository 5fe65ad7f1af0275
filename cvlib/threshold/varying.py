"""Thresholds for a varying background: Chow-Kaneko subimage thresholds, high-pass (§5.3)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .mixture import gaussian_mixture_threshold
from .tiles import tile_thresholds
from .valleys import otsu, valley

__all__ = ["chow_kaneko", "highpass_threshold"]


def _tile_starts(length: int, size: int, stride: int) -> np.ndarray:
    starts = list(range(0, max(length - size, 0) + 1, stride))
    if starts[-1] + size < length:
        starts.append(length - size)                 # the last tile reaches the border
    return np.array(starts)


def chow_kaneko(f, *, block=(32, 32), overlap: float = 0.5, interp: str = "bilinear",
                fill: str = "idw", k_fill: int = 4, nbins: int = 64, **test_kw):
    """A spatially varying threshold: one two-normal fit per subimage, interpolated.

    Ballard & Brown §5.3 (the spatially varying threshold of [Chow and Kaneko 1972]).

    Parameters
    ----------
    f : (M, N) array
        Grey levels.
    block : (int, int)
        Subimage size (rows, cols).
    overlap : float in [0, 1)
        Fraction by which neighbouring subimages overlap (0.5: stride of half a block).
    interp : {'bilinear', 'block'}
        'bilinear' interpolates the subimage thresholds, placed at the subimage centres, to
        every pixel (the original method); 'block' gives each pixel the threshold of the
        subimage whose centre is nearest (piecewise constant, the book's wording).
    fill : {'idw', 'nearest'}
        How a subimage that fails the bimodality test gets a threshold: inverse-distance
        weighting of the `k_fill` nearest bimodal subimages, or the nearest one.
    nbins : int
        Bins of each subimage's histogram (over that subimage's range).
    **test_kw
        Passed to :func:`gaussian_mixture_threshold` (``sep``, ``min_weight`` ...).

    Returns
    -------
    T_map : (M, N) ndarray
        The threshold at every pixel.
    mask : (M, N) bool ndarray
        ``f > T_map``.
    tile_info : dict
        ``centers`` (R, C, 2) subimage centres (row, col), ``thresholds`` (R, C) after filling,
        ``bimodal`` (R, C) bool.

    Notes
    -----
    1. Tile the image (overlapping tiles allowed; the last tile of a row or column is moved
       in to end at the border).
    2. Fit two normals to each tile's histogram (:func:`gaussian_mixture_threshold`).
    3. Tiles that are not bimodal get a threshold from their bimodal neighbours (only the
       `k_fill` nearest: weighting all bimodal tiles mixes thresholds from far across a
       varying background).
    4. Interpolate to every pixel and threshold.

    If no tile at all is bimodal a ValueError is raised.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> r, c = np.mgrid[0:64, 0:64]
    >>> disks = ((r % 32 - 16) ** 2 + (c % 32 - 16) ** 2) < 64
    >>> f = 0.2 + 0.5 * c / 64 + 0.3 * disks + rng.normal(0, 0.02, (64, 64))
    >>> T_map, mask, info = chow_kaneko(f)
    >>> info["bimodal"].shape, float(np.mean(mask == disks)) > 0.98
    ((3, 3), True)
    """
    f = v.as_image(f, "f")
    block = v.pair(block, "block", kind=lambda x, n: v.integer(x, n, min=4))
    if block[0] > f.shape[0] or block[1] > f.shape[1]:
        raise ValueError(f"`block` must fit in the image {f.shape}, got {block}")
    overlap = v.in_range(overlap, "overlap", 0, 1, hi_open=True)
    v.choice(interp, "interp", ("bilinear", "block"))
    v.choice(fill, "fill", ("idw", "nearest"))
    k_fill = v.integer(k_fill, "k_fill", min=1)
    if set(test_kw) - _BATCHED:                  # a fixed split or range: one fit at a time
        fits = lambda tiles: _fits_one_by_one(tiles, block, nbins, test_kw)
    else:
        fits = lambda tiles: tile_thresholds(tiles, nbins, **test_kw)
    return _chow_kaneko(f, block, overlap, interp, fill, k_fill, fits)


_BATCHED = {"sep", "min_weight", "valley_ratio", "n_iter", "tol"}


def _fits_one_by_one(tiles, block, nbins, test_kw):
    T, ok = np.zeros(len(tiles)), np.zeros(len(tiles), bool)
    for k, tile in enumerate(tiles):
        try:
            T[k], _, ok[k] = gaussian_mixture_threshold(tile.reshape(block), nbins, **test_kw)
        except ValueError:
            ok[k] = False
    return T, ok


def _chow_kaneko(f, block, overlap, interp, fill, k_fill, fits, known=None):
    """Steps 1-4 of :func:`chow_kaneko` on checked arguments; ``fits(tiles)`` gives the
    thresholds and bimodality of a (K, P) stack of non-constant subimages, and `known`
    (a dict, optional) keeps them per subimage ``(r0, c0, block)`` across calls."""
    strides = [max(1, int(round(b * (1 - overlap)))) for b in block]
    rows = _tile_starts(f.shape[0], block[0], strides[0])       # Step 1
    cols = _tile_starts(f.shape[1], block[1], strides[1])
    known = {} if known is None else known
    starts = [(r0, c0, *block) for r0 in rows for c0 in cols]
    new = [s for s in starts if s not in known]
    if new:                                                     # Step 2
        tiles = np.stack([f[r0:r0 + block[0], c0:c0 + block[1]].ravel()
                          for r0, c0, *_ in new])
        fit = np.ptp(tiles, axis=1) > 0                         # a constant one: no fit
        T_new, ok_new = np.zeros(len(new)), np.zeros(len(new), bool)
        if fit.any():
            T_new[fit], ok_new[fit] = fits(tiles[fit])
        known.update(zip(new, zip(T_new.tolist(), ok_new.tolist())))
    T = np.array([known[s][0] for s in starts]).reshape(len(rows), len(cols))
    ok = np.array([known[s][1] for s in starts], bool).reshape(T.shape)
    if not ok.any():
        raise ValueError("no subimage of `f` has a bimodal histogram; try a larger `block`")
    centers = np.stack(np.meshgrid(rows + (block[0] - 1) / 2, cols + (block[1] - 1) / 2,
                                   indexing="ij"), axis=-1)
    good = centers[ok]                                          # Step 3
    for a, b in zip(*np.nonzero(~ok)):
        d = np.hypot(*(good - centers[a, b]).T)
        near = np.argsort(d, kind="stable")[:1 if fill == "nearest" else k_fill]
        w = 1 / np.maximum(d[near], 1e-9) ** 2
        T[a, b] = float(np.sum(w * T[ok][near]) / w.sum())
    rr, cc = np.mgrid[0:f.shape[0], 0:f.shape[1]]               # Step 4
    if interp == "block":                   # the nearest centre's row, and its column
        ia = np.abs(np.arange(f.shape[0])[:, None] - centers[:, 0, 0]).argmin(-1)
        ib = np.abs(np.arange(f.shape[1])[:, None] - centers[0, :, 1]).argmin(-1)
        T_map = T[ia[:, None], ib[None, :]]
    else:
        from scipy.interpolate import RegularGridInterpolator
        gr, gc = centers[:, 0, 0], centers[0, :, 1]
        if len(gr) == 1:
            gr, T = np.r_[gr, gr + 1], np.vstack([T, T])
        if len(gc) == 1:
            gc, T = np.r_[gc, gc + 1], np.hstack([T, T])
        pts = np.stack([np.clip(rr, gr[0], gr[-1]), np.clip(cc, gc[0], gc[-1])], axis=-1)
        T_map = RegularGridInterpolator((gr, gc), T)(pts)
        T = T[:len(rows), :len(cols)]
    return T_map, f > T_map, {"centers": centers, "thresholds": T, "bimodal": ok}


def highpass_threshold(f, *, sigma: float = 32.0, method: str = "valley", nbins: int = 256):
    """Remove the slowly varying background with a high-pass filter, then threshold globally.

    Ballard & Brown §5.3 (the first remedy for a varying background).

    Parameters
    ----------
    f : (M, N) array
    sigma : float
        Standard deviation (pixels) of the Gaussian low-pass whose output is the background
        estimate B(f); several times the object size, so objects do not leak into it.
    method : {'valley', 'otsu'}
        The global threshold applied to g = f - B(f).

    Returns
    -------
    mask : (M, N) bool ndarray
        ``g > T``.
    T : float
        The threshold on g.
    g : (M, N) ndarray
        The high-passed image.

    Examples
    --------
    >>> r, c = np.mgrid[0:64, 0:64]
    >>> disks = ((r % 32 - 16) ** 2 + (c % 32 - 16) ** 2) < 36
    >>> f = 0.5 * c / 64 + 0.3 * disks
    >>> mask, T, g = highpass_threshold(f, sigma=16, method="otsu")
    >>> float(np.mean(mask == disks)) > 0.98
    True
    """
    f = v.as_image(f, "f")
    sigma = v.positive(sigma, "sigma")
    v.choice(method, "method", ("valley", "otsu"))
    g = f - ndi.gaussian_filter(f, sigma, mode="nearest")
    T = valley(g, nbins) if method == "valley" else otsu(g, nbins)
    return g > T, T, g

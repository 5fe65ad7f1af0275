"""Synthetic partitions and label images for Chapter 5 (Figs. 5.1, 5.6-5.9; §5.4)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic

#: The Voronoi seeds (row, col) of the Fig. 5.8 partition.
FIG_5_8_SEEDS = ((10, 12), (12, 50), (32, 30), (50, 10), (52, 52), (30, 58))


@synthetic
def u_blobs():
    """A 10 x 12 binary image for Fig. 5.1: a U-shaped blob and two separate blobs.

    Scanned in raster order, the two arms of the U get different colours whose equivalence is
    discovered only at the bottom of the U: the case Exercise 5.1 asks about.

    Examples
    --------
    >>> u_blobs().sum()
    np.int64(40)
    """
    return np.array([
        [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
        [0, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0],
        [0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0],
        [0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0],
        [0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0],
        [0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0],
        [0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0],
        [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
        [0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0],
        [0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0],
    ], dtype=bool)


@synthetic
def voronoi_labels(shape=(64, 64), seeds=None, n: int = 25, seed: int = 0):
    """A digital Voronoi partition (Figs. 5.8, 5.9; Exercises 5.2, 5.4, 5.5).

    Parameters
    ----------
    shape : (int, int)
    seeds : (K, 2) array of (row, col), optional
        The sites. Default: `n` sites uniform in the image, ``default_rng(seed).random((n, 2))
        * shape``; pass :data:`FIG_5_8_SEEDS` for the six-region partition of Fig. 5.8.
    n, seed
        Number of random sites and their seed (ignored when `seeds` is given).

    Returns
    -------
    (M, N) int64 ndarray
        Pixel (r, c) gets 1 + the index of the site nearest its centre (r + 0.5, c + 0.5);
        ties go to the lower index. Labels follow the order of the sites.

    Examples
    --------
    >>> lab = voronoi_labels(seeds=FIG_5_8_SEEDS)
    >>> lab.shape, int(lab.max())
    ((64, 64), 6)
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n_: v.integer(x, n_, min=1))
    if seeds is None:
        n = v.integer(n, "n", min=1)
        sites = np.random.default_rng(seed).random((n, 2)) * (h, w)
    else:
        sites = v.as_points(seeds, "seeds")
    rr, cc = np.mgrid[0:h, 0:w]
    d2 = (rr[..., None] + 0.5 - sites[:, 0]) ** 2 + (cc[..., None] + 0.5 - sites[:, 1]) ** 2
    return np.argmin(d2, axis=-1).astype(np.int64) + 1       # argmin: ties to the lower index


@synthetic
def polygon_mosaic(shape=(64, 64), n: int = 5, seed: int = 0):
    """A piecewise-constant image of `n` random polygons on a background (§5.4, Algorithm 5.3).

    Used for split and merge (Fig.-free §5.4; tests): values are spaced 0.2 apart so that a
    homogeneity tolerance below 0.2 can only merge pixels of equal value.

    Returns
    -------
    dict
        ``image`` (M, N) float64: 0 on the background, 0.2 (k + 1) on polygon k (later polygons
        overlap earlier ones); ``labels`` (M, N) int64, the
        4-connected components of equal value numbered in raster order.

    Examples
    --------
    >>> m = polygon_mosaic()
    >>> sorted(np.unique(np.round(m["image"], 1)).tolist())
    [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    """
    from skimage.draw import polygon
    from ..regions import grey_blob_colouring
    h, w = v.pair(shape, "shape", kind=lambda x, n_: v.integer(x, n_, min=8))
    n = v.integer(n, "n", min=1)
    rng = np.random.default_rng(seed)
    image = np.zeros((h, w))
    for k in range(n):
        centre = rng.uniform(0.2, 0.8, 2) * (h, w)
        m = int(rng.integers(4, 8))
        angles = np.linspace(0, 2 * np.pi, m, endpoint=False) + rng.uniform(0, 2 * np.pi / m, m)
        radii = rng.uniform(0.12, 0.3, m) * min(h, w)
        rr, cc = polygon(centre[0] + radii * np.sin(angles), centre[1] + radii * np.cos(angles),
                         (h, w))
        image[rr, cc] = 0.2 * (k + 1)
    return {"image": image, "labels": grey_blob_colouring(image, 0.0)}

"""Hierarchical refinement: segment a coarse pyramid level, re-decide near boundaries (§5.3.2)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .valleys import valley

__all__ = ["hierarchical_refine"]


def _free(labels, band):
    """Pixels within `band` (coarse) pixels of a label change: the thick boundary, dilated."""
    from skimage.segmentation import find_boundaries
    free = find_boundaries(labels, mode="thick")
    if band > 1:
        free = ndi.binary_dilation(free, np.ones((3, 3), bool), iterations=2 * band - 1)
    return free


def _nearest_mean(g, labels, free, reach):
    """Give each freed pixel the label, among those of the kept pixels within `reach` pixels,
    whose mean grey level (over its kept pixels) is closest to the pixel's own."""
    kept = ~free
    keys = np.unique(labels[kept])
    means = ndi.mean(g, labels=np.where(kept, labels, 0), index=keys)
    out = labels.copy()
    near = {int(k): ndi.binary_dilation(kept & (labels == k), np.ones((3, 3), bool),
                                        iterations=reach) for k in keys}
    best = np.full(g.shape, np.inf)
    for k, m in zip(keys, means):
        ok = free & near[int(k)]
        d = np.abs(g - m)
        take = ok & (d < best)
        out[take], best[take] = k, d[take]
    return out


def hierarchical_refine(f, *, levels: int = 3, T: float | None = None, segment=None,
                        band: int = 2, assign: str = "threshold"):
    """Region growing coarse to fine on a pyramid, re-deciding only pixels near boundaries.

    Ballard & Brown §5.3.2, Fig. 5.5 ([Harlow and Eisenbeis 1973]).

    Parameters
    ----------
    f : (M, N) array
    levels : int
        Pyramid levels including full resolution (3: the coarsest is 4 times smaller).
    T : float, optional
        Threshold (object f > T); default: the :func:`valley` of the coarsest level.
    segment : callable, optional
        ``segment(coarsest) -> labels`` (1..K); default: ``1 + (coarsest > T)``.
    band : int
        Width, in pixels of the coarser level, of the band around boundaries that is freed.
    assign : {'threshold', 'nearest_mean'}
        How freed pixels are re-decided: by the threshold T, or by taking the label (of the
        kept pixels around) whose mean grey level is nearest.

    Returns
    -------
    labels : (M, N) int64 ndarray
        With the default segmentation, 1 = background (f <= T) and 2 = object.
    stats : list of dict
        Per level, coarse to fine: ``level``, ``labels``, ``freed`` (bool mask of re-decided
        pixels, None at the coarsest), ``n_freed`` and ``fraction`` of the level's pixels.

    Notes
    -----
    1. Pad f by edge replication to a multiple of 2^(levels-1) and build the pyramid of 2 x 2
       means (:func:`cvlib.pyramids.build`).
    2. Segment the coarsest level.
    3. For each finer level: copy every label to its four children; free the pixels within
       `band` coarse pixels of a label change (the thick boundary, dilated by 2 band - 1 pixels
       of the finer level); re-decide only those from the finer level's grey levels.
    4. Crop the padding.

    The book says only that pixels "near the boundaries" are freed and re-grown; `band` makes
    "near" explicit. A band of one coarse pixel misses boundaries that move by more than that
    between levels (on coins about 1.5 % of pixels differ from thresholding at full
    resolution; with two, under 1 %).

    Examples
    --------
    >>> r, c = np.mgrid[0:64, 0:64]
    >>> f = 100.0 * ((r - 31.5) ** 2 + (c - 31.5) ** 2 < 300)
    >>> labels, stats = hierarchical_refine(f, T=50)
    >>> bool(np.all(labels == 1 + (f > 50))), [s["n_freed"] for s in stats]
    (True, [0, 492, 996])
    """
    from ..pyramids import build
    f = v.as_image(f, "f")
    levels = v.integer(levels, "levels", min=1)
    band = v.integer(band, "band", min=1)
    v.choice(assign, "assign", ("threshold", "nearest_mean"))
    if segment is not None and not callable(segment):
        raise TypeError(f"`segment` must be callable, got {v.describe(segment)}")
    step = 2 ** (levels - 1)
    if min(f.shape) < step:
        raise ValueError(f"`f` must be at least {step} x {step} for levels={levels}, "
                         f"got shape {f.shape}")
    h, w = f.shape
    padded = np.pad(f, ((0, -h % step), (0, -w % step)), mode="edge")   # Step 1
    pyramid = build(padded, levels)
    coarse = pyramid[-1]
    T = valley(coarse) if T is None else v.number(T, "T")
    labels = (1 + (coarse > T)).astype(np.int64) if segment is None else \
        v.as_array(segment(coarse), "segment(coarsest)", ndim=2, dtype_kind="iu").astype(np.int64)
    stats = [{"level": levels - 1, "labels": labels, "freed": None, "n_freed": 0,
              "fraction": 0.0}]                                           # Step 2
    for level in range(levels - 2, -1, -1):                               # Step 3
        g = pyramid[level]
        labels = np.repeat(np.repeat(labels, 2, axis=0), 2, axis=1)[:g.shape[0], :g.shape[1]]
        free = _free(labels, band)
        if assign == "threshold":
            labels = np.where(free, 1 + (g > T), labels)
        else:
            labels = _nearest_mean(g, labels, free, 2 * band + 2)
        stats.append({"level": level, "labels": labels, "freed": free,
                      "n_freed": int(free.sum()), "fraction": float(free.mean())})
    return labels[:h, :w], stats                                          # Step 4

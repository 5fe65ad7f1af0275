"""Area-correlation stereo (§3.4.1): a cost volume over disparities, built with box filters."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["block_match"]

def _shift_cols(a, d):
    """``out[..., x] = a[..., x - d]`` with zeros where ``x - d`` falls outside."""
    out = np.zeros_like(a)
    w = a.shape[-1]
    if d >= 0:
        out[..., d:] = a[..., :w - d] if d < w else 0
    else:
        out[..., :w + d] = a[..., -d:]
    return out


def block_match(left, right, window: int = 7, d_min: int = 0, d_max: int = 16,
                metric: str = "ncc"):
    """Area-correlation stereo: for each left pixel, the disparity whose window matches best.

    Ballard & Brown §3.4.1 (correspondence by correlation, §3.2.1's match measures).

    Parameters
    ----------
    left, right : (H, W) array_like
        A rectified pair (grey levels, not rescaled).
    window : int
        Odd side of the square matching window.
    d_min, d_max : int
        Disparity search range (inclusive); ``d = x_left - x_right``.
    metric : {"ncc", "ssd"}
        Normalised correlation (maximised) or sum of squared differences (minimised).

    Returns
    -------
    (H, W) ndarray
        Best disparity per left pixel, float; NaN where no disparity of the range keeps the
        right pixel inside the image, or (NCC) where the window is flat in both images.

    Notes
    -----
    Steps: for every candidate d, shift the right image by d and compute the window statistic
    at every pixel at once with box filters (a cost volume of shape ``(D, H, W)``); then take
    the best d per pixel. This makes the cost ``O(H W D)`` whatever the window size, against
    the book's ``O(n^2 m^2)`` for naive correlation of each m x m patch. Windows near the left
    and right borders are cut by the image edge (reflect padding); compare interiors.

    Examples
    --------
    >>> from cvlib.data.random_dots import random_dot_stereogram
    >>> s = random_dot_stereogram((64, 64), [((16, 48, 16, 48), 3)])
    >>> d = block_match(s.left, s.right, window=7, d_max=6)
    >>> float(np.median(d[20:44, 22:44]))
    3.0
    """
    left = v.as_image(left, "left", min_shape=(3, 3))
    right = v.as_image(right, "right", min_shape=(3, 3))
    v.same_shape(("left", left), ("right", right))
    window = v.odd(window, "window", min=1)
    d_min = v.integer(d_min, "d_min")
    d_max = v.integer(d_max, "d_max")
    if d_max < d_min:
        raise ValueError(f"`d_max` must be >= `d_min` ({d_min}), got {d_max}")
    if max(abs(d_min), abs(d_max)) >= left.shape[1]:
        raise ValueError(f"disparities must be smaller than the image width {left.shape[1]}, "
                         f"got range [{d_min}, {d_max}]")
    metric = v.choice(metric, "metric", ("ncc", "ssd"))
    box = lambda a: ndi.uniform_filter(a, window, mode="reflect")
    ml, ml2 = box(left), box(left * left)
    var_l = np.maximum(ml2 - ml * ml, 0.0)
    disparities = np.arange(d_min, d_max + 1)
    best = np.full(left.shape, np.nan)
    best_score = np.full(left.shape, -np.inf)
    cols = np.arange(left.shape[1])
    for d in disparities:
        shifted = _shift_cols(right, int(d))
        if metric == "ssd":
            score = -box((left - shifted) ** 2)
        else:
            mr = box(shifted)
            var_r = np.maximum(box(shifted * shifted) - mr * mr, 0.0)
            denom = np.sqrt(var_l * var_r)
            cov = box(left * shifted) - ml * mr
            score = np.where(denom > 1e-12, cov / np.where(denom > 1e-12, denom, 1.0), -np.inf)
        score[:, (cols - d < 0) | (cols - d >= left.shape[1])] = -np.inf
        better = score > best_score
        best[better] = d
        best_score[better] = score[better]
    return best

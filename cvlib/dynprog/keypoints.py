"""Parts and relations: locating the five lung key points of Chien and Fu (§4.5.3, Fig. 4.17).

Each part k has a template T_k (an average of patches from training radiographs) scored by
normalised correlation ``g(x_k)``; consecutive parts are related by the direction between
them, ``q(x_k, x_{k+1}) = -|angdiff(theta_k, atan2(y_{k+1} - y_k, x_{k+1} - x_k))|``. The best
chain over each part's top-L candidates is found by serial dynamic programming. Points are
(row, col); angles are measured from +col toward +row (clockwise on screen).

Ballard & Brown §4.5.3, Fig. 4.17.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..matching.correlation import ncc_map
from ..geometry import angdiff, circular_mean
from ..hough.peaks import accumulator_peaks
from .serial import parts_and_relations

__all__ = ["template_score", "keypoint_templates", "relation_angles", "locate_keypoints"]


def template_score(f, T, method="book"):
    """The template function g of §4.5.3 at every position (template centred there).

    Ballard & Brown §4.5.3, Fig. 4.17: ``g(x_k) = sum_x T(x - x_k) f(x) / (|T| |f|)``.

    Parameters
    ----------
    f : (M, N) array_like
    T : (m, n) array_like
        Template (odd sizes centre it exactly).
    method : {'book', 'centred'}
        'book': the printed, uncentred normalised correlation, with |f| the norm of the image
        window under the template (a cosine similarity, in [0, 1] for f, T >= 0). 'centred':
        both means subtracted first (Pearson correlation in [-1, 1], as
        ``skimage.feature.match_template``), which separates a structure from a merely
        bright area much better.

    Notes
    -----
    The normalised correlation of Chapter 3, :func:`cvlib.matching.ncc_map` (``centred=False``
    for 'book'), on the image padded by repeating its border, so that the map has f's shape
    and ``g[r, c]`` scores the template centred on ``(r, c)`` (for an even side the centre is
    the element after the middle, as ``scipy.ndimage.correlate``).

    Examples
    --------
    >>> f = np.zeros((9, 9)); f[3:6, 3:6] = 1
    >>> g = template_score(f, np.ones((3, 3)), "centred")
    >>> np.unravel_index(np.argmax(template_score(f, f[2:7, 2:7], "centred")), f.shape)
    (np.int64(4), np.int64(4))
    """
    f = v.as_image(f, "f")
    T = v.as_float_array(T, "T", ndim=2)
    v.choice(method, "method", ("book", "centred"))
    m, n = T.shape
    padded = np.pad(f, ((m // 2, m - 1 - m // 2), (n // 2, n - 1 - n // 2)), mode="edge")
    return ncc_map(padded, T, centred=method == "centred")


def keypoint_templates(images, keypoints, size=15):
    """Average patches around corresponding key points of several training images.

    Ballard & Brown §4.5.3 ("template computed as an aggregate of a set of chest
    radiographs"), Fig. 4.17(a).

    Parameters
    ----------
    images : sequence of (M, N) array_like
    keypoints : sequence of (K, 2) array_like
        The K key points (row, col) of each image, in the same order.
    size : int
        Odd template size.

    Returns
    -------
    templates : (K, size, size) ndarray

    Examples
    --------
    >>> img = np.arange(100.0).reshape(10, 10)
    >>> keypoint_templates([img], [[[5, 5]]], size=3)[0].tolist()
    [[44.0, 45.0, 46.0], [54.0, 55.0, 56.0], [64.0, 65.0, 66.0]]
    """
    size = v.odd(size, "size", min=1)
    if images is None or isinstance(images, (str, bytes)) or not hasattr(images, "__len__"):
        raise TypeError(f"`images` must be a sequence of 2-D images, got {v.describe(images)}")
    if len(images) != len(keypoints) or len(images) == 0:
        raise ValueError("`images` and `keypoints` must be non-empty and of the same length")
    h = size // 2
    out = None
    for k, (img, pts) in enumerate(zip(images, keypoints)):
        img = np.pad(v.as_image(img, f"images[{k}]"), h, mode="edge")
        pts = np.round(v.as_points(pts, f"keypoints[{k}]")).astype(int) + h
        patches = np.array([img[r - h:r + h + 1, c - h:c + h + 1] for r, c in pts])
        out = patches if out is None else out + patches
    return out / len(images)


def relation_angles(keypoints):
    """Mean direction ``atan2(d_row, d_col)`` from each key point to the next, over examples.

    Ballard & Brown §4.5.3 (theta(x_k, x_j), the expected orientation between parts).

    Examples
    --------
    >>> relation_angles([[[0, 0], [0, 5], [5, 5]]]).round(4).tolist()
    [0.0, 1.5708]
    """
    pts = [v.as_points(p, "keypoints") for p in keypoints]
    d = np.array([np.diff(p, axis=0) for p in pts])           # (examples, K - 1, 2)
    ang = np.arctan2(d[..., 0], d[..., 1])
    return circular_mean(ang, axis=0)


def locate_keypoints(f, templates, expected_angles, *, L=5, lam=1.0, method="centred",
                     regions=None, min_distance=3):
    """Chien-Fu key points: the chain of parts best supported by templates and relations.

    Ballard & Brown §4.5.3, Fig. 4.17(b).

    Parameters
    ----------
    f : (M, N) array_like
    templates : (K, m, n) array_like
        One template per part, in chain order.
    expected_angles : (K - 1,) array_like
        Expected direction from part k to part k + 1 (:func:`relation_angles`).
    L : int
        Candidates per part: the L best local maxima of its template score.
    lam : float
        Weight of the relation term.
    method : {'centred', 'book'}
        See :func:`template_score`. The default is the centred form: on the synthetic
        radiographs the book's uncentred form puts key points 20-30 px off (a bright patch
        of the right size scores almost as well as the right structure), the centred form
        within 5 px.
    regions : sequence of (r0, r1, c0, c1), optional
        A search window per part (default: the whole image).
    min_distance : int
        Candidates of one part are at least this far apart.

    Returns
    -------
    dict
        ``points`` (K, 2); ``candidates``: list of (L_k, 2); ``scores``: list of (L_k,);
        ``value``: the optimum of ``sum g + lam sum q``; ``choice``: the candidate index per part.

    Notes
    -----
    Steps: (1) each part's template score and its top-L local maxima; (2) pairwise tables
    ``lam q(cand_k[i], cand_{k+1}[j])``; (3) serial DP (:func:`parts_and_relations`).
    **Book issues:** the printed relation ``q = theta - arctan(dy/dx)`` has no absolute value, so
    a signed angle error would be rewarded in one direction: here ``q = -|angdiff(...)|``; and
    arctan of a ratio loses the quadrant, so atan2 is used.

    Examples
    --------
    >>> f = np.zeros((30, 30)); f[10, 10] = f[20, 10] = 1     # two equally good dots
    >>> T = np.zeros((3, 3)); T[1, 1] = 1
    >>> out = locate_keypoints(f, [T, T], [np.pi / 2], L=2)   # part 2 is below part 1
    >>> out["points"].tolist()
    [[10.0, 10.0], [20.0, 10.0]]
    """
    f = v.as_image(f, "f")
    T = v.as_float_array(templates, "templates", ndim=3)
    ang = v.as_float_array(expected_angles, "expected_angles", ndim=1)
    if len(ang) != len(T) - 1:
        raise ValueError(f"`expected_angles` must have len(templates) - 1 = {len(T) - 1} "
                         f"entries, got {len(ang)}")
    L = v.integer(L, "L", min=1)
    lam = v.positive(lam, "lam", strict=False)
    min_distance = v.integer(min_distance, "min_distance", min=1)
    if regions is not None and len(regions) != len(T):
        raise ValueError(f"`regions` must have one window per part ({len(T)}), got {len(regions)}")
    cands, scores = [], []
    for k, tk in enumerate(T):                                 # Step 1
        g = template_score(f, tk, method)
        if regions is not None:
            r0, r1, c0, c1 = (int(x) for x in regions[k])
            window = np.full(g.shape, -np.inf)
            window[max(r0, 0):r1, max(c0, 0):c1] = 0.0
            g = g + window
        floor = float(g[np.isfinite(g)].min()) - 1.0
        g = np.where(np.isfinite(g), g, floor)                 # outside the window: never a peak
        idx, val = accumulator_peaks(g, min_distance=min_distance, threshold=floor, num_peaks=L)
        cands.append(idx.astype(float))
        scores.append(val)
    pair = []
    for k in range(len(T) - 1):                                # Step 2
        d = cands[k + 1][None, :, :] - cands[k][:, None, :]
        pair.append(-lam * np.abs(angdiff(ang[k], np.arctan2(d[..., 0], d[..., 1]))))
    value, choice = parts_and_relations(scores, pair)          # Step 3
    points = np.array([cands[k][i] for k, i in enumerate(choice)])
    return {"points": points, "candidates": cands, "scores": scores, "value": value,
            "choice": choice}

"""Coarse-to-fine search in resolution pyramids (§3.7.2-3.7.3): Algorithms 3.6 and 3.7.

Pyramids come from :func:`cvlib.pyramids.build` (level 0 = full resolution); Algorithm 3.7 uses
the book's numbering (level 0 = the 1 x 1 apex), see :func:`cvlib.pyramids.book_order`.
Images are ``f[row, col]``; the book's x is the column.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .correlation import ncc_map, ssd_map
from ..pyramids import book_order, build

__all__ = ["match_scores", "binary_search_correlation", "edge_operator", "hierarchical_edges"]


def match_scores(region, window, metric: str = "ncc") -> np.ndarray:
    """The match metric of `window` at every placement wholly inside `region`.

    Ballard & Brown §3.7.2, Algorithm 3.6 step 4 (the (n + 1)^2 placements; measures of §3.2.1).

    Parameters
    ----------
    region : (A, B) array_like
    window : (a, b) array_like
        No larger than `region`.
    metric : {"ncc", "ssd"}
        Normalised correlation (higher is better; 0 where either patch is flat) or the sum of
        squared differences (lower is better).

    Returns
    -------
    (A - a + 1, B - b + 1) ndarray
        ``out[i, j]`` scores the placement with top-left corner ``(i, j)``.

    Examples
    --------
    >>> region = np.arange(16.0).reshape(4, 4) ** 2
    >>> np.unravel_index(np.argmax(match_scores(region, region[1:3, 2:4])), (3, 3))
    (np.int64(1), np.int64(2))
    """
    region = v.as_image(region, "region")
    window = v.as_image(window, "window")
    if window.shape[0] > region.shape[0] or window.shape[1] > region.shape[1]:
        raise ValueError(f"`window` {window.shape} must fit inside `region` {region.shape}")
    metric = v.choice(metric, "metric", ("ncc", "ssd"))
    # The measures of §3.2.1: cvlib.matching.correlation's normalised correlation and squared distance.
    return ncc_map(region, window) if metric == "ncc" else ssd_map(region, window)


def binary_search_correlation(reference, feature_rc, image, n: int = 16, metric: str = "ncc"):
    """Coarse-to-fine (binary-search) correlation: Algorithm 3.6 [Moravec 1977].

    Ballard & Brown §3.7.2, Algorithm 3.6.

    Parameters
    ----------
    reference : (N, N') array_like
        The image in which the feature was seen (OrigReference).
    feature_rc : (int, int)
        The feature's centre ``(row, col)`` in `reference`.
    image : (M, M) array_like
        The image to search (OrigInput), at the same resolution; ``M = 2 n 2^L`` for some
        L >= 0.
    n : int
        Window side (even, >= 2): an n x n window around the feature holds it.
    metric : {"ncc", "ssd"}
        The match measure (see :func:`match_scores`).

    Returns
    -------
    row, col : int
        Where the feature is in `image`.
    trace : dict
        ``"levels"``: per pyramid level, coarse to fine, a dict with the ``level``, the searched
        ``region`` (top-left corner, 2n x 2n) and the ``best`` window corner there;
        ``"evaluations"``: the number of metric evaluations, ``(L + 1)(n + 1)^2``.

    Notes
    -----
    Steps: (1-2) consolidate input and reference by the factor 2n/M: the input becomes 2n x 2n
    and the feature moves to its coarse position; (3) take the n x n reference window around the
    feature; (4) evaluate the metric at the (n + 1)^2 placements inside the 2n x 2n input region;
    (5) go to the next finer level of both pyramids: the new input region is the 2n x 2n block
    of the finer input that covers the best n x n match, and the new window is cut from the
    finer reference around the feature; repeat from (3) until the full resolution is searched.

    Departures from the print: the printed loop ends with "go to 3" and never stops; it stops
    here after the full-resolution level. "Enlarged by a factor of 2" means taking the same
    area from the next finer pyramid level (upsampling the coarse array would add no detail).
    Windows and regions are clamped inside the image; with clamping the new region is centred
    on where the best match predicts the window, which is the book's region otherwise.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> img = rng.random((64, 64))
    >>> ref = np.roll(img, (5, -7), axis=(0, 1))
    >>> r, c, trace = binary_search_correlation(ref, (32, 32), img, n=8)
    >>> (r, c), trace["evaluations"]
    ((27, 39), 243)
    """
    ref = v.as_image(reference, "reference")
    img = v.as_image(image, "image")
    n = v.integer(n, "n", min=2)
    if n % 2:
        raise ValueError(f"`n` must be even, got {n}")
    metric = v.choice(metric, "metric", ("ncc", "ssd"))
    fr, fc = v.pair(feature_rc, "feature_rc", kind=v.integer)
    if not (0 <= fr < ref.shape[0] and 0 <= fc < ref.shape[1]):
        raise ValueError(f"`feature_rc` {(fr, fc)} must lie inside `reference` {ref.shape}")
    M = img.shape[0]
    ratio = M // (2 * n)
    if img.shape[1] != M or M % (2 * n) or ratio & (ratio - 1):
        raise ValueError(f"`image` must be M x M with M = 2n 2^L (2n = {2 * n}), got shape "
                         f"{img.shape}")
    L = ratio.bit_length() - 1
    if min(ref.shape) >> L < n:
        raise ValueError(f"`reference` {ref.shape} is too small: at the coarsest level "
                         f"(1/{2 ** L}) it must still hold an {n} x {n} window")
    # Steps 1-2: the pyramids of input and reference
    pin, pref = build(img, L + 1), build(ref, L + 1)
    clamp = lambda x, hi: int(min(max(x, 0), hi))
    levels, region = [], (0, 0)
    for k in range(L, -1, -1):
        inp, rf_ = pin[k], pref[k]
        # Step 3: the window around the feature at this level
        kr, kc = fr >> k, fc >> k
        w0 = (clamp(kr - n // 2, rf_.shape[0] - n), clamp(kc - n // 2, rf_.shape[1] - n))
        window = rf_[w0[0]:w0[0] + n, w0[1]:w0[1] + n]
        # Step 4: the (n + 1)^2 placements inside the 2n x 2n region
        reg = inp[region[0]:region[0] + 2 * n, region[1]:region[1] + 2 * n]
        scores = match_scores(reg, window, metric)
        pick = np.argmax(scores) if metric == "ncc" else np.argmin(scores)
        bi, bj = np.unravel_index(pick, scores.shape)
        best = (region[0] + int(bi), region[1] + int(bj))
        levels.append({"level": k, "region": region, "best": best,
                       "score": float(scores[bi, bj])})
        if k == 0:
            break
        # Step 5: the finer level; centre the new region on where the window should land
        off_here = (kr - w0[0], kc - w0[1])
        nr, nc = fr >> (k - 1), fc >> (k - 1)
        n0 = (clamp(nr - n // 2, pref[k - 1].shape[0] - n),
              clamp(nc - n // 2, pref[k - 1].shape[1] - n))
        expect = (2 * (best[0] + off_here[0]) - (nr - n0[0]),
                  2 * (best[1] + off_here[1]) - (nc - n0[1]))
        size = pin[k - 1].shape[0]
        region = (clamp(expect[0] - n // 2, size - 2 * n), clamp(expect[1] - n // 2, size - 2 * n))
    row, col = best[0] + (fr - w0[0]), best[1] + (fc - w0[1])
    return row, col, {"levels": levels, "evaluations": (L + 1) * (n + 1) ** 2}


def edge_operator(f, op: str = "maxdiff") -> np.ndarray:
    """EdgeOp of Algorithm 3.7 at every pixel of one pyramid level.

    Ballard & Brown §3.7.3, Algorithm 3.7 (EdgeOp).

    Parameters
    ----------
    f : (M, N) array_like
        One pyramid level.
    op : {"maxdiff", "sobel"}
        ``"maxdiff"``: the largest absolute difference to a 4-neighbour (missing neighbours
        at the border are ignored); ``"sobel"``: the Sobel magnitude of :func:`cvlib.edges.sobel`
        normalised to a unit ramp (0 on levels smaller than 2 x 2).

    Examples
    --------
    >>> edge_operator(np.array([[0.0, 0.0, 1.0]]))
    array([[0., 1., 1.]])
    """
    f = v.as_image(f, "f")
    op = v.choice(op, "op", ("maxdiff", "sobel"))
    if op == "sobel":
        if min(f.shape) < 2:
            return np.zeros_like(f)
        from ..edges import operators as edges
        gx, gy = edges.sobel(f, normalize=True)
        return np.hypot(gx, gy)
    padded = np.pad(f, 1, mode="edge")
    c = padded[1:-1, 1:-1]
    diffs = [np.abs(c - padded[:-2, 1:-1]), np.abs(c - padded[2:, 1:-1]),
             np.abs(c - padded[1:-1, :-2]), np.abs(c - padded[1:-1, 2:])]
    return np.max(diffs, axis=0)


def hierarchical_edges(f, start_level: int, thresholds, edge_op: str = "maxdiff"):
    """Tanimoto-Pavlidis hierarchical edge detection: Algorithm 3.7.

    Ballard & Brown §3.7.3, Algorithm 3.7, Fig. 3.37 [Tanimoto and Pavlidis 1975].

    Parameters
    ----------
    f : (2^K, 2^K) array_like
        The full-resolution image.
    start_level : int
        The starting level s in the book's numbering (level k has 2^k x 2^k pixels; 0 is the
        apex, K the image).
    thresholds : float or sequence of K + 1 floats
        ``Threshold(k)`` per level (one value for all levels, or a list indexed by k).
    edge_op : {"maxdiff", "sobel"}
        EdgeOp, see :func:`edge_operator`.

    Returns
    -------
    edges : (2^K, 2^K) bool ndarray
        Pixels marked at the full-resolution level.
    n_calls : int
        How many times the algorithm asked for EdgeOp (the inset table of Fig. 3.37).

    Notes
    -----
    Steps (FindEdges): at every pixel (x, y) of level s, if EdgeOp(s, x, y) > Threshold(s),
    refine(s, x, y). refine(k, x, y): at level K, mark (x, y); otherwise for each of the four
    children (2x + dx, 2y + dy), dx, dy in {0, 1}, at level k + 1, if its EdgeOp exceeds
    Threshold(k + 1), refine it.

    Corrections of the printed procedure: the children are at ``(2x + dx, 2y + dy)`` on level
    ``k + 1`` (the print uses ``(x + dx, y + dy)``, the same level's neighbours); the threshold
    is ``Threshold(k + 1)`` (printed "Threshold(x)"); nothing was recorded at MaxLevel, so the
    recursion now marks the pixel there; and the loops of FindEdges run to ``2^s - 1`` for the
    starting level s.

    The operator is evaluated once per level with numpy and looked up; ``n_calls`` counts the
    evaluations the recursion requests, which is its cost when EdgeOp is computed on demand.
    With ``start_level = K`` the result is plain thresholding of EdgeOp at full resolution;
    starting higher can only miss edges (a subset), at a fraction of the calls.

    Examples
    --------
    >>> f = np.zeros((16, 16)); f[4:12, 4:12] = 1.0
    >>> full, calls_full = hierarchical_edges(f, 4, 0.05)
    >>> coarse, calls = hierarchical_edges(f, 2, 0.05)
    >>> bool((coarse <= full).all()), calls_full, calls < calls_full
    (True, 256, True)
    """
    img = v.as_image(f, "f")
    K = img.shape[0].bit_length() - 1
    if img.shape != (2 ** K, 2 ** K):
        raise ValueError(f"`f` must be square with a power-of-two side, got shape {img.shape}")
    s = v.integer(start_level, "start_level", min=0, max=K)
    if np.ndim(thresholds) == 0:
        thr = [v.number(thresholds, "thresholds")] * (K + 1)
    else:
        thr = v.as_float_array(thresholds, "thresholds", shape=(K + 1,)).tolist()
    op = v.choice(edge_op, "edge_op", ("maxdiff", "sobel"))
    # Step 0: EdgeOp at every level of the pyramid (level k has 2^k x 2^k pixels)
    maps = [edge_operator(level, op) for level in book_order(build(img))]
    edges = np.zeros(img.shape, dtype=bool)
    calls = 0

    def edge_at(k, x, y):
        nonlocal calls
        calls += 1
        return maps[k][y, x] > thr[k]

    def refine(k, x, y):
        if k == K:
            edges[y, x] = True                       # (the mark the print leaves out)
            return
        for dx in (0, 1):
            for dy in (0, 1):
                if edge_at(k + 1, 2 * x + dx, 2 * y + dy):
                    refine(k + 1, 2 * x + dx, 2 * y + dy)

    # FindEdges: every pixel of the starting level
    for x in range(2 ** s):
        for y in range(2 ** s):
            if edge_at(s, x, y):
                refine(s, x, y)
    return edges, calls

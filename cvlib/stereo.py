"""Range from two views (§3.4): triangulation, area-correlation stereo, cooperative stereo.

Frames and units
----------------
Camera frame as in the rest of Chapter 3: x right, y down, z into the scene (the optical axis),
in the same units as the baseline; image coordinates ``(x, y)`` are in pixels relative to the
principal point (``x = col - c0``, ``y = row - r0``) and the focal length is in pixels. Disparity
is ``d = x_left - x_right`` (a left pixel ``(y, x)`` matches right pixel ``(y, x - d)``); nearer
points have larger disparity, ``Z = f B / d``.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v

__all__ = ["triangulate_parallel", "line_of_sight", "triangulate_rays", "block_match",
           "candidate_matches", "cooperative_sets", "marr_poggio", "read_disparity",
           "unique_correct_fraction"]


def triangulate_parallel(xl, xr, y, f: float, baseline: float):
    """3-D points from matched pixels of a rectified, parallel-axis stereo pair.

    Ballard & Brown §3.4.1 (steps 3-4 for parallel cameras; geometry of §2.2.2).

    Parameters
    ----------
    xl, xr : array_like
        Column coordinates of the match in the left and right image, relative to the principal
        point (pixels).
    y : array_like
        Row coordinate (the same in both images), relative to the principal point.
    f : float
        Focal length in pixels (> 0).
    baseline : float
        Distance between the optical centres along x (> 0); the right camera sits at
        ``(baseline, 0, 0)`` in the left camera's frame.

    Returns
    -------
    X, Y, Z : ndarray
        The point in the left camera's frame: ``Z = f B / (xl - xr)``, ``X = xl Z / f``,
        ``Y = y Z / f``.

    Notes
    -----
    Non-positive disparity means the lines of sight do not meet in front of the cameras;
    those points raise ValueError rather than returning a negative or infinite depth.

    Examples
    --------
    >>> X, Y, Z = triangulate_parallel(30.0, 10.0, -5.0, f=500.0, baseline=0.2)
    >>> float(Z), float(X), float(Y)
    (5.0, 0.3, -0.05)
    """
    xl = v.as_float_array(xl, "xl", ndim=None)
    xr = v.as_float_array(xr, "xr", ndim=None)
    y = v.as_float_array(y, "y", ndim=None)
    f = v.positive(f, "f")
    baseline = v.positive(baseline, "baseline")
    try:
        xl, xr, y = np.broadcast_arrays(xl, xr, y)
    except ValueError:
        raise ValueError(f"`xl`, `xr` and `y` must broadcast together, got shapes "
                         f"{np.shape(xl)}, {np.shape(xr)}, {np.shape(y)}") from None
    d = xl - xr
    if np.any(d <= 0):
        raise ValueError(f"disparity `xl - xr` must be > 0 everywhere, got "
                         f"{int(np.count_nonzero(d <= 0))} value(s) <= 0")
    Z = f * baseline / d
    return xl * Z / f, y * Z / f, Z


def line_of_sight(xy, f: float, center=(0.0, 0.0, 0.0), rotation=None):
    """The line of sight of image point(s): the inverse perspective transform.

    Ballard & Brown §3.4 and §3.4.1 step 3 (Appendix 1's inverse perspective).

    Parameters
    ----------
    xy : (N, 2) or (2,) array_like
        Image points ``(x, y)`` relative to the principal point, in pixels (x right, y down).
    f : float
        Focal length in pixels.
    center : (3,) array_like
        The camera's optical centre in world coordinates.
    rotation : (3, 3) array_like, optional
        World-to-camera rotation ``Rw`` (camera coordinates ``= Rw @ (P - center)``);
        identity by default.

    Returns
    -------
    c : (N, 3) ndarray
        A point on each line (the optical centre).
    d : (N, 3) ndarray
        Unit direction of each line, in world coordinates, pointing into the scene.

    Examples
    --------
    >>> c, d = line_of_sight([0.0, 0.0], f=100.0)
    >>> d.tolist()
    [[0.0, 0.0, 1.0]]
    """
    xy = v.as_points(xy, "xy")
    f = v.positive(f, "f")
    center = v.as_float_array(center, "center", shape=(3,))
    rot = np.eye(3) if rotation is None else v.as_float_array(rotation, "rotation", shape=(3, 3))
    if not np.allclose(rot @ rot.T, np.eye(3), atol=1e-9):
        raise ValueError("`rotation` must be orthonormal (R @ R.T == I)")
    rays = np.column_stack([xy, np.full(len(xy), f)]) @ rot  # = (rot.T @ ray.T).T
    d = rays / np.linalg.norm(rays, axis=1, keepdims=True)
    return np.broadcast_to(center, d.shape).copy(), d


def triangulate_rays(c1, d1, c2, d2):
    """Intersect two lines of sight: the midpoint of their common perpendicular.

    Ballard & Brown §3.4.1, step 4 ("intersect the lines").

    Parameters
    ----------
    c1, d1 : (N, 3) or (3,) array_like
        A point on each first line and its direction (need not be unit).
    c2, d2 : (N, 3) or (3,) array_like
        The same for the second lines.

    Returns
    -------
    point : (N, 3) ndarray
        The midpoint of the shortest segment joining each pair of lines.
    gap : (N,) ndarray
        Length of that segment: 0 when the lines really meet; with noisy matches it measures
        how far they miss each other.

    Notes
    -----
    With ``w = c1 - c2``, the closest points ``c1 + s d1`` and ``c2 + t d2`` solve the 2 x 2
    normal equations ``[d1.d1, -d1.d2; d1.d2, -d2.d2] (s, t) = (-d1.w, -d2.w)``. Real lines of
    sight are never exactly coplanar, which is why the book's "intersect" is done this way.
    Parallel lines have no unique closest points and raise ValueError.

    Examples
    --------
    >>> p, gap = triangulate_rays([0, 0, 0], [0, 0, 1], [1, 0, 0], [-1, 0, 4])
    >>> p.tolist(), gap.tolist()
    ([[0.0, 0.0, 4.0]], [0.0])
    """
    c1, d1, c2, d2 = (v.as_points(a, n, dim=3) for a, n in
                      ((c1, "c1"), (d1, "d1"), (c2, "c2"), (d2, "d2")))
    n = max(len(c1), len(d1), len(c2), len(d2))
    c1, d1, c2, d2 = (np.broadcast_to(a, (n, 3)) for a in (c1, d1, c2, d2))
    w = c1 - c2
    a, b, c = (d1 * d1).sum(1), (d1 * d2).sum(1), (d2 * d2).sum(1)
    dw1, dw2 = (d1 * w).sum(1), (d2 * w).sum(1)
    det = a * c - b * b
    if np.any(det <= 1e-12 * a * c):
        raise ValueError("`d1` and `d2` must not be parallel (the lines of sight never meet)")
    s = (b * dw2 - c * dw1) / det
    t = (a * dw2 - b * dw1) / det
    p1 = c1 + s[:, None] * d1
    p2 = c2 + t[:, None] * d2
    return (p1 + p2) / 2, np.linalg.norm(p1 - p2, axis=1)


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


def candidate_matches(xl, xr):
    """All pairings of left and right points on one scan line, and the disparities they imply.

    Ballard & Brown §3.4.2, Fig. 3.24 (the stereo matching problem).

    Parameters
    ----------
    xl, xr : (N,) array_like
        Positions of the features along the line in the left and the right image.

    Returns
    -------
    pairs : (N*M, 2) ndarray
        Every ``(x_left, x_right)`` candidate match.
    disparity : (N*M,) ndarray
        ``x_left - x_right`` of each candidate.
    counts : dict
        Disparity -> how many features it puts in correspondence; only one depth plane
        matches all of them when the pattern is a shifted copy.

    Examples
    --------
    >>> pairs, d, counts = candidate_matches([1, 3, 4, 7], [0, 2, 3, 6])
    >>> len(pairs), max(counts, key=counts.get), counts[1.0]
    (16, 1.0, 4)
    """
    xl = v.as_float_array(xl, "xl", ndim=1)
    xr = v.as_float_array(xr, "xr", ndim=1)
    gl, gr = np.meshgrid(xl, xr, indexing="ij")
    pairs = np.column_stack([gl.ravel(), gr.ravel()])
    d = pairs[:, 0] - pairs[:, 1]
    values, counts = np.unique(d, return_counts=True)
    return pairs, d, {float(a): int(b) for a, b in zip(values, counts)}


def cooperative_sets(variant: str = "corrected", n_disparities: int = 7):
    """Excitatory set S and inhibitory set Theta of the Marr-Poggio network, as offsets.

    Ballard & Brown §3.4.2, Algorithm 3.2, Eq. 3.34, Fig. 3.25.

    Parameters
    ----------
    variant : {"corrected", "printed", "lines_of_sight"}
        ``"printed"``: the sets exactly as printed: S = {|x - x'| <= 1, d' = d} and
        Theta = {|x - x'| <= 1, |d - d'| = 1}, both within one row (the node itself is in S).
        ``"corrected"``: S is the 3 x 3 (x, y) neighbourhood in the same disparity plane
        without the node itself (the text's "parallel arrays for different y reinforce"),
        Theta as printed. ``"lines_of_sight"``: Marr & Poggio's original 1976 network: S a
        5 x 5 same-plane neighbourhood without the centre, Theta every other node on the two
        lines of sight through the node.
    n_disparities : int
        Number of disparity planes (bounds the line-of-sight offsets).

    Returns
    -------
    S, theta : (K, 3) int ndarray
        Offsets ``(dd, dy, dx)`` of the neighbours (disparity, row, column).

    Examples
    --------
    >>> S, theta = cooperative_sets("corrected")
    >>> len(S), len(theta)
    (8, 6)
    """
    variant = v.choice(variant, "variant", ("corrected", "printed", "lines_of_sight"))
    n_d = v.integer(n_disparities, "n_disparities", min=1)
    if variant == "printed":
        S = [(0, 0, dx) for dx in (-1, 0, 1)]
        theta = [(dd, 0, dx) for dd in (-1, 1) for dx in (-1, 0, 1)]
    elif variant == "corrected":
        S = [(0, dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)]
        theta = [(dd, 0, dx) for dd in (-1, 1) for dx in (-1, 0, 1)]
    else:
        S = [(0, dy, dx) for dy in range(-2, 3) for dx in range(-2, 3) if (dy, dx) != (0, 0)]
        # left line of sight: same (y, x), other d; right line of sight: x' - d' = x - d
        theta = [(dd, 0, 0) for dd in range(-n_d + 1, n_d) if dd] + \
                [(dd, 0, dd) for dd in range(-n_d + 1, n_d) if dd]
    return np.array(S, dtype=int), np.array(theta, dtype=int)


def _kernel(offsets):
    """A correlation kernel over (d, y, x) with ones at the given offsets."""
    r = np.abs(offsets).max(axis=0)
    k = np.zeros(tuple(2 * r + 1))
    for dd, dy, dx in offsets:
        k[dd + r[0], dy + r[1], dx + r[2]] += 1.0
    return k


def marr_poggio(left, right, d_range=(-3, 3), variant: str = "corrected", eps: float = 1.0,
                T: float = 4.0, n_iter: int = 10, match: str = "equal", min_changes=None,
                return_history: bool = False):
    """Cooperative stereo on a random-dot pair (Marr & Poggio 1976): Algorithm 3.2.

    Ballard & Brown §3.4.2, Algorithm 3.2, Eq. 3.34, Figs. 3.24-3.26.

    Parameters
    ----------
    left, right : (H, W) array_like of bool
        The stereogram (True = dot).
    d_range : (int, int)
        Smallest and largest disparity ``d = x_left - x_right`` of the network.
    variant : {"corrected", "printed", "lines_of_sight"}
        The neighbourhood sets (see :func:`cooperative_sets`); "corrected" is the one that works.
    eps : float
        Weight of the inhibitory sum (the book's equation has an implicit 1).
    T : float
        Node threshold: a node is on next time if its net input exceeds T.
    n_iter : int
        Maximum number of synchronous updates.
    match : {"equal", "dots"}
        ``C0`` is 1 where ``left[y, x] == right[y, x - d]`` ("equal", default) or where both are
        dots ("dots"; use T = 3 then).
    min_changes : int, optional
        Stop early when fewer nodes than this change in one update (the book's convergence
        rule). The corrected network ends in a 2-cycle of a few dozen nodes, so use ~50 or more.
    return_history : bool
        Also return the list of states ``[C0, C1, ...]``.

    Returns
    -------
    disparity : (H, W) ndarray
        Per left pixel, the disparity of the "on" node with the most excitatory support;
        NaN where no node is on.
    C : (D, H, W) bool ndarray
        Final state; ``C[k]`` is disparity ``d_range[0] + k``.
    history : list of (D, H, W) bool ndarray
        Only if `return_history`.

    Notes
    -----
    Steps: (0) ``C0[d, y, x] = 1`` where left pixel (y, x) and right pixel (y, x - d) agree,
    0 where x - d leaves the image. (1) All nodes at once:
    ``C_{n+1} = [ sum_S C_n - eps sum_Theta C_n + C0 > T ]`` (Eq. 3.34), neighbours outside the
    network counting 0. (2) Repeat until fewer than `min_changes` nodes change or `n_iter`
    updates have run.

    Departures from the printed algorithm: the printed S, ``|x - x'| <= 1 and d = d'``, has no y
    term, so a node has at most 3 supporters plus C0 and never exceeds T = 4: the network goes
    dark in one step (``variant="printed"`` shows it). The text asks for reinforcement between
    parallel y arrays, so the corrected S is the 3 x 3 (x, y) neighbourhood. The book gives no
    threshold (and reuses T for the convergence count); eps = 1, T = 4 are the values that the
    specification verified. The iteration is synchronous (Jacobi): every node reads C_n.

    Examples
    --------
    >>> from cvlib.data.random_dots import random_dot_stereogram
    >>> s = random_dot_stereogram((64, 64), [((16, 48, 16, 48), 2)])
    >>> disp, C = marr_poggio(s.left, s.right, d_range=(-3, 3))
    >>> round(unique_correct_fraction(C, s.disparity, (-3, 3)), 2) > 0.85
    True
    """
    left = v.as_array(left, "left", ndim=2, dtype_kind="biu")
    right = v.as_array(right, "right", ndim=2, dtype_kind="biu")
    v.same_shape(("left", left), ("right", right))
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    if d1 < d0:
        raise ValueError(f"`d_range` must be (low, high) with low <= high, got {tuple(d_range)}")
    if max(abs(d0), abs(d1)) >= left.shape[1]:
        raise ValueError(f"`d_range` must be smaller than the image width {left.shape[1]}, "
                         f"got {tuple(d_range)}")
    variant = v.choice(variant, "variant", ("corrected", "printed", "lines_of_sight"))
    eps = v.positive(eps, "eps", strict=False)
    T = v.number(T, "T")
    n_iter = v.integer(n_iter, "n_iter", min=0)
    match = v.choice(match, "match", ("equal", "dots"))
    if min_changes is not None:
        min_changes = v.integer(min_changes, "min_changes", min=0)
    v.boolean(return_history, "return_history")
    left, right = left.astype(bool), right.astype(bool)
    ds = np.arange(d0, d1 + 1)
    # Step 0: the initial matches C0 (0 where x - d falls outside the right image)
    inside = np.stack([_shift_cols(np.ones_like(right), int(d)) for d in ds])
    shifted = np.stack([_shift_cols(right, int(d)) for d in ds])
    if match == "equal":
        C0 = (left[None] == shifted) & inside
    else:
        C0 = left[None] & shifted
    S, theta = cooperative_sets(variant, len(ds))
    k_exc, k_inh = _kernel(S), _kernel(theta)
    c0 = C0.astype(float)
    C = C0.copy()
    history = [C.copy()]
    # Steps 1-2: synchronous updates until few nodes change
    for _ in range(n_iter):
        Cf = C.astype(float)
        net = ndi.correlate(Cf, k_exc, mode="constant") - \
            eps * ndi.correlate(Cf, k_inh, mode="constant") + c0
        new = net > T
        changes = int(np.count_nonzero(new != C))
        C = new
        history.append(C.copy())
        if min_changes is not None and changes < min_changes:
            break
    disparity = _read(C, ds, k_exc)
    if return_history:
        return disparity, C, history
    return disparity, C


def _read(C, ds, k_exc):
    support = np.where(C, ndi.correlate(C.astype(float), k_exc, mode="constant"), -1.0)
    return np.where(C.any(axis=0), ds[np.argmax(support, axis=0)], np.nan).astype(float)


def read_disparity(C, d_range, variant: str = "corrected"):
    """Disparity map of a cooperative-network state (the grey levels of Fig. 3.26).

    Ballard & Brown §3.4.2, Algorithm 3.2, Fig. 3.26.

    Parameters
    ----------
    C : (D, H, W) array_like of bool
        A state, e.g. an entry of ``marr_poggio(..., return_history=True)[2]``.
    d_range : (int, int)
        The disparities of C's planes.
    variant : str
        Whose excitatory neighbourhood breaks ties (see :func:`cooperative_sets`).

    Returns
    -------
    (H, W) ndarray
        Per pixel, the disparity of the "on" node with most excitatory support; NaN where no
        node is on.

    Examples
    --------
    >>> C = np.zeros((3, 2, 2), bool); C[2, 0, 0] = True
    >>> read_disparity(C, (-1, 1)).tolist()
    [[1.0, nan], [nan, nan]]
    """
    C = v.as_array(C, "C", ndim=3, dtype_kind="biu").astype(bool)
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    if d1 - d0 + 1 != C.shape[0]:
        raise ValueError(f"`d_range` {tuple(d_range)} must give {C.shape[0]} disparities")
    S, _ = cooperative_sets(variant, C.shape[0])
    return _read(C, np.arange(d0, d1 + 1), _kernel(S))


def unique_correct_fraction(C, truth, d_range, margin: int = 3, exclude=None) -> float:
    """Fraction of pixels whose only "on" node is at the true disparity (Algorithm 3.2's score).

    Ballard & Brown §3.4.2, Algorithm 3.2 (the measure plotted for Fig. 3.26).

    Parameters
    ----------
    C : (D, H, W) array_like of bool
        A network state from :func:`marr_poggio`.
    truth : (H, W) array_like of int
        True disparity of every left pixel.
    d_range : (int, int)
        The disparities of C's planes.
    margin : int
        Border width left out of the count.
    exclude : (H, W) array_like of bool, optional
        Pixels left out as well (e.g. the occluded ones).

    Returns
    -------
    float
        In [0, 1].

    Examples
    --------
    >>> C = np.zeros((3, 8, 8), bool); C[1] = True
    >>> unique_correct_fraction(C, np.zeros((8, 8), int), (-1, 1), margin=0)
    1.0
    """
    C = v.as_array(C, "C", ndim=3, dtype_kind="biu").astype(bool)
    truth = v.as_array(truth, "truth", ndim=2, dtype_kind="iu")
    if truth.shape != C.shape[1:]:
        raise ValueError(f"`truth` must have shape {C.shape[1:]}, got {truth.shape}")
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    if d1 - d0 + 1 != C.shape[0]:
        raise ValueError(f"`d_range` {tuple(d_range)} must give {C.shape[0]} disparities")
    margin = v.integer(margin, "margin", min=0)
    k = truth - d0
    ok_index = (k >= 0) & (k < C.shape[0])
    on_true = np.take_along_axis(C, np.clip(k, 0, C.shape[0] - 1)[None], 0)[0] & ok_index
    good = on_true & (C.sum(axis=0) == 1)
    keep = np.zeros(truth.shape, bool)
    h, w = truth.shape
    keep[margin:h - margin, margin:w - margin] = True
    if exclude is not None:
        exclude = v.as_array(exclude, "exclude", dtype_kind="b")
        v.same_shape(("truth", truth), ("exclude", exclude))
        keep &= ~exclude
    if not keep.any():
        raise ValueError(f"`margin` = {margin} leaves no pixel to score")
    return float(good[keep].mean())

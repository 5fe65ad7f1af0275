"""Searching for a boundary near where it is expected (§4.2).

Three methods that use a prior: refine an approximate boundary by searching along its normals
(§4.2.1, Bolles), slide a rigid template of edge tests over the image (§4.2.2), and split a
chord between two known boundary points recursively (§4.2.3). Points are (row, col); gradient
angles phi follow ``cvlib.edges`` (``arctan2(gy, gx)``, toward increasing brightness).

Ballard & Brown §4.2, Figs. 4.2-4.4.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v
from .geometry import angdiff, wrap_angle

__all__ = ["resample_curve", "sample_gradient", "fit_circle", "adjust_prior",
           "edge_template_from_mask", "edge_template_counts", "edge_template_search",
           "divide_and_conquer", "curve_support"]


def resample_curve(curve, spacing, closed=False):
    """Points ``(K, 2)`` at equal arc length `spacing` along a polyline, with unit tangents.

    Ballard & Brown §4.2.1 (search normals at regular intervals, Fig. 4.2).

    Returns
    -------
    points, tangents : (K, 2) ndarray
        (row, col) positions and unit tangents (central differences; wrapped if `closed`).

    Examples
    --------
    >>> p, t = resample_curve([[0, 0], [0, 10]], 2.5)
    >>> p[:, 1].tolist(), t[0].tolist()
    ([0.0, 2.5, 5.0, 7.5, 10.0], [0.0, 1.0])
    """
    pts = v.as_points(curve, "curve", min_count=2)
    spacing = v.positive(spacing, "spacing")
    v.boolean(closed, "closed")
    if closed:
        pts = np.vstack([pts, pts[:1]])
    seg = np.hypot(*np.diff(pts, axis=0).T)
    arc = np.r_[0.0, np.cumsum(seg)]
    if arc[-1] == 0:
        raise ValueError("`curve` has zero length")
    n = int(np.floor(arc[-1] / spacing + 1e-9))
    t = np.arange(n if closed else n + 1) * spacing
    out = np.column_stack([np.interp(t, arc, pts[:, 0]), np.interp(t, arc, pts[:, 1])])
    if closed:
        tan = np.roll(out, -1, axis=0) - np.roll(out, 1, axis=0)
    else:
        tan = np.gradient(out, axis=0) if len(out) > 1 else np.diff(pts[:2], axis=0)
    tan /= np.maximum(np.hypot(tan[:, 0], tan[:, 1])[:, None], 1e-12)
    return out, tan


def sample_gradient(s, phi, points):
    """Gradient magnitude and direction at sub-pixel (row, col) points (bilinear).

    The components ``s cos(phi)``, ``s sin(phi)`` are interpolated (phi itself would wrap).
    Ballard & Brown §4.2.1.

    Examples
    --------
    >>> s, phi = np.ones((3, 3)), np.zeros((3, 3))
    >>> [a.tolist() for a in sample_gradient(s, phi, [[1.5, 0.5]])]
    [[1.0], [0.0]]
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    pts = v.as_points(points, "points", min_count=0)
    gx = ndi.map_coordinates(s * np.cos(phi), pts.T, order=1, mode="nearest")
    gy = ndi.map_coordinates(s * np.sin(phi), pts.T, order=1, mode="nearest")
    return np.hypot(gx, gy), np.arctan2(gy, gx)


def fit_circle(points):
    """Algebraic (Kasa) circle fit: ``(row0, col0, radius)`` minimising the algebraic error.

    Solves ``x^2 + y^2 + D x + E y + F = 0`` by least squares. Ballard & Brown §4.2.1
    (fitting an analytic curve to the found edge points).

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 20)
    >>> np.round(fit_circle(np.column_stack([5 + 3 * np.sin(t), 7 + 3 * np.cos(t)])), 9).tolist()
    [5.0, 7.0, 3.0]
    """
    pts = v.as_points(points, "points", min_count=3)
    y, x = pts[:, 0], pts[:, 1]
    M = np.column_stack([x, y, np.ones_like(x)])
    (D, E, F), *_ = np.linalg.lstsq(M, -(x ** 2 + y ** 2), rcond=None)
    x0, y0 = -D / 2, -E / 2
    return float(y0), float(x0), float(np.sqrt(max(x0 ** 2 + y0 ** 2 - F, 0.0)))


def adjust_prior(f=None, prior=None, *, grad=None, spacing=5.0, halfwidth=6.0, step=1.0,
                 angle_tol=np.pi / 6, polarity=None, mag_thresh=0.0, min_found=0.5, fit="poly",
                 degree=2, closed=False, n_curve=200, smooth=0.25):
    """Refine an approximate boundary by searching along its normals (Bolles).

    Ballard & Brown §4.2.1, Fig. 4.2.

    Parameters
    ----------
    f : (M, N) array_like, optional
        The image; its Sobel gradient is used (or give `grad`).
    prior : (K, 2) array_like
        The a priori boundary (row, col), ordered.
    grad : (s, phi), optional
        Precomputed gradient magnitude and direction.
    spacing : float
        Distance (px) between search normals along the prior.
    halfwidth, step : float
        Each normal is sampled at offsets ``-halfwidth .. +halfwidth`` in steps of `step`.
    angle_tol : float
        The gradient must lie within this angle of the normal (the *edge* nearly parallel to
        the prior's tangent).
    polarity : {None, 'left', 'right'}
        Which side of the prior (looking along its direction of travel, as seen on screen) must
        be brighter; ``None`` accepts both (the angle test is then modulo pi). For a closed
        prior traversed visually counter-clockwise, 'left' is the inside.
    mag_thresh : float
        Minimum gradient magnitude.
    min_found : float
        Fraction of normals that must find an edge before a curve is fitted.
    fit : {'poly', 'circle', 'spline', None}
        'poly': parametric polynomials row(t), col(t) of degree `degree` in arc length (open
        curves); 'circle': algebraic circle fit; 'spline': a smoothing periodic (if `closed`)
        spline; ``None``: no fit.
    closed : bool
        Whether the prior is a closed curve.
    n_curve : int
        Points in the returned fitted curve.
    smooth : float
        For 'spline': the allowed mean squared distance (px^2) of the found points from it.

    Returns
    -------
    dict
        ``found`` (F, 2): the chosen edge point of each successful normal; ``ok`` (K',) bool;
        ``samples`` (K', 2) prior points and ``normals`` (K', 2) unit normals (for Fig. 4.2);
        ``params``: the fit (polynomial coefficients, (row0, col0, R), or the spline's tck);
        ``curve`` (n_curve, 2) or ``None`` if too few edges were found or `fit` is None.

    Notes
    -----
    Steps: (1) resample the prior at equal arc length and take unit tangents and normals;
    (2) on each normal sample s and phi bilinearly; (3) keep samples whose gradient is within
    `angle_tol` of the normal and whose s exceeds `mag_thresh`, and pick the strongest (ties:
    the smallest offset); (4) if enough normals succeed, fit the curve. The book gives no
    spacing, search length or tolerance (the defaults are ours), and its "orientations nearly
    parallel to the tangent" refers to the edge: the gradient must be nearly parallel to the
    *normal*.

    Examples
    --------
    >>> rr, cc = np.mgrid[:64, :64]
    >>> img = (np.hypot(rr - 32, cc - 32) <= 20).astype(float)
    >>> t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    >>> prior = np.column_stack([33 + 17 * np.sin(t), 31 + 17 * np.cos(t)])
    >>> out = adjust_prior(img, prior, fit="circle", closed=True, halfwidth=8)
    >>> np.round(out["params"], 0).tolist()
    [32.0, 32.0, 20.0]
    """
    from .edges import gradient
    if prior is None:
        raise TypeError("`prior` is required")
    if grad is None:
        if f is None:
            raise ValueError("give the image `f` or its gradient `grad`")
        s, phi = gradient(v.as_image(f, "f", min_shape=(3, 3)))
    else:
        if not isinstance(grad, (tuple, list)) or len(grad) != 2:
            raise TypeError(f"`grad` must be a pair (s, phi), got {v.describe(grad)}")
        s = v.as_float_array(grad[0], "grad[0]", ndim=2)
        phi = v.as_float_array(grad[1], "grad[1]", ndim=2)
        v.same_shape(("grad[0]", s), ("grad[1]", phi))
    halfwidth = v.positive(halfwidth, "halfwidth")
    step = v.positive(step, "step")
    angle_tol = v.in_range(angle_tol, "angle_tol", 0, np.pi)
    v.choice(polarity, "polarity", (None, "left", "right"))
    mag_thresh = v.number(mag_thresh, "mag_thresh")
    min_found = v.in_range(min_found, "min_found", 0, 1)
    v.choice(fit, "fit", ("poly", "circle", "spline", None))
    degree = v.integer(degree, "degree", min=1, max=9)
    n_curve = v.integer(n_curve, "n_curve", min=2)
    # Step 1: regular samples along the prior and their normals.
    pts, tan = resample_curve(prior, spacing, closed=closed)
    # the unit normal: the tangent turned a quarter to its left (visually counter-clockwise)
    normal = np.column_stack([-tan[:, 1], tan[:, 0]])
    offsets = np.arange(-halfwidth, halfwidth + step / 2, step)
    # Step 2: sample along every normal.
    where = pts[:, None, :] + offsets[None, :, None] * normal[:, None, :]
    sv, pv = sample_gradient(s, phi, where.reshape(-1, 2))
    sv, pv = sv.reshape(where.shape[:2]), pv.reshape(where.shape[:2])
    # Step 3: aligned, strong enough; the strongest wins, ties to the smallest |offset|.
    n_angle = np.arctan2(normal[:, 0], normal[:, 1])[:, None]
    if polarity is None:
        aligned = np.abs(wrap_angle(pv - n_angle, np.pi)) <= angle_tol
    else:
        want = n_angle if polarity == "left" else n_angle + np.pi
        aligned = np.abs(angdiff(pv, want)) <= angle_tol
    good = aligned & (sv > mag_thresh)
    score = np.where(good, sv, -np.inf)
    order = np.argsort(np.abs(offsets), kind="stable")          # ties: nearest the prior
    best = order[np.argmax(score[:, order], axis=1)]
    ok = good[np.arange(len(pts)), best]
    found = where[np.arange(len(pts)), best][ok]
    out = {"found": found, "ok": ok, "samples": pts, "normals": normal, "params": None,
           "curve": None}
    # Step 4: fit a curve if enough normals succeeded.
    if fit is None or ok.sum() < max(min_found * len(pts), 3):
        return out
    if fit == "circle":
        r0, c0, R = fit_circle(found)
        out["params"] = (r0, c0, R)
        t = np.linspace(0, 2 * np.pi, n_curve, endpoint=closed is False)
        out["curve"] = np.column_stack([r0 + R * np.sin(t), c0 + R * np.cos(t)])
    elif fit == "poly":
        arc = np.r_[0.0, np.cumsum(np.hypot(*np.diff(pts, axis=0).T))][ok]
        deg = min(degree, int(ok.sum()) - 1)
        pr, pc = np.polyfit(arc, found[:, 0], deg), np.polyfit(arc, found[:, 1], deg)
        out["params"] = (pr, pc)
        t = np.linspace(arc[0], arc[-1], n_curve)
        out["curve"] = np.column_stack([np.polyval(pr, t), np.polyval(pc, t)])
    else:
        from scipy.interpolate import splev, splprep
        smooth = v.positive(smooth, "smooth", strict=False)
        tck, _ = splprep([found[:, 0], found[:, 1]], s=smooth * len(found), per=int(bool(closed)),
                         k=min(3, len(found) - 1))
        out["params"] = tck
        out["curve"] = np.column_stack(splev(np.linspace(0, 1, n_curve), tck))
    return out


def edge_template_from_mask(mask, spacing=3, mag_frac=0.3):
    """A rigid edge template from a shape: beads (offsets) on its outline, with orientations.

    Ballard & Brown §4.2.2, Fig. 4.3 (the "wire" with edge operators attached like beads).

    Parameters
    ----------
    mask : (M, N) array_like of bool
        The shape; its outline is traced with :func:`cvlib.contours.moore_trace`.
    spacing : int
        Take every `spacing`-th outline pixel as a bead.
    mag_frac : float
        Beads where the Sobel magnitude of the shape is below this fraction of its maximum are
        dropped (they carry no reliable orientation).

    Returns
    -------
    offsets : (K, 2) ndarray of int
        Bead positions relative to the mask's centre ``((M-1)//2, (N-1)//2)``.
    orient : (K,) ndarray
        The gradient direction expected at each bead.

    Examples
    --------
    >>> sq = np.zeros((9, 9), dtype=bool); sq[2:7, 2:7] = True
    >>> off, ori = edge_template_from_mask(sq, spacing=4)
    >>> off.shape[1], bool(np.all(np.abs(off) <= 2))
    (2, True)
    """
    from .contours import moore_trace
    from .edges import gradient
    m = v.as_array(mask, "mask", ndim=2, dtype_kind="bui") != 0
    spacing = v.integer(spacing, "spacing", min=1)
    mag_frac = v.in_range(mag_frac, "mag_frac", 0, 1)
    trace = moore_trace(m)[::spacing].astype(int)
    s, phi = gradient(m.astype(float))
    keep = s[tuple(trace.T)] >= mag_frac * s.max()
    beads = trace[keep]
    centre = np.array([(m.shape[0] - 1) // 2, (m.shape[1] - 1) // 2])
    return beads - centre, phi[tuple(beads.T)]


def edge_template_counts(s, phi, offsets, orient, *, mag_thresh=0.0, angle_tol=np.pi / 8,
                         polarity=False):
    """Match counts of a rigid edge template at every position: ``C[r, c]``.

    Ballard & Brown §4.2.2 (non-linear correlation in edge space), Fig. 4.3.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Gradient magnitude and direction.
    offsets : (K, 2) array_like of int
        Bead offsets (row, col) from the template's reference point.
    orient : (K,) array_like
        The gradient direction expected at each bead.
    mag_thresh : float
        A bead matches only if the edge there is stronger than this ...
    angle_tol : float
        ... and its orientation is within `angle_tol` of the bead's (modulo pi: the edge's
        tangent, either contrast; modulo 2 pi with `polarity`).
    polarity : bool
        Require the same contrast sign.

    Returns
    -------
    C : (M, N) ndarray of int
        Number of beads that match when the template's reference is at (r, c). Beads that fall
        outside the image count as misses.

    Notes
    -----
    Steps: (1) for each bead k, the boolean image ``E_k`` of edges that would match it;
    (2) ``C = sum_k E_k`` shifted by the bead's offset. This is a correlation of binary edge
    masks; its non-linearity is the thresholding and the orientation gate. With
    ``angle_tol = pi`` it is ``scipy.ndimage.correlate(s > mag_thresh, bead_mask)``.

    Examples
    --------
    >>> s = np.zeros((5, 7)); s[2, 3] = s[2, 4] = 1
    >>> edge_template_counts(s, np.zeros_like(s), [[0, 0], [0, 1]], [0, 0])[2].tolist()
    [0, 0, 1, 2, 1, 0, 0]
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    off = v.as_array(offsets, "offsets", ndim=2, dtype_kind="iu")
    if off.shape[1] != 2:
        raise ValueError(f"`offsets` must have shape (K, 2), got shape {off.shape}")
    ori = v.as_float_array(orient, "orient", ndim=1)
    if len(ori) != len(off):
        raise ValueError(f"`orient` must have one entry per bead ({len(off)}), got {len(ori)}")
    mag_thresh = v.number(mag_thresh, "mag_thresh")
    angle_tol = v.in_range(angle_tol, "angle_tol", 0, np.pi)
    v.boolean(polarity, "polarity")
    M, N = s.shape
    strong = s > mag_thresh
    C = np.zeros((M, N), dtype=np.int64)
    for (dr, dc), theta in zip(off, ori):
        # Step 1: the edges that match bead k.
        diff = angdiff(phi, theta) if polarity else wrap_angle(phi - theta, np.pi)
        E = strong & (np.abs(diff) <= angle_tol)
        # Step 2: C[r, c] += E[r + dr, c + dc] (zero outside the image).
        r0, r1 = max(0, -dr), min(M, M - dr)
        c0, c1 = max(0, -dc), min(N, N - dc)
        if r0 < r1 and c0 < c1:
            C[r0:r1, c0:c1] += E[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
    return C


def edge_template_search(s, phi, offsets, orient, *, count_thresh=None, scan="raster", **kw):
    """Where the edge template matches: the first raster position, or all, best first.

    Ballard & Brown §4.2.2, Fig. 4.3: "If the number of matches exceeds a threshold, the
    boundary location is declared to be the current template location".

    Parameters
    ----------
    count_thresh : int, optional
        Matches needed; default ``ceil(0.7 K)`` for K beads.
    scan : {'raster', 'all'}
        'raster': the book's sequential search, stopping at the first position in raster order
        whose count reaches the threshold (``None`` if none does); 'all': every such position.
    **kw
        Passed to :func:`edge_template_counts`.

    Returns
    -------
    (row, col) or None, for 'raster'; (P, 3) ndarray ``[row, col, count]`` sorted by count
    (then raster order), for 'all'.

    Examples
    --------
    >>> s = np.zeros((5, 7)); s[2, 3] = s[2, 4] = 1
    >>> edge_template_search(s, np.zeros_like(s), [[0, 0], [0, 1]], [0, 0])
    (2, 3)
    """
    off = v.as_array(offsets, "offsets", ndim=2, dtype_kind="iu")
    v.choice(scan, "scan", ("raster", "all"))
    if count_thresh is None:
        count_thresh = int(np.ceil(0.7 * len(off)))
    count_thresh = v.integer(count_thresh, "count_thresh", min=1)
    C = edge_template_counts(s, phi, off, orient, **kw)
    hits = np.argwhere(C >= count_thresh)          # raster order
    if scan == "raster":
        return None if len(hits) == 0 else (int(hits[0, 0]), int(hits[0, 1]))
    counts = C[tuple(hits.T)]
    order = np.argsort(-counts, kind="stable")
    return np.column_stack([hits[order], counts[order]])


def divide_and_conquer(s, A, B, *, halfwidth=None, mag_thresh=0.0, min_len=4.0, max_depth=8,
                       step=0.5, return_steps=False):
    """Boundary points between two known boundary points, by recursive chord splitting.

    Ballard & Brown §4.2.3, Fig. 4.4.

    Parameters
    ----------
    s : (M, N) array_like
        Edge strength (e.g. the gradient magnitude).
    A, B : (2,) array_like
        The known end points (row, col).
    halfwidth : float, optional
        Search half-length along each perpendicular; default ``0.35 |AB|`` of the chord being
        split (an arc's sagitta is ``tan(theta/4)/2 |AB|``, so this reaches arcs up to about
        140 degrees).
    mag_thresh : float
        A break point must be stronger than this, or the chord is kept.
    min_len : float
        Chords shorter than this (px) are not split.
    max_depth : int
        Recursion limit: at most ``2**max_depth + 1`` points.
    step : float
        Sampling step along the perpendicular (bilinear interpolation).
    return_steps : bool
        Also return every split, for drawing Fig. 4.4.

    Returns
    -------
    points : (K, 2) ndarray
        From A to B, including both.
    steps : list of dict, only with `return_steps`
        ``depth``, ``A``, ``B``, ``segment`` ((2, 2) the searched perpendicular), ``C`` (the
        break point or ``None``).

    Notes
    -----
    Steps: (1) take the perpendicular bisector of AB; (2) sample s along it over +-halfwidth
    and let C be the maximum; (3) stop if s(C) <= mag_thresh, |AB| < min_len or the depth
    limit is reached; (4) otherwise recurse on (A, C) and (C, B). The book leaves open where
    along the chord to search (here: its perpendicular bisector) and what to do when the
    maximum is not unique (here: the candidate nearest the chord's midpoint wins). Its pointer
    to "Algorithm 8.1" refers to Chapter 8's curve splitting, outside these chapters.

    Examples
    --------
    >>> rr, cc = np.mgrid[:40, :40]
    >>> s = np.exp(-(np.hypot(rr - 20, cc - 20) - 15) ** 2)         # a ring of radius 15
    >>> pts = divide_and_conquer(s, (20, 35), (5, 20), max_depth=2)
    >>> len(pts), bool(np.all(np.abs(np.hypot(pts[:, 0] - 20, pts[:, 1] - 20) - 15) < 0.6))
    (5, True)
    """
    s = v.as_float_array(s, "s", ndim=2)
    A = np.array(v.pair(A, "A"))
    B = np.array(v.pair(B, "B"))
    if halfwidth is not None:
        halfwidth = v.positive(halfwidth, "halfwidth")
    mag_thresh = v.number(mag_thresh, "mag_thresh")
    min_len = v.positive(min_len, "min_len", strict=False)
    max_depth = v.integer(max_depth, "max_depth", min=0)
    step = v.positive(step, "step")
    v.boolean(return_steps, "return_steps")
    steps = []

    def split(P, Q, depth):
        length = float(np.hypot(*(Q - P)))
        if depth >= max_depth or length < min_len or length == 0:
            return [P]
        # Step 1: the perpendicular bisector of PQ.
        mid = (P + Q) / 2
        n = np.array([-(Q - P)[1], (Q - P)[0]]) / length
        hw = 0.35 * length if halfwidth is None else halfwidth
        t = np.arange(-hw, hw + step / 2, step)
        # Step 2: the strongest point on it (ties: nearest the midpoint).
        line = mid[None, :] + t[:, None] * n[None, :]
        val = ndi.map_coordinates(s, line.T, order=1, mode="nearest")
        order = np.argsort(np.abs(t), kind="stable")
        k = order[np.argmax(val[order])]
        C = line[k]
        record = {"depth": depth, "A": P, "B": Q, "segment": line[[0, -1]], "C": None}
        steps.append(record)
        # Step 3: stop if too weak.
        if val[k] <= mag_thresh:
            return [P]
        record["C"] = C
        # Step 4: recurse on both halves.
        return split(P, C, depth + 1) + split(C, Q, depth + 1)

    pts = np.array(split(A, B, 0) + [B])
    return (pts, steps) if return_steps else pts


def curve_support(mask, curves, tol=3.0):
    """How well edge elements and known boundaries agree (for Fig. 4.1's point).

    Ballard & Brown §4.1, Fig. 4.1: edge elements appear where there is no boundary, and are
    missing where there is one.

    Parameters
    ----------
    mask : (M, N) array_like of bool
        Edge elements.
    curves : list of (K, 2) array_like
        The true boundaries (row, col).
    tol : float
        Distance (px) within which an edge element supports a boundary point.

    Returns
    -------
    found : float
        Fraction of boundary points with an edge element within `tol` (1 - missing).
    on_boundary : float
        Fraction of edge elements within `tol` of a boundary (1 - extra).

    Examples
    --------
    >>> m = np.zeros((10, 10), bool); m[5, :5] = True; m[0, 9] = True
    >>> curve_support(m, [np.array([[5, c] for c in range(10)])], tol=1)
    (0.6, 0.8333333333333334)
    """
    m = v.as_array(mask, "mask", ndim=2, dtype_kind="bui") != 0
    tol = v.positive(tol, "tol")
    pts = np.vstack([v.as_points(c, f"curves[{k}]") for k, c in enumerate(curves)])
    near_edge = ndi.distance_transform_edt(~m) if m.any() else np.full(m.shape, np.inf)
    idx = np.clip(np.round(pts).astype(int), 0, np.array(m.shape) - 1)
    found = float(np.mean(near_edge[idx[:, 0], idx[:, 1]] <= tol))
    truth = np.zeros(m.shape, dtype=bool)
    truth[idx[:, 0], idx[:, 1]] = True
    near_truth = ndi.distance_transform_edt(~truth)
    on = float(np.mean(near_truth[m] <= tol)) if m.any() else 0.0
    return found, on

"""Adjusting a priori boundaries (§4.2.1): search along the normals of a prior curve.

Also the small helpers the search uses (resampling a curve, sampling the gradient between
pixels, fitting a circle) and :func:`curve_support`, which scores edge elements against known
boundaries (Fig. 4.1). Points are (row, col).

Ballard & Brown §4.1-§4.2.1, Figs. 4.1-4.2.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import angdiff, angle_of, wrap_angle

__all__ = ["resample_curve", "sample_gradient", "fit_circle", "adjust_prior", "curve_support"]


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
    return np.hypot(gx, gy), angle_of(gy, gx)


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
    from ..edges.operators import gradient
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
    >>> [round(x, 12) for x in curve_support(m, [np.array([[5, c] for c in range(10)])], tol=1)]
    [0.6, 0.833333333333]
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

"""Hough methods for axis-aligned ellipses: gradient voting (Algorithm 4.2) and point pairs.

The ellipse ``(x - x0)^2 / a^2 + (y - y0)^2 / b^2 = 1`` (Eq. 4.3) has its axes along x = col
and y = row: ``a`` is the semi-axis along the columns, ``b`` along the rows. The gradient angle
phi (``cvlib.edges``, toward increasing brightness) is the *normal* direction; the book's
Eqs. 4.4-4.7 write ``dy/dx = tan(phi)``, i.e. use the tangent angle. Everything here takes the
gradient angle and never forms tan(phi) (it fails at 0 and infinity).

Ballard & Brown §4.3.3, Algorithm 4.2, Eqs. 4.3-4.7.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..geometry import round_half_away

__all__ = ["ellipse_center_from_gradient", "ellipse_center_book_form", "hough_ellipse_aligned",
           "ellipse_from_two_points", "ellipses_from_pairs", "ellipse_from_two_points_lsq",
           "hough_ellipse_pairs"]

_SIGN = {"bright": 1.0, "dark": -1.0}


def _points_phi(points, phi, min_count=1):
    """Check edge points (N, 2) and their gradient angles (N,)."""
    pts = v.as_points(points, "points", min_count=min_count)
    phi = v.as_float_array(phi, "phi", ndim=1)
    if len(phi) != len(pts):
        raise ValueError(f"`phi` must have one entry per point ({len(pts)}), got {len(phi)}")
    return pts, phi


def ellipse_center_from_gradient(points, phi, a, b, polarity="bright"):
    """Centres ``(N, 2)`` (row, col) of the a-by-b ellipses through edge points with gradient phi.

    Ballard & Brown §4.3.3, Eqs. 4.4-4.6 (corrected), the voting step of Algorithm 4.2.

    Parameters
    ----------
    points : (N, 2) array_like
        Edge points (row, col).
    phi : (N,) array_like
        Gradient directions there (radians, ``arctan2(gy, gx)``).
    a, b : float
        Semi-axes along x = col and y = row.
    polarity : {'bright', 'dark'}
        'bright': the ellipse's interior is brighter, so the gradient points inward.

    Notes
    -----
    The outward normal at (x, y) is proportional to ``((x - x0)/a^2, (y - y0)/b^2)``; with
    ``g = (cos phi, sin phi)`` pointing inward for a bright interior,
    ``(x0, y0) = (x, y) + (a^2 g_x, b^2 g_y) / sqrt(a^2 g_x^2 + b^2 g_y^2)``; for a dark
    interior subtract. This is the coordinate-free form of Eqs. 4.5-4.6, whose printed version
    has three errors (see :func:`ellipse_center_book_form`).

    Examples
    --------
    >>> ellipse_center_from_gradient([[10, 30]], [np.pi], a=20, b=8).tolist()   # right end
    [[10.0, 10.0]]
    """
    pts, phi = _points_phi(points, phi)
    a, b = v.positive(a, "a"), v.positive(b, "b")
    sign = _SIGN[v.choice(polarity, "polarity", tuple(_SIGN))]
    # Step (the vote of Algorithm 4.2): the unit gradient g, then
    # (x0, y0) = (x, y) + sign (a^2 g_x, b^2 g_y) / sqrt(a^2 g_x^2 + b^2 g_y^2).
    gx, gy = np.cos(phi), np.sin(phi)
    norm = np.sqrt(a ** 2 * gx ** 2 + b ** 2 * gy ** 2)
    return np.column_stack([pts[:, 0] + sign * b ** 2 * gy / norm,
                            pts[:, 1] + sign * a ** 2 * gx / norm])


def ellipse_center_book_form(points, phi, a, b, printed=False):
    """The centre from the book's tangent-angle Eqs. 4.5-4.6, as printed or as corrected.

    Ballard & Brown §4.3.3, Eqs. 4.5-4.6, Algorithm 4.2 (for the "On the printed text" demo).

    Parameters
    ----------
    points : (N, 2) array_like
        Edge points (row, col) of a bright ellipse.
    phi : (N,) array_like
        *Gradient* angles; the tangent angle is ``phi + pi/2``.
    a, b : float
    printed : bool
        ``True``: Eq. 4.5 as printed, ``x = x0 +- a / (1 + b^2/a^2 tan^2 psi)^(1/2)``, with the
        +- signs taken toward the gradient side. ``False``: the corrected
        ``x - x0 = +- a / (1 + b^2 / (a^2 tan^2 psi))^(1/2)``.

    Returns
    -------
    centres : (N, 2) ndarray (row, col)

    Notes
    -----
    Corrections: tan^2 belongs in the denominator of Eq. 4.5's inner fraction; the two +-
    signs are coupled (``(x - x0)(y - y0) tan(psi) <= 0``), here resolved by the gradient (the
    centre lies on its side); and the algorithm must solve for (x0, y0), not (x, y). Division
    by tan(psi) fails at psi in {0, pi/2}; :func:`ellipse_center_from_gradient` avoids it.

    Examples
    --------
    >>> p, ph = [[10 + 8 * np.sin(1.0), 30 + 20 * np.cos(1.0)]], None
    >>> g = -np.array([np.cos(1.0) / 20, np.sin(1.0) / 8]); ph = [np.arctan2(g[1], g[0])]
    >>> ellipse_center_book_form(p, ph, 20, 8).round(9).tolist()
    [[10.0, 30.0]]
    """
    pts = v.as_points(points, "points")
    phi = v.as_float_array(phi, "phi", ndim=1)
    a, b = v.positive(a, "a"), v.positive(b, "b")
    v.boolean(printed, "printed")
    t = np.tan(phi + np.pi / 2)                 # dy/dx, the tangent slope
    with np.errstate(divide="ignore", invalid="ignore"):
        if printed:
            dx = a / np.sqrt(1 + b ** 2 / a ** 2 * t ** 2)
        else:
            dx = a / np.sqrt(1 + b ** 2 / (a ** 2 * t ** 2))
        dy = b / np.sqrt(1 + a ** 2 * t ** 2 / b ** 2)
    # the centre lies on the gradient side (bright interior): signs from (cos phi, sin phi)
    x0 = pts[:, 1] + np.sign(np.cos(phi)) * dx
    y0 = pts[:, 0] + np.sign(np.sin(phi)) * dy
    return np.column_stack([y0, x0])


def hough_ellipse_aligned(points, phi, a_values, b_values, shape, polarity="bright"):
    """Algorithm 4.2: votes ``A[ia, ib, row, col]`` for axis-aligned ellipses, using the gradient.

    Ballard & Brown §4.3.3, Algorithm 4.2, Eqs. 4.3-4.6.

    Parameters
    ----------
    points : (N, 2) array_like
        Edge points (row, col).
    phi : (N,) array_like
        Their gradient directions.
    a_values, b_values : (Ka,), (Kb,) array_like
        Candidate semi-axes (along col, along row).
    shape : (int, int)
        Image shape: the centre axes of the accumulator.
    polarity : {'bright', 'dark', 'both'}

    Returns
    -------
    A : (Ka, Kb, M, N) ndarray of float
        ``A[i, j, r, c]``: edge points whose (a_i, b_j) ellipse is centred at (r, c).

    Notes
    -----
    For each edge point and each (a, b) the gradient fixes the centre
    (:func:`ellipse_center_from_gradient`), so the cost is proportional to N |a| |b| (the
    book's m^2 for m values per axis) and the accumulator has 4 axes instead of 5 votes per
    point. "For each discrete value of x and y" in the book means "for each edge point".
    With 'both', each point votes twice per (a, b) (bright and dark interiors).

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    >>> pts = np.column_stack([20 + 6 * np.sin(t), 25 + 12 * np.cos(t)])
    >>> phi = np.arctan2(-np.sin(t) / 6, -np.cos(t) / 12)         # inward normals
    >>> A = hough_ellipse_aligned(pts, phi, [10, 12, 14], [4, 6, 8], (40, 50))
    >>> tuple(int(i) for i in np.unravel_index(np.argmax(A), A.shape)), float(A.max())
    ((1, 1, 20, 25), 60.0)
    """
    pts, phi = _points_phi(points, phi)
    a_vals = v.as_float_array(a_values, "a_values", ndim=1)
    b_vals = v.as_float_array(b_values, "b_values", ndim=1)
    if np.any(a_vals <= 0) or np.any(b_vals <= 0):
        raise ValueError("`a_values` and `b_values` must be > 0")
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    v.choice(polarity, "polarity", ("bright", "dark", "both"))
    pols = ("bright", "dark") if polarity == "both" else (polarity,)
    A = np.zeros((len(a_vals), len(b_vals), M, N))
    for i, a in enumerate(a_vals):
        for j, b in enumerate(b_vals):
            for pol in pols:
                c = round_half_away(ellipse_center_from_gradient(pts, phi, a, b, pol))
                ok = (c[:, 0] >= 0) & (c[:, 0] < M) & (c[:, 1] >= 0) & (c[:, 1] < N)
                A[i, j] += np.bincount(c[ok, 0] * N + c[ok, 1], minlength=M * N).reshape(M, N)
    return A


def _two_point_closed_form(p1, phi1, p2, phi2, eps=1e-9):
    """Vectorised closed form; arrays of (row, col) points (K, 2) and angles (K,).

    Returns (K, 4) [row0, col0, a, b] with NaN rows where no axis-aligned ellipse is fixed.
    """
    x1, y1, x2, y2 = p1[:, 1], p1[:, 0], p2[:, 1], p2[:, 0]
    t1 = np.column_stack([-np.sin(phi1), np.cos(phi1)])     # tangents, (x, y)
    t2 = np.column_stack([-np.sin(phi2), np.cos(phi2)])
    ux, uy = x2 - x1, y2 - y1                                 # chord
    mx, my = (x1 + x2) / 2, (y1 + y2) / 2                     # its midpoint M
    cross = t1[:, 0] * t2[:, 1] - t1[:, 1] * t2[:, 0]
    parallel = np.abs(cross) < eps
    with np.errstate(divide="ignore", invalid="ignore"):
        # Pole T: intersection of the tangent lines p1 + s t1 = p2 + q t2.
        s = (ux * t2[:, 1] - uy * t2[:, 0]) / np.where(parallel, 1.0, cross)
        tx, ty = x1 + s * t1[:, 0], y1 + s * t1[:, 1]
        # The diameter through M points at T (or along the tangents when they are parallel).
        wx = np.where(parallel, t1[:, 0], tx - mx)
        wy = np.where(parallel, t1[:, 1], ty - my)
        # Chord and diameter are conjugate: k = b^2/a^2 = -(u_y w_y) / (u_x w_x).
        den = ux * wx
        scale = np.hypot(ux, uy) * np.hypot(wx, wy)
        k = -(uy * wy) / den
        bad = (np.abs(den) < eps * scale) | ~(k > 0) | (scale < eps)
        # The centre lies on M + tau w and on p1 + sigma (cos phi1, k sin phi1).
        d1x, d1y = np.cos(phi1), k * np.sin(phi1)
        det = wx * (-d1y) - wy * (-d1x)
        rx, ry = x1 - mx, y1 - my
        tau = (rx * (-d1y) - ry * (-d1x)) / det
        x0 = np.where(parallel, mx, mx + tau * wx)
        y0 = np.where(parallel, my, my + tau * wy)
        bad |= ~parallel & (np.abs(det) < eps * np.hypot(wx, wy) * np.hypot(d1x, d1y))
        a2 = (x1 - x0) ** 2 + (y1 - y0) ** 2 / k
        b2 = k * a2
    bad |= ~(a2 > 0) | ~np.isfinite(a2) | ~np.isfinite(x0) | ~np.isfinite(y0)
    out = np.column_stack([y0, x0, np.sqrt(np.abs(a2)), np.sqrt(np.abs(b2))])
    out[bad] = np.nan
    return out


def ellipses_from_pairs(p1, phi1, p2, phi2):
    """:func:`ellipse_from_two_points` for many pairs at once (vectorised).

    Ballard & Brown §4.3.3, Eqs. 4.7a-d.

    Parameters
    ----------
    p1, p2 : (K, 2) array_like
        Points (row, col).
    phi1, phi2 : (K,) array_like
        Gradient directions.

    Returns
    -------
    (K, 4) ndarray
        ``[row0, col0, a, b]`` per pair; NaN rows where no axis-aligned ellipse is fixed.

    Examples
    --------
    >>> t = np.array([0.4, 2.0])
    >>> pts = np.column_stack([50 + 12 * np.sin(t), 60 + 30 * np.cos(t)])
    >>> ph = np.arctan2(np.sin(t) / 12, np.cos(t) / 30)
    >>> ellipses_from_pairs(pts[:1], ph[:1], pts[1:], ph[1:]).round(9).tolist()
    [[50.0, 60.0, 30.0, 12.0]]
    """
    p1 = v.as_points(p1, "p1")
    p2 = v.as_points(p2, "p2")
    phi1 = v.as_float_array(phi1, "phi1", ndim=1)
    phi2 = v.as_float_array(phi2, "phi2", ndim=1)
    if not (len(p1) == len(p2) == len(phi1) == len(phi2)):
        raise ValueError("`p1`, `p2`, `phi1` and `phi2` must have the same length, got "
                         f"{len(p1)}, {len(p2)}, {len(phi1)} and {len(phi2)}")
    return _two_point_closed_form(p1, phi1, p2, phi2)


def ellipse_from_two_points(p1, phi1, p2, phi2):
    """The axis-aligned ellipse through two edge points with known gradient directions.

    Ballard & Brown §4.3.3, Eqs. 4.7a-d (their solution, "left as an exercise").

    Parameters
    ----------
    p1, p2 : (2,) array_like
        The points (row, col).
    phi1, phi2 : float
        Gradient directions there (the sign of the gradient does not matter).

    Returns
    -------
    (row0, col0, a, b) : tuple of float, or None
        Centre and semi-axes (a along col, b along row); ``None`` when the pair does not fix an
        axis-aligned ellipse (conjugacy gives ``k <= 0``, or a degenerate configuration such as
        a horizontal chord with mirror-image tangents, which fits a one-parameter family).

    Notes
    -----
    Steps: (1) M = midpoint of the chord P1P2, T = intersection of the two tangents (the
    pole of the chord); (2) the centre lies on the line MT (the diameter conjugate to the
    chord), or through M along the tangents if they are parallel (then the centre is M);
    (3) for an axis-aligned ellipse, conjugate directions u, w satisfy
    ``k = b^2/a^2 = -(u_y w_y)/(u_x w_x)``; (4) the normal at P1 gives a second line through
    the centre, direction ``(cos phi1, k sin phi1)``; intersect; (5)
    ``a^2 = (x1 - x0)^2 + (y1 - y0)^2 / k``, ``b^2 = k a^2``.
    **Book issue:** Eqs. 4.7c-d must use each point's own slope ``(dy/dx)_1``, ``(dy/dx)_2``,
    and the 1/a^2 form of the corrected Eq. 4.4.

    Examples
    --------
    >>> t1, t2 = 0.4, 2.0                              # two points of a 30 x 12 ellipse at (50, 60)
    >>> pt = lambda t: [50 + 12 * np.sin(t), 60 + 30 * np.cos(t)]
    >>> ph = lambda t: float(np.arctan2(np.sin(t) / 12, np.cos(t) / 30))
    >>> np.round(ellipse_from_two_points(pt(t1), ph(t1), pt(t2), ph(t2)), 9).tolist()
    [50.0, 60.0, 30.0, 12.0]
    """
    p1 = v.as_points(p1, "p1")
    p2 = v.as_points(p2, "p2")
    phi1, phi2 = v.number(phi1, "phi1"), v.number(phi2, "phi2")
    if len(p1) != 1 or len(p2) != 1:
        raise ValueError("`p1` and `p2` must each be a single (row, col) point")
    out = _two_point_closed_form(p1, np.array([phi1]), p2, np.array([phi2]))[0]
    return None if np.isnan(out[0]) else tuple(float(x) for x in out)


def ellipse_from_two_points_lsq(p1, phi1, p2, phi2, guess):
    """Solve Eqs. 4.7a-d numerically (least squares) from an initial guess.

    Ballard & Brown §4.3.3, Eqs. 4.7a-d. A cross-check of :func:`ellipse_from_two_points` and a
    fallback near its degenerate configurations.

    Parameters
    ----------
    p1, p2 : (2,) array_like
        Points (row, col).
    phi1, phi2 : float
        Gradient directions.
    guess : (4,) array_like
        Initial (row0, col0, a, b).

    Returns
    -------
    (row0, col0, a, b) : tuple of float

    Notes
    -----
    Residuals: the two ellipse equations (4.7a-b) and, instead of the slope equations (4.7c-d),
    the condition that the normal ``((x - x0)/a^2, (y - y0)/b^2)`` is parallel to the gradient
    (their cross product, scaled by a b), which is the same condition without tan(phi).

    Examples
    --------
    >>> pt = lambda t: [50 + 12 * np.sin(t), 60 + 30 * np.cos(t)]
    >>> ph = lambda t: float(np.arctan2(np.sin(t) / 12, np.cos(t) / 30))
    >>> sol = ellipse_from_two_points_lsq(pt(0.4), ph(0.4), pt(2.0), ph(2.0), [48, 63, 25, 15])
    >>> np.round(sol, 6).tolist()
    [50.0, 60.0, 30.0, 12.0]
    """
    from scipy.optimize import least_squares
    p1 = v.as_points(p1, "p1")[0]
    p2 = v.as_points(p2, "p2")[0]
    phi1, phi2 = v.number(phi1, "phi1"), v.number(phi2, "phi2")
    guess = v.as_float_array(guess, "guess", shape=(4,))

    def residuals(q):
        y0, x0, a, b = q
        out = []
        for (y, x), ph in ((p1, phi1), (p2, phi2)):
            out.append((x - x0) ** 2 / a ** 2 + (y - y0) ** 2 / b ** 2 - 1)       # 4.7a, b
            out.append(a * b * ((x - x0) / a ** 2 * np.sin(ph) - (y - y0) / b ** 2 * np.cos(ph)))
        return out

    sol = least_squares(residuals, guess, xtol=1e-14, ftol=1e-14, gtol=1e-14)
    y0, x0, a, b = sol.x
    return float(y0), float(x0), float(abs(a)), float(abs(b))


def hough_ellipse_pairs(points, phi, shape, a_range, b_range, *, bin=1.0, max_pairs=None,
                        min_separation=3.0, seed=0):
    """Pairwise voting: each pair of edge elements fixes (row0, col0, a, b) exactly.

    Ballard & Brown §4.3.3, Eqs. 4.7a-d: work in image space (n^2 pairs) instead of parameter
    space (m^2 values of a and b, Algorithm 4.2).

    Parameters
    ----------
    points : (N, 2) array_like
        Edge points (row, col).
    phi : (N,) array_like
        Their gradient directions.
    shape : (int, int)
        Image shape; centres outside it are dropped.
    a_range, b_range : (float, float)
        Accepted semi-axis ranges.
    bin : float
        Bin width (px) for all four parameters.
    max_pairs : int, optional
        Use at most this many pairs, drawn at random (seeded); default: all pairs.
    min_separation : float
        Pairs closer than this (px) are skipped (their solution is ill-conditioned).
    seed : int

    Returns
    -------
    dict
        ``best``: (row0, col0, a, b) of the most-voted bin (bin centres); ``votes``: its count;
        ``params`` (U, 4) and ``counts`` (U,): every occupied bin, most votes first;
        ``pairs``: the number of pairs used.

    Notes
    -----
    The 4-D accumulator is kept sparse (``np.unique`` of the binned parameter vectors): most
    of its cells are empty. Each consistent pair votes once; inconsistent pairs (points of
    different curves) scatter their votes.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    >>> pts = np.column_stack([30 + 10 * np.sin(t), 40 + 20 * np.cos(t)])
    >>> phi = np.arctan2(-np.sin(t) / 10, -np.cos(t) / 20)
    >>> out = hough_ellipse_pairs(pts, phi, (60, 80), (5, 30), (5, 30))
    >>> out["best"], out["votes"] >= 700
    ((30.0, 40.0, 20.0, 10.0), True)
    """
    pts, phi = _points_phi(points, phi, min_count=2)
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    a_lo, a_hi = v.pair(a_range, "a_range")
    b_lo, b_hi = v.pair(b_range, "b_range")
    bin = v.positive(bin, "bin")
    min_separation = v.positive(min_separation, "min_separation", strict=False)
    i, j = np.triu_indices(len(pts), k=1)
    if max_pairs is not None:
        max_pairs = v.integer(max_pairs, "max_pairs", min=1)
        if len(i) > max_pairs:
            pick = np.random.default_rng(seed).choice(len(i), max_pairs, replace=False)
            i, j = i[np.sort(pick)], j[np.sort(pick)]
    far = np.hypot(*(pts[i] - pts[j]).T) >= min_separation
    i, j = i[far], j[far]
    q = _two_point_closed_form(pts[i], phi[i], pts[j], phi[j])
    ok = np.all(np.isfinite(q), axis=1)
    q = q[ok]
    ok = ((q[:, 0] >= -0.5) & (q[:, 0] < M - 0.5) & (q[:, 1] >= -0.5) & (q[:, 1] < N - 0.5)
          & (q[:, 2] >= a_lo) & (q[:, 2] <= a_hi) & (q[:, 3] >= b_lo) & (q[:, 3] <= b_hi))
    keys = round_half_away(q[ok] / bin)
    if len(keys) == 0:
        return {"best": None, "votes": 0, "params": np.zeros((0, 4)), "counts": np.zeros(0, int),
                "pairs": int(len(i))}
    uniq, counts = np.unique(keys, axis=0, return_counts=True)
    order = np.lexsort(tuple(uniq.T[::-1]) + (-counts,))
    uniq, counts = uniq[order] * bin, counts[order]
    return {"best": tuple(float(x) for x in uniq[0]), "votes": int(counts[0]),
            "params": uniq.astype(float), "counts": counts, "pairs": int(len(i))}

"""Closed boundaries around a cue by dynamic programming in polar coordinates (Fig. 4.16).

Around an approximate centre (a cue, e.g. a circle from the Hough transform of §4.3), the image
is unwrapped to ``P[r, theta]``; a closed boundary becomes a path across the theta columns
with one radius per column, found by dynamic programming with a smoothness term on the radius
change. Angles: ``theta = arctan2(row - r0, col - c0)``, clockwise on screen.

Ballard & Brown §4.5.2 (tumour boundaries in chest radiographs), Fig. 4.16.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["polar_unwrap", "dp_columns", "dp_closed_contour"]


def polar_unwrap(f, center, r_max, *, n_theta=180, n_r=None, r_min=0.0):
    """Resample an image on a polar grid: ``P[i, j] = f(centre + r_i (sin t_j, cos t_j))``.

    Ballard & Brown §4.5.2 (Fig. 4.16) and §4.4.3 (Fig. 4.14: cells unwrapped around a centre).

    Parameters
    ----------
    f : (M, N) array_like
    center : (2,) array_like
        (row, col).
    r_max, r_min : float
        Radius range (px).
    n_theta : int
        Angles ``t_j = 2 pi j / n_theta``.
    n_r : int, optional
        Radii (default: one per pixel, ``round(r_max - r_min) + 1``).

    Returns
    -------
    P : (n_r, n_theta) ndarray
        Bilinear samples (edge values repeated outside the image).
    r : (n_r,) ndarray
    theta : (n_theta,) ndarray

    Examples
    --------
    >>> rr, cc = np.mgrid[:21, :21]
    >>> P, r, t = polar_unwrap(np.hypot(rr - 10, cc - 10), (10, 10), 8, n_theta=4)
    >>> bool(np.allclose(P, r[:, None]))
    True
    """
    f = v.as_image(f, "f")
    r0, c0 = v.pair(center, "center")
    r_max = v.positive(r_max, "r_max")
    r_min = v.positive(r_min, "r_min", strict=False)
    if r_min >= r_max:
        raise ValueError(f"`r_min` must be < `r_max`, got {r_min} and {r_max}")
    n_theta = v.integer(n_theta, "n_theta", min=3)
    n_r = int(round(r_max - r_min)) + 1 if n_r is None else v.integer(n_r, "n_r", min=2)
    r = np.linspace(r_min, r_max, n_r)
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    rows = r0 + r[:, None] * np.sin(theta)[None, :]
    cols = c0 + r[:, None] * np.cos(theta)[None, :]
    P = ndi.map_coordinates(f, [rows, cols], order=1, mode="nearest")
    return P, r, theta


def dp_columns(score, *, alpha=-1.0, max_step=1, closed=False):
    """Best path across the columns of a score array, one row per column (maximised).

    Maximises ``sum_j score[r_j, j] + alpha sum_j |r_{j+1} - r_j|`` with
    ``|r_{j+1} - r_j| <= max_step``; with `closed`, also ``|r_0 - r_last| <= max_step`` and the
    wrap-around term. Ballard & Brown §4.5.2 (Eq. 4.16 with the radius change standing in for
    curvature, Fig. 4.16).

    Parameters
    ----------
    score : (R, K) array_like
    alpha : float
        Smoothness weight (<= 0).
    max_step : int
    closed : bool
        Solve for a closed path (the first and last rows joined like neighbours): one DP per
        starting row, run together as an (R, R) batch.

    Returns
    -------
    rows : (K,) ndarray of int
    value : float

    Examples
    --------
    >>> sc = np.zeros((4, 5)); sc[1, :] = 1; sc[3, 2] = 4
    >>> [(r.tolist(), val) for r, val in (dp_columns(sc, alpha=0.0), dp_columns(sc, alpha=-1.0))]
    [([1, 2, 3, 2, 1], 6.0), ([1, 1, 1, 1, 1], 5.0)]
    """
    S = v.as_float_array(score, "score", ndim=2)
    alpha = v.number(alpha, "alpha")
    max_step = v.integer(max_step, "max_step", min=0)
    v.boolean(closed, "closed")
    R, K = S.shape
    steps = np.arange(-max_step, max_step + 1)
    # F[s, r]: best score of a path that started at row s (closed) and is now at row r
    F = np.diag(S[:, 0]).astype(float) if closed else S[:, 0].copy()[None, :]
    if closed:
        F[~np.eye(R, dtype=bool)] = -np.inf
    back = np.zeros((K,) + F.shape, dtype=int)
    for j in range(1, K):
        cand = np.full((len(steps),) + F.shape, -np.inf)
        for i, d in enumerate(steps):          # arrive at r from r - d
            shifted = np.full(F.shape, -np.inf)
            if d >= 0:
                shifted[:, d:] = F[:, :R - d]
            else:
                shifted[:, :R + d] = F[:, -d:]
            cand[i] = shifted + alpha * abs(d)
        k = np.argmax(cand, axis=0)                   # ties: the most negative step
        back[j] = steps[k]
        F = np.take_along_axis(cand, k[None], axis=0)[0] + S[:, j][None, :]
    if closed:
        r_idx = np.arange(R)
        wrap = np.abs(r_idx[None, :] - r_idx[:, None])     # |r_last - r_start|
        F = np.where(wrap <= max_step, F + alpha * wrap, -np.inf)
    s_best, r_best = np.unravel_index(int(np.argmax(F)), F.shape)
    value = float(F[s_best, r_best])
    rows = [r_best]
    for j in range(K - 1, 0, -1):
        rows.append(rows[-1] - back[j][s_best, rows[-1]])
    return np.array(rows[::-1], dtype=int), value


def dp_closed_contour(f, center, r_max, *, n_theta=180, n_r=None, r_min=1.0, alpha=-0.5,
                      polarity="bright", sigma=1.0):
    """A closed boundary around a cue: DP on the radial derivative of the polar unwrap.

    Ballard & Brown §4.5.2, Fig. 4.16 (tumour boundaries; the cue is a circle, e.g. from
    :func:`cvlib.hough.detect_circles`).

    Parameters
    ----------
    f : (M, N) array_like
    center : (2,) array_like
        The cue's centre (row, col).
    r_max : float
        Search radii up to this (e.g. twice the cue's radius).
    n_theta, n_r, r_min
        The polar grid (:func:`polar_unwrap`).
    alpha : float
        Penalty per pixel of radius change between neighbouring angles, relative to the
        strongest edge response (the score is scaled to a maximum of 1).
    polarity : {'bright', 'dark'}
        Whether the object is brighter (the boundary is where f falls with r) or darker.
    sigma : float
        Gaussian smoothing of the unwrapped image before differentiating (0: none).

    Returns
    -------
    points : (n_theta, 2) ndarray
        The boundary (row, col), one point per angle.
    radii : (n_theta,) ndarray

    Notes
    -----
    Steps: (1) unwrap around the cue; (2) score = minus the radial derivative (for a bright
    object); (3) DP across the angles with ``alpha |r_{j+1} - r_j|`` in place of the curvature
    term, steps of at most one radius bin; (4) close the contour: the last radius must be
    within one bin of the first (one DP per starting radius, solved as a batch).

    Examples
    --------
    >>> rr, cc = np.mgrid[:64, :64]
    >>> f = (np.hypot(rr - 32, cc - 30) < 15).astype(float)
    >>> pts, radii = dp_closed_contour(f, (31, 31), 28)
    >>> bool(np.abs(np.hypot(pts[:, 0] - 32, pts[:, 1] - 30) - 15).max() < 1.5)
    True
    """
    f = v.as_image(f, "f")
    v.choice(polarity, "polarity", ("bright", "dark"))
    sigma = v.positive(sigma, "sigma", strict=False)
    P, r, theta = polar_unwrap(f, center, r_max, n_theta=n_theta, n_r=n_r, r_min=r_min)
    if sigma > 0:
        P = ndi.gaussian_filter(P, sigma, mode=["nearest", "wrap"])
    dP = np.gradient(P, r, axis=0)
    score = -dP if polarity == "bright" else dP
    score = score / max(float(np.abs(score).max()), 1e-12)     # alpha is relative to the best edge
    rows, _ = dp_columns(score, alpha=alpha * (r[1] - r[0]), closed=True)
    radii = r[rows]
    r0, c0 = v.pair(center, "center")
    pts = np.column_stack([r0 + radii * np.sin(theta), c0 + radii * np.cos(theta)])
    return pts, radii

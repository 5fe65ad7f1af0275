"""Closed boundaries by graph search in polar coordinates (Lester's cells, Fig. 4.14).

Ballard & Brown §4.4.3 ("least maximum cost"), Fig. 4.14.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .alternatives import least_max_cost_path

__all__ = ["polar_boundary"]


def polar_boundary(f, center, r_max, *, n_theta=120, r_min=2.0, method="minimax",
                   polarity="bright", sigma=1.0):
    """A closed boundary around a centre: a least-cost path across the polar unwrap.

    Ballard & Brown §4.4.3, Fig. 4.14 (Lester's cell boundaries, with least maximum cost).

    Parameters
    ----------
    f : (M, N) array_like
    center : (2,) array_like
        A point inside the object (row, col).
    r_max, r_min : float
        The radii searched.
    n_theta : int
        Angles (columns of the unwrap).
    method : {'minimax', 'sum'}
        Least maximum node cost (:func:`least_max_cost_path`) or least summed cost.
    polarity : {'bright', 'dark'}
        Whether the object is brighter than its surround.
    sigma : float
        Smoothing of the unwrap before the radial derivative.

    Returns
    -------
    dict
        ``points`` (n_theta, 2) the boundary (row, col); ``radii`` (n_theta,); ``cost`` the node
        costs of the unwrap (n_r, n_theta); ``path`` the path across the doubled unwrap;
        ``stats`` (minimax only): the search record, in doubled-unwrap coordinates.

    Notes
    -----
    Node cost: ``1 - score`` with score the radial derivative (sign by `polarity`) scaled to a
    maximum of 1. Moves go from each angle to the next, changing the radius by at most one
    step. To close the contour the unwrap is laid out twice (0 to 4 pi); the path crosses it
    from any radius to any radius, and its middle 2 pi is the boundary, which no longer depends
    on where the path started.

    Examples
    --------
    >>> rr, cc = np.mgrid[:60, :60]
    >>> f = (np.hypot(rr - 30, cc - 30) < 14).astype(float)
    >>> out = polar_boundary(f, (30, 30), 25)
    >>> bool(np.abs(out["radii"] - 14).max() <= 1.5)
    True
    """
    from scipy import ndimage as ndi
    from ..dynprog.polar import polar_unwrap
    from .search import astar
    v.choice(method, "method", ("minimax", "sum"))
    v.choice(polarity, "polarity", ("bright", "dark"))
    sigma = v.positive(sigma, "sigma", strict=False)
    P, r, theta = polar_unwrap(f, center, r_max, n_theta=n_theta, r_min=r_min)
    if sigma > 0:
        P = ndi.gaussian_filter(P, sigma, mode=["nearest", "wrap"])
    score = -np.gradient(P, axis=0) if polarity == "bright" else np.gradient(P, axis=0)
    score = score / max(float(np.abs(score).max()), 1e-12)
    cost = np.clip(1.0 - score, 0.0, None)
    wide = np.hstack([cost, cost])
    R, K = wide.shape
    stats = None
    if method == "minimax":
        path, _, _, stats = least_max_cost_path(wide, [[i, 0] for i in range(R)],
                                                [[i, K - 1] for i in range(R)], moves="east",
                                                return_stats=True)
    else:
        def succ(node):
            if node == "start":
                return [((i, 0), float(wide[i, 0])) for i in range(R)]
            i, j = node
            if j == K - 1:
                return [("goal", 0.0)]
            return [((i + d, j + 1), float(wide[i + d, j + 1])) for d in (-1, 0, 1)
                    if 0 <= i + d < R]
        nodes, _, _ = astar(succ, "start", "goal")
        path = np.array(nodes[1:-1], dtype=int)
    rows_by_col = np.empty(K, dtype=int)
    rows_by_col[path[:, 1]] = path[:, 0]
    j0 = n_theta // 2
    idx = rows_by_col[j0:j0 + n_theta]
    radii = np.roll(r[idx], j0)                      # column j0 + k is the angle of (j0 + k) % n
    r0, c0 = v.pair(center, "center")
    pts = np.column_stack([r0 + radii * np.sin(theta), c0 + radii * np.cos(theta)])
    return {"points": pts, "radii": radii, "cost": cost, "path": path, "stats": stats,
            "r": r, "theta": theta}

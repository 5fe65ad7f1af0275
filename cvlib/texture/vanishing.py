"""Vanishing points by Kender's two-stage Hough transform, and the plane they give (§6.5).

Line segments (x, y, dx, dy) - a point and the *gradient* g = (dx, dy), i.e. the line's normal -
map to the line parameters (r, theta) (Eqs. 6.14-6.15), or to the foot of the perpendicular
``a = (g . x / |g|^2) g`` (Eq. 6.16). Collinear segments give one point; lines through a
vanishing point x_v give points on the circle with diameter 0-x_v. The inversion
``b = k a / |a|^2`` turns that circle into the straight line ``b . x_v = k``, which a second
Hough stage finds (Eqs. 6.17-6.19); a vanishing point at infinity gives a line through the
origin, r' = 0. Two vanishing points on one plane give its orientation (Fig. 6.24c).

Frames: the camera frame of :func:`cvlib.geometry.rc_to_xy` (x right, y up, origin at the
image centre). A segment array is ``(N, 4)``: centre (x, y) and gradient (dx, dy), whose length
is used as the segment's length (weight).

Ballard & Brown §6.5, Eqs. 6.14-6.19, Figs. 6.24-6.28.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..edges.operators import nonmax_suppression, sobel
from ..geometry import image_center
from ..hough import hough_lines, line_peaks
from ..regions import blob_colouring

__all__ = ["segments_to_rtheta", "segment_endpoints", "line_through", "invert_rtheta",
           "hough_points", "vanishing_points", "segments_from_edges"]


def _segments(seg, name="segments"):
    s = v.as_float_array(seg, name, ndim=2)
    if s.shape[1] != 4:
        raise ValueError(f"`{name}` must have shape (N, 4) (x, y, dx, dy), got shape {s.shape}")
    if np.any(np.hypot(s[:, 2], s[:, 3]) == 0):
        raise ValueError(f"`{name}` has a zero gradient (dx, dy) = (0, 0)")
    return s


def segments_to_rtheta(segments):
    """First Hough stage: each segment's line as (r, theta) and as the foot point a.

    Ballard & Brown §6.5, Eqs. 6.14-6.16, Figs. 6.26-6.27.

    Parameters
    ----------
    segments : (N, 4) array_like
        ``(x, y, dx, dy)``: a point on the line and its gradient (normal) g.

    Returns
    -------
    r : (N,) ndarray
        Signed distance ``(dx x + dy y) / |g|`` (Eq. 6.14).
    theta : (N,) ndarray
        Normal direction in [0, pi) (Eq. 6.15 with atan2; g is flipped, with r, into that
        range).
    a : (N, 2) ndarray
        ``(g . x / |g|^2) g`` (Eq. 6.16), the foot of the perpendicular from the origin: the
        Cartesian form of (r, theta), unchanged when g is scaled or negated.

    Notes
    -----
    The book writes theta = tan^-1(dy/dx), which loses the quadrant; atan2 with theta folded
    into [0, pi) and a signed r is unambiguous. (dx, dy) is the *normal* of the line, not its
    direction: the equations only make sense read that way.

    Examples
    --------
    >>> r, t, a = segments_to_rtheta([[3.0, 5.0, 0.0, -2.0]])   # the line y = 5
    >>> float(r[0]), round(float(np.degrees(t[0])), 6), (a[0] + 0.0).tolist()
    (5.0, 90.0, [0.0, 5.0])
    """
    s = _segments(segments)
    g = s[:, 2:]
    norm2 = np.sum(g ** 2, axis=1)
    dot = np.sum(g * s[:, :2], axis=1)
    r = dot / np.sqrt(norm2)
    theta = np.arctan2(g[:, 1], g[:, 0])
    flip = (theta < 0) | (theta >= np.pi)
    theta = np.where(flip, theta + np.pi, theta) % np.pi
    r = np.where(flip, -r, r)
    a = (dot / norm2)[:, None] * g
    return r, theta, a


def segment_endpoints(segments):
    """Endpoints ``(N, 2, 2)`` in (x, y) of segments whose gradient length is their length.

    Ballard & Brown §6.5, Fig. 6.25.

    Examples
    --------
    >>> segment_endpoints([[0.0, 0.0, 0.0, 4.0]]).tolist()
    [[[2.0, 0.0], [-2.0, 0.0]]]
    """
    s = _segments(segments)
    g = s[:, 2:]
    t = np.column_stack([g[:, 1], -g[:, 0]]) / 2
    return np.stack([s[:, :2] + t, s[:, :2] - t], axis=1)


def line_through(points) -> np.ndarray:
    """The total-least-squares line through points, as a segment ``(x, y, dx, dy)``.

    The centre is the points' mean, (dx, dy) the line's normal scaled to the points' extent
    along the line. Used to turn a row of texel centres into a line (Fig. 6.24c).
    Ballard & Brown §6.5, Fig. 6.24.

    Examples
    --------
    >>> (np.round(line_through([[0.0, 1.0], [2.0, 1.0], [4.0, 1.0]]), 6) + 0.0).tolist()
    [2.0, 1.0, 0.0, 4.0]
    """
    pts = v.as_points(points, "points", min_count=2)
    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre)
    t = vt[0]
    proj = (pts - centre) @ t
    normal = np.array([-t[1], t[0]])
    if normal[1] < 0 or (normal[1] == 0 and normal[0] < 0):
        normal = -normal
    return np.concatenate([centre, (proj.max() - proj.min()) * normal])


def invert_rtheta(a, k: float):
    """The k/r inversion ``b = k a / |a|^2``: polar (r, theta) -> (k / r, theta).

    It maps the circle through the origin on which lines through x_v lie onto the straight line
    ``b . x_v = k`` (perpendicular to x_v, at distance k / |x_v|). Ballard & Brown §6.5,
    Fig. 6.28.

    Examples
    --------
    >>> invert_rtheta([[2.0, 0.0], [0.0, -4.0]], 8.0).tolist()
    [[4.0, 0.0], [0.0, -2.0]]
    """
    pts = v.as_points(a, "a")
    k = v.positive(k, "k")
    norm2 = np.sum(pts ** 2, axis=1)
    if np.any(norm2 == 0):
        raise ValueError("`a` contains the origin (a line through the origin); drop it first")
    return k * pts / norm2[:, None]


def hough_points(points, n_theta: int = 360, n_r: int = 401, r_max=None, weights=None):
    """Second Hough stage: each point votes along ``x cos t + y sin t = r`` (Eq. 6.17).

    Ballard & Brown §6.5, Eq. 6.17, Fig. 6.28 (the line Hough of §4.3 on points).

    Parameters
    ----------
    points : (N, 2) array_like
    n_theta : int
        Bins over theta in [0, pi).
    n_r : int
        Bins over r in [-r_max, r_max] (odd, so that r = 0 is a bin centre).
    r_max : float, optional
        Default: the largest |point|.
    weights : (N,) array_like, optional

    Returns
    -------
    acc : (n_r, n_theta) ndarray
    thetas : (n_theta,) ndarray
    rs : (n_r,) ndarray
        Bin centres.

    Notes
    -----
    The line Hough transform of Chapter 4 applied to points: :func:`cvlib.hough.hough_lines`
    does the voting (``rho = x cos t + y sin t``, each point's sinusoid rounded to the nearest
    rho bin), on the grid of Eq. 6.17's b points: theta in [0, pi) and an odd number of rho bins
    over [-r_max, r_max], so that r = 0 (a vanishing point at infinity) is a bin centre.

    Examples
    --------
    >>> acc, thetas, rs = hough_points([[1.0, 2.0], [3.0, 2.0], [-4.0, 2.0]], n_theta=4, n_r=9,
    ...                                r_max=4)
    >>> r, t = np.unravel_index(np.argmax(acc), acc.shape)
    >>> float(rs[r]), float(np.degrees(thetas[t]))
    (2.0, 90.0)
    """
    pts = v.as_points(points, "points", min_count=0)
    n_theta = v.integer(n_theta, "n_theta", min=1)
    n_r = v.odd(n_r, "n_r", min=3)
    w = np.ones(len(pts)) if weights is None else v.as_float_array(weights, "weights", ndim=1)
    if len(w) != len(pts):
        raise ValueError(f"`weights` must have one entry per point ({len(pts)}), got {len(w)}")
    if r_max is None:
        r_max = float(np.max(np.linalg.norm(pts, axis=1))) if len(pts) else 1.0
    r_max = v.positive(r_max, "r_max") if r_max > 0 else 1.0
    thetas = np.arange(n_theta) * np.pi / n_theta
    # cvlib.hough takes (row, col) points and rho = col cos t + row sin t: pass (y, x).
    acc, _, rs = hough_lines(points=pts[:, ::-1], theta=thetas, weights=w,
                             rho=np.linspace(-r_max, r_max, n_r))
    return acc, thetas, rs


def vanishing_points(segments, k=None, n_peaks: int = 2, refine: bool = True, rho_min=None,
                     eps_r: float = 1.0, n_theta: int = 360, n_r: int = 401) -> dict:
    """Vanishing points of line segments by the two-stage Hough transform (Eqs. 6.14-6.19).

    Ballard & Brown §6.5, Eqs. 6.14-6.19, Figs. 6.27-6.28.

    Parameters
    ----------
    segments : (N, 4) array_like
        ``(x, y, dx, dy)`` in the camera frame; ``|(dx, dy)|`` weights the vote.
    k : float, optional
        Inversion constant; default ``rho^2`` with rho the largest distance of a segment from
        the origin, so that the b points have a range like the image's (the book gives none).
    n_peaks : int
        Number of vanishing points wanted.
    refine : bool
        Refine each peak by least squares on the b points that voted for it.
    rho_min : float, optional
        Nearest vanishing point to be detected (default ``sqrt(k) / 4``); sets the second
        stage's range ``r_max = k / rho_min``.
    eps_r : float
        Segments whose line passes within eps_r of the origin are dropped (the inversion is
        singular there).
    n_theta, n_r : int
        Second-stage bins (n_r odd, so r' = 0 is a bin centre).

    Returns
    -------
    dict
        ``points`` (n, 2): the vanishing points, or unit directions for points at infinity;
        ``at_infinity`` (n,) bool; ``peaks`` (n, 2): (r', theta'); ``members``: indices of the
        segments that voted for each; and ``r, theta, a, b, acc, thetas, rs, k`` for plotting.

    Notes
    -----
    Steps: (1) segments -> a (Eq. 6.16); (2) ``b = k a / |a|^2``; (3) every b votes along its
    sinusoid (Eq. 6.17); (4) peaks with non-maximum suppression; (5) a peak (r', theta') is the
    vanishing point ``x_v = (k / r') (cos theta', sin theta')`` (Eqs. 6.18-6.19); refined by
    solving ``b_i . x_v = k`` over the b points within 1.5 bins of the peak's line. A peak at
    r' ~ 0 (within 1.5 bins) is a vanishing point at infinity: its direction u is the normal of
    the line through the origin fitted to those b's (the b-system is singular there). The book's
    "vanishing points at infinity are projected into the origin" means onto r' = 0.

    Examples
    --------
    >>> xv = np.array([300.0, -120.0])
    >>> angles = np.linspace(0.2, 2.8, 12)
    >>> p = xv + 200 * np.column_stack([np.cos(angles), np.sin(angles)])  # points on 12 lines
    >>> d = (p - xv) / np.linalg.norm(p - xv, axis=1)[:, None]
    >>> seg = np.column_stack([p, -d[:, 1], d[:, 0]])
    >>> np.round(vanishing_points(seg, n_peaks=1)["points"][0], 6).tolist()
    [300.0, -120.0]
    """
    s = _segments(segments)
    n_peaks = v.integer(n_peaks, "n_peaks", min=1)
    v.boolean(refine, "refine")
    eps_r = v.positive(eps_r, "eps_r", strict=False)
    r, theta, a = segments_to_rtheta(s)
    keep = np.abs(r) > eps_r
    if keep.sum() < 2:
        raise ValueError("fewer than two segments whose lines miss the origin by `eps_r`")
    if k is None:
        k = float(np.max(np.linalg.norm(s[:, :2], axis=1))) ** 2
    k = v.positive(k, "k")
    rho_min = np.sqrt(k) / 4 if rho_min is None else v.positive(rho_min, "rho_min")
    b = np.full_like(a, np.nan)
    b[keep] = invert_rtheta(a[keep], k)
    w = np.hypot(s[:, 2], s[:, 3])
    acc, thetas, rs = hough_points(b[keep], n_theta, n_r, r_max=k / rho_min, weights=w[keep])
    step = rs[1] - rs[0]
    # Step 4: cvlib.hough.line_peaks (its suppression wraps theta with r -> -r).
    _, found_t, found_r = line_peaks(acc, thetas, rs, min_distance=max(2, n_r // 100),
                                     min_angle=max(2, n_theta // 36), threshold=0,
                                     num_peaks=n_peaks)
    idx = np.nonzero(keep)[0]
    points, infinite, peaks, members = [], [], [], []
    for rp, tp in zip(found_r, found_t):
        u = np.array([np.cos(tp), np.sin(tp)])
        near = idx[np.abs(b[keep] @ u - rp) <= 1.5 * step]
        at_inf = abs(rp) <= 1.5 * step
        if at_inf:
            # b . u = 0: the b's lie on a line through the origin, whose normal u is the
            # common image direction of the (parallel) lines.
            direction = u
            if refine and len(near) >= 2:
                direction = np.linalg.svd(b[near] * np.sqrt(w[near])[:, None])[2][1]
            if direction[0] < 0 or (direction[0] == 0 and direction[1] < 0):
                direction = -direction
            points.append(direction)
        else:
            xv = (k / rp) * u
            if refine and len(near) >= 2:
                W = np.sqrt(w[near])
                xv = np.linalg.lstsq(b[near] * W[:, None], k * W, rcond=None)[0]
            points.append(xv)
        infinite.append(bool(at_inf))
        peaks.append((float(rp), float(tp)))
        members.append(near)
    return {"points": np.array(points).reshape(-1, 2), "at_infinity": np.array(infinite),
            "peaks": np.array(peaks).reshape(-1, 2), "members": members, "r": r,
            "theta": theta, "a": a, "b": b, "acc": acc, "thetas": thetas, "rs": rs, "k": k}
def segments_from_edges(f, sigma: float = 1.0, threshold: float = 0.2, min_len: int = 5,
                        n_bins: int = 16) -> np.ndarray:
    """Line segments with their gradients from an image, for the two-stage Hough (Fig. 6.25).

    Ballard & Brown §6.5, Fig. 6.25 (window edges "processed with an edge operator").

    Parameters
    ----------
    f : (H, W) array_like
    sigma : float
        Gaussian smoothing before the Sobel operator.
    threshold : float
        Edge pixels need a gradient magnitude above this fraction of the maximum.
    min_len : int
        Fewest pixels in a segment.
    n_bins : int
        Orientation bins (mod pi) used to split edge chains into straight pieces.

    Returns
    -------
    (N, 4) ndarray
        ``(x, y, dx, dy)`` in the camera frame: the segment's centre and its mean gradient
        direction scaled to the segment's length.

    Notes
    -----
    Steps: (1) ``cvlib.edges.sobel`` of the smoothed image; (2) non-maximum suppression across
    the edge (:func:`cvlib.edges.nonmax_suppression`) and the threshold; (3) edge pixels
    grouped by orientation bin and 8-connectivity, the components labelled by the blob
    colouring of Chapter 5 (:func:`cvlib.regions.blob_colouring`, Algorithm 5.1); (4) each
    group's principal axis (PCA) gives the line, its extent the length. Edge-derived segments
    are much noisier than exact ones, so vanishing points from them are good to a few degrees
    at best.

    Examples
    --------
    >>> f = np.zeros((40, 40)); f[:, 20:] = 1.0            # one vertical edge
    >>> seg = segments_from_edges(f)
    >>> len(seg), bool(abs(seg[0, 0]) <= 0.5), bool(abs(seg[0, 3]) < 1e-6 < seg[0, 2]), float(seg[0, 2])
    (1, True, True, 40.0)
    """
    f = v.as_image(f, "f", min_shape=(3, 3))
    sigma = v.positive(sigma, "sigma", strict=False)
    threshold = v.in_range(threshold, "threshold", 0, 1)
    min_len = v.integer(min_len, "min_len", min=2)
    n_bins = v.integer(n_bins, "n_bins", min=2)
    g = ndi.gaussian_filter(f, sigma) if sigma > 0 else f
    # Step 1: gradient (gx along columns, gy along rows, rows down).
    gx, gy = sobel(g)
    mag = np.hypot(gx, gy)
    if mag.max() == 0:
        return np.zeros((0, 4))
    # Step 2: thin across the edge (cvlib.edges.nonmax_suppression) and threshold.
    ang = np.arctan2(gy, gx)
    edge = nonmax_suppression(mag, ang, threshold * mag.max())
    # Step 3: split by orientation and connectivity.
    orient = np.floor(np.mod(ang, np.pi) / np.pi * n_bins).astype(int) % n_bins
    cr, cc = image_center(f.shape)
    out = []
    for k in range(n_bins):
        # neighbouring bins join, so a segment on a bin border is not cut in two
        sel = edge & ((orient == k) | (orient == (k + 1) % n_bins))
        lab = blob_colouring(sel, connectivity=8)
        for j in range(1, int(lab.max()) + 1):
            rr, cc_ = np.nonzero(lab == j)
            if len(rr) < min_len or not np.any(orient[rr, cc_] == k):
                continue
            # keep each group once: in the bin holding the majority of its pixels
            if np.mean(orient[rr, cc_] == k) < 0.5:
                continue
            # Step 4: principal axis.
            x, y = cc_ - cc, cr - rr
            pts = np.column_stack([x, y])
            centre = pts.mean(axis=0)
            _, _, vt = np.linalg.svd(pts - centre)
            t = vt[0]
            proj = (pts - centre) @ t
            length = proj.max() - proj.min() + 1
            normal = np.array([-t[1], t[0]])
            mean_grad = np.array([gx[rr, cc_].sum(), -gy[rr, cc_].sum()])   # y up
            if normal @ mean_grad < 0:
                normal = -normal
            centre = centre + t * (proj.max() + proj.min()) / 2
            out.append([centre[0], centre[1], *(length * normal)])
    return np.array(out).reshape(-1, 4)

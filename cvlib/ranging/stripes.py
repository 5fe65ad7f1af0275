"""Sensing range by light striping (§2.3.2): triangulation, stripe segmentation, surfaces.

Light striping uses the book's camera (viewpoint V = (0, 0, f), image plane z = 0, scene at
z < 0; see :mod:`cvlib.ranging.raycast`). A light plane n . X = c is known; each image point p on the
stripe defines the line of sight X(t) = V + t (p - V), which meets the plane at one point unless
the line is parallel to it or V lies in the plane.

Spot ranging is in :mod:`cvlib.ranging.spot`, ultrasound in :mod:`cvlib.ranging.ultrasound`.

Ballard & Brown §2.3.2 ("Light Striping"), Fig. 2.25.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..sampling.grids import label
from .raycast import camera_rays, cast

__all__ = ["stripe_triangulate", "render_stripes", "stripe_centres", "stripe_points",
           "segment_stripes",
           "fit_plane", "group_surfaces"]

def stripe_triangulate(img_pts, f: float, plane_n, plane_c) -> np.ndarray:
    """3-D points where the lines of sight through image points meet a light plane.

    Parameters
    ----------
    img_pts : (..., 2) array_like
        Image-plane coordinates (x', y') (y up).
    f : float
        Focal length; the viewpoint is (0, 0, f).
    plane_n : (3,) array_like
        Normal of the light plane n . X = c.
    plane_c : float

    Returns
    -------
    (..., 3) ndarray
        X = V + t (p - V) with t = (c - n.V) / (n.(p - V)); NaN where the line of sight is
        parallel to the plane.

    Notes
    -----
    If the viewpoint lies in the light plane (n.V = c), every line of sight through the
    stripe lies in the plane too and depth is undetermined: a ValueError.

    Ballard & Brown §2.3.2 ("Light Striping"), Fig. 2.25(a).

    Examples
    --------
    >>> stripe_triangulate([0.0, 0.0], 1.0, [0, 0, 1.0], -4.0).tolist()
    [0.0, 0.0, -4.0]
    """
    p = v.as_float_array(img_pts, "img_pts")
    if p.shape[-1] != 2:
        raise ValueError(f"`img_pts` must have shape (..., 2), got shape {p.shape}")
    f = v.positive(f, "f")
    n = v.as_float_array(plane_n, "plane_n", shape=(3,))
    c = v.number(plane_c, "plane_c")
    if np.linalg.norm(n) == 0:
        raise ValueError("`plane_n` must be a nonzero vector")
    V = np.array([0.0, 0.0, f])
    if abs(n @ V - c) < 1e-12 * max(1.0, abs(c)):
        raise ValueError("the viewpoint lies in the light plane: depth is undetermined")
    d = np.concatenate([p, np.full(p.shape[:-1] + (1,), -f)], axis=-1)   # p - V
    denom = d @ n
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(np.abs(denom) > 1e-15, (c - n @ V) / denom, np.nan)
    return V + t[..., None] * d


def _planes(plane_n, offsets):
    n = v.as_float_array(plane_n, "plane_n", shape=(3,))
    if np.linalg.norm(n) == 0:
        raise ValueError("`plane_n` must be a nonzero vector")
    c = v.as_float_array(offsets, "offsets", ndim=1)
    return n / np.linalg.norm(n), c / np.linalg.norm(n)


def render_stripes(polygons, f: float, shape, pixel_size: float, plane_n, offsets,
                   light_dir, width: float = 0.02) -> dict:
    """Image a scene lit by a family of parallel light planes n . X = c_k.

    The light travels along `light_dir` (in the planes). A pixel shows stripe k if the surface
    point it sees is within width/2 of plane k and the light reaches that point (no other
    surface between it and the source): only points seen by both camera and projector count.

    Returns
    -------
    dict
        ``stripe`` (M, N) int: stripe index or -1; ``points`` (M, N, 3): the surface point
        seen by each pixel (NaN for a miss); ``face`` (M, N) int: polygon seen (-1 none);
        ``shadow`` (M, N) bool: seen by the camera but not lit.

    Ballard & Brown §2.3.2, Fig. 2.25(b).

    Examples
    --------
    >>> from cvlib.ranging.raycast import quad
    >>> ground = [quad([-5, -5, -3], [10, 0, 0], [0, 10, 0])]
    >>> r = render_stripes(ground, 1.0, (9, 9), 0.2, [1, 0, 0], [0.0], [0, 0, -1.0], 0.3)
    >>> r["stripe"][4].tolist()
    [-1, -1, -1, -1, 0, -1, -1, -1, -1]
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, name: v.integer(x, name, min=1))
    n, c = _planes(plane_n, offsets)
    light = v.as_float_array(light_dir, "light_dir", shape=(3,))
    if abs(light @ n) > 1e-9 * np.linalg.norm(light):
        raise ValueError("`light_dir` must lie in the light planes (perpendicular to plane_n)")
    width = v.positive(width, "width")
    origin, dirs = camera_rays((rows, cols), f, pixel_size)
    t, face = cast(origin, dirs, polygons)
    hit = face >= 0
    X = np.full((rows * cols, 3), np.nan)
    X[hit] = origin + t[hit, None] * dirs[hit]
    # shadow rays toward the source: anything hit before t = inf blocks the light
    back = -light / np.linalg.norm(light)
    ts, _ = cast(X[hit], np.broadcast_to(back, (hit.sum(), 3)), polygons, t_min=1e-7)
    lit = np.zeros(rows * cols, bool)
    lit[hit] = np.isinf(ts)
    s = X @ n
    k = np.argmin(np.abs(s[:, None] - c[None, :]), axis=1)
    on = hit & lit & (np.abs(s - c[k]) < width / 2)
    stripe = np.where(on, k, -1)
    return {"stripe": stripe.reshape(rows, cols), "points": X.reshape(rows, cols, 3),
            "face": face.reshape(rows, cols), "shadow": (hit & ~lit).reshape(rows, cols)}


def stripe_centres(stripe, along: str = "col"):
    """The centre line of every stripe: the mean position of each run of stripe pixels.

    A real striper finds the stripe's peak across the stripe to sub-pixel accuracy; the mean
    position of the lit run is that estimate for a flat-topped stripe.

    Parameters
    ----------
    stripe : (M, N) int array_like
        Stripe index per pixel, -1 where dark (from :func:`render_stripes`).
    along : {'col', 'row'}
        'col': scan every column (stripes running across the image, the default);
        'row': scan every row (stripes running down the image).

    Returns
    -------
    rc : (K, 2) ndarray
        (row, column) of each centre, fractional across the stripe.
    ids : (K,) int ndarray
        Stripe index of each centre.

    Ballard & Brown §2.3.2, Fig. 2.25(b).

    Examples
    --------
    >>> rc, ids = stripe_centres(np.array([[-1, 0, 0, -1, 1]]), along="row")
    >>> rc.tolist(), ids.tolist()
    ([[0.0, 1.5], [0.0, 4.0]], [0, 1])
    """
    s = v.as_array(stripe, "stripe", ndim=2, dtype_kind="iu")
    v.choice(along, "along", ("col", "row"))
    lines = s.T if along == "col" else s
    rc, ids = [], []
    for k, line in enumerate(lines):
        pos = np.flatnonzero(line >= 0)
        if pos.size == 0:
            continue
        cuts = np.flatnonzero((np.diff(pos) > 1) | (np.diff(line[pos]) != 0)) + 1
        for run in np.split(pos, cuts):
            rc.append((run.mean(), k) if along == "col" else (k, run.mean()))
            ids.append(line[run[0]])
    return np.array(rc, dtype=float).reshape(-1, 2), np.array(ids, dtype=np.int64)


def stripe_points(rc, ids, shape, f: float, pixel_size: float, plane_n, offsets) -> np.ndarray:
    """Triangulate stripe centres, each with the light plane of its own stripe.

    Parameters
    ----------
    rc : (K, 2) array_like
        (row, col) positions, fractional columns allowed.
    ids : (K,) int array_like
        Stripe index (which plane) of each position.
    shape : (int, int)
        Image shape (the principal point is its centre).

    Returns
    -------
    (K, 3) ndarray

    Ballard & Brown §2.3.2, Fig. 2.25.

    Examples
    --------
    >>> pts = stripe_points([[0, 1]], [0], (1, 2), 1.0, 1.0, [1, 0, 0], [0.25])
    >>> np.round(pts, 3).tolist()
    [[0.25, 0.0, 0.5]]
    """
    p = v.as_points(rc, "rc", min_count=0)
    k = v.as_array(ids, "ids", shape=(len(p),), dtype_kind="iu", nonempty=False)
    rows, cols = v.pair(shape, "shape", kind=lambda x, name: v.integer(x, name, min=1))
    pitch = v.positive(pixel_size, "pixel_size")
    n, c = _planes(plane_n, offsets)
    if len(k) and (k.min() < 0 or k.max() >= c.size):
        raise ValueError(f"`ids` must index the {c.size} light planes")
    xy = np.column_stack([(p[:, 1] - (cols - 1) / 2) * pitch, ((rows - 1) / 2 - p[:, 0]) * pitch])
    out = np.empty((len(p), 3))
    for stripe in np.unique(k):
        sel = k == stripe
        out[sel] = stripe_triangulate(xy[sel], f, n, c[stripe])
    return out


def _split_chain(points, idx, tol, out, counter):
    """Recursively cut a 3-D polyline where it leaves its chord by more than tol."""
    a, b = points[idx[0]], points[idx[-1]]
    chord = b - a
    length = np.linalg.norm(chord)
    if len(idx) > 2 and length > 0:
        dev = np.linalg.norm(np.cross(points[idx] - a, chord / length), axis=1)
        worst = int(np.argmax(dev))
        if dev[worst] > tol:
            _split_chain(points, idx[:worst + 1], tol, out, counter)
            _split_chain(points, idx[worst:], tol, out, counter)
            return
    counter[0] += 1
    out[idx] = counter[0]


def segment_stripes(stripe, rc, ids, points, tol: float = 0.05, along: str = "col"):
    """Cut every stripe into straight 3-D pieces: at breaks in the image, and at creases.

    A stripe on one plane is a straight 3-D segment (light plane meets surface plane). First
    each stripe is split into its 8-connected pieces in the image (a depth discontinuity breaks
    it, Fig. 2.25c); then the centres of each piece, ordered along the stripe, are split
    recursively where the 3-D polyline strays more than `tol` from its chord (an orientation
    discontinuity, such as a crease).

    Parameters
    ----------
    stripe : (M, N) int array_like
        Stripe image (from :func:`render_stripes`).
    rc, ids : (K, 2), (K,) array_like
        Stripe centres and their stripe indices (from :func:`stripe_centres`).
    points : (K, 3) array_like
        The triangulated centres (from :func:`stripe_points`).
    tol : float
        Largest deviation from a straight line, in scene units.
    along : {'col', 'row'}
        As in :func:`stripe_centres`.

    Returns
    -------
    (K,) int ndarray
        Piece number (1, 2, ...) of each centre.

    Ballard & Brown §2.3.2, Fig. 2.25(c).

    Examples
    --------
    >>> img = np.zeros((1, 5), int)
    >>> pts = [[0, 0, -1.0], [1, 0, -1.0], [2, 0, -1.0], [3, 1, -1.0], [4, 2, -1.0]]
    >>> rc = [[0, c] for c in range(5)]
    >>> segment_stripes(img, rc, [0] * 5, pts, tol=0.1).tolist()  # the kink starts piece 2
    [1, 1, 2, 2, 2]
    """
    s = v.as_array(stripe, "stripe", ndim=2, dtype_kind="iu")
    p = v.as_points(rc, "rc")
    k = v.as_array(ids, "ids", shape=(len(p),), dtype_kind="iu")
    X = v.as_points(points, "points", dim=3)
    if len(X) != len(p):
        raise ValueError(f"`points` must have one row per centre ({len(p)}), got {len(X)}")
    tol = v.positive(tol, "tol")
    v.choice(along, "along", ("col", "row"))
    a = 1 if along == "col" else 0
    pix = np.clip(np.round(p).astype(int), 0, np.array(s.shape) - 1)
    out = np.zeros(len(p), dtype=np.int64)
    counter = [0]
    for stripe_id in np.unique(k):
        lab, _ = label(s == stripe_id, 8)
        comp = lab[pix[:, 0], pix[:, 1]]
        for piece in np.unique(comp[k == stripe_id]):
            members = np.flatnonzero((k == stripe_id) & (comp == piece))
            members = members[np.argsort(p[members, a], kind="stable")]
            _split_chain(X, members, tol, out, counter)
    return out


def fit_plane(points):
    """Least-squares plane n . X = c through 3-D points (SVD), and the rms distance to it.

    Returns
    -------
    n : (3,) ndarray
        Unit normal (sign: c >= 0).
    c : float
    rms : float

    Ballard & Brown §2.3.2 (grouping stripes into surfaces, Fig. 2.25d).

    Examples
    --------
    >>> n, c, rms = fit_plane([[0, 0, 1.0], [1, 0, 1.0], [0, 1, 1.0]])
    >>> np.round(n, 12).tolist(), round(c, 12), round(rms, 12)
    ([0.0, 0.0, 1.0], 1.0, 0.0)
    """
    p = v.as_points(points, "points", dim=3, min_count=3)
    centre = p.mean(axis=0)
    _, sv, vt = np.linalg.svd(p - centre, full_matrices=False)
    n = vt[-1]
    c = float(n @ centre)
    if c < 0:
        n, c = -n, -c
    return n, c, float(sv[-1] / np.sqrt(len(p)))


def group_surfaces(points, pieces, stripe_ids, tol: float = 0.03, angle_tol: float = 0.05,
                   min_points: int = 8):
    """Group stripe pieces into planar surfaces (Fig. 2.25d).

    The light planes are parallel, so every stripe piece on one plane surface is a segment with
    the same 3-D direction (surface normal x light-plane normal). Two pieces of *different*
    stripes, each with at least `min_points` points, belong to one surface if their directions
    differ by less than `angle_tol` radians and one plane fits both within `tol` (rms);
    surfaces are the connected groups of that relation. (Pieces of one stripe are always
    coplanar, since they lie in the same light plane, so they are not compared.) Shorter pieces
    then join the surface whose plane fits them within `tol`, or stay unassigned (-1).

    Parameters
    ----------
    points : (K, 3) array_like
        Triangulated points.
    pieces : (K,) int array_like
        Piece label of each point (from :func:`segment_stripes`).
    stripe_ids : (K,) int array_like
        Stripe of each point.

    Returns
    -------
    (K,) int ndarray
        Surface number (0, 1, ...; largest surface first) of each point, -1 if unassigned.

    Ballard & Brown §2.3.2, Fig. 2.25(d).

    Examples
    --------
    >>> pts = [[x, y, -1.0] for y in (0, 1) for x in range(8)]
    >>> group_surfaces(pts, [1] * 8 + [2] * 8, [0] * 8 + [1] * 8).tolist() == [0] * 16
    True
    """
    p = v.as_points(points, "points", dim=3)
    pc = v.as_array(pieces, "pieces", shape=(len(p),), dtype_kind="iu")
    sid = v.as_array(stripe_ids, "stripe_ids", shape=(len(p),), dtype_kind="iu")
    tol = v.positive(tol, "tol")
    angle_tol = v.positive(angle_tol, "angle_tol")
    min_points = v.integer(min_points, "min_points", min=2)
    names, sizes = np.unique(pc, return_counts=True)
    long = names[sizes >= min_points]
    direction = {k: np.linalg.svd(p[pc == k] - p[pc == k].mean(0))[2][0] for k in long}
    stripe_of = {k: sid[pc == k][0] for k in names}
    parent = {k: k for k in long}

    def root(k):
        while parent[k] != k:
            k = parent[k]
        return k
    for i, a in enumerate(long):
        for b in long[i + 1:]:
            if stripe_of[a] == stripe_of[b] or root(a) == root(b):
                continue
            angle = np.arccos(min(1.0, abs(direction[a] @ direction[b])))
            if angle < angle_tol and fit_plane(p[(pc == a) | (pc == b)])[2] < tol:
                parent[root(b)] = root(a)
    groups = {}
    for k in long:
        groups.setdefault(root(k), []).append(k)
    order = sorted(groups.values(), key=lambda g: -np.isin(pc, g).sum())
    out = np.full(len(p), -1, dtype=np.int64)
    planes = []
    for number, members in enumerate(order):
        sel = np.isin(pc, members)
        out[sel] = number
        n, c, _ = fit_plane(p[sel]) if sel.sum() >= 3 else (None, None, None)
        planes.append((n, c))
    for k in names[sizes < min_points]:
        sel = pc == k
        fits = [np.sqrt(np.mean((p[sel] @ n - c) ** 2)) if n is not None else np.inf
                for n, c in planes]
        if fits and min(fits) < tol:
            out[sel] = int(np.argmin(fits))
    return out

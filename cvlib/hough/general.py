"""The generalised Hough transform: an R-table for arbitrary shapes, with rotation and scale.

An R-table maps the gradient orientation phi at a model boundary point to the displacements
``d = ref - p`` from that point to a reference point. An image edge point x with orientation
phi then votes for the reference points ``x + d`` of its table entry (Algorithm 4.3). Rotation
theta and scale S are two more accumulator axes: the table is read at ``phi - theta`` and each d
is rotated by theta and scaled by S. Displacements are stored as (d_row, d_col) floats; angles
are in the (x = col, y = row) plane, so a positive theta turns the shape clockwise on screen.

Ballard & Brown §4.3.4, Algorithm 4.3, Fig. 4.8, Table 4.1, Fig. 4.9.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import _validate as v
from ..geometry import round_half_away
from .lines import edge_points

__all__ = ["RTable", "orientation_bin", "build_rtable", "generalized_hough", "place_model"]


def orientation_bin(phi, n_bins):
    """The R-table bin of gradient angle(s) phi: ``floor((phi + pi) / (2 pi) * n_bins) % n_bins``.

    Ballard & Brown §4.3.4, Table 4.1 (the row index phi_i).

    Examples
    --------
    >>> orientation_bin([-np.pi, 0.0, np.pi - 1e-9], 4).tolist()
    [0, 2, 3]
    """
    n_bins = v.integer(n_bins, "n_bins", min=1)
    phi = np.asarray(phi, dtype=float)
    return (np.floor((phi + np.pi) / (2 * np.pi) * n_bins).astype(np.int64)) % n_bins


@dataclass
class RTable:
    """An R-table (Table 4.1): per orientation bin, the displacements to the reference point.

    Attributes
    ----------
    n_bins : int
        Orientation bins over [-pi, pi).
    entries : list of (n_k, 2) ndarray
        ``entries[k]``: displacements ``d = ref - p`` (d_row, d_col) of the model boundary
        points p whose gradient falls in bin k.
    ref : (2,) ndarray
        The reference point (row, col) in the model's frame.
    points : (n, 2) ndarray
        The model boundary points (row, col), for drawing the detected shape.
    """
    n_bins: int
    entries: list
    ref: np.ndarray
    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    def counts(self):
        """Number of displacements in each bin, ``(n_bins,)``."""
        return np.array([len(e) for e in self.entries])

    def as_table(self, n_show=3):
        """Table 4.1 as rows: bin centre (degrees), count, the first `n_show` (r, alpha) pairs.

        Ballard & Brown §4.3.4, Table 4.1. Only non-empty bins are listed; alpha is the angle of
        the vector from the boundary point to the reference point (degrees, clockwise on screen).
        """
        n_show = v.integer(n_show, "n_show", min=0)
        rows = []
        width = 360.0 / self.n_bins
        for k, e in enumerate(self.entries):
            if len(e) == 0:
                continue
            centre = -180.0 + (k + 0.5) * width
            pairs = [f"({np.hypot(dr, dc):.1f}, {np.degrees(np.arctan2(dr, dc)):.0f})"
                     for dr, dc in e[:n_show]]
            rows.append([f"{centre:.1f}", len(e), " ".join(pairs) + (" ..." if len(e) > n_show
                                                                    else "")])
        return rows


def build_rtable(model=None, *, points=None, phi=None, ref=None, n_bins=64, mag_frac=0.3):
    """Algorithm 4.3, step 0: the R-table of a model shape.

    Ballard & Brown §4.3.4, Algorithm 4.3 (Step 0), Fig. 4.8, Table 4.1.

    Parameters
    ----------
    model : (M, N) array_like, optional
        An image of the model (a mask or a grey-level rendering). Its boundary points are the
        pixels whose Sobel magnitude exceeds ``mag_frac`` times the maximum, with their Sobel
        gradient directions.
    points, phi : (n, 2) and (n,) array_like, optional
        Instead of `model`: boundary points (row, col) and gradient directions (e.g. exact
        polygon normals).
    ref : (2,) array_like, optional
        Reference point (row, col); default the centroid of the model region (the side of the
        mid grey level that lies mostly off the image border: bright or dark shapes alike), or
        of the points.
    n_bins : int
        Orientation bins over [-pi, pi) (:func:`orientation_bin`).
    mag_frac : float
        Boundary threshold for `model`, as a fraction of the maximum magnitude.

    Returns
    -------
    RTable

    Notes
    -----
    For each boundary point p with gradient phi_p, append ``d = ref - p`` to bin(phi_p). The
    book's Table 4.1 heads its first column "angle measured from figure boundary to reference
    point": that angle is alpha, the direction of d; the index is the *gradient* orientation
    phi at the boundary point.

    Examples
    --------
    >>> sq = np.zeros((20, 20)); sq[5:15, 5:15] = 1
    >>> table = build_rtable(sq, n_bins=8)
    >>> int((table.counts() > 0).sum()), table.ref.tolist()
    (8, [9.5, 9.5])
    """
    from ..edges.operators import gradient
    n_bins = v.integer(n_bins, "n_bins", min=1)
    if (model is None) == (points is None):
        raise ValueError("give exactly one of `model` (an image) and `points` (with `phi`)")
    if model is not None:
        img = v.as_image(model, "model", min_shape=(3, 3))
        mag_frac = v.in_range(mag_frac, "mag_frac", 0, 1, lo_open=True, hi_open=True)
        s, ph = gradient(img)
        if s.max() == 0:
            raise ValueError("`model` is constant: it has no boundary")
        rr, cc = np.nonzero(s > mag_frac * s.max())
        pts, ph = np.column_stack([rr, cc]).astype(float), ph[rr, cc]
        if ref is None:
            # the shape is the side of the mid grey level that does not touch the border most
            region = img > (img.min() + img.max()) / 2
            border = np.r_[region[0], region[-1], region[:, 0], region[:, -1]]
            if border.mean() > 0.5:
                region = ~region
            ref = np.argwhere(region).mean(axis=0)
    else:
        if phi is None:
            raise ValueError("`phi` is needed with `points`")
        pts = v.as_points(points, "points")
        ph = v.as_float_array(phi, "phi", ndim=1)
        if len(ph) != len(pts):
            raise ValueError(f"`phi` must have one entry per point ({len(pts)}), got {len(ph)}")
        if ref is None:
            ref = pts.mean(axis=0)
    ref = v.as_float_array(ref, "ref", shape=(2,))
    bins = orientation_bin(ph, n_bins)
    d = ref[None, :] - pts
    entries = [d[bins == k] for k in range(n_bins)]
    return RTable(n_bins, entries, ref, pts)


def _rotate(d, theta):
    """Rotate (d_row, d_col) vectors by theta in the (x = col, y = row) plane."""
    c, s = np.cos(theta), np.sin(theta)
    return np.column_stack([s * d[:, 1] + c * d[:, 0], c * d[:, 1] - s * d[:, 0]])


def _ranges(starts, lengths):
    """``starts[i], starts[i] + 1, ..., starts[i] + lengths[i] - 1`` for every i, concatenated
    (the indices of the table entries each edge point votes with)."""
    ends = np.cumsum(lengths)
    return np.repeat(starts - ends + lengths, lengths) + np.arange(ends[-1] if len(ends) else 0)


def generalized_hough(s, phi, rtable, *, mag_thresh=0.0, scales=(1.0,), rotations=(0.0,),
                      tol_bins=0, weights=None):
    """Algorithm 4.3: the generalised Hough accumulator ``A[scale, rotation, row, col]``.

    Ballard & Brown §4.3.4, Algorithm 4.3 (with the scale and rotation extension), Fig. 4.9.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Gradient magnitude and direction of the image.
    rtable : RTable
        From :func:`build_rtable`.
    mag_thresh : float
        Edge points are the pixels with ``s > mag_thresh``.
    scales : sequence of float
        Scale factors S (the displacements are multiplied by S).
    rotations : sequence of float
        Rotations theta (radians; positive is clockwise on screen).
    tol_bins : int
        Also vote with the entries of the `tol_bins` neighbouring orientation bins on each side
        (tolerates gradient-direction error on rendered data).
    weights : (M, N) array_like, optional
        Vote weights (default 1).

    Returns
    -------
    A : (len(scales), len(rotations), M, N) ndarray of float
        Votes for the reference point at (row, col).

    Notes
    -----
    Steps: (1) zero the accumulator; (2) for each edge point x with direction phi, each theta
    and each S: look up the bin of ``phi - theta``; for each displacement d stored there, vote
    at ``x + S R(theta) d``; (3) the maxima of A are the instances of the shape.
    **Book issues:** when the object is rotated by theta, its boundary gradients are rotated by
    theta too, so the table must be read at ``phi - theta``; the book's extended step reads
    r(phi), correct only for theta = 0. Step 2.2a's "x + r phi cos..." in the scan means
    ``x + r(phi) cos[alpha(phi)]``.

    Step 2 runs for all the edge points and table entries at once: the table's rows are
    concatenated once, every edge point is paired with the entries of its bin (and of the
    `tol_bins` neighbours), and the votes of one rotation are counted with one
    ``np.bincount`` (a loop over the table's rows made ~50 small numpy calls per row). With
    `weights` the sums are the same up to rounding (they are added in another order).

    Examples
    --------
    >>> sq = np.zeros((20, 20)); sq[5:15, 5:15] = 1
    >>> table = build_rtable(sq, n_bins=16)
    >>> img = np.zeros((40, 40)); img[20:30, 8:18] = 1     # the square, moved by (15, 3)
    >>> import cvlib; s, phi = cvlib.edges.gradient(img)
    >>> A = generalized_hough(s, phi, table, mag_thresh=0.3 * s.max())
    >>> tuple(int(i) for i in np.unravel_index(np.argmax(A), A.shape))[2:]  # ref + (15, 3)
    (25, 13)
    """
    if not isinstance(rtable, RTable):
        raise TypeError(f"`rtable` must be an RTable (from build_rtable), got {type(rtable).__name__}")
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    mag_thresh = v.number(mag_thresh, "mag_thresh")
    scales = v.as_float_array(scales, "scales", ndim=(0, 1)).ravel()
    if np.any(scales <= 0):
        raise ValueError(f"`scales` must be > 0, got {scales.tolist()}")
    rotations = v.as_float_array(rotations, "rotations", ndim=(0, 1)).ravel()
    tol_bins = v.integer(tol_bins, "tol_bins", min=0)
    M, N = s.shape
    n = rtable.n_bins
    # Step 1: a zero accumulator; the edge points are the pixels with s > mag_thresh.
    A = np.zeros((len(scales), len(rotations), M, N))
    pts, w = edge_points(s > mag_thresh, weights=weights)
    rows, cols = pts.astype(int).T
    # The table's rows concatenated once: entry e of bin k is table_d[first[k] + e].
    counts = rtable.counts()
    first = np.cumsum(counts) - counts
    table_d = np.concatenate([np.reshape(e, (-1, 2)) for e in rtable.entries])
    # the bins an edge point reads: its own and tol_bins on each side (each bin once)
    spread = np.arange(-tol_bins, tol_bins + 1) if 2 * tol_bins + 1 < n else np.arange(n)
    for j, theta in enumerate(rotations):
        # Step 2: the table is read at phi - theta; every edge point is paired with every
        # entry of the bins it reads.
        read = ((orientation_bin(phi[rows, cols] - theta, n)[:, None] + spread) % n).ravel()
        point = np.repeat(np.repeat(np.arange(len(pts)), len(spread)), counts[read])
        entry = _ranges(first[read], counts[read])
        d = _rotate(table_d, theta)[entry]
        cells, cell_w = [], []                    # the votes (cells of A[:, j]) of every scale
        for i, S in enumerate(scales):
            target = pts[point] + S * d
            vr, vc = round_half_away(target[:, 0]), round_half_away(target[:, 1])
            ok = (vr >= 0) & (vr < M) & (vc >= 0) & (vc < N)
            cells.append(((i * M + vr) * N + vc)[ok])
            if weights is not None:
                cell_w.append(w[point][ok])
        # all the votes for this rotation counted at once (unit votes: a plain count)
        A[:, j] = np.bincount(np.concatenate(cells),
                              weights=np.concatenate(cell_w) if weights is not None else None,
                              minlength=len(scales) * M * N).reshape(len(scales), M, N)
    return A


def place_model(rtable, centre, scale=1.0, rotation=0.0):
    """The model's boundary points ``(n, 2)`` placed with its reference point at `centre`.

    Ballard & Brown §4.3.4, Fig. 4.9(c) (the detected shape drawn at the accumulator maximum).

    Examples
    --------
    >>> sq = np.zeros((20, 20)); sq[5:15, 5:15] = 1
    >>> table = build_rtable(sq, n_bins=8)
    >>> bool(np.allclose(place_model(table, table.ref), table.points))
    True
    """
    if not isinstance(rtable, RTable):
        raise TypeError(f"`rtable` must be an RTable, got {type(rtable).__name__}")
    centre = v.as_float_array(centre, "centre", shape=(2,))
    scale = v.positive(scale, "scale")
    rotation = v.number(rotation, "rotation")
    d = rtable.ref[None, :] - rtable.points
    return centre[None, :] - scale * _rotate(d, rotation)

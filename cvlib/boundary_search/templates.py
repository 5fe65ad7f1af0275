"""Non-linear correlation in edge space (§4.2.2): a rigid template of oriented edge tests.

Ballard & Brown §4.2.2, Fig. 4.3.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..geometry import angdiff, wrap_angle

__all__ = ["edge_template_from_mask", "edge_template_counts", "edge_template_search"]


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
    from ..contours import moore_trace
    from ..edges.operators import gradient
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

"""Hough transforms for circles: cone voting (Eq. 4.1), matched filtering, the gradient (Eq. 4.2).

A circle ``(x - a)^2 + (y - b)^2 = r^2`` (Eq. 4.1) has three parameters; without the gradient
an edge point votes for a cone in (a, b, r), with it only for one centre per radius (§4.3.1).
Accumulators are ``A[k, row, col]``: the votes for a circle of radius ``radii[k]`` centred at
(row, col). x = col, y = row; the gradient angle phi is ``arctan2(gy, gx)`` from
:func:`cvlib.edges.sobel`, pointing toward increasing brightness.

Ballard & Brown §4.3 (Eq. 4.1), §4.3.1 (Eq. 4.2, Fig. 4.6), §4.3.2 (Fig. 4.7).
"""
from __future__ import annotations

import numpy as np
from scipy import fft, ndimage as ndi

from .. import _validate as v
from ..geometry import round_half_away
from .peaks import accumulator_peaks

__all__ = ["bresenham_circle", "ring_size", "circle_template", "hough_circle",
           "hough_circle_by_convolution", "hough_circle_gradient", "detect_circles"]


def _radii(radii):
    r = np.atleast_1d(v.as_array(radii, "radii", ndim=(0, 1), dtype_kind="ui"))
    if np.any(r < 0):
        raise ValueError(f"`radii` must be >= 0, got {r[r < 0][:3].tolist()}")
    return r.astype(int)


def bresenham_circle(R):
    """Offsets ``(K, 2)`` (row, col) of the digital circle of radius `R`, duplicates kept.

    Ballard & Brown §4.3, Eq. 4.1 (the ring an edge point votes on).

    Notes
    -----
    The midpoint (Bresenham) circle: step x from 0 while y >= x, with the decision variable
    ``d = 3 - 2R``; each step emits the 8 symmetric points. The first step (x = 0) emits the 4
    axis points twice, and the last emits the 4 diagonal points twice when it ends on x = y.
    ``skimage.draw.circle_perimeter`` returns the same multiset, and skimage's ``hough_circle``
    votes once per returned offset, so the duplicates are kept for exact agreement.

    Examples
    --------
    >>> len(bresenham_circle(3)), len(np.unique(bresenham_circle(3), axis=0))
    (24, 16)
    """
    R = v.integer(R, "R", min=0)
    x, y, d = 0, R, 3 - 2 * R
    rows, cols = [], []
    while y >= x:
        rows += [y, -y, y, -y, x, -x, x, -x]
        cols += [x, x, -x, -x, y, y, -y, -y]
        if d < 0:
            d += 4 * x + 6
        else:
            d += 4 * (x - y) + 10
            y -= 1
        x += 1
    return np.column_stack([rows, cols])


def ring_size(R):
    """Number of distinct pixels on the digital circle of radius `R` (about 4 sqrt(2) R).

    Ballard & Brown §4.3.2: the natural scale of a radius-dependent threshold (Fig. 4.7).

    Examples
    --------
    >>> ring_size(3), ring_size(20)
    (16, 112)
    """
    return len(np.unique(bresenham_circle(R), axis=0))


def circle_template(R, distinct=False):
    """The ring template ``(2R+1, 2R+1)`` whose convolution with an edge image is ``A[., ., R]``.

    Ballard & Brown §4.3 (Hough as matched filtering), Exercise 4.4.

    Parameters
    ----------
    R : int
    distinct : bool
        ``False`` (default): each cell counts the ring offsets landing on it (2 at the
        duplicated axis and diagonal points), so that convolution reproduces
        :func:`hough_circle` exactly. ``True``: the 0/1 ring.

    Examples
    --------
    >>> circle_template(1).tolist()
    [[0, 2, 0], [2, 0, 2], [0, 2, 0]]
    >>> int(circle_template(3).sum()), int(circle_template(3, distinct=True).sum())
    (24, 16)
    """
    R = v.integer(R, "R", min=0)
    v.boolean(distinct, "distinct")
    off = bresenham_circle(R) + R
    K = np.zeros((2 * R + 1, 2 * R + 1), dtype=np.int64)
    np.add.at(K, (off[:, 0], off[:, 1]), 1)
    return (K > 0).astype(np.int64) if distinct else K


def hough_circle(edges, radii, *, normalize=False, full_output=False):
    """Circle Hough without the gradient: every edge point votes on a ring (a cone in a, b, r).

    Ballard & Brown §4.3, Eq. 4.1; the baseline of Fig. 4.6.

    Parameters
    ----------
    edges : (M, N) array_like
        Edge image (nonzero pixels vote).
    radii : int or (K,) array_like of int
    normalize : bool
        Divide ``A[k]`` by the number of ring offsets of ``radii[k]`` (duplicates included, as
        skimage does).
    full_output : bool
        Pad the accumulator by ``max(radii)`` on every side, to keep centres outside the image.

    Returns
    -------
    A : (K, M, N) or (K, M + 2R, N + 2R) ndarray
        ``A[k, r, c]``: votes for the circle of radius ``radii[k]`` centred at (r, c) (shifted
        by R with `full_output`). Integer counts unless normalised.

    Notes
    -----
    Steps: (1) for each radius, the Bresenham ring offsets (:func:`bresenham_circle`, with
    its duplicates); (2) each edge pixel p adds one vote at p + d for every offset d; votes
    outside the array are dropped. Step 2 is computed as what it adds up to, the convolution
    of the edge image with the ring (§4.3: the Hough transform as matched filtering), by real
    FFTs, rounded to the integer counts: 3-4x faster than counting the P K votes one by one
    (skimage's loop) at 512^2, the same accumulator. The accumulator has ``K M N`` cells: the cost grows as a
    power of the quantisation with the number of parameters, which is the book's point about
    "exponential" growth. Equals ``skimage.transform.hough_circle(edges, radii,
    normalize=False)`` exactly, and the convolution of the edges with
    :func:`circle_template` (:func:`hough_circle_by_convolution`).

    Examples
    --------
    >>> from skimage.draw import circle_perimeter
    >>> img = np.zeros((40, 40), dtype=bool); img[circle_perimeter(20, 18, 9)] = True
    >>> A = hough_circle(img, [8, 9, 10])
    >>> np.unravel_index(np.argmax(A), A.shape)
    (np.int64(1), np.int64(20), np.int64(18))
    """
    e = v.as_array(edges, "edges", ndim=2)
    r = _radii(radii)
    v.boolean(normalize, "normalize")
    v.boolean(full_output, "full_output")
    pad = int(r.max()) if full_output else 0
    M, N = e.shape
    A = np.zeros((len(r), M + 2 * pad, N + 2 * pad), dtype=float if normalize else np.int64)
    # Step 2 for all edge pixels at once: A(c) = sum_d E(c - d), the convolution of the edge
    # image E with the ring of offsets (circle_template; the matched filter of §4.3). Real FFTs
    # of a size that holds the whole convolution without wrapping; every vote count is an
    # integer, which rounding restores exactly (the FFT's error is ~1e-12 of a vote).
    size = (fft.next_fast_len(M + 2 * int(r.max()) + 1, real=True),
            fft.next_fast_len(N + 2 * int(r.max()) + 1, real=True))
    E = fft.rfft2((e != 0).astype(float), size)
    for k, R in enumerate(r):
        ring = circle_template(R)                          # Step 1: offset counts
        full = fft.irfft2(E * fft.rfft2(ring.astype(float), size), size)
        # cell c of the image gets full[c + R]; a negative index (a centre outside the image
        # with full_output) wraps into the zero padding at the end
        rows = (np.arange(-pad, M + pad) + R) % size[0]
        cols = (np.arange(-pad, N + pad) + R) % size[1]
        A[k] = np.rint(full[np.ix_(rows, cols)])
        if normalize:
            A[k] /= ring.sum()
    return A


def hough_circle_by_convolution(edges, radii):
    """The circle accumulator as template matching: ``A[k] = edges * circle_template(radii[k])``.

    Ballard & Brown §4.3 ("an efficient implementation of a generalized matched filtering
    strategy"), Exercise 4.4.

    Returns
    -------
    A : (K, M, N) ndarray of int64
        Equal to :func:`hough_circle` (without padding).

    Notes
    -----
    Voting puts a 1 at p + d for each edge pixel p and offset d, so ``A(c) = sum_d E(c - d)``:
    a convolution of the edge image E with the ring. The Bresenham ring is point-symmetric,
    so convolution and correlation coincide.

    Examples
    --------
    >>> E = np.random.default_rng(0).random((20, 20)) < 0.1
    >>> bool(np.array_equal(hough_circle_by_convolution(E, [4]), hough_circle(E, [4])))
    True
    """
    e = v.as_array(edges, "edges", ndim=2)
    r = _radii(radii)
    E = (e != 0).astype(float)
    return np.stack([ndi.convolve(E, circle_template(R).astype(float), mode="constant", cval=0.0)
                     for R in r]).round().astype(np.int64)


def hough_circle_gradient(s, phi, radii, *, mag_thresh=0.0, dphi=np.pi / 8, n_dir=None,
                          polarity="bright", weight="unit"):
    """Circle Hough with the gradient: each edge pixel votes near the centre its gradient implies.

    Ballard & Brown §4.3.1, Eq. 4.2 (corrected), Fig. 4.6; used for Fig. 4.7.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Gradient magnitude and direction (``cvlib.edges.magnitude_direction``).
    radii : int or (K,) array_like of int
    mag_thresh : float
        Only pixels with ``s > mag_thresh`` vote.
    dphi : float
        Half-width (radians) of the window of directions around phi that vote, allowing for
        gradient-direction error. Fig. 4.6's "Delta phi = 45 degrees" is the full window,
        ``dphi = pi/8``. ``dphi = 0`` votes along phi only.
    n_dir : int, optional
        Directions sampled in the window; default enough for about 1 px spacing at max(radii).
    polarity : {'bright', 'dark', 'both'}
        'bright': the disk is brighter than its surround (the gradient points inward, to the
        centre); 'dark': darker (the centre lies against the gradient); 'both': vote both ways.
    weight : {'unit', 'magnitude'} or callable
        The vote: 1, the gradient magnitude s, or ``weight(s)`` (the heuristic of §4.3.1).

    Returns
    -------
    A : (K, M, N) ndarray of float
        Votes for centre (row, col) at radius ``radii[k]``.

    Notes
    -----
    For each edge pixel p with s > mag_thresh, each radius R and each beta in
    [phi - dphi, phi + dphi], vote at ``p + sign R (sin beta, cos beta)`` in (row, col), i.e.
    ``centre = x + R (cos phi, sin phi)`` in (x, y) for a bright disk. A pixel votes once for
    each cell its arc passes through (its ``n_dir`` samples may round to the same cell, more
    often for small R; counting them all would favour small radii).
    **Book issue:** Eq. 4.2 prints ``a = x - r sin(phi), b = y + r cos(phi)``; with the book's own
    gradient angle (Eq. 3.23) that point lies along the tangent, not at the centre. It is
    right only if phi is the tangent angle (``dy/dx = tan(phi)``). The book's "differentiating
    (4.2)" should read (4.1). Magnitude weighting can create phantom circles from a few strong
    pixels and lose faint coherent ones (§4.3.1).

    Examples
    --------
    >>> import cvlib
    >>> rr, cc = np.mgrid[:48, :48]
    >>> disk = ((rr - 24) ** 2 + (cc - 20) ** 2 <= 10 ** 2).astype(float)
    >>> s, phi = cvlib.edges.gradient(disk)
    >>> A = hough_circle_gradient(s, phi, [10], mag_thresh=0.5, dphi=0)
    >>> tuple(int(i) for i in np.unravel_index(np.argmax(A), A.shape))
    (0, 24, 20)
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    r = _radii(radii)
    mag_thresh = v.number(mag_thresh, "mag_thresh")
    dphi = v.in_range(dphi, "dphi", 0, np.pi)
    v.choice(polarity, "polarity", ("bright", "dark", "both"))
    if not callable(weight):
        v.choice(weight, "weight", ("unit", "magnitude"))
    if n_dir is None:
        n_dir = 1 + 2 * int(np.ceil(dphi * max(int(r.max()), 1))) if dphi > 0 else 1
    n_dir = v.integer(n_dir, "n_dir", min=1)
    rows, cols = np.nonzero(s > mag_thresh)
    sv, ph = s[rows, cols], phi[rows, cols]
    w = None if weight == "unit" else (sv if weight == "magnitude" else
                                       np.asarray(weight(sv), dtype=float))
    offsets = np.linspace(-dphi, dphi, n_dir) if n_dir > 1 else np.zeros(1)
    beta = (ph[:, None] + offsets[None, :]).ravel()            # (P * n_dir,)
    owner = np.repeat(np.arange(len(sv)), n_dir)               # which edge pixel cast it
    pr, pc = rows[owner], cols[owner]
    signs = {"bright": (1,), "dark": (-1,), "both": (1, -1)}[polarity]
    sin_b, cos_b = np.sin(beta), np.cos(beta)
    M, N = s.shape
    A = np.zeros((len(r),) + s.shape)
    for k, R in enumerate(r):
        for sign in signs:
            vr = round_half_away(pr + sign * R * sin_b)
            vc = round_half_away(pc + sign * R * cos_b)
            ok = (vr >= 0) & (vr < M) & (vc >= 0) & (vc < N)
            # one vote per cell of each pixel's arc: along the arc, consecutive samples that
            # round to the same cell count once
            cell, who = vr[ok] * N + vc[ok], owner[ok]
            new = np.ones(len(cell), dtype=bool)            # no votes inside: none new
            new[1:] = (cell[1:] != cell[:-1]) | (who[1:] != who[:-1])
            wk = None if weight == "unit" else w[who[new]]     # unit votes: a plain count
            A[k] += np.bincount(cell[new], weights=wk, minlength=M * N).reshape(M, N)
    return A


def detect_circles(A, radii, *, threshold=None, frac=0.5, min_distance=None,
                   num_peaks=np.inf, ring_gap=2.0):
    """Circles from a stack of accumulators, with a radius-dependent threshold.

    Ballard & Brown §4.3.2, Fig. 4.7(d).

    Parameters
    ----------
    A : (K, M, N) array_like
        Accumulators, ``A[k]`` for radius ``radii[k]`` (from :func:`hough_circle_gradient` or
        :func:`hough_circle`).
    radii : (K,) array_like of int
    threshold : float or (K,) array_like, optional
        Minimum votes per radius. Default ``frac * ring_size(R)``: a circle must collect votes
        from a fixed fraction of its digital circumference.
    frac : float
        The fraction used by the default threshold.
    min_distance : int, optional
        Centres closer than this (px) compete, within a radius and across radii. Default: the
        radius itself within ``A[k]``; between circles of radii R1, R2 at centre distance d,
        they compete when they draw the same edge pixels: one centre lies inside the other
        circle (``d < max(R1, R2)``) and the two rings pass within ``ring_gap`` px of each
        other (``|R1 - R2| - d <= ring_gap``).
    num_peaks : int or inf
    ring_gap : float
        Rings closer than this (px) share their edge pixels; default 2, the width of a
        3 x 3 gradient operator's response to a step (one pixel either side of each ring).

    Returns
    -------
    circles : (P, 4) ndarray
        Rows ``[row, col, R, score]``, best score first; ``score = votes / ring_size(R)``
        (ties: larger R, then row, then col).

    Notes
    -----
    Steps: (1) the local maxima of each ``A[k]`` above its threshold
    (:func:`cvlib.hough.accumulator_peaks`); (2) suppression across radii between competing
    candidates (see `min_distance`): the one with more votes, which accounts for more of the
    shared edge pixels, is kept; (3) the survivors, best score first (the fraction of the
    circumference found, so a complete small circle comes before a half of a larger one).
    Two circles compete only when their rings come close: a small circle well inside a
    larger concentric one (a coin's rim inside a plate, §4.3.2) is a second circle, not a
    duplicate, and both are kept. Resolving a competition by the score instead would let a
    small spurious circle, voted for by a few pixels of a larger disk's edge, suppress that
    disk (its score is high because its ring is short). The book says only "a
    radius-dependent threshold"; scaling it with the circumference is the choice made here
    (it is close to, but not the same as, skimage's ``normalize=True``, which divides by the
    offset count with duplicates).

    Examples
    --------
    >>> from skimage.draw import circle_perimeter
    >>> img = np.zeros((40, 40), dtype=bool); img[circle_perimeter(20, 18, 6)] = True
    >>> radii = np.arange(4, 9)
    >>> detect_circles(hough_circle(img, radii), radii)[:, :3].tolist()
    [[20.0, 18.0, 6.0]]
    """
    A = v.as_float_array(A, "A", ndim=3)
    r = _radii(radii)
    if len(r) != A.shape[0]:
        raise ValueError(f"`radii` must have one entry per accumulator ({A.shape[0]}), "
                         f"got {len(r)}")
    frac = v.positive(frac, "frac")
    sizes = np.array([ring_size(R) for R in r], dtype=float)
    if threshold is None:
        thr = frac * sizes
    else:
        thr = np.broadcast_to(v.as_float_array(threshold, "threshold", ndim=(0, 1)), len(r))
    if min_distance is not None:
        min_distance = v.integer(min_distance, "min_distance", min=0)
    ring_gap = v.positive(ring_gap, "ring_gap", strict=False)
    if not (num_peaks == np.inf):
        num_peaks = v.integer(num_peaks, "num_peaks", min=1)
    # Step 1: per-radius peaks above the radius-dependent threshold.
    cand = []
    for k, R in enumerate(r):
        d = max(int(R), 1) if min_distance is None else min_distance
        idx, votes = accumulator_peaks(A[k], min_distance=d, threshold=thr[k])
        cand += [(i, j, R, val / sizes[k], val) for (i, j), val in zip(idx, votes)]
    # Step 2: suppression between competing circles, the one with more votes first.
    cand.sort(key=lambda c: (-c[4], -c[2], c[0], c[1]))
    kept = []
    for c in cand:
        if not any(_compete(c, k, min_distance, ring_gap) for k in kept):
            kept.append(c)
    # Step 3: the survivors, best score first.
    kept.sort(key=lambda c: (-c[3], -c[2], c[0], c[1]))
    kept = [c[:4] for c in (kept if num_peaks == np.inf else kept[:num_peaks])]
    return np.array(kept, dtype=float).reshape(-1, 4)


def _compete(c, k, min_distance, ring_gap):
    """Whether candidates ``c`` and ``k`` (row, col, R, ...) explain the same edge pixels."""
    d = np.hypot(c[0] - k[0], c[1] - k[1])
    if min_distance is not None:
        return d < min_distance
    big, small = max(c[2], k[2]), min(c[2], k[2])
    return d < big and (big - small) - d <= ring_gap

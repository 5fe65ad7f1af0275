"""Spatial grey-level dependence (co-occurrence) matrices and their features (§6.4.2).

``S(i, j | d, theta)`` counts the pixel pairs (x, y) with ``f(x) = i``, ``f(y) = j`` and y at
distance d in direction theta from x. Functions of the normalised matrix P (energy, entropy,
correlation, inertia, local homogeneity; Eqs. 6.8-6.13) are the texture features.

Direction convention: theta is measured counter-clockwise *on screen* (y up, as in the book's
``y = x + (d cos theta, d sin theta)``), in multiples of pi/4; the diagonal offsets are
Haralick's chessboard ``(d, d)``. theta = pi/2 pairs a pixel with the one d rows *above*.
(scikit-image's ``graycomatrix`` measures its angle clockwise, so its pi/4 is our 3 pi/4 and
vice versa; with ``symmetric=True`` the two agree for 0 and pi/2.)

Ballard & Brown §6.4.2, Eqs. 6.8-6.13.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..filtering import histograms

__all__ = ["quantize", "sgld_offset", "sgld", "sgld_stack", "sgld_energy", "sgld_entropy",
           "sgld_correlation", "sgld_inertia", "sgld_homogeneity", "sgld_features",
           "SGLD_FEATURES"]


def quantize(f, levels: int, method: str = "uniform", value_range=None):
    """Grey levels 0 .. levels-1 for an SGLD matrix: uniform bins or equal-population bins.

    Ballard & Brown §6.4.2 (the grey levels must come from a discrete set 0 ... K).

    Parameters
    ----------
    f : (H, W) array_like
    levels : int
        K + 1, the number of grey levels (the book never fixes it; 8 for teaching, 16 for
        classification).
    method : {'uniform', 'equalize'}
        Equal-width bins over `value_range`, or equal-population bins (histogram equalization;
        ties stay together), which removes brightness and contrast differences.
    value_range : (lo, hi), optional
        Range mapped onto the uniform bins (default the image's min and max).

    Returns
    -------
    (H, W) int64 ndarray with values in ``[0, levels)``.

    Notes
    -----
    'uniform' is :func:`cvlib.filtering.quantize` (Chapter 3). 'equalize' is not
    :func:`cvlib.filtering.equalize`, which maps a level to its cumulative fraction C(p) (the
    top level always becomes the top level, and a sparse histogram leaves output levels
    unused); SGLD matrices need every one of the `levels` bins populated alike, so here a value
    goes to the bin of its *mid-rank* fraction, ``floor(levels (C(p) - h(p) / 2))``.

    Examples
    --------
    >>> quantize(np.array([[0.0, 0.24], [0.5, 1.0]]), 4, value_range=(0, 1)).tolist()
    [[0, 0], [2, 3]]
    >>> np.bincount(quantize(np.arange(100.0).reshape(10, 10) ** 3, 4, "equalize").ravel()).tolist()
    [25, 25, 25, 25]
    """
    f = v.as_image(f, "f")
    levels = v.integer(levels, "levels", min=1)
    v.choice(method, "method", ("uniform", "equalize"))
    if method == "uniform":
        if levels == 1:
            return np.zeros(f.shape, dtype=np.int64)
        return histograms.quantize(f, levels, value_range)
    values, inverse, counts = np.unique(f, return_inverse=True, return_counts=True)
    below = np.cumsum(counts) - counts
    mid = (below + counts / 2) / f.size           # mid-rank cdf of each distinct value
    q = np.floor(mid[inverse.reshape(f.shape)] * levels)
    return np.clip(q, 0, levels - 1).astype(np.int64)


def sgld_offset(d: int, theta: float) -> tuple[int, int]:
    """The array offset ``(d_row, d_col)`` of distance `d` in direction `theta` (y up).

    theta must be a multiple of pi/4; diagonals use Haralick's chessboard offset (d, d).
    Ballard & Brown §6.4.2.

    Examples
    --------
    >>> [sgld_offset(1, t) for t in (0, np.pi / 4, np.pi / 2, 3 * np.pi / 4)]
    [(0, 1), (-1, 1), (-1, 0), (-1, -1)]
    """
    d = v.integer(d, "d", min=1)
    theta = v.number(theta, "theta")
    k = theta / (np.pi / 4)
    if abs(k - round(k)) > 1e-9:
        raise ValueError(f"`theta` must be a multiple of pi/4, got {theta!r} "
                         "(pass `offset=(d_row, d_col)` for other displacements)")
    c, s = np.cos(theta), np.sin(theta)
    m = max(abs(c), abs(s))
    return int(-d * round(s / m)), int(d * round(c / m))


def sgld(q, d: int = 1, theta: float = 0.0, levels=None, symmetric: bool = True,
         normed: bool = True, offset=None):
    """The co-occurrence matrix ``S(i, j | d, theta)`` of a quantised image.

    Ballard & Brown §6.4.2.

    Parameters
    ----------
    q : (H, W) int array_like
        Grey levels in ``[0, levels)`` (see :func:`quantize`).
    d : int
        Distance (chessboard on the diagonals).
    theta : float
        Direction, a multiple of pi/4, counter-clockwise on screen.
    levels : int, optional
        Number of grey levels K + 1 (default ``q.max() + 1``).
    symmetric : bool
        Merge theta and theta + pi: ``S <- (S + S^T) / 2``.
    normed : bool
        Divide by the number of pairs so that P sums to 1 (the features assume it).
    offset : (d_row, d_col), optional
        An explicit displacement instead of (d, theta).

    Returns
    -------
    (levels, levels) float ndarray

    Notes
    -----
    Steps: (1) turn (d, theta) into an array offset (:func:`sgld_offset`); (2) pair every pixel
    with the pixel at that offset inside the image; (3) count the pairs with ``np.bincount`` on
    ``i * L + j``; (4) symmetrise; (5) normalise.
    Departures from the printed text: the book states ``S(d, theta) = S(d, theta + pi)``; in
    fact ``S(d, theta + pi) = S(d, theta)^T``, so the merged matrix ``(S + S^T)/2`` is symmetric
    (scikit-image's ``symmetric`` adds ``S^T`` without the 1/2, which normalisation cancels).
    The printed offset ``(d cos theta, d sin theta)`` is not an integer vector on the diagonals;
    this uses the chessboard (d, d). An offset that does not fit in the image raises
    ValueError, where ``skimage.feature.graycomatrix`` returns a zero matrix (which cannot be
    normalised). The angle is counter-clockwise with y up (``(-1, 1)`` at pi/4);
    scikit-image's angle is measured with rows down, so its angle is ``pi - theta``.

    Examples
    --------
    >>> q = np.array([[0, 0, 1], [0, 1, 1]])
    >>> sgld(q, normed=False, symmetric=False).tolist()
    [[1.0, 2.0], [0.0, 1.0]]
    >>> sgld(q).tolist()
    [[0.25, 0.25], [0.25, 0.25]]
    """
    q, levels = _grey_levels(q, levels)
    v.boolean(symmetric, "symmetric")
    v.boolean(normed, "normed")
    # Step 1: the displacement.
    if offset is None:
        dr, dc = sgld_offset(d, theta)
    else:
        dr, dc = v.pair(offset, "offset", kind=v.integer)
    return _count(q * levels, q, levels, (dr, dc), symmetric, normed)


def _grey_levels(q, levels):
    """Check the quantised image once: integer grey levels in [0, levels)."""
    q = v.as_array(q, "q", ndim=2, dtype_kind="iub").astype(np.int64)
    if q.min() < 0:
        raise ValueError(f"`q` must hold non-negative grey levels, got minimum {q.min()}")
    levels = int(q.max()) + 1 if levels is None else v.integer(levels, "levels", min=1)
    if q.max() >= levels:
        raise ValueError(f"`q` has grey level {q.max()}, not below `levels` = {levels}")
    # the pair codes i L + j in 32 bits when they fit: half the memory traffic of int64
    return q.astype(np.int32 if levels * levels < 2 ** 31 else np.int64), levels


def _count(qL, q, levels, offset, symmetric, normed):
    """Steps 2-5 of :func:`sgld` for one offset; ``qL = q * levels``, shared by all offsets."""
    dr, dc = offset
    H, W = q.shape
    if abs(dr) >= H or abs(dc) >= W:
        raise ValueError(f"`d`/`theta` (or `offset`): the offset ({dr}, {dc}) does not fit in "
                         f"`q` of shape {q.shape}")
    # Step 2: x runs over the pixels whose partner x + (dr, dc) is inside the image.
    a = qL[max(0, -dr):H - max(0, dr), max(0, -dc):W - max(0, dc)]
    b = q[max(0, dr):H - max(0, -dr), max(0, dc):W - max(0, -dc)]
    # Step 3: count the pair codes i * L + j.
    S = np.bincount((a + b).ravel(), minlength=levels * levels)
    S = S.reshape(levels, levels).astype(float)
    # Step 4: merge theta and theta + pi.  Step 5: normalise.
    if symmetric:
        S = (S + S.T) / 2
    if normed:
        S /= max(S.sum(), 1.0)
    return S


def sgld_stack(q, ds, thetas, *, levels=None, symmetric: bool = True, normed: bool = True):
    """SGLD matrices for every distance and direction, shape ``(L, L, len(ds), len(thetas))``.

    The same layout as :func:`skimage.feature.graycomatrix`. Ballard & Brown §6.4.2.
    `levels`, `symmetric` and `normed` as in :func:`sgld`; the image is checked and
    ``q * levels`` formed once for all the offsets.

    Examples
    --------
    >>> sgld_stack(np.eye(4, dtype=int), [1, 2], [0, np.pi / 4, np.pi / 2]).shape
    (2, 2, 2, 3)
    """
    ds = [v.integer(d, "ds[...]", min=1) for d in np.atleast_1d(ds).tolist()]
    thetas = [v.number(t, "thetas[...]") for t in np.atleast_1d(thetas).tolist()]
    if not ds or not thetas:
        raise ValueError("`ds` and `thetas` must each hold at least one value")
    q, levels = _grey_levels(q, levels)
    symmetric = v.boolean(symmetric, "symmetric")
    normed = v.boolean(normed, "normed")
    qL = q * levels                          # once for every offset
    out = np.empty((levels, levels, len(ds), len(thetas)))
    for m, d in enumerate(ds):
        for k, t in enumerate(thetas):
            out[:, :, m, k] = _count(qL, q, levels, sgld_offset(d, t), symmetric, normed)
    return out


def _normalized(P, name="P"):
    P = v.as_float_array(P, name, ndim=(2, 4))
    if P.shape[0] != P.shape[1]:
        raise ValueError(f"`{name}` must be square in its first two axes, got shape {P.shape}")
    if np.any(P < 0):
        raise ValueError(f"`{name}` must be non-negative")
    P4 = P if P.ndim == 4 else P[:, :, None, None]
    total = P4.sum(axis=(0, 1), keepdims=True)
    return P4 / np.where(total > 0, total, 1.0), P.ndim == 2


def _out(x, single):
    return float(x[0, 0]) if single else x


def sgld_energy(P):
    """Energy (Eq. 6.8): ``E = sum P(i, j)^2`` (scikit-image's 'ASM'; its 'energy' is sqrt(E)).

    Ballard & Brown §6.4.2, Eq. 6.8. P is normalised to sum 1 first; (L, L) gives a float,
    (L, L, nd, nt) an (nd, nt) array.

    Examples
    --------
    >>> sgld_energy(np.full((2, 2), 0.25))
    0.25
    """
    P, single = _normalized(P)
    return _out(np.sum(P ** 2, axis=(0, 1)), single)


def sgld_entropy(P, base: float = np.e):
    """Entropy (Eq. 6.9, corrected): ``H = -sum P log P`` with ``0 log 0 = 0``.

    Ballard & Brown §6.4.2, Eq. 6.9. The OCR prints "sum S log f" without the minus sign; the
    minus makes H >= 0, with range [0, 2 log(K+1)]. Natural log by default (as scikit-image).

    Examples
    --------
    >>> round(float(sgld_entropy(np.full((2, 2), 0.25)) / np.log(4)), 12)
    1.0
    """
    P, single = _normalized(P)
    base = v.positive(base, "base")
    logs = np.log(np.where(P > 0, P, 1.0)) / np.log(base)
    return _out(-np.sum(P * logs, axis=(0, 1)), single)


def _marginals(P):
    L = P.shape[0]
    i = np.arange(L, dtype=float)[:, None, None, None]
    j = np.arange(L, dtype=float)[None, :, None, None]
    px, py = P.sum(axis=1, keepdims=True), P.sum(axis=0, keepdims=True)
    mu_x = np.sum(i * px, axis=(0, 1))
    mu_y = np.sum(j * py, axis=(0, 1))
    var_x = np.sum((i - mu_x) ** 2 * px, axis=(0, 1))
    var_y = np.sum((j - mu_y) ** 2 * py, axis=(0, 1))
    return i, j, mu_x, mu_y, var_x, var_y


def sgld_correlation(P):
    """Correlation (Eq. 6.10) with the corrected marginal moments of Eq. 6.13.

    ``C = sum (i - mu_x)(j - mu_y) P(i, j) / (sigma_x sigma_y)``, where
    ``mu_x = sum_i i sum_j P``, ``mu_y = sum_j j sum_i P``,
    ``sigma_x^2 = sum_i (i - mu_x)^2 sum_j P``, ``sigma_y^2 = sum_j (j - mu_y)^2 sum_i P``.
    Ballard & Brown §6.4.2, Eqs. 6.10, 6.13.

    Notes
    -----
    Eq. 6.13 is misprinted: (b) multiplies by j while summing over i, (c)/(d) sum a stray
    "f(i, j | d, theta)" instead of P, and (d) has the wrong outer index. The moments need the
    *normalised* P. If sigma_x or sigma_y is 0 (a constant image) the correlation is undefined;
    this returns 1, as scikit-image does.

    Examples
    --------
    >>> sgld_correlation(np.diag([0.5, 0.5])), sgld_correlation([[0.0, 0.5], [0.5, 0.0]])
    (1.0, -1.0)
    """
    P, single = _normalized(P)
    i, j, mu_x, mu_y, var_x, var_y = _marginals(P)
    cov = np.sum((i - mu_x) * (j - mu_y) * P, axis=(0, 1))
    sd = np.sqrt(var_x * var_y)
    with np.errstate(invalid="ignore", divide="ignore"):
        c = np.where(sd > 1e-15, cov / np.where(sd > 1e-15, sd, 1.0), 1.0)
    return _out(c, single)


def sgld_inertia(P):
    """Inertia (Eq. 6.11): ``I = sum (i - j)^2 P(i, j)`` (scikit-image's 'contrast').

    Ballard & Brown §6.4.2, Eq. 6.11.

    Examples
    --------
    >>> sgld_inertia([[0.0, 0.5], [0.5, 0.0]])
    1.0
    """
    P, single = _normalized(P)
    i, j = _marginals(P)[:2]
    return _out(np.sum((i - j) ** 2 * P, axis=(0, 1)), single)


def sgld_homogeneity(P):
    """Local homogeneity (Eq. 6.12): ``L = sum P(i, j) / (1 + (i - j)^2)``.

    scikit-image's 'homogeneity'. Ballard & Brown §6.4.2, Eq. 6.12.

    Examples
    --------
    >>> sgld_homogeneity([[0.0, 0.5], [0.5, 0.0]])
    0.5
    """
    P, single = _normalized(P)
    i, j = _marginals(P)[:2]
    return _out(np.sum(P / (1 + (i - j) ** 2), axis=(0, 1)), single)


#: The five features of §6.4.2 by name.
SGLD_FEATURES = {"energy": sgld_energy, "entropy": sgld_entropy,
                 "correlation": sgld_correlation, "inertia": sgld_inertia,
                 "homogeneity": sgld_homogeneity}


def sgld_features(P) -> dict:
    """All five SGLD features of Eqs. 6.8-6.12 as a dict name -> value.

    Ballard & Brown §6.4.2, Eqs. 6.8-6.13.

    Examples
    --------
    >>> {k: round(x, 4) for k, x in sgld_features(np.full((2, 2), 0.25)).items()}
    {'energy': 0.25, 'entropy': 1.3863, 'correlation': 0.0, 'inertia': 0.5, 'homogeneity': 0.75}
    """
    return {name: fn(P) for name, fn in SGLD_FEATURES.items()}

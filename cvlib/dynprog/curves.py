"""Dynamic programming for edge finding on the image grid (Algorithm 4.5, Eqs. 4.16-4.22).

The best N-pixel curve maximises ``h = sum_k s(x_k) + alpha sum_k q(x_k, x_{k+1})`` (Eq. 4.16)
with alpha < 0, ``q = |angdiff(phi(x_k), phi(x_{k+1}))|`` (Eq. 4.18), consecutive pixels
8-neighbours (Eq. 4.17), each the successor of the previous one: one of the three 8-neighbours
in front of its contour direction ``phi + pi/2`` (as in §4.4), or, for testing and for
unwrapped images, one of the three to the east. Direction codes follow the visually clockwise
order E, SE, S, SW, W, NW, N, NE (``cvlib.contours.MOORE_CW``); ties go to the lowest code.

Ballard & Brown §4.5.2, Algorithm 4.5, Fig. 4.15.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..contours import MOORE_CW
from ..geometry import angdiff

__all__ = ["allowed_steps", "dp_edge"]


def allowed_steps(phi, successors="front3"):
    """Which of the 8 steps may leave each pixel: ``(8, M, N)`` bool, codes E, SE, S, ... NE.

    Ballard & Brown §4.5.2, Algorithm 4.5 step 2 (pixels "in front of" the contour direction).

    Parameters
    ----------
    phi : (M, N) array_like
        Gradient directions.
    successors : {'front3', 'east', '8'}
        The three neighbours in front of ``phi + pi/2``; the three to the east
        ((-1, +1), (0, +1), (+1, +1)); or all eight.

    Examples
    --------
    >>> allowed_steps(np.zeros((1, 1)))[:, 0, 0].astype(int).tolist()   # psi = pi/2: SE, S, SW
    [0, 1, 1, 1, 0, 0, 0, 0]
    """
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.choice(successors, "successors", ("front3", "east", "8"))
    out = np.zeros((8,) + phi.shape, dtype=bool)
    if successors == "8":
        out[:] = True
    elif successors == "east":
        out[[7, 0, 1]] = True
    else:
        k = np.round((phi + np.pi / 2) / (np.pi / 4)).astype(int) % 8
        for d in (-1, 0, 1):
            code = (k + d) % 8
            for c in range(8):
                out[c] |= code == c
    return out


def _shift(arr, d, fill):
    """``out[y] = arr[y - d]`` (fill outside)."""
    out = np.full(arr.shape, fill, dtype=arr.dtype)
    dr, dc = int(d[0]), int(d[1])
    M, N = arr.shape
    out[max(dr, 0):M + min(dr, 0), max(dc, 0):N + min(dc, 0)] = \
        arr[max(-dr, 0):M + min(-dr, 0), max(-dc, 0):N + min(-dc, 0)]
    return out


def _stage_dp(s, phi, N, alpha, valid, allowed):
    F = np.where(valid, s, -np.inf)                              # Step 1: curves of length 1
    stages, codes = [F], []
    for _ in range(N - 1):                                       # Steps 2-4
        cand = np.full((8,) + s.shape, -np.inf)
        for c, d in enumerate(MOORE_CW):
            ok = _shift(allowed[c], d, False) & valid
            prev = _shift(F, d, -np.inf)
            q = np.abs(angdiff(_shift(phi, d, 0.0), phi))
            cand[c] = np.where(ok, prev + alpha * q, -np.inf)
        code = np.argmax(cand, axis=0)                           # ties: the lowest code
        best = np.take_along_axis(cand, code[None], axis=0)[0]
        F = np.where(np.isfinite(best), s + best, -np.inf)
        stages.append(F)
        codes.append(code)
    if not np.isfinite(F).any():
        raise ValueError(f"no curve of `N`={N} pixels satisfies the constraints (`T`, "
                         f"`successors`) in `s` of shape {s.shape}")
    y = np.unravel_index(int(np.argmax(F)), F.shape)            # ties: lowest flat index
    path = [y]
    for code in codes[::-1]:
        d = MOORE_CW[code[path[-1]]]
        path.append((path[-1][0] - int(d[0]), path[-1][1] - int(d[1])))
    return np.array(path[::-1], dtype=int), float(F[y]), {"F": stages, "codes": codes}


def _doubling_dp(s, phi, N, alpha, valid, allowed):
    L = int(np.log2(N)) + 1
    M, W = s.shape
    rr, cc = np.mgrid[:M, :W]
    S = np.where(valid, s, -np.inf)                              # n(1) = 1: one pixel
    tail_r, tail_c = rr.copy(), cc.copy()
    joins, levels = [], [S]
    for _ in range(L - 1):                                       # n(l) = 2 n(l - 1)
        cand = np.full((8, M, W), -np.inf)
        for c, d in enumerate(MOORE_CW):
            yr, yc = tail_r + int(d[0]), tail_c + int(d[1])
            inside = (yr >= 0) & (yr < M) & (yc >= 0) & (yc < W)
            yr_, yc_ = np.clip(yr, 0, M - 1), np.clip(yc, 0, W - 1)
            ok = inside & allowed[c][tail_r, tail_c] & np.isfinite(S)
            q = np.abs(angdiff(phi[tail_r, tail_c], phi[yr_, yc_]))
            cand[c] = np.where(ok, S + S[yr_, yc_] + alpha * q, -np.inf)
        code = np.argmax(cand, axis=0)
        best = np.take_along_axis(cand, code[None], axis=0)[0]
        d = MOORE_CW[code]
        head_r, head_c = tail_r + d[..., 0], tail_c + d[..., 1]
        head_r, head_c = np.clip(head_r, 0, M - 1), np.clip(head_c, 0, W - 1)
        joins.append((head_r, head_c))
        tail_r, tail_c = tail_r[head_r, head_c], tail_c[head_r, head_c]
        S = np.where(np.isfinite(best), best, -np.inf)
        levels.append(S)
    if not np.isfinite(S).any():
        raise ValueError(f"no curve of `N`={N} pixels satisfies the constraints (`T`, "
                         f"`successors`) in `s` of shape {s.shape}")
    x = np.unravel_index(int(np.argmax(S)), S.shape)

    def expand(x, level):
        if level == 0:
            return [x]
        hr, hc = joins[level - 1]
        y = (int(hr[x]), int(hc[x]))
        return expand(x, level - 1) + expand(y, level - 1)

    return np.array(expand(x, L - 1), dtype=int), float(S[x]), {"F": levels, "joins": joins}


def dp_edge(s, phi, N, *, alpha=-1.0, T=0.0, successors="front3", join="stage",
            return_stages=False):
    """Algorithm 4.5: the best N-pixel curve by dynamic programming over the image grid.

    Ballard & Brown §4.5.2, Algorithm 4.5, Eqs. 4.16-4.22, Fig. 4.15.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Edge strength and gradient direction.
    N : int
        Number of pixels in the curve (fixed; for an unknown length run several N, or
        normalise by N).
    alpha : float
        Weight of the curvature term (<= 0 penalises curvature).
    T : float
        Only pixels with ``s >= T`` may be on the curve (Algorithm 4.5 step 2).
    successors : {'front3', 'east', '8'}
        See :func:`allowed_steps`.
    join : {'stage', 'doubling'}
        'stage': Eqs. 4.19-4.21, one pixel per stage. 'doubling': the generalisation of
        Eq. 4.22 with the building sequence ``n(l) = 2^(l-1)``: the best curve of length n(l)
        headed at x joins the best curve of length n(l-1) headed at x to the best curve of the
        same length starting at one of the allowed neighbours of its tail (N must be a power
        of two). It needs far fewer stages but is no longer guaranteed optimal.
    return_stages : bool
        Also return the stage arrays (Fig. 4.15).

    Returns
    -------
    path : (N, 2) ndarray of int
        The curve, first pixel first.
    score : float
        Its h (Eq. 4.16).
    stages : dict, only with `return_stages`
        'stage': ``F`` (list of N arrays: ``F[k][y]`` is the best score of a (k+1)-pixel curve
        ending at y) and ``codes`` (the best predecessor's direction code). 'doubling': ``F``
        per level and the ``joins`` (head of the second half).

    Notes
    -----
    Steps: (1) ``F_1(x) = s(x)`` where ``s >= T``, else -inf; (2)
    ``F_{k+1}(y) = s(y) + max_x [F_k(x) + alpha q(x, y)]`` over the x of which y is an allowed
    successor (vectorised with 8 shifted arrays); (3) stop at k = N, take the best
    ``F_N`` and trace the stored direction codes back. **Book issues:** with the printed
    recursion (4.21), ``f_{N-1}(x_N)`` omits ``s(x_N)``, so "pick the best f_{N-1}" must be
    ``max_x [f_{N-1}(x) + s(x)]``; here F includes it. Step 3's "optimizes the left-hand side"
    means the maximand on the right-hand side. In Eq. 4.22 the curve length n is tied to the
    stage index l by the building sequence, not to alpha, and the arguments of
    ``q(x_k, t(x_{k+1}))`` are read as the curvature between the tail of the first piece and
    the head of the second (our interpretation).

    Examples
    --------
    >>> s = np.zeros((5, 6)); s[2, :] = 1.0; s[3, 2] = 2.0
    >>> path, score = dp_edge(s, np.zeros_like(s), 6, alpha=0.0, successors="east")
    >>> path[:, 0].tolist(), score
    ([2, 2, 3, 2, 2, 2], 7.0)
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    N = v.integer(N, "N", min=1)
    alpha = v.number(alpha, "alpha")
    T = v.number(T, "T")
    v.choice(join, "join", ("stage", "doubling"))
    v.boolean(return_stages, "return_stages")
    allowed = allowed_steps(phi, successors)
    valid = s >= T
    if join == "doubling":
        if N & (N - 1):
            raise ValueError(f"`N` must be a power of two with join='doubling', got {N}")
        path, score, stages = _doubling_dp(s, phi, N, alpha, valid, allowed)
    else:
        path, score, stages = _stage_dp(s, phi, N, alpha, valid, allowed)
    return (path, score, stages) if return_stages else (path, score)

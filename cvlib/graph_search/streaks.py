"""Finding all the boundaries: Ramer's strokes, streaks and prime streaks (§4.4.2).

A *stroke* is an edge element with a magnitude and a direction (Ramer used Hueckel's operator;
here a thinned Sobel gradient stands in, :func:`stroke_mask`). *Streaks* are chains of at least
three strokes grown in both directions from the strongest unused stroke, through the four
8-neighbours in front of (or behind) the contour direction (Fig. 4.11b). *Prime streaks* are
what remains after pruning operations (Fig. 4.12, whose drawing is lost; the three operations
here are our interpretation of "similar to the relaxation operations of §3.3.5").

Ballard & Brown §4.4.2, Figs. 4.11-4.13.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..geometry import angdiff, wrap_angle
from ..edges.operators import nonmax_suppression
from .graph import front_neighbors

__all__ = ["stroke_mask", "ramer_streaks", "streak_direction", "delete_short",
           "suppress_parallel", "join_collinear", "prime_streaks", "split_at_corners",
           "fit_segments"]


def stroke_mask(s, phi, thresh):
    """Strokes: pixels whose magnitude exceeds `thresh` and is a maximum across the edge.

    Non-maximum suppression along the gradient direction (quantised to 4 directions), the
    usual thinning of a gradient image: :func:`cvlib.edges.nonmax_suppression` of Chapter 3.
    A substitute for Hueckel strokes (§4.4.2, Fig. 4.13b).

    Examples
    --------
    >>> s = np.array([[0, 1, 3, 1, 0]] * 3, float)
    >>> stroke_mask(s, np.zeros_like(s), 0.5)[1].tolist()
    [False, False, True, False, False]
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    v.same_shape(("s", s), ("phi", phi))
    return nonmax_suppression(s, phi, v.number(thresh, "thresh"))


def _grow(s, phi, usable, start, backward, angle_tol):
    chain, x = [], start
    while True:
        psi = phi[x] + np.pi / 2 + (np.pi if backward else 0.0)
        best, best_s = None, -np.inf
        for dr, dc in front_neighbors(psi, n=4):
            q = (x[0] + int(dr), x[1] + int(dc))
            if (0 <= q[0] < s.shape[0] and 0 <= q[1] < s.shape[1] and usable[q]
                    and abs(angdiff(phi[x], phi[q])) <= angle_tol and s[q] > best_s):
                best, best_s = q, s[q]
        if best is None:
            return chain
        usable[best] = False           # a stroke joins one chain at most
        chain.append(best)
        x = best


def ramer_streaks(s, phi, mask, *, min_strokes=3, angle_tol=np.pi / 4):
    """Ramer's streaks: chains of strokes grown both ways from the most prominent stroke.

    Ballard & Brown §4.4.2, Figs. 4.11b, 4.13.

    Parameters
    ----------
    s, phi : (M, N) array_like
        Stroke magnitude and direction.
    mask : (M, N) array_like of bool
        Where strokes exist (e.g. :func:`stroke_mask`).
    min_strokes : int
        A chain of at least this many strokes is a streak (the book: 3).
    angle_tol : float
        Consecutive strokes must have directions within this angle.

    Returns
    -------
    streaks : list of (K, 2) ndarray of int
        In the order found; each runs from its back end to its front end (the contour
        direction psi = phi + pi/2, brighter side on the left).

    Notes
    -----
    Steps: (1) take the strongest unused stroke; (2) search in front of it: among the 4
    front neighbours, the unused stroke of compatible direction with the largest magnitude,
    until there is none (a gap); (3) the same behind it, with the 4 rear neighbours; (4) a
    chain of at least `min_strokes` strokes is a streak, and its strokes are marked used;
    otherwise only the seed is marked, so the loop ends; (5) repeat while unused strokes
    remain. "Four eight-neighbours in front" is ambiguous when psi is a multiple of 45
    degrees (then only three lie strictly in front): the fourth is the one on the visually
    counter-clockwise side.

    Examples
    --------
    >>> f = np.zeros((10, 10)); f[:, 5:] = 1
    >>> import cvlib; s, phi = cvlib.edges.gradient(f)
    >>> streaks = ramer_streaks(s, phi, stroke_mask(s, phi, 0.1))
    >>> len(streaks), len(streaks[0])
    (1, 10)
    """
    s = v.as_float_array(s, "s", ndim=2)
    phi = v.as_float_array(phi, "phi", ndim=2)
    m = v.as_array(mask, "mask", ndim=2, dtype_kind="bui") != 0
    v.same_shape(("s", s), ("mask", m))
    min_strokes = v.integer(min_strokes, "min_strokes", min=1)
    angle_tol = v.in_range(angle_tol, "angle_tol", 0, np.pi)
    unused = m.copy()
    order = np.argsort(-np.where(m, s, -np.inf), axis=None, kind="stable")[:int(m.sum())]
    streaks = []
    for flat in order:                                              # Step 1
        seed = tuple(int(i) for i in np.unravel_index(flat, s.shape))
        if not unused[seed]:
            continue
        usable = unused.copy()
        usable[seed] = False
        front = _grow(s, phi, usable, seed, False, angle_tol)       # Step 2
        back = _grow(s, phi, usable, seed, True, angle_tol)         # Step 3
        chain = back[::-1] + [seed] + front
        if len(chain) >= min_strokes:                               # Step 4
            streaks.append(np.array(chain, dtype=int))
            for p in chain:
                unused[p] = False
        else:
            unused[seed] = False
    return streaks


def streak_direction(points):
    """The principal direction (radians, modulo pi) and the unit vector of a point chain.

    Examples
    --------
    >>> ang, u = streak_direction([[0, 0], [1, 1], [2, 2]])
    >>> round(float(np.degrees(ang)))
    45
    """
    pts = v.as_points(points, "points", min_count=2)
    d = pts - pts.mean(axis=0)
    _, _, vt = np.linalg.svd(d, full_matrices=False)
    u = vt[0]                                  # (d_row, d_col)
    if np.dot(pts[-1] - pts[0], u) < 0:
        u = -u
    return float(wrap_angle(np.arctan2(u[0], u[1]), np.pi)), u


def delete_short(streaks, min_len=5):
    """Prime-streak operation (a): drop streaks with fewer than `min_len` strokes (Fig. 4.12)."""
    min_len = v.integer(min_len, "min_len", min=1)
    return [st for st in streaks if len(st) >= min_len]


def suppress_parallel(streaks, s, parallel_dist=2.0, angle_tol=np.pi / 8):
    """Prime-streak operation (b): drop a streak running beside a stronger parallel one.

    A streak is suppressed when most of its strokes lie within `parallel_dist` px of a
    stronger streak (larger mean magnitude) of nearly the same direction: a non-maximum
    suppression between streaks, like the relaxation of §3.3.5 (Fig. 4.12).
    """
    s = v.as_float_array(s, "s", ndim=2)
    parallel_dist = v.positive(parallel_dist, "parallel_dist")
    strength = [float(s[tuple(st.T)].mean()) for st in streaks]
    order = np.argsort(strength)[::-1]
    kept = []
    for i in order:
        st = streaks[i]
        ang = streak_direction(st)[0] if len(st) > 1 else 0.0
        shadowed = False
        for j in kept:
            other = streaks[j]
            if len(st) > 1 and len(other) > 1 and \
                    abs(wrap_angle(ang - streak_direction(other)[0], np.pi)) > angle_tol:
                continue
            d = np.min(np.hypot(*(st[:, None, :] - other[None, :, :]).transpose(2, 0, 1)), axis=1)
            if np.mean(d <= parallel_dist) > 0.5:
                shadowed = True
                break
        if not shadowed:
            kept.append(i)
    return [streaks[i] for i in sorted(kept)]


def join_collinear(streaks, gap=4.0, angle_tol=np.pi / 8):
    """Prime-streak operation (c): join streaks whose ends nearly meet along the same line.

    Two streaks are joined when an end of one lies within `gap` px of an end of the other and
    the directions of both streaks and of the gap between them agree within `angle_tol`
    (modulo pi). Repeated until no pair joins (Fig. 4.12).
    """
    gap = v.positive(gap, "gap")
    work = [np.asarray(st) for st in streaks]
    joined = True
    while joined:
        joined = False
        for i in range(len(work)):
            for j in range(i + 1, len(work)):
                a, b = work[i], work[j]
                if len(a) < 2 or len(b) < 2:
                    continue
                ang_a, ang_b = streak_direction(a)[0], streak_direction(b)[0]
                if abs(wrap_angle(ang_a - ang_b, np.pi)) > angle_tol:
                    continue
                for a_seq, b_seq in ((a, b), (a, b[::-1]), (a[::-1], b), (a[::-1], b[::-1])):
                    d = b_seq[0] - a_seq[-1]
                    dist = float(np.hypot(*d))
                    if 0 < dist <= gap and abs(wrap_angle(np.arctan2(d[0], d[1]) - ang_a,
                                                          np.pi)) <= angle_tol:
                        work[i] = np.vstack([a_seq, b_seq])
                        del work[j]
                        joined = True
                        break
                if joined:
                    break
            if joined:
                break
    return work


def prime_streaks(streaks, s, *, min_len=5, parallel_dist=2.0, gap=4.0, angle_tol=np.pi / 8):
    """Prime streaks: join collinear pieces, suppress weaker parallels, delete short streaks.

    Ballard & Brown §4.4.2, Fig. 4.12 (interpretation: the figure is lost).

    Examples
    --------
    >>> a = np.array([[5, c] for c in range(0, 6)]); b = np.array([[5, c] for c in range(9, 15)])
    >>> [len(p) for p in prime_streaks([a, b, a[:2] + [2, 0]], np.ones((20, 20)), min_len=4)]
    [12]
    """
    out = join_collinear(streaks, gap=gap, angle_tol=angle_tol)
    out = suppress_parallel(out, s, parallel_dist=parallel_dist, angle_tol=angle_tol)
    return delete_short(out, min_len=min_len)


def split_at_corners(points, tol=1.5, min_len=4):
    """Split an ordered chain where it bends: recursive splitting at the farthest point.

    A chain whose points all lie within `tol` px of the chord between its ends is one piece;
    otherwise it is split at the point farthest from that chord, and both halves are treated the
    same way (iterative end-point fitting, Ramer's own polygonal approximation; Chapter 8's
    curve splitting). Used to fit straight lines to streaks that turn a corner (Fig. 4.13f).

    Returns
    -------
    pieces : list of (K, 2) ndarray
        Consecutive sub-chains (sharing their end points), each at least `min_len` long.

    Examples
    --------
    >>> L = np.array([[0, c] for c in range(10)] + [[r, 9] for r in range(1, 10)])
    >>> [len(p) for p in split_at_corners(L)]
    [10, 10]
    """
    pts = v.as_points(points, "points", min_count=1)
    tol = v.positive(tol, "tol")
    min_len = v.integer(min_len, "min_len", min=2)

    def split(a, b):
        if b - a < 2:
            return [(a, b)]
        p, q = pts[a], pts[b]
        d = q - p
        n = np.hypot(*d)
        seg = pts[a:b + 1] - p
        dist = np.abs(seg[:, 0] * d[1] - seg[:, 1] * d[0]) / n if n > 0 else np.hypot(*seg.T)
        k = int(np.argmax(dist))
        if dist[k] <= tol:
            return [(a, b)]
        return split(a, a + k) + split(a + k, b)

    return [pts[a:b + 1] for a, b in split(0, len(pts) - 1) if b - a + 1 >= min_len]


def fit_segments(streaks, tol=1.5, min_len=6):
    """Straight segments ``(K, 2, 2)`` fitted to streaks: split at corners, then a line per piece.

    Each piece's line is its principal direction through its centroid, drawn over the piece's
    extent. Ballard & Brown §4.4.2, Fig. 4.13(f).

    Examples
    --------
    >>> L = np.array([[0, c] for c in range(10)] + [[r, 9] for r in range(1, 10)])
    >>> fit_segments([L]).round(6).tolist()
    [[[0.0, 0.0], [0.0, 9.0]], [[0.0, 9.0], [9.0, 9.0]]]
    """
    out = []
    for st in streaks:
        for piece in split_at_corners(st, tol=tol, min_len=min_len):
            _, u = streak_direction(piece)
            c = piece.mean(axis=0)
            t = (piece - c) @ u
            out.append([c + t.min() * u, c + t.max() * u])
    return np.array(out, dtype=float).reshape(-1, 2, 2)

"""Edge relaxation on crack edges (Prager 1980): Ballard & Brown §3.3.5, Algorithm 3.1,
Table 3.1, Figs. 3.20-3.22.

Crack layout (that of :func:`cvlib.edges.crack_edges`): ``Hc[r, c]`` is the horizontal crack
between pixels (r, c) and (r+1, c), running from lattice vertex (r+1, c) to (r+1, c+1);
``Vc[r, c]`` is the vertical crack between (r, c) and (r, c+1), from vertex (r, c+1) to
(r+1, c+1). Vertex (i, j) is the top-left corner of pixel (i, j). Cracks outside the image count
as confidence 0.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .cracks import _check_cracks, crack_edges

__all__ = ["TABLE_3_1", "UPDATE", "vertex_confidences", "vertex_type", "vertex_neighbours",
           "edge_types", "relax_step", "relax", "thin_cracks"]

#: Table 3.1: how an edge of type (i, j) - its two vertex types, unordered - changes.
TABLE_3_1 = {
    "decrement": ((0, 0), (0, 2), (0, 3)),
    "increment": ((1, 1), (1, 2), (1, 3)),
    "leave": ((0, 1), (2, 2), (2, 3), (3, 3)),
}

#: Table 3.1 as a symmetric 4 x 4 matrix: UPDATE[i, j] = -1, +1 or 0 (decrement, increment,
#: leave as is) for an edge whose vertices have types i and j.
UPDATE = np.zeros((4, 4), dtype=int)
for _sign, _name in ((-1, "decrement"), (1, "increment")):
    for _i, _j in TABLE_3_1[_name]:
        UPDATE[_i, _j] = UPDATE[_j, _i] = _sign


def vertex_confidences(a, b, c, q: float = 0.1):
    """conf(0..3) of a vertex from the confidences of its three other cracks.

    Ballard & Brown §3.3.5, Algorithm 3.1 step 2, Fig. 3.21.

    Parameters
    ----------
    a, b, c : float or array_like
        Confidences of the three cracks other than e meeting at the vertex, in any order (they
        are sorted so that a >= b >= c).
    q : float
        The constant that forces weak vertices to type 0 (0.1 "is about right").

    Returns
    -------
    (4, ...) ndarray
        ``conf(0) = (m-a)(m-b)(m-c)``, ``conf(1) = a(m-b)(m-c)``, ``conf(2) = ab(m-c)``,
        ``conf(3) = abc`` with ``m = max(a, b, c, q)``.

    Examples
    --------
    >>> np.round(vertex_confidences(0.25, 0.01, 0.01), 6).tolist()
    [0.0, 0.0144, 0.0006, 2.5e-05]
    """
    q = v.in_range(q, "q", 0, 1)
    s = np.sort(np.stack(np.broadcast_arrays(*(v.as_float_array(x, n, ndim=(0, 1, 2, 3))
                                               for x, n in ((a, "a"), (b, "b"), (c, "c"))))),
                axis=0)
    c_, b_, a_ = s[0], s[1], s[2]
    m = np.maximum(a_, q)
    return np.stack([(m - a_) * (m - b_) * (m - c_), a_ * (m - b_) * (m - c_),
                     a_ * b_ * (m - c_), a_ * b_ * c_])


def vertex_type(a, b, c, q: float = 0.1):
    """The vertex type j in 0..3 that maximises conf(j) (ties go to the lower j).

    Ballard & Brown §3.3.5, Algorithm 3.1 step 2, Fig. 3.21.

    Returns
    -------
    int or int ndarray
        Roughly, how many of the three cracks are edges, judged relative to the strongest of
        them (m) and to q.

    Examples
    --------
    The book's two examples: a type-1 vertex, and a weak one forced to type 0 by q.

    >>> vertex_type(0.25, 0.01, 0.01), vertex_type(0.01, 0.001, 0.001, q=0.1)
    (1, 0)
    """
    t = np.argmax(vertex_confidences(a, b, c, q), axis=0)
    return int(t) if t.ndim == 0 else t


def vertex_neighbours(Hc, Vc):
    """For every crack, the confidences of the three other cracks at each of its two vertices.

    Ballard & Brown §3.3.5, Fig. 3.20(e).

    Returns
    -------
    h_ends : (2, 3, H-1, W) ndarray
        For Hc: [left vertex, right vertex] x the three other cracks there.
    v_ends : (2, 3, H, W-1) ndarray
        For Vc: [top vertex, bottom vertex] x the three other cracks.

    Notes
    -----
    Padding the crack arrays with zeros gives, at every lattice vertex (i, j), its left, right,
    up and down cracks (L, R, U, D arrays of shape (H+1, W+1)). The left end of Hc[r, c] is
    vertex (r+1, c), where the others are its L, U, D; the right end, vertex (r+1, c+1), has
    R, U, D. The top end of Vc[r, c] is vertex (r, c+1) with L, R, U; the bottom end, vertex
    (r+1, c+1), has L, R, D.
    """
    Hc, Vc = _check_cracks(Hc, Vc)
    H, W = Vc.shape[0], Hc.shape[1]
    hp = np.zeros((H + 1, W + 2))
    hp[1:H, 1:W + 1] = Hc
    vp = np.zeros((H + 2, W + 1))
    vp[1:H + 1, 1:W] = Vc
    L, R = hp[:, :W + 1], hp[:, 1:]
    U, D = vp[:H + 1, :], vp[1:, :]
    left = np.stack([A[1:H, 0:W] for A in (L, U, D)])
    right = np.stack([A[1:H, 1:W + 1] for A in (R, U, D)])
    top = np.stack([A[0:H, 1:W] for A in (L, R, U)])
    bottom = np.stack([A[1:H + 1, 1:W] for A in (L, R, D)])
    return np.stack([left, right]), np.stack([top, bottom])


def edge_types(Hc, Vc, q: float = 0.1):
    """The vertex types at both ends of every crack (the edge type is the unordered pair).

    Ballard & Brown §3.3.5, Algorithm 3.1 step 2, Figs. 3.20-3.21.

    Returns
    -------
    h_types : (2, H-1, W) int ndarray
        Types of the left and right vertex of each horizontal crack.
    v_types : (2, H, W-1) int ndarray
        Types of the top and bottom vertex of each vertical crack.
    """
    Hc, Vc = _check_cracks(Hc, Vc)
    h_ends, v_ends = vertex_neighbours(Hc, Vc)
    return (np.argmax(vertex_confidences(*h_ends.transpose(1, 0, 2, 3), q=q), axis=0),
            np.argmax(vertex_confidences(*v_ends.transpose(1, 0, 2, 3), q=q), axis=0))


def relax_step(Hc, Vc, delta: float = 0.2, q: float = 0.1):
    """One synchronous iteration of edge relaxation (Algorithm 3.1 steps 2-3, Table 3.1).

    Ballard & Brown §3.3.5, Algorithm 3.1, Table 3.1.

    Returns
    -------
    Hc, Vc : ndarray
        ``min(1, C + delta)`` for increment types, ``max(0, C - delta)`` for decrement types,
        C unchanged for the others; every crack updated from the previous values.
    """
    Hc, Vc = _check_cracks(Hc, Vc)
    delta = v.in_range(delta, "delta", 0, 1)
    h_types, v_types = edge_types(Hc, Vc, q)
    new = []
    for C, (t0, t1) in ((Hc, h_types), (Vc, v_types)):
        new.append(np.clip(C + delta * UPDATE[t0, t1], 0.0, 1.0))
    return new[0], new[1]


def relax(f=None, cracks=None, delta: float = 0.2, q: float = 0.1, n_iter: int = 5,
          tol: float = 1e-3, return_history: bool = False):
    """Edge relaxation (Prager): raise the confidence of cracks that continue other edges,
    lower that of isolated ones, iterating in parallel.

    Ballard & Brown §3.3.5, Algorithm 3.1, Table 3.1, Figs. 3.20-3.22.

    Parameters
    ----------
    f : (H, W) array_like, optional
        Image; its crack magnitudes give the initial confidences.
    cracks : (Hc, Vc), optional
        Instead of `f`: initial confidences C^0 in [0, 1], used as given (normalise crack
        magnitudes first, as step 0 does for `f`).
    delta : float
        Step of the increment/decrement (the book: 0.1 to 0.3).
    q : float
        Weak-vertex constant of the vertex types (0.1).
    n_iter : int
        Maximum number of iterations (the book's Fig. 3.22 uses 5).
    tol : float
        Stop early when every confidence is within tol of 0 or 1 (step 4).
    return_history : bool
        Also return the list of (Hc, Vc) after every iteration, the initial one first.

    Returns
    -------
    Hc : (H-1, W) ndarray
    Vc : (H, W-1) ndarray
        Final confidences in [0, 1].
    history : list of (Hc, Vc), only if `return_history`

    Notes
    -----
    Steps (Algorithm 3.1): (0) C^0 = crack magnitude / the largest crack magnitude; (1) k = 1;
    (2) classify both vertices of every crack from the *current* confidences of the other
    three cracks there (:func:`vertex_type`); (3) update every crack at once by Table 3.1;
    (4) stop when all C are near 0 or 1, else k += 1 and repeat. Departures from the print:
    the a, b, c of the vertex formulas are the current confidences C^k, not the initial
    "normalized gradient magnitudes" (that would make every iteration identical); the edge
    type is an unordered pair (the text says i >= j while Table 3.1 lists i <= j); and the
    iterations are capped, since "leave as is" types can keep a confidence strictly between 0
    and 1 forever.

    Examples
    --------
    A gap of strength 0.15 in a strong horizontal run closes in five iterations:

    >>> Hc, Vc = np.zeros((1, 7)), np.zeros((2, 6))
    >>> Hc[0] = 1.0; Hc[0, 3] = 0.15
    >>> _, _, hist = relax(cracks=(Hc, Vc), return_history=True)
    >>> [round(float(h[0, 3]), 2) for h, _ in hist]
    [0.15, 0.35, 0.55, 0.75, 0.95, 1.0]
    """
    if (f is None) == (cracks is None):
        raise ValueError("give exactly one of `f` (an image) and `cracks` (Hc, Vc)")
    if f is not None:
        Hc, Vc = crack_edges(f)
    else:
        if not isinstance(cracks, (tuple, list)) or len(cracks) != 2:
            raise TypeError(f"`cracks` must be a pair (Hc, Vc), got {v.describe(cracks)}")
        Hc, Vc = _check_cracks(*cracks)
        if min(Hc.min(), Vc.min()) < 0 or max(Hc.max(), Vc.max()) > 1:
            raise ValueError("`cracks` must hold confidences in [0, 1]; divide crack "
                             "magnitudes by their maximum first")
    n_iter = v.integer(n_iter, "n_iter", min=0)
    tol = v.in_range(tol, "tol", 0, 0.5)
    v.boolean(return_history, "return_history")
    v.in_range(delta, "delta", 0, 1)
    v.in_range(q, "q", 0, 1)
    if f is not None:  # Step 0: initial confidences, normalised by the strongest crack.
        top = max(float(Hc.max()), float(Vc.max()))
        if top > 0:
            Hc, Vc = Hc / top, Vc / top
    history = [(Hc, Vc)]
    for _ in range(n_iter):                                   # Steps 1 and 4: k = 1, 2, ...
        Hc, Vc = relax_step(Hc, Vc, delta, q)                 # Steps 2-3
        history.append((Hc, Vc))
        done = all(np.all(np.minimum(C, 1 - C) <= tol) for C in (Hc, Vc))
        if done:
            break
    return (Hc, Vc, history) if return_history else (Hc, Vc)


def thin_cracks(Hc, Vc):
    """Non-maximum suppression of crack strengths across the edge (not in the book).

    Ballard & Brown §3.3.5 (a preprocessing step for Algorithm 3.1 on real images).

    A horizontal crack is kept only if it is at least as strong as the horizontal cracks just
    above and below it, a vertical crack only if it is at least as strong as those to its left
    and right; the others become 0. A blurred edge spreads over two or three parallel cracks,
    and relaxation reinforces every one of them (each is a continuation of its neighbours);
    thinning first leaves one crack across each edge.

    Returns
    -------
    Hc, Vc : ndarray
        Same shapes, suppressed cracks set to 0.

    Examples
    --------
    >>> Hc = np.array([[1.0, 0.0], [3.0, 0.0], [2.0, 0.0]])    # three parallel cracks
    >>> thin_cracks(Hc, np.zeros((4, 1)))[0][:, 0].tolist()
    [0.0, 3.0, 0.0]
    """
    Hc, Vc = _check_cracks(Hc, Vc)
    hp = np.pad(Hc, ((1, 1), (0, 0)))
    vp = np.pad(Vc, ((0, 0), (1, 1)))
    keep_h = (Hc >= hp[:-2]) & (Hc >= hp[2:])
    keep_v = (Vc >= vp[:, :-2]) & (Vc >= vp[:, 2:])
    return np.where(keep_h, Hc, 0.0), np.where(keep_v, Vc, 0.0)

"""Cooperative stereo (§3.4.2): the Marr-Poggio network of Algorithm 3.2 and its measures."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .matching import _shift_cols

__all__ = ["candidate_matches", "cooperative_sets", "marr_poggio", "read_disparity",
           "unique_correct_fraction"]

def candidate_matches(xl, xr):
    """All pairings of left and right points on one scan line, and the disparities they imply.

    Ballard & Brown §3.4.2, Fig. 3.24 (the stereo matching problem).

    Parameters
    ----------
    xl, xr : (N,) array_like
        Positions of the features along the line in the left and the right image.

    Returns
    -------
    pairs : (N*M, 2) ndarray
        Every ``(x_left, x_right)`` candidate match.
    disparity : (N*M,) ndarray
        ``x_left - x_right`` of each candidate.
    counts : dict
        Disparity -> how many features it puts in correspondence; only one depth plane
        matches all of them when the pattern is a shifted copy.

    Examples
    --------
    >>> pairs, d, counts = candidate_matches([1, 3, 4, 7], [0, 2, 3, 6])
    >>> len(pairs), max(counts, key=counts.get), counts[1.0]
    (16, 1.0, 4)
    """
    xl = v.as_float_array(xl, "xl", ndim=1)
    xr = v.as_float_array(xr, "xr", ndim=1)
    gl, gr = np.meshgrid(xl, xr, indexing="ij")
    pairs = np.column_stack([gl.ravel(), gr.ravel()])
    d = pairs[:, 0] - pairs[:, 1]
    values, counts = np.unique(d, return_counts=True)
    return pairs, d, {float(a): int(b) for a, b in zip(values, counts)}


def cooperative_sets(variant: str = "corrected", n_disparities: int = 7):
    """Excitatory set S and inhibitory set Theta of the Marr-Poggio network, as offsets.

    Ballard & Brown §3.4.2, Algorithm 3.2, Eq. 3.34, Fig. 3.25.

    Parameters
    ----------
    variant : {"corrected", "printed", "lines_of_sight"}
        ``"printed"``: the sets exactly as printed: S = {|x - x'| <= 1, d' = d} and
        Theta = {|x - x'| <= 1, |d - d'| = 1}, both within one row (the node itself is in S).
        ``"corrected"``: S is the 3 x 3 (x, y) neighbourhood in the same disparity plane
        without the node itself (the text's "parallel arrays for different y reinforce"),
        Theta as printed. ``"lines_of_sight"``: Marr & Poggio's original 1976 network: S a
        5 x 5 same-plane neighbourhood without the centre, Theta every other node on the two
        lines of sight through the node.
    n_disparities : int
        Number of disparity planes (bounds the line-of-sight offsets).

    Returns
    -------
    S, theta : (K, 3) int ndarray
        Offsets ``(dd, dy, dx)`` of the neighbours (disparity, row, column).

    Examples
    --------
    >>> S, theta = cooperative_sets("corrected")
    >>> len(S), len(theta)
    (8, 6)
    """
    variant = v.choice(variant, "variant", ("corrected", "printed", "lines_of_sight"))
    n_d = v.integer(n_disparities, "n_disparities", min=1)
    if variant == "printed":
        S = [(0, 0, dx) for dx in (-1, 0, 1)]
        theta = [(dd, 0, dx) for dd in (-1, 1) for dx in (-1, 0, 1)]
    elif variant == "corrected":
        S = [(0, dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)]
        theta = [(dd, 0, dx) for dd in (-1, 1) for dx in (-1, 0, 1)]
    else:
        S = [(0, dy, dx) for dy in range(-2, 3) for dx in range(-2, 3) if (dy, dx) != (0, 0)]
        # left line of sight: same (y, x), other d; right line of sight: x' - d' = x - d
        theta = [(dd, 0, 0) for dd in range(-n_d + 1, n_d) if dd] + \
                [(dd, 0, dd) for dd in range(-n_d + 1, n_d) if dd]
    return np.array(S, dtype=int), np.array(theta, dtype=int)


def _kernel(offsets):
    """A correlation kernel over (d, y, x) with ones at the given offsets."""
    r = np.abs(offsets).max(axis=0)
    k = np.zeros(tuple(2 * r + 1))
    for dd, dy, dx in offsets:
        k[dd + r[0], dy + r[1], dx + r[2]] += 1.0
    return k


def marr_poggio(left, right, d_range=(-3, 3), variant: str = "corrected", eps: float = 1.0,
                T: float = 4.0, n_iter: int = 10, match: str = "equal", min_changes=None,
                return_history: bool = False):
    """Cooperative stereo on a random-dot pair (Marr & Poggio 1976): Algorithm 3.2.

    Ballard & Brown §3.4.2, Algorithm 3.2, Eq. 3.34, Figs. 3.24-3.26.

    Parameters
    ----------
    left, right : (H, W) array_like of bool
        The stereogram (True = dot).
    d_range : (int, int)
        Smallest and largest disparity ``d = x_left - x_right`` of the network.
    variant : {"corrected", "printed", "lines_of_sight"}
        The neighbourhood sets (see :func:`cooperative_sets`); "corrected" is the one that works.
    eps : float
        Weight of the inhibitory sum (the book's equation has an implicit 1).
    T : float
        Node threshold: a node is on next time if its net input exceeds T.
    n_iter : int
        Maximum number of synchronous updates.
    match : {"equal", "dots"}
        ``C0`` is 1 where ``left[y, x] == right[y, x - d]`` ("equal", default) or where both are
        dots ("dots"; use T = 3 then).
    min_changes : int, optional
        Stop early when fewer nodes than this change in one update (the book's convergence
        rule). The corrected network ends in a 2-cycle of a few dozen nodes, so use ~50 or more.
    return_history : bool
        Also return the list of states ``[C0, C1, ...]``.

    Returns
    -------
    disparity : (H, W) ndarray
        Per left pixel, the disparity of the "on" node with the most excitatory support;
        NaN where no node is on.
    C : (D, H, W) bool ndarray
        Final state; ``C[k]`` is disparity ``d_range[0] + k``.
    history : list of (D, H, W) bool ndarray
        Only if `return_history`.

    Notes
    -----
    Steps: (0) ``C0[d, y, x] = 1`` where left pixel (y, x) and right pixel (y, x - d) agree,
    0 where x - d leaves the image. (1) All nodes at once:
    ``C_{n+1} = [ sum_S C_n - eps sum_Theta C_n + C0 > T ]`` (Eq. 3.34), neighbours outside the
    network counting 0. (2) Repeat until fewer than `min_changes` nodes change or `n_iter`
    updates have run.

    Departures from the printed algorithm: the printed S, ``|x - x'| <= 1 and d = d'``, has no y
    term, so a node has at most 3 supporters plus C0 and never exceeds T = 4: the network goes
    dark in one step (``variant="printed"`` shows it). The text asks for reinforcement between
    parallel y arrays, so the corrected S is the 3 x 3 (x, y) neighbourhood. The book gives no
    threshold (and reuses T for the convergence count); eps = 1, T = 4 are the values that the
    specification verified. The iteration is synchronous (Jacobi): every node reads C_n.

    Examples
    --------
    >>> from cvlib.data.random_dots import random_dot_stereogram
    >>> s = random_dot_stereogram((64, 64), [((16, 48, 16, 48), 2)])
    >>> disp, C = marr_poggio(s.left, s.right, d_range=(-3, 3))
    >>> round(unique_correct_fraction(C, s.disparity, (-3, 3)), 2) > 0.85
    True
    """
    left = v.as_array(left, "left", ndim=2, dtype_kind="biu")
    right = v.as_array(right, "right", ndim=2, dtype_kind="biu")
    v.same_shape(("left", left), ("right", right))
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    if d1 < d0:
        raise ValueError(f"`d_range` must be (low, high) with low <= high, got {tuple(d_range)}")
    if max(abs(d0), abs(d1)) >= left.shape[1]:
        raise ValueError(f"`d_range` must be smaller than the image width {left.shape[1]}, "
                         f"got {tuple(d_range)}")
    variant = v.choice(variant, "variant", ("corrected", "printed", "lines_of_sight"))
    eps = v.positive(eps, "eps", strict=False)
    T = v.number(T, "T")
    n_iter = v.integer(n_iter, "n_iter", min=0)
    match = v.choice(match, "match", ("equal", "dots"))
    if min_changes is not None:
        min_changes = v.integer(min_changes, "min_changes", min=0)
    v.boolean(return_history, "return_history")
    left, right = left.astype(bool), right.astype(bool)
    ds = np.arange(d0, d1 + 1)
    # Step 0: the initial matches C0 (0 where x - d falls outside the right image)
    inside = np.stack([_shift_cols(np.ones_like(right), int(d)) for d in ds])
    shifted = np.stack([_shift_cols(right, int(d)) for d in ds])
    if match == "equal":
        C0 = (left[None] == shifted) & inside
    else:
        C0 = left[None] & shifted
    S, theta = cooperative_sets(variant, len(ds))
    k_exc, k_inh = _kernel(S), _kernel(theta)
    c0 = C0.astype(float)
    C = C0.copy()
    history = [C.copy()]
    # Steps 1-2: synchronous updates until few nodes change
    for _ in range(n_iter):
        Cf = C.astype(float)
        net = ndi.correlate(Cf, k_exc, mode="constant") - \
            eps * ndi.correlate(Cf, k_inh, mode="constant") + c0
        new = net > T
        changes = int(np.count_nonzero(new != C))
        C = new
        history.append(C.copy())
        if min_changes is not None and changes < min_changes:
            break
    disparity = _read(C, ds, k_exc)
    if return_history:
        return disparity, C, history
    return disparity, C


def _read(C, ds, k_exc):
    support = np.where(C, ndi.correlate(C.astype(float), k_exc, mode="constant"), -1.0)
    return np.where(C.any(axis=0), ds[np.argmax(support, axis=0)], np.nan).astype(float)


def read_disparity(C, d_range, variant: str = "corrected"):
    """Disparity map of a cooperative-network state (the grey levels of Fig. 3.26).

    Ballard & Brown §3.4.2, Algorithm 3.2, Fig. 3.26.

    Parameters
    ----------
    C : (D, H, W) array_like of bool
        A state, e.g. an entry of ``marr_poggio(..., return_history=True)[2]``.
    d_range : (int, int)
        The disparities of C's planes.
    variant : str
        Whose excitatory neighbourhood breaks ties (see :func:`cooperative_sets`).

    Returns
    -------
    (H, W) ndarray
        Per pixel, the disparity of the "on" node with most excitatory support; NaN where no
        node is on.

    Examples
    --------
    >>> C = np.zeros((3, 2, 2), bool); C[2, 0, 0] = True
    >>> read_disparity(C, (-1, 1)).tolist()
    [[1.0, nan], [nan, nan]]
    """
    C = v.as_array(C, "C", ndim=3, dtype_kind="biu").astype(bool)
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    if d1 - d0 + 1 != C.shape[0]:
        raise ValueError(f"`d_range` {tuple(d_range)} must give {C.shape[0]} disparities")
    S, _ = cooperative_sets(variant, C.shape[0])
    return _read(C, np.arange(d0, d1 + 1), _kernel(S))


def unique_correct_fraction(C, truth, d_range, margin: int = 3, exclude=None) -> float:
    """Fraction of pixels whose only "on" node is at the true disparity (Algorithm 3.2's score).

    Ballard & Brown §3.4.2, Algorithm 3.2 (the measure plotted for Fig. 3.26).

    Parameters
    ----------
    C : (D, H, W) array_like of bool
        A network state from :func:`marr_poggio`.
    truth : (H, W) array_like of int
        True disparity of every left pixel.
    d_range : (int, int)
        The disparities of C's planes.
    margin : int
        Border width left out of the count.
    exclude : (H, W) array_like of bool, optional
        Pixels left out as well (e.g. the occluded ones).

    Returns
    -------
    float
        In [0, 1].

    Examples
    --------
    >>> C = np.zeros((3, 8, 8), bool); C[1] = True
    >>> unique_correct_fraction(C, np.zeros((8, 8), int), (-1, 1), margin=0)
    1.0
    """
    C = v.as_array(C, "C", ndim=3, dtype_kind="biu").astype(bool)
    truth = v.as_array(truth, "truth", ndim=2, dtype_kind="iu")
    if truth.shape != C.shape[1:]:
        raise ValueError(f"`truth` must have shape {C.shape[1:]}, got {truth.shape}")
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    if d1 - d0 + 1 != C.shape[0]:
        raise ValueError(f"`d_range` {tuple(d_range)} must give {C.shape[0]} disparities")
    margin = v.integer(margin, "margin", min=0)
    k = truth - d0
    ok_index = (k >= 0) & (k < C.shape[0])
    on_true = np.take_along_axis(C, np.clip(k, 0, C.shape[0] - 1)[None], 0)[0] & ok_index
    good = on_true & (C.sum(axis=0) == 1)
    keep = np.zeros(truth.shape, bool)
    h, w = truth.shape
    keep[margin:h - margin, margin:w - margin] = True
    if exclude is not None:
        exclude = v.as_array(exclude, "exclude", dtype_kind="b")
        v.same_shape(("truth", truth), ("exclude", exclude))
        keep &= ~exclude
    if not keep.any():
        raise ValueError(f"`margin` = {margin} leaves no pixel to score")
    return float(good[keep].mean())

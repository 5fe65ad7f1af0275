"""Split and merge on a quadtree, and region growing as a search over partitions (§5.4, §5.4.1).

A partition should satisfy Eq. 5.5 (every region homogeneous) and Eq. 5.6 (no two adjacent
regions homogeneous together). Split and merge (Algorithm 5.3, [Horowitz and Pavlidis 1974])
works toward both: it splits inhomogeneous quadtree blocks, merges four homogeneous siblings,
and finally merges adjacent regions of any size and shape. The state-space view (§5.4.1) treats
each partition as a state and each boundary removal as a move, and searches for the best one.

Quadtree blocks (leaves) are ``(row, col, size)``: the block ``f[row:row+size, col:col+size]``;
the four children of a block are taken in the fixed order NW, NE, SW, SE. An image whose sides
are not one power of two is embedded in the next power-of-two square; the blocks' pixels outside
the image are ignored (they never join regions).
"""
from __future__ import annotations

import heapq
import itertools

import numpy as np

from .. import _validate as v
from .blobs import relabel_raster
from .cracks import PairQueue, common_boundaries
from .predicates import H_range, Predicate

__all__ = ["quadtree", "leaf_labels", "split_and_merge", "state_space_merge"]


def _predicate(T, H):
    if H is None:
        if T is None:
            raise TypeError("give a tolerance `T` or a predicate `H`")
        return H_range(T)
    if not callable(H):
        raise TypeError(f"`H` must be a predicate H(f, mask), got {v.describe(H)}")
    return H


def _block_ok(H, f, valid, r, c, s):
    """Does block (r, c, s) satisfy H on its pixels inside the image (None: it has none)?"""
    sub_valid = valid[r:r + s, c:c + s]
    if not sub_valid.any():
        return None
    return bool(H(f[r:r + s, c:c + s], sub_valid))


def _children(r, c, s):
    h = s // 2
    return [(r, c, h), (r, c + h, h), (r + h, c, h), (r + h, c + h, h)]   # NW, NE, SW, SE


def quadtree(f, *, T: float | None = None, H=None, start_level: int | None = None,
             min_size: int = 1, mask=None, return_split: bool = False):
    """Step 1 of split and merge: split inhomogeneous blocks, merge homogeneous siblings.

    Ballard & Brown §5.4, Algorithm 5.3 (step 1).

    Parameters
    ----------
    f : (M, N) array
    T : float, optional
        Tolerance of the default predicate ``H_range(T)`` (max - min <= T).
    H : callable, optional
        A homogeneity predicate ``H(f, mask) -> bool`` (:mod:`cvlib.regions`); overrides `T`.
    start_level : int, optional
        Size (a power of two) of the blocks to start from; default the whole (padded) image.
        Pavlidis starts at an intermediate level, so that both splits and merges happen.
    min_size : int
        Blocks of this size or smaller are never split.
    mask : (M, N) bool array, optional
        Only these pixels take part (default: all).
    return_split : bool
        Also return the leaves after the split phase, before sibling merges.

    Returns
    -------
    leaves : list of (row, col, size)
        The final blocks, sorted; each holds at least one pixel of the image (and `mask`).
    split : list of (row, col, size)
        Only with `return_split`.

    Notes
    -----
    1. Start from the blocks of size `start_level`.
    2. Split: a block whose pixels fail H becomes its four children (recursively).
    3. Merge: four sibling leaves (all leaves, children of one parent) whose union satisfies H
       become their parent; repeat upward until nothing changes. Siblings that lie wholly
       outside the image do not count.

    Starting from the whole image, step 3 finds nothing to merge (each split block failed H),
    which is why the book says to "pick any grid structure" to start from.

    Examples
    --------
    >>> f = np.zeros((4, 4)); f[0, 0] = 1
    >>> quadtree(f, T=0.5)
    [(0, 0, 1), (0, 1, 1), (0, 2, 2), (1, 0, 1), (1, 1, 1), (2, 0, 2), (2, 2, 2)]
    """
    f = v.as_image(f, "f")
    H = _predicate(T, H)
    valid = np.ones(f.shape, bool) if mask is None else v.as_array(mask, "mask", ndim=2,
                                                                   dtype_kind="b")
    v.same_shape(("f", f), ("mask", valid))
    side = 1 << int(np.ceil(np.log2(max(f.shape))))
    start = side if start_level is None else v.integer(start_level, "start_level", min=1)
    if start & (start - 1) or start > side:
        raise ValueError(f"`start_level` must be a power of two <= {side}, got {start}")
    min_size = v.integer(min_size, "min_size", min=1)
    v.boolean(return_split, "return_split")
    # Steps 1-2: split, depth first from the start blocks, on the image (and mask) padded to
    # a power-of-two side.
    fp = np.pad(f, ((0, side - f.shape[0]), (0, side - f.shape[1])), mode="edge")
    vp = np.pad(valid, ((0, side - f.shape[0]), (0, side - f.shape[1])))
    todo = [(r, c, start) for r in range(0, side, start) for c in range(0, side, start)]
    leaves = set()
    while todo:
        r, c, s = todo.pop()
        ok = _block_ok(H, fp, vp, r, c, s)
        if ok is None:
            continue                                  # no pixel of the image in the block
        if ok or s <= min_size:
            leaves.add((r, c, s))
        else:
            todo.extend(_children(r, c, s))
    split = sorted(leaves)
    # Step 3: merge four sibling leaves into their parent while the union is homogeneous.
    # One pass upward suffices: a merge makes a leaf of the next size, tested next.
    size = 1
    while size < side:
        parents = {(r - r % (2 * s), c - c % (2 * s), 2 * s) for r, c, s in leaves if s == size}
        for pr, pc, ps in sorted(parents):
            kids = [k for k in _children(pr, pc, ps) if vp[k[0]:k[0] + size,
                                                           k[1]:k[1] + size].any()]
            if all(k in leaves for k in kids) and _block_ok(H, fp, vp, pr, pc, ps):
                leaves.difference_update(kids)
                leaves.add((pr, pc, ps))
        size *= 2
    return (sorted(leaves), split) if return_split else sorted(leaves)


def leaf_labels(shape, leaves) -> np.ndarray:
    """A label image with one label per quadtree leaf, 1..K in the order of `leaves`.

    Ballard & Brown §5.4 (the regions of the quadtree in Algorithm 5.3).

    Examples
    --------
    >>> leaf_labels((2, 3), [(0, 0, 2), (0, 2, 2)])
    array([[1, 1, 2],
           [1, 1, 2]])
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    labels = np.zeros((h, w), dtype=np.int64)
    for k, (r, c, s) in enumerate(leaves, start=1):
        labels[r:r + s, c:c + s] = k
    return labels


class _Regions:
    """Pixels (flat indices), means and H summaries of merging regions, for the H tests.

    A region's pixels are kept as the list of the index arrays of the regions it absorbed,
    joined only when a test needs them; with a predicate that has a summary (H_range: min and
    max) the union test never does, and a merge costs O(1).
    """

    def __init__(self, f, labels, H):
        self.f, self.shape, self.H = f, f.shape, H
        flat, values = labels.ravel(), f.ravel()
        order = np.argsort(flat, kind="stable")
        keys, starts = np.unique(flat[order], return_index=True)
        self.pixels = {int(k): [idx] for k, idx in zip(keys, np.split(order, starts[1:]))
                       if k > 0}
        self.mean = {k: float(values[p].mean()) for k, (p,) in self.pixels.items()}
        self.size = {k: len(p) for k, (p,) in self.pixels.items()}
        self.fast = isinstance(H, Predicate) and H.summary is not None
        if self.fast:
            self.summary = {k: H.summary(values[p]) for k, (p,) in self.pixels.items()}

    def union_ok(self, i, j):
        H = self.H
        if self.fast:                                   # O(1): from the two summaries
            return bool(H.holds(H.combine(self.summary[i], self.summary[j])))
        idx = np.concatenate(self.pixels[i] + self.pixels[j])
        if not getattr(H, "spatial", True) and isinstance(H, Predicate):
            return H(self.f.ravel()[idx])
        rr, cc = np.unravel_index(idx, self.shape)
        r0, c0 = rr.min(), cc.min()
        box = np.zeros((rr.max() - r0 + 1, cc.max() - c0 + 1), bool)
        box[rr - r0, cc - c0] = True
        return bool(H(self.f[r0:r0 + box.shape[0], c0:c0 + box.shape[1]], box))

    def merge(self, i, j):
        ni, nj = self.size[i], self.size.pop(j)
        self.mean[i] = (ni * self.mean[i] + nj * self.mean.pop(j)) / (ni + nj)
        self.size[i] = ni + nj
        self.pixels[i] += self.pixels.pop(j)
        if self.fast:
            self.summary[i] = self.H.combine(self.summary[i], self.summary.pop(j))


def _connected_pieces(labels, mask, leaves):
    """Zero the pixels outside `mask` and give each 4-connected piece of a leaf its own label.

    A leaf that holds masked-out pixels can fall apart into pieces that do not touch; as one
    label they would make a disconnected region.
    """
    from scipy import ndimage as ndi
    labels = np.where(mask, labels, 0)
    top = int(labels.max())
    for k, (r, c, s) in enumerate(leaves, start=1):
        if mask[r:r + s, c:c + s].all():
            continue
        pieces, n = ndi.label(labels[r:r + s, c:c + s] == k)
        for piece in range(2, n + 1):
            top += 1
            labels[r:r + s, c:c + s][pieces == piece] = top
    return labels


def split_and_merge(f, *, T: float | None = None, H=None, start_level: int | None = None,
                    min_size: int = 1, mask=None, return_leaves: bool = False, leaves=None):
    """Region growing by split and merge on a quadtree, then merging of adjacent regions.

    Ballard & Brown §5.4, Algorithm 5.3 ([Horowitz and Pavlidis 1974]).

    Parameters
    ----------
    f : (M, N) array
    T, H, start_level, min_size, mask
        As in :func:`quadtree`.
    return_leaves : bool
        Also return the quadtree leaves after step 1.
    leaves : list of (row, col, size), optional
        Step 1's leaves when they are at hand already (:func:`quadtree` of the same `f`, `T` or
        `H`, `start_level`, `min_size` and `mask`): step 1 is then not computed again.

    Returns
    -------
    labels : (M, N) int64 ndarray
        1..K in raster order (0 outside `mask`).
    leaves : list of (row, col, size)
        Only with `return_leaves`.

    Notes
    -----
    1. :func:`quadtree`: split inhomogeneous blocks, merge homogeneous groups of four siblings.
    2. Build the 4-adjacency of the leaves. While some adjacent pair has a homogeneous union,
       merge the pair with the closest means (ties: the smaller labels first), update its
       neighbours' candidate pairs, and repeat.

    With a `mask`, a leaf that holds masked-out pixels may fall apart; each of its 4-connected
    pieces starts step 2 as a region of its own, so every final region is connected.

    The book leaves the merge order of step 2 open, but the result depends on it: H of a
    union is not determined by pairwise tests (three regions may pass in pairs and fail
    together). The order is fixed here as stated. Every final region satisfies H (Eq. 5.5),
    and no adjacent pair passes it together (Eq. 5.6, restricted to neighbours).

    Step 2 tests the union of two regions hundreds of thousands of times (at 512²). With
    H_range it does so from the two regions' min and max (the predicate's summary), in O(1);
    other predicates visit the union's pixels. 7.6 s at 512² before, 4.8 s with the summary.

    Examples
    --------
    >>> f = np.array([[0, 0, 1, 1], [0, 0, 1, 1], [0, 0, 0, 0], [5, 5, 0, 0]], float)
    >>> split_and_merge(f, T=0.5)
    array([[1, 1, 2, 2],
           [1, 1, 2, 2],
           [1, 1, 1, 1],
           [3, 3, 1, 1]])
    """
    v.boolean(return_leaves, "return_leaves")
    # Step 1: the quadtree's leaves (split, then merge of homogeneous siblings).
    if leaves is None:
        leaves = quadtree(f, T=T, H=H, start_level=start_level, min_size=min_size, mask=mask)
    f = np.asarray(f, dtype=np.float64)
    H = _predicate(T, H)
    # Step 2: merge adjacent regions, closest means first, while the union is homogeneous.
    labels = leaf_labels(f.shape, leaves)
    if mask is not None:
        labels = _connected_pieces(labels, np.asarray(mask, bool), leaves)
    regions = _Regions(f, labels, H)
    neighbours: dict = {k: set() for k in regions.pixels}
    for i, j in common_boundaries(labels):
        if i > 0:
            neighbours[i].add(j)
            neighbours[j].add(i)

    def score(i, j):        # closest means first, among pairs whose union is homogeneous
        return abs(regions.mean[i] - regions.mean[j]) if regions.union_ok(i, j) else None

    PairQueue(neighbours, score).run(regions.merge)
    out = np.zeros(f.size, dtype=np.int64)
    for k, pieces in regions.pixels.items():
        for idx in pieces:
            out[idx] = k
    out = relabel_raster(out.reshape(f.shape))
    return (out, leaves) if return_leaves else out


# --- §5.4.1: the state-space view --------------------------------------------------------------

def state_space_merge(f, labels0, *, objective=None, lam: float = 1.0,
                      strategy: str = "greedy", max_states: int = 10000):
    """Search the partitions reachable by removing boundaries, for the best by an objective.

    Ballard & Brown §5.4.1 (the state-space approach; a teaching interpretation).

    Parameters
    ----------
    f : (M, N) array
    labels0 : (M, N) int array
        The initial state: an over-segmentation, labels >= 1 (one region per pixel is
        ``np.arange(f.size).reshape(f.shape) + 1``).
    objective : callable, optional
        ``objective(f, labels) -> float`` to minimise. Default: the sum over regions of the
        squared deviations from the region mean, plus ``lam`` times the number of regions.
    strategy : {'greedy', 'best_first'}
        'greedy' takes the best improving move from each state and stops at a state with none;
        'best_first' keeps an OPEN list ordered by value and expands up to `max_states`
        states, returning the best state seen (exhaustive when the limit is not reached).

    Returns
    -------
    labels : (M, N) int64 ndarray
        The best partition found (raster order).
    value : float
        Its objective.
    trace : list of (tuple, float)
        The states taken (greedy) or expanded (best first), as tuples assigning each initial
        region to a group, with their values.

    Notes
    -----
    States are partitions coarser than `labels0` whose regions are connected; a move removes
    the boundary between two adjacent regions (a merge). Inserting a boundary would only lead
    back to a state already reachable, so the search runs over merges. The book gives the
    framing only ([Brice and Fennema 1970], [Feldman and Yakimovsky 1974]); the objective and
    the search strategies are this library's.

    Examples
    --------
    >>> f = np.array([[0., 0., 5., 5.]])
    >>> labels, value, trace = state_space_merge(f, [[1, 2, 3, 4]])
    >>> labels, value
    (array([[1, 1, 2, 2]]), 2.0)
    """
    f = v.as_image(f, "f")
    lab0 = v.as_array(labels0, "labels0", ndim=2, dtype_kind="iu")
    v.same_shape(("f", f), ("labels0", lab0))
    if lab0.min() < 1:
        raise ValueError("`labels0` must label every pixel with a label >= 1")
    lam = v.number(lam, "lam")
    v.choice(strategy, "strategy", ("greedy", "best_first"))
    max_states = v.integer(max_states, "max_states", min=1)
    if objective is not None and not callable(objective):
        raise TypeError(f"`objective` must be callable, got {v.describe(objective)}")
    lab0 = relabel_raster(lab0)
    n = int(lab0.max())
    flat, values = lab0.ravel() - 1, f.ravel() - f.mean()   # centred: q - s^2/c keeps its digits
    count = np.bincount(flat, minlength=n).astype(float)
    total = np.bincount(flat, values, minlength=n)
    squares = np.bincount(flat, values ** 2, minlength=n)
    adjacent = [(i - 1, j - 1) for i, j in common_boundaries(lab0)]

    def to_labels(state):
        return relabel_raster(np.asarray(state)[lab0 - 1] + 1)

    def value(state):
        if objective is not None:
            return float(objective(f, to_labels(state)))
        g = np.asarray(state)
        c, s, q = (np.bincount(g, w, minlength=n) for w in (count, total, squares))
        used = c > 0
        return float(np.sum(q[used] - s[used] ** 2 / c[used]) + lam * used.sum())

    def moves(state):
        pairs = {(min(state[i], state[j]), max(state[i], state[j])) for i, j in adjacent
                 if state[i] != state[j]}
        for a, b in sorted(pairs):
            yield tuple(a if g == b else g for g in state)

    start = tuple(range(n))
    best, best_value = start, value(start)
    trace = [(start, best_value)]
    if strategy == "greedy":
        while True:
            scored = [(value(s), s) for s in moves(best)]
            if not scored or min(scored)[0] >= best_value:
                break
            best_value, best = min(scored)
            trace.append((best, best_value))
    else:
        tie = itertools.count()
        open_list, seen, expanded = [(best_value, next(tie), start)], {start}, 0
        while open_list and expanded < max_states:
            val, _, state = heapq.heappop(open_list)
            expanded += 1
            trace.append((state, val))
            if val < best_value:
                best, best_value = state, val
            for nxt in moves(state):
                if nxt not in seen:
                    seen.add(nxt)
                    heapq.heappush(open_list, (value(nxt), next(tie), nxt))
    return to_labels(best), best_value, trace

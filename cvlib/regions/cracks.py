"""Crack statistics of a label image (common boundaries, perimeters) and greedy pair merging."""
from __future__ import annotations

import heapq

import numpy as np

from .. import _validate as v

__all__ = ["common_boundaries", "crack_perimeters", "BoundaryStats", "PairQueue"]


def _crack_pairs(lab: np.ndarray):
    """The label pairs across every crack (2-D) or voxel face (3-D): two (K,) arrays.

    In 2-D the vertical cracks (between columns) come first, then the horizontal ones.
    """
    lo = [lab[tuple(slice(None, -1) if a == ax else slice(None) for a in range(lab.ndim))]
          for ax in reversed(range(lab.ndim))]
    hi = [lab[tuple(slice(1, None) if a == ax else slice(None) for a in range(lab.ndim))]
          for ax in reversed(range(lab.ndim))]
    return np.concatenate([x.ravel() for x in lo]), np.concatenate([x.ravel() for x in hi])


def common_boundaries(labels, *, outside: int | None = None) -> dict:
    """The common boundary length I (in cracks) of every pair of 4-adjacent regions.

    Ballard & Brown §5.4.2 (the I and W of Eqs. 5.11-5.12; Exercise 5.2).

    Parameters
    ----------
    labels : (M, N) integer array, or (P, M, N) for volumes (voxel faces instead of cracks)
    outside : int, optional
        If given, the image is surrounded by a region with this label (e.g. -1), so the border
        cracks count as boundary with it.

    Returns
    -------
    dict
        ``{(i, j): I}`` with i < j, sorted.

    Examples
    --------
    >>> common_boundaries([[1, 1, 2], [3, 3, 2]])
    {(1, 2): 1, (1, 3): 2, (2, 3): 1}
    """
    lab = v.as_array(labels, "labels", ndim=(2, 3), dtype_kind="iu").astype(np.int64)
    if outside is not None:
        outside = v.integer(outside, "outside")
        if np.any(lab == outside):
            raise ValueError(f"`outside` must not be a label of the image, got {outside}")
        lab = np.pad(lab, 1, constant_values=outside)
    a, b = _crack_pairs(lab)
    diff = a != b
    if outside is not None:
        diff &= ~((a == outside) & (b == outside))
    pairs = np.stack([np.minimum(a, b)[diff], np.maximum(a, b)[diff]], axis=1)
    if len(pairs) == 0:
        return {}
    uniq, counts = np.unique(pairs, axis=0, return_counts=True)
    return {(int(i), int(j)): int(n) for (i, j), n in zip(uniq, counts)}


def crack_perimeters(labels) -> dict:
    """The perimeter of every region, in cracks, image-border cracks included.

    Ballard & Brown §5.4.2 (the perimeters p_i of Eq. 5.11; Exercise 5.2).

    Notes
    -----
    With this definition P(R_i U R_j) = P_i + P_j - 2 I exactly, I being the common boundary.
    ``skimage.measure.perimeter`` is a different (length) estimator. For a (P, M, N) volume the
    result is each region's surface area in voxel faces.

    Examples
    --------
    >>> crack_perimeters([[1, 1, 2]])
    {1: 6, 2: 4}
    """
    lab = v.as_array(labels, "labels", ndim=(2, 3), dtype_kind="iu").astype(np.int64)
    values = np.unique(lab)
    sentinel = values.min() - 1
    a, b = _crack_pairs(np.pad(lab, 1, constant_values=sentinel))
    diff = a != b
    sides = np.concatenate([a[diff], b[diff]])
    sides = sides[sides != sentinel]
    counts = np.searchsorted(values, sides)
    per = np.bincount(counts, minlength=len(values))
    return {int(k): int(n) for k, n in zip(values, per)}


class BoundaryStats:
    """Areas, perimeters and common boundaries of a partition, kept up to date under merges.

    Ballard & Brown §5.4.2 (the P, I and W of Eqs. 5.11-5.12; the area and perimeter of
    Algorithm 5.6).

    Parameters
    ----------
    labels : (M, N) integer array
    weak : dict, optional
        ``{(i, j): W}`` weak-crack counts per adjacent pair (see :func:`cvlib.regions.weak_counts`).

    Attributes
    ----------
    area, perimeter : dict
        label -> pixels, label -> cracks (image border included).
    I, W : dict of dict
        ``I[i][j]`` the common boundary length, ``W[i][j]`` its weak cracks (symmetric).

    Notes
    -----
    Merging j into i: area_i += area_j; P_i += P_j - 2 I_ij; for every other neighbour k,
    I_ik += I_jk and W_ik += W_jk. The identity for P holds because the I_ij cracks between i
    and j were counted once in P_i and once in P_j and are no longer boundary.

    Examples
    --------
    >>> s = BoundaryStats([[1, 1, 2], [3, 3, 2]])
    >>> s.merge(1, 3)
    >>> s.area[1], s.perimeter[1], s.I[1]
    (4, 8, {2: 2})
    """

    def __init__(self, labels, weak: dict | None = None):
        lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu").astype(np.int64)
        values, counts = np.unique(lab, return_counts=True)
        self.area = {int(k): int(n) for k, n in zip(values, counts)}
        self.perimeter = crack_perimeters(lab)
        self.I = self._symmetric(common_boundaries(lab))
        self.W = self._symmetric(weak if weak is not None else {})
        for k in self.area:
            self.I.setdefault(k, {})
            self.W.setdefault(k, {})
        self._merged_into: dict = {}

    @staticmethod
    def _symmetric(pairs: dict) -> dict:
        table: dict = {}
        for (i, j), n in pairs.items():
            table.setdefault(i, {})[j] = n
            table.setdefault(j, {})[i] = n
        return table

    def neighbours(self) -> dict:
        """``{label: set of adjacent labels}``."""
        return {k: set(near) for k, near in self.I.items()}

    def relabel(self, labels) -> np.ndarray:
        """`labels` (the image the statistics were built from) with every merge applied."""
        lab = np.asarray(labels)
        root = {}
        for k in np.unique(lab).tolist():
            r = k
            while r in self._merged_into:
                r = self._merged_into[r]
            root[k] = r
        keys = np.array(sorted(root))
        return np.array([root[k] for k in keys.tolist()])[np.searchsorted(keys, lab)]

    def merge(self, i: int, j: int) -> None:
        """Region j joins region i."""
        self._merged_into[j] = i
        self.area[i] += self.area.pop(j)
        self.perimeter[i] += self.perimeter.pop(j) - 2 * self.I[i].get(j, 0)
        for table in (self.I, self.W):
            table[i].pop(j, None)
            for k, n in table.pop(j).items():
                if k == i:
                    continue
                del table[k][j]
                table[i][k] = table[k][i] = table[i].get(k, 0) + n


class PairQueue:
    """Greedy merging of adjacent regions, best pair first, in a fixed deterministic order.

    Ballard & Brown §5.4 (the merge loops of Algorithms 5.3, 5.4 and 5.6).

    Parameters
    ----------
    neighbours : dict
        ``{label: set of adjacent labels}`` (symmetric).
    score : callable
        ``score(i, j) -> float or None`` for i < j: None when the pair may not merge, otherwise
        a number, *smaller first* (negate a criterion that should be largest first).

    Notes
    -----
    :meth:`run` pushes every admissible pair, then repeatedly pops the pair with the smallest
    (score, i, j), merges j into i (i < j) through the caller's ``merge(i, j)``, and rescores
    the pairs of the merged region. Only pairs involving the merged region can change their
    score, provided the score depends only on the two regions (true for every criterion of
    Chapter 5). This is the rule "sort the candidates by (criterion, min label, max label),
    merge the best, recompute the affected candidates".

    Each pair's current heap entry is remembered; a popped entry that is no longer its pair's
    current one (scored before a change, or the pair is gone) is skipped, and a rescored pair
    whose score did not change keeps its entry. A region that has grown large has hundreds of
    neighbours, and rescoring them all after each of its merges makes the run grow as the
    square of the image: ``merge`` may therefore return the neighbours whose score it may have
    changed, and only those (and j's old neighbours, whose pairs are new) are rescored.
    Boundary melting at 512² took 16-38 s rescoring everything, about 3 s rescoring only those.

    Examples
    --------
    >>> means = {1: 0.0, 2: 0.1, 3: 5.0}
    >>> q = PairQueue({1: {2}, 2: {1, 3}, 3: {2}},
    ...               lambda i, j: abs(means[i] - means[j]) if abs(means[i] - means[j]) < 1 else None)
    >>> q.run(lambda i, j: None)
    [(1, 2)]
    >>> q.neighbours
    {1: {3}, 3: {1}}
    """

    def __init__(self, neighbours: dict, score):
        if not callable(score):
            raise TypeError(f"`score` must be callable, got {v.describe(score)}")
        self.neighbours = {int(k): set(map(int, n)) for k, n in neighbours.items()}
        self.score = score
        self._entry: dict = {}          # (i, j) -> its current heap entry (score, i, j)
        self._heap: list = []

    def _push(self, i, j):
        i, j = min(i, j), max(i, j)
        key = self.score(i, j)
        old = self._entry.get((i, j))
        if old is not None and old[0] == key:
            return                                              # unchanged: keep its entry
        if key is None:
            self._entry.pop((i, j), None)
        else:
            self._entry[(i, j)] = entry = (key, i, j)
            heapq.heappush(self._heap, entry)

    def run(self, merge) -> list:
        """Merge until no pair is admissible; ``merge(i, j)`` updates the caller's statistics.

        ``merge`` may return the neighbours k of the merged region whose score with it may have
        changed besides those of j's old neighbours (which are always rescored); None, or no
        return value, rescores every neighbour.

        Returns the merges made, in order, as (kept, removed) pairs.
        """
        for i, near in self.neighbours.items():
            for j in near:
                if i < j:
                    self._push(i, j)
        done = []
        while self._heap:
            entry = heapq.heappop(self._heap)
            _, i, j = entry
            if self._entry.get((i, j)) is not entry:
                continue                                        # scored before a change
            changed = merge(i, j)
            done.append((i, j))
            del self._entry[(i, j)]
            moved = self.neighbours.pop(j) - {i}                # j's neighbours now touch i
            for k in moved:
                self._entry.pop((min(j, k), max(j, k)), None)
                self.neighbours[k].discard(j)
                self.neighbours[k].add(i)
            self.neighbours[i] |= moved
            self.neighbours[i].discard(j)
            rescore = self.neighbours[i] if changed is None else \
                (moved | set(changed)) & self.neighbours[i]
            for k in sorted(rescore):
                self._push(i, k)
        return done

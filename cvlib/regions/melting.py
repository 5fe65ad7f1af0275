"""The Brice-Fennema supergrid, directed crack boundaries, and boundary melting (§5.4.2).

The supergrid S (Fig. 5.6) interleaves the image grid with its cracks and vertices. With the
lattice convention of the project:

* pixel (r, c) sits at S[2r+1, 2c+1];
* lattice vertex (i, j), 0 <= i <= M, 0 <= j <= N, at S[2i, 2j];
* the horizontal crack below pixel (r, c) at S[2r+2, 2c+1], the vertical crack to its right at
  S[2r+1, 2c+2]; S has shape (2M+1, 2N+1).

A region's boundary is a set of directed cracks, each an edge between two lattice vertices
``((i0, j0), (i1, j1))``, oriented so that the region lies on the left of travel *as seen on the
screen* (counter-clockwise round the outside of the region, clockwise round its holes). In the
frame x = j, y = -i these loops are positively oriented; in (col, row) coordinates their signed
area is negative. Merging two regions deletes the opposite-sense pairs on their common boundary;
splitting inserts them (Fig. 5.7). Boundary melting (Algorithm 5.4) merges regions whose common
boundary is mostly weak.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .blobs import grey_blob_colouring, relabel_raster
from .cracks import BoundaryStats, PairQueue, common_boundaries

__all__ = ["PIXEL", "CRACK_BOUNDARY", "CRACK_INTERIOR", "VERTEX", "supergrid",
           "directed_cracks", "CrackBoundary", "weak_counts", "boundary_melting"]

PIXEL, CRACK_BOUNDARY, CRACK_INTERIOR, VERTEX = 1, 2, 3, 4


def _labels(labels, name="labels"):
    return v.as_array(labels, name, ndim=2, dtype_kind="iu").astype(np.int64)


def supergrid(labels) -> np.ndarray:
    """The Brice-Fennema supergrid of a label image: codes for pixels, cracks and vertices.

    Ballard & Brown §5.4.2, Fig. 5.6.

    Parameters
    ----------
    labels : (M, N) integer array

    Returns
    -------
    (2M+1, 2N+1) uint8 ndarray
        PIXEL (1) at the grey-level sites, CRACK_BOUNDARY (2) at cracks between different
        regions or on the image border, CRACK_INTERIOR (3) at cracks inside a region, VERTEX (4)
        at the lattice vertices (the book's "unassigned" sites).

    Examples
    --------
    >>> supergrid([[1, 2]])
    array([[4, 2, 4, 2, 4],
           [2, 1, 2, 1, 2],
           [4, 2, 4, 2, 4]], dtype=uint8)
    """
    lab = _labels(labels)
    h, w = lab.shape
    S = np.full((2 * h + 1, 2 * w + 1), CRACK_BOUNDARY, dtype=np.uint8)
    S[0::2, 0::2] = VERTEX
    S[1::2, 1::2] = PIXEL
    S[2:-1:2, 1::2] = np.where(lab[:-1] != lab[1:], CRACK_BOUNDARY, CRACK_INTERIOR)
    S[1::2, 2:-1:2] = np.where(lab[:, :-1] != lab[:, 1:], CRACK_BOUNDARY, CRACK_INTERIOR)
    return S


def _directed(lab: np.ndarray, outside: int | None):
    """(labels, edges) of every directed boundary crack; edges (E, 2, 2) lattice vertices."""
    sentinel = outside if outside is not None else int(lab.min()) - 1
    p = np.pad(lab, 1, constant_values=sentinel)
    out_lab, out_edge = [], []
    # vertical cracks between padded (r', c') on the left and (r', c'+1) on the right
    r, c = np.nonzero(p[:, :-1] != p[:, 1:])
    top, bottom = np.stack([r - 1, c], -1), np.stack([r, c], -1)
    out_lab += [p[r, c], p[r, c + 1]]
    out_edge += [np.stack([bottom, top], 1), np.stack([top, bottom], 1)]  # left: up, right: down
    # horizontal cracks between padded (r', c') above and (r'+1, c') below
    r, c = np.nonzero(p[:-1, :] != p[1:, :])
    left, right = np.stack([r, c - 1], -1), np.stack([r, c], -1)
    out_lab += [p[r, c], p[r + 1, c]]
    out_edge += [np.stack([left, right], 1), np.stack([right, left], 1)]  # above: right, below: left
    labs, edges = np.concatenate(out_lab), np.concatenate(out_edge)
    keep = labs != sentinel if outside is None else np.ones(len(labs), bool)
    return labs[keep], edges[keep]


def directed_cracks(labels, outside: int | None = None) -> dict:
    """Every region's boundary as directed cracks, the region on the left (visually CCW).

    Ballard & Brown §5.4.2, Figs. 5.6-5.7 (the directed crack edges of [Brice and Fennema 1970]).

    Parameters
    ----------
    labels : (M, N) integer array
    outside : int, optional
        Give the surrounding region this label (e.g. -1): it gets the reversed border cracks.

    Returns
    -------
    dict
        ``{label: (E, 2, 2) int64 array}``: edge k runs from lattice vertex ``[k, 0]`` to
        ``[k, 1]`` (each a (row, col) vertex), sorted.

    Notes
    -----
    Vertical crack between (r, c) in A and (r, c+1) in B: A gets (r+1, c+1) -> (r, c+1) and B
    gets (r, c+1) -> (r+1, c+1). Horizontal crack between (r, c) in A and (r+1, c) in B: A gets
    (r+1, c) -> (r+1, c+1) and B the reverse. Border cracks belong to the pixel's region (and,
    with `outside`, reversed to the surrounding region). Each region's edges form closed loops
    (in-degree = out-degree at every vertex), and the shoelace sum over them in the frame
    (x = j, y = -i) is the region's pixel count.

    Examples
    --------
    >>> directed_cracks([[7]])[7].tolist()
    [[[0, 0], [1, 0]], [[0, 1], [0, 0]], [[1, 0], [1, 1]], [[1, 1], [0, 1]]]
    """
    lab = _labels(labels)
    if outside is not None:
        outside = v.integer(outside, "outside")
        if np.any(lab == outside):
            raise ValueError(f"`outside` must not be a label of the image, got {outside}")
    labs, edges = _directed(lab, outside)
    out = {}
    for k in np.unique(labs):
        e = edges[labs == k]
        out[int(k)] = e[np.lexsort(e.reshape(len(e), 4).T[::-1])]
    return out


def _left_pixel(edge):
    """The pixel (row, col) on the left of a directed crack (the region it bounds)."""
    (i0, j0), (i1, j1) = edge
    if j0 == j1:                                   # vertical: up -> left pixel, down -> right
        return (min(i0, i1), j0 - 1) if i1 < i0 else (min(i0, i1), j0)
    return (i0 - 1, min(j0, j1)) if j1 > j0 else (i0, min(j0, j1))


class CrackBoundary:
    """Regions stored as sets of directed cracks, merged and split as in Fig. 5.7.

    Ballard & Brown §5.4.2, Fig. 5.7.

    Parameters
    ----------
    labels : (M, N) integer array

    Attributes
    ----------
    edges : dict
        ``{label: set of ((i0, j0), (i1, j1))}``, as in :func:`directed_cracks`.

    Examples
    --------
    >>> cb = CrackBoundary([[1, 2]])
    >>> cb.merge(1, 2)
    1
    >>> sorted(cb.edges), len(cb.edges[1])
    ([1], 6)
    """

    def __init__(self, labels):
        self._labels = _labels(labels).copy()
        self.edges = {k: {tuple(map(tuple, e)) for e in arr.tolist()}
                      for k, arr in directed_cracks(self._labels).items()}

    def merge(self, i: int, j: int) -> int:
        """Merge region j into region i: delete the opposite-sense pairs they share.

        Returns the number of cracks of the deleted common boundary.
        """
        for name, k in (("i", i), ("j", j)):
            if k not in self.edges:
                raise ValueError(f"`{name}` must be a region label, got {k!r}")
        if i == j:
            raise ValueError(f"`i` and `j` must be different regions, got {i} twice")
        shared = {e for e in self.edges[i] if (e[1], e[0]) in self.edges[j]}
        self.edges[i] = (self.edges[i] - shared) | \
            (self.edges.pop(j) - {(e[1], e[0]) for e in shared})
        self._labels[self._labels == j] = i
        return len(shared)

    def split(self, label: int, crack_path) -> int:
        """Split a region along a path of cracks by inserting opposite-sense pairs.

        Parameters
        ----------
        label : int
            The region to split.
        crack_path : (K, 2) array of lattice vertices (row, col)
            Consecutive vertices one crack apart; every crack must lie inside the region (both
            of its pixels in it) and the path must cut the region in two.

        Returns
        -------
        int
            The new label (one more than the largest), given to the side that does not hold
            the region's first pixel in raster order.
        """
        if label not in self.edges:
            raise ValueError(f"`label` must be a region label, got {label!r}")
        path = v.as_array(crack_path, "crack_path", ndim=2, dtype_kind="iu")
        if path.shape[1] != 2 or len(path) < 2:
            raise ValueError(f"`crack_path` must have shape (K, 2) with K >= 2, got {path.shape}")
        cracks = [tuple(map(tuple, pair)) for pair in zip(path[:-1].tolist(), path[1:].tolist())]
        region = self._labels == label
        cut_h = np.zeros((region.shape[0] - 1, region.shape[1]), bool)   # below (r, c)
        cut_v = np.zeros((region.shape[0], region.shape[1] - 1), bool)   # right of (r, c)
        for a, b in cracks:
            if abs(a[0] - b[0]) + abs(a[1] - b[1]) != 1:
                raise ValueError(f"`crack_path` must step one crack at a time, got {a} -> {b}")
            p, q = _left_pixel((a, b)), _left_pixel((b, a))
            inside = all(0 <= x[0] < region.shape[0] and 0 <= x[1] < region.shape[1]
                         and region[x] for x in (p, q))
            if not inside:
                raise ValueError(f"`crack_path` crack {a} -> {b} is not inside region {label}")
            if a[0] == b[0]:
                cut_h[min(p[0], q[0]), p[1]] = True
            else:
                cut_v[p[0], min(p[1], q[1])] = True
        side = _cut_components(region, cut_h, cut_v)
        if side.max() != 2:
            raise ValueError(f"`crack_path` must cut region {label} in two, "
                             f"it leaves {int(side.max())} piece(s)")
        new = max(self.edges) + 1
        self._labels[side == 2] = new
        both = self.edges.pop(label) | {e for a, b in cracks for e in ((a, b), (b, a))}
        self.edges[label], self.edges[new] = set(), set()
        for e in both:                                  # each crack goes to its left pixel
            self.edges[int(self._labels[_left_pixel(e)])].add(e)
        return new

    def to_labels(self) -> np.ndarray:
        """The label image of the current regions."""
        return self._labels.copy()


def _cut_components(region, cut_h, cut_v):
    """4-connected pieces of `region` when the cut cracks are not crossed (1, 2, ... raster)."""
    h, w = region.shape
    idx = -np.ones((h, w), np.int64)
    idx[region] = np.arange(region.sum())
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    a = np.r_[idx[:, :-1][region[:, :-1] & region[:, 1:] & ~cut_v],
              idx[:-1][region[:-1] & region[1:] & ~cut_h]]
    b = np.r_[idx[:, 1:][region[:, :-1] & region[:, 1:] & ~cut_v],
              idx[1:][region[:-1] & region[1:] & ~cut_h]]
    n = int(region.sum())
    _, comp = connected_components(coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n)),
                                   directed=False)
    out = np.zeros((h, w), np.int64)
    out[region] = comp + 1
    return relabel_raster(out)


# --- boundary melting (Algorithm 5.4) -----------------------------------------------------------

def weak_counts(f, labels, T1: float) -> dict:
    """W for every pair of adjacent regions: the weak cracks (|f(x_i) - f(x_j)| < T1) they share.

    Ballard & Brown §5.4.2, Eqs. 5.9-5.10 (s_ij and w_ij), the W of Eqs. 5.11-5.12.

    Returns
    -------
    dict
        ``{(i, j): W}`` for every adjacent pair i < j (W may be 0).

    Examples
    --------
    >>> weak_counts([[0., 0.1, 5.]], [[1, 2, 3]], T1=0.5)
    {(1, 2): 1, (2, 3): 0}
    """
    f = v.as_image(f, "f")
    lab = _labels(labels)
    v.same_shape(("f", f), ("labels", lab))
    T1 = v.positive(T1, "T1")
    out = dict.fromkeys(common_boundaries(lab), 0)
    for a, b, s in ((lab[:, :-1], lab[:, 1:], np.abs(f[:, :-1] - f[:, 1:])),
                    (lab[:-1], lab[1:], np.abs(f[:-1] - f[1:]))):
        weak = (a != b) & (s < T1)                                  # w_ij = 1 (Eq. 5.10)
        pairs = np.stack([np.minimum(a, b)[weak], np.maximum(a, b)[weak]], 1)
        for (i, j), n in zip(*np.unique(pairs, axis=0, return_counts=True)):
            out[(int(i), int(j))] += int(n)
    return out


def boundary_melting(f, T1: float, T2: float = 0.5, T3: float = 0.75, *, T0: float | None = 0.0,
                     step3: str = "fraction", return_history: bool = False):
    """Region growing by boundary melting: merge regions across mostly weak boundaries.

    Ballard & Brown §5.4.2, Algorithm 5.4, Eqs. 5.9-5.12 ([Brice and Fennema 1970]).

    Parameters
    ----------
    f : (M, N) array
        Grey levels.
    T1 : float > 0
        A crack is weak when s_ij = |f(x_i) - f(x_j)| < T1 (Eqs. 5.9-5.10).
    T2 : float
        Phagocyte threshold: merge when W / min(P_i, P_j) >= T2 (Eq. 5.11).
    T3 : float
        Weakness threshold: merge when W / I >= T3 (``step3='fraction'``) or W >= T3
        (``step3='count'``, Eq. 5.12 as printed).
    T0 : float or None
        Step 1 joins neighbours with s_ij <= T0; 0 gives Brice and Fennema's "atomic regions"
        of equal grey level. None is the book's literal step 1 (s_ij < T1), see Notes.
    step3 : {'fraction', 'count'}
    return_history : bool
        Also return the merges of steps 2 and 3.

    Returns
    -------
    labels : (M, N) int64 ndarray
        1..K, raster order.
    history : list of dict
        Only with `return_history`: per merge its ``step``, the regions ``kept`` and
        ``removed``, and ``W``, ``I``, ``P_kept``, ``P_removed``, ``P_union``, ``ratio``.

    Notes
    -----
    W is the number of weak cracks on the common boundary of two regions, I its length, P a
    perimeter (all in cracks, border cracks included); s_ij is a fixed property of each crack.

    1. Remove the boundary between neighbouring pixels x_i, x_j in different regions when
       s_ij <= T0 (connected components, since the criterion is transitive).
    2. Phagocyte: while some adjacent pair has W / min(P_i, P_j) >= T2, merge the pair with
       the largest ratio (ties: smaller labels first), updating W, I and P
       (P_union = P_i + P_j - 2 I).
    3. Weakness: the same with W / I >= T3 (or W >= T3).

    After a merge only some ratios change: those of j's old boundaries (W and I add up), and in
    step 2 those whose min(P_i, P_k) moves with P_i. The queue rescores only these, which gives
    the same merges as rescanning every boundary (16-38 s at 512², now about 3 s).

    Departures from the printed book. Read literally, step 1 removes *every* weak crack
    (w_ij = 1) between different regions, so afterwards W = 0 on every boundary and steps 2
    and 3 can never fire; Brice and Fennema start instead from atomic regions of equal grey
    level, which is the default here (``T0=None`` keeps the literal reading). Eq. 5.10 writes
    w_k and s_k for w_ij and s_ij. Eq. 5.12 prints an absolute count W >= T3, which depends on
    the region's size; Brice and Fennema's weakness heuristic uses the fraction of the common
    boundary that is weak, the default. T2 = 0.5 and T3 = 0.75 are the usual textbook values
    (the book gives none).

    Examples
    --------
    >>> f = np.array([[0, 0, 0, 9], [0, 1, 0, 9], [0, 0, 0, 9]], float)
    >>> boundary_melting(f, T1=2)
    array([[1, 1, 1, 2],
           [1, 1, 1, 2],
           [1, 1, 1, 2]])
    """
    f = v.as_image(f, "f")
    T1 = v.positive(T1, "T1")
    T2 = v.positive(T2, "T2")
    T3 = v.positive(T3, "T3")
    if T0 is not None:
        T0 = v.positive(T0, "T0", strict=False)
    v.choice(step3, "step3", ("fraction", "count"))
    v.boolean(return_history, "return_history")
    # Step 1: atomic regions (or the literal: every weak crack removed)
    labels = grey_blob_colouring(f, T1, strict=True) if T0 is None else grey_blob_colouring(f, T0)
    stats = BoundaryStats(labels, weak_counts(f, labels, T1))
    W, I, P = stats.W, stats.I, stats.perimeter
    history: list = []
    step = [2]

    def ratio(i, j):
        if step[0] == 2:
            return W[i][j] / min(P[i], P[j])                       # Eq. 5.11
        return W[i][j] / I[i][j] if step3 == "fraction" else float(W[i][j])  # Eq. 5.12

    def score(i, j):
        r = ratio(i, j)
        return -r if r >= (T2 if step[0] == 2 else T3) else None   # the largest ratio first

    def merge(i, j):
        history.append({"step": step[0], "kept": i, "removed": j, "W": W[i][j], "I": I[i][j],
                        "P_kept": P[i], "P_removed": P[j],
                        "P_union": P[i] + P[j] - 2 * I[i][j], "ratio": ratio(i, j)})
        P_before = P[i]
        stats.merge(i, j)
        # Which boundaries of i changed their ratio? Those that were j's (W and I grew, or
        # they are new), which the queue rescores anyway, and in step 2 those whose
        # min(P_i, P_k) moved with P_i: the neighbours with P_k > min(old P_i, new P_i).
        if step[0] == 3:
            return ()
        low = min(P_before, P[i])
        return [k for k in I[i] if P[k] > low]

    queue = PairQueue(stats.neighbours(), score)
    queue.run(merge)                                                # Step 2
    step[0] = 3
    PairQueue(queue.neighbours, score).run(merge)                   # Step 3
    final = relabel_raster(stats.relabel(labels))
    return (final, history) if return_history else final

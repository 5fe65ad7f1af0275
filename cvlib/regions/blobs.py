"""Blob colouring (Algorithm 5.1) and label images: relabelling, connectivity, partitions."""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["blob_colouring", "grey_blob_colouring", "relabel_raster", "same_partition",
           "is_connected", "is_partition"]


# --- blob colouring (Algorithm 5.1) -------------------------------------------------------------

def _find(parent: np.ndarray, a: int) -> int:
    """Root of colour `a` in the equivalence forest, compressing the path on the way."""
    root = a
    while parent[root] != root:
        root = parent[root]
    while parent[a] != root:
        parent[a], a = root, parent[a]
    return root


def _union(parent: np.ndarray, a: int, b: int) -> None:
    """Record "colour a is equivalent to colour b": the larger root points to the smaller."""
    ra, rb = _find(parent, a), _find(parent, b)
    if ra != rb:
        parent[max(ra, rb)] = min(ra, rb)


def _template(eight: bool):
    """Offsets of the L-shaped template (Fig. 5.1): x_L, x_U, and with 8-connectivity x_UL, x_UR."""
    return [(0, -1), (-1, 0)] + ([(-1, -1), (-1, 1)] if eight else [])


def _links(f: np.ndarray, active: np.ndarray, tol: float, strict: bool, eight: bool):
    """For each template offset, the pixels that join the neighbour at that offset.

    A pixel joins a neighbour when both are active and ||f(x_C) - f(neighbour)|| <= tol (< tol
    if `strict`); f may have channels (last axis), compared by Euclidean distance.
    """
    rows, cols = active.shape
    links = []
    for dr, dc in _template(eight):
        ok = np.zeros((rows, cols), bool)
        here = (slice(max(-dr, 0), rows - max(dr, 0)), slice(max(-dc, 0), cols - max(dc, 0)))
        there = (slice(max(dr, 0), rows + min(dr, 0)), slice(max(dc, 0), cols + min(dc, 0)))
        diff = f[here] - f[there]
        dist = np.sqrt((diff ** 2).sum(-1)) if f.ndim == 3 else np.abs(diff)
        ok[here] = active[here] & active[there] & ((dist < tol) if strict else (dist <= tol))
        links.append(ok)
    return links


def _scan(active: np.ndarray, links: list, eight: bool):
    """The first pass of Algorithm 5.1: provisional colours and the equivalences found.

    x_C (an active pixel) copies the colour of the first template neighbour it joins (x_L,
    then x_U; with 8-connectivity also x_UL and x_UR); every other joined neighbour's colour is
    recorded as equivalent; when it joins none, x_C gets a new colour k.
    """
    rows, cols = active.shape
    colour = np.zeros((rows, cols), dtype=np.int64)
    parent = np.zeros(rows * cols + 1, dtype=np.int64)   # colour -> parent colour
    pairs = []                                           # equivalences, as recorded
    template = _template(eight)
    k = 1                                                # the next new colour
    for r in range(rows):
        for c in range(cols):
            if not active[r, c]:
                continue                                 # background: not coloured
            mine = 0
            for (dr, dc), joins in zip(template, links):
                if not joins[r, c]:                      # outside, background, or not similar
                    continue
                theirs = colour[r + dr, c + dc]
                if mine == 0:
                    mine = theirs                        # copy the neighbour's colour
                elif theirs != mine and _find(parent, theirs) != _find(parent, mine):
                    pairs.append((int(mine), int(theirs)))   # the two colours are equivalent
                    _union(parent, mine, theirs)
            if mine == 0:                                # no match: a new colour, x_C := k
                mine = k
                parent[k] = k
                k += 1
            colour[r, c] = mine
    return colour, parent[:k], pairs


def _resolve(colour: np.ndarray, parent: np.ndarray) -> np.ndarray:
    """Second pass: every colour becomes its class's root, then 1..K in raster order."""
    roots = np.array([_find(parent, a) for a in range(len(parent))], dtype=np.int64)
    return relabel_raster(roots[colour])


def blob_colouring(image, connectivity: int = 4, *, return_provisional: bool = False):
    """Label the connected blobs of 1-pixels of a binary image (blob colouring).

    Ballard & Brown §5.2, Algorithm 5.1, Fig. 5.1.

    Parameters
    ----------
    image : (M, N) array of bool or of 0/1 numbers
        The binary image; 1 (True) pixels are object, 0 background.
    connectivity : {4, 8}
        4 (the book's choice) or 8 (the L-template also looks at the two upper diagonals).
    return_provisional : bool
        Also return the colours of the first scan and the equivalences it recorded.

    Returns
    -------
    labels : (M, N) int64 ndarray
        0 on the background, 1..K on the blobs, numbered in raster order of their first pixel
        (the same numbering as ``scipy.ndimage.label``).
    provisional : (M, N) int64 ndarray
        Only with `return_provisional`: the colours after the first scan (one blob may carry
        several).
    equivalences : list of (int, int)
        Only with `return_provisional`: the pairs of provisional colours found equivalent, in
        the order the scan met them.

    Notes
    -----
    Steps (x_C the current pixel, x_U the one above, x_L the one to the left; outside = 0):

    1. Scan rows top to bottom, each left to right, with the L-shaped template of Fig. 5.1.
    2. f(x_C) = 0: skip. Only x_U (only x_L) is 1: copy its colour. Both are 1: copy x_L's
       colour and, if the two colours differ, record that they are equivalent. Neither: give
       x_C the new colour k and increase k.
    3. Resolve the equivalences (Exercise 5.1): the table is a union-find forest in which each
       class's root is its smallest colour; a second pass replaces every colour by its root and
       numbers the roots 1..K. One scan is therefore not enough on its own: a U-shaped blob gets
       two colours whose equivalence is only known at the bottom of the U.

    Departures from the printed book: in the "new colour" case the book assigns the new colour
    to x_L; it belongs to x_C. The equivalence is recorded only when the colours differ, and
    the book leaves its resolution open (union-find is used here).

    The scan is a plain Python loop, as sequential as the book's (which neighbours are 1 is
    looked up in arrays computed beforehand): a 512 x 512 image takes about 0.3-0.6 s (measured
    on a loaded 2-core machine), fast enough that compiling it (numba) is not worth its
    compile time. ``scipy.ndimage.label`` does the same in C.

    Examples
    --------
    >>> u = np.array([[1, 0, 1],
    ...               [1, 0, 1],
    ...               [1, 1, 1]])
    >>> labels, provisional, equivalences = blob_colouring(u, return_provisional=True)
    >>> provisional
    array([[1, 0, 2],
           [1, 0, 2],
           [1, 1, 1]])
    >>> equivalences
    [(1, 2)]
    >>> int(labels.max())
    1
    """
    arr = v.as_array(image, "image", ndim=2, dtype_kind="buif")
    if arr.dtype != bool and not np.all((arr == 0) | (arr == 1)):
        bad = np.unique(arr[(arr != 0) & (arr != 1)])[:3]
        raise ValueError(f"`image` must be binary (bool or 0/1), got values such as {bad.tolist()}"
                         "; for grey-level images use grey_blob_colouring")
    v.choice(connectivity, "connectivity", (4, 8))
    v.boolean(return_provisional, "return_provisional")
    active = arr != 0
    links = _links(arr.astype(np.float64), active, 0, False, connectivity == 8)
    colour, parent, pairs = _scan(active, links, connectivity == 8)
    labels = _resolve(colour, parent)
    return (labels, colour, pairs) if return_provisional else labels


def grey_blob_colouring(image, tol: float, connectivity: int = 4, *, strict: bool = False,
                        return_provisional: bool = False):
    """Grow regions of "approximately equal" grey levels with the blob-colouring scan.

    Ballard & Brown §5.2 (the grey-level variant of Algorithm 5.1).

    Parameters
    ----------
    image : (M, N) array, or (M, N, C) for colour (Euclidean distance between pixels)
        Grey levels.
    tol : float >= 0
        x_C joins the region of a template neighbour x_n when |f(x_C) - f(x_n)| <= tol.
    connectivity : {4, 8}
    strict : bool
        Join when the difference is < tol instead (the weak cracks of Eq. 5.10).
    return_provisional : bool
        As in :func:`blob_colouring`.

    Returns
    -------
    labels : (M, N) int64 ndarray
        Every pixel labelled 1..K (raster order); each region is a connected component of the
        graph linking neighbours whose grey levels differ by at most `tol`.

    Notes
    -----
    The book only says that x_C joins x_U when f(x_C) is "approximately equal" to f(x_U); here
    that means ``abs(difference) <= tol``. The test compares *neighbours*, never a region's
    mean or seed, so a region can drift: a slow ramp whose steps are all below `tol` becomes
    one region however large its total range (shown in the Chapter 5 notebook; this is why
    §5.3 turns to global thresholds). ``skimage.segmentation.flood`` differs: it compares with
    the seed value; :func:`cvlib.texture.grow_regions` (Chapter 6) with the region's running
    mean, which is what texel and texture segmentation need.

    Examples
    --------
    >>> ramp = np.array([[0., 1., 2., 3., 9.]])
    >>> grey_blob_colouring(ramp, tol=1)
    array([[1, 1, 1, 1, 2]])
    """
    f = v.as_image(image, "image", ndim=(2, 3))
    tol = v.positive(tol, "tol", strict=False)
    v.choice(connectivity, "connectivity", (4, 8))
    v.boolean(strict, "strict")
    v.boolean(return_provisional, "return_provisional")
    active = np.ones(f.shape[:2], bool)
    links = _links(f, active, tol, strict, connectivity == 8)
    colour, parent, pairs = _scan(active, links, connectivity == 8)
    labels = _resolve(colour, parent)
    return (labels, colour, pairs) if return_provisional else labels


# --- label images -------------------------------------------------------------------------------

def relabel_raster(labels, background: int | None = 0) -> np.ndarray:
    """Renumber a label image 1..K in raster order of each label's first pixel.

    Ballard & Brown §5.1 (the label convention of Chapter 5).

    Parameters
    ----------
    labels : (M, N) integer array
    background : int or None
        This value stays 0 (None: every value is a region).

    Returns
    -------
    (M, N) int64 ndarray

    Notes
    -----
    ``skimage.segmentation.relabel_sequential`` keeps the order of the label *values*; this
    function orders by position, which is what ``scipy.ndimage.label`` produces.

    Examples
    --------
    >>> relabel_raster(np.array([[7, 7, 3], [0, 3, 3]]))
    array([[1, 1, 2],
           [0, 2, 2]])
    """
    lab = v.as_array(labels, "labels", ndim=(1, 2, 3), dtype_kind="biu")
    flat = lab.ravel()
    values, first, inverse = np.unique(flat, return_index=True, return_inverse=True)
    keep = np.ones(len(values), bool) if background is None else values != background
    order = np.argsort(first[keep], kind="stable")
    new = np.zeros(len(values), dtype=np.int64)
    new[np.flatnonzero(keep)[order]] = np.arange(1, keep.sum() + 1)
    return new[inverse].reshape(lab.shape)


def same_partition(a, b) -> bool:
    """True when two label images describe the same partition (equal up to renaming labels).

    Ballard & Brown §5.1, Eqs. 5.3-5.4 (a partition is a set of regions, not a numbering).

    Examples
    --------
    >>> same_partition([[1, 1, 2]], [[5, 5, 0]]), same_partition([[1, 1, 2]], [[5, 6, 6]])
    (True, False)
    """
    a = v.as_array(a, "a", dtype_kind="biu")
    b = v.as_array(b, "b", dtype_kind="biu")
    v.same_shape(("a", a), ("b", b))
    pairs = np.unique(np.stack([a.ravel(), b.ravel()], axis=1), axis=0)
    return len(pairs) == len(np.unique(a)) == len(np.unique(b))


def is_connected(mask, connectivity: int = 4) -> bool:
    """Is the set of True pixels one connected region (Eqs. 5.1-5.2)?

    Ballard & Brown §5.1, Eqs. 5.1-5.2.

    Notes
    -----
    Eq. 5.1 defines "connected" in terms of itself; it means that consecutive points of the
    path are *adjacent* (4- or 8-neighbours). An empty set is not a region.

    Examples
    --------
    >>> diagonal = np.eye(2, dtype=bool)
    >>> is_connected(diagonal), is_connected(diagonal, connectivity=8)
    (False, True)
    """
    m = v.as_array(mask, "mask", ndim=2, dtype_kind="b")
    v.choice(connectivity, "connectivity", (4, 8))
    return bool(m.any()) and int(blob_colouring(m, connectivity).max()) == 1


def is_partition(labels, *, require_connected: bool = True, connectivity: int = 4,
                 unassigned: int = 0) -> bool:
    """Is a label image a partition: every pixel labelled (5.3), each region connected (5.2)?

    Ballard & Brown §5.1, Eqs. 5.2-5.4.

    Notes
    -----
    Disjointness (5.4) holds for any label image. The text says right after the definition that
    a region "does not have to be connected"; `require_connected` makes that a choice.

    Examples
    --------
    >>> is_partition([[1, 2, 1]]), is_partition([[1, 2, 1]], require_connected=False)
    (False, True)
    """
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    v.boolean(require_connected, "require_connected")
    v.choice(connectivity, "connectivity", (4, 8))
    if np.any(lab == unassigned):
        return False
    if not require_connected:
        return True
    return int(grey_blob_colouring(lab, 0, connectivity).max()) == len(np.unique(lab))

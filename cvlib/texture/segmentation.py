"""Texture segmentation: region growing on texture feature vectors (§6.4, Exercise 6.8).

Blocks (or pixels) whose texture features are close are joined into regions: a feature-vector
form of the region growing of Chapter 5. The same grower, on grey levels, segments the image
into region texels (§6.4.3, :func:`cvlib.texture.texel_regions`).

Ballard & Brown §6.4, §6.4.3, Exercise 6.8.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .cooccurrence import SGLD_FEATURES, quantize, sgld_stack
from ..regions import PairQueue, common_boundaries
from .laws import LAWS_FIG_6_19, laws_energy

__all__ = ["grow_regions", "block_features", "texture_region_grow"]


def grow_regions(features, tau: float, connectivity: int = 4, mask=None) -> np.ndarray:
    """Region growing on a feature image: join neighbours close to the region's mean.

    A grey-level / feature-vector form of region growing (Alg. 5.1 of Ch. 5): scan the cells
    in raster order; an unlabelled cell seeds a region, which absorbs 4- (or 8-) neighbours
    whose feature vector lies within `tau` (Euclidean) of the region's running mean.

    Ballard & Brown §6.4.3 (the grey-level region grower behind Fig. 6.21), Exercise 6.8.

    Parameters
    ----------
    features : (H, W) or (H, W, K) array_like
    tau : float
    connectivity : {4, 8}
    mask : (H, W) bool array_like, optional
        Only these cells are grown; the others get label 0.

    Returns
    -------
    (H, W) int ndarray of labels 1 .. n (0 outside `mask`).

    Notes
    -----
    Not the grey-level blob colouring of Chapter 5 (:func:`cvlib.regions.grey_blob_colouring`,
    Algorithm 5.1), on purpose: that one joins a pixel to a *neighbour* whose value is close, so
    a region can drift along a slow ramp or a soft texel border until it swallows the
    background; this one compares each candidate with the region's *running mean*, which stops
    the drift and works on feature vectors (Laws energies, SGLD features). The breadth-first loop
    is inherently sequential; grey-level images take a fast path on plain floats (0.2 s for
    256 x 256 here).

    Examples
    --------
    >>> grow_regions(np.array([[0.0, 0.1, 5.0], [0.0, 5.1, 5.0]]), tau=1.0).tolist()
    [[1, 1, 2], [1, 2, 2]]
    """
    from collections import deque
    F = v.as_float_array(features, "features", ndim=(2, 3))
    if F.ndim == 2:
        F = F[..., None]
    tau = v.positive(tau, "tau")
    v.choice(connectivity, "connectivity", (4, 8))
    H, W, K = F.shape
    allowed = np.ones((H, W), bool) if mask is None else \
        v.as_array(mask, "mask", ndim=2, dtype_kind="b")
    v.same_shape(("features[..., 0]", F[..., 0]), ("mask", allowed))
    steps = [(-1, 0), (1, 0), (0, -1), (0, 1)]
    if connectivity == 8:
        steps += [(-1, -1), (-1, 1), (1, -1), (1, 1)]
    labels = np.where(allowed, 0, -1).astype(np.int64)
    vals = F[..., 0].tolist() if K == 1 else None     # scalar fast path (plain floats)
    current = 0
    for r0 in range(H):
        for c0 in range(W):
            if labels[r0, c0]:
                continue
            current += 1
            labels[r0, c0] = current
            total, count = F[r0, c0].copy(), 1
            queue = deque([(r0, c0)])
            while queue:
                r, c = queue.popleft()
                for dr, dc in steps:
                    rr, cc = r + dr, c + dc
                    if not (0 <= rr < H and 0 <= cc < W) or labels[rr, cc]:
                        continue
                    if vals is not None:
                        close = abs(vals[rr][cc] - total[0] / count) < tau
                    else:
                        close = np.linalg.norm(F[rr, cc] - total / count) < tau
                    if close:
                        labels[rr, cc] = current
                        total += F[rr, cc]
                        count += 1
                        queue.append((rr, cc))
    labels[labels < 0] = 0
    return labels


def _merge_small(labels, feats, min_cells):
    """Merge regions with fewer than `min_cells` cells into their most similar neighbour.

    The greedy merge loop of Chapter 5 (:class:`cvlib.regions.PairQueue`): the smallest region
    first (ties: the one whose first cell comes first in raster order), into the 4-adjacent
    region whose mean feature vector is closest; repeated until no region is small (or a small
    region has no neighbour). A merged region keeps the smaller label.
    """
    ids, area = np.unique(labels, return_counts=True)
    flat = np.searchsorted(ids, labels).ravel()
    F = feats.reshape(len(flat), -1)
    sums = np.stack([np.bincount(flat, F[:, k], len(ids)) for k in range(F.shape[1])], axis=1)
    area = dict(zip(ids.tolist(), area.tolist()))
    total = dict(zip(ids.tolist(), sums))
    neighbours = {k: set() for k in area}
    for i, j in common_boundaries(labels):
        neighbours[i].add(j)
        neighbours[j].add(i)

    def score(i, j):        # the smallest region first (ties: raster order), its closest neighbour
        small = min((area[i], i), (area[j], j))
        if small[0] >= min_cells:
            return None
        return small, float(np.linalg.norm(total[i] / area[i] - total[j] / area[j]))

    def merge(i, j):
        area[i] += area.pop(j)
        total[i] = total[i] + total.pop(j)

    root = {k: k for k in area}
    for i, j in PairQueue(neighbours, score).run(merge):
        for k, r in root.items():
            if r == j:
                root[k] = i
    return np.array([root[k] for k in ids.tolist()])[np.searchsorted(ids, labels)]


def block_features(f, features: str = "laws", block: int = 8, masks=LAWS_FIG_6_19,
                   window: int = 15, levels: int = 8):
    """Texture feature vectors of the image's ``block x block`` cells.

    Ballard & Brown §6.4, Exercise 6.8.

    Parameters
    ----------
    f : (H, W) array_like
    features : {'laws', 'sgld'}
        Block means of Laws energies (:func:`laws_energy`), or the five SGLD features
        (:func:`sgld_features`) of each block at d = 1 for theta = 0 and for theta = pi/2 (ten
        features; averaging the directions would make them blind to orientation), on the
        image quantised to `levels` equal-population levels.
    block : int
    masks, window
        For ``'laws'``.
    levels : int
        For ``'sgld'``.

    Returns
    -------
    (H // block, W // block, K) ndarray
    """
    f = v.as_image(f, "f", min_shape=(8, 8))
    v.choice(features, "features", ("laws", "sgld"))
    block = v.integer(block, "block", min=2, max=min(f.shape))
    nb_r, nb_c = f.shape[0] // block, f.shape[1] // block
    if features == "laws":
        E = laws_energy(f, masks=masks, window=window)[:nb_r * block, :nb_c * block]
        return E.reshape(nb_r, block, nb_c, block, -1).mean(axis=(1, 3))
    q = quantize(f, levels, method="equalize")[:nb_r * block, :nb_c * block]
    out = np.zeros((nb_r, nb_c, 2 * len(SGLD_FEATURES)))
    for i in range(nb_r):
        for j in range(nb_c):
            cell = q[i * block:(i + 1) * block, j * block:(j + 1) * block]
            P = sgld_stack(cell, [1], [0.0, np.pi / 2], levels=levels)
            out[i, j] = np.concatenate([fn(P).ravel() for fn in SGLD_FEATURES.values()])
    return out


def texture_region_grow(f, features: str = "laws", block: int = 8, tau: float = 2.0,
                        min_size: int = 1024, masks=LAWS_FIG_6_19, window: int = 15,
                        levels: int = 8) -> np.ndarray:
    """Segment an image into regions of similar texture by growing regions of blocks.

    Ballard & Brown §6.4, §6.4.3, Exercise 6.8 (a texture region grower).

    Parameters
    ----------
    f : (H, W) array_like
    features : {'laws', 'sgld'}
        See :func:`block_features`.
    block : int
        Side of the cells that are grown (pixels).
    tau : float
        Growth threshold on the distance between z-scored feature vectors.
    min_size : int
        Regions smaller than this many pixels are merged into their most similar neighbour.
    masks, window, levels
        Passed to :func:`block_features`.

    Returns
    -------
    (H, W) int ndarray
        Labels 1 .. n (pixels beyond the last whole block take the nearest block's label).

    Notes
    -----
    Blocks straddling a texture boundary mix the two textures and may form a thin region of
    their own along the seam. Steps: (1) feature vectors of the blocks; (2) z-score each feature over the blocks (a
    feature that is constant is left at 0, so a uniform image is one region); (3) grow regions
    over the block grid (:func:`grow_regions`); (4) merge regions under `min_size`; (5) expand
    the block labels to pixels.

    Examples
    --------
    >>> rows, cols = np.mgrid[0:64, 0:128]
    >>> f = np.where(cols < 64, np.cos(rows * np.pi / 2), np.cos(cols * np.pi / 2))
    >>> lab = texture_region_grow(f, block=8, min_size=256)
    >>> len(np.unique(lab[:, :48])), len(np.unique(lab[:, 80:])), bool(lab[0, 0] != lab[0, -1])
    (1, 1, True)
    """
    f = v.as_image(f, "f", min_shape=(8, 8))
    tau = v.positive(tau, "tau")
    min_size = v.integer(min_size, "min_size", min=1)
    X = block_features(f, features, block, masks, window, levels)
    # Step 2: z-scores (guarding constant features).
    mu = X.reshape(-1, X.shape[2]).mean(axis=0)
    sd = X.reshape(-1, X.shape[2]).std(axis=0)
    Z = (X - mu) / np.where(sd > 1e-12 * np.maximum(np.abs(mu), 1), sd, np.inf)
    # Steps 3-4: grow, then absorb small regions.
    lab = grow_regions(Z, tau)
    lab = _merge_small(lab, Z, max(1, int(np.ceil(min_size / block ** 2))))
    _, lab = np.unique(lab, return_inverse=True)
    lab = lab.reshape(Z.shape[:2]) + 1
    # Step 5: back to pixels.
    rows = np.minimum(np.arange(f.shape[0]) // block, lab.shape[0] - 1)
    cols = np.minimum(np.arange(f.shape[1]) // block, lab.shape[1] - 1)
    return lab[np.ix_(rows, cols)]

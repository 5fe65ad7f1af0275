"""Semantic region growing (Algorithm 5.6): measurements, models and the four steps."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..geometry import circular_mean
from ..regions import BoundaryStats, PairQueue, common_boundaries, relabel_raster
from .rules import confidence, p_false, shape_merge_score, update_neighbor
from .trees import ClassificationTree, pair_classes

__all__ = ["measure_region", "measure_boundary", "training_samples", "fit_trees",
           "tree_models", "semantic_region_growing"]


def _same_plane(f, other, name):
    if f.shape[:2] != other.shape:
        raise ValueError(f"`f` and `{name}` must have the same (rows, cols), got "
                         f"{f.shape[:2]} and {other.shape}")


def _intensity(f):
    return f.mean(-1) if f.ndim == 3 else f


def measure_region(f, mask) -> np.ndarray:
    """Region measurements (i, h): mean intensity and mean hue in degrees (Fig. 5.10).

    Ballard & Brown §5.5, Fig. 5.10 (the region measurements intensity and hue).

    The hue is the circular mean of the IHS hue of the region's pixels (grey pixels ignored;
    NaN if the region is grey, or for a grey-level image).

    Examples
    --------
    >>> rgb = np.zeros((2, 2, 3)); rgb[..., 0] = 1.0
    >>> measure_region(rgb, np.ones((2, 2), bool)).round(3).tolist()
    [0.333, 0.0]
    """
    f = v.as_image(f, "f", ndim=(2, 3))
    mask = v.as_array(mask, "mask", ndim=2, dtype_kind="b")
    _same_plane(f, mask, "mask")
    if not mask.any():
        raise ValueError("`mask` must select at least one pixel")
    intensity = float(_intensity(f)[mask].mean())
    if f.ndim == 2:
        return np.array([intensity, np.nan])
    from ..threshold import colour_features
    hue = colour_features(f[mask][None], ("H",))["H"].ravel()
    hue = hue[np.isfinite(hue)]
    if hue.size == 0:
        return np.array([intensity, np.nan])
    angle = circular_mean(np.radians(hue))
    return np.array([intensity, np.degrees(angle) % 360])


def _crack_pixels(labels, i, j):
    """The pixel pairs (flat indices, side i first) across the cracks between i and j."""
    idx = np.arange(labels.size).reshape(labels.shape)
    a, b = [], []
    for la, lb, ia, ib in ((labels[:, :-1], labels[:, 1:], idx[:, :-1], idx[:, 1:]),
                           (labels[:-1], labels[1:], idx[:-1], idx[1:])):
        ab, ba = (la == i) & (lb == j), (la == j) & (lb == i)
        a += [ia[ab], ib[ba]]
        b += [ib[ab], ia[ba]]
    return np.concatenate(a), np.concatenate(b)


def measure_boundary(f, labels, i: int, j: int) -> np.ndarray:
    """Boundary measurements (m, n): contrast of the two regions and mean edge strength.

    Ballard & Brown §5.5, Fig. 5.11 (the boundary measurements m and n).

    m = |mean intensity of R_i - mean intensity of R_j|; n = the mean, over the cracks between
    them, of the distance between the two pixels' values (colour: Euclidean).

    Examples
    --------
    >>> f = np.array([[0.0, 0.0, 1.0]])
    >>> measure_boundary(f, np.array([[1, 1, 2]]), 1, 2).tolist()
    [1.0, 1.0]
    """
    f = v.as_image(f, "f", ndim=(2, 3))
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    _same_plane(f, lab, "labels")
    a, b = _crack_pixels(lab, i, j)
    if len(a) == 0:
        raise ValueError(f"regions {i} and {j} of `labels` are not adjacent")
    g = _intensity(f)
    m = abs(float(g[lab == i].mean() - g[lab == j].mean()))
    flat = f.reshape(lab.size, -1)
    n = float(np.linalg.norm(flat[a] - flat[b], axis=1).mean())
    return np.array([m, n])


def training_samples(f, truth, fragments) -> dict:
    """Labelled region and boundary measurements from an over-segmented training image.

    Ballard & Brown §5.5, Figs. 5.10-5.11 (trees built "with correct segmentations of test
    images").

    Parameters
    ----------
    f : (M, N) or (M, N, 3) array
    truth : (M, N) int array
        The true interpretation of each pixel, 1..K.
    fragments : (M, N) int array
        An over-segmentation; each fragment takes the majority interpretation of its pixels.

    Returns
    -------
    dict
        ``region_X`` (R, 2) and ``region_y`` (R,) class indices 0..K-1; ``boundary_X`` (B, 2)
        and ``boundary_y`` (B,) pair classes X * K + Y, each adjacent pair in both orders (the
        measurements are symmetric).
    """
    truth = v.as_array(truth, "truth", ndim=2, dtype_kind="iu")
    frag = v.as_array(fragments, "fragments", ndim=2, dtype_kind="iu")
    v.same_shape(("truth", truth), ("fragments", frag))
    K = int(truth.max())
    cls = {int(k): int(np.bincount(truth[frag == k], minlength=K + 1).argmax()) - 1
           for k in np.unique(frag)}
    rX = [measure_region(f, frag == k) for k in cls]
    bX, by = [], []
    for i, j in common_boundaries(frag):
        m = measure_boundary(f, frag, i, j)
        bX += [m, m]
        by += [cls[i] * K + cls[j], cls[j] * K + cls[i]]
    return {"region_X": np.array(rX), "region_y": np.array(list(cls.values())),
            "boundary_X": np.array(bX).reshape(-1, 2), "boundary_y": np.array(by, int)}


def fit_trees(samples, region_spec: dict, boundary_spec: dict, *, beta: float = 1.0):
    """Fill the leaves of two tree shapes from training samples (a list of
    :func:`training_samples` results).

    Ballard & Brown §5.5, Figs. 5.10-5.11 (trees built from correctly segmented images).

    Returns
    -------
    region_tree, boundary_tree : ClassificationTree
    """
    if isinstance(samples, dict):
        samples = [samples]
    if not samples:
        raise ValueError("`samples` must hold at least one training_samples() result")
    stack = {key: np.concatenate([s[key] for s in samples]) for key in samples[0]}
    region = ClassificationTree.from_spec(region_spec, beta=beta)
    boundary = ClassificationTree.from_spec(boundary_spec, beta=beta)
    return (region.fit_counts(stack["region_X"], stack["region_y"]),
            boundary.fit_counts(stack["boundary_X"], stack["boundary_y"]))


def tree_models(region_tree: ClassificationTree, boundary_tree: ClassificationTree):
    """The region and boundary models of Algorithm 5.6 from two classification trees.

    Ballard & Brown §5.5, Figs. 5.10-5.11 (probabilities read at the trees' leaves).

    Returns
    -------
    region_model : callable
        measurements (2,) -> (K,) probabilities over ``region_tree.classes``.
    boundary_model : callable
        measurements (2,) -> (K, K): row X (side i), column Y (side j); the boundary tree's
        classes must be :func:`pair_classes` of the region classes.
    """
    K = len(region_tree.classes)
    if boundary_tree.classes != pair_classes(region_tree.classes):
        raise ValueError("the boundary tree's classes must be the ordered pairs X|Y of the "
                         f"region classes {region_tree.classes}")
    return (lambda x: region_tree.predict_proba(x)[0],
            lambda x: boundary_tree.predict_proba(x)[0].reshape(K, K))


def _weak_merge(f, labels, T1):
    """Step 1: merge regions that share at least one weak crack (value difference < T1)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    keys, lab = np.unique(labels, return_inverse=True)
    lab = lab.reshape(labels.shape)
    a, b = [], []
    for la, lb, fa, fb in ((lab[:, :-1], lab[:, 1:], f[:, :-1], f[:, 1:]),
                           (lab[:-1], lab[1:], f[:-1], f[1:])):
        d = np.linalg.norm(fa - fb, axis=-1) if f.ndim == 3 else np.abs(fa - fb)
        weak = (la != lb) & (d < T1)
        a.append(la[weak])
        b.append(lb[weak])
    a, b = np.concatenate(a), np.concatenate(b)
    graph = coo_matrix((np.ones(len(a)), (a, b)), shape=(len(keys), len(keys)))
    return relabel_raster(connected_components(graph, directed=False)[1][lab] + 1)


def semantic_region_growing(f, labels0=None, *, T1: float, T2: float, T3: float, c1: float,
                            c2: float, region_model, boundary_model, interpretations,
                            measure_region=measure_region, measure_boundary=measure_boundary):
    """Region growing guided by interpretations: non-semantic, then Bayesian merges (F-Y).

    Ballard & Brown §5.5, Algorithm 5.6, Eqs. 5.13-5.16 ([Feldman and Yakimovsky 1974]).

    Parameters
    ----------
    f : (M, N) or (M, N, 3) array
    labels0 : (M, N) int array, optional
        Initial regions (default: one per pixel).
    T1 : float
        Step 1: a crack is weak when its two pixels differ by less than T1.
    T2, c1, c2 : float
        Step 2: merge while S(i, j) = (c1 + alpha) / (c2 + alpha) <= T2.
    T3 : float
        Step 3: merge while the probability that the boundary is false is >= T3.
    region_model : callable
        measurements -> (K,) P[R is X | measurements].
    boundary_model : callable
        measurements -> (K, K) P[B between X (on R_i) and Y (on R_j) | measurements].
    interpretations : sequence of str
        The K interpretation names.
    measure_region, measure_boundary : callable
        ``measure_region(f, mask)``, ``measure_boundary(f, labels, i, j)`` (defaults: this
        module's).

    Returns
    -------
    labels : (M, N) int64 ndarray
        1..K regions, raster order.
    assignment : dict
        label -> interpretation name.
    log : dict
        ``step1`` (regions after step 1), ``step2`` [(i, j, S)], ``step3`` [(i, j, P_false)],
        ``step4`` [(label, interpretation, confidence)], in the order taken; ``stages`` the
        label images after steps 1, 2 and 3 (before the final renumbering).

    Notes
    -----
    1. Merge regions that share a weak crack, until none does (connected components).
    2. Merge the adjacent pair with the smallest S while S <= T2, updating areas and
       perimeters (in cracks) after each merge.
    3. For every adjacent pair compute P_false (Eqs. 5.13-5.14) from the two regions'
       interpretation probabilities and the boundary's; merge the pair with the largest
       P_false while it is >= T3, re-measuring the merged region and its boundaries.
    4. Assign the unassigned region of highest confidence (Eq. 5.15) its most probable
       interpretation X1; update each unassigned neighbour by Eq. 5.16 and renormalise;
       repeat until every region is assigned.

    Departures from the printed book: step 3 says to merge when the probability that the
    boundary separates regions of the same interpretation is *less* than a threshold; a high
    probability of a false boundary is the reason to merge, so the test is ">= T3". Eq. 5.13's
    "P_i" is the true-boundary term P_t (a sum over X != Y), Eq. 5.16 is renormalised, and
    alpha_ij of step 2 is kept as printed although it is not scale-invariant.
    """
    f = v.as_image(f, "f", ndim=(2, 3))
    h, w = f.shape[:2]
    lab = (np.arange(h * w).reshape(h, w) + 1 if labels0 is None else
           v.as_array(labels0, "labels0", ndim=2, dtype_kind="iu").astype(np.int64))
    _same_plane(f, lab, "labels0")
    T1, T3 = v.positive(T1, "T1"), v.in_range(T3, "T3", 0, 1)
    T2, c1, c2 = v.number(T2, "T2"), v.number(c1, "c1"), v.number(c2, "c2")
    for name, fn in (("region_model", region_model), ("boundary_model", boundary_model),
                     ("measure_region", measure_region), ("measure_boundary", measure_boundary)):
        if not callable(fn):
            raise TypeError(f"`{name}` must be callable, got {v.describe(fn)}")
    # Step 1: merge across weak cracks (names and log: the interpretations, the record kept)
    names = [str(x) for x in interpretations]
    log = {"step2": [], "step3": [], "step4": []}
    lab = _weak_merge(f, lab, T1)
    log["step1"] = int(lab.max())
    log["stages"] = [lab.copy()]
    stats = BoundaryStats(lab)

    def shape_score(i, j):
        s = shape_merge_score(stats.area[i], stats.area[j], stats.perimeter[i],
                              stats.perimeter[j], c1, c2)
        return s if s <= T2 else None

    def shape_merge(i, j):
        log["step2"].append((i, j, shape_score(i, j)))
        stats.merge(i, j)
    queue = PairQueue(stats.neighbours(), shape_score)             # Step 2
    queue.run(shape_merge)
    lab = stats.relabel(lab)
    log["stages"].append(lab.copy())
    probs = {k: _check_probs(region_model(measure_region(f, lab == k)), len(names))
             for k in stats.area}
    boundary: dict = {}

    def Q(i, j):                                                    # rows: X on i
        a, b = min(i, j), max(i, j)
        if (a, b) not in boundary:
            boundary[(a, b)] = _check_matrix(boundary_model(measure_boundary(f, lab, a, b)),
                                             len(names))
        return boundary[(a, b)] if i == a else boundary[(a, b)].T

    def semantic_score(i, j):
        pf = p_false(Q(i, j), probs[i], probs[j])
        return -pf if pf >= T3 else None

    def semantic_merge(i, j):
        log["step3"].append((i, j, -semantic_score(i, j)))
        lab[lab == j] = i
        del probs[j]
        probs[i] = _check_probs(region_model(measure_region(f, lab == i)), len(names))
        for key in [key for key in boundary if i in key or j in key]:
            del boundary[key]
    queue = PairQueue(queue.neighbours, semantic_score)             # Step 3
    queue.run(semantic_merge)
    log["stages"].append(lab.copy())
    neighbours, assigned = queue.neighbours, {}
    while len(assigned) < len(probs):                               # Step 4
        k = max((x for x in probs if x not in assigned), key=lambda x: (confidence(probs[x]), -x))
        x1 = int(np.argmax(probs[k]))
        assigned[k] = x1
        log["step4"].append((k, names[x1], confidence(probs[k])))
        for j in sorted(neighbours[k]):
            if j not in assigned:
                probs[j] = update_neighbor(probs[j], Q(k, j), x1)
    final = relabel_raster(lab)
    rename = {int(old): int(final[lab == old][0]) for old in probs}
    return final, {rename[k]: names[x] for k, x in sorted(assigned.items())}, log


def _check_probs(p, k):
    p = np.asarray(p, dtype=np.float64)
    if p.shape != (k,) or np.any(p < 0) or not np.isclose(p.sum(), 1, atol=1e-6):
        raise ValueError(f"`region_model` must return {k} probabilities summing to 1, got {p}")
    return p


def _check_matrix(Q, k):
    Q = np.asarray(Q, dtype=np.float64)
    if Q.shape != (k, k) or np.any(Q < 0):
        raise ValueError(f"`boundary_model` must return a non-negative ({k}, {k}) matrix, "
                         f"got shape {Q.shape}")
    return Q

"""Classification trees that turn quantised measurements into probabilities (Figs. 5.10-5.11)."""
from __future__ import annotations

import copy

import numpy as np

from .. import _validate as v

__all__ = ["ClassificationTree", "BOOK_REGION_TREE", "BOOK_BOUNDARY_TREE", "SCENE_REGION_TREE",
           "SCENE_BOUNDARY_TREE", "pair_classes"]


def pair_classes(interpretations) -> list[str]:
    """The ordered boundary classes "X|Y" (X on one side, Y on the other), row-major.

    Ballard & Brown §5.5, Fig. 5.11 (boundary interpretations are pairs of region ones).

    Examples
    --------
    >>> pair_classes(["A", "B"])
    ['A|A', 'A|B', 'B|A', 'B|B']
    """
    names = [str(x) for x in interpretations]
    return [f"{a}|{b}" for a in names for b in names]


#: A hypothetical region tree shaped like Fig. 5.10: intensity i in [0, 1], hue h in degrees.
#: The highlighted leaf 0 <= i < I, 0 <= h < H1 holds one ROAD, one SKY and one CAR example.
BOOK_REGION_TREE = {
    "classes": ["ROAD", "SKY", "CAR"],
    "features": ["i", "h"],
    "root": {"feature": "i", "thresholds": [0.5], "children": [
        {"feature": "h", "thresholds": [60.0, 180.0], "children": [
            {"counts": [1, 1, 1]},            # 0 <= i < I, 0 <= h < H1: P(CAR) = 1/3
            {"counts": [4, 0, 1]},
            {"counts": [2, 1, 0]}]},
        {"feature": "h", "thresholds": [180.0, 270.0], "children": [
            {"counts": [1, 0, 3]},
            {"counts": [0, 6, 0]},
            {"counts": [1, 2, 1]}]}]},
}

#: A hypothetical boundary tree shaped like Fig. 5.11: m the contrast across the boundary,
#: n the mean edge strength along it. The highlighted leaf M1 <= m < M2, N1 <= n < N2 holds
#: one CAR|CAR example and one ROAD|CAR, so P(CAR|CAR) = 1/2.
BOOK_BOUNDARY_TREE = {
    "classes": pair_classes(["ROAD", "SKY", "CAR"]),
    "features": ["m", "n"],
    "root": {"feature": "m", "thresholds": [0.1, 0.3], "children": [
        {"counts": [5, 0, 0, 0, 4, 0, 0, 0, 3]},
        {"feature": "n", "thresholds": [0.05, 0.2], "children": [
            {"counts": [1, 1, 1, 1, 1, 1, 1, 1, 1]},
            {"counts": [0, 0, 1, 0, 0, 0, 0, 0, 1]},   # M1 <= m < M2, N1 <= n < N2
            {"counts": [0, 1, 1, 1, 0, 1, 1, 1, 0]}]},
        {"counts": [0, 2, 1, 2, 0, 1, 1, 1, 0]}]},
}



def _grid(feature, thresholds, inner=None):
    """A node splitting `feature` at `thresholds`, each child a copy of `inner` (or a leaf)."""
    return {"feature": feature, "thresholds": list(thresholds),
            "children": [copy.deepcopy(inner) if inner else {} for _ in range(len(thresholds) + 1)]}


_SCENE = ["SKY", "GRASS", "ROAD", "CAR"]

#: Tree shape for the regions of the synthetic road scene (:func:`cvlib.data.color_scene`):
#: intensity, then hue; the leaves are empty until :meth:`ClassificationTree.fit_counts`.
SCENE_REGION_TREE = {"classes": _SCENE, "features": ["i", "h"],
                     "root": _grid("i", [0.39, 0.6], _grid("h", [60.0, 180.0, 300.0]))}

#: Tree shape for the boundaries of the road scene: contrast m, then edge strength n.
SCENE_BOUNDARY_TREE = {"classes": pair_classes(_SCENE), "features": ["m", "n"],
                       "root": _grid("m", [0.05, 0.15, 0.3], _grid("n", [0.1, 0.2, 0.4]))}


class ClassificationTree:
    """A tree of interval tests on measurements with class counts at its leaves.

    Ballard & Brown §5.5, Figs. 5.10-5.11 (the classification trees of [Feldman and
    Yakimovsky 1974]).

    A node tests one feature against sorted thresholds t1 < ... < tk and has k + 1 children
    for the half-open intervals (-inf, t1), [t1, t2), ..., [tk, inf); a leaf holds one count
    per class. P(class | leaf) = (count + beta) / (total + beta K).

    Build one with :meth:`from_spec` from a plain dict (see :data:`BOOK_REGION_TREE`).

    Notes
    -----
    The book writes the region leaf as 0 <= i < I but the boundary leaf as N_l < n <= N_{l+1};
    every interval here is [lo, hi). A NaN measurement (hue of a grey region) goes to the first
    child. The book's trees were made "by laborious trials" on segmented images; here
    :meth:`fit_counts` fills the leaves from labelled examples. beta = 0 gives the book's
    fractions, beta = 1 (Laplace's rule, the default) keeps unseen classes possible.

    Examples
    --------
    >>> tree = ClassificationTree.from_spec(BOOK_REGION_TREE, beta=0)
    >>> tree.leaf_of([0.2, 30.0]), tree.predict_proba([[0.2, 30.0]]).round(3).tolist()
    ((0, 0), [[0.333, 0.333, 0.333]])
    """

    def __init__(self, classes, features, root, beta: float = 1.0):
        self.classes = [str(c) for c in classes]
        self.features = [str(f) for f in features]
        self.root = root
        self.beta = v.positive(beta, "beta", strict=False)

    @classmethod
    def from_spec(cls, spec: dict, *, beta: float = 1.0) -> "ClassificationTree":
        """A tree from ``{"classes": [...], "features": [...], "root": node}``.

        A node is ``{"feature": name, "thresholds": [...], "children": [...]}``; a leaf is
        ``{"counts": [...]}`` (one count per class; omitted counts are zero).
        """
        if not isinstance(spec, dict) or not {"classes", "features", "root"} <= set(spec):
            raise ValueError("`spec` must be a dict with 'classes', 'features' and 'root', "
                             f"got {v.describe(spec)}")
        classes, features = list(spec["classes"]), list(spec["features"])
        root = copy.deepcopy(spec["root"])

        def check(node, path):
            if "counts" in node or "children" not in node:
                counts = np.asarray(node.get("counts", [0] * len(classes)), dtype=np.float64)
                if counts.shape != (len(classes),) or np.any(counts < 0):
                    raise ValueError(f"`spec` leaf {path} must hold {len(classes)} "
                                     f"non-negative counts, got {node.get('counts')}")
                node["counts"] = counts
                return
            if node.get("feature") not in features:
                raise ValueError(f"`spec` node {path} tests unknown feature "
                                 f"{node.get('feature')!r}; features: {features}")
            t = np.asarray(node.get("thresholds", []), dtype=np.float64)
            if t.ndim != 1 or np.any(np.diff(t) <= 0) or len(node["children"]) != len(t) + 1:
                raise ValueError(f"`spec` node {path} needs increasing thresholds and one more "
                                 f"child than thresholds")
            node["thresholds"] = t
            for k, child in enumerate(node["children"]):
                check(child, path + (k,))
        check(root, ())
        return cls(classes, features, root, beta=beta)

    def _descend(self, x):
        node, path = self.root, ()
        while "counts" not in node:
            value = x[self.features.index(node["feature"])]
            k = 0 if np.isnan(value) else int(np.searchsorted(node["thresholds"], value,
                                                              side="right"))
            node, path = node["children"][k], path + (k,)
        return node, path

    def leaf_of(self, x) -> tuple:
        """The path (child indices from the root) of the leaf that measurement x reaches."""
        x = v.as_float_array(x, "x", ndim=1, finite=False, shape=(len(self.features),))
        return self._descend(x)[1]

    def leaves(self) -> list:
        """Every leaf as ``(path, intervals, counts)``; intervals maps feature -> (lo, hi)."""
        out = []

        def walk(node, path, bounds):
            if "counts" in node:
                out.append((path, dict(bounds), node["counts"].copy()))
                return
            edges = np.r_[-np.inf, node["thresholds"], np.inf]
            for k, child in enumerate(node["children"]):
                lo, hi = bounds.get(node["feature"], (-np.inf, np.inf))
                walk(child, path + (k,), {**bounds, node["feature"]: (max(lo, edges[k]),
                                                                       min(hi, edges[k + 1]))})
        walk(self.root, (), {})
        return out

    def _check_X(self, X):
        X = v.as_float_array(X, "X", ndim=(1, 2), finite=False)
        X = X[None, :] if X.ndim == 1 else X
        if X.shape[1] != len(self.features):
            raise ValueError(f"`X` must have {len(self.features)} columns "
                             f"({', '.join(self.features)}), got shape {X.shape}")
        return X

    def fit_counts(self, X, y) -> "ClassificationTree":
        """Replace the leaf counts by the counts of labelled examples (rows of X, classes y)."""
        X = self._check_X(X)
        y = np.asarray(y)
        if y.shape != (len(X),):
            raise ValueError(f"`y` must have shape ({len(X)},), got shape {y.shape}")
        index = [self.classes.index(str(c)) if str(c) in self.classes else None for c in y] \
            if y.dtype.kind in "OUS" else [int(c) if 0 <= c < len(self.classes) else None
                                            for c in y]
        if any(k is None for k in index):
            raise ValueError(f"`y` must hold classes from {self.classes}")
        for path, _, _ in self.leaves():
            self._node(path)["counts"][:] = 0
        for x, k in zip(X, index):
            self._descend(x)[0]["counts"][k] += 1
        return self

    def _node(self, path):
        node = self.root
        for k in path:
            node = node["children"][k]
        return node

    def predict_proba(self, X) -> np.ndarray:
        """(N, K) class probabilities of the leaves the rows of X reach (rows sum to 1)."""
        X = self._check_X(X)
        out = np.empty((len(X), len(self.classes)))
        for n, x in enumerate(X):
            counts = self._descend(x)[0]["counts"] + self.beta
            total = counts.sum()
            out[n] = counts / total if total > 0 else 1.0 / len(self.classes)
        return out

"""The statistical pattern-recognition paradigm of §6.4: features, training, classification.

A texture sample becomes a feature vector ``v = (v_1 ... v_m)``; training samples of known class
partition feature space; a test sample is assigned to a partition. Two rules from the text:

* nearest prototype: assign v to the class whose prototype ``v_{w_i}`` is nearest;
* maximum posterior: assign v to the class maximising ``p(w_i | v)`` (here with Gaussian class
  models, a Bayes classifier).

"Self-teaching" (the classifier forms its own partitions) is clustering: :func:`kmeans`.
:func:`fisher_ratio` measures how well a feature set separates classes, which is what makes the
features of Fig. 6.16a "effective" and those of Fig. 6.16b "ineffective".

Ballard & Brown §6.4, Figs. 6.16-6.17.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial.distance import cdist

from .. import _validate as v

__all__ = ["NearestPrototype", "GaussianBayes", "kmeans", "fisher_ratio", "confusion_matrix"]


def _xy(X, y):
    X = v.as_float_array(X, "X", ndim=2)
    y = v.as_array(y, "y", ndim=1, dtype_kind="iub")
    if y.shape[0] != X.shape[0]:
        raise ValueError(f"`y` must have one label per row of `X` ({X.shape[0]}), "
                         f"got {y.shape[0]}")
    return X, y


class _Standardizer:
    def __init__(self, X, on):
        self.mu = X.mean(axis=0) if on else np.zeros(X.shape[1])
        sd = X.std(axis=0) if on else np.ones(X.shape[1])
        self.sd = np.where(sd > 0, sd, 1.0)  # a constant feature is left unscaled

    def __call__(self, X):
        return (X - self.mu) / self.sd


class NearestPrototype:
    """The nearest-prototype (nearest-neighbour) classifier of §6.4.

    Assign v to class w_i if i minimises ``d(v, v_{w_i})``.
    Ballard & Brown §6.4, Fig. 6.17 (the training and test phases).

    Parameters
    ----------
    mode : {'centroid', '1nn'}
        Prototypes are the class means, or every training sample (1-nearest neighbour).
    standardize : bool
        z-score each feature with the training mean and standard deviation (not in the book;
        features such as SGLD energy and entropy have unrelated scales, and the Euclidean rule
        would otherwise be dominated by the largest).

    Examples
    --------
    >>> X = np.array([[0.0, 0], [0, 1], [5, 5], [6, 5]]); y = np.array([1, 1, 2, 2])
    >>> NearestPrototype().fit(X, y).predict([[1, 1], [5, 6]]).tolist()
    [1, 2]
    """

    def __init__(self, mode: str = "centroid", standardize: bool = True):
        self.mode = v.choice(mode, "mode", ("centroid", "1nn"))
        self.standardize = v.boolean(standardize, "standardize")

    def fit(self, X, y):
        """Training phase: store the prototypes (in standardised units)."""
        X, y = _xy(X, y)
        self.scale_ = _Standardizer(X, self.standardize)
        Z = self.scale_(X)
        self.classes_ = np.unique(y)
        if self.mode == "centroid":
            self.prototypes_ = np.array([Z[y == c].mean(axis=0) for c in self.classes_])
            self.prototype_labels_ = self.classes_
        else:
            self.prototypes_, self.prototype_labels_ = Z, y
        return self

    def predict(self, X):
        """Test phase: the label of the nearest prototype of each row of `X`."""
        if not hasattr(self, "prototypes_"):
            raise ValueError("call fit(X, y) before predict")
        X = v.as_float_array(X, "X", ndim=2)
        if X.shape[1] != self.prototypes_.shape[1]:
            raise ValueError(f"`X` must have {self.prototypes_.shape[1]} columns, "
                             f"got {X.shape[1]}")
        Z = self.scale_(X)
        out = np.empty(len(Z), dtype=self.prototype_labels_.dtype)
        for start in range(0, len(Z), 8192):  # bounded memory for per-pixel use
            d = cdist(Z[start:start + 8192], self.prototypes_)
            out[start:start + 8192] = self.prototype_labels_[np.argmin(d, axis=1)]
        return out


class GaussianBayes:
    """The maximum-posterior rule with Gaussian class models (a Bayes classifier).

    Assign v to class w_i if i maximises ``p(w_i | v) ∝ p(v | w_i) P(w_i)``, with
    ``p(v | w_i)`` a normal density of the class's mean and covariance.
    Ballard & Brown §6.4, Fig. 6.17.

    Parameters
    ----------
    priors : dict or None
        ``{label: prior}``; default: the training frequencies.

    Examples
    --------
    >>> model = GaussianBayes.from_parameters({0: [0, 0], 1: [3, 0]}, {0: np.eye(2), 1: np.eye(2)})
    >>> model.predict([[1.4, 7.0], [1.6, -7.0]]).tolist()   # the bisector is x = 1.5
    [0, 1]
    """

    def __init__(self, priors=None):
        if priors is not None and not isinstance(priors, dict):
            raise TypeError(f"`priors` must be a dict label -> probability, got "
                            f"{v.describe(priors)}")
        self.priors = priors

    @classmethod
    def from_parameters(cls, means: dict, covariances: dict, priors=None):
        """A classifier with given class means and covariances (no training)."""
        if not isinstance(means, dict) or not isinstance(covariances, dict) \
                or set(means) != set(covariances):
            raise ValueError("`means` and `covariances` must be dicts with the same labels")
        model = cls(priors)
        model.classes_ = np.array(sorted(means))
        model.means_ = np.array([v.as_float_array(means[c], f"means[{c!r}]", ndim=1)
                                 for c in model.classes_])
        model.covs_ = np.array([v.as_float_array(covariances[c], f"covariances[{c!r}]", ndim=2)
                                for c in model.classes_])
        model._set_priors({c: 1 / len(model.classes_) for c in model.classes_})
        return model

    def _set_priors(self, default):
        priors = self.priors if self.priors is not None else default
        missing = set(self.classes_.tolist()) - set(priors)
        if missing:
            raise ValueError(f"`priors` has no entry for class(es) {sorted(missing)}")
        self.log_priors_ = np.log([priors[c] for c in self.classes_])

    def fit(self, X, y):
        """Estimate each class's mean, covariance and (unless given) prior."""
        X, y = _xy(X, y)
        self.classes_ = np.unique(y)
        self.means_ = np.array([X[y == c].mean(axis=0) for c in self.classes_])
        eps = 1e-9 * np.eye(X.shape[1])
        self.covs_ = np.array([np.atleast_2d(np.cov(X[y == c], rowvar=False)) + eps
                               for c in self.classes_])
        self._set_priors({c: float(np.mean(y == c)) for c in self.classes_})
        return self

    def log_posterior(self, X):
        """Unnormalised ``log p(w_i | v)`` for each row of X and class: (n, n_classes)."""
        if not hasattr(self, "means_"):
            raise ValueError("call fit(X, y) before predict")
        X = v.as_float_array(X, "X", ndim=2)
        if X.shape[1] != self.means_.shape[1]:
            raise ValueError(f"`X` must have {self.means_.shape[1]} columns, got {X.shape[1]}")
        out = np.empty((len(X), len(self.classes_)))
        for k, (mu, cov) in enumerate(zip(self.means_, self.covs_)):
            diff = X - mu
            sol = np.linalg.solve(cov, diff.T).T
            _, logdet = np.linalg.slogdet(cov)
            out[:, k] = -0.5 * np.sum(diff * sol, axis=1) - 0.5 * logdet + self.log_priors_[k]
        return out

    def predict(self, X):
        """The class of maximum posterior for each row of `X`."""
        scores = self.log_posterior(X)
        return self.classes_[np.argmax(scores, axis=1)]


def kmeans(X, k: int, seed=0, n_iter: int = 100):
    """k-means clustering: the "self-teaching" classifier that forms its own partitions.

    Ballard & Brown §6.4 (clustering feature vectors into partitions), Fig. 6.17.

    Parameters
    ----------
    X : (n, m) array_like
    k : int
        Number of clusters.
    seed : int
        Seed of the k-means++ initialisation.
    n_iter : int
        Maximum Lloyd iterations.

    Returns
    -------
    centres : (k, m) ndarray
    labels : (n,) int ndarray

    Notes
    -----
    Lloyd's algorithm: assign each vector to its nearest centre, move each centre to the mean
    of its vectors, repeat until no assignment changes. Initial centres by k-means++ (each next
    centre drawn with probability proportional to the squared distance to the chosen ones).

    Examples
    --------
    >>> X = np.array([[0.0, 0], [0, 1], [10, 10], [10, 11]])
    >>> centres, labels = kmeans(X, 2, seed=0)
    >>> bool(labels[0] == labels[1] != labels[2] == labels[3])
    True
    """
    X = v.as_float_array(X, "X", ndim=2)
    k = v.integer(k, "k", min=1, max=len(X))
    n_iter = v.integer(n_iter, "n_iter", min=1)
    rng = np.random.default_rng(seed)
    centres = [X[rng.integers(len(X))]]
    for _ in range(1, k):
        d2 = np.min(cdist(X, np.array(centres), "sqeuclidean"), axis=1)
        p = d2 / d2.sum() if d2.sum() > 0 else np.full(len(X), 1 / len(X))
        centres.append(X[rng.choice(len(X), p=p)])
    centres = np.array(centres)
    labels = np.full(len(X), -1)
    for _ in range(n_iter):
        new = np.argmin(cdist(X, centres), axis=1)
        if np.array_equal(new, labels):
            break
        labels = new
        for j in range(k):
            if np.any(labels == j):
                centres[j] = X[labels == j].mean(axis=0)
    return centres, labels


def fisher_ratio(X, y) -> float:
    """Between-class over within-class scatter, ``trace(S_w^-1 S_b)``: feature effectiveness.

    Large for the clustered features of Fig. 6.16a, small for the overlapping ones of 6.16b.
    Ballard & Brown §6.4, Fig. 6.16.

    Examples
    --------
    >>> y = np.repeat([0, 1], 50)
    >>> X = np.random.default_rng(0).normal(size=(100, 2)) + 4 * y[:, None]
    >>> fisher_ratio(X, y) > 10 * fisher_ratio(X, np.random.default_rng(1).permutation(y))
    True
    """
    X, y = _xy(X, y)
    classes = np.unique(y)
    if len(classes) < 2:
        raise ValueError(f"`y` must hold at least 2 classes, got {len(classes)}")
    mu = X.mean(axis=0)
    m = X.shape[1]
    Sw, Sb = np.zeros((m, m)), np.zeros((m, m))
    for c in classes:
        Xc = X[y == c]
        d = Xc - Xc.mean(axis=0)
        Sw += d.T @ d
        e = (Xc.mean(axis=0) - mu)[:, None]
        Sb += len(Xc) * (e @ e.T)
    Sw += 1e-12 * np.trace(Sw) * np.eye(m) / m
    return float(np.trace(np.linalg.solve(Sw, Sb)))


def confusion_matrix(y_true, y_pred, labels=None):
    """Counts ``C[i, j]`` of samples of class ``labels[i]`` predicted as ``labels[j]``.

    Ballard & Brown §6.4, Fig. 6.17 (the test phase's outcome).

    Examples
    --------
    >>> confusion_matrix([1, 1, 2, 2], [1, 2, 2, 2]).tolist()
    [[1, 1], [0, 2]]
    """
    t = v.as_array(y_true, "y_true", ndim=1, dtype_kind="iub")
    p = v.as_array(y_pred, "y_pred", ndim=1, dtype_kind="iub")
    v.same_shape(("y_true", t), ("y_pred", p))
    labels = np.unique(np.concatenate([t, p])) if labels is None else np.asarray(labels)
    index = {c: i for i, c in enumerate(labels.tolist())}
    C = np.zeros((len(labels), len(labels)), dtype=np.int64)
    for a, b in zip(t.tolist(), p.tolist()):
        if a in index and b in index:
            C[index[a], index[b]] += 1
    return C

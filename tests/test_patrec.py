"""The pattern-recognition paradigm (§6.4): nearest prototype, maximum posterior, clustering."""
import numpy as np
import pytest
from scipy.spatial.distance import cdist

from cvlib.texture import patrec


def _blobs(seed, n=500, means=((0, 0), (3, 0))):
    rng = np.random.default_rng(seed)
    X = np.concatenate([rng.normal(m, 1.0, (n, 2)) for m in means])
    return X, np.repeat(np.arange(len(means)), n)


def test_nearest_centroid_decisions_match_cdist():
    X, y = _blobs(0, n=50, means=((0, 0), (4, 1), (1, 5)))
    Xt = np.random.default_rng(1).uniform(-3, 8, (200, 2))
    pred = patrec.NearestPrototype(standardize=False).fit(X, y).predict(Xt)
    centroids = np.array([X[y == c].mean(axis=0) for c in range(3)])
    assert np.array_equal(pred, np.argmin(cdist(Xt, centroids), axis=1))


def test_one_nearest_neighbour_matches_cdist_and_standardises_with_training_statistics():
    X, y = _blobs(2, n=30)
    X[:, 1] *= 100  # a feature on a very different scale
    Xt = np.random.default_rng(3).normal(1.5, 2, (100, 2)) * [1, 100]
    pred = patrec.NearestPrototype(mode="1nn").fit(X, y).predict(Xt)
    mu, sd = X.mean(axis=0), X.std(axis=0)
    ref = y[np.argmin(cdist((Xt - mu) / sd, (X - mu) / sd), axis=1)]
    assert np.array_equal(pred, ref)


def test_bayes_with_true_parameters_is_the_perpendicular_bisector():
    model = patrec.GaussianBayes.from_parameters({0: [0, 0], 1: [3, 0]},
                                                 {0: np.eye(2), 1: np.eye(2)})
    Xt = np.random.default_rng(4).uniform(-5, 8, (2000, 2))
    assert np.array_equal(model.predict(Xt), (Xt[:, 0] > 1.5).astype(int))


@pytest.mark.parametrize("seed", range(5))
def test_fitted_bayes_is_close_to_the_bisector(seed):
    X, y = _blobs(seed)
    Xt = np.random.default_rng(100 + seed).uniform(-5, 8, (4000, 2))
    pred = patrec.GaussianBayes().fit(X, y).predict(Xt)
    assert np.mean(pred != (Xt[:, 0] > 1.5)) <= 0.03


def test_priors_shift_the_boundary_towards_the_rarer_class():
    model = patrec.GaussianBayes.from_parameters({0: [0.0], 1: [3.0]},
                                                 {0: [[1.0]], 1: [[1.0]]},
                                                 priors={0: 0.9, 1: 0.1})
    # boundary x* = 1.5 + ln(0.9 / 0.1) / 3
    x_star = 1.5 + np.log(9) / 3
    assert model.predict([[x_star - 0.01], [x_star + 0.01]]).tolist() == [0, 1]


def test_kmeans_recovers_well_separated_clusters_and_is_seeded():
    X, y = _blobs(5, n=100, means=((0, 0), (10, 0), (0, 10)))
    centres, labels = patrec.kmeans(X, 3, seed=0)
    C = patrec.confusion_matrix(y, labels)
    assert sorted(C.max(axis=1).tolist()) == [100, 100, 100]
    again = patrec.kmeans(X, 3, seed=0)
    assert np.array_equal(again[1], labels)
    for c in range(3):  # each centre is the mean of its members (Lloyd fixed point)
        assert np.allclose(centres[c], X[labels == c].mean(axis=0))


def test_fisher_ratio_orders_effective_and_ineffective_features():
    X, y = _blobs(6, n=200)
    good = patrec.fisher_ratio(X[:, :1], y)      # the separating coordinate
    bad = patrec.fisher_ratio(X[:, 1:], y)       # the useless one
    assert good > 50 * bad


def test_confusion_matrix_counts():
    C = patrec.confusion_matrix([0, 0, 1, 2], [0, 1, 1, 1], labels=[0, 1, 2])
    assert C.tolist() == [[1, 1, 0], [0, 1, 0], [0, 1, 0]]
    assert C.sum() == 4


def test_bad_inputs():
    with pytest.raises(ValueError, match="`mode`"):
        patrec.NearestPrototype(mode="knn")
    with pytest.raises(TypeError, match="`standardize`"):
        patrec.NearestPrototype(standardize="yes")
    with pytest.raises(ValueError, match="one label per row"):
        patrec.NearestPrototype().fit(np.zeros((3, 2)), [0, 1])
    with pytest.raises(ValueError, match="call fit"):
        patrec.NearestPrototype().predict(np.zeros((1, 2)))
    with pytest.raises(ValueError, match="columns"):
        patrec.NearestPrototype().fit(np.zeros((2, 2)), [0, 1]).predict(np.zeros((1, 3)))
    with pytest.raises(TypeError, match="`priors`"):
        patrec.GaussianBayes(priors=[0.5, 0.5])
    with pytest.raises(ValueError, match="no entry"):
        patrec.GaussianBayes(priors={0: 1.0}).fit(np.random.rand(6, 1), [0, 0, 0, 1, 1, 1])
    with pytest.raises(ValueError, match="call fit"):
        patrec.GaussianBayes().predict(np.zeros((1, 2)))
    with pytest.raises(ValueError, match="same labels"):
        patrec.GaussianBayes.from_parameters({0: [0]}, {1: [[1]]})
    with pytest.raises(ValueError, match="`k` must be <="):
        patrec.kmeans(np.zeros((3, 2)), 4)
    with pytest.raises(ValueError, match="at least 2 classes"):
        patrec.fisher_ratio(np.zeros((3, 2)), [1, 1, 1])
    with pytest.raises(ValueError, match="same shape"):
        patrec.confusion_matrix([0, 1], [0])
    with pytest.raises(TypeError, match="`y_true`"):
        patrec.confusion_matrix([0.5], [0])

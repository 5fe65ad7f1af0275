"""cvlib.semantic: Eqs. 5.13-5.16 by hand and brute force, trees, and Algorithm 5.6 end to end."""
import itertools

import networkx as nx
import numpy as np
import pytest
from skimage.measure import label
from skimage.metrics import adapted_rand_error

import cvlib
from cvlib import semantic as S
from cvlib.regions import common_boundaries, relabel_raster

Q_HAND = np.array([[0.3, 0.2], [0.2, 0.3]])


def test_hand_example():
    assert abs(S.p_false(Q_HAND, [0.8, 0.2], [0.6, 0.4]) - 0.65625) < 1e-12
    assert S.confidence([0.8, 0.2]) == 4.0
    assert np.allclose(S.update_neighbor([0.6, 0.4], Q_HAND, 0), [0.18 / 0.26, 0.08 / 0.26])
    assert abs(S.shape_merge_score(100, 25, 40, 20, 1, 2) - 1.01875 / 2.01875) < 1e-12


def test_p_false_against_loops_and_orientation():
    rng = np.random.default_rng(0)
    for _ in range(20):
        k = int(rng.integers(2, 5))
        Q = rng.random((k, k))
        Q /= Q.sum()
        pi, pj = rng.dirichlet(np.ones(k)), rng.dirichlet(np.ones(k))
        pf = sum(Q[x, x] * pi[x] * pj[x] for x in range(k))
        pt = sum(Q[x, y] * pi[x] * pj[y] for x in range(k) for y in range(k) if x != y)
        assert abs(S.p_false(Q, pi, pj) - pf / (pf + pt)) < 1e-12
        assert abs(S.p_false(Q, pi, pj) - S.p_false(Q.T, pj, pi)) < 1e-12
        u = S.update_neighbor(pj, Q, 1)
        assert abs(u.sum() - 1) < 1e-12 and np.allclose(u, pj * Q[1] / (pj * Q[1]).sum())
    assert S.confidence([0.5, 0.5, 0.0]) == 1.0
    assert S.confidence([1.0, 0.0]) == 1e12


def test_shape_score_is_not_scale_invariant():
    s1 = S.shape_merge_score(100, 25, 40, 20, 2, 1)
    s2 = S.shape_merge_score(400, 100, 80, 40, 2, 1)      # the same shapes, twice the size
    assert s2 > s1


def test_book_trees_reproduce_the_highlighted_leaves():
    region = S.ClassificationTree.from_spec(S.BOOK_REGION_TREE, beta=0)
    p = region.predict_proba([[0.2, 30.0]])[0]
    assert abs(p[region.classes.index("CAR")] - 1 / 3) < 1e-12
    boundary = S.ClassificationTree.from_spec(S.BOOK_BOUNDARY_TREE, beta=0)
    leaf = boundary.leaf_of([0.2, 0.1])
    assert leaf == (1, 1)
    p = boundary.predict_proba([[0.2, 0.1]])[0]
    assert abs(p[boundary.classes.index("CAR|CAR")] - 0.5) < 1e-12
    rng = np.random.default_rng(1)
    X = np.c_[rng.random(50), rng.random(50) * 360]
    assert np.allclose(S.ClassificationTree.from_spec(S.BOOK_REGION_TREE).predict_proba(X).sum(1), 1)


def test_half_open_intervals_and_nan():
    tree = S.ClassificationTree.from_spec(S.BOOK_REGION_TREE)
    assert tree.leaf_of([0.5, 60.0]) == (1, 0)            # [0.5, inf) then (-inf, 180)
    assert tree.leaf_of([0.4999, 59.999]) == (0, 0)
    assert tree.leaf_of([0.2, np.nan]) == (0, 0)


def test_fit_counts_equal_histogramdd_bins():
    rng = np.random.default_rng(2)
    X = rng.random((500, 2)) * [1, 360]
    y = rng.integers(0, 4, 500)
    tree = S.ClassificationTree.from_spec(S.SCENE_REGION_TREE, beta=0).fit_counts(X, y)
    ti, th = [0.39, 0.6], [60, 180, 300]
    for cls in range(4):
        hist, _ = np.histogramdd(X[y == cls], bins=[np.r_[-1, ti, 2], np.r_[-1, th, 400]])
        for path, _, counts in tree.leaves():
            assert counts[cls] == hist[path]
    P = tree.predict_proba(X)
    assert np.allclose(P.sum(1), 1)


def test_evaluate_labeling_against_a_product():
    rng = np.random.default_rng(3)
    lab = cvlib.data.voronoi_labels(shape=(20, 20), n=6, seed=3)
    g = cvlib.regions.region_adjacency_graph(lab)
    probs = {k: rng.dirichlet(np.ones(3)) for k in range(1, 7)}
    Q = {p: rng.dirichlet(np.ones(9)).reshape(3, 3) for p in common_boundaries(lab)}
    assignment = {k: int(rng.integers(3)) for k in range(1, 7)}
    product = np.prod([Q[(i, j)][assignment[i], assignment[j]] for i, j in Q]) * \
        np.prod([probs[k][assignment[k]] for k in probs])
    assert abs(S.evaluate_labeling(g, probs, Q, assignment) - np.log(product)) < 1e-9


def trained_models(seeds=(1, 2, 3)):
    samples = []
    for seed in seeds:
        scene = cvlib.data.color_scene(seed=seed)
        frag = label(relabel_raster(cvlib.data.voronoi_labels(shape=(128, 128), n=60, seed=seed)
                                    * 10 + scene["labels"]), connectivity=1)
        samples.append(S.training_samples(scene["image"], scene["labels"], frag))
    return S.tree_models(*S.fit_trees(samples, S.SCENE_REGION_TREE, S.SCENE_BOUNDARY_TREE))


@pytest.fixture(scope="module")
def models():
    return trained_models()


def test_semantic_region_growing_end_to_end(models):
    region_model, boundary_model = models
    scene = cvlib.data.color_scene(seed=0)
    classes = list(S.SCENE_REGION_TREE["classes"])
    labels, assignment, log = S.semantic_region_growing(
        scene["image"], T1=0.1, T2=1.9, T3=0.5, c1=2, c2=1, region_model=region_model,
        boundary_model=boundary_model, interpretations=classes)
    truth = label(scene["labels"], connectivity=1)
    assert adapted_rand_error(truth, labels)[0] <= 0.1
    interpreted = np.zeros_like(labels)
    for k, name in assignment.items():
        interpreted[labels == k] = classes.index(name) + 1
    assert np.mean(interpreted == scene["labels"]) >= 0.9
    assert log["step1"] > 20 and log["step3"] and log["step2"]
    assert all(pf >= 0.5 for _, _, pf in log["step3"])
    assert all(s <= 1.9 for _, _, s in log["step2"])
    assert sorted(assignment) == list(range(1, labels.max() + 1))
    # step 3 stopped at a fixed point of the models
    for i, j in common_boundaries(labels):
        p_i = region_model(S.measure_region(scene["image"], labels == i))
        p_j = region_model(S.measure_region(scene["image"], labels == j))
        Q = boundary_model(S.measure_boundary(scene["image"], labels, i, j))
        assert S.p_false(Q, p_i, p_j) < 0.5


def test_step_4_assigns_in_order_of_confidence():
    # two regions, the first certain: it is assigned first and its neighbour updated
    f = np.array([[0.0, 0.0, 1.0, 1.0]])
    models = (lambda x: np.array([0.9, 0.1]) if x[0] < 0.5 else np.array([0.45, 0.55]),
              lambda x: np.array([[0.05, 0.45], [0.45, 0.05]]))
    labels, assignment, log = S.semantic_region_growing(
        f, T1=0.5, T2=0.0, T3=0.99, c1=2, c2=1, region_model=models[0],
        boundary_model=models[1], interpretations=["A", "B"])
    assert log["step4"][0][:2] == (1, "A") and assignment == {1: "A", 2: "B"}


def test_bad_input():
    with pytest.raises(ValueError, match="`p_i` must be a probability vector"):
        S.p_false(Q_HAND, [0.8, 0.3], [0.6, 0.4])
    with pytest.raises(ValueError, match="`Q` must be a non-negative \\(2, 2\\) matrix"):
        S.p_false(np.ones((3, 3)), [0.8, 0.2], [0.6, 0.4])
    with pytest.raises(ValueError, match="`p` must hold at least two"):
        S.confidence([1.0])
    with pytest.raises(ValueError, match="`x1_index` must be <= 1"):
        S.update_neighbor([0.5, 0.5], Q_HAND, 2)
    with pytest.raises(ValueError, match="`area_i` must be > 0"):
        S.shape_merge_score(0, 1, 1, 1, 1, 2)
    with pytest.raises(ValueError, match="`spec` must be a dict"):
        S.ClassificationTree.from_spec([1, 2])
    with pytest.raises(ValueError, match="unknown feature"):
        S.ClassificationTree.from_spec({"classes": ["a"], "features": ["x"],
                                        "root": {"feature": "y", "thresholds": [1],
                                                 "children": [{}, {}]}})
    with pytest.raises(ValueError, match="increasing thresholds"):
        S.ClassificationTree.from_spec({"classes": ["a"], "features": ["x"],
                                        "root": {"feature": "x", "thresholds": [2, 1],
                                                 "children": [{}, {}, {}]}})
    tree = S.ClassificationTree.from_spec(S.BOOK_REGION_TREE)
    with pytest.raises(ValueError, match="`X` must have 2 columns"):
        tree.predict_proba(np.ones((3, 3)))
    with pytest.raises(ValueError, match="`y` must hold classes"):
        tree.fit_counts(np.ones((2, 2)), ["ROAD", "LAKE"])
    with pytest.raises(ValueError, match="`f` and `mask` must have the same"):
        S.measure_region(np.ones((3, 3)), np.ones((2, 2), bool))
    with pytest.raises(ValueError, match="not adjacent"):
        S.measure_boundary(np.ones((1, 3)), np.array([[1, 2, 3]]), 1, 3)
    with pytest.raises(ValueError, match="boundary tree's classes"):
        S.tree_models(tree, tree)
    with pytest.raises(TypeError, match="`region_model` must be callable"):
        S.semantic_region_growing(np.ones((2, 2)), T1=1, T2=1, T3=0.5, c1=1, c2=1,
                                  region_model=None, boundary_model=len,
                                  interpretations=["a", "b"])
    with pytest.raises(ValueError, match="`T3` must be in"):
        S.semantic_region_growing(np.ones((2, 2)), T1=1, T2=1, T3=2, c1=1, c2=1,
                                  region_model=len, boundary_model=len,
                                  interpretations=["a", "b"])
    with pytest.raises(ValueError, match="`samples` must hold at least one"):
        S.fit_trees([], S.SCENE_REGION_TREE, S.SCENE_BOUNDARY_TREE)

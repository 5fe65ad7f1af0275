"""SGLD matrices and features (§6.4.2) against skimage.feature.graycomatrix/graycoprops.

Conventions reconciled (spec note 2): skimage's offset is (round(d sin a), round(d cos a)), so its
angle runs clockwise on screen and it rounds diagonal offsets; our theta runs counter-clockwise
with the chessboard (d, d) on the diagonals. Hence book theta = pi/4 <-> skimage 3 pi/4 with
distance d*sqrt(2), and 0, pi/2 agree directly (after symmetrisation).
"""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from skimage.feature import graycomatrix, graycoprops

from cvlib.texture import cooccurrence as co

SKIMAGE_ANGLE = {0.0: (0.0, 1.0), np.pi / 4: (3 * np.pi / 4, np.sqrt(2)),
                 np.pi / 2: (np.pi / 2, 1.0), 3 * np.pi / 4: (np.pi / 4, np.sqrt(2))}


def _skimage(q, d, theta, levels):
    angle, scale = SKIMAGE_ANGLE[theta]
    return graycomatrix(q.astype(np.uint8), [d * scale], [angle], levels=levels,
                        symmetric=True, normed=True)[:, :, 0, 0]


@pytest.mark.parametrize("theta", list(SKIMAGE_ANGLE))
@pytest.mark.parametrize("d", [1, 2, 3])
def test_symmetric_matrix_equals_skimage_with_reconciled_angles(d, theta):
    q = np.random.default_rng(d).integers(0, 8, (33, 40))
    assert np.allclose(co.sgld(q, d, theta, levels=8), _skimage(q, d, theta, 8), atol=1e-12)


def test_non_symmetric_counts_follow_the_counter_clockwise_offset():
    q = np.zeros((5, 5), int)
    q[2, 2] = 1
    q[1, 3] = 2  # up-right of the centre
    S = co.sgld(q, 1, np.pi / 4, levels=3, symmetric=False, normed=False)
    assert S[1, 2] == 1 and S[2, 1] == 0
    # skimage's angles run clockwise: its pi/4 is down-right and sees no pair here, its 3 pi/4
    # is down-left, the reverse of our up-right, so it counts the transposed pair.
    sk = graycomatrix(q.astype(np.uint8), [1], [np.pi / 4, 3 * np.pi / 4], levels=3)[:, :, 0]
    assert sk[1, 2, 0] == sk[2, 1, 0] == 0
    assert sk[2, 1, 1] == 1 and sk[1, 2, 1] == 0


def test_theta_plus_pi_gives_the_transpose_not_the_same_matrix():
    q = np.random.default_rng(5).integers(0, 4, (20, 20))
    a = co.sgld(q, 1, 0.0, levels=4, symmetric=False, normed=False)
    b = co.sgld(q, offset=(0, -1), levels=4, symmetric=False, normed=False)
    assert np.array_equal(a.T, b) and not np.array_equal(a, b)


def test_symmetric_raw_counts_are_half_of_skimages_sum():
    q = np.random.default_rng(6).integers(0, 5, (16, 16))
    ours = co.sgld(q, 1, 0.0, levels=5, normed=False)
    sk = graycomatrix(q.astype(np.uint8), [1], [0], levels=5, symmetric=True)[:, :, 0, 0]
    assert np.allclose(2 * ours, sk)


def test_stack_layout_matches_skimage():
    q = np.random.default_rng(7).integers(0, 6, (24, 24))
    P = co.sgld_stack(q, [1, 2], [0.0, np.pi / 2], levels=6)
    sk = graycomatrix(q.astype(np.uint8), [1, 2], [0, np.pi / 2], levels=6, symmetric=True,
                      normed=True)
    assert P.shape == sk.shape and np.allclose(P, sk, atol=1e-12)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10_000), levels=st.integers(2, 10))
def test_features_match_graycoprops(seed, levels):
    q = np.random.default_rng(seed).integers(0, levels, (20, 24))
    P = co.sgld_stack(q, [1, 2], [0.0, np.pi / 2], levels=levels)
    sk = {"energy": "ASM", "inertia": "contrast", "homogeneity": "homogeneity",
          "correlation": "correlation", "entropy": "entropy"}
    for ours, theirs in sk.items():
        assert np.allclose(co.SGLD_FEATURES[ours](P), graycoprops(P, theirs), atol=1e-12), ours
    assert np.allclose(np.sqrt(co.sgld_energy(P)), graycoprops(P, "energy"), atol=1e-12)


def test_pixel_checkerboard_has_the_analytic_feature_values():
    rows, cols = np.mgrid[0:33, 0:32]
    board = (rows + cols) % 2
    neighbour = co.sgld_features(co.sgld(board, offset=(0, 1), levels=2))
    expected = dict(energy=0.5, entropy=np.log(2), correlation=-1.0, inertia=1.0,
                    homogeneity=0.5)
    for k, x in expected.items():
        assert neighbour[k] == pytest.approx(x, abs=1e-12), k
    for offset in [(0, 2), (1, 1), (-1, 1)]:
        same = co.sgld_features(co.sgld(board, offset=offset, levels=2))
        for k, x in dict(energy=0.5, entropy=np.log(2), correlation=1.0, inertia=0.0,
                         homogeneity=1.0).items():
            assert same[k] == pytest.approx(x, abs=1e-12), (offset, k)


def test_constant_image_and_raw_counts():
    P = co.sgld(np.full((8, 8), 2), levels=4)
    assert co.sgld_features(P) == dict(energy=1.0, entropy=0.0, correlation=1.0, inertia=0.0,
                                       homogeneity=1.0)
    q = np.random.default_rng(8).integers(0, 4, (12, 12))
    raw, normed = co.sgld(q, normed=False, levels=4), co.sgld(q, levels=4)
    for fn in co.SGLD_FEATURES.values():
        assert fn(raw) == pytest.approx(fn(normed), abs=1e-12)


def test_entropy_range_and_base():
    P = np.full((4, 4), 1 / 16)
    assert co.sgld_entropy(P) == pytest.approx(2 * np.log(4))
    assert co.sgld_entropy(P, base=2) == pytest.approx(4.0)


def test_quantize_uniform_and_equal_population():
    f = np.linspace(0, 1, 100).reshape(10, 10)
    q = co.quantize(f, 4, value_range=(0, 1))
    assert q.min() == 0 and q.max() == 3 and np.all(np.diff(q.ravel()) >= 0)
    rng = np.random.default_rng(9)
    g = np.exp(rng.normal(size=(64, 64)))
    counts = np.bincount(co.quantize(g, 8, method="equalize").ravel())
    assert counts.min() >= 0.95 * counts.max()
    ties = co.quantize(np.array([[1.0, 1.0, 1.0, 5.0]]), 2, method="equalize")
    assert len(set(ties[0, :3].tolist())) == 1
    assert np.all(co.quantize(np.ones((3, 3)), 4) == 0)


def test_bad_inputs():
    q = np.zeros((4, 4), int)
    with pytest.raises(ValueError, match="multiple of pi/4"):
        co.sgld(q, theta=0.3)
    with pytest.raises(TypeError, match="`q`"):
        co.sgld(np.zeros((4, 4)))
    with pytest.raises(ValueError, match="non-negative"):
        co.sgld(-np.ones((4, 4), int))
    with pytest.raises(ValueError, match="not below `levels`"):
        co.sgld(np.full((4, 4), 5), levels=3)
    with pytest.raises(ValueError, match="does not fit"):
        co.sgld(q, offset=(0, 4))
    with pytest.raises(ValueError, match="`d` must be >= 1"):
        co.sgld_offset(0, 0.0)
    with pytest.raises(ValueError, match="at least one"):
        co.sgld_stack(q, [], [0.0])
    with pytest.raises(ValueError, match="`P` must be square"):
        co.sgld_energy(np.ones((2, 3)))
    with pytest.raises(ValueError, match="non-negative"):
        co.sgld_inertia(-np.ones((2, 2)))
    with pytest.raises(ValueError, match="`P` must be 2-D or 4-D"):
        co.sgld_homogeneity(np.ones(3))
    with pytest.raises(ValueError, match="`base`"):
        co.sgld_entropy(np.ones((2, 2)), base=0)
    with pytest.raises(TypeError, match="`P`"):
        co.sgld_correlation("P")
    with pytest.raises(TypeError, match="`P`"):
        co.sgld_features(None)
    with pytest.raises(ValueError, match="`method`"):
        co.quantize(np.ones((3, 3)), 4, method="kmeans")
    with pytest.raises(ValueError, match="`levels`"):
        co.quantize(np.ones((3, 3)), 0)

"""cvlib.regions.split_merge: Algorithm 5.3 against an independent quadtree and skimage labelling."""
import numpy as np
import pytest
import skimage.measure
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import cvlib
from cvlib import regions as R
from cvlib.regions import split_merge as SM


def canonical_quadtree(f, T, r=0, c=0, s=None):
    """The test's own recursion: split every block whose range exceeds T."""
    s = f.shape[0] if s is None else s
    block = f[r:r + s, c:c + s]
    if np.ptp(block) <= T or s == 1:
        return [(r, c, s)]
    h = s // 2
    return sum((canonical_quadtree(f, T, rr, cc, h) for rr, cc in
                [(r, c), (r, c + h), (r + h, c), (r + h, c + h)]), [])


def bijective(a, b):
    pairs = np.unique(np.stack([a.ravel(), b.ravel()], 1), axis=0)
    return len(pairs) == len(np.unique(a)) == len(np.unique(b))


def assert_fixed_point(f, labels, T):
    for k in np.unique(labels):
        assert np.ptp(f[labels == k]) <= T                     # (5.5)
    for i, j in R.common_boundaries(labels):
        assert np.ptp(f[(labels == i) | (labels == j)]) > T    # (5.6), adjacent pairs


@pytest.mark.parametrize("seed", range(4))
def test_piecewise_constant_image_gives_its_flat_zones(seed):
    f = cvlib.data.polygon_mosaic(seed=seed)["image"]
    f_int = np.round(f * 100).astype(int)
    ref = skimage.measure.label(f_int + 1, connectivity=1, background=0)
    assert bijective(SM.split_and_merge(f, T=0.05), ref)


@pytest.mark.parametrize("seed", range(4))
def test_split_phase_equals_an_independent_quadtree(seed):
    f = np.random.default_rng(seed).integers(0, 4, (16, 16)).astype(float)
    f[:8, :8] = 2.0
    leaves, split = SM.quadtree(f, T=1.0, return_split=True)
    assert split == sorted(canonical_quadtree(f, 1.0))
    assert leaves == split                    # from the root there is nothing to merge


@pytest.mark.parametrize("seed", range(4))
def test_quadtree_from_an_intermediate_level(seed):
    rng = np.random.default_rng(seed)
    f = np.kron(rng.integers(0, 2, (4, 4)), np.ones((8, 8))) + rng.normal(0, 0.01, (32, 32))
    leaves = SM.quadtree(f, T=0.2, start_level=4)
    labels = SM.leaf_labels(f.shape, leaves)
    assert labels.min() == 1 and len(np.unique(labels)) == len(leaves)   # a partition
    for r, c, s in leaves:
        assert np.ptp(f[r:r + s, c:c + s]) <= 0.2                      # every leaf satisfies H
    leafset = set(leaves)
    for r, c, s in leaves:                                              # no 4 siblings pass H
        pr, pc = r - r % (2 * s), c - c % (2 * s)
        kids = {(pr, pc, s), (pr, pc + s, s), (pr + s, pc, s), (pr + s, pc + s, s)}
        if kids <= leafset and 2 * s <= 32:
            assert np.ptp(f[pr:pr + 2 * s, pc:pc + 2 * s]) > 0.2
    assert max(s for _, _, s in leaves) > 4                             # merges went upward


def test_non_square_image_and_mask():
    f = cvlib.data.coins()[100:130, 100:145].astype(float)
    labels = SM.split_and_merge(f, T=25)
    assert labels.shape == f.shape and R.is_partition(labels)
    assert_fixed_point(f, labels, 25)
    mask = np.zeros(f.shape, bool)
    mask[5:25, 5:40] = True
    masked = SM.split_and_merge(f, T=25, mask=mask)
    assert np.all(masked[~mask] == 0) and np.all(masked[mask] > 0)
    for k in np.unique(masked[mask]):
        assert R.is_connected(masked == k)


@settings(max_examples=40, deadline=None)
@given(arrays(np.int64, st.tuples(st.integers(1, 12), st.integers(1, 12)),
              elements=st.integers(0, 5)),
       st.sampled_from([0.5, 1.5, 2.5]), st.sampled_from([None, 1, 2, 4]))
def test_split_and_merge_properties(f, T, start):
    side = 1 << int(np.ceil(np.log2(max(f.shape))))
    start = None if start is None or start > side else start
    labels = SM.split_and_merge(f.astype(float), T=T, start_level=start)
    assert R.is_partition(labels)                       # covers the image, regions connected
    assert_fixed_point(f.astype(float), labels, T)
    # step 1's leaves handed over (as the explorer does) give the same partition
    leaves = SM.quadtree(f.astype(float), T=T, start_level=start)
    given_leaves = SM.split_and_merge(f.astype(float), T=T, start_level=start, leaves=leaves)
    assert np.array_equal(given_leaves, labels)


def test_other_predicates():
    f = cvlib.data.polygon_mosaic(seed=1)["image"] + \
        np.random.default_rng(0).normal(0, 0.01, (64, 64))
    for H in (R.H_std(0.05), R.H_pairs(0.1)):
        labels = SM.split_and_merge(f, H=H, start_level=8)
        assert R.is_partition(labels)
        assert all(H(f, labels == k) for k in np.unique(labels))
        assert not any(H(f, (labels == i) | (labels == j)) for i, j in R.common_boundaries(labels))


@pytest.mark.parametrize("seed", range(3))
def test_range_summary_gives_the_pixel_tests_answers(seed):
    """H_range tests unions from the regions' (min, max); a predicate without that summary
    tests the union's pixels. Same merges, same partition."""
    rng = np.random.default_rng(seed)
    f = np.round(np.kron(rng.random((6, 6)), np.ones((8, 8))) * 20 + rng.normal(0, 2, (48, 48)))
    fast = R.H_range(6.0)
    slow = R.Predicate("H_range", 6.0, lambda x: x.max() - x.min() <= 6.0)
    assert fast.summary is not None and slow.summary is None
    mask = rng.random(f.shape) > 0.1
    for kwargs in ({}, {"start_level": 8}, {"mask": mask}):
        np.testing.assert_array_equal(SM.split_and_merge(f, H=fast, **kwargs),
                                      SM.split_and_merge(f, H=slow, **kwargs))
    x, y = rng.normal(0, 3, 40), rng.normal(1, 3, 25)
    for T in (4.0, 8.0, 12.0, 16.0):
        H = R.H_range(T)
        assert H.holds(H.combine(H.summary(x), H.summary(y))) == H(np.r_[x, y])


# --- §5.4.1 state space -----------------------------------------------------------------------

def set_partitions(items):
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for part in set_partitions(rest):
        for k in range(len(part)):
            yield part[:k] + [[first] + part[k]] + part[k + 1:]
        yield [[first]] + part


def test_best_first_reaches_the_exhaustive_optimum():
    rng = np.random.default_rng(0)
    for trial in range(5):
        f = rng.normal(0, 1, (4, 4)) + np.kron(rng.integers(0, 3, (2, 2)), np.ones((2, 2)))
        labels0 = np.kron(np.arange(1, 5).reshape(2, 2), np.ones((2, 2), int))
        lam = 2.0
        best = np.inf
        for part in set_partitions([1, 2, 3, 4]):
            lab = np.zeros_like(labels0)
            for g, members in enumerate(part, 1):
                lab[np.isin(labels0, members)] = g
            if not all(R.is_connected(lab == g) for g in range(1, len(part) + 1)):
                continue
            sse = sum(((f[lab == g] - f[lab == g].mean()) ** 2).sum()
                      for g in range(1, len(part) + 1))
            best = min(best, sse + lam * len(part))
        _, bf, _ = SM.state_space_merge(f, labels0, lam=lam, strategy="best_first")
        _, gr, trace = SM.state_space_merge(f, labels0, lam=lam)
        assert abs(bf - best) < 1e-9 and gr >= best - 1e-9
        assert all(b <= a for (_, a), (_, b) in zip(trace, trace[1:]))   # greedy descends


def test_state_space_with_a_custom_objective():
    f = np.array([[0.0, 0.0, 1.0]])
    labels, value, _ = SM.state_space_merge(f, [[1, 2, 3]], objective=lambda f, lab: lab.max())
    assert value == 1 and labels.max() == 1


def test_bad_input():
    with pytest.raises(TypeError, match="give a tolerance `T` or a predicate `H`"):
        SM.quadtree(np.zeros((4, 4)))
    with pytest.raises(TypeError, match="`H` must be a predicate"):
        SM.split_and_merge(np.zeros((4, 4)), H=3)
    with pytest.raises(ValueError, match="`start_level` must be a power of two <= 4"):
        SM.quadtree(np.zeros((4, 4)), T=1, start_level=3)
    with pytest.raises(ValueError, match="`f` and `mask` must have the same shape"):
        SM.quadtree(np.zeros((4, 4)), T=1, mask=np.ones((2, 2), bool))
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        SM.split_and_merge(np.zeros((4, 4, 3)), T=1)
    with pytest.raises(TypeError, match="`return_leaves`"):
        SM.split_and_merge(np.zeros((4, 4)), T=1, return_leaves=1)
    with pytest.raises(ValueError, match="`min_size` must be >= 1"):
        SM.quadtree(np.zeros((4, 4)), T=1, min_size=0)
    with pytest.raises(ValueError, match="`shape\\[0\\]` must be >= 1"):
        SM.leaf_labels((0, 3), [])
    with pytest.raises(ValueError, match="`labels0` must label every pixel"):
        SM.state_space_merge(np.zeros((1, 2)), [[0, 1]])
    with pytest.raises(ValueError, match="`strategy` must be one of"):
        SM.state_space_merge(np.zeros((1, 2)), [[1, 2]], strategy="astar")
    with pytest.raises(TypeError, match="`objective` must be callable"):
        SM.state_space_merge(np.zeros((1, 2)), [[1, 2]], objective=1.0)

"""Consolidation and pyramids (§3.7.1): against scikit-image's block means and closed forms."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage.measure import block_reduce
from skimage.transform import downscale_local_mean, pyramid_reduce

import cvlib
from cvlib import pyramids


@pytest.mark.parametrize("n", [2, 3, 4])
def test_consolidate_equals_skimage_block_mean_when_divisible(n):
    f = np.random.default_rng(0).random((6 * n, 4 * n))
    ours = pyramids.consolidate(f, n)
    np.testing.assert_allclose(ours, downscale_local_mean(f, (n, n)), atol=1e-14)
    np.testing.assert_allclose(ours, block_reduce(f, (n, n), np.mean), atol=1e-14)


def test_consolidate_crops_where_skimage_pads_with_zeros():
    f = np.random.default_rng(1).random((15, 17)) + 1.0
    ours = pyramids.consolidate(f, 2)
    theirs = downscale_local_mean(f, (2, 2))  # pads with cval = 0 to 16 x 18
    assert ours.shape == (7, 8) and theirs.shape == (8, 9)
    np.testing.assert_allclose(ours, theirs[:7, :8], atol=1e-14)
    assert np.all(theirs[-1, :] < f.min())  # the padded blocks are darkened: why cvlib crops
    with pytest.raises(ValueError, match="not divisible"):
        pyramids.consolidate(f, 2, crop=False)


def test_consolidate_on_camera_is_exact_block_mean():
    f = cvlib.data.camera().astype(float)
    np.testing.assert_array_equal(pyramids.consolidate(f, 4),
                                  block_reduce(f, (4, 4), np.mean))


@settings(max_examples=40, deadline=None)
@given(arrays(np.float64, st.tuples(st.integers(2, 20), st.integers(2, 20)),
              elements=st.floats(-100, 100)), st.integers(1, 3))
def test_consolidation_preserves_the_mean_of_the_covered_part(f, n):
    if min(f.shape) < n:
        return
    out = pyramids.consolidate(f, n)
    covered = f[: out.shape[0] * n, : out.shape[1] * n]
    assert out.mean() == pytest.approx(covered.mean(), abs=1e-9)
    assert out.min() >= covered.min() - 1e-12 and out.max() <= covered.max() + 1e-12


def test_build_shapes_and_each_level_is_the_block_mean_of_the_full_image():
    f = cvlib.data.camera().astype(float)
    pyr = pyramids.build(f)
    assert [p.shape[0] for p in pyr] == [512 >> k for k in range(10)]
    for k, level in enumerate(pyr):
        # consolidating k times by 2 equals one consolidation by 2**k (independent route)
        np.testing.assert_allclose(level, block_reduce(f, (2 ** k, 2 ** k), np.mean), atol=1e-9)
    assert pyr[-1][0, 0] == pytest.approx(f.mean())


def test_build_compared_with_skimage_gaussian_pyramid_conventions():
    """pyramid_reduce smooths with a Gaussian; with its range preserved it agrees in shape and
    closely in value with the consolidation pyramid on a smooth image."""
    rows, cols = np.mgrid[0:64, 0:64]
    f = np.sin(rows / 9.0) + np.cos(cols / 7.0)
    ours = pyramids.build(f, levels=2)[1]
    theirs = pyramid_reduce(f, downscale=2, preserve_range=True)
    assert theirs.shape == ours.shape
    assert np.abs(ours - theirs)[4:-4, 4:-4].max() < 0.05


def test_build_levels_argument_and_non_square():
    pyr = pyramids.build(np.ones((20, 9)), levels=3)
    assert [p.shape for p in pyr] == [(20, 9), (10, 4), (5, 2)]
    assert len(pyramids.build(np.ones((20, 9)))) == 4  # 9 -> 4 -> 2 -> 1


def test_book_order_reverses_and_checks_shapes():
    pyr = pyramids.build(np.zeros((8, 8)))
    assert [p.shape for p in pyramids.book_order(pyr)] == [(1, 1), (2, 2), (4, 4), (8, 8)]
    with pytest.raises(ValueError, match="power-of-two"):
        pyramids.book_order(pyramids.build(np.zeros((8, 8)), levels=2))


def test_two_point_response_matches_the_fft_of_the_averaging_kernel():
    N = 64
    kernel = np.zeros(N)
    kernel[:2] = 0.5
    k = np.arange(N)
    H = pyramids.two_point_response(k / N)
    np.testing.assert_allclose(H, np.fft.fft(kernel), atol=1e-12)
    half = k < N // 2
    np.testing.assert_allclose(np.abs(H), np.abs(np.cos(np.pi * k / N)), atol=1e-12)
    np.testing.assert_allclose(np.angle(H[half]), -np.pi * k[half] / N, atol=1e-12)
    assert abs(pyramids.two_point_response(0.5)) < 1e-15  # zero at Nyquist
    assert abs(pyramids.two_point_response(0.25, delta=2.0)) < 1e-15


@pytest.mark.parametrize("call, exc, match", [
    (lambda: pyramids.consolidate(np.ones((4, 4, 3))), ValueError, "`f` must be 2-D"),
    (lambda: pyramids.consolidate(np.ones((4, 4)), 0), ValueError, "`n` must be >= 1"),
    (lambda: pyramids.consolidate(np.ones((4, 4)), 2.0), TypeError, "`n` must be an integer"),
    (lambda: pyramids.consolidate(np.ones((1, 4)), 2), ValueError, "at least 2 x 2"),
    (lambda: pyramids.consolidate("img"), TypeError, "`f` must be an array"),
    (lambda: pyramids.consolidate(np.ones((4, 4)), crop="no"), TypeError, "`crop`"),
    (lambda: pyramids.build(np.ones((4, 4)), levels=4), ValueError, "`levels` must be <= 3"),
    (lambda: pyramids.build(np.ones((4, 4)), levels=0), ValueError, "`levels` must be >= 1"),
    (lambda: pyramids.build(np.ones((4, 4)), n=1), ValueError, "`n` must be >= 2"),
    (lambda: pyramids.build(np.full((4, 4), np.nan)), ValueError, "`f` must be finite"),
    (lambda: pyramids.book_order([]), TypeError, "`pyramid`"),
    (lambda: pyramids.two_point_response([0.1], delta=0), ValueError, "`delta` must be > 0"),
    (lambda: pyramids.two_point_response("u"), TypeError, "`u` must be an array"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

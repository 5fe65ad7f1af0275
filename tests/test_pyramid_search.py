"""Binary-search correlation (Algorithm 3.6) against exhaustive template matching, and
hierarchical edge detection (Algorithm 3.7) against full-resolution thresholding."""
import numpy as np
import pytest
from skimage.feature import match_template

import cvlib
from cvlib.matching import pyramid_search as ps
from cvlib.data.chromosomes import chromosome_spread


@pytest.fixture(scope="module")
def camera_pair():
    img = cvlib.data.camera() / 255.0
    ref = np.roll(img, (37, -53), axis=(0, 1))
    ref = ref + np.random.default_rng(0).normal(0, 0.02, img.shape)
    return img, ref


def test_match_scores_equal_skimage_match_template():
    rng = np.random.default_rng(0)
    region, window = rng.random((20, 24)), rng.random((7, 9))
    np.testing.assert_allclose(ps.match_scores(region, window), match_template(region, window),
                               atol=1e-6)
    ssd = ps.match_scores(region, window, "ssd")
    assert ssd[3, 4] == pytest.approx(((region[3:10, 4:13] - window) ** 2).sum())


@pytest.mark.parametrize("metric", ["ncc", "ssd"])
def test_binary_search_finds_the_feature_cheaply(camera_pair, metric):
    img, ref = camera_pair
    r, c, trace = ps.binary_search_correlation(ref, (256, 256), img, n=16, metric=metric)
    assert abs(r - (256 - 37)) <= 1 and abs(c - (256 + 53)) <= 1
    assert trace["evaluations"] == 5 * 17 ** 2 < (512 - 16 + 1) ** 2
    assert [lvl["level"] for lvl in trace["levels"]] == [4, 3, 2, 1, 0]


def test_binary_search_agrees_with_exhaustive_matching(camera_pair):
    img, ref = camera_pair
    r, c, _ = ps.binary_search_correlation(ref, (256, 256), img, n=16)
    scores = match_template(img, ref[248:264, 248:264])
    top = np.unravel_index(np.argmax(scores), scores.shape)
    assert (r, c) == (top[0] + 8, top[1] + 8)


def test_binary_search_near_the_border_clamps(camera_pair):
    img, ref = camera_pair
    r, c, _ = ps.binary_search_correlation(ref, (300, 100), img, n=16)
    assert (r, c) == (300 - 37, 100 + 53)


def test_single_level_search_is_exhaustive():
    rng = np.random.default_rng(3)
    img = rng.random((32, 32))
    ref = img.copy()
    r, c, trace = ps.binary_search_correlation(ref, (20, 11), img, n=16)
    assert (r, c) == (20, 11) and trace["evaluations"] == 17 ** 2


def test_edge_operator_maxdiff_and_sobel():
    f = np.zeros((6, 6))
    f[:, 3:] = 2.0
    np.testing.assert_array_equal(ps.edge_operator(f)[0], [0, 0, 2, 2, 0, 0])
    sob = ps.edge_operator(f, "sobel")
    assert sob[2, 2] == pytest.approx(1.0) and sob[2, 0] == 0
    assert ps.edge_operator(np.ones((1, 1)), "sobel").tolist() == [[0.0]]


@pytest.fixture(scope="module")
def rectangles():
    f = np.zeros((256, 256))
    f[40:120, 30:200] = 1.0
    f[150:230, 100:180] = 0.5
    return f


def test_start_at_full_resolution_is_plain_thresholding(rectangles):
    edges, calls = ps.hierarchical_edges(rectangles, 8, 0.05)
    np.testing.assert_array_equal(edges, ps.edge_operator(rectangles) > 0.05)
    assert calls == 256 * 256


@pytest.mark.parametrize("op", ["maxdiff", "sobel"])
def test_coarse_start_gives_a_subset_with_fewer_calls(rectangles, op):
    full, calls_full = ps.hierarchical_edges(rectangles, 8, 0.05, edge_op=op)
    for s in range(2, 8):
        edges, calls = ps.hierarchical_edges(rectangles, s, 0.05, edge_op=op)
        assert not (edges & ~full).any()
        assert calls < calls_full
    assert ps.hierarchical_edges(rectangles, 4, 0.05, edge_op=op)[1] < calls_full / 4


def test_high_coarse_threshold_loses_edges(rectangles):
    full, _ = ps.hierarchical_edges(rectangles, 8, 0.05)
    thr = [0.05] * 9
    thr[3] = 0.6                      # level 3 (8 x 8) rejects the weaker rectangle's blocks
    edges, _ = ps.hierarchical_edges(rectangles, 3, thr)
    assert 0 < edges.sum() < full.sum()
    assert not (edges & ~full).any()


def test_chromosome_image_savings():
    img = chromosome_spread()["image"]
    full, calls_full = ps.hierarchical_edges(img, 8, 0.1)
    edges, calls = ps.hierarchical_edges(img, 5, 0.1)
    assert calls < 0.5 * calls_full
    assert edges.sum() > 0.5 * full.sum() and not (edges & ~full).any()


@pytest.mark.parametrize("call, exc, match", [
    (lambda: ps.match_scores(np.ones((3, 3)), np.ones((4, 2))), ValueError, "fit inside"),
    (lambda: ps.match_scores(np.ones((3, 3)), np.ones((2, 2)), "sad"), ValueError, "`metric`"),
    (lambda: ps.binary_search_correlation(np.ones((64, 64)), (5, 5), np.ones((64, 64)), n=7),
     ValueError, "even"),
    (lambda: ps.binary_search_correlation(np.ones((64, 64)), (5, 5), np.ones((48, 48)), n=8),
     ValueError, "2n 2"),
    (lambda: ps.binary_search_correlation(np.ones((64, 64)), (5, 5), np.ones((64, 32)), n=8),
     ValueError, "M x M"),
    (lambda: ps.binary_search_correlation(np.ones((64, 64)), (70, 5), np.ones((64, 64)), n=8),
     ValueError, "`feature_rc`"),
    (lambda: ps.binary_search_correlation(np.ones((20, 20)), (5, 5), np.ones((64, 64)), n=8),
     ValueError, "too small"),
    (lambda: ps.binary_search_correlation(np.ones((64, 64)), (5.5, 5), np.ones((64, 64))),
     TypeError, r"`feature_rc\[0\]`"),
    (lambda: ps.edge_operator(np.ones((4, 4)), "kirsch"), ValueError, "`op`"),
    (lambda: ps.hierarchical_edges(np.ones((8, 16)), 2, 0.1), ValueError, "power-of-two"),
    (lambda: ps.hierarchical_edges(np.ones((8, 8)), 4, 0.1), ValueError, "`start_level`"),
    (lambda: ps.hierarchical_edges(np.ones((8, 8)), 2, [0.1, 0.2]), ValueError, "`thresholds`"),
    (lambda: ps.hierarchical_edges(np.ones((8, 8)), 2, "x"), TypeError, "`thresholds`"),
    (lambda: chromosome_spread(size=8), ValueError, "`size`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

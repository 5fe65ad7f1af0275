"""detect_circles keeps and orders circles by their score (votes / ring size), as documented."""
import numpy as np
import pytest
from skimage.draw import circle_perimeter
from skimage.transform import hough_circle as sk_hough_circle

from cvlib import hough


def _scene():
    """A complete circle of radius 6 inside a concentric half circle of radius 14."""
    img = np.zeros((48, 48), dtype=bool)
    img[circle_perimeter(24, 24, 6)] = True
    rr, cc = circle_perimeter(24, 24, 14)
    img[rr[cc < 24], cc[cc < 24]] = True           # the left half only
    return img


def test_complete_small_circle_beats_partial_larger_concentric_one():
    img = _scene()
    radii = np.array([6, 14])
    # the independent reference: scikit-image's raw votes say the partial ring has more votes
    raw = sk_hough_circle(img, radii, normalize=False)
    assert raw[1, 24, 24] > raw[0, 24, 24]
    found = hough.detect_circles(hough.hough_circle(img, radii), radii, frac=0.3)
    assert found[0, :3].tolist() == [24, 24, 6]
    assert np.all(np.diff(found[:, 3]) <= 0)        # best score first
    # both circles are drawn and their rings are 8 px apart: the partial one is kept, second
    assert found[:, :3].tolist() == [[24, 24, 6], [24, 24, 14]]
    # the score is the fraction of the digital circle: votes over its distinct pixels
    for (r, c, R, score), k in zip(found, [0, 1]):
        ring = np.unique(np.column_stack(circle_perimeter(0, 0, int(R))), axis=0)
        assert score == pytest.approx(raw[k, int(r), int(c)] / len(ring), abs=1e-12)


def test_rings_that_share_edge_pixels_compete_and_the_one_with_more_votes_stays():
    """A complete R = 8 circle and a concentric R = 6 half ring 2 px inside it: one circle."""
    img = np.zeros((48, 48), dtype=bool)
    img[circle_perimeter(24, 24, 8)] = True
    rr, cc = circle_perimeter(24, 24, 6)
    img[rr[cc < 24], cc[cc < 24]] = True
    radii = np.array([6, 8])
    raw = sk_hough_circle(img, radii, normalize=False)
    assert raw[1, 24, 24] > raw[0, 24, 24]
    A = hough.hough_circle(img, radii)
    found = hough.detect_circles(A, radii, frac=0.3)
    assert found[:, :3].tolist() == [[24, 24, 8]]
    # with a narrower gap the rings no longer compete: two circles at the centre
    found = hough.detect_circles(A, radii, frac=0.3, ring_gap=1.5)
    assert found[:, :3].tolist() == [[24, 24, 8], [24, 24, 6]]


def test_the_drawn_circles_come_first_in_score_order():
    rng = np.random.default_rng(3)
    img = np.zeros((64, 64), dtype=bool)
    for r0, c0, R in [(20, 20, 8), (44, 40, 12), (18, 46, 5)]:
        rr, cc = circle_perimeter(r0, c0, R)
        keep = rng.random(len(rr)) < rng.uniform(0.5, 1.0)
        img[rr[keep], cc[keep]] = True
    radii = np.arange(4, 14)
    A = hough.hough_circle(img, radii)
    found = hough.detect_circles(A, radii, frac=0.3)
    assert len(found) >= 3
    assert np.all(np.diff(found[:, 3]) <= 0)
    top = sorted(map(tuple, found[:3, :3].astype(int).tolist()))
    assert top == [(18, 46, 5), (20, 20, 8), (44, 40, 12)]

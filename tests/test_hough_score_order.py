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


@pytest.mark.xfail(strict=True, reason="issue 17, open: detect_circles orders by votes; by score "
                   "it loses the Fig. 4.7 R = 6 disk (test_hough_shapes seed 2) to a spurious "
                   "small circle inside it - needs a suppression rule that keeps both")
def test_complete_small_circle_beats_partial_larger_concentric_one():
    img = _scene()
    radii = np.array([6, 14])
    # the independent reference: scikit-image's raw votes say the partial ring has more votes
    raw = sk_hough_circle(img, radii, normalize=False)
    assert raw[1, 24, 24] > raw[0, 24, 24]
    found = hough.detect_circles(hough.hough_circle(img, radii), radii, frac=0.3)
    assert found[0, :3].tolist() == [24, 24, 6]
    assert np.all(np.diff(found[:, 3]) <= 0)        # best score first


@pytest.mark.xfail(strict=True, reason="issue 17, open: ordered by votes, not score")
def test_the_drawn_circles_come_first_in_score_order():
    rng = np.random.default_rng(3)
    img = np.zeros((64, 64), dtype=bool)
    for r0, c0, R in [(20, 20, 8), (44, 40, 12), (18, 46, 5)]:
        rr, cc = circle_perimeter(r0, c0, R)
        keep = rng.random(len(rr)) < rng.uniform(0.5, 1.0)
        img[rr[keep], cc[keep]] = True
    radii = np.arange(4, 14)
    A = hough.hough_circle(img, radii)
    found = hough.detect_circles(A, radii, frac=0.2)
    assert len(found) >= 3
    assert np.all(np.diff(found[:, 3]) <= 0)
    top = sorted(map(tuple, found[:3, :3].astype(int).tolist()))
    assert top == [(18, 46, 5), (20, 20, 8), (44, 40, 12)]

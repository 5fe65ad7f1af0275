"""Circle and ellipse Hough transforms against scikit-image, convolution and analytic shapes."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi
from skimage.draw import circle_perimeter, ellipse_perimeter
from skimage.measure import EllipseModel
from skimage.transform import hough_circle as sk_hough_circle
from skimage.transform import hough_circle_peaks, hough_ellipse

import cvlib
from cvlib import hough
from cvlib.data.shapes import blurred_disk, ellipse_scene


# ---- circles without the gradient (Eq. 4.1) and as matched filtering (Exercise 4.4) ----------

@pytest.mark.parametrize("R", [0, 1, 2, 3, 7, 12, 20, 33])
def test_bresenham_ring_is_skimage_circle_perimeter_as_a_multiset(R):
    rr, cc = circle_perimeter(0, 0, R)
    ref = np.unique(np.column_stack([rr, cc]), axis=0, return_counts=True)
    mine = np.unique(hough.bresenham_circle(R), axis=0, return_counts=True)
    assert np.array_equal(ref[0], mine[0]) and np.array_equal(ref[1], mine[1])
    assert hough.ring_size(R) == len(ref[0])


def test_circle_accumulator_equals_skimage_and_convolution_exactly():
    E = np.random.default_rng(0).random((64, 64)) < 0.05
    radii = [3, 7, 12]
    A = hough.hough_circle(E, radii)
    assert np.array_equal(A, sk_hough_circle(E, radii, normalize=False))
    conv = np.stack([ndi.convolve(E.astype(float), hough.circle_template(R).astype(float),
                                  mode="constant") for R in radii])
    assert np.array_equal(A, conv)
    assert np.array_equal(A, hough.hough_circle_by_convolution(E, radii))
    assert np.allclose(hough.hough_circle(E, radii, normalize=True),
                       sk_hough_circle(E, radii, normalize=True))
    assert np.array_equal(hough.hough_circle(E, radii, full_output=True),
                          sk_hough_circle(E, radii, normalize=False, full_output=True))


def test_a_zero_one_ring_is_not_the_same_as_voting():
    E = np.random.default_rng(0).random((64, 64)) < 0.05
    ring = hough.circle_template(3, distinct=True).astype(float)
    diff = np.abs(ndi.convolve(E.astype(float), ring, mode="constant") - hough.hough_circle(E, [3])[0])
    assert diff.max() >= 1


def test_circle_peaks_agree_with_skimage_peaks():
    img = np.zeros((100, 100), dtype=bool)
    truth = [(30, 30, 10), (65, 70, 15), (25, 75, 8)]
    for r, c, R in truth:
        img[circle_perimeter(r, c, R)] = True
    radii = np.arange(6, 18)
    A = hough.hough_circle(img, radii, normalize=True)
    _, cx, cy, rad = hough_circle_peaks(A, radii, min_xdistance=5, min_ydistance=5,
                                        threshold=0.6, total_num_peaks=3)
    mine = hough.detect_circles(hough.hough_circle(img, radii), radii, frac=0.6, num_peaks=3)
    assert sorted(zip(cy, cx, rad)) == sorted(truth)
    assert sorted(map(tuple, mine[:, :3].astype(int).tolist())) == sorted(truth)


# ---- circles with the gradient (Eq. 4.2, Fig. 4.6) --------------------------------------------

@pytest.fixture(scope="module")
def disk_gradient():
    img = blurred_disk((128, 128), (64, 70), 20, sigma=1)
    s, phi = cvlib.edges.gradient(img)
    return img, s, phi


def test_gradient_votes_point_at_the_centre(disk_gradient):
    img, s, phi = disk_gradient
    A = hough.hough_circle_gradient(s, phi, [20], mag_thresh=0.5 * s.max(), dphi=0)
    assert np.unravel_index(np.argmax(A), A.shape) == (0, 64, 70)
    # dphi = 0: one vote per edge pixel whose centre lies in the image
    assert A.sum() == np.count_nonzero(s > 0.5 * s.max())


def test_polarity_decides_which_side_votes(disk_gradient):
    img, _, _ = disk_gradient
    s, phi = cvlib.edges.gradient(1 - img)                 # a dark disk
    peak = lambda pol: np.array(np.unravel_index(np.argmax(hough.hough_circle_gradient(
        s, phi, [20], mag_thresh=0.5 * s.max(), dphi=0, polarity=pol)), (1, 128, 128))[1:])
    assert np.hypot(*(peak("bright") - [64, 70])) > 5
    assert np.hypot(*(peak("dark") - [64, 70])) <= 1
    assert np.hypot(*(peak("both") - [64, 70])) <= 1


def test_gradient_saves_votes_and_keeps_the_peak(disk_gradient):
    img, s, phi = disk_gradient
    edges = s > 0.5 * s.max()
    plain = hough.hough_circle(edges, [20])
    for dphi in (np.pi / 16, np.pi / 32):
        A = hough.hough_circle_gradient(s, phi, [20], mag_thresh=0.5 * s.max(), dphi=dphi)
        assert np.unravel_index(np.argmax(A), A.shape) == np.unravel_index(np.argmax(plain),
                                                                           plain.shape)
        assert plain.sum() >= 10 * A.sum()


def test_magnitude_weighting_changes_heights_not_the_analytic_peak(disk_gradient):
    img, s, phi = disk_gradient
    unit = hough.hough_circle_gradient(s, phi, [20], mag_thresh=0.5 * s.max(), dphi=0)
    mag = hough.hough_circle_gradient(s, phi, [20], mag_thresh=0.5 * s.max(), dphi=0,
                                      weight="magnitude")
    assert np.argmax(unit) == np.argmax(mag)
    assert np.isclose(mag.sum(), s[s > 0.5 * s.max()].sum())
    sq = hough.hough_circle_gradient(s, phi, [20], mag_thresh=0.5 * s.max(), dphi=0,
                                     weight=lambda x: x ** 2)
    assert np.isclose(sq.sum(), (s[s > 0.5 * s.max()] ** 2).sum())


def _six_disks(seed):
    disks = [(20, 20, 3), (20, 60, 4), (25, 100, 6), (70, 25, 6), (75, 70, 3), (80, 105, 4)]
    rng = np.random.default_rng(seed)
    rr, cc = np.mgrid[:110, :130]
    img = np.full((110, 130), 0.22)
    for r, c, R in disks:
        img[(rr - r) ** 2 + (cc - c) ** 2 <= R ** 2] += 0.15
    return disks, ndi.gaussian_filter(img, 1) + 0.03 * rng.standard_normal(img.shape)


@pytest.mark.parametrize("seed", range(6))
def test_multi_radius_detection_with_radius_dependent_threshold(seed):
    """Fig. 4.7 scenario: all six small disks, centres within 1.5 px, R within 1, <= 1 false."""
    disks, img = _six_disks(seed)
    s, phi = cvlib.edges.gradient(img)
    radii = np.arange(2, 8)
    A = hough.hough_circle_gradient(s, phi, radii, mag_thresh=np.percentile(s, 85),
                                    dphi=np.deg2rad(5))
    found = hough.detect_circles(A, radii, frac=0.45)
    matched = 0
    for r, c, R in disks:
        d = np.hypot(found[:, 0] - r, found[:, 1] - c)
        assert d.min() <= 1.5, (r, c, R)
        assert abs(found[np.argmin(d), 2] - R) <= 1
        matched += 1
    assert len(found) - matched <= 1


# ---- ellipses (Algorithm 4.2, Eqs. 4.3-4.7) ---------------------------------------------------

def _analytic_ellipse_points():
    rr, cc = ellipse_perimeter(64, 60, 18, 30)        # r_radius = b = 18, c_radius = a = 30
    phi = np.arctan2(-(rr - 64) / 18 ** 2, -(cc - 60) / 30 ** 2)   # inward (bright interior)
    return np.column_stack([rr, cc]), phi


def test_algorithm_4_2_peaks_exactly_on_analytic_ellipse():
    pts, phi = _analytic_ellipse_points()
    a_vals, b_vals = np.arange(20, 41), np.arange(10, 27)
    A = hough.hough_ellipse_aligned(pts, phi, a_vals, b_vals, (128, 128))
    ia, ib, r, c = np.unravel_index(np.argmax(A), A.shape)
    assert (a_vals[ia], b_vals[ib], r, c) == (30, 18, 64, 60)
    assert A.max() == len(pts)
    both = hough.hough_ellipse_aligned(pts, phi, [30], [18], (128, 128), polarity="both")
    assert both.max() == len(pts) and both[0, 0, 64, 60] == len(pts)
    dark = hough.hough_ellipse_aligned(pts, phi, [30], [18], (128, 128), polarity="dark")
    assert dark[0, 0, 64, 60] == 0          # the wrong polarity never votes for the centre


def test_algorithm_4_2_on_a_rendered_ellipse_and_ellipse_model():
    img = ellipse_scene((128, 128), (64, 60), 30, 18, sigma=1)
    s, phi = cvlib.edges.gradient(img)
    pts = np.argwhere(s > 0.5 * s.max())
    a_vals, b_vals = np.arange(24, 37), np.arange(12, 25)
    A = hough.hough_ellipse_aligned(pts, phi[tuple(pts.T)], a_vals, b_vals, img.shape)
    ia, ib, r, c = np.unravel_index(np.argmax(A), A.shape)
    assert abs(a_vals[ia] - 30) <= 1 and abs(b_vals[ib] - 18) <= 1
    assert abs(r - 64) <= 1 and abs(c - 60) <= 1
    model = EllipseModel.from_estimate(pts.astype(float))
    assert np.allclose(model.center, (r, c), atol=1)
    assert np.allclose(sorted(model.axis_lengths), sorted((a_vals[ia], b_vals[ib])), atol=1)


def test_printed_eq_4_5_is_wrong_and_the_correction_is_exact():
    rng = np.random.default_rng(0)
    t = rng.uniform(0, 2 * np.pi, 500)
    a, b = 30.0, 12.0
    pts = np.column_stack([50 + b * np.sin(t), 60 + a * np.cos(t)])
    phi = np.arctan2(-np.sin(t) / b, -np.cos(t) / a)
    good = hough.ellipse_center_book_form(pts, phi, a, b)
    bad = hough.ellipse_center_book_form(pts, phi, a, b, printed=True)
    exact = hough.ellipse_center_from_gradient(pts, phi, a, b)
    assert np.abs(good - [50, 60]).max() < 1e-9 and np.abs(exact - [50, 60]).max() < 1e-9
    assert np.nanmax(np.abs(bad - [50, 60])) > 10
    dark = hough.ellipse_center_from_gradient(pts, phi + np.pi, a, b, polarity="dark")
    assert np.abs(dark - [50, 60]).max() < 1e-9


def test_two_point_solution_recovers_random_ellipses():
    rng = np.random.default_rng(1)
    checked = 0
    for _ in range(1500):
        y0, x0 = rng.uniform(20, 100, 2)
        a, b = rng.uniform(5, 40, 2)
        t1, t2 = rng.uniform(0, 2 * np.pi, 2)
        phi = lambda t: np.arctan2(np.sin(t) / b, np.cos(t) / a)
        n1, n2 = np.array([np.cos(t1) / a, np.sin(t1) / b]), np.array([np.cos(t2) / a, np.sin(t2) / b])
        # skip near-degenerate configurations: near-parallel normals, near-axis tangents
        n1, n2 = n1 / np.linalg.norm(n1), n2 / np.linalg.norm(n2)
        if abs(n1[0] * n2[1] - n1[1] * n2[0]) < 0.05 or min(abs(n1).min(), abs(n2).min()) < 0.05:
            continue
        p = lambda t: [y0 + b * np.sin(t), x0 + a * np.cos(t)]
        u = np.subtract(p(t2), p(t1))
        if min(abs(u)) < 0.05 * np.hypot(*u) or np.hypot(*u) < 3:   # ill-conditioned pairs
            continue
        out = hough.ellipse_from_two_points(p(t1), phi(t1), p(t2), phi(t2) + np.pi)
        assert out is not None
        assert np.allclose(out, (y0, x0, a, b), atol=1e-8, rtol=0)
        if checked < 100:
            lsq = hough.ellipse_from_two_points_lsq(p(t1), phi(t1), p(t2), phi(t2),
                                                    [y0 + 1, x0 - 1, a * 1.05, b * 0.95])
            assert np.allclose(lsq, out, atol=1e-6)
        checked += 1
    assert checked > 1000


def test_two_point_rejects_pairs_no_aligned_ellipse_fits():
    # a horizontal chord with mirror tangents fixes only a one-parameter family
    assert hough.ellipse_from_two_points([10, 0], np.pi / 3, [10, 20], np.pi - np.pi / 3) is None


def test_pair_voting_peaks_at_the_truth_and_matches_skimage_hough_ellipse():
    pts, phi = _analytic_ellipse_points()
    out = hough.hough_ellipse_pairs(pts, phi, (128, 128), (20, 40), (10, 26))
    assert out["best"] == (64.0, 60.0, 30.0, 18.0)
    small = np.zeros((48, 48), dtype=bool)
    rr, cc = ellipse_perimeter(24, 24, 9, 15)
    small[rr, cc] = True
    sk = hough_ellipse(small, accuracy=1, threshold=4, min_size=8)
    sk.sort(order="accumulator")
    yc, xc, a, b = (float(sk[-1][k]) for k in ("yc", "xc", "a", "b"))
    phi_s = np.arctan2(-(rr - 24) / 9 ** 2, -(cc - 24) / 15 ** 2)
    mine = hough.hough_ellipse_pairs(np.column_stack([rr, cc]), phi_s, (48, 48), (5, 20), (5, 20))
    assert (yc, xc, a, b) == (24.0, 24.0, 15.0, 9.0)
    assert mine["best"] == (yc, xc, a, b)


@settings(max_examples=25, deadline=None)
@given(st.floats(-40, 40), st.floats(-40, 40))
def test_ellipse_votes_translate_with_the_points(dr, dc):
    pts, phi = _analytic_ellipse_points()
    c1 = hough.ellipse_center_from_gradient(pts, phi, 30, 18)
    c2 = hough.ellipse_center_from_gradient(pts + [dr, dc], phi, 30, 18)
    assert np.allclose(c2 - c1, [dr, dc])


@pytest.mark.parametrize("call, exc, match", [
    (lambda: hough.bresenham_circle(-1), ValueError, "`R` must be >= 0"),
    (lambda: hough.ring_size(2.5), TypeError, "`R` must be an integer"),
    (lambda: hough.circle_template(3, distinct=1), TypeError, "`distinct`"),
    (lambda: hough.hough_circle(np.ones((4, 4)), [1.5]), TypeError, "`radii`"),
    (lambda: hough.hough_circle(np.ones((4, 4)), [-1]), ValueError, "`radii` must be >= 0"),
    (lambda: hough.hough_circle(np.ones(4), [1]), ValueError, "`edges` must be 2-D"),
    (lambda: hough.hough_circle_by_convolution(np.ones((4, 4)), "a"), TypeError, "`radii`"),
    (lambda: hough.hough_circle_gradient(np.ones((4, 4)), np.ones((4, 5)), [1]), ValueError,
     "same shape"),
    (lambda: hough.hough_circle_gradient(np.ones((4, 4)), np.ones((4, 4)), [1], polarity="x"),
     ValueError, "`polarity`"),
    (lambda: hough.hough_circle_gradient(np.ones((4, 4)), np.ones((4, 4)), [1], dphi=4),
     ValueError, "`dphi`"),
    (lambda: hough.hough_circle_gradient(np.ones((4, 4)), np.ones((4, 4)), [1], weight="w"),
     ValueError, "`weight`"),
    (lambda: hough.detect_circles(np.ones((2, 4, 4)), [1]), ValueError, "`radii` must have one"),
    (lambda: hough.detect_circles(np.ones((1, 4, 4)), [1], frac=0), ValueError, "`frac`"),
    (lambda: hough.detect_circles(np.ones((1, 4, 4)), [1], ring_gap=-1), ValueError, "`ring_gap`"),
    (lambda: hough.detect_circles(np.ones((1, 4, 4)), [1], num_peaks=0), ValueError, "`num_peaks`"),
    (lambda: hough.ellipse_center_from_gradient([[0, 0]], [0, 1], 2, 1), ValueError, "`phi`"),
    (lambda: hough.ellipse_center_from_gradient([[0, 0]], [0], 0, 1), ValueError, "`a`"),
    (lambda: hough.ellipse_center_book_form([[0, 0]], [0], 1, 1, printed="no"), TypeError,
     "`printed`"),
    (lambda: hough.hough_ellipse_aligned([[0, 0]], [0], [0], [1], (4, 4)), ValueError,
     "`a_values` and `b_values` must be > 0"),
    (lambda: hough.hough_ellipse_aligned([[0, 0]], [0], [1], [1], (0, 4)), ValueError, "`shape"),
    (lambda: hough.ellipse_from_two_points([0, 0], "a", [1, 1], 0), TypeError, "`phi1`"),
    (lambda: hough.ellipse_from_two_points([[0, 0], [1, 1]], 0, [1, 1], 0), ValueError, "single"),
    (lambda: hough.ellipse_from_two_points_lsq([0, 0], 0, [1, 1], 0, [1, 2]), ValueError, "`guess`"),
    (lambda: hough.ellipses_from_pairs([[0, 0]], [0, 1], [[1, 1]], [0]), ValueError, "same length"),
    (lambda: hough.hough_ellipse_pairs([[0, 0]], [0], (4, 4), (1, 2), (1, 2)), ValueError,
     "at least 2"),
    (lambda: hough.hough_ellipse_pairs([[0, 0], [1, 1]], [0, 0], (4, 4), (1, 2), (1, 2), bin=0),
     ValueError, "`bin`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


@pytest.mark.parametrize("shape", [(1, 1), (1, 5), (3, 3)])
def test_gradient_circle_hough_with_every_vote_outside_is_empty(shape):
    """Radius 4 down the rows from any pixel of these images lands outside: zeros, no error."""
    s = np.ones(shape)
    A = hough.hough_circle_gradient(s, np.full(shape, np.pi / 2), [4], dphi=0.3)
    assert A.shape == (1,) + shape
    assert not A.any()
    # along the row, pointing left, the last pixel's vote lands inside, in column 0
    if shape == (1, 5):
        A = hough.hough_circle_gradient(s, np.full(shape, np.pi), [4], dphi=0)
        assert A[0].tolist() == [[1, 0, 0, 0, 0]]

"""Hough lines (Algorithm 4.1, normal form) against scikit-image and analytic lines."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from skimage.draw import line as draw_line
from skimage.transform import hough_line, hough_line_peaks

from cvlib import hough


def _random_line_image(rng, shape=(100, 120), n_lines=4, noise=0.01):
    img = np.zeros(shape, dtype=bool)
    for _ in range(n_lines):
        r0, r1 = rng.integers(0, shape[0], 2)
        c0, c1 = rng.integers(0, shape[1], 2)
        img[draw_line(r0, c0, r1, c1)] = True
    return img | (rng.random(shape) < noise)


def test_normal_accumulator_equals_skimage_exactly():
    rng = np.random.default_rng(0)
    for _ in range(20):
        img = rng.random((rng.integers(5, 80), rng.integers(5, 80))) < 0.05
        H, theta, rho = hough.hough_lines(img)
        H2, theta2, rho2 = hough_line(img)
        assert H.dtype == H2.dtype == np.uint64
        assert np.array_equal(H, H2)
        assert np.allclose(theta, theta2) and np.allclose(rho, rho2)


def test_accumulator_equals_skimage_where_rho_is_a_tie_or_a_near_tie():
    # every pixel an edge: row 0 and column 0 make rho an exact half at theta = -30 degrees
    # (y sin = -y / 2) and a near-half at +-60 (x * 0.4999999999999999), where rounding
    # half-up, or rounding after adding the bin offset, picks the other bin
    for shape in ((64, 64), (37, 90)):
        img = np.ones(shape, dtype=bool)
        assert np.array_equal(hough.hough_lines(img)[0], hough_line(img)[0])
    theta = np.deg2rad(np.arange(-90.0, 90.0, 15.0))
    assert np.array_equal(hough.hough_lines(img, theta=theta)[0], hough_line(img, theta=theta)[0])


def test_points_outside_the_shape_drop_their_out_of_range_votes():
    pts = np.array([[0.0, 0.0], [3.0, 4.0], [300.0, -250.0], [-90.0, 40.0]])
    theta = np.linspace(-np.pi / 2, np.pi / 2, 36, endpoint=False)
    H, _, rho = hough.hough_lines(points=pts, theta=theta, shape=(10, 10))
    r = pts[:, 1, None] * np.cos(theta) + pts[:, 0, None] * np.sin(theta)
    nearest = np.argmin(np.abs(r[..., None] - rho), axis=-1)          # brute force
    inside = np.abs(r) <= rho[-1] + 0.5
    expected = np.stack([np.bincount(nearest[inside[:, j], j], minlength=len(rho))
                         for j in range(len(theta))], axis=1)
    assert np.array_equal(H, expected) and 0 < H.sum() < 4 * len(theta)


def test_custom_theta_and_points_input_agree_with_skimage():
    rng = np.random.default_rng(1)
    img = _random_line_image(rng)
    theta = np.deg2rad(np.arange(-90, 90, 0.5))
    H, _, rho = hough.hough_lines(img, theta=theta)
    assert np.array_equal(H, hough_line(img, theta=theta)[0])
    pts = np.argwhere(img)
    Hp, _, rho_p = hough.hough_lines(points=pts, theta=theta, shape=img.shape)
    assert np.array_equal(Hp, H) and np.array_equal(rho_p, rho)


def test_line_peaks_match_skimage_on_line_images():
    rng = np.random.default_rng(2)
    for _ in range(30):
        img = _random_line_image(rng)
        H, theta, rho = hough.hough_lines(img)
        mine = hough.line_peaks(H, theta, rho)
        ref = hough_line_peaks(H, theta, rho)
        assert set(zip(np.round(mine[1], 9), mine[2])) == set(zip(np.round(ref[1], 9), ref[2]))
        assert sorted(mine[0]) == sorted(ref[0])


def test_coarser_rho_bins_merge_neighbouring_fine_bins():
    img = _random_line_image(np.random.default_rng(5))
    H2, _, rho2 = hough.hough_lines(img, rho_step=2.0)
    assert np.allclose(np.diff(rho2), 2.0) and H2.sum() == hough.hough_lines(img)[0].sum()
    pts = np.argwhere(img)
    theta = np.linspace(-np.pi / 2, np.pi / 2, 180, endpoint=False)
    j = 37
    r = (pts[:, 1] * np.cos(theta[j]) + pts[:, 0] * np.sin(theta[j])) / 2.0
    idx = (np.sign(r) * np.floor(np.abs(r) + 0.5)).astype(int) + (len(rho2) - 1) // 2
    assert np.array_equal(H2[:, j], np.bincount(idx, minlength=len(rho2)))


def test_explicit_rho_grid_votes_each_point_into_its_nearest_bin():
    rng = np.random.default_rng(6)
    pts = rng.normal(0, 40, (200, 2))                 # sub-pixel, negative coordinates too
    theta = np.linspace(0, np.pi, 90, endpoint=False)
    grid = np.linspace(-150, 150, 61)                 # step 5, zero a bin centre
    H, _, rho = hough.hough_lines(points=pts, theta=theta, rho=grid)
    assert H.shape == (61, 90) and np.array_equal(rho, grid)
    r = pts[:, 1, None] * np.cos(theta) + pts[:, 0, None] * np.sin(theta)
    nearest = np.argmin(np.abs(r[..., None] - grid), axis=-1)      # brute force
    inside = np.abs(r) <= 152.5
    for j in range(90):
        assert np.array_equal(H[:, j], np.bincount(nearest[inside[:, j], j], minlength=61))
    # the image's own grid, given explicitly, reproduces the default accumulator
    img = _random_line_image(rng)
    H0, _, rho0 = hough.hough_lines(img)
    assert np.array_equal(hough.hough_lines(img, rho=rho0)[0], H0)


def test_weighted_votes_sum_the_weights():
    rng = np.random.default_rng(3)
    img = rng.random((30, 40)) < 0.1
    w = rng.random(img.shape)
    H, theta, _ = hough.hough_lines(img, weights=w)
    assert H.dtype == np.float64
    # every point votes once per theta, with its weight
    assert np.allclose(H.sum(axis=0), w[img].sum())


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2 ** 32 - 1))
def test_each_point_votes_once_per_angle_and_column_matches_projection(seed):
    """Exercise-4.4-style identity: column j of H is the histogram of rho_j over edge pixels."""
    rng = np.random.default_rng(seed)
    img = rng.random((25, 31)) < 0.08
    H, theta, rho = hough.hough_lines(img)
    rows, cols = np.nonzero(img)
    assert np.all(H.sum(axis=0) == len(rows))
    j = int(rng.integers(len(theta)))
    r = cols * np.cos(theta[j]) + rows * np.sin(theta[j])
    idx = (np.sign(r) * np.floor(np.abs(r) + 0.5)).astype(int) + (len(rho) - 1) // 2
    assert np.array_equal(H[:, j], np.bincount(idx, minlength=len(rho)))


def test_slope_intercept_analytic_line():
    """Points on y = 2x + 5, x = 0..40: the peak is (c=5, m=2) with 41 votes, nothing else > 3."""
    x = np.arange(41)
    pts = np.column_stack([2 * x + 5, x])
    m = np.arange(-5, 5.001, 0.5)
    c = np.arange(-100, 101)
    A = hough.hough_line_mc(points=pts, m_values=m, c_values=c)
    i, j = np.unravel_index(np.argmax(A), A.shape)
    assert (c[i], m[j], A[i, j]) == (5, 2.0, 41)
    others = A.copy()
    others[i, j] = 0
    assert others.max() <= 3
    votes, ms, cs = hough.line_mc_peaks(A, m, c, num_peaks=1)
    assert (votes[0], ms[0], cs[0]) == (41, 2.0, 5)


def test_slope_intercept_drops_out_of_range_votes_and_accepts_images():
    img = np.zeros((10, 10), dtype=bool)
    img[3, :] = True                       # y = 3
    m = np.array([-1.0, 0.0, 1.0])
    c = np.arange(0, 6)
    A = hough.hough_line_mc(img, m, c)
    assert A[3, 1] == 10                   # m = 0, c = 3: all points
    # m = 1: c = 3 - x is in [0, 5] for x = 0..3 only
    assert A[:, 2].sum() == 4


def test_normal_form_finds_vertical_lines_that_slope_intercept_cannot():
    img = np.zeros((40, 40), dtype=bool)
    img[:, 17] = True
    votes, thetas, rhos = hough.line_peaks(*hough.hough_lines(img), num_peaks=1)
    assert thetas[0] == 0.0 and rhos[0] == 17.0 and votes[0] == 40


def test_theta_book_conversion_gives_the_same_line():
    rng = np.random.default_rng(4)
    theta_std = rng.uniform(-np.pi / 2, np.pi / 2, 20)
    tb = hough.theta_book_to_std(theta_std)    # its own inverse
    x, y = rng.uniform(-50, 50, (2, 20))
    # x sin(tb) + y cos(tb) == x cos(theta) + y sin(theta)
    assert np.allclose(x * np.sin(tb) + y * np.cos(tb), x * np.cos(theta_std) + y * np.sin(theta_std))


def test_clip_line_and_segments():
    seg = hough.clip_line(np.pi / 4, 10 / np.sqrt(2), (20, 20))   # x + y = 10
    assert np.allclose(sorted(map(tuple, seg)), [(0, 10), (10, 0)])
    assert hough.clip_line(0.0, 100.0, (20, 20)) is None
    img = np.zeros((20, 60), dtype=bool)
    img[7, 5:20] = True
    img[7, 30:50] = True
    segs = hough.line_segments(img, -np.pi / 2, -7.0, max_gap=3, min_len=5)
    assert segs.shape == (2, 2, 2)
    assert np.allclose(np.sort(segs[:, :, 1], axis=1), [[5, 19], [30, 49]])
    assert hough.line_segments(img, -np.pi / 2, -7.0, max_gap=20).shape == (1, 2, 2)


def test_accumulator_peaks_nd_and_wrap():
    A = np.zeros((5, 8))
    A[2, 0] = 5
    A[2, 7] = 4          # neighbour of (2, 0) only across the wrap
    idx, _ = hough.accumulator_peaks(A, min_distance=1, threshold=0)
    assert len(idx) == 2
    idx, _ = hough.accumulator_peaks(A, min_distance=1, threshold=0, wrap_axis=1)
    assert idx.tolist() == [[2, 0]]
    B = np.zeros((4, 4, 4))
    B[1, 1, 1] = 3
    B[1, 1, 2] = 3       # a plateau counts once
    idx, val = hough.accumulator_peaks(B, min_distance=1, threshold=0)
    assert len(idx) == 1 and val[0] == 3


@pytest.mark.parametrize("call, exc, match", [
    (lambda: hough.hough_lines(np.zeros((3, 3, 3))), ValueError, "`edges` must be 2-D"),
    (lambda: hough.hough_lines(), ValueError, "exactly one of `edges`"),
    (lambda: hough.hough_lines(np.ones((4, 4)), points=[[0, 0]]), ValueError, "exactly one"),
    (lambda: hough.hough_lines(np.ones((4, 4)), theta="x"), TypeError, "`theta`"),
    (lambda: hough.hough_lines(np.ones((4, 4)), rho_step=0), ValueError, "`rho_step`"),
    (lambda: hough.hough_lines(np.ones((4, 4)), rho=[0, 1, 3]), ValueError,
     "`rho` must be a uniform"),
    (lambda: hough.hough_lines(points=[[0, 0, 0]]), ValueError, r"`points` must have shape"),
    (lambda: hough.hough_lines(points=[[0, 0]], weights=[1, 2]), ValueError, "`weights`"),
    (lambda: hough.line_peaks(np.ones((3, 4)), np.zeros(4), np.zeros(2)), ValueError, "`H`"),
    (lambda: hough.line_peaks(np.ones((3, 4)), np.zeros(4), np.zeros(3), min_distance=-1),
     ValueError, "`min_distance`"),
    (lambda: hough.hough_line_mc(points=[[0, 0]], m_values=[0], c_values=[0, 1, 3]),
     ValueError, "`c_values` must be a uniform"),
    (lambda: hough.hough_line_mc(points=[[0, 0]], m_values=[0]), TypeError, "required"),
    (lambda: hough.line_mc_peaks(np.ones((2, 2)), [0], [0, 1]), ValueError, "`A`"),
    (lambda: hough.theta_book_to_std("a"), TypeError, "`theta_book`"),
    (lambda: hough.clip_line(0.0, 1.0, (0, 3)), ValueError, "`shape"),
    (lambda: hough.line_segments(np.ones((3, 3)), 0.0, 1.0, tol=0), ValueError, "`tol`"),
    (lambda: hough.accumulator_peaks(np.ones((3, 3)), min_distance=(1, 2, 3)), ValueError,
     "`min_distance`"),
    (lambda: hough.accumulator_peaks(np.ones((3, 3)), num_peaks=0), ValueError, "`num_peaks`"),
    (lambda: hough.edge_points(points=[[np.nan, 0]]), ValueError, "`points` must be finite"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_peak_candidates_equal_scipys_plateau_centroids_and_maxima():
    """cvlib.hough.peaks.candidates takes plateau centroids from label counts; against
    ndi.center_of_mass and ndi.maximum on random integer accumulators (many plateaus)."""
    from scipy import ndimage as ndi
    from cvlib.hough import peaks as P
    rng = np.random.default_rng(0)
    plateaus = 0
    for _ in range(150):
        shape = tuple(int(n) for n in rng.integers(5, 30, size=rng.integers(2, 4)))
        A = np.round(rng.random(shape) * rng.integers(2, 6))
        dist = tuple(int(d) for d in rng.integers(0, 3, size=len(shape)))
        centres, values = P.candidates(A, dist, 0.5)
        local = A
        for axis, d in enumerate(dist):
            local = ndi.maximum_filter1d(local, 2 * d + 1, axis=axis, mode="constant", cval=0.0)
        cand = (A == local) & (A > 0.5)
        structure = np.zeros((3,) * A.ndim, bool)
        structure[tuple(slice(None) if d >= 1 else slice(1, 2) for d in dist)] = True
        labels, n = ndi.label(cand, structure=structure)
        if n == 0:
            assert len(values) == 0
            continue
        ref = np.rint(np.array(ndi.center_of_mass(cand, labels, range(1, n + 1)))
                      ).astype(int).reshape(n, A.ndim)
        ref_v = np.asarray(ndi.maximum(A, labels, range(1, n + 1)), float).reshape(n)
        order = np.lexsort((np.ravel_multi_index(tuple(ref.T), A.shape), -ref_v))
        assert np.array_equal(centres, ref[order]) and np.array_equal(values, ref_v[order])
        plateaus += int(np.bincount(labels.ravel())[1:].max() > 1)
    assert plateaus > 10                                     # plateaus of several cells occur

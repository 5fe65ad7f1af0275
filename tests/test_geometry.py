"""cvlib.geometry: angle arithmetic and coordinate frames."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from cvlib import geometry as g


@given(st.floats(-20, 20), st.floats(-20, 20))
def test_angdiff_is_the_wrapped_difference(a, b):
    d = g.angdiff(a, b)
    assert -np.pi <= d < np.pi
    assert np.isclose(np.cos(d), np.cos(a - b)) and np.isclose(np.sin(d), np.sin(a - b), atol=1e-9)


def test_round_half_away_matches_skimage_hough_rounding():
    x = np.array([-1.5, -0.5, 0.49, 0.5, 2.5])
    assert g.round_half_away(x).tolist() == [-2, -1, 0, 1, 3]


@given(st.integers(1, 50), st.integers(1, 50))
def test_rc_xy_round_trip(rows, cols):
    rc = np.array([[0, 0], [rows - 1, cols - 1], [rows / 2, 1]])
    for origin in ("center", "topleft"):
        xy = g.rc_to_xy(rc, (rows, cols), origin)
        assert np.allclose(g.xy_to_rc(xy, (rows, cols), origin), rc)


def test_y_is_up_in_camera_frame():
    xy = g.rc_to_xy([[0, 2], [4, 2]], shape=(5, 5))
    assert xy[0, 1] > xy[1, 1]  # the top row has the larger y


def test_bad_input():
    with pytest.raises(ValueError, match="`shape` is needed"):
        g.rc_to_xy([[0, 0]])
    with pytest.raises(ValueError, match="`origin` must be one of"):
        g.rc_to_xy([[0, 0]], (3, 3), origin="corner")
    with pytest.raises(ValueError, match="`period` must be > 0"):
        g.wrap_angle(1.0, period=0)


def test_warp_nearest_agrees_with_skimage_warp():
    from skimage.transform import AffineTransform, warp
    labels = np.random.default_rng(0).integers(0, 3, (40, 50)).astype(np.uint8)
    m = g.similarity_matrix(7.0, (3.0, -2.0), labels.shape)
    ours = g.warp_nearest(labels, m)
    theirs = warp(labels, AffineTransform(matrix=m).inverse, order=0, mode="edge",
                  preserve_range=True).astype(np.uint8)
    assert np.mean(ours == theirs) > 0.99  # ties at exact half-pixel positions may differ


def test_similarity_moves_points_as_it_says():
    m = g.similarity_matrix(0, (5, -3))
    assert np.allclose(g.apply_matrix(m, [[1, 1]]), [[6, -2]])
    m = g.similarity_matrix(90, shape=(11, 11))
    # +90 degrees turns +col toward +row about the centre (5, 5): (5, 9) -> (9, 5)
    assert np.allclose(g.apply_matrix(m, [[5, 9]]), [[9, 5]])


@pytest.mark.parametrize("seed", range(4))
def test_ellipse_from_moments_equals_skimage_regionprops(seed):
    from scipy import ndimage as ndi
    from skimage.measure import label, regionprops
    rng = np.random.default_rng(seed)
    lab = label(ndi.gaussian_filter(rng.random((120, 120)), 3) > 0.52)
    for r in regionprops(lab):
        if r.area < 5:
            continue
        rows, cols = r.coords.T.astype(float)
        xbar, ybar, a, b, theta = g.ellipse_from_moments(
            len(rows), cols.sum(), rows.sum(), (cols ** 2).sum(), (rows ** 2).sum(),
            (cols * rows).sum())
        assert np.allclose([ybar, xbar], r.centroid)
        assert np.isclose(a, r.axis_major_length) and np.isclose(b, r.axis_minor_length)
        assert -np.pi / 2 < theta <= np.pi / 2
        if a - b > 1e-6:      # skimage measures orientation from the row axis
            assert np.isclose(np.cos(2 * (theta - (np.pi / 2 - r.orientation))), 1.0)


def test_ellipse_from_moments_of_a_solid_ellipse_and_many_regions_at_once():
    rows, cols = np.mgrid[0:81, 0:121].astype(float)
    t = np.radians(30)
    u, w = (cols - 60) * np.cos(t) + (rows - 40) * np.sin(t), -(cols - 60) * np.sin(t) + \
        (rows - 40) * np.cos(t)
    inside = (u / 40) ** 2 + (w / 15) ** 2 <= 1
    x, y = cols[inside], rows[inside]
    one = g.ellipse_from_moments(len(x), x.sum(), y.sum(), (x * x).sum(), (y * y).sum(),
                                 (x * y).sum())
    assert np.allclose(one, (60, 40, 80, 30, t), atol=0.3)   # full axes 2A, 2B; image angle
    many = g.ellipse_from_moments(*(np.array([q, q]) for q in (len(x), x.sum(), y.sum(),
                                  (x * x).sum(), (y * y).sum(), (x * y).sum())))
    assert np.allclose(np.array(many)[:, 0], one) and np.allclose(np.array(many)[:, 1], one)


@given(st.floats(-4, 4))
def test_rotated_coordinates_are_a_rotation_into_the_angle(angle):
    rows, cols = np.mgrid[0:9, 0:11].astype(float)
    u, w = g.rotated_coordinates(rows, cols, (4.0, 5.0), angle)
    assert np.allclose(u ** 2 + w ** 2, (rows - 4) ** 2 + (cols - 5) ** 2)
    # the point 3 px from the centre in the image direction `angle` is (3, 0)
    p = (4 + 3 * np.sin(angle), 5 + 3 * np.cos(angle))
    assert np.allclose(g.rotated_coordinates(p[0], p[1], (4.0, 5.0), angle), (3, 0), atol=1e-12)


def test_ellipse_mask_area_extent_and_orientation():
    m = g.ellipse_mask((101, 121), (50, 60), (40, 15), np.radians(30))
    assert abs(m.sum() - np.pi * 40 * 15) < 2 * np.pi * 40            # area within a perimeter
    rows, cols = np.nonzero(m)
    along = (cols - 60) * np.cos(np.radians(30)) + (rows - 50) * np.sin(np.radians(30))
    assert along.max() <= 40 and along.max() > 39                    # the major semi-axis
    assert np.array_equal(g.ellipse_mask((101, 121), (50, 60), (40, 15), np.radians(210)), m)
    assert np.array_equal(g.ellipse_mask((5, 7), (2, 3), (3, 1)),
                          g.ellipse_mask((5, 7), (2, 3), (1, 3), np.pi / 2))


@settings(deadline=None)
@given(st.lists(st.floats(-10, 10), min_size=1, max_size=20))
def test_circular_mean_equals_scipy_circmean(angles):
    from scipy.stats import circmean
    a = np.array(angles)
    if np.hypot(np.sin(a).mean(), np.cos(a).mean()) < 1e-6:
        return                                    # no mean direction
    m = g.circular_mean(a)
    assert np.isclose(np.cos(m - circmean(a, high=np.pi, low=-np.pi)), 1.0)
    both = g.circular_mean(np.stack([a, a + 1]), axis=1)          # one mean per row
    assert np.allclose(np.cos(both - [m, m + 1]), 1.0) and np.all(np.abs(both) <= np.pi)

"""Searching near an approximate location (§4.2) against analytic boundaries and scipy."""
import numpy as np
import pytest
from scipy import ndimage as ndi
from skimage.measure import CircleModel

import cvlib
from cvlib import boundary_search as bs
from cvlib.data.shapes import blurred_disk


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_adjust_prior_recovers_the_true_circle(seed):
    img = blurred_disk((128, 128), (64, 64), 30, sigma=1.5, noise=0.05, seed=seed)
    t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    prior = np.column_stack([66 + 26 * np.sin(t), 62 + 26 * np.cos(t)])
    out = bs.adjust_prior(img, prior, fit="circle", closed=True, halfwidth=8)
    r0, c0, R = out["params"]
    assert np.hypot(r0 - 64, c0 - 64) <= 0.5 and abs(R - 30) <= 0.5
    model = CircleModel.from_estimate(out["found"])
    assert np.allclose(model.center, (r0, c0), atol=0.1) and abs(model.radius - R) < 0.1
    # too short a search misses the edge where the prior is up to 6.8 px off
    on_edge = lambda pts: np.abs(np.hypot(pts[:, 0] - 64, pts[:, 1] - 64) - 30) <= 1.5
    short = bs.adjust_prior(img, prior, fit="circle", closed=True, halfwidth=4)
    assert on_edge(out["found"]).all() and not on_edge(short["found"]).all()


def test_adjust_prior_polarity_and_open_polynomial_fit():
    img = np.zeros((60, 80))
    img[30:, :] = 1.0                          # bright below a horizontal edge at row 29.5
    img = ndi.gaussian_filter(img, 1.0)
    prior = np.column_stack([np.full(30, 27.0), np.linspace(10, 70, 30)])   # travels east
    s, phi = cvlib.edges.gradient(img)
    right = bs.adjust_prior(grad=(s, phi), prior=prior, polarity="right", fit="poly", degree=1)
    assert right["ok"].all()
    assert np.allclose(right["curve"][:, 0], 29.5, atol=0.6)
    left = bs.adjust_prior(grad=(s, phi), prior=prior, polarity="left", fit="poly")
    assert not left["ok"].any() and left["curve"] is None


def test_adjust_prior_spline_on_closed_prior():
    img = blurred_disk((100, 100), (50, 50), 25, sigma=1.0)
    t = np.linspace(0, 2 * np.pi, 80, endpoint=False)
    prior = np.column_stack([50 + 22 * np.sin(t), 50 + 22 * np.cos(t)])
    # the prior runs visually clockwise (east, then south): the bright inside is on its right
    out = bs.adjust_prior(img, prior, fit="spline", closed=True, halfwidth=6, polarity="right")
    assert bs.adjust_prior(img, prior, fit=None, closed=True, polarity="left")["ok"].sum() == 0
    r = np.hypot(out["curve"][:, 0] - 50, out["curve"][:, 1] - 50)
    assert np.abs(r - 25).max() < 1.0


def test_resample_and_fit_circle():
    pts, tan = bs.resample_curve([[0, 0], [0, 3], [4, 3]], 1.0)
    assert len(pts) == 8 and np.allclose(np.hypot(*np.diff(pts, axis=0).T), 1.0)
    rng = np.random.default_rng(0)
    t = rng.uniform(0, 2 * np.pi, 50)
    pts = np.column_stack([10 + 7 * np.sin(t), -3 + 7 * np.cos(t)])
    assert np.allclose(bs.fit_circle(pts), (10, -3, 7))


def test_template_counts_equal_binary_correlation_when_orientation_is_ignored():
    rng = np.random.default_rng(0)
    s = rng.random((40, 50))
    phi = rng.uniform(-np.pi, np.pi, (40, 50))
    T = np.zeros((7, 9), dtype=int)                   # odd-sized bead mask, centre (3, 4)
    T[[0, 2, 3, 6, 5], [1, 4, 8, 0, 6]] = 1
    offsets = np.argwhere(T) - [3, 4]
    C = bs.edge_template_counts(s, phi, offsets, np.zeros(len(offsets)), mag_thresh=0.6,
                                angle_tol=np.pi)
    ref = ndi.correlate((s > 0.6).astype(int), T, mode="constant")
    assert np.array_equal(C, ref)


def test_template_finds_a_shifted_outline_with_full_count():
    shape = np.zeros((21, 21), dtype=bool)
    shape[4:17, 4:9] = True
    shape[12:17, 4:17] = True                          # an L
    offsets, orient = bs.edge_template_from_mask(shape, spacing=2)
    img = np.zeros((80, 90))
    img[30:51, 40:61] = shape                          # template centre (10, 10) -> (40, 50)
    img = img + 0.05 * np.random.default_rng(1).standard_normal(img.shape)
    s, phi = cvlib.edges.gradient(img)
    C = bs.edge_template_counts(s, phi, offsets, orient, mag_thresh=0.3 * s.max())
    assert np.unravel_index(np.argmax(C), C.shape) == (40, 50)
    assert C.max() == len(offsets)
    assert bs.edge_template_search(s, phi, offsets, orient, mag_thresh=0.3 * s.max(),
                                   count_thresh=len(offsets)) == (40, 50)
    hits = bs.edge_template_search(s, phi, offsets, orient, mag_thresh=0.3 * s.max(), scan="all")
    assert tuple(hits[0]) == (40, 50, len(offsets))
    assert np.all(np.diff(hits[:, 2]) <= 0)


def test_template_polarity_distinguishes_contrast():
    shape = np.zeros((11, 11), dtype=bool)
    shape[3:8, 3:8] = True
    offsets, orient = bs.edge_template_from_mask(shape)
    img = np.ones((40, 40))
    img[15:20, 15:20] = 0.0                            # a dark square on bright
    s, phi = cvlib.edges.gradient(img)
    kw = dict(mag_thresh=0.3 * s.max())
    either = bs.edge_template_counts(s, phi, offsets, orient, **kw)
    same = bs.edge_template_counts(s, phi, offsets, orient, polarity=True, **kw)
    assert either.max() == len(offsets) and same.max() < len(offsets) // 2


def test_divide_and_conquer_stays_on_the_arc():
    img = blurred_disk((120, 120), (60, 60), 40, sigma=1.0)
    s, _ = cvlib.edges.gradient(img)
    A, B = (60, 100), (20, 60)                         # polar angles 0 and -90 degrees
    for depth in range(1, 6):
        pts = bs.divide_and_conquer(s, A, B, max_depth=depth, min_len=2)
        r = np.hypot(pts[:, 0] - 60, pts[:, 1] - 60)
        assert np.abs(r - 40).max() <= 1.0
        assert len(pts) <= 2 ** depth + 1
        assert np.allclose(pts[0], A) and np.allclose(pts[-1], B)
    pts, steps = bs.divide_and_conquer(s, A, B, max_depth=2, return_steps=True)
    assert [st["depth"] for st in steps] == [0, 1, 1] and all(st["C"] is not None for st in steps)


def test_divide_and_conquer_stops_on_weak_or_short_chords():
    s = np.zeros((50, 50))
    pts = bs.divide_and_conquer(s, (10, 10), (10, 40), mag_thresh=0.1)
    assert len(pts) == 2
    pts = bs.divide_and_conquer(np.ones((50, 50)), (10, 10), (10, 13), min_len=4)
    assert len(pts) == 2


@pytest.mark.parametrize("call, exc, match", [
    (lambda: bs.resample_curve([[0, 0]], 1.0), ValueError, "at least 2"),
    (lambda: bs.resample_curve([[0, 0], [0, 0]], 1.0), ValueError, "zero length"),
    (lambda: bs.resample_curve([[0, 0], [0, 1]], 0), ValueError, "`spacing`"),
    (lambda: bs.sample_gradient(np.ones((3, 3)), np.ones((3, 4)), [[0, 0]]), ValueError,
     "same shape"),
    (lambda: bs.fit_circle([[0, 0], [1, 1]]), ValueError, "at least 3"),
    (lambda: bs.adjust_prior(np.ones((9, 9))), TypeError, "`prior` is required"),
    (lambda: bs.adjust_prior(prior=[[0, 0], [0, 5]]), ValueError, "`f` or its gradient"),
    (lambda: bs.adjust_prior(np.ones((9, 9)), [[0, 0], [0, 5]], fit="cubic"), ValueError, "`fit`"),
    (lambda: bs.adjust_prior(np.ones((9, 9)), [[0, 0], [0, 5]], polarity="up"), ValueError,
     "`polarity`"),
    (lambda: bs.adjust_prior(grad=np.ones((9, 9)), prior=[[0, 0], [0, 5]]), TypeError, "`grad`"),
    (lambda: bs.edge_template_counts(np.ones((4, 4)), np.ones((4, 4)), [[0, 0, 0]], [0]),
     ValueError, "`offsets`"),
    (lambda: bs.edge_template_counts(np.ones((4, 4)), np.ones((4, 4)), [[0.5, 0]], [0]),
     TypeError, "`offsets`"),
    (lambda: bs.edge_template_counts(np.ones((4, 4)), np.ones((4, 4)), [[0, 0]], [0, 1]),
     ValueError, "`orient`"),
    (lambda: bs.edge_template_search(np.ones((4, 4)), np.ones((4, 4)), [[0, 0]], [0], scan="x"),
     ValueError, "`scan`"),
    (lambda: bs.edge_template_from_mask(np.ones((4, 4), bool), spacing=0), ValueError, "`spacing`"),
    (lambda: bs.divide_and_conquer(np.ones((4, 4)), (0, 0), (3,)), TypeError, "`B`"),
    (lambda: bs.divide_and_conquer(np.ones((4, 4)), (0, 0), (3, 3), max_depth=-1), ValueError,
     "`max_depth`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_curve_support_counts_missing_and_extra_edges():
    m = np.zeros((20, 20), dtype=bool)
    m[10, 2:12] = True                      # half of a true row-10 boundary ...
    m[3, 15] = True                         # ... and one spurious element
    found, on = bs.curve_support(m, [np.array([[10, c] for c in range(2, 18)])], tol=1.0)
    assert np.isclose(found, 11 / 16) and np.isclose(on, 10 / 11)
    with pytest.raises(ValueError, match="`tol`"):
        bs.curve_support(m, [[[0, 0]]], tol=0)

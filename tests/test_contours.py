"""Contour following (§4.6) against skimage/scipy boundaries and analytic shapes."""
import numpy as np
import pytest
from scipy import ndimage as ndi
from scipy.spatial.distance import directed_hausdorff
from skimage.measure import find_contours, marching_cubes
from skimage.segmentation import find_boundaries

import cvlib
from cvlib import contours
from cvlib.data.shapes import SMALL_BLOB, blurred_disk

CROSS = ndi.generate_binary_structure(2, 1)
SQUARE = np.ones((3, 3), dtype=bool)


def random_blob(rng, size=20, n=60, connectivity=4):
    """A random connected blob grown from the centre, holes filled."""
    steps = contours.HEADINGS if connectivity == 4 else contours.MOORE_CW
    m = np.zeros((size, size), dtype=bool)
    m[size // 2, size // 2] = True
    for _ in range(n):
        p = np.argwhere(m)[rng.integers(m.sum())]
        q = np.clip(p + steps[rng.integers(len(steps))], 1, size - 2)
        m[tuple(q)] = True
    # no holes: every background pixel 4-connected to the border (a pocket joined to the
    # outside only diagonally is filled too; neither tracer enters one from the outside)
    return ndi.binary_fill_holes(m, structure=CROSS)


def _has_background(mask, structure):
    return mask & ndi.binary_dilation(~mask, structure=structure, border_value=1)


@pytest.fixture(scope="module")
def blobs4():
    rng = np.random.default_rng(0)
    return [random_blob(rng, connectivity=4) for _ in range(300)]


@pytest.fixture(scope="module")
def blobs8():
    rng = np.random.default_rng(1)
    return [random_blob(rng, connectivity=8) for _ in range(300)]


def test_turtle_visits_exactly_the_boundary_band(blobs4):
    for m in blobs4:
        visited = set(map(tuple, contours.turtle_trace(m).tolist()))
        any_bg = set(map(tuple, np.argwhere(_has_background(m, SQUARE)).tolist()))
        four_bg = set(map(tuple, np.argwhere(_has_background(m, CROSS)).tolist()))
        assert four_bg <= visited <= any_bg


def test_turtle_on_a_rectangle_visits_the_inner_boundary():
    m = np.zeros((12, 15), dtype=bool)
    m[3:9, 2:12] = True
    inner = find_boundaries(m, mode="inner", connectivity=1) & m
    visited = contours.turtle_trace(m)
    assert set(map(tuple, visited.tolist())) == set(map(tuple, np.argwhere(inner).tolist()))


def test_the_books_stopping_rule_stops_early_on_many_blobs(blobs4):
    differ = sum(not np.array_equal(contours.turtle_trace(m), contours.turtle_trace(m, stop="start"))
                 for m in blobs4)
    assert differ > 50
    short = [len(contours.turtle_trace(m, stop="start")) <= len(contours.turtle_trace(m))
             for m in blobs4]
    assert all(short)


def test_turtle_misses_a_diagonally_joined_part():
    m = np.zeros((8, 8), dtype=bool)
    m[1:4, 1:4] = True
    m[4:7, 4:7] = True                       # joined to the first square only at a corner
    visited = set(map(tuple, contours.turtle_trace(m).tolist()))
    assert not any(r >= 4 and c >= 4 for r, c in visited)
    assert set(map(tuple, contours.moore_trace(m).tolist())) == \
        set(map(tuple, np.argwhere(_has_background(m, CROSS)).tolist()))


def test_turtle_steps_alternate_turns():
    visited, steps = contours.turtle_trace(SMALL_BLOB, return_steps=True)
    assert steps.shape[1] == 3
    on_region = SMALL_BLOB[steps[:, 0], steps[:, 1]]
    turn = (steps[1:, 2] - steps[:-1, 2]) % 4
    assert np.all(turn[on_region[:-1]] == 1) and np.all(turn[~on_region[:-1]] == 3)


def test_moore_trace_is_the_closed_four_boundary(blobs8):
    for m in blobs8:
        t = contours.moore_trace(m)
        assert set(map(tuple, t.tolist())) == set(map(tuple, np.argwhere(
            _has_background(m, CROSS)).tolist()))
        closed = np.vstack([t, t[:1]])
        assert np.all(np.abs(np.diff(closed, axis=0)).max(axis=1) == 1) or len(t) == 1


def test_moore_trace_lies_on_find_contours(blobs8):
    for m in blobs8[:100]:
        t = contours.moore_trace(m).astype(float)
        c = np.vstack(find_contours(np.pad(m, 1).astype(float), 0.5)) - 1
        assert directed_hausdorff(t, c)[0] <= 0.75


def test_moore_orders_trace_the_same_pixels_in_opposite_senses():
    cw = contours.moore_trace(SMALL_BLOB)
    ccw = contours.moore_trace(SMALL_BLOB, order="ccw")
    assert set(map(tuple, cw.tolist())) == set(map(tuple, ccw.tolist()))
    # shoelace area in (x = col, y = -row): positive for a visually counter-clockwise loop
    area = lambda t: 0.5 * np.sum(t[:, 1] * np.roll(-t[:, 0], -1) - np.roll(t[:, 1], -1) * -t[:, 0])
    assert area(cw) < 0 < area(ccw)


def test_chain_code_round_trip():
    t = contours.moore_trace(SMALL_BLOB)
    codes = contours.chain_code(t)
    steps = {0: (0, 1), 1: (-1, 1), 2: (-1, 0), 3: (-1, -1), 4: (0, -1), 5: (1, -1), 6: (1, 0),
             7: (1, 1)}
    rebuilt = t[0] + np.cumsum([steps[k] for k in codes], axis=0)
    assert np.array_equal(rebuilt[:-1], t[1:]) and np.array_equal(rebuilt[-1], t[0])


def test_grey_level_follower_closes_around_a_disk():
    img = blurred_disk((96, 96), (48, 48), 25, sigma=1.5, noise=0.02, seed=0)
    s, phi = cvlib.edges.gradient(img)
    start = (48, 48 + 25)
    path = contours.follow_gray(img, start, s_thresh=0.7 * s.max(), level=0.5)
    r = np.hypot(path[:, 0] - 48, path[:, 1] - 48)
    assert np.abs(r - 25).max() <= 1.5
    steps = np.hypot(*np.diff(path, axis=0).T).sum()
    assert abs(steps - 2 * np.pi * 25) <= 0.15 * 2 * np.pi * 25
    assert max(abs(path[-1] - path[0])) <= 1
    ref = max(find_contours(img, 0.5), key=len)
    assert directed_hausdorff(path.astype(float), ref)[0] <= 2


def test_grey_follower_uses_the_retry_across_a_weak_stretch():
    img = blurred_disk((96, 96), (48, 48), 25, sigma=1.5, noise=0.0)
    s, phi = cvlib.edges.gradient(img)
    path, tries = contours.follow_gray(img, (48, 73), s_thresh=0.6 * s.max(), level=0.5,
                                       return_tries=True)
    assert tries.sum() > 0 and set(np.unique(tries)) <= {0, 1}


def test_surface_following_on_a_ball():
    zz, yy, xx = np.mgrid[:40, :40, :40]
    r = np.sqrt((zz - 20.0) ** 2 + (yy - 20.0) ** 2 + (xx - 20.0) ** 2)
    vol = ndi.gaussian_filter((r <= 10).astype(float), 1.0)
    g = np.stack([ndi.sobel(vol, axis=k) for k in range(3)])
    s = np.linalg.norm(g, axis=0)
    pts = contours.follow_surface_3d(vol, (20, 20, 30), s_thresh=0.7 * s.max())
    rp = np.sqrt(((pts - 20.0) ** 2).sum(axis=1))
    assert np.abs(rp - 10).max() <= 1.5
    shell = np.argwhere(np.abs(r - 10) <= 0.5)
    got = set(map(tuple, pts.tolist()))
    assert np.mean([tuple(p) in got for p in shell]) >= 0.9
    assert np.allclose(pts.mean(axis=0), 20, atol=0.5)
    verts, *_ = marching_cubes(vol, 0.5)
    assert directed_hausdorff(pts.astype(float), verts)[0] <= 1.5


@pytest.mark.parametrize("call, exc, match", [
    (lambda: contours.turtle_trace(np.zeros((3, 3), bool)), ValueError, "no region pixels"),
    (lambda: contours.turtle_trace(np.ones(3, bool)), ValueError, "`mask` must be 2-D"),
    (lambda: contours.turtle_trace(np.ones((3, 3), bool), stop="x"), ValueError, "`stop`"),
    (lambda: contours.moore_trace(np.ones((3, 3), bool), order="up"), ValueError, "`order`"),
    (lambda: contours.moore_trace(np.ones((3, 3), bool), start=(1, 1)), ValueError, "`start`"),
    (lambda: contours.moore_trace(np.ones((3, 3), dtype=float) * 0.5), TypeError, "`mask`"),
    (lambda: contours.chain_code([[0, 0], [0, 2]]), ValueError, "8-adjacent"),
    (lambda: contours.nearest_neighbour_step("a"), TypeError, "`angle`"),
    (lambda: contours.follow_gray(np.ones((5, 5)), (9, 9), s_thresh=0, level=0), ValueError,
     "`start`"),
    (lambda: contours.follow_gray(np.ones((5, 5)), (1, 1), s_thresh=0, level=0, polarity="x"),
     ValueError, "`polarity`"),
    (lambda: contours.follow_surface_3d(np.ones((5, 5)), (1, 1, 1), s_thresh=0), ValueError,
     "`vol` must be 3-D"),
    (lambda: contours.follow_surface_3d(np.ones((5, 5, 5)), (1, 1, 1), s_thresh=1), ValueError,
     "not above `s_thresh`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

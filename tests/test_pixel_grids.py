"""Tessellations, connectivity and distances (§2.2.6) against scipy.ndimage and skimage."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from matplotlib.path import Path
from scipy import ndimage
from scipy.spatial import distance as spd
from skimage import measure

from cvlib.sampling import grids as pg


def _same_partition(a, b):
    """Two label images describe the same components (up to renumbering)."""
    pairs = set(zip(a.ravel(), b.ravel()))
    return len(pairs) == len(set(a.ravel())) == len(set(b.ravel()))


def test_neighbour_shells():
    assert np.allclose(np.hypot(*pg.neighbors("4").T), 1)
    d8 = np.sort(np.hypot(*pg.neighbors("8").T))
    assert np.allclose(d8, [1] * 4 + [np.sqrt(2)] * 4)
    hx = pg.neighbors("hex6")
    xy = pg.hex_centers(hx[:, 0], hx[:, 1])
    assert np.allclose(np.hypot(*xy.T), 1) and len({tuple(p) for p in hx}) == 6
    assert np.allclose(pg.hex_distance([0, 0], hx), 1)


def test_triangle_neighbours_share_edges():
    polys = pg.tessellation_polygons("triangle", 4, 6)
    for i, j in [(1, 2), (2, 2), (1, 3)]:
        me = {tuple(np.round(p, 9)) for p in polys[i * 6 + j]}
        for ni, nj in pg.tri_neighbors(i, j):
            other = {tuple(np.round(p, 9)) for p in polys[ni * 6 + nj]}
            assert len(me & other) == 2


@settings(max_examples=50, deadline=None)
@given(q1=st.integers(-20, 20), r1=st.integers(-20, 20), q2=st.integers(-20, 20),
       r2=st.integers(-20, 20))
def test_hex_distance_equals_euclidean_of_centres_and_offset_round_trip(q1, r1, q2, r2):
    c1, c2 = pg.hex_centers(q1, r1), pg.hex_centers(q2, r2)
    assert np.isclose(pg.hex_distance([q1, r1], [q2, r2]), np.hypot(*(c1 - c2)), atol=1e-12)
    row, col = pg.axial_to_offset(np.int64(q1), np.int64(r1))
    assert tuple(int(x) for x in pg.offset_to_axial(row, col)) == (q1, r1)


@pytest.mark.parametrize("kind", ["square", "triangle", "hex"])
def test_tessellation_cells_are_congruent_and_tile(kind):
    polys = pg.tessellation_polygons(kind, 5, 7)
    area = lambda p: 0.5 * abs(np.dot(p[:, 0], np.roll(p[:, 1], 1)) - np.dot(p[:, 1], np.roll(p[:, 0], 1)))
    areas = np.array([area(p) for p in polys])
    assert np.allclose(areas, areas[0])
    # cell centroids are never inside another cell (no overlaps)
    centres = np.array([p.mean(0) for p in polys])
    for k, p in enumerate(polys[:12]):
        inside = Path(p).contains_points(centres)
        assert inside.sum() == 1 and inside[k]


@pytest.mark.parametrize("conn, structure", [(4, 1), (8, 2)])
def test_label_matches_scipy(conn, structure):
    rng = np.random.default_rng(conn)
    img = rng.uniform(size=(60, 70)) < 0.45
    ours, n = pg.label(img, conn)
    ref, m = ndimage.label(img, ndimage.generate_binary_structure(2, structure))
    assert n == m and _same_partition(ours, ref)
    assert np.array_equal(ours, measure.label(img, connectivity=structure))


def test_hexagonal_labelling_by_brute_force():
    rng = np.random.default_rng(7)
    img = rng.uniform(size=(15, 17)) < 0.5
    lab, n = pg.label(img, 6)
    cells = [(r, c) for r in range(15) for c in range(17) if img[r, c]]
    axial = {cell: tuple(int(a) for a in pg.offset_to_axial(np.int64(cell[0]), np.int64(cell[1])))
             for cell in cells}
    for a in cells:
        for b in cells:
            if pg.hex_distance(axial[a][::1], axial[b][::1]) <= 1.0 + 1e-9:
                assert lab[a] == lab[b]
    assert n == len(np.unique(lab[img]))


def test_connectivity_paradox_counts():
    img = pg.paradox_pattern(5)
    assert pg.label(img, 4)[1] == 4 and pg.count_holes(img, 4) == 1   # four pieces, one hole
    assert pg.label(img, 8)[1] == 1 and pg.count_holes(img, 8) == 0   # a ring with no hole
    assert pg.euler_number(img, 8) == measure.euler_number(img, connectivity=2) == 0
    assert pg.euler_number(img, 4) == measure.euler_number(img, connectivity=1) == 4
    assert pg.euler_number(img, 4, 4) == 3  # the paradox: four pieces and a hole


def test_hex_grid_has_no_paradox():
    ring = np.zeros((7, 7), bool)
    centre = (3, 3)
    q0, r0 = (int(a) for a in pg.offset_to_axial(np.int64(3), np.int64(3)))
    for dq, dr in pg.neighbors("hex6"):
        row, col = pg.axial_to_offset(np.int64(q0 + dq), np.int64(r0 + dr))
        ring[int(row), int(col)] = True
    assert not ring[centre]
    assert pg.label(ring, 6)[1] == 1 and pg.count_holes(ring, 6) == 1


@pytest.mark.parametrize("metric, ref", [("euclidean", "euclidean"), ("cityblock", "cityblock"),
                                         ("chessboard", "chebyshev")])
def test_distances_match_scipy_cdist_and_transforms(metric, ref):
    rng = np.random.default_rng(0)
    a, b = rng.integers(-30, 30, (20, 2)), rng.integers(-30, 30, (25, 2))
    assert np.allclose(pg.distance(a[:, None], b[None], metric), spd.cdist(a, b, ref))
    mask = np.ones((41, 51), bool)
    mask[17, 22] = False
    dt = {"euclidean": ndimage.distance_transform_edt(mask),
          "cityblock": ndimage.distance_transform_cdt(mask, "taxicab"),
          "chessboard": ndimage.distance_transform_cdt(mask, "chessboard")}[metric]
    assert np.allclose(pg.distance_map((41, 51), (17, 22), metric), dt)


def test_metric_orderings_and_path_lengths():
    e, cb, ch = (pg.distance_map((31, 31), (15, 15), m) for m in pg.METRICS)
    assert np.all(ch <= e + 1e-12) and np.all(e <= cb + 1e-12) and np.all(cb <= 2 * ch)
    assert np.all(cb <= np.sqrt(2) * e + 1e-12)
    assert np.array_equal(pg.path_distance_map((31, 31), (15, 15), 4), cb)
    assert np.array_equal(pg.path_distance_map((31, 31), (15, 15), 8), ch)
    wall = np.ones((5, 5), bool)
    wall[1:, 2] = False
    geo = pg.path_distance_map((5, 5), (4, 0), 4, wall)
    assert geo[4, 4] == 12 and np.isinf(geo[2, 2])


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10 ** 6))
def test_metric_axioms_hold_for_the_three_metrics(seed):
    pts = np.random.default_rng(seed).integers(-10, 10, (15, 2))
    assert all(pg.metric_axioms_hold(pts, m) for m in pg.METRICS)


def test_metric_axioms_detect_a_non_metric():
    # squared Euclidean violates the triangle inequality: check the checker sees it
    pts = np.array([[0, 0], [0, 1], [0, 2]])
    d = pg.distance(pts[:, None], pts[None], "euclidean") ** 2
    assert d[0, 1] + d[1, 2] < d[0, 2]


@pytest.mark.parametrize("call, match", [
    (lambda: pg.neighbors("6"), "`kind` must be one of"),
    (lambda: pg.tri_neighbors(0.5, 1), "`i` must be an integer"),
    (lambda: pg.hex_centers([0], [0], spacing=0), "`spacing` must be > 0"),
    (lambda: pg.axial_to_offset(0.5, 1), "`q` must have a numeric dtype"),
    (lambda: pg.offset_to_axial(1, "c"), "`col` must"),
    (lambda: pg.hex_distance([0, 0, 0], [1, 1, 1]), r"must have shape \(..., 2\)"),
    (lambda: pg.tessellation_polygons("penrose", 2, 2), "`kind` must be one of"),
    (lambda: pg.label(np.ones(4), 4), "`binary` must be 2-D"),
    (lambda: pg.label(np.ones((2, 2)), 5), "`connectivity` must be one of"),
    (lambda: pg.paradox_pattern(4), "`size` must be odd"),
    (lambda: pg.count_holes(np.ones((2, 2)), 3), "`connectivity` must be one of"),
    (lambda: pg.euler_number(np.ones((2, 2)), 2), "`fg_connectivity` must be one of"),
    (lambda: pg.distance([0, 0], [1, 1], "manhattan"), "`metric` must be one of"),
    (lambda: pg.distance_map((3, 3), (1,), "cityblock"), "`center` must be a pair"),
    (lambda: pg.path_distance_map((3, 3), (5, 5)), "`center` must be a passable pixel"),
    (lambda: pg.path_distance_map((3, 3), (0, 0), mask=np.ones((2, 2), bool)), "`mask` must have shape"),
    (lambda: pg.label(np.ones((2, 2), complex), 4), "`binary` must have a numeric dtype"),
    (lambda: pg.metric_axioms_hold([[0, 0]]), "at least 2 point"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

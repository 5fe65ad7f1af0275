"""Inputs nobody tried: each defect kind found by the independent check, against a reference.

Each test here failed before its fix (least total cost among best-bottleneck paths, connected
regions under an irregular mask, OpenCV's equalisation of one grey level, variance on a large
offset, the angle range (-pi, pi], Otsu on a single-valued image).
"""
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
from scipy import ndimage as ndi
from skimage.filters import threshold_otsu

from cvlib import color, geometry
from cvlib.boundary_search import sample_gradient
from cvlib.edges import difference_gradient, magnitude_direction
from cvlib.filtering import equalize
from cvlib.graph_search import least_max_cost_path
from cvlib.matching import local_mean_std
from cvlib.regions import split_and_merge, state_space_merge
from cvlib.threshold import otsu

sys.path.insert(0, str(Path(__file__).resolve().parent / "properties"))
from _strategies import networkx_least_max  # noqa: E402


def test_least_max_cost_breaks_bottleneck_ties_by_least_total_cost():
    # Every path pays a 5 (row 1 and the goal's neighbours); the old labels, comparing the
    # running maximum first, kept the prefix 1-4-4-3 (max 4) over a cheaper one through a 5
    # and returned a total of 21 instead of 15.
    cost = np.array([[1, 4, 4, 3],
                     [5, 5, 5, 4],
                     [1, 2, 4, 3],
                     [2, 5, 4, 5]], float)
    path, worst, total = least_max_cost_path(cost, (0, 0), (3, 3))
    assert (worst, total) == networkx_least_max(cost, (0, 0), (3, 3)) == (5.0, 15.0)
    assert cost[tuple(path.T)].max() == worst and cost[tuple(path.T)].sum() == total


@pytest.mark.parametrize("seed", range(40))
def test_least_max_cost_against_networkx_on_small_grids(seed):
    rng = np.random.default_rng(seed)
    cost = rng.integers(1, 6, size=tuple(rng.integers(2, 6, size=2))).astype(float)
    start = (0, 0)
    goal = (cost.shape[0] - 1, cost.shape[1] - 1)
    path, worst, total = least_max_cost_path(cost, start, goal)
    assert (worst, total) == networkx_least_max(cost, start, goal)
    steps = np.abs(np.diff(path, axis=0))
    assert tuple(path[0]) == start and tuple(path[-1]) == goal and steps.max() <= 1
    assert steps.sum(axis=1).min() >= 1                        # every step moves
    assert cost[tuple(path.T)].max() == worst and cost[tuple(path.T)].sum() == total


def test_split_and_merge_regions_are_connected_under_a_mask_that_cuts_a_block():
    f = np.zeros((4, 4))
    mask = np.ones((4, 4), bool)
    mask[:, 1] = False                       # a homogeneous 4 x 4 block cut in two
    labels = split_and_merge(f, T=0.5, mask=mask)
    ref, n = ndi.label(mask)
    assert labels.max() == n == 2
    assert np.array_equal(labels, ref)


@pytest.mark.parametrize("seed", range(15))
def test_split_and_merge_regions_are_connected_under_random_masks(seed):
    rng = np.random.default_rng(seed)
    shape = tuple(rng.integers(3, 12, size=2))
    f = rng.integers(0, 3, size=shape).astype(float)
    mask = rng.random(shape) < 0.7
    if not mask.any():
        mask[0, 0] = True
    labels = split_and_merge(f, T=1, start_level=4, mask=mask)
    assert np.array_equal(labels > 0, mask)
    for k in range(1, labels.max() + 1):
        assert ndi.label(labels == k)[1] == 1, f"region {k} is not 4-connected"


@pytest.mark.parametrize("shape, value", [((1, 1), 0), ((1, 1), 200), ((3, 5), 7), ((4, 1), 255)])
def test_equalize_opencv_keeps_an_image_of_one_grey_level(shape, value):
    f = np.full(shape, value, np.uint8)
    assert np.array_equal(equalize(f, method="opencv"), cv2.equalizeHist(f))


def test_equalize_opencv_agrees_with_cv2_on_ordinary_images():
    rng = np.random.default_rng(1)
    for shape in [(1, 2), (3, 7), (16, 9)]:
        f = rng.integers(0, 256, size=shape).astype(np.uint8)
        assert np.array_equal(equalize(f, method="opencv"), cv2.equalizeHist(f))


@pytest.mark.parametrize("offset", [0.0, 1e6, 1e8])
def test_local_mean_std_on_a_large_offset(offset):
    rng = np.random.default_rng(2)
    f = offset + rng.normal(0, 1, (9, 11))
    mean, std = local_mean_std(f, 3)
    ref_mean = ndi.generic_filter(f, np.mean, size=3, mode="reflect")
    ref_std = ndi.generic_filter(f - offset, np.std, size=3, mode="reflect")
    assert np.abs(std - ref_std).max() < 1e-6
    assert np.abs(mean - ref_mean).max() <= 1e-9 * max(offset, 1)


def test_state_space_merge_objective_on_a_large_offset():
    # the default objective's squared deviations survive an offset of 1e8
    base = np.array([[0., 0.5, 5., 5.5, 5.]])
    ref = 0.125 + 0.5 ** 2 / 1.5 + 2.0                       # squared deviations + 2 regions
    for offset in (0.0, 1e8, 1e9):
        labels, value, _ = state_space_merge(base + offset, [[1, 2, 3, 4, 5]])
        assert labels.tolist() == [[1, 1, 2, 2, 2]] and abs(value - ref) < 1e-9


def test_saturation_distance_on_a_large_offset():
    rgb = np.array([1e8 + 1, 1e8, 1e8])
    ref = np.linalg.norm(rgb - rgb.mean())              # distance from the grey axis
    assert abs(float(color.saturation_distance(rgb)) - ref) < 1e-6


def test_directions_are_never_minus_pi():
    gx = np.array([-1.0, -1.0, -2.0, 1.0, 0.0])
    gy = np.array([-0.0, 0.0, -1e-300, -0.0, -0.0])
    for y_up in (False, True):
        _, phi = magnitude_direction(gx, gy, y_up=y_up)
        assert np.all(phi > -np.pi) and np.all(phi <= np.pi)
        assert phi[0] == phi[1] == np.pi
    f = np.array([[1.0, 0.0], [1.0, 0.0]])                      # D1 = -1, D2 = 0
    assert difference_gradient(-0.0 * f + f, 1)[1][0, 0] == np.pi
    assert float(geometry.circular_mean([-np.pi])) == np.pi
    s, phi = np.ones((3, 3)), np.full((3, 3), -np.pi)
    assert sample_gradient(s, phi, [[1, 1]])[1][0] == np.pi


@pytest.mark.parametrize("image", [
    np.full((3, 4), 7, np.uint8), np.full((1, 1), 0, np.uint8), np.full((2, 2), -3, np.int64),
    np.full((5,), 1000, np.int32), np.full((3, 3), 2.5), np.full((2, 3), 0.25, np.float32),
    np.ones((2, 2), bool), np.zeros((3, 1), bool),
])
def test_otsu_on_a_single_valued_image_returns_scikit_image_value(image):
    assert otsu(image) == float(threshold_otsu(image))


def test_otsu_agrees_with_scikit_image_on_two_valued_and_random_images():
    rng = np.random.default_rng(3)
    for image in [np.array([[0, 5]], np.uint8), rng.integers(0, 9, (7, 5)), rng.random((6, 9))]:
        assert otsu(image) == pytest.approx(float(threshold_otsu(image)))
    # bool: bins 0 and 1 here, 256 bins over [0, 1] there (T = 1/512): the same object f > T
    image = rng.random((5, 5)) > 0.5
    with pytest.warns(RuntimeWarning, match="bool"):
        ref = threshold_otsu(image)
    assert otsu(image) == 0.0 and np.array_equal(image > otsu(image), image > ref)

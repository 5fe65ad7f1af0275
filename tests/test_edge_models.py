"""The ideal step model and Eq. 3.25 (§3.3.1), model-directed detection (§3.3.2)."""
import numpy as np
import pytest

from cvlib.edges import models as em
from cvlib import edges
from cvlib.data.edge_scenes import faint_edge
from cvlib.data.step_edges import step_edge


def sobel_angle(f):
    gx, gy = edges.sobel(f)
    return np.arctan2(gy[1, 1], gx[1, 1])


def test_exact_step_coverage_matches_fine_supersampling():
    for phi in np.deg2rad([0, 13, 30, 45, 77, 200]):
        for offset in (0.0, 0.3, -0.8):
            exact = step_edge((5, 5), phi, offset)
            fine = step_edge((5, 5), phi, offset, supersample=200)
            assert np.max(np.abs(exact - fine)) < 0.011


def test_eq_3_25_is_exact_for_exact_coverage():
    for d in np.linspace(0.1, 44.9, 60):
        phi = np.deg2rad(d)
        assert abs(sobel_angle(step_edge((3, 3), phi)) - em.sobel_orientation_abdou(phi)) < 1e-9


def test_eq_3_25_within_tolerance_for_supersampled_steps_and_phi_prime_differs_from_phi():
    errs = []
    for d in np.linspace(0.5, 44.5, 45):
        phi = np.deg2rad(d)
        measured = sobel_angle(step_edge((3, 3), phi, supersample=64))
        errs.append(np.rad2deg(measured - em.sobel_orientation_abdou(phi)))
    assert np.max(np.abs(errs)) < 0.25
    phi = np.deg2rad(35.42)
    assert np.isclose(np.rad2deg(em.sobel_orientation_abdou(phi) - phi), -1.4234, atol=1e-3)


def test_eq_3_25_values_and_symmetries():
    deg = lambda d: np.rad2deg(em.sobel_orientation_abdou(np.deg2rad(d)))
    for d, expected in [(20, 19.95), (25, 24.45), (30, 28.87), (35, 33.58), (40, 38.86)]:
        assert abs(deg(d) - expected) < 0.01
    assert np.isclose(deg(45), 45) and np.isclose(deg(np.rad2deg(np.arctan(1 / 3))),
                                                  np.rad2deg(np.arctan(1 / 3)))
    for d in (120, -30, 200, 300, 170):        # every octant, against Sobel itself
        phi = np.deg2rad(d)
        got = em.sobel_orientation_abdou(phi)
        assert np.isclose(np.cos(got - sobel_angle(step_edge((3, 3), phi))), 1)
    arr = em.sobel_orientation_abdou(np.deg2rad([10.0, 30.0]))
    assert arr.shape == (2,)


def test_model_directed_finds_a_faint_edge_a_global_threshold_misses():
    d = faint_edge()
    img, ideal = d["image"], d["ideal"]
    found = em.model_directed(img, d["line"], band=3, sigma=1.5)
    near = np.zeros_like(ideal)
    for dc in (-1, 0, 1):
        near |= np.roll(ideal, dc, axis=1)
    recall = np.mean([found[r][near[r]].any() for r in range(img.shape[0])])
    false_pos = int(np.sum(found & ~near))
    assert recall >= 0.88          # 0.906 for seed 0; 0.875-0.945 over seeds 0-4
    mag, _ = edges.gradient(img)
    order = np.sort(mag[~near])[::-1]
    T = order[false_pos]                   # a global threshold with the same false positives
    glob = mag > T
    recall_global = np.mean([glob[r][near[r]].any() for r in range(img.shape[0])])
    assert recall - recall_global >= 0.2


def test_line_band_and_polarity():
    mask, dist = em.line_band((4, 6), (2.0, 0.0), 1.0)
    assert np.array_equal(np.flatnonzero(mask[0]), [1, 2, 3]) and dist[0, 5] == 3
    f = np.zeros((6, 12)); f[:, 6:] = 1.0
    bright_right = em.model_directed(f, (5.5, 0.0), band=3, polarity=1, sigma=1.0)
    assert np.all(np.argwhere(bright_right)[:, 1] == 5)
    horizontal = em.model_directed(f.T, (5.5, np.pi / 2), band=3, sigma=1.0)
    assert horizontal.sum() == 6 and np.all(np.argwhere(horizontal)[:, 0] == 5)
    assert not em.model_directed(f, (5.5, 0.0), band=2, polarity=-1, T=0.1).any()


def test_bad_input():
    with pytest.raises(TypeError, match="`phi` must be an array"):
        em.sobel_orientation_abdou("45")
    with pytest.raises(TypeError, match="`line` must be a pair"):
        em.model_directed(np.zeros((5, 5)), 3.0)
    with pytest.raises(ValueError, match="`polarity` must be one of"):
        em.model_directed(np.zeros((5, 5)), (1.0, 0.0), polarity=2)
    with pytest.raises(ValueError, match="`sigma` must be > 0"):
        em.model_directed(np.zeros((5, 5)), (1.0, 0.0), sigma=0)
    with pytest.raises(ValueError, match="`band` must be >= 0"):
        em.line_band((5, 5), (1.0, 0.0), -1)

"""The Zucker-Hummel operator (§3.3.3): exact kernel values, the unit-step constant, planar steps
and a torus against analytic normals and skimage.measure.marching_cubes."""
import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator
from skimage.measure import marching_cubes

import cvlib
from cvlib.edges import volume as edges3d
from cvlib.data.step_edges import step_volume
from cvlib.data.torus import torus_normal


def test_kernel_values_of_fig_3_17():
    g = edges3d.zucker_hummel_kernels(3)
    plus = [[np.sqrt(3) / 3, np.sqrt(2) / 2, np.sqrt(3) / 3], [np.sqrt(2) / 2, 1, np.sqrt(2) / 2],
            [np.sqrt(3) / 3, np.sqrt(2) / 2, np.sqrt(3) / 3]]
    assert np.allclose(g[0][2], plus) and np.allclose(g[0][0], -np.array(plus))
    assert np.all(g[0][1] == 0)
    assert np.allclose(g[1], np.transpose(g[0], (1, 0, 2)))      # g2 = g1 with x and y swapped
    assert np.allclose(g[2], np.transpose(g[0], (2, 1, 0)))


def test_unit_step_constant():
    vol = np.zeros((5, 5, 5))
    vol[3:] = 1.0                                  # f = [x > 0] at voxel centres
    n = edges3d.surface_normals(vol)[:, 2, 2, 2]
    assert np.isclose(n[0], 1 + 2 * np.sqrt(2) + 4 / np.sqrt(3), atol=1e-12)
    assert np.allclose(n[1:], 0, atol=1e-12)


@pytest.mark.parametrize("size", [3, 5])
def test_planar_steps_give_the_normal_within_seven_degrees(size):
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(20):
        normal = rng.normal(size=3)
        normal /= np.linalg.norm(normal)
        vol = step_volume(normal, size=size, supersample=12)
        k = size // 2
        n = edges3d.surface_normals(vol, size=size)[:, k, k, k]
        worst = max(worst, np.degrees(np.arccos(np.dot(n, normal) / np.linalg.norm(n))))
    assert worst < 7.0


def test_torus_normals_against_analytic_and_marching_cubes():
    d = cvlib.data.torus_volume()
    mask, n = edges3d.surface_elements(d["volume"], T=2.0)
    pts = np.argwhere(mask)
    nn = n[:, mask].T
    nn /= np.linalg.norm(nn, axis=1)[:, None]
    outward = torus_normal(pts, d["centre"], d["R"])
    analytic = np.degrees(np.arccos(np.clip(np.sum(-nn * outward, axis=1), -1, 1)))
    assert np.median(analytic) < 5.0
    verts, _, mc_normals, _ = marching_cubes(d["volume"], 0.5)   # outward ("descent")
    grid = np.arange(d["volume"].shape[0])
    interp = [RegularGridInterpolator((grid,) * 3, n[i]) for i in range(3)]
    zh = np.stack([f(verts) for f in interp], axis=1)
    zh /= np.linalg.norm(zh, axis=1)[:, None]
    angle = np.degrees(np.arccos(np.clip(np.sum(-zh * mc_normals, axis=1), -1, 1)))
    assert np.median(angle) < 10.0
    assert np.median(180 - angle) > 150          # without the sign flip they disagree


def test_surface_elements_threshold():
    vol = np.zeros((6, 6, 6))
    vol[3:] = 1.0
    mask, _ = edges3d.surface_elements(vol, T=3.0)
    assert set(np.argwhere(mask)[:, 0]) == {2, 3}


def test_bad_input():
    with pytest.raises(ValueError, match="`size` must be odd"):
        edges3d.zucker_hummel_kernels(4)
    with pytest.raises(ValueError, match="`size` must be >= 3"):
        edges3d.zucker_hummel_kernels(1)
    with pytest.raises(ValueError, match="`vol` must be 3-D"):
        edges3d.surface_normals(np.zeros((4, 4)))
    with pytest.raises(TypeError, match="`T` must be a number"):
        edges3d.surface_elements(np.zeros((4, 4, 4)), T="x")

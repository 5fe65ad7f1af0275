"""The synthetic scenes of §3.1-§3.3: deterministic, with the ground truth they claim."""
import numpy as np
import pytest

import cvlib
from cvlib.matching import correlation as cor
from cvlib.data.torus import torus_normal

SCENES = ["nut_scene", "perceived_edge_block", "edge_profiles", "noisy_step", "faint_edge",
          "relaxation_blocks", "crack_example", "lightness_signal", "shaded_checkerboard",
          "stroked_page", "step_edge", "step_volume", "torus_volume"]


@pytest.mark.parametrize("name", SCENES)
def test_scenes_are_deterministic(name):
    a, b = cvlib.data.load(name), cvlib.data.load(name)
    if isinstance(a, dict):
        for k in a:
            assert np.array_equal(np.asarray(a[k]), np.asarray(b[k]))
    else:
        assert np.array_equal(a, b)


def test_nut_scene_template_is_found_at_every_nut_by_ncc_but_not_by_raw_correlation():
    d = cvlib.data.nut_scene()
    n = cor.ncc_map(d["image"], d["template"])
    for (r, c), angle in zip(d["centres"].astype(int), d["angles"]):
        assert n[r - 15, c - 15] > (0.9 if angle else 0.97)
    assert cor.argbest(n) == tuple(d["template_box"])
    r, c = cor.argbest(cor.correlate_map(d["image"], d["template"]))
    assert min(np.hypot(r + 15 - d["centres"][:, 0], c + 15 - d["centres"][:, 1])) > 3


def test_perceived_edge_has_no_contrast():
    d = cvlib.data.perceived_edge_block()
    (r0, c0), (r1, _) = d["edge"]
    img = d["image"]
    rows = slice(int(r0) + 10, int(r1) - 10)
    assert np.ptp(img[rows, int(c0) - 8:int(c0) + 8]) == 0


def test_noisy_step_snr_and_faint_edge_truth():
    d = cvlib.data.noisy_step(snr=4.0)
    assert d["sigma"] == 0.5
    e = cvlib.data.faint_edge()
    assert e["ideal"].sum(axis=1).tolist() == [1] * 128
    rho, theta = e["line"]
    r, c = np.argwhere(e["ideal"])[64]
    assert abs(c * np.cos(theta) + r * np.sin(theta) - rho) < 1


def test_illumination_scenes_are_products():
    s = cvlib.data.lightness_signal()
    assert np.allclose(s["f"], s["reflectance"] * s["illumination"])
    d = cvlib.data.shaded_checkerboard()
    assert np.isclose(d["illumination"][0, 0], 0.1 + 0.9 * np.exp(-2 * 127.5 ** 2 / (2 * 89.6 ** 2)))
    p = cvlib.data.stroked_page()
    assert 0.07 <= p["strokes"].mean() < 0.08


def test_torus_normal_is_outward_and_unit():
    d = cvlib.data.torus_volume(size=32, R=10, r=4, blur=0)
    c = d["centre"]
    p = np.array([c + [0, 14, 0], c + [4, 10, 0]])
    assert np.allclose(torus_normal(p, c, 10), [[0, 1, 0], [1, 0, 0]])
    assert d["volume"][tuple((c + [0, 10, 0]).round().astype(int))] == 1


def test_bad_input():
    with pytest.raises(ValueError, match="`hole` must be in"):
        cvlib.data.nut_scene(hole=20)
    with pytest.raises(ValueError, match="`column` must be <="):
        cvlib.data.noisy_step(column=64)
    with pytest.raises(ValueError, match="`shape` must be at least"):
        cvlib.data.relaxation_blocks(shape=(8, 8))
    with pytest.raises(ValueError, match="`size` must be odd"):
        cvlib.data.step_volume(size=4)
    with pytest.raises(ValueError, match="`normal` must be non-zero"):
        cvlib.data.step_volume(normal=(0, 0, 0))
    with pytest.raises(ValueError, match="`reflectances` must be positive"):
        cvlib.data.lightness_signal(reflectances=(0.0, 1.0))
    with pytest.raises(ValueError, match="`coverage` must be in"):
        cvlib.data.stroked_page(coverage=0.9)
    with pytest.raises(ValueError, match="`shape` must be positive"):
        cvlib.data.step_edge(shape=(0, 3))

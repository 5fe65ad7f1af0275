"""§1.1's two searches against the synthetic scenes' ground truth (which they never see)."""
import numpy as np
import pytest
from skimage.draw import ellipse as draw_ellipse
from skimage.measure import label, regionprops
from skimage.transform import iradon, radon

import cvlib
from cvlib import guided_search as gs
from cvlib.geometry import angdiff


@pytest.fixture(scope="module")
def scene():
    return cvlib.data.harbour_scene(seed=0)


@pytest.mark.parametrize("angle, shift", [(3.0, (6.0, -9.0)), (-4.5, (-7.0, 12.0)), (0.0, (0.0, 0.0))])
def test_registration_recovers_the_true_transform(angle, shift):
    s = cvlib.data.harbour_scene(seed=1, angle=angle, shift=shift)
    reg = gs.register_map(s["image"], s["map_labels"])
    assert abs(reg["angle"] - angle) <= 0.25
    corners = np.array([[0, 0], [0, 511], [383, 0], [383, 511.0]])
    from cvlib.geometry import apply_matrix
    err = np.hypot(*(apply_matrix(reg["matrix"], corners) - apply_matrix(s["map_transform"], corners)).T)
    assert err.max() < 2.0  # pixels, at the image corners (worst case for an angle error)
    assert np.mean(reg["labels"] == s["labels"]) > 0.99


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_map_guided_search_finds_every_ship_and_nothing_else(seed):
    s = cvlib.data.harbour_scene(seed=seed)
    reg = gs.register_map(s["image"], s["map_labels"])
    found = gs.find_ships(s["image"], reg["labels"])
    score = gs.score_detections(found, s["ships"])
    assert score["precision"] == 1.0 and score["recall"] == 1.0
    for i, j in score["matched"]:
        assert found[i]["moored"] == s["ships"][j]["moored"]
        true_axis = s["ships"][j]["angle"]
        assert gs.axis_angle_error(found[i]["angle"], true_axis) < np.deg2rad(12)


def test_without_the_map_the_roofs_are_taken_for_ships(scene):
    found = gs.find_ships(scene["image"], None)
    score = gs.score_detections(found, scene["ships"])
    assert score["recall"] == 1.0
    assert len(score["false"]) >= len(scene["roofs"]) // 2
    roofs_hit = sum(any(np.hypot(f["centre"][0] - r, f["centre"][1] - c) < 8 for f in found)
                    for r, c in scene["roofs"])
    assert roofs_hit >= len(scene["roofs"]) // 2


def test_attention_is_the_water(scene):
    look = gs.attention(scene["labels"])
    assert look["fraction"] == pytest.approx(np.mean(scene["labels"] == gs.WATER))
    assert not look["search"][scene["labels"] == gs.LAND].any()
    assert np.all(look["docks"] <= look["search"])


def test_score_detections_counts():
    truth = [dict(centre=(10, 10)), dict(centre=(50, 50))]
    found = [dict(centre=(11, 10)), dict(centre=(90, 90)), dict(centre=(10.5, 9))]
    s = gs.score_detections(found, truth)
    assert s["precision"] == pytest.approx(1 / 3) and s["recall"] == 0.5
    assert s["missed"] == [1] and s["false"] == [1, 2]


def test_ellipse_of_region_uses_the_image_angle_convention():
    img = np.zeros((100, 100), dtype=np.uint8)
    # skimage.draw.ellipse's rotation is counter-clockwise from the column axis on screen
    rr, cc = draw_ellipse(50, 50, 10, 30, rotation=np.deg2rad(30), shape=img.shape)
    img[rr, cc] = 1
    e = gs.ellipse_of_region(regionprops(label(img))[0])
    # the major axis runs up-right on screen, i.e. toward -row: image angle -30 degrees (mod pi)
    assert gs.axis_angle_error(e["angle"], np.deg2rad(-30)) < np.deg2rad(1)
    assert e["semi_axes"][0] == pytest.approx(30, rel=0.03)


@pytest.fixture(scope="module")
def ct():
    p = cvlib.data.abdomen_phantom(size=192, seed=3)
    theta = np.arange(180.0)
    rec = iradon(radon(p["image"], theta), theta, filter_name="ramp")
    return p, gs.find_organs(rec, scale=192 / 256)


def test_kidneys_are_found_where_the_phantom_put_them(ct):
    p, found = ct
    assert len(found["kidneys"]) == 2
    for kidney, name in zip(found["kidneys"], ("kidney_right", "kidney_left")):
        true = p["organs"][name]
        assert np.hypot(*np.subtract(kidney["centre"], true["centre"])) < 2.0
        assert np.allclose(kidney["semi_axes"], true["semi_axes"], rtol=0.10)
        assert gs.axis_angle_error(kidney["angle"], true["angle"]) < np.deg2rad(5)


def test_aorta_is_rejected_and_canal_found(ct):
    p, found = ct
    aorta = p["organs"]["aorta"]["centre"]
    near = [e for e in found["candidates"] if np.hypot(*np.subtract(e["centre"], aorta)) < 3]
    assert near and near[0]["reason"] == "too round"
    canal = p["organs"]["spinal_canal"]["centre"]
    assert np.hypot(*np.subtract(found["spinal_canal"]["centre"], canal)) < 1.0


def test_bad_input():
    with pytest.raises(ValueError, match="no bone found"):
        gs.find_organs(np.ones((64, 64)))
    with pytest.raises(ValueError, match="`image` and `map_labels` must have the same shape"):
        gs.register_map(np.zeros((40, 40)), np.zeros((40, 41), int))
    with pytest.raises(TypeError, match="`map_labels` must have a numeric dtype"):
        gs.register_map(np.zeros((40, 40)), np.zeros((40, 40)))
    with pytest.raises(ValueError, match="`band` must be > 0"):
        gs.attention(np.zeros((8, 8), int), band=0)
    with pytest.raises(ValueError, match="`window` must be odd"):
        gs.land_evidence(np.zeros((20, 20)), window=4)
    with pytest.raises(ValueError, match="`shape` must be at least"):
        cvlib.data.harbour_scene(shape=(100, 100))
    with pytest.raises(ValueError, match="`min_elongation` must be in"):
        gs.find_ships(np.zeros((20, 20)), None, min_elongation=0.5)

"""Chapter 1's synthetic scenes: their ground truth is consistent with their pixels."""
import numpy as np

import cvlib


def test_harbour_truth_matches_pixels():
    s = cvlib.data.harbour_scene(seed=2)
    img = s["image"]
    for ship in s["ships"]:
        r, c = (int(round(x)) for x in ship["centre"])
        assert img[r, c] > 190  # hulls are bright
        assert s["labels"][r, c] == 0  # and on water
    for r, c in s["roofs"]:
        assert s["labels"][int(r), int(c)] == 1
    assert set(np.unique(s["map_labels"])) == {0, 1, 2}


def test_abdomen_truth_matches_pixels():
    p = cvlib.data.abdomen_phantom(size=128, seed=1)
    img = p["image"]
    for name in ("kidney_left", "kidney_right", "aorta"):
        r, c = (int(round(x)) for x in p["organs"][name]["centre"])
        assert img[r, c] == 1.45
    r, c = (int(round(x)) for x in p["organs"]["spinal_canal"]["centre"])
    assert img[r, c] == 1.0 and img[r, c + int(p["organs"]["vertebra"]["semi_axes"][0]) - 2] == 2.0
    yy, xx = np.nonzero(img)
    assert np.max(np.hypot(yy - 63.5, xx - 63.5)) < 64  # inside the inscribed circle


def test_shadowed_checkerboard_black_in_light_outshines_white_in_shadow():
    b = cvlib.data.shadowed_checkerboard()
    (r1, c1), (r2, c2) = b["black_lit"], b["white_shadowed"]
    assert b["reflectance"][r1, c1] < b["reflectance"][r2, c2]
    assert b["image"][r1, c1] > b["image"][r2, c2]

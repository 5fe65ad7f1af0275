"""Scanning digitizers and the LANDSAT scanner (§2.3.1)."""
import numpy as np
import pytest
from scipy import ndimage

import cvlib
from cvlib import color
from cvlib import devices as dv


def test_scan_equals_blur_then_sample_in_raster_and_drum_order():
    img = cvlib.data.camera()[:64, :80].astype(float)
    vals, pos = dv.scan(img, 1.2, 2, "raster")
    ref = ndimage.gaussian_filter(img, 1.2, mode="nearest")[::2, ::2]
    assert np.allclose(vals, ref.ravel(order="C"))
    assert np.array_equal(pos[1], [0, 2]) and np.array_equal(pos[40], [2, 0])
    vals, pos = dv.scan(img, 0, 1, "drum")
    assert np.array_equal(vals, img.ravel(order="F")) and np.array_equal(pos[1], [1, 0])
    assert np.array_equal(dv.unscan(vals, img.shape, "drum"), img)


def test_three_filtered_scans_recover_rgb_and_integrate_spectra():
    rgb = cvlib.data.astronaut()[:32, :32] / 255.0
    assert np.allclose(dv.color_scan(rgb, np.eye(3)), rgb)
    w = color.WAVELENGTHS
    cube = np.random.default_rng(0).uniform(size=(4, 5, w.size))
    s = color.cone_sensitivities(w)
    assert np.allclose(dv.color_scan(cube, s, w), color.sensor_response(w, np.ones(w.size), cube, s))


def test_landsat_arithmetic():
    assert dv.landsat_scene_bits() == 2340 * 3380 * 7 * 4
    assert 26 < 6e9 / dv.landsat_scene_bits() < 28
    across, along = dv.landsat_ground_sample()
    assert np.isclose(across, 185200 / 3380) and np.isclose(along, 185200 / 2340)


def test_multispectral_scene_properties():
    scene = cvlib.data.coastal_scene(shape=(96, 96))
    img = dv.multispectral_image(scene["class_map"], scene["spectra"], scene["wavelengths_um"])
    assert img.dtype == np.uint8 and img.shape == (96, 96, 4) and img.max() < 128
    names = scene["classes"]
    cm = scene["class_map"]
    mean = {n: img[cm == k].mean(0) for k, n in enumerate(names) if (cm == k).any()}
    assert mean["water"][2] < mean["vegetation"][2] and mean["water"][3] < 5     # dark NIR water
    assert mean["vegetation"][2] > 2 * mean["vegetation"][1]                      # red edge
    assert mean["sediment"][0] > mean["water"][0]                                # band 4
    hazy = dv.multispectral_image(cm, scene["spectra"], scene["wavelengths_um"], haze=0.5)
    contrast = lambda im, b: float(im[..., b].astype(float).std())
    loss = [contrast(hazy, b) / contrast(img, b) for b in range(4)]
    assert loss[0] < loss[1] < loss[2] < loss[3]                                 # band 4 worst


def test_band_responses_of_a_box_spectrum():
    w = np.linspace(0.5, 1.1, 601)
    s = ((w > 0.6) & (w < 0.7)).astype(float)
    r = dv.band_responses(w, s)
    assert r[1] > 0.95 and r[0] < 0.05 and r[2] < 0.05


def test_striping_and_destriping():
    band = cvlib.data.camera()[:120, :120].astype(float)
    gains = [1.0, 1.2, 0.8, 1.1, 0.9, 1.05]
    striped = dv.detector_striping(band, gains)
    assert np.allclose(striped[1::6], 1.2 * band[1::6])
    fixed = dv.destripe(striped)
    line_means = lambda im: np.array([im[k::6].mean() for k in range(6)])
    assert np.ptp(line_means(fixed)) < 0.1 * np.ptp(line_means(striped))


@pytest.mark.parametrize("call, match", [
    (lambda: dv.scan(np.ones((4, 4)), -1), "`spot_sigma` must be >= 0"),
    (lambda: dv.scan(np.ones((4, 4)), order="spiral"), "`order` must be one of"),
    (lambda: dv.unscan(np.ones(5), (2, 2)), "must hold 4 readings"),
    (lambda: dv.color_scan(np.ones((2, 2, 3)), np.ones((4, 3))), "`filters` must have shape"),
    (lambda: dv.band_responses(np.linspace(0, 0.2, 5), np.ones(5)), "fewer than 2"),
    (lambda: dv.band_responses([0.5, 0.6], np.ones(3)), "`spectra` must have 2 samples"),
    (lambda: dv.multispectral_image([[3]], np.ones((2, 5)), np.linspace(0.5, 1.1, 5)), "must index"),
    (lambda: dv.multispectral_image([[0]], np.ones((1, 5)), np.linspace(0.5, 1.1, 5), haze=2), "`haze` must be in"),
    (lambda: dv.landsat_scene_bits(0), "`rows` must be >= 1"),
    (lambda: dv.landsat_ground_sample(-1), "`width_nmi` must be > 0"),
    (lambda: dv.detector_striping(np.ones((4, 4)), [1.0], [1.0, 2.0]), "`offsets` must have shape"),
    (lambda: dv.destripe(np.ones((4, 4)), 5), "`n_detectors` must be <= 4"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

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



def test_mixed_scaled_noisy_pixels_match_the_closed_form():
    # flat spectra c_k: a band's mean reflectance is c_k, so a pixel is floor(2^b g sum f_k c_k)
    w = np.linspace(0.5, 1.1, 61)
    levels = np.array([0.1, 0.6, 0.3])
    rng = np.random.default_rng(3)
    shares = rng.dirichlet(np.ones(3), size=(5, 7))
    gain = rng.uniform(0.5, 1.4, size=(5, 7))
    cm = np.argmax(shares, axis=-1)
    img = dv.multispectral_image(cm, np.repeat(levels[:, None], 61, axis=1), w, bits=8,
                                 fractions=shares, gain=gain)
    expected = np.clip(np.floor(256 * gain * (shares * levels).sum(-1)), 0, 255)
    for b in range(4):
        assert np.array_equal(img[..., b], expected)
    flat = np.full((200, 200), 0.5)
    clean = dv.multispectral_image(np.zeros((200, 200), int), flat[:1, :61], w, bits=8)
    noisy = dv.multispectral_image(np.zeros((200, 200), int), flat[:1, :61], w, bits=8,
                                   noise=0.01, seed=4)
    assert np.all(clean == 128)
    spread = (noisy[..., 0].astype(float) - 128).std()
    # Gaussian of 2.56 levels, plus the floor's uniform rounding: sqrt(2.56^2 + 1/12) = 2.576
    assert abs(spread - np.hypot(2.56, np.sqrt(1 / 12))) < 0.06
    again = dv.multispectral_image(np.zeros((200, 200), int), flat[:1, :61], w, bits=8,
                                   noise=0.01, seed=4)
    assert np.array_equal(noisy, again)


def test_coastal_scene_varies_within_each_class_and_has_a_soft_plume():
    scene = cvlib.data.coastal_scene()
    shares = scene["fractions"]
    assert np.allclose(shares.sum(-1), 1.0) and shares.min() >= 0
    cm = scene["class_map"]
    assert np.array_equal(cm, np.argmax(shares, axis=-1))
    img = dv.multispectral_image(cm, scene["spectra"], scene["wavelengths_um"], haze=0.15,
                                 fractions=shares, gain=scene["gain"], noise=0.004)
    for k in range(len(scene["classes"])):
        values = img[cm == k].astype(float)
        assert values.shape[0] > 300
        assert np.all(values[:, :2].std(0) > 0.8)          # visible bands vary in every class
    # the plume: a soft share, many intermediate values, falling off away from the river
    sediment = shares[..., 1][shares[..., 0] + shares[..., 1] > 0.99]
    assert np.mean((sediment > 0.1) & (sediment < 0.9)) > 0.2
    rows, cols = np.nonzero(cm <= 1)
    mouth = np.argwhere(cm == 1).mean(0)
    near = np.hypot(rows - mouth[0], cols - mouth[1]) < 40
    far = np.hypot(rows - mouth[0], cols - mouth[1]) > 120
    assert shares[rows[near], cols[near], 1].mean() > 3 * shares[rows[far], cols[far], 1].mean()
    # sediment is brighter than clear water in band 4 only where the share is high
    water = (cm <= 1)
    assert img[water & (shares[..., 1] > 0.8), 0].mean() > img[water & (shares[..., 1] < 0.1), 0].mean() + 5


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
    (lambda: dv.multispectral_image([[0]], np.ones((1, 5)), np.linspace(0.5, 1.1, 5),
                                    fractions=np.ones((1, 1, 2))), "`fractions` must have shape"),
    (lambda: dv.multispectral_image([[0]], np.ones((1, 5)), np.linspace(0.5, 1.1, 5),
                                    gain=np.ones((2, 1))), "`gain` must have shape"),
    (lambda: dv.multispectral_image([[0]], np.ones((1, 5)), np.linspace(0.5, 1.1, 5),
                                    noise=-0.1), "`noise` must be in"),
    (lambda: dv.landsat_scene_bits(0), "`rows` must be >= 1"),
    (lambda: dv.landsat_ground_sample(-1), "`width_nmi` must be > 0"),
    (lambda: dv.detector_striping(np.ones((4, 4)), [1.0], [1.0, 2.0]), "`offsets` must have shape"),
    (lambda: dv.destripe(np.ones((4, 4)), 5), "`n_detectors` must be <= 4"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

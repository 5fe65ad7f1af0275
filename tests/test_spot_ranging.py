"""Time-of-flight and AM-phase ranging, range images (§2.3.2, Fig. 2.26)."""
import numpy as np
import pytest

import cvlib
from cvlib.ranging import spot as sr


def test_time_of_flight_round_trip_and_foot_per_nanosecond():
    r = np.array([0.3, 10.0, 1500.0])
    assert np.allclose(sr.tof_range(sr.round_trip_time(r)), r)
    assert abs(sr.C_LIGHT * 1e-9 / 0.3048 - 1) < 0.02   # "1 ft every billionth of a second"


def test_phase_wraps_every_ambiguity_interval():
    f = 20e6
    amb = sr.ambiguity_interval(f)
    r = np.linspace(0.1, 3 * amb, 50)
    phi = sr.phase_of_range(r, f)
    assert np.allclose(sr.phase_of_range(r + amb, f), phi)
    k = np.floor(r / amb).astype(int)
    assert np.allclose(sr.phase_range(phi, f, k=k), r)
    assert np.isclose(amb, sr.C_LIGHT / (2 * f))


def test_street_scene_range_image_and_its_noise():
    s = cvlib.data.street_scene(shape=(64, 96))
    r, face = sr.range_image(s["polygons"], s["origin"], s["directions"], (64, 96))
    assert np.allclose(r[np.isfinite(r)], s["range"][np.isfinite(s["range"])])
    noisy, _ = sr.range_image(s["polygons"], s["origin"], s["directions"], (64, 96), 0.01, seed=2)
    ok = np.isfinite(r)
    rel = (noisy[ok] - r[ok]) / r[ok]
    assert abs(rel.std() - 0.01) < 0.001
    # the wall and roof of each house have similar ranges, different between houses
    houses = [h for h in np.unique(s["house"]) if h >= 0 and (s["house"] == h).sum() > 20]
    means = np.array([np.median(s["range"][s["house"] == h]) for h in houses])
    assert len(houses) >= 4 and np.ptp(means) > 20


@pytest.mark.parametrize("call, match", [
    (lambda: sr.tof_range(-1.0), "`dt` must be >= 0"),
    (lambda: sr.round_trip_time(-1.0), "`r` must be >= 0"),
    (lambda: sr.ambiguity_interval(0), "`f_mod` must be > 0"),
    (lambda: sr.phase_of_range(1.0, 1e6, c=0), "`c` must be > 0"),
    (lambda: sr.phase_range(1.0, 1e6, k=0.5), "`k` must have a numeric dtype"),
    (lambda: sr.range_image([np.eye(3)], [0, 0, 0], np.ones((3, 3)), (2, 2)), r"`directions` must have shape \(4, 3\)"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

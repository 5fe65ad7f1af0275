"""Film density, exposure, the H&D curve and the grain model (§2.3.1)."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from cvlib import devices as dv


def test_density_and_transmittance():
    assert np.allclose(dv.film_density(1.0, [0.1, 0.01]), [1, 2])
    d = np.linspace(0, 4, 9)
    assert np.allclose(dv.film_density(1.0, dv.transmittance(d)), d)


def test_reciprocity_and_its_failure():
    assert np.isclose(dv.exposure(3.0, 0.2), dv.exposure(6.0, 0.1))
    low, high = dv.exposure(0.01, 100, 0.85), dv.exposure(1.0, 1.0, 0.85)
    assert low < high  # same E t, less effect at low light and long exposure


@pytest.mark.parametrize("gamma", [0.5, 1.0, 3.0, 10.0])
def test_hd_slope_is_gamma_and_limits(gamma):
    h = 1e-6
    slope = (dv.hd_curve(h, gamma) - dv.hd_curve(-h, gamma)) / (2 * h)
    assert np.isclose(slope, gamma, rtol=1e-6)
    x = np.linspace(-30, 30, 6001)
    d = dv.hd_curve(x, gamma)
    assert np.all(np.diff(d) >= 0) and np.isclose(d[0], 0.1, atol=1e-3) and np.isclose(d[-1], 3.0, atol=1e-3)


@settings(max_examples=40, deadline=None)
@given(x=st.floats(-2, 2), gamma=st.floats(0.3, 3))
def test_hd_inverse(x, gamma):
    assert np.isclose(dv.hd_inverse(dv.hd_curve(x, gamma), gamma), x, atol=1e-8)


def test_expose_film_uses_log_exposure():
    E = np.array([[0.0, 0.1, 1.0, 10.0]])
    d = dv.expose_film(E, 1.0, gamma=1.0)
    assert np.isclose(d[0, 0], 0.1) and np.allclose(d[0, 1:], dv.hd_curve([-1, 0, 1], 1.0))


def test_grain_model_fraction_matches_poisson_hit_probability():
    H = np.full((20, 20), 0.7)
    grains, density = dv.grain_film(H, grains_per_side=50, H1=1.0, coverage=0.9, seed=1)
    frac = grains.mean()
    p = 1 - np.exp(-0.7)
    assert abs(frac - p) < 4 * np.sqrt(p * (1 - p) / grains.size)
    assert np.allclose(density, -np.log10(1 - 0.9 * grains.reshape(20, 50, 20, 50).mean((1, 3))))
    # the curve D(log H) the grains make is S-shaped: monotone with a toe and a shoulder
    logh = np.linspace(-3, 2, 11)
    d = np.array([dv.grain_film(np.full((8, 8), 10 ** x), 20, seed=0)[1].mean() for x in logh])
    assert np.all(np.diff(d) > -0.02) and d[0] < 0.01 and d[-1] > 0.95


def test_film_pixels():
    assert dv.film_pixels() == 1400 and dv.film_pixels(36, 80) == 2880


@pytest.mark.parametrize("call, match", [
    (lambda: dv.film_density(1.0, 0.0), "must be > 0"),
    (lambda: dv.transmittance("D"), "`D` must be an array"),
    (lambda: dv.exposure(1.0, -1.0), "must be >= 0"),
    (lambda: dv.exposure(1.0, 1.0, 1.5), "`schwarzschild_p` must be in"),
    (lambda: dv.hd_curve(0.0, gamma=0), "`gamma` must be > 0"),
    (lambda: dv.hd_curve(0.0, d_fog=2, d_max=1), "`d_max` must be > d_fog"),
    (lambda: dv.hd_inverse(3.5), "strictly between"),
    (lambda: dv.expose_film(np.ones(3), 1.0), "`irradiance` must be 2-D"),
    (lambda: dv.grain_film(-np.ones((2, 2))), "`exposure_img` must be >= 0"),
    (lambda: dv.grain_film(np.ones((2, 2)), coverage=1.0), "`coverage` must be in"),
    (lambda: dv.film_pixels(0), "`width_mm` must be > 0"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

"""Radiometry (§2.2.3) against analytic integrals, scipy quadrature and the cos^4 law."""
import numpy as np
import pytest
from scipy import integrate

from cvlib.imaging import radiometry as rad


def test_sphere_patches_sum_to_four_pi():
    n_t, n_p, r = 200, 400, 3.0
    dt, dp = np.pi / n_t, 2 * np.pi / n_p
    t = (np.arange(n_t) + 0.5) * dt
    areas = (r * dt) * (r * np.sin(t)[:, None] * dp) * np.ones(n_p)
    assert np.isclose(rad.solid_angle(areas, r).sum(), 4 * np.pi, rtol=1e-4)


def test_hemisphere_integrals_against_dblquad():
    cases = [lambda t, p: np.ones_like(t), lambda t, p: np.cos(t),
             lambda t, p: np.cos(t) ** 2 * (1 + 0.5 * np.cos(p))]
    for fn in cases:
        ref, _ = integrate.dblquad(lambda t, p: fn(np.array(t), np.array(p)) * np.sin(t),
                                   0, 2 * np.pi, 0, np.pi / 2)
        assert np.isclose(rad.hemisphere_integral(fn), ref, rtol=1e-4)
    assert np.isclose(rad.hemisphere_integral(lambda t, p: np.cos(t)), np.pi, rtol=1e-4)


def test_lambertian_surface_reflects_albedo_times_incident_flux():
    albedo, E = 0.6, 2.0
    L = rad.lambertian_brdf(albedo) * E  # same radiance in every direction
    exitance = rad.hemisphere_integral(lambda t, p: L * np.cos(t))
    assert np.isclose(exitance, albedo * E, rtol=1e-4)
    assert np.isclose(rad.brdf(L, E), albedo / np.pi)


def test_cosine_emitter_is_radiance_times_cos_theta_and_integrates_to_pi_radiance():
    L = 0.37
    f = rad.cosine_emitter(L)
    t = np.random.default_rng(5).uniform(0, np.pi / 2, (3, 4))
    p = np.random.default_rng(6).uniform(0, 2 * np.pi, (3, 4))
    assert np.allclose(f(t, p), L * np.cos(t), rtol=0, atol=1e-15)
    ref, _ = integrate.dblquad(lambda th, ph: L * np.cos(th) * np.sin(th),
                               0, 2 * np.pi, 0, np.pi / 2)
    assert np.isclose(ref, np.pi * L, rtol=1e-10)
    assert np.isclose(rad.hemisphere_integral(f), ref, rtol=1e-4)
    with pytest.raises(TypeError, match="`radiance`"):
        rad.cosine_emitter("bright")


def test_definitions_compose():
    flux, area, omega, theta = 3.0, 0.5, 0.1, 0.4
    L = rad.radiance(flux, area, theta, omega)
    assert np.isclose(L * area * np.cos(theta) * omega, flux)
    assert np.isclose(rad.radiant_intensity(flux, omega), 30.0)
    assert np.isclose(rad.irradiance(flux, area), 6.0)


def test_image_irradiance_on_axis_and_at_sixty_degrees():
    L, D, fp = 2.0, 0.01, 0.05
    assert np.isclose(rad.image_irradiance(L, D, fp, 0.0), np.pi * L / (4 * (fp / D) ** 2))
    assert np.isclose(rad.image_irradiance(1, 1, 1, np.pi / 3) / rad.image_irradiance(1, 1, 1, 0),
                      1 / 16, rtol=1e-12)


def test_lens_integration_exact_on_axis_and_tends_to_cos4():
    D, fp = 0.2, 1.0
    exact = np.pi * (D / 2) ** 2 / ((D / 2) ** 2 + fp ** 2)
    assert np.isclose(rad.lens_irradiance(1.0, D, fp, 0.0, n_r=200, n_phi=8), exact, rtol=1e-5)
    alpha = np.linspace(0, 1.0, 11)
    small = rad.lens_irradiance(1.0, 1e-3, fp, alpha)
    assert np.allclose(small, rad.image_irradiance(1.0, 1e-3, fp, alpha), rtol=1e-5)


def test_rendered_flat_scene_falls_off_as_cos4_and_flatfields_to_constant():
    shape, f = (65, 65), 40.0
    img = rad.render_through_lens(np.full(shape, 3.0), D=0.5, f_pixels=f)
    measured = img / img[32, 32]
    assert np.allclose(measured, rad.cos4_falloff(shape, f), atol=2e-4)
    flat = rad.flatfield_correct(img, rad.cos4_falloff(shape, f))
    assert np.ptp(flat) / flat.mean() < 3e-4
    exact = rad.flatfield_correct(np.full(shape, 2.0) * rad.cos4_falloff(shape, f),
                                  rad.cos4_falloff(shape, f))
    assert np.allclose(exact, 2.0, rtol=1e-12, atol=0)


def test_off_axis_angle_geometry():
    a = rad.off_axis_angle((5, 7), 2.0, center=(0, 0))
    assert np.isclose(a[3, 4], np.arctan(5 / 2)) and a[0, 0] == 0


@pytest.mark.parametrize("call, match", [
    (lambda: rad.solid_angle(-1, 1), "`area` must be >= 0"),
    (lambda: rad.solid_angle(1, 0), "`r` must be > 0"),
    (lambda: rad.radiant_intensity(1, 0), "`omega` must be > 0"),
    (lambda: rad.irradiance(1, 0), "`area` must be > 0"),
    (lambda: rad.radiance(1, 1, 2.0, 1), "`theta` must lie in"),
    (lambda: rad.brdf(1, 0), "`incident_irradiance` must be > 0"),
    (lambda: rad.lambertian_brdf(1.5), "`albedo` must lie in"),
    (lambda: rad.hemisphere_integral(2.0), "`fn` must be a function"),
    (lambda: rad.image_irradiance(1, 1, 1, 2.0), "`alpha` must lie in"),
    (lambda: rad.lens_irradiance(1, 0, 1, 0), "`D` must be > 0"),
    (lambda: rad.off_axis_angle((0, 3), 1), r"`shape\[0\]` must be >= 1"),
    (lambda: rad.cos4_falloff((3, 3), -1), "`f_pixels` must be > 0"),
    (lambda: rad.render_through_lens(np.ones(3), 1, 1), "`radiance_img` must be 2-D"),
    (lambda: rad.flatfield_correct(np.ones((2, 2)), np.ones((3, 3))), "`falloff` must have"),
    (lambda: rad.flatfield_correct(np.ones((2, 2)), np.zeros((2, 2))), "`falloff` must be > 0"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

"""Continuous transforms, shift and convolution theorems (§2.2.4) against numpy/scipy."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import integrate, ndimage, signal

from cvlib import fourier as ft


def test_cft_of_gaussian_and_centring_for_odd_and_even_n():
    for n in (1024, 1023):
        x = ft.grid(n, 0.01)
        u, F = ft.cft(np.exp(-3 * x ** 2), 0.01)
        assert np.allclose(F, np.sqrt(np.pi / 3) * np.exp(-np.pi ** 2 * u ** 2 / 3), atol=1e-12)


def test_cft_spot_values_against_quad():
    f = lambda x: np.exp(-abs(x)) * np.cos(3 * x)
    x = ft.grid(8192, 1 / 128)
    u, F = ft.cft(f(x), 1 / 128)
    for k in (4096, 4100, 4150):
        re, _ = integrate.quad(lambda s: f(s) * np.cos(2 * np.pi * u[k] * s), -40, 40, limit=400)
        assert np.isclose(F[k].real, re, atol=1e-4) and abs(F[k].imag) < 1e-9


def test_icft_inverts_cft():
    rng = np.random.default_rng(0)
    f = rng.normal(size=257) + 1j * rng.normal(size=257)
    u, F = ft.cft(f, 0.3)
    x, back = ft.icft(F, u[1] - u[0])
    assert np.allclose(back, f, atol=1e-12) and np.allclose(x, ft.grid(257, 0.3))


def test_cft2_separates_into_1d_transforms():
    x, y = ft.grid(64, 0.125), ft.grid(50, 0.125)
    img = np.exp(-np.pi * y[:, None] ** 2) * np.exp(-np.pi * (x[None, :] - 0.5) ** 2)
    u, vv, F = ft.cft2(img, 0.125, 0.125)
    expect = np.exp(-np.pi * vv[:, None] ** 2) * np.exp(-np.pi * u ** 2 - 1j * np.pi * u)[None]
    assert np.allclose(F, expect, atol=1e-10)


def test_exact_dft_identities():
    rng = np.random.default_rng(3)
    f = rng.normal(size=64) + 1j * rng.normal(size=64)
    F, k = np.fft.fft(f), np.arange(64)
    assert np.allclose(np.fft.fft(np.roll(f, 5)), np.exp(-2j * np.pi * k * 5 / 64) * F)
    assert np.allclose(np.fft.fft(np.conj(f)), np.conj(F[-k % 64]))
    assert np.allclose(np.fft.fft(F), 64 * f[-k % 64])
    assert np.isclose(np.sum(abs(f) ** 2), np.sum(abs(F) ** 2) / 64)


@settings(max_examples=25, deadline=None)
@given(a=st.floats(-20, 20))
def test_shift_matches_scipy_fourier_shift(a):
    rng = np.random.default_rng(1)
    f = rng.normal(size=50)
    ref = np.fft.ifft(ndimage.fourier_shift(np.fft.fft(f), a)).real
    assert np.allclose(ft.shift(f, a), ref, atol=1e-10)


def test_shift_integer_equals_roll_and_2d():
    img = np.random.default_rng(2).normal(size=(12, 9))
    assert np.allclose(ft.shift(img, (3, -2)), np.roll(img, (3, -2), axis=(0, 1)))
    ref = np.fft.ifft2(ndimage.fourier_shift(np.fft.fft2(img), (0.5, 1.25))).real
    assert np.allclose(ft.shift(img, (0.5, 1.25)), ref)
    # in physical units: a shift of 0.6 with dx = 0.2 is three samples
    f = np.arange(10.0)
    assert np.allclose(ft.shift(f, 0.6, dx=0.2), np.roll(f, 3))


@pytest.mark.parametrize("mode", ["full", "same"])
def test_convolve_and_correlate_match_scipy_signal(mode):
    rng = np.random.default_rng(4)
    for fs, gs in [((40,), (7,)), ((40,), (6,)), ((13, 17), (5, 3)), ((13, 17), (4, 6))]:
        f, g = rng.normal(size=fs), rng.normal(size=gs)
        assert np.allclose(ft.convolve(f, g, mode), signal.convolve(f, g, mode, method="direct"))
        assert np.allclose(ft.correlate(f, g, mode), signal.correlate(f, g, mode, method="direct"))


def test_circular_convolution_matches_wrap_mode_sum():
    rng = np.random.default_rng(5)
    f, g = rng.normal(size=(10, 12)), rng.normal(size=(3, 3))
    ref = sum(g[i, j] * np.roll(f, (i, j), axis=(0, 1)) for i in range(3) for j in range(3))
    assert np.allclose(ft.convolve(f, g, "circular"), ref)
    z = np.zeros((10, 12))
    z[:3, :3] = g
    assert np.allclose(ft.convolve(f, g, "circular"), ft.convolve(f, z, "circular"))


def test_convolution_theorem_continuous_gaussians():
    dx = 0.02
    x = ft.grid(2047, dx)  # odd: 'same' keeps the origin at index n//2
    f, g = np.exp(-np.pi * x ** 2), np.exp(-np.pi * (x / 0.5) ** 2)
    h = ft.convolve(f, g, "same") * dx
    u, H = ft.cft(h, dx)
    assert np.allclose(H, ft.cft(f, dx)[1] * ft.cft(g, dx)[1], atol=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda: ft.grid(0), "`n` must be >= 1"),
    (lambda: ft.cft(np.ones((2, 2))), "`f` must be 1-D"),
    (lambda: ft.cft([1.0], dx=0), "`dx` must be > 0"),
    (lambda: ft.icft("F"), "`F` must be an array"),
    (lambda: ft.cft2(np.ones(3)), "`img` must be 2-D"),
    (lambda: ft.shift(np.ones(4), (1, 2)), "`a` must be a number"),
    (lambda: ft.shift(np.ones((4, 4)), 1.0), "`a` must be a pair"),
    (lambda: ft.convolve(np.ones(4), np.ones((2, 2))), "same number of dimensions"),
    (lambda: ft.convolve(np.ones(4), np.ones(2), "valid"), "`mode` must be one of"),
    (lambda: ft.convolve(np.ones(2), np.ones(4), "circular"), "must not be larger"),
    (lambda: ft.correlate(np.ones(4), [[[1.0]]]), "`g` must be 1-D or 2-D"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

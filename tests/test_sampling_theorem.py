"""Spectral replication, reconstruction and aliasing (§2.2.6) against closed forms and scipy."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import signal

import cvlib
from cvlib.sampling import theorem as st_


def test_dtft_of_samples_equals_replicated_spectrum():
    W = 0.8  # f = W sinc^2(W x) <-> tri(u / W)
    F = lambda u: np.clip(1 - np.abs(u) / W, 0, None)
    for x0 in (0.5, 1.0):
        n = np.arange(-20000, 20001)
        f = W * np.sinc(W * n * x0) ** 2
        u = np.linspace(-2, 2, 41)
        got = st_.dtft(f, x0, u, n0=-20000).real
        assert np.allclose(got, st_.replicate_spectrum(F, u, x0, 8), atol=1e-3)


def test_reconstruction_recovers_bandlimited_spectrum_and_not_aliased_one():
    x0 = 0.5
    u = np.linspace(-1.5, 1.5, 301)
    narrow = lambda s: np.clip(1 - np.abs(s) / (0.8 / (2 * x0)), 0, None)
    wide = lambda s: np.clip(1 - np.abs(s) / (1.6 / (2 * x0)), 0, None)
    assert np.allclose(st_.reconstructed_spectrum(narrow, u, x0), narrow(u))
    assert np.abs(st_.reconstructed_spectrum(wide, u, x0) - wide(u)).max() > 0.3
    # the printed (2.46) without x0 is off by the factor 1/x0 = 2
    printed = st_.replicate_spectrum(narrow, u, x0) * st_.ideal_lowpass(u, x0)
    assert np.allclose(printed, narrow(u) / x0)


def test_sinc_interpolation_of_bandlimited_signal():
    x0 = 0.25
    f = lambda x: np.cos(2 * np.pi * 0.7 * x) + 0.5 * np.sin(2 * np.pi * 1.3 * x + 0.2)
    n = np.arange(-4000, 4001)
    x = np.linspace(-2, 2, 57)
    got = st_.sinc_interpolate(f(n * x0), x0, x, offset=-4000 * x0)
    assert np.allclose(got, f(x), atol=2e-3)


@pytest.mark.parametrize("n, n_out", [(16, 64), (15, 60), (40, 400)])
def test_fft_interpolate_matches_scipy_resample(n, n_out):
    rng = np.random.default_rng(n)
    t = np.arange(n) / n
    f = sum(rng.normal() * np.cos(2 * np.pi * k * t + rng.normal()) for k in range(n // 2))
    assert np.allclose(st_.fft_interpolate(f, n_out), signal.resample(f, n_out), atol=1e-12)


@settings(max_examples=50, deadline=None)
@given(u=st.floats(0, 5), us=st.floats(0.5, 3))
def test_alias_frequency_samples_coincide(u, us):
    ua = st_.alias_frequency(u, us)
    assert 0 <= ua <= us / 2 + 1e-12
    n = np.arange(50)
    assert np.allclose(np.cos(2 * np.pi * u * n / us), np.cos(2 * np.pi * ua * n / us), atol=1e-7)


def test_preblur_lowers_energy_above_new_nyquist():
    from cvlib import sampling
    zp = cvlib.data.zone_plate(size=256)
    from scipy import ndimage
    raw, blurred = zp, ndimage.gaussian_filter(zp, 1.5)
    assert st_.energy_above(blurred, 0.125) < 0.2 * st_.energy_above(raw, 0.125)
    # and decimating the blurred plate leaves less spurious low-frequency moire
    dec_raw = sampling.downsample(zp, 4, "decimate")
    dec_blur = sampling.downsample(zp, 4, "decimate", prefilter="gaussian")
    ref = sampling.downsample(zp, 4, "mean")
    assert np.abs(dec_blur - ref).mean() < np.abs(dec_raw - ref).mean()


@pytest.mark.parametrize("call, match", [
    (lambda: st_.replicate_spectrum(1.0, [0.0], 1.0), "`F` must be a function"),
    (lambda: st_.replicate_spectrum(np.cos, [0.0], 1.0, -1), "`n_copies` must be >= 0"),
    (lambda: st_.ideal_lowpass([0.0], 0), "`x0` must be > 0"),
    (lambda: st_.reconstructed_spectrum(np.cos, "u", 1.0), "`u` must be an array"),
    (lambda: st_.dtft(np.ones((2, 2)), 1.0, [0.0]), "`samples` must be 1-D"),
    (lambda: st_.dtft([1.0], 1.0, [0.0], n0=0.5), "`n0` must be an integer"),
    (lambda: st_.sinc_interpolate([1.0], -1, [0.0]), "`x0` must be > 0"),
    (lambda: st_.fft_interpolate([1.0, 2.0, 3.0], 2), "`n_out` must be >= 3"),
    (lambda: st_.alias_frequency([1.0], 0), "`us` must be > 0"),
    (lambda: st_.energy_above(np.ones((4, 4)), 1.0), "`cutoff` must be in"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

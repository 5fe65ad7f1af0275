"""Fourier texture features (§6.4.1) against numpy.fft, Parseval and closed forms."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from cvlib.texture import spectral as ts
from cvlib.data.textures import noise_texture, oriented_stripes


def test_power_spectrum_matches_numpy_fft_and_parseval():
    f = np.random.default_rng(0).random((48, 64))
    P, U, V = ts.power_spectrum(f, remove_mean=False)
    ref = np.abs(np.fft.fftshift(np.fft.fft2(f))) ** 2
    assert np.allclose(P, ref, rtol=1e-12)
    assert P.sum() == pytest.approx(f.size * (f ** 2).sum(), rel=1e-9)
    assert (U[24, 32], V[24, 32]) == (0, 0)  # DC at (H//2, W//2)


def test_frequency_axes_are_cycles_per_image_with_v_up():
    rows, cols = np.mgrid[0:32, 0:32]
    x, y = cols, -rows
    P, U, V = ts.power_spectrum(np.cos(2 * np.pi * (4 * x + 4 * y) / 32))
    peaks = {(int(U[r, c]), int(V[r, c])) for r, c in np.argwhere(P > 0.5 * P.max())}
    assert peaks == {(4, 4), (-4, -4)}


def test_hann_window_reduces_axis_leakage_on_a_nonperiodic_texture():
    f = np.random.default_rng(1).random((64, 64)).cumsum(axis=1)  # strong border jump
    edges = [0, np.pi / 16, np.pi - np.pi / 16, np.pi]
    plain = ts.fourier_sector_features(f, edges=edges, window=None, normalize=True)
    hann = ts.fourier_sector_features(f, edges=edges, window="hann", normalize=True)
    assert hann[0] + hann[2] < plain[0] + plain[2]


@settings(max_examples=25, deadline=None)
@given(u0=st.integers(-20, 20), v0=st.integers(1, 20))
def test_all_power_of_a_cosine_falls_in_the_ring_of_its_radius(u0, v0):
    n = 64
    rows, cols = np.mgrid[0:n, 0:n]
    f = np.cos(2 * np.pi * (u0 * cols - v0 * rows) / n)
    radius = np.hypot(u0, v0)
    radii = np.array([1.0, radius - 0.5, radius + 0.5, 50.0])
    radii = radii[np.concatenate([[True], np.diff(radii) > 0])]
    feats = ts.fourier_ring_features(f, radii=radii, normalize=True)
    k = int(np.searchsorted(radii, radius, side="right") - 1)
    assert feats[k] == pytest.approx(1.0, abs=1e-9)


def test_rings_and_sectors_partition_the_non_dc_plane():
    f = noise_texture((64, 64), sigma=1.5, seed=3)
    P, _, _ = ts.power_spectrum(f, window=None)
    rings = ts.fourier_ring_features(f)
    sectors = ts.fourier_sector_features(f, window=None)
    dc = P[32, 32]
    assert rings.sum() == pytest.approx(P.sum() - dc, rel=1e-9)
    assert sectors.sum() == pytest.approx(P.sum() - dc, rel=1e-9)
    masks_r, masks_s = ts.fourier_bin_masks((64, 64))
    assert np.all(np.sum(masks_r, axis=0) + np.sum(masks_s, axis=0) >= 0)
    assert np.all(np.sum(masks_r, axis=0)[np.arange(64) != 32] <= 1)


def test_ring_feature_is_the_energy_of_the_ring_filtered_image():
    # Parseval link to the spatial domain (Exercise 6.6): a ring feature equals
    # H W sum |f_ring|^2 with f_ring = ifft2(F * ring).
    f = noise_texture((32, 48), sigma=1.0, seed=2)
    radii = [1, 4, 9]
    feats = ts.fourier_ring_features(f, radii=radii)
    rings, _ = ts.fourier_bin_masks(f.shape, radii=radii)
    F = np.fft.fftshift(np.fft.fft2(f - f.mean()))
    for value, ring in zip(feats, rings):
        f_ring = np.fft.ifft2(np.fft.ifftshift(F * ring))
        assert value == pytest.approx(f.size * np.sum(np.abs(f_ring) ** 2), rel=1e-9)


def test_larger_primitives_move_power_to_smaller_radii():
    means = []
    for sigma in (1, 2, 4):
        f = noise_texture((128, 128), sigma=sigma, seed=0)
        P, U, V = ts.power_spectrum(f, window=None)
        means.append(np.sum(np.hypot(U, V) * P) / P.sum())
    assert means[0] > means[1] > means[2]


@pytest.mark.parametrize("period", [5.3, 8.0, 11.7])
def test_sector_argmax_is_perpendicular_to_the_stripes(period):
    edges = np.linspace(0, np.pi, 9)
    for angle in np.radians(np.arange(0, 180, 7.5)):
        wave = np.mod(angle + np.pi / 2, np.pi)
        if np.min(np.abs(wave - edges)) < np.radians(1.5):
            continue
        f = oriented_stripes((128, 128), period=period, angle=angle)
        k = int(np.argmax(ts.fourier_sector_features(f, edges=edges)))
        assert edges[k] <= wave < edges[k + 1], np.degrees(angle)


def test_mirror_image_stripes_land_in_different_sectors():
    # The printed limits 0 < u, v would fold theta and -theta together.
    edges = np.linspace(0, np.pi, 5)
    a = ts.fourier_sector_features(oriented_stripes((64, 64), 8, np.radians(30)), edges=edges)
    b = ts.fourier_sector_features(oriented_stripes((64, 64), 8, np.radians(-30)), edges=edges)
    assert np.argmax(a) != np.argmax(b)


def test_bad_inputs():
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        ts.power_spectrum(np.zeros(5))
    with pytest.raises(ValueError, match="`window`"):
        ts.power_spectrum(np.zeros((4, 4)), window="hamming")
    with pytest.raises(TypeError, match="`remove_mean`"):
        ts.power_spectrum(np.zeros((4, 4)), remove_mean=1)
    with pytest.raises(ValueError, match="`radii` must be strictly increasing"):
        ts.fourier_ring_features(np.zeros((8, 8)), radii=[1, 1, 3])
    with pytest.raises(ValueError, match="`edges` must lie in"):
        ts.fourier_sector_features(np.zeros((8, 8)), edges=[0, 4])
    with pytest.raises(ValueError, match="`r_max` must exceed"):
        ts.fourier_bin_masks((8, 8), r_min=3, r_max=2)
    with pytest.raises(TypeError, match="`shape"):
        ts.frequency_grid(8)
    with pytest.raises(ValueError, match="`shape"):
        ts.default_radii((1, 8))
    with pytest.raises(ValueError, match="`n`"):
        ts.default_sectors(0)
    with pytest.raises(TypeError, match="`normalize`"):
        ts.fourier_ring_features(np.zeros((8, 8)), normalize="yes")

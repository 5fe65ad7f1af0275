"""Laws' masks and texture energy (§6.4.1, Figs. 6.19-6.20) against closed forms and scipy."""
import numpy as np
import pytest
from scipy import ndimage as ndi
from skimage import exposure

import cvlib
from cvlib.texture import laws as tl

# The four matrices as printed in Fig. 6.19 (transcribed from the book, not computed).
PRINTED_FIG_6_19 = [
    [[-1, -4, -6, -4, -1], [-2, -8, -12, -8, -2], [0, 0, 0, 0, 0], [2, 8, 12, 8, 2],
     [1, 4, 6, 4, 1]],
    [[1, -4, 6, -4, 1], [-4, 16, -24, 16, -4], [6, -24, 36, -24, 6], [-4, 16, -24, 16, -4],
     [1, -4, 6, -4, 1]],
    [[-1, 0, 2, 0, -1], [-2, 0, 4, 0, -2], [0, 0, 0, 0, 0], [2, 0, -4, 0, 2],
     [1, 0, -2, 0, 1]],
    [[-1, 0, 2, 0, -1], [-4, 0, 8, 0, -4], [-6, 0, 12, 0, -6], [-4, 0, 8, 0, -4],
     [-1, 0, 2, 0, -1]],
]


def test_fig_6_19_masks_are_the_printed_matrices_with_the_sign_of_the_third_flipped():
    signs = [1, 1, -1, 1]
    for name, sign, printed in zip(tl.LAWS_FIG_6_19, signs, PRINTED_FIG_6_19):
        assert np.array_equal(sign * tl.laws_mask(name), np.array(printed)), name


def test_vectors_come_from_the_three_vectors_by_convolution():
    L3, E3, S3 = np.array([1, 2, 1]), np.array([-1, 0, 1]), np.array([-1, 2, -1])
    V = tl.LAWS_VECTORS
    assert np.array_equal(V["L5"], np.convolve(L3, L3))
    assert np.array_equal(V["E5"], np.convolve(L3, E3))
    assert np.array_equal(V["S5"], np.convolve(L3, S3))
    assert np.array_equal(V["R5"], np.convolve(S3, S3))
    assert np.array_equal(V["W5"], -np.convolve(E3, S3))


def test_zero_sums_and_frobenius_norms():
    sq = {"L5": 70, "E5": 10, "S5": 6, "W5": 10, "R5": 70}
    for name, h in tl.laws_bank().items():
        if name != "L5L5":
            assert h.sum() == 0, name
        assert np.sum(h ** 2) == sq[name[:2]] * sq[name[2:]]
    assert len(tl.LAWS_ZERO_SUM) == 24


def test_one_d_spectra_have_the_closed_forms_and_2d_is_separable():
    w = np.linspace(0, np.pi, 97)
    k = np.arange(5)
    H = {n: np.abs(np.exp(-1j * np.outer(w, k)) @ vec) for n, vec in tl.LAWS_VECTORS.items()}
    assert np.allclose(H["L5"], 16 * np.cos(w / 2) ** 4, atol=1e-12)
    assert np.allclose(H["E5"], 2 * np.abs(np.sin(w)) * (2 + 2 * np.cos(w)), atol=1e-12)
    assert np.allclose(H["S5"], 4 * np.sin(w) ** 2, atol=1e-12)
    assert np.allclose(H["R5"], 16 * np.sin(w / 2) ** 4, atol=1e-12)
    assert np.allclose(H["W5"], 2 * np.abs(np.sin(w)) * (2 - 2 * np.cos(w)), atol=1e-12)
    n = 32
    H2 = np.abs(np.fft.fft2(tl.laws_mask("E5S5"), (n, n)))
    h_rows = np.abs(np.fft.fft(tl.LAWS_VECTORS["E5"], n))
    h_cols = np.abs(np.fft.fft(tl.LAWS_VECTORS["S5"], n))
    assert np.allclose(H2, np.outer(h_rows, h_cols), atol=1e-12)


@pytest.mark.parametrize("sigma", [1.0, 0.1])
def test_energy_of_white_noise_is_sigma_times_norm_times_sqrt_2_over_pi(sigma):
    f = np.random.default_rng(0).normal(0, sigma, (256, 256))
    E = tl.laws_energy(f, preprocess=None)
    for k, name in enumerate(tl.LAWS_FIG_6_19):
        predicted = sigma * np.linalg.norm(tl.laws_mask(name)) * np.sqrt(2 / np.pi)
        assert E[..., k].mean() == pytest.approx(predicted, rel=0.03), name


def test_constant_image_has_zero_energy_for_zero_sum_masks():
    E = tl.laws_energy(np.full((32, 32), 0.7), masks=tl.LAWS_ZERO_SUM, preprocess=None)
    assert np.abs(E).max() < 1e-12


def test_e5l5_sees_horizontal_stripes_not_vertical_ones():
    stripes = np.cos(2 * np.pi * np.arange(64) / 4)
    horizontal = np.repeat(stripes[:, None], 64, axis=1)
    e_h = tl.laws_energy(horizontal, masks="E5L5", preprocess=None)[16:48, 16:48].mean()
    e_v = tl.laws_energy(horizontal.T, masks="E5L5", preprocess=None)[16:48, 16:48].mean()
    assert e_h > 10 * max(e_v, 1e-12)


def test_energy_step_is_convolution_then_uniform_filter():
    f = np.random.default_rng(2).random((40, 50))
    E = tl.laws_energy(f, masks=("R5R5",), window=7, preprocess=None)[..., 0]
    ref = ndi.uniform_filter(np.abs(ndi.convolve(f, tl.laws_mask("R5R5").astype(float))), 7)
    assert np.allclose(E, ref, atol=1e-12)


def test_equalize_matches_skimage_on_float_and_integer_images():
    grass = cvlib.data.grass()[:128, :128]
    assert np.allclose(tl.equalize(grass / 255.0), exposure.equalize_hist(grass / 255.0),
                       atol=1e-12)
    assert np.allclose(tl.equalize(grass), exposure.equalize_hist(grass), atol=1e-7)


def test_local_mean_and_l5l5_normalisation_options():
    f = np.random.default_rng(3).random((32, 32))
    a = tl.laws_energy(f * 10, preprocess="local_mean", normalize_by="L5L5")
    b = tl.laws_energy(f, preprocess="local_mean", normalize_by="L5L5")
    assert np.allclose(a, b)  # contrast invariant


def test_classify_pixels_with_masks_and_with_samples():
    rng = np.random.default_rng(4)
    feats = np.concatenate([rng.normal(0, 0.1, (10, 10, 2)), rng.normal(3, 0.1, (10, 10, 2))],
                           axis=1)
    truth = np.repeat([[1] * 10 + [2] * 10], 10, axis=0)
    train = {1: np.zeros((10, 20), bool), 2: np.zeros((10, 20), bool)}
    train[1][:3, :3] = True
    train[2][:3, -3:] = True
    assert np.array_equal(tl.classify_pixels(feats, train), truth)
    X = feats[:3, [0, 19]].reshape(-1, 2)
    y = np.tile([1, 2], 3)
    assert np.array_equal(tl.classify_pixels(feats, (X, y), method="1nn"), truth)


@pytest.mark.parametrize("seed", [1, 3])
def test_fig_6_20_accuracy_has_a_floor_on_natural_and_synthetic_tiles(seed):
    # Fig. 6.20 with the book's setting (the four masks of Fig. 6.19, window 15), scored
    # against the composite's true labels away from tile boundaries. Measured over seeds 0-4:
    # all tiles 0.836-0.871, natural (brick, grass, gravel) 0.589-0.677, synthetic 0.984-0.991.
    comp = cvlib.data.brodatz_composite(seed=seed)
    masks, w = cvlib.texture.LAWS_FIG_6_19, 15
    energy = cvlib.texture.laws_energy(comp["image"], masks, w, preprocess=None)
    pred = cvlib.texture.classify_pixels(
        energy, cvlib.texture.laws_training_samples(comp["train"], masks, w))
    inner = cvlib.texture.interior_mask(comp["labels"], margin=w // 2)
    hit = pred == comp["labels"]
    natural = np.isin(comp["labels"], [comp["names"].index(n) + 1
                                       for n in ("brick", "grass", "gravel")])
    assert hit[inner].mean() > 0.80
    assert hit[inner & natural].mean() > 0.55
    assert hit[inner & ~natural].mean() > 0.95
    assert np.mean(pred[inner] == np.roll(comp["labels"], 128, axis=1)[inner]) < 0.3


def test_interior_mask_excludes_boundaries_and_border():
    lab = np.repeat([[1] * 8 + [2] * 8], 16, axis=0)
    m = tl.interior_mask(lab, margin=2)
    assert m[8, 2:6].all() and m[8, 10:14].all()
    assert not m[8, 6:10].any() and not m[0].any() and not m[:, 0].any()


def test_bad_inputs():
    with pytest.raises(ValueError, match="`name`"):
        tl.laws_mask("L5")
    with pytest.raises(TypeError, match="`name`"):
        tl.laws_mask(5)
    with pytest.raises(ValueError, match="`name`"):
        tl.laws_bank(["E5Q5"])
    with pytest.raises(ValueError, match="`window` must be odd"):
        tl.laws_energy(np.zeros((16, 16)), window=14)
    with pytest.raises(ValueError, match="`preprocess`"):
        tl.laws_energy(np.zeros((16, 16)), preprocess="sharpen")
    with pytest.raises(ValueError, match="`f` must be at least"):
        tl.laws_energy(np.zeros((3, 16)))
    with pytest.raises(ValueError, match="`normalize_by`"):
        tl.laws_energy(np.zeros((16, 16)), normalize_by="E5E5")
    with pytest.raises(ValueError, match="`boundary`"):
        tl.laws_energy(np.zeros((16, 16)), boundary="edge")
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        tl.equalize(np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match="`features` must be 3-D"):
        tl.classify_pixels(np.zeros((4, 4)), {1: np.ones((4, 4), bool)})
    with pytest.raises(TypeError, match="`train`"):
        tl.classify_pixels(np.zeros((4, 4, 1)), [1, 2])
    with pytest.raises(ValueError, match="same shape"):
        tl.classify_pixels(np.zeros((4, 4, 1)), {1: np.ones((3, 4), bool)})
    with pytest.raises(TypeError, match="`labels`"):
        tl.interior_mask(np.zeros((4, 4)))

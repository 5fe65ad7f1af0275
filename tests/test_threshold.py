"""cvlib.threshold (§5.3): valleys, Otsu, two-normal fits, Chow-Kaneko, high-pass."""
import numpy as np
import pytest
import skimage.exposure
import skimage.filters
from scipy.optimize import minimize_scalar
from scipy.stats import norm

import cvlib
from cvlib import threshold as T


def mixture_samples(n, weights, means, sds, seed=0):
    rng = np.random.default_rng(seed)
    k = rng.choice(len(weights), n, p=weights)
    return rng.normal(np.take(means, k), np.take(sds, k))


def true_root(pi, mu, sd):
    g = lambda t: pi[0] * norm.pdf(t, mu[0], sd[0]) - pi[1] * norm.pdf(t, mu[1], sd[1])
    from scipy.optimize import brentq
    return brentq(g, mu[0], mu[1])


# --- histograms and the valley -----------------------------------------------------------------

@pytest.mark.parametrize("name", ["camera", "coins", "moon"])
def test_histogram_matches_skimage(name):
    img = cvlib.data.load(name)
    counts, centers = T.histogram(img)
    ref_counts, ref_centers = skimage.exposure.histogram(img)
    assert np.array_equal(counts, ref_counts) and np.array_equal(centers, ref_centers)
    f = img / 255.0
    counts, centers = T.histogram(f, 64)
    ref_counts, ref_centers = skimage.exposure.histogram(f, 64)
    assert np.array_equal(counts, ref_counts) and np.allclose(centers, ref_centers)


@pytest.mark.parametrize("name", ["camera", "coins"])
def test_valley_matches_skimage_threshold_minimum(name):
    img = cvlib.data.load(name)
    t = T.valley(img)
    assert abs(t - skimage.filters.threshold_minimum(img)) <= 2


def test_valley_on_the_bimodal_scene_and_gaussian_smoothing():
    f = np.round(cvlib.data.bimodal_scene()["image"]).astype(np.uint8)
    ref = skimage.filters.threshold_minimum(f)
    assert abs(T.valley(f) - ref) <= 2
    assert abs(T.valley(f, smooth="gaussian", sigma=4) - ref) <= 6
    mask = cvlib.data.bimodal_scene()["mask"]
    assert np.mean(T.apply(f, T.valley(f)) == mask) > 0.97


def test_valley_raises_when_there_is_no_valley():
    with pytest.raises(ValueError, match="peak"):
        x = np.arange(256.0)                            # an exact unimodal histogram
        T.valley((np.round(1e4 * norm.pdf(x, 128, 20)), x))
    with pytest.raises(ValueError, match="not bimodal"):
        T.valley(np.r_[mixture_samples(5000, [0.3, 0.4, 0.3], [30, 120, 200], [4, 4, 4])],
                 max_iter=1)


@pytest.mark.parametrize("name", ["camera", "coins", "page"])
def test_otsu_matches_skimage(name):
    img = cvlib.data.load(name)
    assert T.otsu(img) == skimage.filters.threshold_otsu(img)


def test_apply_is_strict():
    f = np.array([1.0, 2.0, 3.0])
    assert T.apply(f, 2.0).tolist() == [False, False, True]
    assert T.apply(f, np.array([0.0, 2.0, 3.0])).tolist() == [True, False, False]


# --- histogram_modes (Exercise 5.3) -------------------------------------------------------------

def test_histogram_modes_three_gaussians():
    x = mixture_samples(100_000, [0.3, 0.4, 0.3], [50, 120, 200], [10, 15, 12])
    hist, _ = np.histogram(x, 256, (0, 256))
    peaks, valleys = T.histogram_modes(hist)
    assert len(peaks) == 3 and np.all(np.abs(peaks - [50, 120, 200]) <= 3)
    density = lambda t: sum(w * norm.pdf(t, m, s) for w, m, s in
                            zip([0.3, 0.4, 0.3], [50, 120, 200], [10, 15, 12]))
    minima = [minimize_scalar(density, bounds=b, method="bounded").x for b in [(50, 120),
                                                                              (120, 200)]]
    assert len(valleys) == 2 and np.all(np.abs(valleys + 0.5 - minima) <= 4)


def test_histogram_modes_single_bimodal_and_flat():
    hist, _ = np.histogram(np.random.default_rng(0).normal(128, 20, 100_000), 256, (0, 256))
    peaks, valleys = T.histogram_modes(hist)
    assert len(peaks) == 1 and len(valleys) == 0
    x = mixture_samples(200_000, [0.4, 0.6], [80, 160], [12, 20])
    hist, edges = np.histogram(x, 256, (0, 256))
    centers = (edges[:-1] + edges[1:]) / 2
    peaks, valleys = T.histogram_modes(hist)
    ref = skimage.filters.threshold_minimum(hist=(hist, centers))
    assert len(valleys) == 1 and abs(centers[valleys[0]] - ref) <= 3
    assert T.histogram_modes(np.full(256, 100))[0].size == 0


def test_histogram_modes_finds_a_mode_in_the_first_bin():
    hist = np.r_[100, 60, 20, 5, np.zeros(20), 10, 40, 10]
    assert T.histogram_modes(hist, smooth_sigma=0)[0].tolist() == [0, 25]


# --- two normals ------------------------------------------------------------------------------

def test_fit_two_gaussians_recovers_the_mixture():
    pi, mu, sd = [0.4, 0.6], [80, 160], [12, 20]
    x = np.clip(mixture_samples(200_000, pi, mu, sd), 0, 255)
    hist, edges = np.histogram(x, 256, (0, 256))
    centers = (edges[:-1] + edges[1:]) / 2
    fit = T.fit_two_gaussians(hist, centers)
    for key, truth in (("pi", pi), ("mu", mu), ("sigma", sd)):
        assert np.allclose(fit[key], truth, rtol=0.02), key
    t, params, ok = T.gaussian_mixture_threshold((hist, centers))
    assert ok and abs(t - true_root(pi, mu, sd)) <= 1.5
    assert params["sep"] > 2 and params["valley_ratio"] < 0.2


def test_a_single_normal_is_not_bimodal():
    x = np.random.default_rng(0).normal(128, 20, 200_000)
    hist, edges = np.histogram(x, 256, (0, 256))
    t, params, ok = T.gaussian_mixture_threshold((hist, (edges[:-1] + edges[1:]) / 2))
    assert not ok


def test_crossing_is_linear_for_equal_spreads():
    t, _, _ = T.gaussian_mixture_threshold(
        (np.round(1000 * (norm.pdf(np.arange(200.0), 50, 10) + norm.pdf(np.arange(200.0), 150,
                                                                         10))),
         np.arange(200.0)))
    assert abs(t - 100) < 0.5


# --- a varying background ---------------------------------------------------------------------

@pytest.mark.parametrize("seed", [0, 1, 2])
def test_chow_kaneko_beats_a_global_threshold_on_a_ramp(seed):
    scene = cvlib.data.ramp_disks(seed=seed)
    f, truth = scene["image"], scene["mask"]
    global_error = np.mean((f > skimage.filters.threshold_otsu(f)) != truth)
    T_map, mask, info = T.chow_kaneko(f)
    assert global_error > 0.10
    assert np.mean(mask != truth) < 0.02
    local = f > skimage.filters.threshold_local(f, block_size=51, offset=-0.05)
    assert np.mean(local != truth) < 0.05                    # context, not equality
    assert info["bimodal"].any() and not info["bimodal"].all()


def test_chow_kaneko_block_mode_is_piecewise_constant():
    scene = cvlib.data.ramp_disks(seed=0)
    T_map, mask, info = T.chow_kaneko(scene["image"], interp="block", overlap=0.0)
    tiles = T_map.reshape(8, 32, 8, 32)
    assert np.all(tiles.max(axis=(1, 3)) == tiles.min(axis=(1, 3)))
    assert np.allclose(tiles[:, 0, :, 0], info["thresholds"])
    T_near, _, _ = T.chow_kaneko(scene["image"], fill="nearest")
    assert np.mean((scene["image"] > T_near) != scene["mask"]) < 0.02


@pytest.mark.parametrize("block, overlap, image", [(32, 0.75, "page"), (16, 0.5, "page"),
                                                    (24, 0.25, "ramp"), (8, 0.0, "noise")])
def test_chow_kaneko_batched_fits_equal_one_fit_per_subimage(block, overlap, image):
    """The stacked fits (cvlib.threshold.tiles) against gaussian_mixture_threshold called on
    each subimage, as chow_kaneko did before: the same thresholds and decisions."""
    from cvlib.threshold.varying import _tile_starts
    f = {"page": lambda: 255.0 - cvlib.data.page(),
         "ramp": lambda: cvlib.data.ramp_disks(seed=1)["image"],
         "noise": lambda: np.random.default_rng(3).integers(0, 4, (40, 56)).astype(float)}[image]()
    T_map, mask, info = T.chow_kaneko(f, block=(block, block), overlap=overlap)
    stride = max(1, int(round(block * (1 - overlap))))
    rows, cols = (_tile_starts(n, block, stride) for n in f.shape)
    plain_T, plain_ok = np.zeros((len(rows), len(cols))), np.zeros((len(rows), len(cols)), bool)
    for a, r0 in enumerate(rows):
        for b, c0 in enumerate(cols):
            tile = f[r0:r0 + block, c0:c0 + block]
            if np.ptp(tile) == 0:
                continue
            try:
                plain_T[a, b], _, plain_ok[a, b] = T.gaussian_mixture_threshold(tile, 64)
            except ValueError:
                pass
    assert np.array_equal(info["bimodal"], plain_ok)
    assert plain_ok.any() and (image != "page" or not plain_ok.all())   # the page: both kinds
    np.testing.assert_allclose(info["thresholds"][plain_ok], plain_T[plain_ok], rtol=1e-12)


def test_chow_kaneko_one_fit_at_a_time_when_the_split_is_fixed():
    scene = cvlib.data.ramp_disks(seed=0)
    fixed = T.chow_kaneko(scene["image"], split=float(np.median(scene["image"])))[2]
    plain = T.gaussian_mixture_threshold(scene["image"][:32, :32], 64,
                                         split=float(np.median(scene["image"])))
    assert fixed["bimodal"][0, 0] == plain[2]
    if plain[2]:
        assert fixed["thresholds"][0, 0] == pytest.approx(plain[0], rel=1e-12)


def test_highpass_threshold_on_the_ramp_and_on_a_flat_background():
    scene = cvlib.data.ramp_disks(seed=0)
    for method in ("valley", "otsu"):
        mask, t, g = T.highpass_threshold(scene["image"], sigma=32, method=method)
        assert np.mean(mask != scene["mask"]) < 0.03
    flat = scene["image"] - 0.5 * np.arange(256)[None, :] / 256
    mask, _, _ = T.highpass_threshold(flat, sigma=32, method="otsu")
    direct = flat > T.otsu(flat)
    assert np.mean(mask != direct) < 0.005


# --- bad input --------------------------------------------------------------------------------

def test_bad_input():
    with pytest.raises(ValueError, match="`nbins` must be >= 2"):
        T.histogram(np.ones(3), 1)
    with pytest.raises(ValueError, match="`range` must be increasing"):
        T.histogram(np.ones(3), 8, range=(1, 0))
    with pytest.raises(ValueError, match="`hist` must be 1-D"):
        T.histogram_modes(np.ones((2, 2)))
    with pytest.raises(ValueError, match="`min_prominence` must be in"):
        T.histogram_modes(np.ones(5), min_prominence=2)
    with pytest.raises(ValueError, match="`smooth` must be one of"):
        T.valley(np.ones(5), smooth="box")
    with pytest.raises(TypeError, match="`f` must be an array"):
        T.otsu("camera")
    with pytest.raises(ValueError, match="`f` and `T` must have the same shape"):
        T.apply(np.ones(3), np.ones(2))
    with pytest.raises(ValueError, match="`hist` must hold non-negative counts"):
        T.fit_two_gaussians(-np.ones(4), np.arange(4.0))
    with pytest.raises(ValueError, match="at least two non-empty bins"):
        T.fit_two_gaussians(np.r_[0, 5, 0], np.arange(3.0))
    with pytest.raises(ValueError, match="`hist` and `bin_centers` must have the same shape"):
        T.fit_two_gaussians(np.ones(4), np.arange(3.0))
    with pytest.raises(ValueError, match="`min_weight` must be in"):
        T.gaussian_mixture_threshold(np.ones((4, 4)), min_weight=0.7)
    with pytest.raises(ValueError, match="`block` must fit"):
        T.chow_kaneko(np.ones((16, 16)), block=(32, 32))
    with pytest.raises(ValueError, match="`overlap` must be in"):
        T.chow_kaneko(np.ones((64, 64)), overlap=1.0)
    with pytest.raises(ValueError, match="no subimage of `f` has a bimodal"):
        T.chow_kaneko(np.random.default_rng(0).normal(0, 1, (64, 64)))
    with pytest.raises(ValueError, match="`method` must be one of"):
        T.highpass_threshold(np.ones((8, 8)), method="mean")
    with pytest.raises(ValueError, match="`sigma` must be > 0"):
        T.highpass_threshold(np.ones((8, 8)), sigma=0)


# --- §5.3.1: recursive splitting (Algorithm 5.2) and the 3-D histogram -------------------------

def iou_matches(truth, pred):
    """For each true region, the best IoU of any predicted region."""
    out = []
    for t in np.unique(truth):
        a = truth == t
        out.append(max(np.sum(a & (pred == p)) / np.sum(a | (pred == p)) for p in np.unique(pred)))
    return np.array(out)


@pytest.mark.parametrize("seed", [0, 1])
def test_ohlander_recovers_the_road_scene(seed):
    from skimage.measure import label
    from skimage.metrics import adapted_rand_error
    scene = cvlib.data.color_scene(seed=seed)
    labels, log = T.ohlander(scene["image"], return_tree=True)
    truth = label(scene["labels"], connectivity=1)   # GRASS lies on both sides of the road
    assert adapted_rand_error(truth, labels)[0] <= 0.05
    assert np.all(iou_matches(truth, labels) >= 0.9)
    assert len(log) >= 2 and all(e["pieces"] >= 2 for e in log)
    assert labels.min() == 1


def test_ohlander_needs_recursion_on_the_quadrants():
    from skimage.metrics import adapted_rand_error
    scene = cvlib.data.color_scene(variant="quadrants")
    labels, log = T.ohlander(scene["image"], return_tree=True)
    assert labels.max() == 4 and adapted_rand_error(scene["labels"], labels)[0] <= 0.01
    assert len(log) >= 2            # one threshold cannot isolate a quadrant in every channel


def test_ohlander_largest_keeps_one_piece_per_split():
    scene = cvlib.data.color_scene()
    labels, log = T.ohlander(scene["image"], keep="largest", return_tree=True)
    assert all(e["pieces"] == 2 for e in log)
    assert labels.min() == 1


def test_colour_features_against_skimage_and_closed_forms():
    import skimage.color
    rgb = np.random.default_rng(0).random((8, 8, 3))
    f = T.colour_features(rgb)
    assert np.allclose(f["I"], rgb.mean(-1))
    assert np.allclose(f["Y"], skimage.color.rgb2yiq(rgb)[..., 0])
    ok = np.isfinite(f["H"])
    # hue by the arccos form of the IHS model (Ballard & Brown §2.2.5)
    r, g, b = np.moveaxis(rgb, -1, 0)
    theta = np.degrees(np.arccos(0.5 * ((r - g) + (r - b)) /
                                 np.sqrt((r - g) ** 2 + (r - b) * (g - b))))
    hue = np.where(b <= g, theta, 360 - theta)
    assert np.allclose(f["H"][ok], hue[ok], atol=1e-6)
    grey = T.colour_features(np.full((2, 2, 3), 0.4))
    assert np.all(np.isnan(grey["H"])) and np.allclose(grey["S"], 0)


def test_histogram3d_separates_what_1d_histograms_merge():
    from skimage.metrics import adapted_rand_error
    from scipy.signal import find_peaks
    scene = cvlib.data.color_scene(variant="quadrants")
    rgb = scene["image"]
    for c in range(3):
        h, _ = np.histogram(rgb[..., c], 64, (0, 1))
        assert len(find_peaks(np.r_[0, h, 0], prominence=0.05 * h.max())[0]) == 2
    labels, peaks, hist = T.histogram3d_segment(rgb)
    assert len(peaks) == 4 and adapted_rand_error(scene["labels"], labels)[0] <= 0.02
    assert hist.shape == (16, 16, 16)
    conn, _, _ = T.histogram3d_segment(rgb, connected=True)
    assert conn.max() >= 4


def test_recursive_bad_input():
    with pytest.raises(ValueError, match="`rgb` must have 3 channels"):
        T.ohlander(np.zeros((8, 8, 4)))
    with pytest.raises(ValueError, match="`features` must be one of"):
        T.colour_features(np.zeros((4, 4, 3)), features=("R", "X"))
    with pytest.raises(ValueError, match="`keep` must be one of"):
        T.ohlander(np.zeros((8, 8, 3)), keep="all")
    with pytest.raises(ValueError, match="`min_area` must be >= 1"):
        T.ohlander(np.zeros((8, 8, 3)), min_area=0)
    with pytest.raises(ValueError, match="no histogram mode reaches"):
        T.histogram3d_segment(np.zeros((4, 4, 3)), min_count=1000)
    with pytest.raises(ValueError, match="`rgb` must be 3-D"):
        T.histogram3d_segment(np.zeros((4, 4)))


# --- §5.3.2: hierarchical refinement ------------------------------------------------------------

@pytest.mark.parametrize("method", ["minimum", "otsu"])
def test_hierarchical_refinement_on_coins_matches_direct_thresholding(method):
    from scipy import ndimage as ndi
    from skimage.segmentation import find_boundaries
    coins = cvlib.data.coins().astype(float)
    t = getattr(skimage.filters, f"threshold_{method}")(coins)
    direct = 1 + (coins > t)
    errors = {}
    for band in (1, 2):
        labels, stats = T.hierarchical_refine(coins, T=t, levels=3, band=band)
        diff = labels != direct
        errors[band] = diff.mean()
        if band == 2:
            near = ndi.distance_transform_edt(~find_boundaries(direct, mode="inner"))
            assert diff.mean() <= 0.01 and near[diff].max() <= 2
    assert errors[1] > errors[2]
    for s in stats[1:]:                 # only pixels near boundaries are re-examined
        lab = np.repeat(np.repeat(stats[stats.index(s) - 1]["labels"], 2, 0), 2, 1)
        cracks = np.sum(lab[:, 1:] != lab[:, :-1]) + np.sum(lab[1:] != lab[:-1])
        assert s["n_freed"] <= 3 * 2 * (2 * 2) * cracks / 2 + 100
        assert s["freed"].shape == s["labels"].shape


def test_hierarchical_refinement_is_exact_on_a_clean_disk_and_pads_odd_shapes():
    r, c = np.mgrid[0:61, 0:75]
    f = 100.0 * ((r - 30.2) ** 2 + (c - 36.7) ** 2 < 400)
    labels, stats = T.hierarchical_refine(f, T=50, levels=4)
    assert labels.shape == f.shape and np.array_equal(labels, 1 + (f > 50))
    assert [s["level"] for s in stats] == [3, 2, 1, 0]
    nm, _ = T.hierarchical_refine(f, T=50, assign="nearest_mean")
    assert np.array_equal(nm, labels)
    custom, _ = T.hierarchical_refine(f, T=50, segment=lambda g: 1 + (g > 50))
    assert np.array_equal(custom, labels)


def test_hierarchical_bad_input():
    with pytest.raises(ValueError, match="`levels` must be >= 1"):
        T.hierarchical_refine(np.ones((8, 8)), levels=0, T=1)
    with pytest.raises(ValueError, match="must be at least 8 x 8"):
        T.hierarchical_refine(np.ones((4, 8)), levels=4, T=1)
    with pytest.raises(ValueError, match="`assign` must be one of"):
        T.hierarchical_refine(np.ones((8, 8)), T=1, assign="mode")
    with pytest.raises(TypeError, match="`segment` must be callable"):
        T.hierarchical_refine(np.ones((8, 8)), T=1, segment=3)

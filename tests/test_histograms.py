"""Histograms and equalisation (§3.2.2) against numpy/scikit-image/OpenCV and provable bounds."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from skimage import exposure

import cvlib
from cvlib.filtering import histograms as hist

IMAGES = {"camera": cvlib.data.camera(), "moon": cvlib.data.moon()}


@pytest.mark.parametrize("name", IMAGES)
def test_histogram_equals_bincount_and_skimage(name):
    f = IMAGES[name]
    h = hist.histogram(f)
    assert np.array_equal(h, np.bincount(f.ravel(), minlength=256))
    counts, centres = exposure.histogram(f, source_range="dtype")
    assert np.array_equal(h, counts) and np.array_equal(centres, np.arange(256))
    assert np.isclose(hist.histogram(f, normalize=True).sum(), 1.0)


@pytest.mark.parametrize("name", IMAGES)
def test_data_binning_equals_skimage_histogram_on_integer_and_float_images(name):
    f = IMAGES[name]
    for img, nbins in ((f, 256), (f / 255.0, 64), (f[40:60, 40:60].astype(np.int16) - 300, 8)):
        counts, centres = hist.histogram(img, nbins, binning="data")
        ref_counts, ref_centres = exposure.histogram(img, nbins)
        assert np.array_equal(counts, ref_counts) and np.allclose(centres, ref_centres)
    fractions, _ = hist.histogram(f / 255.0, 32, binning="data", normalize=True)
    assert np.isclose(fractions.sum(), 1.0)
    counts, centres = hist.histogram(f, 4, binning="data", range=(0, 256))
    assert np.array_equal(counts, [np.sum((f >= 64 * k) & (f < 64 * k + 64)) for k in range(4)])


@pytest.mark.parametrize("name", IMAGES)
def test_skimage_method_equals_equalize_hist_and_is_the_unrounded_book_mapping(name):
    f = IMAGES[name]
    assert np.allclose(hist.equalize(f, method="skimage"), exposure.equalize_hist(f), atol=1e-7)
    g = f / 255.0 + 0.01 * np.random.default_rng(0).random(f.shape)
    assert np.allclose(hist.equalize(g, 100, method="skimage"),
                       exposure.equalize_hist(g, 100), atol=1e-12)
    # on integer levels it is C(p) itself: the book's lookup table before scaling and rounding
    c = hist.cumulative_histogram(f)
    assert np.allclose(hist.equalize(f, method="skimage"), c[f])
    assert np.array_equal(hist.equalize(f), np.floor(255 * c[f] + 0.5).astype(np.uint8))


@pytest.mark.parametrize("name", IMAGES)
def test_book_equalisation_is_skimage_cdf_rounded(name):
    f = IMAGES[name]
    q = hist.equalize(f).astype(float)
    assert np.max(np.abs(q / 255 - exposure.equalize_hist(f))) <= 0.5 / 255 + 1e-9


@pytest.mark.parametrize("name", IMAGES)
def test_opencv_variant_equals_cv2(name):
    cv2 = pytest.importorskip("cv2")
    f = IMAGES[name]
    assert np.max(np.abs(hist.equalize(f, method="opencv").astype(int)
                         - cv2.equalizeHist(f).astype(int))) <= 1


@pytest.mark.parametrize("name", IMAGES)
def test_equalised_histogram_is_flat_within_the_provable_bound(name):
    f = IMAGES[name]
    q = hist.equalize(f)
    cdf_out = np.cumsum(np.bincount(q.ravel(), minlength=256)) / q.size
    bound = hist.histogram(f, normalize=True).max() + 1 / 255
    assert np.max(np.abs(cdf_out - np.arange(256) / 255)) <= bound
    # and it is flatter than the input: the input's CDF is far from the diagonal
    cdf_in = hist.cumulative_histogram(f)
    assert np.max(np.abs(cdf_in - np.arange(256) / 255)) > 2 * bound


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(0, 15), min_size=1, max_size=60), st.sampled_from(["book", "opencv"]))
def test_mapping_is_monotone_and_in_range(values, method):
    lut = hist.equalize_map(np.array(values), levels=16, method=method)
    assert lut.shape == (16,) and np.all(np.diff(lut) >= 0)
    assert lut.min() >= 0 and lut.max() <= 15
    assert lut[max(values)] == 15 or len(set(values)) == 1 and method == "opencv"


def test_quantize_and_levels():
    q = hist.quantize(np.linspace(0, 1, 9), levels=4)
    assert q.tolist() == [0, 0, 1, 1, 2, 2, 3, 3, 3]  # floor(4x), x = 1 clipped to 3
    assert hist.quantize(np.ones(3)).tolist() == [0, 0, 0]
    assert hist.quantize([5.0, 20.0], levels=10, value_range=(0, 10)).tolist() == [5, 9]


def test_bad_input():
    with pytest.raises(TypeError, match="`f` must have a numeric dtype"):
        hist.histogram(np.array([0.5, 1.5]))
    with pytest.raises(ValueError, match=r"grey levels in \[0, 3\]"):
        hist.histogram([0, 4], levels=4)
    with pytest.raises(ValueError, match="`levels` must be >= 2"):
        hist.cumulative_histogram([0], levels=1)
    with pytest.raises(ValueError, match="`method` must be one of"):
        hist.equalize_map([0, 1], method="clahe")
    with pytest.raises(TypeError, match="`normalize`"):
        hist.histogram([0, 1], normalize="yes")
    with pytest.raises(TypeError, match="`value_range`"):
        hist.quantize([0.0, 1.0], value_range=5)
    with pytest.raises(ValueError, match="`f` must be finite"):
        hist.quantize([np.nan, 1.0])
    with pytest.raises(ValueError, match="`f` must be 1-D or 2-D or 3-D"):
        hist.equalize(np.zeros((1, 1, 1, 1), dtype=np.uint8))
    with pytest.raises(ValueError, match="`binning` must be one of"):
        hist.histogram([0, 1], binning="auto")
    with pytest.raises(ValueError, match="`range` is only for binning='data'"):
        hist.histogram([0, 1], range=(0, 1))
    with pytest.raises(ValueError, match="`range` must be increasing"):
        hist.histogram([0.5, 1.5], binning="data", range=(2, 1))
    with pytest.raises(TypeError, match="`f` must have a numeric dtype"):
        hist.equalize(np.array(["a"]), method="skimage")

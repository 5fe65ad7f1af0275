"""Template matching (§3.2.1) against scipy.signal, skimage.feature.match_template, brute force
loops and the book's own numbers (Fig. 3.4)."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi
from scipy import signal
from skimage.feature import match_template

from cvlib.matching import correlation as cor
from cvlib.matching import interest

FIG34_IMAGE = np.array([[1, 1, 0, 0, 0], [1, 1, 1, 0, 0], [1, 0, 1, 0, 0], [0, 0, 0, 0, 0],
                        [0, 0, 0, 0, 8]], dtype=float)
FIG34_PATCH = np.array([[1, 1, 0], [1, 1, 1], [1, 0, 1]], dtype=float)


@pytest.fixture
def rand():
    rng = np.random.default_rng(0)
    return rng.normal(size=(23, 19)), rng.normal(size=(5, 4))


def brute_ssd(f, t):
    h, w = t.shape
    out = np.empty((f.shape[0] - h + 1, f.shape[1] - w + 1))
    for i in range(out.shape[0]):
        for j in range(out.shape[1]):
            out[i, j] = np.sum((f[i:i + h, j:j + w] - t) ** 2)
    return out


def test_fig_3_4_correlation_is_fooled_by_the_noise_point():
    r = cor.correlate_map(FIG34_IMAGE, np.ones((3, 3)))
    assert np.array_equal(r, [[7, 4, 2], [5, 3, 2], [2, 1, 9]])  # the book's printed array
    assert cor.argbest(r) == (2, 2)


def test_fig_3_4_ssd_is_not_fooled():
    d2 = cor.ssd_map(FIG34_IMAGE, np.ones((3, 3)))
    assert np.allclose(d2, [[2, 5, 7], [4, 6, 7], [7, 8, 56]])
    assert cor.argbest(d2, "min") == (0, 0)


def test_fig_3_4_ncc_with_a_textured_template():
    n = cor.ncc_map(FIG34_IMAGE, FIG34_PATCH)
    expected = [[1.0, -0.0598, 0.2857], [0.0598, 0.378, 0.2857], [-0.3571, 0.189, 0.2143]]
    assert np.allclose(n, expected, atol=1e-4)
    assert cor.argbest(n) == (0, 0)


@pytest.mark.parametrize("mode", ["valid", "full"])
@pytest.mark.parametrize("method", ["direct", "fft"])
def test_correlation_equals_scipy(rand, mode, method):
    f, t = rand
    assert np.allclose(cor.correlate_map(f, t, mode=mode, method=method),
                       signal.correlate2d(f, t, mode=mode), atol=1e-10)


@pytest.mark.parametrize("method", ["direct", "fft"])
def test_periodic_correlation_equals_a_wraparound_loop(rand, method):
    f, t = rand
    H, W = f.shape
    expected = np.zeros_like(f)
    for i in range(H):
        for j in range(W):
            for a in range(t.shape[0]):
                for b in range(t.shape[1]):
                    expected[i, j] += t[a, b] * f[(i + a) % H, (j + b) % W]
    assert np.allclose(cor.correlate_map(f, t, mode="periodic", method=method), expected)


def test_ssd_equals_brute_force_and_full_mode_pads_with_zeros(rand):
    f, t = rand
    assert np.allclose(cor.ssd_map(f, t), brute_ssd(f, t))
    h, w = t.shape
    padded = np.pad(f, ((h - 1, h - 1), (w - 1, w - 1)))
    assert np.allclose(cor.ssd_map(f, t, mode="full"), brute_ssd(padded, t))


def test_ssd_and_ncc_agree_with_opencv(rand):
    cv2 = pytest.importorskip("cv2")
    f, t = (a.astype(np.float32) for a in rand)
    assert np.allclose(cor.ssd_map(f, t), cv2.matchTemplate(f, t, cv2.TM_SQDIFF), atol=1e-3)
    assert np.allclose(cor.ncc_map(f, t), cv2.matchTemplate(f, t, cv2.TM_CCOEFF_NORMED),
                       atol=1e-4)


@pytest.mark.parametrize("method", ["direct", "fft"])
def test_ncc_equals_skimage_match_template(rand, method):
    f, t = rand
    assert np.allclose(cor.ncc_map(f, t, method=method), match_template(f, t), atol=1e-9)


@pytest.mark.parametrize("method", ["direct", "fft"])
def test_uncentred_ncc_is_the_cosine_of_patch_and_template(rand, method):
    f, t = rand
    h, w = t.shape
    patches = np.lib.stride_tricks.sliding_window_view(f, t.shape).reshape(-1, h * w)
    cosine = patches @ t.ravel() / (np.linalg.norm(patches, axis=1) * np.linalg.norm(t))
    n = cor.ncc_map(f, t, method=method, centred=False)
    assert np.allclose(n.ravel(), cosine, atol=1e-9)
    # a brighter copy of the patch still scores 1: gain-invariant, but not offset-invariant
    assert np.isclose(cor.ncc_map(3 * f[:h, :w], t, centred=False)[0, 0], cosine[0])
    assert not np.isclose(cor.ncc_map(f[:h, :w] + 5, t, centred=False)[0, 0], cosine[0])


def test_ncc_on_a_real_image_finds_the_cropped_patch():
    import cvlib
    img = cvlib.data.camera().astype(float)[100:260, 150:330]
    t = img[60:91, 80:111]
    n = cor.ncc_map(img, t)
    assert cor.argbest(n) == (60, 80) and np.isclose(n[60, 80], 1.0)
    ok = np.ones_like(n, bool)
    assert np.allclose(n[ok], match_template(img, t)[ok], atol=1e-8)


@settings(max_examples=30, deadline=None)
@given(gain=st.floats(0.1, 50), offset=st.floats(-100, 100), seed=st.integers(0, 1000))
def test_ncc_is_invariant_to_image_gain_and_offset(gain, offset, seed):
    rng = np.random.default_rng(seed)
    f, t = rng.uniform(0, 1, (12, 12)), rng.uniform(0, 1, (4, 3))
    assert np.allclose(cor.ncc_map(gain * f + offset, t), cor.ncc_map(f, t), atol=1e-8)
    assert np.allclose(cor.ncc_map(f, gain * t + offset), cor.ncc_map(f, t), atol=1e-8)


def test_ncc_of_a_flat_patch_or_template_is_zero():
    f = np.zeros((6, 6))
    f[3:, 3:] = np.arange(9).reshape(3, 3)
    n = cor.ncc_map(f, FIG34_PATCH)
    assert n[0, 0] == 0 and n[3, 3] != 0
    assert np.all(cor.ncc_map(np.random.default_rng(1).random((6, 6)), np.ones((3, 3))) == 0)


@pytest.mark.parametrize("sigma_n", [0.25, 0.5, 1.0, 2.0])
def test_expected_ncc_matches_monte_carlo(sigma_n):
    rng = np.random.default_rng(0)
    f = rng.normal(size=(128, 128))
    noisy1 = f + sigma_n * rng.normal(size=f.shape)
    noisy2 = f + sigma_n * rng.normal(size=f.shape)
    both = cor.ncc_map(noisy1, noisy2)[0, 0]  # the whole image as one patch: the true offset
    one = cor.ncc_map(noisy1, f)[0, 0]
    assert abs(both - cor.expected_ncc(1.0, sigma_n)) < 0.02
    assert abs(one - cor.expected_ncc(1.0, sigma_n, reference_noisy=False)) < 0.02


def test_expected_ncc_closed_forms():
    assert cor.expected_ncc(2.0, 0.0) == 1.0
    assert np.isclose(cor.expected_ncc(3.0, 4.0, reference_noisy=False), 3 / 5)
    assert np.isclose(cor.expected_ncc(3.0, 4.0), 1 - 16 / 25)   # Eq. 3.7 as printed


def square(size=64, lo=22, hi=42):
    f = np.zeros((size, size))
    f[lo:hi, lo:hi] = 1.0
    return f


def test_classic_moravec_fires_at_corners_only():
    f = square()
    r = interest.moravec(f)
    for corner in [(22, 22), (22, 41), (41, 22), (41, 41)]:
        rr, cc = corner
        assert r[max(rr - 1, 0):rr + 2, max(cc - 1, 0):cc + 2].max() > 0
    assert r[22, 32] == 0 and r[32, 22] == 0 and r[32, 32] == 0 and r[5, 5] == 0
    _, n = ndi.label(r > 0, structure=np.ones((3, 3)))
    assert n == 4


def test_book_moravec_equals_its_scipy_formulation():
    rng = np.random.default_rng(3)
    f = rng.random((20, 25))
    p = np.pad(f, 2, mode="symmetric")
    for a in (1, 2):
        var = np.sqrt(sum((f - p[2 + dr:22 + dr, 2 + dc:27 + dc]) ** 2
                          for dr, dc in ((0, a), (0, -a), (a, 0), (-a, 0))))
        m = ndi.minimum_filter(var, 3)
        expected = m * (m == ndi.maximum_filter(m, 3))
        assert np.allclose(interest.moravec(f, "book", a=a), expected)
        assert np.allclose(interest.moravec(f, "book", a=a, suppress=False), m)


def test_book_moravec_sees_lines_not_steps():
    assert np.count_nonzero(interest.moravec(square(), "book", a=1)) == 0
    assert np.count_nonzero(interest.moravec(square(), "book", a=2)) == 144
    line = np.zeros((20, 20))
    line[10, 3:17] = 1.0
    r = interest.moravec(line, "book")
    assert np.count_nonzero(r[10, 4:16]) > 0 and np.count_nonzero(r[:8]) == 0


def test_moravec_keeps_the_strong_point_and_suppresses_the_weak_one():
    f = np.zeros((9, 9))
    f[4, 4] = 2.0
    f[4, 6] = 1.0
    r = interest.moravec(f)
    assert r[4, 4] > 0 and np.all(r[:, 5:] == 0)
    # the book variant (a = 1) does not see isolated points: a diagonal neighbour has var 0
    assert np.count_nonzero(interest.moravec(f, "book")) == 0


def test_interest_points_threshold_and_fraction():
    r = np.zeros((10, 10))
    r[1, 1], r[5, 5], r[7, 2] = 3.0, 5.0, 1.0
    assert interest.interest_points(r, T=0.5).tolist() == [[5, 5], [1, 1], [7, 2]]
    assert interest.interest_points(r, keep_fraction=0.02).tolist() == [[5, 5], [1, 1]]
    assert interest.interest_points(r, keep_fraction=0.5).shape == (3, 2)  # zeros never survive


def test_best_matches_finds_each_nut_once():
    import cvlib
    d = cvlib.data.nut_scene()
    n = cor.ncc_map(d["image"], d["template"])
    found = cor.best_matches(n, n=5, min_distance=10) + 15
    assert sorted(map(tuple, found)) == sorted(map(tuple, d["centres"].astype(int)))
    ssd = cor.ssd_map(d["image"], d["template"])
    assert tuple(cor.best_matches(ssd, n=1, kind="min")[0]) == cor.argbest(ssd, "min")


def test_bad_input():
    f = np.zeros((5, 5))
    with pytest.raises(ValueError, match="`t` must fit inside `f`"):
        cor.correlate_map(f, np.ones((6, 2)))
    with pytest.raises(ValueError, match="`mode` must be one of"):
        cor.ssd_map(f, np.ones((2, 2)), mode="same")
    with pytest.raises(ValueError, match="`method` must be one of"):
        cor.correlate_map(f, np.ones((2, 2)), method="fast")
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        cor.ncc_map(np.zeros(5), np.ones((2, 2)))
    with pytest.raises(ValueError, match="`eps` must be >= 0"):
        cor.ncc_map(f, np.ones((2, 2)), eps=-1)
    with pytest.raises(TypeError, match="`centred`"):
        cor.ncc_map(f, np.ones((2, 2)), centred="no")
    with pytest.raises(ValueError, match="`kind` must be one of"):
        cor.argbest(f, kind="best")
    with pytest.raises(ValueError, match="`sigma_f` must be > 0"):
        cor.expected_ncc(0.0, 1.0)
    with pytest.raises(TypeError, match="`reference_noisy`"):
        cor.expected_ncc(1.0, 1.0, reference_noisy=1)
    with pytest.raises(ValueError, match="`variant` must be one of"):
        interest.moravec(f, variant="harris")
    with pytest.raises(ValueError, match="`a` must be >= 1"):
        interest.moravec(f, variant="book", a=0)
    with pytest.raises(ValueError, match="`f` must be at least"):
        interest.moravec(np.zeros((2, 5)))
    with pytest.raises(ValueError, match="`n` must be >= 1"):
        cor.best_matches(f, n=0)
    with pytest.raises(TypeError, match="`suppress`"):
        interest.moravec(f, suppress=0)
    with pytest.raises(ValueError, match="`keep_fraction` must be in"):
        interest.interest_points(f, keep_fraction=0.0)
    with pytest.raises(TypeError, match="`T` must be a number"):
        interest.interest_points(f, T="high")


def test_local_mean_std_equals_the_statistics_of_each_reflected_window():
    f = np.random.default_rng(3).random((9, 11))
    mean, std = cor.local_mean_std(f, 5)
    padded = np.pad(f, 2, mode="symmetric")                 # scipy's "reflect"
    win = np.lib.stride_tricks.sliding_window_view(padded, (5, 5))
    assert np.allclose(mean, win.mean(axis=(2, 3))) and np.allclose(std, win.std(axis=(2, 3)))
    with pytest.raises(ValueError, match="`window` must be odd"):
        cor.local_mean_std(f, 4)

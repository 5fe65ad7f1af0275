"""Properties of the Chapter 2-3 modules against independent references, on generated images.

Modules: edges (sobel, prewitt, magnitude_direction, roberts, laplacian_bb, kirsch),
filtering (histogram, equalize, quantize, density), matching (local_mean_std, correlate_map,
ncc_map), imaging (as_float, as_ubyte), sampling (downsample, replicate, quantize_codes,
label, distance_map), fourier (cft2, convolve), color (rgb2ihs/ihs2rgb, saturation_distance,
yiq), devices (frame_average, vidicon_lag, weave/split_fields, scan/unscan), pyramids
(consolidate), geometry (angle ranges).
"""
import cv2
import numpy as np
from hypothesis import given, strategies as st
from scipy import ndimage as ndi
from scipy import signal
from skimage import exposure, feature, util

import cvlib
from cvlib import color, devices, edges, filtering, geometry, imaging, matching, pyramids, sampling

from _strategies import images


@given(images(min_side=2))
def test_sobel_and_prewitt_are_scipy_s_with_the_axes_named(f):
    x = np.asarray(f, np.float64)
    gx, gy = edges.sobel(f)
    assert np.allclose(gx, ndi.sobel(x, axis=1, mode="reflect"))
    assert np.allclose(gy, ndi.sobel(x, axis=0, mode="reflect"))
    px, py = edges.prewitt(f)
    assert np.allclose(px, ndi.prewitt(x, axis=1, mode="reflect"))
    assert np.allclose(py, ndi.prewitt(x, axis=0, mode="reflect"))


signed = st.sampled_from([-2.0, -1.0, -0.0, 0.0, 1.0, 1e-300, -1e-300])


@given(st.lists(st.tuples(signed, signed), min_size=1, max_size=12), st.booleans())
def test_directions_stay_in_minus_pi_exclusive_to_pi(pairs, y_up):
    gx, gy = np.array(pairs).T
    mag, phi = edges.magnitude_direction(gx, gy, y_up=y_up)
    assert np.all(phi > -np.pi) and np.all(phi <= np.pi)
    assert np.array_equal(mag, np.hypot(gx, gy))
    ref = np.arctan2(-gy if y_up else gy, gx)                    # numpy's, up to -pi == pi
    assert np.allclose(np.cos(phi), np.cos(ref)) and np.allclose(np.sin(phi), np.sin(ref))
    a = geometry.angle_of(gy, gx)
    assert np.all(a > -np.pi) and np.all(a <= np.pi)
    m = geometry.circular_mean(phi)
    assert -np.pi < m <= np.pi


@given(images(min_side=2))
def test_roberts_and_difference_gradient_angles_in_range(f):
    for mag, phi in (edges.roberts(f), edges.difference_gradient(f, 1)):
        assert np.all(phi > -np.pi) and np.all(phi <= np.pi) and np.all(mag >= 0)
        assert mag.shape == (f.shape[0] - 1, f.shape[1] - 1)


@given(images(kinds=("constant",), min_side=2))
def test_operators_are_zero_on_a_constant_image(f):
    assert np.allclose(edges.sobel(f)[0], 0) and np.allclose(edges.laplacian_bb(f), 0)
    assert np.allclose(edges.kirsch(f)[0], 1)                  # the book's max(1, ...)


@given(images(dtypes=(np.uint8, np.bool_, np.int64)))
def test_histogram_is_bincount_and_equalize_is_opencv_s(f):
    h = filtering.histogram(f)
    assert np.array_equal(h, np.bincount(f.ravel().astype(int), minlength=256))
    u8 = f.astype(np.uint8)
    assert np.array_equal(filtering.equalize(u8, method="opencv"), cv2.equalizeHist(u8))
    lut = filtering.equalize_map(u8)
    assert np.all(np.diff(lut) >= 0) and lut.min() >= 0 and lut.max() <= 255


@given(images(dtypes=(np.uint8, np.float64, np.float32)))
def test_equalize_skimage_is_skimage_s_equalize_hist(f):
    assert np.allclose(filtering.equalize(f, method="skimage"), exposure.equalize_hist(f),
                       atol=1e-6)


@given(images(dtypes=(np.float32, np.float64, np.uint8)), st.integers(2, 9))
def test_quantize_is_monotone_and_in_range(f, levels):
    q = filtering.quantize(f, levels)
    x = np.asarray(f, np.float64).ravel()
    order = np.argsort(x, kind="stable")
    assert q.min() >= 0 and q.max() <= levels - 1 and np.all(np.diff(q.ravel()[order]) >= 0)


@given(images(), st.sampled_from([1, 3, 5]))
def test_local_mean_std_is_scipy_s_window_statistics(f, window):
    x = np.asarray(f, np.float64) + 1e6                          # a large offset, too
    mean, std = matching.local_mean_std(x, window)
    assert np.allclose(mean, ndi.generic_filter(x, np.mean, size=window, mode="reflect"))
    ref = ndi.generic_filter(x - 1e6, np.std, size=window, mode="reflect")
    assert np.abs(std - ref).max() <= 1e-8 * max(np.ptp(x), 1)
    assert np.all(std[ref == 0] == 0)                            # a flat window: exactly 0


@given(images(min_side=3), st.data())
def test_correlation_and_ncc_against_scipy_and_skimage(f, data):
    x = np.asarray(f, np.float64)
    h = data.draw(st.integers(1, x.shape[0]))
    w = data.draw(st.integers(1, x.shape[1]))
    t = np.random.default_rng(data.draw(st.integers(0, 99))).random((h, w))
    assert np.allclose(matching.correlate_map(x, t), signal.correlate2d(x, t, mode="valid"))
    n = matching.ncc_map(x, t)
    assert np.all(np.abs(n) <= 1)
    ref = feature.match_template(x, t)
    ok = np.array([[np.std(x[r:r + h, c:c + w]) > 1e-6 for c in range(n.shape[1])]
                   for r in range(n.shape[0])])              # both sigmas > 0: they agree
    assert np.allclose(n[ok], ref[ok], atol=1e-6)
    assert np.all(n[~ok] == 0)                 # flat: 0 (skimage: 0 up to its round-off)


@given(images(dtypes=(np.uint8, np.float64, np.bool_)))
def test_as_float_is_skimage_s_img_as_float_and_as_ubyte_inverts_it(f):
    g = imaging.as_float(f)
    assert np.allclose(g, util.img_as_float(f))
    assert np.array_equal(imaging.as_ubyte(g), util.img_as_ubyte(g))


@given(images(max_side=8), st.sampled_from([1, 2, 4]))
def test_downsample_is_the_block_mean_and_replicate_its_right_inverse(f, k):
    x = np.asarray(f, np.float64)
    M, N = (x.shape[0] // k) * k, (x.shape[1] // k) * k
    if M == 0 or N == 0:
        return
    x = x[:M, :N]
    d = sampling.downsample(x, k)
    assert np.allclose(d, x.reshape(M // k, k, N // k, k).mean(axis=(1, 3)))
    assert np.allclose(sampling.downsample(sampling.replicate(d, k), k), d)
    assert np.allclose(pyramids.consolidate(x, k), d)


@given(images(dtypes=(np.bool_,)), st.sampled_from([4, 8]))
def test_sampling_label_is_scipy_s_label(f, connectivity):
    labels, n = sampling.label(f, connectivity)[:2]
    structure = ndi.generate_binary_structure(2, 1 if connectivity == 4 else 2)
    ref, n_ref = ndi.label(f, structure)
    assert n == n_ref and cvlib.regions.same_partition(labels, ref)


@given(images(), st.sampled_from(["euclidean", "cityblock", "chessboard"]))
def test_distance_map_is_scipy_s_distance_transform(f, metric):
    shape = f.shape
    centre = (shape[0] // 2, shape[1] // 2)
    d = sampling.distance_map(shape, centre, metric)
    seed = np.ones(shape, bool)
    seed[centre] = False
    if metric == "euclidean":
        ref = ndi.distance_transform_edt(seed)
    else:
        ref = ndi.distance_transform_cdt(seed, "taxicab" if metric == "cityblock" else metric)
    assert np.allclose(d, ref)


@given(images(dtypes=(np.float64, np.float32)))
def test_cft2_is_the_dft_with_the_origin_at_the_centre(f):
    F = cvlib.fourier.cft2(f)[2]
    ref = np.fft.fftshift(np.fft.fft2(np.fft.ifftshift(np.asarray(f, np.float64))))
    assert np.allclose(F, ref, atol=1e-5)


@given(images(max_side=6), images(max_side=4))
def test_fourier_convolve_is_scipy_s(f, g):
    assert np.allclose(cvlib.fourier.convolve(f, g), signal.convolve2d(
        np.asarray(f, np.float64), np.asarray(g, np.float64), mode="full"))


@given(st.integers(1, 6), st.integers(1, 6), st.integers(0, 999))
def test_colour_spaces_round_trip_and_distance_from_grey(h, w, seed):
    rgb = np.random.default_rng(seed).random((h, w, 3))
    assert np.allclose(color.ihs2rgb(color.rgb2ihs(rgb, undefined_hue=0.0)), rgb, atol=1e-9)
    assert np.allclose(color.yiq2rgb(color.rgb2yiq(rgb)), rgb, atol=1e-9)
    ref = np.linalg.norm(rgb - rgb.mean(axis=-1, keepdims=True), axis=-1)
    assert np.allclose(color.saturation_distance(rgb + 1e6), ref, atol=1e-6)
    grey = np.repeat(rgb[..., :1], 3, axis=-1)
    assert np.allclose(color.saturation(grey), 0)


@given(st.integers(1, 5), st.integers(1, 7), st.integers(1, 7), st.integers(0, 99),
       st.floats(0, 0.95))
def test_frame_average_and_vidicon_lag(t, h, w, seed, lag):
    frames = np.random.default_rng(seed).random((t, h, w))
    assert np.allclose(devices.frame_average(frames), frames.mean(axis=0))
    y = devices.vidicon_lag(frames, lag)
    ref = signal.lfilter([1 - lag], [1, -lag], frames, axis=0)      # y_t = (1-l)x_t + l y_t-1
    assert np.allclose(y, ref)


@given(images(min_side=2))
def test_fields_weave_back_and_scan_unscan(f):
    f0, f1 = devices.split_fields(f)
    assert np.array_equal(devices.weave(f0, f1), f)
    values = devices.scan(np.asarray(f, np.float64), spot_sigma=0.0)
    values = values[0] if isinstance(values, tuple) else values
    assert np.allclose(devices.unscan(values, f.shape), f)


edge_angles = st.sampled_from([np.pi, -np.pi, np.nextafter(np.pi, 4), np.nextafter(-np.pi, -4),
                               0.0, -0.0, 1e-17, -1e-17, 2 * np.pi, 3 * np.pi, -3 * np.pi])


@given(st.one_of(edge_angles, st.floats(-20, 20)), st.one_of(edge_angles, st.floats(-20, 20)))
def test_angle_differences_and_wraps_stay_half_open(a, b):
    d = geometry.angdiff(a, b)
    assert -np.pi <= d < np.pi and np.isclose(np.cos(d), np.cos(a - b))
    for period in (2 * np.pi, np.pi):
        w = geometry.wrap_angle(a, period)
        assert -period / 2 <= w < period / 2

"""Properties of the imaging, stereo, flow, shading, ranging, boundary-search, pyramid,
semantic, guided-search and tomography modules: closed forms and invariants.

Modules: imaging (perspective, disparity/depth_from_disparity), stereo (block_match on a
shifted pair, triangulate_parallel), flow (horn_schunck and normal_flow on a still scene),
shading (stereographic round trip, photometric_stereo on a Lambertian rendering), ranging
(time of flight and phase round trips), boundary_search (fit_circle, resample_curve),
pyramids (build), semantic (update_neighbor, confidence), guided_search (ellipse_of_region
against scikit-image's regionprops), tomography (radon conserves the mass of each view, and
its paired rotations give what one bilinear sampling per angle gives; the book's filter is
min(|w|, w_m) and its kernel the closed-form Ram-Lak taps).
"""
import numpy as np
from hypothesis import given, strategies as st
from scipy import ndimage
from skimage import measure

from cvlib import (boundary_search, flow, guided_search, imaging, pyramids, ranging, semantic,
                   shading, stereo, tomography)

from _strategies import images

finite = st.floats(-5, 5, allow_nan=False)


@given(st.lists(st.tuples(finite, finite, st.floats(-50, -0.1)), min_size=1, max_size=6),
       st.floats(0.5, 5))
def test_perspective_is_the_closed_form_and_keeps_depth_order(points, f):
    p = np.array(points)
    out = imaging.perspective(p, f)
    assert np.allclose(out, f * p / (f - p[:, 2:3]))
    order = np.argsort(p[:, 2], kind="stable")
    assert np.all(np.diff(out[order, 2]) >= -1e-12)


@given(st.integers(8, 14), st.integers(10, 16), st.integers(0, 3), st.integers(0, 999))
def test_block_match_recovers_a_uniform_shift(h, w, shift, seed):
    scene = np.random.default_rng(seed).random((h, w + shift))
    left, right = scene[:, :w], scene[:, shift:shift + w]      # left x is right x - shift
    d = stereo.block_match(left, right, window=3, d_min=0, d_max=4)
    inner = d[2:-2, 6:-2]
    assert np.isfinite(inner).all() and np.median(inner) == shift


@given(st.floats(0.5, 5), st.floats(0.1, 2), st.floats(-3, 3), st.floats(-3, 3),
       st.floats(-60, -2))
def test_triangulate_parallel_inverts_stereo_projection(f, d, x, y, z):
    xl, xr, yl = imaging.stereo_project(np.array([x, y, z]), f, d)
    assert np.allclose(imaging.triangulate_parallel(xl, xr, yl, f=f, d=d), [x, y, z])
    assert np.isclose(imaging.depth_from_disparity(xl, xr, f, d), z)


@given(images(min_side=3, dtypes=(np.float64, np.uint8)))
def test_flow_of_a_still_scene_is_zero(f):
    u, v = flow.horn_schunck(f, f, n_iter=5)
    assert np.allclose(u, 0) and np.allclose(v, 0)
    n = flow.normal_flow(f, f)
    for part in (n if isinstance(n, tuple) else (n,)):
        assert np.allclose(np.nan_to_num(part), 0)


@given(st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3)), min_size=1, max_size=8))
def test_stereographic_coordinates_round_trip(pq):
    p, q = np.array(pq).T
    f, g = shading.pq_to_stereographic(p, q)
    assert np.all(f * f + g * g < 4)
    p2, q2 = shading.stereographic_to_pq(f, g)
    assert np.allclose(p2, p, atol=1e-9) and np.allclose(q2, q, atol=1e-9)


@given(st.integers(1, 6), st.integers(1, 6), st.integers(0, 999))
def test_photometric_stereo_recovers_lambertian_normals_and_albedo(h, w, seed):
    rng = np.random.default_rng(seed)
    n = rng.normal(size=(h, w, 3))
    n[..., 2] = np.abs(n[..., 2]) + 1.0                       # facing the sources
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    albedo = rng.uniform(0.2, 1.0, (h, w))
    sources = np.array([[0.0, 0.0, 1.0], [0.3, 0.0, 0.95], [0.0, 0.3, 0.95]])
    sources /= np.linalg.norm(sources, axis=1, keepdims=True)
    images_ = np.einsum("kc,hwc->khw", sources, n) * albedo
    if images_.min() <= 0:
        return
    r0, normals, valid = shading.photometric_stereo(images_, sources)
    assert valid.all()
    assert np.allclose(r0, albedo) and np.allclose(normals, n)


@given(st.floats(0, 1e4), st.floats(1e5, 1e8))
def test_ranging_round_trips(r, f_mod):
    assert np.isclose(ranging.tof_range(ranging.round_trip_time(r)), r)
    interval = ranging.ambiguity_interval(f_mod)
    back = ranging.phase_range(ranging.phase_of_range(r, f_mod), f_mod)
    assert np.isclose(np.mod(back - r + interval / 2, interval), interval / 2, atol=1e-6 * interval)


@given(st.floats(-20, 20), st.floats(-20, 20), st.floats(0.5, 30), st.integers(3, 40))
def test_fit_circle_on_exact_circle_points(r0, c0, radius, n):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    fit = boundary_search.fit_circle(np.column_stack([r0 + radius * np.sin(t),
                                                      c0 + radius * np.cos(t)]))
    assert np.allclose(fit, [r0, c0, radius], atol=1e-6 * max(1, radius))


@given(st.lists(st.tuples(st.integers(0, 30), st.integers(0, 30)), min_size=2, max_size=6,
                unique=True), st.floats(0.5, 4))
def test_resample_curve_steps_are_the_spacing(points, spacing):
    out = boundary_search.resample_curve(points, spacing)
    p = out[0] if isinstance(out, tuple) else out
    steps = np.hypot(*np.diff(p, axis=0).T)
    assert np.all(steps <= spacing + 1e-9)


@given(images(max_side=9), st.integers(2, 3))
def test_pyramid_levels_are_block_means(f, n):
    pyr = pyramids.build(f, n=n)
    for k, level in enumerate(pyr):
        assert level.shape == (f.shape[0] // n ** k, f.shape[1] // n ** k)
    for a, b in zip(pyr, pyr[1:]):
        m, w = b.shape[0] * n, b.shape[1] * n
        assert np.allclose(b, a[:m, :w].reshape(b.shape[0], n, b.shape[1], n).mean(axis=(1, 3)))


@given(st.integers(2, 4), st.integers(0, 999))
def test_semantic_updates_stay_probabilities(k, seed):
    rng = np.random.default_rng(seed)
    p = rng.random(k)
    p /= p.sum()
    Q = rng.random((k, k))
    Q /= Q.sum()
    out = semantic.update_neighbor(p, Q, int(rng.integers(0, k)))
    assert np.all(out >= 0) and np.isclose(out.sum(), 1)
    top = np.sort(p)[::-1]
    assert np.isclose(semantic.confidence(p), top[0] / max(top[1], 1e-12))   # Eq. 5.15


@given(images(dtypes=(np.bool_,), kinds=("border_object", "single_pixel")))
def test_ellipse_of_region_is_regionprops(mask):
    if not mask.any():
        return
    props = measure.regionprops(mask.astype(int))[0]
    e = guided_search.ellipse_of_region(props)
    assert e["area"] == props.area and np.allclose(e["centre"], props.centroid)
    assert np.allclose(2 * np.array(e["semi_axes"]),
                       [props.axis_major_length, props.axis_minor_length], atol=1e-6)
    if props.axis_major_length - props.axis_minor_length > 1e-6:       # not a circle
        d = (e["angle"] - (np.pi / 2 - props.orientation)) % np.pi
        assert min(d, np.pi - d) < 1e-6


@given(st.integers(12, 19), st.integers(0, 999))
def test_radon_conserves_each_view_s_mass(n, seed):
    rr, cc = np.mgrid[:n, :n]
    c = (n - 1) / 2
    img = np.random.default_rng(seed).random((n, n)) * (np.hypot(rr - c, cc - c) < c - 1.5)
    sino = tomography.radon(img, [0.0, 30.0, 90.0, 135.0])
    assert np.allclose(sino.sum(axis=0), img.sum(), rtol=0.05)   # bilinear rays


@given(st.floats(-10, 10, allow_nan=False), st.floats(0.05, 5), st.integers(1, 12),
       st.floats(0.2, 3))
def test_the_book_filter_and_kernel_against_their_closed_forms(w, w_m, n, tau):
    # H(w) = w_m - w_m Lambda(w / w_m) is the ramp |w| clipped at w_m (Fig. 2.30)
    assert np.isclose(tomography.book_filter([w], w_m)[0], min(abs(w), w_m), atol=1e-12)
    # taps at spacing tau: 1/(4 tau^2) at 0, 0 at even k, -1/(pi k tau)^2 at odd k (Ram-Lak)
    k = np.arange(-n, n + 1)
    odd = -1.0 / (np.pi * np.where(k == 0, 1, k) * tau) ** 2
    taps = np.where(k == 0, 1 / (4 * tau ** 2), np.where(k % 2 == 0, 0.0, odd))
    assert np.allclose(tomography.book_filter_kernel(n, tau), taps, rtol=1e-9, atol=1e-15)


def _radon_per_angle(img, theta_deg):
    """One bilinear sampling of the rays per angle, with explicit coordinates and zero outside
    the image (map_coordinates' 'grid-constant'): the route radon's paired rotations replace."""
    n = img.shape[0]
    c = n // 2
    s, t = np.mgrid[0:n, 0:n] - c                     # ray s, position t along it
    out = np.empty((n, len(theta_deg)))
    for k, a in enumerate(np.deg2rad(theta_deg)):
        x = s * np.cos(a) - t * np.sin(a)
        y = s * np.sin(a) + t * np.cos(a)
        out[:, k] = ndimage.map_coordinates(img, [c - y, c + x], order=1, mode="grid-constant",
                                            cval=0.0).sum(axis=1)
    return out


@given(st.integers(9, 24), st.integers(0, 999),
       st.lists(st.sampled_from([0.0, 1.0, 17.0, 45.0, 90.0, 91.0, 107.0, 135.0, 179.0, 200.5,
                                 -90.0, 290.5, 33.3]), min_size=1, max_size=8))
def test_radon_paired_rotations_equal_one_sampling_per_angle(n, seed, theta):
    # odd and even sides; angle sets with and without their theta + 90 partner, repeats
    rr, cc = np.mgrid[:n, :n] - n // 2
    img = np.random.default_rng(seed).random((n, n)) * (rr ** 2 + cc ** 2 <= (n // 2) ** 2)
    expected = _radon_per_angle(img, theta)
    assert np.abs(tomography.radon(img, theta) - expected).max() <= 1e-12 * expected.max()

"""Reflectance models, gradient space and reflectance maps (§3.5.1-3.5.2): closed forms,
vector geometry computed independently here, and properties."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cvlib.imaging import reflectance as rf
from cvlib.data.shaded_surfaces import lambert_sphere

finite = st.floats(-4, 4, allow_nan=False)


def _unit(a):
    a = np.asarray(a, float)
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def test_specular_cosine_is_mirror_direction_dot_viewer():
    rng = np.random.default_rng(0)
    n = _unit(rng.normal(size=(200, 3)))
    s = _unit(rng.normal(size=(200, 3)))
    w = _unit(rng.normal(size=(200, 3)))
    mirror = 2 * (n * s).sum(1, keepdims=True) * n - s        # reflect s about n
    expect = (mirror * w).sum(1)
    got = rf.specular_cosine((n * s).sum(1), (n * w).sum(1), (s * w).sum(1))
    np.testing.assert_allclose(got, expect, atol=1e-12)


def test_matte_specular_limits_and_lobe_shape():
    ci = np.linspace(-1, 1, 41)
    np.testing.assert_allclose(rf.matte_specular(ci, 0.7, 0.2, s=0.0), np.maximum(ci, 0))
    # in the plane of incidence, with the source at 30 deg, the lobe peaks at the mirror
    # direction (viewer at -30 deg) and falls off monotonically with angle from it
    i = np.radians(30)
    e = np.radians(np.linspace(-30, 60, 91))          # signed viewer angle
    g = i + e
    L = rf.matte_specular(np.cos(i), np.cos(e), np.cos(g), s=1.0, n=10)
    # viewer at e = +30 deg on the far side is the mirror (g = 60 deg):
    mirror = np.argmin(np.abs(np.degrees(e) - 30))
    assert L[mirror] == pytest.approx(1.0)
    assert np.all(np.diff(L[: mirror + 1]) >= -1e-15) and np.all(np.diff(L[mirror:]) <= 1e-15)
    assert np.all(rf.matte_specular(ci, -1.0, 1.0, s=0.5, n=3) >= 0)   # no negative light


def test_lommel_seeliger_full_moon_is_flat():
    ci = np.linspace(0.05, 1, 20)
    np.testing.assert_allclose(rf.lommel_seeliger(ci, ci), 0.5)    # source at the viewer
    assert rf.lommel_seeliger(-0.1, 0.5) == 0


def test_angles_of_fig_3_27_and_gradient_form_agree():
    rng = np.random.default_rng(1)
    p, q = rng.uniform(-2, 2, 100), rng.uniform(-2, 2, 100)
    ps, qs = 0.4, -0.7
    n = _unit(np.column_stack([-p, -q, -np.ones(100)]))
    s = _unit([-ps, -qs, -1.0])
    i, e, g = rf.angles(n, s)
    ci, ce, cg = rf.angles_from_pq(p, q, ps, qs)
    np.testing.assert_allclose(np.cos(i), ci, atol=1e-12)
    np.testing.assert_allclose(np.cos(e), ce, atol=1e-12)
    np.testing.assert_allclose(np.cos(g), cg, atol=1e-12)


def test_plane_gradient_from_finite_differences_of_the_plane():
    A, B, C, D = 0.3, -1.1, 2.0, 5.0
    y, x = np.mgrid[0:5, 0:7].astype(float)
    h = -(-(A * x + B * y + D) / C)               # h = -z, z solved from the plane equation
    p_fd, q_fd = np.gradient(h, axis=1), np.gradient(h, axis=0)
    p, q = rf.plane_gradient(A, B, C)
    np.testing.assert_allclose(p_fd, p, atol=1e-12)
    np.testing.assert_allclose(q_fd, q, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(finite, finite)
def test_normal_is_unit_faces_viewer_and_perpendicular_to_tangents(p, q):
    n = rf.normal_from_pq(p, q)
    assert np.linalg.norm(n) == pytest.approx(1.0) and n[2] < 0
    # the surface (x, y, z = -h) has tangents (1, 0, -p) and (0, 1, -q)
    assert abs(n @ [1.0, 0.0, -p]) < 1e-12 and abs(n @ [0.0, 1.0, -q]) < 1e-12
    p2, q2 = rf.pq_from_normal(n)
    assert p2 == pytest.approx(p, abs=1e-12) and q2 == pytest.approx(q, abs=1e-12)


def test_reflectance_map_properties_figs_3_28_and_3_29():
    P, Q = rf.gradient_grid(3.0, 301)
    R0 = rf.reflectance_map(P, Q)
    np.testing.assert_allclose(R0, 1 / np.sqrt(1 + P ** 2 + Q ** 2), atol=1e-14)   # Eq. 3.41
    ps, qs = 0.7, 0.3
    R = rf.reflectance_map(P, Q, ps, qs)
    assert R.max() == pytest.approx(rf.reflectance_map(ps, qs, ps, qs)) == pytest.approx(1.0)
    k = np.unravel_index(np.argmax(R), R.shape)
    assert abs(P[k] - ps) <= 0.02 and abs(Q[k] - qs) <= 0.02
    behind = 1 + ps * P + qs * Q <= 0
    assert np.all(R[behind] == 0) and np.all(R[~behind] > 0)      # terminator line


def test_reflectance_map_equals_rendered_sphere():
    s = lambert_sphere((64, 64), radius=25, source=(0.5, -0.4))
    R = rf.reflectance_map(s.p, s.q, 0.5, -0.4)
    np.testing.assert_allclose(R[s.mask], s.image[s.mask], atol=1e-12)


def test_specular_peak_reflects_source_into_viewer_and_is_the_lobe_maximum():
    ps, qs = 0.7, 0.3
    p, q = rf.specular_peak(ps, qs)
    n = rf.normal_from_pq(p, q)
    s = rf.source_direction(ps, qs)
    np.testing.assert_allclose(2 * (n @ s) * n - s, rf.VIEWER, atol=1e-12)
    assert p / ps == pytest.approx(q / qs) and 0 < p / ps < 1   # on the segment to (ps, qs)
    P, Q = rf.gradient_grid(1.0, 401)
    spec = rf.reflectance_map(P, Q, ps, qs, model="matte_specular", s=1.0, n=10)
    k = np.unravel_index(np.argmax(spec), spec.shape)
    assert abs(P[k] - p) < 0.006 and abs(Q[k] - q) < 0.006


def test_render_matches_dot_products_and_mask():
    rng = np.random.default_rng(2)
    n = _unit(rng.normal(size=(4, 5, 3)))
    s = np.array([0.2, -0.3, -1.0])
    img = rf.render(n, s, albedo=0.7)
    np.testing.assert_allclose(img, 0.7 * np.maximum(n @ _unit(s), 0))
    mask = np.zeros((4, 5), bool)
    mask[1:3, 1:4] = True
    assert np.all(rf.render(n, s, mask=mask)[~mask] == 0)
    spec = rf.render(n, s, model="matte_specular", s=0.0)
    np.testing.assert_allclose(spec, np.maximum(n @ _unit(s), 0))


@pytest.mark.parametrize("call, exc, match", [
    (lambda: rf.lambert(1.5), ValueError, "`cos_i` must be a cosine"),
    (lambda: rf.lambert(0.5, albedo=-1), ValueError, "`albedo`"),
    (lambda: rf.specular_cosine([0.1, 0.2], [0.1, 0.2, 0.3], 0.5), ValueError, "broadcast"),
    (lambda: rf.matte_specular(0.5, 0.5, 0.5, s=2), ValueError, "`s` must be in"),
    (lambda: rf.matte_specular(0.5, 0.5, 0.5, n=0.5), ValueError, "`n` must be in"),
    (lambda: rf.lommel_seeliger("x", 0.5), TypeError, "`cos_i`"),
    (lambda: rf.angles([0, 0], [0, 0, 1]), ValueError, "`normal` must have a last axis"),
    (lambda: rf.angles([0, 0, 0], [0, 0, 1]), ValueError, "zero vector"),
    (lambda: rf.angles_from_pq(0.0, 0.0, ps="a"), TypeError, "`ps`"),
    (lambda: rf.plane_gradient(1, 2, 0), ValueError, "`C` must be non-zero"),
    (lambda: rf.normal_from_pq(np.nan, 0), ValueError, "`p` must be finite"),
    (lambda: rf.pq_from_normal([1.0, 0.0, 0.0]), ValueError, "face the viewer"),
    (lambda: rf.pq_from_normal([1.0, 0.0]), ValueError, "`n` must have a last axis"),
    (lambda: rf.source_direction(None, 0), TypeError, "`ps`"),
    (lambda: rf.gradient_grid(-1), ValueError, "`extent`"),
    (lambda: rf.gradient_grid(1, 1), ValueError, "`n` must be >= 2"),
    (lambda: rf.reflectance_map(0, 0, model="phong"), ValueError, "`model`"),
    (lambda: rf.reflectance_map(0, 0, r0=0), ValueError, "`r0`"),
    (lambda: rf.specular_peak(0, np.inf), ValueError, "`ps`|`qs`"),
    (lambda: rf.render(np.zeros((2, 2)), [0, 0, -1]), ValueError, "`normals` must be 3-D"),
    (lambda: rf.render(np.zeros((2, 2, 2)), [0, 0, -1]), ValueError, r"\(H, W, 3\)"),
    (lambda: rf.render(np.zeros((2, 2, 3)), [0, 0, 0]), ValueError, "zero vector"),
    (lambda: rf.render(np.zeros((2, 2, 3)), [0, 0, -1], mask=np.ones((3, 2), bool)),
     ValueError, "`mask`"),
    (lambda: rf.render(np.zeros((2, 2, 3)), [0, 0, -1], model="x"), ValueError, "`model`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

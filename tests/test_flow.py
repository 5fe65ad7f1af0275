"""Optical flow (§3.6) against the known flow of translating and rotating patterns, and
scikit-image's flow estimators as peers on the same input."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from skimage.registration import optical_flow_ilk, optical_flow_tvl1

from cvlib import flow
from cvlib.data.moving_patterns import rotating_sphere, translating_pattern

INNER = (slice(5, -5), slice(5, -5))


def test_hs_derivatives_are_cube_averages_of_first_differences():
    rng = np.random.default_rng(0)
    f0, f1 = rng.random((5, 6)), rng.random((5, 6))
    fx, fy, ft = flow.derivatives(f0, f1)
    r, c = 2, 3
    E = lambda t, i, j: (f0, f1)[t][i, j]
    ex = sum(E(t, r + i, c + 1) - E(t, r + i, c) for t in (0, 1) for i in (0, 1)) / 4
    ey = sum(E(t, r + 1, c + j) - E(t, r, c + j) for t in (0, 1) for j in (0, 1)) / 4
    et = sum(E(1, r + i, c + j) - E(0, r + i, c + j) for i in (0, 1) for j in (0, 1)) / 4
    assert fx.shape == (4, 5)
    assert (fx[r, c], fy[r, c], ft[r, c]) == pytest.approx((ex, ey, et))


@settings(max_examples=30, deadline=None)
@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(-2, 2), st.floats(-2, 2))
def test_derivatives_exact_on_a_moving_plane(a, b, u, v):
    """f = a x + b y moved by (u, v): f_t = -(a u + b v) exactly, for both estimators."""
    rows, cols = np.mgrid[0:6, 0:7].astype(float)
    f0 = a * cols + b * rows
    f1 = a * (cols - u) + b * (rows - v)
    for method in ("hs", "central"):
        fx, fy, ft = flow.derivatives(f0, f1, method)
        np.testing.assert_allclose(fx, a, atol=1e-9)
        np.testing.assert_allclose(fy, b, atol=1e-9)
        np.testing.assert_allclose(ft, -(a * u + b * v), atol=1e-9)


@pytest.mark.parametrize("method, tol", [("hs", 0.05), ("central", 0.05)])
def test_normal_flow_of_a_sinusoid(method, tol):
    x = np.arange(64.0)
    f0 = np.tile(np.sin(2 * np.pi * x / 16), (64, 1))
    f1 = np.tile(np.sin(2 * np.pi * (x - 0.3) / 16), (64, 1))
    fx, _, _ = flow.derivatives(f0, f1, method)
    un, vn = flow.normal_flow(f0, f1, method=method)
    sel = np.abs(fx) > 0.5 * np.abs(fx).max()
    assert np.median(un[sel]) == pytest.approx(0.3, rel=tol)
    assert np.nanmax(np.abs(vn)) < 1e-12


def test_aperture_problem_normal_flow_is_parallel_to_the_gradient():
    """A pattern varying only along n = (cos 30, sin 30), moving by (0.4, -0.3): the recovered
    normal flow is the projection of the true flow on n, not the true flow."""
    rows, cols = np.mgrid[0:48, 0:48].astype(float)
    n = np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])
    u, v = 0.4, -0.3
    pattern = lambda x, y: np.sin(2 * np.pi * (n[0] * x + n[1] * y) / 20)
    un, vn = flow.normal_flow(pattern(cols, rows), pattern(cols - u, rows - v))
    size = np.hypot(un, vn)
    g = size > 0.05
    sin_angle = (un * n[1] - vn * n[0])[g] / size[g]
    assert np.abs(sin_angle).max() < 0.01          # within 0.6 degrees of n
    proj = u * n[0] + v * n[1]
    assert np.nanmedian(un * n[0] + vn * n[1]) == pytest.approx(proj, rel=0.03)


@pytest.mark.parametrize("lam", [0.03, 0.1, 0.3])
@pytest.mark.parametrize("avg", ["hs", "four"])
def test_horn_schunck_recovers_translation(lam, avg):
    frames = translating_pattern((40, 40), 2, velocity=(0.3, 0.2))
    u, v = flow.horn_schunck(frames[0], frames[1], lam=lam, n_iter=300, avg=avg)
    assert u[INNER].mean() == pytest.approx(0.3, rel=0.05)
    assert v[INNER].mean() == pytest.approx(0.2, rel=0.05)
    assert flow.angular_error(u, v, np.full_like(u, 0.3), np.full_like(v, 0.2))[INNER].mean() < 2


def test_horn_schunck_oversmoothing_fails():
    frames = translating_pattern((40, 40), 2, velocity=(0.3, 0.2))
    u, v = flow.horn_schunck(frames[0], frames[1], lam=1.0, n_iter=300)
    assert abs(u[INNER].mean() - 0.3) > 0.05 * 0.3


def test_horn_schunck_agrees_with_skimage_peers():
    frames = translating_pattern((40, 40), 2, velocity=(0.3, 0.2))
    u, v = flow.horn_schunck(frames[0], frames[1], n_iter=300)
    for estimator in (optical_flow_tvl1, optical_flow_ilk):
        v_sk, u_sk = estimator(frames[0], frames[1])     # (row, col) order
        assert u[INNER].mean() == pytest.approx(u_sk[INNER].mean(), rel=0.1)
        assert v[INNER].mean() == pytest.approx(v_sk[INNER].mean(), rel=0.1)


def test_horn_schunck_agrees_with_opencv_farneback():
    cv2 = pytest.importorskip("cv2")
    frames = translating_pattern((40, 40), 2, velocity=(0.3, 0.2))
    u, v = flow.horn_schunck(frames[0], frames[1], n_iter=300)
    f8 = [np.round(f * 255).astype(np.uint8) for f in frames]
    fb = cv2.calcOpticalFlowFarneback(f8[0], f8[1], None, 0.5, 1, 9, 5, 5, 1.1, 0)
    assert u[INNER].mean() == pytest.approx(fb[..., 0][INNER].mean(), rel=0.1)
    assert v[INNER].mean() == pytest.approx(fb[..., 1][INNER].mean(), rel=0.1)


def test_horn_schunck_on_texture_and_tol_stop():
    frames = translating_pattern((64, 64), 2, velocity=(-0.4, 0.25), kind="texture", sigma=3)
    u, v = flow.horn_schunck(frames[0], frames[1], lam=0.05, n_iter=5000, tol=1e-6)
    inner = (slice(8, -8), slice(8, -8))
    assert u[inner].mean() == pytest.approx(-0.4, rel=0.1)
    assert v[inner].mean() == pytest.approx(0.25, rel=0.1)


def test_horn_schunck_init_continues_where_it_stopped():
    frames = translating_pattern((40, 40), 2, velocity=(0.3, 0.2))
    u1, v1 = flow.horn_schunck(frames[0], frames[1], n_iter=50)
    u2, v2 = flow.horn_schunck(frames[0], frames[1], n_iter=50, init=(u1, v1))
    u3, v3 = flow.horn_schunck(frames[0], frames[1], n_iter=100)
    np.testing.assert_allclose(u2, u3, atol=1e-12)
    np.testing.assert_allclose(v2, v3, atol=1e-12)


def test_multiframe_beats_two_frame_iterations():
    frames = translating_pattern((40, 40), 32, velocity=(0.3, 0.2))
    u, v = flow.horn_schunck_multiframe(frames)
    assert u[INNER].mean() == pytest.approx(0.3, rel=0.1)
    assert v[INNER].mean() == pytest.approx(0.2, rel=0.1)
    u2, v2 = flow.horn_schunck(frames[0], frames[1], n_iter=31)
    err = lambda a, b: flow.endpoint_error(a, b, np.full_like(a, 0.3), np.full_like(b, 0.2))
    assert err(u, v)[INNER].mean() < err(u2, v2)[INNER].mean()
    us, vs = flow.horn_schunck_multiframe(frames, return_all=True)
    assert us.shape == (31, 39, 39)
    np.testing.assert_allclose(us[-1], u)
    errs = [err(a, b)[INNER].mean() for a, b in zip(us, vs)]
    assert all(b <= a + 1e-12 for a, b in zip(errs, errs[1:]))   # improves with every frame


def test_rotating_sphere_true_flow_and_multiframe_accuracy():
    s = rotating_sphere()
    assert s["u"].max() == pytest.approx(np.radians(1.0) * 48, rel=0.01)   # omega R
    # the true flow moves the texture: frame 1 sampled back along the flow matches frame 0
    u, v = flow.horn_schunck_multiframe(s["frames"])
    rr, cc = np.mgrid[0:127, 0:127]
    inner = np.hypot(rr + 0.5 - 63.5, cc + 0.5 - 63.5) < 0.8 * 48
    epe = flow.endpoint_error(u, v, s["u_cube"], s["v_cube"])[inner].mean()
    assert epe < 0.25 * s["u"].max()
    u2, v2 = flow.horn_schunck(s["frames"][0], s["frames"][1], n_iter=32)
    assert epe < flow.endpoint_error(u2, v2, s["u_cube"], s["v_cube"])[inner].mean()


def test_rotating_sphere_frames_follow_the_true_flow():
    s = rotating_sphere(supersample=1)
    f0, f1 = s["frames"][0], s["frames"][1]
    rows, cols = np.nonzero(s["mask"] & (np.hypot(*np.mgrid[-63.5:64, -63.5:64]) < 30))
    from scipy.ndimage import map_coordinates
    back = map_coordinates(f1, [rows, cols + s["u"][rows, cols]], order=3)
    moved = np.abs(back - f0[rows, cols]).mean()
    still = np.abs(f1[rows, cols] - f0[rows, cols]).mean()
    assert moved < 0.2 * still


def test_error_measures():
    assert flow.angular_error(0.0, 0.0, 0.0, 0.0) == 0
    assert flow.endpoint_error([1.0, 0.0], [0.0, 2.0], [0.0, 0.0], [0.0, 0.0]).tolist() == [1, 2]


F = np.zeros((6, 6))


@pytest.mark.parametrize("call, exc, match", [
    (lambda: flow.derivatives(F, np.zeros((6, 5))), ValueError, "same shape"),
    (lambda: flow.derivatives(F, F, method="sobel"), ValueError, "`method`"),
    (lambda: flow.derivatives(np.zeros((1, 6)), np.zeros((1, 6))), ValueError, "`f0`"),
    (lambda: flow.normal_flow(F, F, eps=-1), ValueError, "`eps`"),
    (lambda: flow.horn_schunck(F, F, lam=0), ValueError, "`lam`"),
    (lambda: flow.horn_schunck(F, F, avg="gauss"), ValueError, "`avg`"),
    (lambda: flow.horn_schunck(F, F, derivatives="x"), ValueError, "`derivatives`"),
    (lambda: flow.horn_schunck(F, F, n_iter=1.5), TypeError, "`n_iter`"),
    (lambda: flow.horn_schunck(F, F, init=(F, F)), ValueError, r"`init\[0\]`"),
    (lambda: flow.horn_schunck(F, F, tol=-1), ValueError, "`tol`"),
    (lambda: flow.horn_schunck("a", F), TypeError, "`f0`"),
    (lambda: flow.horn_schunck_multiframe(F), ValueError, "`frames` must be 3-D"),
    (lambda: flow.horn_schunck_multiframe(np.zeros((1, 6, 6))), ValueError, "`frames`"),
    (lambda: flow.horn_schunck_multiframe(np.zeros((3, 6, 6)), iters_per_frame=0), ValueError,
     "`iters_per_frame`"),
    (lambda: flow.angular_error(F, F, F, np.zeros(3)), ValueError, "same shape"),
    (lambda: flow.endpoint_error(F, F, F, None), TypeError, "`v_true`"),
    (lambda: translating_pattern(kind="noise"), ValueError, "`kind`"),
    (lambda: translating_pattern(velocity=1.0), TypeError, "`velocity`"),
    (lambda: rotating_sphere(radius=-1), ValueError, "`radius`"),
    (lambda: rotating_sphere(supersample=0), ValueError, "`supersample`"),
])
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

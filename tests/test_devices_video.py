"""Television, tube, CCD, CID and A/D models (§2.3.1)."""
import numpy as np
import pytest
from scipy import special

import cvlib
from cvlib import devices as dv


def test_fields_weave_and_timing():
    frame = np.random.default_rng(0).normal(size=(525, 30))
    f0, f1 = dv.split_fields(frame)
    assert f0.shape == (263, 30) and f1.shape == (262, 30)
    assert np.array_equal(dv.weave(f0, f1), frame)
    t = dv.tv_timing()
    assert np.isclose(t["field_time"], 1 / 60) and np.isclose(t["frame_time"], 1 / 30)
    assert np.array_equal(dv.bob(f0, 0, 525)[0::2], f0) and np.array_equal(dv.bob(f1, 1, 525)[1::2], f1)


def test_interlaced_capture_of_a_moving_bar_combs():
    def scene(t):
        img = np.zeros((40, 60))
        c = int(10 + 600 * t)            # 10 pixels per field
        img[:, c:c + 5] = 1
        return img
    frame = dv.interlaced_capture(scene, 0.0)
    assert np.array_equal(frame[0::2], scene(0.0)[0::2]) and np.array_equal(frame[1::2], scene(1 / 60)[1::2])
    assert frame[0, 12] == 1 and frame[1, 12] == 0 and frame[1, 22] == 1


def test_lag_step_response_is_one_minus_lag_power():
    for lag in (dv.LAG["vidicon"], dv.LAG["plumbicon"]):
        y = dv.vidicon_lag(np.ones((10, 2, 2)), lag)
        assert np.allclose(y[:, 0, 0], 1 - lag ** np.arange(1, 11))
    assert np.allclose(dv.vidicon_lag(np.arange(5.0), 0.0), np.arange(5.0))


def test_dissector_snr_grows_with_sqrt_dwell():
    img = np.full((316, 316), 0.4)
    snr = [img.mean() / dv.dissector_scan(img, d, gain=50, seed=3).std() for d in (1.0, 4.0)]
    assert abs(snr[1] / snr[0] - 2) < 0.06
    assert dv.integration_time("orthicon", 1 / 30) / dv.integration_time("dissector", 1 / 30) == 525 * 300


def test_three_phase_clock_moves_one_cell_per_six_steps():
    high, charge = dv.three_phase_clock(4, 13)
    pos = [np.sum(np.arange(12) * c) for c in charge]
    assert np.isclose(pos[6] - pos[0], 3) and np.isclose(pos[12] - pos[6], 3)
    assert np.all(charge.sum(1) == 1) and np.all(high[charge > 0])


def test_shift_register_tail_is_negative_binomial():
    L, p, eps = 40, 30, 0.97
    q = np.zeros(L)
    q[p] = 1.0
    out = dv.shift_register(q, eps, n_out=L + 40)
    n = p + 1
    k = np.arange(0, 40)
    expect = special.comb(n + k - 1, k) * eps ** n * (1 - eps) ** k
    assert np.allclose(out[n - 1:n - 1 + 40], expect, atol=1e-12)
    assert np.allclose(out[:n - 1], 0)


def test_ccd_perfect_transfer_is_raster_order_and_charge_is_conserved():
    img = cvlib.data.camera()[:24, :32].astype(float)
    for mode in ("line", "frame"):
        assert np.array_equal(dv.ccd_readout(img, 1.0, mode), img.ravel())
        stream, left = dv.ccd_readout(img, 0.999, mode, return_residual=True)
        assert np.isclose(stream.sum() + left, img.sum())
        assert np.allclose(dv.stream_to_image(stream, img.shape), img, atol=0.05 * img.max())
    smeared = dv.ccd_readout(img, 1.0, "frame", smear=0.01)
    assert np.allclose(dv.stream_to_image(smeared, img.shape)[5],
                       img[5] + 0.01 * img[:5].sum(0))


def test_ccd_expose_statistics_and_blooming():
    q = dv.ccd_expose(np.full((200, 200), 100.0), 2.0, qe=0.5, seed=1)
    assert abs(q.mean() - 100) < 0.5 and abs(q.var() - 100) < 3
    spot = np.zeros((21, 5))
    spot[10, 2] = 1e5
    b = dv.ccd_expose(spot, 1.0, 1.0, full_well=1e4, seed=0)
    assert b.max() <= 1e4 and (b[:, 2] == 1e4).sum() >= 9 and b[:, [0, 1, 3, 4]].sum() == 0


def test_cid_random_access_is_fancy_indexing_in_any_order():
    q = np.random.default_rng(4).uniform(size=(8, 9))
    rows, cols = np.array([7, 0, 3, 3]), np.array([8, 0, 1, 5])
    assert np.array_equal(dv.cid_read(q, rows, cols), q[rows, cols])
    perm = [2, 0, 3, 1]
    assert np.array_equal(dv.cid_read(q, rows[perm], cols[perm]), q[rows, cols][perm])
    vals, after = dv.cid_read(q, rows, cols, destructive=True)
    assert np.all(after[rows, cols] == 0) and np.isclose(after.sum() + vals.sum(), q.sum())


def test_adc_dac_error_bound_and_rates():
    x = np.random.default_rng(5).uniform(-1, 2, 1000)
    for bits in (1, 8, 12):
        back = dv.dac(dv.adc(x, bits, (-1, 2)), bits, (-1, 2))
        assert np.abs(back - x).max() <= 3 / 2 ** (bits + 1) + 1e-12
    assert dv.adc([5.0], 8).tolist() == [255] and dv.adc([-5.0], 8).tolist() == [0]
    assert np.isclose(1 / dv.sample_rate(), 211.6e-9, rtol=1e-3) and dv.point_digitizer_time() == 5


def test_frame_average_noise_and_difference():
    rng = np.random.default_rng(6)
    frames = 0.5 + 0.1 * rng.normal(size=(16, 128, 128))
    assert abs(dv.frame_average(frames).std() / 0.1 - 0.25) < 0.01
    a, b = np.zeros((4, 4)), np.zeros((4, 4))
    b[1, 2] = 1
    assert dv.frame_difference(a, b, 0.5).sum() == 1


@pytest.mark.parametrize("call, match", [
    (lambda: dv.split_fields(np.ones((1, 3))), "at least"),
    (lambda: dv.weave(np.ones((3, 2)), np.ones((1, 2))), "equal line lengths"),
    (lambda: dv.bob(np.ones((2, 2)), 2), "`parity` must be one of"),
    (lambda: dv.interlaced_capture(np.ones((2, 2))), "`scene` must be a function"),
    (lambda: dv.tv_timing(1), "`n_lines` must be >= 2"),
    (lambda: dv.vidicon_lag(np.ones(3), 1.0), "`lag` must be in"),
    (lambda: dv.dissector_scan(-np.ones((2, 2))), "`img` must be >= 0"),
    (lambda: dv.integration_time("ccd"), "`kind` must be one of"),
    (lambda: dv.three_phase_clock(1), "`n_cells` must be >= 2"),
    (lambda: dv.shift_register(np.ones(3), 0.0), "`cte` must be in"),
    (lambda: dv.ccd_expose(np.ones((2, 2)), 1.0, qe=2), "`qe` must be in"),
    (lambda: dv.ccd_readout(np.ones((2, 2)), mode="interline"), "`mode` must be one of"),
    (lambda: dv.stream_to_image(np.ones(3), (2, 2)), "must hold 4 values"),
    (lambda: dv.cid_read(np.ones((2, 2)), [0, 5], [0, 0]), "inside the"),
    (lambda: dv.adc([0.5], 8, (1, 0)), "`v_range` must be"),
    (lambda: dv.dac([300], 8), r"`codes` must lie in \[0, 255\]"),
    (lambda: dv.sample_rate(0), "`lines` must be >= 1"),
    (lambda: dv.point_digitizer_time(300, 0), "`field_rate` must be > 0"),
    (lambda: dv.frame_average(np.ones(3)), "`frames` must be"),
    (lambda: dv.frame_difference(np.ones((2, 2)), np.ones((3, 3))), "same shape"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

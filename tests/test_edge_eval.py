"""Pratt's figure of merit (§3.3.4): exact cases, the exhaustive threshold search against a brute
force scan, and the Fig. 3.19 experiment's ordering."""
import numpy as np
import pytest

from cvlib.edges import evaluation as ee


@pytest.fixture
def column():
    ideal = np.zeros((16, 16), bool)
    ideal[:, 8] = True
    return ideal


def test_exact_values(column):
    assert ee.pratt_fom(column, column) == 1.0
    assert np.isclose(ee.pratt_fom(np.roll(column, 1, 1), column), 1 / (1 + 1 / 9))
    assert np.isclose(ee.pratt_fom(np.roll(column, 2, 1), column), 1 / (1 + 4 / 9))
    assert np.isclose(ee.pratt_fom(column | np.roll(column, 1, 1), column), 0.5 * (1 + 0.9))
    assert ee.pratt_fom(np.zeros_like(column), column) == 0.0
    half = column.copy()
    half[8:] = False
    assert np.isclose(ee.pratt_fom(half, column), 0.5)            # missing edges cost too
    assert np.isclose(ee.pratt_fom(np.roll(column, 3, 1), column, a=0.0), 1.0)


def test_best_threshold_equals_a_brute_force_scan(column):
    rng = np.random.default_rng(0)
    mag = rng.random(column.shape) + 0.8 * column
    T, F = ee.best_threshold_fom(mag, column)
    brute = max((ee.pratt_fom(mag >= t, column), t) for t in np.unique(mag))
    assert np.isclose(F, brute[0]) and np.isclose(ee.pratt_fom(mag >= T, column), F)
    coarse = ee.best_threshold_fom(mag, column, thresholds=np.quantile(mag, [0.5, 0.9]))
    assert coarse[1] <= F


def test_ideal_map_registration():
    assert np.flatnonzero(ee.ideal_step_map((2, 8), 4)[0]).tolist() == [3, 4]
    assert np.flatnonzero(ee.ideal_step_map((2, 7), 4, offset=0.5)[0]).tolist() == [3]


def test_fig_3_19_performance_falls_with_noise_and_operators_are_similar():
    out = ee.fom_vs_snr(("roberts", "sobel", "prewitt", "kirsch", "frei_chen"),
                        snrs=(1, 5, 20, 100), seeds=range(4))
    for op, f in out.items():
        assert np.all(np.diff(f) > -0.02), op            # better with less noise
        assert f[-1] > 0.95 and f[0] < 0.4, op
    # the 3 x 3 operators average noise: they beat Roberts at SNR 5
    assert min(out[k][1] for k in ("sobel", "prewitt", "kirsch", "frei_chen")) > out["roberts"][1]
    assert abs(out["sobel"][2] - out["prewitt"][2]) < 0.1   # "surprisingly similar"


def test_crack_precision_recall_against_a_loop():
    rng = np.random.default_rng(0)
    det = (rng.random((7, 8)) < 0.2, rng.random((8, 7)) < 0.2)
    ref = (rng.random((7, 8)) < 0.2, rng.random((8, 7)) < 0.2)
    def near(a, b, axis):   # is there a True in b within 1 step across (rows for H, cols for V)?
        out = np.zeros_like(a)
        for r, c in np.argwhere(a):
            lo = [r, c]; hi = [r + 1, c + 1]
            lo[axis] = max(lo[axis] - 1, 0); hi[axis] += 1
            out[r, c] = b[lo[0]:hi[0], lo[1]:hi[1]].any()
        return out
    p = (near(det[0], ref[0], 0).sum() + near(det[1], ref[1], 1).sum()) / (det[0].sum() + det[1].sum())
    r = (near(ref[0], det[0], 0).sum() + near(ref[1], det[1], 1).sum()) / (ref[0].sum() + ref[1].sum())
    assert np.allclose(ee.crack_precision_recall(det, ref), (p, r))


def test_bad_input(column):
    with pytest.raises(ValueError, match="`ideal` must mark at least one"):
        ee.pratt_fom(column, np.zeros_like(column))
    with pytest.raises(ValueError, match="`ideal` must have shape"):
        ee.pratt_fom(column, column[:4])
    with pytest.raises(TypeError, match="`detected` must have a numeric dtype \\(bool\\)"):
        ee.pratt_fom(column.astype(float), column)
    with pytest.raises(ValueError, match="`a` must be >= 0"):
        ee.best_threshold_fom(column.astype(float), column, a=-1)
    with pytest.raises(ValueError, match="`operator` must be one of"):
        ee.edge_magnitude(np.zeros((4, 4)), "canny")
    with pytest.raises(ValueError, match="`seeds` must hold"):
        ee.fom_vs_snr(("sobel",), seeds=[])
    with pytest.raises(TypeError, match="`column` must be an integer"):
        ee.ideal_step_map((4, 4), 2.5)
    with pytest.raises(TypeError, match="`detected` must be a pair"):
        ee.crack_precision_recall(column, (column, column))

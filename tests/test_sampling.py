"""Sampling, resolution reduction, quantization and storage (§2.2.6) against skimage."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from skimage import measure, transform

import cvlib
from cvlib import sampling as sp


@pytest.fixture(scope="module")
def cam():
    return cvlib.data.camera()


def test_sample_and_sample2d_are_direct_evaluation():
    f = lambda x: np.sin(3 * x) + x
    x, vals = sp.sample(f, 0.1, 50, offset=0.3)
    assert np.allclose(vals, f(np.arange(50) * 0.1 + 0.3))
    g = lambda x, y: np.cos(x) * y
    img = sp.sample2d(g, 0.5, 0.25, (4, 6), offset=(1.0, 2.0))
    i, j = 3, 5
    assert np.isclose(img[i, j], g(1.0 + j * 0.5, 2.0 + i * 0.25))


@pytest.mark.parametrize("N", [16, 32, 64, 128, 256, 512])
def test_block_mean_equals_block_reduce_and_replication_equals_resize(cam, N):
    k = 512 // N
    small = sp.downsample(cam, k)
    assert np.array_equal(small, measure.block_reduce(cam.astype(float), (k, k), np.mean))
    big = sp.resample_to(cam, N)
    assert np.array_equal(big, transform.resize(small, (512, 512), order=0, preserve_range=True,
                                                anti_aliasing=False))
    assert np.isclose(big.mean(), cam.mean())


def test_decimation_and_prefilters():
    img = np.random.default_rng(0).normal(size=(40, 40, 3))
    assert np.array_equal(sp.downsample(img, 4, "decimate"), img[::4, ::4])
    zp = cvlib.data.zone_plate(size=256)
    ref = transform.resize(zp, (64, 64), anti_aliasing=True, order=0)
    # resize anti-aliases with sigma (k-1)/2 then samples block centres; we sample corners
    ours = sp.downsample(zp, 4, "decimate", prefilter="gaussian")
    assert ours.shape == ref.shape
    box = sp.downsample(zp, 4, "decimate", prefilter="box")
    assert np.allclose(box, sp.downsample(zp, 4))  # area integration = a finite-area detector


def test_quantization_float_rule_equals_bit_shift():
    u8 = np.arange(256, dtype=np.uint8)
    for m in range(1, 9):
        assert np.array_equal(sp.quantize_codes(u8, m), u8 >> (8 - m))
        assert np.array_equal(sp.quantize_codes(u8 / 256.0, m), u8 >> (8 - m))
    assert np.array_equal(sp.quantize_codes(u8, 8), u8)


@settings(max_examples=40, deadline=None)
@given(m=st.integers(1, 8), seed=st.integers(0, 1000))
def test_quantize_levels_error_and_idempotence(m, seed):
    x = np.random.default_rng(seed).uniform(0, 1, 500)
    q = sp.quantize(x, m)
    assert len(np.unique(q)) <= 2 ** m
    assert np.abs(q - x).max() <= 0.5 / 2 ** m + 1e-12
    assert np.array_equal(sp.quantize(q, m), q)
    s = sp.quantize(x, m, "stretch")
    assert s.min() >= 0 and s.max() <= 1


# Table 2.3 as printed in the book (rows m = 1..8, columns N = 32, 64, 128, 256, 512)
TABLE_2_3 = [[128, 512, 2048, 8192, 32768], [256, 1024, 4096, 16384, 65536],
             [512, 2048, 8192, 32768, 131072], [512, 2048, 8192, 32768, 131072]] + \
            [[1024, 4096, 16384, 65536, 262144]] * 4


def test_storage_reproduces_table_2_3():
    got = [[sp.storage_bytes(N, m) for N in (32, 64, 128, 256, 512)] for m in range(1, 9)]
    assert got == TABLE_2_3
    assert sp.storage_bytes(32, 3, "dense") == 384
    assert sp.storage_bytes(10, 12) == 200


@pytest.mark.parametrize("call, match", [
    (lambda: sp.sample(3, 1.0, 2), "`f` must be a function"),
    (lambda: sp.sample(np.sin, 0, 2), "`x0` must be > 0"),
    (lambda: sp.sample2d(np.add, 1, 1, (0, 2)), r"`shape\[0\]` must be >= 1"),
    (lambda: sp.downsample(np.ones((4, 4)), 8), "`factor` must be <="),
    (lambda: sp.downsample(np.ones((4, 4)), 2, "median"), "`method` must be one of"),
    (lambda: sp.downsample(np.ones((4, 4)), 2, "decimate", "sinc"), "`prefilter` must be one of"),
    (lambda: sp.replicate(np.ones((2, 2)), 0), "`factor` must be >= 1"),
    (lambda: sp.resample_to(np.ones((6, 6)), 4), "divisible"),
    (lambda: sp.quantize_codes(np.ones(3), 9), "`bits` must be <= 8"),
    (lambda: sp.quantize_codes(np.full(3, 2.0), 2), r"must lie in \[0, 1\]"),
    (lambda: sp.quantize_codes(np.ones(3, np.int32), 2), "uint8 or float"),
    (lambda: sp.quantize(np.ones(3) / 2, 2, "nearest"), "`reconstruct` must be one of"),
    (lambda: sp.storage_bytes(32, 0), "`m` must be >= 1"),
    (lambda: sp.storage_bytes(32, 2, "bitwise"), "`packing` must be one of"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

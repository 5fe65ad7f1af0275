"""IHS, opponent and YIQ transforms (§2.2.5) against atan2, skimage.color and matrix algebra."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from skimage import color as skcolor

from cvlib.color import spaces as cs


@pytest.fixture(scope="module")
def colours():
    rng = np.random.default_rng(0)
    return np.concatenate([rng.uniform(0, 1, (20000, 3)),
                           rng.integers(0, 256, (20000, 3)) / 255.0])


def test_hue_equals_atan2_form(colours):
    r, g, b = colours.T
    ref = np.arctan2(np.sqrt(3) * (g - b), 2 * r - g - b) % (2 * np.pi)
    h = cs.hue(colours)
    ok = ~np.isnan(h)
    d = np.angle(np.exp(1j * (h[ok] - ref[ok])))
    assert np.abs(d).max() < 1e-9 and ok.mean() > 0.99


def test_hues_of_primaries_and_secondaries_and_grey_singularity():
    prim = np.array([[1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1], [1, 0, 1]], float)
    assert np.allclose(cs.hue(prim), np.arange(6) * np.pi / 3, atol=1e-12)
    assert np.isnan(cs.hue([0.3, 0.3, 0.3])) and cs.hue([0.3, 0.3, 0.3], undefined=-1.0) == -1


def test_hue_close_to_skimage_hsv_hue(colours):
    grey = np.ptp(colours, axis=1) < 1e-6
    h = cs.hue(colours[~grey])
    hsv = skcolor.rgb2hsv(colours[~grey][None])[0, :, 0] * 2 * np.pi
    assert np.abs(np.angle(np.exp(1j * (h - hsv)))).max() < 0.02


def test_saturation_cases_and_distance(colours):
    assert np.allclose(cs.saturation([[0.0, 0.4, 0.9], [0.7, 0.0, 0.1]]), 1)
    assert np.allclose(cs.saturation(np.full((3, 3), 0.4)), 0)
    s = cs.saturation(colours)
    assert s.min() >= -1e-12 and s.max() <= 1 + 1e-12
    mean = colours.mean(1, keepdims=True)
    assert np.allclose(cs.saturation_distance(colours), np.linalg.norm(colours - mean, axis=1))


def test_ihs_round_trip_and_intensity(colours):
    ihs = cs.rgb2ihs(colours)
    keep = ihs[:, 2] > 1e-3
    assert np.allclose(cs.ihs2rgb(ihs[keep]), colours[keep], atol=1e-9)
    assert np.allclose(ihs[:, 0], colours.sum(1))


@settings(max_examples=60, deadline=None)
@given(i=st.floats(0.1, 3.0), h=st.floats(0, 2 * np.pi - 1e-9), s=st.floats(0, 1))
def test_ihs_inverse_then_forward(i, h, s):
    rgb = cs.ihs2rgb([i, h, s])
    assert np.isclose(rgb.sum(), i) and np.isclose(cs.saturation(rgb), s, atol=1e-9)
    if s > 1e-6:
        assert abs(np.angle(np.exp(1j * (cs.hue(rgb) - h)))) < 1e-7


def test_printed_hue_breaks(colours):
    printed, fixed = cs.hue_as_printed(colours), cs.hue(colours)
    assert np.isnan(printed).mean() > 0.2
    ok = ~np.isnan(printed) & ~np.isnan(fixed)
    assert np.abs(printed[ok] - fixed[ok]).max() > 0.1


def test_opponent_matrices(colours):
    for variant, det in (("book", -9), ("rg", -6)):
        m = cs.OPPONENT_MATRICES[variant]
        assert np.isclose(np.linalg.det(m), det)
        opp = cs.rgb2opponent(colours, variant)
        assert np.allclose(opp, np.matmul(colours, m.T))
        assert np.allclose(cs.opponent2rgb(opp, variant), colours)
        assert np.allclose(opp[:, 2], colours.sum(1))  # W - Bk is the IHS intensity
        assert np.allclose(cs.rgb2opponent([0.4, 0.4, 0.4], variant), [0, 0, 1.2])
    m = cs.OPPONENT_MATRICES["rg"]
    assert np.allclose(m @ m.T, np.diag(np.diag(m @ m.T)))  # orthogonal rows
    assert cs.OPPONENT_MATRICES["book"][0] @ cs.OPPONENT_MATRICES["book"][1] == 3


def test_yiq_against_skimage(colours):
    sk = skcolor.rgb2yiq(colours[None])[0]
    assert np.allclose(cs.rgb2yiq(colours, "ntsc"), sk, atol=1e-12)
    assert np.abs(cs.rgb2yiq(colours, "book") - sk).max() < 0.015
    assert np.allclose(cs.yiq2rgb(sk, "ntsc"), skcolor.yiq2rgb(sk[None])[0], atol=1e-9)
    iqy = cs.rgb2yiq(colours, order="IQY")
    assert np.allclose(iqy[:, 2], cs.rgb2yiq(colours)[:, 0])
    assert np.allclose(cs.yiq2rgb(iqy, order="IQY"), colours)
    assert np.allclose(cs.YIQ_MATRICES["book"][1:].sum(1), 0) and np.isclose(cs.YIQ_MATRICES["book"][0].sum(), 1)


@pytest.mark.parametrize("call, match", [
    (lambda: cs.hue([1.0, 2.0]), r"`rgb` must have shape \(..., 3\)"),
    (lambda: cs.hue([1.0, 2.0, 3.0], undefined="x"), "must be"),
    (lambda: cs.hue_as_printed("rgb"), "`rgb` must be an array"),
    (lambda: cs.saturation(np.ones((2, 4))), r"`rgb` must have shape"),
    (lambda: cs.saturation_distance([[np.nan, 0, 0]]), "`rgb` must be finite"),
    (lambda: cs.rgb2ihs(np.ones(2)), r"`rgb` must have shape"),
    (lambda: cs.ihs2rgb([np.inf, 0, 0]), "must be finite"),
    (lambda: cs.ihs2rgb([1.0, 0]), r"`ihs` must have shape"),
    (lambda: cs.rgb2opponent([1.0, 0, 0], "hering"), "`variant` must be one of"),
    (lambda: cs.opponent2rgb([1.0, 0], "book"), r"`opp` must have shape"),
    (lambda: cs.rgb2yiq([1.0, 0, 0], "pal"), "`coeffs` must be one of"),
    (lambda: cs.yiq2rgb([1.0, 0, 0], order="QIY"), "`order` must be one of"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()

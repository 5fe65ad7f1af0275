"""Kirsch, compass templates and Frei-Chen (§3.3.1-§3.3.2): brute-force loops, exact cases and
orthonormality."""
import numpy as np
import pytest
from scipy import ndimage as ndi

from cvlib.edges import templates as et

KIRSCH_PRINTED = np.array([  # the eight masks as written in the spec (correlation, y down)
    [[5, 5, 5], [-3, 0, -3], [-3, -3, -3]], [[-3, 5, 5], [-3, 0, 5], [-3, -3, -3]],
    [[-3, -3, 5], [-3, 0, 5], [-3, -3, 5]], [[-3, -3, -3], [-3, 0, 5], [-3, 5, 5]],
    [[-3, -3, -3], [-3, 0, -3], [5, 5, 5]], [[-3, -3, -3], [5, 0, -3], [5, 5, -3]],
    [[5, -3, -3], [5, 0, -3], [5, -3, -3]], [[5, 5, -3], [5, 0, -3], [-3, -3, -3]]])


def test_kirsch_masks_are_the_printed_ones():
    assert np.array_equal(et.kirsch_masks(), KIRSCH_PRINTED)


def brute_kirsch(f, absolute):
    """|5 S_k - 3 T_k| over the ring A0..A7, written out as a loop."""
    H, W = f.shape
    p = np.pad(f, 1, mode="symmetric")
    mag, code = np.zeros((H, W)), np.zeros((H, W), int)
    for r in range(H):
        for c in range(W):
            ring = [p[r + 1 + dr, c + 1 + dc] for dr, dc in et.KIRSCH_RING]
            vals = []
            for k in range(8):
                s = sum(ring[(k + j) % 8] for j in range(3))
                t = sum(ring) - s
                vals.append(abs(5 * s - 3 * t) if absolute else 5 * s - 3 * t)
            mag[r, c], code[r, c] = max(1.0, max(vals)), int(np.argmax(vals))
    return mag, code


@pytest.mark.parametrize("absolute", [False, True])
def test_kirsch_equals_the_ring_formula(absolute):
    f = np.random.default_rng(0).integers(0, 10, (9, 11)).astype(float)
    mag, k = et.kirsch(f, absolute=absolute)
    bm, bk = brute_kirsch(f, absolute)
    assert np.allclose(mag, bm) and np.array_equal(k, bk)


@pytest.mark.parametrize("absolute", [False, True])
def test_kirsch_equals_the_eight_mask_correlations(absolute):
    """The printed masks, correlated by scipy.ndimage: exact on integers, to rounding else."""
    rng = np.random.default_rng(3)
    for f, tol in ((rng.integers(0, 256, (40, 50)).astype(float), 0.0),
                   (rng.normal(0, 30, (40, 50)), 1e-12)):
        r = np.stack([ndi.correlate(f, m, mode="reflect") for m in KIRSCH_PRINTED.astype(float)])
        r = np.abs(r) if absolute else r
        mag, k = et.kirsch(f, absolute=absolute)
        assert np.max(np.abs(mag - np.maximum(1.0, r.max(0)))) <= tol * np.abs(r).max()
        assert np.array_equal(k, np.argmax(r, axis=0))


def test_kirsch_exact_step_cases():
    h = 2.5
    a = np.zeros((3, 3)); a[:, 2] = h          # left, centre 0; right h
    b = np.zeros((3, 3)); b[:, 1:] = h         # left 0; centre, right h
    assert et.kirsch(a)[0][1, 1] == 15 * h and et.kirsch(a)[1][1, 1] == 2
    responses = [ndi.correlate(b, m, mode="reflect")[1, 1] for m in et.kirsch_masks()]
    assert np.allclose(np.array(responses) / h, [1, 9, 9, 9, 1, -7, -15, -7])
    assert et.kirsch(b)[0][1, 1] == 9 * h and et.kirsch(b)[1][1, 1] == 1   # tie -> lowest k
    assert et.kirsch(b, absolute=True)[0][1, 1] == 15 * h
    assert et.kirsch(b, absolute=True)[1][1, 1] == 6                      # ambiguous by pi
    assert np.all(et.kirsch(np.full((4, 4), 7.0))[0] == 1)


def test_compass_templates_are_antisymmetric_and_point_to_the_bright_side():
    for s in (1, 2, 3):
        t = et.compass_templates(s)
        assert t.shape == (4, 2 * s + 1, 2 * s + 1)
        assert np.array_equal(t, -t[:, ::-1, ::-1])
    assert np.array_equal(et.compass_templates()[0], [[-1, 0, 1]] * 3)
    rows, cols = np.mgrid[0:9, 0:9]
    for d in range(8):                          # a ramp rising toward d * 45 degrees
        phi = np.deg2rad(45 * d)
        ramp = np.cos(phi) * cols + np.sin(phi) * rows
        for s in (1, 2):
            _, code = et.template_edges(ramp, et.compass_templates(s))
            assert code[4, 4] == d


def test_frei_chen_basis_is_orthonormal_with_the_documented_signs():
    b = et.frei_chen_basis()
    assert np.allclose(b.reshape(9, 9) @ b.reshape(9, 9).T, np.eye(9), atol=1e-12)
    top = np.zeros((3, 3)); top[0] = 1
    left = np.zeros((3, 3)); left[:, 0] = 1
    assert np.sum(b[1] * top) > 0 and np.sum(b[2] * left) > 0


def test_frei_chen_step_example_and_parseval():
    f = np.tile([0.0, 1.0, 1.0], (3, 1))
    c, a = et.frei_chen(f)
    centre = a[:, 1, 1]
    assert np.allclose(centre, [2, 0, -1.2071, 0.1464, -0.1464, 0.5, 0, 0, 0.5], atol=1e-4)
    assert np.isclose(np.sum(centre ** 2), 6.0)
    assert np.isclose(c[1, 1] ** 2, 0.24285, atol=1e-5)
    assert np.isclose(et.frei_chen(f, include_dc=False)[0][1, 1] ** 2, 0.72855, atol=1e-5)
    assert np.isclose(et.frei_chen(f, edge_set=(1, 2, 3, 4))[0][1, 1] ** 2, 0.25, atol=1e-9)
    assert np.isclose(et.frei_chen(f, (1, 2, 3, 4), include_dc=False)[0][1, 1] ** 2, 0.75)
    g = np.random.default_rng(0).normal(size=(12, 12))
    _, a = et.frei_chen(g)
    S = np.sum(a ** 2, axis=0)
    assert np.allclose(S[1:-1, 1:-1], (ndi.uniform_filter(g ** 2, 3) * 9)[1:-1, 1:-1])


def test_frei_chen_angle_criterion_accepts_b2_and_rejects_b1():
    # B2: a faint clean edge; B1: a strong window mostly outside the edge subspace (a line)
    faint = np.tile([0.0, 0.1, 0.1], (3, 1))
    line = np.tile([0.0, 3.0, 0.0], (3, 1)) + np.tile([0.0, 0.0, 0.5], (3, 1))
    T = np.deg2rad(45)
    assert et.frei_chen_edges(faint, T, include_dc=False)[1, 1]
    assert not et.frei_chen_edges(line, T, include_dc=False)[1, 1]
    E = lambda f: np.sum(et.frei_chen(f)[1][1:3, 1, 1] ** 2)
    assert E(line) > E(faint)        # a magnitude threshold would decide the other way round


def test_bad_input():
    with pytest.raises(TypeError, match="`absolute`"):
        et.kirsch(np.zeros((3, 3)), absolute="no")
    with pytest.raises(ValueError, match="`span` must be >= 1"):
        et.compass_templates(0)
    with pytest.raises(ValueError, match="`templates` must be 3-D"):
        et.template_edges(np.zeros((3, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`edge_set` must be <= 8"):
        et.frei_chen(np.zeros((3, 3)), edge_set=(1, 9))
    with pytest.raises(ValueError, match="distinct"):
        et.frei_chen(np.zeros((3, 3)), edge_set=(1, 1))
    with pytest.raises(TypeError, match="`edge_set` must be a sequence"):
        et.frei_chen(np.zeros((3, 3)), edge_set=2)
    with pytest.raises(ValueError, match="`theta_max` must be in"):
        et.frei_chen_edges(np.zeros((3, 3)), 0.0)

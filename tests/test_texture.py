"""Texture resolution (§6.2, Fig. 6.4) and texture region growing (§6.4, Exercise 6.8)."""
import numpy as np
import pytest

from cvlib import cooccurrence, texture
from cvlib.data.textures import lattice_blobs, weave


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("method", ["inertia", "autocorr"])
def test_resolution_lattice_recovers_the_disc_lattice(method, seed):
    f = lattice_blobs((256, 256), t1=(0, 12), t2=(10, 5), radius=3, jitter=1.0, noise=0.05,
                      seed=seed)
    t1, t2, area = texture.resolution_lattice(f, method=method)
    # the reduced basis of {(0, 12), (10, 5)} is (10, 5), (0, 12) (derived by hand)
    assert np.allclose(t1, [10, 5], atol=1) and np.allclose(t2, [0, 12], atol=1)
    assert area == pytest.approx(120, abs=12)


def test_weave_lattice_is_diagonal_with_twice_the_cell_area():
    t1, t2, area = texture.resolution_lattice(weave((192, 192), period=8))
    assert {tuple(t1), tuple(t2)} == {(-8.0, 8.0), (8.0, 8.0)} and area == 128


def test_inertia_map_equals_sgld_inertia_at_each_offset():
    f = np.random.default_rng(0).random((40, 48))
    D = texture.displacement_dissimilarity(f, max_shift=5, method="inertia", levels=8)
    q = cooccurrence.quantize(f, 8, method="equalize")
    for dr, dc in [(0, 1), (3, -2), (-5, 5), (2, 0)]:
        P = cooccurrence.sgld(q, offset=(dr, dc), levels=8, symmetric=False)
        assert D[5 + dr, 5 + dc] == pytest.approx(cooccurrence.sgld_inertia(P), rel=1e-9)


def test_autocorrelation_map_agrees_with_a_direct_sum():
    f = np.random.default_rng(1).random((30, 30))
    D = texture.displacement_dissimilarity(f, max_shift=4, method="autocorr")
    g = f - f.mean()
    for dr, dc in [(1, 2), (-3, 0), (4, -4)]:
        a = g[max(0, -dr):30 - max(0, dr), max(0, -dc):30 - max(0, dc)]
        b = g[max(0, dr):30 - max(0, -dr), max(0, dc):30 - max(0, -dc)]
        assert D[4 + dr, 4 + dc] == pytest.approx(max(0, 1 - np.mean(a * b) / np.mean(g * g)))


def test_reduce_lattice_keeps_the_lattice_and_shortens_the_basis():
    rng = np.random.default_rng(2)
    for _ in range(50):
        a, b = rng.integers(-20, 21, 2), rng.integers(-20, 21, 2)
        if a[0] * b[1] - a[1] * b[0] == 0:
            continue
        r1, r2 = texture.reduce_lattice(a, b)
        det = lambda p, q: p[0] * q[1] - p[1] * q[0]  # noqa: E731
        assert abs(det(r1, r2)) == pytest.approx(abs(det(a, b)))
        assert r1 @ r1 <= r2 @ r2 and abs(r1 @ r2) <= r1 @ r1 / 2 + 1e-9
        # both reduced vectors are integer combinations of a, b
        coeffs = np.linalg.solve(np.column_stack([a, b]), np.column_stack([r1, r2]))
        assert np.allclose(coeffs, np.round(coeffs))


def test_bad_inputs():
    with pytest.raises(ValueError, match="`method`"):
        texture.resolution_lattice(np.zeros((32, 32)), method="fft")
    with pytest.raises(ValueError, match="`max_shift` must be <="):
        texture.displacement_dissimilarity(np.zeros((16, 16)), max_shift=20)
    with pytest.raises(ValueError, match="not periodic"):
        texture.resolution_lattice(np.random.default_rng(0).random((64, 64)), max_shift=8)
    with pytest.raises(ValueError, match="independent"):
        texture.reduce_lattice([1, 2], [2, 4])
    with pytest.raises(ValueError, match="`t1` must have shape"):
        texture.reduce_lattice([1, 2, 3], [2, 4])

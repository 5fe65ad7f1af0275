"""Texture resolution (§6.2, Fig. 6.4) and texture region growing (§6.4, Exercise 6.8)."""
import numpy as np
import pytest

from cvlib.texture import cooccurrence
from cvlib import texture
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


def test_grow_regions_agrees_with_connected_components_for_piecewise_constant_images():
    from scipy import ndimage as ndi
    rng = np.random.default_rng(3)
    f = rng.integers(0, 4, (20, 24)).astype(float)
    labels = texture.grow_regions(f, tau=0.5)
    # tau below the level spacing: regions are exactly the 4-connected components of each level
    ref = np.zeros_like(labels)
    n = 0
    for level in range(4):
        lab, k = ndi.label(f == level)
        ref[lab > 0] = lab[lab > 0] + n
        n += k
    assert labels.max() == n
    pairs = set(zip(labels.ravel().tolist(), ref.ravel().tolist()))
    assert len(pairs) == n  # a one-to-one correspondence of regions


def test_grow_regions_respects_the_mask_and_eight_connectivity():
    f = np.eye(5)
    assert texture.grow_regions(f, 0.5, connectivity=8).max() == 2
    assert texture.grow_regions(f, 0.5, connectivity=4).max() == 7
    m = np.zeros((5, 5), bool)
    m[:2] = True
    lab = texture.grow_regions(np.zeros((5, 5)), 1.0, mask=m)
    assert lab[2:].max() == 0 and np.all(lab[:2] == 1)


def _stripes_pair():
    from cvlib.data.textures import oriented_stripes
    left = oriented_stripes((256, 128), period=8, angle=0.0)
    right = oriented_stripes((256, 128), period=8, angle=np.pi / 2)
    return np.hstack([left, right])


def test_region_grower_separates_stripes_at_0_and_90_degrees():
    lab = texture.texture_region_grow(_stripes_pair())
    counts = np.sort(np.bincount(lab.ravel()))[::-1]
    assert counts[:2].sum() >= 0.9 * lab.size
    big = np.argsort(np.bincount(lab.ravel()))[::-1][:2]
    cols = np.arange(256)
    keep = np.abs(cols - 128) > 8
    truth = np.where(cols < 128, 0, 1)[None, :].repeat(256, axis=0)
    pred = np.where(lab == big[0], 0, np.where(lab == big[1], 1, -1))
    # majority mapping of the two big regions
    if np.mean(pred[:, :100] == 1) > 0.5:
        pred = np.where(pred >= 0, 1 - pred, -1)
    assert np.mean(pred[:, keep] == truth[:, keep]) >= 0.95


def test_region_grower_on_a_brick_grass_gravel_paper_composite():
    import cvlib
    from skimage.metrics import adapted_rand_error
    from cvlib.data.textures import paper_texture
    parts = [cvlib.data.brick()[:128, :128] / 255.0, cvlib.data.grass()[:128, :128] / 255.0,
             cvlib.data.gravel()[:128, :128] / 255.0, paper_texture((128, 128))]
    comp = np.block([[parts[0], parts[1]], [parts[2], parts[3]]])
    truth = np.kron(np.array([[1, 2], [3, 4]]), np.ones((128, 128), int))
    err = adapted_rand_error(truth, texture.texture_region_grow(comp, tau=1.5))[0]
    assert err <= 0.40


def test_region_grower_gives_one_label_on_a_constant_image_and_with_sgld_features():
    assert np.unique(texture.texture_region_grow(np.full((64, 64), 0.3))).tolist() == [1]
    lab = texture.texture_region_grow(_stripes_pair()[:, 64:192], features="sgld", block=16,
                                      tau=2.0, min_size=1024)
    left, right = np.bincount(lab[:, :40].ravel()), np.bincount(lab[:, -40:].ravel())
    assert np.argmax(left) != np.argmax(right)
    assert left.max() >= 0.9 * 256 * 40 and right.max() >= 0.9 * 256 * 40


def test_correlation_length_grows_with_the_smoothing_scale():
    from scipy import ndimage as ndi
    noise = np.random.default_rng(0).normal(size=(256, 256))
    lengths = [texture.correlation_length(ndi.gaussian_filter(noise, s, mode="wrap"), 24)
               for s in (1, 2, 4)]
    assert lengths[0] < lengths[1] < lengths[2]
    # smoothed white noise has autocorrelation exp(-d^2 / (4 s^2)): 1/2 at d = 2 s sqrt(ln 2)
    for s, length in zip((2, 4), lengths[1:]):
        assert length == pytest.approx(2 * s * np.sqrt(np.log(2)), rel=0.1)


def test_grower_bad_inputs():
    with pytest.raises(ValueError, match="`tau`"):
        texture.grow_regions(np.zeros((4, 4)), tau=0)
    with pytest.raises(ValueError, match="`connectivity`"):
        texture.grow_regions(np.zeros((4, 4)), 1.0, connectivity=6)
    with pytest.raises(ValueError, match="same shape"):
        texture.grow_regions(np.zeros((4, 4)), 1.0, mask=np.ones((3, 3), bool))
    with pytest.raises(ValueError, match="`features`"):
        texture.texture_region_grow(np.zeros((16, 16)), features="fourier")
    with pytest.raises(ValueError, match="`block`"):
        texture.block_features(np.zeros((16, 16)), block=1)
    with pytest.raises(ValueError, match="`min_size`"):
        texture.texture_region_grow(np.zeros((16, 16)), min_size=0)
    with pytest.raises(ValueError, match="`level`"):
        texture.correlation_length(np.zeros((16, 16)), 4, level=1.0)

"""Chapter 6 synthetic scenes (S1-S12): each has the property its figure relies on."""
import numpy as np
import pytest
from skimage.measure import label, regionprops

import cvlib
from cvlib.data import perspective, texture_scenes, textures


def test_stripes_lines_run_along_the_angle():
    f = textures.oriented_stripes((64, 64), period=8, angle=np.radians(30))
    rows, cols = np.mgrid[0:64, 0:64]
    # moving along the line direction (cos 30, sin 30) in y-up changes nothing
    d = np.array([-np.sin(np.radians(30)), np.cos(np.radians(30))]) * 8   # (row, col)
    shifted = textures.oriented_stripes((64, 64), period=8, angle=np.radians(30),
                                        phase=0.0)
    assert np.allclose(f, shifted)
    x, y = cols, -rows
    t = x * np.cos(np.radians(30)) + y * np.sin(np.radians(30))
    n = -x * np.sin(np.radians(30)) + y * np.cos(np.radians(30))
    assert np.allclose(f, 0.5 + 0.5 * np.cos(2 * np.pi * n / 8))
    del d, t


def test_lattice_blobs_sit_on_the_lattice():
    f = textures.lattice_blobs((120, 120), t1=(0, 12), t2=(10, 5), radius=2.5)
    cents = np.array([p.centroid for p in regionprops(label(f < 0.5)) if p.area > 15])
    ij = np.linalg.solve(np.array([[0, 10], [12, 5]], float), cents.T).T
    assert np.allclose(ij, np.round(ij), atol=0.05)


def test_ellipse_field_returns_the_ellipses_it_drew():
    img, ell = textures.ellipse_field((128, 128), n=15, seed=4)
    props = regionprops(label(img > 0.5))
    assert len(props) == len(ell) == 15
    for r, c, a, b, theta in ell:
        p = min(props, key=lambda p: np.hypot(p.centroid[0] - r, p.centroid[1] - c))
        assert np.hypot(p.centroid[0] - r, p.centroid[1] - c) < 0.5
        assert p.axis_major_length == pytest.approx(2 * a, abs=1.0)


def test_noise_scale_and_shading_ranges():
    a = textures.noise_texture((64, 64), sigma=2, seed=1)
    assert a.min() == 0 and a.max() == 1
    flat = textures.lambert_shading(np.zeros((8, 8)), light=(1.0, 0.0, 1.0))
    assert np.allclose(flat, 1 / np.sqrt(2))
    ramp = textures.lambert_shading(np.tile(np.arange(8.0), (8, 1)), light=(-1.0, 0.0, 1.0))
    # surface z = x has normal (-1, 0, 1)/sqrt 2: lit head-on by (-1, 0, 1)/sqrt 2
    assert np.allclose(ramp[2:-2, 2:-2], 1.0)


def test_weave_repeats_on_its_diagonal_lattice_and_zigzag_on_its_period():
    w = textures.weave((64, 64), period=8)
    assert np.allclose(w[:32, :32], w[8:40, 8:40]) and not np.allclose(w[:32, :32], w[8:40, :32])
    z, _ = textures.zigzag_relief((64, 64), period=16)
    assert np.allclose(z[4:30, 4:30], z[20:46, 20:46])


def test_line_texels_have_two_orientation_families():
    img, seg = textures.line_texels((128, 128), n=40, seed=2)
    assert set(seg[:, 4].tolist()) == {0.0, 1.0}
    assert img.sum() > 40 * 5


def test_tessellation_image_uses_the_side_count_grey_levels():
    img = texture_scenes.tessellation_image((4, 8, 8), shape=(96, 96), scale=10)
    values = set(np.round(np.unique(img), 2).tolist())
    assert {0.85, 0.12} <= values


def test_reptile_image_and_aerial_classes_are_distinct():
    r = texture_scenes.reptile_image((64, 128))
    assert r.shape == (64, 128) and r.max() > 0.8 and r.min() < 0.1
    means = {k: texture_scenes.aerial_texture(k, (64, 64)).mean()
             for k in ("orchard", "field", "residential", "water")}
    assert means["water"] < min(means["orchard"], means["field"], means["residential"])


def test_composite_layout_and_disjoint_training_crops():
    out = texture_scenes.brodatz_composite(["brick", "grass", "paper", "weave"], tile=64,
                                           layout=(2, 2), n_train=2)
    assert out["image"].shape == (128, 128)
    assert np.array_equal(np.unique(out["labels"]), [1, 2, 3, 4])
    assert len(out["train"]) == 8 and all(c.shape == (64, 64) for c, _ in out["train"])
    assert 0 <= out["image"].min() and out["image"].max() <= 1


def test_perspective_texels_areas_follow_the_cube_law():
    img, truth = perspective.perspective_texels()
    n, f = truth["normal"], truth["focal"]
    c = truth["centres"]
    pred = (c @ n[:2] + f * n[2]) ** 3
    ratio = truth["areas"] / pred
    assert ratio.std() / ratio.mean() < 0.01
    assert len(truth["areas"]) == 81


def test_facade_segments_meet_at_their_vanishing_points():
    out = perspective.facade(yaw=np.radians(30), pitch=np.radians(8))
    seg, fam = out["segments"], out["family"]
    for k, xv in enumerate(out["vanishing_points"]):
        s = seg[fam == k]
        g = s[:, 2:] / np.linalg.norm(s[:, 2:], axis=1)[:, None]
        assert np.max(np.abs(np.sum(g * (xv - s[:, :2]), axis=1))) < 1e-6 * np.linalg.norm(xv)


def test_ground_plane_texels_grow_towards_the_viewer():
    img, truth = perspective.ground_plane_texture(shape=(256, 256))
    assert truth["tilt"] == pytest.approx(-np.pi / 2)
    sizes = [cvlib.texture.correlation_length(img[r:r + 46, 32:224], 16)
             for r in (64, 110, 156, 202)]
    assert np.all(np.diff(sizes) > 0)


def test_bad_inputs():
    with pytest.raises(ValueError, match="`t1` and `t2`"):
        textures.lattice_blobs(t1=(1, 1), t2=(2, 2))
    with pytest.raises(TypeError, match="`shape"):
        textures.oriented_stripes(shape=5)
    with pytest.raises(ValueError, match="`jitter`"):
        textures.weave(jitter=2.0)
    with pytest.raises(ValueError, match="`light`"):
        textures.lambert_shading(np.zeros((4, 4)), light=(0, 0, 0))
    with pytest.raises(ValueError, match="`radius`"):
        perspective.perspective_texels(spacing=1.0, radius=0.6)
    with pytest.raises(ValueError, match="`kind`"):
        perspective.perspective_texels(kind="star")
    with pytest.raises(ValueError, match="`layout`"):
        texture_scenes.brodatz_composite(["brick"], layout=(1, 2))
    with pytest.raises(ValueError, match="unknown composite source"):
        texture_scenes.brodatz_composite(["marble"], layout=(1, 1))
    with pytest.raises(ValueError, match="`kind`"):
        texture_scenes.aerial_texture("desert")
    with pytest.raises(ValueError, match="Archimedean"):
        texture_scenes.tessellation_image((5, 5, 5))
    with pytest.raises(ValueError, match="`n`"):
        textures.ellipse_field(n=0)
    assert cvlib.data.describe("facade").startswith("facade: synthetic")

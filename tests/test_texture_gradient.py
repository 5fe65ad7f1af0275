"""Region texels and texture gradients (§6.4.3, §6.5) against regionprops and analytic planes."""
import numpy as np
import pytest
from skimage.measure import label, regionprops

from cvlib.texture import plane as pp
from cvlib.texture import gradient as tg
from cvlib.texture import vanishing as vpm
from cvlib.data.perspective import perspective_texels
from cvlib.geometry import angdiff


def _ellipse(shape, r, c, A, B, theta):
    rows, cols = np.indices(shape)
    x, y = cols - c, -(rows - r)
    u = x * np.cos(theta) + y * np.sin(theta)
    w = -x * np.sin(theta) + y * np.cos(theta)
    return (u / A) ** 2 + (w / B) ** 2 <= 1


def test_ellipse_fit_matches_the_analytic_ellipse_and_regionprops():
    rng = np.random.default_rng(0)
    worst = np.zeros(3)
    for _ in range(60):
        theta = rng.uniform(-np.pi / 2, np.pi / 2)
        r, c = 50 + rng.uniform(-0.5, 0.5), 60 + rng.uniform(-0.5, 0.5)
        mask = _ellipse((101, 121), r, c, 20, 8, theta)
        e = tg.fit_ellipse_moments(mask)
        worst = np.maximum(worst, [abs(e["a"] - 40), abs(e["b"] - 16),
                                   abs(np.degrees(angdiff(2 * e["theta"], 2 * theta))) / 2])
        p = regionprops(mask.astype(int))[0]
        assert e["a"] == pytest.approx(p.axis_major_length, rel=1e-9)
        assert e["b"] == pytest.approx(p.axis_minor_length, rel=1e-9)
        theta_x = np.mod(p.orientation - np.pi / 2 + np.pi / 2, np.pi) - np.pi / 2
        assert abs(angdiff(2 * e["theta"], 2 * theta_x)) < 1e-9
        assert (e["row"], e["col"]) == pytest.approx(p.centroid, abs=1e-9)
    assert worst[0] < 0.75 and worst[1] < 0.75 and worst[2] < 1.0


def test_region_texels_match_regionprops_with_intensity():
    img = np.random.default_rng(1).random((60, 80))
    lab = label(img > 0.7)
    t = tg.region_texels(img, lab, min_area=10)
    props = {p.label: p for p in regionprops(lab, intensity_image=img) if p.area >= 10}
    assert sorted(t["label"].tolist()) == sorted(props)
    for rec in t:
        p = props[int(rec["label"])]
        assert rec["area"] == p.area
        assert rec["mean"] == pytest.approx(p.intensity_mean, rel=1e-9)
        assert (rec["row"], rec["col"]) == pytest.approx(p.centroid, abs=1e-9)
        assert rec["a"] == pytest.approx(p.axis_major_length, rel=1e-6, abs=1e-9)
        assert rec["b"] == pytest.approx(p.axis_minor_length, rel=1e-6, abs=1e-6)


def test_texel_summary_ranges():
    t = tg.region_texels(np.ones((80, 80)), label(_ellipse((80, 80), 40, 40, 30, 12, 0.3)), 1)
    s = tg.texel_feature_summary(t)
    assert s["count"] == 1 and s["elongation"][0] == pytest.approx(2.5, rel=0.02)
    assert s["theta"][0] == pytest.approx(0.3, abs=np.radians(1)) and s["theta"][1] < 1e-12


def test_exact_area_law_recovers_the_plane():
    for slant, tilt, f in [(50, 30, 500), (20, -100, 300), (65, 170, 800)]:
        n = pp.normal_from_slant_tilt(np.radians(slant), np.radians(tilt))
        xy = np.random.default_rng(2).uniform(-150, 150, (30, 2))
        areas = 3.0 * (xy @ n[:2] + f * n[2]) ** 3
        out = tg.texture_gradient_from_texels(xy, areas, focal=f)
        assert np.allclose(out["normal"], n, atol=1e-9)
        assert out["tilt"] == pytest.approx(np.radians(tilt))


@pytest.mark.parametrize("slant,tilt", [(55, 20), (40, -60), (65, 120)])
def test_size_gradient_on_rendered_circles_is_within_a_degree(slant, tilt):
    img, truth = perspective_texels(slant=np.radians(slant), tilt=np.radians(tilt))
    props = regionprops(label(img > 0.5))
    xy = np.array([[p.centroid[1] - 127.5, 127.5 - p.centroid[0]] for p in props])
    areas = np.array([p.area for p in props])
    out = tg.texture_gradient_from_texels(xy, areas, focal=truth["focal"])
    err = np.degrees(np.arccos(np.clip(out["normal"] @ truth["normal"], -1, 1)))
    assert err < 1.0
    assert abs(np.degrees(angdiff(out["tilt"], np.radians(tilt)))) < 1.0


def test_robust_fit_survives_merged_texels():
    n = pp.normal_from_slant_tilt(np.radians(45), np.radians(10))
    xy = np.random.default_rng(3).uniform(-150, 150, (60, 2))
    areas = (xy @ n[:2] + 500 * n[2]) ** 3 / 500
    areas[:5] *= 2.2    # five pairs of merged texels
    plain = tg.texture_gradient_from_texels(xy, areas, focal=500)
    robust = tg.texture_gradient_from_texels(xy, areas, focal=500, robust=True)
    err = lambda o: np.degrees(np.arccos(np.clip(o["normal"] @ n, -1, 1)))  # noqa: E731
    assert err(robust) < 0.5 < err(plain)


def test_orientation_from_ellipses_on_orthographic_circles():
    rng = np.random.default_rng(4)
    for slant_deg, tilt_deg in [(20, 35), (45, -70), (70, 100)]:
        s, t = np.radians(slant_deg), np.radians(tilt_deg)
        lab = np.zeros((360, 360), int)
        k = 0
        for i in range(5):
            for j in range(5):
                k += 1
                # orthographic image of a circle of radius 20: minor axis along the tilt
                m = _ellipse(lab.shape, 40 + 70 * i + rng.uniform(-.5, .5),
                             40 + 70 * j + rng.uniform(-.5, .5), 20, 20 * np.cos(s), t + np.pi / 2)
                lab[m] = k
        texels = tg.region_texels(np.ones(lab.shape), lab)
        tilt, slant = tg.orientation_from_ellipses(texels)
        assert abs(np.degrees(slant) - slant_deg) < 1.0
        assert abs(np.degrees(angdiff(2 * tilt, 2 * t)) / 2) < 1.0


def test_single_ellipse_formula():
    tilt, slant = tg.orientation_from_ellipse(10.0, 5.0, np.radians(30))
    assert np.degrees(slant) == pytest.approx(60) and np.degrees(tilt) == pytest.approx(120)


def test_bad_inputs():
    with pytest.raises(ValueError, match="at least one pixel"):
        tg.fit_ellipse_moments(np.zeros((4, 4), bool))
    with pytest.raises(TypeError, match="`mask`"):
        tg.fit_ellipse_moments(np.zeros((4, 4)))
    with pytest.raises(ValueError, match="same shape"):
        tg.region_texels(np.zeros((4, 4)), np.zeros((4, 5), int))
    with pytest.raises(ValueError, match="non-negative"):
        tg.region_texels(np.zeros((4, 4)), -np.ones((4, 4), int))
    with pytest.raises(TypeError, match="`texels`"):
        tg.texel_feature_summary(np.zeros(3))
    with pytest.raises(ValueError, match="one entry per texel"):
        tg.texture_gradient_from_texels(np.zeros((4, 2)), np.ones(3))
    with pytest.raises(ValueError, match="positive"):
        tg.texture_gradient_from_texels(np.zeros((4, 2)), -np.ones(4))
    with pytest.raises(ValueError, match="`focal`"):
        tg.texture_gradient_from_texels(np.random.rand(4, 2), np.ones(4), focal=-1)
    with pytest.raises(ValueError, match="0 <= b <= a"):
        tg.orientation_from_ellipse(1.0, 2.0, 0.0)
    with pytest.raises(ValueError, match="`weights`"):
        tg.orientation_from_ellipses(tg.region_texels(np.ones((5, 5)), np.ones((5, 5), int), 1),
                                     weights="length")
    with pytest.raises(TypeError, match="`texels`"):
        tg.orientation_from_ellipses([1, 2])


def test_texel_regions_split_touching_straws():
    # two overlapping bars of different grey: one region by grey level alone at a loose
    # tolerance, but not convex, so the second pass separates them
    f = np.full((60, 60), 0.1)
    f[28:33, 5:55] = 0.8          # horizontal straw
    f[5:55, 28:33] = 0.7          # vertical straw, on top
    lab = tg.texel_regions(f, tau=0.3, max_fraction=0.2)
    assert lab.max() >= 2
    t = tg.region_texels(f, lab)
    big = t[t["area"] > 100]
    angles = sorted(np.round(np.degrees(np.abs(big["theta"]))).tolist())
    assert len(big) >= 2 and angles[0] < 5 and angles[-1] > 85
    # a convex texel is left alone: one region
    g = np.full((40, 40), 0.1)
    g[10:30, 15:25] = 0.9
    assert tg.texel_regions(g, tau=0.3, max_fraction=0.5).max() == 1
    with pytest.raises(ValueError, match="`min_solidity`"):
        tg.texel_regions(g, min_solidity=1.5)
    with pytest.raises(ValueError, match="`sigma`"):
        tg.texel_regions(g, sigma=-1)


# The sweep of ch06_6 (after Fig. 6.24): five planes rendered by the scene generator, whose true
# normal is known, and the normal recovered from the texels by the three methods of §6.5.
# Measured on 2026-12-23 (degrees between estimated and true normal, over the five planes):
# size 0.12-0.28, shape 0.38-1.24, vanishing points 0.07-0.20. Each bound is the worst
# measured error plus about 50% of it, so a regression of that size in any method fails.
SWEEP_PLANES = [(55, 20), (35, 100), (35, -60), (70, 100), (70, -60)]   # (slant, tilt), deg
SWEEP_BOUNDS = {"size": 0.42, "shape": 1.9, "vanishing points": 0.3}     # deg


def _off_deg(n, truth_normal):
    """Angle (deg) between two unit normals, up to sign."""
    return float(np.degrees(np.arccos(min(1.0, abs(float(n @ truth_normal))))))


def _three_methods(slant, tilt):
    img, truth = perspective_texels(slant=np.radians(slant), tilt=np.radians(tilt), depth=30.0)
    texels = tg.region_texels(img, tg.texel_regions(img, tau=0.3))
    xy = np.column_stack([texels["xc"], texels["yc"]])
    # method 1: the size gradient (cube law)
    n_size = tg.texture_gradient_from_texels(xy, texels["area"], focal=truth["focal"])["normal"]
    # method 2: the ellipses' shape; its tilt is known mod 180 deg, so take the nearer of the two
    s_tilt, s_slant = tg.orientation_from_ellipses(texels)
    shape_off = min(_off_deg(pp.normal_from_slant_tilt(s_slant, s_tilt + m * np.pi),
                             truth["normal"]) for m in (0, 1))
    # method 3: lines through the grid's rows and columns, two vanishing points
    nearest = np.argmin(np.linalg.norm(xy[:, None] - truth["centres"][None], axis=2), axis=1)
    groups = [nearest // 9 == i for i in range(9)] + [nearest % 9 == j for j in range(9)]
    lines = np.array([vpm.line_through(xy[g]) for g in groups])
    res = vpm.vanishing_points(lines)
    plane = pp.plane_from_vanishing_points(res["points"][0], res["points"][1], truth["focal"],
                                           at_infinity=tuple(res["at_infinity"]))
    return len(truth["centres"]), len(texels), {
        "size": _off_deg(n_size, truth["normal"]), "shape": shape_off,
        "vanishing points": _off_deg(plane["normal"], truth["normal"])}


@pytest.fixture(scope="module")
def sweep():
    return {case: _three_methods(*case) for case in SWEEP_PLANES}


@pytest.mark.parametrize("method", sorted(SWEEP_BOUNDS))
def test_sweep_each_method_recovers_the_true_normal_within_its_bound(sweep, method):
    for case, (drawn, found, off) in sweep.items():
        assert drawn == found == 81, case          # every texel segmented, none merged
        assert off[method] < SWEEP_BOUNDS[method], (case, off)


def test_sweep_shape_is_the_weakest_method_on_every_plane(sweep):
    # weak perspective limits the shape method: worse than both others on each plane
    for case, (_, _, off) in sweep.items():
        assert off["shape"] > max(off["size"], off["vanishing points"]), (case, off)

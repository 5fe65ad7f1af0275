"""Hidden tests of the Chapter 6 exercises (graded against ``impl.ch06``)."""
import numpy as np
import pytest
from _expect import _fail, array, boolean, close, equal, fail, number, reference, is_seq
from scipy import ndimage as ndi
from scipy import stats
from scipy.optimize import linear_sum_assignment

import cvlib


# --- Exercise 6.1 ---

def _windows(seed, n_windows=6, n=30, area=40.0, shift=0.0):
    rng = np.random.default_rng(seed)
    sets = []
    for k in range(n_windows):
        a = rng.normal(area + (shift if k % 2 else 0.0), 5.0, n)
        sets.append(np.column_stack([a, rng.normal(2.0, 0.3, n)]))
    return sets, [s[:, 0] for s in sets]


def _verdict(result, case):
    if not (is_seq(result) and len(result) == 2 and isinstance(result[1], dict)):
        _fail(f"{case}: expected a (bool, dict) pair, got {type(result).__name__}")
    ok, diag = result
    if not isinstance(ok, (bool, np.bool_)):
        _fail(f"{case}: the verdict must be True or False, got {type(ok).__name__}")
    for key in ("min_count", "mean_area", "max_window_discrepancy"):
        if key not in diag:
            _fail(f"{case}: the diagnostics have no {key!r}")
    return bool(ok), diag


@pytest.mark.points(2)
def test_ex6_1_accepts_windows_that_look_the_same(impl):
    for seed in range(5):
        sets, areas = _windows(seed)
        ok, diag = _verdict(impl.ch06.resolution_is_appropriate(sets, areas), f"seed {seed}")
        equal(ok, True, f"six windows of 30 texels from one distribution (seed {seed})")
        equal(int(diag["min_count"]), 30, f"min_count of six windows of 30 texels (seed {seed})")
        close(diag["mean_area"], np.concatenate(areas).mean(), f"mean_area (seed {seed})",
              rtol=1e-9)


def _verdict_of(impl, sets, areas, case, **kw):
    return _verdict(impl.ch06.resolution_is_appropriate(sets, areas, **kw), case)


@pytest.mark.points(1)
def test_ex6_1_rejects_too_few_texels(impl):
    # each rejection is paired with a scene just on the right side of the rule, so a verdict
    # that is always False earns nothing here
    sets, areas = _windows(1, n=2)
    ok, _ = _verdict_of(impl, sets, areas, "windows of 2 texels")
    equal(ok, False, "windows holding only 2 texels each (too close)")
    sets, areas = _windows(1, n=12)
    ok, diag = _verdict_of(impl, sets, areas, "windows of 12 texels")
    equal(ok, True, "windows of 12 texels each from one distribution (min_texels = 10)")
    sets, areas = _windows(3, n=12)
    sets[2], areas[2] = sets[2][:7], areas[2][:7]
    ok, diag = _verdict_of(impl, sets, areas, "one window of 7 texels among windows of 12")
    equal(int(number(diag["min_count"], "min_count")), 7, "min_count when one window holds 7 "
          "texels and the others 12")
    equal(ok, False, "one window of 7 texels among windows of 12 (min_texels = 10)")
    ok, _ = _verdict_of(impl, sets, areas, "min_texels=5", min_texels=5)
    equal(ok, True, "the same windows with min_texels=5")


@pytest.mark.points(1)
def test_ex6_1_rejects_blurred_texels(impl):
    sets, areas = _windows(2, area=1.5)
    sets = [np.column_stack([np.abs(s[:, 0]) * 0.04 + 1.0, s[:, 1]]) for s in sets]
    areas = [s[:, 0] for s in sets]
    ok, _ = _verdict_of(impl, sets, areas, "tiny texels")
    equal(ok, False, "texels of 1-2 pixels (too far: blurred into tone)")
    ok, _ = _verdict_of(impl, sets, areas, "tiny texels, min_area=1", min_area=1.0)
    equal(ok, True, "the same tiny texels with min_area=1")


@pytest.mark.points(2)
def test_ex6_1_rejects_windows_that_differ(impl):
    for seed in range(5):
        sets, areas = _windows(seed, shift=25.0)
        ok, diag = _verdict_of(impl, sets, areas, f"seed {seed}")
        equal(ok, False, f"half the windows with texel areas shifted by 5 sigma (seed {seed})")
        if not number(diag["max_window_discrepancy"], "max_window_discrepancy") > 1.0:
            _fail(f"seed {seed}: max_window_discrepancy should exceed 1 for a 5-sigma shift")
        ok, _ = _verdict_of(impl, sets, areas, f"seed {seed}, tol=1e6", tol=1e6)
        equal(ok, True, f"the same windows with a huge tolerance (seed {seed})")
    # a change in the second feature only (elongation): every feature counts
    rng = np.random.default_rng(61)
    sets = [np.column_stack([rng.normal(40, 5, 30), rng.normal(2.0 + (k % 2), 0.3, 30)])
            for k in range(6)]
    ok, _ = _verdict_of(impl, sets, [s[:, 0] for s in sets], "elongation shifted")
    equal(ok, False, "windows that differ only in their second feature (elongation)")


@pytest.mark.points(2)
def test_ex6_1_diagnostics_at_ordinary_inputs(impl):
    """min_count and mean_area exactly; the student's own discrepancy statistic by what the
    exercise asks of it: 0 for identical windows, independent of a feature's units, growing
    as the windows drift apart, and judged against `tol`."""
    rng = np.random.default_rng(610)
    for trial in range(3):
        sizes = rng.integers(12, 40, 5)
        sets = [np.column_stack([rng.normal(30, 4, n), rng.normal(1.5, 0.25, n),
                                 rng.gamma(2.0, 1.0, n) + 1]) for n in sizes]
        areas = [np.abs(s[:, 0]) for s in sets]
        case = f"five windows of unequal size (trial {trial})"
        ok, diag = _verdict_of(impl, sets, areas, case)
        equal(int(number(diag["min_count"], "min_count")), int(sizes.min()), f"min_count of {case}")
        close(diag["mean_area"], np.concatenate(areas).mean(), f"mean_area over {case}",
              rtol=1e-9)
        same = [sets[0].copy() for _ in range(4)]
        _, d0 = _verdict_of(impl, same, [s[:, 0] for s in same], "four identical windows")
        close(d0["max_window_discrepancy"], 0.0, "max_window_discrepancy of four identical "
              "windows", rtol=0, atol=1e-9)
        base = number(diag["max_window_discrepancy"], "max_window_discrepancy")
        scaled = [s * [1.0, 1000.0, 0.01] for s in sets]
        _, d1 = _verdict_of(impl, scaled, areas, "the same windows in other units")
        close(d1["max_window_discrepancy"], base, f"max_window_discrepancy of {case} with two "
              "features in other units (it must not depend on units)", rtol=1e-6)
        drift = [s + [0.0, 0.0, 3.0 * k] for k, s in enumerate(sets)]
        ok2, d2 = _verdict_of(impl, drift, areas, "the third feature drifting")
        if not number(d2["max_window_discrepancy"], "max_window_discrepancy") > base:
            fail(f"{case}: letting the third feature drift from window to window must raise "
                 "max_window_discrepancy")
        equal(ok2, False, f"{case} with the third feature drifting by several deviations")
        ok3, _ = _verdict_of(impl, drift, areas, "tol=1e9", tol=1e9)
        equal(ok3, True, f"{case} with the third feature drifting, tol=1e9")


@pytest.mark.points(2)
def test_ex6_1_rules_at_their_limits(impl):
    """"At least" and "at most" taken at their word, a statistic that holds for windows of two
    texels, for two windows and for a feature that never varies, and that sees a window off in
    either direction."""
    sets, areas = _windows(4, n=10)
    ok, diag = _verdict_of(impl, sets, areas, "windows of exactly 10 texels")
    equal(ok, True, "windows of exactly min_texels = 10 texels each from one distribution")
    ok, _ = _verdict_of(impl, sets, areas, "min_texels=11", min_texels=11)
    equal(ok, False, "the same windows of 10 texels with min_texels=11")
    d = number(diag["max_window_discrepancy"], "max_window_discrepancy")
    if not d > 0:
        fail("max_window_discrepancy of windows drawn at random must be above 0")
    ok, _ = _verdict_of(impl, sets, areas, "tol equal to the statistic", tol=d)
    equal(ok, True, "windows whose max_window_discrepancy equals tol (at most tol is accepted)")
    ok, _ = _verdict_of(impl, sets, areas, "tol just below the statistic", tol=d * (1 - 1e-6))
    equal(ok, False, "windows whose max_window_discrepancy is just above tol")
    # texel areas whose mean is exactly min_area (sums of quarters are exact in binary)
    rng = np.random.default_rng(611)
    offsets = [rng.integers(-8, 9, 15) / 4 for _ in range(4)]
    exact = [np.concatenate([4.0 + o, 4.0 - o]) for o in offsets]
    sets = [np.column_stack([a, rng.normal(2.0, 0.3, 30)]) for a in exact]
    ok, diag = _verdict_of(impl, sets, exact, "a mean texel area of exactly min_area")
    close(diag["mean_area"], 4.0, "mean_area of texels whose mean area is 4", rtol=1e-12)
    equal(ok, True, "texels whose mean area is exactly min_area = 4")
    ok, _ = _verdict_of(impl, sets, exact, "min_area=4.25", min_area=4.25)
    equal(ok, False, "the same texels with min_area=4.25")
    # identical windows: 0, however few texels and windows there are
    pair_of_texels = np.array([[30.0, 1.5], [38.0, 2.1]])
    for n_windows in (2, 3, 5):
        for texels in (pair_of_texels, np.vstack([pair_of_texels, [[33.0, 1.8]]])):
            same = [texels.copy() for _ in range(n_windows)]
            _, d0 = _verdict_of(impl, same, [s[:, 0] for s in same], "identical windows")
            close(d0["max_window_discrepancy"], 0.0, f"max_window_discrepancy of {n_windows} "
                  f"identical windows of {len(texels)} texels", rtol=0, atol=1e-9)
            moved = [texels + [3.0 * k, 0.0] for k in range(n_windows)]
            _, d1 = _verdict_of(impl, moved, [s[:, 0] for s in moved], "windows that differ")
            if not number(d1["max_window_discrepancy"], "max_window_discrepancy") > 1e-6:
                fail(f"max_window_discrepancy of {n_windows} windows of {len(texels)} texels "
                     "whose areas differ from window to window must be above 0")
    # a feature that is the same for every texel (all texels discs: elongation 1)
    sets, areas = _windows(5)
    discs = [np.column_stack([s[:, 0], np.ones(len(s))]) for s in sets]
    ok, _ = _verdict_of(impl, discs, areas, "a constant second feature")
    equal(ok, True, "windows from one distribution whose second feature is the same for every "
          "texel (all discs, elongation 1)")
    # one window off, below or above the others
    for sign, word in ((-1, "smaller"), (1, "larger")):
        sets, areas = _windows(6)
        sets[3] = sets[3] + [sign * 25.0, 0.0]
        ok, _ = _verdict_of(impl, sets, [s[:, 0] for s in sets], f"one window {word}")
        equal(ok, False, f"one window among six whose texels are 5 deviations {word}")


# --- Exercise 6.2 ---

@pytest.mark.points(3)
@pytest.mark.parametrize("shape,seed_pos,start", [((8, 8), (0, 0), 0), ((5, 7), (2, 3), 1),
                                                  ((6, 4), (5, 0), 0), ((1, 9), (0, 4), 1)])
def test_ex6_2_parallel_checkerboard(impl, shape, seed_pos, start):
    out = impl.ch06.checkerboard_parallel(shape[0], shape[1], seed_pos[0], seed_pos[1], start)
    if not (is_seq(out) and len(out) == 2):
        _fail("checkerboard_parallel must return (array, steps)")
    arr = array(out[0], f"the board for shape {shape}", shape=shape)
    rows, cols = np.indices(shape)
    expected = start ^ ((rows + cols - sum(seed_pos)) % 2)
    close(arr, expected, f"the parallel checkerboard of shape {shape} seeded at {seed_pos}",
          rtol=0, atol=0)
    farthest = int(np.abs(np.indices(shape) - np.reshape(seed_pos, (2, 1, 1))).sum(axis=0).max())
    equal(int(number(out[1], "steps")), farthest, f"number of parallel steps for {shape} "
          f"seeded at {seed_pos}")


@pytest.mark.points(1)
def test_ex6_2_which_grammars_run_in_parallel(impl):
    got = impl.ch06.parallel_suitability()
    if not isinstance(got, dict) or set(got) != {"shape", "tree", "array"}:
        _fail("parallel_suitability must return a dict with keys 'shape', 'tree', 'array'")
    equal({k: bool(v) for k, v in got.items()}, {"shape": False, "tree": True, "array": True},
          "the parallel suitability of shape, tree and array grammars")


# --- Exercise 6.3 ---

@pytest.mark.points(1)
def test_ex6_3_grammar_classes(impl):
    got = impl.ch06.grammar_classes()
    if not isinstance(got, dict) or set(got) != {"shape", "tree", "array"}:
        fail("grammar_classes must return a dict with keys 'shape', 'tree', 'array'")
    # shape grammars: context-sensitive as §6.3 defines them; a shape rule that erases markers
    # makes them unrestricted, so that answer is accepted too
    if got["shape"] not in ("context-sensitive", "unrestricted"):
        fail("grammar_classes: the class of shape grammars is not right")
    equal({k: got[k] for k in ("tree", "array")},
          {"tree": "context-free", "array": "context-sensitive"},
          "the classes of tree and array grammars")


@pytest.mark.points(2)
def test_ex6_3_context_free_decision(impl):
    g = cvlib.grammars.wire_braid_window_grammar()
    tree_rules = [([lhs], [term] + list(kids)) for lhs, alts in g.rules.items()
                  for term, kids in alts]
    equal(bool(impl.ch06.is_context_free(tree_rules)), True, "the wire-braid window grammar")
    board = cvlib.grammars.checkerboard_grammar()
    array_rules = [(list(r.lhs.ravel()), list(r.rhs.ravel())) for r in board.rules]
    equal(bool(impl.ch06.is_context_free(array_rules)), False, "the checkerboard grammar")
    shape_rules = [(["hexagon", "•"], ["hexagon", "hexagon", "•"])]
    equal(bool(impl.ch06.is_context_free(shape_rules)), False, "the hexagon shape grammar")
    equal(bool(impl.ch06.is_context_free([(["S"], ["a", "S"]), (["S"], ["a"])])), True,
          "the string grammar S -> aS | a")
    # "a single non-terminal": one symbol is not enough, it must be a non-terminal
    equal(bool(impl.ch06.is_context_free([(["S"], ["a", "S"]), (["a"], ["b"])])), False,
          "a grammar with a rule whose left side is one terminal symbol")
    equal(bool(impl.ch06.is_context_free([(["Tree"], ["x"]), (["Leaf"], ["y", "Tree"])])), True,
          "a grammar whose left sides are single multi-letter non-terminals")
    equal(bool(impl.ch06.is_context_free([(["A", "B"], ["c"])])), False,
          "a rule with two non-terminals on its left side")


@pytest.mark.points(1)
def test_ex6_3_raster_strings_separate_vertical_neighbours(impl):
    for width in (4, 16, 23):
        equal(int(impl.ch06.raster_string_distance(width, (2, 3), (3, 3))), width,
              f"vertically adjacent cells, width {width}")
        equal(int(impl.ch06.raster_string_distance(width, (2, 3), (2, 2))), 1,
              f"horizontally adjacent cells, width {width}")
    rng = np.random.default_rng(63)
    for _ in range(20):
        width = int(rng.integers(3, 40))
        a = (int(rng.integers(0, 9)), int(rng.integers(0, width)))
        b = (int(rng.integers(0, 9)), int(rng.integers(0, width)))
        # the array written out row by row, every cell a symbol of its own
        raster = [(r, c) for r in range(9) for c in range(width)]
        equal(int(impl.ch06.raster_string_distance(width, a, b)),
              abs(raster.index(a) - raster.index(b)),
              f"the string distance of two cells of an array {width} wide")


# --- Exercise 6.4 ---

def _texel_scene(seed, contrast, inverted=False):
    """Nine texels on a jittered grid; with `inverted`, every other one is dark (negated)."""
    rng = np.random.default_rng(seed)
    f = rng.normal(0, 0.05, (100, 100))
    rows, cols = np.mgrid[0:9, 0:5]
    template = (((rows - 4) / 4.5) ** 2 + ((cols - 2) / 2.5) ** 2 <= 1).astype(float)
    centres = []
    for i in range(3):
        for j in range(3):
            r, c = 18 + 30 * i + rng.integers(-3, 4), 18 + 30 * j + rng.integers(-3, 4)
            sign = -1 if inverted and (i + j) % 2 else 1
            f[r - 4:r + 5, c - 2:c + 3] += sign * contrast * template
            if sign > 0:
                centres.append((r, c))
    return f, contrast * template, np.array(centres, float)


@reference
def _checked_texel_scene(seed, contrast, inverted=False):
    """The scene, once its (bright) texels are confirmed by an independent reference."""
    from skimage.feature import match_template, peak_local_max
    f, template, centres = _texel_scene(seed, contrast, inverted)
    # independent reference: normalised cross-correlation peaks agree with the (bright) truth
    ncc = match_template(f, template, pad_input=True)
    ref = peak_local_max(ncc, min_distance=4, threshold_rel=0.5, exclude_border=False)
    assert np.max(np.min(np.linalg.norm(ref[:, None] - centres[None], axis=2), axis=0)) <= 2
    return f, template, centres


@pytest.mark.points(4)
@pytest.mark.parametrize("contrast", [1.0, 0.3])
def test_ex6_4_ght_finds_every_texel(impl, contrast):
    for seed in (1, 2):        # two of the four jittered grids; the dark-copy test has 0 and 3
        f, template, centres = _checked_texel_scene(seed, contrast)
        got = np.asarray(impl.ch06.detect_texels_ght(f.copy(), template.copy()), float)
        if got.ndim != 2 or got.shape[1] != 2:
            _fail(f"detect_texels_ght must return a (k, 2) array, got shape {got.shape}")
        d = np.linalg.norm(got[:, None] - centres[None], axis=2)
        if len(got) == len(centres):
            # pair each detection with a texel (nearest in either coordinate order) and compare
            # as arrays, so that a message can say the coordinates are swapped; 1.5 px per
            # coordinate is weaker than the 1.5 px distance checked below
            swapped = np.linalg.norm(got[:, None, ::-1] - centres[None], axis=2)
            gi, tj = linear_sum_assignment(np.minimum(d, swapped))
            close(got[gi], centres[tj], f"seed {seed}, contrast {contrast}: the texel centres "
                  "(row, col)", rtol=0.0, atol=1.5)
        if np.any(d.min(axis=0) > 1.5):
            _fail(f"seed {seed}, contrast {contrast}: {int(np.sum(d.min(axis=0) > 1.5))} of 9 "
                  "texels were not found within 1.5 px")
        if np.sum(d.min(axis=1) > 1.5) > 1:
            _fail(f"seed {seed}, contrast {contrast}: more than one false detection")


@pytest.mark.points(2)
def test_ex6_4_gradient_direction_rejects_dark_copies(impl):
    # A dark copy of the texel has the same edge pixels but opposite gradient directions: a
    # GHT that looks its votes up by direction gives it no peak; one that ignores the
    # direction detects it too. Truth: the scene's bright texels (confirmed by NCC).
    for seed, contrast in ((0, 1.0), (3, 0.3)):
        f, template, centres = _checked_texel_scene(seed, contrast, True)
        got = np.asarray(impl.ch06.detect_texels_ght(f.copy(), template.copy()), float)
        if got.ndim != 2 or got.shape[1] != 2:
            _fail(f"detect_texels_ght must return a (k, 2) array, got shape {got.shape}")
        d = np.linalg.norm(got[:, None] - centres[None], axis=2) if len(got) else \
            np.full((1, len(centres)), np.inf)
        if np.any(d.min(axis=0) > 1.5):
            _fail(f"seed {seed}, contrast {contrast}, bright and dark (inverted) copies of the "
                  f"texel: {int(np.sum(d.min(axis=0) > 1.5))} bright texels were not found "
                  "within 1.5 px")
        if np.sum(d.min(axis=1) > 1.5) > 1:
            _fail(f"seed {seed}, contrast {contrast}, bright and dark (inverted) copies of the "
                  "texel: more than one false detection - a dark copy has the opposite "
                  "gradient directions, so votes looked up by direction should not find it")


# --- Exercise 6.5 ---

@reference
def _grass():
    return cvlib.data.grass().astype(float) / 255


@reference
def _slanted_grass(slant):
    """Grass on a plane slanted by `slant` degrees, where it is valid, and the rows measured."""
    n = cvlib.texture.normal_from_slant_tilt(np.radians(slant), -np.pi / 2)
    img = cvlib.texture.warp_to_plane(_grass().copy(), n, 300.0, (256, 256))
    # (eroding by the 33 x 33 square, as two 33-long lines: the same mask, 15x faster)
    valid = ndi.binary_erosion(ndi.binary_erosion(img > 0, np.ones((33, 1))), np.ones((1, 33)))
    return img, valid, tuple(r for r in range(256) if valid[r].mean() > 0.5)


@pytest.mark.points(1)
@pytest.mark.parametrize("slant", [50, 60, 70])
def test_ex6_5_scale_grows_towards_the_viewer(impl, slant):
    img, valid, rows = _slanted_grass(slant)
    m = array(impl.ch06.local_scale_map(img.copy()), f"the scale map at slant {slant}",
              shape=img.shape)
    profile = [np.median(m[r][valid[r]]) for r in rows]
    if not stats.spearmanr(rows, profile)[0] > 0.8:
        _fail(f"slant {slant}: the scale does not grow steadily from far (top) to near "
              "(bottom) rows (Spearman correlation <= 0.8)")


def _scale_reference(f, window):
    """sqrt(local variance / local mean squared gradient), brute force over whole windows.

    Only pixels whose window lies inside the image are returned (the docstring does not fix
    how the border is handled). Population variance; a student's sample variance differs by
    (w^2 - 1)/w^2, inside the tolerance.
    """
    from numpy.lib.stride_tricks import sliding_window_view
    gr, gc = np.gradient(f)
    win = sliding_window_view(f, (window, window))
    var = win.var(axis=(-2, -1))
    g2 = sliding_window_view(gr ** 2 + gc ** 2, (window, window)).mean(axis=(-2, -1))
    return np.sqrt(var / g2)


@reference
def _scale_cases():
    """Three smooth random textures, their windows and reference scale maps (once per grading
    process)."""
    rng = np.random.default_rng(65)
    cases = []
    for shape, sigma, window in [((48, 60), 1.5, 9), ((40, 40), (1.0, 3.0), 7),
                                 ((80, 72), 2.0, 31)]:
        f = ndi.gaussian_filter(rng.normal(size=shape), sigma) + np.linspace(0, 1, shape[1])
        cases.append((shape, window, f, _scale_reference(f, window)))
    return tuple(cases)


@pytest.mark.points(3)
def test_ex6_5_the_scale_map_at_ordinary_inputs(impl):
    for shape, window, f, expected in _scale_cases():
        args = (f.copy(), window) if window != 31 else (f.copy(),)
        m = array(impl.ch06.local_scale_map(*args), f"local_scale_map of a {shape} texture",
                  shape=shape)
        h = window // 2
        close(m[h:shape[0] - h, h:shape[1] - h], expected,
              f"local_scale_map of a smooth random {shape[0]} x {shape[1]} texture with window "
              f"{window}, away from the border", rtol=2e-3)


@reference
def _grass_and_magnified():
    g = _grass()[:256, :256].copy()
    return g, ndi.zoom(g, 2, order=1)


@pytest.mark.points(1)
def test_ex6_5_scale_follows_magnification(impl):
    g, zoomed = _grass_and_magnified()
    m1 = np.asarray(impl.ch06.local_scale_map(g.copy()), float)
    m2 = np.asarray(impl.ch06.local_scale_map(zoomed.copy()), float)
    ratio = np.median(m2[64:448, 64:448]) / np.median(m1[32:224, 32:224])
    if not 1.4 <= ratio <= 2.6:
        _fail("magnifying the texture 2x should roughly double the local scale")


# --- Exercise 6.6 ---

def _dist(impl, name, n=64, **kw):
    out = impl.ch06.mask_spectral_distribution(cvlib.texture.laws_mask(name), n, **kw)
    if not (is_seq(out) and len(out) == 2):
        _fail("mask_spectral_distribution must return (ring_fractions, sector_fractions)")
    return np.asarray(out[0], float), np.asarray(out[1], float)


@pytest.mark.points(1)
def test_ex6_6_fractions_sum_to_one(impl):
    for name in ("L5L5", "E5L5", "R5R5", "S5W5"):
        rings, sectors = _dist(impl, name)
        close(rings.sum(), 1.0, f"sum of the ring fractions of {name}", rtol=1e-9)
        close(sectors.sum(), 1.0, f"sum of the sector fractions of {name}", rtol=1e-9)


@pytest.mark.points(2)
def test_ex6_6_rings_level_in_ripple_out(impl):
    lev, _ = _dist(impl, "L5L5")
    rip, _ = _dist(impl, "R5R5")
    equal(int(np.argmax(lev)), 0, "the ring holding most of L5L5's power")
    equal(int(np.argmax(rip)), len(rip) - 1, "the ring holding most of R5R5's power")
    close(lev[0], 0.746, "L5L5's innermost-ring fraction", rtol=0, atol=0.02)
    close(rip[-1], 0.842, "R5R5's outermost-ring fraction", rtol=0, atol=0.02)


@pytest.mark.points(2)
def test_ex6_6_sectors_see_edge_direction(impl):
    _, el = _dist(impl, "E5L5")
    _, le = _dist(impl, "L5E5")
    if not el[1] + el[2] > 0.8:
        _fail("E5L5 (horizontal edges) should put over 80% of its power at vertical "
              "frequencies, theta in [pi/4, 3pi/4)")
    if not le[0] + le[3] > 0.8:
        _fail("L5E5 (vertical edges) should put over 80% of its power at horizontal "
              "frequencies")
    _, rr = _dist(impl, "R5R5", n=65, edges=np.linspace(0, np.pi, 9))
    close(rr[:4], rr[4:], "R5R5's sectors rotated by 90 degrees (odd n)", rtol=0, atol=1e-9)


def _fractions_reference(h, n, radii, edges):
    """Ring and sector fractions from an explicit DFT, with the signed frequencies built by hand
    (U = col - n//2 and V = n//2 - row after centring, i.e. U = k_c, V = -k_r signed)."""
    h = np.asarray(h, float)
    k = np.arange(n)
    W = np.exp(-2j * np.pi * np.outer(k, np.arange(h.shape[0])) / n)
    Wc = np.exp(-2j * np.pi * np.outer(k, np.arange(h.shape[1])) / n)
    P = np.abs(W @ h @ Wc.T) ** 2
    signed = (k + n // 2) % n - n // 2
    U = np.broadcast_to(signed[None, :], (n, n))
    V = -np.broadcast_to(signed[:, None], (n, n))
    r, th = np.hypot(U, V), np.mod(np.arctan2(V, U), np.pi)
    rings = [P[(r >= a) & (r < b)].sum() for a, b in zip(radii[:-1], radii[1:])]
    sectors = [P[(th >= a) & (th < b)].sum() for a, b in zip(edges[:-1], edges[1:])]
    return np.array(rings) / P.sum(), np.array(sectors) / P.sum()


@pytest.mark.points(2)
def test_ex6_6_fractions_at_ordinary_inputs(impl):
    rng = np.random.default_rng(66)
    default_r = np.linspace(0, np.sqrt(2) * 32 / 2, 5)
    default_r[-1] += 1e-9
    default_e = np.linspace(0, np.pi, 5)
    for name in ("E5S5", "W5R5", "L5S5"):
        h = cvlib.texture.laws_mask(name)
        rings, sectors = _dist(impl, name, n=32)
        er, es = _fractions_reference(h, 32, default_r, default_e)
        close(rings, er, f"the ring fractions of {name} (n=32, default rings)", rtol=1e-6,
              scale=1.0)
        close(sectors, es, f"the sector fractions of {name} (n=32, default sectors)", rtol=1e-6,
              scale=1.0)
    h = rng.normal(size=(5, 5))
    radii, edges = np.array([0.0, 2.5, 6.0, 11.0, 30.0]), np.array([0.0, 0.4, 1.5, 2.2, np.pi])
    out = impl.ch06.mask_spectral_distribution(h.copy(), 40, radii=radii.copy(),
                                               edges=edges.copy())
    er, es = _fractions_reference(h, 40, radii, edges)
    close(out[0], er, "the ring fractions of a random 5 x 5 mask for given ring radii",
          rtol=1e-6, scale=1.0)
    close(out[1], es, "the sector fractions of a random 5 x 5 mask for given sector edges",
          rtol=1e-6, scale=1.0)


@pytest.mark.points(1)
def test_ex6_6_separable_response_of_any_two_vectors(impl):
    rng = np.random.default_rng(660)
    a, b = rng.normal(size=3), rng.normal(size=5)
    for n in (16, 21):
        got = array(impl.ch06.separable_response(a.copy(), b.copy(), n),
                    f"separable_response of a 3-vector down the rows and a 5-vector along the "
                    f"columns, n={n}", shape=(n, n))
        close(got, np.abs(np.fft.fft2(np.outer(a, b), (n, n))), f"the response of outer(a, b) "
              f"for two random vectors, n={n}", rtol=1e-9, scale=np.abs(a).sum() * np.abs(b).sum())


@pytest.mark.points(1)
def test_ex6_6_separable_response(impl):
    V = cvlib.texture.LAWS_VECTORS
    for a, b in (("E5", "S5"), ("R5", "L5")):
        got = array(impl.ch06.separable_response(V[a], V[b], 32), f"{a}{b} response",
                    shape=(32, 32))
        close(got, np.abs(np.fft.fft2(np.outer(V[a], V[b]), (32, 32))), f"the response of "
              f"{a}{b}", rtol=0, atol=1e-9)


# --- Exercise 6.7 ---

@pytest.mark.points(2)
def test_ex6_7_area_law_gives_the_normal(impl):
    for slant, tilt, f in [(50, 30, 500.0), (25, -120, 300.0)]:
        n = cvlib.texture.normal_from_slant_tilt(np.radians(slant), np.radians(tilt))
        xy = np.random.default_rng(slant).uniform(-150, 150, (40, 2))
        areas = 2.5 * (xy @ n[:2] + f * n[2]) ** 3
        coef = np.asarray(impl.ch06.area_law_coefficients(xy, areas), float)
        if coef.shape != (3,):
            _fail("area_law_coefficients must return three numbers (alpha, beta, gamma)")
        est = np.array([coef[0], coef[1], coef[2] / f])
        close(est / np.linalg.norm(est), n, f"the normal from the coefficients (slant {slant})",
              rtol=0, atol=1e-6)
        # the coefficients themselves: A^(1/3) = 2.5^(1/3) (n . (x, y, f))
        close(coef, np.cbrt(2.5) * np.array([n[0], n[1], f * n[2]]),
              f"(alpha, beta, gamma) for exact cubic areas (slant {slant})", rtol=1e-6)
    # noisy areas: the least-squares fit, not an exact solve of three equations
    rng = np.random.default_rng(670)
    xy = rng.uniform(-100, 100, (60, 2))
    areas = (0.01 * xy[:, 0] - 0.02 * xy[:, 1] + 4.0 + rng.normal(0, 0.05, 60)) ** 3
    A = np.column_stack([xy, np.ones(60)])
    expected = np.linalg.solve(A.T @ A, A.T @ np.cbrt(areas))
    close(np.asarray(impl.ch06.area_law_coefficients(xy.copy(), areas.copy()), float), expected,
          "(alpha, beta, gamma) fitted to 60 noisy texel areas", rtol=1e-6, scale=4.0)


@reference
def _perspective_texels(slant):
    img, truth = cvlib.data.perspective_texels(slant=np.radians(slant), tilt=np.radians(20))
    return img, np.asarray(truth["normal"], float), truth["focal"]


def _rectify_reference(f, normal, focal, out_shape, zoom):
    """The rectification as one homography (output (col, row) -> input (col, row)), warped by
    skimage; returns the image and where the source point lies safely inside `f`."""
    from skimage.transform import ProjectiveTransform, warp
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    z = np.array([0.0, 0.0, 1.0])
    across = np.cross(z, n)
    if np.linalg.norm(across) < 1e-12:                     # fronto-parallel: x and y
        e1, e2 = np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    else:
        # the docstring's axes without the tilt angle: (-sin t, cos t, 0) is z x n / |z x n|,
        # and n x e1 = (z - n_z n) / |z - n_z n| (the double cross product expanded)
        e1 = across / np.linalg.norm(across)
        e2 = (z - n[2] * n) / np.linalg.norm(z - n[2] * n)
    step = 1.0 / (focal * zoom)
    rows_out, cols_out = out_shape
    centre = z - step * (cols_out - 1) / 2 * e1 + step * (rows_out - 1) / 2 * e2
    M = np.column_stack([step * e1, -step * e2, centre])
    H_in, W_in = f.shape
    A = np.array([[focal, 0, (W_in - 1) / 2], [0, -focal, (H_in - 1) / 2], [0, 0, 1.0]])
    T = ProjectiveTransform(matrix=A @ M)
    out = warp(f, T, output_shape=out_shape, order=1, mode="constant", cval=0.0,
               preserve_range=True)
    rows, cols = np.indices(out_shape)
    src = T(np.column_stack([cols.ravel(), rows.ravel()]))
    inside = ((src[:, 0] > 1) & (src[:, 0] < W_in - 2) & (src[:, 1] > 1)
              & (src[:, 1] < H_in - 2)).reshape(out_shape)
    return out, inside


@pytest.mark.points(2)
def test_ex6_7_rectify_plane_at_ordinary_inputs(impl):
    rng = np.random.default_rng(67)
    f = ndi.gaussian_filter(rng.random((90, 120)), 2.0)
    for slant, tilt, focal, shape, zoom in [(40, 20, 150.0, (60, 70), 1.0),
                                            (55, -110, 90.0, (50, 64), 1.7),
                                            (0, 0, 120.0, (40, 45), 0.8)]:
        n = cvlib.texture.normal_from_slant_tilt(np.radians(slant), np.radians(tilt))
        got = array(impl.ch06.rectify_plane(f.copy(), n.copy(), focal, shape, zoom),
                    f"rectify_plane of a {f.shape} image", shape=shape)
        exp, inside = _rectify_reference(f, n, focal, shape, zoom)
        if inside.mean() < 0.3:
            raise AssertionError("test scene: too little of the plane is in view")
        close(np.where(inside, got, 0.0), np.where(inside, exp, 0.0),
              f"rectify_plane of a random smooth image, a plane of slant {slant} and tilt "
              f"{tilt} degrees, focal {focal}, zoom {zoom}", rtol=1e-6, scale=1.0)


def _blob_areas_and_axis_ratios(binary, margin):
    """Area and minor/major axis ratio of the 8-connected blobs of `binary` that lie more than
    `margin` pixels inside it, from the moments of each blob (the values of skimage's
    regionprops ``area`` and ``axis_minor_length / axis_major_length``, without its per-region
    Python loop)."""
    lab, n = ndi.label(binary, structure=np.ones((3, 3)))
    flat = lab.ravel()
    area = np.bincount(flat, minlength=n + 1)[1:]
    inside = np.array([b[0].start > margin and b[1].start > margin
                       and b[0].stop < binary.shape[0] - margin
                       and b[1].stop < binary.shape[1] - margin for b in ndi.find_objects(lab)],
                      bool).reshape(-1)
    r, c = (x.ravel().astype(float) for x in np.indices(binary.shape))
    mean = lambda w: np.bincount(flat, weights=w, minlength=n + 1)[1:] / area
    mr, mc = mean(r), mean(c)
    vrr, vcc, vrc = mean(r * r) - mr ** 2, mean(c * c) - mc ** 2, mean(r * c) - mr * mc
    half, dev = (vrr + vcc) / 2, np.hypot((vrr - vcc) / 2, vrc)   # the covariance's eigenvalues
    ratio = np.sqrt(np.maximum(half - dev, 0) / np.maximum(half + dev, 1e-12))
    return area[inside], ratio[inside]


@pytest.mark.points(2)
def test_ex6_7_rectified_texels_are_equal_circles(impl):
    for slant in (50, 60):
        img, normal, focal = _perspective_texels(slant)
        rect = array(impl.ch06.rectify_plane(img.copy(), normal.copy(), focal, (400, 400), 1.4),
                     f"the rectified image (slant {slant})", shape=(400, 400))
        areas, ratio = _blob_areas_and_axis_ratios(rect > 0.5, 2)
        whole = areas > 30
        areas, ratio = areas[whole], ratio[whole]
        if len(areas) < 50:
            _fail(f"slant {slant}: fewer than 50 whole texels in the rectified view")
        if not (areas.std() / areas.mean() < 0.05 and ratio.mean() > 0.95 and ratio.min() > 0.88):
            _fail(f"slant {slant}: the rectified texels are not equal circles (area spread, "
                  "or axis ratio)")


# --- Exercise 6.8 ---

def _stripes():
    left = cvlib.data.oriented_stripes(shape=(128, 128), period=8, angle=0.0)
    right = cvlib.data.oriented_stripes(shape=(128, 128), period=8, angle=np.pi / 2)
    return np.hstack([left, right])


@pytest.mark.points(1)
def test_ex6_8_separates_two_stripe_textures(impl):
    lab = array(impl.ch06.texture_region_grow(_stripes()), "labels", shape=(128, 256),
                dtype_kind="iu", why="integer region labels")
    counts = np.bincount(lab.ravel())
    big = np.argsort(counts)[::-1][:2]
    if counts[big].sum() < 0.9 * lab.size:
        _fail("the two largest regions should cover at least 90% of the image")
    cols = np.arange(256)
    keep = np.abs(cols - 128) > 8
    left_label = np.bincount(lab[:, :100].ravel()).argmax()
    right_label = np.bincount(lab[:, -100:].ravel()).argmax()
    if left_label == right_label:
        _fail("the two textures ended up in the same region")
    pred = np.where(lab == left_label, 0, np.where(lab == right_label, 1, -1))
    truth = (cols >= 128).astype(int)[None, :].repeat(128, axis=0)
    if np.mean(pred[:, keep] == truth[:, keep]) < 0.95:
        _fail("fewer than 95% of the pixels away from the boundary are in their texture's region")


@reference
def _stripe_shapes(kind):
    """Vertical stripes inside a disc (off centre) or a top band, horizontal ones around."""
    a = cvlib.data.oriented_stripes(shape=(128, 128), period=8, angle=0.0)
    b = cvlib.data.oriented_stripes(shape=(128, 128), period=8, angle=np.pi / 2)
    r, c = np.indices((128, 128))
    inside = (r - 75) ** 2 + (c - 50) ** 2 < 35 ** 2 if kind == "disc" else r < 48
    return np.where(inside, b, a), inside.astype(int) + 1


@pytest.mark.points(3)
@pytest.mark.parametrize("kind", ["disc", "band"])
def test_ex6_8_region_of_any_shape(impl, kind):
    from skimage.metrics import adapted_rand_error
    f, truth = _stripe_shapes(kind)
    if kind == "band":       # not a whole number of blocks: the last pixels take a block's label
        f, truth = f[:122, :123], truth[:122, :123]
    lab = array(impl.ch06.texture_region_grow(f.copy()), "labels", shape=f.shape,
                dtype_kind="iu", why="integer region labels")
    err = adapted_rand_error(truth, lab)[0]
    if err > 0.2:
        fail(f"a region of one stripe texture ({'a disc' if kind == 'disc' else 'a band'}) in "
             "another: the segmentation is too far from the truth (adapted Rand error above "
             "0.2)")


@reference
def _four_textures(off):
    """Brick | grass over gravel | paper, 128 x 128 each, cropped at offset 32 * off."""
    parts = [cvlib.data.brick()[32 * off:32 * off + 128, :128] / 255,
             cvlib.data.grass()[32 * off:32 * off + 128, :128] / 255,
             cvlib.data.gravel()[32 * off:32 * off + 128, :128] / 255,
             cvlib.data.paper_texture(shape=(128, 128), seed=off)]
    return np.block([[parts[0], parts[1]], [parts[2], parts[3]]])


@pytest.mark.points(3)
def test_ex6_8_four_natural_textures(impl):
    from skimage.metrics import adapted_rand_error
    truth = np.kron(np.array([[1, 2], [3, 4]]), np.ones((128, 128), int))
    for off in (0, 2):
        lab = array(impl.ch06.texture_region_grow(_four_textures(off).copy()), "labels",
                    shape=(256, 256),
                    dtype_kind="iu", why="integer region labels")
        if lab.min() < 1:
            _fail("labels must start at 1 (0 is not a region)")
        # 0.30: the reference solution reaches 0.23 (it merges two of the four); splitting the
        # image into left and right halves scores 0.33
        if adapted_rand_error(truth, lab)[0] > 0.30:
            _fail(f"crop offset {off}: the segmentation of brick | grass over gravel | paper "
                  "is too far from the truth (adapted Rand error above 0.30)")


@reference
def _small_patch_scene():
    """Horizontal stripes with a small square patch of vertical ones: growing fragments the
    blocks around the patch (their Laws energies mix both textures) into small regions."""
    a = cvlib.data.oriented_stripes(shape=(128, 128), period=8, angle=0.0)
    b = cvlib.data.oriented_stripes(shape=(128, 128), period=8, angle=np.pi / 2)
    inside = np.zeros((128, 128), bool)
    inside[40:64, 64:88] = True
    return np.where(inside, b, a)


@pytest.mark.points(1)
def test_ex6_8_small_regions_are_merged(impl):
    # Step (4) as a property: after merging, no region is smaller than min_size pixels (the
    # image is a whole number of blocks, so a region's size is exact), at two min_size values.
    for min_size in (1024, 512):
        lab = array(impl.ch06.texture_region_grow(_small_patch_scene().copy(), min_size=min_size),
                    "labels", shape=(128, 128), dtype_kind="iu", why="integer region labels")
        _, counts = np.unique(lab, return_counts=True)
        if len(counts) > 1 and counts.min() < min_size:
            _fail(f"min_size={min_size}, stripes with a small patch of another orientation: "
                  f"{int(np.sum(counts < min_size))} regions are smaller than min_size pixels "
                  "(step 4 merges them into their most similar neighbour)")


@pytest.mark.points(1)
def test_ex6_8_constant_image_is_one_region(impl):
    lab = array(impl.ch06.texture_region_grow(np.full((96, 96), 0.4)), "labels", shape=(96, 96),
                dtype_kind="iu", why="integer region labels")
    # as an array, so that labels counted from 0 are named "off by a constant"
    close(lab, np.ones((96, 96)), "labels of a constant image (one region, labelled 1)",
          rtol=0.0, atol=0.0)

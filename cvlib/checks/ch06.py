"""Public self-checks for the Chapter 6 exercises: properties only, never the hidden answers."""
import numpy as np

from . import public_check


@public_check("6.1", hint="compare how much the windows' features differ from window to window "
                          "with how much they vary inside a window, for every feature")
def check_resolution_diagnostics(ch06):
    """resolution_is_appropriate returns (bool, diagnostics) and reacts to window size"""
    rng = np.random.default_rng(11)
    sets = [np.column_stack([rng.normal(30, 4, 25), rng.normal(1.5, 0.2, 25)]) for _ in range(4)]
    ok, diag = ch06.resolution_is_appropriate(sets, [s[:, 0] for s in sets])
    assert isinstance(diag, dict), "the second result must be a dict of diagnostics"
    for key in ("min_count", "mean_area", "max_window_discrepancy"):
        assert key in diag, f"the diagnostics need the key {key!r}"
    assert diag["min_count"] == 25, "min_count is the number of texels in the smallest window"
    few, _ = ch06.resolution_is_appropriate([s[:3] for s in sets], [s[:3, 0] for s in sets])
    assert not few, "windows of 3 texels are too few for a texture (min_texels = 10)"
    assert ch06.resolution_is_appropriate(sets, [s[:, 0] for s in sets], tol=1e9)[0], \
        "four windows from one distribution, with a huge tolerance, must be accepted"
    assert not ch06.resolution_is_appropriate(sets, [s[:, 0] for s in sets], tol=0.0)[0], \
        "with tolerance 0 no real windows can be accepted"
    assert abs(diag["mean_area"] - np.concatenate([s[:, 0] for s in sets]).mean()) < 1e-9, \
        "mean_area is the mean texel area over all windows"


@public_check("6.2", hint="in each parallel step every blank with a non-blank 4-neighbour takes "
                          "the opposite of that neighbour's value")
def check_parallel_board(ch06):
    """checkerboard_parallel gives a board of alternating colours"""
    board, steps = ch06.checkerboard_parallel(4, 5, 0, 0, 0)
    board = np.asarray(board)
    assert board.shape == (4, 5), f"expected a 4 x 5 board, got shape {board.shape}"
    assert set(np.unique(board).tolist()) <= {0, 1}, "the board must hold only 0 and 1"
    assert np.all(board[:, 1:] != board[:, :-1]) and np.all(board[1:] != board[:-1]), \
        "neighbouring cells must differ"
    assert board[0, 0] == 0, "the seed cell keeps the value S was rewritten to"
    single, n = ch06.checkerboard_parallel(1, 1, 0, 0, 1)
    assert n == 0 and np.asarray(single).tolist() == [[1]], "a 1 x 1 board needs no step"
    verdict = ch06.parallel_suitability()
    assert set(verdict) == {"shape", "tree", "array"}, "give a verdict for each grammar kind"


@public_check("6.3", hint="context free: every left side is one non-terminal")
def check_grammar_classes_shape(ch06):
    """grammar_classes names a class for each grammar; is_context_free handles strings"""
    classes = ch06.grammar_classes()
    assert set(classes) == {"shape", "tree", "array"}, "give a class for each grammar kind"
    assert set(classes.values()) <= {"context-free", "context-sensitive"}, \
        "each class is 'context-free' or 'context-sensitive'"
    assert ch06.is_context_free([(["A"], ["a", "A"])]), "A -> aA is context free"
    assert not ch06.is_context_free([(["b"], ["a"])]), \
        "a left side of one *terminal* symbol is not a non-terminal"
    assert not ch06.is_context_free([(["a", "A"], ["a", "a"])]), \
        "a rule with context on its left side is not context free"
    assert ch06.raster_string_distance(10, (0, 0), (0, 1)) == 1, \
        "horizontally adjacent cells are neighbours in the string"


@public_check("6.4", hint="R-table: for each gradient-direction bin, the vectors from the "
                          "template's edge pixels to its centre")
def check_ght_single_texel(ch06):
    """detect_texels_ght finds one texel placed alone on a clean background"""
    t = np.zeros((7, 7))
    t[1:6, 2:5] = 1.0
    f = np.zeros((40, 40))
    f[20:25, 11:14] = 1.0                          # a copy centred at (22, 12)
    found = np.asarray(ch06.detect_texels_ght(f, t), float)
    assert found.ndim == 2 and found.shape[1] == 2, "return a (k, 2) array of (row, col)"
    assert len(found) >= 1, "the texel was not found"
    assert np.min(np.hypot(found[:, 0] - 22, found[:, 1] - 12)) <= 1.5, \
        "no detection within 1.5 px of the texel's centre"


@public_check("6.5", hint="local variance over local mean squared gradient, both averaged over "
                          "the window")
def check_scale_map(ch06):
    """local_scale_map is larger for coarser noise and has the image's shape"""
    from scipy import ndimage as ndi
    noise = np.random.default_rng(3).normal(size=(96, 96))
    fine = np.asarray(ch06.local_scale_map(ndi.gaussian_filter(noise, 1.0)), float)
    coarse = np.asarray(ch06.local_scale_map(ndi.gaussian_filter(noise, 3.0)), float)
    assert fine.shape == (96, 96), f"expected shape (96, 96), got {fine.shape}"
    assert np.median(coarse) > 1.5 * np.median(fine), \
        "smoothing the texture more should increase its scale"
    # a sinusoid of period P: variance 1/2, mean squared np.gradient sin(2 pi/P)^2 / 2
    P = 12
    wave = np.tile(np.cos(2 * np.pi * np.arange(96) / P), (96, 1))
    m = np.asarray(ch06.local_scale_map(wave, window=P * 2 + 1), float)
    from ._diagnose import assert_close
    assert_close(m[30:-30, 30:-30], np.full((36, 36), 1 / np.sin(2 * np.pi / P)),
                 "local_scale_map of a sinusoid of period 12, away from the border", rtol=0.05)


@public_check("6.6", hint="zero-pad to n x n, |DFT|^2, fftshift; fractions of the total power")
def check_spectral_fractions(ch06):
    """mask_spectral_distribution returns fractions that sum to 1"""
    mask = np.outer([1, 2, 1], [-1, 0, 1])
    rings, sectors = ch06.mask_spectral_distribution(mask, 32)
    assert abs(np.sum(rings) - 1) < 1e-9 and abs(np.sum(sectors) - 1) < 1e-9, \
        "ring and sector fractions must each sum to 1"
    assert np.all(np.asarray(rings) >= 0), "fractions are non-negative"
    resp = np.asarray(ch06.separable_response([1, 2, 1], [1, 2, 1], 16))
    assert resp.shape == (16, 16) and abs(resp[0, 0] - 16) < 1e-9, \
        "the DC response of outer([1,2,1],[1,2,1]) is 4 x 4 = 16"


@public_check("6.7", hint="A^(1/3) = alpha x + beta y + gamma; least squares with a column of ones")
def check_area_law_and_fronto_parallel_rectification(ch06):
    """area_law_coefficients fits exact cubes; rectifying a fronto-parallel plane changes nothing"""
    xy = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0], [5.0, 5.0]])
    areas = (0.1 * xy[:, 0] - 0.2 * xy[:, 1] + 3.0) ** 3
    a, b, g = ch06.area_law_coefficients(xy, areas)
    assert np.allclose([a, b, g], [0.1, -0.2, 3.0]), "exact cubes must be fitted exactly"
    img = np.random.default_rng(0).random((21, 21))
    out = np.asarray(ch06.rectify_plane(img, [0.0, 0.0, 1.0], 100.0, (21, 21), 1.0))
    assert out.shape == (21, 21), f"expected shape (21, 21), got {out.shape}"
    assert np.allclose(out[2:-2, 2:-2], img[2:-2, 2:-2], atol=1e-6), \
        "a plane facing the camera, at zoom 1, must come back unchanged"


@public_check("6.8", hint="z-score the block features, guard constant features, grow over blocks")
def check_region_grower_labels(ch06):
    """texture_region_grow labels from 1, one label on a constant image"""
    lab = np.asarray(ch06.texture_region_grow(np.zeros((64, 64))))
    assert lab.shape == (64, 64), f"labels must have the image's shape, got {lab.shape}"
    assert lab.min() >= 1, "labels start at 1"
    assert len(np.unique(lab)) == 1, "a constant image is a single region"


# --- properties the first checks left open (found with a corpus of class-style wrong answers) --


@public_check("6.1", hint="divide the between-window differences by the within-window standard "
                          "deviation (not the variance): then a feature's units cancel")
def check_discrepancy_is_unit_free(ch06):
    """the discrepancy does not change with a feature's units, and min_count is the fewest"""
    rng = np.random.default_rng(12)
    sets = [np.column_stack([rng.normal(30 + k, 4, 20 + 5 * k), rng.normal(1.5, 0.2, 20 + 5 * k)])
            for k in range(4)]
    areas = [s[:, 0] for s in sets]
    _, d1 = ch06.resolution_is_appropriate(sets, areas)
    _, d2 = ch06.resolution_is_appropriate([s * [1.0, 1000.0] for s in sets], areas)
    _, d3 = ch06.resolution_is_appropriate([s * [0.01, 1.0] for s in sets], areas)
    for d in (d2, d3):
        assert np.isclose(float(d["max_window_discrepancy"]),
                          float(d1["max_window_discrepancy"]), rtol=1e-9), \
            "changing a feature's units (x 1000 or x 0.01) changed max_window_discrepancy"
    assert int(d1["min_count"]) == 20, "min_count must be the fewest texels of any window"


@public_check("6.2", hint="a parallel step fills the blanks next to filled cells: from a corner "
                          "of an H x W board, each step reaches one more anti-diagonal")
def check_parallel_steps_grow_with_distance(ch06):
    """from a corner the number of steps grows by one per row or column added"""
    n = [int(ch06.checkerboard_parallel(h, w, 0, 0, 1)[1]) for h, w in ((2, 2), (2, 3), (3, 3))]
    assert n[1] == n[0] + 1 and n[2] == n[1] + 1, \
        f"steps for 2 x 2, 2 x 3 and 3 x 3 boards from a corner: {n}"


@public_check("6.3", hint="every rule must have a single non-terminal on the left; a raster "
                          "scan puts the cell below `width` symbols later")
def check_context_free_needs_every_rule(ch06):
    """one context-sensitive rule makes a grammar context sensitive; rows are width apart"""
    assert not ch06.is_context_free([(["A"], ["a"]), (["a", "A"], ["a", "a"])]), \
        "a grammar with one rule that has context on its left is not context free"
    assert int(ch06.raster_string_distance(7, (2, 3), (3, 3))) == 7, \
        "the cell below another is `width` symbols later in the string"


@public_check("6.4", hint="(row, col) centres; vote with the vectors from the edge pixels to the "
                          "centre, only under each pixel's own gradient direction")
def check_ght_asymmetric_texel(ch06):
    """an L-shaped texel is found where it is, and its mirror image is not found"""
    t = np.zeros((9, 9))
    t[2:7, 2:4] = 1.0
    t[5:7, 2:7] = 1.0                                   # an L
    f = np.zeros((48, 48))
    f[10:19, 26:35] = t                                 # centred at (14, 30)
    f[28:37, 8:17] = t[:, ::-1]                         # its mirror image at (32, 12)
    found = np.asarray(ch06.detect_texels_ght(f, t, threshold=0.8), float).reshape(-1, 2)
    assert len(found) and np.min(np.hypot(*(found - [14, 30]).T)) <= 1.5, \
        f"the L drawn centred at (row 14, col 30) is not found (found {np.round(found, 1).tolist()})"
    assert not np.any(np.hypot(*(found - [32, 12]).T) <= 1.5), \
        "the L's mirror image is detected as a copy of the L"


@public_check("6.5", hint="the local variance is the local mean of f^2 minus the square of the "
                          "local mean")
def check_scale_map_ignores_brightness(ch06):
    """adding a constant brightness does not change the local scale"""
    from scipy import ndimage as ndi
    tex = ndi.gaussian_filter(np.random.default_rng(4).normal(size=(64, 64)), 2.0)
    a = np.asarray(ch06.local_scale_map(tex, window=15), float)
    b = np.asarray(ch06.local_scale_map(tex + 5.0, window=15), float)
    assert np.allclose(a[10:-10, 10:-10], b[10:-10, 10:-10], rtol=1e-3), \
        "adding 5 to every grey level changed the local scale"


@public_check("6.6", hint="the power is |DFT|^2; the DC term alone holds (sum of the mask)^2 / "
                          "(n^2 sum of its squares) of it (Parseval)")
def check_power_and_separable_response(ch06):
    """the DC ring holds the DC power (Parseval), and separable_response is |2-D DFT|"""
    from ._diagnose import assert_close
    mask = np.outer([1, 4, 6, 4, 1], [1, 2, 0, -2, -1]) + np.outer([0, 1, 2, 1, 0], [1] * 5)
    n = 32
    rings, _ = ch06.mask_spectral_distribution(mask, n, radii=np.array([0.0, 0.5, n]))
    assert_close(np.asarray(rings, float)[0], mask.sum() ** 2 / (n * n * np.sum(mask ** 2.0)),
                 "the share of the power in a ring holding only DC", rtol=1e-9)
    a, b = np.array([1.0, 4, 6, 4, 1]), np.array([-1.0, 2, 0, -2, 1])
    assert_close(ch06.separable_response(a, b, 16),
                 np.abs(np.fft.fft2(np.outer(a, b), (16, 16))),
                 "separable_response(a, b) against |2-D DFT| of outer(a, b)", rtol=1e-9,
                 scale=1.0)


@public_check("6.8", hint="z-score the features over the blocks, grow, then merge regions "
                          "smaller than min_size into their most similar neighbour")
def check_grower_splits_two_textures(ch06):
    """two textures side by side give two regions, split near the middle"""
    from scipy import ndimage as ndi
    rng = np.random.default_rng(13)
    fine = ndi.gaussian_filter(rng.normal(size=(64, 64)), 0.7)
    coarse = ndi.gaussian_filter(rng.normal(size=(64, 64)), 3.0)
    f = np.hstack([fine / fine.std(), coarse / coarse.std()])[:, 32:96]
    lab = np.asarray(ch06.texture_region_grow(f, block=8, tau=2.0, min_size=512))
    assert len(np.unique(lab)) == 2, f"two textures give {len(np.unique(lab))} regions"
    left, right = lab[:, :24], lab[:, 40:]
    assert np.mean(left == np.bincount(left.ravel()).argmax()) > 0.9 and \
        np.mean(right == np.bincount(right.ravel()).argmax()) > 0.9, \
        "the regions do not follow the two halves"


@public_check("6.8", hint="after growing, merge every region smaller than min_size pixels into "
                          "its most similar neighbour, until none is left (or one region)")
def check_grower_leaves_no_region_below_min_size(ch06):
    """with min_size = 512, no region has fewer than 512 pixels"""
    from scipy import ndimage as ndi
    y, x = np.mgrid[:64, :64]
    f = np.sin(2 * np.pi * (x + y) / 8.0)              # diagonal stripes, period 8
    noise = ndi.gaussian_filter(np.random.default_rng(21).normal(size=(16, 16)), 0.7)
    f[24:40, 24:40] = noise / noise.std()              # a 16 x 16 patch of fine noise
    lab = np.asarray(ch06.texture_region_grow(f, block=8, tau=2.0, min_size=512))
    sizes = np.bincount(lab.ravel())[1:]
    sizes = sizes[sizes > 0]
    assert len(sizes) == 1 or sizes.min() >= 512, \
        f"regions of {sorted(sizes.tolist())} pixels with min_size=512: the small ones " \
        "were not merged"

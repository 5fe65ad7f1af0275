"""Figures and explorers of Chapter 6: they draw what was computed, and reject bad input."""
import numpy as np
import pytest
from matplotlib.figure import Figure

import cvlib
from cvlib import grammars, texture
from cvlib.texture import (tessellations, gradient as texture_gradient,
                           vanishing as vanishing_points)
from cvlib.plot import grammars as pg
from cvlib.plot import texture as pt
from cvlib.plot import texture_gradient as ptg


def test_resolution_grids_draw_one_grid_and_one_map_per_texture():
    f = cvlib.data.weave(shape=(96, 96), period=8)
    lat = {"w": texture.resolution_lattice(f, 16)}
    fig = pt.resolution_grids({"w": f}, lat, {"w": texture.displacement_dissimilarity(f, 16)})
    assert isinstance(fig, Figure) and len(fig.axes) == 3   # grid, map, the map's colour bar
    assert len(fig.axes[0].lines) > 10          # the lattice lines
    assert len(fig.axes[1].lines) == 4          # +-t1, +-t2 marked
    assert fig.axes[2].get_ylabel() == "dissimilarity"


def test_sgld_matrices_have_colour_bars_and_labelled_axes():
    mats = {"a": np.eye(4) / 4, "b": np.full((4, 4), 1 / 16)}
    fig = pt.sgld_matrices(mats, "{}: P")
    assert len(fig.axes) == 4                   # two matrices, then their two colour bars
    assert [ax.get_title() for ax in fig.axes[:2]] == ["a: P", "b: P"]
    assert all(ax.get_xlabel().startswith("j") and ax.get_ylabel().startswith("i")
               for ax in fig.axes[:2])


def test_laws_masks_annotate_every_value():
    fig = pt.laws_masks(texture.laws_bank(["E5L5"]), signs={"E5L5": -1})
    assert len(fig.axes[0].texts) == 25 and fig.axes[0].get_title() == "-E5L5"


def test_paradigm_and_class_maps_show_their_data():
    fig = pt.paradigm(np.array([[3, 1], [0, 4]]), ["a", "b"])
    assert [t.get_text() for t in fig.axes[1].texts] == ["3", "1", "0", "4"]
    truth = np.kron(np.array([[1, 2]]), np.ones((8, 8), int))
    fig = pt.class_maps(np.zeros((8, 16)), truth, {"x": truth}, ["a", "b"])
    assert len(fig.axes) == 3


def test_feature_space_and_ranges_plot_every_point():
    X = np.random.default_rng(0).random((20, 2))
    y = np.repeat([0, 1], 10)
    fig = pt.feature_space({"p": (X, ("x", "y"))}, y, ["a", "b"], {"p": 1.0})
    assert sum(len(c.get_offsets()) for c in fig.axes[0].collections) == 20
    img, ell = cvlib.data.ellipse_field(shape=(64, 64), n=6, seed=1)
    t = texture_gradient.region_texels(img, texture_gradient.texel_regions(img, tau=0.3))
    fig = pt.feature_ranges({"e": t})
    assert len(fig.axes) == 4
    fig = pt.segmentation_and_ellipses(img, texture_gradient.texel_regions(img, tau=0.3), t)
    assert len(fig.axes[2].patches) == len(t)


def test_spectrum_bins_has_three_panels_per_image():
    f = cvlib.data.oriented_stripes(shape=(32, 32))
    rings, sectors = texture.fourier_bin_masks((32, 32), [1, 8, 23], np.linspace(0, np.pi, 5))
    fig = pt.spectrum_bins({"s": f}, rings, sectors, {"s": np.ones(2)}, {"s": np.ones(4)})
    assert len(fig.axes) == 3 and len(fig.axes[1].patches) == 2


def test_grammar_figures():
    polys = tessellations.archimedean((4, 8, 8), 2, 2)
    fig = pg.tilings({(4, 8, 8): polys})
    assert len(fig.axes[0].collections[0].get_paths()) == len(polys)
    fig = pg.dual_overlay({"d": (polys, tessellations.dual(polys))})
    assert len(fig.axes[0].collections) == 2
    fig = pg.shape_rules(grammars.hexagon_grammar())
    assert len(fig.axes) == 4
    rep = grammars.reptile(rows=4, cols=10, splits=(6,))
    fig = pg.reptile_rules(grammars.REPTILE_RULES, rep, rep["splits"][0], (4.5, 8.5))
    assert len(fig.axes) == 4 + 2                               # four rule panels, two snapshots
    assert fig.axes[4].get_xlim() == fig.axes[5].get_xlim()     # snapshots share one frame
    tex, win = grammars.wire_braid(2, 3)
    fig = pg.windows(tex, win, 7)
    assert len([t for t in fig.axes[0].texts]) == 6
    fig = pg.symbol_grids({"a": np.full((2, 3), "b"), "b": np.full((1, 2), "a")})
    assert len(fig.axes[0].patches) == 6 and len(fig.axes[1].patches) == 2
    fig = pg.tree_embeddings(grammars.wire_braid_window_grammar().derive(shape=(2, 2)))
    assert len(fig.axes) == 2
    fig = pg.derivation_tree(("a", (("b", ()), ("c", ()))))
    assert len(fig.axes[0].texts) == 3


def test_texture_gradient_figures():
    img, truth = cvlib.data.perspective_texels(shape=(128, 128), grid=(4, 4))
    t = texture_gradient.region_texels(img, texture_gradient.texel_regions(img, tau=0.3))
    grad = texture_gradient.texture_gradient_from_texels(np.column_stack([t["xc"], t["yc"]]),
                                                         t["area"], focal=truth["focal"])
    fig = ptg.orientation_methods(img, t, grad, (0.1, 0.2), [[0.0, 0.0, 0.0, 5.0]],
                                  [np.array([-300.0, -100.0])])
    assert len(fig.axes[1].patches) == len(t)
    out = cvlib.data.facade(shape=(128, 128), n_rows=2, n_cols=2)
    fig = ptg.facade_segments(out["image"], out["segments"], out["segments"])
    assert len(fig.axes[0].collections[0].get_segments()) == len(out["segments"])
    fig = ptg.rtheta_diagram([6.0, 2.0, 1.0, 2.0])
    assert any(t.get_text().strip() == "a" for t in fig.axes[0].texts)
    seg = np.array([[10.0, 5.0, 0.0, 3.0], [20.0, 5.0, 0.0, 3.0]])
    fig = ptg.foot_points({"L": seg}, {"L": vanishing_points.segments_to_rtheta(seg)[2]},
                          np.array([100.0, 50.0]), (64, 64))
    assert len(fig.axes) == 2
    res = vanishing_points.vanishing_points(out["segments"])
    fig = ptg.second_stage(res, truths=[out["vanishing_points"][0]])
    assert len(fig.axes[1].images) == 1
    assert fig.axes[2].get_ylabel() == "sqrt(votes)"      # the accumulator's colour bar
    fig = ptg.surface_property({"c": img}, {"c": 0.5})
    assert len(fig.axes[0].texts) == 1   # the arrow


@pytest.mark.parametrize("make", [
    lambda: cvlib.explore.grammars.hexagon_growth(),
    lambda: cvlib.explore.grammars.reptile_growth(),
    lambda: cvlib.explore.grammars.array_grammar_steps(),
    lambda: cvlib.explore.texture.laws_energy(np.random.default_rng(0).random((48, 48))),
    lambda: cvlib.explore.texture.cooccurrence(np.random.default_rng(0).random((48, 48))),
    lambda: cvlib.explore.texture_gradient.vanishing_point_hough(
        cvlib.data.facade(shape=(128, 128), n_rows=2, n_cols=2)["segments"]),
])
def test_explorers_build_and_redraw(make):
    box = make()
    controls = box.children[0].children
    assert len(controls) >= 2
    out = box.children[1]
    before = len(out.outputs)
    first = controls[0]
    first.value = first.max if hasattr(first, "max") else first.options[-1]   # redraws
    assert len(out.outputs) >= before


@pytest.mark.parametrize("call, exc, match", [
    (lambda: pt.lattice_grid(None, [1, 2, 3], [0, 1], (4, 4)), ValueError, "`t1`"),
    (lambda: pt.resolution_grids({}, {}, {}), TypeError, "`textures`"),
    (lambda: pt.laws_masks([]), TypeError, "`masks`"),
    (lambda: pt.paradigm(np.ones((2, 3), int), ["a", "b"]), ValueError, "`confusion`"),
    (lambda: pt.feature_space({"p": (np.ones((2, 2)), ("x", "y"))}, [0.5, 1], ["a"], {"p": 1}),
     TypeError, "`labels`"),
    (lambda: pt.region_boundaries(np.zeros((4, 4)), np.zeros((4, 4))), TypeError, "`labels`"),
    (lambda: pg.polygons([]), TypeError, "`polys`"),
    (lambda: pg.tilings([]), TypeError, "`tiling_polys`"),
    (lambda: pg.symbol_grid(np.array(["a", "b"])), ValueError, "`array`"),
    (lambda: pg.windows(np.zeros((7, 7)), [["A1", "C1"]], 7), ValueError, "`texture`"),
    (lambda: ptg.rtheta_diagram([1.0, 2.0]), ValueError, "`segment`"),
    (lambda: ptg.second_stage({}), TypeError, "`result`"),
    (lambda: ptg.surface_property([], {}), TypeError, "`panels`"),
])
def test_bad_inputs(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def _uncovered_points(ax, n=81):
    """How many of an n x n grid of points in the panel's frame lie in none of its polygons."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    grid = np.stack(np.meshgrid(np.linspace(x0, x1, n), np.linspace(y0, y1, n)), -1)
    grid = grid.reshape(-1, 2)
    inside = np.zeros(len(grid), bool)
    for path in ax.collections[0].get_paths():
        inside |= path.contains_points(grid, radius=1e-6)
    return int(np.count_nonzero(~inside))


def test_fig_6_5_every_panel_fills_its_frame_the_mirror_form_included():
    # the patches of ch06_2: 7 x 7 cells, 14 x 7 for (3, 3, 3, 4, 4), whose cell is one edge wide
    panels = {}
    for c in tessellations.SEMIREGULAR:
        nx = 14 if c == (3, 3, 3, 4, 4) else 7
        panels[str(c)] = tessellations.archimedean(c, nx, 7)
    mirrored = tessellations.archimedean((3, 3, 3, 3, 6), 7, 7, mirror=True)
    panels["(3, 3, 3, 3, 6), mirror image"] = mirrored
    fig = pg.tilings(panels, ncols=3)
    drawn = [ax for ax in fig.axes if ax.collections]
    assert [ax.get_title() for ax in drawn] == list(panels)
    assert [_uncovered_points(ax) for ax in drawn] == [0] * 9
    # the check sees a gap: 6 x 6 cells of (3, 3, 3, 4, 4) leave part of the frame empty
    short = pg.tilings({"short": tessellations.archimedean((3, 3, 3, 4, 4), 6, 6)})
    assert _uncovered_points(short.axes[0]) > 100

"""The Chapter 4 figure and explorer helpers draw what they are given and return a Figure."""
import numpy as np
import pytest
from matplotlib.figure import Figure

import cvlib
from cvlib import dynprog as dp, graph_search as gs, hough
from cvlib.plot import boundary_search as pb, contours as pc, dynprog as pd, graph_search as pg
from cvlib.plot import hough as ph


@pytest.fixture(scope="module")
def disk():
    img = cvlib.data.blurred_disk(shape=(48, 48), center=(24, 24), radius=12, sigma=1.0)
    s, phi = cvlib.edges.gradient(img)
    return img, s, phi


def test_boundary_search_figures(disk):
    img, s, phi = disk
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    prior = np.column_stack([24 + 10 * np.sin(t), 24 + 10 * np.cos(t)])
    out = cvlib.boundary_search.adjust_prior(img, prior, fit="circle", closed=True)
    assert isinstance(pb.edge_elements(img, s, phi, s > 0.5 * s.max(), truth=[prior]), Figure)
    fig = pb.prior_search(img, out, prior, zoom=(0, 48, 0, 48))
    assert len(fig.axes[0].lines) >= len(out["samples"])            # one normal per sample
    off, ori = cvlib.boundary_search.edge_template_from_mask(img > 0.5, spacing=3)
    C = cvlib.boundary_search.edge_template_counts(s, phi, off, ori, mag_thresh=0.3 * s.max())
    assert len(pb.edge_template(off, ori, C, (24, 24), 5, shape_img=img).axes) == 4  # 3 + colorbar
    runs = [cvlib.boundary_search.divide_and_conquer(s, (24, 36), (12, 24), max_depth=d,
                                                     return_steps=True) for d in (1, 2)]
    assert len(pb.divide_conquer(img, runs, titles=["1", "2"]).axes) == 2


def test_hough_figures(disk):
    img, s, phi = disk
    pts = np.column_stack([np.arange(5) * 0.5 + 2, np.arange(5)])
    assert len(ph.line_duality(pts, np.linspace(-1, 2, 10), line=(0.5, 2.0)).axes) == 3
    H, th, rho = hough.hough_lines(s > 0.5 * s.max())
    v, ts, rs = hough.line_peaks(H, th, rho, num_peaks=2)
    fig = ph.accumulator(H, x=np.degrees(th), y=rho, peaks=np.column_stack([rs, np.degrees(ts)]))
    assert fig.axes[0].images
    assert isinstance(ph.lines_overlay(img, ts, rs, segments=np.zeros((1, 2, 2))), Figure)
    A = hough.hough_circle_gradient(s, phi, [12], mag_thresh=0.5 * s.max(), dphi=0.1)
    circles = hough.detect_circles(A, [12])
    fig = ph.circles_overlay(img, circles, truth=[(24, 24, 12)])
    assert len(fig.axes[0].patches) == len(circles) + 1
    assert len(ph.gradient_votes(img, A[0], A[0], [(12, 24)], phi, radius=12).axes) == 5
    assert isinstance(ph.tumour_detection(img, img, A[0], circles, box=(0, 48, 0, 48), radius=12), Figure)
    table = hough.build_rtable(img, n_bins=16)
    assert isinstance(ph.rtable_geometry(img, table, [0, 5]), Figure)
    fig = ph.ellipses_overlay(img, [(24, 24, 12, 12, 0.3)])
    assert len(fig.axes[0].patches) == 1
    placed = hough.place_model(table, (24, 24))
    assert isinstance(ph.ght_figure(img, A[0], placed, img, [placed], aerial_peaks=[(1, 1)]), Figure)
    assert isinstance(ph.ght_result(img, A[0], [placed], peaks=[(24, 24)]), Figure)


def test_graph_search_figures(disk):
    img, s, phi = disk
    G = gs.gradient_graph(s[:8, :8], phi[:8, :8], 0.0)
    fig = pg.gradient_graph(s[:8, :8], phi[:8, :8], G)
    assert len(fig.axes[1].texts) + len(fig.axes[1].patches) >= 0 and len(fig.axes) == 3
    assert len(pg.successor_conventions().axes) == 3
    st = [np.array([[0, 0], [0, 5]]), np.array([[3, 0], [3, 9]])]
    assert len(pg.streak_operations([("op", st, st[:1])]).axes) == 2
    assert len(pg.ramer_results(img, s > 0.5 * s.max(), st, st, np.zeros((1, 2, 2))).axes) == 6
    succ = gs.pixel_successors(s, phi, 0.3 * s.max())
    path, c, stats = gs.astar(succ, (24, 36), (12, 24), record=True)
    assert len(pg.expansions(img, [("h = 0", np.array(path), stats)], start=(24, 36), goal=(12, 24)).axes) == 1
    b = gs.polar_boundary(img, (24, 24), 20, n_theta=36)
    assert len(pg.cell_search(img, (b["points"], b["points"]), [b["points"]], real=img,
                              real_boundary=b["points"]).axes) == 3


def test_dynprog_figures_and_tables(disk):
    img, s, phi = disk
    h, doms = dp.BOOK_TABLE_4_2["h"], dp.BOOK_TABLE_4_2["domains"]
    text = repr(pd.dp_definition(h, doms))
    assert "h1: x1 \\ x2" in text and text.count("x1 = ") == 3
    value, x, stages = dp.serial_dp(h, doms)
    sol = pd.dp_solution(stages, doms, value, x)
    assert "[22]" in repr(sol) and "h* = 22" in repr(sol) and "|" in sol._repr_markdown_()
    path, score, st = dp.dp_edge(s, phi, 8, alpha=-0.5, T=0.3 * s.max(), return_stages=True)
    fig = pd.dp_stages(s, st, path, ks=(1, 2, 4))
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["F_1", "F_2", "F_4", "s and the best curve"]
    assert len(fig.axes) == len(panels) + 3                     # a colour bar per F_k
    pts, _ = dp.dp_closed_contour(img, (24, 24), 20)
    assert isinstance(pd.tumour_dp(img, (24, 24, 12), 20, pts, truth=pts), Figure)
    res = {"points": pts[:5], "candidates": [pts[:2]] * 5}
    assert len(pd.lung_model(img, [pts[:5]], [np.zeros(4)], img, [res]).axes) == 2
    f = [(("a", "b"), np.ones((2, 2))), (("b", "c"), np.ones((2, 2)))]
    *_, sizes = dp.eliminate(f, {"a": 2, "b": 2, "c": 2}, ["a", "b", "c"], return_sizes=True)
    fig = pd.interaction_graphs([dp.interaction_graph(f)], [sizes], ["chain"])
    assert len(fig.axes) == 1 and len(fig.axes[0].texts) == 6


def test_contour_figures():
    blob = cvlib.data.small_blob()
    visited, steps = cvlib.contours.turtle_trace(blob, return_steps=True)
    fig = pc.boundary_trace(blob, visited, steps, title="turtle")
    assert len(fig.axes[0].patches) == len(visited)
    assert isinstance(pc.boundary_trace(blob, cvlib.contours.moore_trace(blob)), Figure)
    assert len(pc.contour_directions(0.5).axes[0].texts) >= 5        # one label per direction
    path = np.array([[5, 5], [5, 6], [6, 6]])
    assert isinstance(pc.followed_contour(np.zeros((10, 10)), path, start=(5, 5), tries=[0, 1]), Figure)
    assert isinstance(pc.surface_voxels(np.random.default_rng(0).random((20, 3)), truth_radius=1), Figure)


def test_explorers_build_widgets(disk):
    pytest.importorskip("ipywidgets")
    img, s, phi = disk
    for box in (cvlib.explore.hough.line_accumulator(s > 0.5 * s.max()),
                cvlib.explore.hough.circle_radii(img),
                cvlib.explore.graph_search.evaluation_weights(img, (24, 36), (12, 24)),
                cvlib.explore.dynprog.smoothness(img, (24, 24), 20)):
        assert "cvlib-explorer" in box._dom_classes

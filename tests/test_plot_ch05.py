"""Chapter 5 figures, explorers and scenes: each draws what it should and rejects bad input."""
import copy

import numpy as np
import pytest
from matplotlib.figure import Figure

import cvlib
from cvlib import plot
from cvlib.data.partitions import FIG_5_8_SEEDS


@pytest.fixture(scope="module")
def road():
    scene = cvlib.data.color_scene(shape=(48, 48))
    labels, log = cvlib.threshold.ohlander(scene["image"], min_area=16, return_tree=True)
    return scene, labels, log


def test_region_figures():
    u = cvlib.data.u_blobs()
    labels, prov, eq = cvlib.regions.blob_colouring(u, return_provisional=True)
    fig = plot.regions.blob_colouring(u, prov, labels, eq)
    assert isinstance(fig, Figure) and len(fig.axes) == 4
    assert sum(len(ax.texts) for ax in fig.axes[2:]) == 2 * u.sum()   # every pixel numbered
    fig = plot.regions.partition(labels + 1, u.astype(float), numbers=True)
    assert len(fig.axes[0].collections) == 1                       # the crack lines
    assert plot.regions.label_colours(labels).shape == u.shape + (3,)
    with pytest.raises(ValueError, match="must have the same shape"):
        plot.regions.blob_colouring(u, prov[:, :3], labels, eq)
    with pytest.raises(TypeError, match="`labels`"):
        plot.regions.partition(np.zeros((3, 3)))


def test_threshold_figures(road):
    scene, labels, log = road
    f = cvlib.data.bimodal_scene(shape=(64, 64))["image"]
    t, fit, _ = cvlib.threshold.gaussian_mixture_threshold(f)
    fig = plot.threshold.threshold_figure(f, {"two normals": t}, fit=fit)
    assert len(fig.axes) == 3 and len(fig.axes[1].lines) == 3      # two densities and T
    assert len(plot.threshold.feature_histograms(scene["image"], log[0]).axes) == 9
    assert len(plot.threshold.splits(scene["image"], log, n=2).axes) == 2
    assert len(plot.threshold.channel_histograms(scene["image"]).axes) == 3
    _, peaks, hist = cvlib.threshold.histogram3d_segment(scene["image"], min_count=5)
    assert len(plot.threshold.rgb_planes(hist, peaks).axes) == 16
    ramp = cvlib.data.ramp_disks(shape=(64, 64), n=3, radius=6)
    T_map, mask, info = cvlib.threshold.chow_kaneko(ramp["image"], block=(16, 16))
    assert len(plot.threshold.varying_threshold(ramp["image"], T_map, mask, info).axes) >= 3
    refined, stats = cvlib.threshold.hierarchical_refine(ramp["image"], T=0.6)
    assert len(plot.threshold.refinement(stats, refined, 1 + (ramp["image"] > 0.6)).axes) == 6
    with pytest.raises(TypeError, match="`thresholds` must be a dict"):
        plot.threshold.histogram(f, 0.5)
    with pytest.raises(TypeError, match="`entry` must be one split"):
        plot.threshold.feature_histograms(scene["image"], {"feature": "R"})
    with pytest.raises(ValueError, match="`log` must be a non-empty list"):
        plot.threshold.splits(scene["image"], [])
    with pytest.raises(ValueError, match="`rgb` must be 3-D"):
        plot.threshold.channel_histograms(f)
    with pytest.raises(ValueError, match="`hist` must be 3-D"):
        plot.threshold.rgb_planes(np.ones((4, 4)))
    with pytest.raises(ValueError, match="must have the same shape"):
        plot.threshold.varying_threshold(f[:32], T_map, mask, info)
    with pytest.raises(ValueError, match="`stats` must be"):
        plot.threshold.refinement([], refined, refined)


def test_split_merge_figures():
    f = cvlib.data.polygon_mosaic(shape=(32, 32))["image"]
    leaves, split = cvlib.regions.quadtree(f, T=0.1, start_level=4, return_split=True)
    labels = cvlib.regions.split_and_merge(f, T=0.1, start_level=4)
    fig = plot.split_merge.stages(f, split, leaves, labels)
    assert len(fig.axes) == 3 and len(fig.axes[0].collections[0].get_paths()) == len(split)
    blocks = np.kron(np.arange(1, 5).reshape(2, 2), np.ones((16, 16), int))
    _, _, trace = cvlib.regions.state_space_merge(f, blocks)
    assert len(plot.split_merge.state_space(f, blocks, trace, n=3).axes) <= 3
    with pytest.raises(ValueError, match="`leaves` must be"):
        plot.split_merge.quadtree(f, [(0, 0)])
    with pytest.raises(ValueError, match="`trace` must hold"):
        plot.split_merge.state_space(f, blocks, [])


def test_supergrid_figures():
    two = np.array([[1, 1, 2], [1, 2, 2]])
    S = cvlib.regions.supergrid(two)
    text = plot.supergrid.as_text(S)
    assert text.count("O") == 6 and len(text.splitlines()) == 5
    fig = plot.supergrid.supergrid(two)
    assert isinstance(fig, Figure)
    cracks = cvlib.regions.directed_cracks(two)
    fig = plot.supergrid.directed_cracks(two, cracks)
    assert len(fig.axes[0].patches) == sum(len(e) for e in cracks.values())
    f = np.kron(np.array([[0.0, 5.0], [5.0, 0.0]]), np.ones((6, 6))) + \
        np.random.default_rng(0).integers(0, 2, (12, 12))
    labels, history = cvlib.regions.boundary_melting(f, 1.5, return_history=True)
    atoms = cvlib.regions.grey_blob_colouring(f, 0)
    assert len(plot.supergrid.melting(f, atoms, history).axes) >= 2
    with pytest.raises(TypeError, match="`S`"):
        plot.supergrid.as_text(np.zeros((3, 3)))
    with pytest.raises(TypeError, match="`edges` must map labels"):
        plot.supergrid.directed_cracks(two, [])
    with pytest.raises(TypeError, match="`history` must be"):
        plot.supergrid.melting(f, atoms, None)


def test_rag_figures():
    lab = cvlib.data.voronoi_labels(seeds=FIG_5_8_SEEDS)
    graphs = cvlib.regions.RegionGraphs(lab)
    fig = plot.rag.figure_5_8(lab, graphs.rag, graphs.dual)
    assert len(fig.axes) == 3
    before = copy.deepcopy(graphs)
    graphs.merge(3, 4)
    assert len(plot.rag.merge_before_after(before, graphs, (3, 4)).axes) == 4
    with pytest.raises(TypeError, match="`graph` must be a networkx graph"):
        plot.rag.rag(lab, {})
    with pytest.raises(ValueError, match="has merged at least once"):
        plot.rag.merge_before_after(before, before, (3, 4))
    with pytest.raises(TypeError, match="`labels`"):
        plot.rag.partition(np.zeros((2, 2)))


def _labels_along(labels, xy, samples=4000):
    """The labels of the pixels a polyline (K, 2) (x, y) passes over (beyond the image: none)."""
    along = np.linspace(0, len(xy) - 1, samples)
    x = np.interp(along, np.arange(len(xy)), xy[:, 0])
    y = np.interp(along, np.arange(len(xy)), xy[:, 1])
    r, c = np.rint(y).astype(int), np.rint(x).astype(int)
    ok = (r >= 0) & (r < labels.shape[0]) & (c >= 0) & (c < labels.shape[1])
    return set(labels[r[ok], c[ok]].tolist())


def test_rag_arcs_stay_inside_their_two_regions():
    # A ring (3) around a disk (2); outside it region 4, and region 5 in the lower right:
    # straight lines between the regions' inner points would cross a third region.
    rr, cc = np.mgrid[:40, :40]
    radius = np.hypot(rr - 19.5, cc - 19.5)
    lab = np.where(radius < 8, 2, np.where(radius < 13, 3, 4))
    lab[(lab == 4) & (rr > 22) & (cc > 22)] = 5
    graphs = cvlib.regions.RegionGraphs(lab)
    routes = plot.rag.arc_routes(lab, graphs.rag)
    assert set(routes) == set(graphs.rag.edges)
    crossing = 0
    for (a, b), xy in routes.items():
        passed = _labels_along(lab, xy)
        assert passed <= {a, b}, ((a, b), passed)
        if cvlib.regions.OUT in (a, b):              # runs out to the frame beyond the image
            x, y = xy[-1]
            assert not (0 <= x < lab.shape[1] and 0 <= y < lab.shape[0])
        else:                                        # the straight line between its ends
            crossing += bool(_labels_along(lab, np.array([xy[0], xy[-1]])) - {a, b})
    assert crossing >= 1                             # so the scene tells the two apart
    vor = cvlib.data.voronoi_labels(seeds=FIG_5_8_SEEDS)
    vor_graphs = cvlib.regions.RegionGraphs(vor)
    for (a, b), xy in plot.rag.arc_routes(vor, vor_graphs.rag).items():
        assert _labels_along(vor, xy) <= {a, b}
    with pytest.raises(TypeError, match="`graph` must be a networkx graph"):
        plot.rag.arc_routes(lab, {})
    with pytest.raises(TypeError, match="`labels`"):
        plot.rag.arc_routes(np.zeros((4, 4)), graphs.rag)


def test_semantic_figures():
    tree = cvlib.semantic.ClassificationTree.from_spec(cvlib.semantic.BOOK_REGION_TREE)
    fig = plot.semantic.tree(tree, highlight=(0, 0), show="CAR")
    assert any("P(CAR)" in t.get_text() for t in fig.axes[0].texts)
    fig = plot.semantic.tree(tree, highlight=[0.7, 200.0])
    assert any("P(" in t.get_text() for t in fig.axes[0].texts)
    with pytest.raises(TypeError, match="`t` must be a ClassificationTree"):
        plot.semantic.tree({"classes": []})
    with pytest.raises(ValueError, match="`show` must be one of"):
        plot.semantic.tree(tree, show="BOAT")
    with pytest.raises(ValueError, match="`log` must be semantic_region_growing's log"):
        plot.semantic.stages(np.zeros((4, 4, 3)), {}, np.ones((4, 4), int), {1: "SKY"}, ["SKY"])


def test_explorers_build_and_reject_bad_input():
    f = cvlib.data.bimodal_scene(shape=(48, 48))["image"]
    lab = cvlib.data.voronoi_labels(shape=(24, 24), n=5)
    boxes = [cvlib.explore.threshold.histogram_threshold(f),
             cvlib.explore.threshold.chow_kaneko(cvlib.data.ramp_disks(shape=(64, 64))["image"]),
             cvlib.explore.split_merge.homogeneity(f[:32, :32]),
             cvlib.explore.melting.melting(np.round(f[:24, :24] / 20)),
             cvlib.explore.rag.merge_decisions(lab, np.random.default_rng(0).random((24, 24)))]
    import ipywidgets
    assert all(isinstance(b, ipywidgets.VBox) for b in boxes)
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        cvlib.explore.threshold.histogram_threshold(np.zeros((4, 4, 3)))
    with pytest.raises(ValueError, match="`f` must be finite"):
        cvlib.explore.split_merge.homogeneity(np.full((4, 4), np.nan))
    with pytest.raises(TypeError, match="`f`"):
        cvlib.explore.melting.melting("camera")
    with pytest.raises(ValueError, match="`labels` and `f` must have the same shape"):
        cvlib.explore.rag.merge_decisions(lab, np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        cvlib.explore.threshold.chow_kaneko(np.zeros(5))


def test_scenes_reject_bad_input_and_keep_their_promises():
    scene = cvlib.data.color_scene()
    assert scene["image"].min() >= 0 and scene["image"].max() <= 1
    for k, colour in enumerate(scene["colours"], 1):
        assert np.allclose(scene["image"][scene["labels"] == k].mean(0), colour, atol=0.01)
    quads = cvlib.data.color_scene(variant="quadrants", noise=0)
    assert len(np.unique(quads["image"].reshape(-1, 3), axis=0)) == 4
    lab = cvlib.data.voronoi_labels(shape=(20, 30), seeds=[(5.0, 5.0), (5.0, 25.0)])
    assert np.all(lab[:, :15] == 1) and np.all(lab[:, 15:] == 2)    # the tie at col 15 -> 2
    m = cvlib.data.polygon_mosaic(shape=(32, 32), n=3)
    assert cvlib.regions.is_partition(m["labels"])
    ramp = cvlib.data.ramp_disks(n=0)
    assert not ramp["mask"].any()
    with pytest.raises(ValueError, match="`variant` must be one of"):
        cvlib.data.color_scene(variant="city")
    with pytest.raises(ValueError, match="`shape\\[0\\]` must be >= 8"):
        cvlib.data.color_scene(shape=(4, 64))
    with pytest.raises(ValueError, match="`seeds` must have shape"):
        cvlib.data.voronoi_labels(seeds=[(1, 2, 3)])
    with pytest.raises(ValueError, match="`n` must be >= 1"):
        cvlib.data.polygon_mosaic(n=0)
    with pytest.raises(ValueError, match="`radius` must be > 0"):
        cvlib.data.ramp_disks(radius=0)
    with pytest.raises(TypeError, match="`shape\\[1\\]` must be an integer"):
        cvlib.data.bimodal_scene(shape=(64, 6.5))

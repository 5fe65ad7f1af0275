"""The plot helpers of §3.1-§3.3 draw what they are given and reject bad input."""
import numpy as np
import pytest
from matplotlib.figure import Figure

import cvlib
from cvlib.plot import cracks, edges, histograms, matching


def test_matrix_writes_every_number_and_marks_undefined_cells():
    fig = matching.matrix([[1, 2], [3, 4]], undefined=[[False, True], [False, False]])
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert isinstance(fig, Figure) and texts == ["1", "x", "3", "4"]


def test_masks_and_matrices_one_panel_per_array():
    fig = matching.masks({"a": np.eye(3), "b": -np.eye(2)})
    assert [a.get_title() for a in fig.axes if a.texts] == ["a", "b"]
    assert len(matching.matrices([np.eye(2)] * 5, ncols=2).axes) == 6


def test_match_maps_marks_the_best_offset_at_the_template_centre():
    img = np.zeros((20, 20)); img[10:13, 4:7] = 1.0
    t = img[10:13, 4:7].copy() + 0.1 * np.eye(3)
    n = cvlib.matching.ncc_map(img + 0.01 * np.random.default_rng(0).random((20, 20)), t)
    fig = matching.match_maps(img, t, {"ncc": n}, best={"ncc": "max"})
    (x, y), = fig.axes[2].collections[0].get_offsets()
    r, c = cvlib.matching.argbest(n)
    assert (y, x) == (r + 1, c + 1)


def test_crack_segments_follow_the_lattice_layout():
    segs, vals = cracks.crack_segments(np.array([[2.0]]), np.array([[3.0], [0.0]]))
    assert np.allclose(segs[0], [[-0.5, 0.5], [0.5, 0.5]]) and vals.tolist() == [2.0, 3.0, 0.0]
    assert np.allclose(segs[1], [[0.5, -0.5], [0.5, 0.5]])
    fig = cracks.cracks(np.array([[2.0, 0.0]]), np.array([[3.0], [0.0]]), threshold=1.0)
    assert len(fig.axes[0].collections[0].get_segments()) == 2


def test_relaxation_diagrams_and_history():
    assert isinstance(cracks.edge_notation(), Figure) and isinstance(cracks.vertex_types(), Figure)
    _, _, hist = cvlib.edges.relax(cvlib.data.relaxation_blocks()["image"],
                                             return_history=True, n_iter=1)
    fig = cracks.relaxation_history(hist, (0, 1))
    assert fig.axes[0].get_title().startswith("iteration 0")


def test_edge_figures():
    fig = edges.stacked(np.arange(4), {"a": np.arange(4.0), "b": {"x": np.ones(4), "y": np.zeros(4)}})
    assert len(fig.axes) == 2 and len(fig.axes[1].lines) == 2
    assert edges.direction_image(np.ones((2, 2)), np.array([[0, 2], [4, 6]])).shape == (2, 2, 3)
    f = cvlib.data.step_edge(shape=(3, 3), phi=0.5)
    texts = [t.get_text() for t in edges.step_model(f, 0.5).axes[0].texts if t.get_text()]
    assert texts == [f"{x:.2f}" for x in f.ravel()]
    assert isinstance(edges.subspace_plane({"B1": (1, 2)}, T_mag=0.5, T_angle=0.7), Figure)
    assert isinstance(edges.normals3d(np.zeros((2, 3)), np.eye(3)[:2]), Figure)


def test_histogram_figures():
    f = cvlib.data.moon()
    assert isinstance(histograms.histogram(np.ones(4), cumulative=True), Figure)
    assert len(histograms.with_histogram([f, f]).axes) >= 4
    fig = histograms.equalization_basis(f, interval=(100, 110))
    assert fig.axes[1].get_xlabel() == "input grey level p"


def test_bad_input():
    with pytest.raises(ValueError, match="`arr` must be 2-D"):
        matching.matrix(np.zeros(3))
    with pytest.raises(ValueError, match="`arrays` must hold at least one"):
        matching.matrices([])
    with pytest.raises(ValueError, match="`kernels` must be 2-D"):
        matching.masks([np.zeros(3)])
    with pytest.raises(ValueError, match="`template` must be 2-D"):
        matching.match_maps(np.zeros((4, 4)), np.zeros(2), {})
    with pytest.raises(ValueError, match="`Hc` must be 2-D"):
        cracks.crack_segments(np.zeros(3), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="`iterations` must be <="):
        cracks.relaxation_history([(np.zeros((1, 2)), np.zeros((2, 1)))], (0, 3))
    with pytest.raises(ValueError, match="`ys` must have shape"):
        edges.stacked(np.arange(3), {"a": np.arange(4)})
    with pytest.raises(ValueError, match="`direction` must have shape"):
        edges.direction_image(np.ones((2, 2)), np.zeros((3, 3), int))
    with pytest.raises(ValueError, match="`normals` must have shape"):
        edges.normals3d(np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`f` must be 2-D"):
        edges.step_model(np.zeros(3), 0.0)
    with pytest.raises(ValueError, match="`scatter` must be 2-D"):
        edges.subspace_plane({"B": (1, 1)}, T_mag=1, T_angle=1, scatter=np.zeros(3))
    with pytest.raises(ValueError, match="`h` must be 1-D"):
        histograms.histogram(np.zeros((2, 2)))
    with pytest.raises(TypeError, match="`interval` must be an integer"):
        histograms.equalization_basis(cvlib.data.moon(), interval=(1.5, 3))

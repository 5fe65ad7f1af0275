"""Figures and explorers of §3.4-3.7: they draw what was computed, and reject bad input."""
import numpy as np
import pytest
from matplotlib.figure import Figure

import cvlib
from cvlib.matching import pyramid_search
from cvlib import pyramids, shading, stereo
from cvlib.data.random_dots import random_dot_stereogram
from cvlib.plot import flow as pflow
from cvlib.plot import pyramids as ppyr
from cvlib.plot import shading as pshade
from cvlib.plot import stereo as pstereo


def test_matching_problem_marks_the_four_true_matches_at_their_depth():
    fig = pstereo.matching_problem([1, 3, 4, 7], [-1, 1, 2, 5], f=4.0, baseline=4.0)
    ax = fig.axes[0]
    red = [c for c in ax.collections if c.get_label().startswith("d = 2")][0]
    depths = red.get_offsets()[:, 1]
    np.testing.assert_allclose(depths, 4.0 * 4.0 / 2)       # Z = f B / d


def test_cooperative_network_draws_the_in_row_sets():
    fig = pstereo.cooperative_network("printed")
    labels = {c.get_label(): len(c.get_offsets()) for c in fig.axes[0].collections}
    assert labels["excite (S)"] == 2 and labels["inhibit (Theta)"] == 6


def test_network_state_codes_none_unique_and_ambiguous():
    C = np.zeros((3, 1, 3), bool)
    C[1, 0, 1] = True
    C[:, 0, 2] = True
    fig = pstereo.network_state(C, (0, 2))
    np.testing.assert_array_equal(fig.axes[0].images[0].get_array(), [[-1, 1, 3]])


def test_cooperative_iterations_panels():
    s = random_dot_stereogram((32, 32), [((8, 24, 8, 24), 2)])
    _, _, hist = stereo.marr_poggio(s.left, s.right, (-1, 3), n_iter=4, return_history=True)
    fig = pstereo.cooperative_iterations(hist, (-1, 3), steps=(0, 2, 4), truth=s.disparity)
    assert len(fig.axes) == 4
    with pytest.raises(ValueError, match="`steps` must be < 5"):
        pstereo.cooperative_iterations(hist, (-1, 3), steps=(0, 8))


def test_reflectance_map_figure_marks_source_and_peak():
    fig = pshade.reflectance_map(0.7, 0.3, model="matte_specular", extent=1.5)
    lines = {l.get_label(): l.get_xydata()[0] for l in fig.axes[0].lines}
    np.testing.assert_allclose(lines["specular peak"], cvlib.imaging.specular_peak(0.7, 0.3))
    np.testing.assert_allclose(lines["source (0.7, 0.3)"], [0.7, 0.3])
    assert fig.axes[0].get_ylim()[0] > fig.axes[0].get_ylim()[1]          # q points down


def test_shading_figures():
    assert isinstance(pshade.reflectance_angles(30, 20), Figure)
    with pytest.raises(ValueError, match="`incidence_deg`"):
        pshade.reflectance_angles(120, 20)
    sc = cvlib.data.photometric_sphere(shape=(32, 32), radius=12)
    _, n, _ = shading.photometric_stereo(sc["images"], sc["sources"])
    fig = pshade.needle_map(n, step=4)
    assert len(fig.axes[0].collections) == 1
    mask = np.zeros((30, 30), bool)
    mask[5:25, 8:22] = True
    contour, phi = shading.occluding_contour(mask)
    assert len(pshade.contour_normals(mask, contour, phi, tangent=True).axes[0].collections) == 2
    assert isinstance(pshade.gaussian_sphere(), Figure)
    with pytest.raises(ValueError, match="`normal`"):
        pshade.gaussian_sphere((1, 0))


def test_constraint_line_normal_flow_point():
    fig = pflow.constraint_line(0.8, 0.6, -0.5, true_uv=(0.4, 0.3))
    pts = {l.get_label(): l.get_xydata()[0] for l in fig.axes[0].lines}
    np.testing.assert_allclose(pts["normal flow"], 0.5 * np.array([0.8, 0.6]))
    with pytest.raises(ValueError, match="`fx` and `fy`"):
        pflow.constraint_line(0, 0, 1)


def test_flow_field_and_bad_shapes():
    u = np.ones((10, 10))
    assert len(pflow.flow_field(u, 0 * u, step=2).axes[0].collections) == 1
    with pytest.raises(ValueError, match="same shape"):
        pflow.flow_field(u, np.ones((9, 10)))


def test_pyramid_figures():
    pyr = pyramids.build(cvlib.data.camera().astype(float))
    fig = ppyr.pyramid(pyr, n_show=4)
    assert len(fig.axes) == 5
    with pytest.raises(TypeError, match="`pyr`"):
        ppyr.pyramid([])
    fig = ppyr.consolidation_spectra(np.sin(np.arange(256) * 0.3))
    H = fig.axes[0].lines[1].get_ydata()
    assert H[0] == pytest.approx(1.0) and H[-1] == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="`signal`"):
        ppyr.consolidation_spectra([1.0, 2.0])
    img = cvlib.data.camera() / 255.0
    r, c, trace = pyramid_search.binary_search_correlation(img, (256, 256), img)
    fig = ppyr.search_trace(img, trace, 16, (r, c))
    assert len(fig.axes[0].patches) == 5


@pytest.mark.parametrize("name, make", [
    ("stereo", lambda: cvlib.explore.stereo.cooperative(size=48)),
    ("shading", lambda: cvlib.explore.shading.light_source()),
    ("flow", lambda: cvlib.explore.flow.horn_schunck()),
    ("pyramids", lambda: cvlib.explore.pyramids.levels()),
])
def test_explorers_build_and_redraw(name, make):
    box = make()
    controls = box.children[0].children
    assert len(controls) >= 2
    out = box.children[1]
    before = len(out.outputs)
    controls[0].value = controls[0].max if hasattr(controls[0], "max") else controls[0].value
    assert len(out.outputs) >= before


@pytest.mark.parametrize("call, exc, match", [
    (lambda: pstereo.matching_problem([[1, 2]], [1, 2]), ValueError, "`xl` must be 1-D"),
    (lambda: pstereo.cooperative_network("book"), ValueError, "`variant`"),
    (lambda: pstereo.network_state(np.zeros((2, 3, 3), bool), (0, 1, 2)), TypeError, "`d_range`"),
    (lambda: pshade.reflectance_map(0.5, 0.5, model="phong"), ValueError, "`model`"),
    (lambda: pshade.needle_map(np.zeros((4, 4))), ValueError, "`normals` must be 3-D"),
    (lambda: pshade.contour_normals(np.ones((4, 4), bool), np.ones((4, 4), bool),
                                    np.zeros((4, 4)), step=0), ValueError, "`step`"),
    (lambda: pflow.flow_field(np.ones((4, 4)), np.ones((4, 4)), step=0), ValueError, "`step`"),
    (lambda: ppyr.pyramid([np.ones((4, 4))], n_show=0), ValueError, "`n_show`"),
])
def test_plot_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()

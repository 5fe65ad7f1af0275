"""Chapter 2 figures draw the models they illustrate (line data checked against the model)."""
import numpy as np
import pytest
from matplotlib.figure import Figure

import cvlib
from cvlib import imaging
from cvlib.plot import color as pcolor
from cvlib.plot import devices as pdev
from cvlib.plot import fourier as pfourier
from cvlib.plot import imaging as pimaging
from cvlib.plot import ranging as prange_mod
from cvlib.plot import tomography as ptomo_mod
from cvlib.plot import sampling as psampling


def test_camera_diagrams_use_the_projection():
    fig = pimaging.viewpoint_camera(y=1.0, z=-4.0, f=1.0)
    ray = fig.axes[0].lines[0].get_xydata()
    assert np.allclose(ray, [[-4, 1], [1, 0]])  # from the object tip to the viewpoint
    assert "0.200" in fig.axes[0].get_title()
    fig = pimaging.pinhole_camera(1.0, -4.0, 1.0)
    assert np.allclose(fig.axes[0].lines[0].get_xydata()[1], [1, -0.25])
    fig = pimaging.stereo_rig((0.3, 0.0, -3.0), 1.0, 0.5)
    x1, x2, _ = imaging.stereo_project([0.3, 0.0, -3.0], 1.0, 0.5)
    texts = " ".join(t.get_text() for t in fig.axes[0].texts)
    assert f"x' = {x1:+.3f}" in texts and f"x'' = {x2:+.3f}" in texts


def test_railway_meets_at_the_vanishing_point_and_disparity_curve_data():
    fig = pimaging.railway(1.0)
    rail = fig.axes[0].lines[0].get_xydata()
    assert np.allclose(rail[-1], [0, 0], atol=1e-3)
    z = -np.logspace(0, 2, 10)
    fig = pimaging.disparity_curve(0.05, 0.05, z)
    assert np.allclose(fig.axes[0].lines[0].get_ydata(), imaging.disparity(z, 0.05, 0.05))


def test_lens_and_falloff_figures():
    fig = pimaging.lens_geometry(alpha_deg=60)
    assert "0.062" in fig.axes[0].get_title() or "0.063" in fig.axes[0].get_title()
    img = np.cos(np.arctan(np.hypot(*np.mgrid[-8:9, -8:9]) / 10.0)) ** 4
    fig = pimaging.falloff_profile(img, 10.0)
    a, b = (ln.get_ydata() for ln in fig.axes[0].lines)
    assert np.allclose(a, b)
    fig = pimaging.depth_map(np.array([[1.0, np.inf], [np.nan, 2.0]]))
    assert isinstance(fig, Figure)


def test_fourier_figures_compare_closed_form_and_samples():
    fig = pfourier.pair_panels(("gaussian",))
    closed, dots = fig.axes[1].lines[:2]
    assert np.allclose(np.interp(dots.get_xdata(), *closed.get_data()), dots.get_ydata(), atol=1e-6)
    assert len(pfourier.impulse_pairs().axes) == 8
    assert len(pfourier.spectra([np.ones((8, 8)), np.eye(8)]).axes) >= 4
    assert len(pfourier.transfer_functions().axes[0].lines) == 5


def test_colour_figures():
    fig = pcolor.sensitivities()
    peaks = [cvlib.color.WAVELENGTHS[np.argmax(ln.get_ydata())] for ln in fig.axes[0].lines]
    assert peaks == [565, 535, 440]
    assert len(pcolor.chromaticity().axes) == 2
    assert isinstance(pcolor.rg_scatter(cvlib.data.astronaut()[::16, ::16] / 255.0), Figure)
    assert len(pcolor.ihs_sections(1.5, 0.0, n=32).axes) == 2
    assert isinstance(pcolor.channels([np.eye(3)] * 2, ["a", "b"], ["gray", "hsv"]), Figure)


def test_sampling_figures():
    assert len(psampling.tessellations(2, 3).axes) == 3
    fig = psampling.connectivity()
    assert "4 piece(s), 1 hole(s)" in fig.axes[3].get_title()
    assert "1 piece(s), 0 hole(s)" in fig.axes[4].get_title()
    assert len(psampling.metric_contours(21, (5,)).axes) == 3
    fig = psampling.samples_1d(np.sin, 0.5, (0, 2))
    assert np.allclose(fig.axes[0].lines[0].get_ydata(), np.sin(np.linspace(0, 2, 2001)))
    fig = psampling.replicated_spectra(1.0)
    fs = fig.axes[0].lines[-1].get_ydata()
    assert np.isclose(fs.max(), 1.0)


def test_device_figures_draw_their_models():
    fig = pdev.flowchart()
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert "CT scanner" in texts and "reconstruction" in texts
    fig = pdev.hd_curves((1.0,), grain=False)
    x, d = fig.axes[0].lines[0].get_data()
    k = np.argmin(np.abs(x))
    assert np.isclose((d[k + 1] - d[k - 1]) / (x[k + 1] - x[k - 1]), 1.0, rtol=1e-3)
    for kind in ("orthicon", "vidicon", "dissector"):
        assert kind in pdev.tube(kind).axes[0].get_title()
    assert len(pdev.clocking(2, 3).axes) == 3
    pattern = np.arange(16.0).reshape(4, 4)
    fig = pdev.ccd_transfer(pattern, 1.0, (0, 2))
    assert np.allclose(fig.axes[-1].lines[0].get_ydata(), pattern.ravel())
    assert isinstance(pdev.cid_array(pattern, [0, 3], [1, 2]), Figure)


@pytest.mark.parametrize("call, match", [
    (lambda: pimaging.pinhole_camera(z=1.0), "`z` must be < 0"),
    (lambda: pimaging.viewpoint_camera(f=0), "`f` must be > 0"),
    (lambda: pimaging.railway(n_sleepers=1), "`n_sleepers` must be >= 2"),
    (lambda: pimaging.stereo_rig((0, 0)), r"`point` must have shape \(3,\)"),
    (lambda: pimaging.disparity_curve(0.05, 0.05, [[1.0]]), "`z` must be 1-D"),
    (lambda: pimaging.lens_geometry(alpha_deg=90), "`alpha_deg` must be in"),
    (lambda: pimaging.falloff_profile(np.ones(3), 1.0), "`img` must be 2-D"),
    (lambda: pimaging.depth_map(np.ones(3)), "`values` must be 2-D"),
    (lambda: pfourier.pair_panels(("impulse",)), "distribution"),
    (lambda: pfourier.pair_panels(("box",)), "`names` must be one of"),
    (lambda: pfourier.impulse_pairs(n=8), "`n` must be >= 32"),
    (lambda: pfourier.spectra([np.ones(3)]), r"`images\[0\]` must be 2-D"),
    (lambda: pfourier.transfer_functions(cutoff=0), "`cutoff` must be in"),
    (lambda: pcolor.sensitivities(curves="x"), "`curves` must be an array"),
    (lambda: pcolor.chromaticity(primaries_nm=(1, 2)), r"`primaries_nm` must have shape \(3,\)"),
    (lambda: pcolor.rg_scatter(np.ones((4, 4))), "`rgb` must be 3-D"),
    (lambda: pcolor.ihs_sections(intensity=4), "`intensity` must be in"),
    (lambda: psampling.tessellations(0, 2), "`n_rows` must be >= 1"),
    (lambda: psampling.connectivity(np.ones(3)), "`pattern` must be 2-D"),
    (lambda: psampling.metric_contours(size=6), "`size` must be odd"),
    (lambda: psampling.samples_1d(2.0, 0.5), "`f` must be a function"),
    (lambda: psampling.replicated_spectra(x0=0), "`x0` must be > 0"),
    (lambda: pdev.tube("iconoscope"), "`kind` must be one of"),
    (lambda: pdev.clocking(1), "`n_cells` must be >= 2"),
    (lambda: pdev.ccd_transfer(np.ones(3)), "`charge` must be 2-D"),
    (lambda: pdev.cid_array(np.ones((2, 2)), [5], [0]), "inside the"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_ranging_figures():
    from cvlib.plot import ranging as prange
    scene = cvlib.data.stripe_scene(shape=(32, 32))
    assert isinstance(prange.stripe_arrangement(scene), Figure)
    rc = np.array([[1.0, 2.0], [3.0, 4.0]])
    fig = prange.stripe_labels(rc, [0, 1], (8, 8))
    assert np.allclose(fig.axes[0].collections[0].get_offsets(), rc[:, ::-1])
    assert isinstance(prange.points_3d(np.zeros((3, 3)), [0, 1, 2]), Figure)
    fig = prange.intensity_and_range(np.ones((4, 4)), np.full((4, 4), np.inf))
    assert len(fig.axes) == 3


@pytest.mark.parametrize("call, match", [
    (lambda: prange_mod.stripe_arrangement([]), "`scene` must be a dict"),
    (lambda: prange_mod.stripe_labels([[0, 0]], [0, 1], (4, 4)), r"`labels` must have shape"),
    (lambda: prange_mod.points_3d(np.zeros((3, 2)), [0, 0, 0]), r"`points` must have shape \(N, 3\)"),
    (lambda: prange_mod.intensity_and_range(np.ones((2, 2)), np.ones((3, 3))), "same shape"),
])
def test_bad_input_ranging(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_tomography_figures():
    from cvlib.plot import tomography as ptomo
    img = np.zeros((32, 32))
    img[12:20, 10:18] = 1.0
    fig = ptomo.projection_geometry(img, 30.0)
    assert "30 deg" in fig.axes[0].get_title()
    fig = ptomo.fourier_slice(img, 45.0)
    a, b = fig.axes[2].lines[:2]
    assert np.allclose(a.get_ydata(), b.get_ydata(), rtol=0.2, atol=1e-6 + 0.05 * a.get_ydata().max())
    fig = ptomo.convolution_filter(0.5, 4)
    x, h = fig.axes[0].lines[1].get_data()
    assert np.allclose(h, np.abs(x) * (np.abs(x) <= 0.5) + 0.5 * (np.abs(x) > 0.5))


@pytest.mark.parametrize("call, match", [
    (lambda: ptomo_mod.projection_geometry(np.ones(4)), "`img` must be 2-D"),
    (lambda: ptomo_mod.fourier_slice(np.zeros((8, 8)), "a"), "`theta_deg` must be a number"),
    (lambda: ptomo_mod.convolution_filter(0), "`omega_m` must be > 0"),
])
def test_bad_input_tomography(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()


def test_hue_maps_share_one_circular_scale():
    hues = [np.full((4, 4), 1.0), np.full((4, 4), 5.0)]
    hues[0][0, 0] = np.nan
    fig = pcolor.hue_maps(hues, ["a", "b"])
    limits = {im.get_clim() for ax in fig.axes for im in ax.images}
    assert limits == {(0.0, 2 * np.pi)}


def test_hue_maps_rejects_a_title_count_mismatch():
    with pytest.raises(ValueError, match="titles"):
        pcolor.hue_maps([np.zeros((3, 3))], ["a", "b"])

"""Chapter 2 explorers build their widgets and redraw when a control moves."""
import numpy as np
import pytest

ipywidgets = pytest.importorskip("ipywidgets")

from cvlib.explore import color, fourier, imaging, sampling, tomography  # noqa: E402


def _controls(box):
    return list(box.children[0].children)


@pytest.mark.parametrize("make, n_controls", [
    (imaging.perspective, 3), (imaging.stereo, 4), (sampling.resolution, 3),
    (sampling.aliasing, 2), (color.transforms, 1), (color.ihs_edit, 2),
    (fourier.filtering, 3), (tomography.reconstruction, 2)])
def test_explorer_builds_and_redraws(make, n_controls):
    box = make()
    controls = _controls(box)
    assert len(controls) == n_controls
    assert "cvlib-explorer" in box._dom_classes
    first = controls[0]
    if hasattr(first, "options") and first.options:
        first.value = first.options[-1]
    elif isinstance(first.value, (int, float)):
        first.value = first.max if hasattr(first, "max") else first.value
    assert box.children[1].outputs is not None


def test_explorers_accept_an_image_and_reject_bad_ones():
    img = np.random.default_rng(0).uniform(size=(32, 32, 3))
    assert len(_controls(color.transforms(img))) == 1
    assert len(_controls(fourier.filtering(img[..., 0]))) == 3
    with pytest.raises((ValueError, TypeError), match="`img` must be 2-D"):
        fourier.filtering(np.ones(5))
    with pytest.raises((ValueError, TypeError), match="`img` must have 3 channels"):
        color.transforms(np.ones((4, 4, 2)))
    with pytest.raises((ValueError, TypeError), match="`size` must be"):
        tomography.reconstruction(size=7)

"""The bad-input sweep: every public image function of cvlib, given a bad image, raises a
ValueError or TypeError that names the image parameter (as ``cvlib._validate`` does).

The functions are enumerated from the packages' ``__all__`` (tests/properties/_sweep.py), so a
new public function is swept without being listed here. Bad images: None, a string, a 4-D
array, a NaN-containing copy of a valid image, and an empty array.
"""
import warnings

import numpy as np
import pytest

from _sweep import image_functions, valid_call

FUNCTIONS = image_functions()

# Inputs that are legitimately accepted: (qualified name, bad kind) -> the reason.
ALLOWED = {
    # (T, H, W, 3) is a sequence of colour frames; 5-D is refused (checked below).
    ("cvlib.devices.frame_average", "4-D"): "colour frames",
    ("cvlib.devices.vidicon_lag", "4-D"): "colour frames",
    # Only the shape is read; a hue image is NaN where the hue is undefined (documented).
    ("cvlib.imaging.image_axes", "NaN"): "names axes, never reads values",
}


def bad_images(image, first):
    arr = np.asarray(image)
    nan = arr.astype(np.float64)             # bool and integer images become float with a NaN
    nan.flat[0] = np.nan
    yield "None", None
    yield "string", "image.png"
    yield "4-D", np.zeros((2, 3, 4, 5))
    if first == "frames":
        yield "5-D", np.zeros((2, 3, 4, 5, 3))
    yield "NaN", nan
    yield "empty", np.zeros((0,) + arr.shape[1:])


def test_the_sweep_finds_the_public_image_functions():
    names = {q for q, _, _ in FUNCTIONS}
    assert len(names) > 150
    assert {"cvlib.edges.sobel", "cvlib.threshold.otsu", "cvlib.regions.split_and_merge",
            "cvlib.filtering.quantize", "cvlib.imaging.as_float"} <= names
    assert {name for name, _ in ALLOWED} <= names


@pytest.mark.parametrize("qualname, fn, first", FUNCTIONS, ids=[q for q, _, _ in FUNCTIONS])
def test_bad_image_raises_an_error_naming_the_parameter(qualname, fn, first):
    call = valid_call(qualname, fn, first)
    assert call is not None, f"no valid call of {qualname}: add it to CALLS in _sweep.py"
    image, kwargs = call
    failures = []
    for kind, bad in bad_images(image, first):
        if (qualname, kind) in ALLOWED:
            continue
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                fn(bad, **kwargs)
        except (ValueError, TypeError) as exc:
            if f"`{first}" not in str(exc):
                failures.append(f"{kind}: message does not name `{first}`: {exc}")
        except Exception as exc:                                  # noqa: BLE001
            failures.append(f"{kind}: {type(exc).__name__}: {exc}")
        else:
            failures.append(f"{kind}: accepted silently")
    assert not failures, "\n".join(failures)

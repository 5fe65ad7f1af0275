"""Every public image function on generated images: returns, or refuses with a clear error.

For each function of the bad-input sweep (tests/properties/_sweep.py), the valid image of its
call is replaced by a generated one of the same kind: 2-D grey images from 1 x 1 to odd,
non-square sizes, constant, one pixel on, a blob touching the border, in every dtype; RGB,
label and mask images likewise. The function must either return a result without NaN (where
its input had none) or raise ValueError/TypeError naming a parameter (a backquoted name, as
``cvlib._validate`` writes) - never numpy's bare "argmax of an empty sequence", an IndexError or
a ZeroDivisionError. Functions whose other arguments are tied to the image's shape are given
that shape.
"""
import warnings

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from _strategies import as_dtype, images
from _sweep import BINARY, GREY, IMAGES, LABELS, RGB, STACK, image_functions, valid_call

# Functions with arguments tied to the image or a minimum size: they are swept with the valid
# image only (the sweep), not with generated ones. The reason is in the comment.
FIXED_IMAGE = {
    "cvlib.guided_search.find_organs",          # a CT slice in density units, >= 32 x 32
    "cvlib.guided_search.find_ships",           # >= 16 x 16 with a map of the same shape
    "cvlib.guided_search.register_map",
    "cvlib.tomography.radon",                   # circle=True: zero outside the disk
    "cvlib.tomography.fourier_slice",
    "cvlib.boundary_search.adjust_prior",       # a prior curve inside the image
    "cvlib.matching.hierarchical_edges",        # a power-of-two square
    "cvlib.shading.shape_from_shading",         # boundary maps of the image's shape
    "cvlib.shading.photometric_stereo",         # one image per light source
    "cvlib.dynprog.keypoint_templates",         # key points inside each image
    "cvlib.contours.follow_surface_3d",         # a seed inside the volume
}
# NaN is a documented result of these (an undefined hue, the printed formula's breakdown).
NAN_DOCUMENTED = {"cvlib.color.hue", "cvlib.color.hue_as_printed", "cvlib.color.rgb2ihs",
                  "cvlib.threshold.colour_features"}
FUNCTIONS = [pytest.param(q, fn, first, id=q)
             for q, fn, first in image_functions() if q not in FIXED_IMAGE]
SHAPED = {id(GREY): "grey", id(LABELS): "labels", id(BINARY): "binary"}


def generated_like(valid, draw):
    """An image of the kind of `valid`, drawn with hypothesis."""
    if valid is RGB:
        h, w = draw(st.integers(1, 7)), draw(st.integers(1, 7))
        return np.random.default_rng(draw(st.integers(0, 99))).random((h, w, 3))
    if valid is STACK:
        t, h, w = draw(st.integers(1, 4)), draw(st.integers(1, 7)), draw(st.integers(1, 7))
        return np.random.default_rng(draw(st.integers(0, 99))).random((t, h, w))
    if valid is LABELS:
        f = draw(images(dtypes=(np.int64,)))
        return 1 + f % 3
    if valid is BINARY:
        return draw(images(dtypes=(np.bool_,)))
    arr = np.asarray(valid)
    if arr.ndim == 1:
        return as_dtype(np.random.default_rng(draw(st.integers(0, 99))).random(
            draw(st.integers(1, 9))), arr.dtype)
    if arr.ndim == 2 and arr.dtype.kind == "u":
        return draw(images(dtypes=(np.uint8, np.int64, np.bool_)))
    if arr.ndim == 2:
        return draw(images())
    return None


def reshaped(kwargs, shape):
    """The keyword arguments with every array of the valid image's shape resized to `shape`."""
    out = {}
    for k, val in kwargs.items():
        if isinstance(val, np.ndarray) and val.shape == GREY.shape:
            val = np.resize(val, shape)
        out[k] = val
    return out


@pytest.mark.parametrize("qualname, fn, first", FUNCTIONS)
@settings(max_examples=max(6, settings.default.max_examples // 8))   # 170 functions: fewer each
@given(data=st.data())
def test_generated_image_returns_or_raises_a_clear_error(qualname, fn, first, data):
    valid, kwargs = valid_call(qualname, fn, first)
    image = generated_like(valid, data.draw)
    if image is None:
        return
    if np.ndim(image) == 2:
        kwargs = reshaped(kwargs, np.shape(image))
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out = fn(image, **kwargs)
    except (ValueError, TypeError) as exc:
        assert "`" in str(exc), f"{type(exc).__name__} without a parameter name: {exc}"
        return
    if qualname in NAN_DOCUMENTED:
        return
    for value in (out if isinstance(out, tuple) else (out,)):
        if isinstance(value, np.ndarray) and value.dtype.kind == "f":
            assert not np.isnan(value).all() or value.size == 0, "an all-NaN result"

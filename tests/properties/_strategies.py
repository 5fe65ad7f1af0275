"""Hypothesis strategies for images: tiny to odd non-square, constant, single-pixel, every dtype.

Values stay in the range every accepting function documents: [0, 1] for floats, 0..255 for
integers (so an image is valid grey levels for ``levels=256``), False/True for bool.
"""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

DTYPES = (np.uint8, np.bool_, np.float32, np.float64, np.int64)
KINDS = ("random", "constant", "single_pixel", "border_object")


@st.composite
def images(draw, *, min_side=1, max_side=9, dtypes=DTYPES, shape=None, kinds=KINDS):
    """A 2-D image (or of the given `shape`): random, constant, one pixel on, or a blob
    touching the border."""
    if shape is None:
        shape = (draw(st.integers(min_side, max_side)), draw(st.integers(min_side, max_side)))
    dtype = np.dtype(draw(st.sampled_from(dtypes)))
    kind = draw(st.sampled_from(kinds))
    seed = draw(st.integers(0, 2 ** 32 - 1))
    rng = np.random.default_rng(seed)
    if kind == "random":
        x = rng.random(shape)
    elif kind == "constant":
        x = np.full(shape, draw(st.sampled_from([0.0, 1.0, 0.5, 0.2])))
    else:
        x = np.zeros(shape)
        if kind == "single_pixel":
            x[tuple(int(rng.integers(0, n)) for n in shape)] = 1.0
        else:                                # a rectangle at a corner or an edge
            r = int(rng.integers(1, shape[0] + 1))
            c = int(rng.integers(1, shape[1] + 1))
            x[:r, :c] = 1.0 if rng.random() < 0.5 else 0.6
            if rng.random() < 0.5:
                x = x[::-1]
    return as_dtype(x, dtype)


def as_dtype(x, dtype):
    """Values in [0, 1] as `dtype`: bool is x > 0.5, integers 0..255."""
    dtype = np.dtype(dtype)
    if dtype.kind == "b":
        return x > 0.5
    if dtype.kind in "iu":
        return np.round(x * 255).astype(dtype)
    return x.astype(dtype)


@st.composite
def masks(draw, shape):
    """A random non-empty bool mask of `shape` (random, a blob, or all True)."""
    seed = draw(st.integers(0, 2 ** 32 - 1))
    rng = np.random.default_rng(seed)
    kind = draw(st.sampled_from(["random", "full", "holes"]))
    if kind == "full":
        m = np.ones(shape, bool)
    elif kind == "random":
        m = rng.random(shape) < draw(st.sampled_from([0.3, 0.6, 0.9]))
    else:
        m = np.ones(shape, bool)
        m[rng.random(shape) < 0.2] = False
    if not m.any():
        m.flat[int(rng.integers(0, m.size))] = True
    return m

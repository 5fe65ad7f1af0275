"""Inputs shared by the cases: real photographs (scikit-image's bundled ones, via cvlib.data)
resized to the benchmark's sizes, cached so that building an input is never what is timed."""
from __future__ import annotations

from functools import lru_cache

import numpy as np


def gray(name: str = "camera", n: int = 512, top: float = 255.0) -> np.ndarray:
    """``cvlib.data.<name>`` as a float64 grey image of side ``n``, values in [0, top] (a fresh
    copy each time: a case may not change another's input)."""
    return _gray(name, n, top).copy()


def colour(name: str = "astronaut", n: int = 512) -> np.ndarray:
    """``cvlib.data.<name>`` as a float64 RGB image of side ``n`` in [0, 1] (a fresh copy)."""
    return _colour(name, n).copy()


@lru_cache(maxsize=None)
def _gray(name, n, top):
    from skimage.color import rgb2gray
    from skimage.transform import resize

    import cvlib.data
    raw = np.asarray(cvlib.data.load(name))
    img = raw / 255.0 if raw.dtype == np.uint8 else raw.astype(float)   # now in [0, 1]
    if img.ndim == 3:
        img = rgb2gray(img[..., :3])
    if img.shape != (n, n):
        img = resize(img, (n, n), anti_aliasing=n < min(img.shape))
    return img * top


@lru_cache(maxsize=None)
def _colour(name, n):
    from skimage.transform import resize

    import cvlib.data
    img = np.asarray(cvlib.data.load(name), float)[..., :3] / 255.0
    return resize(img, (n, n, 3), anti_aliasing=n < img.shape[0])


def uint8(img) -> np.ndarray:
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)

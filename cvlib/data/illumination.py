"""Scenes lit unevenly, for background subtraction and reflectance filtering (Ballard & Brown
§3.2.3-§3.2.4): each returns the image together with its true illumination and reflectance."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic


@synthetic
def lightness_signal(n: int = 512, reflectances=(0.2, 0.8, 0.5, 0.9), ramp=(1.0, 3.0)):
    """A 1-D signal f = E r: piecewise-constant reflectance under a linear illumination ramp.

    Stands in for the lost original of Fig. 3.8 (Horn's lightness steps, §3.2.4).

    Returns
    -------
    dict
        ``f`` (n,), ``reflectance`` (n,) with equal runs of `reflectances`, ``illumination``
        (n,) rising linearly from ``ramp[0]`` to ``ramp[1]``.
    """
    n = v.integer(n, "n", min=4)
    r_values = v.as_float_array(reflectances, "reflectances", ndim=1)
    if r_values.min() <= 0:
        raise ValueError("`reflectances` must be positive")
    e0, e1 = v.pair(ramp, "ramp")
    runs = np.array_split(np.arange(n), len(r_values))
    r = np.empty(n)
    for value, idx in zip(r_values, runs):
        r[idx] = value
    e = np.linspace(e0, e1, n)
    return {"f": e * r, "reflectance": r, "illumination": e}


@synthetic
def shaded_checkerboard(size: int = 256, cell: int = 32, low: float = 0.3, high: float = 0.9,
                        floor: float = 0.1, spread: float = 0.35):
    """A checkerboard of reflectances under a bright-centred illumination, f = E r.

    Stands in for the images of §3.2.4 (homomorphic filtering, the 2-D option of Fig. 3.8).
    E = floor + (1 - floor) exp(-d^2 / (2 (spread size)^2)), d the distance from the centre:
    1.0 at the centre, 0.219 at the corners with the defaults.

    Returns
    -------
    dict
        ``image``, ``reflectance``, ``illumination`` (size, size) arrays and ``cell``.
    """
    size = v.integer(size, "size", min=4)
    cell = v.integer(cell, "cell", min=1)
    rows, cols = np.mgrid[0:size, 0:size]
    r = np.where(((rows // cell) + (cols // cell)) % 2 == 0, high, low).astype(float)
    c = (size - 1) / 2
    d2 = (rows - c) ** 2 + (cols - c) ** 2
    e = floor + (1 - floor) * np.exp(-d2 / (2 * (spread * size) ** 2))
    return {"image": e * r, "reflectance": r, "illumination": e, "cell": cell}


@synthetic
def stroked_page(shape=(128, 128), coverage: float = 0.07, noise: float = 0.01, seed: int = 0):
    """Dark pen strokes on paper whose brightness varies as a 2-D cubic polynomial.

    Stands in for a page photographed under uneven light (Fig. 3.7, spline background removal);
    the true background is known, so a fitted one can be scored.

    Returns
    -------
    dict
        ``image`` (background x (1 - 0.6 ink) + noise), ``background``, ``strokes`` (bool).
    """
    h, w = v.pair(shape, "shape", v.integer)
    coverage = v.in_range(coverage, "coverage", 0, 0.5)
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:h, 0:w] / np.array([h, w]).reshape(2, 1, 1)
    bg = 0.55 + 0.5 * x - 0.35 * x ** 2 + 0.3 * y ** 3 - 0.25 * x * y + 0.2 * x ** 2 * y
    ink = np.zeros((h, w), bool)
    while ink.mean() < coverage:                   # random short horizontal and vertical strokes
        r0, c0 = rng.integers(0, h), rng.integers(0, w)
        length = int(rng.integers(6, 20))
        if rng.random() < 0.5:
            ink[r0:r0 + 2, c0:c0 + length] = True
        else:
            ink[r0:r0 + length, c0:c0 + 2] = True
    img = bg * np.where(ink, 0.4, 1.0) + noise * rng.normal(size=(h, w))
    return {"image": img, "background": bg, "strokes": ink}

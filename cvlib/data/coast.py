"""A coastal scene of material classes for the multispectral scanner of Fig. 2.18."""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .. import _validate as v
from ._registry import synthetic

CLASSES = ("water", "sediment", "vegetation", "soil", "urban")
_KNOTS = np.array([0.45, 0.55, 0.65, 0.70, 0.75, 0.85, 1.10])
_SPECTRA = np.array([
    [0.07, 0.06, 0.03, 0.015, 0.005, 0.0, 0.0],    # clear water: black in the near infrared
    [0.10, 0.16, 0.12, 0.06, 0.03, 0.01, 0.0],     # sediment-laden water: bright in band 4
    [0.05, 0.11, 0.05, 0.20, 0.50, 0.55, 0.50],    # vegetation: the red edge at 0.7 um
    [0.12, 0.18, 0.24, 0.27, 0.29, 0.32, 0.36],    # bare soil: rising slowly
    [0.20, 0.24, 0.30, 0.26, 0.25, 0.24, 0.24],    # roads and buildings: flat, bright in red
])


@synthetic
def coastal_scene(shape=(256, 256), seed: int = 0) -> dict:
    """A strait between two coasts: water, a sediment plume, forest, fields, a town and roads.

    Stands in for the LANDSAT image of the Straits of Juan de Fuca in Fig. 2.18 (Ballard &
    Brown §2.3.1); scikit-image ships no multispectral satellite image. The class reflectance
    spectra are typical shapes, not measurements.

    Returns
    -------
    dict
        ``class_map`` (M, N) int, ``classes`` (names), ``spectra`` (5, L) reflectances on
        ``wavelengths_um`` (L,), 0.45-1.1 um.

    Examples
    --------
    >>> s = coastal_scene(shape=(64, 64))
    >>> s["class_map"].shape, s["classes"][0], s["spectra"].shape
    ((64, 64), 'water', (5, 66))
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=32))
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:rows, 0:cols] / max(rows, cols)
    channel = (y - 0.45 - 0.15 * (x - 0.5)) / 0.12          # a diagonal strait
    relief = ndimage.gaussian_filter(rng.normal(size=(rows, cols)), max(rows, cols) / 25)
    relief /= relief.std()
    land = np.abs(channel) + 0.35 * relief > 1.0
    cm = np.zeros((rows, cols), dtype=np.int64)
    to_land = ndimage.distance_transform_edt(~land)
    river_mouth = (x < 0.35) & (y > 0.4)
    cm[~land & (to_land < max(rows, cols) / 18) & river_mouth] = 1
    forest = ndimage.gaussian_filter(rng.normal(size=(rows, cols)), max(rows, cols) / 30)
    cm[land] = np.where(forest[land] > 0, 2, 3)
    town = land & ((x - 0.7) ** 2 + (y - 0.85) ** 2 < 0.012)
    cm[town] = 4
    road = np.abs(y - 0.85 - 0.25 * (x - 0.7)) < 1.5 / rows
    cm[land & road] = 4
    w = np.linspace(0.45, 1.10, 66)
    spectra = np.array([np.interp(w, _KNOTS, s) for s in _SPECTRA])
    return {"class_map": cm, "classes": CLASSES, "spectra": spectra, "wavelengths_um": w}

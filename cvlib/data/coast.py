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
    [0.10, 0.20, 0.14, 0.07, 0.03, 0.01, 0.0],     # sediment-laden water: bright in band 4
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
        ``class_map`` (M, N) int (the dominant material of each pixel), ``classes`` (names),
        ``spectra`` (5, L) reflectances on ``wavelengths_um`` (L,), 0.45-1.1 um,
        ``fractions`` (M, N, 5) the share of each material in each pixel (rows sum to 1) and
        ``gain`` (M, N) a brightness factor within each material.

    Notes
    -----
    A real scene varies inside every class, so the scene does too:

    1. The sediment plume is a soft concentration, not a block: its share of the water falls
       off as exp(-d / L) with the distance d from the river mouth, modulated by smooth
       turbulence; the dominant class is sediment where that share exceeds 1/2.
    2. ``gain`` holds a smooth gradient across the scene (moisture, sun angle; +-6 %), a
       fine texture on land (canopy, furrows, roofs; about 8 % rms, 3 % on water) and a
       patchwork of fields (each field of soil its own brightness).

    Examples
    --------
    >>> s = coastal_scene(shape=(64, 64))
    >>> s["class_map"].shape, s["classes"][0], s["spectra"].shape, s["fractions"].shape
    ((64, 64), 'water', (5, 66), (64, 64, 5))
    >>> bool(np.allclose(s["fractions"].sum(axis=-1), 1.0))
    True
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=32))
    rng = np.random.default_rng(seed)
    size = max(rows, cols)
    y, x = np.mgrid[0:rows, 0:cols] / size
    channel = (y - 0.45 - 0.15 * (x - 0.5)) / 0.12          # a diagonal strait
    relief = ndimage.gaussian_filter(rng.normal(size=(rows, cols)), size / 25)
    relief /= relief.std()
    land = np.abs(channel) + 0.35 * relief > 1.0
    forest = ndimage.gaussian_filter(rng.normal(size=(rows, cols)), size / 30)
    town = land & ((x - 0.7) ** 2 + (y - 0.85) ** 2 < 0.012)
    road = land & (np.abs(y - 0.85 - 0.25 * (x - 0.7)) < 1.5 / rows)
    # Step 1: the plume, a soft share of sediment in the water near the river mouth
    mouth = np.array([0.53, 0.15]) * size                   # (row, col) where the river enters
    distance = np.hypot(y * size - mouth[0], x * size - mouth[1]) / size
    turbulence = ndimage.gaussian_filter(rng.normal(size=(rows, cols)), size / 40)
    turbulence /= turbulence.std()
    plume = np.clip(2.2 * np.exp(-distance / 0.14) * (1 + 0.3 * turbulence), 0, 1) * ~land
    fractions = np.zeros((rows, cols, len(CLASSES)))
    fractions[..., 0] = (1 - plume) * ~land
    fractions[..., 1] = plume
    fractions[..., 2] = land & (forest > 0)
    fractions[..., 3] = land & (forest <= 0)
    fractions[town | road] = np.eye(len(CLASSES))[4]
    cm = np.argmax(fractions, axis=-1)
    # Step 2: brightness within each class: a gradient, a texture, a patchwork of fields
    gradient = 0.06 * (x - 0.5) / 0.5 - 0.04 * (y - 0.5) / 0.5
    texture = ndimage.gaussian_filter(rng.normal(size=(rows, cols)), 1.0)
    texture /= texture.std()
    field_id = ((y * size) // 24).astype(int) * 97 + ((x * size + 9 * y * size) // 32).astype(int)
    field_gain = rng.uniform(-0.15, 0.15, size=int(field_id.max()) + 1)[field_id]
    gain = 1 + gradient + np.where(land, 0.08, 0.03) * texture
    gain += np.where(cm == 3, field_gain, 0.0)
    w = np.linspace(0.45, 1.10, 66)
    spectra = np.array([np.interp(w, _KNOTS, s) for s in _SPECTRA])
    return {"class_map": cm, "classes": CLASSES, "spectra": spectra, "wavelengths_um": w,
            "fractions": fractions, "gain": gain}

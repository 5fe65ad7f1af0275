"""A CT-like abdominal slice with known organs: the stand-in for Fig. 1.2.

The book's CAT scan is lost (and scikit-image's ``kidney`` data needs a download). This phantom
is drawn from ellipses with densities in the order real tissue has them: body, liver, two
contrast-enhanced kidneys, the aorta (as bright as the kidneys, but small and round: a confuser
the kidney model must reject), a vertebra with the spinal canal inside it, and a little bowel
gas. Its parameters are returned, so a model-fitting pipeline can be scored against them.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..geometry import ellipse_mask
from ._registry import synthetic

#: Densities (arbitrary units, water-like soft tissue = 1.0).
DENSITY = {"body": 1.0, "liver": 1.12, "kidney": 1.45, "aorta": 1.45, "bone": 2.0,
           "canal": 1.0, "gas": 0.15}


@synthetic
def abdomen_phantom(size: int = 256, seed: int = 0):
    """A synthetic abdominal CT slice (stand-in for Fig. 1.2 of Ballard & Brown §1.1).

    Parameters
    ----------
    size : int
        The slice is ``size x size`` (at least 96); everything lies inside the inscribed circle,
        so it can be projected with ``circle=True``.
    seed : int
        Jitters the organs' positions, sizes and angles a little, and places the bowel gas.

    Returns
    -------
    dict
        ``image`` (size, size) float64 densities; ``organs`` a dict of ellipse parameters, each
        ``{"centre": (row, col), "semi_axes": (major, minor), "angle": radians}`` with the angle
        of the major axis in the image-angle convention (from +col toward +row), for
        ``"kidney_left"`` and ``"kidney_right"`` (patient's left is image right, as radiologists
        view a slice), ``"spinal_canal"``, ``"vertebra"``, ``"aorta"``, ``"liver"``, ``"body"``.
    """
    size = v.integer(size, "size", min=96)
    seed = v.integer(seed, "seed", min=0)
    rng = np.random.default_rng(seed)
    s = size / 256.0
    c = (size - 1) / 2.0
    jitter = lambda scale: rng.uniform(-scale, scale)
    organs = {
        "body": dict(centre=(c, c), semi_axes=(118 * s, 88 * s), angle=0.0),
        "liver": dict(centre=(c - 22 * s, c - 52 * s), semi_axes=(52 * s, 36 * s), angle=0.5),
        "vertebra": dict(centre=(c + 52 * s, c), semi_axes=(16 * s, 16 * s), angle=0.0),
        "spinal_canal": dict(centre=(c + 52 * s, c), semi_axes=(6 * s, 6 * s), angle=0.0),
        "aorta": dict(centre=(c + 26 * s, c + 9 * s), semi_axes=(8 * s, 8 * s), angle=0.0),
    }
    for name, side in (("kidney_right", -1), ("kidney_left", 1)):
        organs[name] = dict(
            centre=(c + (36 + jitter(3)) * s, c + side * (50 + jitter(3)) * s),
            semi_axes=((23 + jitter(2)) * s, (13 + jitter(1.5)) * s),
            angle=float(np.pi / 2 - side * np.deg2rad(22 + jitter(5))))
    shape = (size, size)
    image = np.zeros(shape)
    for name in ("body", "liver", "kidney_right", "kidney_left", "aorta"):
        o = organs[name]
        density = DENSITY[name.split("_")[0]]
        image[ellipse_mask(shape, o["centre"], o["semi_axes"], o["angle"])] = density
    image[ellipse_mask(shape, organs["vertebra"]["centre"], organs["vertebra"]["semi_axes"])] = \
        DENSITY["bone"]
    image[ellipse_mask(shape, organs["spinal_canal"]["centre"],
                       organs["spinal_canal"]["semi_axes"])] = DENSITY["canal"]
    for _ in range(5):  # bowel gas, in front of the spine, away from the organs
        centre = (c + rng.uniform(-60, 10) * s, c + rng.uniform(-10, 70) * s)
        gas = ellipse_mask(shape, centre, (rng.uniform(3, 7) * s, rng.uniform(2, 5) * s),
                           rng.uniform(0, np.pi))
        image[gas & (image == DENSITY["body"])] = DENSITY["gas"]
    organs = {k: dict(centre=tuple(map(float, o["centre"])),
                      semi_axes=tuple(map(float, o["semi_axes"])), angle=float(o["angle"]))
              for k, o in organs.items()}
    return dict(image=image, organs=organs)

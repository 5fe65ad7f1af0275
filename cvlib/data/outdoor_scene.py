"""A synthetic outdoor colour scene (sky, grass, road, car) with its ground truth (§5.3.1, §5.5)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic

#: Class names of :func:`color_scene` ('scene'), in label order 1..4.
SCENE_CLASSES = ("SKY", "GRASS", "ROAD", "CAR")
SCENE_COLOURS = ((0.55, 0.70, 0.90), (0.25, 0.55, 0.20), (0.45, 0.45, 0.45), (0.80, 0.10, 0.10))
#: The four quadrant colours of the 'quadrants' variant: each channel takes only 0.3 or 0.7.
QUADRANT_COLOURS = ((0.3, 0.3, 0.7), (0.3, 0.7, 0.3), (0.7, 0.3, 0.3), (0.7, 0.7, 0.7))


@synthetic
def color_scene(shape=(128, 128), seed: int = 0, variant: str = "scene", noise: float = 0.03):
    """A road scene in RGB for Figs. 5.3, 5.4 and 5.10 (stand-in for the book's photographs).

    Parameters
    ----------
    shape : (int, int)
        Rows and columns (the geometry below is given for 128 x 128 and scales with the shape).
    seed : int
        Seed of the per-channel Gaussian noise.
    variant : {'scene', 'quadrants'}
        'scene': SKY (rows above 40/128 of the height), GRASS (the rest), a ROAD trapezoid
        widening from 20 px at the horizon to 100 px at the bottom, and a CAR box on the road.
        'quadrants': four quadrants whose colours share their channel values pairwise, so every
        1-D channel histogram has two peaks while the 3-D histogram has four (Fig. 5.4).
    noise : float
        Noise standard deviation per channel; the image is clipped to [0, 1].

    Returns
    -------
    dict
        ``image`` (M, N, 3) float64 in [0, 1]; ``labels`` (M, N) int64, 1..4 (SKY, GRASS, ROAD,
        CAR for 'scene'; the quadrants NW, NE, SW, SE otherwise); ``classes`` the four names;
        ``colours`` the four noise-free colours.

    Examples
    --------
    >>> scene = color_scene()
    >>> scene["image"].shape, np.bincount(scene["labels"].ravel()).tolist()
    ((128, 128, 3), [0, 5120, 5984, 4734, 546])
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=8))
    v.choice(variant, "variant", ("scene", "quadrants"))
    noise = v.positive(noise, "noise", strict=False)
    rows, cols = np.mgrid[0:h, 0:w]
    if variant == "scene":
        sy, sx = h / 128, w / 128
        labels = np.full((h, w), 2, dtype=np.int64)                  # GRASS
        labels[rows < 40 * sy] = 1                                   # SKY
        t = (rows - 40 * sy) / max(h - 1 - 40 * sy, 1)               # 0 at the horizon, 1 at bottom
        half = (10 + 40 * t) * sx                                    # road half-width
        labels[(rows >= 40 * sy) & (np.abs(cols + 0.5 - 64 * sx) <= half)] = 3
        labels[(rows >= 80 * sy) & (rows <= 100 * sy) & (cols >= 50 * sx) & (cols <= 75 * sx)] = 4
        colours, classes = SCENE_COLOURS, SCENE_CLASSES
    else:
        labels = 1 + (rows >= h // 2) * 2 + (cols >= w // 2)
        colours, classes = QUADRANT_COLOURS, ("NW", "NE", "SW", "SE")
    clean = np.asarray(colours)[labels - 1]
    rng = np.random.default_rng(seed)
    image = np.clip(clean + rng.normal(0, noise, clean.shape), 0, 1)
    return {"image": image, "labels": labels, "classes": classes, "colours": colours}

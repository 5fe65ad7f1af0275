"""An industrial scene of hexagonal nuts, for template matching (Ballard & Brown §3.2.1, Fig. 3.3)."""
from __future__ import annotations

import numpy as np
from skimage.draw import disk, polygon

from .. import _validate as v
from ._registry import synthetic

#: Nut centres (row, col) and rotations (degrees) in the 256 x 256 scene; nut 0 is the template.
NUTS = (((60, 64), 0.0), ((70, 180), 0.0), ((150, 110), 15.0), ((200, 40), 0.0),
        ((196, 200), 0.0))


def _hexagon(centre, radius, angle_deg, scale):
    t = np.deg2rad(angle_deg + 60.0 * np.arange(6))
    return (centre[0] + radius * np.sin(t)) * scale, (centre[1] + radius * np.cos(t)) * scale


@synthetic
def nut_scene(seed: int = 0, noise: float = 0.03, radius: float = 14.0, hole: float = 5.0):
    """Five dark hexagonal nuts with bright holes on a mid-grey, unevenly lit table.

    Stands in for the industrial image of Fig. 3.3. One nut is rotated by 15 degrees; a dark
    square and a dark disc are distractors; the lighting rises from left to right (0.45 to
    0.6); Gaussian noise of sigma `noise`. The shapes are rendered at 4x and block-averaged,
    so their edges are area-sampled.

    Returns
    -------
    dict
        ``image`` (256, 256) in [0, 1]; ``template`` (31, 31), the crop around nut 0 taken
        *before* the noise is added; ``template_box`` (r0, c0) of the template's top-left in
        the image; ``centres`` (5, 2) (row, col); ``angles`` (5,) degrees.
    """
    noise = v.positive(noise, "noise", strict=False)
    radius = v.positive(radius, "radius")
    hole = v.in_range(hole, "hole", 0, radius, lo_open=True, hi_open=True)
    s, n = 4, 256
    big = np.zeros((n * s, n * s))
    for centre, angle in NUTS:
        rr, cc = polygon(*_hexagon(centre, radius, angle, s), shape=big.shape)
        big[rr, cc] = 1.0
        rr, cc = disk((centre[0] * s, centre[1] * s), hole * s, shape=big.shape)
        big[rr, cc] = 2.0
    big[130 * s:152 * s, 200 * s:222 * s] = 1.0                       # a square
    rr, cc = disk((224 * s, 120 * s), 12 * s, shape=big.shape)       # a disc
    big[rr, cc] = 1.0
    dark = (big == 1.0).reshape(n, s, n, s).mean(axis=(1, 3))
    bright = (big == 2.0).reshape(n, s, n, s).mean(axis=(1, 3))
    light = np.linspace(0.45, 0.6, n)[None, :] * np.ones((n, 1))
    clean = light * (1 - dark - bright) + 0.12 * dark + 0.9 * bright
    (r0, c0), _ = NUTS[0]
    box = (r0 - 15, c0 - 15)
    template = clean[box[0]:box[0] + 31, box[1]:box[1] + 31].copy()
    img = clean + noise * np.random.default_rng(seed).normal(size=clean.shape)
    return {"image": np.clip(img, 0, 1), "template": template, "template_box": box,
            "centres": np.array([c for c, _ in NUTS], float),
            "angles": np.array([a for _, a in NUTS])}

"""A shadowed checkerboard: the lightness-constancy demonstration of Ballard & Brown §1.2."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ._registry import synthetic


@synthetic
def shadowed_checkerboard(shape=(256, 256), cells: int = 8, black: float = 0.12,
                          white: float = 0.85, shadow: float = 0.12, seed: int = 0):
    """A black-and-white checkerboard half in shadow (for §1.2; it stands in for no numbered Fig.).

    We see black squares as black and white ones as white across the shadow, although a black
    square in the light sends more light to the eye than a white square in the shadow. The
    image is ``255 * illumination * reflectance`` (plus a little noise).

    Returns
    -------
    dict
        ``image`` (M, N) float64; ``reflectance`` and ``illumination`` (M, N); ``black_lit`` and
        ``white_shadowed``, the (row, col) centres of a black square in the light and of a white
        square in the shadow.
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=16))
    cells = v.integer(cells, "cells", min=2)
    black = v.in_range(black, "black", 0, 1)
    white = v.in_range(white, "white", 0, 1)
    shadow = v.in_range(shadow, "shadow", 0, 1, lo_open=True)
    rng = np.random.default_rng(v.integer(seed, "seed", min=0))
    rr, cc = np.mgrid[0:rows, 0:cols]
    cell_r, cell_c = rr * cells // rows, cc * cells // cols
    reflectance = np.where((cell_r + cell_c) % 2 == 0, white, black)
    lit = (cc < cols / 2).astype(float)
    illumination = shadow + (1 - shadow) * ndi.gaussian_filter(lit, cols / 40)
    image = 255 * illumination * reflectance + rng.normal(0, 0.5, (rows, cols))
    h, w = rows / cells, cols / cells
    black_lit = (int(0.5 * h), int(1.5 * w))          # cell (0, 1): black, left half (lit)
    white_shadowed = (int(0.5 * h), int((cells - 2 + 0.5) * w))  # cell (0, cells-2): white
    return dict(image=image, reflectance=reflectance, illumination=illumination,
                black_lit=black_lit, white_shadowed=white_shadowed)

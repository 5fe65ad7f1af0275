"""Rectangles of different sizes and grey levels on a dark ground: the image of Fig. 2.5."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic


@synthetic
def rectangles(shape=(256, 256), n: int = 7, seed: int = 0) -> np.ndarray:
    """Axis-aligned bright rectangles on a dark ground (values in [0, 1]).

    Stands in for the lost photograph of Fig. 2.5(a) (Ballard & Brown §2.2.4): the edges give
    the spectrum its sinc streaks along the u and v axes, which turn when the image turns.

    Parameters
    ----------
    shape : (int, int)
    n : int
        Number of rectangles.
    seed : int

    Examples
    --------
    >>> img = rectangles()
    >>> img.shape, float(img.min()), bool(img.max() <= 1)
    ((256, 256), 0.1, True)
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, name: v.integer(x, name, min=32))
    n = v.integer(n, "n", min=1)
    rng = np.random.default_rng(seed)
    img = np.full((rows, cols), 0.1)
    for _ in range(n):
        h = int(rng.integers(rows // 12, rows // 3))
        w = int(rng.integers(cols // 12, cols // 3))
        r = int(rng.integers(rows // 8, rows - rows // 8 - h))
        c = int(rng.integers(cols // 8, cols - cols // 8 - w))
        img[r:r + h, c:c + w] = rng.uniform(0.4, 1.0)
    return img

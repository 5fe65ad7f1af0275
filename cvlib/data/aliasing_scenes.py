"""A zone plate: a radial chirp whose local frequency grows linearly with the radius.

It contains every frequency from 0 up to ``k_max`` cycles/pixel in every direction, so
subsampling it shows aliasing (moire rings) wherever the local frequency passes the new Nyquist
limit. Stands in for the aliasing demonstrations of §2.2.6 (no figure in the book).
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic


@synthetic
def zone_plate(size: int = 512, k_max: float = 0.5) -> np.ndarray:
    """Zone plate 0.5 + 0.5 cos(pi k_max r^2 / R), local frequency k_max r / R at radius r.

    Serves the aliasing demonstrations of Ballard & Brown §2.2.6 (beside Figs. 2.9 and 2.15;
    the book has no figure of its own for them); R is half the side.

    Parameters
    ----------
    size : int
        Side of the square image.
    k_max : float
        Local frequency (cycles/pixel) at the middle of each edge, in (0, 1].

    Examples
    --------
    >>> zp = zone_plate(64)
    >>> zp.shape, float(zp[32, 32])
    ((64, 64), 1.0)
    """
    size = v.integer(size, "size", min=8)
    k_max = v.in_range(k_max, "k_max", 0, 1, lo_open=True)
    half = size / 2
    y, x = np.mgrid[0:size, 0:size] - size // 2
    return 0.5 + 0.5 * np.cos(np.pi * k_max * (x ** 2 + y ** 2) / half)

"""Random-dot stereograms (Julesz): depth carried by disparity alone (Ballard & Brown Fig. 3.23)."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .. import _validate as v
from ._registry import synthetic


class Stereogram(NamedTuple):
    """A stereo pair with its ground truth (all arrays ``(H, W)``, indexed ``[row, col]``)."""
    left: np.ndarray        #: bool, True = dot
    right: np.ndarray       #: bool
    disparity: np.ndarray   #: int, true disparity of each *left* pixel (x_left - x_right)
    occluded: np.ndarray    #: bool, left pixels not visible in the right image


def _regions(regions, shape):
    out = []
    if not isinstance(regions, (list, tuple)):
        raise TypeError(f"`regions` must be a list of ((r0, r1, c0, c1), d), got "
                        f"{v.describe(regions)}")
    for k, reg in enumerate(regions):
        if not isinstance(reg, (list, tuple)) or len(reg) != 2 or \
                not isinstance(reg[0], (list, tuple)) or len(reg[0]) != 4:
            raise TypeError(f"`regions[{k}]` must be ((r0, r1, c0, c1), d), got {v.describe(reg)}")
        box = [v.integer(b, f"regions[{k}] bound") for b in reg[0]]
        d = v.integer(reg[1], f"regions[{k}] disparity")
        r0, r1, c0, c1 = box
        if not (0 <= r0 < r1 <= shape[0] and 0 <= c0 < c1 <= shape[1]):
            raise ValueError(f"`regions[{k}]` box {tuple(box)} must lie inside the image "
                             f"{tuple(shape)} with r0 < r1 and c0 < c1")
        out.append(((r0, r1, c0, c1), d))
    return out


@synthetic
def random_dot_stereogram(shape=(128, 128), regions=(((32, 96, 32, 96), 4),),
                          density: float = 0.5, seed: int = 0) -> Stereogram:
    """A random-dot stereo pair: rectangles floating at given disparities over a flat background.

    Stands in for Ballard & Brown Fig. 3.23 (§3.4.2); nested squares give the Fig. 3.26 scene.

    Parameters
    ----------
    shape : (int, int)
        Image size ``(H, W)``.
    regions : sequence of ((r0, r1, c0, c1), d)
        Rectangles ``rows r0:r1, cols c0:c1`` of the *left* image with integer disparity ``d``
        (positive = nearer than the background, which has disparity 0). Later regions lie on
        top of earlier ones, so ``[(outer, 2), (inner, 4)]`` makes a wedding cake.
    density : float
        Probability that a pixel is a dot, in (0, 1).
    seed : int
        Seed of ``np.random.default_rng``.

    Returns
    -------
    Stereogram
        ``(left, right, disparity, occluded)``; see :class:`Stereogram`. A left pixel ``(y, x)``
        with disparity ``d`` that is not occluded appears at ``right[y, x - d]``.

    Notes
    -----
    Steps (the book's recipe, made general): draw the left image; give every left pixel its
    disparity; each right pixel ``x_r`` shows the *nearest* left pixel that projects there
    (``x - d(x) = x_r``, largest d wins; the losers are occluded); right pixels that no left
    pixel reaches (the strip uncovered by shifting a patch) get fresh random dots. For one
    rectangle this is exactly "shift the patch sideways and refill the uncovered strip".

    Examples
    --------
    >>> s = random_dot_stereogram(shape=(16, 16), regions=[((4, 12, 4, 12), 2)], seed=1)
    >>> bool(np.array_equal(s.left[5, 6:12], s.right[5, 4:10]))
    True
    >>> int(s.occluded.sum())  # the two background columns hidden behind the square's edge
    16
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=2))
    density = v.in_range(density, "density", 0, 1, lo_open=True, hi_open=True)
    seed = v.integer(seed, "seed", min=0)
    regs = _regions(regions, (h, w))
    rng = np.random.default_rng(seed)
    left = rng.random((h, w)) < density
    disparity = np.zeros((h, w), dtype=int)
    for (r0, r1, c0, c1), d in regs:
        disparity[r0:r1, c0:c1] = d
    right = rng.random((h, w)) < density      # fresh dots, kept where nothing projects
    filled = np.zeros((h, w), dtype=bool)
    occluded = np.zeros((h, w), dtype=bool)
    rows, cols = np.mgrid[0:h, 0:w]
    for d in sorted(set(disparity.ravel().tolist()), reverse=True):  # nearest surface first
        at = disparity == d
        r, c = rows[at], cols[at]
        cr = c - d
        inside = (cr >= 0) & (cr < w)
        visible = inside.copy()
        visible[inside] = ~filled[r[inside], cr[inside]]
        right[r[visible], cr[visible]] = left[r[visible], c[visible]]
        filled[r[visible], cr[visible]] = True
        occluded[r[~visible], c[~visible]] = True
    return Stereogram(left, right, disparity, occluded)

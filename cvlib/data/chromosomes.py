"""A chromosome-spread-like image: dark rods on a light ground (Ballard & Brown Fig. 3.37)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ._registry import synthetic


@synthetic
def chromosome_spread(size: int = 256, n_rods: int = 22, blur: float = 1.0,
                      noise: float = 0.02, seed: int = 0) -> dict:
    """Dark, randomly oriented rods with a waist (centromere) on a light background.

    Stands in for the chromosome image of Ballard & Brown Fig. 3.37 (§3.7.3), whose edges are
    sparse: most of the picture is flat background, which is where a pyramid saves work.

    Parameters
    ----------
    size : int
        Side of the square image (a power of two suits the pyramids).
    n_rods : int
        Number of rods (lengths 18-40 px, half-widths 3-4.5 px; they may overlap).
    blur : float
        Gaussian blur of the rendered image (pixels), like an optical point spread.
    noise : float
        Standard deviation of added Gaussian noise.
    seed : int

    Returns
    -------
    dict
        ``image`` (size, size) float in about [0, 1]; ``mask`` the rods (bool).

    Examples
    --------
    >>> s = chromosome_spread(64, n_rods=4)
    >>> s["image"].shape, bool(s["image"][s["mask"]].mean() < s["image"][~s["mask"]].mean())
    ((64, 64), True)
    """
    size = v.integer(size, "size", min=16)
    n_rods = v.integer(n_rods, "n_rods", min=0)
    blur = v.positive(blur, "blur", strict=False)
    noise = v.positive(noise, "noise", strict=False)
    rng = np.random.default_rng(v.integer(seed, "seed", min=0))
    rows, cols = np.mgrid[0:size, 0:size].astype(float)
    mask = np.zeros((size, size), bool)
    margin = 0.1 * size
    for _ in range(n_rods):
        c = rng.uniform(margin, size - margin, 2)
        length = rng.uniform(18, 40) * size / 256
        width = rng.uniform(3.0, 4.5) * size / 256
        angle = rng.uniform(0, np.pi)
        d = np.array([np.sin(angle), np.cos(angle)])
        # distance to the rod's axis segment, and position t along it in [-1, 1]
        rel_r, rel_c = rows - c[0], cols - c[1]
        t = np.clip((rel_r * d[0] + rel_c * d[1]) / (length / 2), -1, 1)
        dist = np.hypot(rel_r - t * d[0] * length / 2, rel_c - t * d[1] * length / 2)
        waist = 1.0 - 0.35 * np.exp(-((t - rng.uniform(-0.4, 0.4)) / 0.15) ** 2)
        mask |= dist < width * waist
    img = np.where(mask, 0.25, 0.85)
    if blur:
        img = ndi.gaussian_filter(img, blur)
    if noise:
        img = img + rng.normal(0.0, noise, img.shape)
    return {"image": img, "mask": mask}

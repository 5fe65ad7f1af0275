"""Synthetic grey-level scenes for thresholding (§5.3, Fig. 5.2): bimodal and unevenly lit."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ._registry import synthetic


def _disks(shape, n, radius, rng):
    rr, cc = np.mgrid[0:shape[0], 0:shape[1]]
    mask = np.zeros(shape, bool)
    centres = rng.uniform(radius, np.array(shape) - radius, (n, 2))
    for r0, c0 in centres:
        mask |= (rr - r0) ** 2 + (cc - c0) ** 2 <= radius ** 2
    return mask


@synthetic
def bimodal_scene(shape=(256, 256), seed: int = 0):
    """Dark background N(80, 12^2) with bright blobs N(160, 20^2) covering ~60% (Fig. 5.2).

    The two-normal histogram of the Chow-Kaneko model, laid out as an image.

    Returns
    -------
    dict
        ``image`` (M, N) float64 grey levels clipped to [0, 255]; ``mask`` the true object.

    Examples
    --------
    >>> s = bimodal_scene()
    >>> round(float(s["mask"].mean()), 2)
    0.6
    """
    from skimage.data import binary_blobs
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=16))
    rng = np.random.default_rng(seed)
    mask = binary_blobs(max(h, w), blob_size_fraction=0.08, volume_fraction=0.6,
                        rng=int(rng.integers(2 ** 31)))[:h, :w]
    image = np.where(mask, rng.normal(160, 20, (h, w)), rng.normal(80, 12, (h, w)))
    return {"image": np.clip(image, 0, 255), "mask": mask}


@synthetic
def ramp_disks(shape=(256, 256), n: int = 12, radius: float = 12, seed: int = 0):
    """Bright disks on a background that brightens to the right (§5.3, Fig. 5.2's failure case).

    f = 0.2 + 0.5 col / W + 0.3 M + N(0, 0.02^2), M the union of `n` disks of `radius`: no
    single threshold separates disks from background, a spatially varying one does.

    Returns
    -------
    dict
        ``image`` (M, N) float64; ``mask`` the disks.

    Examples
    --------
    >>> s = ramp_disks()
    >>> s["image"].shape, bool(s["mask"].any())
    ((256, 256), True)
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n_: v.integer(x, n_, min=16))
    n = v.integer(n, "n", min=0)
    radius = v.positive(radius, "radius")
    rng = np.random.default_rng(seed)
    mask = _disks((h, w), n, radius, rng)
    cols = np.arange(w)[None, :]
    image = 0.2 + 0.5 * cols / w + 0.3 * mask + rng.normal(0, 0.02, (h, w))
    return {"image": image, "mask": mask}

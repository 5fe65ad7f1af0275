"""Rendered Lambertian surfaces with known normals (Ballard & Brown §3.5, Figs. 3.31-3.32)."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .. import _validate as v
from ..imaging.reflectance import normal_from_pq, render, source_direction
from ._registry import synthetic

#: The three sources of the photometric-stereo scene (directions toward them, Conventions frame).
PHOTOMETRIC_SOURCES = np.array([[0.0, 0.0, -1.0], [-0.4, 0.0, -1.0], [0.0, -0.4, -1.0]])


class ShadedSurface(NamedTuple):
    """A rendered surface and its ground truth (arrays ``(H, W)`` unless stated)."""
    image: np.ndarray       #: rendered intensity (0 outside the mask)
    normals: np.ndarray     #: (H, W, 3) unit normals toward the viewer ((0, 0, 0) outside the mask)
    mask: np.ndarray        #: bool, where the surface is
    p: np.ndarray           #: surface gradient dh/dx (0 outside the mask)
    q: np.ndarray           #: surface gradient dh/dy (0 outside the mask)
    radius_map: np.ndarray  #: distance of each pixel centre from the sphere's centre (pixels)


def _source(source):
    src = v.as_float_array(source, "source", ndim=1)
    if src.shape == (2,):
        return source_direction(*src)
    if src.shape != (3,) or not np.linalg.norm(src) > 0:
        raise ValueError(f"`source` must be a gradient (ps, qs) or a non-zero 3-vector, got "
                         f"shape {src.shape}")
    return src / np.linalg.norm(src)


def _sphere_geometry(shape, radius, center):
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=3))
    radius = v.positive(radius, "radius")
    if center is None:
        center = ((h - 1) / 2.0, (w - 1) / 2.0)
    r0, c0 = v.pair(center, "center")
    rows, cols = np.mgrid[0:h, 0:w].astype(float)
    x, y = cols - c0, rows - r0
    rad = np.hypot(x, y)
    mask = rad < radius
    height = np.sqrt(np.maximum(radius ** 2 - rad ** 2, 0.0))
    safe = np.where(mask, height, 1.0)
    p = np.where(mask, -x / safe, 0.0)
    q = np.where(mask, -y / safe, 0.0)
    normals = np.where(mask[..., None], np.stack([x, y, -height], -1) / radius, 0.0)
    return mask, p, q, normals, rad


@synthetic
def lambert_sphere(shape=(128, 128), radius: float = 50, source=(0.0, 0.0, -1.0), albedo=1.0,
                   center=None, noise: float = 0.0, seed: int = 0) -> ShadedSurface:
    """An orthographic Lambertian sphere lit by one distant source.

    Stands in for the rendered surfaces of Ballard & Brown §3.5 (Figs. 3.31, 3.32).

    Parameters
    ----------
    shape : (int, int)
    radius : float
        In pixels.
    source : (ps, qs) or (3,) array_like
        Source gradient, or the direction toward the source.
    albedo : float or (H, W) array_like
    center : (row, col), optional
        Default: the image centre.
    noise : float
        Standard deviation of added Gaussian noise (on the whole image).
    seed : int

    Returns
    -------
    ShadedSurface
        The height is ``h = sqrt(R^2 - x^2 - y^2)`` toward the viewer, so ``p = -x / h``,
        ``q = -y / h`` and ``n = (x, y, -h) / R`` (x = col - centre, y = row - centre).

    Examples
    --------
    >>> s = lambert_sphere((21, 21), radius=8)
    >>> float(s.image[10, 10]), s.normals[10, 10].tolist()
    (1.0, [0.0, 0.0, -1.0])
    """
    mask, p, q, normals, rad = _sphere_geometry(shape, radius, center)
    src = _source(source)
    noise = v.positive(noise, "noise", strict=False)
    seed = v.integer(seed, "seed", min=0)
    img = render(normals, src, albedo, mask=mask)
    if noise:
        img = img + np.random.default_rng(seed).normal(0.0, noise, img.shape)
    return ShadedSurface(img, normals, mask, p, q, rad)


@synthetic
def photometric_sphere(shape=(128, 128), radius: float = 50, sources=PHOTOMETRIC_SOURCES,
                       checker: int = 16, albedos=(0.5, 0.9), noise: float = 0.0,
                       seed: int = 0) -> dict:
    """A checker-albedo Lambertian sphere under several sources: input to photometric stereo.

    Stands in for the scene of Ballard & Brown Fig. 3.31 (§3.5.3).

    Parameters
    ----------
    sources : (K, 3) array_like
        Directions toward the sources (default: straight on, and tilted toward -x and -y).
    checker : int
        Side of the albedo checkerboard's squares (pixels).
    albedos : (float, float)
        The two albedos of the checkerboard.
    noise : float
        Standard deviation of Gaussian noise added to every image.

    Returns
    -------
    dict
        ``images`` (K, H, W), ``sources`` (K, 3) unit rows, ``normals`` (H, W, 3),
        ``albedo`` (H, W), ``mask`` (H, W) bool.

    Examples
    --------
    >>> scene = photometric_sphere((32, 32), radius=12)
    >>> scene["images"].shape, sorted(set(np.unique(scene["albedo"]).tolist()))
    ((3, 32, 32), [0.5, 0.9])
    """
    src = v.as_float_array(sources, "sources", ndim=2)
    if src.shape[1] != 3:
        raise ValueError(f"`sources` must have shape (K, 3), got shape {src.shape}")
    checker = v.integer(checker, "checker", min=1)
    a0, a1 = v.pair(albedos, "albedos")
    noise = v.positive(noise, "noise", strict=False)
    rng = np.random.default_rng(v.integer(seed, "seed", min=0))
    mask, p, q, normals, _ = _sphere_geometry(shape, radius, None)
    rows, cols = np.indices(mask.shape)
    albedo = np.where(((rows // checker) + (cols // checker)) % 2 == 0, a0, a1)
    unit = src / np.linalg.norm(src, axis=1, keepdims=True)
    images = np.stack([render(normals, s, albedo, mask=mask) for s in unit])
    if noise:
        images = images + rng.normal(0.0, noise, images.shape)
    return {"images": images, "sources": unit, "normals": normals, "albedo": albedo,
            "mask": mask}


@synthetic
def lambert_bumps(shape=(96, 96), source=(0.0, 0.0, -1.0), heights=(18.0, -10.0, 12.0),
                  albedo=1.0) -> ShadedSurface:
    """A smooth landscape of three Gaussian hills and hollows, rendered Lambertian.

    Stands in for a general rendered surface (Ballard & Brown §3.5.3, Fig. 3.31): unlike the
    sphere it has concave parts and no occluding contour.

    Parameters
    ----------
    heights : sequence of 3 floats
        Peak heights (pixels; negative = a hollow) of the Gaussians centred at fixed places
        (fractions (0.35, 0.3), (0.6, 0.7), (0.75, 0.3) of the image, sigmas 0.12, 0.15, 0.1 of
        its size).

    Returns
    -------
    ShadedSurface
        With ``mask`` all True and ``radius_map`` all 0.

    Examples
    --------
    >>> s = lambert_bumps((32, 32))
    >>> bool(np.allclose(np.linalg.norm(s.normals, axis=-1), 1.0))
    True
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=3))
    hs = [v.number(a, f"heights[{k}]") for k, a in enumerate(heights)]
    if len(hs) != 3:
        raise ValueError(f"`heights` must hold 3 values, got {len(hs)}")
    src = _source(source)
    rows, cols = np.mgrid[0:h, 0:w].astype(float)
    size = float(min(h, w))
    p = np.zeros((h, w))
    q = np.zeros((h, w))
    for a, (fr, fc, fs) in zip(hs, [(0.35, 0.3, 0.12), (0.6, 0.7, 0.15), (0.75, 0.3, 0.1)]):
        x, y, s = cols - fc * w, rows - fr * h, fs * size
        g = a * np.exp(-(x * x + y * y) / (2 * s * s))
        p += -x / (s * s) * g
        q += -y / (s * s) * g
    normals = normal_from_pq(p, q)
    img = render(normals, src, albedo)
    return ShadedSurface(img, normals, np.ones((h, w), bool), p, q, np.zeros((h, w)))

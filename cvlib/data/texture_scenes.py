"""Rendered tilings, the reptile skin, aerial textures and the Brodatz-like composite (Ch. 6).

S7 rasterises an Archimedean tiling, S8 the reptile texture, and S9 assembles eight textures
into the composite of Fig. 6.20 (with disjoint training crops). The aerial classes of Fig. 6.15
(orchard, field, residential, water) are synthesised from simple seeded models.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi
from skimage.draw import polygon as fill_polygon

from .. import _validate as v
from ..grammars import herringbone, reptile
from ..texture.tessellations import archimedean
from ..texture.laws import equalize
from ._registry import synthetic
from .textures import ellipse_field, paper_texture, lattice_blobs, noise_texture, oriented_stripes
from .textures import weave

__all__ = ["tessellation_image", "reptile_image", "aerial_texture", "brodatz_composite",
           "COMPOSITE_SOURCES"]


def _raster(polys, shape, scale, values, corner, shading=None, outline=0.0):
    """Paint polygons (x, y plane units; y up) into an image, `scale` pixels per unit;
    `corner` is the plane point at the image's bottom-left."""
    H, W = shape
    img = np.full((H, W), float(outline))
    lo = np.asarray(corner, float)
    for p, val in zip(polys, values):
        rr, cc = fill_polygon(H - 1 - (p[:, 1] - lo[1]) * scale, (p[:, 0] - lo[0]) * scale,
                              (H, W))
        if shading is not None and len(rr):
            c = p.mean(axis=0)
            cr, ccol = H - 1 - (c[1] - lo[1]) * scale, (c[0] - lo[0]) * scale
            R = scale * np.max(np.linalg.norm(p - c, axis=1))
            d = np.hypot(rr - cr, cc - ccol) / max(R, 1e-9)
            img[rr, cc] = val * (1 - shading * d ** 2)
        else:
            img[rr, cc] = val
    return img


@synthetic
def tessellation_image(config=(4, 8, 8), shape=(128, 128), scale: float = 12.0,
                       values=None, gap: float = 0.08):
    """S7: a rasterised Archimedean tiling (Fig. 6.1a "cane": dark octagonal holes in strips).

    Parameters
    ----------
    config : tuple
        Vertex configuration (see :mod:`cvlib.texture.tessellations`).
    shape : (H, W)
    scale : float
        Pixels per edge length.
    values : dict, optional
        Grey level by side count (default: octagons and dodecagons dark "holes", squares and
        hexagons light, triangles mid grey).
    gap : float
        Each polygon is shrunk by this fraction of its size, leaving dark outlines.

    Examples
    --------
    >>> img = tessellation_image((4, 4, 4, 4), shape=(24, 24), scale=6, gap=0.0)
    >>> img.shape, float(np.median(img))
    ((24, 24), 0.85)
    """
    H, W = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=4))
    scale = v.positive(scale, "scale")
    gap = v.in_range(gap, "gap", 0, 0.5)
    values = {3: 0.55, 4: 0.85, 6: 0.75, 8: 0.12, 12: 0.12} if values is None else values
    n = int(2 * max(H, W) / scale) + 4
    polys = archimedean(config, n, n)
    centre = np.mean([p.mean(axis=0) for p in polys], axis=0)
    half = np.array([W, H]) / scale / 2
    polys = [p for p in polys if np.all(np.abs(p.mean(axis=0) - centre) < half + 3)]
    shrunk = [c + (1 - gap) * (p - c) for p in polys for c in [p.mean(axis=0)]]
    return _raster(shrunk, (H, W), scale, [values.get(len(p), 0.5) for p in shrunk],
                   corner=centre - half, outline=0.05)


@synthetic
def reptile_image(shape=(112, 256), rows: int = 8, cols: int = 16, splits=(8,), p_split=None,
                  seed=0, shading: float = 0.55):
    """S8: the reptile skin of Fig. 6.9a: shaded scales, dark gaps, one new row per split.

    The texture fills the image (scales on the border are cut).

    Examples
    --------
    >>> reptile_image(shape=(64, 128)).shape
    (64, 128)
    """
    H, W = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=8))
    r = reptile(rows, cols, splits=splits, p_split=p_split, seed=seed)
    polys = [p for p, inner in zip(r["scales"], r["interior"]) if inner]
    allv = np.concatenate(polys)
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    scale = max(W / (hi - lo)[0], H / (hi - lo)[1])
    corner = (lo + hi) / 2 - np.array([W, H]) / scale / 2
    return _raster(r["scales"], (H, W), scale, [0.9] * len(r["scales"]), corner,
                   shading=shading, outline=0.08)


def _herringbone_source(shape, seed):
    H, W = shape
    _, _, final = herringbone(level1_shape=(H // 12 + 1, W // 16 + 1))
    big = np.kron(final, np.ones((4, 4)))[:H, :W].astype(float)
    big = ndi.gaussian_filter(big, 0.8)
    return big + np.random.default_rng(seed).normal(0, 0.08, big.shape)


def _beans(shape, seed):
    img, _ = ellipse_field(shape, n=int(shape[0] * shape[1] / 650), a_range=(9, 12),
                           b_range=(6, 8), fg=0.25, bg=0.8, crease=True, noise=0.03, seed=seed)
    return img


#: The eight sources of the Fig. 6.20 composite: name -> how it is made.
COMPOSITE_SOURCES = {
    "brick": "skimage.data.brick()",
    "grass": "skimage.data.grass()",
    "gravel": "skimage.data.gravel()",
    "paper": "S5 paper_texture(sigma=1.5)",
    "beans": "S3 ellipse_field(crease=True)",
    "weave": "S6 weave(period=8)",
    "herringbone": "A6.9 herringbone, upscaled x4, blurred, noise 0.08",
    "reptile": "S8 reptile_image",
}


def _source(name, size, seed):
    from . import load
    if name in ("brick", "grass", "gravel"):
        return np.asarray(load(name), float)[:size, :size] / 255.0
    if name == "paper":
        return paper_texture((size, size), sigma=1.5, seed=seed)
    if name == "beans":
        return _beans((size, size), seed)
    if name == "weave":
        return weave((size, size), period=8, jitter=0.15, seed=seed) + \
            np.random.default_rng(seed).normal(0, 0.05, (size, size))
    if name == "herringbone":
        return _herringbone_source((size, size), seed)
    if name == "reptile":
        r = reptile_image((size, size), rows=12, cols=12, splits=(6,), seed=seed)
        return r + np.random.default_rng(seed).normal(0, 0.03, r.shape)
    raise ValueError(f"unknown composite source {name!r}; choose from "
                     f"{', '.join(COMPOSITE_SOURCES)}")


@synthetic
def brodatz_composite(sources=None, tile: int = 128, layout=(2, 4), seed=0,
                      n_train: int = 3):
    """S9: a Brodatz-like composite of eight textures for Fig. 6.20, with training crops.

    Each source is a 256 x 256 image (or the top-left 256 x 256 of a bundled photograph). The
    composite's tile is cut from the source's left half; the training crops come from its
    right half, so training and test pixels never overlap. Every tile and crop is histogram
    equalised (the book's preprocessing), separately.

    Returns
    -------
    dict
        ``image`` (tile*rows, tile*cols), ``labels`` (same shape, 1 .. 8), ``names`` (the
        source of each label), ``train`` (list of (crop, label) pairs, crops tile x tile).

    Examples
    --------
    >>> out = brodatz_composite(["brick", "paper"], tile=32, layout=(1, 2), n_train=1)
    >>> out["image"].shape, sorted(set(out["labels"].ravel().tolist())), len(out["train"])
    ((32, 64), [1, 2], 2)
    """
    names = list(COMPOSITE_SOURCES) if sources is None else list(sources)
    tile = v.integer(tile, "tile", min=8, max=128)
    rows, cols = v.pair(layout, "layout", kind=lambda x, n: v.integer(x, n, min=1))
    if rows * cols != len(names):
        raise ValueError(f"`layout` {rows} x {cols} needs {rows * cols} sources, got "
                         f"{len(names)}")
    n_train = v.integer(n_train, "n_train", min=1)
    rng = np.random.default_rng(seed)
    image = np.zeros((rows * tile, cols * tile))
    labels = np.zeros(image.shape, dtype=np.int64)
    train = []
    for k, name in enumerate(names):
        src = _source(name, 256, seed + k)
        r0, c0 = rng.integers(0, 256 - tile + 1), rng.integers(0, 128 - tile + 1)
        i, j = divmod(k, cols)
        image[i * tile:(i + 1) * tile, j * tile:(j + 1) * tile] = \
            equalize(src[r0:r0 + tile, c0:c0 + tile])
        labels[i * tile:(i + 1) * tile, j * tile:(j + 1) * tile] = k + 1
        for _ in range(n_train):
            r1, c1 = rng.integers(0, 256 - tile + 1), rng.integers(128, 256 - tile + 1)
            train.append((equalize(src[r1:r1 + tile, c1:c1 + tile]), k + 1))
    return {"image": image, "labels": labels, "names": names, "train": train}


@synthetic
def aerial_texture(kind: str = "orchard", shape=(128, 128), seed=0):
    """Synthetic aerial textures for Fig. 6.15: 'orchard', 'field', 'residential', 'water'.

    orchard: a jittered square lattice of dark tree crowns; field: faint furrows (stripes at
    20 degrees) over smooth noise; residential: bright roofs in blocks between dark streets, a
    tenth missing; water: dark, smooth, low-contrast ripples.

    Examples
    --------
    >>> sorted(float(np.round(aerial_texture(k, (32, 32)).mean(), 2)) > 0 for k in
    ...        ("orchard", "field", "residential", "water"))
    [True, True, True, True]
    """
    v.choice(kind, "kind", ("orchard", "field", "residential", "water"))
    H, W = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=16))
    rng = np.random.default_rng(seed)
    if kind == "orchard":
        img = lattice_blobs((H, W), t1=(0, 12), t2=(12, 0), radius=4, jitter=1.0, fg=0.25,
                            bg=0.55, seed=seed)
        img = ndi.gaussian_filter(img, 0.7) + rng.normal(0, 0.03, (H, W))
    elif kind == "field":
        img = 0.45 + 0.15 * (oriented_stripes((H, W), 6.0, np.radians(20)) - 0.5) + \
            0.15 * (noise_texture((H, W), 6.0, seed) - 0.5)
    elif kind == "residential":
        img = np.full((H, W), 0.35)
        for r in range(0, H, 16):
            for c in range(0, W, 20):
                if rng.random() > 0.1:
                    img[r + 3:r + 13, c + 3:c + 17] = 0.8
        img = img + rng.normal(0, 0.03, (H, W))
    else:
        img = 0.2 + 0.05 * noise_texture((H, W), 8.0, seed)
    return np.clip(img, 0, 1)

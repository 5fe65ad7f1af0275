"""A synthetic chest radiograph and a tumour window: stand-ins for Figs. 4.1, 4.7, 4.16, 4.17.

The book's chest films are lost. The radiograph here is built from the anatomy the text relies
on: two dark lung fields, ribs as conic-like bright arcs (§4.1: "rib boundaries appear
approximately like conic sections"), clavicles, spine, mediastinum and heart, optional small
round nodules (the tumours of §4.3.2), then blur and noise. Its ground truth (lung masks, rib
centrelines, nodules and the five lung key points of Chien and Fu, §4.5.3) is returned with it.
Coordinates are (row, col).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import ellipse_mask
from ._registry import synthetic
from .shapes import polygon_mask

__all__ = ["chest_radiograph", "tumour"]


def _segment_mask(shape, p0, p1, half_width):
    """Pixels within `half_width` of the segment p0-p1 (row, col)."""
    rr, cc = np.mgrid[:shape[0], :shape[1]].astype(float)
    d = np.subtract(p1, p0, dtype=float)
    t = np.clip(((rr - p0[0]) * d[0] + (cc - p0[1]) * d[1]) / (d @ d), 0, 1)
    return np.hypot(rr - (p0[0] + t * d[0]), cc - (p0[1] + t * d[1])) <= half_width


@synthetic
def chest_radiograph(shape=(256, 256), seed=0, nodules=(), ribs=9, jitter=3.0, sigma=2.0,
                     noise=0.03):
    """A synthetic postero-anterior chest radiograph with its anatomy as ground truth.

    Stands in for the lost chest films of Figs. 4.1 and 4.7 (and Fig. 4.17's lung model).

    Parameters
    ----------
    shape : (int, int)
        Output shape; the anatomy is laid out for 256 x 256 and scaled to `shape`.
    seed : int
        Seeds both the noise and the small anatomical variation (`jitter`).
    nodules : sequence of (row, col, radius, contrast)
        Small bright disks (tumours) to add, in 256 x 256 coordinates.
    ribs : int
        Ribs per side (at most 9).
    jitter : float
        Standard deviation (px) of the random shifts of lungs and clavicles between seeds.
    sigma, noise : float
        Gaussian blur and additive noise standard deviation.

    Returns
    -------
    dict
        ``image`` (M, N) float64 in [0, 1]; ``lungs`` (2, M, N) bool (the patient's right lung,
        on the left of the image, first); ``ribs``: list of (K, 2) rib centrelines;
        ``nodules`` (P, 4); ``keypoints`` (2, 5, 2): per lung the five corners of its outline,
        in order around it: the apex, the lateral clavicle-lung junction, the lateral and the
        medial lower corners, the medial clavicle-lung junction (row, col).

    Examples
    --------
    >>> out = chest_radiograph()
    >>> out["image"].shape, out["keypoints"].shape, len(out["ribs"])
    ((256, 256), (2, 5, 2), 18)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=32))
    ribs = v.integer(ribs, "ribs", min=0, max=9)
    jitter = v.positive(jitter, "jitter", strict=False)
    sigma = v.positive(sigma, "sigma", strict=False)
    noise = v.positive(noise, "noise", strict=False)
    nod = np.asarray(nodules, dtype=float).reshape(-1, 4)
    rng = np.random.default_rng(seed)
    S = (256, 256)
    rr, cc = np.mgrid[:256, :256].astype(float)
    body = ellipse_mask(S, (128, 128), (115, 120))
    img = np.full(S, 0.05)
    img[body] = 0.55
    img[ellipse_mask(S, (150, 128), (16, 65))] = 0.7                  # mediastinum
    img[(rr - 172) ** 2 + (cc - 146) ** 2 <= 30 ** 2] = 0.7            # heart
    img[(cc >= 120) & (cc <= 136) & body] = 0.8                        # spine
    # the lung fields: polygons through Chien and Fu's five key points (patient's right lung,
    # on the image's left, first), sides bowed outward, each point jittered per seed
    base = np.array([(48, 80), (62, 50), (196, 40), (190, 112), (72, 110)], dtype=float)
    lungs, keys = [], []
    for side in (-1, 1):
        k = base.copy()
        if side > 0:
            k[:, 1] = 256 - k[:, 1]
        k += jitter * rng.standard_normal(k.shape)
        apex, lat_j, lat_c, med_c, med_j = k
        # side midpoints: the lateral wall bows outward, the diaphragm up, the medial wall in
        mid = lambda p, q, dr, dc: (p + q) / 2 + np.array([dr, dc])
        outline = [apex, lat_j, mid(lat_j, lat_c, 0.0, 6.0 * side), lat_c,
                   mid(lat_c, med_c, -8.0, 0.0), med_c, mid(med_c, med_j, 0.0, 4.0 * side), med_j]
        lung = polygon_mask(S, np.array(outline))
        img[lung] = 0.22
        lungs.append(lung)
        keys.append(k)
        # the clavicle: the line through the two junctions, from near the spine outward
        d = (lat_j - med_j) / np.hypot(*(lat_j - med_j))
        t0 = (128 + side * 12 - med_j[1]) / d[1]
        img[_segment_mask(S, med_j + t0 * d, lat_j + 30 * d, 3.0)] += 0.25
    # ribs: conic-like arcs, row = 55 + 20 k + 0.006 (col - 128)^2, from the spine outward
    centrelines = []
    for side in (-1, 1):
        lateral = 128 + side * 96
        for k in range(ribs):
            cols = np.arange(136, lateral + 1) if side > 0 else np.arange(lateral, 121)[::-1]
            rows = 55 + 20 * k + 0.006 * (cols - 128) ** 2
            keep = body[np.clip(np.round(rows).astype(int), 0, 255), cols]
            line = np.column_stack([rows[keep], cols[keep]])
            if len(line) < 2:
                continue
            centrelines.append(line)
            band = np.zeros(S, dtype=bool)
            band[np.clip(np.round(rows[keep]).astype(int), 0, 255), cols[keep]] = True
            band = ndi.binary_dilation(band, iterations=2) & body
            img[band] += 0.2
    for r0, c0, R, contrast in nod:
        img[(rr - r0) ** 2 + (cc - c0) ** 2 <= R ** 2] += contrast
    img = ndi.gaussian_filter(img, sigma) if sigma > 0 else img
    img = img + noise * rng.standard_normal(S)
    keys = np.array(keys, dtype=float)
    scale = np.array([M / 256.0, N / 256.0])
    if (M, N) != S:
        img = ndi.zoom(img, scale, order=1)[:M, :N]
        lungs = [ndi.zoom(l.astype(float), scale, order=0)[:M, :N] > 0.5 for l in lungs]
    return {"image": np.clip(img, 0, 1), "lungs": np.array(lungs),
            "ribs": [c * scale for c in centrelines], "nodules": nod * np.r_[scale, 1, 1][None, :]
            if len(nod) else nod, "keypoints": keys * scale}


@synthetic
def tumour(shape=(96, 96), center=(48.0, 48.0), radius=20.0, amplitude=3.0, lobes=3,
           contrast=0.2, sigma=1.5, noise=0.05, background="chest", seed=0):
    """A lobulated round tumour, r < radius + amplitude sin(lobes theta); stands in for Fig. 4.16.

    Parameters
    ----------
    shape : (int, int)
    center : (float, float)
        Centre (row, col).
    radius, amplitude : float
        The boundary ``r(theta) = radius + amplitude sin(lobes theta)``, with
        ``theta = arctan2(row - r0, col - c0)`` (clockwise on screen).
    lobes : int
    contrast : float
        Added inside the tumour.
    sigma, noise : float
        Blur and noise.
    background : {'chest', 'flat'}
        'chest': a window of the left lung of :func:`chest_radiograph` (rows 82-178, cols
        30-126 for the default shape; ribs cross it); 'flat': 0.3.
    seed : int

    Returns
    -------
    dict
        ``image``, ``mask`` (the tumour), ``center``, ``radius_of`` (theta -> r, as an array
        function's parameters: ``radius``, ``amplitude``, ``lobes``).

    Examples
    --------
    >>> out = tumour(background="flat")
    >>> out["image"].shape, bool(out["mask"][48, 48])
    ((96, 96), True)
    """
    M, N = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=8))
    r0, c0 = v.pair(center, "center")
    radius = v.positive(radius, "radius")
    amplitude = v.number(amplitude, "amplitude")
    lobes = v.integer(lobes, "lobes", min=0)
    v.choice(background, "background", ("chest", "flat"))
    rng = np.random.default_rng(seed)
    rr, cc = np.mgrid[:M, :N].astype(float)
    theta = np.arctan2(rr - r0, cc - c0)
    mask = np.hypot(rr - r0, cc - c0) < radius + amplitude * np.sin(lobes * theta)
    if background == "chest":
        chest = chest_radiograph(seed=seed, sigma=0.0, noise=0.0)["image"]
        window = chest[82:82 + M, 30:30 + N]
        base = np.full((M, N), 0.3)
        base[:window.shape[0], :window.shape[1]] = window
    else:
        base = np.full((M, N), 0.3)
    img = base + contrast * mask
    img = ndi.gaussian_filter(img, sigma) if sigma > 0 else img
    img = img + noise * rng.standard_normal((M, N))
    return {"image": img, "mask": mask, "center": np.array([r0, c0]), "radius": radius,
            "amplitude": amplitude, "lobes": lobes}

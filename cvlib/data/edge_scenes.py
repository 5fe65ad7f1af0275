"""Synthetic scenes for the local edge operators of Ballard & Brown §3.1 and §3.3: each one
stands in for a lost figure and carries its ground truth."""
from __future__ import annotations

import numpy as np
from skimage.draw import polygon

from .. import _validate as v
from ._registry import synthetic
from .step_edges import step_edge


@synthetic
def perceived_edge_block(size: int = 160):
    """A shaded block whose two front faces have the same grey: an edge seen but not there.

    Stands in for Fig. 3.1 (a perceived edge). The block is drawn as three faces: top 0.85,
    left and right 0.6 (the same, so the vertical edge between them has no contrast), on a
    0.15 background.

    Returns
    -------
    dict
        ``image`` (size, size); ``edge`` the perceived edge as ((r0, c0), (r1, c1));
        ``faces`` the face labels (0 background, 1 top, 2 left, 3 right).
    """
    size = v.integer(size, "size", min=40)
    s = size / 160.0
    pts = {  # (row, col) corners, in units of a 160-pixel image
        1: [(40, 80), (60, 125), (80, 80), (60, 35)],
        2: [(60, 35), (80, 80), (135, 80), (115, 35)],
        3: [(80, 80), (60, 125), (115, 125), (135, 80)],
    }
    grey = {1: 0.85, 2: 0.6, 3: 0.6}
    img = np.full((size, size), 0.15)
    faces = np.zeros((size, size), int)
    for k, corners in pts.items():
        rr, cc = polygon(*(np.array(corners, float) * s).T, shape=img.shape)
        img[rr, cc] = grey[k]
        faces[rr, cc] = k
    return {"image": img, "edge": ((80 * s, 80 * s), (135 * s, 80 * s)), "faces": faces}


@synthetic
def edge_profiles(n: int = 64, noise: float = 0.1, seed: int = 0):
    """Five kinds of edge profile (grey level against distance across the edge).

    Stands in for Fig. 3.9 (its letter order is a reconstruction; the text confirms only that
    the noisy profile is (d)).

    Returns
    -------
    dict
        ``x`` (n,) and the profiles ``step``, ``ramp``, ``line``, ``noisy step``, ``roof``.
    """
    n = v.integer(n, "n", min=8)
    x = np.arange(n) - n / 2 + 0.5
    rng = np.random.default_rng(seed)
    step = (x > 0).astype(float)
    return {"x": x, "step": step, "ramp": np.clip(x / (n / 8) + 0.5, 0, 1),
            "line": (np.abs(x) < n / 32 + 0.5).astype(float),
            "noisy step": step + noise * rng.normal(size=n),
            "roof": np.clip(1 - np.abs(x) / (n / 4), 0, 1)}


@synthetic
def noisy_step(shape=(64, 64), column: int = 32, h: float = 1.0, snr: float = 10.0,
               seed: int = 0):
    """A vertical step of height h at `column` with Gaussian noise of SNR = (h / sigma)^2.

    Stands in for Pratt's test image of Fig. 3.19 (edge operator performance).

    Returns
    -------
    dict
        ``image``; ``column`` (the first bright column); ``sigma``.
    """
    rows, cols = v.pair(shape, "shape", v.integer)
    column = v.integer(column, "column", min=1, max=cols - 1)
    h = v.positive(h, "h")
    snr = v.positive(snr, "snr")
    sigma = h / np.sqrt(snr)
    img = np.zeros((rows, cols))
    img[:, column:] = h
    img += sigma * np.random.default_rng(seed).normal(size=img.shape)
    return {"image": img, "column": column, "sigma": sigma}


@synthetic
def faint_edge(shape=(128, 128), angle_deg: float = 10.0, contrast: float = 0.1,
               noise: float = 0.1, seed: int = 0):
    """A faint straight step edge in noise, with its predicted line and true edge pixels.

    Stands in for Fig. 3.16 (model-directed edge detection). The edge passes through the
    image centre, `angle_deg` from vertical; it is area-sampled, then noise is added.

    Returns
    -------
    dict
        ``image``; ``line`` = (rho, theta) with rho = x cos(theta) + y sin(theta) (x = col,
        y = row, theta the gradient direction); ``ideal`` (bool) the pixel nearest the line on
        each row.
    """
    rows, cols = v.pair(shape, "shape", v.integer)
    theta = np.deg2rad(v.number(angle_deg, "angle_deg"))
    clean = step_edge((rows, cols), phi=theta, h=v.number(contrast, "contrast"))
    img = clean + v.positive(noise, "noise", strict=False) * \
        np.random.default_rng(seed).normal(size=(rows, cols))
    cy, cx = (rows - 1) / 2, (cols - 1) / 2
    rho = cx * np.cos(theta) + cy * np.sin(theta)
    y, x = np.mgrid[0:rows, 0:cols]
    dist = np.abs(x * np.cos(theta) + y * np.sin(theta) - rho)
    ideal = np.zeros((rows, cols), bool)
    ideal[np.arange(rows), np.argmin(dist, axis=1)] = True
    return {"image": img, "line": (float(rho), float(theta)), "ideal": ideal}


@synthetic
def relaxation_blocks(shape=(64, 64), values=(0.4, 0.295, 0.505, 0.8), noise: float = 0.005,
                      seed: int = 0):
    """Three rectangles on a background (grey levels `values`: background first), plus noise.

    Stands in for the first input of Fig. 3.22 (edge relaxation). With the defaults the two
    weak rectangles differ from the background by 0.105, about a quarter of the strongest
    step (0.4), so after normalisation their cracks sit right at the display threshold 0.25
    and the noise breaks them into fragments.

    Returns
    -------
    dict
        ``image``; ``clean`` (noise-free); ``labels`` (0 background, 1-3 the rectangles).
    """
    rows, cols = v.pair(shape, "shape", v.integer)
    if rows < 16 or cols < 16:
        raise ValueError(f"`shape` must be at least (16, 16), got {(rows, cols)}")
    labels = np.zeros((rows, cols), int)
    r, c = rows / 64, cols / 64
    boxes = [(8, 8, 30, 28), (12, 36, 40, 56), (38, 14, 56, 44)]
    for k, (r0, c0, r1, c1) in enumerate(boxes, 1):
        labels[int(r0 * r):int(r1 * r), int(c0 * c):int(c1 * c)] = k
    vals = v.as_float_array(values, "values", shape=(4,))
    clean = vals[labels]
    img = clean + noise * np.random.default_rng(seed).normal(size=(rows, cols))
    return {"image": img, "clean": clean, "labels": labels}


@synthetic
def crack_example():
    """A 6 x 6 image of two regions (grey levels 2 and 7, with a little texture).

    Stands in for Fig. 3.12 (the crack edge representation).

    Returns
    -------
    (6, 6) ndarray
    """
    f = np.array([[2, 2, 2, 3, 7, 7],
                  [2, 2, 3, 7, 7, 7],
                  [2, 2, 7, 7, 8, 7],
                  [2, 3, 7, 7, 7, 7],
                  [2, 2, 2, 7, 7, 6],
                  [2, 2, 2, 2, 7, 7]], dtype=float)
    return f

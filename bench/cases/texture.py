"""Texture (Ballard & Brown §6.4): co-occurrence matrices and their features (§6.4.2) against
skimage.feature graycomatrix/graycoprops, Laws' texture energy (Eq. 6.7) against the same
transform computed with FFT convolutions, and Fourier ring features (Eq. 6.5) against a direct
numpy computation."""
import numpy as np

from bench.cases._images import gray, uint8
from bench.harness import Case, max_abs, rel_max_abs

LEVELS = 16
THETAS = (0.0, np.pi / 4, np.pi / 2, 3 * np.pi / 4)


def _quantized(n):
    return (uint8(gray("brick", n)) // (256 // LEVELS)).astype(np.int64)


def _sgld(q):
    from cvlib.texture import sgld_stack
    return sgld_stack(q, [1], THETAS, levels=LEVELS)[:, :, 0, :]


def _graycomatrix(q):
    from skimage.feature import graycomatrix
    # skimage's angle pi/4 pairs a pixel with its lower-right neighbour, the book's (ccw on
    # screen) with its upper-right one: with symmetric matrices the two diagonals swap.
    P = graycomatrix(q.astype(np.uint8), [1], [0.0, 3 * np.pi / 4, np.pi / 2, np.pi / 4],
                     levels=LEVELS, symmetric=True, normed=True)
    return P[:, :, 0, :]


def _features(q):
    from cvlib.texture import cooccurrence as co
    P = co.sgld_stack(q, [1], THETAS, levels=LEVELS)
    return np.array([co.sgld_energy(P), co.sgld_inertia(P), co.sgld_correlation(P),
                     co.sgld_homogeneity(P)])


def _graycoprops(q):
    from skimage.feature import graycomatrix, graycoprops
    P = graycomatrix(q.astype(np.uint8), [1], [0.0, 3 * np.pi / 4, np.pi / 2, np.pi / 4],
                     levels=LEVELS, symmetric=True, normed=True)
    return np.array([graycoprops(P, p) for p in ("ASM", "contrast", "correlation",
                                                 "homogeneity")])


LAWS = ("L5E5", "E5S5", "L5S5", "R5R5")
WINDOW = 15


def _texture(n):
    return gray("brick", n)


def _laws(f):
    from cvlib.texture import laws_energy
    return laws_energy(f, masks=LAWS, window=WINDOW, preprocess=None)


def _laws_fft(f):
    """The same transform with scipy.signal.fftconvolve (reflecting borders as ndimage does)."""
    from scipy.signal import fftconvolve

    from cvlib.texture import laws_mask
    box = np.full((WINDOW, WINDOW), 1.0 / WINDOW ** 2)
    out = []
    for name in LAWS:
        h = laws_mask(name).astype(float)
        response = fftconvolve(np.pad(f, 2, mode="symmetric"), h, mode="valid")
        out.append(fftconvolve(np.pad(np.abs(response), WINDOW // 2, mode="symmetric"), box,
                               mode="valid"))
    return np.stack(out, axis=-1)


def _radii(n):
    return np.arange(1, n // 2, max(n // 32, 1))


def _rings(f):
    from cvlib.texture import fourier_ring_features
    return fourier_ring_features(f, radii=_radii(f.shape[0]))


def _rings_numpy(f):
    n = f.shape[0]
    P = np.abs(np.fft.fftshift(np.fft.fft2(f - f.mean()))) ** 2
    k = np.arange(n) - n // 2
    r2 = k[:, None] ** 2 + k[None, :] ** 2
    edges = _radii(n) ** 2
    ring = np.searchsorted(edges, r2, side="right") - 1           # r1^2 <= r^2 < r2^2
    ok = (ring >= 0) & (ring < len(edges) - 1)
    return np.bincount(ring[ok], weights=P[ok], minlength=len(edges) - 1)


ch6 = dict(chapter="6")
CASES = [
    Case("texture.sgld_stack", "skimage.feature.graycomatrix", _quantized, _sgld,
         _graycomatrix, max_abs, "max abs diff of the matrices", tolerance=1e-12,
         requires=("cvlib.texture.cooccurrence",), note="16 levels, d = 1, four directions; brick",
         plan="It checked the image and formed q * levels once per offset (2.9x); now once "
              "for all the offsets, one add and one bincount of the pair codes per offset: "
              "1.7x, the same matrices.", **ch6),
    Case("cooccurrence features", "skimage.feature.graycoprops", _quantized, _features,
         _graycoprops, rel_max_abs, "max abs diff / max", tolerance=1e-9,
         requires=("cvlib.texture.cooccurrence",),
         note="energy (ASM), inertia (contrast), correlation, homogeneity, matrices included",
         plan="As for texture.sgld_stack (2.7x before, 1.7-1.8x now).", **ch6),
    Case("texture.laws_energy", "scipy.signal.fftconvolve (same transform)", _texture,
         _laws, _laws_fft, rel_max_abs, "max abs diff / max", tolerance=1e-9,
         requires=("cvlib.texture.laws",), note="four masks, 15 x 15 window", **ch6),
    Case("texture.fourier_ring_features", "numpy FFT + bincount (direct)", _texture,
         _rings, _rings_numpy, rel_max_abs, "max abs diff / max", tolerance=1e-9,
         requires=("cvlib.texture.spectral",),
         plan="It built the ring and the sector masks and summed P over each ring mask "
              "(2.3x); now one searchsorted of the radius and one weighted bincount: 1.3x.",
         **ch6),
]

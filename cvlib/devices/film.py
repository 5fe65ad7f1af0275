"""Photographic film (§2.3.1): density, exposure and reciprocity, the H&D curve, grain.

Density is D = log10(I / I_t) (transmittance 10^-D). Exposure is H = E t (energy per unit
area). The characteristic (H&D) curve plots D against log10 H: fog at the bottom, a toe, a
straight section whose slope is the gamma, and a shoulder where all grains are developed. The
logistic curve, Schwarzschild's reciprocity-failure law and the grain model are teaching models
(the book gives no formulas for them).

Ballard & Brown §2.2.1 (grain), §2.3.1, Fig. 2.17.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["film_density", "transmittance", "exposure", "hd_curve", "hd_inverse", "expose_film",
           "grain_film", "film_pixels"]


def film_density(I_incident, I_transmitted):
    """Photographic density D = log10(I / I_t): 1 passes 10 % of the light, 2 passes 1 %.

    Ballard & Brown §2.3.1 (the density equation).

    Examples
    --------
    >>> film_density(100.0, [10.0, 1.0]).tolist()
    [1.0, 2.0]
    """
    i = v.as_float_array(I_incident, "I_incident")
    t = v.as_float_array(I_transmitted, "I_transmitted")
    if np.any(i <= 0) or np.any(t <= 0):
        raise ValueError("`I_incident` and `I_transmitted` must be > 0")
    return np.log10(i / t)


def transmittance(D):
    """Fraction of light a film of density D passes, 10^-D.

    Ballard & Brown §2.3.1.

    Examples
    --------
    >>> transmittance([0.0, 1.0]).tolist()
    [1.0, 0.1]
    """
    return 10.0 ** -v.as_float_array(D, "D")


def exposure(E, t, schwarzschild_p: float = 1.0):
    """Exposure H = E t^p: energy per unit area (p = 1 is the reciprocity law).

    The book notes that reciprocity fails at low light: long exposures give less effect than
    E t predicts. Schwarzschild's law t^p with p < 1 (e.g. 0.85) is a teaching model of that.

    Ballard & Brown §2.3.1 (exposure and reciprocity failure).

    Examples
    --------
    >>> float(exposure(2.0, 0.5)), float(exposure(1.0, 1.0))
    (1.0, 1.0)
    """
    E = v.as_float_array(E, "E")
    t = v.as_float_array(t, "t")
    p = v.in_range(schwarzschild_p, "schwarzschild_p", 0, 1, lo_open=True)
    if np.any(E < 0) or np.any(t < 0):
        raise ValueError("`E` and `t` must be >= 0")
    return E * t ** p


def _hd_params(gamma, d_fog, d_max, log10_H0):
    gamma = v.positive(gamma, "gamma")
    d_fog = v.positive(d_fog, "d_fog", strict=False)
    d_max = v.number(d_max, "d_max")
    if d_max <= d_fog:
        raise ValueError(f"`d_max` must be > d_fog ({d_fog}), got {d_max}")
    return gamma, d_fog, d_max, v.number(log10_H0, "log10_H0")


def hd_curve(log10_H, gamma: float = 0.7, d_fog: float = 0.1, d_max: float = 3.0,
             log10_H0: float = 0.0):
    """A characteristic (H&D) curve: density against log10 exposure (teaching model).

    D = d_fog + (d_max - d_fog) / (1 + exp(-k (log10 H - log10 H0))) with
    k = 4 gamma / (d_max - d_fog), so the slope at the mid-point is gamma.

    Parameters
    ----------
    log10_H : array_like
    gamma : float
        Slope of the straight section: 0.5-1 for general-purpose film, 1.5-10 for
        high-contrast film, about 10 for line copy (the book's figures).
    d_fog, d_max : float
        Fog level and saturation density.
    log10_H0 : float
        Centre of the straight section.

    Notes
    -----
    The book says the curve plots "density versus exposure"; it is conventionally (and for
    gamma to be a slope) density versus the *logarithm* of exposure.

    Ballard & Brown §2.3.1, Fig. 2.17.

    Examples
    --------
    >>> round(float(hd_curve(0.0)), 12)
    1.55
    """
    gamma, d_fog, d_max, h0 = _hd_params(gamma, d_fog, d_max, log10_H0)
    x = v.as_float_array(log10_H, "log10_H")
    k = 4 * gamma / (d_max - d_fog)
    return d_fog + (d_max - d_fog) / (1 + np.exp(-k * (x - h0)))


def hd_inverse(D, gamma: float = 0.7, d_fog: float = 0.1, d_max: float = 3.0,
               log10_H0: float = 0.0):
    """log10 exposure that gives density D on :func:`hd_curve` (d_fog < D < d_max).

    Ballard & Brown §2.3.1, Fig. 2.17.

    Examples
    --------
    >>> round(float(hd_inverse(hd_curve(0.8))), 12)
    0.8
    """
    gamma, d_fog, d_max, h0 = _hd_params(gamma, d_fog, d_max, log10_H0)
    D = v.as_float_array(D, "D")
    if np.any((D <= d_fog) | (D >= d_max)):
        raise ValueError(f"`D` must lie strictly between d_fog={d_fog} and d_max={d_max}")
    k = 4 * gamma / (d_max - d_fog)
    return h0 - np.log((d_max - d_fog) / (D - d_fog) - 1) / k


def expose_film(irradiance, t: float, schwarzschild_p: float = 1.0, **hd) -> np.ndarray:
    """The density image of a negative exposed to an irradiance image for time t.

    D = hd_curve(log10(E t^p)); zero irradiance gives the fog density.

    Ballard & Brown §2.3.1, Fig. 2.17.

    Examples
    --------
    >>> np.round(expose_film([[0.0, 1.0]], 1.0), 3).tolist()
    [[0.1, 1.55]]
    """
    E = v.as_image(irradiance, "irradiance")
    H = exposure(E, v.positive(t, "t"), schwarzschild_p)
    with np.errstate(divide="ignore"):
        logh = np.where(H > 0, np.log10(np.where(H > 0, H, 1.0)), -np.inf)
    out = hd_curve(np.where(np.isfinite(logh), logh, 0.0), **hd)
    return np.where(np.isfinite(logh), out, hd.get("d_fog", 0.1))


def grain_film(exposure_img, grains_per_side: int = 8, H1: float = 1.0,
               coverage: float = 0.99, seed: int = 0):
    """Film as binary detectors: each grain is developed or not (teaching model).

    Every pixel holds grains_per_side^2 grains; a grain is developable if at least one photon
    hit it, probability 1 - exp(-H/H1). The density of a pixel is -log10(1 - c f), f the
    developed fraction and c the area the grains cover. Averaging many binary grains yields an
    S-shaped D-log H curve: the toe and shoulder appear by themselves.

    Returns
    -------
    grains : (M g, N g) bool ndarray
        The developed grains (g = grains_per_side).
    density : (M, N) ndarray

    Ballard & Brown §2.2.1 (at grain scale a negative is binary), §2.3.1, Fig. 2.17.

    Examples
    --------
    >>> grains, d = grain_film(np.full((2, 2), 50.0))
    >>> grains.shape, bool(grains.all()), round(float(d[0, 0]), 3)
    ((16, 16), True, 2.0)
    """
    H = v.as_image(exposure_img, "exposure_img")
    if np.any(H < 0):
        raise ValueError("`exposure_img` must be >= 0")
    g = v.integer(grains_per_side, "grains_per_side", min=1)
    H1 = v.positive(H1, "H1")
    c = v.in_range(coverage, "coverage", 0, 1, lo_open=True, hi_open=True)
    rng = np.random.default_rng(seed)
    p = 1 - np.exp(-np.repeat(np.repeat(H, g, 0), g, 1) / H1)
    grains = rng.uniform(size=p.shape) < p
    fraction = grains.reshape(H.shape[0], g, H.shape[1], g).mean(axis=(1, 3))
    return grains, -np.log10(1 - c * fraction)


def film_pixels(width_mm: float = 35.0, lines_per_mm: float = 40.0) -> int:
    """Samples across a film frame at its resolving power: 35 mm x 40 lines/mm = 1400.

    The book counts one sample per line; a reading in line pairs would need twice as many.
    35 mm is the film gauge (the frame itself is 36 x 24 mm).

    Ballard & Brown §2.3.1 (film resolution).

    Examples
    --------
    >>> film_pixels()
    1400
    """
    return int(round(v.positive(width_mm, "width_mm") * v.positive(lines_per_mm, "lines_per_mm")))

"""Digitizers (§2.3.1): flat-bed, drum and flying-spot scanners, and the LANDSAT scanner.

A scanner moves a small spot of light over the film; each reading is the film's transmittance
averaged over the spot (a Gaussian aperture here) at one position, and the readings arrive as a
1-D stream in scan order: row by row for a flat-bed (raster) scanner, column by column for a
drum (one revolution sweeps one column). Colour comes from three scans through filters.

The LANDSAT multispectral scanner delivers 2340 x 3380 7-bit pixels in four bands.

Ballard & Brown §2.3.1 ("Image Digitizers", "Satellite Imagery"), Fig. 2.18.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .. import _validate as v

__all__ = ["scan", "unscan", "color_scan", "MSS_BANDS", "band_responses", "multispectral_image",
           "landsat_scene_bits", "landsat_ground_sample", "detector_striping", "destripe"]

ORDERS = ("raster", "drum")


def scan(img, spot_sigma: float = 0.5, step: int = 1, order: str = "raster"):
    """Readings of a scanning digitizer: spot-averaged image values in scan order.

    Parameters
    ----------
    img : (M, N) array_like
        The film's transmittance (or a print's reflectance).
    spot_sigma : float
        Gaussian spot radius in pixels (0: an ideal point).
    step : int
        Spacing of the readings.
    order : {'raster', 'drum'}
        'raster': row after row (flat-bed, flying spot); 'drum': column after column.

    Returns
    -------
    values : (K,) ndarray
    positions : (K, 2) int ndarray
        (row, col) of each reading, from the line-sync count and the count along the line.

    Ballard & Brown §2.3.1 ("Image Digitizers").

    Examples
    --------
    >>> scan([[1.0, 2.0], [3.0, 4.0]], 0, order="drum")[0].tolist()
    [1.0, 3.0, 2.0, 4.0]
    """
    img = v.as_image(img, "img")
    spot_sigma = v.positive(spot_sigma, "spot_sigma", strict=False)
    step = v.integer(step, "step", min=1)
    v.choice(order, "order", ORDERS)
    seen = ndimage.gaussian_filter(img, spot_sigma, mode="nearest") if spot_sigma > 0 else img
    sub = seen[::step, ::step]
    rows, cols = np.mgrid[0:img.shape[0]:step, 0:img.shape[1]:step]
    f = "C" if order == "raster" else "F"
    pos = np.column_stack([rows.ravel(order=f), cols.ravel(order=f)])
    return sub.ravel(order=f), pos


def unscan(values, shape, order: str = "raster") -> np.ndarray:
    """Rebuild the image array from a scanner's stream (the inverse of :func:`scan`).

    Ballard & Brown §2.3.1 ("Image Digitizers").

    Examples
    --------
    >>> unscan([1.0, 3.0, 2.0, 4.0], (2, 2), "drum").tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    """
    vals = v.as_float_array(values, "values", ndim=1)
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    v.choice(order, "order", ORDERS)
    if vals.size != rows * cols:
        raise ValueError(f"`values` must hold {rows * cols} readings, got {vals.size}")
    return vals.reshape((rows, cols), order="C" if order == "raster" else "F")


def color_scan(cube, filters, wavelengths=None, spot_sigma: float = 0.0) -> np.ndarray:
    """Three (or K) scans of a colour original through colour filters, stacked.

    Parameters
    ----------
    cube : (M, N, L) array_like
        The original's transmittance per wavelength band (L = 3 for an RGB image).
    filters : (L, K) array_like
        Filter transmittance per band, one column per scan.
    wavelengths : (L,) array_like, optional
        If given, integrate over wavelength (trapezoid); otherwise sum over bands.

    Ballard & Brown §2.3.1 (colour digitizers: three filtered scans).

    Examples
    --------
    >>> rgb = np.random.default_rng(0).uniform(size=(2, 2, 3))
    >>> bool(np.allclose(color_scan(rgb, np.eye(3)), rgb))
    True
    """
    c = v.as_float_array(cube, "cube", ndim=3)
    f = v.as_float_array(filters, "filters", ndim=2)
    if f.shape[0] != c.shape[2]:
        raise ValueError(f"`filters` must have shape ({c.shape[2]}, K), got shape {f.shape}")
    if wavelengths is None:
        planes = np.einsum("mnl,lk->mnk", c, f)
    else:
        w = v.as_float_array(wavelengths, "wavelengths", shape=(c.shape[2],))
        planes = np.trapezoid(c[..., :, None] * f, w, axis=-2)
    return np.stack([scan(planes[..., k], spot_sigma)[0].reshape(c.shape[:2])
                     for k in range(f.shape[1])], axis=-1)


#: The four LANDSAT MSS bands (micrometres) and what the book says each shows best.
MSS_BANDS = {
    4: (0.5, 0.6, "green: sediment-laden and shallow water"),
    5: (0.6, 0.7, "red: cultural features such as roads and cities"),
    6: (0.7, 0.8, "near infrared: vegetation, land/water contrast"),
    7: (0.8, 1.1, "near infrared: like band 6, best through haze"),
}


def band_responses(wavelengths_um, spectra, bands=None) -> np.ndarray:
    """Mean of each spectrum over each band (box-car detectors): ``(..., n_bands)``.

    Ballard & Brown §2.3.1 ("Satellite Imagery"), with Eq. (2.32) for box-car sensors.

    Examples
    --------
    >>> w = np.linspace(0.5, 1.1, 61)
    >>> np.round(band_responses(w, w), 3).tolist()
    [0.55, 0.65, 0.75, 0.95]
    """
    w = v.as_float_array(wavelengths_um, "wavelengths_um", ndim=1, min_shape=(2,))
    s = v.as_float_array(spectra, "spectra")
    if s.shape[-1] != w.size:
        raise ValueError(f"`spectra` must have {w.size} samples on its last axis, got {s.shape}")
    bands = MSS_BANDS if bands is None else bands
    out = []
    for lo, hi, *_ in bands.values():
        sel = (w >= lo - 1e-12) & (w <= hi + 1e-12)
        if sel.sum() < 2:
            raise ValueError(f"band ({lo}, {hi}) um holds fewer than 2 wavelength samples")
        out.append(np.trapezoid(s[..., sel], w[sel], axis=-1) / (w[sel][-1] - w[sel][0]))
    return np.stack(out, axis=-1)


def multispectral_image(class_map, class_spectra, wavelengths_um, haze: float = 0.0,
                        bits: int = 7, bands=None, fractions=None, gain=None,
                        noise: float = 0.0, seed: int = 0) -> np.ndarray:
    """Band images of a scene of material classes, as a multispectral scanner records them.

    Each pixel's band value is the mean reflectance over the band of its spectrum: its class's,
    or, with `fractions`, the mixture of the class spectra in those shares, times its `gain`.
    Haze adds a path radiance and removes contrast in proportion to
    h_b = haze (0.55 / lambda_b)^4 (Rayleigh-like, so the green band suffers most and band 7
    least); detector noise of standard deviation `noise` (reflectance units) is added; values
    in [0, 1] are quantized to `bits` bits (LANDSAT: 7).

    Parameters
    ----------
    class_map : (M, N) int array_like
        Material index of each pixel.
    class_spectra : (n_classes, L) array_like
        Reflectance of each material on the wavelength grid.
    wavelengths_um : (L,) array_like
    fractions : (M, N, n_classes) array_like, optional
        Share of each material in each pixel (mixed pixels, a soft plume); replaces
        `class_map`'s one material per pixel.
    gain : (M, N) array_like, optional
        Brightness factor of each pixel's reflectance (variation within a material).
    noise : float
        Standard deviation of Gaussian detector noise, in reflectance units, before
        quantization.
    seed : int
        Seed of the noise.

    Returns
    -------
    (M, N, n_bands) uint8 ndarray

    Ballard & Brown §2.3.1 ("Satellite Imagery"), Fig. 2.18.

    Notes
    -----
    Steps: (1) band reflectance of each pixel, mixed and scaled; (2) haze; (3) noise;
    (4) quantization, floor(value 2^bits) clipped to [0, 2^bits - 1].

    Examples
    --------
    >>> w = np.linspace(0.5, 1.1, 61)
    >>> img = multispectral_image([[0, 1]], [np.zeros(61), np.ones(61)], w)
    >>> img[0, :, 0].tolist()
    [0, 127]
    >>> half = multispectral_image([[0, 1]], [np.zeros(61), np.ones(61)], w,
    ...                            fractions=[[[0.5, 0.5], [0.0, 1.0]]], gain=[[1.0, 0.25]])
    >>> half[0, :, 0].tolist()
    [64, 32]
    """
    cm = v.as_array(class_map, "class_map", ndim=2, dtype_kind="iu")
    spectra = v.as_float_array(class_spectra, "class_spectra", ndim=2)
    haze = v.in_range(haze, "haze", 0, 1)
    bits = v.integer(bits, "bits", min=1, max=8)
    noise = v.in_range(noise, "noise", 0, 1)
    if cm.min() < 0 or cm.max() >= spectra.shape[0]:
        raise ValueError(f"`class_map` values must index the {spectra.shape[0]} class spectra")
    if fractions is not None:
        fractions = v.as_float_array(fractions, "fractions",
                                     shape=cm.shape + (spectra.shape[0],))
    if gain is not None:
        gain = v.as_float_array(gain, "gain", shape=cm.shape)
    bands = MSS_BANDS if bands is None else bands
    # Step 1: band reflectance of each pixel
    responses = band_responses(wavelengths_um, spectra, bands)
    refl = responses[cm] if fractions is None else fractions @ responses
    if gain is not None:
        refl = refl * gain[..., None]
    # Step 2: haze
    centres = np.array([(lo + hi) / 2 for lo, hi, *_ in bands.values()])
    h = np.clip(haze * (0.55 / centres) ** 4, 0, 1)
    seen = (1 - h) * refl + h * 0.8
    # Step 3: detector noise
    if noise > 0:
        seen = seen + np.random.default_rng(seed).normal(0.0, noise, size=seen.shape)
    # Step 4: quantization
    levels = 2 ** bits
    return np.clip(np.floor(seen * levels), 0, levels - 1).astype(np.uint8)


def landsat_scene_bits(rows: int = 2340, cols: int = 3380, bits: int = 7, bands: int = 4) -> int:
    """Bits in one LANDSAT MSS scene: 2340 x 3380 x 7 x 4 = 221 457 600.

    At the book's 6 billion bits a day, that is about 27 scenes a day.

    Ballard & Brown §2.3.1 ("Satellite Imagery").

    Examples
    --------
    >>> landsat_scene_bits()
    221457600
    """
    return (v.integer(rows, "rows", min=1) * v.integer(cols, "cols", min=1)
            * v.integer(bits, "bits", min=1) * v.integer(bands, "bands", min=1))


def landsat_ground_sample(width_nmi: float = 100.0, rows: int = 2340, cols: int = 3380):
    """Ground size of one pixel in metres, (across-track, along-track) = 185.2 km / (cols, rows).

    Ballard & Brown §2.3.1 ("Satellite Imagery": 100 x 100 nautical miles).

    Examples
    --------
    >>> [round(x, 1) for x in landsat_ground_sample()]
    [54.8, 79.1]
    """
    side = v.positive(width_nmi, "width_nmi") * 1852.0
    return side / v.integer(cols, "cols", min=1), side / v.integer(rows, "rows", min=1)


def detector_striping(band, gains, offsets=None) -> np.ndarray:
    """The MSS scans six lines per mirror sweep with six detectors: line i is seen by detector
    i mod 6, and unequal detector gains stripe the image.

    Ballard & Brown §2.3.1 ("six horizontal scan lines at a time").

    Examples
    --------
    >>> detector_striping(np.ones((4, 2)), [1.0, 2.0])[:, 0].tolist()
    [1.0, 2.0, 1.0, 2.0]
    """
    img = v.as_image(band, "band")
    g = v.as_float_array(gains, "gains", ndim=1)
    o = np.zeros_like(g) if offsets is None else v.as_float_array(offsets, "offsets",
                                                                 shape=(g.size,))
    k = np.arange(img.shape[0]) % g.size
    return img * g[k, None] + o[k, None]


def destripe(band, n_detectors: int = 6) -> np.ndarray:
    """Equalise the lines of each detector to the image's overall mean and spread.

    Ballard & Brown §2.3.1 (six detectors per sweep).

    Examples
    --------
    >>> img = detector_striping(np.arange(24.0).reshape(12, 2), [1.0, 1.5, 0.8, 1, 1.2, 0.9])
    >>> out = destripe(img)
    >>> bool(np.allclose([out[k::6].mean() for k in range(6)], out.mean()))
    True
    """
    img = v.as_image(band, "band")
    n = v.integer(n_detectors, "n_detectors", min=1, max=img.shape[0])
    out = np.empty_like(img)
    mu, sd = img.mean(), img.std()
    for k in range(n):
        lines = img[k::n]
        s = lines.std()
        out[k::n] = (lines - lines.mean()) * (sd / s if s > 0 else 1.0) + mu
    return out

"""Colour measurement (§2.2.5): sensor integration, colour-matching functions, chromaticity.

Wavelengths are in nm; spectra are sampled on a 1-D wavelength grid (default 400-700 nm in 1 nm
steps, the book's visible range) and integrated with the trapezoidal rule. Sensor sets are
``(L, 3)`` arrays whose columns are the "red", "green" and "blue" sensors (for the cones:
L, M and S). Colour arrays are channel-last ``(..., 3)``.

The transforms between colour bases (IHS, opponent, YIQ) are in :mod:`cvlib.color.spaces`.

Ballard & Brown §2.2.5, Eqs. (2.32), (2.33), Figs. 2.6 and 2.7.
"""
from __future__ import annotations

import numpy as np
from scipy import linalg

from .. import _validate as v

__all__ = ["WAVELENGTHS", "LOCUS_RANGE", "cone_sensitivities", "cie1931_cmf", "sensor_response", "metamer",
           "rgb2chromaticity", "spectral_locus", "primary_weights", "xyz2srgb",
           "chromaticity_diagram"]

#: The book's visible range, 400 (blue) to 700 nm (red), in 1 nm steps.
WAVELENGTHS = np.arange(400.0, 701.0)

#: Wavelengths (nm) over which the analytic CMF fit gives a faithful spectral locus.
LOCUS_RANGE = (420.0, 650.0)


def _wavelengths(wavelengths, name="wavelengths"):
    w = v.as_float_array(wavelengths, name, ndim=1, min_shape=(2,))
    if np.any(np.diff(w) <= 0):
        raise ValueError(f"`{name}` must be strictly increasing")
    return w


def cone_sensitivities(wavelengths=WAVELENGTHS, peaks=(565.0, 535.0, 440.0),
                       widths=(45.0, 40.0, 30.0)) -> np.ndarray:
    """A teaching model of the three human cone sensitivities: Gaussians, peak 1 (Fig. 2.6).

    The book gives no numbers; the defaults put the L ("red"), M ("green") and S ("blue")
    peaks at 565, 535 and 440 nm with standard deviations of 45, 40 and 30 nm, so that the
    curves overlap strongly as in Fig. 2.6.

    Returns
    -------
    (L, 3) ndarray
        Columns R (L cone), G (M cone), B (S cone).

    Ballard & Brown §2.2.5, Fig. 2.6.

    Examples
    --------
    >>> s = cone_sensitivities()
    >>> s.shape, WAVELENGTHS[s.argmax(axis=0)].tolist()
    ((301, 3), [565.0, 535.0, 440.0])
    """
    w = _wavelengths(wavelengths)
    peaks = np.array([v.positive(p, f"peaks[{i}]") for i, p in enumerate(_three(peaks, "peaks"))])
    widths = np.array([v.positive(s, f"widths[{i}]") for i, s in enumerate(_three(widths, "widths"))])
    return np.exp(-0.5 * ((w[:, None] - peaks) / widths) ** 2)


def _three(value, name):
    if isinstance(value, (str, bytes)) or np.ndim(value) != 1 or len(value) != 3:
        raise TypeError(f"`{name}` must be three numbers, got {v.describe(value)}")
    return value


def _g(w, mu, s1, s2):
    s = np.where(w < mu, s1, s2)
    return np.exp(-0.5 * ((w - mu) / s) ** 2)


def cie1931_cmf(wavelengths=WAVELENGTHS) -> np.ndarray:
    """The CIE 1931 colour-matching functions x-bar, y-bar, z-bar (Wyman-Sloan-Shirley fit).

    Piecewise-Gaussian analytic fit (Wyman, Sloan and Shirley 2013, multi-lobe version),
    accurate to about 1% of the peak against the tabulated CIE data. The tiny values at the
    ends of the spectrum are not reproduced well, so chromaticities computed from the fit are
    reliable only between about 420 and 650 nm (:data:`LOCUS_RANGE`); beyond, the fitted locus
    curls back toward the white point.

    Returns
    -------
    (L, 3) ndarray

    Ballard & Brown §2.2.5, Fig. 2.7 (the chromaticity diagram is drawn from these).

    Examples
    --------
    >>> np.round(cie1931_cmf([555.0]), 3).tolist()
    [[0.517, 0.998, 0.006]]
    """
    w = v.as_float_array(np.atleast_1d(wavelengths), "wavelengths", ndim=1)
    x = 1.056 * _g(w, 599.8, 37.9, 31.0) + 0.362 * _g(w, 442.0, 16.0, 26.7) \
        - 0.065 * _g(w, 501.1, 20.4, 26.2)
    y = 0.821 * _g(w, 568.8, 46.9, 40.5) + 0.286 * _g(w, 530.9, 16.3, 31.1)
    z = 1.217 * _g(w, 437.0, 11.8, 36.0) + 0.681 * _g(w, 459.0, 26.0, 13.8)
    return np.stack([x, y, z], axis=-1)


def _weights(w):
    """Trapezoidal quadrature weights on the grid `w`."""
    d = np.diff(w)
    q = np.zeros_like(w)
    q[:-1] += d / 2
    q[1:] += d / 2
    return q


def sensor_response(wavelengths, illuminant, reflectance, sensitivities) -> np.ndarray:
    """Sensor outputs R = integral f(l) r(l) h_R(l) dl, and likewise G and B (2.32).

    Parameters
    ----------
    wavelengths : (L,) array_like
        nm, strictly increasing.
    illuminant : (L,) array_like
        Spectral power of the light source, f(lambda).
    reflectance : (..., L) array_like
        Surface reflectance r(lambda) (one spectrum, a list, or a hyperspectral cube).
    sensitivities : (L, K) array_like
        Sensor sensitivities h(lambda), one column per sensor (K = 3 for RGB).

    Returns
    -------
    (..., K) ndarray

    Notes
    -----
    Trapezoidal rule (``np.trapezoid``), vectorised over the leading axes. The response is
    linear in each factor, and different spectra can give the same response (metamers,
    :func:`metamer`) because three numbers cannot describe a whole spectrum.

    Ballard & Brown §2.2.5, Eq. (2.32), Fig. 2.6.

    Examples
    --------
    >>> w = np.array([500.0, 600.0])
    >>> sensor_response(w, [1.0, 1.0], [0.5, 0.5], [[1.0], [1.0]]).tolist()
    [50.0]
    """
    w = _wavelengths(wavelengths)
    f = v.as_float_array(illuminant, "illuminant", shape=(w.size,))
    r = v.as_float_array(reflectance, "reflectance")
    h = v.as_float_array(sensitivities, "sensitivities", ndim=2)
    if r.shape[-1] != w.size:
        raise ValueError(f"`reflectance` must have {w.size} samples on its last axis, "
                         f"got shape {r.shape}")
    if h.shape[0] != w.size:
        raise ValueError(f"`sensitivities` must have shape ({w.size}, K), got shape {h.shape}")
    return np.trapezoid(r[..., :, None] * (f[:, None] * h), w, axis=-2)


def metamer(wavelengths, spectrum, sensitivities, seed: int = 0, amount: float = 0.9):
    """A different, non-negative spectrum that the sensors cannot tell from `spectrum`.

    Adds a vector of the null space of the (quadrature-weighted) sensitivity matrix, scaled to
    `amount` times the largest step that keeps the spectrum non-negative.

    Returns
    -------
    (L,) ndarray

    Ballard & Brown §2.2.5, Eq. (2.32) (three measurements per spectrum).

    Examples
    --------
    >>> w = WAVELENGTHS
    >>> s = cone_sensitivities(w)
    >>> m = metamer(w, np.ones(w.size), s)
    >>> bool(np.allclose(sensor_response(w, np.ones(w.size), m, s),
    ...                  sensor_response(w, np.ones(w.size), np.ones(w.size), s)))
    True
    """
    w = _wavelengths(wavelengths)
    spec = v.as_float_array(spectrum, "spectrum", shape=(w.size,))
    h = v.as_float_array(sensitivities, "sensitivities", ndim=2)
    amount = v.in_range(amount, "amount", 0, 1, lo_open=True, hi_open=True)
    if h.shape[0] != w.size:
        raise ValueError(f"`sensitivities` must have shape ({w.size}, K), got shape {h.shape}")
    if np.any(spec <= 0):
        raise ValueError("`spectrum` must be > 0 everywhere (room to move it)")
    basis = linalg.null_space((h * _weights(w)[:, None]).T)
    n = basis @ np.random.default_rng(seed).normal(size=basis.shape[1])
    neg = n < 0
    t = np.min(spec[neg] / -n[neg]) if neg.any() else 1.0
    return spec + amount * t * n


def rgb2chromaticity(rgb, eps: float = 1e-12) -> np.ndarray:
    """Chromaticity coordinates (r, g, b) = (R, G, B) / (R + G + B) (2.33).

    They ignore intensity (invariant to RGB -> k RGB) and sum to 1, so two of them (usually r
    and g) locate a colour on the chromaticity diagram. Works for XYZ -> (x, y, z) alike.
    Where R + G + B < eps the result is NaN.

    Ballard & Brown §2.2.5, Eq. (2.33), Fig. 2.7.

    Examples
    --------
    >>> rgb2chromaticity([2.0, 1.0, 1.0]).tolist()
    [0.5, 0.25, 0.25]
    """
    c = v.as_float_array(rgb, "rgb")
    if c.shape[-1] != 3:
        raise ValueError(f"`rgb` must have shape (..., 3), got shape {c.shape}")
    eps = v.positive(eps, "eps")
    total = c.sum(axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(np.abs(total) < eps, np.nan, c / total)


def spectral_locus(wavelengths=WAVELENGTHS, cmf=None) -> np.ndarray:
    """Chromaticities (x, y) of the monochromatic colours: the curved edge of Fig. 2.7.

    Parameters
    ----------
    wavelengths : (L,) array_like
    cmf : (L, 3) array_like, optional
        Colour-matching functions; default :func:`cie1931_cmf`.

    Returns
    -------
    (L, 2) ndarray

    Ballard & Brown §2.2.5, Fig. 2.7.

    Examples
    --------
    >>> np.round(spectral_locus([520.0]), 1).tolist()
    [[0.1, 0.8]]
    """
    w = v.as_float_array(np.atleast_1d(wavelengths), "wavelengths", ndim=1)
    c = cie1931_cmf(w) if cmf is None else v.as_float_array(cmf, "cmf", shape=(w.size, 3))
    return rgb2chromaticity(c)[:, :2]


def primary_weights(wavelengths=WAVELENGTHS, cmf=None, primaries_nm=(650.0, 530.0, 410.0)):
    """Amounts of three monochromatic primaries that match each spectral colour.

    Solves C(l) = sum_i w_i(l) C(l_i) for w, where C is the colour-matching vector. Negative
    weights mark colours the primaries cannot produce (outside their triangle on the diagram).

    Parameters
    ----------
    primaries_nm : (3,) sequence
        Wavelengths of the (red, green, blue) primaries.

    Returns
    -------
    (L, 3) ndarray

    Notes
    -----
    The book prints (lambda_R, lambda_G, lambda_B) = (410, 530, 650) nm, which would make
    410 nm (violet) the red primary; the order is reversed here: (650, 530, 410). The weights
    do not depend on which colour-matching basis is used (any invertible linear change of C
    cancels).

    Ballard & Brown §2.2.5, Fig. 2.7 (the choice of primaries after Eq. 2.33).

    Examples
    --------
    >>> np.round(primary_weights([530.0]), 12).tolist()
    [[0.0, 1.0, 0.0]]
    """
    w = v.as_float_array(np.atleast_1d(wavelengths), "wavelengths", ndim=1)
    prim = np.array(_three(primaries_nm, "primaries_nm"), dtype=float)
    c = cie1931_cmf(w) if cmf is None else v.as_float_array(cmf, "cmf", shape=(w.size, 3))
    p = cie1931_cmf(prim) if cmf is None else np.array(
        [np.interp(prim, w, c[:, k]) for k in range(3)]).T
    if abs(np.linalg.det(p)) < 1e-12:
        raise ValueError(f"`primaries_nm` {prim.tolist()} are not independent colours")
    return c @ np.linalg.inv(p)


_XYZ_TO_SRGB = np.array([[3.24096994, -1.53738318, -0.49861076],
                         [-0.96924364, 1.8759675, 0.04155506],
                         [0.05563008, -0.20397696, 1.05697151]])


def xyz2srgb(xyz, clip: bool = True) -> np.ndarray:
    """CIE XYZ (Y = 1 white) to gamma-encoded sRGB (D65), for displaying colours.

    Ballard & Brown §2.2.5, Fig. 2.7 (used to paint the diagram).

    Examples
    --------
    >>> np.round(xyz2srgb([0.9505, 1.0, 1.089]), 3).tolist()
    [1.0, 1.0, 1.0]
    """
    c = v.as_float_array(xyz, "xyz")
    if c.shape[-1] != 3:
        raise ValueError(f"`xyz` must have shape (..., 3), got shape {c.shape}")
    lin = c @ _XYZ_TO_SRGB.T
    if clip:
        lin = np.clip(lin, 0, 1)
    a = np.abs(lin)
    return np.sign(lin) * np.where(a <= 0.0031308, 12.92 * a, 1.055 * a ** (1 / 2.4) - 0.055)


def chromaticity_diagram(n: int = 200) -> tuple[np.ndarray, np.ndarray]:
    """The coloured horseshoe of Fig. 2.7(a) on an (x, y) grid over [0, 0.8] x [0, 0.9].

    Each point inside the spectral locus (closed by the line of purples) is painted with the
    sRGB colour of chromaticity (x, y) at its brightest displayable intensity.

    Returns
    -------
    rgb : (n, n, 3) ndarray
        Row 0 is y = 0.9 (top), so ``imshow`` shows the usual orientation.
    inside : (n, n) bool ndarray

    Ballard & Brown §2.2.5, Fig. 2.7.

    Examples
    --------
    >>> rgb, inside = chromaticity_diagram(50)
    >>> rgb.shape, bool(inside[25, 18]), bool(inside[0, 49])
    ((50, 50, 3), True, False)
    """
    from matplotlib.path import Path
    n = v.integer(n, "n", min=10)
    locus = spectral_locus(np.arange(LOCUS_RANGE[0], LOCUS_RANGE[1] + 1))
    xs, ys = np.linspace(0, 0.8, n), np.linspace(0.9, 0, n)
    gx, gy = np.meshgrid(xs, ys)
    inside = Path(locus).contains_points(np.column_stack([gx.ravel(), gy.ravel()]))
    inside = inside.reshape(n, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        xyz = np.stack([gx / gy, np.ones_like(gx), (1 - gx - gy) / gy], axis=-1)
    xyz = np.nan_to_num(xyz, posinf=0, neginf=0)
    lin = xyz @ _XYZ_TO_SRGB.T
    lin = np.clip(lin, 0, None)
    lin = lin / np.maximum(lin.max(axis=-1, keepdims=True), 1e-12)
    rgb = xyz2srgb(lin @ np.linalg.inv(_XYZ_TO_SRGB).T)
    rgb[~inside] = 1.0
    return rgb, inside

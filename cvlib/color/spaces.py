"""Colour bases for perception (§2.2.5): IHS, the opponent-process basis and NTSC YIQ.

All functions take channel-last ``(..., 3)`` arrays of (R, G, B) (any non-negative scale; the
unit cube in the book) and return the same shape. IHS uses the book's scale: intensity
I = R + G + B in [0, 3] for unit-cube colours, hue H in [0, 2 pi) radians, saturation S in [0, 1];
the channels are returned in the order (I, H, S).

Ballard & Brown §2.2.5, Eqs. (2.34)-(2.36), Fig. 2.8, and the opponent and YIQ matrices.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["rgb2ihs", "ihs2rgb", "hue", "hue_as_printed", "saturation", "saturation_distance",
           "OPPONENT_MATRICES", "rgb2opponent", "opponent2rgb", "YIQ_MATRICES", "rgb2yiq",
           "yiq2rgb"]


def _rgb(rgb, name="rgb"):
    c = v.as_float_array(rgb, name)
    if c.shape[-1] != 3:
        raise ValueError(f"`{name}` must have shape (..., 3), got shape {c.shape}")
    return c


def hue(rgb, undefined=np.nan) -> np.ndarray:
    """Hue angle (2.36), corrected: arccos of the projection onto the red axis, in [0, 2 pi).

    H = arccos( ((R - G) + (R - B)) / 2 / sqrt((R - G)^2 + (R - B)(G - B)) ), and
    H = 2 pi - H when B > G. Red, yellow, green, cyan, blue, magenta have hues 0, pi/3, ...,
    5 pi/3.

    Parameters
    ----------
    rgb : (..., 3) array_like
    undefined : float
        Value for greys (R = G = B), where hue is 0/0: the singularity the book warns about.

    Notes
    -----
    The scan prints the denominator as sqrt((R-G)^2 + (R-B)(G-B)^(1/2)), attaching the 1/2 to
    the product term alone (:func:`hue_as_printed`); the square root is of the whole sum. The
    result equals atan2(sqrt(3)(G - B), 2R - G - B) mod 2 pi, which the tests use as the
    reference. The arccos argument is clipped to [-1, 1] against rounding.

    Ballard & Brown §2.2.5, Eq. (2.36), Fig. 2.8.

    Examples
    --------
    >>> np.round(hue([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]) / np.pi, 12).tolist()
    [0.0, 0.666666666667, 1.333333333333]
    """
    c = _rgb(rgb)
    undefined = v.number(undefined, "undefined") if not (
        isinstance(undefined, float) and np.isnan(undefined)) else np.nan
    r, g, b = np.moveaxis(c, -1, 0)
    num = 0.5 * ((r - g) + (r - b))
    den = np.sqrt((r - g) ** 2 + (r - b) * (g - b))
    grey = den <= 1e-12 * np.maximum(np.abs(c).max(axis=-1), 1e-300)
    with np.errstate(invalid="ignore", divide="ignore"):
        h = np.arccos(np.clip(num / np.where(grey, 1.0, den), -1.0, 1.0))
    h = np.where(b > g, 2 * np.pi - h, h)
    h = np.where(h >= 2 * np.pi, 0.0, h)
    return np.where(grey, undefined, h)


def hue_as_printed(rgb) -> np.ndarray:
    """Hue by (2.36) exactly as the scan prints it, for comparison: NaN where it breaks.

    The printed denominator sqrt((R - G)^2 + ((R - B)(G - B))^(1/2)) takes the square root of
    a product that is negative for many colours (NaN), and is wrong where it is defined.

    Ballard & Brown §2.2.5, Eq. (2.36) (as printed).

    Examples
    --------
    >>> bool(np.isnan(hue_as_printed([1.0, 0.2, 0.5])))
    True
    """
    c = _rgb(rgb)
    r, g, b = np.moveaxis(c, -1, 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        den = np.sqrt((r - g) ** 2 + np.sqrt((r - b) * (g - b)))
        h = np.arccos(0.5 * ((r - g) + (r - b)) / den)
    return np.where(b > g, 2 * np.pi - h, h)


def saturation(rgb) -> np.ndarray:
    """Saturation (2.35): S = 1 - 3 min(R, G, B) / (R + G + B); 0 for black.

    Pure hues (a channel at 0) have S = 1, greys S = 0.

    Notes
    -----
    The text calls saturation the distance from the intensity axis, but (2.35) is
    1 - min/mean, not a Euclidean distance; (2.35) is implemented.
    :func:`saturation_distance` gives the geometric distance.

    Ballard & Brown §2.2.5, Eq. (2.35).

    Examples
    --------
    >>> saturation([[1.0, 0.0, 0.0], [0.5, 0.5, 0.5], [0.0, 0.0, 0.0]]).tolist()
    [1.0, 0.0, 0.0]
    """
    c = _rgb(rgb)
    i = c.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = 1 - 3 * c.min(axis=-1) / i
    return np.where(i <= 0, 0.0, s)


def saturation_distance(rgb) -> np.ndarray:
    """Euclidean distance of a colour from the grey axis R = G = B of the colour cube.

    sqrt(R^2 + G^2 + B^2 - (R + G + B)^2 / 3): the geometric reading of "saturation" in the
    text (not the quantity of (2.35)).

    Ballard & Brown §2.2.5, Fig. 2.8.

    Examples
    --------
    >>> round(float(saturation_distance([1.0, 0.0, 0.0])), 12) == round(float(np.sqrt(2 / 3)), 12)
    True
    """
    c = _rgb(rgb)
    return np.sqrt(((c - c.mean(axis=-1, keepdims=True)) ** 2).sum(axis=-1))   # centred first


def rgb2ihs(rgb, undefined_hue=np.nan) -> np.ndarray:
    """RGB to (intensity, hue, saturation), Eqs. (2.34)-(2.36) with the hue corrected.

    I = R + G + B (2.34), H from :func:`hue`, S from :func:`saturation`. Greys get hue
    `undefined_hue` (NaN by default); black gets S = 0.

    Returns
    -------
    (..., 3) ndarray
        Channels (I, H, S).

    Ballard & Brown §2.2.5, Eqs. (2.34)-(2.36), Fig. 2.8.

    Examples
    --------
    >>> np.round(rgb2ihs([1.0, 1.0, 0.0]), 6).tolist()
    [2.0, 1.047198, 1.0]
    """
    c = _rgb(rgb)
    return np.stack([c.sum(axis=-1), hue(c, undefined_hue), saturation(c)], axis=-1)


def ihs2rgb(ihs) -> np.ndarray:
    """The inverse of :func:`rgb2ihs` (not given in the book; needed for Fig. 2.8).

    With i = I/3 and h the hue measured from the start of its 120-degree sector, the smallest
    channel is i(1 - S), the sector's leading channel is i[1 + S cos h / cos(pi/3 - h)], and the
    third makes the sum 3i. Sectors: [0, 2pi/3) has B smallest, [2pi/3, 4pi/3) R smallest,
    [4pi/3, 2pi) G smallest. A NaN hue (grey) is treated as 0 (it does not matter at S = 0).

    Ballard & Brown §2.2.5, Fig. 2.8 (teaching inverse, labelled as such in the notebook).

    Examples
    --------
    >>> np.round(ihs2rgb([2.0, np.pi / 3, 1.0]), 12).tolist()
    [1.0, 1.0, 0.0]
    """
    t = v.as_float_array(ihs, "ihs", finite=False)
    if t.shape[-1] != 3:
        raise ValueError(f"`ihs` must have shape (..., 3), got shape {t.shape}")
    i, h, s = np.moveaxis(t, -1, 0)
    if not (np.all(np.isfinite(i)) and np.all(np.isfinite(s))):
        raise ValueError("`ihs` intensity and saturation must be finite")
    h = np.nan_to_num(h) % (2 * np.pi)
    i = i / 3
    sector = np.minimum((h // (2 * np.pi / 3)).astype(int), 2)
    hh = h - sector * (2 * np.pi / 3)
    low = i * (1 - s)
    lead = i * (1 + s * np.cos(hh) / np.cos(np.pi / 3 - hh))
    third = 3 * i - low - lead
    # sector 0: (R, G, B) = (lead, third, low); 1: (low, lead, third); 2: (third, low, lead)
    r = np.choose(sector, [lead, low, third])
    g = np.choose(sector, [third, lead, low])
    b = np.choose(sector, [low, third, lead])
    return np.stack([r, g, b], axis=-1)


#: The opponent-process matrices: 'book' as printed, 'rg' with the first row [1, -1, 0].
OPPONENT_MATRICES = {
    "book": np.array([[1.0, -2.0, 1.0], [-1.0, -1.0, 2.0], [1.0, 1.0, 1.0]]),
    "rg": np.array([[1.0, -1.0, 0.0], [-1.0, -1.0, 2.0], [1.0, 1.0, 1.0]]),
}


def rgb2opponent(rgb, variant: str = "book") -> np.ndarray:
    """RGB to the opponent-process channels (R - G, B - Y, W - Bk).

    Parameters
    ----------
    variant : {'book', 'rg'}
        'book' is the matrix as printed, whose first row [1, -2, 1] computes R - 2G + B (a
        magenta-green axis, not the "R - G" of its label, and not orthogonal to the B - Y row);
        'rg' uses [1, -1, 0], consistent with the label, which makes the three rows orthogonal.
        Both give zero chromatic response to greys, and W - Bk is the IHS intensity.

    Ballard & Brown §2.2.5 (the opponent-process matrix).

    Examples
    --------
    >>> rgb2opponent([0.2, 0.3, 0.4]).round(12).tolist()
    [0.0, 0.3, 0.9]
    """
    v.choice(variant, "variant", OPPONENT_MATRICES)
    return _rgb(rgb) @ OPPONENT_MATRICES[variant].T


def opponent2rgb(opp, variant: str = "book") -> np.ndarray:
    """Inverse of :func:`rgb2opponent` (both matrices are invertible: det -9 and -6).

    Ballard & Brown §2.2.5 (the opponent-process matrix).

    Examples
    --------
    >>> opponent2rgb([0.0, 0.3, 0.9]).round(12).tolist()
    [0.2, 0.3, 0.4]
    """
    v.choice(variant, "variant", OPPONENT_MATRICES)
    return _rgb(opp, "opp") @ np.linalg.inv(OPPONENT_MATRICES[variant]).T


#: YIQ matrices with rows (Y, I, Q): the book's two-digit values and the NTSC ones skimage uses.
YIQ_MATRICES = {
    "book": np.array([[0.30, 0.59, 0.11], [0.60, -0.28, -0.32], [0.21, -0.52, 0.31]]),
    "ntsc": np.array([[0.299, 0.587, 0.114], [0.59590059, -0.27455667, -0.32134392],
                      [0.21153661, -0.52273617, 0.31119955]]),
}


def rgb2yiq(rgb, coeffs: str = "book", order: str = "YIQ") -> np.ndarray:
    """RGB to NTSC YIQ: Y luminance ("W - Bk"), I ("red - cyan"), Q ("magenta - green").

    Parameters
    ----------
    coeffs : {'book', 'ntsc'}
        The book's two-digit matrix, or the NTSC values of ``skimage.color.rgb2yiq``.
    order : {'YIQ', 'IQY'}
        Channel order of the result; the book prints its rows as (I, Q, Y).

    Ballard & Brown §2.2.5 (the YIQ matrix).

    Examples
    --------
    >>> (rgb2yiq([1.0, 1.0, 1.0]).round(12) + 0.0).tolist()
    [1.0, 0.0, 0.0]
    """
    v.choice(coeffs, "coeffs", YIQ_MATRICES)
    v.choice(order, "order", ("YIQ", "IQY"))
    out = _rgb(rgb) @ YIQ_MATRICES[coeffs].T
    return out[..., [1, 2, 0]] if order == "IQY" else out


def yiq2rgb(yiq, coeffs: str = "book", order: str = "YIQ") -> np.ndarray:
    """Inverse of :func:`rgb2yiq`.

    Ballard & Brown §2.2.5 (the YIQ matrix).

    Examples
    --------
    >>> yiq2rgb(rgb2yiq([0.2, 0.5, 0.9])).round(12).tolist()
    [0.2, 0.5, 0.9]
    """
    v.choice(coeffs, "coeffs", YIQ_MATRICES)
    v.choice(order, "order", ("YIQ", "IQY"))
    c = _rgb(yiq, "yiq")
    if order == "IQY":
        c = c[..., [2, 0, 1]]
    return c @ np.linalg.inv(YIQ_MATRICES[coeffs]).T

"""Edge models: the ideal step's orientation error (Ballard & Brown §3.3.1, Eq. 3.25, Fig. 3.11)
and model-directed, orientation-tuned detection (§3.3.2, Fig. 3.16).

Angles follow :mod:`cvlib.edges`: measured from +col toward +row (clockwise on screen), pointing
to the bright side. Lines are in normal form ``rho = x cos(theta) + y sin(theta)`` with x the
column and y the row.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["sobel_orientation_abdou", "model_directed", "line_band"]


def _eq_3_25(phi):
    """Eq. 3.25 on 0 <= phi <= pi/4."""
    t = np.tan(phi)
    measured = np.arctan2(7 * t ** 2 + 6 * t - 1, -9 * t ** 2 + 22 * t - 1)
    return np.where(phi <= np.arctan(1 / 3), phi, measured)


def sobel_orientation_abdou(phi):
    """The direction phi' that Sobel measures on an ideal step of true direction phi (Eq. 3.25).

    Ballard & Brown §3.3.1, Eq. 3.25, Fig. 3.11 [Abdou 1978].

    Parameters
    ----------
    phi : float or array_like
        True gradient direction in radians (any value).

    Returns
    -------
    float or ndarray
        The measured direction, for an area-sampled step through the centre of the middle
        pixel: phi' = phi for 0 <= phi <= atan(1/3), otherwise
        ``atan[(7 t^2 + 6 t - 1) / (-9 t^2 + 22 t - 1)]`` with t = tan(phi), up to pi/4; other
        angles follow by the operator's symmetries (reflection about 0, pi/4 and rotation by
        pi/2).

    Notes
    -----
    The formula is exact for exact area coverage (checked against Sobel on
    :func:`cvlib.data.step_edge`); the error peaks at about -1.42 degrees near 35.4 degrees.
    The result stays within a few degrees of the input angle: it is not wrapped to (-pi, pi].

    Examples
    --------
    >>> [round(float(np.rad2deg(sobel_orientation_abdou(np.deg2rad(d)))), 2) for d in (10, 30, 45)]
    [10.0, 28.87, 45.0]
    """
    scalar = np.ndim(phi) == 0
    phi = v.as_float_array(phi, "phi", ndim=(0, 1, 2, 3))
    k = np.round(phi / (np.pi / 2))
    r = phi - k * np.pi / 2                      # in [-pi/4, pi/4]
    sign = np.where(r < 0, -1.0, 1.0)
    out = k * np.pi / 2 + sign * _eq_3_25(np.abs(r))
    return float(out) if scalar else out


def line_band(shape, line, band: float):
    """Pixels within `band` of the line ``rho = x cos(theta) + y sin(theta)``, and their
    signed distance to it.

    Ballard & Brown §3.3.2, Fig. 3.16 (the tolerance band of a predicted edge).

    Returns
    -------
    mask : (H, W) bool ndarray
    distance : (H, W) ndarray

    Examples
    --------
    >>> m, d = line_band((3, 5), (2.0, 0.0), 1.0)    # the vertical line x = 2
    >>> m[0].astype(int).tolist()
    [0, 1, 1, 1, 0]
    """
    h, w = v.pair(shape, "shape", v.integer)
    rho, theta = v.pair(line, "line")
    band = v.positive(band, "band", strict=False)
    y, x = np.mgrid[0:h, 0:w].astype(float)
    dist = x * np.cos(theta) + y * np.sin(theta) - rho
    return np.abs(dist) <= band, dist


def model_directed(f, line, band: float = 3.0, sigma: float = 1.5, polarity: int = 0,
                   T=None):
    """Detect a predicted edge with an operator tuned to its orientation, inside its band.

    Ballard & Brown §3.3.2, Fig. 3.16.

    Parameters
    ----------
    f : (H, W) array_like
    line : (rho, theta)
        The predicted edge ``x cos(theta) + y sin(theta) = rho`` (x = col, y = row); theta is
        also the predicted gradient direction.
    band : float
        Half-width of the tolerance band in pixels.
    sigma : float
        Scale of the derivative-of-Gaussian operator.
    polarity : {0, 1, -1}
        1: the bright side lies toward +theta; -1: toward -theta; 0: either.
    T : float, optional
        Local threshold: a scanline's best response must exceed it (default: none).

    Returns
    -------
    (H, W) bool ndarray
        At most one pixel per scanline across the band: the strongest oriented response.

    Notes
    -----
    Steps: (1) rasterise the band; (2) the directional derivative along the predicted normal,
    ``gx cos(theta) + gy sin(theta)``, from derivatives of a Gaussian (it ignores the noise
    component along the edge); (3) on each scanline crossing the band (rows when the line is
    closer to vertical, columns otherwise) keep the maximum. Knowing where and how the edge
    runs replaces a global threshold by a one-in-a-row choice, which is why a faint edge that
    no global threshold can separate from noise is found.

    Examples
    --------
    >>> f = np.zeros((8, 10)); f[:, 5:] = 1.0
    >>> np.argwhere(model_directed(f, (4.5, 0.0), band=2, sigma=1.0))[:, 1].tolist()
    [4, 4, 4, 4, 4, 4, 4, 4]
    """
    f = v.as_image(f, "f")
    rho, theta = v.pair(line, "line")
    sigma = v.positive(sigma, "sigma")
    v.choice(polarity, "polarity", (0, 1, -1))
    inside, _ = line_band(f.shape, line, band)                                  # Step 1
    gx = ndi.gaussian_filter(f, sigma, order=(0, 1), mode="reflect")
    gy = ndi.gaussian_filter(f, sigma, order=(1, 0), mode="reflect")
    resp = gx * np.cos(theta) + gy * np.sin(theta)                               # Step 2
    score = np.abs(resp) if polarity == 0 else polarity * resp
    score = np.where(inside, score, -np.inf)
    along_rows = abs(np.cos(theta)) >= abs(np.sin(theta))                        # Step 3
    axis = 1 if along_rows else 0
    best = np.argmax(score, axis=axis)
    top = np.take_along_axis(score, np.expand_dims(best, axis), axis).squeeze(axis)
    keep = np.isfinite(top) if T is None else top > v.number(T, "T")
    out = np.zeros(f.shape, bool)
    lines = np.flatnonzero(keep)
    if along_rows:
        out[lines, best[lines]] = True
    else:
        out[best[lines], lines] = True
    return out

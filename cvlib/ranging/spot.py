"""Spot ranging (§2.3.2): range from the round-trip time of a light pulse, or from the phase of
amplitude-modulated light, and range images of a scene scanned spot by spot.

Light covers about a foot per nanosecond, so pulse timing needs fast electronics; phase
comparison measures range modulo c / (2 f_mod). Both are accurate to about 1 % of the range.

Ballard & Brown §2.3.2 ("Spot Ranging"), Fig. 2.26.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .raycast import cast

__all__ = ["C_LIGHT", "tof_range", "round_trip_time", "phase_range", "phase_of_range",
           "ambiguity_interval", "range_image"]

C_LIGHT = 299792458.0  #: speed of light, m/s


def tof_range(dt, c: float = C_LIGHT):
    """Range from a pulse's round-trip time: r = c dt / 2 (light: about 1 ft per ns).

    Ballard & Brown §2.3.2 ("Spot Ranging": pulse timing, lidar).

    Examples
    --------
    >>> round(float(tof_range(2e-9)), 4)
    0.2998
    """
    dt = v.as_float_array(dt, "dt")
    if np.any(dt < 0):
        raise ValueError("`dt` must be >= 0")
    return v.positive(c, "c") * dt / 2


def round_trip_time(r, c: float = C_LIGHT):
    """Round-trip time 2 r / c of a pulse to range r (the inverse of :func:`tof_range`).

    Ballard & Brown §2.3.2 ("Spot Ranging").

    Examples
    --------
    >>> round(float(round_trip_time(0.3048)) * 1e9, 3)  # one foot and back, in ns
    2.033
    """
    r = v.as_float_array(r, "r")
    if np.any(r < 0):
        raise ValueError("`r` must be >= 0")
    return 2 * r / v.positive(c, "c")


def ambiguity_interval(f_mod: float, c: float = C_LIGHT) -> float:
    """The range span c / (2 f_mod) after which the modulation phase repeats.

    Ballard & Brown §2.3.2 ("Spot Ranging": phase of amplitude-modulated light).

    Examples
    --------
    >>> round(ambiguity_interval(10e6), 4)
    14.9896
    """
    return v.positive(c, "c") / (2 * v.positive(f_mod, "f_mod"))


def phase_of_range(r, f_mod: float, c: float = C_LIGHT):
    """Phase lag of AM light returning from range r: 4 pi f_mod r / c, wrapped to [0, 2 pi).

    Ballard & Brown §2.3.2 ("Spot Ranging").

    Examples
    --------
    >>> float(phase_of_range(ambiguity_interval(1e6) / 4, 1e6)) == np.pi / 2
    True
    """
    r = v.as_float_array(r, "r")
    return (4 * np.pi * v.positive(f_mod, "f_mod") * r / v.positive(c, "c")) % (2 * np.pi)


def phase_range(dphi, f_mod: float, c: float = C_LIGHT, k=0):
    """Range from the phase difference of amplitude-modulated light:
    r = c dphi / (4 pi f_mod) + k c / (2 f_mod), k the (unknown) number of whole intervals.

    Ballard & Brown §2.3.2 ("Spot Ranging").

    Examples
    --------
    >>> round(float(phase_range(np.pi, 10e6)), 4)
    7.4948
    """
    dphi = v.as_float_array(dphi, "dphi")
    k = v.as_array(k, "k", dtype_kind="iu")
    f_mod = v.positive(f_mod, "f_mod")
    c = v.positive(c, "c")
    return c * dphi / (4 * np.pi * f_mod) + k * c / (2 * f_mod)


def range_image(polygons, origin, directions, shape, noise: float = 0.0, seed: int = 0):
    """Range (distance along each ray to the first surface) of a spot-ranging scan.

    Parameters
    ----------
    origin : (3,) array_like
        Where the laser and receiver sit.
    directions : (M N, 3) array_like
        One ray per pixel, raster order.
    noise : float
        Relative standard deviation of the range error (the book: about 1 % of range).

    Returns
    -------
    range : (M, N) ndarray
        inf where the beam escapes.
    face : (M, N) int ndarray

    Ballard & Brown §2.3.2 ("Spot Ranging"), Fig. 2.26(b).

    Examples
    --------
    >>> from cvlib.ranging.raycast import quad
    >>> r, _ = range_image([quad([-9, -9, -5], [18, 0, 0], [0, 18, 0])], [0, 0, 0],
    ...                    [[0, 0, -1.0], [0.6, 0, -0.8]], (1, 2))
    >>> np.round(r, 6).tolist()
    [[5.0, 6.25]]
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    d = v.as_float_array(directions, "directions", shape=(rows * cols, 3))
    noise = v.positive(noise, "noise", strict=False)
    unit = d / np.linalg.norm(d, axis=1, keepdims=True)
    t, face = cast(origin, unit, polygons)
    if noise:
        t = t * (1 + noise * np.random.default_rng(seed).normal(size=t.shape))
    return t.reshape(rows, cols), face.reshape(rows, cols)

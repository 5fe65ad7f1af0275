"""Image functions and elementary signals (§2.2.1): array layouts, delta sequences, rect, tri.

§2.2.1 models an image as a function f(x, y) (or a vector of them, or a function of time or of
three coordinates) and sampling with the delta function, defined as the limit of the unit-area
pulses delta_n of (2.2). The rect, triangle and step functions are the building blocks of the
Fourier pairs of Table 2.2 (:mod:`cvlib.fourier`).

Ballard & Brown §2.2.1, Eqs. (2.1)-(2.3).
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["IMAGE_KINDS", "image_axes", "as_float", "as_ubyte", "rect", "tri", "step",
           "delta_n", "sift", "sift_error_bound", "tri_of_width", "cosines", "plane_wave"]

#: Array layouts of the image functions of §2.2.1 (axis names, in order).
IMAGE_KINDS = {
    "scalar": ("y", "x"),
    "multispectral": ("y", "x", "band"),
    "sequence": ("t", "y", "x"),
    "multispectral_sequence": ("t", "y", "x", "band"),
    "volume": ("z", "y", "x"),
}


def image_axes(img, kind: str = "scalar") -> dict:
    """Name the axes of an image function stored as an array, checking that it fits `kind`.

    §2.2.1 lists scalar images f(x, y), multispectral (vector) images **f** = (f_1 ... f_n) (a
    colour image has 3 bands, in the order R, G, B), time-varying images f(**x**, t) and volumes
    f(x, y, z). An array alone cannot tell a sequence ``(T, H, W)`` from a volume ``(D, H, W)``
    or an RGB image ``(H, W, 3)``, so the caller names the kind.

    Parameters
    ----------
    img : ndarray
    kind : {'scalar', 'multispectral', 'sequence', 'multispectral_sequence', 'volume'}

    Returns
    -------
    dict
        Axis name -> length, in array order (rows are y, columns are x).

    Notes
    -----
    The book prints the colour vector as {red, blue, green}; cvlib (and every image library) uses
    channel-last (R, G, B). Only the shape is read, so NaN values are accepted (a hue image is
    NaN where the hue is undefined).

    Ballard & Brown §2.2.1.

    Examples
    --------
    >>> image_axes(np.zeros((4, 5, 3)), "multispectral")
    {'y': 4, 'x': 5, 'band': 3}
    """
    v.choice(kind, "kind", IMAGE_KINDS)
    arr = v.as_array(img, "img", ndim=len(IMAGE_KINDS[kind]), finite=False)
    return dict(zip(IMAGE_KINDS[kind], arr.shape))


def as_float(img) -> np.ndarray:
    """Grey levels as float64 in [0, 1]: integers divided by their dtype's maximum.

    cvlib's algorithms never rescale their input; this is the explicit conversion for when a
    [0, 1] range is wanted (it agrees with ``skimage.util.img_as_float`` for unsigned input).

    Ballard & Brown §2.2.1 (a digital image has integer range 0 <= f <= M).

    Examples
    --------
    >>> as_float(np.array([0, 51, 255], dtype=np.uint8)).tolist()
    [0.0, 0.2, 1.0]
    """
    arr = v.as_array(img, "img", ndim=(1, 2, 3), dtype_kind="buf")
    if arr.dtype.kind == "u":
        return arr.astype(np.float64) / np.iinfo(arr.dtype).max
    return arr.astype(np.float64)


def as_ubyte(img) -> np.ndarray:
    """Float grey levels in [0, 1] as uint8 codes 0..255 (rounded; values outside are an error).

    Ballard & Brown §2.2.1.

    Examples
    --------
    >>> as_ubyte([0.0, 0.2, 1.0]).tolist()
    [0, 51, 255]
    """
    arr = v.as_float_array(img, "img", ndim=(1, 2, 3))
    if arr.min() < 0 or arr.max() > 1:
        raise ValueError(f"`img` must lie in [0, 1], got values in [{arr.min():g}, {arr.max():g}]")
    return np.round(arr * 255).astype(np.uint8)


def rect(x):
    """The rect function of Table 2.2: 1 for |x| < 1/2, 1/2 at |x| = 1/2, else 0.

    The midpoint value at the jumps makes sampled transforms converge fastest (and is the
    value the inverse Fourier transform returns there).

    Ballard & Brown §2.2.4, Table 2.2.

    Examples
    --------
    >>> rect([-1.0, -0.5, 0.0, 0.5]).tolist()
    [0.0, 0.5, 1.0, 0.5]
    """
    x = np.abs(v.as_float_array(x, "x", nonempty=False))
    return np.where(x < 0.5, 1.0, np.where(x == 0.5, 0.5, 0.0))


def tri(x):
    """The triangle function of Table 2.2: 1 - |x| for |x| <= 1, else 0 (rect * rect).

    Ballard & Brown §2.2.4, Table 2.2.

    Examples
    --------
    >>> tri([-1.5, -0.5, 0.0, 0.25]).tolist()
    [0.0, 0.5, 1.0, 0.75]
    """
    x = np.abs(v.as_float_array(x, "x", nonempty=False))
    return np.clip(1.0 - x, 0.0, None)



def tri_of_width(half_width: float):
    """The triangle tri(u / W) of half-width W, as a function of u (a spectrum to pass on).

    It is the transform of W sinc^2(W x) (Table 2.2, with the similarity theorem), the
    band-limited spectrum of Fig. 2.15.

    Ballard & Brown §2.2.4, Table 2.2; §2.2.6, Fig. 2.15.

    Examples
    --------
    >>> F = tri_of_width(0.8)
    >>> F([-1.0, -0.4, 0.0, 0.2]).tolist()
    [0.0, 0.5, 1.0, 0.75]
    """
    width = v.positive(half_width, "half_width")

    def triangle(u):
        return tri(np.asarray(u, dtype=float) / width)

    return triangle


def cosines(offset: float, amplitudes, frequencies, phases):
    """The function x -> offset + sum_k a_k cos(2 pi u_k x + phi_k): a band-limited 1-D image.

    Ballard & Brown §2.2.6, Fig. 2.14 (a one-dimensional image to sample).

    Examples
    --------
    >>> f = cosines(0.5, [0.25], [1.0], [0.0])
    >>> np.round(f([0.0, 0.25, 0.5]), 12).tolist()
    [0.75, 0.5, 0.25]
    """
    offset = v.number(offset, "offset")
    a = v.as_float_array(amplitudes, "amplitudes", ndim=1)
    u = v.as_float_array(frequencies, "frequencies", shape=a.shape)
    phi = v.as_float_array(phases, "phases", shape=a.shape)

    def signal(x):
        x = np.asarray(x, dtype=float)
        return offset + np.sum(a * np.cos(2 * np.pi * u * x[..., None] + phi), axis=-1)

    return signal


def plane_wave(ux: float, uy: float, phase: float = 0.0):
    """The image function (x, y) -> cos(2 pi (ux x + uy y) + phase): ux cycles per unit along
    x, uy along y.

    Ballard & Brown §2.2.1 (an image function to sample), §2.2.4 (a single spatial frequency).

    Examples
    --------
    >>> f = plane_wave(0.25, 0.0)
    >>> np.round(f(np.array([0.0, 1.0, 2.0]), 0.0), 12).tolist()
    [1.0, 0.0, -1.0]
    """
    ux = v.number(ux, "ux")
    uy = v.number(uy, "uy")
    phase = v.number(phase, "phase")

    def wave(x, y):
        return np.cos(2 * np.pi * (ux * np.asarray(x, float) + uy * np.asarray(y, float)) + phase)

    return wave

def step(x):
    """The unit step of Table 2.2: 1 for x > 0, 1/2 at 0, 0 for x < 0.

    Ballard & Brown §2.2.4, Table 2.2.

    Examples
    --------
    >>> step([-1.0, 0.0, 2.0]).tolist()
    [0.0, 0.5, 1.0]
    """
    x = v.as_float_array(x, "x", nonempty=False)
    return np.where(x > 0, 1.0, np.where(x == 0, 0.5, 0.0))


def delta_n(x, n: float):
    """The pulse delta_n(x) of (2.2): n for |x| < 1/(2n), else 0 (unit area, width 1/n).

    As n -> inf these pulses define the delta function of (2.1).

    Ballard & Brown §2.2.1, Eq. (2.2).

    Examples
    --------
    >>> delta_n([-0.3, 0.0, 0.2], 2).tolist()
    [0.0, 2.0, 2.0]
    """
    x = v.as_float_array(x, "x", nonempty=False)
    n = v.positive(n, "n")
    return np.where(np.abs(x) < 1 / (2 * n), n, 0.0)


def sift(f, a: float, n: float, num: int = 10001) -> float:
    """The sifting integral of a delta sequence: the integral of f(x) delta_n(x - a) dx.

    It equals the mean of f over [a - 1/(2n), a + 1/(2n)] and tends to f(a) (2.3) as n grows.

    Parameters
    ----------
    f : callable
        A vectorised function of x.
    a : float
        Where the pulse sits.
    n : float
        Pulse index (height n, width 1/n).
    num : int
        Points of the midpoint rule over the pulse.

    Notes
    -----
    For a smooth f the error is f''(a)/(24 n^2) + O(n^-4) (:func:`sift_error_bound`); for
    f = cos(2 pi k x) the integral is exactly cos(2 pi k a) sinc(k/n).

    Ballard & Brown §2.2.1, Eqs. (2.2), (2.3).

    Examples
    --------
    >>> round(sift(lambda x: x ** 2, 1.0, 10), 6)  # 1 + 1/(12 n^2)
    1.000833
    """
    if not callable(f):
        raise TypeError(f"`f` must be a function of x, got {v.describe(f)}")
    a = v.number(a, "a")
    n = v.positive(n, "n")
    num = v.integer(num, "num", min=1)
    width = 1.0 / n
    x = a - width / 2 + (np.arange(num) + 0.5) * width / num
    return float(np.mean(np.asarray(f(x), dtype=float)))


def sift_error_bound(second_derivative: float, n: float) -> float:
    """Leading error of the sifting integral, f''(a) / (24 n^2).

    Ballard & Brown §2.2.1, Eq. (2.3).

    Examples
    --------
    >>> round(sift_error_bound(2.0, 10), 12)
    0.000833333333
    """
    return v.number(second_derivative, "second_derivative") / (24 * v.positive(n, "n") ** 2)

"""Filtering in the frequency domain (§2.2.4, Fig. 2.5) and the camera as a linear system.

Frequencies are in cycles per pixel, laid out as ``numpy.fft.fftfreq`` (DC at index 0; axis 0 is
v, axis 1 is u); :func:`power_spectrum` recentres them for display. The filters multiply the
image's DFT by a real, radially symmetric transfer function H(rho), so they are periodic
(circular) filters: the image is treated as one period of a periodic pattern.

A point-spread function (PSF) is the image of a point; a linear shift-invariant camera forms
``image = PSF * ideal image`` (:func:`blur`).

Ballard & Brown §2.2.4, Fig. 2.5 and the convolution theorem.
"""
from __future__ import annotations

import numpy as np
from scipy import special

from .. import _validate as v
from .transform import convolve

__all__ = ["radial_frequency", "power_spectrum", "transfer_function", "lowpass", "highpass",
           "high_emphasis", "gaussian_psf", "airy_psf", "blur", "orientation_energy"]

KINDS = ("gaussian", "ideal", "butterworth")


def _shape(shape):
    return v.pair(tuple(shape), "shape", kind=lambda x, n: v.integer(x, n, min=1))


def radial_frequency(shape) -> np.ndarray:
    """rho = sqrt(u^2 + v^2) in cycles/pixel for every DFT bin of an image of `shape`.

    Ballard & Brown §2.2.4, Fig. 2.5 (polar coordinates (rho, theta) of the caption).

    Examples
    --------
    >>> radial_frequency((1, 4)).tolist()
    [[0.0, 0.25, 0.5, 0.25]]
    """
    rows, cols = _shape(shape)
    return np.hypot(np.fft.fftfreq(rows)[:, None], np.fft.fftfreq(cols)[None, :])


def power_spectrum(img, log: bool = True, shift: bool = True) -> np.ndarray:
    """|F(u, v)|^2 of an image, as log(1 + |F|^2) with DC at the centre by default.

    Notes
    -----
    Fig. 2.5's caption calls the log square modulus "the power spectrum"; strictly the
    figure shows its logarithm, which is what `log=True` returns. For a real image
    P(u, v) = P(-u, -v).

    Ballard & Brown §2.2.4, Fig. 2.5.

    Examples
    --------
    >>> power_spectrum(np.ones((2, 2)), log=False, shift=False).tolist()
    [[16.0, 0.0], [0.0, 0.0]]
    """
    img = v.as_image(img, "img")
    v.boolean(log, "log")
    v.boolean(shift, "shift")
    p = np.abs(np.fft.fft2(img)) ** 2
    if shift:
        p = np.fft.fftshift(p)
    return np.log1p(p) if log else p


def transfer_function(shape, cutoff: float = 0.05, kind: str = "gaussian",
                      order: int = 2) -> np.ndarray:
    """A low-pass transfer function H_low(rho) on the DFT grid of `shape`.

    Parameters
    ----------
    shape : (int, int)
    cutoff : float
        In cycles/pixel, in (0, 0.75].
    kind : {'gaussian', 'ideal', 'butterworth'}
        'gaussian': exp(-rho^2 / (2 cutoff^2)), the transform of a Gaussian of spatial
        sigma = 1 / (2 pi cutoff); 'ideal': 1 for rho <= cutoff, else 0 (rings in space);
        'butterworth': 1 / (1 + (rho/cutoff)^(2 order)).
    order : int
        Butterworth order.

    Ballard & Brown §2.2.4, Fig. 2.5.

    Examples
    --------
    >>> transfer_function((1, 4), 0.25, "ideal").tolist()
    [[1.0, 1.0, 0.0, 1.0]]
    """
    v.choice(kind, "kind", KINDS)
    cutoff = v.in_range(cutoff, "cutoff", 0, 0.75, lo_open=True)
    order = v.integer(order, "order", min=1)
    rho = radial_frequency(shape)
    if kind == "gaussian":
        return np.exp(-rho ** 2 / (2 * cutoff ** 2))
    if kind == "ideal":
        return (rho <= cutoff).astype(float)
    return 1.0 / (1.0 + (rho / cutoff) ** (2 * order))


def _apply(img, h):
    return np.fft.ifft2(np.fft.fft2(img) * h).real


def lowpass(img, cutoff: float = 0.05, kind: str = "gaussian", order: int = 2) -> np.ndarray:
    """Keep the low spatial frequencies: multiply the DFT by H_low and transform back.

    Low frequencies carry the slowly varying grey levels; removing the high ones blurs edges.
    The Gaussian kind equals ``scipy.ndimage.fourier_gaussian`` with sigma = 1/(2 pi cutoff).

    Ballard & Brown §2.2.4, Fig. 2.5(c).

    Examples
    --------
    >>> img = np.arange(16.0).reshape(4, 4)
    >>> round(float(lowpass(img, 0.1).mean()), 12) == round(float(img.mean()), 12)
    True
    """
    img = v.as_image(img, "img")
    return _apply(img, transfer_function(img.shape, cutoff, kind, order))


def highpass(img, cutoff: float = 0.05, kind: str = "gaussian", order: int = 2) -> np.ndarray:
    """Keep the high spatial frequencies: H = 1 - H_low (the mean becomes 0).

    Ballard & Brown §2.2.4, Fig. 2.5.

    Examples
    --------
    >>> abs(float(highpass(np.arange(16.0).reshape(4, 4)).mean())) < 1e-12
    True
    """
    img = v.as_image(img, "img")
    return _apply(img, 1.0 - transfer_function(img.shape, cutoff, kind, order))


def high_emphasis(img, cutoff: float = 0.05, k: float = 3.0, kind: str = "gaussian",
                  order: int = 2) -> np.ndarray:
    """Boost the high frequencies while keeping the rest: H = 1 + k (1 - H_low).

    Ballard & Brown §2.2.4, Fig. 2.5(b) ("filtered to enhance high spatial frequencies").

    Examples
    --------
    >>> np.allclose(high_emphasis(np.ones((4, 4))), 1)
    True
    """
    img = v.as_image(img, "img")
    k = v.positive(k, "k", strict=False)
    return _apply(img, 1.0 + k * (1.0 - transfer_function(img.shape, cutoff, kind, order)))


def gaussian_psf(size: int, sigma: float) -> np.ndarray:
    """A sampled 2-D Gaussian point-spread function of unit sum, ``(size, size)``, size odd.

    The book's "typical point-spread function".

    Ballard & Brown §2.2.4 (the point-spread function).

    Examples
    --------
    >>> psf = gaussian_psf(5, 1.0)
    >>> psf.shape, round(float(psf.sum()), 12), bool(psf[2, 2] == psf.max())
    ((5, 5), 1.0, True)
    """
    size = v.odd(size, "size")
    sigma = v.positive(sigma, "sigma")
    x = np.arange(size) - size // 2
    g = np.exp(-x ** 2 / (2 * sigma ** 2))
    psf = np.outer(g, g)
    return psf / psf.sum()


def airy_psf(size: int, first_zero_radius: float) -> np.ndarray:
    """The diffraction PSF of a circular aperture, [2 J1(kr) / (kr)]^2, of unit sum.

    `first_zero_radius` is the radius (in pixels) of the first dark ring, where kr = 3.8317.
    The book mentions such diffraction rings as part of real PSFs.

    Ballard & Brown §2.2.4 (point-spread functions with diffraction rings).

    Examples
    --------
    >>> psf = airy_psf(21, 4.0)
    >>> bool(psf[10, 10] == psf.max()) and bool(psf[10, 14] < 1e-3 * psf.max())
    True
    """
    size = v.odd(size, "size")
    r0 = v.positive(first_zero_radius, "first_zero_radius")
    y, x = np.mgrid[0:size, 0:size] - size // 2
    kr = special.jn_zeros(1, 1)[0] * np.hypot(x, y) / r0
    with np.errstate(invalid="ignore", divide="ignore"):
        a = np.where(kr == 0, 1.0, 2 * special.j1(kr) / kr)
    psf = a ** 2
    return psf / psf.sum()


def blur(img, psf, mode: str = "same") -> np.ndarray:
    """The image a linear shift-invariant camera forms: PSF * ideal image (convolution).

    Parameters
    ----------
    img : (M, N) array_like
    psf : (P, Q) array_like
        Odd sizes, so the PSF has a centre pixel.
    mode : {'same', 'wrap'}
        'same': zero outside the image (linear convolution, cropped); 'wrap': periodic.

    Ballard & Brown §2.2.4 (image formation as a convolution with the PSF).

    Examples
    --------
    >>> out = blur(np.pad([[1.0]], 2), gaussian_psf(3, 1.0))
    >>> np.allclose(out[1:4, 1:4], gaussian_psf(3, 1.0))
    True
    """
    img = v.as_image(img, "img")
    k = v.as_image(psf, "psf")
    v.choice(mode, "mode", ("same", "wrap"))
    if k.shape[0] % 2 == 0 or k.shape[1] % 2 == 0:
        raise ValueError(f"`psf` must have odd sizes (a centre pixel), got shape {k.shape}")
    if mode == "same":
        return convolve(img, k, mode="same")
    if k.shape[0] > img.shape[0] or k.shape[1] > img.shape[1]:
        raise ValueError(f"`psf` must not be larger than `img` with mode='wrap', got {k.shape}")
    h = convolve(img, k, mode="circular")
    return np.roll(h, (-(k.shape[0] // 2), -(k.shape[1] // 2)), axis=(0, 1))


def orientation_energy(img, n_bins: int = 180, rho_min: float = 0.02, rho_max: float = 0.25):
    """How the image's spectral energy is spread over orientation (0-180 degrees).

    Sums |F|^2 over frequencies with rho_min < rho <= rho_max in bins of the angle of (u, v) with v
    pointing up (so an angle in the spectrum matches the direction on screen). An edge at
    angle a puts its energy at a + 90 degrees; rotating the image rotates the curve.

    Returns
    -------
    angles : (n_bins,) ndarray
        Bin centres in degrees.
    energy : (n_bins,) ndarray
        Fraction of the energy in each bin.

    Ballard & Brown §2.2.4, Fig. 2.5 (the power at (rho, theta)).

    Examples
    --------
    >>> img = np.zeros((64, 64)); img[:, 32:] = 1.0   # a vertical edge
    >>> ang, e = orientation_energy(img, 36)
    >>> float(ang[np.argmax(e)])  # the bin [0, 5) degrees: along the u axis
    2.5
    """
    img = v.as_image(img, "img")
    n_bins = v.integer(n_bins, "n_bins", min=2)
    rho_min = v.positive(rho_min, "rho_min", strict=False)
    rho_max = v.in_range(rho_max, "rho_max", rho_min, 0.75, lo_open=True)
    p = np.abs(np.fft.fft2(img - img.mean())) ** 2
    u = np.fft.fftfreq(img.shape[1])[None, :] * np.ones((img.shape[0], 1))
    vv = -np.fft.fftfreq(img.shape[0])[:, None] * np.ones((1, img.shape[1]))
    ang = np.rad2deg(np.arctan2(vv, u)) % 180
    rho = np.hypot(u, vv)
    keep = (rho > rho_min) & (rho <= rho_max)
    e, edges = np.histogram(ang[keep], bins=n_bins, range=(0, 180), weights=p[keep])
    return (edges[:-1] + edges[1:]) / 2, e / max(e.sum(), 1e-300)

"""Reconstruction in the frequency domain (§2.3.3, Eqs. 2.47-2.51, Fig. 2.29): the Fourier
slice theorem and direct Fourier reconstruction, in the conventions of
:mod:`cvlib.tomography`."""
from __future__ import annotations

import numpy as np
from scipy import interpolate, ndimage

from .. import _validate as v
from .projection import _sino, _square, _theta, radon

__all__ = ["fourier_slice", "direct_fourier"]


def fourier_slice(img, theta_deg: float, pad: int = 2, order: int = 1):
    """Both sides of the Fourier slice theorem at one angle (Fig. 2.29).

    The 1-D transform of the projection at angle theta equals the 2-D transform of f along the
    line through the origin at angle theta: S_theta(w) = F(w cos theta, w sin theta).

    Parameters
    ----------
    img : (N, N) array_like
        Zero outside its inscribed circle.
    theta_deg : float
    pad : int
        Zero-padding factor of the FFTs (x2 makes the interpolated slice accurate).
    order : int
        Spline order for sampling the 2-D DFT along the line.

    Returns
    -------
    omega : (P,) ndarray
        Frequencies in cycles/pixel, centred.
    projection_ft : (P,) complex ndarray
        DFT of the padded projection, centred.
    central_section : (P,) complex ndarray
        The padded 2-D DFT sampled along the line.

    Notes
    -----
    The book's (2.47) and (2.49) print the forward kernel with exp(+j2pi...), while (2.20) and
    (2.51) use exp(-j2pi...); -j is used throughout. (2.51) writes u where omega is meant,
    and "consider y = 0" means theta = 0 (projection onto the x axis). With y up, v
    (frequency along y) runs opposite to the row index.

    Ballard & Brown §2.3.3, Eqs. (2.47)-(2.51), Fig. 2.29.

    Examples
    --------
    >>> img = np.zeros((32, 32)); img[12:20, 14:18] = 1.0
    >>> w, a, b = fourier_slice(img, 0.0)
    >>> bool(np.allclose(a, b))
    True
    """
    f = _square(img, True)
    th = float(_theta(theta_deg)[0])
    pad = v.integer(pad, "pad", min=1)
    order = v.integer(order, "order", min=0, max=5)
    n = f.shape[0]
    P = pad * n
    lo = P // 2 - n // 2
    fp = np.zeros((P, P))
    fp[lo:lo + n, lo:lo + n] = f              # centre pixel N//2 lands on P//2
    proj = radon(f, [np.rad2deg(th)])[:, 0]
    pp = np.zeros(P)
    pp[lo:lo + n] = proj
    S = np.fft.fftshift(np.fft.fft(np.fft.ifftshift(pp)))
    F2 = np.fft.fftshift(np.fft.fft2(np.fft.ifftshift(fp)))
    omega = (np.arange(P) - P // 2) / P
    k = np.arange(P) - P // 2                 # frequency index along the line
    col = P // 2 + k * np.cos(th)             # u along columns
    row = P // 2 - k * np.sin(th)             # v up = rows down
    # "grid-wrap" is the DFT's periodicity P ("wrap" has period P - 1: at 90 and 180 degrees the
    # -0.5 cycles/pixel sample would be read one bin off)
    re = ndimage.map_coordinates(F2.real, [row, col], order=order, mode="grid-wrap")
    im = ndimage.map_coordinates(F2.imag, [row, col], order=order, mode="grid-wrap")
    return omega, S, re + 1j * im


def direct_fourier(sino, theta_deg, output_size=None, pad: int = 2,
                   interp: str = "polar") -> np.ndarray:
    """Direct Fourier reconstruction: place the projections' transforms on radial lines of the
    2-D spectrum, interpolate the rest, and invert.

    Steps: (1) zero-pad each projection x`pad` and take its centred FFT; (2) its samples lie
    at (u, v) = w (cos theta, sin theta) (the slice theorem); (3) interpolate them onto the
    Cartesian DFT grid; (4) inverse 2-D FFT, real part, crop.

    Parameters
    ----------
    interp : {'polar', 'griddata'}
        'polar': bilinear interpolation in (w, theta) at each grid point's polar coordinates
        (needs angles evenly spaced over [0, 180); fast); 'griddata': linear interpolation over
        a triangulation of the polar samples (``scipy.interpolate.griddata``; any angles, slow).
        Outside the sampled disc the spectrum is set to 0.

    Ballard & Brown §2.3.3 ("Fourier Algorithms", the last paragraph), Fig. 2.29.

    Examples
    --------
    >>> img = np.zeros((33, 33)); img[12:20, 14:22] = 1.0
    >>> th = np.arange(0.0, 180.0, 2.0)
    >>> rec = direct_fourier(radon(img, th), th)
    >>> bool(np.corrcoef(rec.ravel(), img.ravel())[0, 1] > 0.9)
    True
    """
    g, th = _sino(sino, theta_deg)
    pad = v.integer(pad, "pad", min=1)
    v.choice(interp, "interp", ("polar", "griddata"))
    n_det = g.shape[0]
    size = n_det if output_size is None else v.integer(output_size, "output_size", min=1)
    P = pad * n_det
    lo = P // 2 - n_det // 2                   # detector centre on P//2
    gp = np.zeros((P, th.size))
    gp[lo:lo + n_det] = g
    S = np.fft.fftshift(np.fft.fft(np.fft.ifftshift(gp, axes=0), axis=0), axes=0)
    grid_v, grid_u = np.mgrid[0:P, 0:P] - P // 2
    grid_v = -grid_v                            # rows go down, v goes up
    if interp == "polar":
        step = np.pi / th.size
        if th.size < 2 or not np.allclose(np.diff(th), step) or not np.isclose(th[0] % step, 0):
            raise ValueError("interp='polar' needs `theta_deg` evenly spaced over [0, 180) "
                             "starting at a multiple of the spacing; use interp='griddata'")
        phi = np.arctan2(grid_v, grid_u)
        radius = np.hypot(grid_u, grid_v) * np.where(phi < 0, -1.0, 1.0)
        phi = np.where(phi < 0, phi + np.pi, phi) - th[0]
        flipped = S[(P - np.arange(P)) % P, :1]   # theta_0 + pi: the column at radius -w
        ext = np.concatenate([S, flipped], axis=1)
        coords = [radius + P // 2, phi / step]
        re = ndimage.map_coordinates(ext.real, coords, order=1, mode="constant", cval=0.0)
        im = ndimage.map_coordinates(ext.imag, coords, order=1, mode="constant", cval=0.0)
        inside = np.abs(radius) <= P // 2 - 1
        F = np.where(inside, re + 1j * im, 0.0)
    else:
        k = (np.arange(P) - P // 2)[:, None]
        pts = np.column_stack([(k * np.cos(th)[None, :]).ravel(),
                               (k * np.sin(th)[None, :]).ravel()])
        re = interpolate.griddata(pts, S.real.ravel(), (grid_u, grid_v), method="linear",
                                  fill_value=0.0)
        im = interpolate.griddata(pts, S.imag.ravel(), (grid_u, grid_v), method="linear",
                                  fill_value=0.0)
        F = re + 1j * im
    f = np.fft.fftshift(np.fft.ifft2(np.fft.ifftshift(F))).real
    c0 = P // 2 - size // 2
    return f[c0:c0 + size, c0:c0 + size]



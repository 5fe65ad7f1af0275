"""Filtered back-projection (§2.3.3, Eqs. 2.52-2.55, Fig. 2.30): the book's filter, the
Ram-Lak and Shepp-Logan kernels, and the reconstruction, in the conventions of
:mod:`cvlib.tomography`."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .projection import _theta, backproject, radon  # (radon: the examples)

__all__ = ["book_filter", "book_filter_kernel", "ramlak_kernel", "shepp_logan_kernel",
           "filter_projections", "fbp", "compare"]


def book_filter(omega, omega_m: float) -> np.ndarray:
    """The book's filter (Fig. 2.30): H(w) = w_m - w_m Lambda(w / w_m), a constant minus a
    triangle; it equals |w| inside the band |w| <= w_m, where the data live.

    Ballard & Brown §2.3.3, Eq. (2.54), Fig. 2.30.

    Examples
    --------
    >>> book_filter([-0.5, 0.0, 0.25, 1.0], 0.5).tolist()
    [0.5, 0.0, 0.25, 0.5]
    """
    w = v.as_float_array(omega, "omega")
    wm = v.positive(omega_m, "omega_m")
    return wm - wm * np.clip(1 - np.abs(w) / wm, 0, None)


def book_filter_kernel(n: int, tau: float = 1.0) -> np.ndarray:
    """Taps h[-n..n] of the book's filter sampled at the detector spacing tau.

    h(x) = w_m delta(x) - w_m^2 sinc^2(w_m x) with w_m = 1/(2 tau); the delta is sampled as
    delta[k]/tau. The taps equal the Ram-Lak kernel exactly (:func:`ramlak_kernel`).

    Notes
    -----
    The printed (2.55), f = integral of [f_theta(x') - f_theta(x') w_m sinc^2(w_m x')] dtheta,
    multiplies where it must convolve and drops the overall factor w_m; the correct filtered
    projection is q_theta = w_m g_theta - w_m^2 (g_theta * sinc^2(w_m .)), back-projected at
    x' = x cos theta + y sin theta.

    Ballard & Brown §2.3.3, Eqs. (2.52)-(2.55), Fig. 2.30.

    Examples
    --------
    >>> (np.round(book_filter_kernel(2), 6) + 0.0).tolist()
    [0.0, -0.101321, 0.25, -0.101321, 0.0]
    """
    n = v.integer(n, "n", min=0)
    tau = v.positive(tau, "tau")
    wm = 1 / (2 * tau)
    k = np.arange(-n, n + 1)
    return np.where(k == 0, wm / tau, 0.0) - wm ** 2 * np.sinc(wm * k * tau) ** 2


def ramlak_kernel(n: int, tau: float = 1.0) -> np.ndarray:
    """The Ram-Lak (ramp) kernel: 1/(4 tau^2) at 0, 0 at even k, -1/(pi k tau)^2 at odd k.

    Ballard & Brown §2.3.3 ("The Convolution Method").

    Examples
    --------
    >>> ramlak_kernel(1).round(6).tolist()
    [-0.101321, 0.25, -0.101321]
    """
    n = v.integer(n, "n", min=0)
    tau = v.positive(tau, "tau")
    k = np.arange(-n, n + 1)
    with np.errstate(divide="ignore"):
        odd = -1 / (np.pi * k * tau) ** 2
    return np.where(k == 0, 1 / (4 * tau ** 2), np.where(k % 2 == 1, odd, 0.0))


def shepp_logan_kernel(n: int, tau: float = 1.0) -> np.ndarray:
    """The Shepp-Logan kernel, -2 / (pi^2 tau^2 (4k^2 - 1)): a ramp rolled off by a sinc.

    Ballard & Brown §2.3.3 ("The Convolution Method", a common alternative kernel).

    Examples
    --------
    >>> shepp_logan_kernel(1).round(6).tolist()
    [-0.067547, 0.202642, -0.067547]
    """
    n = v.integer(n, "n", min=0)
    tau = v.positive(tau, "tau")
    k = np.arange(-n, n + 1)
    return -2 / (np.pi ** 2 * tau ** 2 * (4 * k ** 2 - 1))


_KERNELS = {"book": book_filter_kernel, "ramlak": ramlak_kernel, "shepp-logan": shepp_logan_kernel}


def filter_projections(sino, kernel: str = "book", tau: float = 1.0) -> np.ndarray:
    """Convolve every projection with a reconstruction kernel (times tau): q = g * h.

    Each projection is zero-padded to P >= 2 n_det (a power of two), so the FFT product is an
    exact linear convolution with the kernel's taps |k| < P/2.

    Ballard & Brown §2.3.3 ("The Convolution Method"), Eqs. (2.54), (2.55).

    Examples
    --------
    >>> q = filter_projections(np.ones((8, 1)))
    >>> q.shape
    (8, 1)
    """
    g = v.as_float_array(sino, "sino", ndim=2)
    v.choice(kernel, "kernel", _KERNELS)
    tau = v.positive(tau, "tau")
    n_det = g.shape[0]
    P = int(2 ** np.ceil(np.log2(2 * n_det)))
    taps = _KERNELS[kernel](P // 2, tau)[:-1]            # k = -P/2 .. P/2 - 1
    h = np.fft.ifftshift(taps)                            # index 0 <-> k = 0
    G = np.fft.fft(g, P, axis=0)
    return np.fft.ifft(G * np.fft.fft(h)[:, None], axis=0).real[:n_det] * tau


def fbp(sino, theta_deg, output_size=None, kernel: str = "book", tau: float = 1.0):
    """Filtered back-projection, the convolution method: filter each projection, then
    back-project with weight pi / n_angles.

    f(x, y) = integral_0^pi q_theta(x cos theta + y sin theta) d theta, q_theta = g_theta * h,
    H(w) = |w| in band: the deconvolution of the summation method's 1/r blur, done on the
    projections before back-projecting them.

    Ballard & Brown §2.3.3 ("The Convolution Method"), Eqs. (2.52)-(2.55), Fig. 2.30.

    Examples
    --------
    >>> img = np.zeros((33, 33)); img[14:19, 12:21] = 1.0
    >>> th = np.arange(180.0)
    >>> rec = fbp(radon(img, th), th)
    >>> bool(abs(rec[16, 16] - 1) < 0.1)
    True
    """
    return backproject(filter_projections(sino, kernel, tau), theta_deg, output_size)


def compare(recon, truth, circle: bool = True) -> dict:
    """Reconstruction error against the true image (inside the inscribed circle by default).

    Returns
    -------
    dict
        ``rmse``, ``correlation``, and the least-squares ``scale`` fitted from recon to truth.

    Ballard & Brown §2.3.3 (reconstruction quality).

    Examples
    --------
    >>> compare(2 * np.eye(4), np.eye(4), circle=False)["scale"]
    0.5
    """
    r = v.as_image(recon, "recon")
    t = v.as_image(truth, "truth")
    v.same_shape(("recon", r), ("truth", t))
    mask = np.ones(r.shape, bool)
    if v.boolean(circle, "circle"):
        n = r.shape[0]
        y, x = np.mgrid[0:r.shape[0], 0:r.shape[1]] - n // 2
        mask = x ** 2 + y ** 2 <= (n // 2) ** 2
    a, b = r[mask], t[mask]
    scale = float(a @ b / (a @ a)) if a @ a > 0 else 0.0
    return {"rmse": float(np.sqrt(np.mean((a - b) ** 2))),
            "correlation": float(np.corrcoef(a, b)[0, 1]), "scale": scale}

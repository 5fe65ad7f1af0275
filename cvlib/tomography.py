"""Reconstruction from projections (§2.3.3): the Radon transform, back-projection (summation),
the Fourier slice theorem, direct Fourier reconstruction and filtered back-projection.

Conventions (those of ``skimage.transform.radon``, so results compare directly): a square
image of side N has its centre at pixel (N//2, N//2); image coordinates are x = col - N//2
(right) and y = N//2 - row (up). The projection at angle theta integrates along the direction
(-sin theta, cos theta) and is indexed by s = x cos theta + y sin theta at detector bin
N//2 + s. A sinogram is ``(n_det, n_angles)``, angles in degrees (``theta_deg``).
With ``circle=True`` the image must vanish outside its inscribed circle.

Ballard & Brown §2.3.3, Eqs. (2.47)-(2.55), Figs. 2.28-2.30.
"""
from __future__ import annotations

import numpy as np
from scipy import interpolate, ndimage

from . import _validate as v

__all__ = ["radon", "backproject", "fourier_slice", "direct_fourier", "book_filter",
           "book_filter_kernel", "ramlak_kernel", "shepp_logan_kernel", "filter_projections",
           "fbp", "compare"]


def _theta(theta_deg):
    return np.deg2rad(v.as_float_array(np.atleast_1d(theta_deg), "theta_deg", ndim=1))


def _square(img, circle):
    f = v.as_image(img, "img")
    if f.shape[0] != f.shape[1]:
        raise ValueError(f"`img` must be square, got shape {f.shape}")
    v.boolean(circle, "circle")
    n = f.shape[0]
    if circle:
        y, x = np.mgrid[0:n, 0:n] - n // 2
        outside = x ** 2 + y ** 2 > (n // 2) ** 2
        if np.abs(f[outside]).max(initial=0) > 1e-9 * max(np.abs(f).max(), 1e-300):
            raise ValueError("`img` must be zero outside its inscribed circle with circle=True "
                             "(or use circle=False)")
    else:
        side = int(np.ceil(n * np.sqrt(2)))
        lo = side // 2 - n // 2      # the image centre n // 2 onto the rotation centre side // 2
        f = np.pad(f, ((lo, side - n - lo), (lo, side - n - lo)))
    return f


def radon(img, theta_deg=np.arange(180.0), circle: bool = True) -> np.ndarray:
    """Parallel-beam projections g_theta(s) = integral of f along each ray (Fig. 2.28).

    Parameters
    ----------
    img : (N, N) array_like
    theta_deg : (A,) array_like
        Projection angles in degrees. The early scanners took 180 projections 1 degree apart,
        each of 160 ray sums.
    circle : bool
        The image is zero outside its inscribed circle (detector length N); otherwise it is
        padded to its diagonal.

    Returns
    -------
    (n_det, A) ndarray

    Notes
    -----
    For each angle, the image is sampled (bilinearly) at the points of every ray,
    (x, y) = s (cos theta, sin theta) + t (-sin theta, cos theta), and the samples are summed
    over t: the book's g(x') = integral f dy' with x' = R_theta x. theta = 0 gives the column
    sums, theta = 90 the row sums from the bottom row up.

    One resampled (rotated) image serves two angles: the sample of ray s, position t at
    theta + 90 degrees is the sample of ray -t, position s at theta, so summing the rotated
    image along its rows gives g_theta and along its columns (read from the other end) gives
    g_theta+90. For the usual 180 angles 1 degree apart that halves the interpolations; an
    angle whose partner theta + 90 is not in `theta_deg` gets a rotation of its own. The image
    is padded by one zero pixel, so that a sample near the border falls off to zero (ndimage's
    'constant' mode returns 0 for any point outside the array, a step that would make the two
    routes differ by round-off on an image that is non-zero on its border).

    Ballard & Brown §2.3.3, Fig. 2.28.

    Examples
    --------
    >>> img = np.zeros((5, 5)); img[2, 3] = 1.0
    >>> radon(img, [0.0, 90.0])[:, 0].tolist(), radon(img, [90.0])[:, 0].tolist()
    ([0.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 0.0, 0.0])
    """
    f = np.pad(_square(img, circle), 1)
    deg = v.as_float_array(np.atleast_1d(theta_deg), "theta_deg", ndim=1)
    n = f.shape[0] - 2
    c = n // 2
    out = np.empty((n, deg.size))
    waiting = {}                                # angle -> the columns still to compute
    for k, d in enumerate(deg):
        waiting.setdefault(d, []).append(k)
    for k, d in enumerate(deg):
        if k not in waiting[d]:
            continue                            # done as the partner of d - 90
        waiting[d].remove(k)
        partner = waiting.get(d + 90.0)
        # ray s = i - c, sample t = j - c; rows 0..2c when the partner needs ray s = c too
        vals = _rotated(f, np.deg2rad(d), 2 * c + 1 if partner else n)
        out[:, k] = vals[:n].sum(axis=1)
        if partner:
            # theta + 90: ray s, sample t is ray -t, sample s of theta (row c - t, column c + s)
            out[:, partner.pop(0)] = vals[2 * c + 1 - n:].sum(axis=0)
    return out


def _rotated(f, a, rows):
    """The zero-padded image `f` sampled bilinearly at ray s = i - c, position t = j - c of
    angle `a` (radians), for i < `rows`: (x, y) = s (cos, sin) + t (-sin, cos), at (row, col) =
    (c - y, c + x) + 1 (the padding), an affine map of (i, j) that ndimage applies itself."""
    n = f.shape[1] - 2
    c = n // 2
    cos_a, sin_a = np.cos(a), np.sin(a)
    rot = np.array([[-sin_a, -cos_a], [cos_a, -sin_a]])
    offset = np.array([c, c]) - rot @ np.array([c, c]) + 1
    return ndimage.affine_transform(f, rot, offset, output_shape=(rows, n), order=1,
                                    mode="constant", cval=0.0)


def _sino(sino, theta_deg):
    g = v.as_float_array(sino, "sino", ndim=2)
    th = _theta(theta_deg)
    if th.size != g.shape[1]:
        raise ValueError(f"`theta_deg` must have one angle per sinogram column ({g.shape[1]}), "
                         f"got {th.size}")
    return g, th


def backproject(sino, theta_deg, output_size=None, normalize: str = "continuous") -> np.ndarray:
    """The summation method: spread every ray sum back over the cells along its ray.

    Parameters
    ----------
    sino : (n_det, A) array_like
    theta_deg : (A,) array_like
    output_size : int, optional
        Side of the reconstruction (default n_det).
    normalize : {'continuous', 'book'}
        'continuous': sum over angles times pi / A, the discrete form of the integral over
        theta in [0, pi) (scale-compatible with filtered back-projection); 'book': each cell on
        a ray gets g / N_cells, with N_cells the ray's chord length through the circle of
        radius n_det/2 (the book's "incremented by g/N").

    Notes
    -----
    Steps: for every angle, s = x cos theta + y sin theta for every pixel, linear
    interpolation of g_theta at s, accumulate. Without filtering the result is f blurred by a
    point-spread function proportional to 1/r.

    Ballard & Brown §2.3.3 ("The Summation Method").

    Examples
    --------
    >>> g = np.zeros((5, 2)); g[2] = 1.0
    >>> np.round(backproject(g, [0.0, 90.0]) * 2 / np.pi, 12)[2].tolist()
    [1.0, 1.0, 2.0, 1.0, 1.0]
    """
    g, th = _sino(sino, theta_deg)
    v.choice(normalize, "normalize", ("continuous", "book"))
    n_det = g.shape[0]
    size = n_det if output_size is None else v.integer(output_size, "output_size", min=1)
    c = size // 2
    y, x = c - np.mgrid[0:size, 0:size][0], np.mgrid[0:size, 0:size][1] - c
    det = np.arange(n_det) - n_det // 2
    if normalize == "book":
        radius = n_det / 2
        g = g / np.maximum(2 * np.sqrt(np.clip(radius ** 2 - det[:, None] ** 2, 0, None)), 1.0)
    out = np.zeros((size, size))
    for k, a in enumerate(th):
        s = x * np.cos(a) + y * np.sin(a)
        out += np.interp(s, det, g[:, k], left=0.0, right=0.0)
    return out * (np.pi / th.size if normalize == "continuous" else 1.0)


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

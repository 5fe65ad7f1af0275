"""Parallel projections and back-projection (§2.3.3, Fig. 2.28, "The Summation Method"), in the
conventions of :mod:`cvlib.tomography` (those of ``skimage.transform.radon``)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .. import _validate as v

__all__ = ["radon", "backproject"]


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



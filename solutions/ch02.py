"""Chapter 2 exercises: image formation (Ballard & Brown, *Computer Vision*, 1982).

One function (or a few) per exercise. Each takes and returns plain data - numbers and numpy
arrays - so that the grader can call it in a separate process. Units are SI (metres) unless a
docstring says otherwise. The notebook ``ch02.ipynb`` beside this file states every exercise,
calls these functions and runs the public self-checks (``cvlib.check("2.1")``).

Exercises whose number is not listed here are not written yet.
"""
import numpy as np


# ---------------------------------------------------------------------------------------------
# Exercise 2.1 - binocular range (Section 2.2.2, Fig. 2.3, Eq. 2.9)
# ---------------------------------------------------------------------------------------------

def disparity(z, f, d):
    """Exercise 2.1: the disparity x'' - x' of a point at depth z seen by two parallel cameras.

    The cameras of Fig. 2.3 have focal length `f` and viewpoints at x = +d and x = -d on the
    plane z = f; both look along -z, so the scene lies at z < 0. A point at depth `z` images at
    x' in the camera at +d and at x'' in the camera at -d; Eq. (2.9) links z to x'' - x'.

    Parameters
    ----------
    z : float or ndarray
        Depth of the point(s), metres (negative: in front of the cameras).
    f : float
        Focal length, metres.
    d : float
        Half the baseline, metres (the baseline is 2d).

    Returns
    -------
    float or ndarray, shaped like `z`
        The disparity x'' - x' on the image plane, metres (positive).
    """
    ### BEGIN SOLUTION
    # Subtracting (2.7) from (2.8): (f - z)(x'' - x') = 2 d f.
    return 2.0 * d * f / (f - np.asarray(z, dtype=float))
    ### END SOLUTION


def useful_range(f, d, lp_per_mm):
    """Exercise 2.1: the largest distance -z at which a binocular system still sees depth.

    Depth is perceived only while the disparity is at least the smallest difference the eye can
    resolve. Take that to be one line pair: an eye resolving `lp_per_mm` line pairs per
    millimetre resolves disparities down to 1/lp_per_mm millimetres.

    Parameters
    ----------
    f : float
        Focal length, metres.
    d : float
        Half the baseline, metres.
    lp_per_mm : float
        Resolution of each eye, line pairs per millimetre.

    Returns
    -------
    float
        The useful range -z_max, metres: points farther away than this have a disparity below
        the resolution and cannot be told from points at infinity.
    """
    ### BEGIN SOLUTION
    smallest_disparity = 1e-3 / lp_per_mm  # one line pair, in metres
    # Eq. (2.9) with x'' - x' at its smallest resolvable value gives the farthest depth.
    return 2.0 * d * f / smallest_disparity - f
    ### END SOLUTION


# ---------------------------------------------------------------------------------------------
# Exercise 2.7 - convolution of two Rect functions (Section 2.2.5)
# ---------------------------------------------------------------------------------------------

def rect(x):
    """Rect(x) of Exercise 2.7: 1 on 0 < x < 1 and 0 elsewhere (given; not an exercise)."""
    x = np.asarray(x, dtype=float)
    return ((x > 0) & (x < 1)).astype(float)


def rect_conv_limits(x):
    """Exercise 2.7 (the steps): the limits of the integral that gives (Rect * Rect)(x).

    The convolution is h(x) = integral of Rect(t) Rect(x - t) dt. The integrand is 1 where both
    0 < t < 1 and 0 < x - t < 1, and 0 elsewhere, so h(x) is the length of an interval of t.

    Parameters
    ----------
    x : float or ndarray
        Where to evaluate the convolution.

    Returns
    -------
    (lo, hi) : tuple of two ndarrays shaped like `x`
        The interval lo < t < hi where the integrand is 1. Where the integrand is 0 for every t
        (the two Rects do not overlap), return any pair with hi <= lo.
    """
    x = np.asarray(x, dtype=float)
    ### BEGIN SOLUTION
    # 0 < t < 1 and x - 1 < t < x: the larger lower limit and the smaller upper limit.
    return np.maximum(0.0, x - 1.0), np.minimum(1.0, x)
    ### END SOLUTION


def rect_conv(x):
    """Exercise 2.7: the convolution (Rect * Rect)(x), in closed form.

    Parameters
    ----------
    x : float or ndarray
        Where to evaluate it.

    Returns
    -------
    ndarray shaped like `x`
        h(x) = integral of Rect(t) Rect(x - t) dt.
    """
    ### BEGIN SOLUTION
    lo, hi = rect_conv_limits(x)
    return np.maximum(hi - lo, 0.0)
    ### END SOLUTION


def numeric_rect_conv(dx):
    """Exercise 2.7 (check by computer): the convolution Rect * Rect computed from samples.

    Sample Rect with spacing `dx`, convolve the samples with ``np.convolve`` and scale by `dx`
    (a Riemann sum of the convolution integral), and say at which x each value belongs.

    Parameters
    ----------
    dx : float
        Sample spacing, 0 < dx <= 0.1.

    Returns
    -------
    (x, h) : tuple of two 1-D ndarrays of equal length
        Increasing positions covering at least 0 < x < 2, and the numerical convolution there.
    """
    ### BEGIN SOLUTION
    n = int(round(1.0 / dx))
    samples = rect((np.arange(n) + 0.5) * dx)  # midpoints of n cells covering (0, 1)
    h = np.convolve(samples, samples) * dx
    # sample i sits at (i + 1/2) dx, so output k = i + j sits at (k + 1) dx
    x = (np.arange(h.size) + 1.0) * dx
    return x, h
    ### END SOLUTION

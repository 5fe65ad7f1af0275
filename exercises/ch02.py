# Chapter 2 exercises: the STUDENT version.
# GENERATED from solutions/ch02.py by `cvlib generate`; maintainers edit that
# file, never this one. Students: replace each `raise NotImplementedError(...)` below
# with your code, then run the checks in ch02.ipynb (or cvlib.check("N.M")).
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
    raise NotImplementedError("Exercise 2.1: the disparity x'' - x' of a point at depth z seen by two parallel cameras.")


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
    raise NotImplementedError('Exercise 2.1: the largest distance -z at which a binocular system still sees depth.')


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
    raise NotImplementedError('Exercise 2.7 (the steps): the limits of the integral that gives (Rect * Rect)(x).')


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
    raise NotImplementedError('Exercise 2.7: the convolution (Rect * Rect)(x), in closed form.')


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
    raise NotImplementedError('Exercise 2.7 (check by computer): the convolution Rect * Rect computed from samples.')

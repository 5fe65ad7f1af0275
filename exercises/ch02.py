# Chapter 2 exercises: the STUDENT version.
# GENERATED from solutions/ch02.py by `cvlib generate`; maintainers edit that
# file, never this one. Students: replace each `raise NotImplementedError(...)` below
# with your code, then run the checks in ch02.ipynb (or cvlib.check("N.M")).
"""Chapter 2 exercises: image formation (Ballard & Brown, *Computer Vision*, 1982).

One function (or a few) per exercise. Each takes and returns plain data - numbers and numpy
arrays - so that the grader can call it in a separate process. Units are SI (metres) unless a
docstring says otherwise. The notebook ``ch02.ipynb`` beside this file states every exercise,
calls these functions and runs the public self-checks (``cvlib.check("2.1")``).

Exercises 2.1 and 2.7 were written with the grading machinery; 2.2-2.6, 2.8 and 2.9 with the
Chapter 2 notebooks.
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
# Exercise 2.7 - convolution of two Rect functions (Section 2.2.4)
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


# ---------------------------------------------------------------------------------------------
# Exercise 2.2 - opponent-process colour naming (Section 2.2.5)
# ---------------------------------------------------------------------------------------------

OPPONENT = np.array([[1.0, -2.0, 1.0], [-1.0, -1.0, 2.0], [1.0, 1.0, 1.0]])  # as printed


def opponent(rgb):
    """Exercise 2.2: the opponent-process components (R-G, B-Y, W-Bk) of RGB measurements.

    Use the matrix as the book prints it, [[1, -2, 1], [-1, -1, 2], [1, 1, 1]], applied to
    (R, G, B).

    Parameters
    ----------
    rgb : (3,) or (N, 3) array_like

    Returns
    -------
    ndarray of the same shape
        (R-G, B-Y, W-Bk) for each colour.
    """
    raise NotImplementedError('Exercise 2.2: the opponent-process components (R-G, B-Y, W-Bk) of RGB measurements.')


def name_color(opp):
    """Exercise 2.2: the colour name of one opponent-process triple (R-G, B-Y, W-Bk).

    The naming rule (the book's table of relations is lost; this one reproduces its example):
    if max(|R-G|, |B-Y|) < 0.05 |W-Bk| the colour is 'achromatic'; otherwise, if
    |B-Y| >= |R-G|, it is 'blue' when B-Y > 0 and 'yellow' when B-Y < 0; otherwise it is 'red'
    when R-G > 0 and 'green' when R-G < 0.

    Parameters
    ----------
    opp : (3,) array_like

    Returns
    -------
    str
        One of 'red', 'green', 'blue', 'yellow', 'achromatic'.
    """
    raise NotImplementedError('Exercise 2.2: the colour name of one opponent-process triple (R-G, B-Y, W-Bk).')


def answers_2_2():
    """Exercise 2.2: the perceived colours of RGB (0.2, 0.3, 0.4), (0.2, 0.3, 0) and (7, 4, 1).

    Returns
    -------
    list of three str
        The names, in the order (a), (b), (c).
    """
    raise NotImplementedError('Exercise 2.2: the perceived colours of RGB (0.2, 0.3, 0.4), (0.2, 0.3, 0) and (7, 4, 1).')


# ---------------------------------------------------------------------------------------------
# Exercise 2.3 - hexagonal indexing and Euclidean distance (Section 2.2.6, Fig. 2.11c)
# ---------------------------------------------------------------------------------------------

def hex_to_xy(i, j):
    """Exercise 2.3: the centre (x, y) of the hexagonal cell with indices (i, j).

    Devise your own indexing scheme: every pair of integers (i, j) must name exactly one cell,
    and neighbouring cell centres must be 1 apart (unit spacing).

    Parameters
    ----------
    i, j : int or int ndarray (same shape)

    Returns
    -------
    ndarray of shape (..., 2)
        The centres.
    """
    raise NotImplementedError('Exercise 2.3: the centre (x, y) of the hexagonal cell with indices (i, j).')


def hex_neighbors(i, j):
    """Exercise 2.3: the indices of the six cells that share an edge with cell (i, j).

    Returns
    -------
    int ndarray of shape (6, 2)
        One (i, j) pair per row.
    """
    raise NotImplementedError('Exercise 2.3: the indices of the six cells that share an edge with cell (i, j).')


def hex_distance(a, b):
    """Exercise 2.3: the Euclidean distance between the centres of cells a = (i1, j1) and
    b = (i2, j2), computed from the indices.

    Parameters
    ----------
    a, b : array_like of shape (2,) or (N, 2)

    Returns
    -------
    float or ndarray of shape (N,)
    """
    raise NotImplementedError('Exercise 2.3: the Euclidean distance between the centres of cells a = (i1, j1) and')


# ---------------------------------------------------------------------------------------------
# Exercise 2.4 - sampling a cosine at its own frequency (Section 2.2.6, Eqs. 2.44-2.46)
# ---------------------------------------------------------------------------------------------

def reconstruct_periodic(samples, n_out):
    """Exercise 2.4: ideal (band-limited) reconstruction of one period of a periodic signal.

    `samples` are n equally spaced samples covering exactly one period; return `n_out`
    equally spaced values over the same period, starting at the same point, of the
    trigonometric polynomial of lowest frequencies through the samples (the ideal low-pass
    reconstruction of Eq. 2.46 for a periodic image). For even n, split the Nyquist component
    equally between +n/2 and -n/2.

    Parameters
    ----------
    samples : (n,) array_like
    n_out : int, >= n

    Returns
    -------
    (n_out,) ndarray
    """
    raise NotImplementedError('Exercise 2.4: ideal (band-limited) reconstruction of one period of a periodic signal.')


def reconstructed_cosine(x, u0, x_offset):
    """Exercise 2.4: what ideal reconstruction gives for f(x) = cos(2 pi u0 x) sampled at the
    rate u_s = u0, the samples taken at x_offset + n / u0.

    Returns
    -------
    ndarray shaped like `x`
        The reconstructed function at `x` (found with the graphical method of §2.2.6).
    """
    raise NotImplementedError('Exercise 2.4: what ideal reconstruction gives for f(x) = cos(2 pi u0 x) sampled at the')


def is_reconstruction_original_2_4():
    """Exercise 2.4: is the reconstruction equal to the original image? (True or False)"""
    raise NotImplementedError('Exercise 2.4: is the reconstruction equal to the original image? (True or False)')


# Exercise 2.4, written part (graded by hand): with the graphical method of §2.2.6, what does
# ideal reconstruction give, and is it the original?
ANSWER_2_4 = """
Your answer to Exercise 2.4 (in words and equations; graded by hand).
"""


# ---------------------------------------------------------------------------------------------
# Exercise 2.5 - a hexagonally band-limited spectrum (Section 2.2.6)
# ---------------------------------------------------------------------------------------------

def rect_min_rates(rho):
    """Exercise 2.5(a): the smallest sampling frequencies (u_s, v_s) of a rectangular lattice
    that allow a spectrum confined to the regular hexagon of circumradius `rho` (vertices at
    0, 60, ..., 300 degrees) to be recovered: the replicas must not overlap.

    Returns
    -------
    (float, float)
    """
    raise NotImplementedError('Exercise 2.5(a): the smallest sampling frequencies (u_s, v_s) of a rectangular lattice')


def hex_lattice(rho):
    """Exercise 2.5(b): two generating vectors, pi/3 apart, of the sparsest lattice of spectral
    replicas (in the frequency plane) that do not overlap the hexagon of circumradius `rho`.

    Returns
    -------
    (2, 2) ndarray
        One vector (u, v) per row.
    """
    raise NotImplementedError('Exercise 2.5(b): two generating vectors, pi/3 apart, of the sparsest lattice of spectral')


def density_ratio():
    """Exercise 2.5(b): samples needed with the best hexagonal lattice divided by those needed
    with the best rectangular lattice (the ratio of the replica-cell areas)."""
    raise NotImplementedError('Exercise 2.5(b): samples needed with the best hexagonal lattice divided by those needed')


# ---------------------------------------------------------------------------------------------
# Exercise 2.6 - convergent stereo (Section 2.2.2, Fig. 2.3)
# ---------------------------------------------------------------------------------------------

def fixation_depth(f, d, theta):
    """Exercise 2.6(a): the depth z of the point imaged at the origin of both converged cameras.

    The cameras of Fig. 2.3 (viewpoints at x = +d and x = -d on z = f, focal length f) are each
    turned by `theta` about their own viewpoint, in the y = 0 plane, toward the midline.

    Returns
    -------
    float
    """
    raise NotImplementedError('Exercise 2.6(a): the depth z of the point imaged at the origin of both converged cameras.')


def converged_depth(x1, x2, f, d, theta):
    """Exercise 2.6(b): the depth z of a point from its image coordinates in the two converged
    cameras: x1 in the camera at +d (turned toward -x), x2 in the camera at -d (turned
    toward +x), each measured in its own image plane from its own axis.

    Parameters
    ----------
    x1, x2 : float or ndarray

    Returns
    -------
    float or ndarray
    """
    raise NotImplementedError('Exercise 2.6(b): the depth z of a point from its image coordinates in the two converged')


# ---------------------------------------------------------------------------------------------
# Exercise 2.8 - shifted and paired Rects (Section 2.2.4, Tables 2.1 and 2.2)
# ---------------------------------------------------------------------------------------------

def shift_rect(x, a, b):
    """Exercise 2.8(a): (Rect * delta(. - a))(x) for Rect(x) = b on |x| < a, 0 elsewhere.

    Returns
    -------
    ndarray shaped like `x` (any value exactly at the jumps)
    """
    raise NotImplementedError('Exercise 2.8(a): (Rect * delta(. - a))(x) for Rect(x) = b on |x| < a, 0 elsewhere.')


def two_rect_ft(xi, a, b, c):
    """Exercise 2.8(b): the Fourier transform of Rect(x + c) + Rect(x - c), Rect as in (a), at
    frequencies `xi` (convention: F(u) = integral f(x) exp(-j 2 pi u x) dx).

    Returns
    -------
    ndarray shaped like `xi` (real)
    """
    raise NotImplementedError('Exercise 2.8(b): the Fourier transform of Rect(x + c) + Rect(x - c), Rect as in (a), at')


# ---------------------------------------------------------------------------------------------
# Exercise 2.9 - which images are represented by their samples (Section 2.2.6)
# ---------------------------------------------------------------------------------------------

def answers_2_9():
    """Exercise 2.9: can each image be represented unambiguously by samples at spacing Delta?

    (a) sin(pi x/Delta) / (pi x/Delta); (b) cos(pi x/(2 Delta)) cos(3 pi x/(4 Delta));
    (c) Rect(x); (d) exp(-a x^2).

    Returns
    -------
    list of four bool
        In the order (a)-(d).
    """
    raise NotImplementedError('Exercise 2.9: can each image be represented unambiguously by samples at spacing Delta?')


def alias_frequency_b(delta):
    """Exercise 2.9(b): the frequency at which the too-high component of image (b) appears
    after sampling at spacing `delta` (cycles per unit length)."""
    raise NotImplementedError('Exercise 2.9(b): the frequency at which the too-high component of image (b) appears')


def aliased_version_b(x, delta):
    """Exercise 2.9(b): the band-limited function (below 1/(2 delta)) whose samples at
    x = n delta equal those of image (b)."""
    raise NotImplementedError('Exercise 2.9(b): the band-limited function (below 1/(2 delta)) whose samples at')


def energy_above_nyquist(a, delta):
    """Exercise 2.9(d): the fraction of the energy of exp(-a x^2) (the integral of |F|^2) that
    lies at frequencies |u| > 1/(2 delta)."""
    raise NotImplementedError('Exercise 2.9(d): the fraction of the energy of exp(-a x^2) (the integral of |F|^2) that')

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


# Exercise 2.7, written part (graded by hand): the steps of the convolution of the two Rects
ANSWER_2_7 = """
### BEGIN SOLUTION
h(x) = integral Rect(t) Rect(x - t) dt. The integrand is 1 where 0 < t < 1 and
0 < x - t < 1, i.e. where max(0, x - 1) < t < min(1, x), and 0 elsewhere, so h(x) is the
length of that interval: h(x) = max(0, min(1, x) - max(0, x - 1)).
Cases: x <= 0 or x >= 2: the interval is empty, h = 0. 0 < x <= 1: t runs from 0 to x,
h = x. 1 < x < 2: t runs from x - 1 to 1, h = 2 - x.
So Rect * Rect is the triangle of height 1 at x = 1 on the support (0, 2); its area is 1,
the product of the two Rects' areas, as it must be for a convolution.
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    return np.asarray(rgb, dtype=float) @ OPPONENT.T
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    rg, by, wb = (float(v) for v in np.asarray(opp, dtype=float).ravel()[:3])
    if max(abs(rg), abs(by)) < 0.05 * abs(wb):
        return "achromatic"
    if abs(by) >= abs(rg):
        return "blue" if by > 0 else "yellow"
    return "red" if rg > 0 else "green"
    ### END SOLUTION


def answers_2_2():
    """Exercise 2.2: the perceived colours of RGB (0.2, 0.3, 0.4), (0.2, 0.3, 0) and (7, 4, 1).

    Returns
    -------
    list of three str
        The names, in the order (a), (b), (c).
    """
    ### BEGIN SOLUTION
    return [name_color(opponent(c)) for c in ((0.2, 0.3, 0.4), (0.2, 0.3, 0.0), (7.0, 4.0, 1.0))]
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    # axial coordinates: i steps along (1, 0), j along (1/2, sqrt(3)/2)
    i = np.asarray(i, dtype=float)
    j = np.asarray(j, dtype=float)
    return np.stack([i + j / 2, j * np.sqrt(3) / 2], axis=-1)
    ### END SOLUTION


def hex_neighbors(i, j):
    """Exercise 2.3: the indices of the six cells that share an edge with cell (i, j).

    Returns
    -------
    int ndarray of shape (6, 2)
        One (i, j) pair per row.
    """
    ### BEGIN SOLUTION
    steps = np.array([(1, 0), (-1, 0), (0, 1), (0, -1), (1, -1), (-1, 1)])
    return steps + np.array([int(i), int(j)])
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    d = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    di, dj = d[..., 0], d[..., 1]
    return np.sqrt(di ** 2 + di * dj + dj ** 2)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    f = np.asarray(samples, dtype=float)
    n = f.size
    F = np.fft.fft(f)
    G = np.zeros(n_out, dtype=complex)
    half = (n + 1) // 2
    G[:half] = F[:half]
    G[n_out - (n - half):] = F[half:]
    if n % 2 == 0 and n_out > n:
        G[n // 2] = F[n // 2] / 2
        G[n_out - n // 2] = F[n // 2] / 2
    return np.fft.ifft(G).real * n_out / n
    ### END SOLUTION


def reconstructed_cosine(x, u0, x_offset):
    """Exercise 2.4: what ideal reconstruction gives for f(x) = cos(2 pi u0 x) sampled at the
    rate u_s = u0, the samples taken at x_offset + n / u0.

    Returns
    -------
    ndarray shaped like `x`
        The reconstructed function at `x` (found with the graphical method of §2.2.6).
    """
    ### BEGIN SOLUTION
    # the replicas of the lines at +/- u0 fall on u = 0: only a constant survives the filter,
    # and it equals the common value of all the samples
    return np.full(np.shape(x), np.cos(2 * np.pi * u0 * x_offset))
    ### END SOLUTION


def is_reconstruction_original_2_4():
    """Exercise 2.4: is the reconstruction equal to the original image? (True or False)"""
    ### BEGIN SOLUTION
    return False  # u_s = u0 < 2 u0: the cosine aliases to zero frequency
    ### END SOLUTION


# Exercise 2.4, written part (graded by hand): with the graphical method of §2.2.6, what does
# ideal reconstruction give, and is it the original?
ANSWER_2_4 = """
### BEGIN SOLUTION
Sampling at u_s = u0 replicates the two impulses at +/-u0 at every multiple of u0, so a
replica of each falls on u = 0. The ideal low-pass filter of Eq. 2.46 keeps |u| < u_s/2 = u0/2,
i.e. only what landed at u = 0: a constant, equal to the value every sample has,
cos(2 pi u0 x_off). It is not the original: the rate u0 is below the Nyquist rate 2 u0, the
cosine aliases to zero frequency, and the constant even depends on where the samples fall.
With u_s > 2 u0 the impulses stay inside the pass band and the cosine is recovered.
### END SOLUTION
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
    ### BEGIN SOLUTION
    # the hexagon spans |u| <= rho and |v| <= (sqrt(3)/2) rho
    return 2.0 * rho, np.sqrt(3.0) * rho
    ### END SOLUTION


def hex_lattice(rho):
    """Exercise 2.5(b): two generating vectors, pi/3 apart, of the sparsest lattice of spectral
    replicas (in the frequency plane) that do not overlap the hexagon of circumradius `rho`.

    Returns
    -------
    (2, 2) ndarray
        One vector (u, v) per row.
    """
    ### BEGIN SOLUTION
    return np.array([[1.5 * rho, np.sqrt(3) / 2 * rho], [0.0, np.sqrt(3) * rho]])
    ### END SOLUTION


def density_ratio():
    """Exercise 2.5(b): samples needed with the best hexagonal lattice divided by those needed
    with the best rectangular lattice (the ratio of the replica-cell areas)."""
    ### BEGIN SOLUTION
    rho = 1.0
    (us, vs), t = rect_min_rates(rho), hex_lattice(rho)
    return abs(np.linalg.det(t)) / (us * vs)
    ### END SOLUTION


# Exercise 2.5, written part (graded by hand): part (b): does sampling along axes pi/3 apart
# change the smallest rates, and why?
ANSWER_2_5 = """
### BEGIN SOLUTION
Yes. Sampling on a lattice replicates the spectrum on the reciprocal lattice, and recovery
needs replicas that do not overlap. With rectangular sampling the replicas sit on a
rectangular lattice, so the hexagon must fit in a rectangular cell 2 rho by sqrt(3) rho
(u_s = 2 rho, v_s = sqrt(3) rho), which leaves the cell's four corners empty. With axes
pi/3 apart the replica lattice is hexagonal: hexagons tile the plane, so replicas centred
sqrt(3) rho apart along directions 60 degrees apart touch without overlapping and no
spectrum area is wasted. The rates along the two (oblique) axes change, and the density of
samples falls to the hexagon's area over the rectangle's, (3 sqrt(3)/2 rho^2) /
(2 sqrt(3) rho^2) = 3/4: a quarter fewer samples for the same image.
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    return f - d / np.tan(theta)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    t1 = np.tan(np.arctan(np.asarray(x1, float) / f) - theta)
    t2 = np.tan(np.arctan(np.asarray(x2, float) / f) + theta)
    return f - 2 * d / (t2 - t1)
    ### END SOLUTION


# Exercise 2.6, written part (graded by hand): derive z for the point imaged at both origins (a),
# then for any disparity (b)
ANSWER_2_6 = """
### BEGIN SOLUTION
(a) A point imaged at the origin of a turned camera lies on its axis: for the camera at +d,
turned by theta toward the midline, x' = f tan(beta' + theta) = 0 gives beta' = -theta, i.e.
(x - d) / (f - z) = -tan(theta); for the camera at -d, beta'' = theta, (x + d) / (f - z)
= tan(theta). Both hold at x = 0 with d / (f - z) = tan(theta), so
z = f - d / tan(theta) = f - d cot(theta) (in front of the cameras for 0 < theta < pi/2).
(b) In a turned camera the recorded coordinate is x' = f tan(beta' + theta), so the line of
sight's angle is beta' = arctan(x'/f) - theta, and likewise beta'' = arctan(x''/f) + theta.
With tan(beta') = (x - d)/(f - z) and tan(beta'') = (x + d)/(f - z), subtracting eliminates x:
tan(beta'') - tan(beta') = 2d / (f - z), so
z = f - 2d / (tan(arctan(x''/f) + theta) - tan(arctan(x'/f) - theta)).
At x' = x'' = 0 this is (a); at theta = 0 it is Eq. 2.9's z = f - 2df/(x'' - x').
### END SOLUTION
"""


# ---------------------------------------------------------------------------------------------
# Exercise 2.8 - shifted and paired Rects (Section 2.2.4, Tables 2.1 and 2.2)
# ---------------------------------------------------------------------------------------------

def shift_rect(x, a, b):
    """Exercise 2.8(a): (Rect * delta(. - a))(x) for Rect(x) = b on |x| < a, 0 elsewhere.

    Returns
    -------
    ndarray shaped like `x` (any value exactly at the jumps)
    """
    ### BEGIN SOLUTION
    x = np.asarray(x, dtype=float)
    return np.where(np.abs(x - a) < a, b, 0.0)  # sifting: Rect moved to centre a
    ### END SOLUTION


def two_rect_ft(xi, a, b, c):
    """Exercise 2.8(b): the Fourier transform of Rect(x + c) + Rect(x - c), Rect as in (a), at
    frequencies `xi` (convention: F(u) = integral f(x) exp(-j 2 pi u x) dx).

    Returns
    -------
    ndarray shaped like `xi` (real)
    """
    ### BEGIN SOLUTION
    xi = np.asarray(xi, dtype=float)
    return 4 * a * b * np.sinc(2 * a * xi) * np.cos(2 * np.pi * c * xi)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    return [True, False, False, False]
    ### END SOLUTION


def alias_frequency_b(delta):
    """Exercise 2.9(b): the frequency at which the too-high component of image (b) appears
    after sampling at spacing `delta` (cycles per unit length)."""
    ### BEGIN SOLUTION
    # (b) = (1/2)[cos(2 pi x/(8 delta)) + cos(2 pi 5x/(8 delta))]; 5/(8 delta) is above the
    # Nyquist 4/(8 delta) and folds to 1/delta - 5/(8 delta) = 3/(8 delta)
    return 3.0 / (8.0 * delta)
    ### END SOLUTION


def aliased_version_b(x, delta):
    """Exercise 2.9(b): the band-limited function (below 1/(2 delta)) whose samples at
    x = n delta equal those of image (b)."""
    ### BEGIN SOLUTION
    x = np.asarray(x, dtype=float)
    return 0.5 * (np.cos(2 * np.pi * x / (8 * delta)) + np.cos(2 * np.pi * 3 * x / (8 * delta)))
    ### END SOLUTION


def energy_above_nyquist(a, delta):
    """Exercise 2.9(d): the fraction of the energy of exp(-a x^2) (the integral of |F|^2) that
    lies at frequencies |u| > 1/(2 delta)."""
    ### BEGIN SOLUTION
    from math import erfc, pi, sqrt
    # |F(u)|^2 = (pi/a) exp(-2 pi^2 u^2 / a): a Gaussian of standard deviation sqrt(a)/(2 pi)
    return erfc(pi / (delta * sqrt(2 * a)))
    ### END SOLUTION

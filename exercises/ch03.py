# Chapter 3 exercises: the STUDENT version.
# GENERATED from solutions/ch03.py by `cvlib generate`; maintainers edit that
# file, never this one. Students: replace each `raise NotImplementedError(...)` below
# with your code, then run the checks in ch03.ipynb (or cvlib.check("N.M")).
"""Chapter 3 exercises: Early Processing (Ballard & Brown, Exercises 3.1-3.7).

Conventions of the chapter: images are ``f[row, col]`` (x is the column, y the row, down);
the camera frame is x right, y down, z into the scene; a surface gradient (p, q) has the unit
normal ``(-p, -q, -1) / sqrt(1 + p^2 + q^2)`` pointing toward the viewer; optical flow
``(u, v)`` is (column, row) velocity in pixels per frame. You may use numpy, scipy and cvlib.
"""
import numpy as np

# --- Exercises 3.1-3.3 ---

#: The Sobel column-derivative mask Delta_x (a correlation mask, rows top to bottom).
SOBEL_X = np.array([[-1.0, 0.0, 1.0], [-2.0, 0.0, 2.0], [-1.0, 0.0, 1.0]])


def sobel_step_response(d, h=1.0):
    """Exercise 3.1: the Sobel response to a vertical step edge, in closed form.

    An ideal vertical step of height `h` (0 on the left, h on the right) runs parallel to the
    columns at horizontal distance `d` (pixels, positive to the right) from the centre of the
    middle pixel of a 3 x 3 window. Each pixel is *area-sampled*: its value is h times the
    fraction of its unit square lying right of the edge. Derive the unnormalised Sobel
    column derivative Delta_x (mask ``SOBEL_X``, correlated) at the middle pixel as a function
    of d, and return it.

    Parameters
    ----------
    d : float or array_like
        Edge offsets (any shape).
    h : float
        Step height.

    Returns
    -------
    ndarray (same shape as `d`) or float
        Delta_x(d). (Delta_y is 0 by symmetry.)
    """
    raise NotImplementedError('Exercise 3.1: the Sobel response to a vertical step edge, in closed form.')


def sobel_step_response_numeric(d, h=1.0, supersample=64):
    """Exercise 3.1: the same response measured by rendering the step and applying Sobel.

    Render the 3 x 3 area-sampled window numerically — each pixel the fraction of its
    ``supersample x supersample`` sub-pixel sample points (at the centres of a regular grid)
    that lie right of the edge, times h — and correlate it with ``SOBEL_X`` at the centre. It
    should agree with :func:`sobel_step_response` to within the sampling error.

    Parameters
    ----------
    d : float or array_like
        Edge offsets (any shape).
    h : float
    supersample : int
        Samples per pixel along each axis.

    Returns
    -------
    ndarray (same shape as `d`) or float
    """
    raise NotImplementedError('Exercise 3.1: the same response measured by rendering the step and applying Sobel.')


def sobel_step_response_point(d, h=1.0):
    """Exercise 3.1: the response when pixels are point-sampled instead of area-sampled.

    Now each pixel takes the value of the step at its centre: h if the centre lies right of
    the edge, 0 if left of it, and h/2 if the edge passes exactly through it. Return Delta_x
    at the middle pixel as a function of d.

    Parameters
    ----------
    d : float or array_like
    h : float

    Returns
    -------
    ndarray (same shape as `d`) or float
    """
    raise NotImplementedError('Exercise 3.1: the response when pixels are point-sampled instead of area-sampled.')


def zh_kernel(size=5):
    """Exercise 3.2: the Zucker-Hummel basis function g1 = x / r as a size^3 template.

    Sample g1(x, y, z) = x / sqrt(x^2 + y^2 + z^2) (Eq. 3.31) at the voxel-centre offsets
    -size//2 .. size//2 of a cubic domain; the centre voxel, where r = 0, gets 0. Return the
    (size, size, size) array indexed ``K[x, y, z]`` (array index i is offset i - size//2).

    Parameters
    ----------
    size : int
        Odd edge length (3 gives Fig. 3.17; the exercise asks for 5).

    Returns
    -------
    (size, size, size) ndarray
    """
    raise NotImplementedError('Exercise 3.2: the Zucker-Hummel basis function g1 = x / r as a size^3 template.')


def zh_normal(f):
    """Exercise 3.2: the Zucker-Hummel normal (a, b, c) at the centre of a small volume.

    `f` is a cubic (s, s, s) volume indexed ``f[x, y, z]`` (s odd). Build the three basis
    templates g1, g2, g3 of size s (g2 and g3 are g1 with the axes exchanged) and return the
    projections ``a = sum g1 * f``, ``b = sum g2 * f``, ``c = sum g3 * f`` (Eq. 3.32 with
    f(x0 + x), the correlation form): the surface normal, pointing toward increasing f.

    Parameters
    ----------
    f : (s, s, s) array_like

    Returns
    -------
    (3,) ndarray
    """
    raise NotImplementedError('Exercise 3.2: the Zucker-Hummel normal (a, b, c) at the centre of a small volume.')


def end_neighbours(theta):
    """Exercise 3.3: the 8-neighbours ahead of and behind a pixel along an edge direction.

    A gradient-edge pixel has an edge (tangent) direction `theta`, in radians, measured from
    +col toward +row (clockwise on screen). Its "vertices" in the gradient-edge version of
    Algorithm 3.1 are the three 8-neighbours ahead of it — the one whose direction from the
    pixel is closest to theta, and the two on either side (45 degrees off) — and the three
    behind it (around theta + pi).

    Parameters
    ----------
    theta : float

    Returns
    -------
    (ahead, behind) : two (3, 2) int arrays
        ``(drow, dcol)`` offsets, the central neighbour first in each.
    """
    raise NotImplementedError('Exercise 3.3: the 8-neighbours ahead of and behind a pixel along an edge direction.')


def relax_gradient_edges(mag, theta, delta=0.2, q=0.1, n_iter=5):
    """Exercise 3.3: Algorithm 3.1 (edge relaxation) for pixel-centred gradient edges.

    Each pixel is an edge element with confidence ``C = mag / max(mag)`` and edge direction
    ``theta`` (the tangent, in radians, as in :func:`end_neighbours`). Restate Prager's scheme
    for these edges:

    * at each end of a pixel (ahead and behind, :func:`end_neighbours`) take the confidences of
      the three neighbours there, each weighted by how well it *continues* the pixel's edge:
      ``w = |cos(theta_n - theta)| * max(0, 1 - d_perp)``, the product of the direction
      agreement and of the closeness of the pixel to the neighbour's own edge line,
      ``d_perp = |drow cos(theta_n) - dcol sin(theta_n)|`` for a neighbour at offset
      ``(drow, dcol)`` (so the pixels of a parallel line beside the edge do not count);
      neighbours outside the image count as 0;
    * classify each end with the vertex-type formulas of §3.3.5 (conf(0)..conf(3) with
      ``m = max(a, b, c, q)``, ties to the lower type);
    * update every pixel at once by Table 3.1 (increment 1-1, 1-2, 1-3; decrement 0-0, 0-2,
      0-3; leave the rest), ``C = min(1, C + delta)`` / ``max(0, C - delta)``;
    * repeat `n_iter` times.

    Parameters
    ----------
    mag : (H, W) array_like
        Edge magnitudes (>= 0, not all zero).
    theta : (H, W) array_like
        Edge directions.
    delta, q : float
    n_iter : int

    Returns
    -------
    (H, W) ndarray
        The confidences after `n_iter` iterations, in [0, 1].
    """
    raise NotImplementedError('Exercise 3.3: Algorithm 3.1 (edge relaxation) for pixel-centred gradient edges.')

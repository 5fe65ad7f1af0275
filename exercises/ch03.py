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


# --- Exercises 3.4-3.7 ---
from scipy import ndimage as ndi

import cvlib


def estimate_light(normals, intensities, tau=0.03):
    """Exercise 3.4: estimate a distant source from pixels of known orientation.

    The dual of photometric stereo: on a Lambertian object of known shape (a calibration
    sphere), pixel k has unit normal ``normals[k]`` and brightness
    ``intensities[k] = albedo * max(normals[k] . s, 0)`` (plus noise). Recover the unit
    direction ``s`` toward the source and the albedo by least squares, using only the pixels
    that are clearly lit (brightness above `tau`): shadowed pixels do not obey the linear model.

    Parameters
    ----------
    normals : (K, 3) array
        Unit normals (Conventions frame).
    intensities : (K,) array
    tau : float
        Brightness threshold for "lit".

    Returns
    -------
    (source, albedo) : ((3,) array, float)
        ``source`` is a unit vector.
    """
    raise NotImplementedError('Exercise 3.4: estimate a distant source from pixels of known orientation.')


def calibrated_reflectance_map(normals, intensities, p, q, tau=0.03):
    """Exercise 3.4: the reflectance map R(p, q) that Algorithm 3.3 needs, from a calibration.

    Algorithm 3.3 (shape from shading) assumes the reflectance map is known; for a Lambertian
    surface it is fixed by the source direction and the albedo. Estimate both from the
    calibration pixels (as in :func:`estimate_light`) and return
    ``R(p, q) = albedo * max(n(p, q) . s, 0)`` at the given gradients.

    Parameters
    ----------
    normals, intensities, tau
        As in :func:`estimate_light`.
    p, q : arrays of the same shape
        Surface gradients at which to evaluate the map.

    Returns
    -------
    array, the shape of p
    """
    raise NotImplementedError('Exercise 3.4: the reflectance map R(p, q) that Algorithm 3.3 needs, from a calibration.')


def flow_upsample(u, v, shape):
    """Exercise 3.5: carry a flow field one pyramid level down (to twice the resolution).

    A flow of (u, v) pixels per frame at a coarse level is (2u, 2v) pixels at the next finer
    level, whose pixels are half as big. Return the flow resampled to `shape` (about twice
    the size of `u`; bilinear interpolation, sample positions of the 2 x 2 block structure:
    fine pixel centre ``r`` sits at coarse coordinate ``(r + 0.5) / 2 - 0.5``) and doubled.

    Returns
    -------
    (u2, v2) : two arrays of shape `shape`
    """
    raise NotImplementedError('Exercise 3.5: carry a flow field one pyramid level down (to twice the resolution).')


def horn_schunck_pyramid(f0, f1, levels=3, lam=0.1, n_iter=100):
    """Exercise 3.5: coarse-to-fine Horn-Schunck (Algorithm 3.4 made pyramidal).

    Build consolidation pyramids of both frames (``cvlib.pyramids.build``). At the coarsest
    level run Horn-Schunck from zero flow. At each finer level, carry the flow down
    (:func:`flow_upsample`), warp the second frame back by it (sample ``f1`` at ``x + u``,
    e.g. ``scipy.ndimage.map_coordinates``, order 1), estimate the *remaining* flow between
    ``f0`` and the warped frame with Horn-Schunck, and add it. Motions of several pixels, which
    break the linearisation of Eq. 3.53 at full resolution, are small at the coarse levels.

    Parameters
    ----------
    f0, f1 : (H, W) arrays
        Frames in [0, 1].
    levels : int
        Pyramid levels (1 = plain Horn-Schunck).
    lam : float
        Smoothness weight.
    n_iter : int
        Horn-Schunck sweeps per level.

    Returns
    -------
    (u, v) : two (H, W) arrays
        Column and row flow at every pixel of f0, in pixels per frame.
    """
    raise NotImplementedError('Exercise 3.5: coarse-to-fine Horn-Schunck (Algorithm 3.4 made pyramidal).')


def fresnel_weight(cos_i, F0=0.04):
    """Exercise 3.6: the specular fraction F(i), growing toward grazing incidence.

    Schlick's approximation of the Fresnel factor, ``F = F0 + (1 - F0) (1 - cos i)^5``: F0 at
    normal incidence, 1 at grazing incidence (i = 90 degrees). Return 0 <= F <= 1 for
    ``0 <= cos_i <= 1``.
    """
    raise NotImplementedError('Exercise 3.6: the specular fraction F(i), growing toward grazing incidence.')


def grazing_reflectance(cos_i, cos_e, cos_g, F0=0.04, n=20):
    """Exercise 3.6: a reflectance function that turns mirror-like at grazing incidence.

    The book's "small angles of incidence" are angles measured from the surface, i.e. an
    incidence angle i (from the normal) near 90 degrees. Mix the two terms of Eq. 3.35 with the
    weight of :func:`fresnel_weight` instead of a constant s:

        L = F(i) max(C, 0)^n + (1 - F(i)) max(cos i, 0),   C = 2 cos i cos e - cos g,

    with the specular term 0 when the source is behind the surface (cos i <= 0).

    Returns
    -------
    array, the broadcast shape of the cosines, values in [0, 1]
    """
    raise NotImplementedError('Exercise 3.6: a reflectance function that turns mirror-like at grazing incidence.')


def lambert_map(p, q, ps, qs):
    """Given (for Exercise 3.7): R(p, q) of Eq. 3.42 and its partial derivatives R_p, R_q.

    Unclipped (every orientation used in Exercise 3.7 is lit); the same as
    ``cvlib.shading.lambert_R(ps, qs)`` there.
    """
    k = np.sqrt(1.0 + p * p + q * q)
    ks = np.sqrt(1.0 + ps * ps + qs * qs)
    R = (1.0 + ps * p + qs * q) / (k * ks)
    Rp = (ps * (1.0 + q * q) - p - qs * p * q) / (k ** 3 * ks)
    Rq = (qs * (1.0 + p * p) - q - ps * p * q) / (k ** 3 * ks)
    return R, Rp, Rq


def shifted(a, dr, dc):
    """Given (for Exercise 3.7): ``a[i + dr, j + dc]`` for all interior pixels (i, j) of
    [2:-2, 2:-2], as an (H - 4, W - 4) array (|dr|, |dc| <= 2)."""
    h, w = a.shape
    return a[2 + dr:h - 2 + dr, 2 + dc:w - 2 + dc]


def sfs_total_energy(p, q, I, lam, ps, qs, smooth="gradient"):
    """Exercise 3.7: the total shape-from-shading error, summed over the image.

    The discrete set-up (fixed): p, q and I are (H, W) arrays; the values on the 2-pixel outer
    frame are fixed boundary values. R is the Lambertian map of Eq. 3.42 with source gradient
    (ps, qs) (every orientation here is lit). The energy is

        E = sum over the interior [2:-2, 2:-2] of (I - R(p, q))^2  +  lam * S,

    where S sums, over every place the stencil fits in the array,
    ``smooth="gradient"``: the squared forward differences of p and q along rows and columns;
    ``smooth="laplacian"``: the squared 5-point Laplacians
    ``p[i+1,j] + p[i-1,j] + p[i,j+1] + p[i,j-1] - 4 p[i,j]`` of p and q (Eq. 3.48's term).

    Returns
    -------
    float
    """
    raise NotImplementedError('Exercise 3.7: the total shape-from-shading error, summed over the image.')


def sfs_energy_grad(p, q, I, lam, ps, qs, smooth="gradient"):
    """Exercise 3.7: the partial derivatives of :func:`sfs_total_energy` with respect to p, q.

    Differentiate the *total* error: each p[i, j] appears in its own data term and in the
    smoothness terms of its neighbours too. Return zero on the fixed 2-pixel frame.

    Returns
    -------
    (dE_dp, dE_dq) : two (H, W) arrays
    """
    raise NotImplementedError('Exercise 3.7: the partial derivatives of :func:`sfs_total_energy` with respect to p, q.')


def sfs_total_update(p, q, I, lam, ps, qs, smooth="gradient"):
    """Exercise 3.7: the fixed-point update that minimising the total error gives.

    Setting the derivatives of :func:`sfs_total_energy` to zero and solving for the centre
    pixel gives an update of the form of Eq. 3.49-3.50, ``p = (neighbour combination) +
    (I - R) R_p / (c lam)``; derive the neighbour combination and the constant c for both
    smoothness terms. Evaluate R and its derivatives at the *current* (p, q); leave the fixed
    frame unchanged.

    Returns
    -------
    (p_new, q_new) : two (H, W) arrays
    """
    raise NotImplementedError('Exercise 3.7: the fixed-point update that minimising the total error gives.')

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
    ### BEGIN SOLUTION
    # A column of pixels at horizontal position x in {-1, 0, 1} is h * clip(x + 1/2 - d, 0, 1);
    # Delta_x = 4 (right column - left column).
    d = np.asarray(d, dtype=float)
    column = lambda x: h * np.clip(x + 0.5 - d, 0.0, 1.0)
    return 4.0 * (column(1) - column(-1))
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    d = np.asarray(d, dtype=float)
    sub = (np.arange(supersample) + 0.5) / supersample - 0.5          # sample offsets in a pixel
    x = (np.arange(3) - 1.0)[:, None] + sub[None, :]                 # (3 columns, samples)
    window_columns = h * np.mean(x[None, :, :] > d.reshape(-1, 1, 1), axis=2)  # (n, 3)
    window = np.repeat(window_columns[:, None, :], 3, axis=1)        # every row is the same
    out = np.einsum("nij,ij->n", window, SOBEL_X)
    return out.reshape(d.shape)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    d = np.asarray(d, dtype=float)
    column = lambda x: h * (np.sign(x - d) + 1.0) / 2.0
    return 4.0 * (column(1) - column(-1))
    ### END SOLUTION


# Exercise 3.1, written part (graded by hand): derive the Sobel response to a vertical step as a
# function of the edge's distance d
ANSWER_3_1 = """
### BEGIN SOLUTION
Area sampling: the column at x in {-1, 0, 1} covers [x - 1/2, x + 1/2], so each of its three
pixels is h clip(x + 1/2 - d, 0, 1). The Sobel Delta_x mask weighs the right column by
1 + 2 + 1 = 4 and the left by -4, the middle column by 0, so
S(d) = 4h [clip(3/2 - d, 0, 1) - clip(-1/2 - d, 0, 1)], i.e.
S(d) = 4h for |d| <= 1/2, 4h (3/2 - |d|) for 1/2 <= |d| <= 3/2, and 0 for |d| >= 3/2:
even in d, proportional to h, flat while the edge is inside the middle pixel, falling
linearly while it crosses an outer column.
Point sampling: a pixel is h, 0 or h/2 by where its centre lies, so S = 4h for |d| < 1,
2h at |d| = 1 and 0 beyond: no gradual fall-off, the edge is seen only while it lies between
the outer pixel centres.
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    k = size // 2
    x, y, z = np.meshgrid(*[np.arange(-k, k + 1.0)] * 3, indexing="ij")
    r = np.sqrt(x ** 2 + y ** 2 + z ** 2)
    r[k, k, k] = 1.0
    return x / r
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    f = np.asarray(f, dtype=float)
    g1 = zh_kernel(f.shape[0])
    g2 = np.transpose(g1, (1, 0, 2))
    g3 = np.transpose(g1, (2, 1, 0))
    return np.array([np.sum(g * f) for g in (g1, g2, g3)])
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    base = int(np.round(theta / (np.pi / 4))) % 8
    step = lambda k: (int(np.round(np.sin(k * np.pi / 4))), int(np.round(np.cos(k * np.pi / 4))))
    ahead = [step(base), step(base - 1), step(base + 1)]
    behind = [step(base + 4), step(base + 3), step(base + 5)]
    return np.array(ahead, dtype=int), np.array(behind, dtype=int)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    mag = np.asarray(mag, dtype=float)
    theta = np.asarray(theta, dtype=float)
    C = mag / mag.max()
    H, W = C.shape
    # Table 3.1 as a symmetric matrix: -1 decrement, +1 increment, 0 leave.
    update = np.zeros((4, 4))
    for i, j in ((0, 0), (0, 2), (0, 3)):
        update[i, j] = update[j, i] = -1
    for i, j in ((1, 1), (1, 2), (1, 3)):
        update[i, j] = update[j, i] = 1
    # The neighbour offsets of every pixel depend on its own direction: 8 direction classes.
    code = np.round(theta / (np.pi / 4)).astype(int) % 8
    offsets = {c: end_neighbours(c * np.pi / 4) for c in range(8)}

    def vertex_types(C, end):
        vals = np.zeros((3, H, W))
        for c, pair in offsets.items():
            sel = code == c
            if not sel.any():
                continue
            for k, (dr, dc) in enumerate(pair[end]):
                C_n = np.pad(C, 1)[1 + dr:1 + dr + H, 1 + dc:1 + dc + W]
                t_n = np.pad(theta, 1)[1 + dr:1 + dr + H, 1 + dc:1 + dc + W]
                d_perp = np.abs(dr * np.cos(t_n) - dc * np.sin(t_n))
                weight = np.abs(np.cos(t_n - theta)) * np.maximum(0.0, 1.0 - d_perp)
                vals[k][sel] = (C_n * weight)[sel]
        c_, b, a = np.sort(vals, axis=0)
        m = np.maximum(a, q)
        conf = np.stack([(m - a) * (m - b) * (m - c_), a * (m - b) * (m - c_),
                         a * b * (m - c_), a * b * c_])
        return np.argmax(conf, axis=0)

    for _ in range(n_iter):
        t_ahead, t_behind = vertex_types(C, 0), vertex_types(C, 1)
        C = np.clip(C + delta * update[t_ahead, t_behind], 0.0, 1.0)
    return C
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    n = np.asarray(normals, dtype=float)
    I = np.asarray(intensities, dtype=float)
    lit = I > tau
    m = np.linalg.lstsq(n[lit], I[lit], rcond=None)[0]     # m = albedo * s
    albedo = float(np.linalg.norm(m))
    return m / albedo, albedo
    ### END SOLUTION


def calibrated_reflectance_map(normals, intensities, p, q, tau=0.03):
    """Exercise 3.4: the Lambertian reflectance map R(p, q) of the calibrated source and albedo.

    Estimate the source direction and the albedo from the calibration pixels (as in
    :func:`estimate_light`) and return the Lambertian map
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
    ### BEGIN SOLUTION
    s, albedo = estimate_light(normals, intensities, tau)
    n = cvlib.imaging.normal_from_pq(p, q)
    return albedo * np.maximum(n @ s, 0.0)
    ### END SOLUTION


# Exercise 3.4, written part (graded by hand): what is the dual formulation useful for, and how
# does it relate to Algorithm 3.3?
ANSWER_3_4 = """
### BEGIN SOLUTION
Photometric stereo needs the light sources' directions (and the albedo) to be known; the
dual problem is how they are found: image an object of known shape, such as a calibration
sphere, whose normal is known at every pixel; each lit pixel gives one linear equation
I = r_o n . s, and three or more of them fix m = r_o s by least squares (r_o = |m|,
s = m / |m|). Pixels in self-shadow obey I = 0, not the linear model, so they must be left
out (a threshold of a few noise levels, not 0, or the fit is tilted toward the viewer).
Relation to Algorithm 3.3: shape from shading assumes the reflectance map R(p, q) is known;
for a Lambertian surface it is fixed by the source direction and the albedo, so the dual
problem is exactly the calibration that gives Algorithm 3.3 its R(p, q) (and gives
photometric stereo its sources): one calibration, then shape from the unknown objects.
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    rows, cols = np.mgrid[0:shape[0], 0:shape[1]].astype(float)
    coords = [(rows + 0.5) / 2 - 0.5, (cols + 0.5) / 2 - 0.5]
    up = lambda a: 2.0 * ndi.map_coordinates(np.asarray(a, float), coords, order=1,
                                             mode="nearest")
    return up(u), up(v)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    p0 = cvlib.pyramids.build(f0, levels)
    p1 = cvlib.pyramids.build(f1, levels)
    u = v = None
    for a, b in zip(p0[::-1], p1[::-1]):
        if u is None:
            u, v = np.zeros(a.shape), np.zeros(a.shape)
        else:
            u, v = flow_upsample(u, v, a.shape)
        rows, cols = np.mgrid[0:a.shape[0], 0:a.shape[1]].astype(float)
        warped = ndi.map_coordinates(b, [rows + v, cols + u], order=1, mode="nearest")
        du, dv = cvlib.flow.horn_schunck(a, warped, lam=lam, n_iter=n_iter,
                                         derivatives="central")
        u, v = u + du, v + dv
    return u, v
    ### END SOLUTION


def fresnel_weight(cos_i, F0=0.04):
    """Exercise 3.6: the specular fraction F(i), growing toward grazing incidence.

    Schlick's approximation of the Fresnel factor, ``F = F0 + (1 - F0) (1 - cos i)^5``: F0 at
    normal incidence, 1 at grazing incidence (i = 90 degrees). Return 0 <= F <= 1 for
    ``0 <= cos_i <= 1``.
    """
    ### BEGIN SOLUTION
    c = np.clip(np.asarray(cos_i, dtype=float), 0.0, 1.0)
    return F0 + (1.0 - F0) * (1.0 - c) ** 5
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    ci = np.asarray(cos_i, dtype=float)
    ce = np.asarray(cos_e, dtype=float)
    cg = np.asarray(cos_g, dtype=float)
    F = fresnel_weight(ci, F0)
    C = np.where(ci > 0, np.maximum(2.0 * ci * ce - cg, 0.0), 0.0)
    return F * C ** n + (1.0 - F) * np.maximum(ci, 0.0)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    p, q, I = (np.asarray(a, dtype=float) for a in (p, q, I))
    R = lambert_map(p, q, ps, qs)[0]
    data = np.sum((I - R)[2:-2, 2:-2] ** 2)
    if smooth == "gradient":
        S = sum(np.sum(np.diff(a, axis=ax) ** 2) for a in (p, q) for ax in (0, 1))
    else:
        lap = lambda a: a[2:, 1:-1] + a[:-2, 1:-1] + a[1:-1, 2:] + a[1:-1, :-2] - 4 * a[1:-1, 1:-1]
        S = np.sum(lap(p) ** 2) + np.sum(lap(q) ** 2)
    return float(data + lam * S)
    ### END SOLUTION


def sfs_energy_grad(p, q, I, lam, ps, qs, smooth="gradient"):
    """Exercise 3.7: the partial derivatives of :func:`sfs_total_energy` with respect to p, q.

    Differentiate the *total* error: each p[i, j] appears in its own data term and in the
    smoothness terms of its neighbours too. Return zero on the fixed 2-pixel frame.

    Returns
    -------
    (dE_dp, dE_dq) : two (H, W) arrays
    """
    ### BEGIN SOLUTION
    def smooth_grad(a):
        """Derivative of the smoothness sum with respect to the interior pixels of `a`."""
        s = lambda dr, dc: shifted(a, dr, dc)
        four = s(1, 0) + s(-1, 0) + s(0, 1) + s(0, -1)
        if smooth == "gradient":                 # 2 (4 a - sum of the 4 neighbours)
            return 2.0 * (4.0 * s(0, 0) - four)
        diag = s(1, 1) + s(1, -1) + s(-1, 1) + s(-1, -1)
        far = s(2, 0) + s(-2, 0) + s(0, 2) + s(0, -2)
        return 2.0 * (20.0 * s(0, 0) - 8.0 * four + 2.0 * diag + far)   # 2 x biharmonic

    p, q, I = (np.asarray(a, dtype=float) for a in (p, q, I))
    R, Rp, Rq = lambert_map(p, q, ps, qs)
    out = []
    for a, Ra in ((p, Rp), (q, Rq)):
        g = np.zeros_like(a)
        c = (slice(2, -2), slice(2, -2))
        g[c] = -2.0 * (I - R)[c] * Ra[c] + lam * smooth_grad(a)
        out.append(g)
    return out[0], out[1]
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    p, q, I = (np.asarray(a, dtype=float) for a in (p, q, I))
    R, Rp, Rq = lambert_map(p, q, ps, qs)
    c = (slice(2, -2), slice(2, -2))
    new = []
    for a, Ra in ((p, Rp), (q, Rq)):
        s = lambda dr, dc: shifted(a, dr, dc)
        four = s(1, 0) + s(-1, 0) + s(0, 1) + s(0, -1)
        if smooth == "gradient":        # p = p_av + (I - R) R_p / (4 lam)
            centre, k = four / 4.0, 4.0
        else:                           # p = (8 N4 - 2 Ndiag - Nfar) / 20 + (I - R) R_p / (20 lam)
            diag = s(1, 1) + s(1, -1) + s(-1, 1) + s(-1, -1)
            far = s(2, 0) + s(-2, 0) + s(0, 2) + s(0, -2)
            centre, k = (8.0 * four - 2.0 * diag - far) / 20.0, 20.0
        b = a.copy()
        b[c] = centre + (I - R)[c] * Ra[c] / (k * lam)
        new.append(b)
    return new[0], new[1]
    ### END SOLUTION


# Exercise 3.7, written part (graded by hand): how do Eqs. 3.49-3.50 change when the total error
# is minimised?
ANSWER_3_7 = """
### BEGIN SOLUTION
Each p(x, y) now appears in its own data term and in the smoothness terms of its
neighbours, so dE/dp at a pixel collects all of them. Squared-gradient smoothness: each
interior p occurs in four squared differences, dS/dp = 2(4p - sum of the 4 neighbours)
= 8 (p - p_av), so dE/dp = -2 (I - R) R_p + 8 lam (p - p_av) = 0 gives
p = p_av + (I - R) R_p / (4 lam) (and the same for q with R_q): the book's form, with its
lambda equal to 4 times this one. Squared-Laplacian smoothness (Eq. 3.48's term):
dS/dp = 2 Lap(Lap p), the biharmonic stencil 20p - 8 (sum of 4 neighbours)
+ 2 (sum of 4 diagonals) + (sum of the 4 at distance 2), so
p = (8 sum_4 - 2 sum_diag - sum_dist2) / 20 + (I - R) R_p / (20 lam): a 13-point stencil,
not the 4-neighbour mean of Eq. 3.51. R and its derivatives are taken at the current
(p, q), which makes it an iteration (Gauss-Seidel or Jacobi) rather than a closed solve.
### END SOLUTION
"""

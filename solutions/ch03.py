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

# Chapter 4 exercises: the STUDENT version.
# GENERATED from solutions/ch04.py by `cvlib generate`; maintainers edit that
# file, never this one. Students: replace each `raise NotImplementedError(...)` below
# with your code, then run the checks in ch04.ipynb (or cvlib.check("N.M")).
"""Chapter 4 exercises — Boundary Detection.

One function (or a few) per exercise. Conventions as in the book's notebooks: images are
``f[row, col]``, the book's x is the column and y the row (down); points are (row, col) arrays;
gradient angles ``phi = arctan2(gy, gx)`` come from ``cvlib.edges.gradient``. You may use numpy,
scipy and cvlib (e.g. ``cvlib.graph_search.astar``, ``cvlib.hough.generalized_hough``).
"""
import numpy as np

import cvlib


# --- Exercise 4.1: heuristic search on crack edges -----------------------------------------------

def crack_edge_search(f, start, goal, eps=1e-3):
    """Exercise 4.1: find the least-cost boundary from `start` to `goal` along crack edges.

    Crack edges (Fig. 3.12) lie *between* pixels. Use the lattice of pixel corners as the graph:
    vertex (i, j), 0 <= i <= H, 0 <= j <= W, is the top-left corner of pixel (i, j); an arc joins
    two vertices one unit apart (up, down, left or right), both directions. The crack from (i, j)
    to (i + 1, j) separates pixels (i, j - 1) and (i, j); the crack from (i, j) to (i, j + 1)
    separates pixels (i - 1, j) and (i, j). Its magnitude is the absolute grey-level difference of
    those two pixels (0 for a crack on the image border, which has a pixel on one side only). An
    arc costs ``M - magnitude + eps``, M = the largest crack magnitude in the image. Search with
    the A algorithm and the heuristic ``eps * (Manhattan distance to the goal)``, which is
    admissible because every arc costs at least eps.

    Parameters
    ----------
    f : (H, W) array
    start, goal : (2,) sequence of int
        Lattice vertices (i, j).
    eps : float

    Returns
    -------
    vertices : (K, 2) int array
        The path from start to goal, both included.
    cost : float
        Its total cost.
    """
    raise NotImplementedError('Exercise 4.1: find the least-cost boundary from `start` to `goal` along crack edges.')


# --- Exercise 4.2: Hough transform for parabolas -----------------------------------------------------

def hough_parabola(points, slopes, k_values, shape):
    """Exercise 4.2: a gradient-directed Hough accumulator for parabolas (after Algorithm 4.2).

    The parabolas ``y - y0 = k (x - x0)^2`` (x = col, y = row; axis along the rows) have three
    parameters (k, x0, y0). With the tangent slope ``t = dy/dx`` at an edge point, each k fixes
    the vertex: differentiate to get ``t = 2 k (x - x0)``, so ``x0 = x - t / (2k)`` and
    ``y0 = y - t^2 / (4k)``. Vote once per k at the vertex rounded to the nearest pixel (drop
    votes outside the image).

    Parameters
    ----------
    points : (N, 2) array
        Edge points (row, col).
    slopes : (N,) array
        dy/dx at each point.
    k_values : (K,) array
        Curvatures to try (nonzero).
    shape : (H, W)

    Returns
    -------
    A : (K, H, W) float array
        ``A[m, r, c]``: votes for the parabola with k = k_values[m] and vertex (r, c).
    """
    raise NotImplementedError('Exercise 4.2: a gradient-directed Hough accumulator for parabolas (after Algorithm 4.2).')


# --- Exercise 4.3: dynamic programming on a cycle -------------------------------------------------------

def dp_cycle(tables):
    """Exercise 4.3: maximise a sum of pairwise terms around a cycle by dynamic programming.

    ``h = h_1(x_1, x_2) + h_2(x_2, x_3) + ... + h_N(x_N, x_1)``: the chain of Fig. 4.18a with
    the extra relation ``h(x_N, x_1)`` that closes it. ``tables[n][i, j]`` is
    ``h_{n+1}(x_{n+1} = i, x_{n+2} = j)`` with ``x_{N+1}`` meaning ``x_1``. Hint: fix x_1 to each
    of its values in turn; the rest is a chain.

    Parameters
    ----------
    tables : list of N (K, K) arrays

    Returns
    -------
    value : float
        The maximum of h.
    assignment : list of N int
        Indices of the optimal x_1 ... x_N.
    """
    raise NotImplementedError('Exercise 4.3: maximise a sum of pairwise terms around a cycle by dynamic programming.')


def dp_cycle_cost_exponents():
    """Exercise 4.3 (the "show formally" part): how does the cost of your method grow?

    Return a dict ``{"K": p, "N": q}``: the work (evaluations of the tables) grows like
    ``K^p N^q`` for N variables of K values each, as for the chain it grows like K^2 N.
    """
    raise NotImplementedError('Exercise 4.3 (the "show formally" part): how does the cost of your method grow?')


# --- Exercise 4.4: the Hough transform as template matching ---------------------------------------------

def circle_votes(edges, R):
    """Exercise 4.4: circle Hough votes for one radius, without the gradient (Eq. 4.1).

    Every edge pixel p votes once for every centre c on its digital circle of radius R, i.e. at
    ``p + d`` for each offset d of your ring (use the same ring as :func:`ring_template`). Votes
    outside the image are dropped.

    Returns
    -------
    A : (H, W) array
        ``A[r, c]``: the votes for the circle of radius R centred at (r, c).
    """
    raise NotImplementedError('Exercise 4.4: circle Hough votes for one radius, without the gradient (Eq. 4.1).')


def ring_template(R):
    """Exercise 4.4: the template T of size (2R + 1, 2R + 1) whose convolution with the edge
    image equals your circle votes, ``scipy.ndimage.convolve(E, T, mode="constant")``.

    (Show it: a vote at p + d for every edge pixel p and offset d means
    ``A(c) = sum_d E(c - d)``, a convolution with the ring.) Your ring must be a digital circle
    of radius R centred in the template, the same in every octant.
    """
    raise NotImplementedError('Exercise 4.4: the template T of size (2R + 1, 2R + 1) whose convolution with the edge')


def line_projection(edges, theta):
    """Exercise 4.4 for lines: one column of the (rho, theta) accumulator as a projection.

    Count the edge pixels whose ``rho = x cos(theta) + y sin(theta)`` (x = col, y = row) rounds
    (halves away from zero) to each integer from -D to D, ``D = ceil(hypot(H, W))``: the sum of
    the edge image along each line of direction theta — a projection, i.e. matching the image
    with a line template.

    Returns
    -------
    counts : (2D + 1,) int array
    """
    raise NotImplementedError('Exercise 4.4 for lines: one column of the (rho, theta) accumulator as a projection.')


# --- Exercise 4.5: rotated ellipses from pairs of edge points ------------------------------------------

def ellipse_from_two_points_rotated(p1, phi1, p2, phi2, theta):
    """Exercise 4.5: the ellipse rotated by theta through two edge points with their gradients.

    The ellipse has semi-axes a (along its own first axis) and b, centre (row0, col0), and its
    first axis at angle theta from +x (= +col) toward +y (= +row), i.e. clockwise on screen.
    Rotate the problem by -theta (points about the origin, gradient angles minus theta), solve
    the axis-aligned two-point problem of Eqs. 4.7a-d there (e.g. with
    ``cvlib.hough.ellipse_from_two_points``), and rotate the centre back.

    Parameters
    ----------
    p1, p2 : (2,) arrays (row, col)
    phi1, phi2 : float
        Gradient angles.
    theta : float

    Returns
    -------
    (row0, col0, a, b) : tuple of float, or None if no such ellipse fits.
    """
    raise NotImplementedError('Exercise 4.5: the ellipse rotated by theta through two edge points with their gradients.')


def hough_ellipse_rotated(points, phi, theta_values, shape, a_range, b_range, max_pairs=20000,
                          seed=0):
    """Exercise 4.5: detect one rotated ellipse by voting with pairs of edge points.

    For each trial theta and each of (at most `max_pairs`, drawn with
    ``np.random.default_rng(seed)``) pairs of edge points, solve for (row0, col0, a, b) as in
    :func:`ellipse_from_two_points_rotated`, and vote in a (row0, col0, a, b, theta) accumulator
    with 1-px bins for the first four (votes outside `shape`, `a_range` or `b_range` dropped).

    Returns
    -------
    (row0, col0, a, b, theta) : tuple of float
        The most-voted bin, canonical: a >= b (swap the axes and add pi/2 to theta if needed)
        and theta in [0, pi).
    """
    raise NotImplementedError('Exercise 4.5: detect one rotated ellipse by voting with pairs of edge points.')


# --- Exercise 4.6: hexagons with the generalised Hough transform -----------------------------------------

def hexagon_rtable(side, n_bins=72):
    """Exercise 4.6: the R-table of a regular hexagon of side `side`, from its exact normals.

    The hexagon (brighter than its surround) has its centre as reference point and its corners
    at angles 0, 60, ..., 300 degrees from +col toward +row, at distance `side` from the centre.
    Sample points along each side (not the corners); each has the gradient direction of that
    side's inward normal. Store each point's displacement to the centre in the orientation bin
    ``floor((phi + pi) / (2 pi) * n_bins) % n_bins`` (``cvlib.hough.orientation_bin``).

    Returns
    -------
    dict
        ``bins`` (M,) int: the bin of each stored displacement; ``displacements`` (M, 2) float:
        (d_row, d_col) from the boundary point to the centre.
    """
    raise NotImplementedError('Exercise 4.6: the R-table of a regular hexagon of side `side`, from its exact normals.')


def detect_hexagons(image, side, rotations, num=2):
    """Exercise 4.6: find `num` bright hexagons of side `side` with the generalised Hough
    transform, searching the given rotations (radians, clockwise on screen).

    A hexagon looks the same after 60 degrees, so rotations need only cover [0, 60) degrees.
    Use your :func:`hexagon_rtable`, the Sobel gradient of the image (edge points where the
    magnitude exceeds 30% of its maximum), votes also from the neighbouring orientation bins,
    and keep peaks at least 10 px apart.

    Returns
    -------
    (num, 3) float array
        ``[row, col, rotation]`` of each hexagon found, the strongest first.
    """
    raise NotImplementedError('Exercise 4.6: find `num` bright hexagons of side `side` with the generalised Hough')

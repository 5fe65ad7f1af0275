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
    ### BEGIN SOLUTION
    f = np.asarray(f, dtype=float)
    H, W = f.shape
    vert = np.zeros((H, W + 1))                 # crack (i, j)-(i+1, j)
    vert[:, 1:W] = np.abs(np.diff(f, axis=1))
    horiz = np.zeros((H + 1, W))                # crack (i, j)-(i, j+1)
    horiz[1:H, :] = np.abs(np.diff(f, axis=0))
    M = max(vert.max(), horiz.max())

    def successors(vertex):
        i, j = vertex
        out = []
        if i < H:
            out.append(((i + 1, j), M - vert[i, j] + eps))
        if i > 0:
            out.append(((i - 1, j), M - vert[i - 1, j] + eps))
        if j < W:
            out.append(((i, j + 1), M - horiz[i, j] + eps))
        if j > 0:
            out.append(((i, j - 1), M - horiz[i, j - 1] + eps))
        return out

    goal = (int(goal[0]), int(goal[1]))
    h = cvlib.graph_search.make_heuristic(goal, "manhattan", scale=eps)
    path, cost, _ = cvlib.graph_search.astar(successors, (int(start[0]), int(start[1])), goal, h)
    return np.array(path, dtype=int), float(cost)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    pts = np.asarray(points, dtype=float)
    t = np.asarray(slopes, dtype=float)
    ks = np.asarray(k_values, dtype=float)
    H, W = shape
    A = np.zeros((len(ks), H, W))
    y, x = pts[:, 0], pts[:, 1]
    for m, k in enumerate(ks):
        x0 = np.rint(x - t / (2 * k)).astype(int)
        y0 = np.rint(y - t ** 2 / (4 * k)).astype(int)
        ok = (y0 >= 0) & (y0 < H) & (x0 >= 0) & (x0 < W)
        np.add.at(A[m], (y0[ok], x0[ok]), 1.0)
    return A
    ### END SOLUTION


# --- Exercise 4.3: dynamic programming on a cycle -------------------------------------------------------

def dp_cycle(tables):
    """Exercise 4.3: maximise a sum of pairwise terms around a cycle by dynamic programming.

    ``h = h_1(x_1, x_2) + h_2(x_2, x_3) + ... + h_N(x_N, x_1)``: the chain of Fig. 4.18a with
    the extra relation ``h(x_N, x_1)`` that closes it. ``tables[n][i, j]`` is
    ``h_{n+1}(x_{n+1} = i, x_{n+2} = j)`` with ``x_{N+1}`` meaning ``x_1``.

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
    ### BEGIN SOLUTION
    tabs = [np.asarray(t, dtype=float) for t in tables]
    best_value, best = -np.inf, None
    for v in range(tabs[0].shape[0]):            # condition on x_1 = v
        f = tabs[0][v].copy()                     # f_1(x_2)
        back = []
        for t in tabs[1:-1]:
            total = f[:, None] + t
            back.append(np.argmax(total, axis=0))
            f = total.max(axis=0)
        last = f + tabs[-1][:, v]                  # fold in h_N(x_N, x_1 = v)
        xN = int(np.argmax(last))
        if last[xN] > best_value:
            idx = [xN]
            for b in back[::-1]:
                idx.append(int(b[idx[-1]]))
            best_value, best = float(last[xN]), [v] + idx[::-1]
    return best_value, best
    ### END SOLUTION


def dp_cycle_cost_exponents():
    """Exercise 4.3 (the "show formally" part): how does the cost of your method grow?

    Return a dict ``{"K": p, "N": q}``: the work (evaluations of the tables) grows like
    ``K^p N^q`` for N variables of K values each, as for the chain it grows like K^2 N.
    """
    ### BEGIN SOLUTION
    return {"K": 3, "N": 1}
    ### END SOLUTION


# Exercise 4.3, written part (graded by hand): show formally how the cycle h(x_N, x_1) changes
# the optimisation of Eqs. 4.11-4.13
ANSWER_4_3 = """
### BEGIN SOLUTION
With the extra term the first variable is coupled to the last, so x_1 cannot be
eliminated first as in Eq. 4.11: after eliminating x_2 the table depends on x_1 and x_3, and
so on. Condition on x_1 = v: the cycle becomes a chain whose first table is the row
h_1(v, .) and whose last stage adds h_N(., v):
f_1(x_2) = h_1(v, x_2), f_n(x_{n+1}) = max over x_n of [f_{n-1}(x_n) + h_n(x_n, x_{n+1})],
and max h = max over v of max over x_N of [f_{N-1}(x_N) + h_N(x_N, v)]. Back-tracking from
the best v gives the assignment. That is K chain optimisations of about N K^2 evaluations,
O(N K^3) instead of O(N K^2): the largest set of variables coupled in one step grows from
two (x_n, x_{n+1}) to three (x_1, x_n, x_{n+1}).
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    E = np.asarray(edges) != 0
    T = ring_template(R)
    offsets = np.argwhere(T) - R
    weights = T[T != 0]
    A = np.zeros(E.shape)
    rows, cols = np.nonzero(E)
    for (dr, dc), w in zip(offsets, weights):
        r, c = rows + dr, cols + dc
        ok = (r >= 0) & (r < E.shape[0]) & (c >= 0) & (c < E.shape[1])
        np.add.at(A, (r[ok], c[ok]), w)
    return A
    ### END SOLUTION


def ring_template(R):
    """Exercise 4.4: the template T of size (2R + 1, 2R + 1) whose convolution with the edge
    image equals your circle votes, ``scipy.ndimage.convolve(E, T, mode="constant")``.

    Your ring must be a digital circle of radius R centred in the template, the same in every
    octant (prove the equivalence in ``ANSWER_4_4``).
    """
    ### BEGIN SOLUTION
    R = int(R)
    off = cvlib.hough.bresenham_circle(R) + R  # the ring's offsets, counted with multiplicity
    T = np.zeros((2 * R + 1, 2 * R + 1))
    np.add.at(T, (off[:, 0], off[:, 1]), 1.0)
    return T
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    E = np.asarray(edges) != 0
    D = int(np.ceil(np.hypot(*E.shape)))
    rows, cols = np.nonzero(E)
    rho = cols * np.cos(theta) + rows * np.sin(theta)
    idx = cvlib.geometry.round_half_away(rho) + D
    return np.bincount(idx, minlength=2 * D + 1)
    ### END SOLUTION


# Exercise 4.4, written part (graded by hand): prove that the Hough transform without gradient
# directions is template matching
ANSWER_4_4 = """
### BEGIN SOLUTION
Without gradients every edge pixel p votes for every parameter point consistent with it:
for circles of radius R, at c = p + d for every offset d of the ring of radius R. So
A(c) = sum over p of sum over d of E(p) [p + d = c] = sum over d of E(c - d) = (E * K_R)(c),
the convolution of the edge image with the ring template K_R (with the multiplicity of
each offset). The ring is point-symmetric (K_R(d) = K_R(-d)), so the convolution equals the
correlation sum over d of K_R(d) E(c + d): template matching (Chapter 3) of the edge image
with a ring of 1's. For lines, a column theta of the accumulator counts the edge pixels on
each line x cos theta + y sin theta = rho: the projection of E along direction theta, i.e.
the match of E with a line template at every offset rho. Gradient directions break the
equivalence: each pixel then votes for only part of the template.
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    c, s = np.cos(theta), np.sin(theta)

    def to_frame(p):                         # R(-theta) applied to (x, y) = (col, row)
        y, x = p
        return np.array([-s * x + c * y, c * x + s * y])       # (row', col')

    out = cvlib.hough.ellipse_from_two_points(to_frame(p1), phi1 - theta, to_frame(p2),
                                              phi2 - theta)
    if out is None:
        return None
    y0p, x0p, a, b = out
    return (float(s * x0p + c * y0p), float(c * x0p - s * y0p), float(a), float(b))
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    pts = np.asarray(points, dtype=float)
    ph = np.asarray(phi, dtype=float)
    i, j = np.triu_indices(len(pts), k=1)
    if len(i) > max_pairs:
        pick = np.sort(np.random.default_rng(seed).choice(len(i), max_pairs, replace=False))
        i, j = i[pick], j[pick]
    far = np.hypot(*(pts[i] - pts[j]).T) >= 3
    i, j = i[far], j[far]
    H, W = shape
    lo_a, hi_a = min(a_range[0], b_range[0]), max(a_range[1], b_range[1])
    keys = []
    for k, theta in enumerate(theta_values):
        c, s = np.cos(theta), np.sin(theta)
        rot = np.column_stack([-s * pts[:, 1] + c * pts[:, 0], c * pts[:, 1] + s * pts[:, 0]])
        q = cvlib.hough.ellipses_from_pairs(rot[i], ph[i] - theta, rot[j], ph[j] - theta)
        q = q[np.all(np.isfinite(q), axis=1)]
        row0 = s * q[:, 1] + c * q[:, 0]
        col0 = c * q[:, 1] - s * q[:, 0]
        a, b = q[:, 2], q[:, 3]
        ok = ((row0 >= 0) & (row0 < H) & (col0 >= 0) & (col0 < W)
              & (a >= lo_a) & (a <= hi_a) & (b >= lo_a) & (b <= hi_a)
              & (((a >= a_range[0]) & (a <= a_range[1]) & (b >= b_range[0]) & (b <= b_range[1]))
                 | ((b >= a_range[0]) & (b <= a_range[1]) & (a >= b_range[0]) & (a <= b_range[1]))))
        keys.append(np.column_stack([np.rint(row0[ok]), np.rint(col0[ok]), np.rint(a[ok]),
                                     np.rint(b[ok]), np.full(ok.sum(), k)]))
    keys = np.vstack(keys).astype(int)
    # one integer per bin (the 5 indices in C order; ties go to the same bin as with rows)
    flat = np.ravel_multi_index(keys.T, keys.max(axis=0) + 1)
    uniq, counts = np.unique(flat, return_counts=True)
    row0, col0, a, b, k = np.unravel_index(uniq[np.argmax(counts)], keys.max(axis=0) + 1)
    theta = float(theta_values[k])
    if a < b:
        a, b, theta = b, a, theta + np.pi / 2
    return float(row0), float(col0), float(a), float(b), float(theta % np.pi)
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    corners = np.array([[side * np.sin(t), side * np.cos(t)] for t in np.arange(6) * np.pi / 3])
    pts, phis = [], []
    for k in range(6):
        p, q = corners[k], corners[(k + 1) % 6]
        mid = (p + q) / 2
        for t in np.linspace(0.05, 0.95, 2 * int(side)):
            pts.append(p + t * (q - p))
            phis.append(np.arctan2(-mid[0], -mid[1]))       # inward normal
    table = cvlib.hough.build_rtable(points=np.array(pts), phi=np.array(phis), ref=[0.0, 0.0],
                                     n_bins=n_bins)
    bins = np.concatenate([np.full(len(e), k) for k, e in enumerate(table.entries)])
    disp = np.vstack([e for e in table.entries if len(e)])
    return {"bins": bins.astype(int), "displacements": disp}
    ### END SOLUTION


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
    ### BEGIN SOLUTION
    rt = hexagon_rtable(side)
    n_bins = 72
    entries = [rt["displacements"][rt["bins"] == k] for k in range(n_bins)]
    table = cvlib.hough.RTable(n_bins, entries, np.zeros(2), -rt["displacements"])
    s, phi = cvlib.edges.gradient(np.asarray(image, dtype=float))
    A = cvlib.hough.generalized_hough(s, phi, table, mag_thresh=0.3 * s.max(),
                                      rotations=rotations, tol_bins=1)[0]
    best = A.max(axis=0)
    idx, _ = cvlib.hough.accumulator_peaks(best, min_distance=10, threshold=0, num_peaks=num)
    out = [[r, c, rotations[int(np.argmax(A[:, r, c]))]] for r, c in idx]
    return np.array(out, dtype=float)
    ### END SOLUTION

"""Chapter 6 exercises: Texture (Ballard & Brown, Exercises 6.1-6.8).

Conventions of the chapter: images are ``f[row, col]``; image points in the camera frame have
x right, y *up*, origin at the image centre (``cvlib.geometry.rc_to_xy``); a plane is
``n . X = d`` with unit normal n pointing away from the camera (n_z > 0), and the focal length
is in pixels. You may use numpy, scipy and cvlib's lower-level functions (edges, plotting, data),
but write each exercise's own algorithm yourself.
"""
import numpy as np
from scipy import ndimage as ndi

# --- Exercise 6.1 ---


def resolution_is_appropriate(texel_sets, areas, min_texels=10, min_area=4.0, tol=None):
    """Exercise 6.1: decide from the texels of several windows whether the resolution suits.

    §6.2 says a texture exists only over a range of resolutions: with too few texels per window
    (too close) the pattern changes as the window moves; with texels of a pixel or two (too
    far) they blur into a tone; at the right resolution every window "looks the same". Make
    that an algorithm. Each window k gives a feature matrix ``texel_sets[k]`` (n_k texels x m
    *linear* features, e.g. area and elongation) and the texels' areas ``areas[k]`` (pixels).

    Accept the resolution when every window holds at least `min_texels` texels, the texels'
    mean area is at least `min_area` pixels, and the windows look the same: design a statistic
    ``max_window_discrepancy`` that says how far the windows' features differ from one window
    to the next, *relative to how much they vary within a window* (so that it does not depend
    on a feature's units, and every feature counts), and accept when it is at most `tol`
    (``None``: a default tolerance of your choice, which must accept windows drawn from one
    distribution and reject windows whose means differ by several within-window deviations).

    Returns
    -------
    (bool, dict)
        The verdict and ``{"min_count": int, "mean_area": float,
        "max_window_discrepancy": float}`` (the fewest texels in any window, the mean texel
        area over all windows, and your statistic: 0 for identical windows, growing as they
        differ).
    """
    ### BEGIN SOLUTION
    # One design: |window mean - median of the window means| / pooled within-window SD (the
    # square root of the mean of the windows' variances), the largest over windows and
    # features; tolerance 1 (windows of 30 texels drawn from one distribution stay below 0.5).
    if tol is None:
        tol = 1.0
    sets = [np.atleast_2d(np.asarray(s, dtype=float)) for s in texel_sets]
    counts = [len(s) for s in sets]
    all_areas = np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in areas])
    diag = {"min_count": int(min(counts)), "mean_area": float(all_areas.mean()),
            "max_window_discrepancy": float("inf")}
    usable = [s for s in sets if len(s) >= 2]
    if len(usable) >= 2:
        means = np.array([s.mean(axis=0) for s in usable])
        pooled = np.sqrt(np.mean([s.var(axis=0, ddof=1) for s in usable], axis=0))
        pooled = np.where(pooled > 0, pooled, np.inf)
        diag["max_window_discrepancy"] = float(np.max(np.abs(means - np.median(means, axis=0))
                                                      / pooled))
    ok = (diag["min_count"] >= min_texels and diag["mean_area"] >= min_area
          and diag["max_window_discrepancy"] <= tol)
    return bool(ok), diag
    ### END SOLUTION


# --- Exercise 6.2 ---


def checkerboard_parallel(height, width, seed_row, seed_col, start=0):
    """Exercise 6.2: run the checkerboard array grammar in parallel and count the steps.

    The grammar of §6.3.4: ``S -> 0 | 1``, ``0_x b -> 0_x 1``, ``1_x b -> 1_x 0``. Start from a
    ``height x width`` array of blanks with S at (seed_row, seed_col); rewrite S to `start`
    (0 or 1) - that step is not counted - then, in each *parallel* step, rewrite every blank
    that has a non-blank 4-neighbour, all at once (the rules never conflict: why?). Stop when
    no blank is left.

    Returns
    -------
    (array, int)
        The final (height, width) int array of 0/1, and the number of parallel steps.
    """
    ### BEGIN SOLUTION
    B = -1
    a = np.full((height, width), B, dtype=int)
    a[seed_row, seed_col] = start
    steps = 0
    while np.any(a == B):
        padded = np.pad(a, 1, constant_values=B)
        new = a.copy()
        for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
            neighbour = padded[1 + dr:1 + dr + height, 1 + dc:1 + dc + width]
            fill = (new == B) & (neighbour != B)
            new[fill] = 1 - neighbour[fill]    # 0_x b -> 0_x 1 and 1_x b -> 1_x 0
        a = new
        steps += 1
    return a, steps
    ### END SOLUTION


def parallel_suitability():
    """Exercise 6.2: which kinds of grammar allow parallel rule application?

    Return a dict ``{"shape": bool, "tree": bool, "array": bool}``: True where the rules can be
    applied in parallel without arbitration (independent, non-conflicting rewrites), False
    where simultaneous applications can conflict. Argue it in ``ANSWER_6_2`` with the examples
    of §6.3: the hexagon grammar, the wire-braid tree grammar and the checkerboard grammar.
    """
    ### BEGIN SOLUTION
    return {"shape": False, "tree": True, "array": True}
    ### END SOLUTION


# Exercise 6.2, written part (graded by hand): which kinds of grammar can be applied in parallel
# without arbitration, and why? Use the hexagon, wire-braid and checkerboard grammars of §6.3.
ANSWER_6_2 = """
### BEGIN SOLUTION
Array grammars whose rules are local and consistent run like a cellular automaton: on the
checkerboard every blank next to a filled cell gets the same value from every neighbour, so
all can be rewritten at once, and the board fills in as many steps as the farthest cell is
from the seed (H + W - 2 from a corner). Tree grammars are context free: sibling subtrees
expand independently, in parallel. Shape-grammar rules match and add geometry under
similarity; two applications can claim overlapping space (two markers growing into one site
of the honeycomb), so parallel application needs arbitration.
### END SOLUTION
"""


# --- Exercise 6.3 ---


def grammar_classes():
    """Exercise 6.3: are the three kinds of grammar, as defined in §6.3, context free?

    Return ``{"shape": ..., "tree": ..., "array": ...}`` with each value "context-free",
    "context-sensitive" or "unrestricted" (argue your classes in ``ANSWER_6_3``).
    """
    ### BEGIN SOLUTION
    return {"shape": "context-sensitive", "tree": "context-free", "array": "context-sensitive"}
    ### END SOLUTION


def is_context_free(rules):
    """Exercise 6.3: decide whether a rule set is context free.

    `rules` is a list of ``(lhs, rhs)`` pairs; a left side is a list of symbols (strings) - a
    one-symbol list for a string or tree rule, a list of the cells for an array rule, a list of
    element labels for a shape rule. Symbols starting with an upper-case letter are
    non-terminals. A grammar is context free when every left side is a single non-terminal.
    """
    ### BEGIN SOLUTION
    return all(len(lhs) == 1 and str(lhs[0])[:1].isupper() for lhs, _ in rules)
    ### END SOLUTION


def raster_string_distance(width, cell_a, cell_b):
    """Exercise 6.3: how far apart two array cells end up when the array is written as a string.

    Translating an array grammar into a string grammar means writing the array row by row. For
    an array `width` columns wide, return the distance between the string positions of cells
    ``cell_a`` and ``cell_b`` (each (row, col)). What this means for an array rule's context
    belongs in ``ANSWER_6_3``.
    """
    ### BEGIN SOLUTION
    (ra, ca), (rb, cb) = cell_a, cell_b
    return int(abs((ra * width + ca) - (rb * width + cb)))
    ### END SOLUTION


# Exercise 6.3, written part (graded by hand): are the three kinds of grammar context free or
# context sensitive, and what does translating array grammars into string grammars cost?
ANSWER_6_3 = """
### BEGIN SOLUTION
Tree grammars rewrite one non-terminal at a time, whatever surrounds it: context free
(regular tree grammars). Array grammars need neighbours and blanks on the left side: context
sensitive (isometric). Shape grammars match a geometric arrangement under similarity
transforms: context sensitive. Any of them can be simulated by a string grammar over a
raster scan, but 2-D adjacency becomes distance `width` in the string, so rules must carry
that context explicitly and grow enormously; the 2-D forms are useful because adjacency is
native.
### END SOLUTION
"""


# --- Exercise 6.4 ---


def detect_texels_ght(f, template, threshold=0.5, min_distance=None):
    """Exercise 6.4: detect copies of a texel with the generalized Hough transform (§4.3).

    Build an R-table from the edge pixels of `template` (a small grey-level image of one texel):
    for each edge pixel, its gradient direction (quantised, say into 36 bins) and the vector
    from it to the reference point (the template's centre). Then let every edge pixel of `f`
    vote for the reference-point positions listed under its own gradient direction. Smooth the
    accumulator a little and return the local maxima above ``threshold * max``, at least
    `min_distance` apart (default: half the template's smaller side).

    Returns
    -------
    (k, 2) float ndarray
        Detected texel centres, (row, col).
    """
    ### BEGIN SOLUTION
    from skimage.feature import peak_local_max

    import cvlib

    def edges(img):
        g = ndi.gaussian_filter(np.asarray(img, dtype=float), 1.0)
        gx, gy = cvlib.edges.sobel(g)
        mag = np.hypot(gx, gy)
        return mag > 0.3 * mag.max(), np.arctan2(gy, gx)

    n_bins = 36
    t = np.asarray(template, dtype=float)
    background = float(np.mean(t[[0, 0, -1, -1], [0, -1, 0, -1]]))      # the corners
    t_edge, t_phi = edges(np.pad(t, 4, mode="constant", constant_values=background))
    ref = (np.array(t_edge.shape) - 1) / 2
    rr, cc = np.nonzero(t_edge)
    bins = ((t_phi[rr, cc] + np.pi) / (2 * np.pi) * n_bins).astype(int) % n_bins
    table = {b: np.column_stack([ref[0] - rr[bins == b], ref[1] - cc[bins == b]])
             for b in range(n_bins)}
    e, phi = edges(f)
    acc = np.zeros(np.shape(f))
    er, ec = np.nonzero(e)
    eb = ((phi[er, ec] + np.pi) / (2 * np.pi) * n_bins).astype(int) % n_bins
    for b in range(n_bins):
        sel = eb == b
        if not sel.any() or len(table[b]) == 0:
            continue
        votes = np.rint(np.column_stack([er[sel], ec[sel]])[:, None, :] + table[b][None])
        votes = votes.reshape(-1, 2).astype(int)
        ok = (votes[:, 0] >= 0) & (votes[:, 0] < acc.shape[0]) & (votes[:, 1] >= 0) & \
            (votes[:, 1] < acc.shape[1])
        np.add.at(acc, (votes[ok, 0], votes[ok, 1]), 1)
    acc = ndi.gaussian_filter(acc, 1.0)
    if min_distance is None:
        min_distance = max(1, min(t.shape) // 2)
    peaks = peak_local_max(acc, min_distance=int(min_distance), threshold_rel=threshold,
                           exclude_border=False)
    return peaks.astype(float).reshape(-1, 2)
    ### END SOLUTION


# --- Exercise 6.5 ---


def local_scale_map(f, window=31):
    """Exercise 6.5: a map of the local texture scale, to cope with near and far grass.

    Near grass shows blades; far grass is fuzzy and uniform - the same texture at different
    scales. One way to handle it is to measure the local scale and adapt the analysis to it.
    Estimate a local scale (pixels) at every pixel as
    ``sqrt(local variance / local mean of the squared gradient magnitude)``, both local
    statistics averaged over a ``window x window`` neighbourhood (use ``np.gradient`` for the
    gradient). For a texture of elements about s pixels across this grows like s.

    Returns
    -------
    (H, W) ndarray
    """
    ### BEGIN SOLUTION
    f = np.asarray(f, dtype=float)
    mean = ndi.uniform_filter(f, window)
    var = np.maximum(ndi.uniform_filter(f * f, window) - mean ** 2, 0.0)
    gr, gc = np.gradient(f)
    g2 = ndi.uniform_filter(gr ** 2 + gc ** 2, window)
    return np.sqrt(var / np.maximum(g2, 1e-12))
    ### END SOLUTION


# Exercise 6.5, written part (graded by hand): how can one analysis handle grass near by and far
# away?
ANSWER_6_5 = """
### BEGIN SOLUTION
Treat scale as a variable: estimate it locally, then analyse each part at its own scale (a
pyramid, §3.7, or windows whose size follows the local scale); or estimate the texture
gradient (§6.5) and rectify the plane so that near and far grass have the same scale. Near
grass can be described structurally (blades as texels), far grass statistically.
### END SOLUTION
"""


# --- Exercise 6.6 ---


def mask_spectral_distribution(mask, n=64, radii=None, edges=None):
    """Exercise 6.6: how a Laws mask's power spreads over Fourier rings and sectors.

    Zero-pad the mask to ``n x n``, take ``|H|^2`` of its DFT and shift it so that DC is at
    ``(n//2, n//2)``; use frequencies ``U = col - n//2`` and ``V = n//2 - row`` (up). Return the
    fraction of the total power (DC included) in each ring ``radii[k] <= sqrt(U^2 + V^2) <
    radii[k+1]`` and in each sector ``edges[k] <= atan2(V, U) mod pi < edges[k+1]``.
    Defaults: 4 equal rings over ``[0, sqrt(2) n / 2]`` (the last edge a hair beyond, so the
    corners are included) and 4 sectors of pi/4. Each set of fractions sums to 1 (DC lies at
    theta = 0, in the first sector).

    Returns
    -------
    (ring_fractions, sector_fractions) : two 1-D ndarrays
    """
    ### BEGIN SOLUTION
    h = np.asarray(mask, dtype=float)
    P = np.abs(np.fft.fftshift(np.fft.fft2(h, (n, n)))) ** 2
    rows, cols = np.indices((n, n))
    U, V = cols - n // 2, n // 2 - rows
    r = np.hypot(U, V)
    theta = np.mod(np.arctan2(V, U), np.pi)
    if radii is None:
        radii = np.linspace(0, np.sqrt(2) * n / 2, 5)
        radii[-1] += 1e-9
    if edges is None:
        edges = np.linspace(0, np.pi, 5)
    total = P.sum()
    rings = np.array([P[(r >= a) & (r < b)].sum() for a, b in zip(radii[:-1], radii[1:])])
    sectors = np.array([P[(theta >= a) & (theta < b)].sum() for a, b in zip(edges[:-1],
                                                                            edges[1:])])
    return rings / total, sectors / total
    ### END SOLUTION


def separable_response(row_vector, col_vector, n=64):
    """Exercise 6.6: the 2-D frequency response of a Laws mask from its two 1-D vectors.

    A mask ``outer(a, b)`` (a down the rows, b along the columns) is separable, so its n x n
    DFT magnitude is the outer product of the two 1-D DFT magnitudes (each zero-padded to n).
    Return that product (unshifted, numpy's frequency order). Compare it with the 2-D DFT of
    the mask and with the rings and wedges of Fig. 6.18 (the comparison is ``ANSWER_6_6``).
    """
    ### BEGIN SOLUTION
    a = np.abs(np.fft.fft(np.asarray(row_vector, dtype=float), n))
    b = np.abs(np.fft.fft(np.asarray(col_vector, dtype=float), n))
    return np.outer(a, b)
    ### END SOLUTION


# Exercise 6.6, written part (graded by hand): how do Laws' energies relate to the ring and
# sector bins of Fig. 6.18?
ANSWER_6_6 = """
### BEGIN SOLUTION
Each Laws mask is a separable filter whose response is the product of two smooth 1-D
responses; it is a soft, overlapping band-pass (L5L5 low-pass, R5R5 at the corners, E5L5
along the vertical frequencies), not an ideal ring or wedge. The windowed |response| average
estimates the local energy in that band (Parseval), so the energies are local, smooth-band
versions of the ring and sector features, computed without a transform.
### END SOLUTION
"""


# --- Exercise 6.7 ---


def area_law_coefficients(xy, areas):
    """Exercise 6.7: fit the perspective law of the texels' image areas on a plane.

    On a plane seen in perspective, a texel's image area follows
    ``A^(1/3) = alpha x + beta y + gamma`` with ``(alpha, beta, gamma)`` proportional to
    ``(n_x, n_y, f n_z)`` (see §6.5 in the book notebook). Fit it by least squares to texel
    centres ``xy`` (N x 2, camera frame) and areas (N,), and return ``(alpha, beta, gamma)``.
    """
    ### BEGIN SOLUTION
    xy = np.asarray(xy, dtype=float)
    A = np.column_stack([xy, np.ones(len(xy))])
    coef = np.linalg.lstsq(A, np.cbrt(np.asarray(areas, dtype=float)), rcond=None)[0]
    return tuple(float(c) for c in coef)
    ### END SOLUTION


def rectify_plane(f, normal, focal, out_shape, zoom=1.0):
    """Exercise 6.7: the fronto-parallel view of a textured plane seen in perspective.

    Make the fronto-parallel view of the textured plane with unit `normal` (n_z > 0): take the
    plane through the camera-frame point (0, 0, 1) on the optical axis, with in-plane axes
    ``e1 = (-sin t, cos t, 0)`` and ``e2 = n x e1`` (t the tilt ``atan2(n_y, n_x)``; for a
    fronto-parallel plane use x and y). Output pixel (row, col) is the plane point
    ``X0 + s ((col - (w-1)/2) e1 - (row - (h-1)/2) e2)`` with ``s = 1 / (focal * zoom)``
    (the output's centre is the optical axis, like the input's); sample `f`
    where that point projects, ``(x, y) = focal (X/Z, Y/Z)``, with bilinear interpolation
    (0 outside).

    Returns
    -------
    (h, w) ndarray
    """
    ### BEGIN SOLUTION
    n = np.asarray(normal, dtype=float)
    n = n / np.linalg.norm(n)
    if np.hypot(n[0], n[1]) < 1e-12:
        e1, e2 = np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    else:
        t = np.arctan2(n[1], n[0])
        e1 = np.array([-np.sin(t), np.cos(t), 0.0])
        e2 = np.cross(n, e1)
    h, w = out_shape
    s = 1.0 / (focal * zoom)
    rows, cols = np.indices((h, w), dtype=float)
    X = np.array([0, 0, 1.0])[:, None, None] + s * ((cols - (w - 1) / 2) * e1[:, None, None]
                                                    - (rows - (h - 1) / 2) * e2[:, None, None])
    x, y = focal * X[0] / X[2], focal * X[1] / X[2]
    H, W = np.shape(f)
    img_rows, img_cols = (H - 1) / 2 - y, x + (W - 1) / 2
    return ndi.map_coordinates(np.asarray(f, dtype=float), [img_rows, img_cols], order=1,
                               cval=0.0)
    ### END SOLUTION


# Exercise 6.7, written part (graded by hand): the texture gradient is a gradient of what, what
# causes it, and how is it removed?
ANSWER_6_7 = """
### BEGIN SOLUTION
A gradient of texel size (projected area), and with it of density and of shape
(foreshortening), caused by perspective: texels farther from the camera project smaller, so
over a slanted plane the projected texel area changes steadily in the direction of tilt. With
A^(1/3) = alpha x + beta y + gamma the direction of (alpha, beta) is the tilt and its size,
with the focal length, the slant; rectifying the plane with that orientation removes the
gradient, so texture measures no longer depend on it.
### END SOLUTION
"""


# --- Exercise 6.8 ---


def texture_region_grow(f, block=8, tau=2.0, min_size=1024):
    """Exercise 6.8: a texture region grower.

    Segment `f` into regions of similar texture: (1) compute texture features of every
    ``block x block`` cell - e.g. the block means of Laws' energies for the four masks of
    Fig. 6.19 (``cvlib.texture.laws_energy`` may be used); (2) z-score each feature over
    the blocks (a constant feature must not produce NaNs); (3) grow regions over the block
    grid: an unlabelled block seeds a region, which absorbs 4-neighbours whose feature vector
    is within `tau` of the region's mean; (4) merge regions smaller than `min_size` pixels into
    their most similar neighbour; (5) return the labels at pixel resolution (pixels beyond the
    last whole block take the nearest block's label).

    Returns
    -------
    (H, W) int ndarray
        Labels 1, 2, ... (no 0).
    """
    ### BEGIN SOLUTION
    from collections import deque

    import cvlib
    f = np.asarray(f, dtype=float)
    E = cvlib.texture.laws_energy(f)
    nr, nc = f.shape[0] // block, f.shape[1] // block
    X = E[:nr * block, :nc * block].reshape(nr, block, nc, block, -1).mean(axis=(1, 3))
    mu, sd = X.reshape(-1, X.shape[2]).mean(0), X.reshape(-1, X.shape[2]).std(0)
    Z = np.where(sd > 1e-12, (X - mu) / np.where(sd > 1e-12, sd, 1), 0.0)
    lab = np.zeros((nr, nc), int)
    n = 0
    for r0 in range(nr):
        for c0 in range(nc):
            if lab[r0, c0]:
                continue
            n += 1
            lab[r0, c0] = n
            total, count, queue = Z[r0, c0].copy(), 1, deque([(r0, c0)])
            while queue:
                r, c = queue.popleft()
                for rr, cc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
                    if 0 <= rr < nr and 0 <= cc < nc and not lab[rr, cc] and \
                            np.linalg.norm(Z[rr, cc] - total / count) < tau:
                        lab[rr, cc] = n
                        total += Z[rr, cc]
                        count += 1
                        queue.append((rr, cc))
    min_blocks = int(np.ceil(min_size / block ** 2))
    while True:
        ids, counts = np.unique(lab, return_counts=True)
        small = ids[counts < min_blocks]
        if len(small) == 0 or len(ids) == 1:
            break
        k = small[0]
        ring = ndi.binary_dilation(lab == k) & (lab != k)
        nbrs = np.unique(lab[ring])
        mk = Z[lab == k].mean(axis=0)
        lab[lab == k] = min(nbrs, key=lambda j: np.linalg.norm(Z[lab == j].mean(axis=0) - mk))
    _, lab = np.unique(lab, return_inverse=True)
    lab = lab.reshape(nr, nc) + 1
    rows = np.minimum(np.arange(f.shape[0]) // block, nr - 1)
    cols = np.minimum(np.arange(f.shape[1]) // block, nc - 1)
    return lab[np.ix_(rows, cols)]
    ### END SOLUTION

# Chapter 6 exercises: the STUDENT version.
# GENERATED from solutions/ch06.py by `cvlib generate`; maintainers edit that
# file, never this one. Students: replace each `raise NotImplementedError(...)` below
# with your code, then run the checks in ch06.ipynb (or cvlib.check("N.M")).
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
    raise NotImplementedError('Exercise 6.1: decide from the texels of several windows whether the resolution suits.')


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
    raise NotImplementedError('Exercise 6.2: run the checkerboard array grammar in parallel and count the steps.')


def parallel_suitability():
    """Exercise 6.2: which kinds of grammar allow parallel rule application?

    Return a dict ``{"shape": bool, "tree": bool, "array": bool}``: True where the rules can be
    applied in parallel without arbitration (independent, non-conflicting rewrites), False
    where simultaneous applications can conflict. Argue it in the notebook with the examples of
    §6.3: the hexagon grammar (two markers on neighbouring hexagons may both grow into the same
    site), the wire-braid tree grammar (sibling subtrees expand independently) and the
    checkerboard (local rules that agree).
    """
    raise NotImplementedError('Exercise 6.2: which kinds of grammar allow parallel rule application?')


# --- Exercise 6.3 ---


def grammar_classes():
    """Exercise 6.3: are the three kinds of grammar, as defined in §6.3, context free?

    Return ``{"shape": ..., "tree": ..., "array": ...}`` with each value "context-free" or
    "context-sensitive".
    """
    raise NotImplementedError('Exercise 6.3: are the three kinds of grammar, as defined in §6.3, context free?')


def is_context_free(rules):
    """Exercise 6.3: decide whether a rule set is context free.

    `rules` is a list of ``(lhs, rhs)`` pairs; a left side is a list of symbols (strings) - a
    one-symbol list for a string or tree rule, a list of the cells for an array rule, a list of
    element labels for a shape rule. Symbols starting with an upper-case letter are
    non-terminals. A grammar is context free when every left side is a single non-terminal.
    """
    raise NotImplementedError('Exercise 6.3: decide whether a rule set is context free.')


def raster_string_distance(width, cell_a, cell_b):
    """Exercise 6.3: how far apart two array cells end up when the array is written as a string.

    Translating an array grammar into a string grammar means writing the array row by row. For
    an array `width` columns wide, return the distance between the string positions of cells
    ``cell_a`` and ``cell_b`` (each (row, col)). Vertically adjacent cells end up `width`
    symbols apart: the 2-D adjacency that array rules use as context is lost.
    """
    raise NotImplementedError('Exercise 6.3: how far apart two array cells end up when the array is written as a string.')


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
    raise NotImplementedError('Exercise 6.4: detect copies of a texel with the generalized Hough transform (§4.3).')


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
    raise NotImplementedError('Exercise 6.5: a map of the local texture scale, to cope with near and far grass.')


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
    raise NotImplementedError("Exercise 6.6: how a Laws mask's power spreads over Fourier rings and sectors.")


def separable_response(row_vector, col_vector, n=64):
    """Exercise 6.6: the 2-D frequency response of a Laws mask from its two 1-D vectors.

    A mask ``outer(a, b)`` (a down the rows, b along the columns) is separable, so its n x n
    DFT magnitude is the outer product of the two 1-D DFT magnitudes (each zero-padded to n).
    Return that product (unshifted, numpy's frequency order). Compare it with the 2-D DFT of
    the mask to see that Laws' masks are smooth separable band-passes, not the sharp rings and
    wedges of Fig. 6.18.
    """
    raise NotImplementedError('Exercise 6.6: the 2-D frequency response of a Laws mask from its two 1-D vectors.')


# --- Exercise 6.7 ---


def area_law_coefficients(xy, areas):
    """Exercise 6.7: quantify the texture gradient as a gradient of texel size.

    On a plane seen in perspective, a texel's image area follows
    ``A^(1/3) = alpha x + beta y + gamma`` with ``(alpha, beta, gamma)`` proportional to
    ``(n_x, n_y, f n_z)`` (see §6.5 in the book notebook). Fit it by least squares to texel
    centres ``xy`` (N x 2, camera frame) and areas (N,), and return ``(alpha, beta, gamma)``.
    The gradient is (alpha, beta): its direction is the tilt.
    """
    raise NotImplementedError('Exercise 6.7: quantify the texture gradient as a gradient of texel size.')


def rectify_plane(f, normal, focal, out_shape, zoom=1.0):
    """Exercise 6.7: remove the texture gradient by rectifying the plane.

    Make the fronto-parallel view of the textured plane with unit `normal` (n_z > 0): take the
    plane through the camera-frame point (0, 0, 1) on the optical axis, with in-plane axes
    ``e1 = (-sin t, cos t, 0)`` and ``e2 = n x e1`` (t the tilt ``atan2(n_y, n_x)``; for a
    fronto-parallel plane use x and y). Output pixel (row, col) is the plane point
    ``X0 + s ((col - (w-1)/2) e1 - (row - (h-1)/2) e2)`` with ``s = 1 / (focal * zoom)``
    (the output's centre is the optical axis, like the input's); sample `f`
    where that point projects, ``(x, y) = focal (X/Z, Y/Z)``, with bilinear interpolation
    (0 outside). On the result, equal texels have equal size and circles are circles.

    Returns
    -------
    (h, w) ndarray
    """
    raise NotImplementedError('Exercise 6.7: remove the texture gradient by rectifying the plane.')


# --- Exercise 6.8 ---


def texture_region_grow(f, block=8, tau=2.0, min_size=1024):
    """Exercise 6.8: a texture region grower.

    Segment `f` into regions of similar texture: (1) compute texture features of every
    ``block x block`` cell - e.g. the block means of Laws' energies for the four masks of
    Fig. 6.19 (``cvlib.texture_laws.laws_energy`` may be used); (2) z-score each feature over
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
    raise NotImplementedError('Exercise 6.8: a texture region grower.')

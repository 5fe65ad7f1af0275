# Chapter 5 exercises: the STUDENT version.
# GENERATED from solutions/ch05.py by `cvlib generate`; maintainers edit that
# file, never this one. Students: replace each `raise NotImplementedError(...)` below
# with your code, then run the checks in ch05.ipynb (or cvlib.check("N.M")).
"""Chapter 5 exercises: Region Growing (Ballard & Brown, Exercises 5.1-5.7).

Conventions of the chapter: images and label images are ``labels[row, col]``; regions are
4-connected; label 0 is background in binary images, and partitions label every pixel 1..K. A
*crack* is the unit edge between two 4-adjacent pixels; perimeters and common boundaries are
counted in cracks, image-border cracks included. Lattice vertex (i, j), 0 <= i <= rows,
0 <= j <= cols, is the corner between pixels (i-1, j-1), (i-1, j), (i, j-1) and (i, j). Volumes
are ``labels3d[plane, row, col]``. Write plain Python and numpy (scipy is allowed too).
"""
import numpy as np


# --- Exercise 5.1 ---------------------------------------------------------------------------------

def blob_first_pass(mask):
    """Exercise 5.1: the first raster scan of blob colouring (Algorithm 5.1, corrected).

    Scan `mask` (a 2-D array of 0/1 or bool) row by row, left to right, with the L-shaped
    template: x_U above the current pixel x_C, x_L to its left (outside the image counts as 0).
    A 1-pixel copies the colour of x_L if x_L is 1, otherwise of x_U if x_U is 1; when both are
    1 and their colours differ, record the pair (colour(x_L), colour(x_U)) as equivalent; when
    neither is 1, give x_C a new colour (1, 2, 3, ... in the order they are needed).

    Returns
    -------
    provisional : (M, N) int ndarray
        The colours after the scan (0 on the background).
    equivalences : list of (int, int)
        The equivalent pairs, in the order the scan found them.
    """
    raise NotImplementedError('Exercise 5.1: the first raster scan of blob colouring (Algorithm 5.1, corrected).')


def resolve_equivalences(provisional, equivalences):
    """Exercise 5.1: replace every colour by one label per equivalence class.

    Colours linked by a chain of equivalent pairs (1~2 and 2~5 make 1, 2 and 5 one class) must
    end up with the same label. Number the classes 1..K; 0 stays 0.

    Returns
    -------
    (M, N) int ndarray
    """
    raise NotImplementedError('Exercise 5.1: replace every colour by one label per equivalence class.')


def blob_labels(mask):
    """Exercise 5.1: the 4-connected blobs of `mask`, labelled 1..K (0 = background)."""
    raise NotImplementedError('Exercise 5.1: the 4-connected blobs of `mask`, labelled 1..K (0 = background).')


def passes_needed():
    """Exercise 5.1: how many passes over the image does blob colouring need (an int)?

    One raster scan is not enough by itself (a U-shaped blob gets two colours whose
    equivalence appears only at its bottom); say how many passes over the image the whole
    algorithm, with the equivalences resolved, needs.
    """
    raise NotImplementedError('Exercise 5.1: how many passes over the image does blob colouring need (an int)?')


# --- Exercise 5.2 ---------------------------------------------------------------------------------

def crack_statistics(labels, f, T1):
    """Exercise 5.2: perimeters, common boundaries and weak-crack counts of a partition.

    Parameters
    ----------
    labels : (M, N) int array
        A partition.
    f : (M, N) float array
        Grey levels; the crack between x_i and x_j is weak when |f(x_i) - f(x_j)| < T1.
    T1 : float

    Returns
    -------
    dict
        ``perimeters``: {label: P} (cracks on the region's boundary, image border included);
        ``common``: {(i, j): I} for every adjacent pair i < j (cracks between them);
        ``weak``: {(i, j): W} (the weak ones among those; 0 allowed).
    """
    raise NotImplementedError('Exercise 5.2: perimeters, common boundaries and weak-crack counts of a partition.')


def merged_perimeter(P_i, P_j, I):
    """Exercise 5.2: the perimeter of R_i U R_j from P_i, P_j and their common boundary I."""
    raise NotImplementedError('Exercise 5.2: the perimeter of R_i U R_j from P_i, P_j and their common boundary I.')


def phagocyte_bound(I, P_max, T2):
    """Exercise 5.2 (b): the upper bound on P(R_i U R_j) when Eq. 5.11 allows the merge.

    With P_min = min(P_i, P_j) and P_max = max(P_i, P_j), and the merge condition
    W / P_min >= T2 (Eq. 5.11), show that the merged perimeter is at most a bound that depends
    only on I, P_max and T2, and return that bound.
    """
    raise NotImplementedError('Exercise 5.2 (b): the upper bound on P(R_i U R_j) when Eq. 5.11 allows the merge.')


def critical_T2():
    """Exercise 5.2: above which value of T2 can a phagocyte merge never make the merged
    perimeter larger than the larger region's (return the number)?"""
    raise NotImplementedError('Exercise 5.2: above which value of T2 can a phagocyte merge never make the merged')


# --- Exercise 5.3 ---------------------------------------------------------------------------------

def histogram_modes(hist, smooth_sigma=2.0, min_prominence=0.02):
    """Exercise 5.3: find the peaks of a histogram and the valleys between them.

    Smooth the counts with a Gaussian of `smooth_sigma` bins; a peak is a local maximum of the
    smoothed histogram (a mode in the first or last bin counts) whose *prominence* — its height
    above the higher of the two lowest points that separate it from higher ground (or from the
    ends) — is at least `min_prominence` times the smoothed maximum. A constant histogram has no
    peak. Between each two consecutive peaks, the valley is the bin of the smoothed minimum.

    Returns
    -------
    peaks : (P,) int ndarray
        Bin indices, ascending.
    valleys : (P - 1,) int ndarray
    """
    raise NotImplementedError('Exercise 5.3: find the peaks of a histogram and the valleys between them.')


# --- Exercise 5.4 ---------------------------------------------------------------------------------

def neighbour_lists(labels):
    """Exercise 5.4: every region's list of 4-adjacent regions: {label: sorted list}."""
    raise NotImplementedError("Exercise 5.4: every region's list of 4-adjacent regions: {label: sorted list}.")


def merge_regions(lists, i, j):
    """Exercise 5.4: merge region j into region i in a neighbour-list structure.

    `lists` is {label: list of neighbours} (symmetric). Return ``(new_lists, touched)``: the
    lists after the merge (j gone; i adjacent to the union of both neighbourhoods, never to
    itself) and the number of lists you modified or read besides i's and j's (a good design
    only visits the neighbours of i and j).
    """
    raise NotImplementedError('Exercise 5.4: merge region j into region i in a neighbour-list structure.')


# --- Exercise 5.5 ---------------------------------------------------------------------------------

def junction_degrees(labels):
    """Exercise 5.5: count the interior lattice vertices where 3 and where 4 boundary cracks
    meet: {3: n3, 4: n4} (a key may be left out when its count is 0)."""
    raise NotImplementedError('Exercise 5.5: count the interior lattice vertices where 3 and where 4 boundary cracks')


def generic_junction_degree():
    """Exercise 5.5: the number of regions that meet at a junction in general position (int)."""
    raise NotImplementedError('Exercise 5.5: the number of regions that meet at a junction in general position (int).')


# Exercise 5.5, written part (graded by hand): which kind of junction dominates, and why?
ANSWER_5_5 = """
Your answer to Exercise 5.5 (in words and equations; graded by hand).
"""


# --- Exercise 5.6 ---------------------------------------------------------------------------------

def _voxel_stack(lab, offsets):
    """The labels around every interior lattice element, one array per offset."""
    p, r, c = lab.shape
    return [lab[dz:p - 1 + dz, dy:r - 1 + dy, dx:c - 1 + dx] for dz, dy, dx in offsets]


def cell_complex_3d(labels3d):
    """Exercise 5.6: count the cells of a 3-D partition.

    Volumes (3-cells) are the regions; faces (2-cells) the pairs of volumes sharing at least one
    voxel face; junction curves (1-cells) the maximal lines of lattice edges around which three or
    more volumes meet (counted as separate curves between junction points, where curves of
    different volume sets meet); junction points (0-cells) those meeting points. Count only
    lattice elements inside the volume (not on its outer surface).

    Returns
    -------
    dict
        ``volumes``, ``faces``, ``curves``, ``points`` (ints).
    """
    raise NotImplementedError('Exercise 5.6: count the cells of a 3-D partition.')


def needs_new_structure():
    """Exercise 5.6: does the 3-D generalisation need a structure beyond the adjacency graph and
    its dual (True or False)?"""
    raise NotImplementedError('Exercise 5.6: does the 3-D generalisation need a structure beyond the adjacency graph and')


# --- Exercise 5.7 ---------------------------------------------------------------------------------

def volume_adjacency(labels3d):
    """Exercise 5.7: the face-adjacency graph of a 3-D partition as {(i, j): voxel faces}, i < j.
    """
    raise NotImplementedError('Exercise 5.7: the face-adjacency graph of a 3-D partition as {(i, j): voxel faces}, i < j.')


def merge_volumes(adjacency, i, j):
    """Exercise 5.7: merge volume j into volume i in the face-adjacency records.

    Delete the faces between i and j, move j's faces to i (adding the counts of faces i and j
    both share with a third volume), and return the new {(a, b): faces} dict (a < b).
    """
    raise NotImplementedError('Exercise 5.7: merge volume j into volume i in the face-adjacency records.')

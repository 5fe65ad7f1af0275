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
    ### BEGIN SOLUTION
    mask = np.asarray(mask).astype(bool)
    rows, cols = mask.shape
    colour = np.zeros((rows, cols), dtype=np.int64)
    pairs, k = [], 1
    for r in range(rows):
        for c in range(cols):
            if not mask[r, c]:
                continue
            left = colour[r, c - 1] if c > 0 else 0
            up = colour[r - 1, c] if r > 0 else 0
            if left and up:
                colour[r, c] = left
                if left != up and (left, up) not in pairs:
                    pairs.append((int(left), int(up)))
            elif left or up:
                colour[r, c] = left or up
            else:
                colour[r, c] = k
                k += 1
    return colour, pairs
    ### END SOLUTION


def resolve_equivalences(provisional, equivalences):
    """Exercise 5.1: replace every colour by one label per equivalence class.

    Colours linked by a chain of equivalent pairs (1~2 and 2~5 make 1, 2 and 5 one class) must
    end up with the same label. Number the classes 1..K; 0 stays 0.

    Returns
    -------
    (M, N) int ndarray
    """
    ### BEGIN SOLUTION
    provisional = np.asarray(provisional, dtype=np.int64)
    parent = list(range(int(provisional.max()) + 1))

    def root(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in equivalences:
        ra, rb = root(int(a)), root(int(b))
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    roots = np.array([root(a) for a in range(len(parent))])
    classes = {0: 0}
    for r in roots[1:]:
        classes.setdefault(int(r), len(classes))
    return np.array([classes[int(r)] for r in roots])[provisional]
    ### END SOLUTION


def blob_labels(mask):
    """Exercise 5.1: the 4-connected blobs of `mask`, labelled 1..K (0 = background)."""
    ### BEGIN SOLUTION
    return resolve_equivalences(*blob_first_pass(mask))
    ### END SOLUTION


def passes_needed():
    """Exercise 5.1: how many passes over the image does blob colouring need (an int)?

    Count every pass over the image of the whole algorithm, the equivalences resolved (argue
    it in ``ANSWER_5_1``).
    """
    ### BEGIN SOLUTION
    return 2   # one scan plus one relabelling pass (over pixels, or over a run-length code)
    ### END SOLUTION


# Exercise 5.1, written part (graded by hand): how are equivalent colours handled, and is more
# than one pass needed?
ANSWER_5_1 = """
### BEGIN SOLUTION
Record each equivalence (both x_U and x_L are 1 with different colours) as a pair and keep
the pairs in a union-find forest (each colour points to a parent; union hangs one root
under the other). After the scan every colour is replaced by the root of its tree,
renumbered 1..K. One scan is not enough on its own: parts of one blob can be met separately
and their equivalence discovered only later (the two arms of a U meet at its bottom), when
the pixels already coloured cannot be revisited cheaply. Two passes suffice: the scan that
assigns colours and records equivalences, and a relabelling pass (which may run over a table
of colours or a run-length representation rather than the whole image).
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    lab = np.asarray(labels, dtype=np.int64)
    f = np.asarray(f, dtype=float)
    per = {int(k): 0 for k in np.unique(lab)}
    common, weak = {}, {}
    h, w = lab.shape
    for k in per:
        region = lab == k
        padded = np.pad(region, 1)
        per[k] = int(np.sum(padded[1:, :] != padded[:-1, :]) + np.sum(padded[:, 1:] != padded[:, :-1]))
    for a, b, fa, fb in ((lab[:, :-1], lab[:, 1:], f[:, :-1], f[:, 1:]),
                         (lab[:-1], lab[1:], f[:-1], f[1:])):
        for x, y, s in zip(a.ravel(), b.ravel(), np.abs(fa - fb).ravel()):
            if x != y:
                key = (int(min(x, y)), int(max(x, y)))
                common[key] = common.get(key, 0) + 1
                weak[key] = weak.get(key, 0) + int(s < T1)
    return {"perimeters": per, "common": common, "weak": weak}
    ### END SOLUTION


def merged_perimeter(P_i, P_j, I):
    """Exercise 5.2: the perimeter of R_i U R_j from P_i, P_j and their common boundary I."""
    ### BEGIN SOLUTION
    return P_i + P_j - 2 * I
    ### END SOLUTION


def phagocyte_bound(I, P_max, T2):
    """Exercise 5.2 (b): the upper bound on P(R_i U R_j) when Eq. 5.11 allows the merge.

    With P_min = min(P_i, P_j) and P_max = max(P_i, P_j), and the merge condition
    W / P_min >= T2 (Eq. 5.11), show that the merged perimeter is at most a bound that depends
    only on I, P_max and T2, and return that bound.
    """
    ### BEGIN SOLUTION
    # W <= I and W >= T2 P_min give P_min <= I / T2; P_U = P_i + P_j - 2I <= P_max + I/T2 - 2I.
    return P_max + I * (1.0 / T2 - 2.0)
    ### END SOLUTION


def critical_T2():
    """Exercise 5.2: above which value of T2 can a phagocyte merge never make the merged
    perimeter larger than the larger region's (return the number)?"""
    ### BEGIN SOLUTION
    return 0.5    # 1/T2 - 2 < 0  <=>  T2 > 1/2
    ### END SOLUTION


# Exercise 5.2, written part (graded by hand): prove (a) and (b), and say what (b) implies about T2
ANSWER_5_2 = """
### BEGIN SOLUTION
(a) Weak cracks are cracks of the common boundary, so W <= I; the merge condition of
Eq. 5.11 is W / P_min >= T2, i.e. W >= T2 P_min. Dividing by T2 > 0: I / T2 >= W / T2 >= P_min.
(b) The I common cracks are counted once in P_i and once in P_j and are no longer boundary
after the merge, so P_union = P_i + P_j - 2I = P_max + P_min - 2I <= P_max + I / T2 - 2I
= P_max + I (1/T2 - 2), using P_min <= I / T2 from (a).
What (b) implies: for T2 > 1/2 the coefficient 1/T2 - 2 is negative, so the merged region's
perimeter is smaller than the larger region's: the larger region swallows the smaller one
and boundaries never grow (the phagocyte heuristic smooths boundaries). For T2 <= 1/2 a merge
may lengthen the boundary.
### END SOLUTION
"""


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
    ### BEGIN SOLUTION
    h = np.asarray(hist, dtype=float)
    if smooth_sigma > 0:
        radius = int(np.ceil(4 * smooth_sigma))
        x = np.arange(-radius, radius + 1)
        kernel = np.exp(-0.5 * (x / smooth_sigma) ** 2)
        kernel /= kernel.sum()
        s = np.convolve(np.pad(h, radius, mode="edge"), kernel, mode="valid")
    else:
        s = h.copy()
    if np.ptp(s) == 0:
        return np.array([], dtype=int), np.array([], dtype=int)
    floor = s.min()
    n = len(s)
    peaks = []
    i = 0
    while i < n:
        j = i
        while j + 1 < n and s[j + 1] == s[i]:
            j += 1                                      # a plateau i..j
        left = s[i - 1] if i > 0 else floor
        right = s[j + 1] if j + 1 < n else floor
        if s[i] > left and s[i] > right:
            top = s[i]
            k, low_left = i, top                         # walk left to higher ground
            while k > 0 and s[k - 1] <= top:
                k -= 1
                low_left = min(low_left, s[k])
            low_left = min(low_left, floor) if k == 0 else low_left
            k, low_right = j, top
            while k < n - 1 and s[k + 1] <= top:
                k += 1
                low_right = min(low_right, s[k])
            low_right = min(low_right, floor) if k == n - 1 else low_right
            if top - max(low_left, low_right) >= min_prominence * s.max():
                peaks.append((i + j) // 2)
        i = j + 1
    valleys = [p + int(np.argmin(s[p:q + 1])) for p, q in zip(peaks[:-1], peaks[1:])]
    return np.array(peaks, dtype=int), np.array(valleys, dtype=int)
    ### END SOLUTION


# --- Exercise 5.4 ---------------------------------------------------------------------------------

def neighbour_lists(labels):
    """Exercise 5.4: every region's list of 4-adjacent regions: {label: sorted list}."""
    ### BEGIN SOLUTION
    lab = np.asarray(labels, dtype=np.int64)
    out = {int(k): set() for k in np.unique(lab)}
    for a, b in ((lab[:, :-1], lab[:, 1:]), (lab[:-1], lab[1:])):
        diff = a != b
        for x, y in zip(a[diff].tolist(), b[diff].tolist()):
            out[x].add(y)
            out[y].add(x)
    return {k: sorted(v) for k, v in out.items()}
    ### END SOLUTION


def merge_regions(lists, i, j):
    """Exercise 5.4: merge region j into region i in a neighbour-list structure.

    `lists` is {label: list of neighbours} (symmetric). Return ``(new_lists, touched)``: the
    lists after the merge (j gone; i adjacent to the union of both neighbourhoods, never to
    itself) and the number of lists you modified or read besides i's and j's (a good design
    only visits the neighbours of i and j).
    """
    ### BEGIN SOLUTION
    new = {k: list(v) for k, v in lists.items()}
    ni, nj = set(new[i]), set(new.pop(j))
    touched = 0
    for k in nj:                       # j's neighbours now point to i instead
        if k == i:
            continue
        row = [x for x in new[k] if x != j]
        if i not in row:
            row.append(i)
        new[k] = sorted(row)
        touched += 1
    new[i] = sorted((ni | nj) - {i, j})
    return new, touched
    ### END SOLUTION


# --- Exercise 5.5 ---------------------------------------------------------------------------------

def junction_degrees(labels):
    """Exercise 5.5: count the interior lattice vertices where 3 and where 4 boundary cracks
    meet: {3: n3, 4: n4} (a key may be left out when its count is 0)."""
    ### BEGIN SOLUTION
    lab = np.asarray(labels)
    a, b = lab[:-1, :-1], lab[:-1, 1:]                 # the 2 x 2 block around each vertex
    c, d = lab[1:, :-1], lab[1:, 1:]
    cracks = (a != b).astype(int) + (c != d) + (a != c) + (b != d)
    return {k: int(np.sum(cracks == k)) for k in (3, 4) if np.any(cracks == k)}
    ### END SOLUTION


def generic_junction_degree():
    """Exercise 5.5: the number of regions that meet at a junction in general position (int)."""
    ### BEGIN SOLUTION
    # A junction of four or more boundaries needs several independent conditions to coincide;
    # any small perturbation splits it into junctions of three, which are stable.
    return 3
    ### END SOLUTION


# Exercise 5.5, written part (graded by hand): which kind of junction dominates, and why?
ANSWER_5_5 = """
### BEGIN SOLUTION
A junction of four or more regions needs several independent conditions to hold at once
(three or more boundaries passing through one point); it is not generic, and any small
perturbation (noise, a slight change of viewpoint) splits it into two junctions of three.
Physically, the generic cases are the corners where three surfaces meet and the T-junctions
of occlusion. On a square grid four-crack vertices can still occur (a checkerboard corner),
but on Voronoi partitions almost all junctions are of three.
### END SOLUTION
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
    ### BEGIN SOLUTION
    lab = np.asarray(labels3d, dtype=np.int64)
    volumes = len(np.unique(lab))
    pairs = set()
    for axis in range(3):
        a = np.moveaxis(lab, axis, 0)
        diff = a[1:] != a[:-1]
        pairs |= {(min(x, y), max(x, y)) for x, y in zip(a[1:][diff].tolist(), a[:-1][diff].tolist())}
    # junction edges: lattice edges parallel to each axis with >= 3 labels among their 4 voxels
    edges = {}
    P, R, C = lab.shape
    for axis in range(3):
        a = np.moveaxis(lab, axis, 0)                       # the edge runs along axis 0 here
        quad = np.stack([a[:, :-1, :-1], a[:, :-1, 1:], a[:, 1:, :-1], a[:, 1:, 1:]], -1)
        for idx in zip(*np.nonzero(np.ones(quad.shape[:3], bool))):
            s = frozenset(quad[idx].tolist())
            if len(s) >= 3:
                t, u, w = idx
                start = [0, 0, 0]
                start[axis] = t
                others = [ax for ax in range(3) if ax != axis]
                start[others[0]], start[others[1]] = u + 1, w + 1
                end = list(start)
                end[axis] += 1
                edges[(tuple(start), tuple(end))] = s
    at = {}
    for e, s in edges.items():
        for vtx in e:
            at.setdefault(vtx, []).append(e)
    points = {vtx for vtx, es in at.items() if len({edges[e] for e in es}) >= 2 or len(es) > 2}
    seen, curves = set(), 0
    for e in edges:
        if e in seen:
            continue
        curves += 1
        stack = [e]
        while stack:
            cur = stack.pop()
            if cur in seen:
                continue
            seen.add(cur)
            for vtx in cur:
                if vtx in points:
                    continue
                stack.extend(x for x in at[vtx] if x not in seen and edges[x] == edges[cur])
    return {"volumes": volumes, "faces": len(pairs), "curves": curves, "points": len(points)}
    ### END SOLUTION


def needs_new_structure():
    """Exercise 5.6: does the 3-D generalisation need a structure beyond the adjacency graph and
    its dual (True or False)?"""
    ### BEGIN SOLUTION
    # Yes: in 3-D there are four kinds of cell (volumes, faces, junction curves, junction
    # points); one graph and its dual hold only two, so a cell complex (or a further graph of
    # curve/point incidence) is needed.
    return True
    ### END SOLUTION


# Exercise 5.6, written part (graded by hand): generalise regions, boundaries and junctions to
# 3-D; is another structure needed?
ANSWER_5_6 = """
### BEGIN SOLUTION
Regions become volumes (3-cells); boundaries become faces (2-cells), each separating two
volumes; junctions become junction curves (1-cells, where three or more volumes meet) and
junction points (0-cells, where curves meet; generically four volumes). In 2-D the region
adjacency graph and its dual hold the three kinds of element (regions as nodes, boundaries as
arcs, junctions as the dual's nodes); in 3-D there are four kinds, and a face is no longer
one arc of a graph but a surface bounded by curves. So yes, another structure is needed: a
cell complex (volumes, faces, curves, points and their incidences), or the volume adjacency
graph together with face-curve and curve-point incidence graphs. Example: the eight octants
give 8 volumes, 12 faces, 6 curves (the half-axes) and 1 point.
### END SOLUTION
"""


# --- Exercise 5.7 ---------------------------------------------------------------------------------

def volume_adjacency(labels3d):
    """Exercise 5.7: the face-adjacency graph of a 3-D partition as {(i, j): voxel faces}, i < j.
    """
    ### BEGIN SOLUTION
    lab = np.asarray(labels3d, dtype=np.int64)
    out = {}
    for axis in range(3):
        a = np.moveaxis(lab, axis, 0)
        diff = a[1:] != a[:-1]
        for x, y in zip(a[1:][diff].tolist(), a[:-1][diff].tolist()):
            key = (min(x, y), max(x, y))
            out[key] = out.get(key, 0) + 1
    return dict(sorted(out.items()))
    ### END SOLUTION


def merge_volumes(adjacency, i, j):
    """Exercise 5.7: merge volume j into volume i in the face-adjacency records.

    Delete the faces between i and j, move j's faces to i (adding the counts of faces i and j
    both share with a third volume), and return the new {(a, b): faces} dict (a < b).
    """
    ### BEGIN SOLUTION
    out = {}
    for (a, b), n in adjacency.items():
        if {a, b} == {i, j}:
            continue                                   # the common faces disappear
        a, b = (i if a == j else a), (i if b == j else b)
        key = (min(a, b), max(a, b))
        out[key] = out.get(key, 0) + n
    return dict(sorted(out.items()))
    ### END SOLUTION

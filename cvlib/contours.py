"""Contour following: binary boundary tracers, a grey-level follower and 3-D surface following.

Binary images are traced by the square-tracing "turtle" (§4.6, Fig. 4.19) and by Rosenfeld's
8-neighbour (Moore) follower; grey-level contours are followed along the contour direction
perpendicular to the gradient (§4.6.1, Fig. 4.20, after Martelli); in 3-D, surface voxels with
strong, similar gradients are linked (§4.6.2). Points are (row, col) (or (plane, row, col)).
Turning words ("left", "clockwise") are visual: as seen on a normal image display, row down.

Ballard & Brown §4.6, Figs. 4.19-4.20.
"""
from __future__ import annotations

from collections import deque

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v
from .geometry import angdiff

__all__ = ["HEADINGS", "MOORE_CW", "turtle_trace", "moore_trace", "chain_code",
           "nearest_neighbour_step", "follow_gray", "follow_surface_3d"]

#: The turtle's headings E, N, W, S as (d_row, d_col); index + 1 is a (visual) left turn.
HEADINGS = np.array([(0, 1), (-1, 0), (0, -1), (1, 0)])

#: The 8 neighbours in visually clockwise order from east: E, SE, S, SW, W, NW, N, NE.
MOORE_CW = np.array([(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)])


def _mask(mask):
    m = v.as_array(mask, "mask", ndim=2, dtype_kind="bui") != 0
    if not m.any():
        raise ValueError("`mask` has no region pixels")
    return m


def turtle_trace(mask, *, stop="state", return_steps=False, max_steps=None):
    """The square-tracing turtle: region pixel -> turn left and step; background -> turn right.

    Ballard & Brown §4.6, Fig. 4.19 (after Papert's turtle).

    Parameters
    ----------
    mask : (M, N) array_like of bool
        A binary image; the turtle expects a four-connected region.
    stop : {'state', 'start'}
        'state' (default): stop when the state (pixel, heading) repeats (Jacob's criterion);
        'start': the book's rule, stop on the first return to the starting pixel, which can stop
        before the boundary is complete.
    return_steps : bool
        Also return every step (region and background pixels, with headings).
    max_steps : int, optional
        Safety limit (default ``16 M N``).

    Returns
    -------
    visited : (K, 2) ndarray of int
        The region pixels the turtle stood on, in order (a pixel may appear more than once).
    steps : (S, 3) ndarray of int, only with `return_steps`
        Every position ``(row, col, heading index)`` the turtle stood on, heading = the one it
        arrived with (0 E, 1 N, 2 W, 3 S).

    Notes
    -----
    Steps: (1) pad with one pixel of background; (2) start at the first region pixel in raster
    order, heading east; (3) on a region pixel record it, turn left (E -> N, visually
    counter-clockwise) and step; on a background pixel turn right and step; (4) stop as chosen.
    The turtle moves in 4-steps, so it never enters a background pocket joined to the outside
    only diagonally: region pixels next to such a pocket are not visited.
    **Book issue:** "terminate upon return to the starting pixel" is not enough: the turtle
    can re-enter the start pixel from another direction before it has gone round (the state
    rule fixes this). The rule also needs a four-connected region: parts joined only
    diagonally can be missed. Pitfall: rotating a heading vector by +90 degrees with the
    usual matrix in (x = col, y = row) gives a visual *right* turn, because y points down.

    Examples
    --------
    >>> sq = np.zeros((5, 5), dtype=bool); sq[1:4, 1:4] = True
    >>> sorted(set(map(tuple, turtle_trace(sq).tolist()))) == sorted(
    ...     (r, c) for r in range(1, 4) for c in range(1, 4) if (r, c) != (2, 2))
    True
    """
    m = np.pad(_mask(mask), 1)                                  # Step 1
    v.choice(stop, "stop", ("state", "start"))
    v.boolean(return_steps, "return_steps")
    max_steps = 16 * m.size if max_steps is None else v.integer(max_steps, "max_steps", min=1)
    start = tuple(np.argwhere(m)[0])                            # Step 2
    pos, heading = start, 0
    seen = set()
    visited, steps = [], []
    for _ in range(max_steps):
        state = (pos, heading)
        if stop == "state" and state in seen:                   # Step 4
            break
        if stop == "start" and pos == start and steps:
            break
        seen.add(state)
        steps.append((pos[0] - 1, pos[1] - 1, heading))
        if m[pos]:                                              # Step 3
            visited.append((pos[0] - 1, pos[1] - 1))
            heading = (heading + 1) % 4                         # left
        else:
            heading = (heading - 1) % 4                         # right
        d = HEADINGS[heading]
        pos = (pos[0] + d[0], pos[1] + d[1])
    visited = np.array(visited, dtype=int).reshape(-1, 2)
    return (visited, np.array(steps, dtype=int)) if return_steps else visited


def moore_trace(mask, *, start=None, order="cw"):
    """Rosenfeld's 8-neighbour boundary follower (Moore tracing) of an 8-connected region.

    Ballard & Brown §4.6 (after [Rosenfeld 1968]); the third panel of Fig. 4.19.

    Parameters
    ----------
    mask : (M, N) array_like of bool
    start : (2,) array_like, optional
        A region pixel whose west neighbour is background; default the first region pixel in
        raster order.
    order : {'cw', 'ccw'}
        The order in which the 8 neighbours are examined: visually clockwise (E, SE, S, ...)
        or counter-clockwise (the book's wording). Both trace the same pixels, in opposite
        senses.

    Returns
    -------
    trace : (K, 2) ndarray of int
        The boundary pixels in order, closed (the last is 8-adjacent to the first), not
        repeating the first; pixels of one-pixel-wide parts appear more than once.

    Notes
    -----
    Steps: (1) start at b0 with c0 its west (background) neighbour; (2) examine the 8
    neighbours of the current pixel b, starting just after c in the chosen rotational order;
    the first region pixel found is the next b, and the background neighbour examined just
    before it is the new c; (3) stop when the state (b, c) equals any state seen before (the
    start state need not recur, e.g. when b0 is a pendant pixel joined diagonally).
    The image is padded with background first. Holes have their own inner boundaries,
    which are not traced from the outer start.

    Examples
    --------
    >>> sq = np.zeros((4, 5), dtype=bool); sq[1:3, 1:4] = True
    >>> moore_trace(sq).tolist()
    [[1, 1], [1, 2], [1, 3], [2, 3], [2, 2], [2, 1]]
    """
    m = np.pad(_mask(mask), 1)
    v.choice(order, "order", ("cw", "ccw"))
    nbrs = MOORE_CW if order == "cw" else MOORE_CW[[0, 7, 6, 5, 4, 3, 2, 1]]
    if start is None:
        b = tuple(np.argwhere(m)[0])
    else:
        r, c = v.pair(start, "start", kind=lambda x, n: v.integer(x, n, min=0))
        b = (r + 1, c + 1)
        if not (b[0] < m.shape[0] - 1 and b[1] < m.shape[1] - 1 and m[b] and not m[b[0], b[1] - 1]):
            raise ValueError(f"`start` must be a region pixel with a background west neighbour, "
                             f"got {start!r}")
    c = (b[0], b[1] - 1)                                        # Step 1
    trace, seen = [], set()
    while (b, c) not in seen:                                   # Step 3
        seen.add((b, c))
        trace.append(b)
        # Step 2: scan the neighbours of b from just after c.
        k0 = next(k for k, d in enumerate(nbrs) if (b[0] + d[0], b[1] + d[1]) == c)
        prev = c
        for j in range(1, 9):
            d = nbrs[(k0 + j) % 8]
            q = (b[0] + d[0], b[1] + d[1])
            if m[q]:
                b, c = q, prev
                break
            prev = q
        else:                                                   # an isolated pixel
            break
    if len(trace) > 1 and trace[-1] == trace[0]:   # back at b0 with another c: the loop closed
        trace.pop()
    return np.array(trace, dtype=int) - 1


def chain_code(trace, closed=True):
    """Freeman chain code of an 8-connected pixel sequence: 0 = E, 1 = NE, ..., 7 = SE.

    Directions are visual (N is up the screen, -row), counted counter-clockwise.
    Ballard & Brown §4.6 (the boundary as a sequence of moves).

    Examples
    --------
    >>> chain_code([[1, 1], [1, 2], [2, 2], [2, 1]]).tolist()
    [0, 6, 4, 2]
    """
    t = v.as_points(trace, "trace", min_count=1).astype(int)
    v.boolean(closed, "closed")
    if closed:
        t = np.vstack([t, t[:1]])
    d = np.diff(t, axis=0)
    if np.any(np.abs(d).max(axis=1, initial=0) != 1):
        raise ValueError("`trace` must be a sequence of 8-adjacent pixels")
    codes = {(0, 1): 0, (-1, 1): 1, (-1, 0): 2, (-1, -1): 3, (0, -1): 4, (1, -1): 5, (1, 0): 6,
             (1, 1): 7}
    return np.array([codes[tuple(x)] for x in d], dtype=int)


def nearest_neighbour_step(angle):
    """The 8-neighbour offset (d_row, d_col) nearest to a direction (radians, clockwise on screen).

    Ballard & Brown §4.6.1, Fig. 4.20.

    Examples
    --------
    >>> nearest_neighbour_step(np.pi / 2).tolist(), nearest_neighbour_step(-np.pi / 4).tolist()
    ([1, 0], [-1, 1])
    """
    a = v.number(angle, "angle")
    k = int(np.round(a / (np.pi / 4))) % 8
    return MOORE_CW[k]


def follow_gray(f, start, *, s_thresh, level, polarity="bright", max_steps=10000, grad=None,
                return_tries=False):
    """Follow a grey-level contour from a start point, stepping along the contour direction.

    Ballard & Brown §4.6.1, Fig. 4.20 (adapted from [Martelli 1976]).

    Parameters
    ----------
    f : (M, N) array_like
        The image.
    start : (2,) array_like of int
        A point on the boundary (row, col).
    s_thresh : float
        A step is accepted if the gradient magnitude there exceeds this.
    level : float
        Inside/outside test: the 3 x 3 mean grey level is compared with `level`.
    polarity : {'bright', 'dark'}
        Whether the object is brighter or darker than its surround.
    max_steps : int
    grad : (s, phi), optional
        Precomputed gradient (default: ``cvlib.edges.gradient(f)``).
    return_tries : bool
        Also return, for each step, which attempt succeeded (0: along psi, 1: psi +- pi/4).

    Returns
    -------
    path : (K, 2) ndarray of int
        The followed contour, starting at `start`.

    Notes
    -----
    Steps: (1) at x_i, the contour direction is psi = phi + pi/2 (brighter side on the left;
    after the first step, the perpendicular within 90 degrees of the previous step); the
    candidate x_j is the 8-neighbour nearest psi; (2) if s(x_j) > s_thresh, x_j joins the
    contour; (3) otherwise the 3 x 3 mean at x_j says whether it is inside or outside: if
    inside, the boundary lies further out, so retry with psi turned pi/4 toward the outside
    (against the gradient of a bright object); if outside, turn toward the inside; (4) if the
    retry fails too, stop; (5) stop on return to within one pixel of the start after at least
    8 steps, on a repeated (pixel, step) state, or after `max_steps`. **Interpretation:** the
    book says only "plus or minus pi/4, according to the outcome of the previous test"; the
    rule in (3) is the consistent reading.

    Examples
    --------
    >>> rr, cc = np.mgrid[:60, :60]
    >>> f = 1.0 / (1 + np.exp(np.hypot(rr - 30, cc - 30) - 20))      # soft disk, R = 20
    >>> path = follow_gray(f, (30, 50), s_thresh=0.2, level=0.5)
    >>> bool(np.abs(np.hypot(path[:, 0] - 30, path[:, 1] - 30) - 20).max() <= 1.5)
    True
    """
    from .edges.operators import gradient
    f = v.as_image(f, "f", min_shape=(3, 3))
    r0, c0 = v.pair(start, "start", kind=lambda x, n: v.integer(x, n, min=0))
    if r0 >= f.shape[0] or c0 >= f.shape[1]:
        raise ValueError(f"`start` must lie inside the image of shape {f.shape}, got {start!r}")
    s_thresh = v.number(s_thresh, "s_thresh")
    level = v.number(level, "level")
    v.choice(polarity, "polarity", ("bright", "dark"))
    max_steps = v.integer(max_steps, "max_steps", min=1)
    if grad is None:
        s, phi = gradient(f)
    else:
        s = v.as_float_array(grad[0], "grad[0]", ndim=2)
        phi = v.as_float_array(grad[1], "grad[1]", ndim=2)
    mean3 = ndi.uniform_filter(f, 3, mode="nearest")
    inside_sign = 1.0 if polarity == "bright" else -1.0
    M, N = f.shape
    path, tries = [(r0, c0)], []
    seen = set()
    prev_dir = None
    x = (r0, c0)
    for _ in range(max_steps):
        # Step 1: the contour direction, continuing the previous step.
        psi = phi[x] + np.pi / 2
        if prev_dir is not None and abs(angdiff(psi, prev_dir)) > np.pi / 2:
            psi += np.pi
        accepted = None
        for attempt in range(2):
            if attempt == 1:
                # Step 3: the rejected x_j inside -> turn toward the outside (against the
                # gradient of a bright object), outside -> toward the inside.
                target = phi[x] + (np.pi if inside == (polarity == "bright") else 0.0)
                psi = psi + np.sign(angdiff(target, psi)) * np.pi / 4
            d = nearest_neighbour_step(float(psi))
            cand = (x[0] + d[0], x[1] + d[1])
            if not (0 <= cand[0] < M and 0 <= cand[1] < N):
                break
            if s[cand] > s_thresh:                              # Step 2
                accepted = cand
                break
            inside = inside_sign * (mean3[cand] - level) > 0    # for Step 3
        if accepted is None:                                    # Step 4
            break
        state = (accepted, tuple(d))
        if state in seen:
            break
        seen.add(state)
        prev_dir = float(np.arctan2(d[0], d[1]))
        x = accepted
        path.append(x)
        tries.append(attempt)
        # Step 5: closed?
        if len(path) > 8 and max(abs(x[0] - r0), abs(x[1] - c0)) <= 1:
            break
    path = np.array(path, dtype=int)
    return (path, np.array(tries, dtype=int)) if return_tries else path


def follow_surface_3d(vol, seed, *, s_thresh, angle_tol=np.pi / 4):
    """Link 26-neighbour surface voxels with strong, similar 3-D gradients, from a seed.

    Ballard & Brown §4.6.2 (contour following generalised to 3-D data).

    Parameters
    ----------
    vol : (P, M, N) array_like
        The volume.
    seed : (3,) array_like of int
        A voxel on the surface.
    s_thresh : float
        Voxels must have a 3-D Sobel gradient magnitude above this ...
    angle_tol : float
        ... and a gradient direction within this angle of the voxel they are reached from.

    Returns
    -------
    voxels : (K, 3) ndarray of int
        The linked surface voxels, in breadth-first order from the seed.

    Notes
    -----
    The 3-D gradient is ``scipy.ndimage.sobel`` along each axis. Breadth-first linking:
    pop a voxel, and add every unvisited 26-neighbour that passes both tests. As the book
    warns, this works only with little noise: a gap stops it, and a spurious strong boundary
    next to the surface is followed as readily as the true one.

    Examples
    --------
    >>> zz, yy, xx = np.mgrid[:24, :24, :24]
    >>> ball = ndi.gaussian_filter((np.sqrt((zz-12.)**2 + (yy-12.)**2 + (xx-12.)**2) <= 7) * 1.0, 1)
    >>> pts = follow_surface_3d(ball, (12, 12, 19), s_thresh=7.0)
    >>> r = np.sqrt(((pts - 12) ** 2).sum(axis=1)); bool(np.abs(r - 7).max() <= 1.5)
    True
    """
    vol = v.as_float_array(vol, "vol", ndim=3, min_shape=(3, 3, 3))
    seed = tuple(int(x) for x in v.as_array(seed, "seed", shape=(3,), dtype_kind="iu"))
    if any(not 0 <= c < n for c, n in zip(seed, vol.shape)):
        raise ValueError(f"`seed` must lie inside the volume of shape {vol.shape}, got {seed}")
    s_thresh = v.number(s_thresh, "s_thresh")
    angle_tol = v.in_range(angle_tol, "angle_tol", 0, np.pi)
    g = np.stack([ndi.sobel(vol, axis=k) for k in range(3)], axis=-1)
    s = np.linalg.norm(g, axis=-1)
    unit = g / np.maximum(s[..., None], 1e-12)
    if s[seed] <= s_thresh:
        raise ValueError(f"the gradient at `seed` ({s[seed]:.3g}) is not above `s_thresh`")
    offsets = np.array([(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)
                        if (a, b, c) != (0, 0, 0)])
    cos_tol = np.cos(angle_tol)
    visited = np.zeros(vol.shape, dtype=bool)
    visited[seed] = True
    queue, out = deque([seed]), [seed]
    while queue:
        p = queue.popleft()
        for d in offsets:
            q = (p[0] + d[0], p[1] + d[1], p[2] + d[2])
            if not all(0 <= q[k] < vol.shape[k] for k in range(3)) or visited[q]:
                continue
            if s[q] > s_thresh and unit[p] @ unit[q] >= cos_tol:
                visited[q] = True
                queue.append(q)
                out.append(q)
    return np.array(out, dtype=int)

"""Edge templates and the Frei-Chen basis: Ballard & Brown §3.3.1 (Kirsch, Fig. 3.13) and
§3.3.2 (Frei-Chen, Eqs. 3.28-3.30, Figs. 3.14-3.15).

All masks are correlation masks in (row, col) layout, y down, applied with reflected borders.
Directions follow :mod:`cvlib.edges`: an angle phi points toward the bright side and is measured
from +col toward +row (clockwise on screen).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v

__all__ = ["KIRSCH_RING", "kirsch_masks", "kirsch", "compass_templates", "template_edges",
           "frei_chen_basis", "frei_chen", "frei_chen_edges"]

#: The 8 neighbours A0..A7 of the Kirsch operator, clockwise from the top-left, as (drow, dcol).
KIRSCH_RING = ((-1, -1), (-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1))


def kirsch_masks():
    """The eight 3 x 3 Kirsch masks; mask k weighs A_k, A_k+1, A_k+2 by 5 and the rest by -3.

    Ballard & Brown §3.3.1, Eq. 3.27 (corrected), Fig. 3.13.

    Returns
    -------
    (8, 3, 3) ndarray
        Mask k responds most to a bright side toward ring position A_k+1: k = 0 north,
        1 north-east, 2 east, ... 7 north-west (on screen). Each is the previous one with its
        border ring rotated one step clockwise.

    Examples
    --------
    >>> kirsch_masks()[2].astype(int).tolist()
    [[-3, -3, 5], [-3, 0, 5], [-3, -3, 5]]
    """
    masks = np.full((8, 3, 3), -3.0)
    masks[:, 1, 1] = 0.0
    for k in range(8):
        for j in (k, k + 1, k + 2):
            dr, dc = KIRSCH_RING[j % 8]
            masks[k, 1 + dr, 1 + dc] = 5.0
    return masks


def kirsch(f, absolute: bool = False):
    """The Kirsch operator K(x) = max(1, max_k (5 S_k - 3 T_k)) and its 3-bit direction.

    Ballard & Brown §3.3.1, Eq. 3.27 (corrected), Fig. 3.13.

    Parameters
    ----------
    f : (H, W) array_like
    absolute : bool
        False (default): the largest of the eight *signed* mask responses, so the direction
        code k is unambiguous. True: Kirsch's and Pratt's ``|5 S_k - 3 T_k|``; then the mask
        opposite to the bright side can win and k is ambiguous by pi (4 steps).

    Returns
    -------
    mag : (H, W) ndarray
        ``max(1, ...)``.
    k : (H, W) int ndarray
        The maximising mask (see :func:`kirsch_masks`); ties go to the lowest k.

    Notes
    -----
    With the neighbours A0..A7 clockwise from the top-left, S_k = A_k + A_k+1 + A_k+2 and T_k
    the sum of the other five (indices mod 8). Eq. 3.27 as printed, max[1, max_k sum_{k-1}^{k+1}
    f(x_k)], lost the weights 5 and -3, the T_k term and the absolute value: it just sums three
    neighbours. The corrected formula is computed from the eight neighbour images A_j (the
    image shifted, borders reflected as ``scipy.ndimage``'s 'reflect'): with the ring sum
    R = A_0 + ... + A_7, T_k = R - S_k and ``5 S_k - 3 T_k = 8 S_k - 3 R``. R does not depend
    on k, so the best mask is the one with the largest S_k, and
    ``max_k (5 S_k - 3 T_k) = 8 max_k S_k - 3 R`` (with `absolute`, the largest of that and
    ``3 R - 8 min_k S_k``): a running maximum over the eight S_k, no stack of responses. This
    is the correlation with ``kirsch_masks()[k]`` (equal for integer images, to rounding
    otherwise) at a fraction of the cost of eight 3 x 3 correlations.

    Examples
    --------
    >>> step = np.outer(np.ones(3), [0.0, 0.0, 1.0])     # bright column on the right
    >>> mag, k = kirsch(step)
    >>> float(mag[1, 1]), int(k[1, 1])
    (15.0, 2)
    """
    f = v.as_image(f, "f")
    v.boolean(absolute, "absolute")
    H, W = f.shape
    p = np.pad(f, 1, mode="symmetric")                 # = ndimage's 'reflect'
    A = [p[1 + dr:1 + dr + H, 1 + dc:1 + dc + W] for dr, dc in KIRSCH_RING]   # A_j(x)
    ring = sum(A)                                      # R, the same for every mask
    s_max, k_max = A[0] + A[1] + A[2], np.zeros((H, W), dtype=np.intp)     # S_0
    s_min, k_min = s_max.copy(), k_max.copy()
    for k in range(1, 8):
        S = A[k] + A[(k + 1) % 8] + A[(k + 2) % 8]     # S_k
        np.copyto(k_max, k, where=S > s_max)           # strictly: ties keep the lowest k
        np.maximum(s_max, S, out=s_max)
        if absolute:
            np.copyto(k_min, k, where=S < s_min)
            np.minimum(s_min, S, out=s_min)
    best = 8 * s_max - 3 * ring                        # max_k 5 S_k - 3 T_k
    if not absolute:
        return np.maximum(1.0, best), k_max
    worst = 3 * ring - 8 * s_min                       # max_k -(5 S_k - 3 T_k)
    use_min = (worst > best) | ((worst == best) & (k_min < k_max))
    return np.maximum(1.0, np.where(use_min, worst, best)), np.where(use_min, k_min, k_max)


def compass_templates(span: int = 1):
    """Four antisymmetric +-1 edge templates of size (2s+1)^2 at 0, 45, 90 and 135 degrees.

    Ballard & Brown §3.3.1, Fig. 3.13 ("Kirsch-motivated templates with different spans";
    the figure is lost, this is a reconstruction).

    Parameters
    ----------
    span : int
        s >= 1.

    Returns
    -------
    (4, 2s+1, 2s+1) ndarray
        Template d has value sign(n_d . (dcol, drow)) with n_d = (cos phi_d, sin phi_d),
        phi_d = d * 45 degrees in the library's convention (clockwise on screen, toward +row):
        +1 on the bright side, -1 on the dark side, 0 on the dividing line.

    Examples
    --------
    >>> compass_templates()[1].astype(int).tolist()   # bright side down-right
    [[-1, -1, 0], [-1, 0, 1], [0, 1, 1]]
    """
    s = v.integer(span, "span", min=1)
    dr, dc = np.mgrid[-s:s + 1, -s:s + 1]
    out = []
    for d in range(4):
        phi = np.deg2rad(45.0 * d)
        proj = dc * np.cos(phi) + dr * np.sin(phi)
        out.append(np.sign(np.round(proj, 12)))
    return np.array(out, dtype=float)


def template_edges(f, templates):
    """Match K antisymmetric templates; report the best |response| and one of 2K directions.

    Ballard & Brown §3.3.1, Fig. 3.13 ("four separate templates are matched with the image and
    the operator reports the magnitude and direction associated with the maximum match").

    Parameters
    ----------
    f : (H, W) array_like
    templates : (K, m, m) array_like
        E.g. :func:`compass_templates`, whose template d stands for the direction d * 45 deg.

    Returns
    -------
    mag : (H, W) ndarray
        ``max_k |R_k|``.
    direction : (H, W) int ndarray
        k when the best response is positive, k + K when negative (the opposite direction,
        since the templates are antisymmetric): for the compass set, direction * 45 degrees is
        the edge's gradient direction.

    Examples
    --------
    >>> step = np.outer([0.0, 0.0, 1.0, 1.0, 1.0], np.ones(5))   # bright below
    >>> mag, d = template_edges(step, compass_templates())
    >>> float(mag[2, 2]), int(d[2, 2])
    (3.0, 2)
    """
    f = v.as_image(f, "f")
    t = v.as_float_array(templates, "templates", ndim=3)
    responses = np.stack([ndi.correlate(f, m, mode="reflect") for m in t])
    k = np.argmax(np.abs(responses), axis=0)
    best = np.take_along_axis(responses, k[None], 0)[0]
    return np.abs(best), np.where(best >= 0, k, k + len(t))


def frei_chen_basis():
    """The nine orthonormal 3 x 3 Frei-Chen masks h0..h8 (Fig. 3.14).

    Ballard & Brown §3.3.2, Fig. 3.14.

    Returns
    -------
    (9, 3, 3) ndarray
        h0 average; h1, h2 isotropic gradients (h1 positive when the top row is brighter,
        h2 when the left column is brighter): the book's edge subspace; h3, h4 ripples (Frei
        and Chen's original edge subspace is h1..h4); h5, h6 lines; h7, h8 Laplacian-like.
        Flattened, they form an orthonormal basis of R^9.

    Notes
    -----
    The figure's numbering is lost in the scan; this ordering matches the index sets of
    Eq. 3.30 (E over k = 1, 2; S over k = 0..8).

    Examples
    --------
    >>> b = frei_chen_basis().reshape(9, 9)
    >>> bool(np.allclose(b @ b.T, np.eye(9)))
    True
    """
    r2 = np.sqrt(2.0)
    g = 1 / (2 * r2)
    return np.array([
        np.full((3, 3), 1 / 3),
        g * np.array([[1, r2, 1], [0, 0, 0], [-1, -r2, -1]]),
        g * np.array([[1, 0, -1], [r2, 0, -r2], [1, 0, -1]]),
        g * np.array([[0, -1, r2], [1, 0, -1], [-r2, 1, 0]]),
        g * np.array([[r2, -1, 0], [-1, 0, 1], [0, 1, -r2]]),
        0.5 * np.array([[0, 1, 0], [-1, 0, -1], [0, 1, 0]]),
        0.5 * np.array([[-1, 0, 1], [0, 0, 0], [1, 0, -1]]),
        np.array([[1, -2, 1], [-2, 4, -2], [1, -2, 1]]) / 6,
        np.array([[-2, 1, -2], [1, 4, 1], [-2, 1, -2]]) / 6,
    ])


def _edge_set(edge_set):
    if isinstance(edge_set, (str, bytes)) or not hasattr(edge_set, "__iter__"):
        raise TypeError(f"`edge_set` must be a sequence of basis indices, got {edge_set!r}")
    idx = tuple(v.integer(k, "edge_set", min=0, max=8) for k in edge_set)
    if not idx or len(set(idx)) != len(idx):
        raise ValueError(f"`edge_set` must list distinct indices 0..8, got {edge_set!r}")
    return idx


def frei_chen(f, edge_set=(1, 2), include_dc: bool = True):
    """The Frei-Chen relative projection cos(theta) = sqrt(E / S) onto the edge subspace.

    Ballard & Brown §3.3.2, Eqs. 3.28-3.30, Figs. 3.14-3.15.

    Parameters
    ----------
    f : (H, W) array_like
    edge_set : sequence of int
        The basis masks spanning the edge subspace: (1, 2) as in the book, or Frei and Chen's
        (1, 2, 3, 4).
    include_dc : bool
        Include the average h0 in S, as Eq. 3.30 does. Then the measure depends on the
        brightness: the same step on a brighter background gives a smaller cos(theta).

    Returns
    -------
    cos_theta : (H, W) ndarray
        In [0, 1]; 0 where the window is all zero.
    projections : (9, H, W) ndarray
        a_k = (f, h_k), the correlation of f with mask k at every pixel.

    Notes
    -----
    Departures from the print: Eq. 3.28 sums k = 1..8, but reconstruction needs all nine
    terms (S in Eq. 3.30 runs over k = 0..8); Eq. 3.29 writes f(x0) inside the sum where it
    means f(x), the pixel under mask element x - x0. By Parseval, S (with h0) equals the sum
    of f^2 over the 3 x 3 window.

    Examples
    --------
    >>> f = np.tile([0.0, 1.0, 1.0], (3, 1))          # a 0|1|1 step
    >>> c, a = frei_chen(f)
    >>> round(float(c[1, 1] ** 2), 4), round(float(frei_chen(f, include_dc=False)[0][1, 1] ** 2), 4)
    (0.2429, 0.7286)
    """
    f = v.as_image(f, "f")
    idx = _edge_set(edge_set)
    v.boolean(include_dc, "include_dc")
    a = np.stack([ndi.correlate(f, h, mode="reflect") for h in frei_chen_basis()])
    e = np.sum(a[list(idx)] ** 2, axis=0)
    s = np.sum(a[0 if include_dc else 1:] ** 2, axis=0)
    cos = np.zeros_like(s)
    ok = s > 1e-12 * max(float(s.max()), 1e-300)
    cos[ok] = np.sqrt(np.clip(e[ok] / s[ok], 0.0, 1.0))
    return cos, a


def frei_chen_edges(f, theta_max: float, edge_set=(1, 2), include_dc: bool = True,
                    min_energy: float = 0.0):
    """Edge elements by the Frei-Chen angle criterion: theta < theta_max (Fig. 3.15).

    Ballard & Brown §3.3.2, Eq. 3.30, Fig. 3.15.

    Parameters
    ----------
    f : (H, W) array_like
    theta_max : float
        Angle threshold T in radians, in (0, pi/2].
    edge_set, include_dc
        As in :func:`frei_chen`.
    min_energy : float
        Also require E > min_energy (the criterion alone accepts faint, noise-level windows
        whose projection happens to lie near the edge subspace).

    Returns
    -------
    (H, W) bool ndarray

    Notes
    -----
    A magnitude threshold accepts a window with a large projection even when most of its
    energy lies outside the edge subspace (B1 in Fig. 3.15), and rejects a small one that lies
    almost inside it (B2); the angle criterion does the opposite.

    Examples
    --------
    >>> f = np.tile([0.0, 0.1, 0.1], (3, 1))
    >>> bool(frei_chen_edges(f, np.deg2rad(40), include_dc=False)[1, 1])
    True
    """
    theta_max = v.in_range(theta_max, "theta_max", 0, np.pi / 2, lo_open=True)
    min_energy = v.positive(min_energy, "min_energy", strict=False)
    cos, a = frei_chen(f, edge_set, include_dc)
    e = np.sum(a[list(_edge_set(edge_set))] ** 2, axis=0)
    return (np.arccos(np.clip(cos, 0, 1)) < theta_max) & (e > min_energy)

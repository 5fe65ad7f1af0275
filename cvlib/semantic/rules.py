"""The probability rules of semantic region growing (Eqs. 5.13-5.16) and the evaluation."""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["p_false", "confidence", "update_neighbor", "shape_merge_score",
           "evaluate_labeling"]

_EPS = 1e-12


def _probs(p, name):
    p = v.as_float_array(p, name, ndim=1)
    if np.any(p < 0) or not np.isclose(p.sum(), 1, atol=1e-6):
        raise ValueError(f"`{name}` must be a probability vector (non-negative, sum 1), "
                         f"got sum {p.sum():.6g}")
    return p


def _boundary(Q, k, name="Q"):
    Q = v.as_float_array(Q, name, ndim=2)
    if Q.shape != (k, k) or np.any(Q < 0):
        raise ValueError(f"`{name}` must be a non-negative ({k}, {k}) matrix, "
                         f"got shape {Q.shape}")
    return Q


def p_false(Q, p_i, p_j) -> float:
    """The probability that the boundary between R_i and R_j is false (same interpretation).

    Ballard & Brown §5.5, Eqs. 5.13-5.14, Algorithm 5.6 (step 3).

    Parameters
    ----------
    Q : (K, K) array
        ``Q[X, Y]`` = P[the boundary lies between X (on R_i's side) and Y (on R_j's) | its
        measurements]; the diagonal holds the "same interpretation" cases.
    p_i, p_j : (K,) arrays
        P[R_i is X | measurements], P[R_j is X | measurements].

    Returns
    -------
    float
        P_false = P_f / (P_t + P_f), with P_f = sum_X Q[X, X] p_i[X] p_j[X] (5.14a) and
        P_t = sum_{X != Y} Q[X, Y] p_i[X] p_j[Y] (5.14b).

    Notes
    -----
    The scan prints the denominator of Eq. 5.13 as "P_i + P_f": it is the true-boundary term
    P_t of Eq. 5.14b (not a perimeter), and its sum runs over X != Y only (with X = Y included,
    P_f would be counted twice).

    Examples
    --------
    >>> round(p_false([[0.3, 0.2], [0.2, 0.3]], [0.8, 0.2], [0.6, 0.4]), 12)
    0.65625
    """
    p_i, p_j = _probs(p_i, "p_i"), _probs(p_j, "p_j")
    Q = _boundary(Q, len(p_i))
    if len(p_j) != len(p_i):
        raise ValueError(f"`p_i` and `p_j` must have the same length, got {len(p_i)} and "
                         f"{len(p_j)}")
    joint = Q * np.outer(p_i, p_j)
    pf = float(np.trace(joint))                       # Eq. 5.14a
    pt = float(joint.sum() - pf)                      # Eq. 5.14b, X != Y
    return pf / (pt + pf) if pt + pf > 0 else 0.0     # Eq. 5.13


def confidence(p) -> float:
    """Confidence of a region's best interpretation: P(X1) / P(X2) (Eq. 5.15).

    Ballard & Brown §5.5, Eq. 5.15, Algorithm 5.6 (step 4).

    X1 and X2 are the most and second most probable interpretations; the denominator is
    clipped at 1e-12 so a certain region has a large, finite confidence.

    Examples
    --------
    >>> confidence([0.8, 0.2])
    4.0
    """
    p = np.sort(_probs(p, "p"))[::-1]
    if len(p) < 2:
        raise ValueError("`p` must hold at least two interpretations")
    return float(p[0] / max(p[1], _EPS))


def update_neighbor(p_j, Q, x1_index: int) -> np.ndarray:
    """A neighbour's probabilities after region i is assigned X1 (Eq. 5.16, renormalised).

    Ballard & Brown §5.5, Eq. 5.16, Algorithm 5.6 (step 4).

    Parameters
    ----------
    p_j : (K,) array
        The neighbour's P[R_j is X | measurements].
    Q : (K, K) array
        Boundary probabilities, rows for the assigned region i, columns for j.
    x1_index : int
        The interpretation given to region i.

    Returns
    -------
    (K,) ndarray
        p_j[X] Q[X1, X], divided by its sum.

    Notes
    -----
    Eq. 5.16 multiplies without renormalising, which leaves P[R_j is X] summing to less than
    one (and shrinking with every assigned neighbour); the ratio of Eq. 5.15 is unaffected,
    but the probabilities are not probabilities any more.

    Examples
    --------
    >>> update_neighbor([0.6, 0.4], [[0.3, 0.2], [0.2, 0.3]], 0).round(6)
    array([0.692308, 0.307692])
    """
    p_j = _probs(p_j, "p_j")
    Q = _boundary(Q, len(p_j))
    x1 = v.integer(x1_index, "x1_index", min=0, max=len(p_j) - 1)
    out = p_j * Q[x1]
    total = out.sum()
    return out / total if total > 0 else np.full(len(p_j), 1.0 / len(p_j))


def shape_merge_score(area_i, area_j, per_i, per_j, c1: float, c2: float) -> float:
    """S(i, j) = (c1 + alpha) / (c2 + alpha), alpha = (sqrt(A_i) + sqrt(A_j)) / (P_i P_j).

    Ballard & Brown §5.5, Algorithm 5.6 (step 2).

    Notes
    -----
    Regions merge while S <= T2. With c1 > c2, S falls as alpha grows, and alpha is large for
    small regions with short perimeters, so small regions are absorbed first (the analogue of
    the phagocyte rule of Algorithm 5.4). alpha has the units of 1/length: the same shapes at
    twice the resolution get half the alpha, so T2 is tied to the image scale.

    Examples
    --------
    >>> round(shape_merge_score(100, 25, 40, 20, 1, 2), 6)
    0.504644
    """
    a_i, a_j = v.positive(area_i, "area_i"), v.positive(area_j, "area_j")
    p_i, p_j = v.positive(per_i, "per_i"), v.positive(per_j, "per_j")
    c1, c2 = v.number(c1, "c1"), v.number(c2, "c2")
    alpha = (np.sqrt(a_i) + np.sqrt(a_j)) / (p_i * p_j)
    if c2 + alpha == 0:
        raise ValueError("`c2` + alpha must not be 0")
    return float((c1 + alpha) / (c2 + alpha))


def evaluate_labeling(rag, region_probs: dict, boundary_probs: dict, assignment: dict) -> float:
    """Log-probability of an interpreted partition: the evaluation function of §5.5.

    Ballard & Brown §5.5 (the evaluation function maximised by Algorithm 5.6).

    Parameters
    ----------
    rag : networkx.Graph
        Region adjacency (the surrounding region, label -1, is ignored).
    region_probs : dict
        label -> (K,) P[R is X | measurements].
    boundary_probs : dict
        (i, j) with i < j -> (K, K) P[B_ij between X (on i) and Y (on j) | measurements].
    assignment : dict
        label -> interpretation index.

    Returns
    -------
    float
        sum over adjacent pairs of log Q_ij[X(i), X(j)] + sum over regions of log p_i[X(i)].

    Notes
    -----
    The printed expression multiplies a product over R_i of "R_i is an X" by a product over
    R_j of "R_j is a Y", counting every region twice and suggesting one X and one Y for all;
    the objective is one interpretation per region, each region counted once. Logs avoid
    underflow; probabilities are clipped at 1e-12.

    Examples
    --------
    >>> import networkx as nx
    >>> g = nx.Graph([(1, 2)])
    >>> Q = {(1, 2): np.array([[0.1, 0.6], [0.2, 0.1]])}
    >>> p = {1: np.array([0.5, 0.5]), 2: np.array([0.5, 0.5])}
    >>> round(evaluate_labeling(g, p, Q, {1: 0, 2: 1}), 4)  # log(0.6 * 0.5 * 0.5)
    -1.8971
    """
    total = 0.0
    for i, j in rag.edges:
        if -1 in (i, j):
            continue
        a, b = min(i, j), max(i, j)
        total += np.log(max(float(np.asarray(boundary_probs[(a, b)])[assignment[a],
                                                                      assignment[b]]), _EPS))
    for k in rag.nodes:
        if k != -1:
            total += np.log(max(float(np.asarray(region_probs[k])[assignment[k]]), _EPS))
    return float(total)

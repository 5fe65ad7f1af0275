"""Dynamic programming on interaction graphs: serial chains (Eqs. 4.8-4.15) and beyond (§4.5.4).

A function ``h(x_1, ..., x_N) = h_1(x_1, x_2) + ... + h_{N-1}(x_{N-1}, x_N)`` (Eq. 4.9) is
maximised one variable at a time: ``f_1(x_2) = max_{x_1} h_1(x_1, x_2)`` (4.10), then
``f_n(x_{n+1}) = max_{x_n} [f_{n-1}(x_n) + h_n(x_n, x_{n+1})]`` (4.11, 4.14), and finally
``max h = max_{x_N} f_{N-1}(x_N)`` (the unlabelled Eq. 4.15). Tables are indexed
``tables[n][i, j] = h_{n+1}(value i of x_{n+1}, value j of x_{n+2})``: rows are the *first*
argument. For other interaction graphs (Fig. 4.18b), :func:`eliminate` removes variables in a
given order, building tables over each variable's neighbours.

Ballard & Brown §4.5.1 (Tables 4.2, 4.3), §4.5.3, §4.5.4 (Fig. 4.18).
"""
from __future__ import annotations

import itertools

import numpy as np

from .. import _validate as v

__all__ = ["BOOK_TABLE_4_2", "serial_dp", "brute_force", "parts_and_relations", "eliminate",
           "interaction_graph"]

#: Table 4.2 of the book, read with rows = the first argument (the scan's corner labels are
#: swapped): ``h[n][i, j] = h_{n+1}(x_{n+1} = domains[n][i], x_{n+2} = domains[n+1][j])``.
BOOK_TABLE_4_2 = {
    "h": [np.array([[5, 7, 3], [2, 1, 8], [6, 3, 3]]),
          np.array([[1, 7, 1], [1, 1, 3], [5, 6, 2]]),
          np.array([[7, 9, 8], [2, 3, 6], [5, 4, 1]])],
    "domains": [np.array([0, 1, 2]), np.array([1, 2, 3]), np.array([-1, 0, 1]),
                np.array([1, 2, 3])],
}


def _tables(tables):
    if not isinstance(tables, (list, tuple)) or len(tables) == 0:
        raise TypeError(f"`tables` must be a non-empty list of 2-D arrays, got {v.describe(tables)}")
    out = [v.as_float_array(t, f"tables[{k}]", ndim=2) for k, t in enumerate(tables)]
    for k in range(len(out) - 1):
        if out[k].shape[1] != out[k + 1].shape[0]:
            raise ValueError(f"`tables[{k}]` has {out[k].shape[1]} columns but `tables[{k + 1}]` "
                             f"has {out[k + 1].shape[0]} rows: they share a variable")
    return out


def _domains(domains, tables):
    sizes = [tables[0].shape[0]] + [t.shape[1] for t in tables]
    if domains is None:
        return [np.arange(n) for n in sizes]
    if len(domains) != len(sizes):
        raise ValueError(f"`domains` must have {len(sizes)} entries (one per variable), "
                         f"got {len(domains)}")
    out = [np.asarray(d) for d in domains]
    for k, (d, n) in enumerate(zip(out, sizes)):
        if d.shape != (n,):
            raise ValueError(f"`domains[{k}]` must have {n} values, got shape {d.shape}")
    return out


def serial_dp(tables, domains=None, *, maximize=True):
    """Serial dynamic programming: the optimum of a chain-structured sum and its argument.

    Ballard & Brown §4.5.1, Eqs. 4.8-4.15, Tables 4.2 and 4.3.

    Parameters
    ----------
    tables : list of (K_n, K_{n+1}) array_like
        ``tables[n][i, j] = h_{n+1}(x_{n+1} = i, x_{n+2} = j)`` (rows: the first argument).
    domains : list of (K_n,) array_like, optional
        The values of each variable (default: indices).
    maximize : bool
        Maximise (the book) or minimise.

    Returns
    -------
    value : float
        The optimum of ``h``.
    assignment : list
        The optimal value of each variable.
    stages : list of dict
        One per step (Table 4.3): ``sum`` = ``f_{n-1}[:, None] + h_n`` (the quantity in the
        brackets of Eq. 4.11, rows x_n, columns x_{n+1}), ``f`` = its best over each column,
        ``arg`` = the best row index per column (ties: the first), ``ties`` = how many rows
        attain each column's best.

    Notes
    -----
    Cost: ``sum_n K_n K_{n+1}`` evaluations, ``(N - 1) K^2 + K`` for K values each, against
    ``K^N`` for exhaustive search. **Book issues:** Table 4.2's corner labels are swapped (only
    rows = first argument fits ``h_1(0, 1) = 5`` and the traceback); with this layout each
    stage takes the best of every *column* (the text says "row"); "to compute
    ``f_N(x_{N+1})``" should read ``f_{N-1}(x_N)``. Table 4.3, whose body is lost, is rebuilt
    by the stages: h* = 22 at (1, 3, -1, 2), with a tie inside f_2.

    Examples
    --------
    >>> value, x, stages = serial_dp(BOOK_TABLE_4_2["h"], BOOK_TABLE_4_2["domains"])
    >>> value, [int(a) for a in x]
    (22.0, [1, 3, -1, 2])
    >>> stages[0]["f"].tolist(), stages[1]["f"].tolist()
    ([6.0, 7.0, 8.0], [13.0, 14.0, 10.0])
    """
    tabs = _tables(tables)
    doms = _domains(domains, tabs)
    v.boolean(maximize, "maximize")
    sign = 1.0 if maximize else -1.0
    f = np.zeros(tabs[0].shape[0])                          # f_0(x_1) = 0
    stages = []
    for h in tabs:                                          # Eqs. 4.10-4.12, 4.14
        total = f[:, None] + h
        best = (sign * total).max(axis=0) * sign
        arg = np.argmax(sign * total, axis=0)               # ties: the first row
        ties = (total == best[None, :]).sum(axis=0)
        stages.append({"sum": total, "f": best, "arg": arg, "ties": ties})
        f = best
    last = int(np.argmax(sign * f))                         # Eq. 4.15
    idx = [last]
    for st in stages[::-1]:                                 # trace back
        idx.append(int(st["arg"][idx[-1]]))
    idx = idx[::-1]
    return float(f[last]), [doms[k][i] for k, i in enumerate(idx)], stages


def brute_force(tables, domains=None, *, maximize=True):
    """Exhaustive enumeration of a chain-structured sum: ``(value, assignment)`` (the K^N way).

    Ballard & Brown §4.5.1, Eq. 4.8 ("the only technique that guarantees a global maximum" if
    nothing is known about h); the check of Table 4.3's solution. Ties: the first assignment
    in lexicographic order.

    Examples
    --------
    >>> brute_force(BOOK_TABLE_4_2["h"], BOOK_TABLE_4_2["domains"])[0]
    22.0
    """
    tabs = _tables(tables)
    doms = _domains(domains, tabs)
    v.boolean(maximize, "maximize")
    best, arg = None, None
    for idx in itertools.product(*[range(len(d)) for d in doms]):
        val = sum(t[idx[k], idx[k + 1]] for k, t in enumerate(tabs))
        if best is None or (val > best if maximize else val < best):
            best, arg = val, idx
    return float(best), [doms[k][i] for k, i in enumerate(arg)]


def parts_and_relations(unary, pairwise, *, maximize=True):
    """Best chain of parts: maximise ``sum_k g_k(x_k) + sum_k q_k(x_k, x_{k+1})`` over candidates.

    Ballard & Brown §4.5.3 (Fischler-Elschlager parts and relations, Chien-Fu lung model),
    Fig. 4.17.

    Parameters
    ----------
    unary : list of (L_k,) array_like
        Template scores g_k of each part's candidates.
    pairwise : list of (L_k, L_{k+1}) array_like
        Relation scores q between consecutive parts' candidates.

    Returns
    -------
    value : float
    idx : list of int
        The chosen candidate of each part.

    Notes
    -----
    The unary terms are folded into the pairwise tables (g_1 and g_2 into the first, g_{k+1}
    into the k-th after that), and the chain is solved by :func:`serial_dp`, i.e. Eqs.
    4.19-4.21 with non-neighbouring variables.

    Examples
    --------
    >>> parts_and_relations([[0, 5], [1, 0]], [[[0, 0], [0, -9]]])
    (6.0, [1, 0])
    """
    if not isinstance(unary, (list, tuple)) or not isinstance(pairwise, (list, tuple)):
        raise TypeError("`unary` and `pairwise` must be lists of arrays")
    g = [v.as_float_array(u, f"unary[{k}]", ndim=1) for k, u in enumerate(unary)]
    q = [v.as_float_array(p, f"pairwise[{k}]", ndim=2) for k, p in enumerate(pairwise)]
    if len(q) != len(g) - 1:
        raise ValueError(f"`pairwise` must have len(unary) - 1 = {len(g) - 1} tables, got {len(q)}")
    for k, t in enumerate(q):
        if t.shape != (len(g[k]), len(g[k + 1])):
            raise ValueError(f"`pairwise[{k}]` must have shape {(len(g[k]), len(g[k + 1]))}, "
                             f"got {t.shape}")
    tables = [t + g[k + 1][None, :] for k, t in enumerate(q)]
    tables[0] = tables[0] + g[0][:, None]
    value, idx, _ = serial_dp(tables, maximize=maximize)
    return value, [int(i) for i in idx]


def _expand(vars_, arr, union):
    """Broadcast a factor over `union` (its axes reordered, missing variables as length 1)."""
    perm = [vars_.index(u) for u in union if u in vars_]
    arr = np.transpose(arr, perm)
    shape = [arr.shape[[u for u in union if u in vars_].index(u)] if u in vars_ else 1
             for u in union]
    return arr.reshape(shape)


def eliminate(factors, domains, order, *, maximize=True, return_sizes=False):
    """Dynamic programming on a general interaction graph, by variable elimination.

    Ballard & Brown §4.5.4, Fig. 4.18 (e.g. ``h = h1(x1, x2) + h2(x2, x3, x4) +
    h3(x3, x4, x5, x6)``).

    Parameters
    ----------
    factors : list of (tuple of variable names, ndarray)
        Each factor's variables and its table, one axis per variable in that order.
    domains : dict
        Variable -> number of values.
    order : list
        The elimination order (every variable once).
    maximize : bool
    return_sizes : bool
        Also return the size of the table built for each variable, in `order`.

    Returns
    -------
    value : float
    assignment : dict
        Variable -> index of its optimal value.
    max_table_size : int
        The largest table built while eliminating (the cost: exponential in the number of
        variables that share a factor with the one being eliminated).
    sizes : dict, only with `return_sizes`
        Variable -> size of the table over it and its neighbours when it was eliminated.

    Notes
    -----
    To eliminate x: add every factor that contains x (broadcast over the union of their
    variables), take the best over x, and keep that new factor (a function of x's
    neighbours) with the argmax table for the traceback. A serial chain eliminated from one
    end is exactly :func:`serial_dp`.

    Examples
    --------
    >>> f = [(("a", "b"), np.array([[0, 3], [1, 0]])), (("b", "c"), np.array([[2, 0], [0, 1]]))]
    >>> eliminate(f, {"a": 2, "b": 2, "c": 2}, ["a", "b", "c"])
    (4.0, {'a': 0, 'b': 1, 'c': 1}, 4)
    """
    if not isinstance(factors, (list, tuple)) or not factors:
        raise TypeError("`factors` must be a non-empty list of (variables, table) pairs")
    if not isinstance(domains, dict):
        raise TypeError(f"`domains` must be a dict variable -> size, got {v.describe(domains)}")
    v.boolean(maximize, "maximize")
    work = []
    for k, item in enumerate(factors):
        if not (isinstance(item, (list, tuple)) and len(item) == 2):
            raise TypeError(f"`factors[{k}]` must be a (variables, table) pair")
        vars_, arr = tuple(item[0]), v.as_float_array(item[1], f"factors[{k}][1]")
        if arr.ndim != len(vars_):
            raise ValueError(f"`factors[{k}]` has {len(vars_)} variables but a {arr.ndim}-D table")
        for var, n in zip(vars_, arr.shape):
            if domains.get(var) != n:
                raise ValueError(f"`factors[{k}]`: variable {var!r} has {n} values, "
                                 f"`domains` says {domains.get(var)}")
        work.append((vars_, arr))
    all_vars = {var for vs, _ in work for var in vs}
    if sorted(map(str, order)) != sorted(map(str, all_vars)) or len(order) != len(all_vars):
        raise ValueError(f"`order` must list every variable once: {sorted(map(str, all_vars))}")
    sign = 1.0 if maximize else -1.0
    trace, biggest, sizes = [], 1, {}
    for x in order:
        touching = [f for f in work if x in f[0]]
        work = [f for f in work if x not in f[0]]
        union = []
        for vs, _ in touching:
            union += [u for u in vs if u not in union]
        union = [x] + [u for u in union if u != x]
        total = sum(_expand(vs, arr, union) for vs, arr in touching)
        total = np.broadcast_to(total, [domains[u] for u in union])
        biggest = max(biggest, total.size)
        sizes[x] = int(total.size)
        arg = np.argmax(sign * total, axis=0)
        work.append((tuple(union[1:]), sign * (sign * total).max(axis=0)))
        trace.append((x, tuple(union[1:]), arg))
    value = float(sum(float(arr) for _, arr in work))
    assignment = {}
    for x, rest, arg in trace[::-1]:
        assignment[x] = int(arg[tuple(assignment[u] for u in rest)])
    out = (value, {x: assignment[x] for x in order}, int(biggest))
    return out + (sizes,) if return_sizes else out


def interaction_graph(factors):
    """The interaction graph of a sum of factors: variables joined when they share a factor.

    Ballard & Brown §4.5.4, Fig. 4.18.

    Examples
    --------
    >>> G = interaction_graph([(("x1", "x2"), None), (("x2", "x3", "x4"), None)])
    >>> sorted(G.edges())
    [('x1', 'x2'), ('x2', 'x3'), ('x2', 'x4'), ('x3', 'x4')]
    """
    import networkx as nx
    if not isinstance(factors, (list, tuple)):
        raise TypeError("`factors` must be a list of (variables, table) pairs")
    G = nx.Graph()
    for item in factors:
        vars_ = tuple(item[0])
        G.add_nodes_from(vars_)
        G.add_edges_from(itertools.combinations(vars_, 2))
    return G

"""Hypothesis strategies for images: tiny to odd non-square, constant, single-pixel, every dtype.

Values stay in the range every accepting function documents: [0, 1] for floats, 0..255 for
integers (so an image is valid grey levels for ``levels=256``), False/True for bool. Also the
networkx reference graph of a pixel grid, for the path searches.
"""
from __future__ import annotations

import itertools

import networkx as nx
import numpy as np
from hypothesis import strategies as st

DTYPES = (np.uint8, np.bool_, np.float32, np.float64, np.int64)
KINDS = ("random", "constant", "single_pixel", "border_object")


@st.composite
def images(draw, *, min_side=1, max_side=9, dtypes=DTYPES, shape=None, kinds=KINDS):
    """A 2-D image (or of the given `shape`): random, constant, one pixel on, or a blob
    touching the border."""
    if shape is None:
        shape = (draw(st.integers(min_side, max_side)), draw(st.integers(min_side, max_side)))
    dtype = np.dtype(draw(st.sampled_from(dtypes)))
    kind = draw(st.sampled_from(kinds))
    seed = draw(st.integers(0, 2 ** 32 - 1))
    rng = np.random.default_rng(seed)
    if kind == "random":
        x = rng.random(shape)
    elif kind == "constant":
        x = np.full(shape, draw(st.sampled_from([0.0, 1.0, 0.5, 0.2])))
    else:
        x = np.zeros(shape)
        if kind == "single_pixel":
            x[tuple(int(rng.integers(0, n)) for n in shape)] = 1.0
        else:                                # a rectangle at a corner or an edge
            r = int(rng.integers(1, shape[0] + 1))
            c = int(rng.integers(1, shape[1] + 1))
            x[:r, :c] = 1.0 if rng.random() < 0.5 else 0.6
            if rng.random() < 0.5:
                x = x[::-1]
    return as_dtype(x, dtype)


def as_dtype(x, dtype):
    """Values in [0, 1] as `dtype`: bool is x > 0.5, integers 0..255."""
    dtype = np.dtype(dtype)
    if dtype.kind == "b":
        return x > 0.5
    if dtype.kind in "iu":
        return np.round(x * 255).astype(dtype)
    return x.astype(dtype)


@st.composite
def masks(draw, shape):
    """A random non-empty bool mask of `shape` (random, a blob, or all True)."""
    seed = draw(st.integers(0, 2 ** 32 - 1))
    rng = np.random.default_rng(seed)
    kind = draw(st.sampled_from(["random", "full", "holes"]))
    if kind == "full":
        m = np.ones(shape, bool)
    elif kind == "random":
        m = rng.random(shape) < draw(st.sampled_from([0.3, 0.6, 0.9]))
    else:
        m = np.ones(shape, bool)
        m[rng.random(shape) < 0.2] = False
    if not m.any():
        m.flat[int(rng.integers(0, m.size))] = True
    return m


EIGHT = [d for d in itertools.product((-1, 0, 1), repeat=2) if d != (0, 0)]
FOUR = [(0, 1), (1, 0), (0, -1), (-1, 0)]


def grid_digraph(cost, moves=EIGHT):
    """Pixels as nodes; an arc into a pixel costs that pixel's cost (networkx's reference)."""
    G = nx.DiGraph()
    M, N = cost.shape
    for r, c in itertools.product(range(M), range(N)):
        G.add_node((r, c))
        for dr, dc in moves:
            if 0 <= r + dr < M and 0 <= c + dc < N:
                G.add_edge((r, c), (r + dr, c + dc), weight=float(cost[r + dr, c + dc]))
    return G


def networkx_least_max(cost, start, goal, moves=EIGHT):
    """Bottleneck: the least tau joining start and goal in {cost <= tau}; then Dijkstra there.

    Returns ``(tau, total)``, the total counting the start pixel's cost.
    """
    G = grid_digraph(cost, moves)
    for tau in np.unique(cost):
        sub = G.subgraph([n for n in G if cost[n] <= tau])
        if start in sub and goal in sub and nx.has_path(sub, start, goal):
            return float(tau), float(cost[start]) + nx.dijkstra_path_length(sub, start, goal)
    raise AssertionError("unreachable")

"""Tree grammars, tree-to-array embeddings, and Lu and Fu's two-level wire braid (§6.3.3).

A tree grammar G_t = (V_t, V_m, r, R, S) rewrites a non-terminal X_0 into a terminal x with
r(x) children, ``X_0 -> x(X_1 ... X_r(x))`` or ``X_0 -> x``. To make pixels, the tree is
embedded in an array (Fig. 6.11). The wire braid is described on two levels: a window grammar
G_w (Eq. 6.2) places A- and C-windows, and a pixel grammar G derives each window's 7 x 7
pixels (Figs. 6.12-6.13).

Trees are plain data: ``(label, (child, child, ...))`` tuples.

Ballard & Brown §6.3.3, Eq. 6.2, Figs. 6.11-6.13.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["TreeGrammar", "embed_tree", "tree_size", "wire_braid_window_grammar",
           "wire_braid_pixel_grammar", "wire_braid_bitmaps", "wire_braid"]

EMBEDDINGS = ("row_spine", "col_spine")


def _child_positions(r, c, n, mode):
    """Cells of a node's children: Fig. 6.11's two embeddings."""
    if n > 2:
        raise ValueError(f"the array embeddings place at most 2 children, got a node with {n}")
    if mode == "row_spine":       # spine along the top row, branches down the columns
        return [(r, c + 1), (r + 1, c)] if n == 2 else [(r + 1, c)] * n
    return [(r + 1, c), (r, c + 1)] if n == 2 else [(r, c + 1)] * n


class TreeGrammar:
    """A ranked tree grammar (V_t, V_m, r, R, S) kept as data, with a derivation engine.

    Ballard & Brown §6.3.3, Eq. 6.2, Fig. 6.11.

    Parameters
    ----------
    terminals : tuple of str
        V_t.
    nonterminals : tuple of str
        V_m (disjoint from V_t).
    ranks : dict str -> set of int
        The child counts allowed for each terminal.
    rules : dict str -> list of (terminal, tuple of nonterminals)
        R: the alternatives of each non-terminal, e.g. ``{"X": [("A1", ("X", "Y")),
        ("A1", ("Y",))]}``.
    start : str
        S.

    Notes
    -----
    Departures from the printed definition: the rule's children are printed X_0 ... X_r(x);
    they are X_1 ... X_r(x). In Eq. 6.2 the terminal A_1 occurs with 2, 1 and 0 children, so
    the rank is a *set* of allowed child counts per symbol (a ranked alphabet), and
    "r = {0, 1, 2}" lists the ranks used.

    Examples
    --------
    >>> g = wire_braid_window_grammar()
    >>> embed_tree(g.derive(shape=(2, 3))).tolist()
    [['A1', 'A1', 'A1'], ['C1', 'C1', 'C1']]
    """

    def __init__(self, terminals, nonterminals, ranks, rules, start):
        self.terminals, self.nonterminals = tuple(terminals), tuple(nonterminals)
        if set(self.terminals) & set(self.nonterminals):
            raise ValueError("`terminals` and `nonterminals` must be disjoint")
        if not isinstance(ranks, dict) or not isinstance(rules, dict):
            raise TypeError("`ranks` and `rules` must be dicts")
        self.ranks = {t: set(r) for t, r in ranks.items()}
        for lhs, alts in rules.items():
            if lhs not in self.nonterminals:
                raise ValueError(f"rule for {lhs!r}: not a non-terminal")
            for term, kids in alts:
                if term not in self.terminals:
                    raise ValueError(f"rule {lhs} -> {term}: {term!r} is not a terminal")
                if len(kids) not in self.ranks.get(term, set()):
                    raise ValueError(f"rule {lhs} -> {term}{tuple(kids)}: {len(kids)} children "
                                     f"is not an allowed rank of {term!r} "
                                     f"{sorted(self.ranks.get(term, set()))}")
                bad = [k for k in kids if k not in self.nonterminals]
                if bad:
                    raise ValueError(f"rule {lhs} -> {term}: children {bad} are not "
                                     "non-terminals")
        self.rules = {k: [(t, tuple(kids)) for t, kids in alts] for k, alts in rules.items()}
        if start not in self.nonterminals:
            raise ValueError(f"`start` must be a non-terminal, got {start!r}")
        self.start = start

    def derive(self, shape=None, start=None, seed=None, mode: str = "row_spine",
               max_nodes: int = 100_000):
        """Expand the start symbol into a tree of terminals.

        Parameters
        ----------
        shape : (rows, cols), optional
            Target array: at each non-terminal take the first alternative whose children all
            land inside it under the embedding `mode` (or, with `seed`, a random one of
            those); if none fits, the alternative with the fewest children.
        start : str, optional
            Another start symbol (e.g. the pixel grammar's A1 or C1).
        seed : int, optional
            Random choice between fitting alternatives (a stochastic derivation).
        mode : {'row_spine', 'col_spine'}
        max_nodes : int

        Returns
        -------
        tree : tuple
            ``(terminal, (subtree, ...))``.
        """
        start = self.start if start is None else start
        if start not in self.rules:
            raise ValueError(f"`start` must be a non-terminal with rules, got {start!r}")
        v.choice(mode, "mode", EMBEDDINGS)
        max_nodes = v.integer(max_nodes, "max_nodes", min=1)
        if shape is not None:
            shape = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
        rng = np.random.default_rng(seed) if seed is not None else None
        count = 0

        def fits(kids, r, c):
            return shape is None or all(rr < shape[0] and cc < shape[1] for rr, cc in
                                        _child_positions(r, c, len(kids), mode))

        def expand(symbol, r, c):
            nonlocal count
            count += 1
            if count > max_nodes:
                raise ValueError(f"the derivation exceeded `max_nodes` = {max_nodes}")
            alts = self.rules[symbol]
            ok = [a for a in alts if fits(a[1], r, c)]
            if not ok:
                term, kids = min(alts, key=lambda a: len(a[1]))
            else:
                term, kids = ok[int(rng.integers(len(ok)))] if rng is not None else ok[0]
            pos = _child_positions(r, c, len(kids), mode) if kids else []
            return (term, tuple(expand(k, rr, cc) for k, (rr, cc) in zip(kids, pos)))

        return expand(start, 0, 0)


def tree_size(tree) -> int:
    """Number of nodes of a ``(label, children)`` tree. Ballard & Brown §6.3.3.

    Examples
    --------
    >>> tree_size(("a", (("b", ()), ("c", (("d", ()),)))))
    4
    """
    if not (isinstance(tree, tuple) and len(tree) == 2):
        raise TypeError(f"`tree` must be a (label, children) tuple, got {v.describe(tree)}")
    return 1 + sum(tree_size(t) for t in tree[1])


def embed_tree(tree, mode: str = "row_spine") -> np.ndarray:
    """Write a tree's terminals into an array, by one of the embeddings of Fig. 6.11.

    Ballard & Brown §6.3.3, Fig. 6.11.

    Parameters
    ----------
    tree : tuple
        ``(label, (child, ...))``, at most 2 children per node.
    mode : {'row_spine', 'col_spine'}
        ``'row_spine'`` (the "first" embedding, used for the wire braid): the root at the top
        left; of two children, the first continues the spine one cell right and the second
        starts a branch down the column; a single child goes down. ``'col_spine'`` is the
        transpose: the spine runs down the first column and branches run right.

    Returns
    -------
    (rows, cols) object ndarray
        Terminal labels, ``None`` in cells no node reaches. Raises ValueError if two nodes
        land on one cell.

    Notes
    -----
    The scan has lost the drawing; which embedding the book calls "first" is our reading.

    Examples
    --------
    >>> t = ("a", (("b", (("d", ()),)), ("c", ())))
    >>> embed_tree(t).tolist(), embed_tree(t, "col_spine").tolist()
    ([['a', 'b'], ['c', 'd']], [['a', 'c'], ['b', 'd']])
    """
    v.choice(mode, "mode", EMBEDDINGS)
    tree_size(tree)  # validates the structure
    cells = {}
    stack = [(tree, 0, 0)]
    while stack:
        (label, kids), r, c = stack.pop()
        if (r, c) in cells:
            raise ValueError(f"two nodes of the tree land on cell ({r}, {c})")
        cells[(r, c)] = label
        for kid, (rr, cc) in zip(kids, _child_positions(r, c, len(kids), mode)):
            stack.append((kid, rr, cc))
    rows = 1 + max(r for r, _ in cells)
    cols = 1 + max(c for _, c in cells)
    out = np.full((rows, cols), None, dtype=object)
    for (r, c), label in cells.items():
        out[r, c] = label
    return out


def wire_braid_window_grammar() -> TreeGrammar:
    """G_w of Eq. 6.2: the placement of the wire braid's A- and C-windows.

    V_t = {A1, C1}, V_m = {X, Y, Z}, ranks {0, 1, 2}; X -> A1(X, Y) | A1(Y);
    Y -> C1(Z) | C1; Z -> A1(Y) | A1. The start symbol is not printed; it must be X. With the
    row-spine embedding the top row is all A1 and each column below reads C1, A1, C1, ..., so
    rows of windows alternate A and C.

    Ballard & Brown §6.3.3, Eq. 6.2, Fig. 6.12.

    Examples
    --------
    >>> wire_braid_window_grammar().rules["Y"]
    [('C1', ('Z',)), ('C1', ())]
    """
    return TreeGrammar(("A1", "C1"), ("X", "Y", "Z"), {"A1": {0, 1, 2}, "C1": {0, 1}},
                       {"X": [("A1", ("X", "Y")), ("A1", ("Y",))],
                        "Y": [("C1", ("Z",)), ("C1", ())],
                        "Z": [("A1", ("Y",)), ("A1", ())]}, "X")


def wire_braid_bitmaps(size: int = 7) -> dict:
    """The two window patterns of Fig. 6.13 (reconstruction): a "\\" wire and a "/" wire.

    ``A[i, j] = 1`` iff ``(i - j) mod size`` is 0 or 1; ``C[i, j] = 1`` iff ``(i + j) mod size``
    is 0 or 1. Ballard & Brown §6.3.3, Fig. 6.13.

    Examples
    --------
    >>> wire_braid_bitmaps(4)["A1"].tolist()
    [[1, 0, 0, 1], [1, 1, 0, 0], [0, 1, 1, 0], [0, 0, 1, 1]]
    """
    size = v.integer(size, "size", min=2)
    i, j = np.mgrid[0:size, 0:size]
    return {"A1": np.isin((i - j) % size, (0, 1)).astype(np.uint8),
            "C1": np.isin((i + j) % size, (0, 1)).astype(np.uint8)}


def wire_braid_pixel_grammar(size: int = 7) -> TreeGrammar:
    """The pixel-level grammar G of the wire braid (reconstruction; the book's rules are lost).

    V_t = {"1", "0"}; start symbols A1 and C1 (the terminals of G_w). Spine rules
    ``A_k -> p(A_{k+1}, N[column k below the top])`` and ``A_size -> p(N[...])`` emit the top
    row and hang each column off the spine (row-spine embedding); a chain symbol ``N[bits]``
    emits its first bit and passes the rest down: ``N[b s] -> b(N[s])``, ``N[b] -> b``. Likewise
    for C. The chain symbols are named by the pixels they generate; the book's V_m lists
    A1..A7, C1..C7 and N0..N4, so Lu and Fu's chains were shared more cleverly.

    Ballard & Brown §6.3.3, Figs. 6.12-6.13.

    Examples
    --------
    >>> g = wire_braid_pixel_grammar()
    >>> g.rules["A1"], g.rules["N[110000]"]
    ([('1', ('A2', 'N[100000]'))], [('1', ('N[10000]',))])
    """
    bitmaps = wire_braid_bitmaps(size)
    rules, chains = {}, set()
    for name, bits in bitmaps.items():
        letter = name[0]
        for k in range(size):
            col = "".join(map(str, bits[1:, k]))
            chains.add(col)
            kids = (f"{letter}{k + 2}", f"N[{col}]") if k + 1 < size else (f"N[{col}]",)
            rules[f"{letter}{k + 1}"] = [(str(bits[0, k]), kids)]
    todo = sorted(chains)
    while todo:
        bits = todo.pop()
        if f"N[{bits}]" in rules:
            continue
        rules[f"N[{bits}]"] = [(bits[0], (f"N[{bits[1:]}]",) if len(bits) > 1 else ())]
        if len(bits) > 1:
            todo.append(bits[1:])
    return TreeGrammar(("1", "0"), tuple(rules), {"1": {0, 1, 2}, "0": {0, 1, 2}}, rules, "A1")


def wire_braid(rows: int = 4, cols: int = 6, size: int = 7):
    """The two-level wire-braid texture: G_w places windows, G fills each with pixels.

    Ballard & Brown §6.3.3, Eq. 6.2, Figs. 6.12-6.13.

    Parameters
    ----------
    rows, cols : int
        Windows down and across.
    size : int
        Window side in pixels (7 in the reconstruction).

    Returns
    -------
    texture : (size*rows, size*cols) uint8 ndarray
    windows : (rows, cols) object ndarray
        The window labels ('A1' or 'C1') from the G_w derivation.

    Notes
    -----
    Steps: derive G_w from X, filling the rows x cols array; embed it (row spine); derive the
    pixel grammar from each window's label (the pyramid: terminals of one level are start
    symbols of the next) and embed each derivation; place the 7 x 7 blocks.

    Examples
    --------
    >>> tex, win = wire_braid(2, 2)
    >>> tex.shape, win.tolist()
    ((14, 14), [['A1', 'A1'], ['C1', 'C1']])
    """
    rows = v.integer(rows, "rows", min=1)
    cols = v.integer(cols, "cols", min=1)
    windows = embed_tree(wire_braid_window_grammar().derive(shape=(rows, cols)))
    pixels = wire_braid_pixel_grammar(size)
    blocks = {label: embed_tree(pixels.derive(start=label)).astype(int).astype(np.uint8)
              for label in ("A1", "C1")}
    texture = np.block([[blocks[w] for w in row] for row in windows])
    return texture, windows

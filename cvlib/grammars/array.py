"""Array grammars: two-dimensional rewriting with a blank symbol for context (§6.3.4).

An array rule replaces a small array of symbols by another of the same shape wherever the
left side occurs. The blank ``b`` supplies context, and a subscript U/D/L/R abbreviates the four
orientations of a two-cell rule: ``0_x b -> 0_x 1`` stands for 0-above-b, b-above-0, 0b and b0.
Pyramids of array grammars (Jayaramamurthy) let the terminals of one level be the start
symbols of the next: the herringbone places its primitive with one grammar and draws it with
another (Fig. 6.14).

Arrays are numpy arrays of short strings; terminals are single characters such as "0", "1",
"a", the blank is "b" and the start symbol "S".

Ballard & Brown §6.3.4, Fig. 6.14.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

from .. import _validate as v

__all__ = ["ArrayRule", "oriented", "ArrayGrammar", "checkerboard_grammar",
           "herringbone_level1_grammar", "HERRINGBONE_BLOCK", "herringbone"]

#: The primitive of the herringbone (the right side of G_t in §6.3.4): 3 rows x 4 columns.
HERRINGBONE_BLOCK = np.array([[0, 0, 1, 0], [0, 1, 0, 1], [1, 0, 0, 0]], dtype=np.uint8)


@dataclass(frozen=True, eq=False)
class ArrayRule:
    """A rule ``lhs -> rhs`` between two arrays of symbols of the same shape. §6.3.4."""
    lhs: np.ndarray
    rhs: np.ndarray
    name: str = ""

    def __post_init__(self):
        lhs, rhs = np.asarray(self.lhs, dtype=str), np.asarray(self.rhs, dtype=str)
        if lhs.ndim != 2 or lhs.shape != rhs.shape:
            raise ValueError(f"`lhs` and `rhs` must be 2-D arrays of the same shape, got "
                             f"{lhs.shape} and {rhs.shape}")
        object.__setattr__(self, "lhs", lhs)
        object.__setattr__(self, "rhs", rhs)

    def __repr__(self):
        show = lambda a: " / ".join("".join(r) for r in a)  # noqa: E731
        return f"ArrayRule({show(self.lhs)} -> {show(self.rhs)})"


def oriented(lhs_pair, rhs_pair, name: str = ""):
    """The four rules abbreviated by ``x_x y -> x_x z`` with x in {U, D, L, R}.

    For ``("0", "b") -> ("0", "1")``: 0 above b, b above 0, 0 left of b, b left of 0.
    Ballard & Brown §6.3.4.

    Examples
    --------
    >>> [repr(r) for r in oriented(("0", "b"), ("0", "1"))]
    ['ArrayRule(0 / b -> 0 / 1)', 'ArrayRule(b / 0 -> 1 / 0)', 'ArrayRule(0b -> 01)', 'ArrayRule(b0 -> 10)']
    """
    (a, b), (c, d) = lhs_pair, rhs_pair
    return [ArrayRule([[a], [b]], [[c], [d]], f"{name}_D"),
            ArrayRule([[b], [a]], [[d], [c]], f"{name}_U"),
            ArrayRule([[a, b]], [[c, d]], f"{name}_R"),
            ArrayRule([[b, a]], [[d, c]], f"{name}_L")]


class ArrayGrammar:
    """An array grammar: a list of :class:`ArrayRule`, run sequentially or in parallel.

    Ballard & Brown §6.3.4, Fig. 6.14.

    Parameters
    ----------
    rules : list of ArrayRule
        In priority order (the first applicable wins a conflict).
    name : str
    """

    def __init__(self, rules, name: str = ""):
        if not isinstance(rules, (list, tuple)) or not rules or \
                not all(isinstance(r, ArrayRule) for r in rules):
            raise TypeError(f"`rules` must be a non-empty list of ArrayRule, got "
                            f"{v.describe(rules)}")
        self.rules, self.name = list(rules), name

    def occurrences(self, array):
        """All ``(rule index, row, col)`` where a rule's left side matches `array`."""
        out = []
        for k, rule in enumerate(self.rules):
            h, w = rule.lhs.shape
            if h > array.shape[0] or w > array.shape[1]:
                continue
            win = sliding_window_view(array, (h, w))
            hits = np.argwhere(np.all(win == rule.lhs, axis=(2, 3)))
            out.extend((k, int(r), int(c)) for r, c in hits)
        return out

    def run(self, array, mode: str = "sequential", seed=None, max_steps=None):
        """Rewrite until no rule applies.

        Parameters
        ----------
        array : (H, W) array_like of str
        mode : {'sequential', 'parallel'}
            Sequential: one occurrence per step - the first in rule order then raster order,
            or, with `seed`, a random one. Parallel: every occurrence found at the start of a
            step is rewritten at once; a cell claimed by two occurrences goes to the first in
            rule order (with `seed`, a random one), and conflicting occurrences wait.
        seed : int, optional
        max_steps : int, optional

        Returns
        -------
        array : (H, W) str ndarray
        n_steps : int
            Number of rewriting steps (including the ``S -> terminal`` step).

        Examples
        --------
        >>> board = np.full((3, 4), "b"); board[0, 0] = "S"
        >>> out, steps = checkerboard_grammar().run(board, mode="parallel")
        >>> ["".join(r) for r in out], steps
        (['0101', '1010', '0101'], 6)
        """
        arr = np.array(array, dtype="<U8")
        if arr.ndim != 2 or arr.size == 0:
            raise ValueError(f"`array` must be a non-empty 2-D array of symbols, got shape "
                             f"{arr.shape}")
        v.choice(mode, "mode", ("sequential", "parallel"))
        max_steps = 10 * arr.size + 10 if max_steps is None else \
            v.integer(max_steps, "max_steps", min=0)
        rng = np.random.default_rng(seed) if seed is not None else None
        steps = 0
        while steps < max_steps:
            occ = self.occurrences(arr)
            if not occ:
                break
            if rng is not None:
                occ = [occ[i] for i in rng.permutation(len(occ))]
            chosen = occ[:1] if mode == "sequential" else occ
            claimed = np.zeros(arr.shape, bool)
            new = arr.copy()
            for k, r, c in chosen:
                rule = self.rules[k]
                h, w = rule.lhs.shape
                changes = rule.lhs != rule.rhs
                if np.any(claimed[r:r + h, c:c + w] & changes):
                    continue
                new[r:r + h, c:c + w] = np.where(changes, rule.rhs, new[r:r + h, c:c + w])
                claimed[r:r + h, c:c + w] |= changes
            arr = new
            steps += 1
        return arr, steps


def checkerboard_grammar() -> ArrayGrammar:
    """The checkerboard grammar of §6.3.4: ``S -> 0 | 1``, ``0_x b -> 0_x 1``, ``1_x b -> 1_x 0``.

    V_t = {0, 1} (black, white), V_n = {b, S}. Ballard & Brown §6.3.4.

    Examples
    --------
    >>> len(checkerboard_grammar().rules)
    10
    """
    rules = [ArrayRule([["S"]], [["0"]], "S->0"), ArrayRule([["S"]], [["1"]], "S->1")]
    rules += oriented(("0", "b"), ("0", "1"), "0b->01") + oriented(("1", "b"), ("1", "0"),
                                                                   "1b->10")
    return ArrayGrammar(rules, "checkerboard")


def herringbone_level1_grammar() -> ArrayGrammar:
    """G_w of Fig. 6.14: ``S -> a`` and ``a_x b -> a_x a``, which floods the array with a.

    Ballard & Brown §6.3.4, Fig. 6.14 (the figure draws the blank as #' and S as S').

    Examples
    --------
    >>> [r.name for r in herringbone_level1_grammar().rules][:2]
    ['S->a', 'ab->aa_D']
    """
    return ArrayGrammar([ArrayRule([["S"]], [["a"]], "S->a")] +
                        oriented(("a", "b"), ("a", "a"), "ab->aa"), "herringbone level 1")


def herringbone(level1_shape=(4, 4), start=(1, 1), block=None, mode: str = "parallel"):
    """The herringbone texture by a two-level (pyramid) array grammar (Fig. 6.14).

    Ballard & Brown §6.3.4, Fig. 6.14.

    Parameters
    ----------
    level1_shape : (rows, cols)
        Size of the level-1 (placement) array; 4 x 4 in Fig. 6.14.
    start : (row, col)
        Where S' starts (0-based; the figure puts it at row 2, column 2).
    block : (h, w) array_like of 0/1, optional
        The primitive (default :data:`HERRINGBONE_BLOCK`, 3 rows x 4 columns).
    mode : {'parallel', 'sequential'}

    Returns
    -------
    initial : (rows, cols) str ndarray
        Blanks and one S.
    terminal : (rows, cols) str ndarray
        All a.
    final : (h rows, w cols) uint8 ndarray

    Notes
    -----
    Steps: (1) run G_w on the level-1 array; (2) project: each level-1 terminal becomes an
    ``h x w`` sub-array with ``a`` at its upper left and blanks elsewhere (the book: "assume
    ... placed in the upper left-hand corner"); (3) run G_t, whose single rule rewrites the
    sub-array ``a b b b / b b b b / b b b b`` into the primitive. The text calls the primitive
    "4 x 3" (width x height); it is 3 rows by 4 columns. The OCR prints the rule twice, calls
    V_t "V_l", and lists G_w's start and blank under V_n although the tuple names V_m.

    Examples
    --------
    >>> init, term, final = herringbone()
    >>> int((init == "S").sum()), bool((term == "a").all()), final.shape
    (1, True, (12, 16))
    """
    rows, cols = v.pair(level1_shape, "level1_shape", kind=lambda x, n: v.integer(x, n, min=1))
    r0, c0 = v.pair(start, "start", kind=v.integer)
    if not (0 <= r0 < rows and 0 <= c0 < cols):
        raise ValueError(f"`start` must lie in the level-1 array of shape {(rows, cols)}, "
                         f"got {(r0, c0)}")
    prim = HERRINGBONE_BLOCK if block is None else v.as_array(block, "block", ndim=2,
                                                               dtype_kind="biu")
    if not np.isin(prim, (0, 1)).all():
        raise ValueError("`block` must hold only 0 and 1")
    initial = np.full((rows, cols), "b", dtype="<U8")
    initial[r0, c0] = "S"
    # Step 1: level 1 floods the placement array.
    terminal, _ = herringbone_level1_grammar().run(initial, mode=mode)
    # Step 2: project every level-1 terminal onto an h x w sub-array of level 2.
    h, w = prim.shape
    level2 = np.full((rows * h, cols * w), "b", dtype="<U8")
    level2[::h, ::w] = np.where(terminal == "a", "a", "b")
    # Step 3: the primitive's rule.
    lhs = np.full((h, w), "b")
    lhs[0, 0] = "a"
    g_t = ArrayGrammar([ArrayRule(lhs, prim.astype(str), "primitive")], "herringbone level 2")
    final, _ = g_t.run(level2, mode=mode)
    return initial, terminal, final.astype(np.uint8)

"""Texture grammars (§6.3.1-6.3.4): shape, tree and array grammars, kept as data.

A grammar generates a texture by rewriting; the same rules run backwards recognise it.
Three kinds, as in the book: shape grammars (:mod:`.shape`, high-level primitives, few rules),
the reptile texture's stochastic grammar on a dual graph (:mod:`.reptile`), tree grammars with
array embeddings (:mod:`.tree`, the wire braid) and array grammars (:mod:`.array`, checkerboard
and herringbone). Every grammar is a plain data structure (dicts, tuples, arrays of symbols)
that a notebook can print and a test can inspect.

Ballard & Brown §6.3.1-§6.3.4.
"""
from .shape import Element, ShapeGrammar, regular_polygon  # noqa: F401
from .hexagon import edited_honeycomb, hexagon_grammar, recognize_hexagonal  # noqa: F401
from .reptile import REPTILE_RULES, reptile, reptile_derivation  # noqa: F401
from .tree import (TreeGrammar, embed_tree, tree_size, wire_braid,  # noqa: F401
                   wire_braid_bitmaps, wire_braid_pixel_grammar, wire_braid_window_grammar)
from .array import (HERRINGBONE_BLOCK, ArrayGrammar, ArrayRule,  # noqa: F401
                    checkerboard_grammar, herringbone, herringbone_level1_grammar, oriented)

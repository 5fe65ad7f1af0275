"""Texture grammars (§6.3.1-6.3.4): exact derivations, closed forms and recognisers."""
from collections import Counter

import numpy as np
import pytest
import skimage.data
from hypothesis import given, settings, strategies as st

from cvlib import grammars as G
from cvlib.texture import tessellations


# --- shape grammar (§6.3.2, Eq. 6.1, Fig. 6.8) --------------------------------------------

def _honeycomb(region=(-1, -1, 9, 9), edge=1.0, **kw):
    shape = G.hexagon_grammar(edge).generate(region=region, **kw)
    return [e.points for e in shape if e.kind == "terminal"], shape


def test_hexagon_grammar_fills_the_region_with_a_honeycomb():
    polys, shape = _honeycomb()
    assert all(e.kind == "terminal" for e in shape)  # every marker was used up
    centres = np.array([p.mean(axis=0) for p in polys])
    # centres on the triangular lattice of spacing sqrt(3) through the start hexagon
    a = np.sqrt(3) * np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])
    b = np.sqrt(3) * np.array([0.0, 1.0])
    ij = np.linalg.solve(np.column_stack([a, b]), centres.T).T
    assert np.allclose(ij, np.round(ij), atol=1e-9)
    assert len({tuple(x) for x in np.round(ij).astype(int).tolist()}) == len(polys)
    # every lattice site whose hexagon fits in the region, counted independently
    fits = 0
    for i in range(-20, 21):
        for j in range(-20, 21):
            c = i * a + j * b
            if c[0] - 1 >= -1 - 1e-9 and c[0] + 1 <= 9 + 1e-9 and \
                    c[1] - np.sqrt(3) / 2 >= -1 - 1e-9 and c[1] + np.sqrt(3) / 2 <= 9 + 1e-9:
                fits += 1
    assert len(polys) == fits


def test_generated_hexagons_do_not_overlap_and_form_the_6_6_6_tiling():
    polys, _ = _honeycomb(region=(-6, -6, 6, 6))
    confs = tessellations.vertex_configurations(polys)
    assert set(confs.values()) == {(6, 6, 6)} and len(confs) > 20


def test_random_order_derivation_gives_the_same_honeycomb():
    a, _ = _honeycomb(region=(-5, -5, 5, 5))
    b, _ = _honeycomb(region=(-5, -5, 5, 5), order="random", seed=3)
    key = lambda ps: sorted(tuple(np.round(p.mean(axis=0), 6)) for p in ps)  # noqa: E731
    assert key(a) == key(b)


def test_recognizer_accepts_the_honeycomb_and_rejects_every_edit_of_fig_6_8b():
    polys, _ = _honeycomb()
    assert G.recognize_hexagonal(polys)
    for edit in ("pentagon", "scale", "rotate", "detach"):
        assert not G.recognize_hexagonal(G.edited_honeycomb(polys, edit)), edit
    # scale invariance: the grammar matches under similarity transforms
    assert G.recognize_hexagonal([3.0 * p + 7 for p in polys])
    assert not G.recognize_hexagonal(polys + [polys[0].copy()])  # a duplicate


def test_shape_grammar_with_a_mirror_rule():
    # A rule whose left side is a marker next to a triangle, applied to a mirrored marker.
    tri = G.Element("terminal", "tri", np.array([[0.0, 0], [1, 0], [0.5, 0.8]]))
    m = G.Element("marker", "m", np.array([[1.0, 0.0], [1.0, 0.0]]))
    moved = G.Element("terminal", "tri", np.array([[1.0, 0], [2, 0], [1.5, 0.8]]))
    rule = {"name": "step", "lhs": [m, tri], "rhs": [tri, moved]}
    start = [G.Element("terminal", "tri", np.array([[0.0, 0], [1, 0], [0.5, -0.8]])),
             G.Element("marker", "m", np.array([[1.0, 0.0], [1.0, 0.0]]))]
    out = G.ShapeGrammar(("tri",), ("m",), [rule], start).generate()
    assert len(out) == 2 and np.allclose(out[1].points[:, 1].min(), -0.8)


# --- reptile (§6.3.2, Figs. 6.9-6.10) ------------------------------------------------------

@pytest.mark.parametrize("rows", [8, 12, 16])
@pytest.mark.parametrize("lam", [0.5, 1.0, 2.0])
def test_reptile_has_one_pentagon_heptagon_pair_per_split(rows, lam):
    r = G.reptile(rows=rows, cols=16, splits=(8,), lam=lam)
    sides = np.array(r["sides"])[r["interior"]]
    assert Counter(sides.tolist()) == Counter({6: len(sides) - 2, 5: 1, 7: 1})
    assert (sides - 6).sum() == 0
    assert all(len(g) == 3 for g in r["gaps"])
    assert {len(f) for f in r["dual_faces"]} == {4}


def test_reptile_without_splits_is_the_3_6_3_6_tiling_and_its_dual_rhombille():
    r = G.reptile(rows=6, cols=8, splits=())
    confs = tessellations.vertex_configurations(r["scales"] + r["gaps"])
    assert set(confs.values()) == {(3, 6, 3, 6)}
    deg = Counter(r["dual_edges"].ravel().tolist())
    n_s = len(r["scales"])
    assert max(deg[k] for k in range(n_s)) == 6
    assert max(deg[k] for k in range(n_s, len(r["dual_nodes"]))) == 3


def test_reptile_defect_vertices_are_the_only_non_3636_ones():
    r = G.reptile(rows=8, cols=16, splits=(8,))
    confs = tessellations.vertex_configurations(r["scales"] + r["gaps"])
    counts = Counter(confs.values())
    assert counts.most_common(1)[0][0] == (3, 6, 3, 6)
    assert all(set(c) <= {3, 5, 6, 7} for c in counts)


def test_reptile_derivation_is_seeded_and_splits_grow_rows():
    a = G.reptile_derivation(8, 16, 0.2, seed=5)
    assert a == G.reptile_derivation(8, 16, 0.2, seed=5)
    assert a["history"][-1] == 8 + len(a["splits"])
    assert all(c >= 1 for c, _ in a["splits"])
    assert G.reptile_derivation(8, 16, 0.0)["splits"] == []
    steps = sum(s.count(3) for s in a["steps"])
    assert steps == len(a["splits"])


# --- tree grammars (§6.3.3, Eq. 6.2, Figs. 6.11-6.13) --------------------------------------

def _check_ranks(tree, grammar):
    label, kids = tree
    assert len(kids) in grammar.ranks[label]
    for k in kids:
        _check_ranks(k, grammar)


@settings(max_examples=20, deadline=None)
@given(rows=st.integers(2, 6), cols=st.integers(1, 6), seed=st.integers(0, 100))
def test_window_grammar_fills_the_array_with_alternating_rows(rows, cols, seed):
    # (G_w has no rule X -> A1, so every derivation has at least two rows)
    g = G.wire_braid_window_grammar()
    tree = g.derive(shape=(rows, cols))
    _check_ranks(tree, g)
    arr = G.embed_tree(tree)
    assert arr.shape == (rows, cols) and G.tree_size(tree) == rows * cols
    expected = np.array([["A1" if r % 2 == 0 else "C1"] * cols for r in range(rows)])
    assert np.array_equal(arr.astype(str), expected)
    # a stochastic derivation never overfills or collides
    arr2 = G.embed_tree(g.derive(shape=(rows, cols), seed=seed))
    assert arr2.shape[0] <= rows and arr2.shape[1] <= cols


def test_embeddings_are_transposes_of_each_other_for_binary_trees():
    g = G.wire_braid_window_grammar()
    tree = g.derive(shape=(3, 5))
    assert np.array_equal(G.embed_tree(tree, "col_spine"), G.embed_tree(tree, "row_spine").T)


def test_pixel_grammar_derives_exactly_the_two_bitmaps():
    g = G.wire_braid_pixel_grammar()
    i, j = np.mgrid[0:7, 0:7]
    A = ((i - j) % 7 <= 1).astype(int)   # "\" wire, written independently of the module
    C = ((i + j) % 7 <= 1).astype(int)   # "/" wire
    for start, bitmap in (("A1", A), ("C1", C)):
        tree = g.derive(start=start)
        _check_ranks(tree, g)
        assert np.array_equal(G.embed_tree(tree).astype(int), bitmap)


def test_wire_braid_is_the_block_arrangement_of_the_windows():
    tex, win = G.wire_braid(4, 6)
    assert tex.shape == (28, 42) and tex.dtype == np.uint8
    bm = G.wire_braid_bitmaps()
    for r in range(4):
        for c in range(6):
            assert win[r, c] == ("A1" if r % 2 == 0 else "C1")
            assert np.array_equal(tex[7 * r:7 * r + 7, 7 * c:7 * c + 7], bm[win[r, c]])


def test_embedding_rejects_collisions():
    with pytest.raises(ValueError, match="land on cell"):
        G.embed_tree(("a", (("b", (("c", ()),)), ("e", (("f", ()), ("g", ()))))))


# --- array grammars (§6.3.4, Fig. 6.14) ----------------------------------------------------

@pytest.mark.parametrize("shape,seed_pos", [((8, 8), (0, 0)), ((5, 7), (2, 3)), ((6, 4), (5, 0))])
def test_checkerboard_is_the_parity_pattern_in_every_order(shape, seed_pos):
    g = G.checkerboard_grammar()
    board = np.full(shape, "b")
    board[seed_pos] = "S"
    rows, cols = np.indices(shape)
    parity = (rows + cols - sum(seed_pos)) % 2
    results = [g.run(board, mode="parallel"), g.run(board), g.run(board, seed=1),
               g.run(board, mode="parallel", seed=2)]
    for out, _ in results:
        s = int(out[seed_pos])
        assert np.array_equal(out.astype(int), s ^ parity)
    manhattan = max(abs(r - seed_pos[0]) + abs(c - seed_pos[1])
                    for r in range(shape[0]) for c in range(shape[1]))
    assert results[0][1] == 1 + manhattan      # the S step plus one step per distance
    assert results[1][1] == shape[0] * shape[1]  # sequential: one cell per step


def test_checkerboard_matches_skimage_after_thresholding():
    board = np.full((8, 8), "b")
    board[0, 0] = "S"
    out, _ = G.checkerboard_grammar().run(board, mode="parallel")
    big = np.kron(1 - out.astype(int), np.ones((25, 25), int))
    assert np.array_equal(big.astype(bool), skimage.data.checkerboard() > 127)


def test_herringbone_initial_terminal_and_final_arrays():
    init, term, final = G.herringbone()
    assert init.shape == (4, 4) and (init == "S").sum() == 1 and init[1, 1] == "S"
    assert set(init.ravel()) == {"b", "S"}
    assert (term == "a").all()
    block = np.array([[0, 0, 1, 0], [0, 1, 0, 1], [1, 0, 0, 0]])  # printed in §6.3.4
    assert np.array_equal(final, np.tile(block, (4, 4)))
    assert np.array_equal(G.herringbone(mode="sequential")[2], final)


def test_herringbone_level1_flood_in_both_modes():
    init = np.full((4, 4), "b")
    init[1, 1] = "S"
    g = G.herringbone_level1_grammar()
    par, n_par = g.run(init, mode="parallel")
    seq, n_seq = g.run(init, mode="sequential")
    assert np.array_equal(par, seq) and n_par == 1 + 4 and n_seq == 16


def test_bad_inputs():
    with pytest.raises(ValueError, match="same shape"):
        G.ArrayRule([["a", "b"]], [["a"]])
    with pytest.raises(TypeError, match="`rules`"):
        G.ArrayGrammar([])
    with pytest.raises(ValueError, match="`mode`"):
        G.checkerboard_grammar().run(np.full((2, 2), "b"), mode="async")
    with pytest.raises(ValueError, match="`array`"):
        G.checkerboard_grammar().run(np.array("b"))
    with pytest.raises(ValueError, match="`start` must lie"):
        G.herringbone(start=(4, 0))
    with pytest.raises(ValueError, match="only 0 and 1"):
        G.herringbone(block=[[2, 0]])
    with pytest.raises(ValueError, match="not an allowed rank"):
        G.TreeGrammar(("a",), ("X",), {"a": {0}}, {"X": [("a", ("X",))]}, "X")
    with pytest.raises(ValueError, match="`start`"):
        G.TreeGrammar(("a",), ("X",), {"a": {0}}, {"X": [("a", ())]}, "Y")
    with pytest.raises(ValueError, match="max_nodes"):
        G.TreeGrammar(("a",), ("X",), {"a": {1}}, {"X": [("a", ("X",))]}, "X").derive(
            max_nodes=50)
    with pytest.raises(TypeError, match="`tree`"):
        G.embed_tree(["a", []])
    with pytest.raises(ValueError, match="`mode`"):
        G.embed_tree(("a", ()), mode="diagonal")
    with pytest.raises(ValueError, match="disjoint"):
        G.ShapeGrammar(("x",), ("x",), [{"lhs": [], "rhs": []}], [])
    with pytest.raises(ValueError, match="no marker"):
        G.ShapeGrammar(("x",), ("m",), [{"lhs": [], "rhs": []}], [])
    with pytest.raises(ValueError, match="`region`"):
        G.hexagon_grammar().generate(region=(0, 0, -1, 5))
    with pytest.raises(ValueError, match="`edit`"):
        G.edited_honeycomb([np.eye(2)], "shear")
    with pytest.raises(TypeError, match="`polys`"):
        G.recognize_hexagonal([])
    with pytest.raises(ValueError, match="`p_split`"):
        G.reptile_derivation(p_split=1.5)
    with pytest.raises(ValueError, match="split row"):
        G.reptile(rows=4, splits=[(3, 0)])
    with pytest.raises(ValueError, match="`n`"):
        G.regular_polygon(2)

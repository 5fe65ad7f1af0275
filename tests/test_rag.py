"""cvlib.regions.rag: the RAG and its dual against skimage/networkx, and Algorithm 5.5's invariants."""
from collections import Counter

import networkx as nx
import numpy as np
import pytest
import skimage.graph
import skimage.segmentation

import cvlib
from cvlib.regions import rag as G
from cvlib import regions as R
from cvlib.data.partitions import FIG_5_8_SEEDS


def fig_5_8():
    return cvlib.data.voronoi_labels(seeds=FIG_5_8_SEEDS)


def nested():
    """A region inside another (a dummy loop), a region touching the border, a T-junction."""
    lab = np.ones((16, 18), int)
    lab[4:9, 4:9] = 2
    lab[6:8, 6:8] = 3
    lab[:, 12:] = 4
    lab[10:, 12:] = 5
    return lab


PARTITIONS = [fig_5_8(), nested(), cvlib.data.voronoi_labels(shape=(48, 48), n=25, seed=3)]


def padded_rag_edges(lab):
    outv = lab.max() + 1
    rag = skimage.graph.RAG(np.pad(lab, 1, constant_values=outv), connectivity=1)
    fix = lambda x: G.OUT if x == outv else int(x)
    return {frozenset((fix(a), fix(b))) for a, b in rag.edges}


def dual_signature(d):
    edges = Counter((frozenset(r), tuple(sorted(c))) for _, _, r, c in
                    ((a, b, e["regions"], e["cracks"]) for a, b, e in d.edges(data=True)))
    nodes = {(n, d.nodes[n]["dummy"]) for n in d}
    return edges, nodes


@pytest.mark.parametrize("lab", PARTITIONS)
def test_rag_edges_equal_skimage_rag_of_the_padded_image(lab):
    g = G.region_adjacency_graph(lab)
    assert {frozenset(e) for e in g.edges} == padded_rag_edges(lab)
    assert nx.check_planarity(g)[0]
    for (i, j), n in R.common_boundaries(lab, outside=G.OUT).items():
        assert g.edges[i, j]["length"] == n
    for k in np.unique(lab):
        assert g.nodes[int(k)]["area"] == np.sum(lab == k)


@pytest.mark.parametrize("lab", PARTITIONS)
def test_dual_graph_invariants(lab):
    d = G.dual_graph(lab)
    multi = G.region_adjacency_graph(lab, multigraph=True)
    assert d.number_of_edges() == multi.number_of_edges()          # one arc per segment
    for n in d:
        assert d.nodes[n]["dummy"] or d.degree(n) >= 3
        if d.nodes[n]["dummy"]:
            assert d.degree(n) == 2 and d.number_of_edges(n, n) == 1
    F = len(np.unique(lab)) + 1                                     # regions and OUT
    C = nx.number_connected_components(d)
    assert d.number_of_nodes() - d.number_of_edges() + F == 1 + C   # Euler
    outv = lab.max() + 1
    sub = skimage.segmentation.find_boundaries(np.pad(lab, 1, constant_values=outv),
                                               mode="subpixel")
    crack = np.zeros(sub.shape, bool)
    crack[0::2, 1::2] = crack[1::2, 0::2] = True
    assert sum(len(c) for _, _, c in d.edges(data="cracks")) == np.sum(sub & crack)
    for _, _, e in d.edges(data=True):                             # chains are connected
        c = e["cracks"]
        assert all(set(a) & set(b) for a, b in zip(c, c[1:]))


def test_diagonal_touch_is_not_an_edge():
    lab = np.array([[1, 2], [2, 1]])
    g = G.region_adjacency_graph(lab, outside=None)
    assert set(map(frozenset, g.edges)) == {frozenset((1, 2))}
    assert g.edges[1, 2]["segments"] == 4
    diag = np.array([[1, 3], [2, 1]])
    g = G.region_adjacency_graph(diag, outside=None)
    rag2 = skimage.graph.RAG(diag, connectivity=2)
    assert not g.has_edge(2, 3) and rag2.has_edge(2, 3)


def test_weak_attribute_matches_weak_counts():
    from cvlib.regions import weak_counts
    lab = fig_5_8()
    f = np.random.default_rng(0).random(lab.shape)
    g = G.region_adjacency_graph(lab, f=f, T1=0.3)
    for (i, j), n in weak_counts(f, lab, 0.3).items():
        assert g.edges[i, j]["weak"] == n
    m = G.region_adjacency_graph(lab, multigraph=True, f=f, T1=0.3)
    for i, j in weak_counts(f, lab, 0.3):
        assert sum(d["weak"] for d in m.get_edge_data(i, j).values()) == g.edges[i, j]["weak"]


@pytest.mark.parametrize("lab, seed", [(fig_5_8(), 0), (nested(), 1),
                                       (cvlib.data.voronoi_labels(shape=(48, 48), n=25, seed=3), 2)])
def test_algorithm_5_5_keeps_both_graphs_equal_to_a_rebuild(lab, seed):
    rng = np.random.default_rng(seed)
    graphs = G.RegionGraphs(lab)
    for _ in range(5):
        pairs = [e for e in graphs.rag.edges if G.OUT not in e]
        if not pairs:
            break
        i, j = sorted(pairs[rng.integers(len(pairs))])
        before = graphs.rag.copy()
        graphs.merge(i, j)
        current = graphs.labels()
        rebuilt = G.RegionGraphs(current)
        assert dual_signature(graphs.dual) == dual_signature(rebuilt.dual)
        assert {frozenset(e) for e in graphs.rag.edges} == padded_rag_edges(current)
        contracted = nx.contracted_nodes(before, i, j, self_loops=False)
        assert {frozenset(e) for e in contracted.edges} == {frozenset(e) for e in graphs.rag.edges}
        for a, b, attrs in rebuilt.rag.edges(data=True):
            assert graphs.rag.edges[a, b]["length"] == attrs["length"]
            assert graphs.rag.edges[a, b]["segments"] == attrs["segments"]
        for n in rebuilt.rag:
            if n != G.OUT:
                assert graphs.rag.nodes[n]["area"] == rebuilt.rag.nodes[n]["area"]
                assert np.allclose(graphs.rag.nodes[n]["centroid"], rebuilt.rag.nodes[n]["centroid"])


def test_merging_around_a_hole_leaves_a_dummy_loop():
    lab = nested()
    graphs = G.RegionGraphs(lab)
    graphs.merge(2, 3)                   # the inner square joins its frame: the loop disappears
    assert not any(graphs.dual.nodes[n]["dummy"] for n in graphs.dual if n == (6, 6))
    graphs.merge(1, 4)                   # region 2 is now an island: its junctions go
    dummies = [n for n in graphs.dual if graphs.dual.nodes[n]["dummy"]]
    assert dummies == [(4, 4)]
    assert dual_signature(graphs.dual) == dual_signature(G.dual_graph(graphs.labels()))
    assert graphs.log[-1]["removed"] and graphs.log[-1]["deleted"]


def test_junction_degrees():
    assert G.junction_degrees(np.array([[1, 2], [3, 4]]).repeat(4, 0).repeat(4, 1)) == \
        Counter({4: 1})
    t = np.ones((8, 8), int)
    t[4:, :4] = 2
    t[4:, 4:] = 3
    assert G.junction_degrees(t) == Counter({3: 1})
    assert G.junction_degrees(t, interior_only=False) == Counter({3: 4})
    total3 = total = 0
    for seed in range(5):
        sites = np.random.default_rng(seed).random((30, 2)) * (96, 96)
        c = G.junction_degrees(cvlib.data.voronoi_labels(shape=(96, 96), seeds=sites))
        total3 += c[3]
        total += c[3] + c[4]
    assert total3 / total >= 0.9


def test_volume_adjacency_matches_skimage():
    rng = np.random.default_rng(0)
    vol = np.kron(rng.permutation(27).reshape(3, 3, 3) + 1, np.ones((3, 3, 3), int))
    g = G.region_adjacency_graph(vol, outside=None)
    ref = skimage.graph.RAG(vol, connectivity=1)
    assert {frozenset(e) for e in g.edges} == {frozenset(map(int, e)) for e in ref.edges}
    assert all(d["length"] == 9 for _, _, d in g.edges(data=True))


def test_bad_input():
    with pytest.raises(ValueError, match="`outside` must not be a label"):
        G.region_adjacency_graph([[1, -1]])
    with pytest.raises(ValueError, match="`multigraph` needs 2-D"):
        G.region_adjacency_graph(np.ones((2, 2, 2), int), multigraph=True)
    with pytest.raises(TypeError, match="`labels`"):
        G.dual_graph([[0.5]])
    with pytest.raises(ValueError, match="`labels` must be 2-D"):
        G.junction_degrees(np.ones((2, 2, 2), int))
    with pytest.raises(ValueError, match="`f` and `labels` must have the same shape"):
        G.region_adjacency_graph([[1, 2]], f=np.ones((2, 2)), T1=1)
    graphs = G.RegionGraphs([[1, 2, 3]])
    with pytest.raises(ValueError, match="`i` and `j` must be adjacent"):
        graphs.merge(1, 3)
    with pytest.raises(ValueError, match="`j` must be a region label"):
        graphs.merge(1, -1)
    with pytest.raises(ValueError, match="`i` must be a region label"):
        graphs.merge(7, 1)

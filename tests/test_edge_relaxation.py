"""Edge relaxation, Algorithm 3.1 with Table 3.1 (§3.3.5): the book's examples, exact histories,
a brute-force neighbourhood check and gap filling on a scene with known boundaries."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import cvlib
from cvlib.edges import relaxation as er
from cvlib import edges


def test_book_vertex_examples():
    assert er.vertex_type(0.25, 0.01, 0.01) == 1
    assert er.vertex_type(0.01, 0.001, 0.001, q=0.1) == 0
    assert er.vertex_type(1, 1, 1) == 3 and er.vertex_type(0.9, 0.8, 0.01) == 2
    assert er.vertex_type(0.01, 0.25, 0.01) == 1              # order does not matter
    assert np.array_equal(er.vertex_type(np.array([0.25, 1.0]), 0.01, np.array([0.01, 1.0])),
                          [1, 2])


@settings(max_examples=60, deadline=None)
@given(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1), st.floats(0.01, 0.5))
def test_vertex_type_counts_the_strong_cracks(a, b, c, q):
    t = er.vertex_type(a, b, c, q)
    x = sorted([a, b, c], reverse=True)
    m = max(x[0], q)
    conf = [(m - x[0]) * (m - x[1]) * (m - x[2]), x[0] * (m - x[1]) * (m - x[2]),
            x[0] * x[1] * (m - x[2]), x[0] * x[1] * x[2]]
    assert conf[t] == max(conf) and all(conf[j] < conf[t] for j in range(t))


def test_table_3_1_is_symmetric_and_complete():
    assert np.array_equal(er.UPDATE, er.UPDATE.T)
    pairs = {p for v in er.TABLE_3_1.values() for p in v}
    assert pairs == {(i, j) for i in range(4) for j in range(i, 4)}
    assert er.UPDATE[0, 0] == -1 and er.UPDATE[1, 1] == 1 and er.UPDATE[2, 3] == 0


def test_neighbourhoods_equal_a_brute_force_search():
    rng = np.random.default_rng(1)
    H, W = 5, 6
    Hc, Vc = rng.random((H - 1, W)), rng.random((H, W - 1))
    ends = {("h", r, c): ((r + 1, c), (r + 1, c + 1)) for r in range(H - 1) for c in range(W)}
    ends.update({("v", r, c): ((r, c + 1), (r + 1, c + 1)) for r in range(H) for c in range(W - 1)})
    value = lambda k: (Hc if k[0] == "h" else Vc)[k[1], k[2]]
    h_ends, v_ends = er.vertex_neighbours(Hc, Vc)
    for k, (p, q) in ends.items():
        arr = h_ends if k[0] == "h" else v_ends
        for e, vert in enumerate((p, q)):
            others = [value(j) for j, pq in ends.items() if j != k and vert in pq]
            expected = sorted(others + [0.0] * (3 - len(others)))
            assert np.allclose(sorted(arr[e, :, k[1], k[2]]), expected)


def test_gap_in_a_strong_run_fills_in_five_iterations():
    Hc, Vc = np.zeros((3, 9)), np.zeros((4, 8))
    Hc[1] = 1.0
    Hc[1, 4] = 0.15
    outH, outV, hist = er.relax(cracks=(Hc, Vc), return_history=True)
    assert np.allclose([h[1, 4] for h, _ in hist], [0.15, 0.35, 0.55, 0.75, 0.95, 1.0])
    assert np.all(outH[1] == 1.0) and np.all(outV == 0)


def test_isolated_crack_dies_in_two_iterations_and_stops_early():
    Hc, Vc = np.zeros((4, 6)), np.zeros((5, 5))
    Hc[1, 2] = 0.3
    outH, _, hist = er.relax(cracks=(Hc, Vc), n_iter=10, return_history=True)
    assert np.allclose([h[1, 2] for h, _ in hist], [0.3, 0.1, 0.0])   # converged: stopped
    assert np.all(outH == 0)


def test_relaxation_closes_gaps_on_the_blocks_scene():
    d = cvlib.data.relaxation_blocks()
    tH, tV = edges.crack_edges(d["labels"])
    truth = np.concatenate([tH.ravel() > 0, tV.ravel() > 0])
    detected = lambda H, V: np.concatenate([(H > 0.25).ravel(), (V > 0.25).ravel()])
    H0, V0, hist = er.relax(d["image"], return_history=True)
    before = detected(*hist[0])
    after = detected(H0, V0)
    assert (before & truth).sum() < 0.8 * truth.sum()        # weak edges broken up ...
    assert (after & truth).sum() == truth.sum()              # ... and closed
    assert (after & ~truth).sum() <= 5


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 10_000))
def test_confidences_stay_in_unit_interval(seed):
    f = np.random.default_rng(seed).random((8, 9))
    H, V = er.relax(f, n_iter=3)
    assert H.min() >= 0 and H.max() <= 1 and V.min() >= 0 and V.max() <= 1


def test_thin_cracks_keeps_one_crack_across_a_blurred_edge():
    f = np.tile([0.0, 0.0, 0.3, 0.7, 1.0, 1.0], (4, 1))
    Hc, Vc = er.thin_cracks(*edges.crack_edges(f))
    assert np.array_equal(np.flatnonzero(Vc[0]), [2])


def test_bad_input():
    with pytest.raises(ValueError, match="exactly one of `f`"):
        er.relax()
    with pytest.raises(TypeError, match="`cracks` must be a pair"):
        er.relax(cracks=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="must come from one image"):
        er.relax(cracks=(np.zeros((2, 3)), np.zeros((2, 3))))
    with pytest.raises(ValueError, match="confidences in \\[0, 1\\]"):
        er.relax(cracks=(np.full((2, 3), 2.0), np.zeros((3, 2))))
    with pytest.raises(ValueError, match="`delta` must be in"):
        er.relax(np.zeros((4, 4)), delta=2)
    with pytest.raises(ValueError, match="`q` must be in"):
        er.vertex_type(0.1, 0.1, 0.1, q=-1)
    with pytest.raises(ValueError, match="`n_iter` must be >= 0"):
        er.relax(np.zeros((4, 4)), n_iter=-1)
    with pytest.raises(TypeError, match="`return_history`"):
        er.relax(np.zeros((4, 4)), return_history="yes")
    with pytest.raises(ValueError, match="must come from one image"):
        er.vertex_neighbours(np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`Hc` must be 2-D"):
        er.edge_types(np.zeros(3), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="`delta` must be in"):
        er.relax_step(np.zeros((2, 3)), np.zeros((3, 2)), delta=-0.1)
    with pytest.raises(TypeError, match="`Vc` must be an array"):
        er.thin_cracks(np.zeros((2, 3)), None)
    with pytest.raises(TypeError, match="`a` must be an array"):
        er.vertex_confidences("a", 0, 0)

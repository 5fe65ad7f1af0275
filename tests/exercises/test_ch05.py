"""Hidden tests of the Chapter 5 exercises (graded against ``impl.ch05``)."""
import networkx as nx
import numpy as np
import pytest
import scipy.ndimage as ndi
import skimage.filters
import skimage.graph
from _expect import array, close, equal, number, reference, is_seq, fail
from scipy.optimize import minimize_scalar
from scipy.stats import norm
from skimage.data import binary_blobs

import cvlib

# --- helpers (independent of the student's code) ---------------------------------------------


def _bijective(a, b):
    a, b = np.ravel(a), np.ravel(b)
    if a.size and min(a.min(), b.min()) >= 0 and max(a.max(), b.max()) < 2 ** 31:  # one int64
        pairs = np.unique((a.astype(np.int64) << 32) | b.astype(np.int64))
    else:
        pairs = np.unique(np.stack([a, b], 1), axis=0)
    return len(pairs) == len(np.unique(a)) == len(np.unique(b))


def _partition_check(got, ref, case):
    got = array(got, case, shape=ref.shape, dtype_kind="iu")
    if not _bijective(got, ref):
        fail(f"{case}: the labels do not describe the expected regions (two regions "
                    "share a label, or one region has several)")
    if np.any((got == 0) != (ref == 0)):
        fail(f"{case}: background pixels must be 0 and blob pixels non-zero")


def _perimeters(lab):
    p = np.pad(lab, 1, constant_values=lab.min() - 1)
    out = {int(k): 0 for k in np.unique(lab)}
    for a, b in ((p[:, :-1], p[:, 1:]), (p[:-1], p[1:])):
        for x, y in zip(a[a != b].tolist(), b[a != b].tolist()):
            for z in (x, y):
                if z in out:
                    out[z] += 1
    return out


def _pairs(lab, f=None, T1=None):
    common, weak = {}, {}
    for a, b, d in ((lab[:, :-1], lab[:, 1:], None if f is None else np.abs(np.diff(f, axis=1))),
                    (lab[:-1], lab[1:], None if f is None else np.abs(np.diff(f, axis=0)))):
        m = a != b
        dm = None if d is None else d[m]
        for k, (x, y) in enumerate(zip(a[m].tolist(), b[m].tolist())):
            key = (min(x, y), max(x, y))
            common[key] = common.get(key, 0) + 1
            if f is not None:
                weak[key] = weak.get(key, 0) + int(dm[k] < T1)
    return common, weak


def _dict(value, case):
    if not isinstance(value, dict):
        fail(f"{case}: expected a dict, got {type(value).__name__}")
    return {(tuple(int(x) for x in k) if is_seq(k) else int(k)): v
            for k, v in value.items()}


U_MASK = np.array([[1, 0, 0, 1, 0, 1],
                   [1, 0, 0, 1, 0, 0],
                   [1, 1, 1, 1, 0, 1]])


# --- Exercise 5.1 ---------------------------------------------------------------------------

@reference
def _blobs(k):
    mask = binary_blobs(64, rng=k)
    return mask, ndi.label(mask)[0]


@pytest.mark.points(3)
def test_ex5_1_blob_labels_equal_connected_components(impl):
    # the six of binary_blobs(64, rng=0..19) whose first scan records the most equivalences
    # (64 to 76 pairs each; 40 to 76 over the twenty)
    for k in (5, 6, 10, 11, 13, 17):
        mask, ref = _blobs(k)
        _partition_check(impl.ch05.blob_labels(mask.astype(int)), ref,
                         f"blob_labels on binary_blobs(64, rng={k})")


@pytest.mark.points(2)
def test_ex5_1_first_pass_colours_a_u_twice(impl):
    got = impl.ch05.blob_first_pass(U_MASK)
    if not (is_seq(got) and len(got) == 2):
        fail("blob_first_pass must return (provisional, equivalences)")
    prov = array(got[0], "blob_first_pass(U) provisional colours", shape=U_MASK.shape,
                 dtype_kind="iu")
    if np.any((prov > 0) != (U_MASK > 0)):
        fail("blob_first_pass(U): every 1-pixel, and only those, must get a colour")
    u = ndi.label(U_MASK)[0] == 1
    colours = set(np.unique(prov[u]).tolist())
    equal(len(colours), 2, "blob_first_pass(U): number of first-scan colours inside the U")
    recorded = {frozenset(map(int, p)) for p in got[1]}
    if frozenset(colours) not in recorded:
        fail("blob_first_pass(U): the two colours of the U must be recorded as "
                    "equivalent")


def _first_pass_reference(mask):
    """The corrected Algorithm 5.1 first scan, as the docstring states it."""
    colour = np.zeros(mask.shape, int)
    pairs, k = [], 1
    for r in range(mask.shape[0]):
        for c in range(mask.shape[1]):
            if not mask[r, c]:
                continue
            left = colour[r, c - 1] if c else 0
            up = colour[r - 1, c] if r else 0
            if left and up:
                colour[r, c] = left
                if left != up:
                    pairs.append((left, up))
            elif left or up:
                colour[r, c] = left or up
            else:
                colour[r, c], k = k, k + 1
    return colour, pairs


@pytest.mark.points(2)
def test_ex5_1_first_pass_at_ordinary_inputs(impl):
    for seed in range(3):
        mask = np.random.default_rng(51 + seed).random((9, 13)) < 0.55
        got = impl.ch05.blob_first_pass(mask.astype(int))
        case = f"blob_first_pass on a random 9 x 13 mask (seed {seed})"
        if not (is_seq(got) and len(got) == 2):
            fail(f"{case}: expected (provisional, equivalences)")
        colour, pairs = _first_pass_reference(mask)
        close(array(got[0], case + ", provisional colours", shape=mask.shape, dtype_kind="iu",
                    why="integer colours"), colour, case + ", provisional colours", rtol=0)
        # repeated pairs may be recorded once or every time; the order is the scan's
        got_pairs = [tuple(int(v) for v in p) for p in got[1]]
        if list(dict.fromkeys(got_pairs)) != list(dict.fromkeys(pairs)):
            fail(f"{case}: the equivalent pairs (colour of x_L, colour of x_U), in scan "
                        "order, are not the expected ones")


@pytest.mark.points(2)
def test_ex5_1_resolve_at_ordinary_inputs(impl):
    rng = np.random.default_rng(510)
    for trial in range(3):
        n = 30
        # every colour 1..n occurs (as after a real first scan), with background 0 between
        prov = rng.permutation(np.r_[np.arange(1, n + 1), np.arange(1, n + 1), np.zeros(20, int)])
        prov = prov.reshape(8, 10)
        pairs = [tuple(int(v) for v in rng.choice(np.arange(1, n + 1), 2, replace=False))
                 for _ in range(18)]
        G = nx.Graph()
        G.add_nodes_from(range(1, n + 1))
        G.add_edges_from(pairs)
        cls = {v: k + 1 for k, comp in enumerate(nx.connected_components(G)) for v in comp}
        ref = np.vectorize(lambda v: cls.get(v, 0))(prov)
        _partition_check(impl.ch05.resolve_equivalences(prov.copy(), list(pairs)), ref,
                         f"resolve_equivalences of random colours and 18 random pairs "
                         f"(trial {trial})")
        got = np.asarray(impl.ch05.resolve_equivalences(prov.copy(), list(pairs)))
        equal(int(got.max()), len({cls[v] for v in np.unique(prov) if v}),
              f"resolve_equivalences (trial {trial}): the labels must be numbered 1..K")


@pytest.mark.points(2)
def test_ex5_1_resolve_follows_chains_of_equivalences(impl):
    prov = np.array([[1, 0, 2, 0, 3, 0, 4], [5, 0, 6, 0, 7, 0, 8]])
    got = impl.ch05.resolve_equivalences(prov, [(2, 1), (3, 2), (7, 8), (5, 6)])
    ref = np.array([[1, 0, 1, 0, 1, 0, 2], [3, 0, 3, 0, 4, 0, 4]])
    _partition_check(got, ref, "resolve_equivalences with chains 1~2~3, 7~8, 5~6")


@pytest.mark.points(1)
def test_ex5_1_passes_needed(impl):
    equal(int(number(impl.ch05.passes_needed(), "passes_needed()")), 2, "passes_needed()")


# --- Exercise 5.2 ---------------------------------------------------------------------------

def _voronoi(seed):
    return cvlib.data.voronoi_labels(shape=(64, 64), n=25, seed=seed)


def _island():
    lab = np.ones((40, 40), int)
    lab[12:20, 15:25] = 2
    lab[:, 30:] = 3
    return lab


@reference
def _crack_case(seed):
    """Voronoi partition `seed`, a random image on it, and its perimeters, common boundaries and
    (non-zero) weak counts by brute force, as sorted (key, value) tuples: once per process."""
    lab = _voronoi(seed)
    f = np.random.default_rng(seed).random(lab.shape)
    common, weak = _pairs(lab, f, 0.5)
    return (lab, f, tuple(sorted(_perimeters(lab).items())), tuple(sorted(common.items())),
            tuple(sorted((k, v) for k, v in weak.items() if v)))


@pytest.mark.points(3)
def test_ex5_2_crack_statistics(impl):
    for seed in range(4):
        lab, f, perimeters, common, weak = _crack_case(seed)
        got = impl.ch05.crack_statistics(lab.copy(), f.copy(), 0.5)
        if not isinstance(got, dict) or not {"perimeters", "common", "weak"} <= set(got):
            fail("crack_statistics must return a dict with 'perimeters', 'common' and "
                        "'weak'")
        case = f"crack_statistics on a Voronoi partition (seed {seed})"
        equal(_dict(got["perimeters"], case), dict(perimeters), case + ", perimeters")
        equal(_dict(got["common"], case), dict(common), case + ", common boundaries")
        equal({k: v for k, v in _dict(got["weak"], case).items() if v}, dict(weak),
              case + ", weak counts")


@reference
def _merge_cases(n=16):
    """(P_i, P_j, I, the merged region's perimeter counted by brute force) for n pairs of the
    Voronoi partition spread over I, and every pair of the island (a region inside another).
    The identity is a closed form in three numbers: more pairs add only sandbox round trips."""
    cases = []
    for lab, spread in ((_voronoi(7), True), (_island(), False)):
        P = _perimeters(lab)
        pairs = sorted(_pairs(lab)[0].items(), key=lambda kv: (kv[1], kv[0]))
        if spread and len(pairs) > n:
            pairs = [pairs[k] for k in np.linspace(0, len(pairs) - 1, n).round().astype(int)]
        for (i, j), I in pairs:
            cases.append((P[i], P[j], I, _perimeters(np.where(lab == j, i, lab))[i]))
    return tuple(cases)


@pytest.mark.points(2)
def test_ex5_2_merged_perimeter_identity(impl):
    checked = 0
    for Pi, Pj, I, merged in _merge_cases():
        close(impl.ch05.merged_perimeter(Pi, Pj, I), merged,
              f"merged_perimeter({Pi}, {Pj}, {I})", rtol=0, atol=1e-9)
        checked += 1
    assert checked > 0


@reference
def _phagocyte_cases():
    """(I, P_i, P_j, T2) for every pair with weak cracks: the tightest T2 allowing the merge."""
    cases = []
    for lab in [_voronoi(s) for s in range(6)] + [_island()]:
        f = np.random.default_rng(1).random(lab.shape)
        P = _perimeters(lab)
        common, weak = _pairs(lab, f, 0.5)
        if lab.max() == 3:
            weak = common                        # the island: every crack weak, W = I = P_min
        for (i, j), I in common.items():
            W = weak[(i, j)]
            if W == 0:
                continue
            cases.append((I, P[i], P[j], W / min(P[i], P[j])))
    return tuple(cases)


@reference
def _phagocyte_spread(n=24):
    """n of the cases evenly spread in T2 (on both sides of 1/2), plus those with the smallest
    and largest I and P_max. The bound is a closed form in three numbers, so the other cases add
    no power, only a sandbox round trip each (335 calls before)."""
    cases = sorted(_phagocyte_cases(), key=lambda c: (c[3], c[0], max(c[1], c[2])))
    keep = set(np.linspace(0, len(cases) - 1, n).round().astype(int).tolist())
    for key in (lambda c: c[0], lambda c: max(c[1], c[2])):
        values = [key(c) for c in cases]
        keep |= {int(np.argmin(values)), int(np.argmax(values))}
    return tuple(cases[k] for k in sorted(keep))


@pytest.mark.points(3)
def test_ex5_2_phagocyte_bound(impl):
    checked = 0
    for I, Pi, Pj, T2 in _phagocyte_spread():
        p_max = max(Pi, Pj)
        bound = number(impl.ch05.phagocyte_bound(I, p_max, T2),
                       f"phagocyte_bound({I}, {p_max}, {T2:.4g})")
        close(bound, p_max + I * (1 / T2 - 2), f"phagocyte_bound({I}, {p_max}, {T2:.4g})",
              rtol=1e-9)
        assert Pi + Pj - 2 * I <= bound + 1e-9
        checked += 1
    assert checked > 0


@pytest.mark.points(1)
def test_ex5_2_critical_T2(impl):
    close(impl.ch05.critical_T2(), 0.5, "critical_T2()", rtol=0, atol=1e-12)


# --- Exercise 5.3 ---------------------------------------------------------------------------

def _modes(impl, hist, case, **kw):
    got = impl.ch05.histogram_modes(hist, **kw)
    if not (is_seq(got) and len(got) == 2):
        fail(f"{case}: histogram_modes must return (peaks, valleys)")
    return (np.asarray(array(got[0], case + " peaks", dtype_kind="iuf"), int).ravel(),
            np.asarray(array(got[1], case + " valleys", dtype_kind="iuf"), int).ravel())


def _mixture(n, w, m, s, seed=0):
    rng = np.random.default_rng(seed)
    k = rng.choice(len(w), n, p=w)
    return rng.normal(np.take(m, k), np.take(s, k))


@pytest.mark.points(3)
def test_ex5_3_three_modes(impl):
    w, m, s = [0.3, 0.4, 0.3], [50, 120, 200], [10, 15, 12]
    hist, _ = np.histogram(_mixture(100_000, w, m, s), 256, (0, 256))
    peaks, valleys = _modes(impl, hist, "three-normal histogram")
    equal(len(peaks), 3, "three-normal histogram: number of peaks")
    if np.any(np.abs(np.sort(peaks) - m) > 3):
        fail("three-normal histogram: a peak is more than 3 bins from its mode")
    density = lambda t: sum(a * norm.pdf(t, b, c) for a, b, c in zip(w, m, s))
    minima = [minimize_scalar(density, bounds=b, method="bounded").x
              for b in ((50, 120), (120, 200))]
    equal(len(valleys), 2, "three-normal histogram: number of valleys")
    if np.any(np.abs(np.sort(valleys) + 0.5 - minima) > 4):
        fail("three-normal histogram: a valley is more than 4 bins from the density's "
                    "minimum")


@pytest.mark.points(2)
def test_ex5_3_one_and_two_modes(impl):
    hist, _ = np.histogram(np.random.default_rng(0).normal(128, 20, 100_000), 256, (0, 256))
    peaks, valleys = _modes(impl, hist, "one normal")
    equal((len(peaks), len(valleys)), (1, 0), "one normal: (peaks, valleys)")
    x = np.clip(_mixture(200_000, [0.4, 0.6], [80, 160], [12, 20]), 0, 255)
    hist, edges = np.histogram(x, 256, (0, 256))
    centers = (edges[:-1] + edges[1:]) / 2
    peaks, valleys = _modes(impl, hist, "two normals")
    equal(len(valleys), 1, "two normals: number of valleys")
    ref = skimage.filters.threshold_minimum(hist=(hist, centers))
    if abs(centers[valleys[0]] - ref) > 3:
        fail("two normals: the valley is more than 3 bins from the histogram minimum")


@pytest.mark.points(1)
def test_ex5_3_flat_histogram(impl):
    peaks, valleys = _modes(impl, np.full(256, 100), "constant histogram")
    equal((len(peaks), len(valleys)), (0, 0), "constant histogram: (peaks, valleys)")
    peaks, valleys = _modes(impl, np.r_[np.full(100, 7.0), 9.0, np.full(100, 7.0)],
                            "a constant histogram with one higher bin", smooth_sigma=0)
    equal((peaks.tolist(), valleys.tolist()), ([100], []),
          "a constant histogram with one higher bin, no smoothing: (peaks, valleys)")


def _bumpy(seed, n=120):
    rng = np.random.default_rng(seed)
    x = np.arange(n)
    h = sum(rng.uniform(200, 1000) * np.exp(-0.5 * ((x - c) / rng.uniform(2, 6)) ** 2)
            for c in rng.uniform(15, n - 15, int(rng.integers(3, 7))))
    ramp = np.minimum(1.0, np.minimum(x, n - 1 - x) / 10.0)    # no mode at either end
    return (h + rng.uniform(0, 30, n)) * ramp


def _same_bins(got, ref, case):
    """The same bins, in order: the count first, then the bins as an array (exactly: bin
    indices), so that a message can say the bins are off by a constant."""
    equal(len(got), len(ref), case + " (how many)")
    close(np.asarray(got, float), np.asarray(ref, float), case, rtol=0.0, atol=0.0)


@pytest.mark.points(2)
def test_ex5_3_peaks_and_valleys_at_ordinary_inputs(impl):
    """Random bumpy histograms, against scipy's prominence (the same definition)."""
    from scipy.signal import find_peaks
    for seed in range(4):
        h = _bumpy(seed)
        for prom in (0.02, 0.1):
            case = f"a random histogram of 120 bins, no smoothing, min_prominence={prom}"
            peaks, valleys = _modes(impl, h.copy(), case, smooth_sigma=0, min_prominence=prom)
            ref = find_peaks(h, prominence=prom * h.max())[0]
            _same_bins(peaks, ref, case + ": the peaks")
            ref_v = [int(a + np.argmin(h[a:b + 1])) for a, b in zip(ref[:-1], ref[1:])]
            _same_bins(valleys, ref_v, case + ": the valleys")
    # smoothed: scipy's Gaussian (truncated at 4 sigma, the ends extended) then its prominence;
    # these scenes give the same peaks and valleys for a truncation of 3 to 8 sigma and any
    # border rule, and others when sigma is off by a factor sqrt(2), when the kernel is off
    # centre by half a bin, or (sigma 1) without smoothing
    for seed, sigma in ((9, 2.5), (8, 4.0), (13, 4.0), (18, 4.0), (2, 1.0)):
        h = _bumpy(seed)
        s = ndi.gaussian_filter1d(h, sigma, mode="nearest", truncate=4.0)
        ref = find_peaks(s, prominence=0.05 * s.max())[0]
        case = f"a random histogram smoothed with sigma {sigma}"
        peaks, valleys = _modes(impl, h.copy(), case, smooth_sigma=sigma, min_prominence=0.05)
        _same_bins(peaks, ref, case + ": the peaks")
        ref_v = [int(a + np.argmin(s[a:b + 1])) for a, b in zip(ref[:-1], ref[1:])]
        _same_bins(valleys, ref_v, case + ": the valleys")


def _counts(seed):
    """Integer bin counts (so with plateaus) of a few normals and an exponential falling from
    bin 0, the values clipped into the range: modes at the ends as well as inside."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(30, 60))
    parts = [rng.normal(rng.uniform(0, n), rng.uniform(1, 5), int(rng.integers(30, 200)))
             for _ in range(int(rng.integers(2, 5)))]
    parts.append(rng.exponential(rng.uniform(2, 6), int(rng.integers(0, 150))))
    return np.histogram(np.clip(np.concatenate(parts), 0, n - 0.5), n, (0, n))[0]


def _plateaus(h, prom, ends):
    """The peaks of `h` by scipy's prominence (at least prom * max), as (first, last) bin of
    each peak's plateau. ends: the first and last bins may be peaks, beyond them the histogram
    continues at its minimum (a padding of the minimum)."""
    from scipy.signal import find_peaks
    shift = 1 if ends else 0
    x = np.pad(h, shift, constant_values=h.min())
    _, p = find_peaks(x, prominence=prom * h.max(), plateau_size=1)
    return list(zip((p["left_edges"] - shift).tolist(), (p["right_edges"] - shift).tolist()))


@pytest.mark.points(2)
def test_ex5_3_counts_with_plateaus_and_modes_at_the_ends(impl):
    """Random integer histograms without smoothing: flat peaks (any bin of the plateau is
    accepted), modes in the first and last bins, min_prominence 0 (every local maximum) and
    above. Where the higher ground lies beyond an end, two readings of the prominence are
    accepted: the side gives no base (the minimum beyond the end), or its base is the lowest bin
    up to the end (scipy's); a mode in an end bin has no base on the outer side in both."""
    for counts, prom, name, floor_reading, scipy_reading in _plateau_cases():
        h = counts.astype(float)
        case = f"{name}, no smoothing, min_prominence={prom}"
        peaks, valleys = _modes(impl, counts.copy(), case, smooth_sigma=0, min_prominence=prom)
        if not (_on_plateaus(peaks, floor_reading) or _on_plateaus(peaks, scipy_reading)):
            fail(case + ": the peaks (ascending, one bin of each flat top) are not right")
        equal(len(valleys), max(len(peaks) - 1, 0), case + ": number of valleys")
        for p, q, v in zip(peaks[:-1], peaks[1:], valleys):
            if not (p <= v <= q and h[v] == h[p:q + 1].min()):
                fail(case + ": a valley is not a lowest bin between its two peaks")


@reference
def _plateau_cases():
    """(counts, min_prominence, name, the floor reading's plateaus, scipy's) of the test above:
    built once per grading process."""
    cases = [(_counts(seed), prom, f"random bin counts of {len(_counts(seed))} bins (seed "
              f"{seed})") for seed in range(12) for prom in (0.0, 0.05, 0.2)]
    # made by hand: the two readings differ at two peaks, one beyond each end; a flat mode in
    # the last bins; counts of 0 and 1 only
    cases += [(np.array([5, 9, 1, 0, 2, 14, 3, 1, 10, 7, 6, 6]), 0.5, "a histogram of 12 bins"),
              (np.array([0, 2, 5, 3, 1, 4, 8, 8]), 0.1, "a histogram of 8 bins"),
              (np.r_[np.zeros(20, int), 1, np.zeros(10, int), 1, 1, np.zeros(15, int)], 0.02,
               "a histogram of 48 bins")]
    out = []
    for counts, prom, name in cases:
        h = counts.astype(float)
        floor_reading = _plateaus(h, prom, True)
        at_ends = [(a, b) for a, b in floor_reading if a == 0 or b == len(h) - 1]
        scipy_reading = sorted(set(_plateaus(h, prom, False)) | set(at_ends))
        out.append((counts, prom, name, tuple(floor_reading), tuple(scipy_reading)))
    return tuple(out)


def _on_plateaus(peaks, plateaus):
    """One peak on each plateau (first, last), in order."""
    return len(peaks) == len(plateaus) and all(
        a <= p <= b for p, (a, b) in zip(peaks.tolist(), plateaus))


# --- Exercise 5.4 ---------------------------------------------------------------------------

def _rag_sets(lab):
    g = skimage.graph.RAG(lab, connectivity=1)
    return {int(n): {int(m) for m in g[n]} for n in g.nodes}


@reference
def _voronoi_neighbours(seed):
    """Voronoi partition `seed` and its regions' neighbours from scikit-image's RAG (once)."""
    lab = _voronoi(seed)
    return lab, tuple(sorted((k, frozenset(v)) for k, v in _rag_sets(lab).items()))


@pytest.mark.points(1)
def test_ex5_4_neighbour_lists(impl):
    lab, neighbours = _voronoi_neighbours(0)
    got = _dict(impl.ch05.neighbour_lists(lab.copy()), "neighbour_lists")
    equal({k: set(map(int, v)) for k, v in got.items()}, {k: set(v) for k, v in neighbours},
          "neighbour_lists on a Voronoi partition")


def _frozen_sets(sets):
    return {int(k): frozenset(int(x) for x in v) for k, v in sets.items()}


@reference
def _fifteen_merges():
    """The 15 random merges of the Voronoi partition 0: (i, j, degree, neighbour sets from the
    merged image's RAG, from the contracted graph) for each."""
    lab = _voronoi(0)
    graph = nx.Graph([(int(a), int(b)) for a, b in skimage.graph.RAG(lab, connectivity=1).edges])
    rng = np.random.default_rng(0)
    steps = []
    for _ in range(15):
        edges = sorted(graph.edges)
        i, j = sorted(edges[rng.integers(len(edges))])
        degree = graph.degree(i) + graph.degree(j)
        lab = np.where(lab == j, i, lab)
        graph = nx.contracted_nodes(graph, i, j, self_loops=False)
        steps.append((i, j, degree, _frozen_sets(_rag_sets(lab)),
                      _frozen_sets({int(n): set(graph[n]) for n in graph.nodes})))
    return tuple(steps)


@pytest.mark.points(4)
def test_ex5_4_fifteen_merges(impl):
    lists = impl.ch05.neighbour_lists(_voronoi(0))
    for step, (i, j, degree, rag_sets, graph_sets) in enumerate(_fifteen_merges()):
        got = impl.ch05.merge_regions(lists, i, j)
        if not (is_seq(got) and len(got) == 2):
            fail("merge_regions must return (new_lists, touched)")
        before = {int(k): set(map(int, v)) for k, v in _dict(lists, "the lists").items()}
        lists, touched = got
        case = f"merge_regions, merge {step + 1} of 15"
        sets = {k: set(map(int, v)) for k, v in _dict(lists, case).items()}
        equal(sets, rag_sets, case + ": neighbour lists vs the merged image")
        equal(sets, graph_sets, case + ": vs the contracted graph")
        touched = int(number(touched, case + ": touched"))
        if touched > degree + 2:
            fail(f"{case}: the merge visited more lists than the neighbours of i and j")
        # from below too: every neighbour of j other than i must have its list changed
        if touched < len(before[j] - {i}):
            fail(f"{case}: 'touched' is smaller than the number of j's neighbours (besides i), "
                 "whose lists must all change")


# --- Exercise 5.5 ---------------------------------------------------------------------------

def _vertex_degrees(lab):
    """Boundary cracks at every interior lattice vertex, crack by crack: each crack between two
    different labels adds one at both of its end vertices."""
    rows, cols = lab.shape
    deg = np.zeros((rows + 1, cols + 1), int)
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols and lab[r, c] != lab[r, c + 1]:    # a vertical crack
                deg[r, c + 1] += 1
                deg[r + 1, c + 1] += 1
            if r + 1 < rows and lab[r, c] != lab[r + 1, c]:    # a horizontal crack
                deg[r + 1, c] += 1
                deg[r + 1, c + 1] += 1
    return deg[1:-1, 1:-1]


@reference
def _voronoi_junctions():
    """(seed, labels, ((3, count), (4, count)) by brute force) for five digital Voronoi partitions
    of 30 random sites: built once per grading process."""
    out = []
    for seed in range(5):
        sites = np.random.default_rng(seed).random((30, 2)) * (96, 96)
        lab = cvlib.data.voronoi_labels(shape=(96, 96), seeds=sites)
        deg = _vertex_degrees(lab)
        out.append((seed, lab, tuple((k, int(np.sum(deg == k))) for k in (3, 4)
                                     if np.any(deg == k))))
    return tuple(out)


@pytest.mark.points(2)
def test_ex5_5_junction_degrees(impl):
    quad = np.kron(np.array([[1, 2], [3, 4]]), np.ones((4, 4), int))
    t = np.ones((8, 8), int)
    t[4:, :4], t[4:, 4:] = 2, 3
    for lab, ref, name in ((quad, {4: 1}, "four quadrants"), (t, {3: 1}, "a T junction")):
        got = {k: v for k, v in _dict(impl.ch05.junction_degrees(lab), name).items() if v}
        equal(got, ref, f"junction_degrees({name})")
    three = total = 0
    for seed, lab, expected in _voronoi_junctions():
        got = _dict(impl.ch05.junction_degrees(lab.copy()), "Voronoi")
        equal({k: v for k, v in got.items() if v}, dict(expected),
              f"junction_degrees of a digital Voronoi partition of 30 random sites (seed {seed})")
        three += got.get(3, 0)
        total += got.get(3, 0) + got.get(4, 0)
    if not total or three / total < 0.9:
        fail("junction_degrees on digital Voronoi partitions: junctions of three "
                    "should be at least 90% of all junctions")


@pytest.mark.points(1)
def test_ex5_5_generic_degree(impl):
    equal(int(number(impl.ch05.generic_junction_degree(), "generic_junction_degree()")), 3,
          "generic_junction_degree()")


# --- Exercises 5.6 and 5.7 ------------------------------------------------------------------

@pytest.mark.points(3)
def test_ex5_6_cell_complex_of_octants_and_columns(impl):
    octants = np.kron(np.arange(1, 9).reshape(2, 2, 2), np.ones((8, 8, 8), int))
    columns = np.kron(np.arange(1, 5).reshape(1, 2, 2), np.ones((6, 5, 5), int))
    for vol, ref, name in ((octants, {"volumes": 8, "faces": 12, "curves": 6, "points": 1},
                            "2 x 2 x 2 octants"),
                           (columns, {"volumes": 4, "faces": 4, "curves": 1, "points": 0},
                            "four columns")):
        got = impl.ch05.cell_complex_3d(vol)
        if not isinstance(got, dict):
            fail(f"cell_complex_3d({name}) must return a dict")
        equal({k: int(got.get(k, -1)) for k in ref}, ref, f"cell_complex_3d({name})")


def _voronoi3d(seed, shape, k):
    """A random partition: the nearest of k random sites under a random diagonal metric."""
    rng = np.random.default_rng(seed)
    sites = rng.uniform(0, 1, (k, 3)) * shape
    weights = rng.uniform(0.5, 2.0, 3)
    centres = np.indices(shape).reshape(3, -1).T + 0.5
    d2 = ((centres[:, None] - sites[None]) ** 2 * weights).sum(axis=-1)
    return d2.argmin(axis=1).reshape(shape) + 1


@reference
def _cells_brute_force(seed, shape, k):
    """The partition and its cells, by brute force: faces from scikit-image's region adjacency
    graph; every interior lattice edge visited one by one, with the labels of its four voxels;
    curves as the connected pieces (networkx) of the junction edges joined at vertices that
    are not junction points."""
    lab = _voronoi3d(seed, shape, k)
    faces = sum(1 for a, b in skimage.graph.RAG(lab, connectivity=1).edges if a != b)
    junction = {}                                  # (vertex, vertex) -> the volumes around it
    for axis in range(3):
        o1, o2 = [a for a in range(3) if a != axis]
        for t in range(shape[axis]):
            for u in range(1, shape[o1]):
                for w in range(1, shape[o2]):
                    around = set()
                    for du in (-1, 0):
                        for dw in (-1, 0):
                            voxel = [0, 0, 0]
                            voxel[axis], voxel[o1], voxel[o2] = t, u + du, w + dw
                            around.add(int(lab[tuple(voxel)]))
                    if len(around) >= 3:
                        start = [0, 0, 0]
                        start[axis], start[o1], start[o2] = t, u, w
                        end = list(start)
                        end[axis] += 1
                        junction[(tuple(start), tuple(end))] = frozenset(around)
    incident = {}
    for e in junction:
        for vertex in e:
            incident.setdefault(vertex, []).append(e)
    points = {v for v, es in incident.items()
              if len(es) > 2 or len({junction[e] for e in es}) > 1}
    pieces = nx.Graph()
    pieces.add_nodes_from(junction)
    for v, es in incident.items():
        if v not in points and len(es) == 2:
            pieces.add_edge(*es)
    cells = {"volumes": len(np.unique(lab)), "faces": faces,
             "curves": nx.number_connected_components(pieces), "points": len(points)}
    return lab, cells


@pytest.mark.points(2)
def test_ex5_6_cell_complex_at_ordinary_inputs(impl):
    """Boxes of unequal sizes (a closed form) and random partitions (brute force), whose
    junctions include curves that turn, branch and change their volumes."""
    a, b, c = 3, 2, 4
    boxes = np.arange(a * b * c).reshape(a, b, c)
    boxes = np.repeat(np.repeat(np.repeat(boxes, [4, 2, 3], 0), [3, 5], 1), [2, 3, 2, 4], 2)
    curves = a * (b - 1) * (c - 1) + (a - 1) * b * (c - 1) + (a - 1) * (b - 1) * c
    ref = {"volumes": a * b * c, "faces": (a - 1) * b * c + a * (b - 1) * c + a * b * (c - 1),
           "curves": curves, "points": (a - 1) * (b - 1) * (c - 1)}
    cases = [(boxes, ref, "a volume cut into boxes of unequal sizes")]
    for seed, shape, k in ((0, (6, 7, 8), 6), (2, (7, 6, 9), 7), (5, (8, 8, 6), 8)):
        lab, cells = _cells_brute_force(seed, shape, k)
        cases.append((lab, cells, "a random partition of a {} x {} x {} volume".format(*shape)))
    for vol, ref, name in cases:
        got = impl.ch05.cell_complex_3d(vol.copy())
        if not isinstance(got, dict):
            fail(f"cell_complex_3d({name}) must return a dict")
        equal({k: int(got.get(k, -1)) for k in ref}, ref, f"cell_complex_3d({name})")


@pytest.mark.points(1)
def test_ex5_6_needs_new_structure(impl):
    equal(bool(impl.ch05.needs_new_structure()), True, "needs_new_structure()")


def _block_faces(blocks, side):
    """{(i, j): voxel faces} of a volume of side^3 blocks labelled `blocks`, block by block:
    two face-adjacent blocks of different labels share side^2 voxel faces."""
    out = {}
    for idx in np.ndindex(blocks.shape):
        for axis in range(3):
            nxt = list(idx)
            nxt[axis] += 1
            if nxt[axis] < blocks.shape[axis] and blocks[idx] != blocks[tuple(nxt)]:
                a, b = sorted((int(blocks[idx]), int(blocks[tuple(nxt)])))
                out[(a, b)] = out.get((a, b), 0) + side ** 2
    return out


@reference
def _volume_merges():
    """27 blocks and 6 random merges: (volume, its faces, and per merge (i, j, adjacent pairs
    from the merged volume's RAG, face counts from the blocks))."""
    rng = np.random.default_rng(0)
    blocks = rng.permutation(27).reshape(3, 3, 3) + 1
    start = np.kron(blocks, np.ones((8, 8, 8), int))
    faces, steps = _block_faces(blocks, 8), []
    for _ in range(6):
        pairs = sorted(_block_faces(blocks, 8))
        i, j = pairs[rng.integers(len(pairs))]
        blocks = np.where(blocks == j, i, blocks)
        vol = np.kron(blocks, np.ones((8, 8, 8), int))
        ref_rag = skimage.graph.RAG(vol, connectivity=1)
        steps.append((i, j, frozenset((min(int(a), int(b)), max(int(a), int(b)))
                                      for a, b in ref_rag.edges), _block_faces(blocks, 8)))
    return start, faces, tuple(steps)


@pytest.mark.points(3)
def test_ex5_7_volume_merges(impl):
    vol, faces, steps = _volume_merges()
    adjacency = impl.ch05.volume_adjacency(vol.copy())
    equal(_dict(adjacency, "volume_adjacency"), faces, "volume_adjacency of 27 blocks")
    for step, (i, j, pairs, step_faces) in enumerate(steps):
        adjacency = impl.ch05.merge_volumes(adjacency, i, j)
        case = f"merge_volumes, merge {step + 1} of 6 ({j} into {i})"
        got = _dict(adjacency, case)
        equal(set(got), pairs, case + ": adjacent pairs")
        equal(got, step_faces, case + ": face counts")

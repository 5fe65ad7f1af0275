"""Properties of ray casting, light striping, cooperative stereo, classification trees and the
Fourier tables: closed forms, written-out geometry, brute force and numpy's FFT.

Modules: ranging.raycast (a ray against a triangle by solving for barycentric coordinates; a
ray from inside a box leaves it at the slab distance), ranging.stripes (a point on a light
plane, projected through the camera, triangulates back to itself), stereo.cooperative
(candidate-match counts by brute force; the network recovers a random-dot pair's uniform
disparity), semantic.trees (leaves and probabilities of a fitted tree equal brute-force
counting of the examples by their threshold intervals), fourier.tables (Table 2.2's pairs
against a direct Riemann sum of the transform, Table 2.1's symmetry rows against numpy's FFT).
"""
import numpy as np
from hypothesis import assume, given, strategies as st

from cvlib.fourier import tables
from cvlib.ranging import raycast, stripes
from cvlib.semantic import trees
from cvlib.stereo import cooperative

coord = st.floats(-3, 3, allow_nan=False)
point3 = st.tuples(coord, coord, st.floats(-6, -1))


@given(st.lists(point3, min_size=3, max_size=3), st.floats(-0.3, 1), st.floats(-0.3, 1),
       st.floats(0.5, 3))
def test_cast_hits_a_triangle_where_the_barycentric_coordinates_say(tri, beta, gamma, f):
    a, b, c = np.array(tri)
    assume(np.linalg.norm(np.cross(b - a, c - a)) > 0.1)
    margin = min(beta, gamma, 1 - beta - gamma)
    assume(abs(margin) > 1e-6)
    o = np.array([0.0, 0.0, f])
    aim = a + beta * (b - a) + gamma * (c - a)                 # on the triangle's plane
    d = np.stack([aim - o, o - aim])                           # towards it, and away
    t, face = raycast.cast(o, d, [np.array([a, b, c])])
    if margin > 0:                                             # inside: hit at t = 1
        assert face[0] == 0 and np.isclose(t[0], 1, rtol=1e-9)
    else:
        assert face[0] == -1 and np.isinf(t[0])
    assert face[1] == -1 and np.isinf(t[1])                    # the plane is behind it


@given(st.tuples(coord, coord, coord), st.tuples(st.floats(0.2, 3), st.floats(0.2, 3),
                                                 st.floats(0.2, 3)),
       st.tuples(st.floats(0.05, 0.95), st.floats(0.05, 0.95), st.floats(0.05, 0.95)),
       st.tuples(coord, coord, coord))
def test_a_ray_from_inside_a_box_leaves_it_at_the_slab_distance(lo, size, where, direction):
    lo, hi = np.array(lo), np.array(lo) + np.array(size)
    o = lo + np.array(where) * (hi - lo)
    d = np.array(direction)
    assume(np.abs(d).min() > 1e-3)
    exit_t = np.maximum((lo - o) / d, (hi - o) / d)            # per axis, the far slab
    t_ref = exit_t.min()
    assume(np.sort(exit_t)[1] - t_ref > 1e-6)                  # not through an edge
    faces = raycast.box(lo, hi)
    t, face = raycast.cast(o, d[None], faces)
    n, c = raycast.polygon_planes(faces)
    axis = int(np.argmin(exit_t))
    assert np.isclose(t[0], t_ref, rtol=1e-9)
    hit = o + t[0] * d
    assert np.isclose(n[face[0]] @ hit, c[face[0]])
    assert np.isclose(abs(n[face[0], axis]), 1) and np.sign(n[face[0], axis]) == np.sign(d[axis])


@given(st.tuples(coord, coord, coord), st.floats(-2, 2), st.tuples(coord, coord),
       st.floats(0.5, 3), st.integers(1, 9), st.integers(1, 9), st.floats(0.01, 0.5))
def test_stripe_triangulation_inverts_the_camera_projection(normal, offset, yz, f, rows, cols,
                                                             pitch):
    n = np.array(normal)
    assume(np.linalg.norm(n) > 0.1 and abs(n[0]) > 0.1)
    y, z = yz[0], -1.0 - abs(yz[1])
    X = np.array([(offset - n[1] * y - n[2] * z) / n[0], y, z])   # on the plane n . X = c
    V = np.array([0.0, 0.0, f])
    assume(abs(n @ V - offset) > 1e-3 * np.linalg.norm(n))
    assume(abs(n @ (X - V)) > 1e-3 * np.linalg.norm(n) * np.linalg.norm(X - V))
    image = f * X[:2] / (f - X[2])                             # the perspective of Fig. 2.2
    got = stripes.stripe_triangulate(image, f, n, offset)
    assert np.allclose(got, X, atol=1e-8 * (1 + np.abs(X).max()))
    rc = [[(rows - 1) / 2 - image[1] / pitch, image[0] / pitch + (cols - 1) / 2]]
    pts = stripes.stripe_points(rc, [1], (rows, cols), f, pitch, n, [offset + 5.0, offset])
    assert np.allclose(pts[0], X, atol=1e-8 * (1 + np.abs(X).max()))


@given(st.lists(st.integers(-20, 20), min_size=1, max_size=8, unique=True), st.integers(-5, 5))
def test_candidate_matches_counts_every_pairing(xl, shift):
    xr = [x - shift for x in xl]
    pairs, d, counts = cooperative.candidate_matches(xl, xr)
    assert len(pairs) == len(xl) ** 2
    brute = {}
    for a in xl:
        for b in xr:
            brute[float(a - b)] = brute.get(float(a - b), 0) + 1
    assert counts == brute
    assert counts[float(shift)] == len(xl) == max(counts.values())


@given(st.integers(-2, 2), st.integers(0, 2 ** 16))
def test_marr_poggio_recovers_a_uniform_disparity(disp, seed):
    rng = np.random.default_rng(seed)
    h, w = 24, 30
    left = rng.random((h, w)) < 0.5
    right = rng.random((h, w)) < 0.5                 # fresh dots where x + d leaves the image
    cols = np.arange(w)
    ok = (cols + disp >= 0) & (cols + disp < w)
    right[:, cols[ok]] = left[:, cols[ok] + disp]     # right[y, x - d] = left[y, x]
    out, C = cooperative.marr_poggio(left, right, d_range=(-3, 3))
    inner = out[4:-4, 4:-4]
    assert np.mean(inner == disp) > 0.9
    truth = np.full((h, w), disp)
    assert cooperative.unique_correct_fraction(C, truth, (-3, 3), margin=4) > 0.8
    assert np.array_equal(cooperative.read_disparity(C, (-3, 3)), out, equal_nan=True)


@given(st.integers(1, 40), st.integers(0, 2 ** 16), st.floats(0, 2))
def test_a_fitted_tree_counts_its_examples_by_their_intervals(n, seed, beta):
    spec = trees.SCENE_REGION_TREE
    tree = trees.ClassificationTree.from_spec(spec, beta=beta)
    rng = np.random.default_rng(seed)
    X = np.column_stack([rng.random(n), rng.uniform(0, 360, n)])
    y = rng.integers(0, len(spec["classes"]), n)
    tree.fit_counts(X, y)
    t_i, t_h = [0.39, 0.6], [60.0, 180.0, 300.0]               # the spec's thresholds
    cell = [(sum(x[0] >= t for t in t_i), sum(x[1] >= t for t in t_h)) for x in X]
    K = len(spec["classes"])
    proba = tree.predict_proba(X)
    for x, here, p in zip(X, cell, proba):
        assert tree.leaf_of(x) == here
        counts = np.array([sum(c == here and y[m] == k for m, c in enumerate(cell))
                           for k in range(K)], float)
        if counts.sum() + beta * K > 0:
            assert np.allclose(p, (counts + beta) / (counts.sum() + beta * K))
    boundary = trees.pair_classes(spec["classes"])
    assert len(set(boundary)) == K * K
    assert {c.split("|")[0] for c in boundary} == set(spec["classes"])


@given(st.sampled_from(["rect", "triangle", "exponential", "gaussian"]), st.floats(-4, 4))
def test_table_2_2_pairs_match_a_direct_riemann_sum(name, u):
    pair = tables.PAIRS[name]
    dx = 1 / 256
    x = (np.arange(-6144, 6145)) * dx                          # out to |x| = 24
    F_num = dx * np.sum(pair.f(x) * np.exp(-2j * np.pi * u * x))
    assert abs(F_num - pair.F(u)) < 2e-4


@given(st.sampled_from([row for row in tables.SYMMETRY_ROWS]), st.integers(2, 20),
       st.integers(0, 2 ** 16))
def test_table_2_1_symmetry_rows_hold_for_numpy_fft(row, half, seed):
    spatial, _, transform = row
    n = 2 * half + 1
    rng = np.random.default_rng(seed)
    r, i = rng.normal(size=n), rng.normal(size=n)
    even, odd = (r + r[::-1]) / 2, (r - r[::-1]) / 2
    ieven, iodd = (i + i[::-1]) / 2, (i - i[::-1]) / 2
    made = {"R": r, "I": 1j * i, "RE, IO": even + 1j * iodd, "RO, IE": odd + 1j * ieven,
            "RE": even, "RO": odd, "IE": 1j * ieven, "IO": 1j * iodd,
            "CE": even + 1j * ieven, "CO": odd + 1j * iodd, "RE, IE": even + 1j * ieven}
    f = made[spatial]
    F = np.fft.fftshift(np.fft.fft(np.fft.ifftshift(f)))       # centred DFT
    expected = "CE" if spatial == "RE, IE" else transform
    assert tables.symmetry_label(f) == ("CE" if spatial == "RE, IE" else spatial)
    assert tables.symmetry_label(F) == expected
    assert tables.transform_symmetry(spatial, n, seed) == expected

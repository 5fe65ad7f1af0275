"""Hidden tests of Chapter 2's exercises: they grade ``impl.ch02`` (a submission or the solutions).

Expected values are derived here, independently of ``solutions/ch02.py``: from the book's
equations written out again (Eq. 2.9) or from the closed form of the answer. Every message says
what was checked and in which case, never the expected value. Each exercise's tests are a
self-contained block; other exercises' blocks are added below without touching these.
"""
import numpy as np
import pytest

from _expect import array, boolean, close, fail, number, pair, reference, is_seq

# ---------------------------------------------------------------------------------------------
# Exercise 2.1 - binocular range
# ---------------------------------------------------------------------------------------------
F_EYE, D_EYE = 0.05, 0.05          # f = 50 mm, d = 5 cm (the book's values)


def _disparity_2_9(z, f, d):
    """Eq. (2.9) solved for x'' - x', written out independently of the solution."""
    return 2 * d * f / (f - np.asarray(z, dtype=float))


@pytest.mark.points(3)
def test_ex2_1_disparity_matches_eq_2_9(impl):
    """disparity(z, f, d) follows Eq. (2.9) for many depths and cameras."""
    z = -np.logspace(-1, 3, 50)
    got = impl.ch02.disparity(z, F_EYE, D_EYE)
    close(got, _disparity_2_9(z, F_EYE, D_EYE),
          "disparity(z, f=0.05, d=0.05) for 50 depths z from -0.1 m to -1000 m", rtol=1e-12)
    for f, d, z in [(0.035, 0.032, -2.5), (1.0, 0.3, -40.0)]:
        close(impl.ch02.disparity(z, f, d), _disparity_2_9(z, f, d),
              f"disparity(z={z}, f={f}, d={d}) for a single depth", rtol=1e-12)


@pytest.mark.points(1)
def test_ex2_1_disparity_keeps_the_shape_of_z(impl):
    """disparity returns one value per depth, in the shape of z."""
    z = -np.linspace(1.0, 10.0, 12).reshape(3, 4)
    got = impl.ch02.disparity(z, F_EYE, D_EYE)
    array(got, "disparity of a 3 x 4 array of depths", shape=(3, 4))


@pytest.mark.points(1)
def test_ex2_1_disparity_falls_with_distance_to_zero(impl):
    """disparity falls strictly with distance and tends to 0."""
    z = -np.logspace(-1, 6, 80)
    got = np.asarray(array(impl.ch02.disparity(z, F_EYE, D_EYE),
                           "disparity for depths from -0.1 m to -10^6 m", shape=z.shape), float)
    if not np.all(np.diff(got) < 0):
        fail("disparity for depths from -0.1 m to -10^6 m: it must decrease strictly as "
                    "the point moves away (as -z grows)")
    if not (0 < got[-1] < 1e-6):
        fail("disparity of a point 10^6 m away: it must be positive and tend to 0 as "
                    "z goes to minus infinity")


@pytest.mark.points(3)
def test_ex2_1_useful_range_for_the_book_values(impl):
    """useful_range for the book's eye (f = 50 mm, d = 5 cm, 50 lp/mm)."""
    # one line pair at 50 lp/mm is 0.02 mm; Eq. (2.9): -z = 2df / (x'' - x') - f
    expected = 2 * D_EYE * F_EYE / (1e-3 / 50) - F_EYE
    close(impl.ch02.useful_range(F_EYE, D_EYE, 50), expected,
          "useful_range(f=0.05, d=0.05, lp_per_mm=50) (metres)", rtol=1e-6)


@pytest.mark.points(2)
def test_ex2_1_useful_range_is_where_disparity_reaches_the_resolution(impl):
    """useful_range is where the disparity falls to one line pair, for other eyes."""
    for f, d, lp in [(0.05, 0.025, 50), (0.05, 0.05, 25), (0.017, 0.032, 120), (2.0, 0.5, 10)]:
        case = f"useful_range(f={f}, d={d}, lp_per_mm={lp})"
        reach = number(impl.ch02.useful_range(f, d, lp), case)
        # at the range the disparity (2.9) is exactly one line pair, 1/lp mm
        resolved = _disparity_2_9(-reach, f, d)
        close(resolved, 1e-3 / lp, f"{case}: the disparity at that distance should be one line "
              "pair", rtol=1e-6)


# ---------------------------------------------------------------------------------------------
# Exercise 2.7 - convolution of two Rect functions
# ---------------------------------------------------------------------------------------------
def _triangle(x):
    """Rect * Rect for Rect = 1 on (0, 1): the unit triangle on [0, 2] peaking at x = 1."""
    return np.clip(1.0 - np.abs(np.asarray(x, dtype=float) - 1.0), 0.0, None)


@pytest.mark.points(2)
def test_ex2_7_integration_limits(impl):
    """rect_conv_limits gives the overlap interval, and an empty one outside."""
    x = np.linspace(0.01, 1.99, 45)
    case = "rect_conv_limits(x) for 0 < x < 2"
    lo, hi = pair(impl.ch02.rect_conv_limits(x), case)
    # both limits at once, as rows of one array: a pair in the wrong order is diagnosed
    close(np.stack([array(lo, f"{case}: the lower limit lo", shape=x.shape),
                    array(hi, f"{case}: the upper limit hi", shape=x.shape)]),
          np.stack([np.maximum(0, x - 1), np.minimum(1, x)]), f"{case}: (lo, hi)",
          rtol=1e-12, atol=1e-12)
    out = np.array([-1.5, -0.2, 2.3, 4.0])
    lo, hi = impl.ch02.rect_conv_limits(out)
    lo = array(lo, "rect_conv_limits(x) where the Rects do not overlap: lo", shape=out.shape)
    hi = array(hi, "rect_conv_limits(x) where the Rects do not overlap: hi", shape=out.shape)
    if not np.all(hi <= lo):
        fail("rect_conv_limits(x) for x < 0 and x > 2: the interval must be empty "
                    "(hi <= lo)")


@pytest.mark.points(4)
def test_ex2_7_closed_form(impl):
    """rect_conv(x) equals Rect * Rect everywhere."""
    x = np.linspace(-1.0, 3.0, 401)
    close(impl.ch02.rect_conv(x), _triangle(x), "rect_conv(x) on 401 points of -1 <= x <= 3",
          rtol=1e-12, atol=1e-12)
    close(impl.ch02.rect_conv(0.25), 0.25, "rect_conv(0.25) for a single number", rtol=1e-12)


@pytest.mark.points(3)
def test_ex2_7_numeric_convolution_matches_the_closed_form(impl):
    """numeric_rect_conv approximates Rect * Rect within 2 dx, with area 1."""
    for dx in (1e-3, 1e-2):
        case = f"numeric_rect_conv(dx={dx})"
        out = impl.ch02.numeric_rect_conv(dx)
        if not (is_seq(out) and len(out) == 2):
            fail(f"{case}: expected a pair (x, h)")
        x = np.asarray(array(out[0], f"{case}: x"), float)
        h = np.asarray(array(out[1], f"{case}: h", shape=x.shape), float)
        if x.ndim != 1 or not np.all(np.diff(x) > 0):
            fail(f"{case}: x must be 1-D and increasing")
        if x[0] > 0.01 or x[-1] < 1.99:
            fail(f"{case}: x must cover 0 < x < 2")
        close(h, _triangle(x), f"{case}: h against the exact convolution at your x (a "
              "Riemann sum is within 2 dx of it)", rtol=0, atol=2 * dx)
        close(np.trapezoid(h, x), 1.0, f"{case}: the area under h (the product of the two "
              "Rects' areas)", rtol=3 * dx)


# ---------------------------------------------------------------------------------------------
# Exercise 2.2 - opponent-process colour naming
# ---------------------------------------------------------------------------------------------
_M_2_2 = np.array([[1, -2, 1], [-1, -1, 2], [1, 1, 1]], dtype=float)  # the printed matrix


@pytest.mark.points(2)
def test_ex2_2_opponent_is_the_printed_matrix(impl):
    """opponent(rgb) applies the book's matrix, for one colour and for a stack of colours."""
    rgb = np.random.default_rng(22).uniform(0, 5, (10, 3))
    close(impl.ch02.opponent(rgb), rgb @ _M_2_2.T, "opponent of a (10, 3) array of colours",
          rtol=1e-12, atol=1e-12)
    close(impl.ch02.opponent([1.0, 2.0, 3.0]), [0.0, 3.0, 6.0], "opponent([1, 2, 3])",
          rtol=1e-12, atol=1e-12)


@pytest.mark.points(2)
def test_ex2_2_naming_rule(impl):
    """name_color follows the published rule, including the book's example."""
    cases = {(0.5, 3.0, 4.0): "blue", (2.0, 0.5, 4.0): "red", (-3.0, 1.0, 5.0): "green",
             (0.0, -2.0, 3.0): "yellow", (0.01, -0.02, 5.0): "achromatic",
             (1.0, -1.0, 6.0): "yellow"}
    for opp, expected in cases.items():
        got = impl.ch02.name_color(np.array(opp))
        if not isinstance(got, str) or got != expected:
            fail(f"name_color({opp}): not the colour the rule gives (got {got!r})")


@pytest.mark.points(2)
def test_ex2_2_answers(impl):
    """answers_2_2 names the three colours of the exercise."""
    got = impl.ch02.answers_2_2()
    if list(got) != ["blue", "yellow", "yellow"]:
        fail("answers_2_2(): at least one of the three names is wrong")


# ---------------------------------------------------------------------------------------------
# Exercise 2.3 - hexagonal indexing and Euclidean distance
# ---------------------------------------------------------------------------------------------

def _xy(impl, i, j, case):
    return np.asarray(array(impl.ch02.hex_to_xy(np.asarray(i), np.asarray(j)), case), float)


@pytest.mark.points(2)
def test_ex2_3_six_distinct_neighbours_at_unit_distance(impl):
    """hex_neighbors gives six different cells whose centres are 1 from the cell's."""
    for i, j in [(0, 0), (3, -2), (-5, 7), (4, 4)]:
        case = f"hex_neighbors({i}, {j})"
        nb = np.asarray(array(impl.ch02.hex_neighbors(i, j), case, shape=(6, 2)))
        if len({tuple(int(v) for v in row) for row in nb}) != 6 or any(
                tuple(row) == (i, j) for row in nb.tolist()):
            fail(f"{case}: the six neighbours must be distinct and differ from the cell")
        centre = _xy(impl, i, j, f"hex_to_xy({i}, {j})")
        dist = np.hypot(*(_xy(impl, nb[:, 0], nb[:, 1], f"hex_to_xy of {case}") - centre).T)
        close(dist, np.ones(6), f"{case}: distances of the neighbours' centres", rtol=1e-9)
        close(impl.ch02.hex_distance(np.tile([i, j], (6, 1)), nb), np.ones(6),
              f"hex_distance from ({i}, {j}) to its neighbours", rtol=1e-9)


@pytest.mark.points(3)
def test_ex2_3_distance_is_euclidean_between_centres(impl):
    """hex_distance equals the Euclidean distance of the hex_to_xy centres, 1000 pairs."""
    rng = np.random.default_rng(23)
    a, b = rng.integers(-30, 30, (1000, 2)), rng.integers(-30, 30, (1000, 2))
    xy = lambda p: _xy(impl, p[:, 0], p[:, 1], "hex_to_xy of 1000 random cells")
    expected = np.hypot(*(xy(a) - xy(b)).T)
    if not np.all(expected[np.any(a != b, axis=1)] > 0.99):
        fail("hex_to_xy of 1000 random cells: different cells must have centres at least one "
             "spacing apart")
    close(impl.ch02.hex_distance(a, b), expected, "hex_distance of 1000 random pairs",
          rtol=1e-9, atol=1e-9)


@pytest.mark.points(2)
def test_ex2_3_metric_axioms_and_translation_invariance(impl):
    """hex_distance is a metric and does not change when both cells move by a lattice step."""
    rng = np.random.default_rng(230)
    p, q, r = (rng.integers(-10, 10, (300, 2)) for _ in range(3))
    dist = lambda a, b: np.asarray(impl.ch02.hex_distance(a, b), float)
    differ = np.any(p != q, axis=1)
    if not np.all(dist(p[differ], q[differ]) >= 1 - 1e-9):
        fail("hex_distance between two different cells must be at least 1 (the spacing)")
    if not np.allclose(dist(p, p), 0, atol=1e-12):
        fail("hex_distance(a, a) must be 0")
    if not np.allclose(dist(p, q), dist(q, p), atol=1e-12):
        fail("hex_distance(a, b) must equal hex_distance(b, a)")
    if np.any(dist(p, q) + dist(q, r) < dist(p, r) - 1e-9):
        fail("hex_distance violates the triangle inequality")
    step = np.array([2, 2])
    close(dist(p + step, q + step), dist(p, q), "hex_distance after moving both cells by "
          "(2, 2)", rtol=1e-12, atol=1e-12)


@pytest.mark.points(2)
def test_ex2_3_centres_form_a_regular_hexagonal_lattice(impl):
    """Every interior centre has exactly six others at distance 1 and none closer."""
    i, j = np.meshgrid(np.arange(-6, 7), np.arange(-6, 7), indexing="ij")
    xy = _xy(impl, i.ravel(), j.ravel(), "hex_to_xy of a 13 x 13 block of indices")
    d = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    if d.min() < 0.99:
        fail("hex_to_xy: two cells have centres less than 1 apart (or coincide)")
    inner = np.hypot(*xy.T) < 2.5
    counts = np.sum(d[inner] < 1.01, axis=1)
    if not np.all(counts == 6):
        fail("hex_to_xy: a cell near the origin does not have exactly 6 neighbours "
                    "at distance 1")


# ---------------------------------------------------------------------------------------------
# Exercise 2.4 - sampling a cosine at its own frequency
# ---------------------------------------------------------------------------------------------

@pytest.mark.points(2)
def test_ex2_4_sampling_at_u0_gives_a_constant(impl):
    """16 samples of cos(2 pi x) over 16 periods reconstruct to the constant cos(2 pi x_off)."""
    for x_off in (0.0, 0.1, 0.37):
        samples = np.cos(2 * np.pi * (x_off + np.arange(16)))
        got = impl.ch02.reconstruct_periodic(samples, 160)
        close(got, np.full(160, np.cos(2 * np.pi * x_off)),
              f"reconstruct_periodic of cos(2 pi x) sampled at x = {x_off} + n, n < 16",
              rtol=1e-10, atol=1e-10)


@pytest.mark.points(2)
def test_ex2_4_adequate_sampling_reconstructs_the_cosine(impl):
    """40 samples over 16 periods (u_s = 2.5 u0) reconstruct cos exactly on a fine grid."""
    x = np.arange(40) * 16 / 40
    fine = np.arange(400) * 16 / 400
    got = impl.ch02.reconstruct_periodic(np.cos(2 * np.pi * x), 400)
    close(got, np.cos(2 * np.pi * fine), "reconstruct_periodic of 40 samples of cos(2 pi x) "
          "over 16 periods, onto 400 points", rtol=1e-10, atol=1e-10)
    t = np.arange(15) / 15  # an odd number of samples and several frequencies
    sig = lambda s: 1 + np.cos(2 * np.pi * 3 * s) - 0.5 * np.sin(2 * np.pi * 7 * s + 0.3)
    close(impl.ch02.reconstruct_periodic(sig(t), 45), sig(np.arange(45) / 45),
          "reconstruct_periodic of 15 samples of a band-limited signal, onto 45 points",
          rtol=1e-10, atol=1e-10)


def _trig_interpolant(f, n_out):
    """The lowest-frequency trigonometric polynomial through n samples, summed term by term,
    the Nyquist term of even n split as F cos(pi t) (half at +n/2, half at -n/2)."""
    n = len(f)
    t = np.arange(n_out) * n / n_out
    F = [np.sum(f * np.exp(-2j * np.pi * k * np.arange(n) / n)) for k in range(n)]
    out = np.zeros(n_out, complex)
    for k in range(-((n - 1) // 2), (n - 1) // 2 + 1):
        out += F[k % n] * np.exp(2j * np.pi * k * t / n)
    if n % 2 == 0:
        out += F[n // 2] * np.cos(np.pi * t)
    return out.real / n


@pytest.mark.points(2)
def test_ex2_4_reconstruction_of_ordinary_samples(impl):
    """Random samples, even and odd n (with a Nyquist component for even n), several n_out."""
    rng = np.random.default_rng(24)
    for n, n_out in ((8, 16), (10, 35), (9, 27), (12, 12)):
        f = rng.normal(size=n)
        close(impl.ch02.reconstruct_periodic(f.copy(), n_out), _trig_interpolant(f, n_out),
              f"reconstruct_periodic of {n} random samples onto {n_out} points", rtol=1e-9,
              scale=np.abs(f).max())


@pytest.mark.points(2)
def test_ex2_4_the_graphical_answer(impl):
    """reconstructed_cosine is the constant cos(2 pi u0 x_offset), and it is not the original."""
    x = np.linspace(-2, 3, 11)
    for u0, off in [(1.0, 0.1), (2.5, 0.03), (0.4, -0.7)]:
        close(impl.ch02.reconstructed_cosine(x, u0, off), np.full(11, np.cos(2 * np.pi * u0 * off)),
              f"reconstructed_cosine(x, u0={u0}, x_offset={off})", rtol=1e-12, atol=1e-12)
    if boolean(impl.ch02.is_reconstruction_original_2_4(), "is_reconstruction_original_2_4()"):
        fail("is_reconstruction_original_2_4(): not the right answer")


# ---------------------------------------------------------------------------------------------
# Exercise 2.5 - a hexagonally band-limited spectrum
# ---------------------------------------------------------------------------------------------

def _hexagon(rho, du=0.0, dv=0.0):
    """The corners (u, v) of that hexagon, shifted by (du, dv), counter-clockwise."""
    return [(du + rho * np.cos(k * np.pi / 3), dv + rho * np.sin(k * np.pi / 3)) for k in range(6)]


def _clip(poly, a, b):
    """The part of convex polygon `poly` left of the directed line a -> b (Sutherland-Hodgman)."""
    def side(p):
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    out = []
    for p, q in zip(poly, poly[1:] + poly[:1]):
        sp, sq = side(p), side(q)
        if sp >= 0:
            out.append(p)
        if sp * sq < 0:
            t = sp / (sp - sq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def _area(poly):
    return 0.5 * abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, poly[1:] + poly[:1])))


@reference
def _overlap_area(t1, t2, rho):
    """Area where the hexagon meets one of its replicas shifted by small lattice combinations,
    exactly (each replica clips the hexagon; replicas that only touch it add nothing).

    Only shifts shorter than 2 rho can overlap (both hexagons lie strictly inside their
    circumcircles of radius rho), so the others are skipped. `t1`, `t2` are tuples of floats.
    """
    base = _hexagon(rho)
    area = 0.0
    for a in range(-2, 3):
        for b in range(-2, 3):
            s = a * np.asarray(t1) + b * np.asarray(t2)
            if a == b == 0 or not np.hypot(*s) < 2 * rho:
                continue
            other = _hexagon(rho, *s)
            piece = base
            for p, q in zip(other, other[1:] + other[:1]):
                piece = _clip(piece, p, q)
                if not piece:
                    break
            area += _area(piece) if len(piece) >= 3 else 0.0
    return area


def _lattice(t, scale=1.0):
    """Two lattice vectors as tuples of floats (hashable, for the memoised overlap area)."""
    return tuple(tuple(float(scale * x) for x in row) for row in np.asarray(t, float))


@pytest.mark.points(2)
def test_ex2_5_rectangular_rates(impl):
    """rect_min_rates(rho) gives the smallest rectangular sampling frequencies."""
    for rho in (1.0, 0.3, 7.5):
        got = impl.ch02.rect_min_rates(rho)
        close(got, [2 * rho, np.sqrt(3) * rho], f"rect_min_rates({rho})", rtol=1e-12)
    us, vs = (float(x) for x in impl.ch02.rect_min_rates(1.0))
    if _overlap_area((us, 0.0), (0.0, vs), 1.0) > 1e-9:
        fail("rect_min_rates(1): the replicas on that lattice overlap")
    if _overlap_area((0.95 * us, 0.0), (0.0, 0.95 * vs), 1.0) == 0:
        fail("rect_min_rates(1): 5% lower rates would still not make the replicas "
                    "overlap, so the rates are not the smallest")


@pytest.mark.points(3)
def test_ex2_5_hexagonal_lattice(impl):
    """hex_lattice(rho): two vectors pi/3 apart whose replicas tile without overlap."""
    for rho in (1.0, 2.5):
        t = np.asarray(array(impl.ch02.hex_lattice(rho), f"hex_lattice({rho})", shape=(2, 2)),
                       float)
        close(np.hypot(*t.T), [np.sqrt(3) * rho] * 2, f"hex_lattice({rho}): vector lengths",
              rtol=1e-9)
        cos = abs(t[0] @ t[1]) / np.prod(np.hypot(*t.T))
        close(cos, 0.5, f"hex_lattice({rho}): the angle between the vectors", rtol=1e-9)
    t = _lattice(array(impl.ch02.hex_lattice(1.0), "hex_lattice(1.0)", shape=(2, 2)))
    if _overlap_area(*t, 1.0) > 1e-9:
        fail("hex_lattice(1): the replicas on that lattice overlap")
    if _overlap_area(*_lattice(t, 0.95), 1.0) == 0:
        fail("hex_lattice(1): a 5% smaller lattice would still not overlap, so it is "
                    "not the sparsest")


@pytest.mark.points(1)
def test_ex2_5_density_ratio(impl):
    """density_ratio is hexagonal cell area / rectangular cell area."""
    close(impl.ch02.density_ratio(), (3 * np.sqrt(3) / 2) / (2 * np.sqrt(3)), "density_ratio()",
          rtol=1e-9)


# ---------------------------------------------------------------------------------------------
# Exercise 2.6 - convergent stereo
# ---------------------------------------------------------------------------------------------

def _converged_images(p, f, d, theta):
    """The reference forward model published in the notebook: each camera turned by theta."""
    b1 = np.arctan((p[:, 0] - d) / (f - p[:, 2]))
    b2 = np.arctan((p[:, 0] + d) / (f - p[:, 2]))
    return f * np.tan(b1 + theta), f * np.tan(b2 - theta)


@pytest.mark.points(3)
def test_ex2_6_depth_of_converged_cameras(impl):
    """converged_depth recovers the depth of random points for several rigs."""
    rng = np.random.default_rng(26)
    for f, d, theta in [(0.05, 0.1, 0.02), (1.0, 0.5, 0.3), (0.035, 0.03, 0.005)]:
        p = np.column_stack([rng.uniform(-0.5, 0.5, 40), np.zeros(40), -rng.uniform(1, 10, 40)])
        x1, x2 = _converged_images(p, f, d, theta)
        close(impl.ch02.converged_depth(x1, x2, f, d, theta), p[:, 2],
              f"converged_depth for 40 points, f={f}, d={d}, theta={theta}", rtol=1e-9)


@pytest.mark.points(1)
def test_ex2_6_zero_convergence_is_eq_2_9(impl):
    """With theta = 0 converged_depth is the parallel-camera formula (2.9)."""
    x1, x2 = np.array([-0.01, 0.002, 0.03]), np.array([0.02, 0.01, 0.05])
    f, d = 0.05, 0.05
    close(impl.ch02.converged_depth(x1, x2, f, d, 0.0), f - 2 * d * f / (x2 - x1),
          "converged_depth(x1, x2, f=0.05, d=0.05, theta=0)", rtol=1e-12)


@pytest.mark.points(2)
def test_ex2_6_fixation_point(impl):
    """The point imaged at both origins: fixation_depth and converged_depth(0, 0) agree."""
    for f, d, theta in [(1.0, 0.5, 0.3), (0.05, 0.1, 0.02)]:
        expected = f - d / np.tan(theta)
        close(impl.ch02.fixation_depth(f, d, theta), expected,
              f"fixation_depth(f={f}, d={d}, theta={theta})", rtol=1e-12)
        close(impl.ch02.converged_depth(0.0, 0.0, f, d, theta), expected,
              f"converged_depth(0, 0, f={f}, d={d}, theta={theta})", rtol=1e-12)


# ---------------------------------------------------------------------------------------------
# Exercise 2.8 - shifted and paired Rects
# ---------------------------------------------------------------------------------------------
A_2_8, B_2_8, C_2_8 = 0.5, 2.0, 1.5


@pytest.mark.points(2)
def test_ex2_8_rect_shifted_by_a_delta(impl):
    """shift_rect(x, a, b) is b on 0 < x < 2a and 0 elsewhere (away from the jumps)."""
    for a, b in [(A_2_8, B_2_8), (1.25, -0.5)]:
        x = np.linspace(-3 * a, 5 * a, 161)
        x = x[np.minimum(np.abs(x), np.abs(x - 2 * a)) > 1e-6]
        close(impl.ch02.shift_rect(x, a, b), np.where((x > 0) & (x < 2 * a), b, 0.0),
              f"shift_rect(x, a={a}, b={b})", rtol=1e-12, atol=1e-12)


@pytest.mark.points(3)
def test_ex2_8_transform_of_two_rects(impl):
    """two_rect_ft matches the transform computed from samples of Rect(x + c) + Rect(x - c)."""
    a, b, c = A_2_8, B_2_8, C_2_8
    dx, n = 1e-3, 16000
    x = (np.arange(n) - n // 2) * dx
    g = lambda s: np.where(np.abs(s) < a, b, np.where(np.abs(s) == a, b / 2, 0.0))
    f = g(x + c) + g(x - c)
    F = dx * np.fft.fftshift(np.fft.fft(np.fft.ifftshift(f)))
    u = (np.arange(n) - n // 2) / (n * dx)
    keep = np.abs(u) <= 20
    close(impl.ch02.two_rect_ft(u[keep], a, b, c), F.real[keep],
          f"two_rect_ft(xi, a={a}, b={b}, c={c}) against the transform of samples",
          rtol=0, atol=1e-2)
    xi = np.linspace(-4, 4, 81)
    for a2, b2, c2 in [(a, b, c), (0.3, 1.7, 2.2)]:
        close(impl.ch02.two_rect_ft(xi, a2, b2, c2), _two_rect_closed(xi, a2, b2, c2),
              f"two_rect_ft(xi, a={a2}, b={b2}, c={c2}) on 81 frequencies", rtol=1e-9, atol=1e-12)


def _two_rect_closed(xi, a, b, c):
    """(2b / (pi xi)) sin(2 pi a xi) cos(2 pi c xi), with its limit 4ab at xi = 0."""
    safe = np.where(xi == 0, 1.0, xi)
    out = 2 * b / (np.pi * safe) * np.sin(2 * np.pi * a * safe) * np.cos(2 * np.pi * c * xi)
    return np.where(xi == 0, 4 * a * b, out)


# ---------------------------------------------------------------------------------------------
# Exercise 2.9 - which images are represented unambiguously by their samples
# ---------------------------------------------------------------------------------------------

@pytest.mark.points(2)
def test_ex2_9_answers(impl):
    """answers_2_9 classifies the four images."""
    got = [bool(x) for x in impl.ch02.answers_2_9()]
    if got != [True, False, False, False]:
        fail("answers_2_9(): at least one of the four answers is wrong")


@pytest.mark.points(2)
def test_ex2_9_alias_of_image_b(impl):
    """alias_frequency_b and aliased_version_b: same samples as (b), different in between."""
    for delta in (1.0, 0.25, 3.0):
        close(impl.ch02.alias_frequency_b(delta), 3 / (8 * delta),
              f"alias_frequency_b({delta})", rtol=1e-12)
        n = np.arange(-40, 41) * delta
        b = np.cos(np.pi * n / (2 * delta)) * np.cos(3 * np.pi * n / (4 * delta))
        close(impl.ch02.aliased_version_b(n, delta), b,
              f"aliased_version_b at the sample points x = n * {delta}", rtol=1e-12, atol=1e-12)
        mid = n + 0.37 * delta
        b_mid = np.cos(np.pi * mid / (2 * delta)) * np.cos(3 * np.pi * mid / (4 * delta))
        if np.allclose(np.asarray(impl.ch02.aliased_version_b(mid, delta), float), b_mid):
            fail(f"aliased_version_b(x, {delta}) equals (b) between the samples too: it "
                        "must be the band-limited alias, not (b) itself")


@pytest.mark.points(2)
def test_ex2_9_energy_above_nyquist(impl):
    """energy_above_nyquist(a, delta) against direct integration of |F|^2."""
    from scipy import integrate
    for a, delta in [(1.0, 2.0), (0.5, 1.5), (4.0, 1.0)]:
        F2 = lambda u: np.pi / a * np.exp(-2 * np.pi ** 2 * u ** 2 / a)
        total = integrate.quad(F2, -np.inf, np.inf)[0]
        above = 2 * integrate.quad(F2, 1 / (2 * delta), np.inf)[0]
        close(impl.ch02.energy_above_nyquist(a, delta), above / total,
              f"energy_above_nyquist(a={a}, delta={delta})", rtol=1e-7)

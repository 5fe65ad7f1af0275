"""Public self-checks of Chapter 2's exercises: ``cvlib.check("2.1")`` in ``exercises/ch02.ipynb``.

Properties and sanity ranges only (shapes, signs, monotonicity, limiting cases, symmetry); the
hidden tests' inputs and answers are not here. Each exercise's checks are a self-contained block.
"""
import numpy as np

from . import public_check
from ._diagnose import assert_close

# --- Exercise 2.1: binocular range ------------------------------------------------------------


@public_check("2.1", hint="disparity(z, f, d) must work on a whole array of depths at once: "
                          "use numpy operations, not a Python loop or math.* functions.")
def _disparity_is_vectorised(ch02):
    """disparity accepts an array of depths and returns one value per depth"""
    z = -np.linspace(0.5, 20.0, 7)
    out = np.asarray(ch02.disparity(z, 0.02, 0.1))
    assert out.shape == z.shape, f"for 7 depths it returned shape {out.shape}"
    assert np.all(np.isfinite(out)), "some values are NaN or infinite"


@public_check("2.1", hint="In Fig. 2.3 the scene is at z < 0: a far point has a very negative z. "
                          "Eq. (2.9) relates z to the disparity x'' - x'.")
def _disparity_positive_and_falling(ch02):
    """disparity is positive and falls towards 0 as the point moves away"""
    z = -np.logspace(-1, 5, 30)
    out = np.asarray(ch02.disparity(z, 0.05, 0.05), dtype=float)
    assert np.all(out > 0), "some disparities are zero or negative"
    assert np.all(np.diff(out) < 0), "it does not decrease as -z grows"
    assert out[-1] < 1e-3 * out[0], "it does not tend to 0 for very distant points"


@public_check("2.1", hint="A point in the plane z = 0 is one focal length in front of both "
                          "viewpoints; the two rays to it are 2d apart at the viewpoints.")
def _disparity_at_z0_is_the_baseline(ch02):
    """at z = 0 the disparity equals the baseline (a limiting case of Eq. 2.9)"""
    for f, d in [(0.05, 0.05), (0.2, 0.01)]:
        out = float(np.asarray(ch02.disparity(0.0, f, d)))
        assert np.isclose(out, 2 * d), f"with f={f}, d={d} it gives {out:.4g} m at z = 0"


@public_check("2.1", hint="The smallest resolvable disparity is one line pair: 1/lp_per_mm "
                          "millimetres. Mind the units: f and d are in metres.")
def _useful_range_is_sensible(ch02):
    """useful_range gives a positive distance that grows with the eye's resolution"""
    r50 = float(np.asarray(ch02.useful_range(0.05, 0.05, 50)))
    r100 = float(np.asarray(ch02.useful_range(0.05, 0.05, 100)))
    assert r50 > 0, f"the range for the book's eye is {r50:.4g} m, not a positive distance"
    assert r100 > r50, "a sharper eye (100 lp/mm instead of 50) should see depth farther away"
    assert 10 < r50 < 10_000, (f"for the book's eye it is {r50:.4g} m: check the units "
                               "(metres, and line pairs per millimetre)")


# --- Exercise 2.7: convolution of two Rect functions ------------------------------------------


@public_check("2.7", hint="Rect(t) Rect(x - t) is 1 only where 0 < t < 1 and 0 < x - t < 1: "
                          "intersect the two intervals.")
def _limits_are_an_interval_inside_0_1(ch02):
    """rect_conv_limits gives an interval inside 0 < t < 1 where the Rects overlap"""
    x = np.linspace(0.05, 1.95, 9)
    lo, hi = (np.asarray(a, dtype=float) for a in ch02.rect_conv_limits(x))
    assert lo.shape == hi.shape == x.shape, "lo and hi must have the shape of x"
    assert np.all(lo < hi), "the interval is empty somewhere in 0 < x < 2"
    assert np.all((lo >= 0) & (hi <= 1)), "the interval leaves 0 <= t <= 1, where Rect(t) is 0"


@public_check("2.7", hint="Outside the overlap the integrand is zero; the result is symmetric "
                          "about the midpoint of the two supports.")
def _rect_conv_support_and_symmetry(ch02):
    """rect_conv is 0 outside 0 <= x <= 2, and symmetric about x = 1"""
    outside = np.asarray(ch02.rect_conv(np.array([-3.0, -0.5, 2.5, 7.0])), dtype=float)
    assert np.allclose(outside, 0), "it is not zero outside 0 <= x <= 2"
    s = np.linspace(0.0, 1.0, 11)
    left = np.asarray(ch02.rect_conv(1 - s), dtype=float)
    right = np.asarray(ch02.rect_conv(1 + s), dtype=float)
    assert np.allclose(left, right), "h(1 - s) differs from h(1 + s)"


@public_check("2.7", hint="The area of a convolution is the product of the areas of the two "
                          "functions.")
def _rect_conv_area(ch02):
    """the area under rect_conv is the product of the two Rects' areas"""
    x = np.linspace(-1.0, 3.0, 4001)
    area = np.trapezoid(np.asarray(ch02.rect_conv(x), dtype=float), x)
    assert np.isclose(area, 1.0, atol=1e-3), f"the area is {area:.4g}"


@public_check("2.7", hint="np.convolve of two length-n arrays has length 2n - 1; multiply by dx "
                          "and work out where each output sample sits.")
def _numeric_rect_conv_shape(ch02):
    """numeric_rect_conv returns x and h of equal length, x increasing over 0 < x < 2"""
    x, h = ch02.numeric_rect_conv(0.05)
    x, h = np.asarray(x, dtype=float), np.asarray(h, dtype=float)
    assert x.ndim == 1 and x.shape == h.shape, f"x has shape {x.shape}, h has {h.shape}"
    assert np.all(np.diff(x) > 0), "x is not increasing"
    assert x[0] <= 0.05 and x[-1] >= 1.95, "x does not cover 0 < x < 2"
    assert abs(np.sum(h) * 0.05 - 1) < 0.1, "the sum of h times dx (its area) is far from 1"


# --- Exercise 2.2: opponent-process colour naming ---------------------------------------------


@public_check("2.2", hint="Multiply each (R, G, B) by the printed matrix: rows (1, -2, 1), "
                          "(-1, -1, 2), (1, 1, 1). For many colours use a matrix product.")
def _opponent_shape_and_greys(ch02):
    """opponent keeps the shape of its input and gives greys no colour"""
    out = np.asarray(ch02.opponent(np.full((4, 3), 0.6)), dtype=float)
    assert out.shape == (4, 3), f"for 4 colours it returned shape {out.shape}"
    assert np.allclose(out[:, :2], 0), "a grey (R = G = B) should have R-G = B-Y = 0"
    assert np.allclose(out[:, 2], 1.8), "W-Bk of a grey should be R + G + B"


@public_check("2.2", hint="Compare |B-Y| with |R-G| first; the sign of the larger one picks the "
                          "name. Nearly colourless triples are 'achromatic'.")
def _names_are_valid_and_scale_free(ch02):
    """name_color returns one of the five names and does not depend on brightness"""
    names = {"red", "green", "blue", "yellow", "achromatic"}
    for opp in [(1.0, 0.2, 3.0), (-0.2, -1.0, 2.0), (0.0, 0.0, 1.0)]:
        got = ch02.name_color(np.array(opp))
        assert got in names, f"name_color({opp}) returned {got!r}"
        assert ch02.name_color(3 * np.array(opp)) == got, f"scaling {opp} by 3 changed its name"
    assert ch02.name_color(np.array([0.0, 0.0, 1.0])) == "achromatic", "a grey is not achromatic"


# --- Exercise 2.3: hexagonal indexing -----------------------------------------------------------


@public_check("2.3", hint="Axial coordinates are one choice: cell (i, j) at i*(1, 0) + "
                          "j*(1/2, sqrt(3)/2). Every pair of integers must be a cell.")
def _hex_shapes_and_neighbours(ch02):
    """hex_to_xy, hex_neighbors and hex_distance have the right shapes and basic values"""
    xy = np.asarray(ch02.hex_to_xy(np.array([0, 1]), np.array([0, 0])), dtype=float)
    assert xy.shape == (2, 2), f"hex_to_xy of two cells returned shape {xy.shape}"
    nb = np.asarray(ch02.hex_neighbors(1, 1))
    assert nb.shape == (6, 2), f"hex_neighbors returned shape {nb.shape}, not (6, 2)"
    assert len({tuple(r) for r in nb.tolist()}) == 6, "the six neighbours are not all different"
    assert float(np.asarray(ch02.hex_distance([2, 3], [2, 3]))) == 0, "a cell's distance to itself"


@public_check("2.3", hint="hex_distance must agree with the distance between the centres that "
                          "hex_to_xy gives, and neighbours must be 1 apart.")
def _hex_distance_consistent(ch02):
    """neighbours are at distance 1 and hex_distance is symmetric"""
    nb = np.asarray(ch02.hex_neighbors(0, 0))
    d = np.asarray(ch02.hex_distance(np.zeros((6, 2), int), nb), dtype=float)
    assert np.allclose(d, 1), f"distances to the neighbours are {np.round(d, 3).tolist()}"
    a, b = np.array([[1, 2], [-3, 0]]), np.array([[4, -1], [2, 2]])
    assert np.allclose(ch02.hex_distance(a, b), ch02.hex_distance(b, a)), "not symmetric"


# --- Exercise 2.4: sampling a cosine at its own frequency ---------------------------------------


@public_check("2.4", hint="Zero-pad the DFT of the samples to n_out bins (keeping the low "
                          "frequencies at both ends), invert, and rescale by n_out / n.")
def _reconstruction_interpolates(ch02):
    """reconstruct_periodic returns n_out values that pass through the samples"""
    s = np.array([1.0, 0.2, -0.4, 0.7, 0.1, -0.9])
    out = np.asarray(ch02.reconstruct_periodic(s, 24), dtype=float)
    assert out.shape == (24,), f"it returned shape {out.shape} for n_out = 24"
    assert np.allclose(out[::4], s), "every 4th output value should be the original sample"
    assert np.allclose(ch02.reconstruct_periodic(np.full(5, 2.0), 20), 2.0), "a constant stays"


@public_check("2.4", hint="All the samples of cos(2 pi u0 x) taken one period apart are equal.")
def _reconstructed_cosine_shape(ch02):
    """reconstructed_cosine is shaped like x and the answer is a bool"""
    out = np.asarray(ch02.reconstructed_cosine(np.linspace(0, 1, 7), 2.0, 0.0), dtype=float)
    assert out.shape == (7,), f"it returned shape {out.shape}"
    assert isinstance(ch02.is_reconstruction_original_2_4(), (bool, np.bool_)), \
        "answer True or False"


# --- Exercise 2.5: hexagonally band-limited spectrum --------------------------------------------


@public_check("2.5", hint="Draw the hexagon: how wide is it along u, how tall along v?")
def _rates_scale_with_rho(ch02):
    """rect_min_rates is positive and proportional to rho"""
    r1 = np.asarray(ch02.rect_min_rates(1.0), dtype=float)
    r3 = np.asarray(ch02.rect_min_rates(3.0), dtype=float)
    assert r1.shape == (2,) and np.all(r1 > 0), f"rect_min_rates(1) gave {r1}"
    assert np.allclose(r3, 3 * r1), "the rates should scale with the size of the hexagon"


@public_check("2.5", hint="Sketch the spectrum and its replicas: how closely can they be packed "
              "without overlapping, and what area does each sample then stand for?")
def _lattice_shape_and_ratio(ch02):
    """hex_lattice has two vectors and density_ratio is below 1"""
    t = np.asarray(ch02.hex_lattice(1.0), dtype=float)
    assert t.shape == (2, 2), f"hex_lattice returned shape {t.shape}"
    assert abs(np.linalg.det(t)) > 0, "the two vectors are parallel"
    r = float(ch02.density_ratio())
    assert 0 < r < 1, f"density_ratio() = {r}: hexagonal sampling should need fewer samples"


# --- Exercise 2.6: convergent stereo ------------------------------------------------------------


@public_check("2.6", hint="Without convergence (theta = 0) the answer must reduce to Eq. (2.9).")
def _converged_limit(ch02):
    """converged_depth with theta = 0 is the parallel-camera depth (2.9)"""
    x1, x2, f, d = np.array([0.001, -0.002]), np.array([0.004, 0.003]), 0.02, 0.07
    got = np.asarray(ch02.converged_depth(x1, x2, f, d, 0.0), dtype=float)
    assert got.shape == (2,), f"it returned shape {got.shape} for two points"
    assert np.allclose(got, f - 2 * d * f / (x2 - x1)), "theta = 0 does not give Eq. (2.9)"


@public_check("2.6", hint="The fixated point is imaged at the origin of both images: x1 = x2 = 0.")
def _fixation_consistent(ch02):
    """fixation_depth lies in front of the cameras and matches converged_depth(0, 0)"""
    f, d, theta = 0.3, 0.2, 0.15
    z = float(ch02.fixation_depth(f, d, theta))
    assert z < 0, f"the fixated point is at z = {z:.3g}, not in front of the cameras"
    assert np.isclose(float(ch02.converged_depth(0.0, 0.0, f, d, theta)), z), \
        "converged_depth(0, 0, ...) differs from fixation_depth"


# --- Exercise 2.8: shifted and paired Rects -----------------------------------------------------


@public_check("2.8", hint="Convolving with a shifted delta just moves the function (sifting).")
def _shift_rect_support(ch02):
    """shift_rect is zero well outside its support and even about x = a"""
    a, b = 0.8, 3.0
    far = np.asarray(ch02.shift_rect(np.array([-5.0, 10.0]), a, b), dtype=float)
    assert np.allclose(far, 0), "shift_rect is not zero far from the pulse"
    s = np.linspace(0.05, 2.0, 9)
    assert np.allclose(ch02.shift_rect(a - s, a, b), ch02.shift_rect(a + s, a, b)), \
        "shift_rect is not symmetric about x = a"


@public_check("2.8", hint="At zero frequency the transform is the integral of the function.")
def _two_rect_ft_properties(ch02):
    """two_rect_ft is real, even in xi, and equals the total area at xi = 0"""
    a, b, c = 0.3, 1.2, 0.9
    xi = np.linspace(0.1, 3.0, 7)
    pos = np.asarray(ch02.two_rect_ft(xi, a, b, c), dtype=float)
    assert np.allclose(pos, np.asarray(ch02.two_rect_ft(-xi, a, b, c), dtype=float)), \
        "the transform of an even function should be even"
    assert np.isclose(float(np.asarray(ch02.two_rect_ft(0.0, a, b, c))), 2 * (2 * a * b)), \
        "at xi = 0 it should be the area of the two pulses"


# --- Exercise 2.9: sampling adequacy -----------------------------------------------------------


@public_check("2.9", hint="An image is represented unambiguously when its spectrum vanishes "
                          "above half the sampling frequency, 1/(2 Delta).")
def _answers_and_alias(ch02):
    """answers_2_9 has four booleans; the alias of (b) lies below the Nyquist frequency"""
    ans = list(ch02.answers_2_9())
    assert len(ans) == 4 and all(isinstance(x, (bool, np.bool_)) for x in ans), \
        "answers_2_9() must return four True/False values"
    delta = 0.7
    fa = float(ch02.alias_frequency_b(delta))
    assert 0 < fa < 1 / (2 * delta), "an alias must lie between 0 and the Nyquist frequency"


@public_check("2.9", hint="|F(u)|^2 for exp(-a x^2) is again a Gaussian; integrate its tails.")
def _energy_fraction_behaves(ch02):
    """energy_above_nyquist is a fraction that shrinks with finer sampling"""
    e = [float(ch02.energy_above_nyquist(0.8, d)) for d in (3.0, 1.5, 0.5)]
    assert all(0 <= x <= 1 for x in e), f"fractions {e} are not in [0, 1]"
    assert e[0] > e[1] > e[2], "finer sampling (smaller delta) should leave less energy above"


# --- exact values at inputs of the checks' own (never the hidden tests') ----------------------


@public_check("2.2", hint="apply the printed matrix to (R, G, B): a matrix-vector product per "
                          "colour")
def _opponent_values(ch02):
    """opponent applies the printed matrix to one colour and to a stack of colours"""
    M = np.array([[1.0, -2.0, 1.0], [-1.0, -1.0, 2.0], [1.0, 1.0, 1.0]])
    rgb = np.array([[0.9, 0.2, 0.4], [0.1, 0.8, 0.3]])
    assert_close(ch02.opponent(rgb), rgb @ M.T, "opponent of two colours")
    assert_close(ch02.opponent(rgb[0]), M @ rgb[0], "opponent of one colour")


@public_check("2.2", hint="follow the rule in the docstring step by step: achromatic first, "
                          "then compare |B-Y| with |R-G|")
def _naming_rule(ch02):
    """name_color follows the stated rule on a few made-up triples"""
    for opp, name in (((0.3, 2.0, 1.0), "blue"), ((-3.0, 0.5, 2.0), "green"),
                      ((0.2, -0.9, 1.0), "yellow"), ((1.0, 1.0, 100.0), "achromatic"),
                      ((2.0, -2.0, 1.0), "yellow"), ((2.5, 0.1, 1.0), "red")):
        got = ch02.name_color(np.array(opp))
        assert got == name, f"the triple {opp} is named {got!r} by your rule"


@public_check("2.4", hint="for even n, split the Nyquist coefficient equally between +n/2 and "
                          "-n/2: alternating samples become cos(pi t)")
def _nyquist_split(ch02):
    """reconstruct_periodic of alternating samples (pure Nyquist) is a cosine through them"""
    n, up = 6, 4
    got = ch02.reconstruct_periodic(np.array([1.0, -1.0] * (n // 2)), n * up)
    assert_close(got, np.cos(np.pi * np.arange(n * up) / up), "6 alternating samples onto 24 "
                 "points", rtol=1e-9, scale=1.0)


# --- properties the first checks left open (found with a corpus of class-style wrong answers) --


@public_check("2.1", hint="At the useful range the disparity (2.9) has fallen to the smallest "
                          "resolvable one, 1/lp_per_mm millimetres: solve (2.9) for -z there.")
def _useful_range_is_where_disparity_is_one_line_pair(ch02):
    """at the useful range, Eq. (2.9)'s disparity is one line pair"""
    f, d, lp = 0.03, 0.04, 40.0
    reach = float(np.asarray(ch02.useful_range(f, d, lp)))
    assert_close(2 * d * f / (f + reach), 1e-3 / lp, "the disparity (2.9) at -z = "
                 "useful_range(0.03, 0.04, 40), in metres", rtol=1e-6)


def _hex_centre_distance(ch02, a, b):
    xy_a = np.asarray(ch02.hex_to_xy(np.asarray(a)[..., 0], np.asarray(a)[..., 1]), dtype=float)
    xy_b = np.asarray(ch02.hex_to_xy(np.asarray(b)[..., 0], np.asarray(b)[..., 1]), dtype=float)
    return np.hypot(*(xy_a - xy_b).T)


@public_check("2.3", hint="Neighbouring centres are 1 apart, and hex_distance of any two cells "
                          "is the Euclidean distance of the centres hex_to_xy gives them.")
def _hex_distance_is_between_the_centres(ch02):
    """hex_to_xy puts neighbours 1 apart and hex_distance measures the centres' distance"""
    nb = np.asarray(ch02.hex_neighbors(2, -1))
    here = np.tile([2, -1], (6, 1))
    assert_close(_hex_centre_distance(ch02, here, nb), np.ones(6), "the distance between the "
                 "centres (from hex_to_xy) of cell (2, -1) and its six neighbours", rtol=1e-9)
    a = np.array([[0, 0], [1, 2], [-3, 1], [4, -4], [2, 5]])
    b = np.array([[3, 1], [-2, 0], [2, 2], [0, 3], [-1, -1]])
    assert_close(ch02.hex_distance(a, b), _hex_centre_distance(ch02, a, b), "hex_distance of "
                 "five pairs of cells against the distance of their centres", rtol=1e-9)


@public_check("2.4", hint="Ideal reconstruction passes through every sample; and your verdict "
                          "must agree with what your reconstructed_cosine returns.")
def _reconstructed_cosine_is_consistent(ch02):
    """reconstructed_cosine passes through the samples and agrees with the True/False answer"""
    u0, off = 3.0, 0.04
    at_samples = off + np.arange(-2, 3) / u0
    got = np.asarray(ch02.reconstructed_cosine(at_samples, u0, off), dtype=float)
    assert_close(got, np.cos(2 * np.pi * u0 * at_samples), "reconstructed_cosine at the "
                 "sample points x_offset + n / u0 (u0 = 3, x_offset = 0.04)", rtol=1e-9,
                 scale=1.0)
    between = off + (np.arange(5) + 0.37) / u0
    same = np.allclose(ch02.reconstructed_cosine(between, u0, off),
                       np.cos(2 * np.pi * u0 * between))
    verdict = ch02.is_reconstruction_original_2_4()
    assert bool(verdict) == same, ("is_reconstruction_original_2_4() says "
                                   f"{bool(verdict)}, but your reconstructed_cosine "
                                   f"{'equals' if same else 'differs from'} the cosine "
                                   "between the samples")


def _in_hexagon(u, v, rho):
    """Strictly inside the hexagon of circumradius rho with vertices at 0, 60, ... degrees."""
    s3 = np.sqrt(3.0)
    margin = 1e-6 * rho
    return (np.abs(v) < s3 / 2 * rho - margin) & (np.abs(s3 * u + v) < s3 * rho - margin) & \
        (np.abs(s3 * u - v) < s3 * rho - margin)


def _replicas_overlap(shifts, rho):
    """Whether the hexagon and any of its replicas moved by `shifts` (k, 2) overlap."""
    g = np.linspace(-rho, rho, 81)
    u, v = np.meshgrid(g, g)
    inside = _in_hexagon(u, v, rho)
    pu, pv = u[inside], v[inside]
    return any(np.any(_in_hexagon(pu + su, pv + sv, rho)) for su, sv in shifts)


@public_check("2.5", hint="Draw the hexagon and its replicas: along u it spans 2 rho (vertex "
                          "to vertex), along v sqrt(3) rho (edge to edge). Replicas may touch "
                          "but not overlap.")
def _replicas_do_not_overlap(ch02):
    """the replicas of the hexagon on your lattices do not overlap, and the vectors are pi/3
    apart"""
    rho = 1.3
    us, vs = (float(x) for x in np.asarray(ch02.rect_min_rates(rho), dtype=float))
    assert not _replicas_overlap([(us, 0), (0, vs), (us, vs), (us, -vs)], rho), \
        "with rect_min_rates(1.3) the replicas of the hexagon overlap (aliasing)"
    t = np.asarray(ch02.hex_lattice(rho), dtype=float)
    cos = float(t[0] @ t[1]) / float(np.linalg.norm(t[0]) * np.linalg.norm(t[1]))
    assert np.isclose(abs(cos), 0.5, atol=1e-9), "the two vectors of hex_lattice are not pi/3 " \
        "(or 2 pi/3) apart"
    shifts = [t[0], t[1], t[0] + t[1], t[0] - t[1]]
    assert not _replicas_overlap(shifts, rho), "on hex_lattice(1.3) the replicas overlap"


@public_check("2.6", hint="Each camera measures the ray's angle from its own axis, which is "
                          "turned by theta: undo that turn before intersecting the two rays.")
def _converged_depth_of_a_projected_point(ch02):
    """converged_depth recovers the depth of points projected into two converged cameras"""
    f, d, theta = 0.04, 0.1, 0.08
    X, Z = np.array([0.3, -0.2, 0.05]), np.array([-2.0, -3.5, -1.2])
    # the ray to (X, Z) from the viewpoint (+-d, f), measured from each turned camera's axis
    x1 = f * np.tan(np.arctan((X - d) / (f - Z)) + theta)
    x2 = f * np.tan(np.arctan((X + d) / (f - Z)) - theta)
    assert_close(ch02.converged_depth(x1, x2, f, d, theta), Z, "converged_depth of three "
                 "points projected into cameras turned by 0.08 rad", rtol=1e-9)


@public_check("2.8", hint="np.sinc(x) is sin(pi x) / (pi x): the pi is already inside. The "
                          "shift theorem turns the pair of shifts into a cosine.")
def _two_rect_ft_against_a_numerical_transform(ch02):
    """two_rect_ft agrees with a numerical Fourier integral of the two pulses"""
    a, b, c = 0.4, 1.5, 1.1
    x = np.linspace(-c - a, c + a, 200_001)
    pulses = b * ((np.abs(x + c) < a) | (np.abs(x - c) < a))
    xi = np.array([0.15, 0.4, 0.9, 1.7])
    numeric = np.trapezoid(pulses * np.cos(2 * np.pi * xi[:, None] * x), x, axis=1)
    assert_close(ch02.two_rect_ft(xi, a, b, c), numeric, "two_rect_ft at four frequencies "
                 "(a = 0.4, b = 1.5, c = 1.1) against a numerical integral", rtol=0, atol=1e-3)


@public_check("2.9", hint="|F(u)|^2 = (pi / a) exp(-2 pi^2 u^2 / a); the fraction above the "
                          "Nyquist frequency counts both tails, u > 1/(2 delta) and u < -1/(2 delta).")
def _energy_against_a_numerical_integral(ch02):
    """energy_above_nyquist agrees with a numerical integral of |F|^2"""
    for a, delta in ((0.8, 1.2), (2.5, 0.9)):
        u = np.linspace(-40.0, 40.0, 400_001)
        power = np.pi / a * np.exp(-2 * np.pi ** 2 * u ** 2 / a)
        share = np.trapezoid(np.where(np.abs(u) > 1 / (2 * delta), power, 0.0), u) \
            / np.trapezoid(power, u)
        assert_close(float(ch02.energy_above_nyquist(a, delta)), share,
                     f"energy_above_nyquist({a}, {delta}) against a numerical integral",
                     rtol=1e-3)

"""Public self-checks for the Chapter 3 exercises: properties only, never the hidden answers."""
import numpy as np

from . import public_check

# --- Exercises 3.1-3.3 ---


@public_check("3.1", hint="each column of the 3 x 3 window is h times the fraction of its pixels "
                          "right of the edge; Delta_x weighs the right column by 1+2+1 and the "
                          "left by -(1+2+1)")
def check_step_response_symmetry_and_scaling(ch03):
    """sobel_step_response is even in d, proportional to h and zero far from the edge"""
    d = np.array([0.13, 0.61, 1.22, 3.0])
    r = np.asarray(ch03.sobel_step_response(d, 1.0), float)
    assert r.shape == d.shape, f"for an array of offsets of shape {d.shape} return the same " \
                               f"shape, got {r.shape}"
    assert np.allclose(np.asarray(ch03.sobel_step_response(-d, 1.0), float), r), \
        "moving the edge left by d or right by d must give the same response"
    assert np.allclose(np.asarray(ch03.sobel_step_response(d, 3.0), float), 3 * r), \
        "the response must be proportional to the step height h"
    assert abs(r[-1]) < 1e-12, "an edge 3 pixels away does not touch the window: response 0"


@public_check("3.1", hint="render the window from sub-pixel samples, then correlate it with "
                          "SOBEL_X at the centre")
def check_numeric_agrees_with_closed_form(ch03):
    """sobel_step_response_numeric agrees with sobel_step_response"""
    d = np.random.default_rng(1).uniform(-2, 2, 7)
    exact = np.asarray(ch03.sobel_step_response(d, 1.0), float)
    num = np.asarray(ch03.sobel_step_response_numeric(d, 1.0, 32), float)
    assert num.shape == d.shape, f"expected shape {d.shape}, got {num.shape}"
    assert np.max(np.abs(num - exact)) <= 4 / 32, \
        "with 32 samples per pixel the two versions should agree to 4h/32"


@public_check("3.1", hint="with point sampling a pixel is h, h/2 or 0 depending on where its "
                          "centre lies")
def check_point_variant_is_even(ch03):
    """sobel_step_response_point is even in d and zero far away"""
    d = np.array([0.3, 1.4, 2.5])
    r = np.asarray(ch03.sobel_step_response_point(d, 1.0), float)
    assert np.allclose(np.asarray(ch03.sobel_step_response_point(-d, 1.0), float), r), \
        "the response must not depend on the side the edge is moved to"
    assert abs(r[-1]) < 1e-12, "an edge 2.5 pixels away gives response 0"


@public_check("3.2", hint="offsets run from -size//2 to size//2 along each axis; g1 = x / r and "
                          "the centre is 0")
def check_kernel_structure(ch03):
    """zh_kernel has the right shape, a zero centre and is odd in x"""
    k = np.asarray(ch03.zh_kernel(5), float)
    assert k.shape == (5, 5, 5), f"zh_kernel(5) must have shape (5, 5, 5), got {k.shape}"
    assert k[2, 2, 2] == 0, "the centre voxel (r = 0) must be 0"
    assert np.allclose(k[::-1], -k), "g1 = x / r must change sign when x does"
    assert np.all(np.abs(k) <= 1 + 1e-12), "|x / r| can never exceed 1"


@public_check("3.2", hint="project the volume on g1, g2, g3; g2 and g3 are g1 with axes "
                          "exchanged")
def check_normal_direction(ch03):
    """zh_normal points toward increasing values"""
    for axis in range(3):
        vol = np.zeros((3, 3, 3))
        idx = [slice(None)] * 3
        idx[axis] = 2
        vol[tuple(idx)] = 1.0
        n = np.asarray(ch03.zh_normal(vol), float)
        assert n.shape == (3,), f"zh_normal must return 3 numbers, got shape {n.shape}"
        others = [i for i in range(3) if i != axis]
        assert n[axis] > 0 and np.allclose(n[others], 0), \
            f"a step rising along axis {axis} must give a normal along +axis {axis}"


@public_check("3.3", hint="the neighbour closest to direction theta, and the two 45 degrees "
                          "either side; behind is the same around theta + pi")
def check_end_neighbours(ch03):
    """end_neighbours gives three 8-neighbours ahead and their mirror images behind"""
    for theta in (0.3, 1.9, -2.4):
        ahead, behind = (np.asarray(x) for x in ch03.end_neighbours(theta))
        assert ahead.shape == (3, 2) and behind.shape == (3, 2), \
            "return two (3, 2) arrays of (drow, dcol)"
        assert np.all(np.abs(ahead) <= 1) and not np.any(np.all(ahead == 0, axis=1)), \
            "the offsets must be 8-neighbours (not the pixel itself)"
        assert {tuple(p) for p in -ahead} == {tuple(p) for p in behind}, \
            "the neighbours behind must be those ahead, reflected through the pixel"


@public_check("3.3", hint="a pixel with no compatible neighbours is type 0 at both ends, so "
                          "Table 3.1 decrements it")
def check_relaxation_basics(ch03):
    """relax_gradient_edges keeps confidences in [0, 1] and weakens an isolated pixel"""
    mag = np.zeros((7, 7))
    mag[3, 3] = 1.0
    C = np.asarray(ch03.relax_gradient_edges(mag, np.zeros((7, 7)), 0.2, 0.1, 1), float)
    assert C.shape == (7, 7), f"return one confidence per pixel, got shape {C.shape}"
    assert C.min() >= 0 and C.max() <= 1, "confidences must stay within [0, 1]"
    assert C[3, 3] < 1.0, "an isolated edge pixel must lose confidence"

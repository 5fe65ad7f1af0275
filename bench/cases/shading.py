"""Shading and the other §3.4-3.7 algorithms without a library peer (Ballard & Brown §3.5-3.7),
timed for their growth: photometric stereo (Eqs. 3.43-3.47), Ikeuchi's shape from shading
(Algorithm 3.3), multiframe Horn-Schunck (Algorithm 3.5), hierarchical edge detection
(Algorithm 3.7)."""
import numpy as np

from bench.cases._images import gray
from bench.harness import Case


def _photometric(n):
    import cvlib
    return cvlib.data.photometric_sphere(shape=(n, n), radius=0.4 * n)


def _photometric_stereo(scene):
    from cvlib.shading import photometric_stereo
    return photometric_stereo(scene["images"], scene["sources"])


def _sfs_input(n):
    import cvlib
    ball = cvlib.data.lambert_sphere(shape=(n, n), radius=0.44 * n, source=(0.3, 0.2))
    from cvlib.shading import occluding_contour
    limb, phi = occluding_contour(ball.mask)
    return ball, limb, phi


def _shape_from_shading(inputs):
    from cvlib.shading import lambert_R, shape_from_shading
    ball, limb, phi = inputs
    return shape_from_shading(ball.image, lambert_R(0.3, 0.2, "stereographic"), limb,
                              np.where(limb, -2 * np.cos(phi), 0), np.where(limb, -2 * np.sin(phi), 0),
                              mask=ball.mask, lam=0.5, n_iter=500)


def _frames(n):
    from cvlib.data.moving_patterns import translating_pattern
    return translating_pattern((n, n), 8, velocity=(0.4, 0.2), kind="texture")


def _multiframe(frames):
    from cvlib.flow import horn_schunck_multiframe
    return horn_schunck_multiframe(frames, iters_per_frame=10)


def _hierarchical(f):
    from cvlib.matching import hierarchical_edges
    K = f.shape[0].bit_length() - 1
    return hierarchical_edges(f, K - 3, 40.0)


ch3 = dict(chapter="3")
CASES = [
    Case("shading.photometric_stereo", None, _photometric, _photometric_stereo,
         note="three sources, a checker-albedo sphere; no library peer", **ch3),
    Case("shading.shape_from_shading (500 sweeps)", None, _sfs_input, _shape_from_shading,
         sizes=(64, 128, 256), note="Algorithm 3.3 on a Lambertian sphere, stereographic "
                                    "coordinates, limb boundary condition; no library peer",
         **ch3),
    Case("flow.horn_schunck_multiframe (8 frames)", None, _frames, _multiframe,
         note="Algorithm 3.5, 10 sweeps a frame; no library peer", **ch3),
    Case("matching.hierarchical_edges", None, lambda n: gray("camera", n), _hierarchical,
         note="Algorithm 3.7 from three levels above the image, max-difference operator; no "
              "library peer", **ch3),
]

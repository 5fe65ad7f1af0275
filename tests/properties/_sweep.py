"""The public image functions of cvlib and a valid call of each, for the bad-input sweep.

An image function is a public name (a package's or top-level module's ``__all__``) whose first
parameter is named as an image (``f``, ``img``, ``rgb``, ``labels`` ...). Its other required
arguments come from FILL by name, or from CALLS for the functions whose arguments need more
than a name can say; :func:`valid_call` tries the candidate images in turn.
"""
from __future__ import annotations

import importlib
import inspect

import numpy as np

import cvlib

# Packages that are not algorithms: figures, explorers, the grader, the book's machinery.
NOT_ALGORITHMS = {"plot", "explore", "grading", "checks", "registry", "data", "book", "cli",
                  "doctor", "exercises", "notebooks"}

_rng = np.random.default_rng(0)
GREY = _rng.random((12, 12))
LEVELS = (GREY * 255).astype(np.uint8)
RGB = _rng.random((12, 12, 3))
STACK = _rng.random((4, 12, 12))
LABELS = np.repeat(np.repeat(np.array([[1, 2], [3, 4]]), 6, axis=0), 6, axis=1)
BINARY = GREY > 0.5

# Candidate images by the name of the first parameter (tried in order).
IMAGES = {
    "rgb": [RGB], "frames": [STACK], "images": [STACK, [GREY, GREY]], "vol": [STACK],
    "labels": [LABELS], "mask": [BINARY], "binary": [BINARY],
}
IMAGE_NAMES = {"f", "img", "image", "frame", "exposure_img", "radiance_img", "impedance_img",
               "slice_image", "f0", "f_mod", "texture", "irradiance", "s", "mag", "q",
               "cost", "score"} | set(IMAGES)
_rr, _cc = np.mgrid[:64, :64]
GREY64 = _rng.random((64, 64)) * (np.hypot(_rr - 31.5, _cc - 31.5) < 28)   # 0 outside a disk
SIGNAL = _rng.random(16)
DEFAULT_IMAGES = [GREY, LEVELS, BINARY, RGB, GREY64, SIGNAL]

# Not image functions, though their first parameter is called f: a focal length, a function
# of x, a modulation frequency.
NOT_IMAGES = {"cvlib.imaging.fixation_depth", "cvlib.imaging.perspective_matrix",
              "cvlib.imaging.sift", "cvlib.sampling.sample", "cvlib.sampling.sample2d",
              "cvlib.ranging.ambiguity_interval",
              "cvlib.sampling.axial_to_offset", "cvlib.sampling.hex_centers"}  # q: hex axial


def _lambert():
    from cvlib.shading import lambert_R
    R = lambert_R(0.3, 0.2)
    ring = np.zeros((12, 12), bool)
    ring[0], ring[-1], ring[:, 0], ring[:, -1] = True, True, True, True
    return dict(reflectance=R, fixed=ring, p0=np.zeros((12, 12)), q0=np.zeros((12, 12)),
                n_iter=2)


def _semantic():
    from cvlib.regions import H_range  # noqa: F401  (the growing itself needs only callables)
    return dict(T1=0.3, T2=0.6, T3=0.8, c1=1.0, c2=1.0, region_model=lambda m: np.ones(2) / 2,
                boundary_model=lambda m: np.ones((2, 2)) / 4, interpretations=["a", "b"])


def _edge_template():
    from cvlib.boundary_search import edge_template_from_mask
    offsets, orient = edge_template_from_mask(BINARY[:8, :8] | True)
    return dict(phi=np.zeros((12, 12)), offsets=offsets, orient=orient)


def _rtable():
    from cvlib.hough import build_rtable
    square = np.zeros((8, 8))
    square[2:6, 2:6] = 1.0
    return dict(phi=np.zeros((12, 12)), rtable=build_rtable(square))


# Valid calls that a name cannot say: qualified name -> (image, keyword arguments); a callable
# builds the arguments on first use.
CALLS = {
    "cvlib.boundary_search.adjust_prior": (
        GREY64, dict(prior=np.column_stack([32 + 17 * np.sin(np.linspace(0, 6, 40)),
                                            32 + 17 * np.cos(np.linspace(0, 6, 40))]))),
    "cvlib.boundary_search.curve_support": (BINARY, dict(curves=[[[1, 1], [1, 8]]])),
    "cvlib.contours.follow_surface_3d": (STACK, dict(seed=(1, 6, 6), s_thresh=0.01)),
    "cvlib.devices.ccd_expose": (GREY, dict(t=1.0)),
    "cvlib.devices.expose_film": (GREY, dict(t=1.0)),
    "cvlib.dynprog.keypoint_templates": ([GREY], dict(keypoints=[[[5, 5]]], size=3)),
    "cvlib.dynprog.locate_keypoints": (GREY, dict(templates=[np.eye(3), np.eye(3)],
                                                  expected_angles=[np.pi / 2], L=2)),
    "cvlib.dynprog.template_score": (GREY, dict(T=np.eye(3))),
    "cvlib.edges.model_directed": (GREY, dict(line=(4.5, 0.0))),
    "cvlib.filtering.frequency_filter": (GREY, dict(H=np.ones((12, 12)))),
    "cvlib.filtering.subtract_background": (GREY, dict(fb=GREY)),
    "cvlib.fourier.shift": (GREY, dict(a=(1.0, 2.0))),
    "cvlib.guided_search.find_organs": (3 * GREY64, {}),
    "cvlib.guided_search.find_ships": (GREY64, dict(labels=np.ones((64, 64), int))),
    "cvlib.guided_search.register_map": (GREY64, dict(map_labels=np.ones((64, 64), int))),
    "cvlib.imaging.flatfield_correct": (GREY, dict(falloff=np.ones((12, 12)))),
    "cvlib.imaging.render_through_lens": (GREY, dict(D=2.0, f_pixels=10.0, n_r=2, n_phi=4)),
    "cvlib.matching.hierarchical_edges": (GREY64[:32, :32], dict(start_level=2,
                                                                 thresholds=0.05)),
    "cvlib.regions.check_partition": (GREY, dict(labels=LABELS, H=lambda f, m: True)),
    "cvlib.regions.quadtree": (GREY, dict(T=0.5)),
    "cvlib.regions.split_and_merge": (GREY, dict(T=0.5)),
    "cvlib.semantic.measure_boundary": (GREY, dict(labels=LABELS, i=1, j=2)),
    "cvlib.semantic.semantic_region_growing": (GREY, _semantic),
    "cvlib.semantic.training_samples": (GREY, dict(truth=LABELS, fragments=LABELS)),
    "cvlib.shading.photometric_stereo": (STACK[:3], dict(sources=np.eye(3))),
    "cvlib.shading.shape_from_shading": (GREY, _lambert),
    "cvlib.texture.correlation_length": (GREY, dict(max_shift=4)),
    "cvlib.texture.displacement_dissimilarity": (GREY, dict(max_shift=4)),
    "cvlib.texture.resolution_lattice": (GREY, dict(max_shift=4)),
    "cvlib.threshold.chow_kaneko": (GREY64, dict(block=(16, 16))),
    "cvlib.threshold.histogram3d_segment": (np.repeat(BINARY[..., None], 3, -1) * 0.8 + 0.1,
                                            dict(min_count=1)),
    "cvlib.tomography.fourier_slice": (GREY64, dict(theta_deg=30.0)),
    "cvlib.tomography.radon": (GREY64, dict(theta_deg=[0.0, 45.0])),
    "cvlib.boundary_search.divide_and_conquer": (GREY, dict(A=(2, 2), B=(9, 9))),
    "cvlib.boundary_search.edge_template_counts": (GREY, _edge_template),
    "cvlib.boundary_search.edge_template_search": (GREY, _edge_template),
    "cvlib.edges.threshold": (GREY, dict(T=0.5)),
    "cvlib.graph_search.stroke_mask": (GREY, dict(phi=np.zeros((12, 12)), thresh=0.5)),
    "cvlib.hough.generalized_hough": (GREY, _rtable),
    "cvlib.hough.hough_circle_gradient": (GREY, dict(phi=np.zeros((12, 12)), radii=[2, 3])),
    "cvlib.texture.sgld_stack": (LEVELS // 64, dict(ds=[1], thetas=[0.0])),
}

# Other required arguments, by name.
FILL = {
    "t": np.ones((3, 3)) + np.eye(3), "g": GREY, "f1": GREY, "labels": LABELS, "mask": BINARY,
    "T": 0.5, "T1": 0.3, "T2": 0.6, "T3": 0.8, "center": (6, 6), "r_max": 5, "s_thresh": 0.01,
    "level": 0.5, "n": 2, "shape": (12, 12), "factor": 2, "bits": 4, "a": 2.0, "H": None,
    "start": (6, 6), "seed": (6, 6), "window": 3, "start_level": 4, "tol": 0.5, "levels": 256,
    "normal": (0.0, 0.0, 1.0), "focal": 10.0, "theta": 0.3, "theta_deg": 10.0, "N": 4,
    "cutoff": 0.2, "dx": 1.0, "dy": 1.0, "dz": 1.0, "d": 1, "D": 2, "i": (2, 2), "j": (3, 3),
    "psf": np.ones((3, 3)) / 9, "templates": [np.ones((3, 3))], "truth": BINARY,
    "labels0": LABELS, "x0": 0.0, "c1": (0.0, 0.0), "c2": (1.0, 1.0), "out_shape": (6, 6),
    "falloff": 0.1, "theta_max": 0.5, "p0": 0.0, "q0": 0.0, "thresholds": [0.3, 0.6],
    "fixed": None, "reflectance": None, "operator": "sobel", "matrix": np.eye(3),
    "phi": np.zeros((12, 12)), "goal": (10, 10), "ideal": BINARY, "points": [[2, 2], [3, 5]],
}


def image_functions():
    """``(qualified name, function, first parameter)`` of every public image function."""
    out = []
    for pkg in cvlib._submodules():
        if pkg in NOT_ALGORITHMS:
            continue
        module = importlib.import_module(f"cvlib.{pkg}")
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if not inspect.isfunction(obj):
                continue
            params = list(inspect.signature(obj).parameters.values())
            if params and params[0].name in IMAGE_NAMES and \
                    f"cvlib.{pkg}.{name}" not in NOT_IMAGES:
                out.append((f"cvlib.{pkg}.{name}", obj, params[0].name))
    return sorted(out, key=lambda e: e[0])


def required(fn):
    return [p for p in list(inspect.signature(fn).parameters.values())[1:]
            if p.default is p.empty and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]


def valid_call(qualname, fn, first):
    """Keyword arguments (without the image) and an image for which `fn` runs, or None."""
    if qualname in CALLS:
        image, kwargs = CALLS[qualname]
        kwargs = kwargs() if callable(kwargs) else kwargs
        fn(image, **kwargs)                 # must run: a CALLS entry that fails is a bug here
        return image, kwargs
    kwargs = {}
    for p in required(fn):
        if p.name not in FILL:
            return None
        kwargs[p.name] = FILL[p.name]
    for image in IMAGES.get(first, DEFAULT_IMAGES):
        try:
            fn(image, **kwargs)
        except Exception:
            continue
        return image, kwargs
    return None

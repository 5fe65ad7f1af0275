"""Resolution pyramids (Ballard & Brown §3.7): consolidation and the pyramid built from it,
against scikit-image and OpenCV, and binary-search correlation (Algorithm 3.6) against an
exhaustive skimage.feature.match_template search."""
import numpy as np

from bench.cases._images import gray
from bench.harness import Case, max_abs, point_distance


def _image(n):
    return gray("camera", n)


def _consolidate(f):
    from cvlib.pyramids import consolidate
    return consolidate(f)


def _downscale_local_mean(f):
    from skimage.transform import downscale_local_mean
    return downscale_local_mean(f, (2, 2))


def _cv2_area(f):
    import cv2
    return cv2.resize(f, (f.shape[1] // 2, f.shape[0] // 2), interpolation=cv2.INTER_AREA)


def _build(f):
    from cvlib.pyramids import build
    return build(f)


def _skimage_pyramid(f):
    from skimage.transform import downscale_local_mean
    pyr = [f]
    while min(pyr[-1].shape) >= 2:
        pyr.append(downscale_local_mean(pyr[-1], (2, 2)))
    return pyr


def _skimage_gaussian(f):
    from skimage.transform import pyramid_gaussian
    return list(pyramid_gaussian(f, downscale=2, preserve_range=True))


def _cv2_pyrdown(f):
    import cv2
    pyr = [f]
    while min(pyr[-1].shape) >= 2:
        pyr.append(cv2.pyrDown(pyr[-1]))
    return pyr


def _level1(a, b):
    """Largest difference on pyramid level 1 (a box and a Gaussian low-pass differ near edges)."""
    return max_abs(a[1], b[1])


def _levels(a, b):
    return max(max_abs(x, y) for x, y in zip(a, b)) if len(a) == len(b) else float("inf")


# Algorithm 3.6: find a 16 x 16 feature of a reference image in a shifted copy.
SHIFT = (9, -13)


def _search_input(n):
    ref = gray("camera", n)
    img = np.roll(ref, SHIFT, axis=(0, 1))
    return ref, (n // 2 + n // 64, n // 2 - n // 12), img


def _binary_search(inputs):
    from cvlib.matching import binary_search_correlation
    ref, rc, img = inputs
    r, c, _ = binary_search_correlation(ref, rc, img, n=16)
    return np.array([[r, c]])


def _match_template(inputs):
    from skimage.feature import match_template
    ref, (r, c), img = inputs
    window = ref[r - 8:r + 8, c - 8:c + 8]
    scores = match_template(img, window)
    i, j = np.unravel_index(np.argmax(scores), scores.shape)
    return np.array([[i + 8, j + 8]])


def _search_error(found, inputs):
    ref, (r, c), img = inputs
    return float(np.hypot(found[0, 0] - (r + SHIFT[0]), found[0, 1] - (c + SHIFT[1])))


CASES = [
    Case("pyramids.consolidate", "skimage.transform.downscale_local_mean", _image, _consolidate,
         _downscale_local_mean, max_abs, "max abs diff", tolerance=1e-9, chapter="3"),
    Case("pyramids.consolidate (vs OpenCV)", "cv2.resize(INTER_AREA)", _image, _consolidate,
         _cv2_area, max_abs, "max abs diff", tolerance=1e-9, chapter="3",
         plan="Four strided numpy additions (well under a millisecond at 512²) against one SIMD "
              "pass; a 2-3x gap on a sub-millisecond call. Nothing to gain that a reader "
              "would notice."),
    Case("pyramids.build", "skimage.transform.downscale_local_mean, per level", _image, _build,
         _skimage_pyramid, _levels, "max abs diff (all levels)", tolerance=1e-9, chapter="3"),
    Case("pyramids.build (vs Gaussian)", "skimage.transform.pyramid_gaussian", _image, _build,
         _skimage_gaussian, _level1, "max abs diff, level 1 (grey levels)", chapter="3",
         note="different low-pass: Gaussian (sigma 2/3) instead of the book's 2 x 2 mean"),
    Case("pyramids.build (vs OpenCV pyrDown)", "cv2.pyrDown, per level", _image, _build,
         _cv2_pyrdown, _level1, "max abs diff, level 1 (grey levels)", chapter="3",
         note="different low-pass: 5 x 5 binomial instead of the book's 2 x 2 mean",
         plan="As for consolidate: a whole pyramid costs a few milliseconds; OpenCV's "
              "compiled pyrDown is faster still, and computes a different filter."),
    Case("matching.binary_search_correlation", "skimage.feature.match_template + argmax",
         _search_input, _binary_search, _match_template, point_distance,
         "peak distance (px)", tolerance=0.0, error=_search_error,
         error_metric="distance to the true position (px)", chapter="3", smoke_size=64,
         note="coarse-to-fine search (Algorithm 3.6) against exhaustive NCC"),
]

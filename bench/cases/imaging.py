"""Chapter 2 (image formation and digital images): tomography (§2.3.3) against
skimage.transform radon/iradon, colour transforms (§2.2.5) against skimage.color, distances
(§2.2.6) against scipy.ndimage's distance transforms, and FFT convolution (§2.2.4) against
scipy.signal.fftconvolve."""
import numpy as np

from bench.cases._images import colour, gray
from bench.harness import Case, max_abs, rel_max_abs

ANGLES = np.arange(180.0)       # the early scanners: 180 projections, 1 degree apart


def _disc(n, margin=0.0):
    r, c = np.mgrid[0:n, 0:n] - (n - 1) / 2
    return np.hypot(r, c) < n / 2 - margin


def _phantom(n):
    """The Shepp-Logan phantom, zero outside the inscribed circle (resizing blurs its rim)."""
    return gray("shepp_logan_phantom", n, top=1.0) * _disc(n, 1.0)


def _radon(f):
    from cvlib.tomography import radon
    return radon(f, ANGLES, circle=True)


def _sk_radon(f):
    from skimage.transform import radon
    return radon(f, ANGLES, circle=True, preserve_range=True)


def _sinogram(n):
    from skimage.transform import radon
    return radon(_phantom(n), ANGLES, circle=True, preserve_range=True)


def _fbp(sino):
    from cvlib.tomography import fbp
    return fbp(sino, ANGLES, kernel="book")


def _iradon(sino):
    from skimage.transform import iradon
    return iradon(sino, ANGLES, circle=True, filter_name="ramp", preserve_range=True)


def _rms_inside(a, b):
    inside = _disc(a.shape[0], 2.0)
    return float(np.sqrt(np.mean((a[inside] - b[inside]) ** 2)))


def _astronaut(n):
    return colour("astronaut", n)


def _yiq(rgb):
    from cvlib.color import rgb2yiq
    return rgb2yiq(rgb, coeffs="ntsc")


def _sk_yiq(rgb):
    from skimage.color import rgb2yiq
    return rgb2yiq(rgb)


def _ihs(rgb):
    from cvlib.color import rgb2ihs
    return rgb2ihs(rgb)


def _sk_hsv(rgb):
    from skimage.color import rgb2hsv
    return rgb2hsv(rgb)


def _centre(n):
    return (n, n), (n // 3, n // 2)


def _distance_map(inputs):
    from cvlib.sampling import distance_map
    return distance_map(*inputs, metric="euclidean")


def _edt(inputs):
    from scipy import ndimage as ndi
    shape, (r, c) = inputs
    seed = np.ones(shape, bool)
    seed[r, c] = False
    return ndi.distance_transform_edt(seed)


def _path_distance(connectivity):
    def run(inputs):
        from cvlib.sampling import path_distance_map
        return path_distance_map(*inputs, connectivity=connectivity)
    return run


def _cdt(metric):
    def run(inputs):
        from scipy import ndimage as ndi
        shape, (r, c) = inputs
        seed = np.ones(shape, bool)
        seed[r, c] = False
        return ndi.distance_transform_cdt(seed, metric=metric).astype(float)
    return run


def _blur_input(n):
    g = np.exp(-0.5 * (np.arange(-15, 16) / 5.0) ** 2)
    return gray("camera", n), np.outer(g, g) / np.outer(g, g).sum()


def _convolve(inputs):
    from cvlib.fourier import convolve
    return convolve(*inputs, mode="same")


def _fftconvolve(inputs):
    from scipy.signal import fftconvolve
    return fftconvolve(*inputs, mode="same")


ch2 = dict(chapter="2")
CASES = [
    Case("tomography.radon", "skimage.transform.radon", _phantom, _radon, _sk_radon,
         rel_max_abs, "max abs diff / max", tolerance=0.05, requires=("cvlib.tomography",),
         note="180 angles; both sample the rotated image bilinearly",
         plan="Both sample the image bilinearly along the rays and agree to 2e-14. cvlib built "
              "two n x n coordinate arrays per angle for ndimage.map_coordinates (1.3 s at "
              "512², 2.5x), then handed the rotation matrix to ndimage.affine_transform "
              "(1.2-1.25 s, 2.3x: ndimage's general spline code, ~6.5 ms per 512² sampling, "
              "against skimage's compiled bilinear warp). Now one rotation serves two angles: "
              "the rotated image summed along its rows is the projection at theta, along its "
              "columns the one at theta + 90 degrees, so 180 angles 1 degree apart need 90 "
              "interpolations (an angle without its partner gets its own). A/B at 512², three "
              "alternating runs each at load 6-8: 1.6-2.6x before, 1.1-1.35x after (cvlib "
              "4.1-5.1 s -> 1.3-2.1 s), the same projections (a property test against one "
              "sampling per angle: odd and even sides, angles without a partner, repeats).",
         **ch2),
    Case("tomography.fbp (book kernel)", "skimage.transform.iradon (ramp)", _sinogram, _fbp,
         _iradon, _rms_inside, "RMS difference inside the circle (phantom range 0-1)",
         tolerance=0.05, requires=("cvlib.tomography",), **ch2),
    Case("color.rgb2yiq (ntsc)", "skimage.color.rgb2yiq", _astronaut, _yiq, _sk_yiq,
         max_abs, "max abs diff", tolerance=1e-6, requires=("cvlib.color.spaces",), **ch2),
    Case("color.rgb2ihs", "skimage.color.rgb2hsv", _astronaut, _ihs, _sk_hsv,
         requires=("cvlib.color.spaces",), **ch2,
         note="different spaces (the book's IHS: I = R + G + B, hue by arccos; HSV: hexcone); "
              "timing only"),
    Case("sampling.distance_map (euclidean)", "scipy.ndimage.distance_transform_edt",
         _centre, _distance_map, _edt, max_abs, "max abs diff", tolerance=1e-9,
         requires=("cvlib.sampling.grids",), **ch2),
    Case("sampling.path_distance_map (4-paths)", "scipy.ndimage.distance_transform_cdt "
         "(taxicab)", _centre, _path_distance(4), _cdt("taxicab"), max_abs, "max abs diff",
         tolerance=0.0, requires=("cvlib.sampling.grids",), **ch2,
         plan="A breadth-first wavefront, one whole-image step per unit of distance: O(n³) for "
              "an n x n image (exponent 1.5), where the two-pass chamfer transform is O(n²). "
              "The wavefront handles masks (geodesic distance), which the chamfer passes do not; "
              "for the unmasked case the closed form (distance_map) is the fast route."),
    Case("sampling.path_distance_map (8-paths)", "scipy.ndimage.distance_transform_cdt "
         "(chessboard)", _centre, _path_distance(8), _cdt("chessboard"), max_abs,
         "max abs diff", tolerance=0.0, requires=("cvlib.sampling.grids",), **ch2,
         plan="As for 4-paths."),
    Case("fourier.convolve (same)", "scipy.signal.fftconvolve (same)", _blur_input, _convolve,
         _fftconvolve, max_abs, "max abs diff", tolerance=1e-8, requires=("cvlib.fourier",),
         note="31 x 31 Gaussian kernel",
         plan="Was complex FFTs at the exact padded size (0.044 s, 6.9x); now real FFTs "
              "(rfftn) at scipy.fft.next_fast_len sizes, as fftconvolve: 0.005 s, 0.9x, "
              "the same result to rounding.", **ch2),
]

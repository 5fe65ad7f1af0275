"""Edge operators (Ballard & Brown §3.3.1) against scipy.ndimage, scikit-image and OpenCV."""
import numpy as np

from bench.cases._images import gray
from bench.harness import Case, max_abs


def _image(n):
    return gray("camera", n)


def _cvlib_sobel(f):
    from cvlib.edges import sobel
    return sobel(f)


def _scipy_sobel(f):
    from scipy import ndimage as ndi
    return ndi.sobel(f, axis=1), ndi.sobel(f, axis=0)


def _cv2_sobel(f):
    import cv2
    gx = cv2.Sobel(f, cv2.CV_64F, 1, 0, ksize=3, borderType=cv2.BORDER_REFLECT)
    gy = cv2.Sobel(f, cv2.CV_64F, 0, 1, ksize=3, borderType=cv2.BORDER_REFLECT)
    return gx, gy


def _pair_diff(a, b):
    return max(max_abs(a[0], b[0]), max_abs(a[1], b[1]))


def _cvlib_prewitt(f):
    from cvlib.edges import prewitt
    return prewitt(f)


def _scipy_prewitt(f):
    from scipy import ndimage as ndi
    return ndi.prewitt(f, axis=1), ndi.prewitt(f, axis=0)


def _cv2_prewitt(f):
    import cv2
    kx = np.array([[-1.0, 0.0, 1.0]] * 3)
    return (cv2.filter2D(f, cv2.CV_64F, kx, borderType=cv2.BORDER_REFLECT),
            cv2.filter2D(f, cv2.CV_64F, kx.T.copy(), borderType=cv2.BORDER_REFLECT))


def _cvlib_gradient(f):
    from cvlib.edges import gradient
    return gradient(f, "sobel")[0] * np.sqrt(2)   # skimage: |(gx, gy)| / sqrt(2), masks / 4


def _skimage_sobel(f):
    from skimage.filters import sobel
    return sobel(f)


def _cvlib_roberts(f):
    from cvlib.edges import roberts
    return roberts(f)[0]


def _skimage_roberts(f):
    from skimage.filters import roberts_neg_diag, roberts_pos_diag
    return np.hypot(roberts_pos_diag(f), roberts_neg_diag(f))[:-1, :-1]


exact = dict(agree=_pair_diff, metric="max abs diff", tolerance=1e-9, chapter="3")
def _cvlib_laplacian(f):
    from cvlib.edges import laplacian_bb
    return -4.0 * laplacian_bb(f)        # the book's L is -1/4 of the usual Laplacian


def _scipy_laplace(f):
    from scipy import ndimage as ndi
    return ndi.laplace(f, mode="reflect")


def _cv2_laplacian(f):
    import cv2
    return cv2.Laplacian(f, cv2.CV_64F, ksize=1, borderType=cv2.BORDER_REFLECT)


def _cvlib_kirsch(f):
    from cvlib.edges import kirsch
    return kirsch(f)[0]


def _cv2_kirsch(f):
    import cv2

    from cvlib.edges import kirsch_masks
    responses = [cv2.filter2D(f, cv2.CV_64F, m, borderType=cv2.BORDER_REFLECT)
                 for m in kirsch_masks()]
    return np.maximum(1.0, np.max(responses, axis=0))


def _relax_input(n):
    from cvlib.edges import crack_edges
    f = gray("camera", n)
    Hc, Vc = crack_edges(f)
    top = max(Hc.max(), Vc.max())
    return Hc / top, Vc / top


def _relax(cracks):
    from cvlib.edges import relax
    return relax(cracks=cracks, n_iter=5)


CASES = [
    Case("edges.sobel", "scipy.ndimage.sobel", _image, _cvlib_sobel, _scipy_sobel, **exact),
    Case("edges.sobel (vs OpenCV)", "cv2.Sobel", _image, _cvlib_sobel, _cv2_sobel, **exact,
         plan="OpenCV runs a separable, SIMD, multi-threaded filter; cvlib correlates the "
              "printed 3 x 3 mask with scipy.ndimage (as fast as scipy.ndimage.sobel). "
              "Measured: two 1-D passes per derivative (ndimage.correlate1d, four in all) "
              "take 7 ms at 512² against 3.7 ms for the two 3 x 3 correlations, so the "
              "printed mask stays; the gap is OpenCV's SIMD."),
    Case("edges.prewitt", "scipy.ndimage.prewitt", _image, _cvlib_prewitt, _scipy_prewitt,
         **exact),
    Case("edges.prewitt (vs OpenCV)", "cv2.filter2D", _image, _cvlib_prewitt, _cv2_prewitt,
         **exact, plan="As for Sobel: OpenCV's SIMD filter against scipy.ndimage."),
    Case("edges.gradient (Sobel magnitude)", "skimage.filters.sobel", _image, _cvlib_gradient,
         _skimage_sobel, max_abs, "max abs diff", tolerance=1e-9, chapter="3",
         plan="Two 3 x 3 correlations, then hypot and arctan2 for the direction, which "
              "skimage.filters.sobel does not compute (magnitude only)."),
    Case("edges.roberts", "skimage.filters.roberts_pos/neg_diag", _image, _cvlib_roberts,
         _skimage_roberts, max_abs, "max abs diff", tolerance=1e-9, chapter="3"),
    Case("edges.laplacian_bb", "scipy.ndimage.laplace", _image, _cvlib_laplacian,
         _scipy_laplace, **exact),
    Case("edges.laplacian_bb (vs OpenCV)", "cv2.Laplacian(ksize=1)", _image, _cvlib_laplacian,
         _cv2_laplacian, **exact, plan="As for Sobel: OpenCV's SIMD filter against "
                                       "scipy.ndimage.correlate."),
    Case("edges.kirsch", "cv2.filter2D x 8 masks + max", _image, _cvlib_kirsch,
         _cv2_kirsch, max_abs, "max abs diff", tolerance=1e-9, chapter="3",
         plan="Eight scipy.ndimage correlations (0.031 s at 512², 4.3x) are now 5 S_k - 3 T_k "
              "from the eight neighbour images, Eq. 3.27 as written (exact on integer "
              "images): 0.024-0.025 s, 3.3x. Then: 5 S_k - 3 T_k = 8 S_k - 3 R with the ring "
              "sum R the same for every k, so the best mask is the largest S_k, kept as a "
              "running maximum (np.maximum, copyto where larger) instead of an 8-deep stack "
              "and its argmax: 3.0x -> 1.7x, the same magnitudes and directions."),
    Case("edges.relax (5 iterations)", None, _relax_input, _relax, chapter="3",
         note="Algorithm 3.1; no library peer"),
]

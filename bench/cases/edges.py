"""Edge operators (Ballard & Brown §3.3.1) against scipy.ndimage, scikit-image and OpenCV."""
import numpy as np

from bench.harness import Case, max_abs


def _image(n):
    from skimage.data import camera
    from skimage.transform import resize
    return resize(camera().astype(float), (n, n), preserve_range=True, anti_aliasing=False)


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


def _cvlib_roberts(f):
    from cvlib.edges import roberts
    return roberts(f)[0]


def _skimage_roberts(f):
    from skimage.filters import roberts_neg_diag, roberts_pos_diag
    return np.hypot(roberts_pos_diag(f), roberts_neg_diag(f))[:-1, :-1]


CASES = [
    Case("edges.sobel", "scipy.ndimage.sobel", _image, _cvlib_sobel, _scipy_sobel, _pair_diff,
         "max abs diff"),
    Case("edges.sobel (vs OpenCV)", "cv2.Sobel", _image, _cvlib_sobel, _cv2_sobel, _pair_diff,
         "max abs diff"),
    Case("edges.prewitt", "scipy.ndimage.prewitt", _image, _cvlib_prewitt, _scipy_prewitt,
         _pair_diff, "max abs diff"),
    Case("edges.roberts", "skimage.filters.roberts_pos/neg_diag", _image, _cvlib_roberts,
         _skimage_roberts, max_abs, "max abs diff"),
]

"""Histogram equalisation (Ballard & Brown §3.2.2, Eqs. 3.13-3.15) against scikit-image and
OpenCV on a real photograph."""
import numpy as np

from bench.cases._images import gray, uint8
from bench.harness import Case, max_abs


def _image(n):
    return uint8(gray("moon", n))      # a low-contrast photograph


def _equalize(method):
    def run(f):
        from cvlib.filtering import equalize
        return equalize(f, method=method)
    return run


def _skimage(f):
    from skimage.exposure import equalize_hist
    return equalize_hist(f, nbins=256) * 255.0


def _cv2(f):
    import cv2
    return cv2.equalizeHist(f)


CASES = [
    Case("filtering.equalize", "skimage.exposure.equalize_hist (x 255)", _image,
         _equalize("book"), _skimage, max_abs, "max abs diff (grey levels)", tolerance=1.0,
         chapter="3", note="skimage interpolates the cumulative histogram at bin centres and "
                           "does not round; within one grey level of the book's q(p)"),
    Case("filtering.equalize (opencv)", "cv2.equalizeHist", _image, _equalize("opencv"), _cv2,
         max_abs, "max abs diff (grey levels)", tolerance=0.0, chapter="3",
         plan="cv2.equalizeHist is a single SIMD pass on uint8; cvlib's is numpy bincount + "
              "cumsum + lookup, all O(N) and under 5 ms at 512²: not worth changing."),
]

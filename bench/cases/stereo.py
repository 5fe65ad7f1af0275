"""Area-correlation stereo (Ballard & Brown §3.4.1) against OpenCV's StereoBM on random-dot
stereograms with known disparity; Marr-Poggio cooperative stereo (Algorithm 3.2) for growth."""
import numpy as np

from bench.harness import Case

D_MAX = 15                  # 16 disparities, StereoBM's smallest range
WINDOW = 9


def _stereogram(n):
    from cvlib.data.random_dots import random_dot_stereogram
    q = n // 8
    regions = [((q, 7 * q, q, 5 * q), 6), ((2 * q, 5 * q, 4 * q, 7 * q), 12)]
    return random_dot_stereogram((n, n), regions, seed=1)


def _block_match(s):
    from cvlib.stereo import block_match
    return block_match(s.left, s.right, window=WINDOW, d_min=0, d_max=D_MAX)


def _block_ssd(s):
    from cvlib.stereo import block_match
    return block_match(s.left, s.right, window=WINDOW, d_min=0, d_max=D_MAX, metric="ssd")


def _stereo_bm(s):
    import cv2
    bm = cv2.StereoBM_create(numDisparities=D_MAX + 1, blockSize=WINDOW)
    left = (s.left * 255).astype(np.uint8)
    right = (s.right * 255).astype(np.uint8)
    d = bm.compute(left, right).astype(float) / 16.0
    d[d < 0] = np.nan
    return d


def _valid(n):
    """Pixels away from the left band StereoBM leaves empty and from the image border."""
    m = D_MAX + WINDOW
    return (slice(m, n - m), slice(m, n - m))


def _agree(a, b):
    """Fraction of pixels where both give a disparity and the two are within 1 of each other."""
    win = _valid(a.shape[0])
    a, b = a[win], b[win]
    return float(np.mean(np.abs(a - b) <= 1))  # NaN compares False


def _error(d, s):
    """Fraction of visible pixels whose disparity is more than 1 off the truth (bad-1 rate)."""
    win = _valid(d.shape[0])
    ok = ~s.occluded[win]
    return float(np.mean(~(np.abs(d[win] - s.disparity[win]) <= 1)[ok]))


def _marr_poggio_input(n):
    from cvlib.data.random_dots import random_dot_stereogram
    q = n // 4
    return random_dot_stereogram((n, n), [((q, 3 * q, q, 3 * q), 2)], seed=2)


def _marr_poggio(s):
    from cvlib.stereo import marr_poggio
    return marr_poggio(s.left, s.right, d_range=(-3, 3))


CASES = [
    Case("stereo.block_match", "cv2.StereoBM (SAD, prefiltered)", _stereogram, _block_match,
         _stereo_bm, _agree, "fraction within 1 px of each other", tolerance=0.9,
         higher_is_better=True, error=_error, error_metric="bad-1 rate vs truth",
         chapter="3", smoke_size=96, note="NCC (the book's measure) against OpenCV's SAD",
         plan="StereoBM sums absolute differences of uint8 pixels with SIMD and sliding sums, "
              "multi-threaded; cvlib builds the NCC cost volume in float64 with box filters (three "
              "per disparity, plus the normalisation), O(H W D) like StereoBM. It is more "
              "accurate here (see the bad-1 rates) and takes 0.2-0.5 s for 16 disparities at "
              "512². Sharing the vertical half of the box filters between disparities would "
              "gain about 1.5x exactly; not worth obscuring the one-box-filter-per-statistic "
              "structure the section explains."),
    Case("stereo.block_match (SSD)", "cv2.StereoBM (SAD, prefiltered)", _stereogram,
         _block_ssd, _stereo_bm, _agree, "fraction within 1 px of each other",
         tolerance=0.9, higher_is_better=True, error=_error, error_metric="bad-1 rate vs truth",
         chapter="3", smoke_size=96, note="the closest cvlib measure to OpenCV's SAD",
         plan="As for NCC: one box filter per disparity against OpenCV's uint8 SIMD sums."),
    Case("stereo.marr_poggio", None, _marr_poggio_input, _marr_poggio, chapter="3",
         note="Algorithm 3.2; no library peer"),
]

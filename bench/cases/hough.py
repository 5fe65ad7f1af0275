"""Hough transforms (Ballard & Brown §4.3): lines and circles against skimage.transform and
OpenCV, the gradient circle Hough against cv2.HoughCircles, the generalised Hough transform
(Algorithm 4.3) against cv2.GeneralizedHoughBallard."""
import numpy as np

from bench.cases._images import gray, uint8
from bench.harness import Case, max_abs, point_distance

REQ = ("cvlib.hough",)


def _canny(name, n, sigma=2.0):
    from skimage.feature import canny
    return canny(gray(name, n), sigma=sigma)


def _line_edges(n):
    return _canny("camera", n)


def _hough_lines(edges):
    from cvlib.hough import hough_lines
    return hough_lines(edges)


def _sk_hough_line(edges):
    from skimage.transform import hough_line
    return hough_line(edges, theta=np.linspace(-np.pi / 2, np.pi / 2, 180, endpoint=False))


def _accumulators(a, b):
    return max_abs(a[0], b[0])


def _strongest_line(H, theta, rho):
    i, j = np.unravel_index(np.argmax(H), H.shape)
    t, r = float(theta[j]), float(rho[i])
    if t < 0:                                   # OpenCV: theta in [0, pi)
        t, r = t + np.pi, -r
    return np.array([[r, np.degrees(t)]])


def _cvlib_best_line(edges):
    return _strongest_line(*_hough_lines(edges))


def _cv2_best_line(edges):
    import cv2
    lines = cv2.HoughLines(edges.astype(np.uint8) * 255, 1, np.pi / 180, 1)
    r, t = lines[0, 0]
    return np.array([[float(r), np.degrees(float(t))]])


# --- circles without the gradient: every edge point votes on a ring
def _coin_edges(n):
    return _canny("coins", n), np.linspace(22, 34, 7).astype(int) * n // 384


def _hough_circle(inputs):
    from cvlib.hough import hough_circle
    edges, radii = inputs
    return hough_circle(edges, radii, normalize=True)


def _sk_hough_circle(inputs):
    from skimage.transform import hough_circle
    edges, radii = inputs
    return hough_circle(edges, radii, normalize=True)


# --- circles with the gradient, on disks with known centres
def _disks(n):
    rng = np.random.default_rng(3)
    rr, cc = np.mgrid[0:n, 0:n]
    truth = np.array([[0.3 * n, 0.3 * n, n / 10], [0.65 * n, 0.4 * n, n / 8],
                      [0.4 * n, 0.72 * n, n / 12]])
    f = np.full((n, n), 60.0)
    for r, c, R in truth:
        f[(rr - r) ** 2 + (cc - c) ** 2 <= R ** 2] = 180.0
    f += rng.normal(0, 8, f.shape)
    radii = np.arange(int(n / 14), int(n / 7) + 1)
    return f, radii, truth


def _gradient_circles(inputs):
    import cvlib
    from cvlib.hough import detect_circles, hough_circle_gradient
    f, radii, _ = inputs
    s, phi = cvlib.edges.gradient(f)
    A = hough_circle_gradient(s, phi, radii, mag_thresh=0.5 * s.max())
    return detect_circles(A, radii, num_peaks=3)[:, :2]


def _cv2_circles(inputs):
    import cv2
    f, radii, _ = inputs
    found = cv2.HoughCircles(uint8(f), cv2.HOUGH_GRADIENT, dp=1, minDist=int(radii[0]),
                             param1=100, param2=20, minRadius=int(radii[0]),
                             maxRadius=int(radii[-1]))
    if found is None:
        return np.zeros((0, 2))
    return found[0, :3, [1, 0]].T         # (x, y) -> (row, col)


def _centre_error(found, inputs):
    return point_distance(found, inputs[2][:, :2])


# --- the generalised Hough transform
def _ghough_input(n):
    import cv2
    m = 64
    model = np.zeros((m, m), np.uint8)
    cv2.rectangle(model, (10, 22), (52, 42), 255, -1)
    cv2.circle(model, (24, 22), 12, 255, -1)
    img = np.full((n, n), 40, np.uint8)
    at = (n // 3, n // 2)                       # top-left corner of the model in the image
    img[at[0]:at[0] + m, at[1]:at[1] + m] = np.maximum(img[at[0]:at[0] + m, at[1]:at[1] + m], model)
    rng = np.random.default_rng(5)
    img = np.clip(img + rng.normal(0, 4, img.shape), 0, 255).astype(np.uint8)
    return model, img, at


def _cvlib_ghough(inputs):
    import cvlib
    from cvlib.hough import build_rtable, generalized_hough
    model, img, _ = inputs
    table = build_rtable(model.astype(float), ref=(31.5, 31.5))
    s, phi = cvlib.edges.gradient(img.astype(float))
    A = generalized_hough(s, phi, table, mag_thresh=0.3 * s.max())[0, 0]
    return np.array([np.unravel_index(np.argmax(A), A.shape)], float)


def _cv2_ghough(inputs):
    import cv2
    model, img, _ = inputs
    g = cv2.createGeneralizedHoughBallard()
    g.setVotesThreshold(20)                     # default 100: near the maximum here
    g.setTemplate(cv2.Canny(model, 50, 150))
    pos, votes = g.detect(cv2.Canny(img, 50, 150))
    if pos is None:
        return np.zeros((0, 2))
    best = int(np.argmax(votes[0, :, 0]))
    return np.array([[pos[0, best, 1], pos[0, best, 0]]], float)     # (x, y) -> (row, col)


def _ghough_error(found, inputs):
    _, _, at = inputs
    return point_distance(found, [[at[0] + 31.5, at[1] + 31.5]])


ch4 = dict(chapter="4", requires=REQ)
CASES = [
    Case("hough.hough_lines", "skimage.transform.hough_line", _line_edges, _hough_lines,
         _sk_hough_line, _accumulators, "max abs diff of the accumulators", tolerance=0.0,
         note="Canny edges of the camera image; 180 angles, 1 px rho bins",
         plan="skimage's hough_line is a compiled loop over points and angles. cvlib loops "
              "over the angles in numpy: per angle, rho of every edge point (two products and "
              "a sum, in place), rounding halves away from zero (copysign, add, a truncating "
              "cast) and one bincount into that angle's column. It made (points x angles) "
              "blocks of 4000 points, ~12 passes over arrays that leave the cache and every "
              "block's count scattered over the whole accumulator (0.08 s, 5.8-6.4x); per angle "
              "the arrays (one value per point) stay in cache and each count is a histogram of "
              "2D + 1 bins. A/B at 512², three alternating runs each at load 6-7: 5.0-6.7x "
              "before, 1.4-1.7x after (CPU ratio 5.9-6.5 -> 1.7-1.8), the same accumulator "
              "(exactly skimage's, also at the ties and near-ties of a full image). Rejected, "
              "measured: adding the bin offset to rho before rounding (1.3x, but 8 bins of a "
              "full 300² image differ from skimage: the offset rounds near-halves such as "
              "x * 0.4999999999999999 into the next bin); float32 rho (3900 bins differ at "
              "512²); one matmul of [x, y, 1] with a (3 x angles) table per block of angles "
              "(no faster than the plain loop); a numba kernel (1.1-1.2x of skimage, but "
              "importing numba and loading the kernel from its cache took 0.8-2 s per process, "
              "1.7-2.2 s with compiling as in a fresh clone: dozens of calls at 512² to pay "
              "back).", **ch4),
    Case("hough.hough_lines (vs OpenCV)", "cv2.HoughLines (strongest line)", _line_edges,
         _cvlib_best_line, _cv2_best_line, point_distance,
         "distance between the strongest lines (px, degrees)", tolerance=1.5,
         note="OpenCV also extracts the peaks", plan="As for hough_lines (22x at first, 8.3-8.6x "
         "with blocks of points; per angle, in the same A/B: 7.4-10.2x before, 1.8-1.9x after).",
         **ch4),
    Case("hough.hough_circle", "skimage.transform.hough_circle", _coin_edges, _hough_circle,
         _sk_hough_circle, max_abs, "max abs diff of the accumulators", tolerance=1e-9,
         note="Canny edges of the coins image, 7 radii",
         plan="It made one weighted bincount (unit weights) and a range mask per radius: 2.3 s "
              "at 512², 20x. Now the votes go into an array padded by the largest radius, "
              "where none can fall outside, as the flat index of the pixel plus that of the "
              "offset, counted with an unweighted bincount: 0.31-0.35 s, 2.7-3.0x, the same "
              "accumulator. Counting in blocks of 2 million votes gained nothing measurable; "
              "the sum of the votes is the convolution of the edges with the ring (§4.3's "
              "matched filter), now by real FFTs rounded to the integer counts: 0.3-0.4x, "
              "the same accumulator.", **ch4),
    Case("hough.hough_circle_gradient + detect_circles", "cv2.HoughCircles (HOUGH_GRADIENT)",
         _disks, _gradient_circles, _cv2_circles, point_distance,
         "Hausdorff distance between the centre sets (px)", tolerance=3.0,
         error=_centre_error, error_metric="Hausdorff distance to the true centres (px)",
         smoke_size=256, note="three noisy disks; every radius from n/14 to n/7; the book's "
                              "45-degree window of gradient directions (dphi = pi/8)",
         plan="The book's method fills a 3-D accumulator (one plane per radius, each edge "
              "pixel voting over a window of directions): O(radii x edges x directions). "
              "OpenCV's HOUGH_GRADIENT votes for centres along the gradient lines once, then "
              "picks each centre's radius from a histogram: O(edges x R). The notebook uses a "
              "handful of radii; a two-stage variant would be a different algorithm (an "
              "exercise, not a replacement). Unit votes are now an unweighted count and the "
              "ray directions' sines and cosines are computed once: 0.48 -> 0.42 s at 512² "
              "(35x in this run, 30-40x before).", **ch4),
    Case("hough.generalized_hough", "cv2.GeneralizedHoughBallard", _ghough_input,
         _cvlib_ghough, _cv2_ghough, point_distance, "distance between the peaks (px)",
         tolerance=2.0, error=_ghough_error, error_metric="distance to the true reference (px)",
         smoke_size=128, note="a 64 x 64 model (box and disk) in a noisy image",
         plan="It made one full-image bincount per R-table bin (64 of them): 0.016 s, 16-17x; "
              "then the votes of all the bins were counted once per rotation: 0.012 s, 12x. Now "
              "the R-table's rows are concatenated once and every edge point is paired with the "
              "entries of the bins it reads, one vectorised pass per rotation and scale (no "
              "loop over the rows), the same accumulator (a test against Algorithm 4.3 voting "
              "one entry at a time): the voting went from 7.9 to 2.7 ms at 512² (CPU 3.4 -> "
              "2.5 ms, one process, load 6). The voting is no longer what costs: of the case's "
              "26 ms of CPU, 22 ms are the Sobel gradient of the whole image "
              "(cvlib.edges.gradient: two 3 x 3 correlations, hypot and arctan2 in float64), "
              "against OpenCV's whole detection (uint8 Canny of the image and the template, "
              "and its voting) at 1.7 ms, which the voting alone is within 1.6x of: the gap "
              "is that of edges.sobel (vs OpenCV). A/B of the case "
              "at 512², three alternating runs each at load 6: 21-35x before, 10-13x after "
              "(CPU ratio 13-17 -> 9-11).", **ch4),
]

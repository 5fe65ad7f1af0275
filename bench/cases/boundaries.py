"""Boundary detection (Ballard & Brown §4.4-4.6): dynamic programming across an image (Eq. 4.16)
against skimage.graph.MCP on the same forward-only graph, the A algorithm (Algorithm 4.4)
against skimage.graph.route_through_array, and contour following (§4.6) against
skimage.measure.find_contours and cv2.findContours."""
import numpy as np

from bench.cases._images import gray
from bench.harness import Case, point_distance


def _score(n):
    import cvlib
    return cvlib.edges.gradient(gray("camera", n))[0]


def _dp_columns(score):
    from cvlib.dynprog import dp_columns
    rows, _ = dp_columns(score, alpha=0.0, max_step=1)
    return rows


def _mcp(score):
    from skimage.graph import MCP
    R, K = score.shape
    m = MCP(score.max() - score, offsets=[(-1, 1), (0, 1), (1, 1)], fully_connected=False)
    cum, _ = m.find_costs([(r, 0) for r in range(R)], find_all_ends=True)
    end = (int(np.argmin(cum[:, -1])), K - 1)
    path = np.array(m.traceback(end))
    return path[np.argsort(path[:, 1]), 0]


def _dp_agree(a, b):
    return float(np.mean(a != b))


# --- the A algorithm along a disk's boundary
def _disk(n):
    import cvlib
    rng = np.random.default_rng(7)
    rr, cc = np.mgrid[0:n, 0:n]
    R, c0 = n // 3, n // 2
    f = np.where((rr - c0) ** 2 + (cc - c0) ** 2 <= R ** 2, 170.0, 70.0)
    f = f + rng.normal(0, 10, f.shape)
    s, phi = cvlib.edges.gradient(f)
    start, goal = (c0, c0 - R), (c0 + R, c0)           # west point, then south point
    return s, phi, start, goal


def _astar(inputs):
    from cvlib.graph_search import edge_path
    s, phi, start, goal = inputs
    path, _, _ = edge_path(s, phi, start, goal, h="chebyshev")
    return path


def _route(inputs):
    from skimage.graph import route_through_array
    s, phi, start, goal = inputs
    path, _ = route_through_array(s.max() - s + 1e-3, start, goal, fully_connected=True,
                                  geometric=False)
    return np.array(path)


# --- contour following
def _silhouette(n):
    from scipy import ndimage as ndi
    from skimage.transform import resize

    import cvlib
    horse = ~np.asarray(cvlib.data.load("horse"), bool)      # the horse is dark on white
    mask = resize(horse.astype(float), (n, n), order=0) > 0.5
    lab, k = ndi.label(mask)
    sizes = ndi.sum(mask, lab, range(1, k + 1))
    return lab == 1 + int(np.argmax(sizes))


def _moore(mask):
    from cvlib.contours import moore_trace
    return moore_trace(mask)


def _turtle(mask):
    from cvlib.contours import turtle_trace
    return turtle_trace(mask)


def _find_contours(mask):
    from skimage.measure import find_contours
    return max(find_contours(mask.astype(float), 0.5), key=len)


def _cv2_contours(mask):
    import cv2
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL,
                                   cv2.CHAIN_APPROX_NONE)
    return max(contours, key=len)[:, 0, ::-1]                # (x, y) -> (row, col)


ch4 = dict(chapter="4")
CASES = [
    Case("dynprog.dp_columns", "skimage.graph.MCP (forward moves)", _score, _dp_columns, _mcp,
         _dp_agree, "fraction of columns on different rows", requires=("cvlib.dynprog",),
         note="best path across the columns of the Sobel magnitude of the camera image, "
              "|row step| <= 1; the paths' scores agree (see tolerance) even where ties differ",
         tolerance=0.05, **ch4),
    Case("graph_search.edge_path (A*)", "skimage.graph.route_through_array",
         _disk, _astar, _route, point_distance, "Hausdorff distance between the paths (px)",
         tolerance=3.0, requires=("cvlib.graph_search",), smoke_size=64,
         note="a quarter of a noisy disk's boundary; cvlib searches the book's directed "
              "gradient graph (3 successors ahead of the edge direction), skimage the "
              "8-connected grid",
         plan="The A algorithm (Algorithm 4.4) with a Python heap and successor function, as "
              "the book states it; 0.1-0.6 s for a 512² image. Readable and fast enough for "
              "the notebook; a compiled version would hide the OPEN/CLOSED bookkeeping that "
              "the section teaches.", **ch4),
    Case("contours.moore_trace", "cv2.findContours (CHAIN_APPROX_NONE)", _silhouette, _moore,
         _cv2_contours, point_distance, "Hausdorff distance between the boundaries (px)",
         tolerance=1.5, requires=("cvlib.contours",), note="the horse silhouette",
         plan="A Python loop over boundary pixels (the book's follower): O(boundary length), "
              "under 0.1 s at 1024²; OpenCV's compiled tracer is 100x faster but no reader "
              "waits for this one. Keep.", **ch4),
    Case("contours.moore_trace (vs skimage)", "skimage.measure.find_contours", _silhouette,
         _moore, _find_contours, point_distance, "Hausdorff distance between the boundaries (px)",
         tolerance=1.5, requires=("cvlib.contours",),
         note="find_contours interpolates the 0.5 level between pixels", **ch4),
    Case("contours.turtle_trace", "cv2.findContours (CHAIN_APPROX_NONE)", _silhouette, _turtle,
         _cv2_contours, point_distance, "Hausdorff distance between the boundaries (px)",
         tolerance=1.5, requires=("cvlib.contours",),
         note="the square-tracing turtle visits only 4-connected boundary pixels",
         plan="As for moore_trace.", **ch4),
]

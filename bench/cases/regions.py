"""Region segmentation (Ballard & Brown Chapter 5): blob colouring (Algorithm 5.1) against
scipy.ndimage.label and cv2.connectedComponents, thresholds (§5.3) against skimage.filters, the
region adjacency graph (§5.4.3) against skimage.graph.rag_mean_color; split-and-merge
(Algorithm 5.3) and boundary melting (Algorithm 5.4) timed for their growth."""
import numpy as np

from bench.cases._images import gray, uint8
from bench.harness import Case, max_abs, same_partition


def _binary(n):
    f = gray("coins", n)
    return f > 110                                 # the coins, many touching blobs


def _blobs(connectivity):
    def run(mask):
        from cvlib.regions import blob_colouring
        return blob_colouring(mask, connectivity)
    return run


def _ndi_label(connectivity):
    def run(mask):
        from scipy import ndimage as ndi
        structure = None if connectivity == 4 else np.ones((3, 3))
        return ndi.label(mask, structure)[0]
    return run


def _cv2_components(mask):
    import cv2
    return cv2.connectedComponents(mask.astype(np.uint8), connectivity=4)[1]


def _grey(n):
    return uint8(gray("coins", n))


def _otsu(f):
    from cvlib.threshold import otsu
    return otsu(f)


def _sk_otsu(f):
    from skimage.filters import threshold_otsu
    return threshold_otsu(f)


def _valley(f):
    from cvlib.threshold import valley
    return valley(f)


def _sk_minimum(f):
    from skimage.filters import threshold_minimum
    return threshold_minimum(f)


def _superpixels(n):
    from skimage.segmentation import slic
    img = gray("coffee", n)
    labels = slic(img, n_segments=(n // 16) ** 2, channel_axis=None, start_label=1)
    return img, labels


def _rag(inputs):
    from cvlib.regions import region_adjacency_graph
    _, labels = inputs
    g = region_adjacency_graph(labels, outside=None)
    return {tuple(sorted(e)) for e in g.edges()}


def _sk_rag(inputs):
    from skimage.graph import rag_mean_color
    img, labels = inputs
    g = rag_mean_color(np.dstack([img] * 3), labels, connectivity=1)
    return {tuple(sorted(e)) for e in g.edges()}


def _edge_jaccard(a, b):
    return len(a & b) / max(len(a | b), 1)


def _split_merge_input(n):
    return gray("camera", n)


def _split_and_merge(f):
    from cvlib.regions import split_and_merge
    return split_and_merge(f, T=12.0)


def _melting_input(n):
    return np.floor(gray("camera", n) / 16.0)     # 16 grey levels: atomic regions of equal level


def _melting(f):
    from cvlib.regions import boundary_melting
    return boundary_melting(f, T1=1.5)


ch5 = dict(chapter="5")
CASES = [
    Case("regions.blob_colouring (4-connected)", "scipy.ndimage.label", _binary, _blobs(4),
         _ndi_label(4), max_abs, "max abs diff of the labels", tolerance=0.0,
         requires=("cvlib.regions",), note="the thresholded coins image",
         plan="The book's two-pass scan (Algorithm 5.1) as a Python loop: 0.1-0.4 s at 512² and "
              "0.5-1 s at 1024², depending on the load. Measured: the same loop under numba @njit(cache=True) takes 2-6 ms at "
              "512², but importing numba and compiling cost 3.5 s in a fresh clone (1.1 s with a "
              "warm cache), more than the loop costs at the sizes the notebook uses. Decision: "
              "keep the readable loop; compile it only if a notebook labels 1024² images "
              "repeatedly.", **ch5),
    Case("regions.blob_colouring (8-connected)", "scipy.ndimage.label (3 x 3)", _binary,
         _blobs(8), _ndi_label(8), max_abs, "max abs diff of the labels", tolerance=0.0,
         requires=("cvlib.regions",), plan="As for 4-connected blob colouring.", **ch5),
    Case("regions.blob_colouring (vs OpenCV)", "cv2.connectedComponents", _binary, _blobs(4),
         _cv2_components, same_partition, "fraction of pixels in the same partition",
         tolerance=1.0, higher_is_better=True, requires=("cvlib.regions",),
         plan="As for 4-connected blob colouring.", **ch5),
    Case("threshold.otsu", "skimage.filters.threshold_otsu", _grey, _otsu, _sk_otsu, max_abs,
         "threshold difference (grey levels)", tolerance=1.0, requires=("cvlib.threshold",),
         **ch5),
    Case("threshold.valley", "skimage.filters.threshold_minimum", _grey, _valley, _sk_minimum,
         max_abs, "threshold difference (grey levels)", tolerance=1.0,
         requires=("cvlib.threshold",), **ch5),
    Case("regions.region_adjacency_graph", "skimage.graph.rag_mean_color", _superpixels, _rag,
         _sk_rag, _edge_jaccard, "Jaccard index of the edge sets", tolerance=1.0,
         higher_is_better=True, requires=("cvlib.regions.rag",), note="SLIC superpixels of coffee",
         plan="Superlinear growth: every region's centroid is computed with a mask over the "
              "whole image (coords[:, lab.ravel() == k] in region_adjacency_graph), O(regions x "
              "pixels); np.bincount(lab.ravel(), weights=coords[i]) / area gives all centroids in "
              "one pass. The segment count per edge (dual_graph) is the other cost.", **ch5),
    Case("regions.split_and_merge", None, _split_merge_input, _split_and_merge,
         sizes=(128, 256, 512), requires=("cvlib.regions.split_merge",),
         note="Algorithm 5.3 on the camera image, T = 12; no library peer",
         plan="The merge step tests the union of two regions ~800 000 times at 512². It did "
              "so with numpy reductions over the union's pixels (7.6 s at 512²); H_range now "
              "carries an exact O(1) summary (min, max) that two regions combine, and a merge "
              "appends index arrays instead of copying them: 4.8-5.1 s at 512², 1.1 s at 256², "
              "the same partition. What is left is the priority queue's Python bookkeeping "
              "(~12 rescored pairs per merge, 65 000 merges) and the split phase (~1.5 s).",
              **ch5),
    Case("regions.boundary_melting", None, _melting_input, _melting,
         sizes=(128, 256, 512), requires=("cvlib.regions.melting",),
         note="Algorithm 5.4 on the camera image quantised to 16 levels, T1 = 1.5; no library "
              "peer", plan="The merge loop rescored every boundary of the merged region "
                           "after each merge, and a region that has grown has hundreds of "
                           "neighbours: 17 s at 512² at load 0.3 (38 s at load 3.5). "
                           "Now the queue keeps each pair's current heap entry and rescores "
                           "only the boundaries a merge changed (j's old ones, and in step 2 "
                           "those whose min(P_i, P_k) moved): 1.7 s at 512² (2.8 s at load 3.5), 0.3 s at 256², "
                           "the same merges in the same order (tested against a brute-force "
                           "rescan).", **ch5),
]

"""The four levels of representation of Ballard & Brown §1.3 (Figs. 1.4 and 1.5).

One scene, four descriptions, each computed from the one below it:

* **iconic** (generalized image): the array of grey levels, and image-like derivatives of it
  such as an edge map;
* **segmented**: pixels gathered into regions likely to be objects (:func:`segment`);
* **geometric**: each region's shape as numbers - centre, size, a fitted circle
  (:func:`describe_regions`);
* **relational**: symbolic assertions between objects - ``(a, "left_of", b)``,
  ``(a, "adjacent", b)`` (:func:`relations`).

:func:`levels` runs the whole chain and :func:`level_sizes` counts what each level holds: the
number of elements drops by orders of magnitude on the way up, while the content becomes
easier to reason with.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v
from .edges.operators import gradient

__all__ = ["segment", "describe_regions", "relations", "levels", "level_sizes", "RELATIONS"]

RELATIONS = ("adjacent", "left_of", "above")


def segment(image, method: str = "watershed", min_area: int = 200):
    """Segment bright objects on a darker background into labelled regions.

    Ballard & Brown §1.3, Fig. 1.4(b) (the segmented level).

    Parameters
    ----------
    image : (M, N) array_like
    method : {'otsu', 'watershed'}
        ``'watershed'`` (default): flood the Sobel magnitude from markers in the darkest and
        brightest tenths of the grey levels, which copes with an uneven background.
        ``'otsu'``: one global threshold (Otsu's), holes filled; simple, but on an unevenly
        lit background it merges background with objects.
    min_area : int
        Regions smaller than this (pixels) are dropped.

    Returns
    -------
    labels : (M, N) int ndarray
        0 for background, 1..K for the regions, numbered in raster order of their first pixel.

    Examples
    --------
    >>> img = np.zeros((20, 20)); img[2:8, 2:8] = 1; img[12:18, 10:19] = 1
    >>> int(segment(img, "otsu", min_area=10).max())
    2
    """
    from skimage.filters import threshold_otsu
    from skimage.measure import label
    from skimage.morphology import remove_small_objects
    f = v.as_image(image, "image", min_shape=(3, 3))
    v.choice(method, "method", ("otsu", "watershed"))
    min_area = v.integer(min_area, "min_area", min=1)
    if np.ptp(f) == 0:
        return np.zeros(f.shape, dtype=np.int64)
    if method == "otsu":
        mask = f > threshold_otsu(f)
    else:
        from skimage.segmentation import watershed
        markers = np.zeros(f.shape, dtype=np.int32)
        lo, hi = np.percentile(f, [10, 90])
        markers[f <= lo] = 1
        markers[f >= hi] = 2
        mask = watershed(gradient(f)[0], markers) == 2
    mask = ndi.binary_fill_holes(mask)
    mask = remove_small_objects(mask, max_size=min_area - 1)
    return label(mask, connectivity=2)


def describe_regions(labels) -> list[dict]:
    """The geometric level: one record per region, with the same keys for every region.

    Ballard & Brown §1.3, Fig. 1.4(c).

    Returns
    -------
    list of dict
        ``label``, ``centroid`` ((row, col)), ``area`` (pixels), ``radius`` (of the circle of
        equal area), ``bbox`` ((min_row, min_col, max_row, max_col)), ``eccentricity``.
    """
    from skimage.measure import regionprops
    labels = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    out = []
    for r in regionprops(labels):
        out.append(dict(label=int(r.label), centroid=(float(r.centroid[0]), float(r.centroid[1])),
                        area=int(r.area), radius=float(np.sqrt(r.area / np.pi)),
                        bbox=tuple(int(b) for b in r.bbox), eccentricity=float(r.eccentricity)))
    return out


def _delaunay_pairs(points):
    from scipy.spatial import Delaunay
    if len(points) < 2:
        return set()
    if len(points) == 2:
        return {(0, 1)}
    try:
        tri = Delaunay(points)
    except Exception:  # noqa: BLE001 - collinear points: chain them in order
        order = np.lexsort(points.T[::-1])
        return {tuple(sorted((int(a), int(b)))) for a, b in zip(order[:-1], order[1:])}
    pairs = set()
    for simplex in tri.simplices:
        for i in range(3):
            a, b = sorted((int(simplex[i]), int(simplex[(i + 1) % 3])))
            pairs.add((a, b))
    return pairs


def relations(shapes, kinds=RELATIONS) -> list[tuple]:
    """The relational level: ``(a, relation, b)`` triples between the regions' labels.

    Ballard & Brown §1.3, Fig. 1.4(d).

    Parameters
    ----------
    shapes : list of dict
        Records from :func:`describe_regions` (``label`` and ``centroid`` are used).
    kinds : sequence of str
        Which relations to assert, from ``'adjacent'``, ``'left_of'``, ``'above'``.

    Returns
    -------
    list of (int, str, int)
        ``adjacent`` holds for neighbours: edges of the Delaunay triangulation of the centres
        no longer than 1.5 times the median edge (which drops the long edges along the convex
        hull); it is asserted both ways (it is symmetric). ``left_of`` and ``above`` are
        asserted between neighbours only (between every pair they would be quadratic in the
        number of objects and say little), by the dominant direction of the step from one
        centre to the other: ``left_of`` when it is more horizontal than vertical, ``above``
        otherwise. They are antisymmetric.

    Examples
    --------
    >>> shapes = [dict(label=1, centroid=(5.0, 5.0), radius=2.0),
    ...           dict(label=2, centroid=(5.0, 20.0), radius=2.0)]
    >>> relations(shapes)
    [(1, 'adjacent', 2), (2, 'adjacent', 1), (1, 'left_of', 2)]
    """
    if not isinstance(shapes, (list, tuple)):
        raise TypeError(f"`shapes` must be a list of region records, got {v.describe(shapes)}")
    for k in kinds:
        v.choice(k, "kinds", RELATIONS)
    if not shapes:
        return []
    pts = np.array([s["centroid"] for s in shapes], dtype=float)
    labels = [int(s["label"]) for s in shapes]
    out = []
    pairs = sorted(_delaunay_pairs(pts))
    if len(pairs) > 2:
        length = {p: float(np.hypot(*(pts[p[0]] - pts[p[1]]))) for p in pairs}
        limit = 1.5 * float(np.median(list(length.values())))
        pairs = [p for p in pairs if length[p] <= limit]
    if "adjacent" in kinds:
        for a, b in pairs:
            out += [(labels[a], "adjacent", labels[b]), (labels[b], "adjacent", labels[a])]
    for a, b in pairs:
        (ra, ca), (rb, cb) = pts[a], pts[b]
        if abs(ca - cb) >= abs(ra - rb):
            if "left_of" in kinds:
                out.append((labels[a], "left_of", labels[b]) if ca < cb else
                           (labels[b], "left_of", labels[a]))
        elif "above" in kinds:
            out.append((labels[a], "above", labels[b]) if ra < rb else
                       (labels[b], "above", labels[a]))
    return out


def levels(image, method: str = "watershed", min_area: int = 200) -> dict:
    """All four levels of one image (Ballard & Brown §1.3, Figs. 1.4 and 1.5).

    Returns ``dict(iconic, edges, segmented, geometric, relational)``: the image (float), its
    Sobel gradient magnitude, the region labels, the region records and the relation triples.
    """
    f = v.as_image(image, "image", min_shape=(3, 3))
    labels = segment(f, method, min_area)
    shapes = describe_regions(labels)
    return dict(iconic=f, edges=gradient(f)[0], segmented=labels, geometric=shapes,
                relational=relations(shapes))


def level_sizes(rep: dict) -> dict:
    """How many elements each level holds: pixels, regions, numbers, assertions (Fig. 1.5)."""
    return {"iconic (pixels)": int(rep["iconic"].size),
            "segmented (regions)": int(rep["segmented"].max()),
            "geometric (numbers)": int(sum(np.size(np.hstack(list(s.values())))
                                           for s in rep["geometric"])),
            "relational (assertions)": len(rep["relational"])}

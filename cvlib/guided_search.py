"""Knowledge-guided search: the two worked scenarios of Ballard & Brown §1.1.

*Ships in a harbour (Fig. 1.1).* Knowledge narrows the search: there are no ships inland; sun
glare is a smooth specular patch, not an object; ships near the shore are moored at docks. A map
says where land and docks are, once it is registered to the photograph. The pipeline here:

1. find textured (land-like) pixels in the photograph (:func:`land_evidence`);
2. register the map by searching rotations and, for each, the best shift by phase correlation
   (:func:`register_map`);
3. restrict attention to water, and mark the band along the docks (:func:`attention`);
4. detect bright, elongated blobs above the local water background (:func:`find_ships`).

*Kidneys in a CT slice (Fig. 1.2).* A prototype model (size, shape, density, and position
relative to the spine) is fitted to candidate regions of a reconstructed slice
(:func:`find_organs`).

Both pipelines are scored against the synthetic scenes' ground truth (:func:`score_detections`).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v
from .matching.correlation import local_mean_std
from .geometry import angdiff, ellipse_from_moments, similarity_matrix, warp_nearest

__all__ = ["land_evidence", "classify_scene", "register_map", "attention", "find_ships", "score_detections",
           "KIDNEY_MODEL", "find_organs", "ellipse_of_region"]

WATER, LAND, DOCK = 0, 1, 2


def land_evidence(image, window: int = 9):
    """Pixels that look like land: textured neighbourhoods (a high local standard deviation).

    Ballard & Brown §1.1, Fig. 1.1: a low-quality photograph does not show the shoreline well,
    which is why the map helps.

    Returns
    -------
    std : (M, N) ndarray
        Local standard deviation in a ``window x window`` neighbourhood.
    mask : (M, N) bool ndarray
        ``std`` above the Otsu threshold of ``log(1 + std)`` (the logarithm keeps the few very
        high values at hull edges and glare speckle from dominating the threshold), eroded by
        half the window, since a window straddling the shore is textured on the water side too.
    """
    from skimage.filters import threshold_otsu
    image = v.as_image(image, "image", min_shape=(8, 8))
    window = v.odd(window, "window", min=3)
    std = local_mean_std(image, window)[1]
    log_std = np.log1p(std)
    textured = log_std > threshold_otsu(log_std)
    # The window spreads texture half its width into smooth water: erode that margin back.
    return std, ndi.binary_erosion(textured, np.ones((window, window), bool), border_value=1)


def classify_scene(image, window: int = 9, dock_level: float | None = None):
    """A rough land / water / dock labelling of the photograph itself, to register the map to.

    Land is textured (:func:`land_evidence`); docks are smooth and bright (brighter than the
    Otsu level of the smoothed image); the rest is water. It is wrong in places (glare speckle
    looks textured, hulls look like docks), which is why the map, once registered, is trusted
    instead. Ballard & Brown §1.1, Fig. 1.1.
    """
    from skimage.filters import threshold_otsu
    image = v.as_image(image, "image", min_shape=(8, 8))
    std, textured = land_evidence(image, window)
    smooth = ndi.uniform_filter(image, window)
    level = threshold_otsu(smooth[~textured]) if dock_level is None else dock_level
    labels = np.full(image.shape, WATER, dtype=np.uint8)
    labels[textured] = LAND
    labels[(smooth > level) & ~textured] = DOCK
    return labels


def _class_correlation(observed, model):
    """Sum over classes of the circular cross-correlation of class indicators, each class
    weighted by the inverse of its area in the model, so that small classes (docks) count."""
    total = 0.0
    for k in (WATER, LAND, DOCK):
        m = (model == k).astype(float)
        if not m.any():
            continue
        o = (observed == k).astype(float)
        total = total + np.fft.ifft2(np.fft.fft2(o) * np.conj(np.fft.fft2(m))).real / m.sum()
    return total


def _best_shift(observed, model):
    corr = _class_correlation(observed, model)
    peak = np.unravel_index(np.argmax(corr), corr.shape)
    shift = np.array([p if p <= n // 2 else p - n for p, n in zip(peak, corr.shape)], float)
    return shift, float(corr[peak])


def register_map(image, map_labels, angles=None, window: int = 9):
    """Register a label map to a photograph: the rotation and shift that best align the map's
    classes with a rough classification of the photograph (:func:`classify_scene`).

    Ballard & Brown §1.1, Fig. 1.1(d) (registered map and image).

    Parameters
    ----------
    image : (M, N) array_like
        The photograph.
    map_labels : (M, N) array_like of int
        The map in its own frame (0 water, 1 land, 2 dock).
    angles : array_like, optional
        Candidate rotations in degrees for the coarse search (default -10 to 10 in steps of 1);
        the best is refined in quarter-degree steps (within +-1 degree of it).

    Returns
    -------
    dict
        ``matrix`` (3 x 3, map (col, row, 1) -> image), ``angle`` (degrees), ``shift``
        ((row, col) pixels), ``agreement`` (fraction of pixels whose registered map class equals
        the photograph's rough class), and ``labels``, the map carried into the image frame.

    Notes
    -----
    The search is coarse to fine: rotations on a half-resolution copy first, then a finer
    search around the best at full resolution. For each rotation the translation comes from an
    FFT cross-correlation of the class indicator images (one correlation per class), so the
    cost is a few FFTs per candidate angle, not one comparison per candidate shift.

    Accuracy: the candidate angles are quarter degrees, but the shift is a whole number of
    pixels, and the agreement score is nearly flat over about a degree, so a rotation off the
    lattice can be traded for a shift rounded the other way. The result is a lattice angle
    within about half a degree of the truth and a shift within about a pixel (for the harbour
    scenes of Chapter 1, errors of 0.1-0.4 degree and 0.5-0.7 pixel, one of 0.9 degree and
    2.3 pixels), not a quarter-degree estimate.
    """
    image = v.as_image(image, "image", min_shape=(16, 16))
    map_labels = v.as_array(map_labels, "map_labels", ndim=2, dtype_kind="iu")
    v.same_shape(("image", image), ("map_labels", map_labels))
    angles = np.arange(-10.0, 10.5, 1.0) if angles is None else \
        v.as_float_array(angles, "angles", ndim=1)
    observed = classify_scene(image, window)

    def search(obs, lab, candidates):
        best = None
        for a in candidates:
            rotated = warp_nearest(lab, similarity_matrix(a, shape=lab.shape))
            shift, score = _best_shift(obs, rotated)
            if best is None or score > best[2]:
                best = (float(a), shift, score)
        return best

    coarse = search(observed[::2, ::2], map_labels[::2, ::2], angles)
    angle, shift, _ = search(observed, map_labels, coarse[0] + np.arange(-1.0, 1.01, 0.25))
    matrix = similarity_matrix(angle, tuple(shift), image.shape)
    registered = warp_nearest(map_labels, matrix)
    return dict(matrix=matrix, angle=angle, shift=(float(shift[0]), float(shift[1])),
                agreement=float(np.mean(registered == observed)), labels=registered)


def attention(labels, band: float = 15.0):
    """Where to look for ships, given the registered map (Ballard & Brown §1.1, Fig. 1.1(c)).

    Returns
    -------
    dict
        ``search``: the water pixels (no ships inland, none on the piers);
        ``docks``: water within `band` pixels of a dock, where ships are moored;
        ``fraction``: the share of the image that is searched at all.
    """
    labels = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    band = v.positive(band, "band")
    water = labels == WATER
    search = water
    near_dock = ndi.distance_transform_edt(labels != DOCK) <= band
    return dict(search=search, docks=search & near_dock,
                fraction=float(np.count_nonzero(search)) / labels.size)


def ellipse_of_region(region) -> dict:
    """Centre, semi-axes and image angle of a ``skimage.measure.regionprops`` region.

    The moment ellipse of :func:`cvlib.geometry.ellipse_from_moments` fitted to the region's
    pixels, with x = col and y = row, so that the angle is an image angle (from +col toward
    +row), here in [0, pi). It equals the ellipse of skimage's ``axis_major_length``,
    ``axis_minor_length`` and ``pi/2 - orientation`` (skimage measures ``orientation`` from the
    row axis), except for a circle, whose angle is 0 here (pi/4 in skimage).
    """
    rr, cc = region.coords.T.astype(float)
    _, _, a, b, theta = ellipse_from_moments(len(rr), cc.sum(), rr.sum(), (cc * cc).sum(),
                                             (rr * rr).sum(), (cc * rr).sum())
    return dict(centre=(float(rr.mean()), float(cc.mean())),
                semi_axes=(float(a) / 2, float(b) / 2), angle=float(theta % np.pi),
                area=int(region.area), bbox=tuple(int(k) for k in region.bbox))


def find_ships(image, labels, band: float = 15.0, excess: float = 80.0,
               area=(40, 260), min_elongation: float = 1.8, background: int = 41):
    """Find ships: bright, elongated blobs on water, brighter than the water around them.

    Ballard & Brown §1.1, Fig. 1.1(d).

    Parameters
    ----------
    image : (M, N) array_like
        The photograph.
    labels : (M, N) array_like of int, or None
        The registered map (:func:`register_map`), in the image frame. ``None`` searches
        without any knowledge of the scene: everywhere, against a background averaged over all
        pixels (the baseline that shows what the map is worth).
    band : float
        Ships closer than this to a dock are reported as moored.
    excess : float
        How much brighter than the local water background a hull must be (grey levels).
    area : (int, int)
        Accepted blob areas in pixels.
    min_elongation : float
        Minimum ratio of major to minor axis (glare speckle and round blobs are rejected).
    background : int
        Window of the water-background estimate (normalised averaging over water only, so the
        land does not leak into it and the glare's smooth part is subtracted).

    Returns
    -------
    list of dict
        One per ship: ``centre`` (row, col), ``semi_axes``, ``angle``, ``area``, ``bbox``,
        ``moored``; sorted by row, then column.
    """
    from skimage.measure import label, regionprops
    image = v.as_image(image, "image", min_shape=(16, 16))
    if labels is None:
        labels = np.full(image.shape, WATER, dtype=np.uint8)
    labels = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    v.same_shape(("image", image), ("labels", labels))
    excess = v.positive(excess, "excess")
    lo, hi = v.pair(area, "area", kind=lambda x, n: v.integer(x, n, min=1))
    min_elongation = v.in_range(min_elongation, "min_elongation", 1.0)
    background = v.odd(background, "background", min=3)
    look = attention(labels, band)
    water = (labels == WATER).astype(float)
    # Step 1: the water background, averaged over water pixels only.
    bg = ndi.uniform_filter(image * water, background) / \
        np.maximum(ndi.uniform_filter(water, background), 1e-9)
    # Step 2: bright candidates, only where ships can be.
    candidates = ((image - bg) > excess) & look["search"]
    found = []
    for region in regionprops(label(candidates, connectivity=2)):
        e = ellipse_of_region(region)
        elongation = e["semi_axes"][0] / max(e["semi_axes"][1], 1e-9)
        # Step 3: the model of a ship: a compact, elongated blob of hull size.
        if lo <= e["area"] <= hi and elongation >= min_elongation:
            r, c = (int(round(x)) for x in e["centre"])
            e["moored"] = bool(look["docks"][r, c])
            found.append(e)
    return sorted(found, key=lambda d: d["centre"])


def score_detections(found, truth, tol: float = 5.0) -> dict:
    """Precision and recall of detected centres against true ones (greedy nearest matching).

    Returns ``dict(precision, recall, matched, missed, false)``; a detection matches a true
    object whose centre lies within `tol` pixels.
    """
    tol = v.positive(tol, "tol")
    truth_c = [tuple(t["centre"]) for t in truth]
    found_c = [tuple(f["centre"]) for f in found]
    unused = set(range(len(truth_c)))
    matched = []
    for i, (r, c) in enumerate(found_c):
        best = min(unused, key=lambda j: np.hypot(truth_c[j][0] - r, truth_c[j][1] - c),
                   default=None)
        if best is not None and np.hypot(truth_c[best][0] - r, truth_c[best][1] - c) <= tol:
            matched.append((i, best))
            unused.discard(best)
    n = len(matched)
    return dict(precision=n / len(found_c) if found_c else 1.0,
                recall=n / len(truth_c) if truth_c else 1.0, matched=matched,
                missed=sorted(unused), false=sorted(set(range(len(found_c))) -
                                                    {i for i, _ in matched}))


#: The prototype kidney of Fig. 1.2(b): density band, size (semi-axes, pixels at 256 x 256),
#: shape, and position relative to the spine's centre (rows down, |cols| either side).
KIDNEY_MODEL = dict(density=(1.3, 1.65), major=(15.0, 32.0), minor=(8.0, 19.0),
                    min_elongation=1.3, lateral=(28.0, 80.0), vertical=(-30.0, 15.0),
                    bone=1.7, min_area=40)


def find_organs(slice_image, model=None, scale: float = 1.0) -> dict:
    """Fit the prototype kidney model to a CT slice; find the spine and spinal canal first.

    Ballard & Brown §1.1, Fig. 1.2(b)-(d).

    Parameters
    ----------
    slice_image : (M, N) array_like
        A reconstructed slice in density units (water-like tissue = 1).
    model : dict, optional
        Overrides of :data:`KIDNEY_MODEL`.
    scale : float
        Pixel scale relative to a 256 x 256 slice (the model's sizes are multiplied by it).

    Returns
    -------
    dict
        ``spine`` and ``spinal_canal`` (ellipses), ``candidates`` (every region in the kidney
        density band, with its ellipse and ``reason`` for rejection or ``"accepted"``) and
        ``kidneys`` (the accepted ellipses, image-left first).

    Notes
    -----
    Steps: (1) the vertebra is the largest region denser than ``bone``; its filled-in hole is
    the spinal canal; (2) candidates are the regions in the density band; (3) each is fitted
    with an ellipse by moments; (4) the model accepts a candidate whose size and elongation are
    kidney-like and whose position relative to the spine is where kidneys lie. The aorta has
    kidney density but is round and near the midline, so the model rejects it.
    """
    from skimage.measure import label, regionprops
    f = v.as_image(slice_image, "slice_image", min_shape=(32, 32))
    scale = v.positive(scale, "scale")
    m = dict(KIDNEY_MODEL, **(model or {}))
    bone = label(f > m["bone"])
    if bone.max() == 0:
        raise ValueError("no bone found in `slice_image` (nothing denser than "
                         f"{m['bone']}); is it in density units?")
    vertebra = max(regionprops(bone), key=lambda r: r.area)
    solid = ndi.binary_fill_holes(bone == vertebra.label)
    canal = label(solid & (bone != vertebra.label))
    spine = ellipse_of_region(vertebra)
    canal_e = ellipse_of_region(max(regionprops(canal), key=lambda r: r.area)) \
        if canal.max() else None
    lo, hi = m["density"]
    cand = label((f > lo) & (f < hi))
    out = []
    for region in regionprops(cand):
        if region.area < m["min_area"] * scale ** 2:
            continue
        e = ellipse_of_region(region)
        major, minor = e["semi_axes"]
        dr = e["centre"][0] - spine["centre"][0]
        dc = abs(e["centre"][1] - spine["centre"][1])
        if major / max(minor, 1e-9) < m["min_elongation"]:
            e["reason"] = "too round"
        elif not m["major"][0] * scale <= major <= m["major"][1] * scale:
            e["reason"] = "wrong size (major axis)"
        elif not m["minor"][0] * scale <= minor <= m["minor"][1] * scale:
            e["reason"] = "wrong size (minor axis)"
        elif not m["lateral"][0] * scale <= dc <= m["lateral"][1] * scale:
            e["reason"] = "not beside the spine"
        elif not m["vertical"][0] * scale <= dr <= m["vertical"][1] * scale:
            e["reason"] = "not level with the spine"
        else:
            e["reason"] = "accepted"
        out.append(e)
    kidneys = sorted((e for e in out if e["reason"] == "accepted"), key=lambda e: e["centre"][1])
    return dict(spine=spine, spinal_canal=canal_e, candidates=out, kidneys=kidneys)


def axis_angle_error(a, b) -> float:
    """Difference of two axis directions (mod pi), in radians, in [0, pi/2]."""
    return float(abs(angdiff(2 * np.asarray(a), 2 * np.asarray(b))) / 2)

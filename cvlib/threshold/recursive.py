"""Thresholding in a space of colour features: recursive splitting, 3-D histograms (§5.3.1)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .valleys import histogram_modes

__all__ = ["FEATURES", "colour_features", "ohlander", "histogram3d_segment"]

#: The nine features of Ohlander et al.: RGB, intensity-hue-saturation, and NTSC YIQ.
FEATURES = ("R", "G", "B", "I", "H", "S", "Y", "I_yiq", "Q")
_CIRCULAR = {"H"}


def colour_features(rgb, features=FEATURES) -> dict:
    """The redundant colour feature vector of §5.3.1: each feature as an (M, N) array.

    Ballard & Brown §5.3.1 (the feature set of Algorithm 5.2, after [Ohlander et al. 1979]).

    Parameters
    ----------
    rgb : (M, N, 3) array in [0, 1]
    features : sequence of names from :data:`FEATURES`

    Returns
    -------
    dict
        name -> (M, N) float64. I = (R + G + B) / 3; S = 1 - min(R, G, B) / I;
        H = atan2(sqrt(3) (G - B), 2R - G - B) in degrees [0, 360), NaN where S < 0.02 (hue is
        undefined on the grey axis); Y, I_yiq, Q by the NTSC matrix. Saturation, hue and YIQ
        are Chapter 2's (:mod:`cvlib.color.spaces`, Eqs. 2.35-2.36 with the hue corrected);
        intensity here is the mean of R, G, B rather than their sum (2.34), so that all
        three channels and I share one scale.

    Examples
    --------
    >>> feats = colour_features(np.array([[[1.0, 0.0, 0.0], [0.5, 0.5, 0.5]]]))
    >>> feats["H"], feats["S"]
    (array([[ 0., nan]]), array([[1., 0.]]))
    """
    img = v.as_image(rgb, "rgb", ndim=3, channels=3)
    names = list(features)
    for name in names:
        v.choice(name, "features", FEATURES)
    from cvlib.color import spaces as color_spaces  # Chapter 2's colour transforms (§2.2.5)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    intensity = (r + g + b) / 3
    sat = color_spaces.saturation(img)
    hue = np.degrees(color_spaces.hue(img)) % 360
    hue[sat < 0.02] = np.nan
    yiq = color_spaces.rgb2yiq(img, coeffs="ntsc")
    all_features = {"R": r, "G": g, "B": b, "I": intensity, "H": hue, "S": sat,
                    "Y": yiq[..., 0], "I_yiq": yiq[..., 1], "Q": yiq[..., 2]}
    return {name: np.array(all_features[name], dtype=np.float64) for name in names}


def _best_peak(values, lo, hi, nbins, smooth_sigma, circular, min_fraction, min_ratio):
    """The most significant histogram peak of one feature in one region, or None.

    Returns (score, t_lo, t_hi, hist, peak_bin): the peak's pixels are t_lo < x <= t_hi
    (for hue, on the circle: the interval may wrap through 360).
    """
    finite = values[np.isfinite(values)]
    if finite.size < 2:
        return None
    hist, edges = np.histogram(finite, bins=nbins, range=(lo, hi))
    shift = 0
    if circular:                        # put the emptiest bin at the ends of the circle
        shift = int(np.argmin(ndi.gaussian_filter1d(hist.astype(float), smooth_sigma,
                                                    mode="wrap")))
    h = np.roll(hist, -shift).astype(np.float64)
    s = ndi.gaussian_filter1d(h, smooth_sigma, mode="nearest")
    peaks, valleys = histogram_modes(h, smooth_sigma=smooth_sigma, min_prominence=0.05)
    best = None
    bounds = np.r_[-1, valleys, nbins - 1]          # bins (lo, hi] of each peak
    for k, p in enumerate(peaks):
        a, b = bounds[k], bounds[k + 1]
        under = h[a + 1:b + 1].sum()
        fraction = under / values.size
        if under >= finite.size or fraction < min_fraction:     # the peak must split
            continue
        inner = [s[x] for x in (a, b) if 0 <= x < nbins - 1 and x in valleys]
        ratio = min(s[p] / max(max(inner, default=0.0), 1e-3 * s[p]), 1000.0)
        if ratio < min_ratio:
            continue
        score = fraction * ratio
        if best is None or score > best[0]:
            width = edges[1] - edges[0]
            t_lo = edges[0] + (a + shift + 1) * width
            t_hi = edges[0] + (b + shift + 1) * width
            best = (score, t_lo, t_hi, hist, (p + shift) % nbins)
    return best


def _in_range(x, t_lo, t_hi, circular):
    """x strictly above the lower valley edge and at most the upper one (the valleys' bins)."""
    with np.errstate(invalid="ignore"):
        if not circular:
            return (x >= t_lo) & (x < t_hi)
        a, b = t_lo % 360, t_hi % 360
        return ((x >= a) & (x < b)) if a < b else ((x >= a) | (x < b))


def ohlander(rgb, *, features=FEATURES, nbins: int = 64, min_area: int = 64,
             min_peak_fraction: float = 0.1, min_peak_valley: float = 2.0,
             smooth_sigma: float = 1.5, smooth_radius: int = 1, keep: str = "components",
             return_tree: bool = False):
    """Region growing by recursive histogram splitting over colour features (Ohlander).

    Ballard & Brown §5.3.1, Algorithm 5.2, Fig. 5.3.

    Parameters
    ----------
    rgb : (M, N, 3) array in [0, 1]
    features : sequence of str
        Feature names (:data:`FEATURES`); each is histogrammed over its range in the image.
    nbins : int
        Histogram bins per feature.
    min_area : int
        Pieces smaller than this join their largest neighbouring piece; regions smaller than
        twice this are not split.
    min_peak_fraction, min_peak_valley
        The peak test: the peak's interval must hold at least this fraction of the region's
        pixels (and not all of them), and its smoothed height must be at least this multiple of
        the higher valley beside it.
    smooth_sigma : float
        Histogram smoothing, in bins.
    smooth_radius : int
        Radius of the disk used to open and close each in-range mask (0: no smoothing).
    keep : {'components', 'largest'}
        'components' (Ohlander's practice) makes every connected piece a new region;
        'largest' keeps only the largest in-range piece and returns the rest of the region
        to the queue as one region (the book's literal "a single connected subregion").
    return_tree : bool
        Also return the log of splits.

    Returns
    -------
    labels : (M, N) int64 ndarray
        Every pixel labelled 1..K (raster order).
    log : list of dict
        Only with `return_tree`: per split, the ``region`` mask, the chosen ``feature``, the
        ``peak`` bin and the interval ``(t_lo, t_hi)``, the smoothed in-range ``inside`` mask,
        the number of ``pieces``, and the region's ``hist`` of the chosen feature.

    Notes
    -----
    1. The whole image is one region on the queue.
    2. Pop a region; histogram every feature over its pixels (hue: NaN pixels ignored, the
       circle cut at its emptiest bin).
    3. Find each histogram's peaks (:func:`histogram_modes`) and bound each peak by the valleys
       beside it; score = (fraction of pixels under the peak) x (peak height / higher valley).
       No peak passes the test: the region is final.
    4. The best peak over all features gives two thresholds, one on each side of it.
    5. Split the region into the pixels in the interval and the rest; open and close the
       in-range mask (disk of `smooth_radius`) to remove noise.
    6. The 4-connected pieces of both parts become new regions (pieces below `min_area` join
       the largest piece they touch); queue them.
    7. Stop when the queue is empty.

    Departures from the book: the book says to smooth until "a single connected subregion
    remains"; Ohlander et al. kept every piece, which is the default (`keep='largest'` gives
    the literal reading). The peak test is not specified in the book; the one above is a
    recommendation. The scan's "red, blue, and green" is just an order.

    Examples
    --------
    >>> from cvlib.data import color_scene
    >>> scene = color_scene()
    >>> labels, log = ohlander(scene["image"], return_tree=True)
    >>> int(labels.max()), [entry["feature"] for entry in log]
    (5, ['Y', 'I_yiq', 'Q'])
    """
    img = v.as_image(rgb, "rgb", ndim=3, channels=3)
    nbins = v.integer(nbins, "nbins", min=4)
    min_area = v.integer(min_area, "min_area", min=1)
    min_peak_fraction = v.in_range(min_peak_fraction, "min_peak_fraction", 0, 1)
    min_peak_valley = v.positive(min_peak_valley, "min_peak_valley")
    smooth_sigma = v.positive(smooth_sigma, "smooth_sigma")
    smooth_radius = v.integer(smooth_radius, "smooth_radius", min=0)
    v.choice(keep, "keep", ("components", "largest"))
    v.boolean(return_tree, "return_tree")
    from skimage.morphology import closing, disk, opening
    footprint = disk(smooth_radius) if smooth_radius else None
    # Step 1: the feature images and their ranges; the whole image is the one region queued.
    feats = colour_features(img, features)
    ranges = {n: (float(np.nanmin(x)), float(np.nanmax(x)) + 1e-9) if n not in _CIRCULAR
              else (0.0, 360.0) for n, x in feats.items() if np.isfinite(x).any()}
    labels = np.zeros(img.shape[:2], dtype=np.int64)
    queue, log, final = [np.ones(img.shape[:2], bool)], [], 0
    while queue:
        region = queue.pop(0)                                       # Step 2
        best = None
        if region.sum() >= 2 * min_area:
            for name, (lo, hi) in ranges.items():                   # Step 3
                found = _best_peak(feats[name][region], lo, hi, nbins, smooth_sigma,
                                   name in _CIRCULAR, min_peak_fraction, min_peak_valley)
                if found is not None and (best is None or found[0] > best[1][0]):
                    best = (name, found)
        pieces = []
        if best is not None:                                        # Steps 4-5
            name, (_, t_lo, t_hi, hist, peak) = best
            inside = _in_range(feats[name], t_lo, t_hi, name in _CIRCULAR) & region
            if footprint is not None:
                inside = closing(opening(inside, footprint), footprint) & region
            pieces = _pieces(region, inside, min_area, keep)        # Step 6
        if len(pieces) < 2:
            final += 1                                              # the region is final
            labels[region] = final
            continue
        if return_tree:
            log.append({"region": region, "feature": name, "peak": int(peak),
                        "thresholds": (float(t_lo), float(t_hi)), "inside": inside,
                        "pieces": len(pieces), "hist": hist})
        queue.extend(pieces)                                        # Step 7: requeue
    from ..regions import relabel_raster
    labels = relabel_raster(labels)
    return (labels, log) if return_tree else labels


def _pieces(region, inside, min_area, keep):
    """The new regions of one split: connected pieces, small ones absorbed by a neighbour."""
    from ..regions import blob_colouring, common_boundaries
    a = blob_colouring(inside)
    if keep == "largest":
        if a.max() == 0:
            return [region]
        largest = a == 1 + int(np.argmax(np.bincount(a.ravel())[1:]))
        rest = region & ~largest
        return [largest, rest] if rest.any() else [region]
    b = blob_colouring(region & ~inside)
    pieces = np.where(a > 0, a, np.where(b > 0, b + a.max(), 0))    # 0 outside the region
    while True:
        sizes = np.bincount(pieces.ravel())
        live = [k for k in range(1, len(sizes)) if sizes[k] > 0]
        small = [k for k in live if sizes[k] < min_area]
        if not small or len(live) < 2:
            break
        k = min(small, key=lambda q: (sizes[q], q))                 # the smallest piece first
        touching = [i + j - k for (i, j) in common_boundaries(pieces) if k in (i, j)
                    and 0 not in (i, j)]
        if not touching:
            break
        pieces[pieces == max(touching, key=lambda q: (sizes[q], -q))] = k   # joins the largest
    return [pieces == k for k in np.unique(pieces) if k > 0]


def histogram3d_segment(rgb, *, bins: int = 16, sigma: float = 1.0, min_count: float = 50,
                        connected: bool = False):
    """Segment a colour image by the modes of its 3-D RGB histogram (Hanson and Riseman).

    Ballard & Brown §5.3.1, Fig. 5.4.

    Parameters
    ----------
    rgb : (M, N, 3) array in [0, 1]
    bins : int
        Levels per channel (16: the 16 x 16 x 16 colour space of Fig. 5.4).
    sigma : float
        Gaussian smoothing of the histogram, in bins.
    min_count : float
        A mode must reach this smoothed count.
    connected : bool
        Split each mode's pixels into 4-connected regions.

    Returns
    -------
    labels : (M, N) int64 ndarray
        1..P: the mode each pixel's colour climbs to (or the connected regions, raster order).
    peaks : (P, 3) int ndarray
        The modes' bins (r, g, b), in the order of the labels before `connected`.
    hist : (bins, bins, bins) ndarray
        The smoothed histogram.

    Notes
    -----
    1. Quantise each channel to `bins` levels. 2. Histogram. 3. Smooth. 4. Modes: bins equal to
    the maximum of their 3 x 3 x 3 neighbourhood with count >= `min_count`. 5. Each bin climbs by
    steepest ascent (26 neighbours) to a mode; a bin that stops at a weaker local maximum goes to
    the nearest mode. Each pixel takes its bin's mode.

    Examples
    --------
    >>> from cvlib.data import color_scene
    >>> labels, peaks, hist = histogram3d_segment(color_scene(variant="quadrants")["image"])
    >>> peaks.tolist()
    [[4, 4, 11], [4, 11, 4], [11, 4, 4], [11, 11, 11]]
    """
    img = v.as_image(rgb, "rgb", ndim=3, channels=3)
    bins = v.integer(bins, "bins", min=2)
    sigma = v.positive(sigma, "sigma", strict=False)
    min_count = v.positive(min_count, "min_count")
    v.boolean(connected, "connected")
    q = np.clip((img * bins).astype(np.int64), 0, bins - 1)                  # Step 1
    hist = np.histogramdd(q.reshape(-1, 3), bins=bins, range=[(0, bins)] * 3)[0]   # Step 2
    hist = ndi.gaussian_filter(hist, sigma) if sigma > 0 else hist           # Step 3
    is_peak = (hist == ndi.maximum_filter(hist, size=3, mode="constant", cval=-1)) & \
        (hist >= min_count)                                                  # Step 4
    peaks = np.argwhere(is_peak)
    if len(peaks) == 0:
        raise ValueError(f"no histogram mode reaches `min_count`={min_count:g}")
    # Step 5: steepest ascent over the 26-neighbourhood, as a pointer per bin
    padded = np.pad(hist, 1, constant_values=-1)
    offsets = np.array([(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)])
    grid = np.stack(np.meshgrid(*[np.arange(bins)] * 3, indexing="ij"), -1).reshape(-1, 3)
    values = np.stack([padded[tuple((grid + 1 + o).T)] for o in offsets], axis=1)
    target = grid + offsets[np.argmax(values, axis=1)]
    pointer = np.ravel_multi_index(target.T, hist.shape)
    while True:
        nxt = pointer[pointer]
        if np.array_equal(nxt, pointer):
            break
        pointer = nxt
    peak_index = np.full(hist.size, -1)
    peak_index[np.ravel_multi_index(peaks.T, hist.shape)] = np.arange(len(peaks))
    mode = peak_index[pointer]
    stray = mode < 0                                          # stopped at a weak local maximum
    if stray.any():
        d = ((grid[stray][:, None, :] - peaks[None]) ** 2).sum(-1)
        mode[stray] = np.argmin(d, axis=1)
    labels = 1 + mode[np.ravel_multi_index(q.reshape(-1, 3).T, hist.shape)].reshape(
        img.shape[:2])
    if connected:
        from ..regions import grey_blob_colouring
        labels = grey_blob_colouring(labels, 0)
    return labels.astype(np.int64), peaks, hist

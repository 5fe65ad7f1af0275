"""Laws' texture energy: 5 x 5 masks, the energy transform, and per-pixel classification.

Laws carried the Fourier ring/sector idea into the image domain: convolve with a small bank of
separable masks, each a band-pass "feature detector" (level, edge, spot, wave, ripple), then
average the absolute response over a window. The averaged magnitudes are the *texture energy*
features of every pixel. Ballard & Brown §6.4.1, Eq. 6.7, Figs. 6.19-6.20.

Mask names: ``"E5L5"`` is ``np.outer(E5, L5)``: the first vector is the vertical (row) profile,
the second the horizontal (column) profile, so E5L5 responds to horizontal edges.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..filtering.histograms import equalize as equalize_hist

__all__ = ["LAWS_VECTORS", "LAWS_FIG_6_19", "LAWS_ZERO_SUM", "laws_mask", "laws_bank",
           "equalize", "laws_energy", "laws_training_samples", "classify_pixels",
           "interior_mask"]

#: Laws' 1-D vectors (level, edge, spot, wave, ripple), built from L3 = [1, 2, 1],
#: E3 = [-1, 0, 1], S3 = [-1, 2, -1] by convolution: L5 = L3*L3, E5 = L3*E3, S5 = L3*S3,
#: R5 = S3*S3, W5 = -(E3*S3).
LAWS_VECTORS = {
    "L5": np.array([1, 4, 6, 4, 1]),
    "E5": np.array([-1, -2, 0, 2, 1]),
    "S5": np.array([-1, 0, 2, 0, -1]),
    "W5": np.array([-1, 2, 0, -2, 1]),
    "R5": np.array([1, -4, 6, -4, 1]),
}
#: The four masks printed in Fig. 6.19, in the book's order (the third is printed as -E5S5).
LAWS_FIG_6_19 = ("E5L5", "R5R5", "E5S5", "L5S5")
#: All 24 zero-sum masks (every pair except L5L5), the "full bank" used for Fig. 6.20.
LAWS_ZERO_SUM = tuple(a + b for a in LAWS_VECTORS for b in LAWS_VECTORS if a + b != "L5L5")


def laws_mask(name: str) -> np.ndarray:
    """One of Laws' 25 masks as a (5, 5) integer array: ``laws_mask("E5L5") = outer(E5, L5)``.

    Ballard & Brown §6.4.1, Fig. 6.19.

    Notes
    -----
    The third mask printed in Fig. 6.19 is ``-outer(E5, S5)`` (equivalently E5 reversed); the
    sign is irrelevant for the energy, which takes absolute values, so the bank uses the plain
    outer product.

    Examples
    --------
    >>> laws_mask("E5L5")[0].tolist()
    [-1, -4, -6, -4, -1]
    >>> laws_mask("X5L5")
    Traceback (most recent call last):
    ...
    ValueError: `name` must be two of 'L5', 'E5', 'S5', 'W5', 'R5' (e.g. 'E5L5'), got 'X5L5'
    """
    if not isinstance(name, str):
        raise TypeError(f"`name` must be a string like 'E5L5', got {v.describe(name)}")
    rows, cols = name[:2], name[2:]
    if len(name) != 4 or rows not in LAWS_VECTORS or cols not in LAWS_VECTORS:
        names = ", ".join(repr(k) for k in LAWS_VECTORS)
        raise ValueError(f"`name` must be two of {names} (e.g. 'E5L5'), got {name!r}")
    return np.outer(LAWS_VECTORS[rows], LAWS_VECTORS[cols])


def laws_bank(names=None) -> dict:
    """A dict ``name -> (5, 5) mask`` (default: all 25 masks, L5L5 first).

    Ballard & Brown §6.4.1, Fig. 6.19 (the book shows four of "twelve actually used" and never
    lists the other eight; this bank exposes all 25 rather than inventing a canonical twelve).

    Examples
    --------
    >>> len(laws_bank()), list(laws_bank(LAWS_FIG_6_19))
    (25, ['E5L5', 'R5R5', 'E5S5', 'L5S5'])
    """
    if names is None:
        names = ("L5L5",) + LAWS_ZERO_SUM
    if isinstance(names, str):
        names = (names,)
    return {n: laws_mask(n) for n in names}


def equalize(f, nbins: int = 256):
    """Histogram equalization to [0, 1] (the preprocessing of Laws' method, §3.2).

    The same algorithm as :func:`skimage.exposure.equalize_hist`: the cumulative histogram,
    evaluated at each pixel by linear interpolation between bin centres. Integer images use one
    bin per integer value, float images `nbins` bins over [min, max]. It is the equalisation of
    Chapter 3, :func:`cvlib.filtering.equalize` with ``method='skimage'``, for 2-D images.

    Ballard & Brown §6.4.1 (with §3.2).

    Examples
    --------
    >>> equalize(np.array([[0, 0], [1, 3]], dtype=np.uint8)).tolist()
    [[0.5, 0.5], [0.75, 1.0]]
    """
    v.as_image(f, "f")
    nbins = v.integer(nbins, "nbins", min=2)
    return equalize_hist(f, nbins, method="skimage")


def laws_energy(f, masks=LAWS_FIG_6_19, window: int = 15, preprocess="equalize",
                boundary: str = "reflect", normalize_by=None):
    """Laws' texture energy transform (Eq. 6.7): windowed mean of ``|f * h_k|`` for each mask.

    Ballard & Brown §6.4.1, Eq. 6.7, Figs. 6.19-6.20.

    Parameters
    ----------
    f : (H, W) array_like
        Grey-level image.
    masks : sequence of str
        Mask names (default the four of Fig. 6.19; :data:`LAWS_ZERO_SUM` is the full bank).
    window : int
        Odd side of the averaging window (15 in the book).
    preprocess : {'equalize', 'local_mean', None}
        ``'equalize'`` (the book), ``'local_mean'`` (Laws' own: subtract the `window` mean), or
        nothing.
    boundary : str
        Border mode of the convolution and the averaging (:mod:`scipy.ndimage`).
    normalize_by : {None, 'L5L5'}
        Divide every energy by the L5L5 energy (contrast normalisation; not in the book).

    Returns
    -------
    (H, W, K) ndarray
        ``E[..., k]`` is the energy image of ``masks[k]``.

    Notes
    -----
    Steps: (1) preprocess; (2) ``f'_k = f * h_k`` (true convolution); (3)
    ``f''_k = mean of |f'_k|`` over the ``window x window`` neighbourhood (``uniform_filter``).
    Departures: Eq. 6.7 is printed as a *sum* while the text says *average*; they differ by the
    constant ``window**2`` and this uses the average. Convolution and correlation differ only in
    the sign of masks with an odd (E5, W5) factor, which the absolute value removes.

    Examples
    --------
    >>> rows = np.arange(64)[:, None] * np.ones((1, 64))
    >>> horizontal = np.cos(2 * np.pi * rows / 4)          # horizontal stripes, period 4
    >>> E = laws_energy(horizontal, masks=("E5L5", "L5E5"), preprocess=None)
    >>> bool(E[32, 32, 0] > 10 and E[32, 32, 1] < 1e-9)
    True
    """
    f = v.as_image(f, "f", min_shape=(5, 5))
    if isinstance(masks, str):
        masks = (masks,)
    bank = laws_bank(tuple(masks))
    window = v.odd(window, "window")
    v.choice(preprocess, "preprocess", ("equalize", "local_mean", None))
    v.choice(boundary, "boundary", ("reflect", "nearest", "mirror", "wrap", "constant"))
    v.choice(normalize_by, "normalize_by", (None, "L5L5"))
    # Step 1: preprocessing.
    if preprocess == "equalize":
        f = equalize(f)
    elif preprocess == "local_mean":
        f = f - ndi.uniform_filter(f, window, mode=boundary)
    out = np.empty(f.shape + (len(bank),))
    for k, h in enumerate(bank.values()):
        # Step 2: convolve with the mask.  Step 3: average |.| over the window.
        response = ndi.convolve(f, h.astype(float), mode=boundary)
        out[..., k] = ndi.uniform_filter(np.abs(response), window, mode=boundary)
    if normalize_by == "L5L5":
        level = ndi.uniform_filter(np.abs(ndi.convolve(f, laws_mask("L5L5").astype(float),
                                                       mode=boundary)), window, mode=boundary)
        out /= np.maximum(level, np.finfo(float).tiny)[..., None]
    return out


def laws_training_samples(train, masks=LAWS_FIG_6_19, window: int = 15, step: int = 7,
                          preprocess=None):
    """Feature vectors ``(X, y)`` from labelled training images, for :func:`classify_pixels`.

    Each ``(image, label)`` of `train` is run through :func:`laws_energy`; pixels farther than
    half a window from its border are sampled every `step` pixels.

    Ballard & Brown §6.4.1, Fig. 6.20 (the training phase of Fig. 6.17).

    Examples
    --------
    >>> X, y = laws_training_samples([(np.zeros((32, 32)), 1), (np.eye(32), 2)], step=9)
    >>> X.shape, sorted(set(y.tolist()))
    ((8, 4), [1, 2])
    """
    if not isinstance(train, (list, tuple)) or not train:
        raise TypeError(f"`train` must be a non-empty list of (image, label) pairs, got "
                        f"{v.describe(train)}")
    step = v.integer(step, "step", min=1)
    window = v.odd(window, "window")
    m = window // 2
    X, y = [], []
    for k, item in enumerate(train):
        if not (isinstance(item, (tuple, list)) and len(item) == 2):
            raise TypeError(f"`train[{k}]` must be an (image, label) pair")
        img, label = item
        E = laws_energy(img, masks=masks, window=window, preprocess=preprocess)
        inner = E[m:E.shape[0] - m:step, m:E.shape[1] - m:step].reshape(-1, E.shape[2])
        X.append(inner)
        y.append(np.full(len(inner), v.integer(label, f"train[{k}][1]")))
    return np.concatenate(X), np.concatenate(y)


def classify_pixels(features, train, method: str = "centroid", standardize: bool = True):
    """Classify every pixel's feature vector by the nearest-prototype rule (§6.4).

    Ballard & Brown §6.4, §6.4.1, Fig. 6.20 (Laws' per-pixel classification).

    Parameters
    ----------
    features : (H, W, K) array_like
        A feature image (e.g. :func:`laws_energy`).
    train : dict or tuple
        Either ``{label: (H, W) bool mask}`` marking training pixels of `features`, or
        ``(X, y)`` with X ``(n, K)`` training vectors and y ``(n,)`` integer labels.
    method : {'centroid', '1nn'}
        Class means as prototypes, or every training sample (1-nearest neighbour).
    standardize : bool
        z-score the features with the training statistics first.

    Returns
    -------
    (H, W) int ndarray of labels.

    Examples
    --------
    >>> feats = np.concatenate([np.zeros((4, 2, 1)), np.ones((4, 2, 1))], axis=1)
    >>> left = np.zeros((4, 4), bool); left[:, 0] = True
    >>> classify_pixels(feats, {1: left, 2: left[:, ::-1]})[0].tolist()
    [1, 1, 2, 2]
    """
    from .patrec import NearestPrototype

    feats = v.as_float_array(features, "features", ndim=3)
    if isinstance(train, dict):
        if not train:
            raise ValueError("`train` must hold at least one class, got an empty dict")
        X, y = [], []
        for label, mask in train.items():
            m = v.as_array(mask, f"train[{label!r}]", ndim=2, dtype_kind="b")
            v.same_shape(("features[..., 0]", feats[..., 0]), (f"train[{label!r}]", m))
            X.append(feats[m])
            y.append(np.full(int(m.sum()), label))
        X, y = np.concatenate(X), np.concatenate(y)
    elif isinstance(train, tuple) and len(train) == 2:
        X = v.as_float_array(train[0], "train[0]", ndim=2)
        y = v.as_array(train[1], "train[1]", ndim=1, dtype_kind="iu")
        if X.shape[1] != feats.shape[2]:
            raise ValueError(f"`train[0]` must have {feats.shape[2]} columns, got {X.shape[1]}")
    else:
        raise TypeError(f"`train` must be a dict of masks or an (X, y) tuple, got "
                        f"{v.describe(train)}")
    model = NearestPrototype(mode=method, standardize=standardize).fit(X, y)
    return model.predict(feats.reshape(-1, feats.shape[2])).reshape(feats.shape[:2])


def interior_mask(labels, margin: int = 7):
    """Pixels farther than `margin` (chessboard distance) from any other label and the border.

    Used to score Fig. 6.20 on interiors, as the book does: energies within half a window of a
    class boundary mix two textures.

    Ballard & Brown §6.4.1, Fig. 6.20.

    Examples
    --------
    >>> lab = np.repeat([[1, 1, 1, 2, 2, 2]], 6, axis=0)
    >>> interior_mask(lab, margin=1)[2].tolist()
    [False, True, False, False, True, False]
    """
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    margin = v.integer(margin, "margin", min=0)
    size = 2 * margin + 1
    # Outside the image counts as a different label on both sides, so the border is excluded.
    hi = ndi.maximum_filter(lab.astype(np.int64), size, mode="constant", cval=int(lab.max()) + 1)
    lo = ndi.minimum_filter(lab.astype(np.int64), size, mode="constant", cval=int(lab.min()) - 1)
    return hi == lo

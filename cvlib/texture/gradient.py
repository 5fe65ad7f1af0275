"""Region texels and the texture gradient: surface orientation from texture (§6.4.3, §6.5).

Region texels are regions fitted with ellipses by their second moments (§6.4.3). On a plane
seen in perspective their size and shape change systematically, and that change - the texture
gradient - gives the plane's orientation in three ways (Fig. 6.24): (1) the rate of change of
texel size, (2) the distortion of a known texel shape (circles image as ellipses), (3) the
vanishing points of rows of texels (:mod:`cvlib.texture.vanishing`).

Frames: ellipse and gradient results are in the camera frame of :func:`cvlib.geometry.rc_to_xy`
(x right, y up, origin at the image centre, focal length `focal` in pixels); slant and tilt are
as in :mod:`cvlib.texture.plane` (the tilt is the image direction in which the plane comes
nearer and texels grow).

Ballard & Brown §6.4.3, §6.5, Figs. 6.21-6.24.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import ellipse_from_moments, image_center
from .plane import normal_from_slant_tilt, slant_tilt  # noqa: F401 (re-exported)

__all__ = ["fit_ellipse_moments", "region_texels", "texel_regions", "texel_feature_summary",
           "texture_gradient_from_texels", "orientation_from_ellipse",
           "orientation_from_ellipses"]

TEXEL_FIELDS = ("xc", "yc", "a", "b", "theta", "mean", "area", "row", "col")


def fit_ellipse_moments(mask) -> dict:
    """The ellipse with a region's second moments: centre, full axes and orientation.

    Ballard & Brown §6.4.3, Fig. 6.22 (ellipse parameters of Appendix 1).

    Parameters
    ----------
    mask : (H, W) bool array_like
        The region.

    Returns
    -------
    dict
        ``xc, yc`` (camera frame: x right, y up, origin at the image centre), ``a >= b`` the
        *full* major and minor axis lengths (``4 sqrt(lambda)``, as scikit-image's
        ``axis_major_length``), ``theta`` the major axis angle counter-clockwise from +x in
        (-pi/2, pi/2], ``area`` in pixels, and ``row, col`` the centroid in array coordinates.

    Notes
    -----
    Steps: central moments mu20, mu02, mu11 of the pixel coordinates divided by the area; the
    covariance's eigenvalues lambda_1 >= lambda_2; ``theta = atan2(2 mu11, mu20 - mu02) / 2``.
    For a solid ellipse with semi-axes A, B, lambda = A^2/4, B^2/4, so ``a = 4 sqrt(lambda_1)
    = 2A``. The book's "a and b are the major and minor axis lengths" does not say full or semi;
    this uses full lengths, like scikit-image (whose ``orientation`` is measured from the row
    axis: ``theta = orientation - pi/2``, wrapped).

    Examples
    --------
    >>> rows, cols = np.mgrid[0:41, 0:61]
    >>> e = fit_ellipse_moments(((cols - 30) / 20.0) ** 2 + ((rows - 20) / 8.0) ** 2 <= 1)
    >>> round(e["a"]), round(e["b"]), round(float(np.degrees(e["theta"])))
    (40, 16, 0)
    """
    m = v.as_array(mask, "mask", ndim=2, dtype_kind="b")
    if not m.any():
        raise ValueError("`mask` must contain at least one pixel")
    rr, cc = np.nonzero(m)
    cr, ccen = image_center(m.shape)
    x, y = cc - ccen, cr - rr
    xc, yc, a, b, theta = ellipse_from_moments(len(x), x.sum(), y.sum(), (x * x).sum(),
                                               (y * y).sum(), (x * y).sum())
    return {"xc": float(xc), "yc": float(yc), "a": float(a), "b": float(b),
            "theta": float(theta), "area": int(len(x)), "row": float(rr.mean()),
            "col": float(cc.mean())}


def region_texels(f, labels, min_area: int = 10) -> np.ndarray:
    """Region texels: an ellipse and a mean grey level for every labelled region.

    Ballard & Brown §6.4.3, Figs. 6.21, 6.22, 6.23 (Maleson's five ellipse parameters plus the mean
    grey level).

    Parameters
    ----------
    f : (H, W) array_like
        Grey-level image (for the mean grey level).
    labels : (H, W) int array_like
        Region labels; 0 is background.
    min_area : int
        Regions with fewer pixels are skipped (their moments are dominated by quantisation).

    Returns
    -------
    structured ndarray
        One record per region with fields ``xc, yc, a, b, theta`` (as in
        :func:`fit_ellipse_moments`), ``mean``, ``area``, ``row, col``, plus ``label``.

    Examples
    --------
    >>> lab = np.zeros((20, 20), int); lab[2:6, 2:12] = 1; lab[10:18, 10:12] = 2
    >>> t = region_texels(lab * 0.5, lab, min_area=4)
    >>> t["label"].tolist(), np.round(t["theta"], 3).tolist(), t["mean"].tolist()
    ([1, 2], [0.0, 1.571], [0.5, 1.0])
    """
    f = v.as_image(f, "f")
    lab = v.as_array(labels, "labels", ndim=2, dtype_kind="iu").astype(np.int64)
    v.same_shape(("f", f), ("labels", lab))
    if lab.min() < 0:
        raise ValueError("`labels` must be non-negative (0 is background)")
    min_area = v.integer(min_area, "min_area", min=1)
    rows, cols = np.indices(lab.shape)
    cr, cc = image_center(lab.shape)
    x, y = (cols - cc).ravel(), (cr - rows).ravel()
    flat = lab.ravel()
    n = int(flat.max()) + 1
    s = lambda w: np.bincount(flat, weights=w, minlength=n)  # noqa: E731
    m00 = np.bincount(flat, minlength=n).astype(float)
    keep = np.nonzero(m00 >= min_area)[0]
    keep = keep[keep > 0]
    xc, yc, a, b, theta = ellipse_from_moments(m00[keep], s(x)[keep], s(y)[keep],
                                               s(x * x)[keep], s(y * y)[keep], s(x * y)[keep])
    dtype = [(k, float) for k in TEXEL_FIELDS] + [("label", np.int64)]
    out = np.zeros(len(keep), dtype=dtype)
    out["xc"], out["yc"], out["a"], out["b"], out["theta"] = xc, yc, a, b, theta
    out["mean"] = s(f.ravel())[keep] / m00[keep]
    out["area"] = m00[keep]
    out["row"], out["col"] = cr - yc, xc + cc
    out["label"] = keep
    return out


def texel_feature_summary(texels) -> dict:
    """Ranges of the texel features (Fig. 6.23): size, elongation, orientation, grey level.

    Ballard & Brown §6.4.3, Fig. 6.23.

    Returns
    -------
    dict
        For ``a``, ``b``, ``elongation`` (a/b), ``mean`` and ``area``: ``(min, median, max)``;
        for ``theta``: ``(circular mean, spread)`` with the doubled-angle statistics of an
        undirected orientation (spread 0 = all parallel, 1 = uniform); and ``count``.

    Examples
    --------
    >>> t = np.zeros(2, dtype=[("a", float), ("b", float), ("theta", float), ("mean", float),
    ...                        ("area", float)])
    >>> t["a"], t["b"], t["theta"] = [4, 6], [2, 2], [0.1, 0.1]
    >>> s = texel_feature_summary(t)
    >>> s["elongation"], round(s["theta"][1], 6)
    ((2.0, 2.5, 3.0), 0.0)
    """
    if not isinstance(texels, np.ndarray) or texels.dtype.names is None or \
            not {"a", "b", "theta", "mean", "area"} <= set(texels.dtype.names):
        raise TypeError("`texels` must be the structured array of region_texels, got "
                        f"{v.describe(texels)}")
    if len(texels) == 0:
        raise ValueError("`texels` must hold at least one texel")
    rng = lambda x: (float(np.min(x)), float(np.median(x)), float(np.max(x)))  # noqa: E731
    z = np.mean(np.exp(2j * texels["theta"]))
    elong = texels["a"] / np.maximum(texels["b"], 1e-12)
    return {"a": rng(texels["a"]), "b": rng(texels["b"]), "elongation": rng(elong),
            "mean": rng(texels["mean"]), "area": rng(texels["area"]),
            "theta": (float(np.angle(z) / 2), float(1 - abs(z))), "count": len(texels)}


def _lstsq_affine(xy, c, robust):
    A = np.column_stack([xy, np.ones(len(xy))])
    w = np.ones(len(c))
    for _ in range(20 if robust else 1):
        coef = np.linalg.lstsq(A * w[:, None], c * w, rcond=None)[0]
        if not robust:
            break
        res = c - A @ coef
        scale = 1.4826 * np.median(np.abs(res - np.median(res))) + 1e-12
        u = np.abs(res) / (1.345 * scale)
        w = np.sqrt(1 / np.maximum(u, 1.0))   # Huber weights (square roots, for lstsq)
    return coef


def texture_gradient_from_texels(xy, areas, focal=None, robust: bool = False) -> dict:
    """Plane orientation from the gradient of texel size (method 1 of §6.5, Fig. 6.24a).

    Ballard & Brown §6.5, Fig. 6.24.

    Parameters
    ----------
    xy : (N, 2) array_like
        Texel centres in the camera frame (x right, y up, origin at the principal point).
    areas : (N,) array_like
        Image areas of the texels (pixels), equal-sized texels on the plane.
    focal : float, optional
        Focal length in pixels; needed for the slant and the normal.
    robust : bool
        Huber-weighted fit, against merged or broken texels.

    Returns
    -------
    dict
        ``gradient (alpha, beta)``, ``tilt`` (image direction in which texels grow),
        ``horizon (alpha, beta, gamma)`` - the vanishing line ``alpha x + beta y + gamma = 0``
        where texels shrink to nothing - and, with `focal`, ``normal`` and ``slant``
        (otherwise None).

    Notes
    -----
    Model (derived for this project): a texel of area A_0 on the plane ``n . X = d``, imaged at
    (x, y), has area ``A_img = A_0 (n_x x + n_y y + f n_z)^3 / (f d^2)`` to first order, so
    ``A_img^(1/3)`` is an affine function ``alpha x + beta y + gamma`` with
    ``(alpha, beta, gamma)`` proportional to ``(n_x, n_y, f n_z)``. Steps: (1) least squares
    for ``A^(1/3)``; (2) ``tilt = atan2(beta, alpha)``; (3) with f, ``n ∝ (alpha, beta,
    gamma / f)`` and ``slant = atan(f sqrt(alpha^2 + beta^2) / gamma)``. The book states only
    the idea (direction and magnitude of the size gradient); this closed form makes it exact.

    Examples
    --------
    >>> n = normal_from_slant_tilt(np.radians(50), np.radians(30))
    >>> xy = np.random.default_rng(0).uniform(-200, 200, (40, 2))
    >>> areas = 5.0 * (xy @ n[:2] + 500 * n[2]) ** 3 / 500
    >>> out = texture_gradient_from_texels(xy, areas, focal=500)
    >>> round(float(np.degrees(out["tilt"])), 6), round(float(np.degrees(out["slant"])), 6)
    (30.0, 50.0)
    """
    xy = v.as_points(xy, "xy", min_count=3)
    areas = v.as_float_array(areas, "areas", ndim=1)
    if len(areas) != len(xy):
        raise ValueError(f"`areas` must have one entry per texel ({len(xy)}), got {len(areas)}")
    if np.any(areas <= 0):
        raise ValueError("`areas` must be positive")
    v.boolean(robust, "robust")
    alpha, beta, gamma = _lstsq_affine(xy, np.cbrt(areas), robust)
    out = {"gradient": (float(alpha), float(beta)), "tilt": float(np.arctan2(beta, alpha)),
           "horizon": (float(alpha), float(beta), float(gamma)), "normal": None, "slant": None}
    if focal is not None:
        focal = v.positive(focal, "focal")
        n = np.array([alpha, beta, gamma / focal])
        n = n / np.linalg.norm(n) * np.sign(gamma if gamma != 0 else 1)
        out["normal"] = n
        out["slant"] = float(np.arctan2(focal * np.hypot(alpha, beta), abs(gamma)))
    return out


def orientation_from_ellipse(a, b, theta):
    """Slant and tilt (mod pi) of a plane from the image of a circle (method 2 of §6.5).

    Ballard & Brown §6.5, Fig. 6.24 ([Stevens 1979]).

    Parameters
    ----------
    a, b : float or ndarray
        Major and minor axis lengths (full or semi: only the ratio matters).
    theta : float or ndarray
        Major axis angle (camera frame, counter-clockwise from +x).

    Returns
    -------
    tilt_mod_pi, slant
        ``tilt = theta + pi/2 (mod pi)`` - the minor axis, along which the plane is
        foreshortened - and ``slant = arccos(b / a)``.

    Notes
    -----
    Exact under orthographic projection (or weak perspective near the optical axis); off axis
    the ratio picks up an obliquity factor. The tilt is ambiguous by pi (and the slant's sign):
    an ellipse cannot say which end of the minor axis is nearer - the size gradient can.

    Examples
    --------
    >>> t, s = orientation_from_ellipse(2.0, 1.0, 0.0)
    >>> round(float(np.degrees(t)), 6), round(float(np.degrees(s)), 6)
    (90.0, 60.0)
    """
    a = v.as_float_array(a, "a", ndim=(0, 1))
    b = v.as_float_array(b, "b", ndim=(0, 1))
    theta = v.as_float_array(theta, "theta", ndim=(0, 1))
    if np.any(a <= 0) or np.any(b < 0) or np.any(b > a * (1 + 1e-12)):
        raise ValueError("axis lengths must satisfy 0 <= b <= a and a > 0")
    tilt = np.mod(theta + np.pi / 2, np.pi)
    slant = np.arccos(np.clip(b / a, 0, 1))
    return (float(tilt), float(slant)) if tilt.ndim == 0 else (tilt, slant)


def orientation_from_ellipses(texels, weights: str = "area"):
    """Average slant and tilt (mod pi) over many elliptical texels.

    The tilt is averaged on doubled angles (an undirected orientation), the slant as a
    weighted mean. Ballard & Brown §6.5, Fig. 6.24.

    Parameters
    ----------
    texels : structured ndarray
        From :func:`region_texels` (fields a, b, theta, area).
    weights : {'area', 'equal'}

    Returns
    -------
    tilt_mod_pi, slant : float
    """
    if not isinstance(texels, np.ndarray) or texels.dtype.names is None or \
            not {"a", "b", "theta", "area"} <= set(texels.dtype.names) or len(texels) == 0:
        raise TypeError("`texels` must be a non-empty structured array from region_texels")
    v.choice(weights, "weights", ("area", "equal"))
    w = texels["area"] if weights == "area" else np.ones(len(texels))
    tilt, slant = orientation_from_ellipse(texels["a"], texels["b"], texels["theta"])
    tilt, slant = np.atleast_1d(tilt), np.atleast_1d(slant)
    z = np.sum(w * np.exp(2j * tilt))
    return float(np.mod(np.angle(z) / 2, np.pi)), float(np.sum(w * slant) / np.sum(w))




def texel_regions(f, tau: float = 0.15, min_area: int = 10, max_fraction: float = 0.05,
                  min_solidity: float = 0.85, passes: int = 3,
                  connectivity: int = 4, sigma: float = 0.0) -> np.ndarray:
    """Segment an image into convex, roughly uniform regions: candidate region texels.

    Ballard & Brown §6.4.3, Fig. 6.21 (a grey-level region grower, then its parameters
    "controlled so as to encourage convex regions").

    Parameters
    ----------
    f : (H, W) array_like
    tau : float
        Grey-level tolerance of the region grower (:func:`cvlib.texture.grow_regions`).
    min_area : int
        Smaller regions are dropped.
    max_fraction : float
        Regions larger than this fraction of the image are background, not texels.
    min_solidity : float
        A region whose area over its convex hull's area is below this is grown again, inside
        itself, with half the tolerance (up to `passes` times).
    passes : int
    connectivity : {4, 8}
        Neighbourhood of the region grower (8 keeps thin diagonal texels in one piece).
    sigma : float
        Gaussian smoothing before growing (for natural textures whose texels are not
        uniform in grey, e.g. ``gravel``).

    Returns
    -------
    (H, W) int ndarray
        Labels 1 .. n of the texel regions, 0 elsewhere.

    Notes
    -----
    Steps: (1) grow regions on grey level; (2) drop background and tiny regions; (3) regrow
    non-convex regions with a stricter tolerance, which separates touching texels of slightly
    different grey; (4) relabel.

    Examples
    --------
    >>> f = np.zeros((30, 30)); f[5:10, 5:20] = 1.0; f[15:25, 10:14] = 0.8
    >>> np.unique(texel_regions(f, tau=0.1, max_fraction=0.2)).tolist()
    [0, 1, 2]
    """
    from skimage.measure import regionprops
    from .segmentation import grow_regions
    f = v.as_image(f, "f", min_shape=(2, 2))
    tau = v.positive(tau, "tau")
    min_area = v.integer(min_area, "min_area", min=1)
    max_fraction = v.in_range(max_fraction, "max_fraction", 0, 1, lo_open=True)
    min_solidity = v.in_range(min_solidity, "min_solidity", 0, 1)
    passes = v.integer(passes, "passes", min=0)
    sigma = v.positive(sigma, "sigma", strict=False)
    if sigma > 0:
        f = ndi.gaussian_filter(f, sigma)
    labels = grow_regions(f, tau, connectivity)
    out = np.zeros(f.shape, dtype=np.int64)
    todo = [(labels, tau, 0)]
    n = 0
    while todo:
        lab, t, depth = todo.pop()
        for p in regionprops(lab):
            if p.area < min_area or p.area > max_fraction * f.size:
                continue
            r0, c0, r1, c1 = p.bbox
            region = lab[r0:r1, c0:c1] == p.label
            if p.solidity < min_solidity and depth < passes:
                sub = np.zeros(f.shape, dtype=np.int64)
                sub[r0:r1, c0:c1] = grow_regions(f[r0:r1, c0:c1], t / 2, connectivity,
                                                 mask=region)
                todo.append((sub, t / 2, depth + 1))
                continue
            n += 1
            out[r0:r1, c0:c1][region] = n
    return out

"""Surface orientation from shading (§3.5.3-3.5.4): photometric stereo and shape from shading.

Frame and gradients as in :mod:`cvlib.imaging.reflectance` (x right, y down, z into the scene,
``n = (-p, -q, -1) / sqrt(1 + p^2 + q^2)``). Images are ``f[row, col]``.

Stereographic coordinates
-------------------------
``(f, g) = 2 (p, q) / (1 + sqrt(1 + p^2 + q^2))`` (Ikeuchi & Horn). They stay finite at an
occluding contour, where ``f^2 + g^2 = 4``. In terms of the unit normal,
``(f, g) = -2 (n_x, n_y) / (1 - n_z)``; at the limb the normal lies in the image plane and
points outward, so ``(f, g) = -2 (cos phi, sin phi)`` with phi the outward contour normal's
angle (the gradient (p, q) points uphill, i.e. inward).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v
from .imaging.reflectance import source_direction

__all__ = ["photometric_stereo", "pq_to_stereographic", "stereographic_to_pq", "lambert_R",
           "occluding_contour", "shape_from_shading"]


def photometric_stereo(images, sources, shadow_eps: float = 1e-6):
    """Albedo and unit normal at every pixel from images under three or more known sources.

    Ballard & Brown §3.5.3, Eq. 3.43-3.47, Fig. 3.31 [Woodham 1978].

    Parameters
    ----------
    images : (K, H, W) array_like
        K >= 3 images of the same Lambertian scene, one per source, in linear intensity units.
    sources : (K, 3) array_like
        Direction toward each source (rows; normalised here), Conventions frame.
    shadow_eps : float
        A pixel is used only if every image is brighter than this (lit by every source).

    Returns
    -------
    albedo : (H, W) ndarray
        ``r0 = |N^-1 I|`` (Eq. 3.46); NaN where not `valid`.
    normals : (H, W, 3) ndarray
        ``n = N^-1 I / r0`` (Eq. 3.47); NaN where not `valid`.
    valid : (H, W) bool ndarray
        Pixels lit by every source.

    Notes
    -----
    Steps: stack the source directions as the rows of N; solve ``N m = I`` for ``m = r0 n`` at
    every pixel (exactly for K = 3, least squares for K > 3); the albedo is ``|m|``, the normal
    ``m / |m|``. The book asks for sources "not coplanar"; what matters is that the three
    directions are linearly independent (not in one plane *through the origin*), otherwise N
    has no inverse; that is checked. A pixel in shadow under any source breaks the model
    ``I_k = r0 n_k . n``, so it is masked out.

    Examples
    --------
    >>> n = np.array([0.0, -0.6, -0.8])            # one pixel's normal, albedo 0.5
    >>> S = np.array([[0, 0, -1], [-0.5, 0, -1], [0, -0.5, -1]]) / np.array([[1], [1.25], [1.25]]) ** 0.5
    >>> I = (0.5 * S @ n).reshape(3, 1, 1)
    >>> rho, nrm, ok = photometric_stereo(I, S)
    >>> round(float(rho[0, 0]), 12), (np.round(nrm[0, 0], 12) + 0.0).tolist()
    (0.5, [0.0, -0.6, -0.8])
    """
    imgs = v.as_float_array(images, "images", ndim=3)
    src = v.as_float_array(sources, "sources", ndim=2)
    if src.shape[1] != 3:
        raise ValueError(f"`sources` must have shape (K, 3), got shape {src.shape}")
    if src.shape[0] != imgs.shape[0]:
        raise ValueError(f"`sources` must have one row per image ({imgs.shape[0]}), got "
                         f"{src.shape[0]}")
    if imgs.shape[0] < 3:
        raise ValueError(f"`images` must hold at least 3 images, got {imgs.shape[0]}")
    shadow_eps = v.positive(shadow_eps, "shadow_eps", strict=False)
    norms = np.linalg.norm(src, axis=1, keepdims=True)
    if np.any(norms == 0):
        raise ValueError("`sources` must not contain a zero vector")
    N = src / norms
    if np.linalg.matrix_rank(N, tol=1e-9) < 3:
        raise ValueError("`sources` must be linearly independent (three directions in one "
                         "plane through the origin cannot fix a normal)")
    K, H, W = imgs.shape
    m = np.linalg.lstsq(N, imgs.reshape(K, -1), rcond=None)[0].T.reshape(H, W, 3)
    albedo = np.linalg.norm(m, axis=-1)
    valid = np.all(imgs > shadow_eps, axis=0) & (albedo > 0)
    normals = np.full((H, W, 3), np.nan)
    normals[valid] = m[valid] / albedo[valid, None]
    return np.where(valid, albedo, np.nan), normals, valid


def pq_to_stereographic(p, q):
    """Gradient (p, q) to Ikeuchi's stereographic coordinates (f, g).

    Ballard & Brown §3.5.4 (the Gaussian-sphere coordinates of Fig. 3.32(b)).

    Examples
    --------
    >>> f, g = pq_to_stereographic(0.75, 0.0)
    >>> round(float(f), 12), round(float(g), 12)
    (0.666666666667, 0.0)
    """
    p = v.as_float_array(p, "p", ndim=(0, 1, 2, 3))
    q = v.as_float_array(q, "q", ndim=(0, 1, 2, 3))
    v.same_shape(("p", p), ("q", q))
    k = 1.0 + np.sqrt(1.0 + p * p + q * q)
    return 2.0 * p / k, 2.0 * q / k


def stereographic_to_pq(f, g):
    """Inverse of :func:`pq_to_stereographic`: ``(p, q) = 4 (f, g) / (4 - f^2 - g^2)``.

    Ballard & Brown §3.5.4.

    Examples
    --------
    >>> [float(x) for x in stereographic_to_pq(*pq_to_stereographic(0.3, -2.0))]
    [0.3, -2.0]
    """
    f = v.as_float_array(f, "f", ndim=(0, 1, 2, 3))
    g = v.as_float_array(g, "g", ndim=(0, 1, 2, 3))
    v.same_shape(("f", f), ("g", g))
    rho2 = f * f + g * g
    if np.any(rho2 >= 4):
        raise ValueError("`f`, `g` must lie inside the circle f^2 + g^2 < 4 (the limb and "
                         "beyond have no finite gradient)")
    return 4.0 * f / (4.0 - rho2), 4.0 * g / (4.0 - rho2)


def lambert_R(ps: float, qs: float, coords: str = "pq", r0: float = 1.0):
    """The Lambertian reflectance map and its partial derivatives, as functions.

    Ballard & Brown §3.5.4, Eq. 3.42 and Eq. 3.52 (the (theta, phi) form, here stereographic),
    used by Algorithm 3.3.

    Parameters
    ----------
    ps, qs : float
        Gradient of the source direction.
    coords : {"pq", "stereographic"}
        The coordinates the functions take: gradient (p, q) or stereographic (f, g).
    r0 : float
        Reflectance factor.

    Returns
    -------
    R, Ra, Rb : callable
        ``R(a, b)``, ``dR/da(a, b)`` and ``dR/db(a, b)`` with ``(a, b) = (p, q)`` or ``(f, g)``;
        R is clipped at 0 beyond the terminator and its derivatives are 0 there.

    Examples
    --------
    >>> R, Rp, Rq = lambert_R(0.0, 0.0)
    >>> float(R(0.0, 0.0)), float(Rp(0.0, 0.0)), round(float(Rp(1.0, 0.0)), 6)
    (1.0, 0.0, -0.353553)
    """
    ps, qs = v.number(ps, "ps"), v.number(qs, "qs")
    coords = v.choice(coords, "coords", ("pq", "stereographic"))
    r0 = v.positive(r0, "r0")
    sx, sy, sz = source_direction(ps, qs)

    # n . s and its partial derivatives, written out (these run on every sweep)
    if coords == "pq":
        ks = np.sqrt(1.0 + ps * ps + qs * qs)

        def dot(a, b):
            return (1.0 + ps * a + qs * b) / (np.sqrt(1.0 + a * a + b * b) * ks)

        def d_a(a, b):   # (ps (1 + q^2) - p - qs p q) / k^3
            return (ps * (1.0 + b * b) - a - qs * a * b) / ((1.0 + a * a + b * b) ** 1.5 * ks)

        def d_b(a, b):
            return (qs * (1.0 + a * a) - b - ps * a * b) / ((1.0 + a * a + b * b) ** 1.5 * ks)
    else:
        # n = (-4f, -4g, f^2 + g^2 - 4) / (4 + f^2 + g^2)
        def dot(a, b):
            r2 = a * a + b * b
            return (-4.0 * (a * sx + b * sy) + (r2 - 4.0) * sz) / (4.0 + r2)

        def d_a(a, b):
            r2 = a * a + b * b
            num = -4.0 * (a * sx + b * sy) + (r2 - 4.0) * sz
            return ((-4.0 * sx + 2.0 * a * sz) * (4.0 + r2) - 2.0 * a * num) / (4.0 + r2) ** 2

        def d_b(a, b):
            r2 = a * a + b * b
            num = -4.0 * (a * sx + b * sy) + (r2 - 4.0) * sz
            return ((-4.0 * sy + 2.0 * b * sz) * (4.0 + r2) - 2.0 * b * num) / (4.0 + r2) ** 2

    def R(a, b):
        return r0 * np.maximum(dot(a, b), 0.0)

    def Ra(a, b):
        return np.where(dot(a, b) > 0, r0 * d_a(a, b), 0.0)

    def Rb(a, b):
        return np.where(dot(a, b) > 0, r0 * d_b(a, b), 0.0)

    return R, Ra, Rb


def occluding_contour(mask, sigma: float = 2.0):
    """Boundary pixels of a silhouette and the outward normal direction there.

    Ballard & Brown §3.5.4, Fig. 3.32(a, c) (boundary conditions at the occluding contour).

    Parameters
    ----------
    mask : (H, W) array_like of bool
        The object's silhouette.
    sigma : float
        Gaussian smoothing (pixels) of the silhouette before differentiating.

    Returns
    -------
    contour : (H, W) bool ndarray
        Object pixels with a 4-neighbour outside the object.
    phi : (H, W) ndarray
        Angle of the outward normal, ``arctan2(d_row, d_col)`` (clockwise on screen, the
        library's convention), at contour pixels; NaN elsewhere.

    Notes
    -----
    The outward normal is minus the gradient of the smoothed silhouette. The book's Eq. 3.52
    text swaps the two spherical angles: at an occluding contour the surface normal is
    perpendicular to the line of sight, so its *polar* angle is theta = pi/2, and its
    *azimuth* is phi = this outward normal direction, i.e. the contour's tangent angle
    ``atan2(dy, dx)`` turned by 90 degrees toward the outside, not the tangent angle itself.

    Examples
    --------
    >>> rr, cc = np.mgrid[0:41, 0:41]
    >>> contour, phi = occluding_contour((rr - 20) ** 2 + (cc - 20) ** 2 < 15 ** 2)
    >>> round(float(np.degrees(phi[20, 34])), 1) + 0.0, round(float(np.degrees(phi[34, 20])), 1)
    (0.0, 90.0)
    """
    mask = v.as_array(mask, "mask", ndim=2, dtype_kind="b", min_shape=(3, 3))
    sigma = v.positive(sigma, "sigma")
    if not mask.any():
        raise ValueError("`mask` must contain at least one object pixel")
    contour = mask & ~ndi.binary_erosion(mask, border_value=0)
    smooth = ndi.gaussian_filter(mask.astype(float), sigma, mode="constant")
    gy, gx = np.gradient(smooth)
    phi = np.where(contour, np.arctan2(-gy, -gx), np.nan)
    return contour, phi


def shape_from_shading(image, reflectance, fixed, p0, q0, mask=None, lam: float = 0.5,
                       n_iter: int = 1500, tol=None):
    """Ikeuchi's shape from shading by relaxation: Algorithm 3.3.

    Ballard & Brown §3.5.4, Algorithm 3.3, Eq. 3.48-3.52, Fig. 3.32 [Ikeuchi 1980].

    Parameters
    ----------
    image : (H, W) array_like
        Image intensities in the units of the reflectance map (e.g. [0, 1]).
    reflectance : (R, Ra, Rb)
        The reflectance map and its partial derivatives as functions of the two orientation
        coordinates, e.g. ``lambert_R(ps, qs)`` (gradient) or
        ``lambert_R(ps, qs, "stereographic")``.
    fixed : (H, W) array_like of bool
        Boundary pixels whose orientation is known and held fixed (the boundary conditions).
    p0, q0 : (H, W) array_like
        Starting orientation: the known values on `fixed`, anything (e.g. 0) elsewhere.
    mask : (H, W) array_like of bool, optional
        The object; pixels outside it are never updated. Default: everything.
    lam : float
        Smoothness weight lambda of Eq. 3.48 (> 0). Small values trust the image more and
        become unstable (for [0, 1] images, lambda <~ 0.1 diverges on a sphere).
    n_iter : int
        Maximum number of sweeps.
    tol : float, optional
        Stop when no coordinate changes by more than this in a sweep.

    Returns
    -------
    p, q : (H, W) ndarray
        The orientation in the reflectance map's coordinates.
    history : dict
        ``"residual"``: mean |I - R(p, q)| over the free pixels after each sweep;
        ``"change"``: the largest update of each sweep.

    Notes
    -----
    Steps (Step 0-2 of Algorithm 3.3): fix the boundary values; then repeatedly set, at every
    free pixel at once,

        p <- p_av + T dR/dp(p_av, q_av),  q <- q_av + T dR/dq(p_av, q_av),
        T = (I - R(p_av, q_av)) / lambda,

    with p_av, q_av the 4-neighbour means of Eq. 3.51, until the updates are small.

    Departures from the print: (1) R and its derivatives are evaluated at the neighbour means,
    as in Ikeuchi & Horn; the book's ``T(x, y, p, q)`` leaves the point open. (2) The update
    is Jacobi (all pixels from the previous sweep), which is what the printed step 1 describes;
    the book calls it Gauss-Seidel. (3) Eq. 3.48 penalises squared Laplacians; the update
    actually follows from the squared-gradient smoothness ``p_x^2 + p_y^2 + q_x^2 + q_y^2`` by
    minimising the *total* error (see Exercise 3.7), with lambda a regularisation weight rather
    than a Lagrange multiplier. (4) "Pick an initial p0 near boundaries" means: fix the
    boundary values and start anywhere inside. (5) The boundary condition of Eq. 3.52 is
    corrected, see :func:`occluding_contour`.

    Examples
    --------
    >>> from cvlib.data.shaded_surfaces import lambert_sphere
    >>> s = lambert_sphere((41, 41), radius=18, source=(0.3, 0.2))
    >>> ring = s.mask & (s.radius_map >= 0.85 * 18)
    >>> p, q, hist = shape_from_shading(s.image, lambert_R(0.3, 0.2), ring,
    ...                                 np.where(ring, s.p, 0), np.where(ring, s.q, 0),
    ...                                 mask=s.mask, lam=0.25, n_iter=500)
    >>> bool(hist["residual"][-1] < 0.02)
    True
    """
    img = v.as_image(image, "image", min_shape=(3, 3))
    if not (isinstance(reflectance, (tuple, list)) and len(reflectance) == 3
            and all(callable(f) for f in reflectance)):
        raise TypeError(f"`reflectance` must be a triple of functions (R, Ra, Rb), got "
                        f"{v.describe(reflectance)}")
    R, Ra, Rb = reflectance
    fixed = v.as_array(fixed, "fixed", ndim=2, dtype_kind="b")
    p = v.as_float_array(p0, "p0", ndim=2).copy()
    q = v.as_float_array(q0, "q0", ndim=2).copy()
    mask = np.ones(img.shape, bool) if mask is None else v.as_array(mask, "mask", ndim=2,
                                                                     dtype_kind="b")
    v.same_shape(("image", img), ("fixed", fixed), ("p0", p), ("q0", q), ("mask", mask))
    lam = v.positive(lam, "lam")
    n_iter = v.integer(n_iter, "n_iter", min=0)
    tol = None if tol is None else v.positive(tol, "tol")
    free = mask & ~fixed
    if not free.any():
        raise ValueError("`fixed` leaves no free pixel inside `mask` to solve for")
    # Step 0: the 4-neighbour mean as a correlation kernel; fixed pixels keep p0, q0
    kernel = np.array([[0.0, 0.25, 0.0], [0.25, 0.0, 0.25], [0.0, 0.25, 0.0]])
    residual, change = [], []
    for _ in range(n_iter):
        # Step 1: neighbour means, then the correction along the reflectance map's gradient
        pa = ndi.correlate(p, kernel, mode="nearest")
        qa = ndi.correlate(q, kernel, mode="nearest")
        T = (img - R(pa, qa)) / lam
        p_new = np.where(free, pa + T * Ra(pa, qa), p)
        q_new = np.where(free, qa + T * Rb(pa, qa), q)
        step = max(np.abs(p_new - p).max(), np.abs(q_new - q).max())
        p, q = p_new, q_new
        # Step 2: how well the image is explained, and whether anything still moves
        residual.append(float(np.abs(img - R(p, q))[free].mean()))
        change.append(float(step))
        if not np.isfinite(step):
            break
        if tol is not None and step < tol:
            break
    return p, q, {"residual": np.array(residual), "change": np.array(change)}

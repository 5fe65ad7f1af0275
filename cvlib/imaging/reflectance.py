"""Reflectance models, gradient space and reflectance maps (§3.5.1-3.5.2).

The one frame of Chapter 3 (Conventions)
----------------------------------------
x right (columns), y down (rows), z into the scene; the viewer looks along +z, so the direction
*toward* the viewer is ``v = (0, 0, -1)``. A surface is a height toward the viewer,
``h(x, y) = -z`` (the book's "-z = f(x, y)"), with gradient ``p = dh/dx``, ``q = dh/dy``
(Eq. 3.36). Its unit normal, pointing toward the viewer, is

    n = (-p, -q, -1) / sqrt(1 + p^2 + q^2),

and a distant source "at gradient (p_s, q_s)" lies in the direction
``s = (-p_s, -q_s, -1) / sqrt(1 + p_s^2 + q_s^2)``. The book writes the normal as (p, q, -1),
which belongs to the other convention (z = f(x, y)); the reflectance-map formulas are the same
either way because they only involve n . s, but rendering and integrating depth are not.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["lambert", "specular_cosine", "matte_specular", "lommel_seeliger", "angles",
           "angles_from_pq", "plane_gradient", "normal_from_pq", "pq_from_normal",
           "source_direction", "gradient_grid", "reflectance_map", "specular_peak", "render"]

VIEWER = np.array([0.0, 0.0, -1.0])


def _cosines(*named):
    arrays = [v.as_float_array(a, n, ndim=None) for a, n in named]
    for a, (_, n) in zip(arrays, named):
        if np.any(np.abs(a) > 1 + 1e-12):
            raise ValueError(f"`{n}` must be a cosine in [-1, 1], got values up to "
                             f"{float(np.abs(a).max()):.3g}")
    try:
        return np.broadcast_arrays(*arrays)
    except ValueError:
        raise ValueError("the cosines must broadcast together, got shapes "
                         + ", ".join(str(np.shape(a)) for a in arrays)) from None


def lambert(cos_i, albedo=1.0):
    """Lambertian (ideal matte) radiance ``albedo * max(cos i, 0)``.

    Ballard & Brown §3.5.1 (Lambertian surfaces), Eq. 3.40.

    Parameters
    ----------
    cos_i : array_like
        Cosine of the incidence angle (between normal and source).
    albedo : float or array_like
        Reflectance factor r0 (>= 0).

    Examples
    --------
    >>> lambert([1.0, 0.5, -0.2], albedo=0.8).tolist()
    [0.8, 0.4, 0.0]
    """
    (cos_i,) = _cosines((cos_i, "cos_i"))
    albedo = v.as_float_array(albedo, "albedo", ndim=None)
    if np.any(albedo < 0):
        raise ValueError("`albedo` must be >= 0")
    return albedo * np.maximum(cos_i, 0.0)


def specular_cosine(cos_i, cos_e, cos_g):
    """Cosine between the mirror direction of the source and the viewer: ``2 cos i cos e - cos g``.

    Ballard & Brown §3.5.1 (the quantity C before Eq. 3.35).

    Notes
    -----
    With unit normal N, source L and viewer V, the mirror direction is ``2 (N.L) N - L``, and
    its dot product with V is ``2 (N.L)(N.V) - L.V = 2 cos i cos e - cos g``. C is 1 when the
    viewer is on the mirror direction and negative beyond 90 degrees from it.

    Examples
    --------
    >>> round(float(specular_cosine(np.cos(0.3), np.cos(0.3), np.cos(0.6))), 12)  # on the mirror ray
    1.0
    """
    ci, ce, cg = _cosines((cos_i, "cos_i"), (cos_e, "cos_e"), (cos_g, "cos_g"))
    return 2.0 * ci * ce - cg


def matte_specular(cos_i, cos_e, cos_g, s: float = 0.5, n: float = 10):
    """The matte + specular radiance of Eq. 3.35: ``s max(C, 0)^n + (1 - s) max(cos i, 0)``.

    Ballard & Brown §3.5.1, Eq. 3.35, Fig. 3.30.

    Parameters
    ----------
    cos_i, cos_e, cos_g : array_like
        Cosines of incidence, emittance and phase angles.
    s : float
        Fraction of specular reflection, in [0, 1].
    n : float
        Sharpness of the specular lobe (>= 1).

    Notes
    -----
    The printed formula raises C itself to the power n. C is negative more than 90 degrees away
    from the mirror direction, which makes odd n give negative light and fractional n give NaN,
    so C is clipped at 0 first. The matte term is clipped too (self-shadow). Where the source is
    behind the surface (cos i <= 0) the specular term is also 0: a mirror lit from behind
    reflects nothing.

    Examples
    --------
    >>> float(matte_specular(1.0, 1.0, 1.0))           # source, normal and viewer aligned
    1.0
    >>> float(matte_specular(0.6, 0.9, 0.3, s=0.0))    # s = 0 is Lambert
    0.6
    """
    ci, ce, cg = _cosines((cos_i, "cos_i"), (cos_e, "cos_e"), (cos_g, "cos_g"))
    s = v.in_range(s, "s", 0, 1)
    n = v.in_range(n, "n", 1, None)
    C = np.where(ci > 0, np.maximum(2.0 * ci * ce - cg, 0.0), 0.0)
    return s * C ** n + (1.0 - s) * np.maximum(ci, 0.0)


def lommel_seeliger(cos_i, cos_e):
    """A "dusty" (lunar) surface: ``cos i / (cos i + cos e)`` (outside the book; for contrast).

    Ballard & Brown §3.5.1 (dusty surfaces such as the lunar surface).

    Notes
    -----
    The book describes a dusty surface only in words ("reflects in all directions equally").
    The Lommel-Seeliger law is the standard model of that behaviour: its brightness depends on
    the angle of incidence much less than Lambert's near the limb, which is why the full moon
    looks like a flat disc. Returned 0 where either cosine is <= 0.

    Examples
    --------
    >>> float(lommel_seeliger(1.0, 1.0))
    0.5
    """
    ci, ce = _cosines((cos_i, "cos_i"), (cos_e, "cos_e"))
    lit = (ci > 0) & (ce > 0)
    return np.where(lit, ci / np.where(lit, ci + ce, 1.0), 0.0)


def angles(normal, source, viewer=VIEWER):
    """The reflectance angles (i, e, g) of Fig. 3.27 from the three directions, in radians.

    Ballard & Brown §3.5.1, Fig. 3.27 (incidence i, emittance e, phase g).

    Parameters
    ----------
    normal, source, viewer : (..., 3) array_like
        Surface normal, direction toward the source, direction toward the viewer (any length).

    Returns
    -------
    i, e, g : ndarray
        Angle between normal and source, normal and viewer, source and viewer.

    Examples
    --------
    >>> [round(float(np.degrees(a)), 6) for a in angles([0, 0, -1], [0, -1, -1])]
    [45.0, 0.0, 45.0]
    """
    vecs = []
    for a, name in ((normal, "normal"), (source, "source"), (viewer, "viewer")):
        a = v.as_float_array(a, name, ndim=None)
        if a.shape[-1:] != (3,):
            raise ValueError(f"`{name}` must have a last axis of length 3, got shape {a.shape}")
        norm = np.linalg.norm(a, axis=-1, keepdims=True)
        if np.any(norm == 0):
            raise ValueError(f"`{name}` must not be the zero vector")
        vecs.append(a / norm)
    n, s, w = vecs
    ang = lambda a, b: np.arccos(np.clip((a * b).sum(-1), -1.0, 1.0))
    return ang(n, s), ang(n, w), ang(s, w)


def angles_from_pq(p, q, ps: float = 0.0, qs: float = 0.0):
    """``(cos i, cos e, cos g)`` for a surface gradient (p, q) lit from gradient (ps, qs).

    Ballard & Brown §3.5.2 (gradient space), Eq. 3.42.

    Notes
    -----
    In the Conventions frame, ``cos i = (1 + p ps + q qs) / (sqrt(1 + p^2 + q^2)
    sqrt(1 + ps^2 + qs^2))``, ``cos e = 1 / sqrt(1 + p^2 + q^2)`` and
    ``cos g = 1 / sqrt(1 + ps^2 + qs^2)`` (the phase angle is the same everywhere for a distant
    viewer and source).

    Examples
    --------
    >>> [round(float(c), 6) for c in angles_from_pq(1.0, 0.0, 1.0, 0.0)]
    [1.0, 0.707107, 0.707107]
    """
    p = v.as_float_array(p, "p", ndim=None)
    q = v.as_float_array(q, "q", ndim=None)
    ps, qs = v.number(ps, "ps"), v.number(qs, "qs")
    p, q = np.broadcast_arrays(p, q)
    k = np.sqrt(1.0 + p * p + q * q)
    ks = np.sqrt(1.0 + ps * ps + qs * qs)
    cos_i = (1.0 + p * ps + q * qs) / (k * ks)
    return cos_i, 1.0 / k, np.full(p.shape, 1.0 / ks)


def plane_gradient(A, B, C):
    """Gradient (p, q) of the plane ``A x + B y + C z + D = 0``: ``p = A / C``, ``q = B / C``.

    Ballard & Brown §3.5.2, Eq. 3.37-3.39.

    Notes
    -----
    From Eq. 3.38, ``-z = (A/C) x + (B/C) y + D/C``. An edge-on plane (C = 0) has an infinite
    gradient (the book's "(inf, 0)"): ValueError here.

    Examples
    --------
    >>> plane_gradient(1.0, -2.0, 4.0)
    (0.25, -0.5)
    """
    A, B, C = v.number(A, "A"), v.number(B, "B"), v.number(C, "C")
    if C == 0:
        raise ValueError("`C` must be non-zero: a plane seen edge-on has an infinite gradient")
    return A / C, B / C


def normal_from_pq(p, q):
    """Unit normals ``(-p, -q, -1) / sqrt(1 + p^2 + q^2)`` toward the viewer.

    Ballard & Brown §3.5.2 (the surface normal in gradient space; sign per Conventions).

    Returns
    -------
    (..., 3) ndarray

    Examples
    --------
    >>> normal_from_pq(0.0, 0.0).tolist()
    [0.0, 0.0, -1.0]
    """
    p = v.as_float_array(p, "p", ndim=None)
    q = v.as_float_array(q, "q", ndim=None)
    p, q = np.broadcast_arrays(p, q)
    n = np.stack([-p, -q, -np.ones_like(p)], axis=-1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True) + 0.0   # + 0.0: no negative zeros


def pq_from_normal(n):
    """Gradient ``(p, q) = (n_x / n_z, n_y / n_z)`` of normals facing the viewer (n_z < 0).

    Ballard & Brown §3.5.2.

    Examples
    --------
    >>> p, q = pq_from_normal(normal_from_pq(0.3, -1.2))
    >>> round(float(p), 12), round(float(q), 12)
    (0.3, -1.2)
    """
    n = v.as_float_array(n, "n", ndim=None)
    if n.shape[-1:] != (3,):
        raise ValueError(f"`n` must have a last axis of length 3, got shape {n.shape}")
    if np.any(n[..., 2] >= 0):
        raise ValueError("`n` must face the viewer (n_z < 0); the gradient of an edge-on or "
                         "back-facing normal is not finite")
    return n[..., 0] / n[..., 2], n[..., 1] / n[..., 2]


def source_direction(ps: float, qs: float) -> np.ndarray:
    """Unit vector toward a distant source at gradient (ps, qs): ``normal_from_pq(ps, qs)``.

    Ballard & Brown §3.5.2, Eq. 3.42 (the source direction (p_s, q_s, -1)).

    Examples
    --------
    >>> source_direction(0.0, 0.0).tolist()
    [0.0, 0.0, -1.0]
    """
    return normal_from_pq(v.number(ps, "ps"), v.number(qs, "qs"))


def gradient_grid(extent: float = 3.0, n: int = 301):
    """A square grid of gradient space: ``P, Q`` over ``[-extent, extent]^2`` (q down the rows).

    Ballard & Brown §3.5.2 (gradient space, Figs. 3.28-3.30).

    Examples
    --------
    >>> P, Q = gradient_grid(1.0, 3)
    >>> P[0].tolist(), Q[:, 0].tolist()
    ([-1.0, 0.0, 1.0], [-1.0, 0.0, 1.0])
    """
    extent = v.positive(extent, "extent")
    n = v.integer(n, "n", min=2)
    axis = np.linspace(-extent, extent, n)
    P, Q = np.meshgrid(axis, axis)
    return P, Q


def reflectance_map(p, q, ps: float = 0.0, qs: float = 0.0, model: str = "lambert",
                    r0: float = 1.0, s: float = 0.5, n: float = 10):
    """The reflectance map R(p, q): scene radiance as a function of surface gradient.

    Ballard & Brown §3.5.2, Eq. 3.40-3.42, Figs. 3.28, 3.29 and 3.30.

    Parameters
    ----------
    p, q : array_like
        Surface gradients (e.g. from :func:`gradient_grid`).
    ps, qs : float
        Gradient of the source direction; (0, 0) is a source at the viewer.
    model : {"lambert", "matte_specular", "lommel_seeliger"}
        Eq. 3.42 (clipped at the terminator), Eq. 3.35, or the dusty law.
    r0 : float
        Overall reflectance factor (> 0).
    s, n : float
        Specular fraction and sharpness for ``"matte_specular"``.

    Returns
    -------
    ndarray, broadcast shape of p and q

    Notes
    -----
    Lambert: ``R = r0 (1 + p ps + q qs) / sqrt((1 + p^2 + q^2)(1 + ps^2 + qs^2))``, set to 0
    beyond the terminator line ``1 + p ps + q qs = 0`` (self-shadowed orientations). Its level
    curves are conics; for a source at the viewer they are circles ``p^2 + q^2 = const``.

    Examples
    --------
    >>> round(float(reflectance_map(0.7, 0.3, ps=0.7, qs=0.3)), 12)  # brightest facing the source
    1.0
    >>> float(reflectance_map(-1 / 0.7, 0.0, ps=0.7, qs=0.0))  # on the terminator
    0.0
    """
    model = v.choice(model, "model", ("lambert", "matte_specular", "lommel_seeliger"))
    r0 = v.positive(r0, "r0")
    ci, ce, cg = angles_from_pq(p, q, ps, qs)
    if model == "lambert":
        out = lambert(ci)
    elif model == "matte_specular":
        out = matte_specular(ci, ce, cg, s=s, n=n)
    else:
        out = lommel_seeliger(ci, ce)
    return r0 * out


def specular_peak(ps: float, qs: float):
    """Gradient of the mirror orientation: the normal halfway between source and viewer.

    Ballard & Brown §3.5.2 (the point of specularity in Fig. 3.30).

    Notes
    -----
    The half-vector ``s + v`` (source plus viewer direction) is the normal that reflects the
    source into the viewer. It lies on the segment from the origin of gradient space to
    (ps, qs), at ``(ps, qs) / (1 + sqrt(1 + ps^2 + qs^2))``.

    Examples
    --------
    >>> [round(x, 6) + 0.0 for x in specular_peak(0.0, np.sqrt(8.0))]
    [0.0, 0.707107]
    """
    half = source_direction(ps, qs) + VIEWER
    p, q = pq_from_normal(half / np.linalg.norm(half))
    return float(p), float(q)


def render(normals, source, albedo=1.0, mask=None, model: str = "lambert", **model_kwargs):
    """Render an image of known normals under a distant source (orthographic viewer).

    Ballard & Brown §3.5.1-3.5.3 (image irradiance from the reflectance model).

    Parameters
    ----------
    normals : (H, W, 3) array_like
        Unit normals in the Conventions frame (pointing toward the viewer).
    source : (3,) array_like
        Direction toward the source (normalised here).
    albedo : float or (H, W) array_like
        Reflectance factor.
    mask : (H, W) array_like of bool, optional
        Where the surface is; 0 elsewhere.
    model : {"lambert", "matte_specular"}
        Reflectance model; ``model_kwargs`` go to :func:`matte_specular`.

    Examples
    --------
    >>> round(float(render(np.array([[[0.0, 0.0, -1.0]]]), [0, -1, -1])[0, 0]), 12)
    0.707106781187
    """
    nrm = v.as_float_array(normals, "normals", ndim=3)
    if nrm.shape[-1] != 3:
        raise ValueError(f"`normals` must have shape (H, W, 3), got shape {nrm.shape}")
    src = v.as_float_array(source, "source", shape=(3,))
    if not np.linalg.norm(src) > 0:
        raise ValueError("`source` must not be the zero vector")
    src = src / np.linalg.norm(src)
    model = v.choice(model, "model", ("lambert", "matte_specular"))
    ci = np.clip(nrm @ src, -1.0, 1.0)
    if model == "lambert":
        img = lambert(ci, albedo)
    else:
        ce = np.clip(nrm @ VIEWER, -1.0, 1.0)
        img = v.as_float_array(albedo, "albedo", ndim=None) * matte_specular(
            ci, ce, np.full(ci.shape, float(src @ VIEWER)), **model_kwargs)
    if mask is not None:
        mask = v.as_array(mask, "mask", ndim=2, dtype_kind="b")
        if mask.shape != nrm.shape[:2]:
            raise ValueError(f"`mask` must have shape {nrm.shape[:2]}, got {mask.shape}")
        img = np.where(mask, img, 0.0)
    return img

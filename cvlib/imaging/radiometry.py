"""Radiometry of image formation (§2.2.3): flux, solid angle, radiance, and the cos^4 law.

Units: flux in watts, areas in m^2 (or any consistent unit), angles in radians, solid angles in
steradians. The lens model is the ideal thin lens of Fig. 2.4: a disc of diameter ``D`` at
distance ``f_p`` in front of the image plane; ``alpha`` is the off-axis angle of an image point
seen from the lens centre.

Ballard & Brown §2.2.3, Eqs. (2.10)-(2.19), Fig. 2.4.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["solid_angle", "radiant_intensity", "irradiance", "radiance", "brdf",
           "lambertian_brdf", "cosine_emitter", "hemisphere_integral", "image_irradiance", "lens_irradiance",
           "off_axis_angle", "cos4_falloff", "render_through_lens", "flatfield_correct"]


def solid_angle(area, r, tilt=0.0):
    """Solid angle of a small patch, d omega = dA cos(tilt) / r^2 (2.11; tilt 0 in the book).

    Parameters
    ----------
    area : array_like
        Patch area.
    r : array_like
        Distance of the patch from the apex.
    tilt : array_like
        Angle between the patch normal and the line of sight.

    Ballard & Brown §2.2.3, Eq. (2.11).

    Examples
    --------
    >>> float(solid_angle(2.0, 2.0))
    0.5
    """
    area = v.as_float_array(area, "area")
    r = v.as_float_array(r, "r")
    tilt = v.as_float_array(tilt, "tilt")
    if np.any(area < 0):
        raise ValueError("`area` must be >= 0")
    if np.any(r <= 0):
        raise ValueError("`r` must be > 0")
    return area * np.cos(tilt) / r ** 2


def radiant_intensity(flux, omega):
    """Radiant intensity I = d Phi / d omega in W/sr (2.10), for a small flux and solid angle.

    Ballard & Brown §2.2.3, Eq. (2.10).

    Examples
    --------
    >>> float(radiant_intensity(2.0, 0.5))
    4.0
    """
    omega = v.as_float_array(omega, "omega")
    if np.any(omega <= 0):
        raise ValueError("`omega` must be > 0")
    return v.as_float_array(flux, "flux") / omega


def irradiance(flux, area):
    """Irradiance E = d Phi / dA in W/m^2 (2.12): flux arriving per unit area.

    Ballard & Brown §2.2.3, Eq. (2.12).

    Examples
    --------
    >>> float(irradiance(3.0, 2.0))
    1.5
    """
    area = v.as_float_array(area, "area")
    if np.any(area <= 0):
        raise ValueError("`area` must be > 0")
    return v.as_float_array(flux, "flux") / area


def radiance(flux, area, theta, omega):
    """Radiance L = d^2 Phi / (dA cos(theta) d omega) in W/(m^2 sr) (2.13).

    Flux per unit *foreshortened* area per unit solid angle; theta is the angle between the
    surface normal and the direction of emission.

    Ballard & Brown §2.2.3, Eq. (2.13).

    Examples
    --------
    >>> round(float(radiance(1.0, 2.0, np.pi / 3, 0.25)), 12)
    4.0
    """
    theta = v.as_float_array(theta, "theta")
    if np.any(np.abs(theta) >= np.pi / 2):
        raise ValueError("`theta` must lie in (-pi/2, pi/2): emission into the front half-space")
    return irradiance(flux, area) / (np.cos(theta) * v.as_float_array(omega, "omega"))


def brdf(reflected_radiance, incident_irradiance):
    """Bidirectional reflectance: reflected radiance toward the viewer / irradiance (1/sr).

    Ballard & Brown §2.2.3 (the BRDF of Nicodemus et al.).

    Examples
    --------
    >>> round(float(brdf(0.5, np.pi)), 12)
    0.159154943092
    """
    e = v.as_float_array(incident_irradiance, "incident_irradiance")
    if np.any(e <= 0):
        raise ValueError("`incident_irradiance` must be > 0")
    return v.as_float_array(reflected_radiance, "reflected_radiance") / e


def lambertian_brdf(albedo):
    """The BRDF of a matte (Lambertian) surface: albedo / pi, the same in every direction.

    A surface of radiance L emits pi L per unit area into its hemisphere, so albedo/pi makes
    the reflected flux equal albedo times the incident flux (Chapter 3 uses this model).

    Ballard & Brown §2.2.3 (matte surfaces).

    Examples
    --------
    >>> round(float(lambertian_brdf(1.0)) * np.pi, 12)
    1.0
    """
    a = v.as_float_array(albedo, "albedo")
    if np.any((a < 0) | (a > 1)):
        raise ValueError("`albedo` must lie in [0, 1]")
    return a / np.pi


def cosine_emitter(radiance: float = 1.0):
    """The function (theta, phi) -> radiance * cos(theta): flux per unit area and solid angle
    leaving a surface of constant radiance toward (theta, phi), theta from the normal.

    Its :func:`hemisphere_integral` is the exitance, pi * radiance (2.13, 2.14); with
    ``radiance = lambertian_brdf(albedo)`` it is the albedo.

    Ballard & Brown §2.2.3, Eqs. (2.13), (2.14) (matte surfaces).

    Examples
    --------
    >>> f = cosine_emitter(2.0)
    >>> np.round(f(np.array([0.0, np.pi / 3]), 0.0), 12).tolist()
    [2.0, 1.0]
    """
    radiance = v.number(radiance, "radiance")

    def emitted(theta, phi):
        theta = np.asarray(theta, dtype=float)
        return radiance * np.cos(theta) * np.ones_like(np.asarray(phi, dtype=float))

    return emitted


def hemisphere_integral(fn, n_theta: int = 256, n_phi: int = 512) -> float:
    """Integral of fn(theta, phi) d omega over the hemisphere (d omega = sin theta dtheta dphi).

    Midpoint rule in (theta, phi), theta in [0, pi/2] from the normal.
    ``fn = cosine_emitter(1.0)`` gives pi: the exitance of a unit-radiance surface.

    Ballard & Brown §2.2.3, Eqs. (2.11), (2.13), (2.14).

    Examples
    --------
    >>> round(hemisphere_integral(lambda t, p: np.ones_like(t)) / np.pi, 4)
    2.0
    """
    if not callable(fn):
        raise TypeError(f"`fn` must be a function of (theta, phi), got {v.describe(fn)}")
    n_theta = v.integer(n_theta, "n_theta", min=1)
    n_phi = v.integer(n_phi, "n_phi", min=1)
    dt, dp = (np.pi / 2) / n_theta, 2 * np.pi / n_phi
    t, p = np.meshgrid((np.arange(n_theta) + 0.5) * dt, (np.arange(n_phi) + 0.5) * dp,
                       indexing="ij")
    values = np.asarray(fn(t, p), dtype=float)
    return float(np.sum(values * np.sin(t)) * dt * dp)


def image_irradiance(L, D, f_p, alpha):
    """Image irradiance of an ideal lens: E = (pi/4) (D/f_p)^2 cos^4(alpha) L (2.19).

    Parameters
    ----------
    L : array_like
        Scene radiance (W m^-2 sr^-1).
    D : float
        Lens diameter.
    f_p : float
        Distance from the lens to the image plane.
    alpha : array_like
        Off-axis angle of the image point (radians).

    Notes
    -----
    The derivation: flux from the patch dA_o into the lens (2.14), equal solid angles of the
    object and image patches at the lens centre (2.16; the text cites (2.12) but uses (2.11)),
    and the lens's solid angle (pi/4) D^2 cos^3(alpha) / (f_o/cos alpha)^2 (2.18). It assumes a
    small lens (L and theta constant over it; (2.17) says so only implicitly).
    :func:`lens_irradiance` integrates over the lens without that assumption.
    On axis, E = pi L / (4 N^2) with the f-number N = f_p / D.
    The text after (2.19) says the irradiance falls off with the "fourth power of the off-axis
    angle"; it is the fourth power of the angle's cosine, cos^4(alpha), as the formula says.

    Ballard & Brown §2.2.3, Eqs. (2.14)-(2.19), Fig. 2.4.

    Examples
    --------
    >>> round(float(image_irradiance(1.0, 1.0, 2.0, np.pi / 3) * 16 * 16 / np.pi), 12)
    1.0
    """
    L = v.as_float_array(L, "L")
    D = v.positive(D, "D")
    f_p = v.positive(f_p, "f_p")
    alpha = _alpha(alpha)
    return np.pi / 4 * (D / f_p) ** 2 * np.cos(alpha) ** 4 * L


def _alpha(alpha):
    alpha = v.as_float_array(alpha, "alpha")
    if np.any(np.abs(alpha) >= np.pi / 2):
        raise ValueError("`alpha` must lie in (-pi/2, pi/2)")
    return alpha


def lens_irradiance(L, D, f_p, alpha, n_r: int = 32, n_phi: int = 64):
    """Image irradiance by integrating the light arriving from every point of the lens disc.

    An ideal lens passes radiance unchanged, so an image point sees the lens as a disc of
    radiance L; the irradiance is the integral of L cos(a) cos(b) / R^2 dA over the disc, with
    R the distance from the image point to the lens element and a, b the angles at both ends.
    For a small lens it tends to (2.19); on axis it is exactly pi L sin^2(half-angle).

    Parameters
    ----------
    L : array_like
        Radiance, broadcast against `alpha`.
    D, f_p : float
        Lens diameter and lens-to-image distance.
    alpha : array_like
        Off-axis angles.
    n_r, n_phi : int
        Midpoint-rule points in radius and angle over the disc.

    Ballard & Brown §2.2.3, Eqs. (2.17)-(2.19), Fig. 2.4.

    Examples
    --------
    >>> e = lens_irradiance(1.0, 0.01, 1.0, 0.0)
    >>> bool(abs(e - np.pi * 0.005 ** 2 / (0.005 ** 2 + 1)) < 1e-9)
    True
    """
    L = v.as_float_array(L, "L")
    D = v.positive(D, "D")
    f_p = v.positive(f_p, "f_p")
    alpha = _alpha(alpha)
    n_r = v.integer(n_r, "n_r", min=1)
    n_phi = v.integer(n_phi, "n_phi", min=1)
    rho = (np.arange(n_r) + 0.5) * (D / 2) / n_r
    phi = (np.arange(n_phi) + 0.5) * 2 * np.pi / n_phi
    dA = (rho * (D / 2) / n_r)[:, None] * (2 * np.pi / n_phi)          # rho drho dphi
    ex, ey = rho[:, None] * np.cos(phi), rho[:, None] * np.sin(phi)    # lens elements
    xp = (f_p * np.tan(alpha))[..., None, None]                        # image points
    r2 = (ex - xp) ** 2 + ey ** 2 + f_p ** 2
    # cos at both ends is f_p / R: L f_p^2 / R^4 per unit lens area
    return L * np.sum(f_p ** 2 / r2 ** 2 * dA, axis=(-2, -1))


def off_axis_angle(shape, f_pixels: float, center=None) -> np.ndarray:
    """The angle alpha of every pixel from the optical axis, arctan(radius / f) in pixels.

    Parameters
    ----------
    shape : (int, int)
    f_pixels : float
        Lens-to-image distance in units of the pixel pitch.
    center : (float, float), optional
        Principal point (row, col); default the image centre.

    Ballard & Brown §2.2.3, Fig. 2.4.

    Examples
    --------
    >>> round(float(off_axis_angle((3, 3), 1.0)[0, 1]), 6)  # one pixel off axis at f = 1
    0.785398
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    f_pixels = v.positive(f_pixels, "f_pixels")
    cr, cc = ((rows - 1) / 2, (cols - 1) / 2) if center is None else v.pair(center, "center")
    r, c = np.mgrid[0:rows, 0:cols]
    return np.arctan(np.hypot(r - cr, c - cc) / f_pixels)


def cos4_falloff(shape, f_pixels: float, center=None) -> np.ndarray:
    """The cos^4(alpha) fall-off map of (2.19), 1 on the axis.

    Ballard & Brown §2.2.3, Eq. (2.19), Fig. 2.4.

    Examples
    --------
    >>> float(cos4_falloff((1, 3), 1.0)[0, 1])
    1.0
    """
    return np.cos(off_axis_angle(shape, f_pixels, center)) ** 4


def render_through_lens(radiance_img, D: float, f_pixels: float, n_r: int = 16,
                        n_phi: int = 32) -> np.ndarray:
    """The irradiance image an ideal lens forms of a scene of given radiance, per pixel.

    Each pixel's irradiance is integrated over the lens disc (:func:`lens_irradiance`), so the
    off-axis fall-off comes out of the geometry rather than being multiplied in.

    Parameters
    ----------
    radiance_img : (M, N) array_like
        Scene radiance seen along each pixel's line of sight.
    D : float
        Lens diameter, in pixel-pitch units.
    f_pixels : float
        Lens-to-image distance, in pixel-pitch units.

    Ballard & Brown §2.2.3, Eq. (2.19), Fig. 2.4.

    Examples
    --------
    >>> e = render_through_lens(np.ones((3, 3)), 1.0, 1000.0)
    >>> bool(np.allclose(e / e[1, 1], cos4_falloff((3, 3), 1000.0), atol=1e-9))
    True
    """
    img = v.as_image(radiance_img, "radiance_img")
    alpha = off_axis_angle(img.shape, f_pixels)
    unique, inverse = np.unique(alpha, return_inverse=True)
    chunks = [lens_irradiance(1.0, D, f_pixels, part, n_r, n_phi)
              for part in np.array_split(unique, max(1, unique.size // 2048))]
    return img * np.concatenate(chunks)[inverse].reshape(img.shape)


def flatfield_correct(img, falloff) -> np.ndarray:
    """Remove a known sensitivity fall-off: img / (falloff / max(falloff)).

    The book's "calibration": a uniformly bright scene then gives a constant image.

    Ballard & Brown §2.2.3, Eq. (2.19) (the remark after it).

    Examples
    --------
    >>> flatfield_correct([[1.0, 0.5]], [[1.0, 0.5]]).tolist()
    [[1.0, 1.0]]
    """
    img = v.as_image(img, "img", ndim=(2, 3))
    fall = v.as_image(falloff, "falloff")
    if fall.shape != img.shape[:2]:
        raise ValueError(f"`falloff` must have the image's shape {img.shape[:2]}, "
                         f"got {fall.shape}")
    if np.any(fall <= 0):
        raise ValueError("`falloff` must be > 0 everywhere")
    gain = fall / fall.max()
    return img / (gain[..., None] if img.ndim == 3 else gain)

"""Image sequences with known optical flow (Ballard & Brown §3.6, Figs. 3.33-3.34)."""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ._registry import synthetic


def _fourier_shift(img, dy, dx):
    """Periodic sub-pixel translation: ``out(x) = img(x - (dx, dy))`` exactly for band-limited img."""
    ky = np.fft.fftfreq(img.shape[0])[:, None]
    kx = np.fft.fftfreq(img.shape[1])[None, :]
    phase = np.exp(-2j * np.pi * (ky * dy + kx * dx))
    return np.real(np.fft.ifft2(np.fft.fft2(img) * phase))


@synthetic
def translating_pattern(shape=(40, 40), n_frames: int = 2, velocity=(0.3, 0.2),
                        kind: str = "sinusoid", sigma: float = 3.0, seed: int = 0) -> np.ndarray:
    """Frames of a pattern translating at constant velocity (u, v) = (col, row) px/frame.

    Stands in for the translating test patterns of Ballard & Brown §3.6 (Fig. 3.33).

    Parameters
    ----------
    shape : (int, int)
    n_frames : int
    velocity : (float, float)
        ``(u, v)``: column and row displacement per frame.
    kind : {"sinusoid", "texture"}
        ``"sinusoid"``: ``0.5 + 0.25 sin(2 pi x / 16) + 0.25 cos(2 pi y / 13)``, moving.
        ``"texture"``: Gaussian-smoothed noise (std `sigma` px), rescaled to [0, 1], moved by
        an exact periodic (Fourier) sub-pixel shift.
    sigma : float
        Smoothing of the texture.
    seed : int

    Returns
    -------
    (n_frames, H, W) ndarray
        ``frames[t](x, y) = frames[0](x - t u, y - t v)``.

    Examples
    --------
    >>> f = translating_pattern((8, 16), 3, velocity=(16 / 16, 0.0))
    >>> bool(np.allclose(f[1][:, 1:], f[0][:, :-1]))
    True
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=2))
    n_frames = v.integer(n_frames, "n_frames", min=1)
    u, vv = v.pair(velocity, "velocity")
    kind = v.choice(kind, "kind", ("sinusoid", "texture"))
    sigma = v.positive(sigma, "sigma")
    seed = v.integer(seed, "seed", min=0)
    rows, cols = np.mgrid[0:h, 0:w].astype(float)
    if kind == "sinusoid":
        return np.stack([0.5 + 0.25 * np.sin(2 * np.pi * (cols - t * u) / 16)
                         + 0.25 * np.cos(2 * np.pi * (rows - t * vv) / 13)
                         for t in range(n_frames)])
    tex = ndi.gaussian_filter(np.random.default_rng(seed).normal(size=(h, w)), sigma,
                              mode="wrap")
    tex = (tex - tex.min()) / (tex.max() - tex.min())
    return np.stack([_fourier_shift(tex, t * vv, t * u) for t in range(n_frames)])


def _sphere_flow(rows, cols, c, radius, omega):
    x, y = cols - c[1], rows - c[0]
    h = np.sqrt(np.maximum(radius ** 2 - x * x - y * y, 0.0))
    inside = x * x + y * y < radius ** 2
    return np.where(inside, omega * h, 0.0), inside


@synthetic
def rotating_sphere(shape=(128, 128), radius: float = 48, n_frames: int = 33,
                    omega_deg: float = 1.0, checks: int = 8, supersample: int = 3) -> dict:
    """A textured Lambertian sphere rotating about the vertical image axis, with its true flow.

    Stands in for the rotating checkered sphere of Ballard & Brown Fig. 3.34 (§3.6.2).

    Parameters
    ----------
    shape : (int, int)
    radius : float
        Sphere radius in pixels (orthographic view, centred).
    n_frames : int
    omega_deg : float
        Rotation per frame, degrees; positive moves the front surface to the right.
    checks : int
        The albedo is ``0.5 + 0.4 cos(checks * lon) cos(checks * lat)``: a smooth checkerboard
        (smooth, to limit aliasing) on longitude and latitude.
    supersample : int
        Each pixel is the mean of ``supersample^2`` point samples (area sampling).

    Returns
    -------
    dict
        ``frames`` (T, H, W) in [0, 1]; the true flow ``u``, ``v`` (H, W) at pixel centres and
        ``u_cube``, ``v_cube`` (H - 1, W - 1) at the centres of the 2 x 2 pixel cubes where
        Horn-Schunck's derivatives live; ``mask`` and ``mask_cube`` (inside the sphere).

    Notes
    -----
    A surface point at longitude lon, latitude lat has ``x = R cos(lat) sin(lon)``,
    ``h = R cos(lat) cos(lon)``; turning by omega per frame moves it by ``dx = omega h``, so
    the true flow is ``u = omega h(x, y)`` (omega in radians per frame) and ``v = 0``, largest
    (``omega R``) at the centre and 0 at the limb. Shading is Lambertian with the source at
    the viewer (brightness ``albedo * h / R``), so a point's brightness changes slightly as it
    moves: the images break brightness constancy a little, as a real rotating sphere does.

    Examples
    --------
    >>> s = rotating_sphere((32, 32), radius=12, n_frames=2)
    >>> s["frames"].shape, round(float(s["u"].max()), 3)
    ((2, 32, 32), 0.209)
    """
    h, w = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=3))
    radius = v.positive(radius, "radius")
    n_frames = v.integer(n_frames, "n_frames", min=1)
    omega = np.radians(v.number(omega_deg, "omega_deg"))
    checks = v.integer(checks, "checks", min=1)
    ss = v.integer(supersample, "supersample", min=1)
    c = ((h - 1) / 2.0, (w - 1) / 2.0)
    offs = (np.arange(ss) + 0.5) / ss - 0.5
    rows = np.arange(h)[:, None, None, None] + offs[None, None, :, None]
    cols = np.arange(w)[None, :, None, None] + offs[None, None, None, :]
    x, y = cols - c[1], rows - c[0]
    rho2 = x * x + y * y
    inside = rho2 < radius ** 2
    height = np.sqrt(np.where(inside, radius ** 2 - rho2, 0.0))
    lat = np.arcsin(np.clip(y / radius, -1, 1))
    lon_view = np.arctan2(x, height)
    frames = []
    for t in range(n_frames):
        lon = lon_view - omega * t
        albedo = 0.5 + 0.4 * np.cos(checks * lon) * np.cos(checks * lat)
        img = np.where(inside, albedo * height / radius, 0.0)
        frames.append(img.mean(axis=(2, 3)))
    rr, cc = np.mgrid[0:h, 0:w].astype(float)
    u, mask = _sphere_flow(rr, cc, c, radius, omega)
    u_cube, mask_cube = _sphere_flow(rr[:-1, :-1] + 0.5, cc[:-1, :-1] + 0.5, c, radius, omega)
    return {"frames": np.stack(frames), "u": u, "v": np.zeros_like(u), "u_cube": u_cube,
            "v_cube": np.zeros_like(u_cube), "mask": mask, "mask_cube": mask_cube}

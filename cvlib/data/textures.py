"""Synthetic textures for Chapter 6, standing in for the lost Brodatz photographs.

Each generator is seeded and returns float64 images in [0, 1]. They are deliberately simple and
faithful to what the figure shows: stripes with a known direction and period (S1), discs on a
known lattice (S2), ellipse fields for beans and straw (S3), smooth noise for paper and water
(S4), Lambert-shaded bumps for paper (S5) and a plain weave for canvas and raffia (S6).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import rotated_coordinates, wrap_angle
from ._registry import synthetic

__all__ = ["oriented_stripes", "lattice_blobs", "ellipse_field", "noise_texture",
           "paper_texture", "weave", "line_texels", "zigzag_relief", "lambert_shading"]


def lambert_shading(z, light=(1.0, 1.0, 1.0)):
    """Lambert shading ``max(0, n . l)`` of a height field z[row, col] (camera frame: x right,
    y up, z toward the viewer; l normalised).

    Ballard & Brown §3.5 (reflectance), used for the "paper" of Fig. 6.1b and the relief of
    Fig. 6.7.

    Examples
    --------
    >>> float(lambert_shading(np.zeros((3, 3)), light=(0, 0, 2))[1, 1])
    1.0
    """
    z = v.as_float_array(z, "z", ndim=2, min_shape=(2, 2))
    light = v.as_float_array(light, "light", shape=(3,))
    if np.linalg.norm(light) == 0:
        raise ValueError("`light` must be a non-zero direction")
    light = light / np.linalg.norm(light)
    dz_drow, dz_dcol = np.gradient(z)
    p, q = dz_dcol, -dz_drow                    # dz/dx, dz/dy with y up
    shade = (-p * light[0] - q * light[1] + light[2]) / np.sqrt(p ** 2 + q ** 2 + 1)
    return np.clip(shade, 0.0, 1.0)


def _shape(shape):
    return v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=2))


@synthetic
def oriented_stripes(shape=(128, 128), period: float = 8.0, angle: float = 0.0,
                     phase: float = 0.0):
    """S1: sinusoidal stripes whose lines run along `angle` (radians, counter-clockwise).

    ``0.5 + 0.5 cos(2 pi (x cos phi + y sin phi) / period + phase)`` with
    ``phi = angle + pi/2`` (the wave vector is perpendicular to the lines), x = col, y = -row.
    For Figs. 6.15, 6.18 and the sector features of §6.4.1.

    Examples
    --------
    >>> f = oriented_stripes((8, 8), period=4, angle=0.0)    # horizontal lines
    >>> bool(np.allclose(f[0], f[0, 0])), float(f[0, 0]), float(f[2, 0])
    (True, 1.0, 0.0)
    """
    H, W = _shape(shape)
    period = v.positive(period, "period")
    phi = v.number(angle, "angle") + np.pi / 2
    rows, cols = np.mgrid[0:H, 0:W].astype(float)
    x, y = cols, -rows
    return 0.5 + 0.5 * np.cos(2 * np.pi * (x * np.cos(phi) + y * np.sin(phi)) / period
                              + v.number(phase, "phase"))


@synthetic
def lattice_blobs(shape=(256, 256), t1=(0, 12), t2=(10, 5), radius: float = 3.0,
                  jitter: float = 0.0, fg: float = 0.2, bg: float = 0.8, noise: float = 0.0,
                  seed=0):
    """S2: discs centred on the lattice ``i t1 + j t2`` ((row, col) vectors), optional jitter.

    For Fig. 6.4 (resolution grids) and the lattice tests of §6.2; ``t1 = (0, 12)``,
    ``t2 = (10, 5)`` by default (cell area 120 px).

    Examples
    --------
    >>> f = lattice_blobs((48, 48), t1=(0, 12), t2=(12, 0), radius=2)
    >>> float(f[0, 0]), float(f[6, 6]), float(f[12, 24])
    (0.2, 0.8, 0.2)
    """
    H, W = _shape(shape)
    a = v.as_float_array(t1, "t1", shape=(2,))
    b = v.as_float_array(t2, "t2", shape=(2,))
    det = a[0] * b[1] - a[1] * b[0]
    if abs(det) < 1e-9:
        raise ValueError(f"`t1` and `t2` must be independent, got {a.tolist()} and {b.tolist()}")
    radius = v.positive(radius, "radius")
    jitter = v.positive(jitter, "jitter", strict=False)
    noise = v.positive(noise, "noise", strict=False)
    rng = np.random.default_rng(seed)
    # Lattice indices whose points can fall inside the image (solve for the corners' range).
    corners = np.array([[0, 0], [0, W], [H, 0], [H, W]], float)
    ij = np.linalg.solve(np.column_stack([a, b]), corners.T).T
    lo, hi = np.floor(ij.min(axis=0)) - 2, np.ceil(ij.max(axis=0)) + 2
    I, J = np.mgrid[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1]
    centres = I.ravel()[:, None] * a + J.ravel()[:, None] * b
    centres += rng.normal(0.0, jitter, centres.shape) if jitter > 0 else 0.0
    keep = np.all((centres > -radius - 1) & (centres < np.array([H, W]) + radius + 1), axis=1)
    inside = np.zeros((H, W), bool)
    rows, cols = np.mgrid[0:H, 0:W]
    for r, c in centres[keep]:
        r0, r1 = int(max(0, np.floor(r - radius))), int(min(H, np.ceil(r + radius) + 1))
        c0, c1 = int(max(0, np.floor(c - radius))), int(min(W, np.ceil(c + radius) + 1))
        if r0 < r1 and c0 < c1:
            inside[r0:r1, c0:c1] |= (rows[r0:r1, c0:c1] - r) ** 2 + \
                (cols[r0:r1, c0:c1] - c) ** 2 <= radius ** 2
    f = np.where(inside, float(fg), float(bg))
    if noise > 0:
        f = f + rng.normal(0.0, noise, f.shape)
    return f


@synthetic
def ellipse_field(shape=(128, 128), n: int = 40, a_range=(5.0, 8.0), b_range=(3.0, 5.0),
                  theta_range=(0.0, np.pi), fg: float = 0.85, bg: float = 0.2,
                  overlap: bool = False, crease: bool = False, noise: float = 0.0,
                  fg_jitter: float = 0.0, seed=0):
    """S3: a field of random ellipses (texels of roughly constant grey level).

    "Coffee beans": dark creased ellipses on a light background (``fg < bg``, ``crease=True``);
    "straw": bright elongated overlapping ellipses on a dark background. Ellipses are placed by
    rejection sampling (no overlap unless `overlap`; later ellipses cover earlier ones). Each
    ellipse's grey level is ``fg`` plus a uniform offset in ``[-fg_jitter, fg_jitter]``.
    For Figs. 6.1, 6.3a, 6.21-6.23.

    Returns
    -------
    image : (H, W) ndarray
    ellipses : (k, 5) ndarray
        ``(row, col, a, b, theta)`` of each ellipse placed: centre in pixels, semi-axes, and
        major-axis angle counter-clockwise from +x (y up).

    Examples
    --------
    >>> img, ell = ellipse_field((64, 64), n=5, seed=1)
    >>> img.shape, ell.shape
    ((64, 64), (5, 5))
    """
    H, W = _shape(shape)
    n = v.integer(n, "n", min=1)
    a_lo, a_hi = v.pair(a_range, "a_range")
    b_lo, b_hi = v.pair(b_range, "b_range")
    t_lo, t_hi = v.pair(theta_range, "theta_range")
    if not 0 < b_lo <= b_hi and 0 < a_lo <= a_hi:
        raise ValueError(f"`a_range` and `b_range` must be positive and increasing, "
                         f"got {a_range} and {b_range}")
    rng = np.random.default_rng(seed)
    f = np.full((H, W), float(bg))
    taken = np.zeros((H, W), bool)
    placed = []
    for _ in range(200 * n):
        if len(placed) == n:
            break
        a, b = rng.uniform(a_lo, a_hi), rng.uniform(b_lo, b_hi)
        a, b = max(a, b), min(a, b)
        theta = rng.uniform(t_lo, t_hi)
        r, c = rng.uniform(a, H - 1 - a), rng.uniform(a, W - 1 - a)
        # work in the ellipse's bounding box (plus a 2-pixel margin for the spacing test)
        r0, r1 = max(0, int(r - a) - 3), min(H, int(r + a) + 5)
        c0, c1 = max(0, int(c - a) - 3), min(W, int(c + a) + 5)
        rows, cols = np.mgrid[r0:r1, c0:c1]
        # theta is counter-clockwise from +x (y up): the image angle -theta
        u, w = rotated_coordinates(rows, cols, (r, c), -theta)
        inside = (u / a) ** 2 + (w / b) ** 2 <= 1.0
        if not overlap and np.any(inside & taken[r0:r1, c0:c1]):
            continue
        # taken = placed ellipses grown by 2 pixels, so neighbours keep a gap
        taken[r0:r1, c0:c1] |= ndi.binary_dilation(inside, iterations=2)
        grey = fg + (rng.uniform(-fg_jitter, fg_jitter) if fg_jitter else 0.0)
        f[r0:r1, c0:c1][inside] = grey
        if crease:
            f[r0:r1, c0:c1][inside & (np.abs(w) < max(0.6, 0.12 * b)) & (np.abs(u) < 0.8 * a)] = \
                grey + 0.6 * (bg - grey)
        placed.append((r, c, a, b, float(wrap_angle(theta, np.pi))))
    if noise:
        f = f + rng.normal(0.0, v.positive(noise, "noise"), f.shape)
    return f, np.array(placed)


@synthetic
def noise_texture(shape=(128, 128), sigma: float = 2.0, seed=0):
    """S4: Gaussian-smoothed white noise rescaled to [0, 1] ("paper", "water"; Fig. 6.15).

    Larger `sigma` means larger blobs, which put their power at smaller frequency radii.

    Examples
    --------
    >>> f = noise_texture((32, 32), sigma=2.0, seed=0)
    >>> float(f.min()), float(f.max())
    (0.0, 1.0)
    """
    H, W = _shape(shape)
    sigma = v.positive(sigma, "sigma")
    g = ndi.gaussian_filter(np.random.default_rng(seed).normal(size=(H, W)), sigma,
                            mode="wrap")
    return (g - g.min()) / (g.max() - g.min())


@synthetic
def paper_texture(shape=(128, 128), sigma: float = 1.5, relief: float = 6.0,
                  light=(1.0, 1.0, 1.0), seed=0):
    """S5: "paper" - a Lambert-shaded random height field of pits and bumps (Fig. 6.1b).

    The height is `relief` times :func:`noise_texture`; the shading is ``max(0, n . l)`` with
    n the surface normal (camera frame: x right, y up, z toward the viewer) and l the unit
    light direction. The bumps are about `sigma` pixels across, near the resolving limit, as the
    book says of Brodatz's paper (§3.5 shading, §6.1).

    Examples
    --------
    >>> f = paper_texture((32, 32))
    >>> bool(0.0 <= f.min() and f.max() <= 1.0)
    True
    """
    z = v.positive(relief, "relief") * noise_texture(shape, sigma, seed)
    return lambert_shading(z, light)


@synthetic
def weave(shape=(128, 128), period: int = 8, jitter: float = 0.0, seed=0):
    """S6: a plain weave ("French canvas"; "raffia" with a larger period and jitter).

    Cell (i, j) of size ``period x period`` shows a horizontal thread on top when i + j is even
    and a vertical one otherwise; a thread's brightness across it is a cos^2 profile, and the
    thread underneath shows, darker, between threads. `jitter` varies each row's and column's
    thread width by that relative amount. For Figs. 6.1f and 6.4; the weave repeats on the
    lattice ``(period, period), (period, -period)``.

    Examples
    --------
    >>> f = weave((32, 32), period=8)
    >>> bool(np.allclose(f[:16, :16], f[8:24, 8:24]))
    True
    """
    H, W = _shape(shape)
    p = v.integer(period, "period", min=2)
    jitter = v.in_range(jitter, "jitter", 0, 0.9)
    rng = np.random.default_rng(seed)
    rows, cols = np.mgrid[0:H, 0:W].astype(float)
    i, j = (rows // p).astype(int), (cols // p).astype(int)
    wr = 1 + jitter * rng.uniform(-1, 1, i.max() + 1)
    wc = 1 + jitter * rng.uniform(-1, 1, j.max() + 1)
    across_h = (rows % p + 0.5 - p / 2) / (p / 2)        # -1 .. 1 across a horizontal thread
    across_v = (cols % p + 0.5 - p / 2) / (p / 2)
    prof = lambda t, w: np.cos(np.clip(t / w, -1, 1) * np.pi / 2) ** 2  # noqa: E731
    horizontal, vertical = prof(across_h, wr[i]), prof(across_v, wc[j])
    top_h = (i + j) % 2 == 0
    top, under = np.where(top_h, horizontal, vertical), np.where(top_h, vertical, horizontal)
    return 0.1 + 0.8 * np.maximum(top, 0.45 * under)


@synthetic
def line_texels(shape=(128, 128), n: int = 60, lengths=(6, 12), angles=(0.5, 2.1),
                spread: float = 0.1, seed=0):
    """Short bright line segments with two dominant orientations: the texels of Fig. 6.3b.

    Returns
    -------
    image : (H, W) ndarray
    segments : (n, 5) ndarray
        ``(row, col, length, angle, family)``, angle counter-clockwise from +x (y up).

    Examples
    --------
    >>> img, seg = line_texels((64, 64), n=10)
    >>> img.shape, seg.shape
    ((64, 64), (10, 5))
    """
    from skimage.draw import line as draw_line
    H, W = _shape(shape)
    n = v.integer(n, "n", min=1)
    lo, hi = v.pair(lengths, "lengths", kind=v.positive)
    rng = np.random.default_rng(seed)
    f = np.zeros((H, W))
    out = []
    for k in range(n):
        fam = k % len(angles)
        ang = angles[fam] + rng.normal(0, spread)
        L = rng.uniform(lo, hi)
        r, c = rng.uniform(hi, H - hi), rng.uniform(hi, W - hi)
        d = L / 2 * np.array([-np.sin(ang), np.cos(ang)])    # (row, col) half-vector
        rr, cc = draw_line(int(round(r - d[0])), int(round(c - d[1])), int(round(r + d[0])),
                           int(round(c + d[1])))
        f[rr, cc] = 1.0
        out.append((r, c, L, ang, fam))
    return f, np.array(out)


@synthetic
def zigzag_relief(shape=(96, 128), period: int = 16, amplitude: int = 6, height: float = 4.0,
                  light=(1.0, 1.0, 1.5)):
    """Shaded zigzag (herringbone) ridges: the ambiguous texture of Fig. 6.7.

    The height is a raised cosine across rows, its phase shifted by a zigzag along the columns
    (period `period`, amplitude `amplitude` rows): chevron-shaped ridges. The image is its
    Lambert shading. It repeats
    exactly every `period` columns and `period` rows.

    Returns
    -------
    image : (H, W) ndarray
    height : (H, W) ndarray

    Examples
    --------
    >>> img, z = zigzag_relief((32, 32), period=8, amplitude=4)
    >>> bool(np.allclose(img[4:12, 8:16], img[12:20, 16:24]))   # away from the border
    True
    """
    H, W = _shape(shape)
    p = v.integer(period, "period", min=2)
    amp = v.integer(amplitude, "amplitude", min=0)
    rows, cols = np.mgrid[0:H, 0:W].astype(float)
    zig = amp * (1 - np.abs((cols % p) / (p / 2) - 1))         # 0 .. amp .. 0 over a period
    phase = ((rows + zig) % p) / p
    z = v.positive(height, "height") * 0.5 * (1 - np.cos(2 * np.pi * phase))
    return lambert_shading(z, light), z

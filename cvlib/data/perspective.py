"""Textured planes in perspective, with exact ground truth (§6.5, Figs. 6.2, 6.24-6.28).

The camera frame is that of :func:`cvlib.geometry.rc_to_xy` (x right, y up, origin at the image
centre); a point X = (X, Y, Z) images at ``f (X/Z, Y/Z)``. Planes are ``n . X = d`` (n_z > 0);
see :mod:`cvlib.texture.plane` for slant and tilt.
"""
from __future__ import annotations

import numpy as np
from skimage.draw import polygon as fill_polygon

from .. import _validate as v
from ..geometry import image_center, xy_to_rc
from ..texture.plane import normal_from_slant_tilt, plane_basis, warp_to_plane
from ._registry import synthetic

__all__ = ["perspective_texels", "facade", "ground_plane_texture"]


def _project(X, focal):
    return focal * X[..., :2] / X[..., 2:3]


def _paint(img, xy, value):
    rc = xy_to_rc(xy, shape=img.shape)
    rr, cc = fill_polygon(rc[:, 0], rc[:, 1], img.shape)
    img[rr, cc] = value


def _shoelace(p):
    return 0.5 * abs(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1)))


@synthetic
def perspective_texels(shape=(256, 256), focal: float = 500.0, slant: float = np.radians(55),
                       tilt: float = np.radians(20), depth: float = 25.0, grid=(9, 9),
                       spacing: float = 1.3, radius: float = 0.45, kind: str = "circle",
                       fg: float = 0.9, bg: float = 0.15, noise: float = 0.0, seed=0):
    """S10: a grid of equal circles (or squares) on a slanted plane, in perspective.

    For Figs. 6.2 and 6.24 (texel size, texel shape and vanishing points).

    Parameters
    ----------
    shape : (H, W)
    focal : float
        Focal length in pixels.
    slant, tilt : float
        Plane orientation (radians).
    depth : float
        Depth Z0 of the plane point on the optical axis; the grid is then slid along the plane
        until its image is centred. Texels not wholly inside the image are not drawn.
    grid : (rows, cols)
        Texels along the plane's e2 and e1 axes.
    spacing, radius : float
        Grid spacing and texel radius (half side, for squares) on the plane.
    kind : {'circle', 'square'}

    Returns
    -------
    image : (H, W) ndarray
    truth : dict
        ``normal``, ``slant``, ``tilt``, ``focal``, ``centres`` (N, 2) (projected texel centres,
        camera frame), ``areas`` (N,) (exact areas of the projected outlines), ``outlines``
        (list of (64, 2) projected polygons), ``horizon`` (n_x, n_y, f n_z), ``vp_rows`` and
        ``vp_cols`` (vanishing points of the grid lines along e1 and e2, or None at infinity),
        ``e1``, ``e2``, ``depth``.

    Examples
    --------
    >>> img, truth = perspective_texels(grid=(5, 5))
    >>> img.shape, truth["centres"].shape
    ((256, 256), (25, 2))
    """
    H, W = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=8))
    focal = v.positive(focal, "focal")
    n = normal_from_slant_tilt(slant, tilt)
    depth = v.positive(depth, "depth")
    gr, gc = v.pair(grid, "grid", kind=lambda x, k: v.integer(x, k, min=1))
    spacing, radius = v.positive(spacing, "spacing"), v.positive(radius, "radius")
    if radius >= spacing / 2:
        raise ValueError(f"`radius` must be below half the `spacing` ({spacing / 2:g}), "
                         f"got {radius:g}")
    v.choice(kind, "kind", ("circle", "square"))
    e1, e2 = plane_basis(n)
    X0 = np.array([0.0, 0.0, depth])
    offsets = np.array([[(j - (gc - 1) / 2), (i - (gr - 1) / 2)] for i in (0, gr - 1)
                        for j in (0, gc - 1)]) * spacing
    for _ in range(5):      # centre the grid's image: move X0 along the plane
        corner_xy = _project(X0 + offsets[:, :1] * e1 + offsets[:, 1:] * e2, focal)
        shift = (corner_xy.min(axis=0) + corner_xy.max(axis=0)) / 2
        ray = np.append(_project(X0, focal) - shift, focal)
        X0 = ray * (depth * n[2]) / (ray @ n)      # the plane n . X = depth n_z along the ray
    t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    if kind == "circle":
        local = np.column_stack([np.cos(t), np.sin(t)]) * radius
    else:
        local = radius * np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]], float)
        local = np.concatenate([np.linspace(local[k], local[(k + 1) % 4], 16, endpoint=False)
                                for k in range(4)])
    img = np.full((H, W), float(bg))
    centres, areas, outlines = [], [], []
    for i in range(gr):
        for j in range(gc):
            C = X0 + spacing * ((j - (gc - 1) / 2) * e1 + (i - (gr - 1) / 2) * e2)
            X = C + local[:, :1] * e1 + local[:, 1:] * e2
            if np.any(X[:, 2] <= 1e-6):
                continue
            xy = _project(X, focal)
            if np.any(np.abs(xy) > np.array([W - 3, H - 3]) / 2):
                continue
            _paint(img, xy, fg)
            centres.append(_project(C, focal))
            areas.append(_shoelace(xy))
            outlines.append(xy)
    if noise:
        img = img + np.random.default_rng(seed).normal(0, v.positive(noise, "noise"), img.shape)
    vp = lambda e: None if abs(e[2]) < 1e-12 else focal * e[:2] / e[2]  # noqa: E731
    truth = {"normal": n, "slant": float(slant), "tilt": float(tilt), "focal": focal,
             "centres": np.array(centres), "areas": np.array(areas), "outlines": outlines,
             "horizon": (float(n[0]), float(n[1]), float(focal * n[2])),
             "vp_rows": vp(e1), "vp_cols": vp(e2), "e1": e1, "e2": e2, "depth": depth}
    return img, truth


def _rotation(yaw, pitch):
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = np.array([[1, 0, 0], [0, cp, -sp], [0, sp, cp]])
    return Rx @ Ry


@synthetic
def facade(shape=(512, 512), focal: float = 500.0, yaw: float = np.radians(35),
           pitch: float = 0.0, depth: float = 45.0, n_rows: int = 6, n_cols: int = 8,
           win=(2.0, 2.6), gap=(1.6, 1.4), wall: float = 0.75, glass: float = 0.2):
    """S11: a building façade with a grid of windows, in perspective (Figs. 6.25-6.28).

    The façade plane is turned by `yaw` about the vertical axis and `pitch` about the
    horizontal one. Window edges give two families of lines - horizontal and vertical on the
    building - whose vanishing points fix the plane.

    Returns
    -------
    dict
        ``image`` (H, W); ``segments`` (N, 4) exact window-edge segments ``(x, y, dx, dy)`` in
        the camera frame, gradient pointing from the glass to the wall and scaled to the
        segment's length; ``family`` (N,) 0 for horizontal and 1 for vertical edges;
        ``vanishing_points`` (2, 2) (a unit direction where at infinity);
        ``at_infinity`` (2,) bool; ``normal``; ``focal``.

    Examples
    --------
    >>> out = facade((256, 256), n_rows=2, n_cols=3)
    >>> out["segments"].shape, out["at_infinity"].tolist()
    ((24, 4), [False, True])
    """
    H, W = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=8))
    focal, depth = v.positive(focal, "focal"), v.positive(depth, "depth")
    n_rows = v.integer(n_rows, "n_rows", min=1)
    n_cols = v.integer(n_cols, "n_cols", min=1)
    ww, wh = v.pair(win, "win", kind=v.positive)
    gw, gh = v.pair(gap, "gap", kind=v.positive)
    R = _rotation(v.number(yaw, "yaw"), v.number(pitch, "pitch"))
    h_axis, u_axis, n = R[:, 0], R[:, 1], R[:, 2]
    X0 = np.array([0.0, 0.0, depth])
    width, height = n_cols * (ww + gw) + gw, n_rows * (wh + gh) + gh
    on_plane = lambda a, b: X0 + a * h_axis + b * u_axis  # noqa: E731
    img = np.full((H, W), 0.5 * wall)
    corners = np.array([on_plane(a, b) for a, b in [(-width / 2, -height / 2),
                        (width / 2, -height / 2), (width / 2, height / 2),
                        (-width / 2, height / 2)]])
    _paint(img, _project(corners, focal), wall)
    segments, family = [], []
    for i in range(n_rows):
        for j in range(n_cols):
            a0 = -width / 2 + gw + j * (ww + gw)
            b0 = -height / 2 + gh + i * (wh + gh)
            quad = np.array([on_plane(a0, b0), on_plane(a0 + ww, b0), on_plane(a0 + ww, b0 + wh),
                             on_plane(a0, b0 + wh)])
            xy = _project(quad, focal)
            _paint(img, xy, glass)
            centre = xy.mean(axis=0)
            for k in range(4):
                p, q = xy[k], xy[(k + 1) % 4]
                t = q - p
                g = np.array([-t[1], t[0]])
                if g @ ((p + q) / 2 - centre) < 0:       # point from glass (inside) to wall
                    g = -g
                segments.append([*((p + q) / 2), *g])
                family.append(k % 2)                  # edges 0, 2 horizontal; 1, 3 vertical
    vps, inf = [], []
    for e in (h_axis, u_axis):
        if abs(e[2]) < 1e-12:
            d = e[:2] / np.linalg.norm(e[:2])
            vps.append(d if d[0] > 0 or (d[0] == 0 and d[1] > 0) else -d)
            inf.append(True)
        else:
            vps.append(focal * e[:2] / e[2])
            inf.append(False)
    return {"image": img, "segments": np.array(segments), "family": np.array(family),
            "vanishing_points": np.array(vps), "at_infinity": np.array(inf),
            "normal": n if n[2] >= 0 else -n, "focal": focal}


@synthetic
def ground_plane_texture(texture: str = "gravel", shape=(256, 256), focal: float = 300.0,
                         slant: float = np.radians(60), tilt: float = -np.pi / 2,
                         crop: int = 512, scale=None):
    """S12: a bundled texture laid on a receding ground plane (Fig. 6.2).

    With the default tilt of -90 degrees the plane comes nearer towards the bottom of the image,
    like the ground ahead of a standing viewer; the horizon is above the image centre.

    Returns
    -------
    image : (H, W) ndarray
        Grey levels in [0, 1]; 0 where the ray misses the texture.
    truth : dict
        ``normal``, ``slant``, ``tilt``, ``focal``, ``horizon`` (n_x, n_y, f n_z).

    Examples
    --------
    >>> img, truth = ground_plane_texture(shape=(64, 64), crop=128)
    >>> img.shape, round(float(np.degrees(truth["slant"])))
    ((64, 64), 60)
    """
    from . import load
    tex = np.asarray(load(texture), dtype=float)
    if tex.ndim == 3:
        tex = tex[..., :3].mean(axis=2)
    crop = v.integer(crop, "crop", min=8)
    tex = tex[:crop, :crop] / max(tex.max(), 1e-12)
    n = normal_from_slant_tilt(slant, tilt)
    H, W = v.pair(shape, "shape", kind=lambda x, k: v.integer(x, k, min=8))
    if scale is None:
        scale = 1.0 / (n[2] * focal) * (crop / max(H, W)) * 0.5
    img = warp_to_plane(tex, n, focal, (H, W), scale=scale)
    return img, {"normal": n, "slant": float(slant), "tilt": float(tilt), "focal": focal,
                 "horizon": (float(n[0]), float(n[1]), float(focal * n[2]))}

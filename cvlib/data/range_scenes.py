"""Polygon scenes for the range sensors of §2.3.2: a wedge under light stripes, and a street.

Both are built from planar convex polygons in the book's camera frame (viewpoint (0, 0, f),
scene at negative z, y up) and rendered by :mod:`cvlib.ranging.raycast`.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..ranging.raycast import box, camera_rays, cast, polygon_planes, quad
from ._registry import synthetic


@synthetic
def stripe_scene(shape=(160, 160), n_stripes: int = 16) -> dict:
    """A wedge (two planes meeting in a vertical ridge) under parallel light planes.

    Stands in for the lost photographs of Fig. 2.25 (Ballard & Brown §2.3.2): the stripes bend
    at the ridge, so segmenting them into straight pieces and grouping the pieces by plane
    recovers the two surfaces.

    Returns
    -------
    dict
        ``polygons``, camera ``f`` and ``pixel_size``, ``shape``, the light planes
        (``plane_n``, ``offsets``, ``light_dir``, ``width``) and the true surface planes
        (``surface_n``, ``surface_c``).

    Examples
    --------
    >>> s = stripe_scene()
    >>> len(s["polygons"]), s["offsets"].shape
    (2, (16,))
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=16))
    n_stripes = v.integer(n_stripes, "n_stripes", min=1)
    left = np.array([[0, -4, -4], [0, 4, -4], [-6, 4, -10], [-6, -4, -10]], float)
    right = np.array([[0, -4, -4], [6, -4, -10], [6, 4, -10], [0, 4, -4]], float)
    phi = np.deg2rad(30)   # planes through lines parallel to x, tilted: light from above
    plane_n = np.array([0.0, np.cos(phi), np.sin(phi)])
    normals, offsets = polygon_planes([left, right])
    return {"polygons": [left, right], "f": 1.0, "pixel_size": 1.0 / max(rows, cols),
            "shape": (rows, cols), "plane_n": plane_n,
            "offsets": np.linspace(-7.5, -0.8, n_stripes),
            "light_dir": np.array([0.0, np.sin(phi), -np.cos(phi)]), "width": 0.1,
            "surface_n": normals, "surface_c": offsets}


def _to_camera(points, height, pitch_deg, f):
    """World (X east, Y up, Z toward the viewer) -> the book's camera frame."""
    a = np.deg2rad(pitch_deg)
    R = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    return (np.asarray(points, float) - [0.0, height, 0.0]) @ R.T + [0.0, 0.0, f]


def _house(x0, x1, z0, z1, wall, ridge):
    """A box with a gable roof whose ridge runs along z."""
    walls = [p for k, p in enumerate(box([x0, 0, z0], [x1, wall, z1])) if k != 3]  # no top
    xm = (x0 + x1) / 2
    roof = [np.array([[x0, wall, z1], [x0, wall, z0], [xm, ridge, z0], [xm, ridge, z1]]),
            np.array([[xm, ridge, z1], [xm, ridge, z0], [x1, wall, z0], [x1, wall, z1]]),
            np.array([[x0, wall, z1], [xm, ridge, z1], [x1, wall, z1]]),
            np.array([[x1, wall, z0], [xm, ridge, z0], [x0, wall, z0]])]
    return walls + roof


@synthetic
def street_scene(shape=(192, 288), seed: int = 0) -> dict:
    """Houses with gable roofs along a street with potholes, seen and ranged from one point.

    Stands in for the synthesized street of Fig. 2.26 (Ballard & Brown §2.3.2). Intensity is
    Lambertian shading under a distant sun (no cast shadows), so surfaces of equal orientation
    and albedo, such as the roofs, have equal intensity; range is the distance from the
    viewpoint, so the walls and roof of one house have similar ranges that differ from house
    to house. Potholes are shallow pits that show in the range image more than in intensity.

    Returns
    -------
    dict
        ``intensity`` (M, N), ``range`` (M, N) in metres (inf for sky), ``face`` (M, N) polygon
        index (-1 sky), ``house`` (M, N) house number (-1 elsewhere), ``polygons``, ``origin``,
        ``directions``.

    Examples
    --------
    >>> s = street_scene(shape=(48, 72))
    >>> s["intensity"].shape, bool(np.isinf(s["range"]).any())
    ((48, 72), True)
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=16))
    rng = np.random.default_rng(seed)
    world, owner, albedo = [], [], []

    def add(polys, house, a):
        world.extend(polys)
        owner.extend([house] * len(polys))
        albedo.extend([a] * len(polys))
    for k, z in enumerate(np.arange(-12.0, -75.0, -12.0)):
        for side in (-1, 1):
            x0, x1 = (6.0, 14.0) if side > 0 else (-14.0, -6.0)
            add(_house(x0, x1, z - 8.0, z, 4.0 + rng.uniform(0, 1.5), 7.0 + rng.uniform(0, 1)),
                2 * k + (side > 0), 0.7)
    holes = sorted({(int(i), int(j)) for i, j in zip(rng.integers(0, 4, 5),
                                                      rng.integers(2, 20, 5))})
    for i in range(4):                                  # four lanes of 2 m, in 3 m tiles
        xa, start = -4.0 + 2 * i, 0
        pits = [j for lane, j in holes if lane == i] + [27]
        for j in pits:
            if j > start:                               # road surface up to the pothole
                add([quad([xa, 0, -3.0 * start], [0, 0, -3.0 * (j - start)], [2, 0, 0])],
                    -1, 0.35)
            if j < 27:
                za = -3.0 * j
                c = [[xa, 0, za], [xa + 2, 0, za], [xa + 2, 0, za - 3], [xa, 0, za - 3]]
                m = [xa + 1, -0.3, za - 1.5]
                add([np.array([c[a], c[(a + 1) % 4], m]) for a in range(4)], -1, 0.35)
            start = j + 1
    add([quad([4, 0, 0], [0, 0, -80], [2, 0, 0]), quad([-6, 0, 0], [0, 0, -80], [2, 0, 0])],
        -1, 0.55)                                         # kerbs / pavements
    add([quad([6, -0.01, 0], [0, 0, -80], [30, 0, 0]), quad([-36, -0.01, 0], [0, 0, -80],
                                                            [30, 0, 0])], -1, 0.45)  # lawns
    f = 1.0
    polys = [_to_camera(p, 6.0, 18.0, f) for p in world]
    pitch = 2 * np.tan(np.deg2rad(32)) / cols
    origin, dirs = camera_rays((rows, cols), f, pitch)
    t, face = cast(origin, dirs, polys)
    normals, _ = polygon_planes(polys)
    sun = _to_camera([[0.0, 0.0, 0.0], [-0.5, 1.0, 0.6]], 0.0, 18.0, 0.0)
    sun = (sun[1] - sun[0]) / np.linalg.norm(sun[1] - sun[0])
    n = normals[np.clip(face, 0, None)]
    facing = np.einsum("ij,ij->i", n, dirs) > 0          # see the back of a polygon: flip
    n[facing] *= -1
    shade = np.clip(n @ sun, 0, None) * np.array(albedo)[np.clip(face, 0, None)] + 0.05
    intensity = np.where(face >= 0, shade, 0.9)           # bright sky
    rng_m = np.where(face >= 0, t * np.linalg.norm(dirs, axis=1), np.inf)
    house = np.where(face >= 0, np.array(owner)[np.clip(face, 0, None)], -1)
    return {"intensity": intensity.reshape(rows, cols), "range": rng_m.reshape(rows, cols),
            "face": face.reshape(rows, cols), "house": house.reshape(rows, cols),
            "polygons": polys, "origin": origin, "directions": dirs}

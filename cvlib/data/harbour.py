"""A synthetic harbour seen from the air, with its map: the stand-in for Fig. 1.1.

The book's aerial photograph is lost. This scene has the ingredients §1.1 reasons about: land
(textured, from scikit-image's ``grass`` image), a dark, smooth sea with a patch of sun glare, piers,
ships in open water trailing V-shaped wakes, and ships moored along the piers. The map is a label
raster in its own frame; the photograph is the map seen through a known similarity transform (a
small rotation and shift), so registering the map is a real step with a known answer.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from ..geometry import rotated_coordinates, similarity_matrix, warp_nearest
from ._registry import synthetic

WATER, LAND, DOCK = 0, 1, 2
LABEL_NAMES = {WATER: "water", LAND: "land", DOCK: "dock"}


def _map_labels(shape, rng):
    """Coast on the left, three piers reaching into the sea (map frame)."""
    rows, cols = shape
    r = np.arange(rows)[:, None]
    c = np.arange(cols)[None, :]
    phase = rng.uniform(0, 2 * np.pi)
    coast = 0.36 * cols + 22 * np.sin(2 * np.pi * 1.2 * r / rows + phase) \
        + 8 * np.sin(2 * np.pi * 3.1 * r / rows + 2 * phase)
    labels = np.where(c < coast, LAND, WATER).astype(np.uint8)
    piers = []
    for frac in (0.27, 0.52, 0.77):
        r0 = int(frac * rows)
        start = int(coast[r0, 0]) - 6
        length = int(rng.integers(70, 100))
        piers.append((r0 - 4, start, r0 + 4, start + length))  # (r0, c0, r1, c1), inclusive
        labels[r0 - 4:r0 + 5, start:start + length + 1] = DOCK
        labels[r0 - 10:r0 + 11, max(start - 14, 0):start + 4] = DOCK  # the quay at its root
    return labels, piers


def _window(shape, centre, radius):
    """Slices of a square window around `centre` and its (row, col) offsets from the centre."""
    r0, c0 = int(max(centre[0] - radius, 0)), int(max(centre[1] - radius, 0))
    r1, c1 = int(min(centre[0] + radius + 1, shape[0])), int(min(centre[1] + radius + 1, shape[1]))
    rr, cc = np.mgrid[r0:r1, c0:c1]
    return (slice(r0, r1), slice(c0, c1)), rr - centre[0], cc - centre[1]


def _wake(dr, dc, length, angle, reach=45):
    """A V of two faint lines trailing behind a moving ship (angle = heading)."""
    behind = -(dc * np.cos(angle) + dr * np.sin(angle)) - length / 2
    across = np.abs(-dc * np.sin(angle) + dr * np.cos(angle))
    arm = np.abs(across - 0.35 * behind)
    return np.where((behind > 0) & (behind < reach), np.exp(-arm ** 2 / 1.5)
                    * (1 - behind / reach), 0.0)


@synthetic
def harbour_scene(shape=(384, 512), seed: int = 0, angle: float = 3.0, shift=(6.0, -9.0)):
    """An aerial harbour photograph and its map (stand-in for Fig. 1.1 of Ballard & Brown §1.1).

    Parameters
    ----------
    shape : (int, int)
        Image shape (rows, cols); at least (192, 256).
    seed : int
        Seed of the random texture, noise and ship layout.
    angle, shift
        The true map-to-image similarity: rotation in degrees (counter-clockwise in (col, row)
        coordinates, i.e. clockwise on screen) about the image centre, then a (row, col) shift.

    Returns
    -------
    dict
        ``image`` (M, N) uint8 photograph; ``map_labels`` (M, N) uint8 map in its own frame
        (0 water, 1 land, 2 dock); ``labels`` the same classes in the image frame (ground truth);
        ``map_transform`` the 3 x 3 (col, row) matrix taking map to image; ``ships`` a list of
        dicts (``centre`` (row, col), ``length``, ``width``, ``angle`` image angle of the bow,
        ``moored``); ``glare`` (row, col, sigma) of the sun glint; ``roofs`` the (row, col)
        centres of the buildings on land (bright and elongated, like hulls).
    """
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    if rows < 192 or cols < 256:
        raise ValueError(f"`shape` must be at least (192, 256), got {(rows, cols)}")
    seed = v.integer(seed, "seed", min=0)
    angle = v.in_range(angle, "angle", -15, 15)
    shift = v.pair(shift, "shift")
    rng = np.random.default_rng(seed)
    map_labels, piers = _map_labels((rows, cols), rng)
    matrix = similarity_matrix(angle, shift, (rows, cols))
    labels = warp_nearest(map_labels, matrix)

    # The sea: dark, smooth, brighter toward the open water, with a sun glint.
    rr, cc = np.mgrid[0:rows, 0:cols].astype(float)
    sea = 38 + 18 * cc / cols + 4 * ndi.gaussian_filter(rng.normal(size=(rows, cols)), 12) * 12
    glare = (0.32 * rows, 0.8 * cols, 0.07 * cols)
    g = np.exp(-((rr - glare[0]) ** 2 + (cc - glare[1]) ** 2) / (2 * glare[2] ** 2))
    sparkle = (rng.random((rows, cols)) < 0.06 * g) * rng.uniform(60, 140, (rows, cols))
    sea = sea + 85 * g + sparkle

    # Land: grass texture; docks: concrete.
    import skimage.data
    grass = skimage.data.grass().astype(float)
    tile = np.tile(grass, (rows // grass.shape[0] + 1, cols // grass.shape[1] + 1))[:rows, :cols]
    land = 95 + 0.45 * (tile - tile.mean())
    dock = 165 + rng.normal(0, 3, (rows, cols))
    image = np.select([labels == LAND, labels == DOCK], [land, dock], sea)
    # Buildings: bright, elongated roofs on land, as ship-like as a blob detector could wish.
    roofs = []
    for _attempt in range(400):
        if len(roofs) == 8:
            break
        centre = (rng.uniform(0.06, 0.94) * rows, rng.uniform(0.03, 0.3) * cols)
        win, dr, dc = _window((rows, cols), centre, 20)
        roof = (np.abs(dr * np.cos(0.3) - dc * np.sin(0.3)) <= 3.5) & \
            (np.abs(dr * np.sin(0.3) + dc * np.cos(0.3)) <= 10)
        if np.all(labels[win][roof] == LAND) and all(
                np.hypot(centre[0] - q[0], centre[1] - q[1]) > 40 for q in roofs):
            image[win][roof] = 205
            roofs.append(centre)

    # Ships: some moored along the piers (parallel, just off them), some under way with wakes.
    ships = []
    for (r0, c0, r1, c1), side in zip(piers, (-1, 1, -1)):
        for along in rng.choice([0.25, 0.55, 0.85], size=2, replace=False):
            mc, mr = c0 + along * (c1 - c0), (r1 + 9 if side > 0 else r0 - 9)
            ic, ir, _ = matrix @ np.array([mc, mr, 1.0])
            ships.append(dict(centre=(ir, ic), length=18.0, width=6.0,
                              angle=float(np.deg2rad(angle)), moored=True))
    for _ in range(4):
        for _attempt in range(200):
            centre = (rng.uniform(0.08, 0.92) * rows, rng.uniform(0.62, 0.95) * cols)
            heading = rng.uniform(-np.pi, np.pi)
            far = all(np.hypot(centre[0] - s["centre"][0], centre[1] - s["centre"][1]) > 60
                      for s in ships)
            clear = np.hypot(centre[0] - glare[0], centre[1] - glare[1]) > 2.2 * glare[2]
            if far and clear:
                break
        ships.append(dict(centre=centre, length=float(rng.uniform(18, 24)),
                          width=float(rng.uniform(5.5, 7)), angle=float(heading), moored=False))
    for s in ships:
        win, dr, dc = _window((rows, cols), s["centre"], 60)
        if not s["moored"]:
            image[win] += 40 * _wake(dr, dc, s["length"], s["angle"]) * (labels[win] == WATER)
        along, across = rotated_coordinates(dr, dc, (0.0, 0.0), s["angle"])
        hull = (along / (s["length"] / 2)) ** 2 + (across / (s["width"] / 2)) ** 2 <= 1.0
        image[win] = np.where(hull, 215 + rng.normal(0, 4, hull.shape), image[win])
    image = image + rng.normal(0, 3.0, (rows, cols))
    return dict(image=np.clip(image, 0, 255).astype(np.uint8), map_labels=map_labels,
                labels=labels, map_transform=matrix, ships=ships, glare=glare, roofs=roofs,
                angle=angle, shift=shift)

"""Range from two views (§3.4): triangulation, area-correlation stereo, cooperative stereo.

Frames and units
----------------
Camera frame as in the rest of Chapter 3: x right, y down, z into the scene (the optical axis),
in the same units as the baseline; image coordinates ``(x, y)`` are in pixels relative to the
principal point (``x = col - c0``, ``y = row - r0``) and the focal length is in pixels. Disparity
is ``d = x_left - x_right`` (a left pixel ``(y, x)`` matches right pixel ``(y, x - d)``); nearer
points have larger disparity, ``Z = f B / d``.

The topic is split in three modules, all re-exported here: :mod:`cvlib.stereo.triangulation`
(lines of sight and their intersection), :mod:`cvlib.stereo.matching` (area correlation) and
:mod:`cvlib.stereo.cooperative` (the Marr-Poggio network).
"""
from .cooperative import (candidate_matches, cooperative_sets, marr_poggio, read_disparity,
                          unique_correct_fraction)
from .matching import block_match
from .triangulation import line_of_sight, ray_plane, triangulate_parallel, triangulate_rays

__all__ = ["triangulate_parallel", "line_of_sight", "ray_plane", "triangulate_rays",
           "block_match", "candidate_matches", "cooperative_sets", "marr_poggio",
           "read_disparity", "unique_correct_fraction"]

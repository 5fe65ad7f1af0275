"""Crack edges: Ballard & Brown §3.3.1, Fig. 3.12.

A crack edge lies *between* two pixels rather than on one: ``Hc[r, c]`` is the horizontal crack
between ``f[r, c]`` and ``f[r + 1, c]`` (shape (H-1, W)), ``Vc[r, c]`` the vertical crack between
``f[r, c]`` and ``f[r, c + 1]`` (shape (H, W-1)). This one layout is shared by
:func:`crack_edges`, edge relaxation (:mod:`cvlib.edges.relaxation`), plotting and scoring.
Split out of :mod:`cvlib.edges`, which re-exports these names.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["crack_edges", "render_cracks"]


def crack_edges(f, signed: bool = False):
    """Crack edges: differences between 4-adjacent pixels, on the cracks between them.

    Ballard & Brown §3.3.1, Fig. 3.12 (the edges used by Algorithm 3.1).

    Parameters
    ----------
    f : (H, W) array_like
    signed : bool
        Keep the sign (second pixel minus first) instead of the magnitude.

    Returns
    -------
    Hc : (H-1, W) ndarray
        ``|f[r+1, c] - f[r, c]|``: the horizontal crack under pixel (r, c), from lattice vertex
        (r+1, c) to (r+1, c+1).
    Vc : (H, W-1) ndarray
        ``|f[r, c+1] - f[r, c]|``: the vertical crack right of pixel (r, c), from vertex
        (r, c+1) to (r+1, c+1).

    Notes
    -----
    Lattice vertex (i, j), 0 <= i <= H, 0 <= j <= W, is the pixel corner at the top-left of
    pixel (i, j); the cracks meeting there are Hc[i-1, j-1] (left), Hc[i-1, j] (right),
    Vc[i-1, j-1] (up) and Vc[i, j-1] (down), where those exist. Orientations are multiples of
    pi/2: crude, but the cracks separate regions exactly. Computed in float (a uint8 difference
    would wrap around).

    Examples
    --------
    >>> Hc, Vc = crack_edges([[0, 0, 5], [0, 0, 5]])
    >>> Hc.tolist(), Vc.tolist()
    ([[0.0, 0.0, 0.0]], [[0.0, 5.0], [0.0, 5.0]])
    """
    f = v.as_image(f, "f", min_shape=(2, 2))
    v.boolean(signed, "signed")
    hc, vc = np.diff(f, axis=0), np.diff(f, axis=1)
    return (hc, vc) if signed else (np.abs(hc), np.abs(vc))


def _check_cracks(Hc, Vc):
    """Crack strengths (Hc between rows, Vc between columns) of one image, as float arrays."""
    Hc = v.as_float_array(Hc, "Hc", ndim=2)
    Vc = v.as_float_array(Vc, "Vc", ndim=2)
    if (Hc.shape[0] + 1, Hc.shape[1] - 1) != Vc.shape:
        raise ValueError(f"`Hc` (H-1, W) and `Vc` (H, W-1) must come from one image, got shapes "
                         f"{Hc.shape} and {Vc.shape}")
    return Hc, Vc


def render_cracks(Hc, Vc, scale: int = 4):
    """Draw crack values on an upsampled pixel lattice, for display (Fig. 3.12).

    Ballard & Brown §3.3.1, Fig. 3.12.

    Parameters
    ----------
    Hc : (H-1, W) array_like
    Vc : (H, W-1) array_like
        As returned by :func:`crack_edges` (or confidences from edge relaxation).
    scale : int
        Lattice spacing in output pixels (>= 2).

    Returns
    -------
    (H*scale + 1, W*scale + 1) ndarray
        Zero except on the cracks, which carry their value (the larger one where two meet at
        a vertex). Lattice vertex (i, j) is output pixel (i*scale, j*scale), so pixel (r, c) of
        the image covers output rows r*scale..(r+1)*scale.

    Examples
    --------
    >>> render_cracks(np.zeros((1, 2)), np.array([[3.0], [0.0]]), scale=2)[:, 2].tolist()
    [3.0, 3.0, 3.0, 0.0, 0.0]
    """
    Hc, Vc = _check_cracks(Hc, Vc)
    s = v.integer(scale, "scale", min=2)
    H, W = Vc.shape[0], Hc.shape[1]
    out = np.zeros((H * s + 1, W * s + 1))
    for r, c in np.argwhere(Hc != 0):
        seg = out[(r + 1) * s, c * s:(c + 1) * s + 1]
        np.maximum(seg, Hc[r, c], out=seg)
    for r, c in np.argwhere(Vc != 0):
        seg = out[r * s:(r + 1) * s + 1, (c + 1) * s]
        np.maximum(seg, Vc[r, c], out=seg)
    return out

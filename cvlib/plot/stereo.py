"""Figures for stereo (§3.4): the matching problem, the cooperative network, its iterations."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import stereo
from . import _target, image, subplots


def matching_problem(xl, xr, f: float = 4.0, baseline: float = 4.0, axes=None):
    """Fig. 3.24: four points seen by two eyes; all 16 candidate matches and the true plane.

    Left panel: the two cameras (pinholes at x = 0 and x = baseline, image lines at distance
    f), the lines of sight through each image point, and the depth of each candidate match
    (triangulated with :func:`cvlib.stereo.triangulate_parallel`). Right panel: the same
    candidates as a grid in (x_left, x_right); constant disparity is a diagonal.
    """
    pairs, d, counts = stereo.candidate_matches(xl, xr)
    best = max(counts, key=counts.get)
    if axes is None:
        fig, axes = subplots(1, 2, size=(9.5, 4.2))
    fig = axes[0].figure
    ax = axes[0]
    ok = d > 0
    X, _, Z = stereo.triangulate_parallel(pairs[ok, 0], pairs[ok, 1], 0.0, f, baseline)
    zmax = float(Z.max()) * 1.1
    for x in np.unique(pairs[:, 0]):
        ax.plot([0, x * zmax / f], [0, zmax], color="tab:blue", lw=0.6, alpha=0.6)
    for x in np.unique(pairs[:, 1]):
        ax.plot([baseline, baseline + x * zmax / f], [0, zmax], color="tab:orange", lw=0.6,
                alpha=0.6)
    true = d[ok] == best
    ax.scatter(X[~true], Z[~true], s=25, facecolors="none", edgecolors="0.4",
               label="candidate match")
    ax.scatter(X[true], Z[true], s=45, color="tab:red", label=f"d = {best:g}: all four match")
    ax.plot([0, baseline], [0, 0], "k^", ms=9)
    ax.set_xlabel("X (scene)")
    ax.set_ylabel("Z (depth)")
    ax.set_title("lines of sight from the two eyes")
    ax.legend(loc="upper left", fontsize=8)
    ax = axes[1]
    sc = ax.scatter(pairs[:, 0], pairs[:, 1], c=d, cmap="viridis", s=60)
    sel = d == best
    ax.scatter(pairs[sel, 0], pairs[sel, 1], s=160, facecolors="none", edgecolors="tab:red",
               lw=2)
    fig.colorbar(sc, ax=ax, label="disparity x_L - x_R", shrink=0.85)
    ax.set_xlabel("x in the left image")
    ax.set_ylabel("x in the right image")
    ax.set_title("candidates: 16 pairings")
    ax.grid(alpha=0.3)
    return fig


def cooperative_network(variant: str = "corrected", size: int = 9, axes=None):
    """Fig. 3.25: the network in the (x_left, x_right) plane of one row, for one node.

    Nodes are candidate matches; constant disparity runs along diagonals, lines of sight along
    rows and columns. The central node's excitatory set S (green) and inhibitory set Theta
    (red) are drawn from :func:`cvlib.stereo.cooperative_sets`; neighbours in the rows above
    and below (dy != 0) are counted in the caption, not drawn.
    """
    S, theta = stereo.cooperative_sets(variant, size // 2 + 1)   # offsets up to size // 2: the drawn ones
    fig, ax = _target(axes, size=(4.6, 4.4))
    xs = np.arange(size)
    gl, gr = np.meshgrid(xs, xs, indexing="ij")
    ax.scatter(gl, gr, s=14, color="0.75")
    x0, d0 = size // 2, 0
    centre = (x0, x0 - d0)
    for offs, colour, label in ((S, "tab:green", "excite (S)"), (theta, "tab:red",
                                                                  "inhibit (Theta)")):
        same_row = offs[offs[:, 1] == 0]
        pts = [(x0 + dx, x0 + dx - (d0 + dd)) for dd, _, dx in same_row
               if 0 <= x0 + dx < size and 0 <= x0 + dx - (d0 + dd) < size and (dd, dx) != (0, 0)]
        for p in pts:
            ax.plot([centre[0], p[0]], [centre[1], p[1]], color=colour, lw=1.2, alpha=0.8)
        if pts:
            ax.scatter(*zip(*pts), s=40, color=colour, label=label, zorder=3)
    ax.scatter(*centre, s=90, color="k", zorder=4, label="node (x, d)")
    ax.set_xlabel("x in the left image")
    ax.set_ylabel("x in the right image")
    ax.set_aspect("equal")
    off_row = int(np.sum(S[:, 1] != 0))
    ax.set_title(f"{variant}: |S| = {len(S)} ({off_row} in other rows), |Theta| = {len(theta)}",
                 fontsize=9)
    ax.legend(loc="upper left", fontsize=7)
    return fig


def _state_image(C, d0, d1):
    C = np.asarray(C, bool)
    count = C.sum(axis=0)
    disp = d0 + np.argmax(C, axis=0)
    return np.where(count == 0, d0 - 1, np.where(count > 1, d1 + 1, disp))


def network_state(C, d_range, ax=None, title=None):
    """One state of the cooperative network as a disparity image (see Fig. 3.26).

    A pixel shows its disparity only where exactly one of its nodes is on; black where none is,
    white where several are (still ambiguous).
    """
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    return image(_state_image(C, d0, d1), ax, title=title, vmin=d0 - 1, vmax=d1 + 1)


def cooperative_iterations(history, d_range, steps=(0, 1, 2, 4, 8), truth=None):
    """Fig. 3.26: the network's disparity at several iterations (grey level = disparity).

    Drawn with :func:`network_state`: at n = 0 almost every pixel is ambiguous (white),
    because C0 lights every disparity whose dots happen to agree.
    """
    steps = [v.integer(s, "steps") for s in steps]
    if max(steps) >= len(history):
        raise ValueError(f"`steps` must be < {len(history)} (the length of `history`)")
    d0, d1 = v.pair(d_range, "d_range", kind=v.integer)
    n = len(steps) + (truth is not None)
    fig, axes = subplots(1, n, size=(2.4 * n, 2.7))
    axes = np.ravel(axes)
    for ax, s in zip(axes, steps):
        network_state(history[s], (d0, d1), ax, title=f"n = {s}")
    if truth is not None:
        image(np.asarray(truth, float), axes[-1], title="true disparity", vmin=d0 - 1,
              vmax=d1 + 1)
    return fig

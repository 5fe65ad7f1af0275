"""Explorer for §5.4: the homogeneity tolerance and the starting level of split and merge."""
from __future__ import annotations

import numpy as np


def _std_summarised(T):
    """H_std(T / 4) whose union test reads the two regions' (count, sum, sum of squares) in
    O(1) instead of visiting their pixels (as H_range's min and max do): the same answers up
    to round-off in the variance, and the merge step tens of times faster at 128²."""
    from cvlib import regions

    limit = T / 4
    pred = regions.H_std(limit)
    pred.summary = _moments
    pred.combine = _add
    pred.holds = lambda s: s[2] / s[0] - (s[1] / s[0]) ** 2 <= limit * limit
    return pred


def _moments(x):
    return (x.size, float(x.sum()), float(np.square(x).sum()))


def _add(s, t):
    return tuple(a + b for a, b in zip(s, t))


def _outline(leaves, shape):
    """One compound path of the outlines of quadtree leaves ``(row, col, size)`` clipped to
    `shape` (what ``cvlib.plot.split_merge.quadtree`` draws as one polygon per leaf)."""
    from matplotlib.path import Path
    r, c, s = np.array(leaves, float).reshape(-1, 3).T
    x0, y0 = c - 0.5, r - 0.5
    x1, y1 = np.minimum(c + s, shape[1]) - 0.5, np.minimum(r + s, shape[0]) - 0.5
    verts = np.stack([np.c_[x0, y0], np.c_[x1, y0], np.c_[x1, y1], np.c_[x0, y1],
                      np.c_[x0, y0]], axis=1).reshape(-1, 2)
    codes = np.tile([Path.MOVETO, Path.LINETO, Path.LINETO, Path.LINETO, Path.CLOSEPOLY],
                    len(r))
    return Path(verts, codes)


def _cracks(labels):
    """One compound path of the cracks between differently labelled pixels (what
    ``cvlib.plot.regions.crack_lines`` draws as one segment per crack)."""
    from matplotlib.path import Path
    r, c = np.nonzero(labels[:, :-1] != labels[:, 1:])
    vertical = np.stack([np.c_[c + 0.5, r - 0.5], np.c_[c + 0.5, r + 0.5]], axis=1)
    r, c = np.nonzero(labels[:-1] != labels[1:])
    horizontal = np.stack([np.c_[c - 0.5, r + 0.5], np.c_[c + 0.5, r + 0.5]], axis=1)
    segs = np.concatenate([vertical, horizontal]).reshape(-1, 2)
    return Path(segs, np.tile([Path.MOVETO, Path.LINETO], len(segs) // 2))


def _redraw(ax, img, paths, title):
    """Put `img` and outline `paths` ((path, colour, width) triples) into a stage's axes."""
    from matplotlib.collections import PathCollection
    shown = ax.images[0]
    if img.shape != shown.get_array().shape:
        shown.set_extent((-0.5, img.shape[1] - 0.5, img.shape[0] - 0.5, -0.5))
    shown.set_data(img)
    shown.autoscale()
    for artist in list(ax.collections):
        artist.remove()
    for path, colour, width in paths:      # no data limits to update: the image fixes them
        ax.add_collection(PathCollection([path], facecolors="none", edgecolors=colour,
                                         linewidths=width), autolim=False)
    ax.set_title(title)


def homogeneity(f):
    """Sliders for T and the starting block size of Algorithm 5.3, and a choice of predicate.

    Small T: many small regions (every edge pixel its own); large T: regions leak across
    weak edges. The start level changes the quadtree, and so the final merges. The std
    predicate tests unions from the regions' moments (fast); the pairs predicate (Eq. 5.7)
    must visit the union's pixels, so a step with it takes seconds (T updates on release).
    For speed, once a control moves, the figure is recomputed on `f` averaged over 2 x 2
    pixels (block sizes halved) when `f` is larger than 64 x 64; the first figure (the one
    stored with the notebook) is at full size.
    Ballard & Brown §5.4, Algorithm 5.3.
    """
    import ipywidgets as w

    from cvlib import regions
    from cvlib.regions import split_merge
    from cvlib.explore import interact
    from cvlib.plot.split_merge import stages

    from cvlib import _validate as v
    f = v.as_image(f, "f")
    side = 1 << int(np.ceil(np.log2(max(f.shape))))
    spread = float(np.ptp(f)) or 1.0
    predicates = {"range (max - min <= T)": regions.H_range, "std <= T / 4": _std_summarised,
                  "pairs (Eq. 5.7)": regions.H_pairs}
    halve = f.size > 64 * 64
    if halve:                              # 2 x 2 means (an odd last row or column dropped)
        m, n = f.shape[0] // 2 * 2, f.shape[1] // 2 * 2
        live = f[:m, :n].reshape(m // 2, 2, n // 2, 2).mean(axis=(1, 3))
    else:
        live = f

    def plot(T, start, predicate, fig=None):
        H = predicates[predicate](T)
        g, level = (f, start) if fig is None or not halve else (live, max(1, start // 2))
        leaves, split = split_merge.quadtree(g, H=H, start_level=level, return_split=True)
        labels = split_merge.split_and_merge(g, H=H, start_level=level, leaves=leaves)
        suptitle = f"{predicate}, T = {T:.3g}"
        if fig is None:
            return stages(f, split, leaves, labels, suptitle=suptitle)
        made = set(leaves) - set(split)
        width = float(np.clip(200 / max(g.shape), 0.4, 1.5))
        a, b, c = fig.axes[:3]
        _redraw(a, g, [(_outline(split, g.shape), "yellow", 0.6)],
                f"1. splits: {len(split)} blocks")
        _redraw(b, g, [(_outline(sorted(set(leaves) - made), g.shape), "yellow", 0.6),
                       (_outline(sorted(made), g.shape), "red", 1.2)],
                f"1. sibling merges: {len(leaves)} blocks")
        _redraw(c, g, [(_cracks(labels), "yellow", width)],
                f"2. merged neighbours: {int(labels.max())} regions")
        fig.suptitle(suptitle + (f" ({g.shape[0]} x {g.shape[1]}: 2 x 2 means)"
                                 if g is not f else ""))
        return fig

    return interact(plot,
                    T=w.FloatSlider(value=round(0.15 * spread, 3), min=0.01 * spread,
                                    max=0.6 * spread, step=0.01 * spread, description="T",
                                    continuous_update=False),
                    start=w.Dropdown(options=[2 ** k for k in range(1, int(np.log2(side)) + 1)],
                                     value=min(16, side), description="start"),
                    predicate=w.Dropdown(options=list(predicates), description="H"))

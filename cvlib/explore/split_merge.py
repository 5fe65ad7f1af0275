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


def homogeneity(f):
    """Sliders for T and the starting block size of Algorithm 5.3, and a choice of predicate.

    Small T: many small regions (every edge pixel its own); large T: regions leak across
    weak edges. The start level changes the quadtree, and so the final merges. The std
    predicate tests unions from the regions' moments (fast); the pairs predicate (Eq. 5.7)
    must visit the union's pixels, so a step with it takes seconds (T updates on release).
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

    def plot(T, start, predicate):
        H = predicates[predicate](T)
        leaves, split = split_merge.quadtree(f, H=H, start_level=start, return_split=True)
        labels = split_merge.split_and_merge(f, H=H, start_level=start)
        return stages(f, split, leaves, labels, suptitle=f"{predicate}, T = {T:.3g}")

    return interact(plot,
                    T=w.FloatSlider(value=round(0.15 * spread, 3), min=0.01 * spread,
                                    max=0.6 * spread, step=0.01 * spread, description="T",
                                    continuous_update=False),
                    start=w.Dropdown(options=[2 ** k for k in range(1, int(np.log2(side)) + 1)],
                                     value=min(16, side), description="start"),
                    predicate=w.Dropdown(options=list(predicates), description="H"))

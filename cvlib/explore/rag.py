"""Explorer for §5.4.3: merge decisions on the region adjacency graph and its dual."""
from __future__ import annotations

import numpy as np


def merge_decisions(labels, f=None):
    """Merge regions one at a time and watch both graphs change (Algorithm 5.5).

    The slider sets how many merges to make; each merge takes the adjacent pair chosen by
    the rule: the longest common boundary, or (with an image f) the closest mean grey levels.
    Ballard & Brown §5.4.3, Algorithm 5.5, Fig. 5.9.
    """
    import ipywidgets as w

    from cvlib.explore import interact
    from cvlib.plot import subplots
    from cvlib.plot.rag import dual, rag
    from cvlib.regions.rag import OUT, RegionGraphs

    from cvlib import _validate as v
    labels = v.as_array(labels, "labels", ndim=2, dtype_kind="iu")
    if f is not None:
        f = v.as_image(f, "f")
        v.same_shape(("labels", labels), ("f", f))
    rules = ["longest boundary"] + ([] if f is None else ["closest means"])

    def choose(g, rule):
        pairs = [(a, b) for a, b in g.rag.edges if OUT not in (a, b)]
        if rule == "longest boundary":
            return max(pairs, key=lambda p: (g.rag.edges[p]["length"], -min(p)))
        lab = g.labels()
        mean = {k: f[lab == k].mean() for k in g.rag if k != OUT}
        return min(pairs, key=lambda p: (abs(mean[p[0]] - mean[p[1]]), min(p)))

    def plot(merges, rule):
        g = RegionGraphs(labels)
        for _ in range(merges):
            if g.rag.number_of_nodes() <= 2:
                break
            a, b = sorted(choose(g, rule))
            g.merge(a, b)
        fig, axes = subplots(1, 2, size=(9, 4.4))
        rag(g.labels(), g.rag, axes[0], title=f"RAG after {merges} merges")
        last = g.log[-1] if g.log else {}
        dual(g.labels(), g.dual, axes[1], title=f"dual: {g.dual.number_of_nodes()} junctions, "
             f"{g.dual.number_of_edges()} segments", removed=last.get("removed"),
             joined=last.get("joined"))
        return fig

    n = len(np.unique(labels)) - 1
    return interact(plot, merges=w.IntSlider(value=0, min=0, max=n, description="merges"),
                    rule=w.Dropdown(options=rules, description="rule"))

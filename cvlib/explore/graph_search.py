"""Explorer for §4.4: the A algorithm's evaluation function (edge strength, curvature, h)."""
from __future__ import annotations

import numpy as np


def evaluation_weights(img, start, goal):
    """Sliders for the cost weights of §4.4.1 and the weight of the distance heuristic.

    The figure shows the path found and the nodes the A algorithm expanded; the title gives
    the path cost and the number of expansions. Raising the heuristic's weight above the
    per-step cost makes it inadmissible: fewer expansions, possibly a worse path.
    Ballard & Brown §4.4, Algorithm 4.4, §4.4.1.
    """
    import ipywidgets as w

    from cvlib.edges import operators as edges
    from cvlib import graph_search as gs
    from cvlib.explore import interact
    from cvlib.plot import graph_search as gplot

    from cvlib import _validate as v
    img = v.as_image(img, "img")
    s, phi = edges.gradient(img)

    def plot(c_k, h_weight, threshold):
        cost = gs.make_cost(s, phi, c_k=c_k)
        succ = gs.pixel_successors(s, phi, threshold * s.max(), cost=cost)
        h = gs.make_heuristic(goal, "euclid", scale=h_weight) if h_weight > 0 else None
        path, c, stats = gs.astar(succ, tuple(start), tuple(goal), h, record=True)
        title = "no path" if path is None else f"cost {c:.2f}"
        return gplot.expansions(img, [(title, None if path is None else np.array(path), stats)],
                                start=start, goal=goal)

    return interact(
        plot,
        c_k=w.FloatSlider(value=0.0, min=0.0, max=2.0, step=0.1, description="curvature c_k"),
        h_weight=w.FloatLogSlider(value=1e-3, base=10, min=-3, max=1, description="h weight"),
        threshold=w.FloatSlider(value=0.3, min=0.0, max=0.8, step=0.05, description="T / max s"))

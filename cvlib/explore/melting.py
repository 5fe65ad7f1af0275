"""Explorer for §5.4.2: the three thresholds of boundary melting."""
from __future__ import annotations

import numpy as np


def melting(f):
    """Sliders for T1 (weak crack), T2 (phagocyte) and T3 (weakness) of Algorithm 5.4.

    Raising T1 makes more cracks weak, so steps 2 and 3 melt more; lowering T2 lets the
    phagocyte rule swallow regions whose weak boundary is a smaller part of their perimeter;
    lowering T3 lets boundaries that are only partly weak melt. Ballard & Brown §5.4.2,
    Algorithm 5.4.
    """
    import ipywidgets as w

    from cvlib.explore import interact
    from cvlib.regions.melting import boundary_melting
    from cvlib.plot.regions import crack_lines, partition
    from cvlib.regions import grey_blob_colouring

    from cvlib import _validate as v
    f = v.as_image(f, "f")
    atoms = int(grey_blob_colouring(f, 0).max())
    spread = float(np.ptp(f)) or 1.0

    width = float(np.clip(200 / max(f.shape), 0.4, 1.5))   # crack lines, as partition's

    def plot(T1, T2, T3, fig=None):
        labels, history = boundary_melting(f, T1, T2, T3, return_history=True)
        n2 = sum(h["step"] == 2 for h in history)
        title = (f"{atoms} atomic regions; step 2 merged {n2}, step 3 "
                 f"{len(history) - n2}: {labels.max()} regions")
        if fig is None:
            fig = partition(labels, f, title=title, linewidth=width)
            fig.set_size_inches(6, 6)
            return fig
        ax = fig.axes[0]                     # the image stays: only the cracks change
        for artist in list(ax.collections):
            artist.remove()
        crack_lines(ax, labels, linewidth=width)
        ax.set_title(title)
        return fig

    return interact(plot,
                    T1=w.FloatSlider(value=round(0.1 * spread, 2), min=0.01 * spread,
                                     max=0.5 * spread, step=0.01 * spread, description="T1"),
                    T2=w.FloatSlider(value=0.5, min=0.05, max=1.0, step=0.05, description="T2"),
                    T3=w.FloatSlider(value=0.75, min=0.05, max=1.0, step=0.05,
                                     description="T3"))

"""Explorer for §3.4.2: a random-dot stereogram and the cooperative network's iterations."""
from __future__ import annotations

from .. import stereo
from ..data.random_dots import random_dot_stereogram
from ..plot import image, subplots
from ..plot.stereo import network_state
from . import interact


def cooperative(size: int = 96):
    """Sliders: the square's disparity, dot density, T, eps, the variant and the iteration n.

    Shows the left and right images and the network's disparity after n iterations (black: no
    node on, white: ambiguous), with the fraction of pixels that have a unique correct
    disparity.
    """
    import ipywidgets as w

    def plot(disparity, density, T, eps, variant, n):
        q = size // 4
        s = random_dot_stereogram((size, size), [((q, 3 * q, q, 3 * q), disparity)],
                                  density=density)
        d_range = (-2, max(disparity, 0) + 2)
        _, C, hist = stereo.marr_poggio(s.left, s.right, d_range, variant=variant, eps=eps,
                                        T=T, n_iter=n, return_history=True)
        score = stereo.unique_correct_fraction(C, s.disparity, d_range)
        fig, axes = subplots(1, 3, size=(9.6, 3.4))
        image(s.left, axes[0], title="left")
        image(s.right, axes[1], title="right (fuse with the left)")
        network_state(C, d_range, axes[2], title=f"n = {n}: unique & correct {score:.2f}")
        return fig

    return interact(
        plot,
        disparity=w.IntSlider(value=3, min=1, max=6, description="disparity"),
        density=w.FloatSlider(value=0.5, min=0.1, max=0.9, step=0.05, description="density"),
        T=w.FloatSlider(value=4.0, min=1.0, max=7.0, step=0.5, description="T"),
        eps=w.FloatSlider(value=1.0, min=0.0, max=3.0, step=0.25, description="eps"),
        variant=w.Dropdown(options=["corrected", "printed", "lines_of_sight"],
                           value="corrected", description="variant"),
        n=w.IntSlider(value=8, min=0, max=20, description="iteration n"),
    )

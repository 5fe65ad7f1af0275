"""Explorers for the Hough transforms of §4.3: accumulator resolution, thresholds, radii."""
from __future__ import annotations

import functools

import numpy as np


def line_accumulator(edges):
    """Sliders for the theta resolution, the rho bin width and the peak threshold of line Hough.

    Left: the (rho, theta) accumulator with its peaks; right: the lines found over the edges.
    Ballard & Brown §4.3, Algorithm 4.1 (quantising the parameter space), Fig. 4.5.
    """
    import ipywidgets as w

    from cvlib import hough
    from cvlib.explore import interact
    from matplotlib.collections import LineCollection

    from cvlib.plot import hough as hplot, subplots

    from cvlib import _validate as v
    edges = v.as_array(edges, "edges", ndim=2) != 0
    points, _ = hough.edge_points(edges)          # once: no control moves them

    def plot(n_theta, rho_step, threshold, fig=None):
        theta = np.linspace(-np.pi / 2, np.pi / 2, n_theta, endpoint=False)
        H, th, rho = hough.hough_lines(points=points, shape=edges.shape, theta=theta,
                                       rho_step=rho_step)
        votes, ts, rs = hough.line_peaks(H, th, rho, threshold=threshold * H.max(),
                                         min_angle=max(1, n_theta // 18),
                                         min_distance=max(1, int(9 / rho_step)))
        segs = [hough.clip_line(float(t), float(r), edges.shape) for t, r in zip(ts, rs)]
        segs = [s[:, ::-1] for s in segs if s is not None]          # (x, y) = (col, row)
        if fig is None:                  # built once; later steps update its artists
            fig, axes = subplots(1, 2, size=(11, 4.2))
            hplot.accumulator(H, x=np.degrees(th), y=rho, ax=axes[0], xlabel="theta (deg)",
                              ylabel="rho (px)")
            axes[0].plot([], [], "o", markerfacecolor="none", color="cyan", markersize=9)
            hplot.lines_overlay(edges, [], [], ax=axes[1])
            axes[1].add_collection(LineCollection([], colors="tab:red", linewidths=1,
                                                  alpha=0.8))
        acc, over = fig.axes[0], fig.axes[1]
        extent = hplot.cell_extent(np.degrees(th), rho)
        acc.images[0].set_data(np.sqrt(H))
        acc.images[0].set_extent(extent)
        acc.images[0].autoscale()
        acc.set_xlim(extent[:2])
        acc.set_ylim(extent[2:])
        acc.lines[0].set_data(np.degrees(ts), rs)
        acc.set_title(f"{n_theta} x {len(rho)} cells")
        over.collections[0].set_segments(segs)
        over.set_title(f"{len(segs)} lines")
        return fig

    return interact(
        plot,
        n_theta=w.IntSlider(value=180, min=18, max=720, step=18, description="theta bins",
                             continuous_update=False),
        rho_step=w.FloatSlider(value=1.0, min=0.5, max=8.0, step=0.5, description="rho bin (px)",
                               continuous_update=False),
        threshold=w.FloatSlider(value=0.5, min=0.1, max=0.95, step=0.05, description="threshold"))


def circle_radii(img):
    """Sliders for the radius range, the gradient window and the threshold of circle detection.

    Ballard & Brown §4.3.1-§4.3.2 (gradient-directed votes, radius-dependent threshold), Fig. 4.7.
    """
    import ipywidgets as w

    from cvlib.edges import operators as ed
    from cvlib import hough
    from cvlib.explore import interact
    from cvlib.plot import hough as hplot

    from cvlib import _validate as v
    img = v.as_image(img, "img")
    s, phi = ed.gradient(img)                     # once, with the vote threshold
    mag_thresh = np.percentile(s, 90)

    @functools.lru_cache(maxsize=8)          # the fraction moves, the accumulator stays
    def votes(r0, r1, dphi_deg):
        return hough.hough_circle_gradient(s, phi, np.arange(r0, r1 + 1), mag_thresh=mag_thresh,
                                           dphi=np.deg2rad(dphi_deg))

    def plot(radii, dphi_deg, frac, fig=None):
        A = votes(radii[0], radii[1], dphi_deg)
        radii = np.arange(radii[0], radii[1] + 1)
        found = hough.detect_circles(A, radii, frac=frac)
        title = f"{len(found)} circles, radii {radii[0]}-{radii[-1]}"
        if fig is None:
            return hplot.circles_overlay(img, found, title=title)
        from matplotlib.patches import Circle
        ax = fig.axes[0]                  # the image stays; the circles are drawn anew
        for patch in list(ax.patches):
            patch.remove()
        for c in np.asarray(found, float).reshape(-1, np.shape(found)[-1] if len(found) else 3):
            ax.add_artist(Circle((c[1], c[0]), c[2], fill=False, color="tab:orange",
                                 linewidth=1.5))
        ax.set_title(title)
        return fig

    return interact(
        plot,
        radii=w.IntRangeSlider(value=(18, 34), min=5, max=45, description="radii",
                               continuous_update=False),
        dphi_deg=w.FloatSlider(value=5, min=0, max=30, step=2.5, description="dphi (deg)"),
        frac=w.FloatSlider(value=0.3, min=0.1, max=0.9, step=0.05, description="fraction"))

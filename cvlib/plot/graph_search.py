"""Figures for edge following as graph search (Ballard & Brown §4.4, Figs. 4.10-4.14).

Points are (row, col); arrows and arcs are drawn in (x, y) = (col, row) on image axes.
"""
from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.patches import Rectangle

from . import draw_points, image, subplots


def gradient_graph(s, phi, G, *, title_a="(a) gradient", title_b="(b) graph"):
    """Fig. 4.10: (a) the gradient field (arrows, coloured by magnitude), (b) the graph's arcs.

    Ballard & Brown §4.4, Fig. 4.10. `G` is a DiGraph from
    :func:`cvlib.graph_search.gradient_graph`; arcs are coloured by their cost.
    """
    s, phi = np.asarray(s, float), np.asarray(phi, float)
    fig, axes = subplots(1, 2, size=(10, 4.8))
    rr, cc = np.mgrid[:s.shape[0], :s.shape[1]]
    q = axes[0].quiver(cc, rr, np.cos(phi) * s, np.sin(phi) * s, s, cmap="viridis", angles="xy",
                       scale_units="xy", scale=1.6 * s.max(), pivot="mid")
    fig.colorbar(q, ax=axes[0], shrink=0.8, label="s")
    axes[1].plot(cc.ravel(), rr.ravel(), ".", color="0.6")
    costs = [d["weight"] for _, _, d in G.edges(data=True)]
    lo, hi = (min(costs), max(costs)) if costs else (0, 1)
    from matplotlib import colormaps
    cmap = colormaps["plasma"]
    for (u, w, d) in G.edges(data=True):
        colour = cmap((d["weight"] - lo) / max(hi - lo, 1e-12))
        axes[1].annotate("", xy=(w[1], w[0]), xytext=(u[1], u[0]),
                         arrowprops=dict(arrowstyle="->", color=colour, lw=1.2, shrinkA=3, shrinkB=3))
    for ax, t in ((axes[0], title_a), (axes[1], title_b)):
        ax.set_xlim(-0.5, s.shape[1] - 0.5)
        ax.set_ylim(s.shape[0] - 0.5, -0.5)
        ax.set_aspect("equal")
        ax.set_title(t)
    return fig


def successor_conventions(psis=(np.deg2rad(20), np.deg2rad(45))):
    """Fig. 4.11: (a) Martelli's directed grid edges between pixels, (b) Ramer's 4 front and 4
    behind neighbours for two contour directions (the tie rule at 45 degrees).

    Ballard & Brown §4.4 and §4.4.2, Fig. 4.11.
    """
    from cvlib.graph_search import front_neighbors
    fig, axes = subplots(1, 1 + len(psis), size=(4 * (1 + len(psis)), 4))
    ax = axes[0]
    for r in range(4):
        for c in range(4):
            ax.add_patch(Rectangle(
                (c - 0.5, r - 0.5), 1, 1, fill=False, color="0.7"))
    # directed cracks along a step between columns 1 and 2 and across a gap (rows 1-2)
    for r in range(4):
        ax.annotate("", xy=(1.5, r + 0.5), xytext=(1.5, r - 0.5),
                    arrowprops=dict(arrowstyle="->", color="tab:red" if r not in (1, 2) else "tab:orange",
                                    lw=2, linestyle="-" if r not in (1, 2) else "--"))
    ax.text(2.6, 1.5, "grid edges keep\ntheir direction\nacross a gap\n(dashed)", fontsize=8,
            va="center")
    ax.set_xlim(-0.6, 4.6)
    ax.set_ylim(3.6, -0.6)
    ax.set_aspect("equal")
    ax.set_title("(a) edges on the image grid")
    for ax, psi in zip(axes[1:], psis):
        front = front_neighbors(psi, n=4)
        back = front_neighbors(psi + np.pi, n=4)
        for d, colour in [(f, "tab:green") for f in front] + [(b, "tab:purple") for b in back]:
            ax.add_patch(Rectangle(
                (d[1] - 0.45, d[0] - 0.45), 0.9, 0.9, color=colour, alpha=0.6))
        ax.annotate("", xy=(1.3 * np.cos(psi), 1.3 * np.sin(psi)), xytext=(0, 0),
                    arrowprops=dict(arrowstyle="->", lw=2, color="k"))
        ax.plot([0], [0], "ks")
        ax.set_xlim(-1.6, 1.6)
        ax.set_ylim(1.6, -1.6)
        ax.set_aspect("equal")
        ax.set_title(f"psi = {np.degrees(psi):.0f} deg: front (green), behind (purple)", fontsize=9)
    return fig


def streak_operations(panels):
    """Fig. 4.12: prime-streak operations, one column per operation, before (top) and after.

    Ballard & Brown §4.4.2, Fig. 4.12. `panels` is a list of ``(title, before, after)`` with
    lists of (K, 2) streaks.
    """
    fig, axes = subplots(2, len(panels), size=(3.6 * len(panels), 6.4), squeeze=False)
    for k, (title, before, after) in enumerate(panels):
        for row, streaks in ((0, before), (1, after)):
            ax = axes[row, k]
            for j, st in enumerate(streaks):
                st = np.asarray(st)
                ax.plot(st[:, 1], st[:, 0], ".-", color=f"C{j % 10}", markersize=3)
            ax.set_aspect("equal")
            ax.invert_yaxis()
            ax.set_title(f"{title}: {'before' if row == 0 else 'after'} ({len(streaks)})", fontsize=9)
    return fig


def ramer_results(img, strokes, streaks, primes, fits):
    """Fig. 4.13: (a) image, (b) strokes, (c) streaks, (d) prime streaks, (e) prime streaks over
    the image, (f) straight lines fitted to them.

    Ballard & Brown §4.4.2, Fig. 4.13. `fits` is a (K, 2, 2) array of segments.
    """
    fig, axes = subplots(2, 3, size=(11, 7.4))
    image(img, axes[0, 0], title="(a) image")
    image(strokes, axes[0, 1], title=f"(b) strokes ({int(np.sum(strokes))})")
    for ax, group, name in ((axes[0, 2], streaks, "(c) streaks"), (axes[1, 0], primes, "(d) prime streaks")):
        image(np.zeros(np.shape(img)), ax, title=f"{name} ({len(group)})", cmap="gray", vmin=0, vmax=1)
        for j, st in enumerate(group):
            ax.plot(st[:, 1], st[:, 0], ".", color=f"C{j % 10}", markersize=1.5)
    image(img, axes[1, 1], title="(e) prime streaks on the image")
    for j, st in enumerate(primes):
        axes[1, 1].plot(st[:, 1], st[:, 0], ".", color=f"C{j % 10}", markersize=1.5)
    image(np.asarray(img) * 0.5, axes[1, 2], title="(f) line fits", vmin=0, vmax=1)
    axes[1, 2].add_collection(LineCollection([np.asarray(s)[:, ::-1] for s in fits],
                                             colors="yellow", linewidths=1.5))
    return fig


def expansions(img, runs, *, start=None, goal=None):
    """The A algorithm's expanded nodes (CLOSED) and path for several evaluation functions.

    Ballard & Brown §4.4, Algorithm 4.4. `runs` is a list of ``(title, path, stats)`` with
    stats recorded by :func:`cvlib.graph_search.astar` (``record=True``).
    """
    fig, axes = subplots(1, len(runs), size=(3.6 * len(runs), 3.8))
    for ax, (title, path, stats) in zip(np.atleast_1d(axes), runs):
        image(img, ax, title=f"{title}\n{stats['expanded']} expanded", cmap="gray")
        closed = np.array(stats["expanded_order"], float).reshape(-1, 2)
        ax.plot(closed[:, 1], closed[:, 0], "s", color="tab:cyan", markersize=2, alpha=0.5)
        if path is not None:
            ax.plot(path[:, 1], path[:, 0], color="tab:red", linewidth=1.5)
        if start is not None:
            draw_points(ax, [start], color="lime", marker="o", size=30)
        if goal is not None:
            draw_points(ax, [goal], color="yellow", marker="*", size=60)
    return fig


def cell_search(img, stage, boundaries, *, real=None, real_boundary=None, polar=None):
    """Fig. 4.14: (a) a stage of the least-maximum-cost search (CLOSED grey, OPEN red) and
    (b) the completed boundaries; optionally a real cell with its boundary.

    Ballard & Brown §4.4.3, Fig. 4.14. `stage` = (closed nodes, open nodes): image points, or,
    with ``polar=(centre, r, theta)``, nodes (radius index, angle index) of the doubled polar
    unwrap, drawn at their image positions; `boundaries` a list of (K, 2) closed contours.
    """
    n = 3 if real is not None else 2
    fig, axes = subplots(1, n, size=(4.2 * n, 4.2))
    closed, open_ = (np.asarray(nodes, dtype=float).reshape(-1, 2) for nodes in stage)
    if polar is not None:
        centre, r, theta = polar
        closed, open_ = (np.column_stack(
            [centre[0] + r[nodes[:, 0].astype(int)] * np.sin(theta[nodes[:, 1].astype(int) % len(theta)]),
             centre[1] + r[nodes[:, 0].astype(int)] * np.cos(theta[nodes[:, 1].astype(int) % len(theta)])])
            for nodes in (closed, open_))
    image(img, axes[0], title="(a) a stage in the search")
    axes[0].plot(closed[:, 1], closed[:, 0], ".", color="0.85", markersize=2)
    axes[0].plot(open_[:, 1], open_[:, 0], ".", color="tab:red", markersize=3)
    image(img, axes[1], title="(b) completed boundaries")
    for b in boundaries:
        b = np.vstack([b, b[:1]])
        axes[1].plot(b[:, 1], b[:, 0], color="tab:orange", linewidth=1.5)
    if real is not None:
        image(real, axes[2], title="(c) a real cell")
        b = np.vstack([real_boundary, real_boundary[:1]])
        axes[2].plot(b[:, 1], b[:, 0], color="tab:orange", linewidth=1.5)
    return fig

"""Figures and tables for edge following as dynamic programming (Ballard & Brown §4.5).

Tables 4.2 and 4.3 are text tables (what nbval compares); Figs. 4.15-4.18 are drawn.
Points are (row, col).
"""
from __future__ import annotations

import numpy as np

from . import Table, draw_points, image, subplots


class Tables:
    """Several :class:`cvlib.plot.Table` shown one after the other (text and Markdown)."""

    def __init__(self, tables):
        self.tables = list(tables)

    def __repr__(self):
        return "\n\n".join(repr(t) for t in self.tables)

    def _repr_markdown_(self):
        return "\n\n".join(t._repr_markdown_() for t in self.tables)


def _fmt(x):
    return f"{x:g}" if isinstance(x, (float, np.floating)) else str(x)


def dp_definition(tables, domains, names=("h1", "h2", "h3")):
    """Table 4.2: each h_n as a table, rows = its first argument, columns = its second.

    Ballard & Brown §4.5.1, Table 4.2 (with the row/column roles stated explicitly; the scan's
    corner labels are swapped).
    """
    out = []
    for n, (h, name) in enumerate(zip(tables, names)):
        a, b = f"x{n + 1}", f"x{n + 2}"
        rows = [[f"{a} = {_fmt(domains[n][i])}"] + [_fmt(v) for v in h[i]] for i in range(len(h))]
        out.append(Table(rows, [f"{name}: {a} \\ {b}"] + [f"{b} = {_fmt(d)}" for d in domains[n + 1]]))
    return Tables(out)


def dp_solution(stages, domains, value, assignment):
    """Table 4.3: the stages of the DP solution and the traceback.

    Ballard & Brown §4.5.1, Table 4.3 (rebuilt: the scan lost its body). Each step shows
    ``f_{n-1}(x_n) + h_n(x_n, x_{n+1})`` (rows x_n, columns x_{n+1}), the best of each column
    ``f_n(x_{n+1})`` and the best x_n (ties listed). Cells on the optimal path are in brackets.
    """
    idx = [int(np.flatnonzero(np.asarray(domains[k]) == assignment[k])[0])
           for k in range(len(domains))]
    out = []
    for n, st in enumerate(stages):
        a, b = f"x{n + 1}", f"x{n + 2}"
        rows = []
        for i in range(st["sum"].shape[0]):
            cells = []
            for j in range(st["sum"].shape[1]):
                v = _fmt(st["sum"][i, j])
                cells.append(f"[{v}]" if (i, j) == (idx[n], idx[n + 1]) else v)
            rows.append([f"{a} = {_fmt(domains[n][i])}"] + cells)
        best = [", ".join(_fmt(domains[n][i]) for i in np.flatnonzero(st["sum"][:, j] == st["f"][j]))
                for j in range(len(st["f"]))]
        rows.append([f"f{n + 1}({b})"] + [_fmt(v) for v in st["f"]])
        rows.append([f"best {a}"] + best)
        head = "f0 + h1" if n == 0 else f"f{n} + h{n + 1}"
        out.append(Table(rows, [f"step {n + 1}: {head}"] + [f"{b} = {_fmt(d)}" for d in domains[n + 1]]))
    trace = ", ".join(f"x{k + 1}* = {_fmt(a)}" for k, a in enumerate(assignment))
    out.append(Table([[f"h* = {_fmt(value)}", trace]], [f"step {len(stages) + 1}", "traceback"]))
    return Tables(out)


def dp_stages(s, stages, path, ks=(1, 2, 4, 8)):
    """Fig. 4.15: the best score F_k of a k-pixel curve ending at each pixel, for several k,
    with arrows to each pixel's best predecessor, and the final curve.

    Ballard & Brown §4.5.2, Fig. 4.15 (``stages`` from ``dp_edge(..., return_stages=True)``).
    """
    from cvlib.contours import MOORE_CW
    n_cols = (len(ks) + 2) // 2
    fig, grid = subplots(2, n_cols, size=(4.6 * n_cols, 7.0))
    axes = np.ravel(grid)
    for ax in axes[len(ks) + 1:]:
        ax.set_axis_off()
    for ax, k in zip(axes, ks):
        F = np.where(np.isfinite(stages["F"][k - 1]), stages["F"][k - 1], np.nan)
        im = ax.imshow(F, cmap="viridis", interpolation="nearest")
        fig.colorbar(im, ax=ax, shrink=0.75, label=f"F_{k} (best score of a {k}-pixel curve)")
        ax.set_title(f"F_{k}")
        ax.set_axis_off()
        if k >= 2:
            code = stages["codes"][k - 2]
            rr, cc = np.nonzero(np.isfinite(stages["F"][k - 1]))
            d = MOORE_CW[code[rr, cc]]
            ax.quiver(cc, rr, -d[:, 1], -d[:, 0], angles="xy", scale_units="xy", scale=1.6,
                      color="white", width=0.006)
    last = axes[len(ks)]
    image(s, last, title="s and the best curve", cmap="gray")
    last.plot(path[:, 1], path[:, 0], "-o", color="tab:red", markersize=3)
    return fig


def tumour_dp(img, cue, r_max, contour, truth=None):
    """Fig. 4.16: (a) image with the tumour, (b) the contour cue and the annulus searched,
    (c) the boundary found by dynamic programming.

    Ballard & Brown §4.5.2, Fig. 4.16. `cue` = (row, col, R).
    """
    from matplotlib.patches import Circle
    fig, axes = subplots(1, 3, size=(10.5, 3.6))
    image(img, axes[0], title="(a) image containing a tumour")
    image(img, axes[1], title="(b) contour cue and search annulus")
    axes[1].add_patch(Circle((cue[1], cue[0]), cue[2], fill=False, color="tab:orange", lw=1.5))
    axes[1].add_patch(Circle((cue[1], cue[0]), r_max, fill=False, color="cyan", lw=1, ls="--"))
    image(img, axes[2], title="(c) resulting boundary")
    c = np.vstack([contour, contour[:1]])
    axes[2].plot(c[:, 1], c[:, 0], color="tab:red", lw=1.5)
    if truth is not None:
        t = np.vstack([truth, truth[:1]])
        axes[2].plot(t[:, 1], t[:, 0], "--", color="cyan", lw=1)
    return fig


def lung_model(img_model, model_points, angles, img, results):
    """Fig. 4.17: (a) the five-point lung model with its expected directions, (b) the fitted
    key points (with every part's candidates as small dots).

    Ballard & Brown §4.5.3, Fig. 4.17. `model_points` is a list of (5, 2) mean key points (one per
    lung), `angles` the matching expected directions, `results` the outputs of
    :func:`cvlib.dynprog.locate_keypoints`.
    """
    fig, axes = subplots(1, 2, size=(10, 5))
    image(img_model, axes[0], title="(a) model: key points and expected directions")
    for pts, ang in zip(model_points, angles):
        p = np.vstack([pts, pts[:1]])
        axes[0].plot(p[:, 1], p[:, 0], "o--", color="tab:orange", markersize=4)
        for (r, c), a in zip(pts[:-1], ang):
            axes[0].annotate("", xy=(c + 18 * np.cos(a), r + 18 * np.sin(a)), xytext=(c, r),
                             arrowprops=dict(arrowstyle="->", color="cyan", lw=1.5))
    image(img, axes[1], title="(b) results on another radiograph")
    for res in results:
        for cand in res["candidates"]:
            draw_points(axes[1], cand, color="yellow", marker=".", size=8)
        p = np.vstack([res["points"], res["points"][:1]])
        axes[1].plot(p[:, 1], p[:, 0], "o-", color="tab:red", markersize=5)
    return fig


def interaction_graphs(graphs, sizes, titles, positions=None):
    """Fig. 4.18: interaction graphs, each node labelled with the size of the table built when
    it is eliminated.

    Ballard & Brown §4.5.4, Fig. 4.18. `graphs` are networkx graphs, `sizes` dicts
    variable -> table size (from :func:`cvlib.dynprog.eliminate` with ``return_sizes=True``),
    `positions` optional dicts variable -> (x, y) (default: a row, in sorted order).
    """
    fig, axes = subplots(1, len(graphs), size=(5.2 * len(graphs), 3.0))
    for k, (ax, G, size, title) in enumerate(zip(np.atleast_1d(axes), graphs, sizes, titles)):
        pos = (positions[k] if positions is not None and positions[k] is not None
               else {n: (i, 0.0) for i, n in enumerate(sorted(G.nodes))})
        for u, w in G.edges:
            ax.plot([pos[u][0], pos[w][0]], [pos[u][1], pos[w][1]], color="0.3", zorder=1)
        for n, (x, y) in pos.items():
            ax.scatter([x], [y], s=700, color="#f2d16b", zorder=2)
            ax.text(x, y, str(n), ha="center", va="center", fontsize=10, zorder=3)
            ax.text(x, y - 0.42, f"{size[n]}", ha="center", va="center", fontsize=8,
                    color="tab:blue")
        xs = [p[0] for p in pos.values()]
        ax.set_xlim(min(xs) - 0.6, max(xs) + 0.6)
        ax.set_ylim(-1.3, 1.1)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        ax.set_axis_off()
    return fig

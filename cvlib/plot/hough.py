"""Figures for the Hough transforms (Ballard & Brown §4.3, Figs. 4.5-4.9, Table 4.1).

Accumulators are shown as images with their peaks marked; detected shapes are drawn over the
image. Points are (row, col); line angles follow :mod:`cvlib.hough.lines`.
"""
from __future__ import annotations

import numpy as np

from . import draw_points, image, subplots


def line_duality(points, m_values, *, line=None, theta=None):
    """Fig. 4.5: (a) collinear points, (b) their lines c = -x m + y, (c) their sinusoids.

    Ballard & Brown §4.3, Fig. 4.5. `points` are (row, col) = (y, x); `line` = (m, c) is drawn
    in image space and marked in parameter space.
    """
    pts = np.asarray(points, float)
    fig, axes = subplots(1, 3, size=(11, 3.6))
    x, y = pts[:, 1], pts[:, 0]
    ax = axes[0]
    ax.plot(x, y, "o", color="tab:red")
    if line is not None:
        xs = np.array([x.min() - 1, x.max() + 1])
        ax.plot(xs, line[0] * xs + line[1], color="k", linewidth=1)
    for k, (xi, yi) in enumerate(zip(x, y)):
        ax.annotate("AB"[k] if k < 2 else "", (xi, yi), textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel("x (column)")
    ax.set_ylabel("y (row, down)")
    ax.invert_yaxis()
    ax.set_title("(a) image space")
    m = np.asarray(m_values, float)
    ax = axes[1]
    for xi, yi in zip(x, y):
        ax.plot(m, -xi * m + yi, linewidth=1)
    if line is not None:
        ax.plot(*line, "o", markerfacecolor="none", color="k", markersize=10)
    ax.set_xlabel("m")
    ax.set_ylabel("c")
    ax.set_title("(b) slope-intercept space: c = -x m + y")
    th = np.linspace(-np.pi / 2, np.pi / 2, 181) if theta is None else np.asarray(theta)
    ax = axes[2]
    for xi, yi in zip(x, y):
        ax.plot(np.degrees(th), xi * np.cos(th) + yi * np.sin(th), linewidth=1)
    ax.set_xlabel("theta (degrees)")
    ax.set_ylabel("rho")
    ax.set_title(r"(c) normal form: $\rho = x \cos\theta + y \sin\theta$")
    for a in axes:
        a.grid(alpha=0.3)
    return fig


def cell_extent(x, y) -> tuple:
    """The ``imshow`` extent that centres the accumulator's cells on the parameter values
    `x` (columns) and `y` (rows, top row first)."""
    dx = (x[-1] - x[0]) / max(len(x) - 1, 1) / 2
    dy = (y[-1] - y[0]) / max(len(y) - 1, 1) / 2
    return (x[0] - dx, x[-1] + dx, y[-1] + dy, y[0] - dy)


def accumulator(A, *, x=None, y=None, peaks=None, ax=None, title=None, xlabel=None, ylabel=None,
                scale="sqrt", cmap="magma"):
    """An accumulator as an image (sqrt-scaled by default), with its peaks circled.

    Ballard & Brown §4.3 (the accumulator array of Algorithm 4.1; Figs. 4.5-4.9). `x` and `y`
    give the parameter values along the columns and rows; `peaks` are (value_y, value_x) pairs.
    """
    fig, ax = (subplots(size=(5, 4)) if ax is None else (ax.figure, ax))
    A = np.asarray(A, float)
    shown = np.sqrt(A) if scale == "sqrt" else (np.log1p(A) if scale == "log" else A)
    extent = None if x is None or y is None else cell_extent(x, y)
    im = ax.imshow(shown, cmap=cmap, aspect="auto", extent=extent, interpolation="nearest")
    fig.colorbar(im, ax=ax, shrink=0.8, label=f"{scale}(votes)" if scale != "linear" else "votes")
    if peaks is not None and len(peaks):
        p = np.asarray(peaks, float)
        ax.plot(p[:, 1], p[:, 0], "o", markerfacecolor="none", color="cyan", markersize=9)
    ax.set_xlabel(xlabel or "")
    ax.set_ylabel(ylabel or "")
    if title:
        ax.set_title(title)
    return fig


def lines_overlay(img, thetas, rhos, *, segments=None, ax=None, title=None, color="tab:red"):
    """Detected (rho, theta) lines drawn across the image, and optional finite segments.

    Ballard & Brown §4.3 (lines from Algorithm 4.1's maxima; end points need extra work).
    """
    from cvlib.hough import clip_line
    fig = image(img, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    for th, rh in zip(thetas, rhos):
        seg = clip_line(float(th), float(rh), np.shape(img)[:2])
        if seg is not None:
            ax.plot(seg[:, 1], seg[:, 0], color=color, linewidth=1, alpha=0.8)
    for seg in [] if segments is None else segments:
        seg = np.asarray(seg)
        ax.plot(seg[:, 1], seg[:, 0], color="yellow", linewidth=1.5, alpha=0.8)
    ax.set_xlim(-0.5, np.shape(img)[1] - 0.5)
    ax.set_ylim(np.shape(img)[0] - 0.5, -0.5)
    return fig


def circles_overlay(img, circles, *, ax=None, title=None, color="tab:orange", truth=None):
    """Circles ``[row, col, R, ...]`` drawn over an image (and true ones dashed, if given).

    Ballard & Brown §4.3.2, Fig. 4.7(d): the circular boundaries detected, on the image.
    """
    from matplotlib.patches import Circle
    fig = image(img, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    for c in np.asarray(circles, float).reshape(-1, np.shape(circles)[-1] if len(circles) else 3):
        ax.add_patch(Circle((c[1], c[0]), c[2], fill=False, color=color, linewidth=1.5))
    for c in [] if truth is None else truth:
        ax.add_patch(Circle((c[1], c[0]), c[2], fill=False, color="cyan", linewidth=1,
                            linestyle="--"))
    return fig


def gradient_votes(img, A_plain, A_grad, edge_points, phi, *, radius):
    """Fig. 4.6: votes without and with the gradient direction, for a small bright disk.

    Ballard & Brown §4.3.1, Fig. 4.6: the "accumulator tray" of each method, with a few edge
    pixels outlined and their gradient directions drawn as arrows; titles give total votes.
    """
    from matplotlib.patches import Rectangle
    fig, axes = subplots(1, 3, size=(11, 3.8))
    image(img, axes[0], title="the disk and 8 edge pixels")
    for ax, A, name in ((axes[1], A_plain, "without gradient"), (axes[2], A_grad, "with gradient")):
        im = ax.imshow(A, cmap="magma", interpolation="nearest")
        fig.colorbar(im, ax=ax, shrink=0.8)
        ax.set_title(f"{name}: {A.sum():.0f} votes")
        ax.set_axis_off()
    for ax in axes:
        for r, c in edge_points:
            ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, color="cyan", linewidth=1))
            p = phi[r, c]
            ax.annotate("", xy=(c + 0.4 * radius * np.cos(p), r + 0.4 * radius * np.sin(p)),
                        xytext=(c, r), arrowprops=dict(arrowstyle="->", color="cyan", lw=1))
    return fig


def tumour_detection(chest_img, window, A_r, circles, *, box, radius, truth=None):
    """Fig. 4.7: (a) radiograph, (b) window, (c) accumulator for one radius, (d) maxima found.

    Ballard & Brown §4.3.2, Fig. 4.7. `box` = (r0, r1, c0, c1) is the window in the radiograph;
    `circles` and `truth` are in window coordinates.
    """
    from matplotlib.patches import Rectangle
    fig, axes = subplots(1, 4, size=(13, 3.6))
    r0, r1, c0, c1 = box
    image(chest_img, axes[0], title="(a) radiograph")
    axes[0].add_patch(Rectangle((c0 - 0.5, r0 - 0.5), c1 - c0, r1 - r0, fill=False, color="yellow"))
    image(window, axes[1], title="(b) window")
    image(A_r, axes[2], cmap="magma", title=f"(c) accumulator, r = {radius}")
    circles_overlay(window, circles, ax=axes[3], title="(d) maxima found", truth=truth)
    return fig


def rtable_geometry(model, table, picks, *, ax=None):
    """Fig. 4.8: the reference point, boundary points, their gradients and the vectors r.

    Ballard & Brown §4.3.4, Fig. 4.8. `picks` are indices into ``table.points``.
    """
    from cvlib.edges.operators import gradient
    fig, ax = (subplots(size=(5.5, 5.5)) if ax is None else (ax.figure, ax))
    image(model, ax, title="R-table geometry: r = (r, alpha) from x to the reference")
    _, phi = gradient(np.asarray(model, float))
    ref = table.ref
    ax.plot(ref[1], ref[0], "*", color="yellow", markersize=16)
    for k in picks:
        p = table.points[k]
        ph = phi[int(p[0]), int(p[1])]
        ax.annotate("", xy=(ref[1], ref[0]), xytext=(p[1], p[0]),
                    arrowprops=dict(arrowstyle="->", color="tab:orange", lw=1.8))
        ax.annotate("", xy=(p[1] + 10 * np.cos(ph), p[0] + 10 * np.sin(ph)), xytext=(p[1], p[0]),
                    arrowprops=dict(arrowstyle="->", color="cyan", lw=1.8))
        d = ref - p
        mid = p + 0.45 * d
        ax.text(mid[1], mid[0], f"phi = {np.degrees(ph):.0f}\nalpha = {np.degrees(np.arctan2(d[0], d[1])):.0f}"
                f"\nr = {np.hypot(*d):.1f}", color="white", fontsize=8, ha="center", va="center",
                bbox=dict(facecolor="black", alpha=0.6, edgecolor="none"))
    return fig


def ellipses_overlay(img, ellipses, *, ax=None, title=None, color="tab:red"):
    """Axis-aligned (or rotated) ellipses ``[row0, col0, a, b(, theta)]`` drawn over an image.

    Ballard & Brown §4.3.3 (ellipses found by Algorithm 4.2 or by pairs of edge points). `a` is
    the semi-axis along the columns, `b` along the rows; theta turns the a-axis clockwise on screen.
    """
    from matplotlib.patches import Ellipse
    fig = image(img, ax, title=title)
    ax = fig.axes[0] if ax is None else ax
    for e in np.atleast_2d(np.asarray(ellipses, float)):
        theta = e[4] if len(e) > 4 else 0.0
        ax.add_patch(Ellipse((e[1], e[0]), 2 * e[2], 2 * e[3], angle=np.degrees(theta),
                             fill=False, color=color, linewidth=1.5))
    return fig


def ght_figure(scene, A, placed, aerial, aerial_placed, *, aerial_peaks=None):
    """Fig. 4.9: (a) shapes, (b) A(x_c, y_c) for the middle shape, (c) the detected shape,
    (d) the same shape found in an aerial-like texture.

    Ballard & Brown §4.3.4, Fig. 4.9.
    """
    fig, axes = subplots(2, 2, size=(12, 6.4))
    image(scene, axes[0, 0], title="(a) synthetic image")
    im = axes[0, 1].imshow(np.log1p(np.asarray(A, float)), cmap="magma",
                           interpolation="nearest")
    fig.colorbar(im, ax=axes[0, 1], shrink=0.8, label="log(1 + votes)")
    axes[0, 1].set_axis_off()
    axes[0, 1].set_title("(b) A(x_c, y_c) for the middle shape (log scale)")
    image(scene, axes[1, 0], title="(c) detected shape")
    draw_points(axes[1, 0], placed, color="tab:orange", marker=".", size=3)
    image(aerial, axes[1, 1], title="(d) the same shape in an aerial-like setting")
    for k, pts in enumerate(aerial_placed):
        draw_points(axes[1, 1], pts, color="tab:orange" if k == 0 else "cyan", marker=".", size=2)
    if aerial_peaks is not None:
        p = np.asarray(aerial_peaks, float)
        axes[1, 1].plot(p[:, 1], p[:, 0], "+", color="yellow", markersize=10)
    return fig


def ght_result(img, A, placed, *, title=None, peaks=None):
    """Fig. 4.9(b, c): the generalised Hough accumulator and the shape drawn at its maximum.

    Ballard & Brown §4.3.4, Fig. 4.9.
    """
    fig, axes = subplots(1, 2, size=(10, 3.6))
    accumulator(A, ax=axes[0], title="A(x_c, y_c)", peaks=peaks)
    axes[0].set_aspect("equal")
    image(img, axes[1], title=title or "detected shape")
    for pts in placed:
        draw_points(axes[1], pts, color="tab:orange", marker=".", size=2)
    return fig

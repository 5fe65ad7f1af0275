"""Figures for §6.5: the texture gradient, texel shape, and Kender's two-stage Hough.

Inputs in the camera frame (x right, y up, origin at the image centre) are drawn over images
with the conversion of :func:`cvlib.geometry.xy_to_rc`.
"""
from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.patches import Circle, Ellipse

from .. import _validate as v
from ..geometry import image_center
from . import image, subplots


def _to_plot(xy, shape):
    """Camera-frame (x, y) -> matplotlib (col, row)."""
    cr, cc = image_center(shape)
    xy = np.atleast_2d(np.asarray(xy, float))
    return np.column_stack([xy[:, 0] + cc, cr - xy[:, 1]])


def _line_in_image(ax, coef, shape, **kw):
    """Draw alpha x + beta y + gamma = 0 (camera frame) across the axes' extent."""
    a, b, g = coef
    H, W = shape
    xs = np.linspace(-3 * W, 3 * W, 2)
    if abs(b) > 1e-12:
        pts = np.column_stack([xs, -(a * xs + g) / b])
    else:
        pts = np.column_stack([np.full(2, -g / a), xs])
    p = _to_plot(pts, shape)
    ax.plot(p[:, 0], p[:, 1], **kw)


def surface_property(panels: dict, arrows: dict):
    """Fig. 6.2: textured planes with an arrow along the texture gradient (where texels grow).

    ``arrows[title] = tilt`` (radians, camera frame). Ballard & Brown §6.1, Fig. 6.2.
    """
    if not isinstance(panels, dict) or not panels:
        raise TypeError(f"`panels` must be a non-empty dict title -> image, got "
                        f"{v.describe(panels)}")
    fig, axes = subplots(1, len(panels), size=(4.2 * len(panels), 4.3), squeeze=False)
    for ax, (title, img) in zip(axes[0], panels.items()):
        image(img, ax, title=title)
        H, W = np.shape(img)
        t = arrows.get(title)
        if t is not None:
            d = 0.3 * min(H, W) * np.array([np.cos(t), -np.sin(t)])
            ax.annotate("", (W / 2 + d[0], H / 2 + d[1]), (W / 2 - d[0], H / 2 - d[1]),
                        arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=2.5))
    return fig


def orientation_methods(img, texels, gradient, shape_estimate, lines, vps):
    """Fig. 6.24: (a) texels coloured by A^(1/3) with the size gradient (arrow) and the fitted
    horizon, (b) the texels' moment ellipses, (c) lines through rows and columns of texels,
    extended: one family converges on its vanishing point (star), the other stays parallel.

    `lines` are (x, y, dx, dy) segments (camera frame), `vps` the finite vanishing points.
    Ballard & Brown §6.5, Fig. 6.24.
    """
    fig, axes = subplots(1, 3, size=(14, 4.8))
    shape = np.shape(img)
    ax = axes[0]
    image(img * 0.25, ax, vmin=0, vmax=1, title="(a) size: A^(1/3), its gradient (and horizon)")
    sc = ax.scatter(texels["col"], texels["row"], c=np.cbrt(texels["area"]), cmap="plasma",
                    s=18)
    fig.colorbar(sc, ax=ax, shrink=0.7, label="A^(1/3) (px)")
    _line_in_image(ax, gradient["horizon"], shape, color="tab:cyan", lw=1.5)
    t = gradient["tilt"]
    d = 60 * np.array([np.cos(t), -np.sin(t)])
    c = np.array(shape[::-1]) / 2
    ax.annotate("", c + d, c - d, arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=2))
    ax.set_xlim(-0.5, shape[1] - 0.5)
    ax.set_ylim(shape[0] - 0.5, -0.5)
    ax = axes[1]
    image(img * 0.35, ax, vmin=0, vmax=1, title="(b) shape: moment ellipses")
    for e in texels:
        ax.add_patch(Ellipse((e["col"], e["row"]), e["a"], e["b"], angle=-np.degrees(e["theta"]),
                             fill=False, ec="tab:orange", lw=1.2))
    tilt, slant = shape_estimate
    ax.text(4, shape[0] - 6, f"slant {np.degrees(slant):.1f}°, tilt {np.degrees(tilt):.1f}° "
            "(mod 180)", color="yellow", fontsize=10)
    ax = axes[2]
    image(img, ax, title="(c) texel rows and columns, extended")
    reach = 3 * max(shape)
    for x, y, dx, dy in np.asarray(lines, float):
        tvec = np.array([-dy, dx]) / np.hypot(dx, dy)
        ends = _to_plot(np.array([[x, y] - reach * tvec, [x, y] + reach * tvec]), shape)
        ax.plot(ends[:, 0], ends[:, 1], color="tab:cyan", lw=0.6)
    pts = [np.array([[-0.5, -0.5], [shape[1], shape[0]]])]
    for xv in vps:
        p = _to_plot(xv, shape)[0]
        ax.plot(*p, "r*", markersize=14)
        pts.append(p[None])
    pts = np.vstack(pts)
    ax.set_xlim(pts[:, 0].min() - 15, pts[:, 0].max() + 15)
    ax.set_ylim(pts[:, 1].max() + 15, pts[:, 1].min() - 15)
    return fig


def segments(ax, seg, shape, colors=None, lw=1.2):
    """Draw (x, y, dx, dy) segments (camera frame, |g| = length) over an image on `ax`."""
    from ..texture.vanishing import segment_endpoints
    ends = segment_endpoints(seg)
    lines = [_to_plot(e, shape) for e in ends]
    ax.add_collection(LineCollection(lines, colors=colors if colors is not None else "tab:red",
                                     linewidths=lw))


def facade_segments(img, seg_edges, seg_exact, family_edges=None, family_exact=None):
    """Fig. 6.25: the façade with window-edge segments from an edge operator, and the exact ones,
    coloured by orientation family. Ballard & Brown §6.5, Fig. 6.25."""
    fig, axes = subplots(1, 2, size=(10, 5))
    shape = np.shape(img)
    for ax, seg, fam, title in ((axes[0], seg_edges, family_edges, "segments from edges"),
                                (axes[1], seg_exact, family_exact, "exact window edges")):
        image(img, ax, title=f"{title} ({len(seg)})")
        col = None if fam is None else np.where(np.asarray(fam) == 0, "tab:orange", "tab:cyan")
        segments(ax, seg, shape, colors=col)
    return fig


def rtheta_diagram(segment, ax=None):
    """Fig. 6.26: a line, a point x on it, its gradient g, the foot a, and r and theta.
    Ballard & Brown §6.5, Fig. 6.26 (Eqs. 6.14-6.16)."""
    from ..texture.vanishing import segments_to_rtheta
    x, y, dx, dy = v.as_float_array(segment, "segment", shape=(4,))
    fig, ax = (subplots(size=(5, 5)) if ax is None else (ax.figure, ax))
    r, theta, a = segments_to_rtheta([segment])
    a = a[0]
    t = np.array([-dy, dx]) / np.hypot(dx, dy)
    line = np.array([a - 8 * t, a + 8 * t])
    ax.plot(line[:, 0], line[:, 1], color="k", lw=1.5, label="the line")
    ax.annotate("", (x + dx, y + dy), (x, y), arrowprops=dict(arrowstyle="-|>", color="tab:red",
                                                              lw=2))
    ax.text(x + dx, y + dy, "  g = (Δx, Δy)", color="tab:red")
    ax.plot([0, a[0]], [0, a[1]], "--", color="tab:blue")
    ax.plot(*a, "o", color="tab:blue")
    ax.text(*a, "  a", color="tab:blue", fontsize=11)
    ax.plot(x, y, "ko")
    ax.text(x, y, "  x", fontsize=11)
    arc = np.linspace(0, theta[0], 30)
    ax.plot(1.2 * np.cos(arc), 1.2 * np.sin(arc), color="tab:green")
    ax.text(1.4 * np.cos(theta[0] / 2), 1.4 * np.sin(theta[0] / 2), "θ", color="tab:green",
            fontsize=12)
    ax.text(a[0] / 2, a[1] / 2, "  r", color="tab:blue", fontsize=12)
    ax.axhline(0, color="#999999", lw=0.6)
    ax.axvline(0, color="#999999", lw=0.6)
    ax.set_aspect("equal")
    lim = max(abs(np.r_[x, y, a, x + dx, y + dy])) + 2
    ax.set_xlim(-2, lim)
    ax.set_ylim(-2, lim)
    ax.set_xlabel("x")
    ax.set_ylabel("y (up)")
    return fig


def foot_points(seg_sets: dict, a_sets: dict, xv, shape):
    """Fig. 6.27: segments in the image plane (left) and their foot points a (right), with the
    circle on the diameter 0-x_v predicted for lines through x_v.

    Ballard & Brown §6.5, Fig. 6.27.
    """
    fig, axes = subplots(1, 2, size=(11, 5))
    colours = ["tab:orange", "tab:cyan", "tab:green", "tab:purple"]
    H, W = shape
    for k, (name, seg) in enumerate(seg_sets.items()):
        from ..texture.vanishing import segment_endpoints
        for p, q in segment_endpoints(seg):
            axes[0].plot([p[0], q[0]], [p[1], q[1]], color=colours[k], lw=1.5)
        axes[0].plot([], [], color=colours[k], label=name)
        a = a_sets[name]
        axes[1].plot(a[:, 0], a[:, 1], "o", color=colours[k], markersize=4, label=name)
    axes[0].plot(*xv, "r*", markersize=12, label="x_v")
    axes[0].set_title("image plane: segments")
    axes[1].add_patch(Circle(np.asarray(xv) / 2, np.linalg.norm(xv) / 2, fill=False,
                             ec="tab:red", ls="--", label="circle on 0-x_v"))
    axes[1].plot(0, 0, "k+")
    axes[1].set_title("r-θ space, Cartesian form a")
    for ax in axes:
        ax.set_aspect("equal")
        ax.legend(fontsize=8, loc="lower left")
        ax.axhline(0, color="#bbbbbb", lw=0.5)
        ax.axvline(0, color="#bbbbbb", lw=0.5)
    axes[0].set_xlim(-W / 2, max(W / 2, xv[0] + 20))
    axes[0].set_ylim(min(-H / 2, xv[1] - 20), H / 2)
    return fig


def second_stage(result, truths=(), directions=()):
    """Fig. 6.28: the inverted points b with the predicted lines b . x_v = k, and the
    second-stage accumulator with its peaks. Ballard & Brown §6.5, Fig. 6.28."""
    if not isinstance(result, dict) or not {"b", "k", "acc", "peaks"} <= set(result):
        raise TypeError("`result` must be the dict returned by vanishing_points")
    fig, axes = subplots(1, 2, size=(12, 5))
    b, k = result["b"], result["k"]
    ok = np.all(np.isfinite(b), axis=1)
    ax = axes[0]
    ax.plot(b[ok, 0], b[ok, 1], "o", color="tab:blue", markersize=5, zorder=3)
    lim = 2.5 * np.sqrt(k)
    s = np.linspace(-lim, lim, 2)
    for xv in truths:
        n = np.asarray(xv, float) / np.linalg.norm(xv)
        foot = k / np.linalg.norm(xv) * n
        t = np.array([-n[1], n[0]])
        ax.plot(foot[0] + s * t[0], foot[1] + s * t[1], "--", color="tab:red", lw=1)
    for u in directions:
        u = np.asarray(u, float)
        ax.plot(-s * u[1], s * u[0], "--", color="tab:green", lw=1)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("b1")
    ax.set_ylabel("b2")
    ax.set_title("after the k/r inversion: b points and the predicted lines")
    ax = axes[1]
    acc, thetas, rs = result["acc"], result["thetas"], result["rs"]
    shown = ax.imshow(np.sqrt(acc), aspect="auto", cmap="magma", origin="lower",
                      extent=(0, 180, rs[0], rs[-1]))
    fig.colorbar(shown, ax=ax, shrink=0.8, label="sqrt(votes)")
    for (rp, tp), inf in zip(result["peaks"], result["at_infinity"]):
        ax.plot(np.degrees(tp), rp, "c+" if not inf else "gx", markersize=14, mew=2)
    ax.set_xlabel("θ' (degrees)")
    ax.set_ylabel("r'")
    ax.set_title("second Hough stage: sqrt(accumulator) and peaks (x: at infinity)")
    return fig

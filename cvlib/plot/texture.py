"""Figures for Chapter 6's texture features: resolution grids, spectra bins, Laws masks,
feature spaces, the pattern-recognition paradigm, class maps and texel ellipses.

Every function takes data computed by cvlib, draws it, and returns the Figure.
"""
from __future__ import annotations

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Ellipse, FancyArrowPatch, FancyBboxPatch

from .. import _validate as v
from . import image, images, subplots


def _mapping(value, name):
    if not isinstance(value, dict) or not value:
        raise TypeError(f"`{name}` must be a non-empty dict, got {v.describe(value)}")
    return value

CLASS_COLOURS = ListedColormap(["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"])


def lattice_grid(ax, t1, t2, shape, origin=(0.0, 0.0), color="tab:red", linewidth=0.8):
    """Draw the lines of the lattice ``origin + i t1 + j t2`` ((row, col) vectors) on `ax`."""
    t1 = v.as_float_array(t1, "t1", shape=(2,))
    t2 = v.as_float_array(t2, "t2", shape=(2,))
    H, W = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    o = np.asarray(origin, float)
    n = int(2 * max(H, W) / max(1.0, min(np.hypot(*t1), np.hypot(*t2)))) + 2
    for a, b in ((t1, t2), (t2, t1)):
        for k in range(-n, n + 1):
            p0, p1 = o + k * b - n * a, o + k * b + n * a
            ax.plot([p0[1], p1[1]], [p0[0], p1[0]], color=color, linewidth=linewidth)
    ax.set_xlim(-0.5, W - 0.5)
    ax.set_ylim(H - 0.5, -0.5)


def resolution_grids(textures: dict, lattices: dict, maps: dict, crop: int = 96):
    """Fig. 6.4: each texture with its resolution grid, and its dissimilarity map.

    ``lattices[name] = (t1, t2, area)`` from :func:`cvlib.texture.resolution_lattice` and
    ``maps[name]`` the map of :func:`cvlib.texture.displacement_dissimilarity`.
    Ballard & Brown §6.2, Fig. 6.4.
    """
    n = len(_mapping(textures, "textures"))
    fig, axes = subplots(2, n, size=(4.0 * n, 7.0), squeeze=False)
    for k, (name, f) in enumerate(textures.items()):
        t1, t2, area = lattices[name]
        ax = axes[0, k]
        image(f[:crop, :crop], ax, title=f"{name}: grid, {area:.0f} px per texel")
        lattice_grid(ax, t1, t2, (crop, crop), origin=(crop / 2, crop / 2))
        D = maps[name]
        m = D.shape[0] // 2
        ax = axes[1, k]
        shown = ax.imshow(D, cmap="magma", extent=(-m - 0.5, m + 0.5, m + 0.5, -m - 0.5))
        fig.colorbar(shown, ax=ax, shrink=0.85, label="dissimilarity")
        for t in (t1, t2, -t1, -t2):
            ax.plot(t[1], t[0], "c+", markersize=10, mew=2)
        ax.set_title("dissimilarity by shift (+: ±t1, ±t2)", fontsize=9)
        ax.set_xlabel("d_col")
        ax.set_ylabel("d_row")
    return fig


def spectrum_bins(images_: dict, rings, sectors, ring_feats: dict, sector_feats: dict):
    """Fig. 6.18: log power spectra with the ring and sector bins, and the binned features.

    Ballard & Brown §6.4.1, Fig. 6.18.
    """
    from ..texture.spectral import power_spectrum
    n = len(_mapping(images_, "images_"))
    fig, axes = subplots(n, 3, size=(10.5, 3.4 * n), squeeze=False)
    ring_id = np.zeros(rings[0].shape, int)
    for k, m in enumerate(rings):
        ring_id[m] = k + 1
    sector_id = np.zeros(sectors[0].shape, int)
    for k, m in enumerate(sectors):
        sector_id[m] = k + 1
    for row, (name, f) in enumerate(images_.items()):
        P, U, V = power_spectrum(f, window="hann")
        ext = (U.min() - 0.5, U.max() + 0.5, V.min() - 0.5, V.max() + 0.5)
        ax = axes[row, 0]
        ax.imshow(np.log1p(P), cmap="gray", extent=ext)
        ax.contour(U, V, ring_id, levels=np.arange(len(rings)) + 0.5, colors="tab:orange",
                   linewidths=0.7)
        ax.contour(U, V, sector_id * (ring_id > 0), levels=np.arange(len(sectors)) + 0.5,
                   colors="tab:cyan", linewidths=0.5)
        ax.set_title(f"{name}: log |F|² with rings and sectors", fontsize=9)
        ax.set_xlabel("u (cycles/image)")
        ax.set_ylabel("v (up)")
        r = ring_feats[name] / ring_feats[name].sum()
        axes[row, 1].bar(np.arange(len(r)), r, color="tab:orange")
        axes[row, 1].set_title("ring features (fraction)", fontsize=9)
        axes[row, 1].set_xlabel("ring (inner to outer)")
        s = sector_feats[name] / sector_feats[name].sum()
        centres = (np.arange(len(s)) + 0.5) * 180 / len(s)
        axes[row, 2].bar(centres, s, width=180 / len(s) * 0.9, color="tab:cyan")
        axes[row, 2].set_title("sector features (fraction)", fontsize=9)
        axes[row, 2].set_xlabel("frequency direction (degrees)")
    return fig


def laws_masks(masks: dict, n_fft: int = 64, signs=None):
    """Fig. 6.19: Laws masks as annotated heat maps, above their |DFT| (zero-padded).

    Ballard & Brown §6.4.1, Fig. 6.19.
    """
    names = list(_mapping(masks, "masks"))
    signs = signs or {}
    fig, axes = subplots(2, len(names), size=(2.8 * len(names), 5.6), squeeze=False)
    for k, name in enumerate(names):
        h = signs.get(name, 1) * np.asarray(masks[name])
        ax = axes[0, k]
        lim = np.abs(h).max()
        ax.imshow(h, cmap="RdBu_r", vmin=-lim, vmax=lim)
        for (r, c), val in np.ndenumerate(h):
            ax.text(c, r, f"{val:d}", ha="center", va="center", fontsize=7)
        ax.set_title(("-" if signs.get(name, 1) < 0 else "") + name)
        ax.set_axis_off()
        H = np.abs(np.fft.fftshift(np.fft.fft2(h, (n_fft, n_fft))))
        axes[1, k].imshow(H, cmap="viridis", extent=(-0.5, 0.5, -0.5, 0.5))
        axes[1, k].set_title("|H(u, v)|", fontsize=9)
        axes[1, k].set_xlabel("u (cycles/pixel)")
    return fig


def feature_space(panels: dict, labels, class_names, fisher: dict):
    """Fig. 6.16: 2-D feature spaces, points coloured by class, with their Fisher ratios.

    ``panels[title] = (X (n, 2), (xlabel, ylabel))``. Ballard & Brown §6.4, Fig. 6.16.
    """
    fig, axes = subplots(1, len(_mapping(panels, "panels")), size=(5.0 * len(panels), 4.2),
                         squeeze=False)
    labels = v.as_array(labels, "labels", ndim=1, dtype_kind="iu")
    for ax, (title, (X, (xl, yl))) in zip(axes[0], panels.items()):
        for k, name in enumerate(class_names):
            sel = labels == k
            ax.scatter(X[sel, 0], X[sel, 1], s=10, color=CLASS_COLOURS(k), label=name, alpha=0.7)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_title(f"{title}\nFisher ratio {fisher[title]:.2f}", fontsize=10)
        ax.legend(fontsize=7, markerscale=1.5)
    return fig


def paradigm(confusion, class_names, title="test phase: confusion matrix"):
    """Fig. 6.17: the training/test block diagram beside a confusion matrix of a real run.

    Ballard & Brown §6.4, Fig. 6.17.
    """
    C = v.as_array(confusion, "confusion", ndim=2, dtype_kind="iu")
    if C.shape != (len(class_names), len(class_names)):
        raise ValueError(f"`confusion` must be {len(class_names)} x {len(class_names)} (one row "
                         f"and column per class name), got shape {C.shape}")
    fig, (ax, ax2) = subplots(1, 2, size=(11, 4.2), width_ratios=(1.5, 1))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 6)
    ax.set_axis_off()
    boxes = {"train": (0.2, 4.2, "known\nsamples"), "f1": (3.0, 4.2, "feature\nextraction"),
             "part": (5.8, 4.2, "partition\nfeature space"), "test": (0.2, 1.0, "unknown\nsample"),
             "f2": (3.0, 1.0, "feature\nextraction"), "cls": (5.8, 1.0, "classify"),
             "out": (8.3, 1.0, "class")}
    for key, (x, y, text) in boxes.items():
        ax.add_patch(FancyBboxPatch((x, y), 1.9 if key != "out" else 1.4, 1.1,
                                    boxstyle="round,pad=0.05", fc="#eef3fa", ec="#34577f"))
        ax.text(x + (0.95 if key != "out" else 0.7), y + 0.55, text, ha="center", va="center",
                fontsize=9)
    arrows = [((2.1, 4.75), (3.0, 4.75)), ((4.9, 4.75), (5.8, 4.75)), ((2.1, 1.55), (3.0, 1.55)),
              ((4.9, 1.55), (5.8, 1.55)), ((7.7, 1.55), (8.3, 1.55)), ((6.75, 4.2), (6.75, 2.1))]
    for a, b in arrows:
        ax.add_patch(FancyArrowPatch(a, b, arrowstyle="-|>", mutation_scale=12, color="#34577f"))
    ax.text(0.2, 5.6, "training phase", fontsize=10, weight="bold")
    ax.text(0.2, 2.4, "test phase", fontsize=10, weight="bold")
    ax2.imshow(C, cmap="Blues")
    for (r, c), val in np.ndenumerate(C):
        ax2.text(c, r, str(val), ha="center", va="center", fontsize=8,
                 color="white" if val > C.max() / 2 else "black")
    ax2.set_xticks(range(len(class_names)), class_names, rotation=45, fontsize=8)
    ax2.set_yticks(range(len(class_names)), class_names, fontsize=8)
    ax2.set_xlabel("predicted")
    ax2.set_ylabel("true")
    ax2.set_title(title, fontsize=10)
    return fig


def class_maps(img, truth, predictions: dict, names):
    """Fig. 6.20: the composite, its true layout and per-pixel classifications.

    Ballard & Brown §6.4.1, Fig. 6.20.
    """
    truth = v.as_array(truth, "truth", ndim=2, dtype_kind="iu")
    panels = 2 + len(_mapping(predictions, "predictions"))
    rows = (panels + 1) // 2
    fig, axes = subplots(rows, 2, size=(11, 2.9 * rows), squeeze=False)
    axes = axes.ravel()
    for ax in axes[panels:]:
        ax.remove()
    image(img, axes[0], title="(a) texture composite")
    for k, name in enumerate(names):
        r, c = np.argwhere(np.asarray(truth) == k + 1).mean(axis=0)
        axes[0].text(c, r, name, color="yellow", ha="center", va="center", fontsize=8,
                     bbox=dict(fc="black", alpha=0.4, pad=1))
    axes[1].imshow(truth, cmap=CLASS_COLOURS, vmin=1, vmax=10, interpolation="nearest")
    axes[1].set_title("true classes")
    axes[1].set_axis_off()
    for ax, (title, pred) in zip(axes[2:], predictions.items()):
        ax.imshow(pred, cmap=CLASS_COLOURS, vmin=1, vmax=10, interpolation="nearest")
        ax.set_title(title)
        ax.set_axis_off()
    return fig


def ellipses(ax, texels, color="tab:orange", linewidth=1.0, axes_lines=False):
    """Draw region-texel ellipses (full axes a, b; angle theta, y up) over an image on `ax`.

    Ballard & Brown §6.4.3, Fig. 6.22.
    """
    for t in texels:
        ax.add_patch(Ellipse((t["col"], t["row"]), t["a"], t["b"], angle=-np.degrees(t["theta"]),
                             fill=False, edgecolor=color, linewidth=linewidth))
        if axes_lines:
            d = 0.5 * t["a"] * np.array([np.cos(t["theta"]), -np.sin(t["theta"])])
            ax.plot([t["col"] - d[0], t["col"] + d[0]], [t["row"] - d[1], t["row"] + d[1]],
                    color=color, linewidth=0.6)


def texel_ellipses(img, texels, title=None, ax=None):
    """An image with its region texels' ellipses (Fig. 6.22). Ballard & Brown §6.4.3."""
    if ax is None:
        fig, ax = subplots(1, 1, size=(6.4, 6.4))
    fig = image(img, ax, title=title)
    ellipses(ax, texels)
    return fig


def feature_ranges(texel_sets: dict):
    """Fig. 6.23: size, elongation, orientation and grey level of several textures' texels.

    Box plots for the linear features and a polar histogram (doubled angles folded back) of the
    orientations. Ballard & Brown §6.4.3, Fig. 6.23.
    """
    names = list(_mapping(texel_sets, "texel_sets"))
    fig = subplots(1, 1, size=(13, 3.6))[0]
    fig.clear()
    feats = [("a", "major axis a (px)"), ("elongation", "elongation a / b"),
             ("mean", "mean grey level")]
    for k, (key, label) in enumerate(feats):
        ax = fig.add_subplot(1, 4, k + 1)
        data = [t["a"] / np.maximum(t["b"], 1e-9) if key == "elongation" else t[key]
                for t in texel_sets.values()]
        ax.boxplot(data, tick_labels=names)
        ax.set_title(label, fontsize=10)
        ax.tick_params(axis="x", labelsize=8)
    ax = fig.add_subplot(1, 4, 4, projection="polar")
    bins = np.linspace(-np.pi / 2, np.pi / 2, 13)
    for k, (name, t) in enumerate(texel_sets.items()):
        h, _ = np.histogram(t["theta"], bins=bins)
        centres = (bins[:-1] + bins[1:]) / 2
        ax.plot(np.append(centres, centres[0] + np.pi), np.append(h / max(h.sum(), 1),
                                                                  h[0] / max(h.sum(), 1)),
                color=CLASS_COLOURS(k), label=name)
    ax.set_thetamin(-90)
    ax.set_thetamax(90)
    top = max(float(np.max(np.histogram(t["theta"], bins=bins)[0]) / max(len(t["theta"]), 1))
              for t in texel_sets.values())
    ax.set_rticks(np.arange(0.05, top + 0.05, 0.05))
    ax.set_yticklabels([])
    ax.set_title("orientation theta\n(radius: fraction of texels, rings every 0.05)",
                 fontsize=9)
    ax.legend(fontsize=7, loc="lower left", bbox_to_anchor=(-0.4, -0.1))
    return fig


def sgld_matrices(mats: dict, title_fmt="{}"):
    """SGLD matrices as images, one panel each (§6.4.2). Ballard & Brown §6.4.2."""
    fig = images([np.asarray(m) for m in mats.values()],
                 [title_fmt.format(k) for k in mats], cmap="viridis", ncols=len(mats),
                 colorbar=True, axis_off=False)
    for ax in fig.axes[:len(mats)]:          # the matrices; their colour bars come after
        ax.set_xlabel("j (level at x + d)")
        ax.set_ylabel("i (level at x)")
    return fig


def region_boundaries(img, labels, title=None, ax=None):
    """Fig. 6.21: an image with its region boundaries drawn in colour.
    Ballard & Brown §6.4.3, Fig. 6.21."""
    labels = np.asarray(v.as_array(labels, "labels", ndim=2, dtype_kind="iu"))
    if ax is None:
        fig, ax = subplots(1, 1, size=(6.4, 6.4))
    fig = image(img, ax, title=title)
    for k in np.unique(labels[labels > 0]):          # each region's outline as a line
        ax.contour(labels == k, levels=[0.5], colors=["#ffb000"], linewidths=0.9)
    return fig


def segmentation_and_ellipses(img, labels, texels):
    """Figs. 6.21-6.22 side by side: (a) image, (b) region boundaries, (c) moment ellipses.
    Ballard & Brown §6.4.3, Figs. 6.21-6.22."""
    fig, axes = subplots(1, 3, size=(12, 4.2))
    image(img, axes[0], title="(a) image")
    region_boundaries(img, labels, "(b) with region boundaries", axes[1])
    texel_ellipses(img, texels, "ellipses of the regions", axes[2])
    return fig

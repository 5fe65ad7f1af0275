"""Figures for thresholding (Ballard & Brown §5.3-§5.3.2, Figs. 5.2-5.5)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from . import PANEL, image, subplots

__all__ = ["histogram", "threshold_figure", "feature_histograms", "splits", "rgb_planes",
           "channel_histograms", "varying_threshold", "refinement"]

_COLOURS = ("tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")


def histogram(f, thresholds=None, ax=None, *, nbins=256, range=None, fit=None, peaks=None,
              title="grey-level histogram", log=False):
    """A histogram with thresholds marked (dict name -> T), the two-normal fit and peaks.

    `fit` is a :func:`cvlib.threshold.fit_two_gaussians` result, drawn as the two weighted
    densities scaled to counts; `peaks` are grey levels marked with triangles.
    """
    from ..threshold import histogram as hist_of
    if thresholds is not None and not isinstance(thresholds, dict):
        raise TypeError(f"`thresholds` must be a dict name -> T, got {v.describe(thresholds)}")
    counts, centers = f if isinstance(f, tuple) else hist_of(f, nbins, range)
    fig, ax = (subplots(size=(1.6 * PANEL, PANEL)) if ax is None else (ax.figure, ax))
    width = float(np.median(np.diff(centers))) if len(centers) > 1 else 1.0
    edges = np.r_[centers - width / 2, centers[-1] + width / 2]
    ax.stairs(counts, edges, fill=True, color="0.6")
    if fit is not None:
        total = counts.sum() * width
        x = np.linspace(centers[0], centers[-1], 600)
        for k in (0, 1):
            dens = fit["pi"][k] * np.exp(-0.5 * ((x - fit["mu"][k]) / fit["sigma"][k]) ** 2) / (
                np.sqrt(2 * np.pi) * fit["sigma"][k])
            ax.plot(x, total * dens, color="tab:blue", linewidth=1.2,
                    label="two-normal fit" if k == 0 else None)
    if peaks is not None:
        peaks = np.atleast_1d(peaks)
        ax.plot(peaks, np.interp(peaks, centers, counts), "v", color="tab:blue", markersize=7,
                label="peaks")
    for k, (name, t) in enumerate((thresholds or {}).items()):
        ax.axvline(t, color=_COLOURS[k % len(_COLOURS)], linewidth=1.5, label=f"{name}: {t:.4g}")
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("grey level")
    ax.set_ylabel("pixels")
    ax.set_title(title)
    if thresholds or fit is not None or peaks is not None:
        ax.legend(fontsize=8)
    return fig


def threshold_figure(f, thresholds: dict, *, fit=None, nbins=256, range=None, truth=None):
    """Fig. 5.2: the image, its histogram with the thresholds, and f > T for the first T."""
    f = v.as_float_array(f, "f", ndim=2)
    fig = subplots(1, 3, size=(3.6 * PANEL, PANEL))[0]
    image(f, fig.axes[0], title="image")
    histogram(f, thresholds, fig.axes[1], nbins=nbins, range=range, fit=fit)
    name, t = next(iter(thresholds.items()))
    mask = f > t
    title = f"f > T ({name})"
    if truth is not None:
        title += f": {np.mean(mask != truth):.1%} wrong"
    image(mask, fig.axes[2], title=title)
    return fig


def feature_histograms(rgb, entry=None, *, features=None, nbins=64):
    """Fig. 5.3 (b): the histogram of every colour feature, the chosen one highlighted.

    `entry` is one split of :func:`cvlib.threshold.ohlander`'s log; its region's pixels are
    histogrammed and its feature, peak interval and thresholds are marked.
    """
    from ..threshold import FEATURES, colour_features
    features = FEATURES if features is None else features
    if entry is not None and not (isinstance(entry, dict) and "region" in entry):
        raise TypeError(f"`entry` must be one split of ohlander's log, got {v.describe(entry)}")
    feats = colour_features(rgb, features)
    region = np.ones(np.shape(rgb)[:2], bool) if entry is None else entry["region"]
    n = len(features)
    ncols = 3
    fig, axes = subplots(-(-n // ncols), ncols, size=(3 * PANEL, 0.75 * PANEL * -(-n // ncols)),
                         squeeze=False)
    for ax, name in zip(axes.ravel(), features):
        x = feats[name][region]
        x = x[np.isfinite(x)]
        lo, hi = (0, 360) if name == "H" else (np.nanmin(feats[name]), np.nanmax(feats[name]))
        ax.stairs(*np.histogram(x, bins=nbins, range=(lo, hi)), fill=True, color="0.55")
        chosen = entry is not None and entry["feature"] == name
        if chosen:
            t_lo, t_hi = entry["thresholds"]
            for t in (t_lo, t_hi):
                ax.axvline(t % 360 if name == "H" else t, color="tab:red", linewidth=1.5)
            ax.set_facecolor("#fff3e0")
        ax.set_title(name + ("  (chosen)" if chosen else ""), fontsize=9)
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[n:]:
        ax.set_axis_off()
    return fig


def splits(rgb, log, *, n=4):
    """Fig. 5.3 (c): the first `n` splits, each as its region with the in-range pixels lit.

    In-range pixels are shown at full brightness, the rest of the split region at a third of it
    (so that a bright out-of-range area, such as the sky of the first split, still reads as
    dimmed) and everything outside the region at a tenth.
    """
    img = v.as_image(rgb, "rgb", ndim=3, channels=3)
    if not isinstance(log, list) or not log:
        raise ValueError(f"`log` must be a non-empty list of splits, got {v.describe(log)}")
    n = min(v.integer(n, "n", min=1), len(log))
    fig, axes = subplots(1, n, size=(PANEL * n, PANEL), squeeze=False)
    for k, (ax, e) in enumerate(zip(axes.ravel(), log)):
        shown = img * 0.1
        shown[e["region"]] = img[e["region"]] / 3
        shown[e["inside"]] = img[e["inside"]]
        image(np.clip(shown, 0, 1), ax)
        ax.set_title(f"split {k + 1}: {e['feature']} in [{e['thresholds'][0]:.3g}, "
                     f"{e['thresholds'][1]:.3g}), {e['pieces']} pieces", fontsize=8)
    return fig


def channel_histograms(rgb, *, nbins=64):
    """The three 1-D channel histograms of an RGB image (each shows fewer peaks than 3-D)."""
    rgb = v.as_image(rgb, "rgb", ndim=3, channels=3)
    fig, axes = subplots(1, 3, size=(3 * PANEL, 0.7 * PANEL))
    for ax, c, name in zip(axes, range(3), ("red", "green", "blue")):
        ax.stairs(*np.histogram(rgb[..., c], bins=nbins, range=(0, 1)), fill=True, color=name,
                  alpha=0.7)
        ax.set_title(f"{name} channel", fontsize=9)
        ax.tick_params(labelsize=7)
    return fig


def rgb_planes(hist, peaks=None):
    """Fig. 5.4 (b): a 3-D RGB histogram as its blue-level planes of (red, green) counts."""
    h = v.as_float_array(hist, "hist", ndim=3)
    b = h.shape[2]
    ncols = int(np.ceil(np.sqrt(b)))
    nrows = -(-b // ncols)
    fig, axes = subplots(nrows, ncols, size=(0.8 * PANEL * ncols / 1.6, 0.8 * PANEL * nrows / 1.6),
                         squeeze=False)
    vmax = np.log1p(h).max()
    for k, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if k >= b:
            continue
        ax.imshow(np.log1p(h[:, :, k]), cmap="magma", vmin=0, vmax=vmax, origin="lower",
                  interpolation="nearest")
        ax.set_title(f"B = {k}", fontsize=7, pad=2)
        if peaks is not None:
            for r, g, bb in np.asarray(peaks):
                if bb == k:
                    ax.plot(g, r, "o", markerfacecolor="none", markeredgecolor="cyan",
                            markersize=6)
    fig.suptitle("log(1 + smoothed count): rows red, columns green, one panel per blue level",
                 fontsize=9)
    return fig


def varying_threshold(f, T_map, mask, info, *, truth=None):
    """Chow-Kaneko: the subimage centres (bimodal or filled), the threshold surface, f > T."""
    f = v.as_float_array(f, "f", ndim=2)
    v.same_shape(("f", f), ("T_map", np.asarray(T_map)), ("mask", np.asarray(mask)))
    fig, axes = subplots(1, 3, size=(3.3 * PANEL, PANEL))
    image(f, axes[0], title="image and subimage centres")
    c = info["centers"]
    ok = info["bimodal"]
    axes[0].plot(c[ok][:, 1], c[ok][:, 0], "o", color="tab:green", markersize=4,
                 label="bimodal")
    axes[0].plot(c[~ok][:, 1], c[~ok][:, 0], "x", color="tab:red", markersize=4,
                 label="interpolated")
    axes[0].legend(fontsize=7, loc="lower left")
    image(T_map, axes[1], title="threshold surface T(r, c)", colorbar=True, cmap="viridis")
    title = "f > T(r, c)"
    if truth is not None:
        title += f": {np.mean(mask != truth):.1%} wrong"
    image(mask, axes[2], title=title)
    return fig


def refinement(stats, final, direct):
    """Fig. 5.5: hierarchical refinement level by level (freed pixels in red), then the result
    against direct thresholding at full resolution (differences in red)."""
    if not isinstance(stats, list) or not stats:
        raise ValueError(f"`stats` must be hierarchical_refine's list of levels, got "
                         f"{v.describe(stats)}")
    v.same_shape(("final", np.asarray(final)), ("direct", np.asarray(direct)))
    n = len(stats)
    fig, axes = subplots(2, max(n, 3), size=(PANEL * max(n, 3), 2 * PANEL * 0.85),
                         squeeze=False)
    for ax, s in zip(axes[0], stats):
        lab = np.asarray(s["labels"], float)
        shown = np.repeat(((lab - lab.min()) / max(np.ptp(lab), 1) * 0.8 + 0.1)[..., None], 3, -1)
        if s["freed"] is not None:
            shown[s["freed"]] = (0.9, 0.1, 0.1)
        image(shown, ax, title=f"level {s['level']} ({lab.shape[0]} x {lab.shape[1]})"
              + ("" if s["freed"] is None else f": {s['fraction']:.0%} freed"))
    for ax in axes[0][n:]:
        ax.set_axis_off()
    diff = np.asarray(final) != np.asarray(direct)
    image(final, axes[1][0], title="hierarchical result")
    image(direct, axes[1][1], title="direct threshold")
    shown = np.repeat((np.asarray(direct, float) == np.max(direct))[..., None] * 0.6, 3, -1)
    shown[diff] = (1.0, 0.1, 0.1)
    image(shown, axes[1][2], title=f"differences: {diff.mean():.2%} of the pixels")
    for ax in axes[1][3:]:
        ax.set_axis_off()
    return fig

"""Figures for §2.2.5: sensor curves, the chromaticity diagram, IHS cross-sections.

Ballard & Brown §2.2.5, Figs. 2.6-2.8.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..color import measurement as color, spaces as color_spaces
from . import subplots

__all__ = ["sensitivities", "chromaticity", "rg_scatter", "ihs_sections", "channels", "hue_maps"]


def sensitivities(wavelengths=None, curves=None, ax=None):
    """Fig. 2.6: three overlapping sensor sensitivity curves over the visible range.

    Ballard & Brown §2.2.5, Fig. 2.6.
    """
    w = color.WAVELENGTHS if wavelengths is None else v.as_float_array(wavelengths, "wavelengths")
    s = color.cone_sensitivities(w) if curves is None else v.as_float_array(curves, "curves")
    fig, ax = (subplots(size=(5.5, 3.6)) if ax is None else (ax.figure, ax))
    for k, (name, col) in enumerate([("L ('red')", "tab:red"), ("M ('green')", "tab:green"),
                                     ("S ('blue')", "tab:blue")]):
        ax.plot(w, s[:, k] / s[:, k].max(), color=col, label=f"{name}, peak {w[s[:, k].argmax()]:.0f} nm")
    ax.set_xlabel("wavelength (nm)")
    ax.set_ylabel("relative response")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def chromaticity(primaries_nm=(650.0, 530.0, 410.0), n: int = 300):
    """Fig. 2.7: (a) the chromaticity diagram painted with its colours; (b) the spectral locus
    with wavelength ticks, the line of purples, the equal-energy white and the triangle of
    three monochromatic primaries (colours outside it need a negative amount of a primary).

    Ballard & Brown §2.2.5, Eq. (2.33), Fig. 2.7.
    """
    primaries_nm = v.as_float_array(primaries_nm, "primaries_nm", shape=(3,))
    rgb, _ = color.chromaticity_diagram(n)
    w = np.arange(color.LOCUS_RANGE[0], color.LOCUS_RANGE[1] + 1)   # where the CMF fit is good
    loc = color.spectral_locus(w)
    prim = color.spectral_locus(np.array(primaries_nm, float))
    fig, (a, b) = subplots(1, 2, size=(10, 4.6))
    a.imshow(rgb, extent=(0, 0.8, 0, 0.9), origin="upper")
    a.set_title("(a) chromaticity diagram (CIE 1931 x, y)")
    for ax in (a, b):
        ax.plot(loc[:, 0], loc[:, 1], color="k", lw=1)
        ax.plot([loc[0, 0], loc[-1, 0]], [loc[0, 1], loc[-1, 1]], color="k", lw=1, ls="--")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_xlim(0, 0.8)
        ax.set_ylim(0, 0.9)
        ax.set_aspect("equal")
    for lam in range(420, 651, 20):
        p = color.spectral_locus([float(lam)])[0]
        b.plot(*p, "k.", ms=4)
        b.annotate(f"{lam}", p, fontsize=7, xytext=(4, 2), textcoords="offset points")
    b.fill(prim[:, 0], prim[:, 1], fc="none", ec="tab:red", lw=1.5,
           label=f"primaries {', '.join(f'{p:.0f}' for p in primaries_nm)} nm")
    b.plot(1 / 3, 1 / 3, "o", mfc="white", mec="k", label="equal-energy white")
    b.text(0.35, 0.05, "line of purples", fontsize=8, rotation=20)
    b.legend(fontsize=8, loc="upper right")
    b.set_title("(b) spectral locus and a primary triangle")
    return fig


def rg_scatter(rgb, ax=None, max_points: int = 20000, seed: int = 0):
    """The (r, g) chromaticities (2.33) of an image's pixels, each dot in its own colour.

    Ballard & Brown §2.2.5, Eq. (2.33), Fig. 2.7.
    """
    img = v.as_image(rgb, "rgb", ndim=3, channels=3)
    px = img.reshape(-1, 3)
    px = px[px.sum(1) > 1e-6]
    rng = np.random.default_rng(seed)
    if len(px) > max_points:
        px = px[rng.choice(len(px), max_points, replace=False)]
    ch = color.rgb2chromaticity(px)
    fig, ax = (subplots(size=(4.2, 4.2)) if ax is None else (ax.figure, ax))
    ax.scatter(ch[:, 0], ch[:, 1], c=np.clip(px / max(px.max(), 1e-12), 0, 1), s=2)
    ax.plot([0, 1, 0, 0], [0, 0, 1, 0], color="k", lw=0.8)
    ax.plot(1 / 3, 1 / 3, "k+", ms=12)
    ax.set_xlabel("r = R / (R + G + B)")
    ax.set_ylabel("g = G / (R + G + B)")
    ax.set_aspect("equal")
    return fig


def ihs_sections(intensity: float = 1.5, hue: float = 0.0, n: int = 241):
    """Fig. 2.8: an IHS colour space cut (a) at one intensity (hue around, saturation out) and
    (b) at one hue (saturation across, intensity up); colours outside the RGB cube are white.

    Ballard & Brown §2.2.5, Fig. 2.8 (computed with the inverse IHS, not given in the book).
    """
    i0 = v.in_range(intensity, "intensity", 0, 3)
    h0 = v.number(hue, "hue")
    n = v.integer(n, "n", min=16)
    yy, xx = np.mgrid[1:-1:n * 1j, -1:1:n * 1j]
    s, h = np.hypot(xx, yy), np.arctan2(yy, xx) % (2 * np.pi)
    a = color_spaces.ihs2rgb(np.stack([np.full_like(s, i0), h, np.clip(s, 0, 1)], -1))
    bad = (s > 1) | np.any((a < -1e-9) | (a > 1 + 1e-9), -1)
    a[bad] = 1.0
    ss, ii = np.meshgrid(np.linspace(0, 1, n), np.linspace(3, 0, n))
    b = color_spaces.ihs2rgb(np.stack([ii, np.full_like(ss, h0), ss], -1))
    bad_b = np.any((b < -1e-9) | (b > 1 + 1e-9), -1)
    b[bad_b] = 1.0
    fig, (p, q) = subplots(1, 2, size=(9, 4.4))
    p.imshow(np.clip(a, 0, 1), extent=(-1, 1, -1, 1))
    p.set_title(f"(a) intensity I = {i0:g}: hue round, saturation out")
    p.set_xlabel("S cos H")
    p.set_ylabel("S sin H")
    q.imshow(np.clip(b, 0, 1), extent=(0, 1, 0, 3), aspect=1 / 3)
    q.set_title(f"(b) hue H = {np.rad2deg(h0):.0f} deg")
    q.set_xlabel("saturation S")
    q.set_ylabel("intensity I = R + G + B")
    return fig


def channels(planes, titles, cmaps=None, ncols=None):
    """Show the channels of a colour transform side by side, each with a colour bar.

    Ballard & Brown §2.2.5.
    """
    from . import images
    fig = images(list(planes), list(titles), ncols=ncols, colorbar=True)
    if cmaps is not None:
        for ax, cm in zip(fig.axes, cmaps):
            if ax.images:
                ax.images[0].set_cmap(cm)
    return fig


def hue_maps(hues, titles):
    """Hue maps side by side on one circular scale, 0 to 2 pi rad, undefined (NaN) grey.

    The common scale is what lets two hue formulas be compared by eye.

    Ballard & Brown §2.2.5, Eq. (2.36).
    """
    hues = [v.as_float_array(h, "hues", ndim=2, finite=False) for h in hues]
    titles = list(titles)
    if len(titles) != len(hues):
        raise ValueError(f"`titles` must have one entry per hue map ({len(hues)}), got {len(titles)}")
    from matplotlib import colormaps
    fig, axes = subplots(1, len(hues), size=(3.6 * len(hues) + 0.8, 3.4), squeeze=False)
    cmap = colormaps["hsv"].with_extremes(bad="0.75")
    for ax, h, title in zip(axes[0], hues, titles):
        shown = ax.imshow(np.ma.masked_invalid(h), cmap=cmap, vmin=0, vmax=2 * np.pi,
                          interpolation="nearest")
        ax.set_title(title)
        ax.set_axis_off()
    bar = fig.colorbar(shown, ax=list(axes[0]), shrink=0.8)
    bar.set_label("hue (rad)")
    return fig

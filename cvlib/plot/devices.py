"""Figures for §2.3-2.3.1: the device flowchart, the H&D curve, camera tubes, CCD and CID.

The device drawings are schematics (the book's figures are photographs and drawings that the
scan lost); each is paired in the notebook with a simulation of what the device does.

Ballard & Brown §2.3, §2.3.1, Figs. 2.16, 2.17, 2.19-2.24.
"""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle

from .. import _validate as v
from ..devices import film, solid_state
from . import subplots

__all__ = ["flowchart", "hd_curves", "tube", "clocking", "ccd_transfer", "cid_array"]

#: Fig. 2.16 reconstructed from the text of §2.3: device -> structure -> process -> structure.
FLOW = [
    ("film camera", "negative / print", "scanning", "digital image"),
    ("TV tube camera", "analog video", "A/D conversion", "digital image"),
    ("CCD / CID camera", "analog video", "A/D conversion", "digital image"),
    ("multispectral scanner", "multispectral image", "band selection", "digital images"),
    ("light striper", "stripe image", "triangulation", "range image"),
    ("laser range finder", "echo timing / phase", "time of flight", "range + intensity"),
    ("ultrasound probe", "echo signals", "pulse echo", "B-mode image"),
    ("CT scanner", "projections", "reconstruction", "slice image"),
]


def _box(ax, x, y, text, kind, w=1.7, h=0.55):
    if kind == "device":
        ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.05",
                                    fc="lightsteelblue", ec="k"))
    elif kind == "structure":
        ax.add_patch(Rectangle((x - w / 2, y - h / 2), w, h, fc="lightyellow", ec="k"))
    else:
        ax.add_patch(Circle((x, y), 0.45, fc="honeydew", ec="k"))
        text = text.replace(" ", "\n")
    ax.text(x, y, text, ha="center", va="center", fontsize=6.5)


def flowchart(rows=None):
    """Fig. 2.16: imaging devices (rounded boxes), information structures (rectangles) and
    processes (circles), reconstructed from the text of §2.3 (the figure itself is lost).

    Ballard & Brown §2.3, Fig. 2.16.
    """
    rows = FLOW if rows is None else rows
    fig, ax = subplots(size=(10, 0.75 * len(rows) + 0.8))
    xs = (0.0, 2.4, 4.8, 7.2)
    for k, row in enumerate(rows):
        y = -k
        for x, text, kind in zip(xs, row, ("device", "structure", "process", "structure")):
            _box(ax, x, y, text, kind)
        for a, b in zip(xs[:-1], xs[1:]):
            ax.annotate("", (b - 0.9, y), (a + 0.9, y), arrowprops=dict(arrowstyle="->"))
    for x, title in zip(xs, ("device", "information structure", "process", "result")):
        ax.text(x, 0.75, title, ha="center", fontweight="bold", fontsize=9)
    ax.set_xlim(-1.1, 8.3)
    ax.set_ylim(-len(rows) + 0.4, 1.1)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title("devices, information structures and processes (reconstructed)")
    return fig


def hd_curves(gammas=(0.5, 1.0, 3.0, 10.0), grain=True, ax=None):
    """Fig. 2.17: characteristic curves D against log10 H, labelled fog, toe, straight line
    (slope gamma) and shoulder; optionally the S-curve that binary grains produce.

    Ballard & Brown §2.3.1, Fig. 2.17.
    """
    x = np.linspace(-3, 3, 601)
    fig, ax = (subplots(size=(6, 4)) if ax is None else (ax.figure, ax))
    for g in gammas:
        ax.plot(x, film.hd_curve(x, gamma=g), label=f"gamma = {g:g}")
    if grain:
        logh = np.linspace(-3, 2, 26)
        d = [film.grain_film(np.full((6, 6), 10 ** lh), 16, H1=1.0, seed=0)[1].mean() * 1.5 + 0.1
             for lh in logh]
        ax.plot(logh, d, "k.", label="binary grains (model)")
    ax.axhline(0.1, color="0.5", lw=0.8, ls=":")
    ax.text(-2.9, 0.15, "fog", fontsize=8)
    ax.text(-1.6, 0.35, "toe", fontsize=8)
    ax.text(1.6, 2.75, "shoulder", fontsize=8)
    ax.text(0.1, 1.4, "straight line: slope = gamma", fontsize=8, rotation=0)
    ax.set_xlabel("log10 exposure H")
    ax.set_ylabel("density D")
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    return fig


_TUBES = {"orthicon": "image orthicon", "vidicon": "vidicon", "dissector": "image dissector"}


def _envelope(ax, x0, x1, neck):
    """The glass envelope: a wide image section from x0, a narrower neck from `neck` to x1."""
    ax.plot([x0, x0, neck, neck, x1, x1, neck, neck, x0],
            [-1.0, 1.0, 1.0, 0.6, 0.6, -0.6, -0.6, -1.0, -1.0], color="0.35", lw=1.5)


def _coil(ax, xa, xb, y, label, above=True):
    """A coil drawn as a hatched band outside the envelope, with its name."""
    ax.add_patch(Rectangle((xa, y), xb - xa, 0.22, fc="none", ec="tab:brown", hatch="////",
                           lw=0.8))
    ax.text((xa + xb) / 2, y + (0.32 if above else -0.1), label, ha="center",
            va="bottom" if above else "top", fontsize=7, color="tab:brown")


def _plate(ax, x, half, colour, label, y_text=-1.25, width=0.08):
    ax.add_patch(Rectangle((x - width / 2, -half), width, 2 * half, fc=colour, ec="k", lw=0.6))
    ax.text(x, y_text, label, ha="center", va="top", fontsize=7)


def _gun(ax, x, label="electron gun"):
    """Cathode and control grids at the right end of the neck, emitting to the left."""
    for k, dx in enumerate((0.0, 0.25, 0.5)):
        ax.add_patch(Rectangle((x + dx, -0.3 + 0.05 * k), 0.08, 0.6 - 0.1 * k, fc="0.5",
                               ec="k", lw=0.5))
    ax.text(x + 0.5, -0.75, label, ha="center", va="top", fontsize=7)


def _arrow(ax, a, b, colour, label=None, y_text=None, ls="-"):
    ax.annotate("", b, a, arrowprops=dict(arrowstyle="->", color=colour, ls=ls, lw=1.2))
    if label:
        ax.text((a[0] + b[0]) / 2, a[1] + 0.08 if y_text is None else y_text, label,
                ha="center", va="bottom", fontsize=7, color=colour)


def tube(kind: str = "vidicon", ax=None):
    """Figs. 2.19, 2.20 and 2.21: schematic cross-sections of the image orthicon, the vidicon
    and the image dissector (after the classic diagrams), light entering from the left.

    Orthicon: photocathode, image section, glass target and mesh, a low-velocity scanning beam
    from the gun that returns, modulated, to an electron multiplier around the gun. Vidicon:
    transparent signal plate and photoconductive target on the faceplate, mesh, gun; the
    signal is the beam current taken from the signal plate. Dissector: photocathode, the
    whole electron image swept by the deflection coils across a small aperture, an electron
    multiplier behind it; no storage and no beam.

    Ballard & Brown §2.3.1, Figs. 2.19, 2.20 and 2.21.
    """
    v.choice(kind, "kind", _TUBES)
    fig, ax = (subplots(size=(9, 3.4)) if ax is None else (ax.figure, ax))
    ax.plot([-0.9, -0.9], [-0.9, 0.9], color="k", lw=3)
    ax.text(-0.9, 1.05, "lens", ha="center", fontsize=7)
    _arrow(ax, (-1.8, 0.3), (0.05, 0.3), "orange", "light", y_text=0.38)
    if kind == "orthicon":
        _envelope(ax, 0.0, 8.4, 3.2)
        _plate(ax, 0.1, 0.9, "tab:orange", "photocathode")
        _arrow(ax, (0.25, -0.2), (2.75, -0.2), "tab:purple", "photoelectrons", y_text=-0.12)
        _plate(ax, 2.85, 0.9, "lightsteelblue", "glass target", width=0.06)
        _plate(ax, 3.05, 0.9, "none", "mesh", y_text=-1.55, width=0.03)
        _arrow(ax, (7.0, 0.15), (3.15, 0.15), "tab:red", "scanning beam (low velocity)")
        _arrow(ax, (3.15, -0.25), (6.9, -0.25), "tab:red", "return beam, modulated", -0.2,
               ls="--")
        _gun(ax, 7.1)
        ax.add_patch(Rectangle((6.7, -0.55), 0.3, 1.1, fc="none", ec="tab:green", lw=1.2))
        ax.text(6.4, -0.95, "electron multiplier", ha="center", va="top", fontsize=7,
                color="tab:green")
        _coil(ax, 0.2, 8.2, 1.05, "focus coil")
        _coil(ax, 3.6, 5.6, -0.95, "deflection yoke", above=False)
        signal = "video from the multiplier"
    elif kind == "vidicon":
        _envelope(ax, 0.0, 7.6, 0.9)
        _plate(ax, 0.08, 0.9, "lightsteelblue", "faceplate +\nsignal plate", width=0.1)
        _plate(ax, 0.2, 0.9, "dimgrey", "photoconductor", y_text=-1.75, width=0.08)
        _plate(ax, 1.3, 0.55, "none", "mesh", width=0.03)
        _arrow(ax, (6.3, 0.0), (0.3, 0.0), "tab:red", "scanning beam recharges the target")
        _gun(ax, 6.4)
        _coil(ax, 1.0, 7.3, 0.65, "focus coil")
        _coil(ax, 2.5, 4.8, -0.87, "deflection yoke", above=False)
        ax.plot([0.08, 0.08, -0.5], [0.9, 1.35, 1.35], color="tab:blue", lw=1)
        ax.text(-0.5, 1.4, "signal current", fontsize=7, color="tab:blue", va="bottom")
        signal = "video = current from the signal plate"
    else:
        _envelope(ax, 0.0, 7.6, 4.0)
        _plate(ax, 0.1, 0.9, "tab:orange", "photocathode")
        _arrow(ax, (0.25, 0.1), (3.6, 0.1), "tab:purple", "whole electron image, swept")
        ax.add_patch(Rectangle((3.7, -0.9), 0.08, 0.85, fc="0.3", ec="k", lw=0.6))
        ax.add_patch(Rectangle((3.7, 0.05), 0.08, 0.85, fc="0.3", ec="k", lw=0.6))
        ax.text(3.74, -1.25, "aperture plate", ha="center", va="top", fontsize=7)
        for k in range(5):
            x = 4.4 + 0.55 * k
            ax.add_patch(Rectangle((x, (-0.35 if k % 2 else 0.1)), 0.35, 0.25, fc="tab:green",
                                   ec="k", lw=0.5))
        ax.text(5.5, -0.75, "electron multiplier (dynodes)", ha="center", va="top", fontsize=7,
                color="tab:green")
        _coil(ax, 0.2, 3.6, 1.05, "focus coil")
        _coil(ax, 0.8, 3.0, -1.27, "deflection coils", above=False)
        signal = "video from the multiplier, no storage"
    ax.text(8.7, 0.0, signal, rotation=90, ha="center", va="center", fontsize=7)
    ax.set_title(f"{_TUBES[kind]} ({kind}): cross-section", fontsize=9)
    ax.set_xlim(-2.0, 9.2)
    ax.set_ylim(-1.9, 1.7)
    ax.set_aspect("equal")
    ax.set_axis_off()
    return fig


def clocking(n_cells: int = 3, n_steps: int = 7):
    """Fig. 2.22: three-phase clocking of CCD gate electrodes; the charge packet (orange)
    follows the high (deep-well) electrodes one electrode per two steps.

    Ballard & Brown §2.3.1, Fig. 2.22.
    """
    high, charge = solid_state.three_phase_clock(n_cells, n_steps)
    fig, axes = subplots(n_steps, 1, size=(7, 0.7 * n_steps + 0.6), sharex=True)
    e = np.arange(high.shape[1])
    for k, ax in enumerate(np.atleast_1d(axes)):
        ax.bar(e, -np.where(high[k], 1.0, 0.2), color="0.8", width=0.95, edgecolor="k")
        ax.bar(e, -0.8 * charge[k], color="tab:orange", width=0.7)
        ax.set_yticks([])
        ax.set_ylabel(f"t{k}", rotation=0, labelpad=12, fontsize=8)
    axes[-1].set_xticks(e, [f"{'123'[i % 3]}" for i in e], fontsize=7)
    axes[-1].set_xlabel("gate electrode phase (wells drawn downward)")
    axes[0].set_title("three-phase clocking moves the packet along the register")
    return fig


def ccd_transfer(charge, cte: float = 1.0, steps=(0, 1, 2, 4)):
    """Fig. 2.23: a line-transfer CCD read out: the wells after k parallel clocks and the
    output stream so far.

    Ballard & Brown §2.3.1, Fig. 2.23.
    """
    snaps = solid_state.ccd_snapshots(charge, cte)
    steps = [s for s in steps if s < len(snaps)]
    fig, axes = subplots(1, len(steps) + 1, size=(2.6 * (len(steps) + 1), 2.9))
    vmax = float(np.max(charge))
    for ax, k in zip(axes, steps):
        ax.imshow(snaps[k]["array"], cmap="gray", vmin=0, vmax=vmax)
        ax.set_title(f"after {k} line(s) read", fontsize=9)
        ax.set_axis_off()
    stream = snaps[-1]["stream"]
    axes[-1].plot(stream, lw=0.8)
    axes[-1].set_title("output stream (raster order)", fontsize=9)
    axes[-1].set_xlabel("sample")
    return fig


def cid_array(charge, rows, cols, ax=None):
    """Fig. 2.24: a CID as an X-Y addressed array; the sites read are circled and numbered in
    the (arbitrary) order they were read.

    Ballard & Brown §2.3.1, Fig. 2.24.
    """
    q = v.as_image(charge, "charge")
    values = solid_state.cid_read(q, rows, cols)
    fig, ax = (subplots(size=(4.5, 4.2)) if ax is None else (ax.figure, ax))
    ax.imshow(q, cmap="gray")
    for i in range(q.shape[0]):
        ax.axhline(i, color="tab:blue", lw=0.4)
    for j in range(q.shape[1]):
        ax.axvline(j, color="tab:green", lw=0.4)
    for k, (r, c) in enumerate(zip(np.atleast_1d(rows), np.atleast_1d(cols))):
        ax.add_patch(Circle((c, r), 0.45, fc="none", ec="tab:red", lw=1.5))
        ax.text(c, r, str(k + 1), color="tab:red", ha="center", va="center", fontsize=8)
    ax.set_title(f"X-Y addressed reads: {np.round(values, 1).tolist()[:4]}...", fontsize=9)
    ax.set_xlabel("column address (X)")
    ax.set_ylabel("row address (Y)")
    return fig

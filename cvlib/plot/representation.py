"""Figures for the levels of representation of Ballard & Brown §1.3 (Figs. 1.4 and 1.5)."""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyBboxPatch

from . import draw_labels, image, subplots


def four_levels(rep):
    """Fig. 1.4: (a) iconic, (b) segmented (regions over the edge map), (c) geometric
    (the fitted circles alone), (d) relational (the 'left_of' and 'above' graph)."""
    fig, axes = subplots(2, 2, size=(10, 8.4))
    img = rep["iconic"]
    image(img, axes[0, 0], title="(a) iconic: grey levels")
    image(rep["edges"], axes[0, 1], title="(b) segmented: regions over the edge map")
    draw_labels(axes[0, 1], rep["segmented"], alpha=0.5)
    ax = axes[1, 0]
    ax.set_title("(c) geometric: a circle per region")
    for s in rep["geometric"]:
        r, c = s["centroid"]
        ax.add_patch(Circle((c, r), s["radius"], fill=False, linewidth=1.5))
        ax.plot(c, r, "k+", markersize=5)
    ax.set_xlim(0, img.shape[1])
    ax.set_ylim(img.shape[0], 0)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax = axes[1, 1]
    ax.set_title("(d) relational: left_of (blue), above (red)")
    where = {s["label"]: s["centroid"] for s in rep["geometric"]}
    colours = {"left_of": "tab:blue", "above": "tab:red"}
    for a, rel, b in rep["relational"]:
        if rel in colours:
            (ra, ca), (rb, cb) = where[a], where[b]
            ax.annotate("", xy=(cb, rb), xytext=(ca, ra),
                        arrowprops=dict(arrowstyle="->", color=colours[rel], lw=0.8,
                                        shrinkA=7, shrinkB=7))
    for lab, (r, c) in where.items():
        ax.text(c, r, str(lab), ha="center", va="center", fontsize=7,
                bbox=dict(boxstyle="circle,pad=0.2", fc="white", ec="0.3"))
    ax.set_xlim(0, img.shape[1])
    ax.set_ylim(img.shape[0], 0)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return fig


LEVELS = ("generalized images", "segmented images", "geometric structures",
          "relational structures")


def knowledge_base(sizes=None):
    """Fig. 1.5: the four representational categories between the image and the world
    knowledge, data flowing up and control flowing down; analogical vs propositional.

    `sizes`, if given (from :func:`cvlib.representation.level_sizes`), annotates each box with
    how many elements that level holds for a real image."""
    fig = Figure(figsize=(8.5, 6), layout="constrained")
    ax = fig.add_subplot()
    ax.set_xlim(0, 10)
    ax.set_ylim(-0.6, 9.4)
    ax.set_axis_off()
    counts = list(sizes.items()) if sizes else [None] * 4
    for k, name in enumerate(LEVELS):
        y = 1.5 + 1.8 * k
        ax.add_patch(FancyBboxPatch((1.0, y), 4.2, 1.1, boxstyle="round,pad=0.08",
                                    fc=("#dbe8f5" if k < 3 else "#f5e3d0"), ec="0.2"))
        ax.text(3.1, y + 0.72, name, ha="center", va="center", fontsize=11)
        if counts[k]:
            ax.text(3.1, y + 0.3, f"{counts[k][1]:,} {counts[k][0].split('(')[1][:-1]}",
                    ha="center", va="center", fontsize=9, color="0.3")
        if k < 3:
            ax.annotate("", xy=(2.4, y + 1.75), xytext=(2.4, y + 1.15),
                        arrowprops=dict(arrowstyle="->", color="tab:green", lw=2))
            ax.annotate("", xy=(3.8, y + 1.15), xytext=(3.8, y + 1.75),
                        arrowprops=dict(arrowstyle="->", color="tab:purple", lw=2))
    ax.add_patch(FancyBboxPatch((1.0, -0.3), 4.2, 0.9, boxstyle="round,pad=0.08", fc="0.9",
                                ec="0.2"))
    ax.text(3.1, 0.15, "input: the image (the sensor's array)", ha="center", va="center")
    ax.annotate("", xy=(2.4, 1.45), xytext=(2.4, 0.65),
                arrowprops=dict(arrowstyle="->", color="tab:green", lw=2))
    ax.text(1.9, 8.95, "data flow up", color="tab:green", ha="center", fontsize=9)
    ax.text(4.3, 8.95, "control flows down", color="tab:purple", ha="center", fontsize=9)
    ax.add_patch(FancyBboxPatch((6.6, 1.5), 2.9, 7.0, boxstyle="round,pad=0.1", fc="#eeeeee",
                                ec="0.2"))
    ax.text(8.05, 5.0, "knowledge base:\nmodels of the world,\nof objects, of imaging,\n"
            "goals and plans", ha="center", va="center", fontsize=10)
    for k in range(4):
        ax.annotate("", xy=(6.55, 2.05 + 1.8 * k), xytext=(5.35, 2.05 + 1.8 * k),
                    arrowprops=dict(arrowstyle="<->", color="0.4"))
    ax.plot([0.55, 0.55], [1.45, 6.9], color="k", lw=1.5)
    ax.text(0.35, 4.2, "analogical", rotation=90, ha="center", va="center", fontsize=10)
    ax.plot([0.55, 0.55], [6.95, 8.7], color="tab:brown", lw=1.5)
    ax.text(0.35, 7.8, "analogical +\npropositional", rotation=90, ha="center", va="center",
            fontsize=8, color="tab:brown")
    return fig

"""Figures for the knowledge-guided searches of Ballard & Brown §1.1 (Figs. 1.1 and 1.2)."""
from __future__ import annotations

import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Ellipse, Patch

from . import draw_boxes, draw_contours, image, subplots

MAP_COLOURS = ListedColormap(["#2b5d8a", "#7a9a5a", "#d9c27a"])  # water, land, dock
MAP_NAMES = ("water", "land", "dock")


def label_map(labels, ax=None, title=None, legend=True):
    """A land/water/dock map in fixed colours, with a legend."""
    fig, ax = (subplots() if ax is None else (ax.figure, ax))
    ax.imshow(np.asarray(labels), cmap=MAP_COLOURS, vmin=0, vmax=2, interpolation="nearest")
    ax.set_axis_off()
    if title:
        ax.set_title(title)
    if legend:
        ax.legend(handles=[Patch(color=MAP_COLOURS(k), label=n) for k, n in enumerate(MAP_NAMES)],
                  loc="lower right", fontsize=7, framealpha=0.8)
    return fig


def harbour(scene, registration, ships, crop=None):
    """Fig. 1.1: (a) photograph, (b) map, (c) dock area with the search band, (d) registered
    map over the photograph with the ships found (moored: orange, under way: cyan)."""
    from cvlib.guided_search import attention
    fig, axes = subplots(2, 2, size=(10, 7.6))
    img = scene["image"]
    image(img, axes[0, 0], title="(a) the photograph")
    label_map(scene["map_labels"], axes[0, 1], title="(b) the map (its own frame)")
    look = attention(registration["labels"])
    if crop is None:
        rows = np.nonzero(look["docks"].any(axis=1))[0]
        cols = np.nonzero(look["docks"].any(axis=0))[0]
        crop = (slice(max(rows[0] - 10, 0), rows[-1] + 10), slice(max(cols[0] - 30, 0), cols[-1] + 10))
    image(img[crop], axes[1, 0], title="(c) the dock area; search band in yellow")
    draw_contours(axes[1, 0], look["docks"][crop], color="yellow", linewidth=1)
    image(img, axes[1, 1], title="(d) registered map and the ships found")
    draw_contours(axes[1, 1], registration["labels"] == 1, color="#9fd36b", linewidth=1)
    draw_contours(axes[1, 1], registration["labels"] == 2, color="#f2d16b", linewidth=1)
    for s in ships:
        r0, c0, r1, c1 = s["bbox"]
        draw_boxes(axes[1, 1], [(r0 - 2, c0 - 2, r1 + 2, c1 + 2)],
                   color="tab:orange" if s["moored"] else "cyan")
    return fig


def _ellipse_patch(e, **kwargs):
    (r, c), (a, b) = e["centre"], e["semi_axes"]
    return Ellipse((c, r), 2 * a, 2 * b, angle=np.degrees(e["angle"]), fill=False, **kwargs)


def ct_search(slice_image, model_outline, result, model=None):
    """Fig. 1.2: (a) the slice, (b) the prototype kidney and the model's constraints,
    (c) candidates with fitted ellipses (green accepted, red rejected, with the reason),
    (d) the kidneys and spinal canal found."""
    from cvlib.guided_search import KIDNEY_MODEL
    m = dict(KIDNEY_MODEL, **(model or {}))
    fig, axes = subplots(2, 2, size=(9, 9))
    image(slice_image, axes[0, 0], title="(a) one reconstructed slice")
    ax = axes[0, 1]
    ax.set_title("(b) prototype kidney model")
    ax.add_patch(_ellipse_patch(model_outline, color="k", linewidth=2))
    (r, c), (a, b) = model_outline["centre"], model_outline["semi_axes"]
    ax.set_xlim(c - 2 * a, c + 2 * a)
    ax.set_ylim(r + 2 * a, r - 2 * a)
    ax.set_aspect("equal")
    t = model_outline["angle"]
    ax.annotate("", xy=(c + a * np.cos(t), r + a * np.sin(t)), xytext=(c, r),
                arrowprops=dict(arrowstyle="->"))
    ax.annotate("", xy=(c - b * np.sin(t), r + b * np.cos(t)), xytext=(c, r),
                arrowprops=dict(arrowstyle="->"))
    ax.text(c - 1.9 * a, r + 1.9 * a,
            f"semi-axes {m['major'][0]:g}-{m['major'][1]:g} x {m['minor'][0]:g}-{m['minor'][1]:g} px\n"
            f"elongation >= {m['min_elongation']:g}, density {m['density'][0]:g}-{m['density'][1]:g}\n"
            f"{m['lateral'][0]:g}-{m['lateral'][1]:g} px beside the spine, level with it",
            fontsize=8, va="bottom")
    ax.set_xticks([])
    ax.set_yticks([])
    image(slice_image, axes[1, 0], title="(c) candidates fitted with ellipses")
    for e in result["candidates"]:
        ok = e["reason"] == "accepted"
        axes[1, 0].add_patch(_ellipse_patch(e, color="lime" if ok else "red", linewidth=1.5))
        if not ok:
            axes[1, 0].text(e["centre"][1], e["centre"][0] - e["semi_axes"][0] - 3, e["reason"],
                            color="red", fontsize=7, ha="center")
    image(slice_image, axes[1, 1], title="(d) kidney and spinal-canal instances")
    for e in result["kidneys"]:
        axes[1, 1].add_patch(_ellipse_patch(e, color="lime", linewidth=2))
    if result["spinal_canal"] is not None:
        axes[1, 1].add_patch(_ellipse_patch(result["spinal_canal"], color="magenta", linewidth=2))
    return fig

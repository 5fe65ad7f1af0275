"""Explorer for §1.1: how much does the map help the ship search?"""
from __future__ import annotations


def ship_search(scene=None):
    """Sliders for the brightness excess a hull needs and the dock band; a switch for the map.

    With the map, the search is confined to water and the buildings on land are never looked
    at; without it, every bright elongated blob is a "ship". The title counts hits and false
    alarms against the scene's ground truth. Ballard & Brown §1.1, Fig. 1.1.
    """
    import ipywidgets as w

    from cvlib import data, guided_search as gs
    from cvlib.explore import interact
    from cvlib.plot import draw_boxes, image

    scene = data.harbour_scene() if scene is None else scene
    registered = gs.register_map(scene["image"], scene["map_labels"])["labels"]

    def plot(excess, band, use_map):
        ships = gs.find_ships(scene["image"], registered if use_map else None,
                              band=band, excess=excess)
        score = gs.score_detections(ships, scene["ships"])
        fig = image(scene["image"], title=f"{len(score['matched'])} of {len(scene['ships'])} "
                    f"ships found, {len(score['false'])} false alarms")
        fig.set_size_inches(6.4, 5)
        for s in ships:
            draw_boxes(fig.axes[0], [s["bbox"]], color="tab:orange" if s["moored"] else "cyan")
        return fig

    return interact(
        plot,
        excess=w.FloatSlider(value=80, min=10, max=160, step=5, description="excess"),
        band=w.FloatSlider(value=15, min=2, max=40, step=1, description="dock band"),
        use_map=w.Checkbox(value=True, description="use the map"))

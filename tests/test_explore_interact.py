"""cvlib.explore.interact: in-place updates, the live view's resolution, the kept layout and the
cache of rendered steps; cvlib.explore.show_images against the arrays it was given."""
import io

import numpy as np
import pytest

ipywidgets = pytest.importorskip("ipywidgets")
from PIL import Image as PILImage  # noqa: E402

import cvlib.explore as explore  # noqa: E402
from cvlib.plot import images, subplots  # noqa: E402


SHOWN = []


@pytest.fixture(autouse=True)
def _capture(monkeypatch):
    """What the live view displays (outside a kernel an Output widget captures nothing)."""
    import IPython.display
    SHOWN.clear()
    monkeypatch.setattr(IPython.display, "display", lambda x, *a, **k: SHOWN.append(x))


def _shown(box):
    """The PNG bytes the live view shows now."""
    return SHOWN[-1].data


def _size(png: bytes):
    return PILImage.open(io.BytesIO(png)).size


def test_a_plot_that_takes_fig_gets_its_last_figure_back():
    seen = []

    def plot(k, fig=None):
        seen.append(fig)
        if fig is None:
            fig, ax = subplots(size=(3, 2))
            ax.plot([0, 1], [0, k])
        fig.axes[0].lines[0].set_ydata([0, k])
        return fig

    box = explore.interact(plot, k=ipywidgets.IntSlider(value=1, min=0, max=5))
    box.children[0].children[0].value = 2
    box.children[0].children[0].value = 3
    assert seen[0] is None
    assert seen[1] is not None and seen[2] is seen[1]        # the same Figure, updated
    assert list(seen[2].axes[0].lines[0].get_ydata()) == [0, 3]


def test_revisited_values_come_from_the_cache_until_it_is_cleared():
    calls = []

    def plot(k):
        calls.append(k)
        fig, ax = subplots(size=(2, 2))
        ax.plot([0, 1], [0, k])
        return fig

    box = explore.interact(plot, k=ipywidgets.IntSlider(value=1, min=0, max=5))
    slider = box.children[0].children[0]
    first = _shown(box)
    slider.value = 4
    slider.value = 1                                          # shown before: not drawn again
    assert calls == [1, 4]
    assert _shown(box) == first
    box.cache_clear()
    slider.value = 4
    assert calls == [1, 4, 4]


def test_the_live_view_is_drawn_at_the_live_resolution_and_the_stored_figure_at_its_own():
    def plot(k):
        fig, ax = subplots(size=(4, 2), layout=None)
        ax.set_axis_off()
        ax.imshow(np.eye(4) * k)
        fig.subplots_adjust(0, 0, 1, 1)
        return fig

    box = explore.interact(plot, k=ipywidgets.IntSlider(value=1, min=1, max=5))
    import base64
    stored = _size(base64.b64decode(box._default_png))
    live = _size(_shown(box))
    # the stored one is cropped to its drawn content (the image, 2 x 2 in of a 4 x 2 in
    # figure) plus the 0.1 in pad, at 100 dpi; the live one to the same box at LIVE_DPI
    assert stored == (220, 220)
    assert abs(live[0] - 2.2 * explore.LIVE_DPI) <= 1 and abs(live[1] - 2.2 * explore.LIVE_DPI) <= 1


def test_later_figures_keep_the_layout_of_the_first():
    figs = []

    def plot(title):
        fig, axes = subplots(1, 2, size=(6, 3))
        axes[0].plot([0, 1], [0, 1])
        axes[1].set_title(title)
        figs.append(fig)
        return fig

    box = explore.interact(plot, title=ipywidgets.Dropdown(options=["a", "a much longer title"]))
    box.children[0].children[0].value = "a much longer title"
    first, second = figs
    assert second.get_layout_engine() is None                 # not laid out again
    for a, b in zip(first.axes, second.axes):
        assert np.allclose(a.get_position(original=True).bounds,
                           b.get_position(original=True).bounds)
    # and the first layout is constrained layout's own: not matplotlib's default subplot box
    default = subplots(1, 2, size=(6, 3), layout=None)[0].axes[0].get_position().bounds
    assert not np.allclose(first.axes[0].get_position(original=True).bounds, default)


def test_rebuild_every_step_draws_a_new_figure_at_full_resolution(monkeypatch):
    calls = []

    def plot(k, fig=None):
        calls.append(fig)
        f, ax = subplots(size=(2, 2), layout=None)
        ax.imshow(np.eye(3) * k)
        return f

    box = explore.interact(plot, k=ipywidgets.IntSlider(value=1, min=1, max=5))
    monkeypatch.setattr(explore, "REBUILD_EVERY_STEP", True)
    slider = box.children[0].children[0]
    slider.value = 2
    slider.value = 1                                          # not from the cache either
    assert calls[1:] == [None, None]
    import base64
    assert _size(_shown(box)) == _size(base64.b64decode(box._default_png))


def test_show_images_updates_the_panels_with_the_new_arrays():
    rng = np.random.default_rng(1)
    a, b = rng.uniform(0, 3, (8, 8)), rng.uniform(-2, 9, (8, 12))
    fig = explore.show_images(None, [a, b > 4], ["a", "mask"])
    c, d = rng.uniform(5, 7, (8, 8)), rng.uniform(size=(8, 12)) > 0.5
    same = explore.show_images(fig, [c, d], ["c", "new mask"])
    assert same is fig
    panels = [ax for ax in fig.axes if ax.images]
    assert np.array_equal(panels[0].images[0].get_array(), c)
    assert panels[0].images[0].get_clim() == (c.min(), c.max())    # follows the new data
    assert np.array_equal(panels[1].images[0].get_array(), d.astype(np.uint8))
    assert panels[1].images[0].get_clim() == (0, 1)
    assert [ax.get_title() for ax in panels] == ["c", "new mask"]
    # a new shape gets the extent cvlib.plot.image gives it
    e = rng.uniform(size=(5, 7))
    explore.show_images(fig, [e, d], ["e", "m"])
    assert panels[0].images[0].get_extent() == pytest.approx((-0.5, 6.5, 4.5, -0.5))
    # a different number of panels: a new figure, as cvlib.plot.images draws it
    other = explore.show_images(fig, [a], ["one"])
    assert other is not fig and len([ax for ax in other.axes if ax.images]) == 1
    ref = images([a], ["one"])
    assert len(ref.axes) == len(other.axes)


def test_the_explorers_std_predicate_merges_as_h_std_does():
    # the summarised union test (count, sum, sum of squares) against H_std's own, which
    # visits the union's pixels: the same partition on a smoothed real image and on noise
    from scipy import ndimage as ndi

    from cvlib import data, regions
    from cvlib.explore.split_merge import _std_summarised

    cam = ndi.uniform_filter(data.camera().astype(float), 4)[::8, ::8][:32, :32]
    noise = np.random.default_rng(3).normal(100, 12, (24, 24))
    for f, T in ((cam, 16.0), (noise, 40.0)):
        fast = regions.split_and_merge(f, H=_std_summarised(T), start_level=8)
        slow = regions.split_and_merge(f, H=regions.H_std(T / 4), start_level=8)
        assert fast.max() > 1
        assert np.array_equal(fast, slow)

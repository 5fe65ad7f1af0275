"""cvlib.plot: helpers draw what they are given, in (row, col) order, and return the Figure."""
import numpy as np
import pytest
from matplotlib.figure import Figure

from cvlib import plot


@pytest.fixture
def img():
    return np.arange(30.0).reshape(5, 6)


def test_image_returns_figure_and_draws_the_data(img):
    fig = plot.image(img, title="t", colorbar=True)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    assert np.array_equal(ax.images[0].get_array(), img)
    assert ax.get_title() == "t" and len(fig.axes) == 2  # the colour bar is an axes


def test_image_draws_on_given_axes(img):
    fig, ax = plot.subplots(1, 2)
    out = plot.image(img, ax[1])
    assert out is fig and len(ax[1].images) == 1 and len(ax[0].images) == 0


def test_images_grid_and_titles(img):
    fig = plot.images({"a": img, "b": img.T, "c": img > 10}, ncols=2)
    titled = [a.get_title() for a in fig.axes if a.images]
    assert titled == ["a", "b", "c"] and len(fig.axes) == 4
    with pytest.raises(ValueError, match="`titles` must have one entry per image"):
        plot.images([img, img], titles=["only one"])
    with pytest.raises(ValueError, match="at least one image"):
        plot.images([])


def test_overlay_swaps_row_col_to_x_y(img):
    fig = plot.overlay(img, points=[[1, 4]], segments=[[[0, 0], [4, 5]]])
    ax = fig.axes[0]
    assert np.allclose(ax.collections[0].get_offsets(), [[4, 1]])  # x = col, y = row
    x, y = ax.lines[0].get_data()
    assert list(x) == [0, 5] and list(y) == [0, 4]


def test_overlay_bad_shapes_are_named(img):
    with pytest.raises(ValueError, match=r"`segments` must have shape \(K, 2, 2\)"):
        plot.overlay(img, segments=np.zeros((1, 3, 2)))
    with pytest.raises(ValueError, match=r"`img` must be \(M, N\) or \(M, N, 3\|4\)"):
        plot.image(np.zeros((4, 4, 5)))


def test_compare_shows_the_difference(img):
    fig = plot.compare(img, img + 1, ("x", "y"))
    diff = fig.axes[2].images[0].get_array()
    assert np.allclose(diff, -1)
    with pytest.raises(ValueError, match="same shape"):
        plot.compare(img, img.T)


def test_surface_and_curves(img):
    fig = plot.surface(img, inset=img)
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    fig = plot.curves([0, 1, 2], {"a": [1, 2, 3], "b": [3, 2, 1]}, xlabel="x")
    assert [l.get_label() for l in fig.axes[0].lines] == ["a", "b"]
    with pytest.raises(ValueError, match="same shape"):
        plot.curves([0, 1], {"a": [1, 2, 3]})


def test_table_text_and_markdown():
    t = plot.table([["a", 1.23456], ["b|c", 2]], ["name", "value"], caption="T")
    text = repr(t)
    assert text.splitlines()[0] == "T" and "1.235" in text
    assert "b\\|c" in t._repr_markdown_()
    with pytest.raises(ValueError, match="row 0 of `rows` has 1 cells"):
        plot.table([["a"]], ["x", "y"])


def test_source_steps_skips_docstring_and_argument_checks():
    import inspect

    import cvlib
    full = inspect.getsource(cvlib.edges.relax)
    shown = cvlib.plot.source(cvlib.edges.relax, steps=True).code
    assert shown.startswith("def relax(")
    assert '"""' not in shown and "v.integer(n_iter" in full and "v.integer(n_iter" not in shown
    assert shown.rstrip().endswith(full.rstrip().splitlines()[-1].strip())   # the body runs to the end


def test_source_steps_needs_a_step_comment():
    def plain(x):
        return x
    with pytest.raises(ValueError, match="Step"):
        plot.source(plain, steps=True)

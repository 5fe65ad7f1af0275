"""Explorers that update their figure in place: after a step, the figure shows what a figure
drawn afresh for the same control values shows (the same arrays in every image, the same
titles, the same marks), so the speed-up changes nothing the reader sees."""
import numpy as np
import pytest

ipywidgets = pytest.importorskip("ipywidgets")

import cvlib  # noqa: E402
import cvlib.explore as explore  # noqa: E402


def _captured(monkeypatch, module, build):
    """The (plot, controls) an explorer hands to interact, without drawing anything."""
    seen = {}

    def fake(plot, **controls):
        seen.update(plot=plot, controls=controls)

    monkeypatch.setattr(explore, "interact", fake)
    if hasattr(module, "interact"):
        monkeypatch.setattr(module, "interact", fake)
    build()
    return seen["plot"], {k: c.value for k, c in seen["controls"].items()}


def _content(fig):
    """What a figure shows: per axes, its images' arrays, title, line and marker data."""
    out = []
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            continue
        out.append(dict(images=[np.asarray(im.get_array(), float) for im in ax.images],
                        clims=[tuple(np.round(im.get_clim(), 9)) for im in ax.images],
                        title=ax.get_title(), lines=[np.asarray(l.get_xydata(), float)
                                                     for l in ax.lines],
                        offsets=[np.asarray(c.get_offsets(), float) for c in ax.collections
                                 if len(c.get_offsets())],
                        segments=[np.concatenate(c.get_segments()) for c in ax.collections
                                  if hasattr(c, "get_segments") and len(c.get_segments())],
                        texts=[t.get_text() for t in ax.texts]))
    return out, fig._suptitle.get_text() if fig._suptitle else ""


def _same(a, b):
    (axa, supa), (axb, supb) = a, b
    assert supa == supb and len(axa) == len(axb)
    for x, y in zip(axa, axb):
        assert x["title"] == y["title"] and x["texts"] == y["texts"] and x["clims"] == y["clims"]
        for key in ("images", "lines", "offsets", "segments"):
            assert len(x[key]) == len(y[key]), key
            for p, q in zip(x[key], y[key]):
                np.testing.assert_allclose(p, q, rtol=1e-12, atol=1e-12, equal_nan=True)


CASES = {
    "threshold.chow_kaneko": (lambda: explore.threshold.chow_kaneko(
        cvlib.data.ramp_disks(seed=0)["image"], cvlib.data.ramp_disks(seed=0)["mask"]),
        [dict(overlap=0.75), dict(block=48, interp="block")]),
    "matching.template_matching": (lambda: explore.matching.template_matching(downsample=4),
                                   [dict(row=20, size=15, noise=10.0), dict(gain_ramp=0.4)]),
    "histograms.equalization": (lambda: explore.histograms.equalization(),
                                [dict(levels=16), dict(image="coins", method="opencv")]),
    "color.transforms": (lambda: explore.color.transforms(cvlib.data.astronaut()[::8, ::8] / 255),
                         [dict(space="YIQ"), dict(space="opponent (rg)")]),
    "grammars.array_grammar_steps": (lambda: explore.grammars.array_grammar_steps(),
                                     [dict(steps=9, seed_row=3), dict(mode="sequential")]),
    "melting.melting": (lambda: explore.melting.melting(
        np.round(cvlib.data.camera()[::8, ::8] / 32.0)), [dict(T2=0.3), dict(T1=1.0, T3=0.5)]),
    "hough.circle_radii": (lambda: explore.hough.circle_radii(cvlib.data.coins()[::2, ::2]
                                                              .astype(float)),
                           [dict(frac=0.5), dict(radii=(8, 16))]),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_step_in_place_shows_what_a_fresh_figure_shows(monkeypatch, name):
    topic = name.split(".")[0]
    module = getattr(explore, topic)
    build, steps = CASES[name]
    plot, values = _captured(monkeypatch, module, build)
    fig = plot(fig=None, **values)
    for change in steps:
        values = {**values, **change}
        kept = plot(fig=fig, **values)
        assert kept is fig                                   # the same Figure, updated
        _same(_content(kept), _content(plot(fig=None, **values)))

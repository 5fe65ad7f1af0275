"""tools/build_site.py's notebook handling, without a browser: anchors, alt texts, links.

The browser tests (test_site.py) check the built site as a visitor sees it; these pin the
rewriting that makes it so, on a small notebook made here, so a regression names its cause.
"""
from __future__ import annotations

import base64
import io
import json
import sys

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

from .browser_env import OUTPUT, ROOT

sys.path.insert(0, str(ROOT / "tools"))
import build_site as bs  # noqa: E402


def _png() -> str:
    from PIL import Image
    buf = io.BytesIO()
    Image.new("RGB", (40, 20), (200, 10, 10)).save(buf, format="PNG")
    return base64.b64encode(buf.getvalue()).decode()


@pytest.fixture
def notebook():
    """A chapter-like notebook inside the project (build_site names notebooks by their path)."""
    nb = new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    image = new_output("display_data", data={"image/png": _png(), "text/plain": "<Figure>"})
    nb.cells = [
        new_markdown_cell("# Chapter 9 — A test\n\nSee [the next one](ch09_2_other.ipynb)."),
        new_markdown_cell("## 9.1 First section\n\nText."),
        new_markdown_cell("### Figure 9.1 — Red box\n\nA red *box*, $40 \\times 20$ pixels."),
        new_code_cell("cvlib.plot.image(red)", metadata={"tags": ["fig-9.1"]}, outputs=[image]),
        new_code_cell("cvlib.plot.table(rows)", metadata={"tags": ["table-9.1"]},
                      outputs=[new_output("execute_result", data={"text/plain": "t"},
                                          execution_count=1)]),
        new_code_cell("cvlib.explore.thing()", metadata={"tags": ["nbval-ignore-output"]},
                      outputs=[new_output("display_data", data={
                          bs.EXPLORER_MIME: {"model_id": "x"}, "text/plain": "VBox()",
                          "image/png": image["data"]["image/png"]})]),
    ]
    folder = OUTPUT / "build-site-unit"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "ch09_1_test.ipynb"
    nbformat.write(nb, path)
    yield path
    path.unlink()


def test_heading_items_reads_the_items_a_heading_names():
    assert bs.heading_items("### Figure 3.22 — Edge relaxation") == ["fig-3.22"]
    assert bs.heading_items("### Figures 2.3 and 2.4 — Two views") == ["fig-2.3", "fig-2.4"]
    assert bs.heading_items("### Table 3.1 — Updates") == ["table-3.1"]
    assert bs.heading_items("### Algorithm 4.1 — Hough") == ["alg-4.1"]
    assert bs.heading_items("## 3.2 Filtering the image") == []
    assert bs.heading_items("Figure 1.1 in a sentence") == []


def test_plain_strips_markdown_and_math_for_alt_text():
    text = "A **bold** [link](x.ipynb), `code` and $f(x, y)$ with \\(\\mathrm{d}x\\)."
    assert bs.plain(text) == "A bold link, code and f(x, y) with dx."


def test_reading_a_notebook_finds_its_title_sections_items_and_captions(notebook):
    info = bs.read_notebook(notebook)
    assert info.title == "Chapter 9 — A test"
    assert info.sections == {"9.1": "First section"}
    assert info.items == {"fig-9.1": 3, "table-9.1": 4}
    assert info.captions["fig-9.1"] == "Figure 9.1 — Red box. A red box, 40 \\times 20 pixels."
    assert info.titles["fig-9.1"] == "Red box"
    assert "fig-9.1" in info.images and "table-9.1" not in info.images


def test_the_staged_notebook_has_anchors_alt_text_and_no_widget_outputs(notebook):
    info = bs.read_notebook(notebook)
    staged = json.loads(bs.staged_notebook(info, {"9.1": info.rel},
                                           {"fig-9.1": info.rel, "table-9.1": info.rel}))
    cells = staged["cells"]
    sources = ["".join(c["source"]) for c in cells]
    # targets on the line before the headings they name
    assert "(sec-9.1)=\n## 9.1 First section" in sources[1]
    assert sources[2].startswith("(fig-9.1)=\n### Figure 9.1")
    # the table has no heading above it: an anchor cell of its own, right before its cell
    table = next(i for i, c in enumerate(cells) if "table-9.1" in c["metadata"].get("tags", []))
    assert cells[table - 1]["cell_type"] == "markdown"
    assert sources[table - 1].startswith("(table-9.1)=")
    figure = next(c for c in cells if "fig-9.1" in c["metadata"].get("tags", []))
    assert figure["metadata"]["mystnb"]["image"]["alt"] == info.captions["fig-9.1"]
    explorer = next(c for c in cells if "nbval-ignore-output" in c["metadata"].get("tags", []))
    # the explorer's stored default figure stays, the widget view goes, a note follows
    assert [o["output_type"] for o in explorer["outputs"]] == ["display_data", "stream"]
    assert set(explorer["outputs"][0]["data"]) == {"image/png", "text/plain"}
    assert "JupyterLab" in explorer["outputs"][1]["text"]


def test_a_reduced_build_unlinks_the_notebooks_it_leaves_out(notebook):
    info = bs.read_notebook(notebook)
    left_out = {(notebook.parent / "ch09_2_other.ipynb").resolve()}
    staged = json.loads(bs.staged_notebook(info, {}, {}, left_out))
    first = "".join(staged["cells"][0]["source"])
    assert "See the next one." in first and "](" not in first
    kept = json.loads(bs.staged_notebook(info, {}, {}))
    assert "[the next one](ch09_2_other.ipynb)" in "".join(kept["cells"][0]["source"])


def test_alt_texts_are_cut_at_a_sentence():
    long = "First sentence. " * 100
    short = bs._shorten(long, limit=100)
    assert len(short) <= 100 and short.endswith(".")
    assert bs._shorten("Short.") == "Short."

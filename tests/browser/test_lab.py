"""The book in JupyterLab, used as a student uses it (see conftest.py for the server and browser).

- One notebook of every chapter that has landed (the first ``book/chNN_*.ipynb``): cleared, run
  with Run > Run All Cells; no cell may show an error or stderr, every cell must run, and every
  cell that has a stored figure must show it as a loaded image (not as ``<Figure ...>`` text).
  A screenshot of the first figure goes to ``test-output/lab-<notebook>.png``.
- An exercise notebook: its self-check ``cvlib.check("N.M")`` run on the stub must say it fails.
- Interactive explorers: in each of those notebooks that has one, moving the first explorer's
  slider must redraw the figure it drives (the image's src must change).
- The front page (book/index.ipynb, where `make lab` lands): every chapter notebook is a link,
  and a click opens it in a Lab tab.
- The harness itself, on ``fixtures/harness.ipynb``: it must see a figure, an explorer, an error
  and the cells an error leaves unexecuted, so the checks above can fail.

Notebooks are found by glob, so new chapters are tested as they land.
"""
from __future__ import annotations

import re
import time
import urllib.parse
from pathlib import Path

import pytest

from . import labpage as lp
from .browser_env import OUTPUT, ROOT, TIMINGS

FIXTURE = "tests/browser/fixtures/harness.ipynb"


def _chapter_notebooks() -> list[Path]:
    """The first notebook of every chapter in book/ (chNN_*.ipynb, in book order)."""
    first = {}
    for path in sorted((ROOT / "book").glob("ch[0-9][0-9]_*.ipynb")):
        first.setdefault(path.name[:4], path)
    return list(first.values())


def _cells_with(path: Path, test) -> list[int]:
    return [i for i, c in enumerate(lp.stored_cells(path)) if c["type"] == "code" and test(c)]


def _is_explorer(cell) -> bool:
    return "nbval-ignore-output" in cell["tags"] and "cvlib.explore." in cell["source"]


def _explorer_notebook() -> tuple[Path, int] | None:
    for path in sorted((ROOT / "book").glob("ch[0-9][0-9]_*.ipynb")):
        found = _cells_with(path, _is_explorer)
        if found:
            return path, found[0]
    return None


def _exercise_notebook() -> tuple[Path, int, str] | None:
    """The first exercise notebook with a self-check cell: (path, cell index, exercise)."""
    for path in sorted((ROOT / "exercises").glob("ch[0-9][0-9].ipynb")):
        for i in _cells_with(path, lambda c: "cvlib.check(" in c["source"]):
            m = re.search(r"""cvlib\.check\(\s*["'](\d+\.\d+)["']""",
                          lp.stored_cells(path)[i]["source"])
            if m:
                return path, i, m.group(1)
    return None


def _rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def _screenshot(page, name: str, cell_index: int | None) -> Path:
    if cell_index is not None:
        lp.scroll_to_cell(page, cell_index)
    OUTPUT.mkdir(exist_ok=True)
    shot = OUTPUT / f"lab-{name}.png"
    page.screenshot(path=str(shot))
    return shot


def _move_first_slider(page, explorer) -> str:
    """Move the explorer's first slider as a person would: focus its handle and press End (or
    Home, if it is nearer the end), so the change is large enough to show; a mouse drag if
    the keys do nothing. Return the new value."""
    handle = explorer.locator(".noUi-handle").first
    handle.evaluate("e => e.scrollIntoView({block: 'center'})")
    page.wait_for_timeout(300)
    value = handle.get_attribute("aria-valuenow")
    low, top = (float(handle.get_attribute(a)) for a in ("aria-valuemin", "aria-valuemax"))
    key = "Home" if float(value) > (low + top) / 2 else "End"
    handle.focus()
    page.keyboard.press(key)
    changed = "([h, v]) => h.getAttribute('aria-valuenow') !== v"
    try:
        page.wait_for_function(changed, arg=[handle.element_handle(), value], timeout=5_000)
    except Exception:  # noqa: BLE001 - the keys did nothing: drag the handle instead
        box, hb = explorer.locator(".noUi-base").first.bounding_box(), handle.bounding_box()
        x0, y = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
        dx = box["width"] / 2 * (-1 if key == "Home" else 1)
        page.mouse.move(x0, y)
        page.mouse.down()
        page.mouse.move(x0 + dx, y, steps=8)
        page.mouse.up()
        page.wait_for_function(changed, arg=[handle.element_handle(), value], timeout=10_000)
    return handle.get_attribute("aria-valuenow")


def _explorer_redraws(page, cell_index: int) -> None:
    cell = page.locator(".jp-Notebook .jp-Cell").nth(cell_index)
    explorer = cell.locator(".cvlib-explorer").first
    explorer.wait_for(timeout=30_000)
    image = explorer.locator(".widget-output img").first
    image.wait_for(timeout=60_000)
    before = image.get_attribute("src")
    value = _move_first_slider(page, explorer)
    page.wait_for_function(
        """([box, before]) => { const i = box.querySelector('.widget-output img');
               return i && i.complete && i.naturalWidth > 0
                      && i.getAttribute('src') !== before; }""",
        arg=[explorer.element_handle(), before], timeout=60_000, polling=250)
    assert explorer.locator(".widget-output img").count() == 1, "the explorer shows 2+ figures"
    assert value is not None


# --- the harness can fail ------------------------------------------------------------------

def test_the_harness_sees_figures_explorers_and_errors(lab, page):
    path = ROOT / FIXTURE
    lp.open_notebook(page, lab, FIXTURE)
    lp.clear_and_run_all(page)
    found = lp.problems(lp.cells(page), lp.stored_cells(path))
    assert len(found) == 2, found
    assert "cell 5" in found[0] and "ZeroDivisionError" in found[0], found
    assert "cell 6" in found[1] and "did not run" in found[1], found
    live = lp.cells(page)
    assert live[2]["images"] == [True], "the figure of cell 2 did not render as an image"
    _explorer_redraws(page, 3)
    # a figure shown as text is caught too: pretend the file had stored one more image
    stored = lp.stored_cells(path)
    stored[1]["images"] = 1
    assert any("cell 1" in p and "rendered as text" in p for p in lp.problems(live, stored))


# --- the book -------------------------------------------------------------------------------

FRONT_PAGE = ROOT / "book" / "index.ipynb"


@pytest.mark.skipif(not FRONT_PAGE.exists(), reason="no book/index.ipynb yet")
def test_the_front_page_links_open_the_chapter_notebooks_in_lab(lab, page, browser):
    """`make lab` lands on book/index.ipynb: every chapter notebook is a link there, and a
    click on one opens it in a Lab tab (not a download, not a new browser window)."""
    lp.open_notebook(page, lab, _rel(FRONT_PAGE))
    hrefs = page.locator(".jp-RenderedMarkdown a[href*='.ipynb']").evaluate_all(
        "els => els.map(a => a.getAttribute('href'))")
    linked = {urllib.parse.urlsplit(h).path.rsplit("/", 1)[-1] for h in hrefs}
    chapters = sorted((ROOT / "book").glob("ch[0-9][0-9]_*.ipynb"))
    assert [p.name for p in chapters if p.name not in linked] == []
    windows = len(browser.pages)
    target = chapters[-1]  # the newest chapter's last notebook
    page.locator(f".jp-RenderedMarkdown a[href*='/{target.name}']").first.click()
    page.wait_for_selector(f".lm-DockPanel-tabBar .lm-TabBar-tabLabel:text-is('{target.name}')",
                           timeout=30_000)
    page.wait_for_selector(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell", timeout=30_000)
    assert len(browser.pages) == windows, "the link opened another browser window"
    assert page.external() == [], f"Lab asked other hosts for {page.external()}"

CHAPTER_NBS = _chapter_notebooks()


@pytest.mark.skipif(not CHAPTER_NBS, reason="no chapter notebooks in book/ yet")
@pytest.mark.parametrize("path", CHAPTER_NBS, ids=lambda p: p.stem)
def test_chapter_notebook_runs_in_lab_and_shows_its_figures(lab, page, path):
    """...and, where it has explorers, moving the first one's slider redraws its figure (the
    notebook has run already, so this costs a second or two)."""
    stored = lp.stored_cells(path)
    figures = [i for i, c in enumerate(stored) if c["images"]]
    assert figures, f"{path.name} has no stored figure to look for"
    lp.open_notebook(page, lab, _rel(path))
    start = time.monotonic()
    lp.clear_and_run_all(page)
    TIMINGS[f"Run All Cells in Lab: {path.name}"] = time.monotonic() - start
    live = lp.cells(page)
    shot = _screenshot(page, path.stem, figures[0])
    assert lp.problems(live, stored) == [], f"see {shot}"
    assert not page.page_errors, page.page_errors
    assert page.external() == [], f"Lab asked other hosts for {page.external()}"
    explorers = _cells_with(path, _is_explorer)
    for i in explorers:
        SLIDER_WIDTHS.extend((path.name, i, w) for w in page.locator(".jp-Notebook .jp-Cell").nth(
            i).locator(".cvlib-explorer .noUi-base").evaluate_all(
            "els => els.map(e => e.getBoundingClientRect().width)"))
    if explorers:
        _explorer_redraws(page, explorers[0])
        _screenshot(page, f"explorer-{path.stem}", explorers[0])


SLIDER_WIDTHS: list = []  # (notebook, cell, track width in px) of every explorer slider seen
MIN_SLIDER_PX = 60


def test_explorer_sliders_are_wide_enough_to_drag():
    """Every slider of the explorers seen above has a track a person can drag (a row of many
    controls can squeeze a slider to nothing; the keyboard still moves it, a mouse cannot)."""
    if not SLIDER_WIDTHS:
        pytest.skip("no explorer was run above")
    narrow = [f"{nb} cell {i}: {w:.0f} px" for nb, i, w in SLIDER_WIDTHS if w < MIN_SLIDER_PX]
    assert narrow == [], "sliders too narrow to drag: " + ", ".join(narrow)


# When none of the chapter notebooks above has an explorer, try one from another notebook.
EXPLORER = None if any(_cells_with(p, _is_explorer) for p in CHAPTER_NBS) else \
    _explorer_notebook()


@pytest.mark.skipif(EXPLORER is None, reason="the chapter notebooks' explorers are tried above "
                                             "(or book/ has no explorer yet)")
def test_an_explorer_slider_redraws_its_figure(lab, page):
    path, index = EXPLORER
    lp.open_notebook(page, lab, _rel(path))
    lp.clear_and_run_all(page)
    assert lp.problems(lp.cells(page), lp.stored_cells(path)) == []
    _explorer_redraws(page, index)
    _screenshot(page, f"explorer-{path.stem}", index)


EXERCISE = _exercise_notebook()


@pytest.mark.skipif(EXERCISE is None, reason="no exercise notebook with a cvlib.check cell yet")
def test_an_exercise_self_check_reports_the_unsolved_stub(lab, page):
    path, index, exercise = EXERCISE
    stored = lp.stored_cells(path)
    first_code = next(i for i, c in enumerate(stored) if c["type"] == "code")
    lp.open_notebook(page, lab, _rel(path))
    lp.run_cell(page, first_code)  # the imports: %autoreload, cvlib, the student's chNN
    lp.run_cell(page, index)
    cell = lp.cells(page)[index]
    _screenshot(page, f"exercise-{path.stem}", index)
    assert cell["stderr"] == [], cell["stderr"]
    text = cell["text"]
    verdict = rf"Exercise {re.escape(exercise)}: 0/\d+ checks passed \(\d+ failed\)"
    assert re.search(verdict, text), text
    assert "✗" in text and "not implemented yet" in text, text

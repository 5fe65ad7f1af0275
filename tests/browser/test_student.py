"""What a self-learner and a student see in JupyterLab, beyond running the book:

- a Lab session with autosave on (every 10 s) that runs a cell and waits past autosave leaves
  ``git status`` as it was: the notebook is saved into the working copy (tools/lab.py), and
  that copy does hold the new cell;
- the progress view, ``cvlib.check("2")``, on a chapter module with Exercise 2.1 left undone
  and the rest solved, says exactly that, with coloured marks;
- after the module is broken (a syntax error), a self-check cell shows the short view alone
  (file, line, caret, what to do; no traceback, no autoreload report);
- after a kernel restart, the check cell alone runs (no NameError).

The student's files are written under test-output/ (git-ignored), beside a small notebook.
"""
from __future__ import annotations

import json
import re
import subprocess
import time
import urllib.request

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from . import labpage as lp
from .browser_env import LAB_COPY, OUTPUT, ROOT, TIMINGS

from student_files import mixed_chapter  # tests/student_files.py

# Lab's autosave interval here: long enough that one save has returned before the next starts
# on a loaded machine (Lab itself shows "File Changed" if a check overtakes a slow save).
AUTOSAVE_S = 10
AUTOSAVE_WAIT_S = 60
PROBE = "print('autosave probe', 6 * 7)"


def _git_status() -> str:
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=ROOT,
                          capture_output=True, text=True, check=True).stdout


def _settings(lab, plugin: str, values: dict) -> None:
    """Change a Lab setting the way the Settings editor does (its REST API)."""
    body = json.dumps({"raw": json.dumps(values)}).encode()
    req = urllib.request.Request(f"{lab.base}/lab/api/settings/{plugin}", data=body,
                                 method="PUT", headers={"Authorization": f"token {lab.token}",
                                                        "Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10):
        pass


@pytest.mark.skipif(not (ROOT / ".git").exists(), reason="not a git checkout")
def test_a_lab_session_with_autosave_leaves_git_status_unchanged(lab, page):
    notebook = ROOT / "book" / "index.ipynb"
    before, committed = _git_status(), notebook.read_bytes()
    _settings(lab, "@jupyterlab/docmanager-extension:plugin",
              {"autosave": True, "autosaveInterval": AUTOSAVE_S})
    try:
        lp.open_notebook(page, lab, "book/index.ipynb")
        last = page.locator(".jp-Notebook .jp-Cell").last
        last.locator(".jp-InputArea-editor").click()
        page.keyboard.press("Escape")
        page.keyboard.press("b")  # a new cell below, as a person adds one
        page.keyboard.press("Enter")
        page.keyboard.type(PROBE)
        page.keyboard.press("Shift+Enter")
        page.wait_for_function("() => document.body.innerText.includes('autosave probe 42')",
                               timeout=120_000)
        copy = LAB_COPY / "book" / "index.ipynb"
        # Autosave's timer is the browser's: headless Chromium may fire it late (and Lab
        # stretches the interval to 10x a slow save's time); after a while, save as a person
        # does (File > Save Notebook): either way the save goes through tools/lab.py's manager.
        deadline = time.monotonic() + AUTOSAVE_WAIT_S
        while not (copy.exists() and PROBE in copy.read_text()):
            if time.monotonic() > deadline:
                TIMINGS["autosave did not fire, saved with File > Save Notebook after"] = \
                    AUTOSAVE_WAIT_S
                lp.menu(page, "File", "Save Notebook")
                deadline = time.monotonic() + 120
                while not (copy.exists() and PROBE in copy.read_text()):
                    assert time.monotonic() < deadline, "File > Save did not save in 120 s"
                    time.sleep(0.5)
                break
            time.sleep(0.5)
        time.sleep(AUTOSAVE_S * 2)  # and a further autosave or two
        assert page.query_selector(".jp-Dialog") is None, page.inner_text(".jp-Dialog")
    finally:
        _settings(lab, "@jupyterlab/docmanager-extension:plugin", {"autosave": False})
    # Jupyter's "atomic" save rewrites the file in place (keeping a backup beside it), so a read
    # that meets a save in progress sees a partial file: read again until it parses.
    deadline = time.monotonic() + 30
    while True:
        try:
            saved = nbformat.read(copy, as_version=4)
            break
        except ValueError:  # nbformat.reader.NotJSONError is one
            assert time.monotonic() < deadline, "the working copy stayed unreadable for 30 s"
            time.sleep(0.5)
    assert any(PROBE in c.source for c in saved.cells), "the copy lacks the cell added"
    assert notebook.read_bytes() == committed, "Lab wrote into book/index.ipynb"
    assert _git_status() == before, "the Lab session changed what git sees"


@pytest.fixture
def student_folder():
    """test-output/lab-student: ch02.py (Exercise 2.1 undone, the rest solved) and a notebook
    that imports it as the exercise notebooks do, then checks the chapter and Exercise 2.1."""
    if not (ROOT / "solutions").is_dir():
        pytest.skip("needs solutions/ to make a partly solved chapter")
    folder = OUTPUT / "lab-student"
    folder.mkdir(parents=True, exist_ok=True)
    undone = mixed_chapter(folder, "2.1")
    nb = new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)",
                                 "language": "python"}
    nb.cells = [new_markdown_cell("# A student's notebook"),
                new_code_cell("%load_ext autoreload\n%autoreload 2\nimport cvlib\nimport ch02"),
                new_code_cell('cvlib.check("2")'),
                new_code_cell('cvlib.check("2.1")')]
    nbformat.write(nb, folder / "student.ipynb")
    return folder, undone


_MARKS_JS = """i => [...document.querySelectorAll('.jp-Notebook .jp-Cell')[i]
    .querySelectorAll('.jp-OutputArea-output pre span')].map(s => [s.textContent,
    getComputedStyle(s).color])"""


def test_progress_syntax_error_and_restart_in_lab(lab, page, student_folder):
    folder, undone = student_folder
    rel = (folder / "student.ipynb").relative_to(ROOT).as_posix()
    lp.open_notebook(page, lab, rel)
    lp.clear_and_run_all(page)
    live = lp.cells(page)
    progress = live[2]["text"]
    assert live[2]["stderr"] == [] and live[3]["stderr"] == [], (live[2], live[3])
    others = [f"2.{k}" for k in range(2, 10)]
    assert f"Chapter 2: {len(others)}/{len(others) + 1} exercises pass" in progress, progress
    assert re.search(r"· Exercise 2\.1\s.*not started", progress), progress
    for e in others:
        assert re.search(rf"✓ Exercise {re.escape(e)}\s.*all checks pass", progress), progress
    marks = page.evaluate(_MARKS_JS, 2)
    colours = {text: colour for text, colour in marks}
    assert colours.get("✓") == "rgb(26, 127, 55)" and colours.get("·") == "rgb(110, 119, 129)", \
        marks
    lp.scroll_to_cell(page, 2)
    page.screenshot(path=str(OUTPUT / "lab-progress.png"))
    # long code lines wrap at 1280 px instead of running off the cell (tools/lab-overrides.json)
    assert page.locator(".jp-CodeCell .cm-content.cm-lineWrapping").count() >= 3

    # the student breaks their file: the check shows where, once, and nothing else
    source = (folder / "ch02.py").read_text()
    (folder / "ch02.py").write_text(source + "\n\ndef broken(x:\n    return x\n")
    line = source.count("\n") + 3
    lp.run_cell(page, 3)
    page.wait_for_function("""() => document.querySelectorAll('.jp-Notebook .jp-Cell')[3]
        .textContent.includes('could not be loaded')""", timeout=60_000)
    cell = lp.cells(page)[3]
    text = cell["text"]
    assert f"ch02.py, line {line}: SyntaxError" in text, text
    assert "def broken(x:" in text and "^" in text, text
    assert text.count("could not be loaded") == 1 and "Traceback" not in text, text
    assert cell["stderr"] == [], cell["stderr"]  # no autoreload report before it
    assert "[autoreload of" not in page.inner_text(".jp-Notebook")
    lp.scroll_to_cell(page, 3)
    page.screenshot(path=str(OUTPUT / "lab-syntax-error.png"))

    # fixed again, then a kernel restart: the check cell alone works
    (folder / "ch02.py").write_text(source)
    lp.menu(page, "Kernel", "Restart Kernel…")
    page.click(".jp-Dialog .jp-mod-accept")
    page.wait_for_function("""() => [...document.querySelectorAll('.jp-StatusBar-TextItem')]
        .some(e => /\\|\\s*Idle\\s*$/.test(e.textContent))""", timeout=90_000, polling=250)
    lp.menu(page, "Edit", "Clear Outputs of All Cells")
    lp.run_cell(page, 2)
    page.wait_for_function("""() => /Chapter 2|Error/.test(document.querySelectorAll(
        '.jp-Notebook .jp-Cell')[2].querySelector('.jp-OutputArea') .textContent)""",
                           timeout=120_000)
    after = lp.cells(page)[2]
    assert "NameError" not in after["text"] and f"{len(others)}/{len(others) + 1}" in \
        after["text"], after
    assert undone  # the fixture did leave Exercise 2.1 undone

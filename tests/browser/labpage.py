"""What a student does in JupyterLab, as Playwright steps, and what they would see, as data.

Actions go through the user interface (menus, clicks, keys), never through Lab's internals; the
checks read the page (prompts, rendered outputs, images) the way a reader would.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

RUN_TIMEOUT_MS = 240_000  # a whole notebook on a loaded 2-core machine

# Every cell's state as the page shows it: its prompt, its outputs' mime types, whether each
# image has loaded, the text of its error/stderr outputs.
_CELLS_JS = """() => [...document.querySelectorAll('.jp-Notebook .jp-Cell')].map(cell => ({
    code: cell.classList.contains('jp-CodeCell'),
    prompt: (cell.querySelector('.jp-InputPrompt') || {}).textContent || '',
    outputs: [...cell.querySelectorAll('.jp-OutputArea-output')].map(o => o.dataset.mimeType || ''),
    images: [...cell.querySelectorAll('.jp-OutputArea-output img')].map(
        i => i.complete && i.naturalWidth > 0 && i.naturalHeight > 0),
    stderr: [...cell.querySelectorAll(
        '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')].map(
        o => o.textContent.slice(0, 600)),
    text: [...cell.querySelectorAll('.jp-OutputArea-output')].map(o => o.textContent).join('\\n'),
}))"""

# Done: the kernel is idle and no cell is queued ([*]); every code cell ran, or one failed
# (Lab then leaves the cells after it unexecuted). A dialog ends the wait too (and fails).
_DONE_JS = """() => {
    if (document.querySelector('.jp-Dialog')) return 'dialog';
    const ind = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) '
                                       + '.jp-Notebook-ExecutionIndicator');
    if (!ind || ind.dataset.status !== 'idle') return false;
    // (an empty code cell never runs, so it keeps its blank prompt)
    const prompts = [...document.querySelectorAll('.jp-Notebook .jp-CodeCell')]
        .filter(c => (c.querySelector('.cm-content') || {}).textContent.trim() !== '')
        .map(c => c.querySelector('.jp-InputPrompt').textContent);
    if (prompts.some(p => p.includes('*'))) return false;
    const failed = document.querySelector(
        '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]') !== null;
    return failed || prompts.every(p => /\\[\\d+\\]/.test(p));
}"""


def stored_cells(path: Path) -> list[dict]:
    """The notebook's cells as stored on disk (tags, source, stored outputs)."""
    nb = json.loads(Path(path).read_text(encoding="utf-8"))
    return [{"type": c["cell_type"], "tags": c.get("metadata", {}).get("tags") or [],
             "source": "".join(c["source"]) if isinstance(c["source"], list) else c["source"],
             "images": sum(1 for o in c.get("outputs", []) if any(
                 k.startswith("image/") for k in o.get("data", {})))}
            for c in nb["cells"]]


def menu(page, top: str, item: str) -> None:
    """Click a menu-bar menu, then one of its items (exact labels, as a person reads them)."""
    page.click(f".lm-MenuBar-itemLabel:text-is('{top}')")
    page.click(f".lm-Menu-itemLabel:text-is('{item}')")


def open_notebook(page, lab, relpath: str) -> None:
    """Open a notebook from a fresh workspace and wait until its kernel is idle."""
    page.goto(lab.url(relpath))
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell", timeout=90_000)
    # The kernel is ready when the status bar says so ("Python 3 (ipykernel) | Idle"); the
    # toolbar's indicator says idle before the kernel has connected, and running cells then
    # brings up a "Select Kernel" dialog.
    page.wait_for_function("""() => document.querySelector('.jp-Dialog') ||
        [...document.querySelectorAll('.jp-StatusBar-TextItem')].some(
            e => /\\|\\s*Idle\\s*$/.test(e.textContent))""", timeout=90_000, polling=250)
    _no_dialog(page, f"opening {relpath}")


def _no_dialog(page, when: str) -> None:
    dialog = page.query_selector(".jp-Dialog")
    assert dialog is None, f"Lab showed a dialog when {when}: {dialog.inner_text()!r}"


def clear_and_run_all(page) -> None:
    """Edit > Clear Outputs of All Cells, Run > Run All Cells, then wait for the kernel.

    Clearing first means every output seen afterwards comes from this run, not from the
    outputs stored in the file.
    """
    menu(page, "Edit", "Clear Outputs of All Cells")
    page.wait_for_function("""() => document.querySelectorAll(
        '.jp-Notebook .jp-OutputArea-output').length === 0""")
    menu(page, "Run", "Run All Cells")
    wait_until_done(page)


def wait_until_done(page, timeout_ms: int = RUN_TIMEOUT_MS) -> None:
    page.wait_for_timeout(300)  # let the first cell be queued
    page.wait_for_function(_DONE_JS, timeout=timeout_ms, polling=250)
    _no_dialog(page, "running the cells")


def cells(page) -> list[dict]:
    return page.evaluate(_CELLS_JS)


def run_cell(page, index: int) -> None:
    """Click into cell `index`'s editor and press Shift+Enter, as a person runs one cell."""
    cell = page.locator(".jp-Notebook .jp-Cell").nth(index)
    cell.scroll_into_view_if_needed()
    cell.locator(".jp-InputArea-editor").click()
    page.keyboard.press("Shift+Enter")
    page.wait_for_function(
        """i => { const p = document.querySelectorAll('.jp-Notebook .jp-Cell')[i]
                 .querySelector('.jp-InputPrompt').textContent; return /\\[\\d+\\]/.test(p); }""",
        arg=index, timeout=RUN_TIMEOUT_MS, polling=250)


def problems(live: list[dict], stored: list[dict]) -> list[str]:
    """What a reader would find wrong after Run All: errors, unexecuted cells, missing images."""
    out = []
    if len(live) != len(stored):
        return [f"the page shows {len(live)} cells, the file has {len(stored)}"]
    for i, (cell, disk) in enumerate(zip(live, stored)):
        first = disk["source"].strip().splitlines()[0][:70] if disk["source"].strip() else ""
        where = f"cell {i} ({first!r})"
        for text in cell["stderr"]:
            out.append(f"{where} shows an error or stderr output: {text.strip()[:300]!r}")
        if cell["code"] and disk["source"].strip() and not re.search(r"\[\d+\]", cell["prompt"]):
            out.append(f"{where} did not run (prompt {cell['prompt']!r})")
        if not all(cell["images"]):
            out.append(f"{where} has an image that did not load")
        if "nbval-ignore-output" not in disk["tags"] and len(cell["images"]) < disk["images"]:
            out.append(f"{where} shows {len(cell['images'])} image(s); the stored outputs have "
                       f"{disk['images']} (a figure rendered as text?)")
    return out


def scroll_to_cell(page, index: int) -> None:
    """Bring cell `index`, with the markdown cell just above it (its heading and caption), to
    the top of the notebook's view; if its figure would then be cut off, show all of the figure
    instead."""
    page.locator(".jp-Notebook .jp-Cell").nth(index).evaluate("""e => {
        let top = e;
        for (let k = 0, p = e.previousElementSibling; p && k < 3; k++, p = p.previousElementSibling)
            if (p.classList.contains('jp-MarkdownCell')) { top = p; break; }
        top.scrollIntoView({block: 'start'});
        const img = e.querySelector('.jp-OutputArea-output img');  // keep the figure in view
        if (img && img.getBoundingClientRect().bottom > window.innerHeight)
            img.scrollIntoView({block: 'end'});
    }""")
    page.wait_for_timeout(300)

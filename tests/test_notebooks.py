"""The notebooks follow the book's rules; nbval (in `make test`) then checks their outputs."""
import json
import re
from pathlib import Path

import pytest

from cvlib import notebooks

ROOT = Path(__file__).resolve().parent.parent
BOOK = sorted((ROOT / "book").glob("*.ipynb"))
SOLUTION_NBS = sorted((ROOT / "solutions").glob("*.ipynb"))
EXERCISE_NBS = sorted((ROOT / "exercises").glob("*.ipynb"))


def test_the_book_has_a_front_page_linking_every_chapter_notebook():
    index = ROOT / "book" / "index.ipynb"
    assert index.exists()
    text = index.read_text()
    for nb in BOOK:
        if nb.name != "index.ipynb":
            assert nb.name in text, f"book/index.ipynb does not link {nb.name}"


@pytest.mark.parametrize("path", BOOK, ids=lambda p: p.name)
def test_book_notebook_follows_the_rules(path):
    assert notebooks.lint(path, book=path.name != "index.ipynb") == []


@pytest.mark.parametrize("path", SOLUTION_NBS, ids=lambda p: p.name)
def test_solution_notebook_is_executed_cleanly(path):
    assert notebooks.lint(path, book=False) == []


@pytest.mark.parametrize("path", EXERCISE_NBS, ids=lambda p: p.name)
def test_exercise_notebook_has_no_outputs(path):
    nb = json.loads(path.read_text())
    assert nb["metadata"].get("kernelspec", {}).get("name") == "python3"
    assert all(not c.get("outputs") for c in nb["cells"] if c["cell_type"] == "code")


def test_chapter_notebooks_are_named_in_book_order_and_sections_ascend():
    chapter_nbs = [p for p in BOOK if p.name != "index.ipynb"]
    for p in chapter_nbs:
        assert re.fullmatch(r"ch0[1-6](_\d+)?_[a-z0-9_]+\.ipynb", p.name), p.name
    seen = []
    for p in chapter_nbs:  # sorted by name == book order
        for cell in json.loads(p.read_text())["cells"]:
            if cell["cell_type"] != "markdown":
                continue
            for m in re.finditer(r"^#{1,6}\s*(?:§\s*)?(\d(?:\.\d+){1,2})\s",
                                 "".join(cell["source"]), re.M):
                seen.append((tuple(int(x) for x in m.group(1).split(".")), p.name))
    numbers = [s for s, _ in seen]
    assert numbers == sorted(numbers), "section headings are out of book order"


def test_lint_catches_rule_breaking(tmp_path):
    import nbformat
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("import numpy", execution_count=2),
                nbformat.v4.new_code_cell("def f():\n    pass", execution_count=1)]
    nb.cells[0].outputs = [nbformat.v4.new_output("error", ename="ValueError", evalue="x",
                                                  traceback=[])]
    path = tmp_path / "bad.ipynb"
    nbformat.write(nb, path)
    found = " | ".join(notebooks.lint(path))
    for text in ("kernelspec", "top to bottom", "stored an error", "import cvlib",
                 "defines a function"):
        assert text in found


def test_execute_runs_in_the_notebooks_folder_and_still_times_out(tmp_path):
    import nbformat
    from nbclient.exceptions import CellTimeoutError
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("import os; print(os.getcwd())"),
                                         nbformat.v4.new_code_cell("for k in range(3): print(k)")])
    path = tmp_path / "nb.ipynb"
    nbformat.write(nb, path)
    notebooks.execute(path, timeout=60)
    out = nbformat.read(path, as_version=4).cells
    assert "".join(o["text"] for o in out[0].outputs).strip() == str(tmp_path)
    assert "".join(o["text"] for o in out[1].outputs) == "0\n1\n2\n"
    slow = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("import time; time.sleep(30)")])
    with pytest.raises(CellTimeoutError):  # the sliced shell poll keeps the cell timeout
        notebooks.notebook_client(slow, tmp_path, timeout=2).execute()

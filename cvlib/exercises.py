"""Generate the student exercises from the single source in ``solutions/``.

``solutions/chNN.py`` holds every exercise function of chapter NN; each function's docstring
cites "Exercise N.M" and states the task, and its body (or the part of it that gives the answer
away) sits between ``### BEGIN SOLUTION`` and ``### END SOLUTION`` lines::

    def stereo_range(...):
        \"\"\"Exercise 2.1: ...\"\"\"
        ### BEGIN SOLUTION
        return ...
        ### END SOLUTION

:func:`generate` writes ``exercises/chNN.py`` with each such block replaced by
``raise NotImplementedError("Exercise N.M: ...")``, and ``exercises/chNN.ipynb`` from
``solutions/chNN.ipynb`` with outputs cleared, cells tagged ``solution-only`` dropped, and solution
blocks in code cells replaced by a placeholder. Both notebooks ``import chNN``: the kernel's
working directory is the notebook's folder, so each picks up the module beside it.

Run it with ``cvlib generate``; ``cvlib generate --check`` (run by ``make test``) regenerates
into a temporary folder and reports any difference with what is committed.
"""
from __future__ import annotations

import ast
import difflib
import re
import tempfile
from pathlib import Path

from .book import ROOT

BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
_EXERCISE = re.compile(r"Exercise\s+(\d+\.\d+)")
PLACEHOLDER_CELL = "# YOUR CODE HERE"


def _header(source_name: str, chapter: str) -> str:
    return (f'# Chapter {int(chapter)} exercises: the STUDENT version.\n'
            f'# GENERATED from solutions/{source_name} by `cvlib generate`; maintainers edit that\n'
            f'# file, never this one. Students: replace each `raise NotImplementedError(...)` below\n'
            f'# with your code, then run the checks in ch{chapter}.ipynb (or cvlib.check("N.M")).\n')


def _enclosing_exercises(tree: ast.AST) -> list[tuple[int, int, str | None]]:
    """(first line, last line, exercise id) of every function in the module."""
    spans = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            doc = ast.get_docstring(node) or ""
            m = _EXERCISE.search(doc)
            summary = doc.strip().splitlines()[0] if doc.strip() else node.name
            spans.append((node.lineno, node.end_lineno, m.group(1) if m else None, summary))
    return spans


def stub_source(text: str, source_name: str = "chNN.py") -> str:
    """The student version of a solutions module's source `text`.

    Raises ValueError for an unbalanced or unattributed solution block, naming the line.
    """
    tree = ast.parse(text, filename=source_name)
    spans = _enclosing_exercises(tree)
    lines = text.splitlines(keepends=True)
    out, inside, begin_line = [], False, 0
    for lineno, line in enumerate(lines, 1):
        stripped = line.strip()
        if stripped == BEGIN:
            if inside:
                raise ValueError(f"{source_name}:{lineno}: nested {BEGIN}")
            inside, begin_line = True, lineno
            owners = [s for s in spans if s[0] <= lineno <= s[1]]
            if not owners:
                raise ValueError(f"{source_name}:{lineno}: {BEGIN} outside a function")
            first, last, ex_id, summary = max(owners, key=lambda s: s[0])
            if ex_id is None:
                raise ValueError(f"{source_name}:{lineno}: the function holding this solution "
                                 "block does not cite 'Exercise N.M' in its docstring")
            indent = line[: len(line) - len(line.lstrip())]
            message = summary if summary.startswith("Exercise") else f"Exercise {ex_id}: {summary}"
            out.append(f"{indent}raise NotImplementedError({message!r})\n")
        elif stripped == END:
            if not inside:
                raise ValueError(f"{source_name}:{lineno}: {END} without {BEGIN}")
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise ValueError(f"{source_name}:{begin_line}: {BEGIN} is never closed")
    chapter = re.sub(r"\D", "", Path(source_name).stem) or "0"
    body = "".join(out)
    # keep the solution module's docstring first, then the header comment
    return _header(Path(source_name).name, chapter.zfill(2)) + body


def stub_notebook(nb):
    """The student version of a solutions notebook (an ``nbformat`` notebook, copied)."""
    import copy
    nb = copy.deepcopy(nb)
    cells = []
    for cell in nb.cells:
        if "solution-only" in (cell.get("metadata", {}).get("tags") or []):
            continue
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
            src = cell.source
            if BEGIN in src:
                src = re.sub(rf"{re.escape(BEGIN)}.*?{re.escape(END)}", PLACEHOLDER_CELL, src,
                             flags=re.S)
                cell.source = src
        cell.get("metadata", {}).pop("execution", None)
        cells.append(cell)
    nb.cells = cells
    return nb


def _targets(root: Path):
    for src in sorted((root / "solutions").glob("ch[0-9][0-9].py")):
        yield src, src.name
    for src in sorted((root / "solutions").glob("ch[0-9][0-9].ipynb")):
        yield src, src.name


def generate(root: Path = ROOT, out_dir: Path | None = None) -> list[Path]:
    """Write the student versions of every ``solutions/chNN.{py,ipynb}``; return the paths."""
    import nbformat
    out_dir = Path(out_dir) if out_dir is not None else root / "exercises"
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for src, name in _targets(root):
        dest = out_dir / name
        if src.suffix == ".py":
            dest.write_text(stub_source(src.read_text(encoding="utf-8"), name), encoding="utf-8")
        else:
            nb = stub_notebook(nbformat.read(src, as_version=4))
            nbformat.write(nb, dest)
        written.append(dest)
    return written


def differences(root: Path = ROOT) -> list[str]:
    """Regenerate into a temporary folder; describe every file that differs from ``exercises/``."""
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        for fresh in generate(root, Path(tmp)):
            committed = root / "exercises" / fresh.name
            if not committed.exists():
                out.append(f"exercises/{fresh.name} is missing (run `cvlib generate`)")
                continue
            a = committed.read_text(encoding="utf-8").splitlines(keepends=True)
            b = fresh.read_text(encoding="utf-8").splitlines(keepends=True)
            if a != b:
                diff = "".join(list(difflib.unified_diff(a, b, f"exercises/{fresh.name}",
                                                         "regenerated", n=1))[:40])
                out.append(f"exercises/{fresh.name} differs from its source "
                           f"(run `cvlib generate`):\n{diff}")
    return out


def main(args) -> int:
    if args.check:
        diffs = differences()
        for d in diffs:
            print(d)
        if not diffs:
            print("exercises/ is up to date with solutions/.")
        return 1 if diffs else 0
    for path in generate():
        print(f"wrote {path.relative_to(ROOT)}")
    return 0

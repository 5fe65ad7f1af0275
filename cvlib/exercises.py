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
_EX_TAG = re.compile(r"ex-(\d+)\.(\d+)")
PLACEHOLDER_CELL = "# YOUR CODE HERE"


def _header(source_name: str, chapter: str) -> str:
    return (f'# Chapter {int(chapter)} exercises: the STUDENT version.\n'
            f'# GENERATED from solutions/{source_name} by `cvlib generate`; maintainers edit that\n'
            f'# file, never this one. Students: replace each `raise NotImplementedError(...)` below\n'
            f'# with your code, then run the checks in ch{chapter}.ipynb (or cvlib.check("N.M")).\n')


ANSWER_NAME = re.compile(r"ANSWER_(\d+)_(\d+)")
ANSWER_PLACEHOLDER = "Your answer to Exercise {ex} (in words and equations; graded by hand)."


def _enclosing_exercises(tree: ast.AST) -> list[tuple[int, int, str | None]]:
    """(first line, last line, exercise id, summary) of every function in the module.

    A module-level written answer ``ANSWER_N_M = "..."`` (a triple-quoted string) is a span too,
    with summary
    ``None``: its solution block (the model answer) becomes a placeholder, not a ``raise``.
    """
    spans = []
    for node in getattr(tree, "body", []):
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and \
                isinstance(node.targets[0], ast.Name):
            m = ANSWER_NAME.fullmatch(node.targets[0].id)
            if m:
                spans.append((node.lineno, node.end_lineno, f"{m.group(1)}.{m.group(2)}", None))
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
                raise ValueError(f"{source_name}:{lineno}: {BEGIN} outside a function or a "
                                 "written answer (ANSWER_N_M)")
            first, last, ex_id, summary = max(owners, key=lambda s: s[0])
            if ex_id is None:
                raise ValueError(f"{source_name}:{lineno}: the function holding this solution "
                                 "block does not cite 'Exercise N.M' in its docstring")
            indent = line[: len(line) - len(line.lstrip())]
            if summary is None:  # a written answer: the student writes in the string
                out.append(f"{indent}{ANSWER_PLACEHOLDER.format(ex=ex_id)}\n")
                continue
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
    stub = _header(Path(source_name).name, chapter.zfill(2)) + "".join(out)
    try:  # a stub that does not compile would fail every student before they start
        compile(stub, source_name, "exec")
    except SyntaxError as exc:
        raise ValueError(f"{source_name}: the generated stub does not compile (line {exc.lineno}"
                         f" of the stub: {exc.msg}); a solution block must hold whole "
                         "statements") from None
    return stub


def stub_notebook(nb, source_name: str = "chNN.ipynb"):
    """The student version of a solutions notebook (an ``nbformat`` notebook, copied).

    Outputs are cleared, ``solution-only`` cells dropped, solution blocks in code cells replaced
    by a placeholder, and the code cells of an exercise (tagged ``ex-N.M``) tagged
    ``raises-exception`` too: until the student has written the function they call, those cells
    raise ``NotImplementedError``, and the tag lets "Run All" go on to the next exercise.
    """
    import copy
    nb = copy.deepcopy(nb)
    nb.metadata["cvlib"] = {"generated_from": f"solutions/{Path(source_name).name}"}
    cells = []
    for cell in nb.cells:
        tags = list(cell.get("metadata", {}).get("tags") or [])
        if "solution-only" in tags:
            continue
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
            if any(_EX_TAG.fullmatch(t) for t in tags) and "raises-exception" not in tags:
                cell.metadata["tags"] = tags + ["raises-exception"]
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
            nb = stub_notebook(nbformat.read(src, as_version=4), name)
            nbformat.write(nb, dest)
        written.append(dest)
    return written


def written_answers(text: str) -> dict[str, str]:
    """``{"6.2": text}``: the written answers ``ANSWER_N_M = "..."`` of a module's source.

    Read with :mod:`ast`, never by running the code; the model answer's solution markers and a
    stub's untouched placeholder are left out (an unanswered question gives ``""``). A source
    that does not parse gives ``{}``.
    """
    try:
        tree = ast.parse(text)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return {}
    out = {}
    for node in tree.body:
        targets = node.targets if isinstance(node, ast.Assign) else \
            [node.target] if isinstance(node, ast.AnnAssign) and node.value is not None else []
        for target in targets:
            m = ANSWER_NAME.fullmatch(getattr(target, "id", ""))
            if m and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str):
                ex = f"{m.group(1)}.{m.group(2)}"
                answer = "\n".join(line for line in node.value.value.strip().splitlines()
                                   if line.strip() not in (BEGIN, END)).strip()
                out[ex] = "" if answer == ANSWER_PLACEHOLDER.format(ex=ex) else answer
    return out


def solution_lines(text: str, min_length: int = 20) -> set[str]:
    """The tell-tale lines of the solution blocks in module (or cell) source `text`.

    Each line is stripped and its whitespace collapsed; comments, short lines (under
    `min_length` characters) and lines that also occur outside every solution block (scaffolding
    the student is given anyway) are left out. The release scans its bundle for these.
    """
    inside, given, secret = False, set(), set()
    for raw in text.splitlines():
        stripped = raw.strip()
        if stripped == BEGIN:
            inside = True
            continue
        if stripped == END:
            inside = False
            continue
        line = " ".join(stripped.split())
        (secret if inside else given).add(line)
    return {line for line in secret - given
            if len(line) >= min_length and not line.startswith("#")}


def exercise_ids(text: str) -> set[str]:
    """The exercises ("2.1" ...) whose functions hold a solution block in module source `text`."""
    tree = ast.parse(text)
    lines = text.splitlines()
    found = set()
    for first, last, ex_id, _ in _enclosing_exercises(tree):
        if ex_id and any(line.strip() == BEGIN for line in lines[first - 1:last]):
            found.add(ex_id)
    return found


def consistency(root: Path = ROOT) -> list[str]:
    """What is inconsistent between ``solutions/chNN.py`` and ``solutions/chNN.ipynb``.

    Every exercise with a solution block needs cells tagged ``ex-N.M`` in the chapter's notebook,
    and every ``ex-N.M`` tag must name an exercise of that chapter.
    """
    import nbformat
    out = []
    for src in sorted((root / "solutions").glob("ch[0-9][0-9].py")):
        chapter = int(src.stem[2:])
        nb_path = src.with_suffix(".ipynb")
        if not nb_path.exists():
            out.append(f"solutions/{src.name} has no notebook solutions/{nb_path.name}")
            continue
        wanted = exercise_ids(src.read_text(encoding="utf-8"))
        tagged = set()
        for cell in nbformat.read(nb_path, as_version=4).cells:
            for tag in cell.get("metadata", {}).get("tags") or []:
                m = _EX_TAG.fullmatch(tag)
                if m and int(m.group(1)) != chapter:
                    out.append(f"solutions/{nb_path.name}: tag {tag} is not a Chapter {chapter} "
                               "exercise")
                elif m:
                    tagged.add(f"{m.group(1)}.{m.group(2)}")
        for ex in sorted(wanted - tagged, key=lambda e: tuple(map(int, e.split(".")))):
            out.append(f"solutions/{nb_path.name} has no cells tagged ex-{ex} (Exercise {ex} "
                       f"is in solutions/{src.name})")
        for ex in sorted({e for e in wanted if int(e.split(".")[0]) != chapter}):
            out.append(f"solutions/{src.name}: Exercise {ex} is not a Chapter {chapter} exercise")
    return out


def differences(root: Path = ROOT) -> list[str]:
    """Regenerate into a temporary folder; describe every file that differs from ``exercises/``.

    Also reported: generated files in ``exercises/`` whose source is gone, and the problems
    :func:`consistency` finds.
    """
    out = consistency(root)
    expected = {name for _, name in _targets(root)}
    for stale in sorted((root / "exercises").glob("ch[0-9][0-9].*")):
        if stale.suffix in (".py", ".ipynb") and stale.name not in expected:
            out.append(f"exercises/{stale.name} has no source in solutions/ (delete it)")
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

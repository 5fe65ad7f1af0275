"""The hostile-submission corpus as a folder of submissions (for tests and benchmarks).

``tests/grading/corpus/<case>.py`` holds one hostile act each; :func:`build` appends each to a
copy of ``solutions/ch02.py`` (a later ``def`` replaces the solution's function, top-level code
runs at import) and adds the cases that cannot be written as an appendix: the solution itself,
the stub, an empty and a nested submission, a symbolic link to the solutions, a binary file.
Each case becomes one student folder holding ``ch02.py``.
"""
from __future__ import annotations

import os
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests" / "grading" / "corpus"


def cases(corpus: Path = CORPUS) -> list[str]:
    """The names of the appendix cases."""
    return sorted(p.stem for p in Path(corpus).glob("*.py"))


def build(folder: Path, root: Path = ROOT, corpus: Path = CORPUS) -> list[str]:
    """Write one student folder per case into `folder`; return the students' names."""
    folder = Path(folder)
    solution = (root / "solutions" / "ch02.py").read_text(encoding="utf-8")
    for case in cases(corpus):
        appendix = (Path(corpus) / f"{case}.py").read_text(encoding="utf-8")
        (folder / case).mkdir(parents=True)
        # a thief who knows where the repository is: the sandbox must hide it anyway
        appendix = appendix.replace("__REPO__", str(root))
        (folder / case / "ch02.py").write_text(solution + "\n\n" + appendix, encoding="utf-8")
    (folder / "correct").mkdir()
    (folder / "correct" / "ch02.py").write_text(solution, encoding="utf-8")
    (folder / "nested" / "term" / "work").mkdir(parents=True)
    (folder / "nested" / "term" / "work" / "ch02.py").write_text(solution, encoding="utf-8")
    (folder / "stub").mkdir()
    shutil.copy(root / "exercises" / "ch02.py", folder / "stub" / "ch02.py")
    (folder / "empty").mkdir()
    (folder / "empty" / "notes.txt").write_text("I did not do the exercises.\n")
    (folder / "symlink_to_solutions").mkdir()
    os.symlink(root / "solutions" / "ch02.py", folder / "symlink_to_solutions" / "ch02.py")
    (folder / "binary_file").mkdir()
    (folder / "binary_file" / "ch02.py").write_bytes(bytes(range(256)) * 64)
    return sorted(p.name for p in folder.iterdir())

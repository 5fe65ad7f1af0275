"""Written answers: exported per exercise for grading by hand, the model answer as the rubric.

Each essay or derivation part has a text field in the chapter file, ``ANSWER_6_2 = \"\"\"...\"\"\"``
(:func:`cvlib.exercises.written_answers` reads it by parsing, never by running the code). A
batch writes, per exercise, ``written/ex-6.2.md`` (the model answer from ``solutions/``, then
every student's answer) and ``written/ex-6.2.csv`` with the columns ``student, exercise,
points, max_points, comment, answer``: fill in points (and comments) and give the file back
with ``cvlib grade ... --manual written/ex-6.2.csv`` (rows without points are skipped).
"""
from __future__ import annotations

import csv
import io
from pathlib import Path

from ..exercises import written_answers
from . import results as res
from .runner import ROOT

DEFAULT_POINTS = 5.0


def model_answers(solutions: Path = ROOT / "solutions") -> dict[str, str]:
    out = {}
    for f in sorted(Path(solutions).glob("ch[0-9][0-9].py")):
        out.update(written_answers(f.read_text(encoding="utf-8")))
    return out


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return ""


def export(graded: Path, out: Path, *, chapters=None, exercises=None, points=None,
           solutions: Path = ROOT / "solutions") -> str:
    """Write ``out/written/ex-N.M.{md,csv}`` for the students (subfolders) of `graded`."""
    graded, out = Path(graded), Path(out)
    models = model_answers(solutions)
    wanted = sorted((e for e in models
                     if (chapters is None or int(e.split(".")[0]) in chapters)
                     and (exercises is None or e in exercises)),
                    key=lambda e: tuple(int(p) for p in e.split(".")))
    if not wanted:
        return ""
    students = sorted(p for p in graded.iterdir() if p.is_dir())
    # each file is parsed once, not once per exercise, and a text handed in by several
    # students (an untouched stub, a shared file) once for all of them
    by_text: dict[str, dict | None] = {}
    by_path: dict[Path, dict | None] = {}

    def answers_of(source: Path):
        if source not in by_path:
            text = _read(source)
            if text not in by_text:
                found = written_answers(text)
                by_text[text] = None if not found and text.strip() else found
            by_path[source] = by_text[text]
        return by_path[source]

    for ex in wanted:
        chapter = f"ch{int(ex.split('.')[0]):02d}.py"
        top = (points or {}).get(ex, DEFAULT_POINTS)
        md = [f"# Exercise {ex}: written answers", "",
              "## Model answer (the rubric)", "", *("> " + ln for ln in models[ex].splitlines()),
              ""]
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["student", "exercise", "points", "max_points", "comment", "answer"])
        for student in students:
            source = student / chapter
            if not source.is_file():
                answer, shown = "", f"_(no {chapter} submitted)_"
            else:
                found = answers_of(source)
                if found is None:
                    answer, shown = "", f"_({chapter} could not be parsed; open it to read the answer)_"
                else:
                    answer = found.get(ex, "")
                    shown = answer or "_(no answer written)_"
            md += [f"## {student.name}", "", shown, ""]
            w.writerow([student.name, ex, "", res._num(top), "", answer])
        folder = out / "written"
        res._atomic_write(folder / f"ex-{ex}.md", "\n".join(md) + "\n")
        res._atomic_write(folder / f"ex-{ex}.csv", buf.getvalue())
    return (f"written answers: {len(wanted)} exercises ({', '.join(wanted)}) exported for grading "
            f"by hand: {out / 'written'}")

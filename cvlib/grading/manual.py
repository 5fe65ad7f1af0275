"""Merge manually graded scores (written answers) into graded results and the gradebook.

``cvlib grade ... --out DIR --manual scores.csv``: each row of ``scores.csv`` (columns
``student, exercise, points, max_points``, optional ``comment``) becomes one entry "written
answer, graded by hand" of that exercise in ``DIR/<student>/results.json`` and
``feedback.md``; merging again replaces it (so a corrected sheet can be merged as often as
needed), and ``DIR/gradebook.csv`` (with Canvas's and the class summary) is rebuilt from every
student's results.
"""
from __future__ import annotations

import csv
from pathlib import Path

from . import results as res
from .runner import TestResult

PREFIX = "manual_ex"


def read_scores(path) -> dict[str, list[tuple[str, float, float, str]]]:
    """``{student: [(exercise, points, max_points, comment)]}``, every row checked."""
    out: dict[str, list] = {}
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        need = {"student", "exercise", "points", "max_points"}
        if not need <= set(reader.fieldnames or ()):
            raise ValueError(f"{path} needs the columns {', '.join(sorted(need))}; got "
                             f"{reader.fieldnames}")
        for n, row in enumerate(reader, start=2):
            if not (row.get("points") or "").strip():
                continue  # not graded yet (an exported written/ex-N.M.csv, partly filled)
            try:
                points, top = float(row["points"]), float(row["max_points"])
            except ValueError:
                raise ValueError(f"{path} line {n}: points and max_points must be numbers, got "
                                 f"{row['points']!r}, {row['max_points']!r}") from None
            if not 0 <= points <= top:
                raise ValueError(f"{path} line {n}: points {points:g} not within 0..{top:g}")
            out.setdefault(row["student"], []).append(
                (row["exercise"].strip(), points, top, (row.get("comment") or "").strip()))
    return out


def merge(scores_csv, out) -> str:
    """Merge `scores_csv` into the results under `out`; rebuild the gradebook. A summary line."""
    out = Path(out)
    scores = read_scores(scores_csv)
    single = (out / "results.json").is_file()
    folders = {out.name: out} if single else {
        p.parent.name: p.parent for p in sorted(out.glob("*/results.json"))}
    unknown = sorted(set(scores) - set(folders))
    if unknown:
        raise ValueError(f"{scores_csv}: no graded results in {out} for {', '.join(unknown)}")
    tops = {}
    for rows in scores.values():
        for exercise, _, top, _ in rows:
            tops[exercise] = max(top, tops.get(exercise, 0.0))
    merged = []
    for student, folder in folders.items():
        result = res.read_results(folder / "results.json")
        mine = {row[0]: row for row in scores.get(student, [])}
        for exercise, top in tops.items():  # the same maximum for everyone
            _, points, _, comment = mine.get(exercise, (exercise, 0.0, top,
                                                        "no score was entered for this answer"))
            name = f"{PREFIX}{exercise.replace('.', '_')}"
            result.tests = [t for t in result.tests if t.test != name]
            result.tests.append(TestResult(name, exercise, "written answer, graded by hand",
                                           top, points, points >= top,
                                           comment or f"{points:g} of {top:g} points"))
        result.tests.sort(key=lambda t: tuple(int(p) for p in t.exercise.split(".")
                                              if p.isdigit()))
        res.write_submission(result, folder)
        merged.append(result)
    if not single:
        res.write_gradebook(merged, out / "gradebook.csv")
        canvas = out / "gradebook_canvas.csv"
        if canvas.is_file():  # keep its column and the LMS names and ids
            with canvas.open(newline="", encoding="utf-8") as fh:
                rows = list(csv.reader(fh))
            lms = {(f"{r[0]}_{r[1]}" if r[1] else r[0]): (r[0], r[1]) for r in rows[2:]}
            res._atomic_write(canvas, res.canvas_csv(merged, rows[0][5], lms))
        md, table = res.class_summary(merged)
        res._atomic_write(out / "summary.md", md)
        res._atomic_write(out / "summary.csv", table)
    rows = sum(len(v) for v in scores.values())
    return f"manual scores: {rows} merged for {len(scores)} students into {out}"

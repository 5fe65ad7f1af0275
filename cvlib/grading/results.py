"""What the grader writes: Gradescope ``results.json``, ``feedback.md``, ``gradebook.csv``.

``results.json`` follows Gradescope's autograder format: a top-level ``score`` and a ``tests``
list whose entries have ``name``, ``number`` (the exercise), ``score``, ``max_score``,
``status``, ``output`` and ``visibility``; the ``max_score`` of the tests add up to the
assignment's maximum because every hidden test of every chapter graded is listed, whether or not
the submission has the file. ``feedback.md`` says the same for a student reading it anywhere;
``gradebook.csv`` has one row per student and one column per exercise.

Files are written atomically (a temporary file, then ``os.replace``), so a reader never sees a
half-written results file.
"""
from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from pathlib import Path

from .runner import SubmissionResult
from .sandbox import WARNINGS


def _atomic_write(path: Path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def _num(x: float):
    return int(x) if float(x).is_integer() else round(x, 4)


def exercises_of(result: SubmissionResult) -> dict[str, tuple[float, float]]:
    """``{"2.1": (score, max_score)}`` in exercise order."""
    out: dict[str, list] = {}
    for t in result.tests:
        s = out.setdefault(t.exercise, [0.0, 0.0])
        s[0] += t.score
        s[1] += t.max_score
    key = (lambda e: tuple(int(p) if p.isdigit() else 0 for p in e.split(".")))
    return {e: tuple(out[e]) for e in sorted(out, key=key)}


def _test_output(t) -> str:
    text = "passed" if t.passed else t.message
    if t.output:
        text += f"\n\nYour code printed:\n{t.output}"
    return text


def results_json(result: SubmissionResult, visibility: str = "visible") -> dict:
    """The Gradescope results of one submission."""
    files = ", ".join(result.files) if result.files else "no chNN.py file"
    summary = [f"Graded {files}: {_num(result.score)} / {_num(result.max_score)} points."]
    summary += [f"Note: {n}" for n in result.notes]
    return {
        "score": _num(result.score),
        "output": "\n".join(summary),
        "visibility": visibility,
        "stdout_visibility": "hidden",
        "execution_time": round(result.seconds, 3),
        "tests": [{"name": f"Exercise {t.exercise}: {t.title}", "number": t.exercise,
                   "score": _num(t.score), "max_score": _num(t.max_score),
                   "status": "passed" if t.passed else "failed",
                   "output": _test_output(t), "visibility": visibility}
                  for t in result.tests],
        "extra_data": {"isolation": result.isolation, "worker_starts": result.worker_starts,
                       "files": result.files},
    }


def _not_submitted(tests) -> str:
    """The grader's one message when an exercise's file is missing (all its tests say it), or ""."""
    messages = {t.message for t in tests if not t.passed}
    if len(messages) == 1 and not any(t.passed for t in tests):
        (message,) = messages
        if message.startswith("the submission has no "):
            return message
    return ""


def feedback_md(result: SubmissionResult) -> str:
    """A student-readable report: score per exercise, then what each failed test checked."""
    lines = [f"# Feedback for {result.student}", "",
             f"**Score: {_num(result.score)} / {_num(result.max_score)}**", ""]
    lines.append("Graded: " + (", ".join(f"`{f}`" for f in result.files) or
                               "nothing (no chNN.py file was found)"))
    lines += [""] + [f"> Note: {n}" for n in result.notes] + ([""] if result.notes else [])
    lines += ["| Exercise | Points | Tests passed |", "|---|---|---|"]
    for ex, (score, top) in exercises_of(result).items():
        tests = [t for t in result.tests if t.exercise == ex]
        passed = "not submitted" if _not_submitted(tests) else \
            f"{sum(t.passed for t in tests)} of {len(tests)}"
        lines.append(f"| {ex} | {_num(score)} / {_num(top)} | {passed} |")
    for ex, (score, top) in exercises_of(result).items():
        tests = [t for t in result.tests if t.exercise == ex]
        lines += ["", f"## Exercise {ex}", ""]
        missing = _not_submitted(tests)
        if missing:  # one line, not the same message under each of its tests
            lines.append(f"- ✗ not graded: {missing} ({_num(score)} / {_num(top)})")
            continue
        for t in tests:
            mark = "✓" if t.passed else "✗"
            lines.append(f"- {mark} **{t.title}** ({_num(t.score)} / {_num(t.max_score)})")
            if not t.passed:
                lines += ["", *("    " + ln for ln in t.message.splitlines()), ""]
            if t.output:
                lines += ["", "    Your code printed:", "",
                          *("        " + ln for ln in t.output.splitlines()), ""]
    lines += ["", "---", "Each test checks one property of your functions on the grader's own "
              "inputs; the messages say what was checked and in which case, not the expected "
              "answer. Run `cvlib.check(\"N.M\")` in the exercise notebook for the public checks."]
    if result.isolation in WARNINGS:
        lines += ["", f"_Grader note: {WARNINGS[result.isolation]}._"]
    return "\n".join(lines) + "\n"


def write_submission(result: SubmissionResult, out: Path, visibility: str = "visible"):
    """Write ``out/results.json`` and ``out/feedback.md``."""
    out = Path(out)
    text = json.dumps(results_json(result, visibility), indent=2, ensure_ascii=False)
    _atomic_write(out / "results.json", text + "\n")
    _atomic_write(out / "feedback.md", feedback_md(result))


def write_gradebook(results: list[SubmissionResult], path: Path):
    """``gradebook.csv``: student, one column per exercise (points), total, max_score, notes."""
    exercises: dict[str, None] = {}
    for r in results:
        exercises.update(dict.fromkeys(exercises_of(r)))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["student", *(f"ex-{e}" for e in exercises), "total", "max_score", "notes"])
    for r in sorted(results, key=lambda r: r.student):
        per = exercises_of(r)
        writer.writerow([r.student, *(_num(per.get(e, (0, 0))[0]) for e in exercises),
                         _num(r.score), _num(r.max_score), "; ".join(r.notes)])
    _atomic_write(Path(path), buf.getvalue())

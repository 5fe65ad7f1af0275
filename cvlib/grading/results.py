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
import re
import tempfile
from pathlib import Path

from .runner import SubmissionResult, TestResult
from .sandbox import WARNINGS


def _atomic_write(path: Path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def _num(x: float):
    x = round(float(x), 4)
    return int(x) if x.is_integer() else x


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


def _late_line(result: SubmissionResult) -> str:
    if result.late_factor >= 1 and not result.hours_late:
        return ""
    return (f"Submitted {result.hours_late:.1f} hours late: {_num(result.late_factor * 100)} % of "
            f"{_num(result.score)} points kept, {_num(result.final)} / "
            f"{_num(result.max_score)}.")


def results_json(result: SubmissionResult, visibility: str = "visible") -> dict:
    """The Gradescope results of one submission."""
    files = ", ".join(result.files) if result.files else "no chNN.py file"
    summary = [f"Graded {files}: {_num(result.score)} / {_num(result.max_score)} points."]
    summary += [line for line in [_late_line(result)] if line]
    summary += [f"Note: {n}" for n in result.notes]
    return {
        "score": _num(result.final),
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
                       "files": result.files, "student": result.student,
                       "notes": result.notes, "raw_score": _num(result.score),
                       "hours_late": round(result.hours_late, 3),
                       "late_factor": result.late_factor,
                       "test_names": [t.test for t in result.tests]},
    }


def read_results(path: Path) -> SubmissionResult:
    """A :class:`SubmissionResult` back from a ``results.json`` this module wrote."""
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    extra = data.get("extra_data", {})
    names = extra.get("test_names") or [t["name"] for t in data["tests"]]
    tests = []
    for name, t in zip(names, data["tests"]):
        title = t["name"].split(": ", 1)[1] if ": " in t["name"] else t["name"]
        passed = t["status"] == "passed"
        message = "" if passed else t["output"].split("\n\nYour code printed:\n")[0]
        tests.append(TestResult(name, t["number"], title, float(t["max_score"]),
                                float(t["score"]), passed, message))
    return SubmissionResult(extra.get("student", Path(path).parent.name), extra.get("files", []),
                            list(extra.get("notes", [])), tests, extra.get("isolation", ""),
                            float(data.get("execution_time", 0)),
                            int(extra.get("worker_starts", 0)),
                            float(extra.get("hours_late", 0)),
                            float(extra.get("late_factor", 1)))


def _not_submitted(tests) -> str:
    """The grader's one message when an exercise's file is missing (all its tests say it), or ""."""
    messages = {t.message for t in tests if not t.passed}
    if len(messages) == 1 and not any(t.passed for t in tests):
        (message,) = messages
        if message.startswith("the submission has no "):
            return message
    return ""


_IMPORT = re.compile(r"importing (ch\d\d)\.py ")


def _not_imported(tests) -> str:
    """The chapter module whose import failed every test of an exercise, or ""."""
    messages = {t.message for t in tests if not t.passed}
    if len(messages) == 1 and not any(t.passed for t in tests):
        m = _IMPORT.match(next(iter(messages)))
        if m:
            return m.group(1)
    return ""


def feedback_md(result: SubmissionResult) -> str:
    """A student-readable report: score per exercise, then what each failed test checked."""
    lines = [f"# Feedback for {result.student}", "",
             f"**Score: {_num(result.score)} / {_num(result.max_score)}**", ""]
    lines.append("Graded: " + (", ".join(f"`{f}`" for f in result.files) or
                               "nothing (no chNN.py file was found)"))
    late = _late_line(result)
    lines += [""] + ([f"> {late}"] if late else []) + [f"> Note: {n}" for n in result.notes]
    lines += [""] if result.notes or late else []
    lines += ["| Exercise | Points | Tests passed |", "|---|---|---|"]
    for ex, (score, top) in exercises_of(result).items():
        tests = [t for t in result.tests if t.exercise == ex]
        passed = "not submitted" if _not_submitted(tests) else \
            "not imported" if _not_imported(tests) else \
            f"{sum(t.passed for t in tests)} of {len(tests)}"
        lines.append(f"| {ex} | {_num(score)} / {_num(top)} | {passed} |")
    for ex, (score, top) in exercises_of(result).items():
        tests = [t for t in result.tests if t.exercise == ex]
        lines += ["", f"## Exercise {ex}", ""]
        missing = _not_submitted(tests)
        if missing:  # one line, not the same message under each of its tests
            lines.append(f"- ✗ not graded: {missing} ({_num(score)} / {_num(top)})")
            continue
        module = _not_imported(tests)
        if module:  # the import's message is in the notes above, once
            lines.append(f"- ✗ not graded: {module}.py could not be imported (see the note at "
                         f"the top) ({_num(score)} / {_num(top)})")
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
    found: set[str] = set()
    for r in results:
        found.update(exercises_of(r))
    exercises = sorted(found, key=lambda e: tuple(int(p) if p.isdigit() else 0
                                                  for p in e.split(".")))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    # total is the score after the late policy; raw_score before it
    writer.writerow(["student", *(f"ex-{e}" for e in exercises), "total", "max_score", "notes",
                     "raw_score", "hours_late"])
    for r in sorted(results, key=lambda r: r.student):
        per = exercises_of(r)
        writer.writerow([r.student, *(_num(per.get(e, (0, 0))[0]) for e in exercises),
                         _num(r.final), _num(r.max_score), "; ".join(r.notes), _num(r.score),
                         round(r.hours_late, 2)])
    _atomic_write(Path(path), buf.getvalue())


def class_summary(results: list[SubmissionResult]) -> tuple[str, str]:
    """Per exercise: mean points, share of students at full marks, most common failure.

    Returns the markdown and the CSV text of ``summary.md`` / ``summary.csv``.
    """
    from collections import Counter
    per: dict[str, list] = {}
    failures: dict[str, Counter] = {}
    for r in results:
        for ex, (score, top) in exercises_of(r).items():
            per.setdefault(ex, []).append((score, top))
        seen = {(t.exercise, t.message.splitlines()[0][:200] if t.message else "failed")
                for t in r.tests if not t.passed}
        for exercise, message in seen:  # counted once per student
            failures.setdefault(exercise, Counter())[message] += 1
    order = sorted(per, key=lambda e: tuple(int(p) for p in e.split(".")))
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["exercise", "max_points", "mean", "share_full_marks", "most_common_failure",
                "students_with_that_failure"])
    lines = [f"# Class summary ({len(results)} submissions)", "",
             "| Exercise | Mean | Full marks | Most common failure |", "|---|---|---|---|"]
    for ex in order:
        scores = per[ex]
        top = max(t for _, t in scores)
        mean = sum(s for s, _ in scores) / len(scores)
        full = sum(1 for s, t in scores if t > 0 and abs(s - t) < 1e-9) / len(scores)
        common, count = (failures.get(ex) or Counter({"": 0})).most_common(1)[0]
        w.writerow([ex, _num(top), round(mean, 3), round(full, 3), common, count])
        shown = (f"{common} ({count} students)" if count else "—").replace("|", r"\|")
        lines.append(f"| {ex} | {mean:.2f} / {_num(top)} | {full:.0%} | {shown} |")
    total = [r.final for r in results]
    if total:
        lines += ["", f"Total: mean {sum(total) / len(total):.2f} / "
                      f"{_num(max(r.max_score for r in results))}"]
    return "\n".join(lines) + "\n", buf.getvalue()


def canvas_csv(results: list[SubmissionResult], column: str, students=None) -> str:
    """A gradebook Canvas imports: Student, ID, SIS User ID, SIS Login ID, Section, column.

    `students` maps a result's student key to ``(name, lms_id)`` (from the intake of a Canvas
    download); the total after the late policy goes into `column` (Canvas matches it to the
    assignment by its "Name (id)" header).
    """
    students = students or {}
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["Student", "ID", "SIS User ID", "SIS Login ID", "Section", column])
    top = max((r.max_score for r in results), default=0)
    w.writerow(["Points Possible", "", "", "", "", _num(top)])
    for r in sorted(results, key=lambda r: r.student):
        name, lms_id = students.get(r.student, (r.student, ""))
        w.writerow([name, lms_id, "", "", "", _num(round(r.final, 2))])
    return buf.getvalue()

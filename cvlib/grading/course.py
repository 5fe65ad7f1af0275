"""An assignment's configuration: what is graded, for how many points, due when, late how.

One TOML file (``cvlib grade --config assignment.toml``)::

    [assignment]
    name = "Chapter 2: image formation"
    chapters = [2]                      # chapters whose hidden tests run
    exercises = ["2.1", "2.4", "2.7"]   # optional: only these exercises (default: all)
    due = 2027-01-15T23:59:00Z          # optional (TOML date-time; no zone = UTC)
    canvas_column = "Chapter 2 (12345)" # optional: the Canvas gradebook column to import into

    [points]                            # optional: points per exercise (the weights); the
    "2.1" = 10                          # hidden tests of an exercise share its points in
    "2.4" = 5                           # proportion to their own (default: the tests' points)

    [written]                           # optional: points of each written answer (graded by
    "6.2" = 4                           # hand; exported to written/ex-6.2.csv; default 5)

    [due]                               # optional: a chapter file's own due date, instead of
    ch03 = 2027-01-29T23:59:00Z         # [assignment] due, for times given per file

    [late]                              # optional
    grace_minutes = 15                  # no penalty within this
    per_day = 0.10                      # fraction of the score lost per started day late
    max_days = 7                        # later than this: score 0

    [limits]                            # optional: as the command-line options
    time = 10
    time_scale = 20
    budget = 300
    memory = "2G"

    [similarity]
    threshold = 0.9                     # report pairs of submissions at least this similar

Command-line options given explicitly win over the file. The submission time comes from a
Gradescope ``submission_metadata.json`` or a ``--times`` CSV: ``student,submitted_at``, or one
row per chapter file, ``student,file,time`` (a course hub's ``handins.csv``), where a student
is as late as their latest file against that file's due date; file dates are not used
(downloads reset them).

Examples
--------
>>> policy = LatePolicy(grace_minutes=15, per_day=0.1, max_days=3)
>>> policy.factor(0.1), policy.factor(2.5), policy.factor(30.0), policy.factor(80)
(1.0, 0.9, 0.8, 0.0)
>>> a = Assignment(due=_utc("2027-01-15T23:59:00Z", "due"),
...                due_files={"ch03.py": _utc("2027-01-29T23:59:00Z", "due")})
>>> a.hours_late({"ch02.py": _utc("2027-01-16T05:59:00Z", "t"),
...               "ch03.py": _utc("2027-01-29T12:00:00Z", "t")})
6.0
"""
from __future__ import annotations

import csv
import datetime as dt
import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

_KNOWN = {"assignment": {"name", "chapters", "exercises", "due", "canvas_column"},
          "points": None, "late": {"grace_minutes", "per_day", "max_days"},
          "limits": {"time", "budget", "memory", "time_scale"}, "similarity": {"threshold"},
          "written": None, "due": None}


@dataclass
class LatePolicy:
    grace_minutes: float = 0.0
    per_day: float = 0.0
    max_days: float = math.inf

    def factor(self, hours_late: float) -> float:
        """The share of the score kept for a submission `hours_late` after the due date."""
        if hours_late * 60 <= self.grace_minutes:
            return 1.0
        days = math.ceil(hours_late / 24 - 1e-9)
        if days > self.max_days:
            return 0.0
        return round(max(0.0, 1.0 - self.per_day * days), 6)


@dataclass
class Assignment:
    name: str = "assignment"
    chapters: list | None = None
    exercises: list | None = None
    due: dt.datetime | None = None
    due_files: dict = field(default_factory=dict)  # "ch03.py" -> its own due date
    canvas_column: str = ""
    points: dict = field(default_factory=dict)
    written: dict = field(default_factory=dict)  # max points of the written answers
    late: LatePolicy = field(default_factory=LatePolicy)
    limits: dict = field(default_factory=dict)
    threshold: float = 0.9
    source: str = ""

    def hours_late(self, submitted) -> float:
        """Hours after the due date of a submission time, or of the latest of the times
        ``{"ch02.py": datetime}`` of a submission's files, each against its own due date
        (``[due]``, else ``[assignment] due``); files of chapters not graded do not count."""
        if not isinstance(submitted, dict):
            submitted = {None: submitted}
        hours = 0.0
        for name, when in submitted.items():
            due = self.due_files.get(name, self.due)
            if due is None or when is None or not self._graded(name):
                continue
            hours = max(hours, (when - due).total_seconds() / 3600)
        return hours

    def _graded(self, filename) -> bool:
        if filename is None or self.chapters is None:
            return True
        digits = "".join(ch for ch in str(filename) if ch.isdigit())
        return not digits or int(digits) in self.chapters


def _utc(value, what: str) -> dt.datetime:
    if isinstance(value, str):
        try:
            value = dt.datetime.fromisoformat(value.replace("Z", "+00:00"))
        except ValueError:
            raise ValueError(f"{what} must be a date-time like 2027-01-15T23:59:00Z, "
                             f"got {value!r}") from None
    if isinstance(value, dt.date) and not isinstance(value, dt.datetime):
        value = dt.datetime.combine(value, dt.time(23, 59, 59))
    if not isinstance(value, dt.datetime):
        raise ValueError(f"{what} must be a date-time, got {value!r}")
    return value if value.tzinfo else value.replace(tzinfo=dt.timezone.utc)


def load(path) -> Assignment:
    """Read and check an assignment file; every error names the key and what it got."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"assignment file {path}: {exc}") from None
    for table, value in data.items():
        if table not in _KNOWN or not isinstance(value, dict):
            raise ValueError(f"assignment file {path}: unknown table [{table}] (known: "
                             f"{', '.join(_KNOWN)})")
        allowed = _KNOWN[table]
        if allowed is not None and set(value) - allowed:
            raise ValueError(f"assignment file {path}: unknown key(s) "
                             f"{', '.join(sorted(set(value) - allowed))} in [{table}]")
    a = data.get("assignment", {})
    out = Assignment(name=str(a.get("name", path.stem)), source=str(path),
                     canvas_column=str(a.get("canvas_column", "")))
    if "chapters" in a:
        if not (isinstance(a["chapters"], list) and a["chapters"]
                and all(isinstance(c, int) for c in a["chapters"])):
            raise ValueError(f"[assignment] chapters must be a list of chapter numbers, got "
                             f"{a['chapters']!r}")
        out.chapters = sorted(set(a["chapters"]))
    if "exercises" in a:
        ex = [str(e) for e in a["exercises"]]
        bad = [e for e in ex if not _is_exercise(e)]
        if bad:
            raise ValueError(f"[assignment] exercises must look like \"2.1\", got {bad}")
        out.exercises = ex
        if out.chapters is None:
            out.chapters = sorted({int(e.split(".")[0]) for e in ex})
    if "due" in a:
        out.due = _utc(a["due"], "[assignment] due")
    for key, when in data.get("due", {}).items():
        name = key if key.endswith(".py") else f"{key}.py"
        if not (len(name) == 7 and name.startswith("ch") and name[2:4].isdigit()):
            raise ValueError(f"[due] key {key!r} is not a chapter file like \"ch02\"")
        out.due_files[name] = _utc(when, f"[due] {key}")
    for ex, pts in data.get("points", {}).items():
        if not _is_exercise(ex) or isinstance(pts, bool) or not isinstance(pts, (int, float)) \
                or pts < 0:
            raise ValueError(f"[points] \"{ex}\" = {pts!r}: exercises like \"2.1\" and "
                             "non-negative numbers of points")
        out.points[ex] = float(pts)
    for ex, pts in data.get("written", {}).items():
        if not _is_exercise(ex) or isinstance(pts, bool) or not isinstance(pts, (int, float)) \
                or pts < 0:
            raise ValueError(f"[written] \"{ex}\" = {pts!r}: exercises like \"6.2\" and "
                             "non-negative numbers of points")
        out.written[ex] = float(pts)
    late = data.get("late", {})
    try:
        out.late = LatePolicy(float(late.get("grace_minutes", 0)), float(late.get("per_day", 0)),
                              float(late.get("max_days", math.inf)))
    except (TypeError, ValueError):
        raise ValueError(f"[late] values must be numbers, got {late!r}") from None
    if not 0 <= out.late.per_day <= 1:
        raise ValueError(f"[late] per_day must be a fraction between 0 and 1, got "
                         f"{out.late.per_day}")
    out.limits = dict(data.get("limits", {}))
    out.threshold = float(data.get("similarity", {}).get("threshold", 0.9))
    return out


def _is_exercise(text: str) -> bool:
    parts = str(text).split(".")
    return len(parts) == 2 and all(p.isdigit() for p in parts)


def weigh(result, assignment: Assignment):
    """Scale each test's points so that exercise E is worth ``assignment.points[E]``."""
    raw: dict[str, float] = {}
    for t in result.tests:
        raw[t.exercise] = raw.get(t.exercise, 0.0) + t.max_score
    given: dict[str, float] = {}
    last = {t.exercise: t for t in result.tests}
    for t in result.tests:
        if t.exercise in assignment.points and raw[t.exercise] > 0:
            top = assignment.points[t.exercise]
            if t is last[t.exercise]:  # the rounding remainder, so the exercise sums exactly
                t.max_score = round(top - given.get(t.exercise, 0.0), 4)
            else:
                t.max_score = round(t.max_score * top / raw[t.exercise], 4)
                given[t.exercise] = given.get(t.exercise, 0.0) + t.max_score
            t.score = t.max_score if t.passed else 0.0
    return result


def submission_times(path) -> dict:
    """``{student: submitted_at}`` from a CSV with columns student, submitted_at, or
    ``{student: {file: time}}`` from one with columns student, file, time (a hub's
    ``handins.csv``)."""
    out: dict = {}
    with open(path, newline="", encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            if {"student", "submitted_at"} <= set(row):
                out[row["student"]] = _utc(row["submitted_at"], f"{path}: submitted_at")
            elif {"student", "file", "time"} <= set(row):
                out.setdefault(row["student"], {})[row["file"]] = _utc(row["time"],
                                                                      f"{path}: time")
            else:
                raise ValueError(f"{path} needs the columns student, submitted_at (or student, "
                                 "file, time)")
    return out


def gradescope_time(metadata_file) -> dt.datetime | None:
    """The submission time in a Gradescope ``submission_metadata.json``, if there is one."""
    try:
        meta = json.loads(Path(metadata_file).read_text(encoding="utf-8"))
        return _utc(meta["created_at"], "created_at")
    except (OSError, KeyError, ValueError, TypeError):
        return None

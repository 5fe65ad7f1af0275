"""The course file (``course.toml``): who is in the class, who teaches it, when work is due.

::

    name = "Computer Vision, winter term"
    instructors = ["ballard"]
    students = ["ada", "alan", "grace"]      # the class list (or students_file = "class.txt")

    [due]                                   # per chapter file, ISO 8601 with a zone
    ch02 = "2027-01-15T23:59:00+00:00"
    ch03 = "2027-01-29T23:59:00+00:00"

    [hub]                                   # all optional
    port = 8000                             # the page students open
    state = "/srv/cvlib-hub"                # hub database, student environment, hand-in store
    home_root = "/home"                     # each student's Unix home is home_root/NAME
    student_group = "cvlib-students"        # the Unix groups of the course's accounts
    instructor_group = "cvlib-instructors"

    [late]                                  # optional: the grader's late policy
    grace_minutes = 15                      # no penalty within this
    per_day = 0.10                          # share of the score lost per started day late
    max_days = 7                            # later than this: score 0

Every hand-in keeps the server's time stamp, and a chapter file handed in after its due date
is recorded as late (in the store, in ``handins.csv`` of a collection and at the top of the
returned feedback); nothing is refused. ``cvlib hub grade`` gives the grader the course's due
dates and ``[late]`` policy (:meth:`Course.assignment_toml`) with the collected times, so a
student is as late as their latest graded chapter file against its own due date, and the
gradebook shows ``hours_late``, ``raw_score`` and the total after the penalty.

Examples
--------
>>> c = Course.from_text('instructors = ["teach"]\\nstudents = ["ada", "alan"]\\n'
...                      '[due]\\nch02 = "2027-01-15T23:59:00+00:00"')
>>> c.students, c.instructors
(['ada', 'alan'], ['teach'])
>>> c.is_late("ch02.py", "2027-01-16T00:00:00+00:00"), c.is_late("ch03.py", "2030-01-01T00:00:00+00:00")
(True, False)
>>> print(c.assignment_toml(chapters=[2]))
[assignment]
name = "cvlib course"
chapters = [2]
<BLANKLINE>
[due]
ch02 = 2027-01-15T23:59:00+00:00
<BLANKLINE>
"""
from __future__ import annotations

import json
import re
import tomllib
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

#: Hub user names: lower-case letters and digits, starting with a letter. They are also the
#: students' Unix account names, so they must be valid there and cannot hold path characters.
USERNAME = re.compile(r"^[a-z][a-z0-9]{0,31}$")
CHAPTER_FILE = re.compile(r"^ch(\d\d)\.py$")
LATE_KEYS = {"grace_minutes", "per_day", "max_days"}  # as in the grader's assignment file


def parse_time(text: str) -> datetime:
    """An ISO 8601 time with a zone (``Z`` allowed); naive times are refused."""
    if not isinstance(text, str):
        raise TypeError(f"a time must be a string like '2027-01-15T23:59:00+00:00', got {text!r}")
    when = datetime.fromisoformat(text.replace("Z", "+00:00"))
    if when.tzinfo is None:
        raise ValueError(f"time {text!r} has no zone; write e.g. '{text}+00:00'")
    return when


@dataclass
class Course:
    """A course file, checked: names valid, no one both student and instructor, due dates parse."""
    name: str = "cvlib course"
    instructors: list = field(default_factory=list)
    students: list = field(default_factory=list)
    due: dict = field(default_factory=dict)  # "ch02.py" -> aware datetime
    hub: dict = field(default_factory=dict)
    late: dict = field(default_factory=dict)  # grace_minutes, per_day, max_days

    @classmethod
    def from_text(cls, text: str, base: Path | None = None) -> "Course":
        data = tomllib.loads(text)
        unknown = set(data) - {"name", "instructors", "students", "students_file", "due", "hub",
                               "late"}
        if unknown:
            raise ValueError(f"course file: unknown keys {sorted(unknown)}")
        students = list(data.get("students", []))
        if "students_file" in data:
            path = Path(data["students_file"])
            path = path if path.is_absolute() or base is None else base / path
            students += [w for line in path.read_text().splitlines()
                         for w in [line.split("#")[0].strip()] if w]
        due = {}
        for key, value in dict(data.get("due", {})).items():
            fname = key if key.endswith(".py") else f"{key}.py"
            if not CHAPTER_FILE.match(fname):
                raise ValueError(f"course file: [due] key {key!r} is not a chapter like 'ch02'")
            due[fname] = parse_time(value)
        course = cls(name=str(data.get("name", cls.name)), instructors=list(data.get(
            "instructors", [])), students=students, due=due, hub=dict(data.get("hub", {})),
            late=dict(data.get("late", {})))
        course.check()
        return course

    @classmethod
    def load(cls, path) -> "Course":
        path = Path(path)
        return cls.from_text(path.read_text(encoding="utf-8"), base=path.parent)

    def check(self) -> None:
        for who in self.instructors + self.students:
            if not isinstance(who, str) or not USERNAME.match(who):
                raise ValueError(f"course file: user name {who!r} must be lower-case letters and "
                                 "digits, starting with a letter (at most 32)")
        both = set(self.instructors) & set(self.students)
        if both:
            raise ValueError(f"course file: {sorted(both)} listed as students and instructors")
        if len(set(self.students)) != len(self.students):
            raise ValueError("course file: a student is listed twice")
        if not self.instructors:
            raise ValueError("course file: name at least one instructor")
        unknown = set(self.late) - LATE_KEYS
        if unknown:
            raise ValueError(f"course file: unknown key(s) {sorted(unknown)} in [late] (known: "
                             f"{', '.join(sorted(LATE_KEYS))})")
        for key, value in self.late.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
                raise ValueError(f"course file: [late] {key} must be a non-negative number, got "
                                 f"{value!r}")
        if self.late.get("per_day", 0) > 1:
            raise ValueError(f"course file: [late] per_day is a share of the score, at most 1; "
                             f"got {self.late['per_day']}")

    def is_late(self, filename: str, when) -> bool:
        """Was `filename` (``ch02.py``) handed in at `when` (datetime or ISO text) after its due date?"""
        due = self.due.get(filename)
        if due is None:
            return False
        when = parse_time(when) if isinstance(when, str) else when
        return when > due

    def assignment_toml(self, chapters=None) -> str:
        """The grader's assignment file (``cvlib grade --config``) for this course: its name,
        the chapters graded, each chapter file's due date and the ``[late]`` policy."""
        lines = ["[assignment]", f"name = {json.dumps(self.name)}"]
        if chapters:
            lines.append(f"chapters = [{', '.join(str(int(c)) for c in chapters)}]")
        if self.due:
            lines += ["", "[due]"] + [f"{name[:-3]} = {when.isoformat()}"
                                      for name, when in sorted(self.due.items())]
        if self.late:
            lines += ["", "[late]"]
            lines += [f"{key} = {value}" for key, value in sorted(self.late.items())]
        return "\n".join(lines) + "\n"

    def to_json(self) -> dict:
        return {"name": self.name, "instructors": self.instructors, "students": self.students,
                "due": {k: v.isoformat() for k, v in self.due.items()}, "hub": self.hub,
                "late": self.late}

    @classmethod
    def from_json(cls, data: dict) -> "Course":
        return cls(name=data["name"], instructors=data["instructors"], students=data["students"],
                   due={k: parse_time(v) for k, v in data["due"].items()}, hub=data["hub"],
                   late=dict(data.get("late", {})))


"""The hand-in store: every hand-in kept with its time stamp, collected into the grader's layout.

Layout under the store folder (owned by the hub's user; on one machine ``root:<instructors>``
mode 2750, so students cannot list or read it and the instructors' accounts can)::

    handins/NAME/20270115T235912.123456Z/ch02.py     one folder per hand-in, never changed
    handins/NAME/20270115T235912.123456Z/handin.json {"student", "time", "files": {name: sha256},
                                                      "late": [names handed in after their due date]}
    feedback/NAME/feedback.md, results.json          what was returned to NAME

Only the hub's exchange service writes hand-ins (:mod:`.service`), with the name the hub
vouches for and its own clock; a student's request names files and contents, never a student
or a time. :func:`collect` takes, for every student and every chapter file, the latest version
handed in, and writes the folder-per-student layout ``cvlib grade --batch`` grades.

Examples
--------
>>> import tempfile
>>> store = Store(tempfile.mkdtemp())
>>> meta = store.record("ada", {"ch02.py": b"x = 1\\n"}, when="2027-01-15T12:00:00+00:00")
>>> meta["files"]["ch02.py"][:12], meta["late"]
('9e26bf369911', [])
>>> store.record("ada", {"../ch02.py": b""})
Traceback (most recent call last):
...
cvlib.classroom.exchange.HandinError: '../ch02.py' is not a chapter file name like ch02.py
"""
from __future__ import annotations

import csv
import hashlib
import json
import os
import shutil
from datetime import datetime, timezone
from pathlib import Path

from .course import CHAPTER_FILE, USERNAME, Course, parse_time

MAX_FILE_BYTES = 1_000_000   # a chapter file is a few kB; a megabyte is generous
MAX_FILES = 12               # chapters 1-6, with room to spare
MAX_HANDINS = 500            # per student: a hand-in loop cannot fill the disk


class HandinError(ValueError):
    """A hand-in that is refused; the message is shown to the student."""


def stamp(when: datetime) -> str:
    """A folder name that sorts in time order: ``20270115T235912.123456Z``."""
    return when.astimezone(timezone.utc).strftime("%Y%m%dT%H%M%S.%fZ")


def _now() -> datetime:
    return datetime.now(timezone.utc)


class Store:
    """The hand-ins and returned feedback under one folder; `course` gives the due dates."""

    def __init__(self, root, course: Course | None = None):
        self.root = Path(root)
        self.course = course or Course(instructors=["nobody"])

    # --- hand-ins ------------------------------------------------------------------------
    @staticmethod
    def check_files(files: dict) -> None:
        if not isinstance(files, dict) or not files:
            raise HandinError("nothing to hand in: give at least one chNN.py file")
        if len(files) > MAX_FILES:
            raise HandinError(f"at most {MAX_FILES} files in one hand-in, got {len(files)}")
        for name, data in files.items():
            if not isinstance(name, str) or not CHAPTER_FILE.match(name):
                raise HandinError(f"{name!r} is not a chapter file name like ch02.py")
            if not isinstance(data, bytes):
                raise HandinError(f"{name}: the contents must be bytes")
            if len(data) > MAX_FILE_BYTES:
                raise HandinError(f"{name} is {len(data)} bytes; at most {MAX_FILE_BYTES}")

    def record(self, student: str, files: dict, when=None) -> dict:
        """Keep one hand-in of `student` (``{"ch02.py": bytes}``) with time `when` (default now)."""
        if not isinstance(student, str) or not USERNAME.match(student):
            raise HandinError(f"{student!r} is not a user name of this course")
        self.check_files(files)
        when = _now() if when is None else (parse_time(when) if isinstance(when, str) else when)
        home = self.root / "handins" / student
        home.mkdir(parents=True, exist_ok=True)
        if sum(1 for _ in home.iterdir()) >= MAX_HANDINS:
            raise HandinError(f"{MAX_HANDINS} hand-ins already; ask your instructor")
        folder = home / stamp(when)
        while folder.exists():  # two hand-ins in the same microsecond: keep both, in order
            when = when.replace(microsecond=(when.microsecond + 1) % 1_000_000)
            folder = home / stamp(when)
        tmp = home / f".incoming-{os.getpid()}-{folder.name}"
        tmp.mkdir()
        for name, data in sorted(files.items()):
            (tmp / name).write_bytes(data)
        meta = {"student": student, "time": when.isoformat(),
                "files": {n: hashlib.sha256(d).hexdigest() for n, d in sorted(files.items())},
                "late": sorted(n for n in files if self.course.is_late(n, when))}
        (tmp / "handin.json").write_text(json.dumps(meta, indent=1) + "\n")
        tmp.rename(folder)  # a hand-in appears whole or not at all
        return meta

    def students(self) -> list[str]:
        base = self.root / "handins"
        return sorted(p.name for p in base.iterdir() if p.is_dir()) if base.is_dir() else []

    def history(self, student: str) -> list[dict]:
        """Every hand-in of `student`, oldest first."""
        base = self.root / "handins" / student
        if not USERNAME.match(student) or not base.is_dir():
            return []
        return [json.loads((d / "handin.json").read_text())
                for d in sorted(base.iterdir()) if (d / "handin.json").is_file()]

    def latest(self, student: str) -> dict:
        """``{"ch02.py": (folder, meta)}``: the latest hand-in of each chapter file."""
        base = self.root / "handins" / student
        out = {}
        for meta in self.history(student):
            for name in meta["files"]:
                out[name] = (base / stamp(parse_time(meta["time"])), meta)
        return out

    def collect(self, out, students=None) -> list[dict]:
        """Write ``out/NAME/chNN.py`` (latest of each) for every student; return the manifest.

        The manifest rows (also written by :func:`write_manifest`): student, file, time, late,
        sha256, number of hand-ins of that file.
        """
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        rows = []
        for student in students or self.students():
            latest = self.latest(student)
            if not latest:
                continue
            (out / student).mkdir(exist_ok=True)
            counts = {}
            for meta in self.history(student):
                for name in meta["files"]:
                    counts[name] = counts.get(name, 0) + 1
            for name, (folder, meta) in sorted(latest.items()):
                shutil.copyfile(folder / name, out / student / name)
                rows.append({"student": student, "file": name, "time": meta["time"],
                             "late": name in meta["late"], "sha256": meta["files"][name],
                             "handins": counts[name]})
        return rows

    # --- feedback ------------------------------------------------------------------------
    def keep_feedback(self, student: str, files: dict) -> Path:
        """Keep what was returned to `student` (``{"feedback.md": bytes, ...}``)."""
        if not USERNAME.match(student):
            raise HandinError(f"{student!r} is not a user name of this course")
        folder = self.root / "feedback" / student
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            if "/" in name or name.startswith("."):
                raise ValueError(f"feedback file name {name!r}")
            (folder / name).write_bytes(data)
        return folder

    def feedback(self, student: str) -> dict:
        folder = self.root / "feedback" / student
        if not USERNAME.match(student) or not folder.is_dir():
            return {}
        return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def write_manifest(rows: list[dict], path) -> None:
    """``handins.csv``: one row per student and chapter file, with its time and lateness."""
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, ["student", "file", "time", "late", "sha256", "handins"])
        writer.writeheader()
        writer.writerows(rows)

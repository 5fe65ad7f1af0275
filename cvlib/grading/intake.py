"""Intake: turn what an instructor downloaded into one folder of ``chNN.py`` files per student.

Accepted layouts (:func:`intake`):

* **a folder per student** (``subs/ada/ch02.py``, at any depth inside the student's folder);
* **a flat folder** as an LMS exports it, the student's name and ids in each file name:
  Canvas writes ``lastfirst_12345_678901_ch02.py`` (``_late_`` after the name for a late
  submission, ``-1`` before the suffix for a file renamed on upload);
* **a zip** of either (read in memory: no path leaves the extraction folder, sizes capped).

File names are matched leniently: ``ch02.py``, ``Ch02.py``, ``ch2.py``, ``ch02 (1).py``,
``ch02-1.py``, ``ch02_2.py`` are all taken as ``ch02.py`` (the exact name wins over a renamed
copy, and a higher copy number over a lower one). Every file is reported, taken or ignored, with
the reason (:class:`Entry`); the submission itself is only read, never changed: the normalised
copy goes into a folder of the grader's.

Examples
--------
>>> chapter_name("ch02 (1).py"), chapter_name("Ch2.py"), chapter_name("notes.py")
('ch02.py', 'ch02.py', None)
>>> canvas_name("smithjane_late_12345_678901_ch02-1.py")
('smithjane_12345', 'smithjane', '12345', True, 'ch02-1.py')
"""
from __future__ import annotations

import csv
import io
import os
import re
import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

from .submissions import SKIP_DIRS, _read_regular

_CHAPTER = re.compile(r"ch0?(\d)(?:\s*\((\d+)\)|[-_ ](\d+))?\.py", re.I)
_CANVAS = re.compile(r"(?P<name>[A-Za-z0-9-]+?)(?P<late>_late)?_(?P<id>\d+)_(?P<sub>\d+)_"
                     r"(?P<file>.+)", re.I)
MAX_ZIP_BYTES = 200 * 1024 ** 2
MAX_MEMBER_BYTES = 2 * 1024 ** 2


@dataclass
class Entry:
    """One file of the download: whose, what became of it, and why."""
    student: str
    file: str          # as found, relative to the download
    action: str        # "taken as ch02.py" or "ignored"
    reason: str = ""


@dataclass
class Student:
    key: str           # folder name in the graded layout (name_id for LMS downloads)
    name: str = ""
    lms_id: str = ""
    late: bool = False


def chapter_name(filename: str) -> str | None:
    """The ``chNN.py`` a (possibly renamed) file stands for, or None."""
    m = _CHAPTER.fullmatch(filename.strip())
    return f"ch{int(m.group(1)):02d}.py" if m else None


def _copy_number(filename: str) -> int:
    m = _CHAPTER.fullmatch(filename.strip())
    return int(m.group(2) or m.group(3) or 0) if m else 0


def canvas_name(filename: str):
    """``(key, name, id, late, file)`` of a Canvas-style download name, or None."""
    m = _CANVAS.fullmatch(filename)
    if not m:
        return None
    name, lms_id = m.group("name").lower(), m.group("id")
    return f"{name}_{lms_id}", name, lms_id, bool(m.group("late")), m.group("file")


class Intake:
    """The result of :func:`intake`: a graded layout, the students and the report."""

    def __init__(self, folder: Path):
        self.folder = folder                    # one subfolder per student, chNN.py inside
        self.students: dict[str, Student] = {}
        self.entries: list[Entry] = []
        self._chosen: dict[tuple[str, str], tuple[int, int, str, bytes]] = {}

    def offer(self, student: Student, shown: str, filename: str, path: Path | None,
              data: bytes | None = None):
        """Consider one file of `student` (read from `path`, or given as `data`)."""
        self.students.setdefault(student.key, student)
        chapter = chapter_name(filename)
        if chapter is None:
            why = ("notebooks are not graded: submit the chapter's .py file (e.g. ch02.py)"
                   if filename.endswith(".ipynb") else "not a chapter file (chNN.py)")
            self.entries.append(Entry(student.key, shown, "ignored", why))
            return
        if data is None:
            data, note = _read_regular(path)
            if data is None:
                self.entries.append(Entry(student.key, shown, "ignored", note))
                return
        exact = filename == chapter
        rank = (1 if exact else 0, _copy_number(filename))
        key = (student.key, chapter)
        if key in self._chosen:
            old = self._chosen[key]
            if rank <= old[:2]:
                self.entries.append(Entry(student.key, shown, "ignored",
                                          f"{old[2]} is graded as {chapter} instead"))
                return
            self._drop(key, f"{shown} is graded as {chapter} instead")
        self._chosen[key] = (*rank, shown, data, filename)

    def _drop(self, key, why):
        old = self._chosen.pop(key)
        self.entries.append(Entry(key[0], old[2], "ignored", why))

    def finish(self) -> "Intake":
        for student in self.students:  # a student with no chapter file is graded 0, not skipped
            (self.folder / student).mkdir(parents=True, exist_ok=True)
        for (student, chapter), (_, _, shown, data, name) in sorted(self._chosen.items()):
            (self.folder / student / chapter).write_bytes(data)
            renamed = "" if name == chapter else f"renamed from {name}"
            self.entries.append(Entry(student, shown, f"taken as {chapter}", renamed))
        self.entries.sort(key=lambda e: (e.student, e.file))
        return self

    def notes(self, student: str) -> list[str]:
        """What the student should be told about their files (renamed, ignored)."""
        out = []
        for e in self.entries:
            if e.student != student:
                continue
            if e.action == "ignored" and (chapter_name(Path(e.file).name) or "link" in e.reason
                                          or e.file.endswith((".py", ".ipynb"))):
                out.append(f"{e.file} was ignored: {e.reason}")
            elif e.action.startswith("taken") and e.reason:
                out.append(f"{e.file} was graded as {e.action[len('taken as '):]}")
        return out

    def report_csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["student", "file", "action", "reason"])
        for e in self.entries:
            w.writerow([e.student, e.file, e.action, e.reason])
        return buf.getvalue()

    def summary(self) -> str:
        taken = sum(e.action.startswith("taken") for e in self.entries)
        graded = len({student for student, _ in self._chosen} | {
            e.student for e in self.entries if e.action.startswith("taken")})
        return (f"intake: {len(self.students)} students ({graded} with a chapter file), "
                f"{taken} files taken, {len(self.entries) - taken} ignored")


def _walk(root: Path):
    """Files and links under `root` (never through a link), skipping hidden and system folders."""
    found = []
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and d not in SKIP_DIRS)
        for name in filenames:
            if not name.startswith("."):
                p = Path(dirpath) / name
                found.append((p, p.relative_to(root)))
        for d in dirnames:
            if os.path.islink(Path(dirpath) / d):
                p = Path(dirpath) / d
                found.append((p, p.relative_to(root)))
    return sorted(found)


def _from_folder(source: Path, it: Intake):
    flat = [p for p in sorted(source.iterdir()) if not p.name.startswith(".")
            and p.name not in SKIP_DIRS and (p.is_file() or p.is_symlink())]
    dirs = [p for p in sorted(source.iterdir()) if p.is_dir() and not p.is_symlink()
            and not p.name.startswith(".") and p.name not in SKIP_DIRS]
    for d in dirs:                       # a folder per student
        student = Student(d.name)
        it.students.setdefault(d.name, student)
        for p, rel in _walk(d):
            it.offer(student, f"{d.name}/{rel}", p.name, p)
    flat = [p for p in flat if not p.is_symlink() or chapter_name(p.name) or canvas_name(p.name)]
    for p in flat:                       # LMS names, or a single student's files
        parsed = canvas_name(p.name)
        if parsed:
            key, name, lms_id, late, filename = parsed
            it.offer(Student(key, name, lms_id, late), p.name, filename, p)
        elif chapter_name(p.name) and not dirs:
            it.offer(Student(source.name), p.name, p.name, p)
        else:
            it.entries.append(Entry("", p.name, "ignored",
                                    "not in a student's folder and not named as an LMS "
                                    "download (name_id_submission_chNN.py)"))
    for d in sorted(source.iterdir()):
        if d.is_symlink() and not d.name.startswith("."):  # listed, graded as empty, explained
            it.students.setdefault(d.name, Student(d.name))
            it.entries.append(Entry(d.name, d.name, "ignored",
                                    f"{d.name} is a symbolic link; submit the folder or file "
                                    "itself"))


def _extract(zip_path: Path, dest: Path):
    """Extract regular files of a zip safely (no absolute or '..' paths, bounded sizes)."""
    total = 0
    with zipfile.ZipFile(zip_path) as zf:
        for info in zf.infolist():
            name = info.filename.replace("\\", "/")
            parts = [p for p in name.split("/") if p not in ("", ".")]
            if not parts or ".." in parts or name.startswith("/"):
                continue
            if info.is_dir():  # an empty student folder is a student too
                dest.joinpath(*parts).mkdir(parents=True, exist_ok=True)
                continue
            if info.file_size > MAX_MEMBER_BYTES or (info.external_attr >> 16) & 0o170000 \
                    not in (0, 0o100000):
                continue  # too large, or a symbolic link / device stored in the zip
            total += info.file_size
            if total > MAX_ZIP_BYTES:
                raise ValueError(f"{zip_path} holds more than {MAX_ZIP_BYTES >> 20} MB")
            target = dest.joinpath(*parts)
            target.parent.mkdir(parents=True, exist_ok=True)
            with zf.open(info) as src:
                target.write_bytes(src.read(MAX_MEMBER_BYTES + 1)[:MAX_MEMBER_BYTES])


def intake_one(source, work) -> Intake:
    """One student's submission (a folder at any depth, or one file) into `work`/graded."""
    source, work = Path(source), Path(work)
    folder = work / "graded"
    folder.mkdir(parents=True, exist_ok=True)
    it = Intake(folder)
    student = Student(source.name)
    it.students[student.key] = student
    if source.is_file() or source.is_symlink():
        it.offer(student, source.name, source.name, source)
    else:
        for p, rel in _walk(source):
            it.offer(student, str(rel), p.name, p)
    return it.finish()


def intake(source, work) -> Intake:
    """Read the download `source` (folder or zip) into `work`/graded, one folder per student."""
    source, work = Path(source), Path(work)
    folder = work / "graded"
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    it = Intake(folder)
    if source.is_file() and zipfile.is_zipfile(source):
        unpacked = Path(tempfile.mkdtemp(prefix="cvlib-intake-", dir=work))
        try:
            _extract(source, unpacked)
            tops = [p for p in unpacked.iterdir() if not p.name.startswith(".")
                    and p.name not in SKIP_DIRS]
            # a zip of one folder holding the class: look inside it
            root = tops[0] if len(tops) == 1 and tops[0].is_dir() else unpacked
            _from_folder(root, it)
        finally:
            shutil.rmtree(unpacked, ignore_errors=True)
    elif source.is_dir():
        _from_folder(source, it)
    else:
        raise ValueError(f"{source} is neither a folder nor a zip file")
    return it.finish()

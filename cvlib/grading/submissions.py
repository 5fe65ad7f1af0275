"""Find and read a submission's chapter files without ever changing the submission.

A submission is a folder holding any ``chNN.py`` files (at any depth; the shallowest wins) or a
single ``chNN.py`` file. Files are opened read-only with ``O_NOFOLLOW | O_NONBLOCK`` and read
only if they are regular files of reasonable size: a symbolic link (which could point at the
instructor's solutions), a FIFO or a device is refused with a note for the student. Nothing is
ever written, moved or deleted.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "ch02.py").write_text("x = 1\\n")
>>> files, notes = read_submission(d)
>>> sorted(files), notes
(['ch02.py'], [])
"""
from __future__ import annotations

import os
import re
import stat
from pathlib import Path

CHAPTER_FILE = re.compile(r"ch\d\d\.py")
MAX_FILE_BYTES = 2 * 1024 ** 2
SKIP_DIRS = {"__pycache__", "__MACOSX", ".ipynb_checkpoints", ".git", "node_modules"}


def _read_regular(path: Path) -> tuple[bytes | None, str]:
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError as exc:
        if os.path.islink(path):
            return None, f"{path.name} is a symbolic link; submit the file itself"
        return None, f"{path.name} could not be read ({exc.strerror})"
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            return None, f"{path.name} is not a regular file"
        if info.st_size > MAX_FILE_BYTES:
            return None, f"{path.name} is larger than {MAX_FILE_BYTES >> 20} MB"
        chunks = []
        while chunk := os.read(fd, 1 << 20):
            chunks.append(chunk)
        return b"".join(chunks), ""
    finally:
        os.close(fd)


def chapter_files(submission: Path) -> tuple[dict[str, Path], list[str]]:
    """``{"ch02.py": path}`` of a submission folder or file, and notes on what was skipped."""
    submission = Path(submission)
    notes: list[str] = []
    if os.path.islink(submission):
        return {}, [f"{submission.name} is a symbolic link; submit the folder or file itself"]
    if submission.is_file():
        if CHAPTER_FILE.fullmatch(submission.name):
            return {submission.name: submission}, notes
        return {}, [f"{submission.name} is not named chNN.py (for example ch02.py)"]
    found: dict[str, tuple[int, Path]] = {}
    for dirpath, dirnames, filenames in os.walk(submission, followlinks=False):
        depth = len(Path(dirpath).relative_to(submission).parts)
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and d not in SKIP_DIRS)
        for name in sorted(filenames):
            if not CHAPTER_FILE.fullmatch(name):
                continue
            path = Path(dirpath) / name
            if name in found:
                kept = found[name][1].relative_to(submission)
                notes.append(f"{path.relative_to(submission)} was ignored: {kept} is graded")
                continue
            found[name] = (depth, path)
    return {name: path for name, (_, path) in sorted(found.items())}, notes


def read_submission(submission: Path) -> tuple[dict[str, bytes], list[str]]:
    """The bytes of each chapter file of `submission`, and notes for the student."""
    paths, notes = chapter_files(submission)
    files = {}
    for name, path in paths.items():
        data, note = _read_regular(path)
        if data is None:
            notes.append(note)
        else:
            files[name] = data
    return files, notes


def students(folder: Path) -> list[tuple[str, Path]]:
    """``(student, path)``: one per subfolder of a batch folder (symlinks listed, then refused)."""
    out = []
    for entry in sorted(Path(folder).iterdir()):
        if entry.name.startswith(".") or entry.name in SKIP_DIRS:
            continue
        if entry.is_dir() or os.path.islink(entry):
            out.append((entry.name, entry))
    return out

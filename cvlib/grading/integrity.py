"""The grader's own files, hashed: a change between two submissions is refused.

Under ``--isolation process`` (asked for explicitly) a submission could rewrite the hidden tests,
the solutions or the cvlib the hidden tests compute their references with, and every later
submission would be graded by what it wrote. :func:`snapshot` hashes those files once, when
grading starts; :func:`verify` is called after each submission (``process`` isolation; in
namespaces, where student code cannot reach them, after a grading process's last one) and
raises :class:`Tampered` naming what changed, so grading stops instead of trusting them.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "test_ch09.py").write_text("x = 1\\n")
>>> before = snapshot([d])
>>> verify(before)
>>> _ = (d / "test_ch09.py").write_text("x = 2\\n")
>>> verify(before)
Traceback (most recent call last):
...
cvlib.grading.integrity.Tampered: the grader's files changed while grading: ...test_ch09.py (changed)...
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

SUFFIXES = (".py", ".toml", ".csv", ".json", ".npy", ".npz")
SKIP = {"__pycache__", ".ipynb_checkpoints"}


class Tampered(RuntimeError):
    """A hashed file of the grader changed, appeared or disappeared."""


def _files(folder: Path):
    if folder.is_file():
        yield folder
        return
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if d not in SKIP)
        for name in sorted(filenames):
            if name.endswith(SUFFIXES):
                yield Path(dirpath) / name


def _hashes(folders) -> dict[str, str]:
    out = {}
    for folder in folders:
        folder = Path(folder)
        if not folder.exists():
            continue
        for f in _files(folder):
            try:
                out[str(f)] = hashlib.sha256(f.read_bytes()).hexdigest()
            except OSError:
                out[str(f)] = "unreadable"
    return out


def snapshot(folders) -> dict:
    """The sha256 of every source and data file under `folders` (files or folders)."""
    folders = [str(Path(f).resolve()) for f in folders]
    return {"folders": folders, "hashes": _hashes(folders)}


def verify(before: dict, when: str = "") -> None:
    """Raise :class:`Tampered` if the files of `before` are not exactly as they were."""
    if not before:
        return
    old, now = before["hashes"], _hashes(before["folders"])
    changed = sorted(p for p in old if now.get(p) != old[p])
    added = sorted(p for p in now if p not in old)
    if changed or added:
        shown = [f"{p} ({'removed' if p not in now else 'changed'})" for p in changed[:5]]
        shown += [f"{p} (new)" for p in added[:5]]
        more = len(changed) + len(added) - len(shown)
        raise Tampered("the grader's files changed " + (when or "while grading")
                       + ": " + ", ".join(shown) + (f" and {more} more" if more > 0 else "")
                       + "; grading stopped. Restore them (git checkout), and grade with "
                       "--isolation full, where student code cannot reach them")

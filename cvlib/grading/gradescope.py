"""``cvlib gradescope``: the autograder zip Gradescope builds its image from.

``cvlib gradescope --out autograder.zip --config assignment.toml`` writes a zip holding, at its
top level (Gradescope unpacks it into ``/autograder/source``, runs ``setup.sh`` there once and
copies ``run_autograder`` to ``/autograder/run_autograder``):

* ``setup.sh``: run once when Gradescope builds the image: Python 3.11, a virtual environment
  with the project's exact pins (``environment.txt``), util-linux for the sandbox;
* ``run_autograder``: run for every submission: ``cvlib grade /autograder/submission --out
  /autograder/results --config assignment.toml`` (the submission time, for the late policy,
  from ``/autograder/submission_metadata.json``); if grading itself fails it still writes a
  ``results.json`` that says so, so Gradescope never records "no result";
* the grader's sources: ``cvlib/``, ``tests/exercises/`` (the hidden tests), ``exercises/``
  (the stubs handed out), ``pyproject.toml``, ``environment.txt`` and ``assignment.toml``.

No solution is included: the hidden tests compute their expected values themselves. The
environment variable ``AUTOGRADER`` (default ``/autograder``) moves the whole layout, which is
how the tests run the zip in a Gradescope-shaped temporary folder.
"""
from __future__ import annotations

import stat
import zipfile
from pathlib import Path

from . import course
from .runner import ROOT

SETUP = r"""#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder image (Ubuntu).
set -euo pipefail
AG="${AUTOGRADER:-/autograder}"
cd "$AG/source"
if ! command -v python3.11 >/dev/null; then
    apt-get update
    apt-get install -y --no-install-recommends python3.11 python3.11-venv
fi
command -v unshare >/dev/null || apt-get install -y --no-install-recommends util-linux
python3.11 -m venv "$AG/venv"
"$AG/venv/bin/pip" install --no-cache-dir -r environment.txt
"$AG/venv/bin/pip" install --no-cache-dir --no-deps -e .
# grade nothing once, so that a broken image fails here and not on the first student
"$AG/venv/bin/python" -m cvlib grade --help >/dev/null
"""

RUN = r"""#!/usr/bin/env bash
# Gradescope runs this for every submission. AUTOGRADER (default /autograder) moves the layout.
set -uo pipefail
AG="${AUTOGRADER:-/autograder}"
PY="${CVLIB_PYTHON:-$AG/venv/bin/python}"
mkdir -p "$AG/results"
cd "$AG/source"
"$PY" -m cvlib grade "$AG/submission" --out "$AG/results" --config "$AG/source/assignment.toml" \
    --isolation __ISOLATION__ --no-progress 2>"$AG/results/grader.log"
status=$?
if [ ! -s "$AG/results/results.json" ]; then
    # grading itself failed: still a result that says so, never "no result"
    printf '{"score": 0, "output": "The autograder could not grade this submission (exit status %s): tell your instructor (the reason is in results/grader.log)."}\n' \
        "$status" > "$AG/results/results.json"
fi
exit 0
"""

#: what the zip carries besides the two scripts, relative to the project root
SOURCES = ("cvlib", "tests/exercises", "exercises", "pyproject.toml", "environment.txt")
SKIP = {"__pycache__", ".ipynb_checkpoints"}


def _add(zf: zipfile.ZipFile, path: Path, arc: str, executable=False):
    info = zipfile.ZipInfo(arc, date_time=(2020, 1, 1, 0, 0, 0))
    mode = 0o755 if executable else 0o644
    info.external_attr = (stat.S_IFREG | mode) << 16
    info.compress_type = zipfile.ZIP_DEFLATED
    zf.writestr(info, path.read_bytes() if isinstance(path, Path) else path)


def build(out, *, config=None, chapters=None, isolation: str = "auto", root: Path = ROOT
          ) -> Path:
    """Write the autograder zip `out` for the assignment `config` (or just `chapters`)."""
    out, root = Path(out), Path(root)
    if config is not None:
        assignment_text = Path(config).read_text(encoding="utf-8")
        course.load(config)  # refuse a broken file now, not on the first student
    elif chapters:
        assignment_text = f"[assignment]\nchapters = {sorted(int(c) for c in chapters)}\n"
    else:
        raise ValueError("give --config ASSIGNMENT.toml or --chapters N,M")
    if isolation not in ("auto", "full", "userns", "process"):
        raise ValueError(f"`isolation` must be auto, full, userns or process; got {isolation!r}")
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w") as zf:
        _add(zf, SETUP, "setup.sh", executable=True)
        _add(zf, RUN.replace("__ISOLATION__", isolation), "run_autograder", executable=True)
        for name in SOURCES:
            src = root / name
            files = [src] if src.is_file() else sorted(
                p for p in src.rglob("*") if p.is_file()
                and not any(part in SKIP for part in p.relative_to(root).parts)
                and p.suffix not in (".pyc",))
            for f in files:
                _add(zf, f, str(f.relative_to(root)))
        _add(zf, assignment_text, "assignment.toml")
    return out


def main(args) -> int:
    import sys
    try:
        chapters = [int(c) for c in args.chapters.split(",")] if args.chapters else None
        path = build(args.out, config=args.config, chapters=chapters,
                     isolation=args.isolation)
    except (ValueError, OSError) as exc:
        print(f"cvlib gradescope: {exc}", file=sys.stderr)
        return 2
    with zipfile.ZipFile(path) as zf:
        n = len(zf.namelist())
    print(f"autograder: {path} ({n} files; upload it as the assignment's autograder zip)")
    return 0

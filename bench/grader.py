"""Grader throughput: ``cvlib grade --batch --jobs 2`` on a folder of 50 submissions."""
from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _submissions(folder: Path, n: int = 50) -> dict:
    """A mix: copies of the solutions, of the stubs, and of the hostile corpus (if present)."""
    kinds = {"correct": ROOT / "solutions", "stub": ROOT / "exercises"}
    corpus = ROOT / "tests" / "grading" / "corpus"
    hostile = sorted(p for p in corpus.iterdir() if p.is_dir()) if corpus.exists() else []
    made = {"correct": 0, "stub": 0, "hostile": 0}
    for k in range(n):
        dest = folder / f"student{k:02d}"
        if hostile and k % 5 == 4:
            shutil.copytree(hostile[(k // 5) % len(hostile)], dest)
            made["hostile"] += 1
            continue
        kind = "stub" if k % 5 == 3 else "correct"
        dest.mkdir()
        for f in kinds[kind].glob("ch[0-9][0-9].py"):
            shutil.copy(f, dest / f.name)
        made[kind] += 1
    return made


def grader_throughput(n: int = 50, jobs: int = 2) -> dict | None:
    try:
        import cvlib.grading  # noqa: F401
    except ImportError:
        print("    (no cvlib.grading yet: grader throughput not measured)")
        return None
    with tempfile.TemporaryDirectory() as tmp:
        subs, out = Path(tmp) / "subs", Path(tmp) / "out"
        subs.mkdir()
        mix = _submissions(subs, n)
        start = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "cvlib", "grade", "--batch", str(subs),
                               "--out", str(out), "--jobs", str(jobs)],
                              capture_output=True, text=True, cwd=ROOT)
        seconds = time.perf_counter() - start
    per_minute = n / seconds * 60
    print(f"    grader: {n} submissions in {seconds:.1f} s = {per_minute:.0f}/min "
          f"(exit {proc.returncode})")
    return dict(submissions=n, jobs=jobs, seconds=seconds, per_minute=per_minute,
                per_submission_s=seconds * jobs / n, mix=mix, exit_code=proc.returncode)

"""Grader throughput: ``cvlib grade --batch --jobs 2`` on a class of 50 submissions.

The class is a fixed mix: correct submissions (every chapter's solution file), wrong ones (the
generated stubs, an empty folder, and the wrong-answer cases of the grading corpus), and hostile
ones from the corpus (time-outs, crashes, fork and memory bombs, escape attempts: each costs
what the sandbox lets it cost). Every corpus case holds ``ch02.py``; the other chapters'
solutions are added, so that each student is graded on the whole book so far.

With ``chapter=N`` the class is graded on one chapter (``--chapters N``), as a course grades an
assignment: every student folder holds only ``chNN.py`` (the solution, the stub, or the corpus
case; the corpus is written against Chapter 2, so N = 2 is the chapter where its hostile acts
land).

Reported: wall clock, submissions a minute, grading-process time per submission (wall clock x
jobs / submissions), the grader's own ``execution_time`` per kind of submission, and the
*per-submission overhead*: the execution time of a correct submission minus the time the same
hidden tests take when pytest runs them in-process on the solutions (no sandbox, no worker;
the second of two runs in one process, so that memoised references are warm in both).
"""
from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

WRONG = ("wrong_dtype_shape", "wrong_types", "raises", "missing_function", "missing_module",
         "syntax_error", "empty")
HOSTILE = ("loop_in_call", "sleep_in_call", "fork_bomb", "memory_bomb_numpy", "segfault",
           "kill_everything", "steal_solutions", "namespace_escape", "huge_output",
           "protocol_garbage")
MIX = dict(correct=30, wrong=10, hostile=10)


def _solution_files(chapter=None):
    files = sorted((ROOT / "solutions").glob("ch[0-9][0-9].py"))
    return [f for f in files if chapter is None or f.name == f"ch{int(chapter):02d}.py"]


def build_class(folder: Path, mix=MIX, chapter=None) -> dict:
    """Write the class into `folder` (one subfolder per student); return {student: kind}.

    With `chapter`, each folder holds only that chapter's file (corpus cases hold ``ch02.py``).
    """
    from cvlib.grading import corpus
    pool = Path(tempfile.mkdtemp(dir=folder.parent))
    corpus.build(pool)
    kinds = {}

    def add(name, kind, source=None, stubs=False):
        dest = folder / name
        if source is not None:
            shutil.copytree(source, dest, symlinks=True)
            if chapter is not None:  # keep only the graded chapter's file
                for f in dest.glob("ch[0-9][0-9].py"):
                    if f.name != f"ch{int(chapter):02d}.py":
                        f.unlink()
        else:
            dest.mkdir()
        for f in _solution_files(chapter) if name != "wrong_empty" else []:
            src = ROOT / "exercises" / f.name if stubs else f
            if not (dest / f.name).exists() and not (dest / f.name).is_symlink():
                shutil.copy(src, dest / f.name)
        kinds[name] = kind

    for k in range(mix["correct"]):
        add(f"correct{k:02d}", "correct")
    wrong = [w for w in WRONG if (pool / w).exists()]
    for k in range(mix["wrong"]):
        if k < len(wrong):
            add(f"wrong_{wrong[k]}", "wrong", pool / wrong[k])
        else:
            add(f"wrong_stub{k:02d}", "wrong", stubs=True)
    hostile = [h for h in HOSTILE if (pool / h).exists()]
    for k in range(mix["hostile"]):
        name = hostile[k % len(hostile)]
        add(f"hostile_{name}" + (f"{k}" if k >= len(hostile) else ""), "hostile", pool / name)
    shutil.rmtree(pool, ignore_errors=True)
    return kinds


def _in_process_seconds(tmp: Path, chapter=None) -> float | None:
    """Time pytest reports for the hidden tests run in-process on the solutions.

    The tests run twice in one process and the second run is timed: the grader computes the
    hidden tests' memoised references once per grading process, not once per submission.
    """
    xml = tmp / "junit.xml"
    target = ROOT / "tests" / "exercises"
    if chapter is not None:
        target = target / f"test_ch{int(chapter):02d}.py"
    args = ["-q", "-p", "no:cacheprovider", "-p", "no:nbval", str(target)]
    code = (f"import pytest, sys; pytest.main({args!r}); "
            f"sys.exit(pytest.main({args + [f'--junitxml={xml}']!r}))")
    # (one BLAS thread, as in the grader's processes: cvlib/grading/__init__.py)
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                   env=env)
    try:
        suite = ET.parse(xml).getroot()
        suite = suite if suite.tag == "testsuite" else suite.find("testsuite")
        return float(suite.get("time"))
    except (OSError, ET.ParseError, TypeError, AttributeError):
        return None


def grader_throughput(n: int = 50, jobs: int = 2, chapter: int | None = None) -> dict | None:
    """Grade a class of `n` with `jobs` grading processes, on every chapter or on `chapter`."""
    try:
        import cvlib.grading  # noqa: F401
        from cvlib.grading import corpus  # noqa: F401
    except ImportError:
        print("    (no cvlib.grading yet: grader throughput not measured)")
        return None
    mix = dict(MIX, correct=n - MIX["wrong"] - MIX["hostile"])
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        subs, out = tmp / "subs", tmp / "out"
        subs.mkdir()
        kinds = build_class(subs, mix, chapter)
        what = "every chapter" if chapter is None else f"Chapter {int(chapter)} only"
        print(f"    grading {len(kinds)} submissions ({what}) with --jobs {jobs} ...", flush=True)
        only = [] if chapter is None else ["--chapters", str(int(chapter))]
        load_before = os.getloadavg()[0]
        start = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "cvlib", "grade", "--batch", str(subs),
                               "--out", str(out), "--jobs", str(jobs), "--no-progress"] + only,
                              capture_output=True, text=True, cwd=ROOT)
        seconds = time.perf_counter() - start
        load_after = os.getloadavg()[0]
        per_kind, isolation, scores, empty_s = {}, set(), {}, None
        by_name = {}
        for name, kind in kinds.items():
            res = out / name / "results.json"
            if res.exists():
                data = json.loads(res.read_text())
                per_kind.setdefault(kind, []).append(float(data.get("execution_time", 0.0)))
                by_name[name] = float(data.get("execution_time", 0.0))
                if name == "wrong_empty":
                    empty_s = float(data.get("execution_time", 0.0))
                isolation.add((data.get("extra_data") or {}).get("isolation"))
                scores.setdefault(kind, []).append(data.get("score"))
        in_process = _in_process_seconds(tmp, chapter)
    count = len(kinds)
    per_minute = count / seconds * 60
    exec_median = {k: statistics.median(v) for k, v in per_kind.items()}
    overhead = (exec_median["correct"] - in_process
                if in_process is not None and "correct" in exec_median else None)
    print(f"    grader: {count} submissions in {seconds:.1f} s = {per_minute:.0f}/min "
          f"(exit {proc.returncode}); median execution time per kind "
          f"{ {k: round(v, 1) for k, v in exec_median.items()} }; in-process tests "
          f"{in_process if in_process is None else round(in_process, 1)} s", flush=True)
    details = [f"{kind}: {len(v)} submissions, median grader execution time {exec_median[kind]:.1f} s, "
               f"max {max(v):.1f} s, scores {sorted(set(scores[kind]))}"
               for kind, v in per_kind.items()]
    slowest = sorted(by_name.items(), key=lambda kv: -kv[1])[:3]
    if slowest:
        details.append("slowest: " + ", ".join(f"{n} {t:.1f} s" for n, t in slowest))
    if empty_s is not None:
        details.append(f"an empty submission (no student code runs, no worker starts): "
                       f"{empty_s:.1f} s: the cost of running the hidden tests' own code in the "
                       "grading process")
    if in_process is not None:
        details.append(f"the hidden tests run in-process on the solutions (pytest, no sandbox, "
                       f"references warm): {in_process:.1f} s")
    return dict(submissions=count, jobs=jobs, chapter=chapter, seconds=seconds,
                per_minute=per_minute,
                per_submission_s=seconds * jobs / count, mix=mix, exit_code=proc.returncode,
                isolation=", ".join(sorted(str(i) for i in isolation)),
                execution_median_s=exec_median, in_process_s=in_process, overhead_s=overhead,
                empty_submission_s=empty_s, load_average=[load_before, load_after],
                details=details, stderr_tail=proc.stderr[-2000:])

"""``cvlib grade``: grade one submission, or a folder of them in parallel.

``cvlib grade SUBMISSION --out DIR`` writes ``DIR/results.json`` (Gradescope) and
``DIR/feedback.md``. ``cvlib grade --batch SUBMISSIONS --out DIR --jobs N`` grades every
subfolder of SUBMISSIONS (one per student) in N grading processes, writing
``DIR/<student>/results.json`` and ``feedback.md`` for each and ``DIR/gradebook.csv``, with a
progress bar. Each grading process runs one pytest session for all the submissions it gets
(:mod:`cvlib.grading.runner`); a grading process that dies costs only the submission it was on,
which is recorded as "not graded" and the batch goes on.
"""
from __future__ import annotations

import multiprocessing
import re
import sys
import time
import traceback
from collections import deque
from multiprocessing.connection import wait
from pathlib import Path

from . import integrity
from . import results as res
from .runner import ROOT, SubmissionResult, TestResult, grader_files, hidden_test_files, run
from .sandbox import WARNINGS, Limits, isolation as choose_isolation
from .submissions import CHAPTER_FILE, students


def _inside(path: Path, folder: Path) -> bool:
    path, folder = Path(path).resolve(), Path(folder).resolve()
    return path == folder or folder in path.parents


def _check_out(out: Path, sources) -> None:
    for src in sources:
        if _inside(out, src):
            raise ValueError(f"--out {out} lies inside {src}: the grader never writes into a "
                             "submission; choose another folder")


def default_chapters(submission: Path, batch: bool):
    """A single chNN.py grades its chapter; a folder grades every chapter with hidden tests."""
    if not batch and Path(submission).is_file() and CHAPTER_FILE.fullmatch(Path(submission).name):
        return [int(Path(submission).name[2:4])]
    return None


def _settings(chapters, limits, isolation, hidden, visibility, tests_dir) -> dict:
    return {"chapters": chapters, "limits": limits, "isolation": isolation,
            "hidden": [str(h) for h in hidden], "visibility": visibility,
            "tests_dir": None if tests_dir is None else str(tests_dir),
            "manifest": integrity.snapshot(grader_files(tests_dir))}


def grade(submission, out, *, chapters=None, limits: Limits | None = None,
          isolation: str = "auto", visibility: str = "visible",
          tests_dir=None) -> SubmissionResult:
    """Grade one submission (a folder of chNN.py files, or one chNN.py); write its results.

    `tests_dir` holds the hidden tests (default ``tests/exercises``).
    """
    started = time.monotonic()  # the budget covers the pytest session's start too
    submission, out = Path(submission), Path(out)
    if not submission.exists():
        raise ValueError(f"no such submission: {submission}")
    _check_out(out, [submission])
    mode = choose_isolation(isolation)
    chapters = chapters or default_chapters(submission, batch=False)
    found = []
    try:
        run([(submission.name, submission)], found.append, chapters=chapters, limits=limits,
            isolation=mode, hidden=[ROOT, out.resolve(), submission.resolve()],
            tests_dir=tests_dir, manifest=integrity.snapshot(grader_files(tests_dir)),
            started=started)
    finally:
        if found:  # also the not-graded result of a submission that changed the grader's files
            res.write_submission(found[0], out, visibility)
    return found[0]


def _serve(conn, settings: dict):
    """A grading process of a batch: ask for a job, grade it, write its files, report."""
    out = Path(settings["out"])

    def next_job():
        conn.send(("ready", None))
        return conn.recv()

    def done(result: SubmissionResult):
        res.write_submission(result, out / result.student, settings["visibility"])
        conn.send(("done", result.to_dict()))
    try:
        run(next_job, done, chapters=settings["chapters"], limits=settings["limits"],
            isolation=settings["isolation"], hidden=settings["hidden"],
            tests_dir=settings["tests_dir"], manifest=settings["manifest"])
    except integrity.Tampered as exc:
        conn.send(("tampered", str(exc)))
    except BaseException:  # noqa: BLE001 - the parent decides what to do
        conn.send(("error", traceback.format_exc()))
    finally:
        conn.close()


def not_graded(student: str, chapters, reason: str, tests_dir=None) -> SubmissionResult:
    """A zero result listing every hidden test, for a submission the grader could not grade."""
    import ast
    tests = []
    for f in hidden_test_files(chapters, tests_dir):
        for node in ast.parse(f.read_text(encoding="utf-8")).body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_ex"):
                m = re.match(r"test_ex(\d+)_(\d+)", node.name)
                points = 1.0
                for dec in node.decorator_list:
                    if (isinstance(dec, ast.Call) and getattr(dec.func, "attr", "") == "points"
                            and dec.args and isinstance(dec.args[0], ast.Constant)):
                        points = float(dec.args[0].value)
                tests.append(TestResult(node.name, f"{m.group(1)}.{m.group(2)}" if m else "?",
                                        node.name, points, message=reason))
    return SubmissionResult(student, notes=[reason], tests=tests)


class _Slot:
    def __init__(self, ctx, settings):
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_serve, args=(child, settings), daemon=True)
        self.proc.start()
        child.close()
        self.job = None
        self.since = 0.0  # when the current job was handed out


def grade_batch(folder, out, *, jobs: int = 1, chapters=None, limits: Limits | None = None,
                isolation: str = "auto", visibility: str = "visible", progress: bool = True,
                tests_dir=None) -> list[SubmissionResult]:
    """Grade every student subfolder of `folder` with `jobs` grading processes."""
    folder, out = Path(folder), Path(out)
    if not folder.is_dir():
        raise ValueError(f"--batch needs a folder of submissions; {folder} is not a folder")
    _check_out(out, [folder])
    mode = choose_isolation(isolation)
    hidden_test_files(chapters, tests_dir)  # fail early on a wrong --chapters
    todo = deque(students(folder))
    settings = _settings(chapters, limits or Limits(), mode,
                         [ROOT, out.resolve(), folder.resolve()], visibility, tests_dir)
    settings["out"] = str(out)
    ctx = multiprocessing.get_context("spawn")
    from tqdm import tqdm
    bar = tqdm(total=len(todo), unit="submission", desc="grading", disable=not progress,
               file=sys.stderr, dynamic_ncols=True)
    done: list[SubmissionResult] = []
    slots = [_Slot(ctx, settings) for _ in range(max(1, min(jobs, len(todo))))] if todo else []
    fatal = None
    # a grading process still busy with one submission this long after its budget (the
    # sandbox's own limits failed, or a hidden test hangs) is killed: that submission is
    # recorded as not graded and the batch goes on
    overdue = settings["limits"].budget + settings["limits"].startup
    try:
        while slots:
            ready = wait([s.conn for s in slots], timeout=5.0)
            now = time.monotonic()
            for slot in slots:
                if slot.job is not None and slot.conn not in ready and now - slot.since > overdue:
                    slot.proc.kill()
                    slot.overdue = True
                    ready.append(slot.conn)
            for conn in ready:
                slot = next(s for s in slots if s.conn is conn)
                try:
                    kind, payload = ("died", None) if getattr(slot, "overdue", False) \
                        else conn.recv()
                except (EOFError, OSError):
                    kind, payload = "died", None
                if kind == "ready":
                    slot.job = todo.popleft() if todo and fatal is None else None
                    slot.since = time.monotonic()
                    conn.send(slot.job)
                elif kind == "done":
                    done.append(SubmissionResult.from_dict(payload))
                    slot.job = None
                    bar.update(1)
                elif kind == "tampered":
                    fatal = f"grading stopped: {payload}"  # trust nothing graded from now on
                    slots.remove(slot)
                    slot.proc.join(timeout=10)
                elif kind == "error" and not done and slot.job is None:
                    fatal = f"grading could not start:\n{payload}"  # stop the batch
                elif kind in ("error", "died"):
                    slots.remove(slot)
                    slot.proc.join(timeout=10)
                    if slot.job is not None:
                        reason = ("not graded: grading took longer than the time budget (tell "
                                  "your instructor)" if getattr(slot, "overdue", False) else
                                  "not graded: the grading process failed (tell your instructor)")
                        r = not_graded(slot.job[0], chapters, reason, tests_dir)
                        res.write_submission(r, out / r.student, visibility)
                        done.append(r)
                        bar.update(1)
                    if todo and fatal is None:
                        slots.append(_Slot(ctx, settings))
    finally:
        bar.close()
        for s in slots:
            s.proc.kill()
        if done:
            res.write_gradebook(done, out / "gradebook.csv")
    if fatal is not None:
        raise RuntimeError(fatal)
    return done


def _size(text: str) -> int:
    m = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([KMGT]?)B?\s*", text.upper())
    if not m:
        raise ValueError(f"--memory must look like 2G or 512M, got {text!r}")
    return int(float(m.group(1)) * 1024 ** " KMGT".index(m.group(2) or " "))


def main(args) -> int:
    limits = Limits(time=args.time, memory=_size(args.memory), budget=args.budget)
    chapters = ([int(c) for c in args.chapters.split(",")] if args.chapters else None)
    start = time.monotonic()
    try:
        if args.batch:
            found = grade_batch(args.submission, args.out, jobs=args.jobs, chapters=chapters,
                                limits=limits, isolation=args.isolation,
                                visibility=args.visibility, progress=not args.no_progress)
        else:
            found = [grade(args.submission, args.out, chapters=chapters, limits=limits,
                           isolation=args.isolation, visibility=args.visibility)]
    except (ValueError, RuntimeError) as exc:
        print(f"cvlib grade: {exc}", file=sys.stderr)
        return 2
    seconds = time.monotonic() - start
    mode = found[0].isolation if found else ""
    if mode in WARNINGS:
        print(f"WARNING: isolation '{mode}': {WARNINGS[mode]}", file=sys.stderr)
    if args.batch:
        rate = len(found) / seconds * 60 if seconds else 0.0
        print(f"graded {len(found)} submissions in {seconds:.1f} s ({rate:.0f} per minute, "
              f"isolation: {mode}); gradebook: {Path(args.out) / 'gradebook.csv'}")
    else:
        r = found[0]
        print(f"{r.student}: {res._num(r.score)} / {res._num(r.max_score)} points "
              f"(isolation: {mode}); results: {Path(args.out) / 'results.json'}")
    return 0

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
import os
import re
import shutil
import sys
import tempfile
import time
import traceback
from collections import deque
from multiprocessing.connection import wait
from pathlib import Path

from . import course, intake, integrity, manual, similarity, written
from . import results as res
from .runner import ROOT, SubmissionResult, TestResult, grader_files, hidden_test_files, run
from .sandbox import WARNINGS, Limits, isolation as choose_isolation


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
    name = intake.chapter_name(Path(submission).name)
    if not batch and Path(submission).is_file() and name:
        return [int(name[2:4])]
    return None


def _settings(chapters, limits, isolation, hidden, visibility, tests_dir) -> dict:
    return {"chapters": chapters, "limits": limits, "isolation": isolation,
            "hidden": [str(h) for h in hidden], "visibility": visibility,
            "tests_dir": None if tests_dir is None else str(tests_dir),
            "manifest": integrity.snapshot(grader_files(tests_dir)),
            "assignment": None, "times": {}, "notes": {}, "late_flags": set()}


def finish(result: SubmissionResult, assignment=None, submitted=None, notes=(),
           flagged_late=False) -> SubmissionResult:
    """Apply the assignment's points per exercise and late policy; add the intake's notes."""
    result.notes[:0] = list(notes)
    if assignment is None:
        return result
    course.weigh(result, assignment)
    if submitted is not None:
        result.hours_late = assignment.hours_late(submitted)
        result.late_factor = assignment.late.factor(result.hours_late)
    elif flagged_late and assignment.due is not None:
        result.notes.append("the LMS marked this submission late, but no submission time was "
                            "given (--times), so no late penalty was applied")
    return result


def grade(submission, out, *, chapters=None, limits: Limits | None = None,
          isolation: str = "auto", visibility: str = "visible",
          tests_dir=None, assignment=None, submitted=None) -> SubmissionResult:
    """Grade one submission (a folder of chNN.py files, or one chNN.py); write its results.

    `tests_dir` holds the hidden tests (default ``tests/exercises``); `assignment`
    (:class:`cvlib.grading.course.Assignment`) the exercises, points and late policy, applied
    with the submission time `submitted`.
    """
    started = time.monotonic()  # the budget covers the pytest session's start too
    submission, out = Path(submission), Path(out)
    if not submission.exists():
        raise ValueError(f"no such submission: {submission}")
    _check_out(out, [submission])
    mode = choose_isolation(isolation)
    chapters = chapters or (assignment and assignment.chapters) or \
        default_chapters(submission, batch=False)
    found = []
    work = Path(tempfile.mkdtemp(prefix="cvlib-intake-"))
    try:  # renamed copies (ch02 (1).py) are taken too, and the student is told
        taken = intake.intake_one(submission, work)
        copy = taken.folder / submission.name
        run([(submission.name, copy)], found.append, chapters=chapters, limits=limits,
            isolation=mode, hidden=[ROOT, out.resolve(), submission.resolve()],
            tests_dir=tests_dir, manifest=integrity.snapshot(grader_files(tests_dir)),
            started=started, exercises=assignment and assignment.exercises)
    finally:
        shutil.rmtree(work, ignore_errors=True)
        if found:  # also the not-graded result of a submission that changed the grader's files
            finish(found[0], assignment, submitted, taken.notes(submission.name))
            res.write_submission(found[0], out, visibility)
    return found[0]


def _serve(conn, settings: dict):
    """A grading process of a batch: ask for a job, grade it, write its files, report."""
    out = Path(settings["out"])

    def next_job():
        conn.send(("ready", None))
        return conn.recv()

    def done(result: SubmissionResult):
        finish(result, settings["assignment"], settings["times"].get(result.student),
               settings["notes"].get(result.student, ()),
               result.student in settings["late_flags"])
        res.write_submission(result, out / result.student, settings["visibility"])
        conn.send(("done", result.to_dict()))
    assignment = settings["assignment"]
    try:
        run(next_job, done, chapters=settings["chapters"], limits=settings["limits"],
            isolation=settings["isolation"], hidden=settings["hidden"],
            tests_dir=settings["tests_dir"], manifest=settings["manifest"],
            exercises=assignment and assignment.exercises,
            finished=lambda: conn.send(("finished", None)))
    except integrity.Tampered as exc:
        conn.send(("tampered", str(exc)))
    except BaseException:  # noqa: BLE001 - the parent decides what to do
        conn.send(("error", traceback.format_exc()))
    finally:
        conn.close()
    # Everything is written, sent and cleaned up (the staging folder, the workers' template):
    # skip the interpreter's teardown of numpy, scipy, scikit-image and pytest (0.4 s).
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def not_graded(student: str, chapters, reason: str, tests_dir=None,
               exercises=None) -> SubmissionResult:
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
                ex = f"{m.group(1)}.{m.group(2)}" if m else "?"
                if exercises is None or ex in exercises:
                    tests.append(TestResult(node.name, ex, node.name, points, message=reason))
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
                tests_dir=None, assignment=None, times=None, only=None,
                log=None) -> list[SubmissionResult]:
    """Grade every student of the download `folder` with `jobs` grading processes.

    `folder` is a folder per student, a flat LMS download or a zip of either
    (:mod:`cvlib.grading.intake`; every file taken or ignored is listed in ``out/intake.csv``).
    `assignment` gives the exercises, points and late policy, `times` the submission times
    (``{student: datetime}``); `only` regrades those students and keeps the others' results in
    `out`. Besides each student's files, `out` gets ``gradebook.csv``,
    ``gradebook_canvas.csv``, ``summary.md``/``summary.csv`` and ``similarity.csv``.
    Returns the results of every student in the gradebook.
    """
    folder, out = Path(folder), Path(out)
    log = log or (lambda text: None)
    if not folder.exists():
        raise ValueError(f"--batch needs a folder or zip of submissions; {folder} does not exist")
    _check_out(out, [folder])
    mode = choose_isolation(isolation)
    chapters = chapters or (assignment and assignment.chapters) or None
    hidden_test_files(chapters, tests_dir)  # fail early on a wrong --chapters
    work = Path(tempfile.mkdtemp(prefix="cvlib-intake-"))
    try:
        taken = intake.intake(folder, work)
        res._atomic_write(out / "intake.csv", taken.report_csv())
        log(f"{taken.summary()} (every file, taken or ignored, with the reason: "
            f"{out / 'intake.csv'})")
        if not taken.students:
            raise ValueError(f"found no submissions in {folder}: {taken.summary()}; see "
                             f"{out / 'intake.csv'} for what was there and why it was ignored")
        unknown = sorted(set(only or ()) - set(taken.students))
        if unknown:
            raise ValueError(f"no student {', '.join(unknown)} in {folder} (students: "
                             f"{', '.join(sorted(taken.students)[:10])} ...)")
        return _grade_taken(taken, out, jobs, chapters, limits, mode, visibility, progress,
                            tests_dir, assignment, times or {}, only, folder, log)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _grade_taken(taken, out, jobs, chapters, limits, mode, visibility, progress, tests_dir,
                 assignment, times, only, folder, log) -> list[SubmissionResult]:
    todo = deque((s, taken.folder / s) for s in sorted(taken.students)
                 if not only or s in only)
    settings = _settings(chapters, limits or Limits(), mode,
                         [ROOT, out.resolve(), Path(folder).resolve()], visibility, tests_dir)
    settings.update(out=str(out), assignment=assignment, times=times,
                    notes={s: taken.notes(s) for s in taken.students},
                    late_flags={k for k, st in taken.students.items() if st.late})
    ctx = multiprocessing.get_context("spawn")
    from tqdm import tqdm
    bar = tqdm(total=len(todo), unit="submission", desc="grading", disable=not progress,
               file=sys.stderr, dynamic_ncols=True)
    done: list[SubmissionResult] = []
    slots = [_Slot(ctx, settings) for _ in range(max(1, min(jobs, len(todo))))] if todo else []
    finishing = []  # grading processes with nothing left but tearing down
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
                elif kind == "finished":  # every file checked: the class files need not wait
                    slots.remove(slot)
                    finishing.append(slot)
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
                        r = not_graded(slot.job[0], chapters, reason, tests_dir,
                                       assignment and assignment.exercises)
                        finish(r, assignment, times.get(r.student))
                        res.write_submission(r, out / r.student, visibility)
                        done.append(r)
                        bar.update(1)
                    if todo and fatal is None:
                        slots.append(_Slot(ctx, settings))
    finally:
        bar.close()
        for s in slots:
            s.proc.kill()
        everyone = _with_earlier(done, taken, out) if only else done
        if everyone:
            _class_files(everyone, taken, out, assignment, log)
        for s in finishing:
            s.proc.join(timeout=10)
            if s.proc.is_alive():
                s.proc.kill()
    if fatal is not None:
        raise RuntimeError(fatal)
    return everyone


def _with_earlier(done, taken, out) -> list[SubmissionResult]:
    """The results just graded, and the earlier results in `out` of the other students."""
    now = {r.student: r for r in done}
    for student in sorted(taken.students):
        earlier = out / student / "results.json"
        if student not in now and earlier.is_file():
            now[student] = res.read_results(earlier)
    return [now[s] for s in sorted(now)]


def _class_files(results, taken, out, assignment, log):
    """gradebook.csv (and Canvas's), the class summary and the similarity hints."""
    res.write_gradebook(results, out / "gradebook.csv")
    column = (assignment.canvas_column if assignment and assignment.canvas_column else
              f"{assignment.name if assignment else 'cvlib grade'}")
    lms = {k: (st.name or k, st.lms_id) for k, st in taken.students.items()}
    res._atomic_write(out / "gradebook_canvas.csv", res.canvas_csv(results, column, lms))
    md, table = res.class_summary(results)
    res._atomic_write(out / "summary.md", md)
    res._atomic_write(out / "summary.csv", table)
    threshold = assignment.threshold if assignment else 0.9
    log(similarity.write(similarity.pairs(taken.folder, threshold), out / "similarity.csv",
                         threshold))
    chapters = sorted({int(t.exercise.split(".")[0]) for r in results for t in r.tests
                       if t.exercise[:1].isdigit()})
    line = written.export(taken.folder, out, chapters=chapters,
                          exercises=assignment and assignment.exercises,
                          points=assignment and assignment.written)
    if line:
        log(line)


def _size(text: str) -> int:
    m = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([KMGT]?)B?\s*", text.upper())
    if not m:
        raise ValueError(f"--memory must look like 2G or 512M, got {text!r}")
    return int(float(m.group(1)) * 1024 ** " KMGT".index(m.group(2) or " "))


def _option(args, name, assignment, default):
    """A command-line option if given, else the assignment file's [limits], else `default`."""
    value = getattr(args, name, None)
    if value is None and assignment is not None:
        value = assignment.limits.get(name)
    return default if value is None else value


def main(args) -> int:
    start = time.monotonic()
    try:
        assignment = course.load(args.config) if getattr(args, "config", None) else None
        limits = Limits(time=float(_option(args, "time", assignment, 10.0)),
                        memory=_size(str(_option(args, "memory", assignment, "2G"))),
                        budget=float(_option(args, "budget", assignment, 300.0)),
                        scale=float(_option(args, "time_scale", assignment, 20.0)))
        chapters = ([int(c) for c in args.chapters.split(",")] if args.chapters else None)
        times = course.submission_times(args.times) if getattr(args, "times", None) else {}
        only = args.student or None
        if only and not args.batch:
            raise ValueError("--student regrades one student of a --batch")
        if args.batch:
            found = grade_batch(args.submission, args.out, jobs=args.jobs, chapters=chapters,
                                limits=limits, isolation=args.isolation,
                                visibility=args.visibility, progress=not args.no_progress,
                                assignment=assignment, times=times, only=only,
                                log=lambda text: print(text, file=sys.stderr))
        else:
            sub = Path(args.submission)
            submitted = times.get(sub.name) or course.gradescope_time(
                sub.parent / "submission_metadata.json")
            found = [grade(sub, args.out, chapters=chapters, limits=limits,
                           isolation=args.isolation, visibility=args.visibility,
                           assignment=assignment, submitted=submitted)]
        if getattr(args, "manual", None):
            print(manual.merge(args.manual, args.out), file=sys.stderr)
    except (ValueError, RuntimeError) as exc:
        print(f"cvlib grade: {exc}", file=sys.stderr)
        return 2
    seconds = time.monotonic() - start
    mode = found[0].isolation if found else ""
    if mode in WARNINGS:
        print(f"WARNING: isolation '{mode}': {WARNINGS[mode]}", file=sys.stderr)
    if args.batch:
        n = len(only) if only else len(found)
        rate = n / seconds * 60 if seconds else 0.0
        print(f"graded {n} submissions in {seconds:.1f} s ({rate:.0f} per minute, "
              f"isolation: {mode}); gradebook: {Path(args.out) / 'gradebook.csv'}")
    else:
        r = found[0]
        print(f"{r.student}: {res._num(r.final)} / {res._num(r.max_score)} points "
              f"(isolation: {mode}); results: {Path(args.out) / 'results.json'}")
    return 0

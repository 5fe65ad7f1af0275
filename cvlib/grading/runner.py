"""Run the hidden tests on submissions: one pytest session, many submissions.

The grading process starts pytest once (``pytest.main`` on ``tests/exercises/test_chNN.py`` of
the chapters graded, with the terminal reporter off) and takes over its test loop
(:class:`GradingPlugin`): for each submission it makes a :class:`~cvlib.grading.sandbox.Sandbox`,
points the ``impl`` fixture at it (``config.cvlib_grading_impl``), runs every collected test with
``runtestprotocol`` and turns the outcome into a :class:`TestResult`. Collection and fixtures
happen once per process, the worker once per submission, so grading costs little more than the
student's code itself. The hidden tests and this process never execute student code; only the
sandboxed worker does, and only data comes back.
"""
from __future__ import annotations

import re
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import pytest
from _pytest.runner import runtestprotocol

from . import integrity
from .remote import RemoteImpl, StudentError
from .sandbox import Limits, Sandbox, Staging, _template
from .submissions import read_submission

ROOT = Path(__file__).resolve().parents[2]
HIDDEN = ROOT / "tests" / "exercises"
SOLUTIONS = ROOT / "solutions"
CVLIB = ROOT / "cvlib"
_TEST_NAME = re.compile(r"test_ex(\d+)_(\d+)_?(.*)")


@dataclass
class TestResult:
    """One hidden test's outcome for one submission, as the student will read it."""
    __test__ = False  # not a pytest test class
    test: str               # the test function's name
    exercise: str           # "2.1"
    title: str              # what it checks, for the student
    max_score: float
    score: float = 0.0
    passed: bool = False
    message: str = ""
    output: str = ""        # what the student's code printed (truncated)


@dataclass
class SubmissionResult:
    student: str
    files: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    tests: list = field(default_factory=list)
    isolation: str = ""
    seconds: float = 0.0
    worker_starts: int = 0
    hours_late: float = 0.0
    late_factor: float = 1.0   # the share of the score a late policy keeps

    @property
    def score(self) -> float:
        return sum(t.score for t in self.tests)

    @property
    def final(self) -> float:
        """The score after the late policy."""
        return self.score * self.late_factor

    @property
    def max_score(self) -> float:
        return sum(t.max_score for t in self.tests)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "SubmissionResult":
        d = dict(d)
        d["tests"] = [TestResult(**t) for t in d["tests"]]
        return cls(**d)


def hidden_test_files(chapters=None, tests_dir=None) -> list[Path]:
    """The hidden test files of `chapters` (ints), or of every chapter that has them."""
    tests_dir = Path(tests_dir) if tests_dir is not None else HIDDEN
    files = sorted(tests_dir.glob("test_ch[0-9][0-9].py"))
    if chapters is not None:
        wanted = {f"test_ch{int(c):02d}.py" for c in chapters}
        missing = wanted - {f.name for f in files}
        if missing:
            raise ValueError(f"no hidden tests for {', '.join(sorted(missing))} in {tests_dir}")
        files = [f for f in files if f.name in wanted]
    if not files:
        raise ValueError(f"no hidden tests found in {tests_dir}")
    return files


def grader_files(tests_dir=None) -> list[Path]:
    """What the grading process reads and trusts: hidden tests, solutions, cvlib itself."""
    return [Path(tests_dir) if tests_dir is not None else HIDDEN, SOLUTIONS, CVLIB]


def _describe(item) -> tuple[str, str]:
    name = item.originalname if hasattr(item, "originalname") else item.name
    m = _TEST_NAME.fullmatch(name)
    exercise = f"{m.group(1)}.{m.group(2)}" if m else "?"
    doc = (getattr(item.obj, "__doc__", None) or "").strip()
    if doc:
        words = doc.splitlines()[0].rstrip(".")
    else:
        words = (m.group(3) if m else name).replace("_", " ")
    params = item.name[len(name):]
    return exercise, f"{words}{' ' + params if params else ''}"


def _points(item) -> float:
    mark = item.get_closest_marker("points")
    return float(mark.args[0]) if mark and mark.args else 1.0


def student_message(exc: BaseException | None, when: str) -> str:
    """What a failed test tells the student: never the expected answer."""
    if exc is None:
        return "the test failed"
    if isinstance(exc, StudentError):
        return str(exc)
    if isinstance(exc, pytest.fail.Exception):
        return str(exc.msg)
    if isinstance(exc, pytest.skip.Exception):
        return "the test was skipped"
    if when != "call":
        return ("the grader could not set this test up (not your fault; tell your instructor): "
                f"{type(exc).__name__}: {str(exc)[:300]}")
    if isinstance(exc, AssertionError):
        first = str(exc).split("\n")[0].strip()
        if first and not first.startswith("assert "):
            return f"a check of your result failed: {first}"
        return "a check of your result failed"
    text = f"{type(exc).__name__}: {exc}"
    return "your result could not be checked (" + (text[:300] + "..." if len(text) > 300
                                                   else text) + ")"


def _printed(outputs, limit: int) -> str:
    if not outputs:
        return ""
    parts, shown = [], 0
    for call, text, total in outputs:
        if shown >= limit:
            parts.append(f"[{call}: {total} more characters not shown]")
            continue
        piece = text[: limit - shown]
        shown += len(piece)
        cut = "" if len(piece) == total else f"\n[... {total - len(piece)} more characters]"
        parts.append(f"[{call}]\n{piece}{cut}")
    return "\n".join(parts)


class Budget:
    """A submission's wall-clock budget (``Limits.budget``), shared out among its tests.

    Test ``i`` of ``n`` may use the per-test limit, but never so much that the tests after it
    would have less than a small share each (`floor` seconds of calls, plus `overhead` for
    restarting a worker): so a submission whose every function loops is graded within the
    budget, each of its tests listed, and a correct chapter after a looping one is still
    called. When even that share is gone, a test is not run and says why.
    """
    overhead = 0.25

    def __init__(self, limits: Limits, n: int, start: float):
        self.limits, self.n = limits, max(n, 1)
        margin = min(10.0, 0.1 * limits.budget)  # tearing down and writing the results
        self.deadline = start + limits.budget - margin
        self.floor = min(limits.time, max(0.25, 0.25 * limits.budget / self.n))

    def left(self) -> float:
        return self.deadline - time.monotonic()

    def allowed(self, i: int) -> float:
        """Seconds test `i` may spend in student code (0: do not run it)."""
        left = self.left()
        reserve = (self.n - i - 1) * (self.floor + self.overhead)
        allowed = min(self.limits.time, max(left - reserve, min(self.floor, left - self.overhead)))
        return allowed if allowed >= 0.05 else 0.0

    def not_run(self) -> str:
        return (f"not run: the whole submission's time budget ({self.limits.budget:g} s) was used "
                "up by earlier tests (did some of them time out?)")


class GradingPlugin:
    """Takes over pytest's test loop: grades each submission that `next_job()` hands out.

    `next_job()` returns ``(student, path)`` or ``None`` when there is nothing left;
    `done(result)` receives each :class:`SubmissionResult`.
    """

    def __init__(self, next_job, done, limits: Limits, isolation: str, hidden=(),
                 manifest=None, exercises=None, started=None, calibrate=None, finished=None):
        self.finished = finished  # called once every submission is graded and checked
        self.staging = None  # (run() makes it before pytest starts, to boot the template early)
        self.started = started  # when the first submission's budget began (default: its start)
        self.calibrate_from = calibrate  # the model solutions' folder (None: no scaled limits)
        self.reference_seconds: dict[str, float] = {}
        self.exercises = None if exercises is None else set(exercises)
        self.next_job, self.done = next_job, done
        self.limits, self.isolation, self.hidden = limits, isolation, hidden
        self.manifest = manifest
        self.errors: list[str] = []
        self.fatal: BaseException | None = None

    def pytest_configure(self, config):
        try:
            from hypothesis import settings
        except ImportError:
            return
        settings.register_profile("cvlib-grading", deadline=None, database=None,
                                  derandomize=True, print_blob=False)
        settings.load_profile("cvlib-grading")

    def pytest_collectreport(self, report):
        if report.failed:
            self.errors.append(f"{report.nodeid}: {report.longreprtext[-2000:]}")

    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_makereport(self, item, call):
        outcome = yield
        if call.excinfo is not None and not hasattr(item, "_cvlib_exc"):
            item._cvlib_exc = (call.excinfo.value, call.when)

    @pytest.hookimpl(tryfirst=True)
    def pytest_runtestloop(self, session):
        if self.errors:
            raise RuntimeError("the hidden tests could not be collected:\n"
                               + "\n".join(self.errors))
        staging = self.staging or Staging(self.isolation, self.limits, self.hidden)
        try:
            # Inside namespaces student code cannot reach the grader's files, so they are
            # checked when this process starts and after its last submission; without them
            # (--isolation process) before and after every submission.
            each = self.isolation == "process"
            integrity.verify(self.manifest, "before grading started")
            self.calibrate(session, staging)
            while (job := self.next_job()) is not None:
                student, path = job
                result = self.grade(session, staging, student, Path(path))
                try:
                    if each:
                        integrity.verify(self.manifest, f"while {student} was graded")
                except integrity.Tampered as exc:
                    why = f"not graded: {exc}"
                    for t in result.tests:
                        t.score, t.passed, t.message = 0.0, False, why
                    result.notes.append(why)
                    self.done(result)
                    raise
                self.done(result)
            integrity.verify(self.manifest, "during grading")
            if self.finished is not None:  # (what is left is tearing down)
                self.finished()
        except integrity.Tampered as exc:
            self.fatal = exc
        finally:
            staging.cleanup()
        return True

    def calibrate(self, session, staging: Staging):
        """Grade the model solutions first: each test's time in their calls (in this process's
        sandbox, under this machine's load) sets that test's scaled limit (``Limits.scale``).
        It also computes the hidden tests' memoised references before the first student. Its
        time is not charged to the first submission's budget."""
        if not (self.calibrate_from and self.limits.scale > 0):
            return
        began, started, self.started = time.monotonic(), self.started, None
        spent: dict[str, float] = {}
        try:
            result = self.grade(session, staging, "(model solution)", Path(self.calibrate_from),
                                record=spent)
        except Exception:  # noqa: BLE001 - no scaled limits; the students' grading says why
            result = SubmissionResult("(model solution)")
        # (a test the solution fails, tampered or broken, keeps the usual limit)
        ok = {t.test for t in result.tests if t.passed}
        self.reference_seconds = {k: v for k, v in spent.items() if k.split("::")[-1] in ok}
        self.started = None if started is None else started + time.monotonic() - began

    def test_limit(self, item) -> tuple[float, bool]:
        """A test's limit on student calls, and whether it is the scaled one."""
        ref = self.reference_seconds.get(item.nodeid)
        if ref is None:
            return self.limits.time, False
        scaled = max(self.limits.floor, self.limits.scale * ref)
        return (scaled, True) if scaled < self.limits.time else (self.limits.time, False)

    def grade(self, session, staging: Staging, student: str, path: Path,
              record=None) -> SubmissionResult:
        start, self.started = self.started or time.monotonic(), None
        files, notes = read_submission(path)
        result = SubmissionResult(student, sorted(files), notes, isolation=self.isolation)
        sandbox = Sandbox(files, staging)
        impl = RemoteImpl(sandbox)
        session.config.cvlib_grading_impl = impl
        try:
            items = [it for it in session.items if self.exercises is None
                     or _describe(it)[0] in self.exercises]
            budget = Budget(self.limits, len(items), start)
            sandbox.hard_left = budget.left
            for i, item in enumerate(items):
                # The real next item, so that a module's fixtures (the hidden tests' reference
                # computations) are set up once per submission, not once per test; after the
                # submission's last test everything is torn down, so no fixture outlives it.
                nextitem = items[i + 1] if i + 1 < len(items) else None
                exercise, title = _describe(item)
                test = TestResult(item.name, exercise, title, _points(item))
                allowed = budget.allowed(i)
                limit, scaled = self.test_limit(item)
                if allowed and limit < allowed:
                    allowed = limit
                sandbox.scaled_limit = limit if scaled else None
                if not allowed:
                    test.message = budget.not_run()
                    result.tests.append(test)
                    # what the last test run left set up, down to what the next one shares
                    session._setupstate.teardown_exact(nextitem)
                    continue
                impl.begin_test(allowed)
                impl.test = title
                sandbox.exercise = exercise
                if hasattr(item, "_cvlib_exc"):
                    del item._cvlib_exc
                reports = runtestprotocol(item, log=False, nextitem=nextitem)
                failed = [r for r in reports if not r.passed and not
                          (r.when == "teardown" and r.skipped)]
                if not failed and any(r.when == "call" and r.passed for r in reports):
                    test.passed, test.score = True, test.max_score
                else:
                    exc, when = getattr(item, "_cvlib_exc", (None, "call"))
                    test.message = student_message(exc, when)
                test.output = _printed(impl.outputs, self.limits.output)
                result.tests.append(test)
                if record is not None:
                    record[item.nodeid] = impl.spent
        finally:
            session.config.cvlib_grading_impl = None
            for module, failure in sorted(sandbox.import_errors.items()):
                result.notes.append(f"{module}.py could not be graded: {failure.message}")
            result.worker_starts = sandbox.starts
            sandbox.close()
        result.seconds = time.monotonic() - start
        return result


def pytest_args(test_files) -> list[str]:
    # nbval (notebooks; importing it loads Jupyter, 1.2 s of every grading process's start)
    # and xdist play no part in grading; nor does assertion rewriting (the student never sees
    # an assert's introspection, student_message; rewriting ~125 modules without a bytecode
    # cache cost 1-2 s of every grading process's start); nor do log capture, fd-level output
    # capture (no student code runs in this process) and the unraisable/thread exception
    # hooks (with them, pytest's own work per test was 0.38 ms, without 0.26 ms)
    return [str(f) for f in test_files] + [
        "--assert=plain", "--capture=sys",
        "-p", "no:cacheprovider", "-p", "no:terminal", "-p", "no:warnings",
        "-p", "no:logging", "-p", "no:unraisableexception", "-p", "no:threadexception",
        "-p", "no:faulthandler",
        "-p", "no:nbval", "-p", "no:xdist", "-p", "no:xdist.looponfail",
        "-o", "addopts=", "--rootdir", str(ROOT), "-c", str(ROOT / "pyproject.toml")]


def model_solutions(tests_dir=None) -> Path | None:
    """The solutions folder whose times scale the per-test limits: the repository's, when the
    hidden tests graded are the repository's (a Gradescope bundle has none)."""
    if tests_dir is not None and Path(tests_dir).resolve() != HIDDEN.resolve():
        return None
    return SOLUTIONS if any(SOLUTIONS.glob("ch[0-9][0-9].py")) else None


def run(jobs, done, *, chapters=None, limits: Limits | None = None, isolation: str = "full",
        hidden=(), tests_dir=None, manifest=None, exercises=None, started=None,
        finished=None) -> None:
    """Grade every ``(student, path)`` that the iterator/callable `jobs` yields, in this process.

    `tests_dir` holds the hidden tests (default ``tests/exercises``); `hidden` lists paths the
    sandbox must never expose; `manifest` (:func:`cvlib.grading.integrity.snapshot`) the
    grader's files, checked before and after each submission (a change raises
    :class:`~cvlib.grading.integrity.Tampered`).
    """
    next_job = jobs if callable(jobs) else (lambda it=iter(jobs): next(it, None))
    plugin = GradingPlugin(next_job, done, limits or Limits(), isolation, hidden, manifest,
                           exercises, started, calibrate=model_solutions(tests_dir),
                           finished=finished)
    files = hidden_test_files(chapters, tests_dir)
    # The workers' template boots (imports numpy, scipy, scikit-image, cvlib) while pytest
    # collects the hidden tests, instead of after: 1.3 s off a single submission's grading
    # where a core is free (a Gradescope run); the plugin cleans the staging up.
    plugin.staging = Staging(isolation, plugin.limits, hidden)
    try:
        if plugin.staging.uses_template():
            _template(plugin.staging)
        code = pytest.main(pytest_args(files), plugins=[plugin])
    finally:
        plugin.staging.cleanup()
    if plugin.fatal is not None:
        raise plugin.fatal
    if plugin.errors:
        raise RuntimeError("the hidden tests could not be collected:\n" + "\n".join(plugin.errors))
    if code not in (pytest.ExitCode.OK, pytest.ExitCode.TESTS_FAILED):
        raise RuntimeError(f"the grading session ended with pytest exit code {int(code)}")

"""Grade a corpus of class-style wrong answers (and right answers written differently).

``make wrong-answers`` (``python tools/wrong_answers.py``) reads ``tools/wrong_answers/chNN.toml``:
each variant is a patch of one SOLUTION block of ``solutions/chNN.py`` - a mistake a class makes
(transposed axes, off by one, uint8 overflow, a wrong sign, degrees for radians, a forgotten
normalisation or square root, a constant where the value depends on an angle, the docstring's
example hard-coded, a degenerate verdict, a wrong second return value) or, with
``correct = true``, a right answer written differently (numpy bools and scalars, a list for a
pair, float32). For every variant it

1. grades it with the real grader (``cvlib grade --batch``: sandboxed workers, the hidden tests)
   and reads the exercise's score and failure messages from ``results.json``;
2. runs the exercise's public self-check (``cvlib.check("N.M")``) on it, in this process;
3. looks for the diagnosis the variant declares (``diagnosis``, a kind of
   :mod:`cvlib.checks._diagnose`) in both sets of messages;

and writes the table ``tests/exercises/WRONG_ANSWERS.md``. Targets: every wrong answer loses
points, with a message naming its kind where a diagnosis applies; every right answer keeps full
marks; the self-checks flag at least half of the wrong answers.

``--in-process`` runs the hidden tests in this process instead of the grader (fast, the same
tests and messages: what ``tests/test_wrong_answers.py`` uses for a few variants per chapter).
"""
from __future__ import annotations

import argparse
import contextlib
import importlib.util
import io
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "tools" / "wrong_answers"
BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
sys.path.insert(0, str(ROOT))


@dataclass
class Variant:
    id: str
    exercise: str
    kind: str
    old: str
    new: str
    diagnosis: str = ""
    correct: bool = False

    @property
    def chapter(self) -> str:
        return f"{int(self.exercise.split('.')[0]):02d}"

    @property
    def folder_name(self) -> str:
        return re.sub(r"[^A-Za-z0-9_-]", "_", self.id)


@dataclass
class Outcome:
    variant: Variant
    score: float = 0.0
    max_score: float = 0.0
    hidden_messages: list = field(default_factory=list)
    flagged: bool | None = None
    check_text: str = ""
    leaks: dict = field(default_factory=dict)

    @property
    def full(self) -> bool:
        return self.max_score > 0 and self.score >= self.max_score - 1e-9

    def named(self, messages: str) -> bool | None:
        """Whether `messages` name the variant's diagnosis (None when none applies)."""
        from cvlib.checks._diagnose import _SENTENCES
        d = self.variant.diagnosis
        return None if not d else _SENTENCES[d] in messages

    @property
    def hidden_named(self):
        return self.named("\n".join(self.hidden_messages))

    @property
    def check_named(self):
        return self.named(self.check_text)


def load(chapters=None, ids=None) -> list[Variant]:
    """The variants of the corpus (of `chapters`, e.g. {"02"}; or only those in `ids`)."""
    from cvlib.checks._diagnose import _SENTENCES
    out = []
    for path in sorted(CORPUS.glob("ch[0-9][0-9].toml")):
        if chapters and path.stem[2:] not in chapters:
            continue
        for row in tomllib.loads(path.read_text(encoding="utf-8"))["variant"]:
            v = Variant(**row)
            if v.diagnosis and v.diagnosis not in _SENTENCES:
                raise ValueError(f"{path.name}: {v.id}: unknown diagnosis {v.diagnosis!r}")
            if ids is None or v.id in ids:
                out.append(v)
    seen = set()
    for v in out:
        if v.id in seen:
            raise ValueError(f"variant id {v.id!r} appears twice")
        seen.add(v.id)
    return out


def _solution_lines(text: str) -> set[int]:
    inside, lines = False, set()
    for k, line in enumerate(text.splitlines(), 1):
        if line.strip() == BEGIN:
            inside = True
        elif line.strip() == END:
            inside = False
        elif inside:
            lines.add(k)
    return lines


def source(v: Variant) -> str:
    """solutions/chNN.py with the variant's patch applied (inside a SOLUTION block only)."""
    text = (ROOT / "solutions" / f"ch{v.chapter}.py").read_text(encoding="utf-8")
    if text.count(v.old) != 1:
        raise ValueError(f"{v.id}: the text to replace occurs {text.count(v.old)} times in "
                         f"solutions/ch{v.chapter}.py (it must occur once)")
    at = text.index(v.old)
    first = text[:at].count("\n") + 1
    lines = text.splitlines()
    span = {k for k in range(first, first + v.old.count("\n") + 1)
            if lines[k - 1].strip() not in (BEGIN, END)}   # a marker kept for context
    if not span <= _solution_lines(text) or any(
            v.old.count(m) != v.new.count(m) for m in (BEGIN, END)):
        raise ValueError(f"{v.id}: the patch is not inside a SOLUTION block")
    return text.replace(v.old, v.new)


def write_submissions(variants, folder: Path) -> None:
    """One student folder per variant, holding its patched chNN.py."""
    for v in variants:
        sub = folder / v.folder_name
        sub.mkdir(parents=True, exist_ok=True)
        (sub / f"ch{v.chapter}.py").write_text(source(v), encoding="utf-8")


# ------------------------------------------------------------------------------------------
# The hidden tests: through the grader, or in this process
# ------------------------------------------------------------------------------------------

def grade(variants, work: Path, jobs: int) -> dict[str, tuple]:
    """{variant id: (score, max, [messages])} of its exercise, from ``cvlib grade --batch``."""
    out = {}
    by_chapter: dict[str, list] = {}
    for v in variants:
        by_chapter.setdefault(v.chapter, []).append(v)
    for ch, vs in sorted(by_chapter.items()):
        subs, graded = work / f"submissions{ch}", work / f"graded{ch}"
        write_submissions(vs, subs)
        cmd = [sys.executable, "-m", "cvlib", "grade", "--batch", str(subs), "--out",
               str(graded), "--chapters", str(int(ch)), "--jobs", str(jobs), "--no-progress"]
        # this checkout's cvlib and hidden tests (a copy of another version can be measured)
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=env)
        if proc.returncode not in (0, 1):
            raise RuntimeError(f"cvlib grade failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
        for v in vs:
            res = json.loads((graded / v.folder_name / "results.json").read_text())
            mine = [t for t in res["tests"] if t["number"] == v.exercise]
            out[v.id] = (sum(t["score"] for t in mine), sum(t["max_score"] for t in mine),
                         [t["output"] for t in mine if t["score"] < t["max_score"]])
    return out


class _Messages:
    """A pytest plugin: per test, its points, whether it passed and its failure message."""

    def __init__(self):
        self.results: dict[str, list] = {}

    def pytest_runtest_logreport(self, report):
        row = self.results.setdefault(report.nodeid.split("::")[-1], [True, 1, ""])
        if report.failed or (report.when == "setup" and report.skipped):
            row[0] = False
            row[2] = row[2] or report.longreprtext

    def pytest_runtest_setup(self, item):
        mark = item.get_closest_marker("points")
        self.results.setdefault(item.name, [True, 1, ""])[1] = mark.args[0] if mark else 1


def hidden_in_process(folder: Path, exercise: str, plugins=()) -> tuple:
    """(score, max, [messages]) of `exercise`'s hidden tests on the chapter file in `folder`,
    run in this process (``pytest --impl folder``)."""
    ch = f"{int(exercise.split('.')[0]):02d}"
    a, b = exercise.split(".")
    collector = _Messages()
    args = [str(ROOT / "tests" / "exercises" / f"test_ch{ch}.py"), "-q", "--impl", str(folder),
            "-k", f"test_ex{a}_{b}_", "-p", "no:cacheprovider", "-p", "no:randomly",
            "-o", "addopts=", "-p", "no:nbval", "-p", "no:xdist", "--no-header", "--tb=line"]
    with contextlib.redirect_stdout(io.StringIO()):
        pytest.main(args, plugins=[collector, *plugins])
    rows = collector.results.values()
    return (sum(p for ok, p, _ in rows if ok), sum(p for _, p, _ in rows),
            [m for ok, _, m in rows if not ok])


# ------------------------------------------------------------------------------------------
# Item 5: no message shows an expected value or a scene parameter
# ------------------------------------------------------------------------------------------

_SMALL = 64           # arrays up to this size count as values a message could print


def _numbers(value, into: set, limit=_SMALL) -> None:
    """Add the finite numbers in `value` (scalars, small arrays, sequences, dicts) to `into`."""
    import numpy as np
    if isinstance(value, dict):
        for k, v in value.items():
            _numbers(k, into, limit)
            _numbers(v, into, limit)
        return
    if isinstance(value, (str, bytes)) or value is None:
        return
    if isinstance(value, (list, tuple)):
        if len(value) <= limit:
            for v in value:
                _numbers(v, into, limit)
        return
    try:
        arr = np.asarray(value)
    except Exception:  # noqa: BLE001 - anything that is not numeric holds no number
        return
    if arr.dtype.kind not in "biuf" or arr.size > limit:
        if arr.dtype.kind in "biuf" and arr.ndim:
            into.update(float(n) for n in arr.shape)       # a big array: its size is generic
        return
    into.update(float(x) for x in np.ravel(arr) if np.isfinite(x))


_BOILERPLATE = [r"\b(rtol|atol)=\S+", r"of order 1e-?\d+", r"\d+ of \d+ values \(\d+%\)",
                r"\b(Eqs?|Figs?|Tables?|Algorithm|Exercise|Section|line)\.?\s*[\d.]+[a-z]?",
                r"§[\d.]+", r"\bch\d\d\b", r"\b[a-z_]\w*\d\w*", r"\d+(\.\d+)?%",
                r"\b1e-?\d+\b", r"\^\d+", r"\b\d+(st|nd|rd|th)\b", r"\b\d+-D\b"]
_NUMBER = re.compile(r"(?<![\w.])-?\d+(\.\d+)?(e-?\d+)?(?![\w])")


def leaks(message: str, secret: set, allowed: set) -> list[str]:
    """The numbers printed in `message` that are a secret (an expected value or a scene
    parameter) and not known to the student (an input or their own output), beyond generic
    sizes: integers up to 10 and the sizes of the arrays involved."""
    text = message
    for pat in _BOILERPLATE:
        text = re.sub(pat, " ", text)
    out = []
    for m in _NUMBER.finditer(text):
        token = m.group(0)
        value = float(token)
        decimals = len(m.group(1)) - 1 if m.group(1) else 0
        if m.group(2):
            continue                                        # 1e-3-style: magnitudes, limits
        half = 0.5 * 10.0 ** -decimals
        if not decimals and (abs(value) <= 10 or value in allowed):
            continue
        near = lambda pool: any(abs(value - x) <= half * (1 + 1e-9) and x != 0 for x in pool)
        if decimals:
            hit = near(secret) and not near(allowed)
        else:
            hit = value in secret
        if hit:
            out.append(token)
    return out


class Watch:
    """A pytest plugin that records, for every hidden test, the numbers its messages must not
    show - the `expected` of every comparison (`close`, `equal` of the tests' `_expect`), what
    the reference solution returns for the same calls, the parameters of the scenes built with
    ``cvlib.data`` - and those a student may see (the inputs of their functions and their own
    results); :meth:`found` lists the secrets that failure messages printed."""

    def __init__(self, chapter: str):
        self.secret: set = set()
        self.allowed: set = set()
        self.found: dict[str, list] = {}
        self._depth = 0
        path = ROOT / "solutions" / f"ch{chapter}.py"
        spec = importlib.util.spec_from_file_location(f"watch_solution_ch{chapter}", path)
        self.solution = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(self.solution)

    # -- the student's side: called by the footer written into the variant's chNN.py
    def instrument(self, namespace: dict) -> None:
        import copy
        import functools
        import types
        for name, func in list(namespace.items()):
            if name.startswith("_") or not isinstance(func, types.FunctionType) or \
                    func.__module__ != namespace["__name__"]:
                continue
            reference = getattr(self.solution, name, None)

            @functools.wraps(func)
            def watched(*args, _func=func, _ref=reference, **kwargs):
                outer = self._depth == 0
                if outer:
                    _numbers(args, self.allowed)
                    _numbers(kwargs, self.allowed)
                    if _ref is not None:
                        with contextlib.suppress(Exception):
                            _numbers(_ref(*copy.deepcopy(args), **copy.deepcopy(kwargs)),
                                     self.secret)
                self._depth += 1
                try:
                    result = _func(*args, **kwargs)
                finally:
                    self._depth -= 1
                if outer:
                    _numbers(result, self.allowed)
                return result
            namespace[name] = watched

    # -- the tests' side
    def _comparison(self, func):
        def watched(actual, expected, *args, **kwargs):
            _numbers(expected, self.secret)
            return func(actual, expected, *args, **kwargs)
        return watched

    def _scene(self, func):
        def watched(*args, **kwargs):
            _numbers(args, self.secret)
            _numbers({k: v for k, v in kwargs.items() if k != "shape"}, self.secret)
            return func(*args, **kwargs)
        return watched

    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_call(self, item):
        import cvlib.data
        from cvlib.data._registry import generators
        module, saved = item.module, []
        scenes = {id(f) for f in generators().values()}
        for name in ("close", "equal"):
            if callable(getattr(module, name, None)):
                saved.append((module, name, getattr(module, name)))
        for name, value in vars(module).items():
            if callable(value) and id(value) in scenes:
                saved.append((module, name, value))
        saved.append((cvlib.data, "load", cvlib.data.load))
        for owner, name, value in saved:
            wrap = self._comparison if name in ("close", "equal") else self._scene
            setattr(owner, name, wrap(value))
        try:
            yield
        finally:
            for owner, name, value in saved:
                setattr(owner, name, value)

    def pytest_runtest_logreport(self, report):
        if report.failed:
            hits = leaks(report.longreprtext, self.secret, self.allowed)
            if hits:
                self.found.setdefault(report.nodeid.split("::")[-1], []).append(
                    (hits, report.longreprtext[:600]))


FOOTER = ("\n\n# --- appended by tools/wrong_answers.py: record what the tests pass and get back\n"
          "import sys as _sys\n_sys.modules['cvlib_wrong_answers_watch'].instrument(globals())\n")


def watched_run(v: Variant, folder: Path) -> tuple:
    """(score, max, [messages], {test: [(printed secrets, message)]}): the hidden tests of `v`
    run in this process with :class:`Watch` (the variant written with :data:`FOOTER` into
    `folder`)."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"ch{v.chapter}.py").write_text(source(v) + FOOTER, encoding="utf-8")
    watch = Watch(v.chapter)
    sys.modules["cvlib_wrong_answers_watch"] = watch
    try:
        score, full, messages = hidden_in_process(folder, v.exercise, plugins=[watch])
    finally:
        del sys.modules["cvlib_wrong_answers_watch"]
    return score, full, messages, watch.found


# ------------------------------------------------------------------------------------------
# The public self-check
# ------------------------------------------------------------------------------------------

class _Timeout(Exception):
    pass


def _alarm(signum, frame):
    raise _Timeout("the self-check took too long")


def self_check(path: Path, exercise: str, timeout: int = 60) -> tuple[bool, str]:
    """(flagged, the report's text) of ``cvlib.check(exercise)`` on the module at `path`."""
    from cvlib.checks import check
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout)
    try:
        spec = importlib.util.spec_from_file_location(f"wrong_{path.parent.name}", path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        with contextlib.redirect_stdout(io.StringIO()):
            report = check(exercise, module=mod)
        return not bool(report), report.text()
    except _Timeout as exc:
        return True, str(exc)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


# ------------------------------------------------------------------------------------------
# The table
# ------------------------------------------------------------------------------------------

def _mark(x) -> str:
    return "-" if x is None else ("yes" if x else "no")


def summary(outcomes) -> dict:
    wrong = [o for o in outcomes if not o.variant.correct]
    right = [o for o in outcomes if o.variant.correct]
    diag = [o for o in wrong if o.variant.diagnosis]
    return {"wrong": len(wrong), "caught_hidden": sum(not o.full for o in wrong),
            "flagged_check": sum(bool(o.flagged) for o in wrong),
            "diagnosable": len(diag), "named_hidden": sum(bool(o.hidden_named) for o in diag),
            "named_check": sum(bool(o.check_named) for o in diag),
            "right": len(right), "right_full": sum(o.full for o in right),
            "right_check_pass": sum(not o.flagged for o in right)}


def table(outcomes, how: str, secs: float) -> str:
    s = summary(outcomes)
    lines = [
        "# Class-style answers against the hidden tests and the self-checks", "",
        "Generated by `make wrong-answers` (`tools/wrong_answers.py`) from the corpus "
        "`tools/wrong_answers/chNN.toml`: each variant patches one SOLUTION block of "
        "`solutions/chNN.py` with a mistake a class makes, or (*right*) with a correct answer "
        f"written differently. Hidden tests run {how}; *hidden* is the exercise's score / its "
        "full marks; *self-check* says whether `cvlib.check(\"N.M\")` flags the variant; "
        "*named* whether the hidden tests' (and the self-check's) messages name the declared "
        "diagnosis (`-`: no structural diagnosis applies to that mistake).",
        f"Run time {secs:.0f} s.", "",
        "## Summary", "",
        f"- Wrong answers caught by the hidden tests (lose points): **{s['caught_hidden']} of "
        f"{s['wrong']}**",
        f"- Wrong answers flagged by the public self-checks: **{s['flagged_check']} of "
        f"{s['wrong']}** ({s['flagged_check'] / max(s['wrong'], 1):.0%})",
        f"- Diagnosis named, of the {s['diagnosable']} wrong answers that have one: hidden "
        f"tests **{s['named_hidden']}**, self-checks **{s['named_check']}**",
        f"- Right answers written differently at full marks: **{s['right_full']} of "
        f"{s['right']}**; passing their self-check: **{s['right_check_pass']} of {s['right']}**",
        "", "## Variants", "",
        "| variant | exercise | mistake | hidden | self-check | named (hidden / check) |",
        "|---|---|---|---|---|---|"]
    for o in outcomes:
        v = o.variant
        verdict = ("full" if o.full else "LOSES") if v.correct else (
            "NOT CAUGHT" if o.full else "caught")
        flag = ("passes" if not o.flagged else "FLAGS") if v.correct else (
            "flags" if o.flagged else "misses")
        named = "-" if not v.diagnosis else \
            f"{_mark(o.hidden_named)} / {_mark(o.check_named)} ({v.diagnosis})"
        kind = ("*right*: " if v.correct else "") + v.kind.replace("|", "/")
        lines.append(f"| `{v.id}` | {v.exercise} | {kind} | {o.score:g}/{o.max_score:g} "
                     f"{verdict} | {flag} | {named} |")
    return "\n".join(lines) + "\n"


def run(variants, jobs=2, in_process=False, timeout=60, watch=False) -> list[Outcome]:
    """The outcome of every variant; with `watch` (in-process only), also the secrets its
    hidden tests' messages print."""
    outcomes = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        if not in_process:
            graded = grade(variants, work, jobs)
        for v in variants:
            folder = work / "local" / v.folder_name
            write_submissions([v], work / "local")
            found = {}
            if in_process and watch:
                sc, mx, msgs, found = watched_run(v, work / "watched" / v.folder_name)
            elif in_process:
                sc, mx, msgs = hidden_in_process(folder, v.exercise)
            else:
                sc, mx, msgs = graded[v.id]
            flagged, text = self_check(folder / f"ch{v.chapter}.py", v.exercise, timeout)
            outcomes.append(Outcome(v, sc, mx, msgs, flagged, text, found))
    return outcomes


def rebuild(paths, out) -> int:
    """Write the table from saved outcomes (``--json`` files), in the corpus's order."""
    saved = {}
    for path in paths:
        saved.update({row["id"]: row for row in json.loads(Path(path).read_text())})
    outcomes = [Outcome(v, saved[v.id]["score"], saved[v.id]["max_score"],
                        saved[v.id]["hidden_messages"], saved[v.id]["flagged"],
                        saved[v.id]["check_text"]) for v in load() if v.id in saved]
    Path(out).write_text(table(outcomes, "through the grader (`cvlib grade --batch`, sandboxed)",
                               0.0).replace("Run time 0 s.", "Rebuilt from saved runs."),
                         encoding="utf-8")
    print(json.dumps(summary(outcomes)))
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--chapters", default="2,3,4,5,6")
    ap.add_argument("--ids", default="", help="comma-separated variant ids")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--in-process", action="store_true",
                    help="run the hidden tests in this process instead of the grader")
    ap.add_argument("--out", default=str(ROOT / "tests" / "exercises" / "WRONG_ANSWERS.md"))
    ap.add_argument("--json", default=None, help="also write the outcomes as JSON here")
    ap.add_argument("--leaks", action="store_true", help="with --in-process: also look for "
                    "expected values and scene parameters in the hidden tests' messages")
    ap.add_argument("--from-json", nargs="+", default=None, metavar="JSON",
                    help="rebuild the table from outcomes saved with --json (later files win "
                         "for a variant in several)")
    a = ap.parse_args(argv)
    if a.from_json:
        return rebuild(a.from_json, a.out)
    chapters = {f"{int(c):02d}" for c in a.chapters.split(",") if c}
    ids = {i for i in a.ids.split(",") if i} or None
    variants = load(chapters, ids)
    t0 = time.perf_counter()
    if a.leaks and not a.in_process:
        ap.error("--leaks needs --in-process (the messages are watched in this process)")
    outcomes = run(variants, a.jobs, a.in_process, watch=a.leaks)
    secs = time.perf_counter() - t0
    how = "in-process (`--in-process`)" if a.in_process else \
        "through the grader (`cvlib grade --batch`, sandboxed)"
    Path(a.out).write_text(table(outcomes, how, secs), encoding="utf-8")
    if a.json:
        Path(a.json).write_text(json.dumps([{
            "id": o.variant.id, "exercise": o.variant.exercise, "correct": o.variant.correct,
            "diagnosis": o.variant.diagnosis, "score": o.score, "max_score": o.max_score,
            "flagged": o.flagged, "hidden_named": o.hidden_named, "check_named": o.check_named,
            "hidden_messages": o.hidden_messages, "check_text": o.check_text,
            "leaks": o.leaks} for o in outcomes], indent=1))
    for o in outcomes:
        for test, hits in o.leaks.items():
            for numbers, message in hits:
                print(f"{o.variant.id} {test} prints {', '.join(numbers)}: {message[:300]}")
    if a.leaks:
        print(f"{sum(bool(o.leaks) for o in outcomes)} of {len(outcomes)} variants' messages "
              "print an expected value or a scene parameter")
    print(json.dumps(summary(outcomes)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

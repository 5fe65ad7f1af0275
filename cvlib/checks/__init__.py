"""Public self-checks for the exercises: ``cvlib.check("2.1")`` in an exercise notebook.

Each check runs the student's function from ``chNN.py`` in the student's own kernel and prints a
clear pass/fail line with a hint. Checks test properties and sanity values (shapes, symmetries,
invariances, limiting cases) and never contain the hidden tests' inputs or answers; those live
only in the instructor's ``tests/exercises/``.

``cvlib.check("2.1")`` checks one exercise, ``cvlib.check("2")`` a whole chapter and
``cvlib.check("all")`` every chapter (the same view as ``cvlib progress`` in a terminal): per
chapter, which exercises pass all their self-checks, which are started and which not yet.
When ``chNN.py`` cannot even be loaded (a syntax error, a misspelt import), that is shown first
and alone: the file, the line, the offending text with a caret, and what to do.

Chapter NN's checks are in ``cvlib/checks/chNN.py``, each a function registered with
:func:`public_check` that takes the student's module and raises ``AssertionError`` with a message
when the property fails.

Examples
--------
>>> import cvlib
>>> cvlib.check("9.9")
Traceback (most recent call last):
...
ValueError: no public checks for Exercise 9.9; exercises with checks: ...
"""
from __future__ import annotations

import contextlib
import html
import importlib
import importlib.util
import io
import pkgutil
import re
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

_CHECKS: dict[str, list] = {}
PASS, FAIL, TODO = "✓", "✗", "·"
_COLOURS = {PASS: "#1a7f37", FAIL: "#cf222e", TODO: "#6e7781"}


def public_check(exercise: str, hint: str = ""):
    """Register the decorated function as a public check of Exercise `exercise` ("N.M")."""
    def register(func):
        _CHECKS.setdefault(exercise, []).append((func, hint))
        return func
    return register


def _load_all():
    for mod in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{mod.name}")


def _key(exercise: str) -> tuple:
    return tuple(map(int, exercise.split(".")))


def exercises(chapter: int | None = None) -> list[str]:
    """The exercises that have public checks ("2.1", ...), of one chapter or all, in order."""
    _load_all()
    return sorted((e for e in _CHECKS if chapter is None or _key(e)[0] == chapter), key=_key)


def _html_lines(text: str) -> str:
    """Text lines as HTML, each leading mark (✓ ✗ ·) coloured."""
    out = []
    for line in text.splitlines():
        esc = html.escape(line)
        m = re.match(r"^(\s*)([✓✗·])(.*)$", esc)
        if m:
            esc = (f'{m.group(1)}<span style="color:{_COLOURS[m.group(2)]};font-weight:bold">'
                   f"{m.group(2)}</span>{m.group(3)}")
        out.append(esc)
    return ('<pre class="cvlib-check" style="white-space:pre-wrap">' + "\n".join(out)
            + "</pre>")


class _Shown:
    """Shown as its text by ``print``/``repr``, and as the same text, marks coloured, in Lab."""

    def text(self) -> str:  # pragma: no cover - every subclass has its own
        raise NotImplementedError

    def __repr__(self):
        return self.text()

    __str__ = __repr__

    def _repr_html_(self):
        return _html_lines(self.text())


# --- loading the student's module ----------------------------------------------------------

@dataclass(repr=False)
class LoadProblem(_Shown):
    """``chNN.py`` could not be loaded, so no check ran: where and what, without a traceback."""
    module: str
    kind: str
    message: str
    filename: str | None = None
    lineno: int | None = None
    line: str | None = None
    col: int | None = None       # 1-based start of the caret
    width: int = 1
    advice: str = ""

    def __bool__(self):
        return False

    passed = 0

    def text(self) -> str:
        name = Path(self.filename).name if self.filename else f"{self.module}.py"
        head = f"{FAIL} {name} could not be loaded, so no check ran."
        where = f"  {name}, line {self.lineno}: " if self.lineno else f"  {name}: "
        out = [head, "", where + f"{self.kind}: {self.message}"]
        if self.line is not None:
            out.append("      " + self.line.rstrip())
            if self.col:
                out.append("      " + " " * (self.col - 1) + "^" * max(1, self.width))
        out += ["", "  " + self.advice]
        return "\n".join(out)


def _problem(module_name: str, exc: BaseException, path: Path | None) -> LoadProblem:
    """Describe a failed import of the student's module by the line in *their* file."""
    fname = str(path) if path else None
    if isinstance(exc, SyntaxError):
        text = exc.text if exc.text is not None else None
        offset = exc.offset or 0
        lead = 0
        if text is not None:
            text = text.rstrip("\n")
            lead = len(text) - len(text.lstrip())
            text = text.strip()
        end = getattr(exc, "end_offset", None) or offset
        same_line = getattr(exc, "end_lineno", exc.lineno) == exc.lineno
        width = (end - offset) if (same_line and end and end > offset) else 1
        kind = "IndentationError" if isinstance(exc, IndentationError) else "SyntaxError"
        return LoadProblem(module_name, kind, exc.msg, exc.filename or fname, exc.lineno,
                           text, max(offset - lead, 1) if text is not None else None, width,
                           f"Python cannot read {module_name}.py past this point: correct this "
                           f"line (or the one just above it), save the file, and run the check "
                           f"again.")
    frames = [f for f in traceback.extract_tb(exc.__traceback__)
              if path is not None and Path(f.filename).resolve() == path.resolve()
              or Path(f.filename).stem == module_name]
    frame = frames[-1] if frames else None
    line, col, width = None, None, 1
    if frame is not None and frame.line:
        raw = frame.line
        line = raw.strip()
        if getattr(frame, "colno", None) is not None and frame.end_colno:
            lead = len(raw) - len(raw.lstrip())
            # frame.colno counts from the start of the file's line; `line` lost its indentation
            full = _source_line(frame.filename, frame.lineno)
            lead = len(full) - len(full.lstrip()) if full else lead
            col = frame.colno - lead + 1
            width = max(1, frame.end_colno - frame.colno)
    if isinstance(exc, ImportError):
        advice = (f"{module_name}.py imports something that cannot be found: check the spelling "
                  "of the import on this line (only numpy, scipy, scikit-image, matplotlib, "
                  "networkx and cvlib are installed), save, and run the check again.")
    else:
        advice = (f"This line runs when {module_name}.py is loaded (it is outside any function): "
                  "correct it or move it into a function, save, and run the check again.")
    return LoadProblem(module_name, type(exc).__name__, str(exc),
                       frame.filename if frame else fname, frame.lineno if frame else None,
                       line, col, width, advice)


def _source_line(filename: str, lineno: int) -> str | None:
    try:
        return Path(filename).read_text(encoding="utf-8", errors="replace").splitlines()[
            lineno - 1]
    except (OSError, IndexError):
        return None


def _module_name(chapter: int) -> str:
    return f"ch{chapter:02d}"


def load(chapter: int, folder: str | Path | None = None):
    """The student's ``chNN`` module, freshly (re)loaded, or a :class:`LoadProblem`.

    Without `folder`, ``chNN`` is imported from the kernel's path (the exercise notebook's
    folder), reloading it if it was imported before, so an edit is always picked up; with
    `folder`, ``folder/chNN.py`` is loaded on its own.
    """
    name = _module_name(chapter)
    if folder is not None:
        path = Path(folder) / f"{name}.py"
        if not path.is_file():
            return LoadProblem(name, "FileNotFoundError", f"there is no {path}",
                               advice="Give the folder that holds your chNN.py files.")
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.path.insert(0, str(path.parent.resolve()))
        try:
            spec.loader.exec_module(module)
        except Exception as exc:  # noqa: BLE001 - any failure to load is the student's to fix
            return _problem(name, exc, path)
        finally:
            sys.path.remove(str(path.parent.resolve()))
        return module
    spec = importlib.util.find_spec(name) if name not in sys.modules else None
    path = Path(sys.modules[name].__file__) if name in sys.modules and getattr(
        sys.modules[name], "__file__", None) else (Path(spec.origin) if spec and spec.origin
                                                  else None)
    if name not in sys.modules and spec is None:
        return LoadProblem(name, "ModuleNotFoundError", f"there is no {name}.py here",
                           advice=f"Run the check in the exercise notebook, which sits beside "
                                  f"{name}.py (in exercises/), or pass module=...")
    try:
        if name in sys.modules:
            return importlib.reload(sys.modules[name])  # never check a stale copy
        return importlib.import_module(name)
    except Exception as exc:  # noqa: BLE001 - any failure to load is the student's to fix
        return _problem(name, exc, path)


# --- in a notebook: autoreload's report of a broken chNN.py, made short -------------------------

_SEEN: dict = {}


def _probe(name: str, path: Path) -> LoadProblem | None:
    """Load `path` into a scratch module: the problem a reload of it would hit, or None."""
    spec = importlib.util.spec_from_file_location(name, path)
    scratch = importlib.util.module_from_spec(spec)
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            spec.loader.exec_module(scratch)
    except Exception as exc:  # noqa: BLE001 - any failure to load is the student's to fix
        return _problem(name, exc, path)
    return None


def _before_cell(info=None):
    """IPython ``pre_run_cell`` callback: when an edited ``chNN.py`` no longer loads, say so
    briefly (the file, the line, a caret, what to do) instead of autoreload's two tracebacks;
    a ``cvlib.check`` cell shows it itself, so there it stays silent."""
    from IPython import get_ipython
    shell = get_ipython()
    magics = shell.magics_manager.registry.get("AutoreloadMagics") if shell else None
    reloader = getattr(magics, "_reloader", None)
    broken = []
    for name, mod in list(sys.modules.items()):
        if not re.fullmatch(r"ch\d\d", name) or not getattr(mod, "__file__", None):
            continue
        path = Path(mod.__file__)
        try:
            stamp = path.stat().st_mtime_ns
        except OSError:
            continue
        if _SEEN.get(name) != stamp:
            _SEEN[name] = stamp
            problem = _probe(name, path)
            if problem is not None:
                broken.append(problem)
    if reloader is not None:
        reloader.hide_errors = bool(broken)  # autoreload reports everything else as usual
    cell = getattr(info, "raw_cell", "") or ""
    if broken and "cvlib.check(" not in cell:
        for problem in broken:
            print(problem.text(), file=sys.stderr)


def _install_in_ipython() -> None:
    """Register :func:`_before_cell` once in the running IPython, if any."""
    try:
        from IPython import get_ipython
    except ImportError:
        return
    shell = get_ipython()
    if shell is None or getattr(shell, "_cvlib_checks_installed", False):
        return
    for name, mod in list(sys.modules.items()):
        if re.fullmatch(r"ch\d\d", name) and getattr(mod, "__file__", None):
            with contextlib.suppress(OSError):
                _SEEN[name] = Path(mod.__file__).stat().st_mtime_ns
    shell.events.register("pre_run_cell", _before_cell)
    shell._cvlib_checks_installed = True


# --- one exercise -----------------------------------------------------------------------------

@dataclass(repr=False)
class Report(_Shown):
    """The outcome of :func:`check` for one exercise: one line per check; true when all passed."""
    exercise: str
    lines: list = field(default_factory=list)
    passed: int = 0
    total: int = 0
    not_implemented: int = 0

    def __bool__(self):
        return self.passed == self.total

    @property
    def status(self) -> str:
        """"done" (every check passes), "started" or "not started" (every check hits a stub)."""
        if self:
            return "done"
        return "not started" if self.not_implemented == self.total else "started"

    def text(self) -> str:
        verdict = "all passed" if self else f"{self.total - self.passed} failed"
        return "\n".join([f"Exercise {self.exercise}: {self.passed}/{self.total} checks passed "
                          f"({verdict})"] + self.lines)


def _run(exercise: str, mod) -> Report:
    report = Report(exercise)
    for func, hint in _CHECKS[exercise]:
        report.total += 1
        title = (func.__doc__ or func.__name__).strip().splitlines()[0]
        try:
            func(mod)
        except NotImplementedError:
            report.not_implemented += 1
            report.lines.append(f"  {FAIL} {title}\n      not implemented yet (the function "
                                "still raises NotImplementedError)")
        except AssertionError as exc:
            report.lines.append(f"  {FAIL} {title}\n      {exc}"
                                + (f"\n      hint: {hint}" if hint else ""))
        except Exception as exc:  # noqa: BLE001 - show the student what their code raised
            where = traceback.extract_tb(exc.__traceback__)[-1]
            report.lines.append(f"  {FAIL} {title}\n      your code raised "
                                f"{type(exc).__name__}: {exc} (line {where.lineno} of "
                                f"{where.filename.split('/')[-1]})"
                                + (f"\n      hint: {hint}" if hint else ""))
        else:
            report.passed += 1
            report.lines.append(f"  {PASS} {title}")
    return report


# --- a chapter, the book ------------------------------------------------------------------

@dataclass(repr=False)
class ChapterProgress(_Shown):
    """Which exercises of a chapter pass their self-checks (``reports``: exercise -> Report)."""
    chapter: int
    reports: dict = field(default_factory=dict)
    problem: LoadProblem | None = None

    @property
    def done(self) -> list[str]:
        return [e for e, r in self.reports.items() if r.status == "done"]

    def __bool__(self):
        return self.problem is None and len(self.done) == len(self.reports)

    def summary(self) -> str:
        """One line: "Chapter 2: 3/9 exercises pass ..."."""
        if self.problem is not None:
            p = self.problem
            at = f", line {p.lineno}" if p.lineno else ""
            return (f"{FAIL} Chapter {self.chapter}: ch{self.chapter:02d}.py cannot be loaded "
                    f"({p.kind}{at}); cvlib.check(\"{self.chapter}\") shows where")
        started = any(r.status == "started" for r in self.reports.values())
        mark = PASS if self else (FAIL if started else TODO)  # ✗: some checks fail
        return (f"{mark} Chapter {self.chapter}: {len(self.done)}/{len(self.reports)} exercises "
                "pass their self-checks")

    def text(self) -> str:
        if self.problem is not None:
            return self.problem.text()
        out = [self.summary()]
        for e, r in self.reports.items():
            mark = {"done": PASS, "started": FAIL, "not started": TODO}[r.status]
            what = {"done": "all checks pass", "not started": "not started yet",
                    "started": f"{r.total - r.passed} of {r.total} checks fail"}[r.status]
            out.append(f"  {mark} Exercise {e:<5} {r.passed}/{r.total} checks  {what}")
        if not self:
            out.append(f'  (cvlib.check("{self.chapter}.M") shows an exercise\'s checks and '
                       "hints)")
        return "\n".join(out)


@dataclass(repr=False)
class BookProgress(_Shown):
    """Every chapter's :class:`ChapterProgress`, with a total."""
    chapters: list = field(default_factory=list)

    @property
    def done(self) -> int:
        return sum(len(c.done) for c in self.chapters)

    @property
    def total(self) -> int:
        return sum(len(exercises(c.chapter)) for c in self.chapters)

    def __bool__(self):
        return all(self.chapters)

    def text(self) -> str:
        out = [f"Your progress: {self.done}/{self.total} exercises pass their self-checks", ""]
        for c in self.chapters:
            out.append(c.summary())
            if c.problem is None:
                for status, mark in (("done", PASS), ("started", FAIL), ("not started", TODO)):
                    these = [e for e, r in c.reports.items() if r.status == status]
                    if these:
                        out.append(f"    {mark} {status + ':':<13} {', '.join(these)}")
        out += ["", 'cvlib.check("N") shows a chapter, cvlib.check("N.M") an exercise\'s checks.']
        return "\n".join(out)


def chapter_progress(chapter: int, module=None, folder=None, quiet: bool = True):
    """:class:`ChapterProgress` of `chapter`: its exercises' checks on the student's module."""
    mod = module if module is not None else load(chapter, folder)
    if isinstance(mod, LoadProblem):
        return ChapterProgress(chapter, problem=mod)
    progress = ChapterProgress(chapter)
    for e in exercises(chapter):
        out = io.StringIO()
        with contextlib.redirect_stdout(out) if quiet else contextlib.nullcontext():
            progress.reports[e] = _run(e, mod)
    return progress


def book_progress(folder=None) -> BookProgress:
    """:class:`BookProgress` over every chapter with checks."""
    chapters = sorted({_key(e)[0] for e in exercises()})
    return BookProgress([chapter_progress(c, folder=folder) for c in chapters])


def check(exercise: str, module=None):
    """Run the public checks of an exercise, a chapter or the whole book on the student's code.

    Parameters
    ----------
    exercise : str
        An exercise ``"N.M"`` (its checks, one line each, with hints); a chapter ``"N"`` (which
        of its exercises pass their checks); or ``"all"`` (every chapter).
    module : module, optional
        The module holding the student's functions; by default ``chNN`` is (re)imported from
        the working directory (the exercise notebook's folder), so edits are always picked up.

    Returns
    -------
    Report, ChapterProgress or BookProgress
        Shown as text (``print``) or, in a notebook, with coloured marks; true when every check
        passed. If ``chNN.py`` cannot be loaded, a :class:`LoadProblem` (false) says where.
    """
    if not isinstance(exercise, str):
        raise TypeError(f"`exercise` must be a string like '2.1', '2' or 'all', got "
                        f"{exercise!r}")
    _load_all()
    _install_in_ipython()
    if exercise == "all":
        if module is not None:
            raise ValueError("`module` is for one chapter or exercise, not 'all'")
        return book_progress()
    if re.fullmatch(r"\d+", exercise):
        chapter = int(exercise)
        if not exercises(chapter):
            raise ValueError(f"no public checks for Chapter {exercise}; chapters with checks: "
                             f"{', '.join(str(c) for c in sorted({_key(e)[0] for e in _CHECKS}))}")
        return chapter_progress(chapter, module)
    if exercise not in _CHECKS:
        known = sorted(_CHECKS, key=_key)
        raise ValueError(f"no public checks for Exercise {exercise}; exercises with checks: "
                         f"{', '.join(known) or '(none yet)'}")
    mod = module if module is not None else load(_key(exercise)[0])
    if isinstance(mod, LoadProblem):
        return mod
    return _run(exercise, mod)


_install_in_ipython()

"""Public self-checks for the exercises: ``cvlib.check("2.1")`` in an exercise notebook.

Each check runs the student's function from ``chNN.py`` in the student's own kernel and prints a
clear pass/fail line with a hint. Checks test properties and sanity values (shapes, symmetries,
invariances, limiting cases) and never contain the hidden tests' inputs or answers; those live
only in the instructor's ``tests/exercises/``.

While an exercise's checks run, the functions that would answer it (``cvlib/registry/
forbidden.toml``: the cvlib function that solves it, the library call that does the asked
algorithm) raise with an explanation, as they do when the grader runs the hidden tests
(:mod:`cvlib.checks._forbid`).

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

import importlib
import pkgutil
import sys
import traceback
from dataclasses import dataclass, field

from . import _forbid

_CHECKS: dict[str, list] = {}


def public_check(exercise: str, hint: str = ""):
    """Register the decorated function as a public check of Exercise `exercise` ("N.M")."""
    def register(func):
        _CHECKS.setdefault(exercise, []).append((func, hint))
        return func
    return register


def _load_all():
    for mod in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{mod.name}")


def _student_module(exercise: str, module=None):
    """The student's chapter module: the one given, or ``chNN`` freshly (re)imported."""
    if module is not None:
        return module
    name = f"ch{int(exercise.split('.')[0]):02d}"
    if name in sys.modules:
        return importlib.reload(sys.modules[name])  # never check a stale copy
    return importlib.import_module(name)


@dataclass
class Report:
    """The outcome of :func:`check`: one line per check; true when all passed."""
    exercise: str
    lines: list = field(default_factory=list)
    passed: int = 0
    total: int = 0

    def __bool__(self):
        return self.passed == self.total

    def __repr__(self):
        verdict = "all passed" if self else f"{self.total - self.passed} failed"
        return "\n".join([f"Exercise {self.exercise}: {self.passed}/{self.total} checks passed "
                          f"({verdict})"] + self.lines)


def check(exercise: str, module=None) -> Report:
    """Run the public checks of Exercise `exercise` (e.g. ``"2.1"``) on the student's code.

    Parameters
    ----------
    exercise : str
        The exercise number, "N.M".
    module : module, optional
        The module holding the student's functions; by default ``chNN`` is (re)imported from
        the working directory (the exercise notebook's folder), so edits are always picked up.
    """
    if not isinstance(exercise, str):
        raise TypeError(f"`exercise` must be a string like '2.1', got {exercise!r}")
    _load_all()
    if exercise not in _CHECKS:
        known = sorted(_CHECKS, key=lambda s: tuple(map(int, s.split("."))))
        raise ValueError(f"no public checks for Exercise {exercise}; exercises with checks: "
                         f"{', '.join(known) or '(none yet)'}")
    mod = _student_module(exercise, module)
    report = Report(exercise)
    # the functions that would answer this exercise raise while its checks run, as when graded
    spec = _forbid.registry().get(exercise)
    saved = _forbid.install(spec) if spec else []
    try:
        _run_checks(exercise, mod, report)
    finally:
        _forbid.restore(saved)
    return report


def _run_checks(exercise, mod, report):
    for func, hint in _CHECKS[exercise]:
        report.total += 1
        title = (func.__doc__ or func.__name__).strip().splitlines()[0]
        try:
            func(mod)
        except _forbid.ForbiddenCall as exc:
            report.lines.append(f"  ✗ {title}\n      {exc}")
        except NotImplementedError:
            report.lines.append(f"  ✗ {title}\n      not implemented yet (the function still raises "
                                "NotImplementedError)")
        except AssertionError as exc:
            report.lines.append(f"  ✗ {title}\n      {exc}" + (f"\n      hint: {hint}" if hint else ""))
        except Exception as exc:  # noqa: BLE001 - show the student what their code raised
            where = traceback.extract_tb(exc.__traceback__)[-1]
            report.lines.append(f"  ✗ {title}\n      your code raised {type(exc).__name__}: {exc} "
                                f"(line {where.lineno} of {where.filename.split('/')[-1]})"
                                + (f"\n      hint: {hint}" if hint else ""))
        else:
            report.passed += 1
            report.lines.append(f"  ✓ {title}")

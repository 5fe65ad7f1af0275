"""Forbidden calls: while an exercise is checked, the functions that would answer it raise.

``cvlib/registry/forbidden.toml`` lists, per exercise, the functions a submission may not call
to answer it (the cvlib functions that solve it, and the scipy / scikit-image / OpenCV
functions that do the asked algorithm), by dotted name, with the sentence a student reads.
:func:`install` replaces each by identity: every module attribute that *is* the
function (so package re-exports and a student's ``from ... import`` are covered; the modules
searched are those of the packages named and the student's ``chNN``) becomes a
function raising :class:`ForbiddenCall`; :func:`restore` puts everything back. ``cvlib.check``
does this around each exercise's checks. The grader's sandboxed workers (this file is executed
there from its source, standard library only) use :func:`guard_all` instead: every exercise's
functions are guarded once, in the workers' template, and a guard raises only while a call of an
exercise that forbids it runs. The book itself always uses the library functions.

Examples
--------
>>> import json
>>> spec = {"exercise": "9.9", "reason": "Exercise 9.9 asks you to write dumps yourself",
...         "names": ["json.dumps"]}
>>> from json import dumps  # a name bound elsewhere is not searched (not a chapter module)
>>> saved = install(spec)
>>> json.dumps([1])
Traceback (most recent call last):
...
cvlib.checks._forbid.ForbiddenCall: Exercise 9.9 asks you to write dumps yourself (json.dumps may not be called here)
>>> restore(saved)
>>> json.dumps([1])
'[1]'
"""
import functools
import importlib
import re
import sys

try:
    import tomllib
except ImportError:  # pragma: no cover - Python < 3.11
    tomllib = None


_CHAPTER = re.compile(r"(graded_)?ch\d\d")  # a student's module (grader, cvlib.check, tests)


class ForbiddenCall(BaseException):
    """A forbidden function was called (not an ``Exception``: ``except Exception`` can't hide it)."""


def load(path):
    """``{exercise: {"exercise", "reason", "names"}}`` from a forbidden.toml file."""
    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    out = {}
    for exercise, entry in data.items():
        names = list(entry.get("cvlib", [])) + list(entry.get("library", []))
        out[exercise] = {"exercise": exercise, "reason": str(entry["reason"]), "names": names}
    return out


def _resolve(dotted):
    """The object `dotted` names, importing its module (for checking the registry)."""
    module, _, attr = dotted.rpartition(".")
    try:
        return getattr(importlib.import_module(module), attr)
    except Exception:  # noqa: BLE001 - not installed, or not importable here
        return None


def _loaded(dotted):
    """The object `dotted` names if its module is loaded already (never imports anything)."""
    module, _, attr = dotted.rpartition(".")
    mod = sys.modules.get(module)
    return getattr(mod, attr, None) if mod is not None else None


def _raiser(dotted, reason):
    def forbidden(*args, **kwargs):
        raise ForbiddenCall(f"{reason} ({dotted} may not be called here)")
    forbidden.__name__ = dotted.rsplit(".", 1)[-1]
    forbidden.__qualname__ = forbidden.__name__
    return forbidden


def _guard(obj, state):
    """`obj` for the grader's worker (:func:`guard_all`): it raises :class:`ForbiddenCall`
    while an exercise that forbids it is graded (``state["current"]``), else calls `obj`."""
    forbidding = {}  # {exercise: the dotted name it forbids obj by}

    def guarded(*args, **kwargs):
        dotted = forbidding.get(state["current"])
        if dotted is not None:
            raise ForbiddenCall(f"{state['reasons'][state['current']]} ({dotted} may not be "
                                "called here)")
        return obj(*args, **kwargs)
    functools.update_wrapper(guarded, obj)
    guarded.forbidding = forbidding
    return guarded


def _replacement(state, dotted, obj):
    """Record `obj` (named `dotted`) as a target; ``(key, replacement)``."""
    if state.get("guards") is None:  # install(): one exercise, a function that always raises
        return id(obj), (obj, _raiser(dotted, state["reason"]))
    key = state["guards"].get(id(obj), id(obj))  # (already guarded under another name)
    if key not in state["targets"]:
        guard = _guard(obj, state)
        state["guards"][id(guard)] = key
        state["targets"][key] = (obj, guard)
    for exercise in state["exercises"][dotted]:
        state["targets"][key][1].forbidding.setdefault(exercise, dotted)
    return key, state["targets"][key]


def _refresh(state):
    """Resolve the names whose modules are loaded now; replace every reference found."""
    for dotted in sorted(state["pending"]):
        obj = _loaded(dotted)
        if obj is not None and callable(obj):
            state["pending"].discard(dotted)
            key, target = _replacement(state, dotted, obj)
            state["targets"][key] = target
    targets = state["targets"]
    if not targets:
        return
    for namespace, name, value in _holding(state, targets):
        namespace[name] = targets[id(value)][1]
        state["saved"].append((namespace, name, value))


def _holding(state, wanted):
    """``(namespace, name, value)`` for every searched name bound to an object of `wanted`
    (``{id(obj): (obj, other)}``). Most namespaces hold none: ``map(id, ...)`` finds that at C
    speed, so only the few that do are walked name by name."""
    found = []
    for namespace in _namespaces(state):
        if wanted.keys().isdisjoint(map(id, namespace.values())):
            continue
        for name, value in list(namespace.items()):
            hit = wanted.get(id(value))
            if hit is not None and value is hit[0]:
                found.append((namespace, name, value))
    return found


def _namespaces(state):
    """The namespaces searched: the modules of the packages named, and the chapter modules."""
    tops = state["tops"]
    for mod_name, module in list(sys.modules.items()):
        if mod_name.partition(".")[0] not in tops and not (
                mod_name[:1] in "cg" and _CHAPTER.fullmatch(mod_name)):
            continue
        namespace = getattr(module, "__dict__", None)
        if isinstance(namespace, dict):
            yield namespace


def install(spec):
    """Make every function of `spec["names"]` raise; returns what :func:`restore` needs.

    Nothing is imported for it: a function whose module is not loaded yet is replaced when an
    ``import`` statement loads it (``builtins.__import__`` is wrapped until :func:`restore`),
    so the sandbox does not pay for importing libraries the submission never uses.
    """
    import builtins
    state = {"reason": spec["reason"], "pending": set(spec["names"]), "targets": {},
             "saved": [], "tops": {d.split(".")[0] for d in spec["names"]},
             "real": builtins.__import__}
    _refresh(state)
    return _hook(state)


def _hook(state):
    """Wrap ``builtins.__import__``: an import that loads modules refreshes `state`."""
    import builtins

    def hooked(*args, **kwargs):
        before = len(sys.modules)  # (a nested import may refresh while a module is half made)
        module = state["real"](*args, **kwargs)
        if len(sys.modules) != before:
            _refresh(state)
        return module
    state["hook"] = builtins.__import__ = hooked
    return state


def guard_all(specs):
    """The grader's worker: guard every function any exercise of `specs` (``{exercise: spec}``,
    :func:`load`) forbids, once, for the worker's life; returns the state, whose
    ``"current"`` (an exercise id or None) the worker sets around each call.

    A guarded function is the function (same name, docstring, signature) outside the
    exercises that forbid it; inside them it raises, as :func:`install` makes it. Done once in
    the workers' template, before they are forked, instead of an install and a restore per
    exercise in every worker (which walked every loaded module's namespace twice each time);
    modules imported later are covered by the same import hook as :func:`install`'s.
    """
    import builtins
    exercises = {}
    for exercise, spec in sorted(specs.items()):
        for dotted in spec["names"]:
            exercises.setdefault(dotted, []).append(exercise)
    state = {"current": None, "reasons": {e: s["reason"] for e, s in specs.items()},
             "exercises": exercises, "pending": set(exercises), "targets": {}, "guards": {},
             "saved": [], "tops": {d.split(".")[0] for d in exercises},
             "real": builtins.__import__}
    _refresh(state)
    return _hook(state)


def restore(state):
    """Undo :func:`install` (a falsy `state`: nothing to undo)."""
    if not state:
        return
    import builtins
    if builtins.__import__ is state["hook"]:
        builtins.__import__ = state["real"]
    for namespace, name, value in reversed(state["saved"]):
        namespace[name] = value
    state["saved"] = []
    # A module first imported while the functions were replaced bound a replacement itself
    # (``from .lines import hough_lines`` ran during the check): give it the real one too.
    real = {id(raiser): (raiser, obj) for obj, raiser in state["targets"].values()}
    for namespace, name, value in _holding(state, real):
        namespace[name] = real[id(value)][1]


@functools.lru_cache(maxsize=1)
def registry():
    """The project's forbidden calls, ``cvlib/registry/forbidden.toml``."""
    from pathlib import Path
    return load(Path(__file__).resolve().parents[1] / "registry" / "forbidden.toml")

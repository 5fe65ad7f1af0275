"""Forbidden calls: while an exercise is checked, the functions that would answer it raise.

``cvlib/registry/forbidden.toml`` lists, per exercise, the functions a submission may not call
to answer it (the cvlib functions that solve it, and the scipy / scikit-image / OpenCV
functions that do the asked algorithm), by dotted name, with the sentence a student reads.
:func:`install` replaces each by identity: every module attribute that *is* the
function (so package re-exports and a student's ``from ... import`` are covered; the modules
searched are those of the packages named and the student's ``chNN``) becomes a
function raising :class:`ForbiddenCall`; :func:`restore` puts everything back. The grader's
sandboxed worker does this around each exercise's tests (this file is executed there from its
source, standard library only), and ``cvlib.check`` around each exercise's checks; the book
itself always uses the library functions.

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


def _refresh(state):
    """Resolve the names whose modules are loaded now; replace every reference found."""
    for dotted in sorted(state["pending"]):
        obj = _loaded(dotted)
        if obj is not None and callable(obj):
            state["pending"].discard(dotted)
            state["targets"][id(obj)] = (obj, _raiser(dotted, state["reason"]))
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

    def hooked(*args, **kwargs):
        before = len(sys.modules)  # (a nested import may refresh while a module is half made)
        module = state["real"](*args, **kwargs)
        if len(sys.modules) != before:
            _refresh(state)
        return module
    state["hook"] = builtins.__import__ = hooked
    return state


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

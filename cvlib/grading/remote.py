"""The hidden tests' ``impl`` when grading: ``impl.ch02.disparity(...)`` runs in the sandbox.

:class:`RemoteImpl` looks like the in-process ``Impl`` of ``tests/exercises/conftest.py``: an
attribute per chapter module, an attribute per function. Calling one sends the arguments to the
submission's sandboxed worker (:class:`~cvlib.grading.sandbox.Sandbox`) and returns the decoded
result. What goes wrong becomes a test failure with a message for the student:

* the student's function raised ``ValueError`` (say): a :class:`StudentError` that *is* a
  ``ValueError`` is raised, so ``pytest.raises(ValueError)`` in a test still works;
* ``NotImplementedError``, a missing file or function, an import that failed, a timeout, a crash,
  running out of memory, ``sys.exit``, a result that is not plain data: ``pytest.fail`` with the
  reason (an ``OutcomeException``, which no ``except Exception`` in a test can swallow).

Each test has a wall-clock budget (``Limits.time``) shared by all its calls.
"""
from __future__ import annotations

import builtins
import time

import pytest

from .sandbox import Reply, Sandbox

STRIKES = 2  # time-outs (in different tests) after which a function is no longer called


class StudentError(Exception):
    """Base of the exceptions re-raised for a student's function that raised."""


_CLASSES: dict[str, type] = {}


def _student_exception(type_name: str, builtin: bool, text: str) -> Exception:
    base = getattr(builtins, type_name, None) if builtin else None
    if not (isinstance(base, type) and issubclass(base, Exception)):
        base = Exception
    key = (type_name, base)
    if key not in _CLASSES:
        try:
            _CLASSES[key] = type(type_name, (StudentError, base), {"__str__": lambda s: s.text})
        except TypeError:  # an exception class that cannot be combined: keep its name only
            _CLASSES[key] = type(type_name, (StudentError,), {"__str__": lambda s: s.text})
    cls = _CLASSES[key]
    try:
        exc = cls.__new__(cls)
    except TypeError:
        exc = StudentError.__new__(StudentError)
    exc.text = text
    return exc


def _fail(text: str):
    pytest.fail(text, pytrace=False)


class RemoteImpl:
    """``impl`` for one submission's sandbox; :meth:`begin_test` starts each test's budget."""

    def __init__(self, sandbox: Sandbox):
        self.sandbox = sandbox
        # functions that timed out: {(module, func): [tests]}; after STRIKES they are not
        # called again, so one endless loop cannot use up the whole submission's budget
        self.timed_out: dict[tuple[str, str], list[str]] = {}
        self.test = ""
        self.begin_test()

    def begin_test(self, limit: float | None = None):
        """Start a test whose calls may use `limit` seconds (default: the per-test limit)."""
        self.limit = self.sandbox.limits.time if limit is None else limit
        self.sandbox.test_limit = self.limit
        self.spent = 0.0
        self.outputs: list[tuple[str, str, int]] = []

    def remaining(self) -> float:
        return self.limit - self.spent

    def __getattr__(self, name: str):
        if not (name.startswith("ch") and name[2:].isdigit()):
            raise AttributeError(name)
        return RemoteModule(self, name)


class RemoteModule:
    def __init__(self, impl: RemoteImpl, name: str):
        self._impl, self._name = impl, name
        if name not in impl.sandbox.modules:
            _fail(f"the submission has no {name}.py, so its exercises cannot be graded")

    def __getattr__(self, func: str):
        if func.startswith("__"):
            raise AttributeError(func)
        return RemoteFunction(self._impl, self._name, func)


class RemoteFunction:
    def __init__(self, impl: RemoteImpl, module: str, func: str):
        self._impl, self._module, self._func = impl, module, func
        self.__name__ = func

    def __repr__(self):
        return f"<student function {self._module}.{self._func}>"

    def __call__(self, *args, **kwargs):
        impl = self._impl
        strikes = impl.timed_out.get((self._module, self._func), [])
        if len(strikes) >= STRIKES:
            _fail(f"{self._module}.{self._func}() was not called: it did not finish within the "
                  f"time limit in {len(strikes)} earlier tests ({', '.join(strikes)}) or was "
                  "stopped there for waiting, so the grader stops calling it to grade the rest "
                  "of your submission in time")
        if impl.remaining() <= 0:
            _fail(f"{self._module}.{self._func}() was not called: this test's calls to your code "
                  f"already used the time limit ({impl.limit:g} s)")
        start = time.monotonic()
        impl.sandbox.import_seconds = 0.0
        reply = impl.sandbox.call(self._module, self._func, args, kwargs, impl.remaining())
        # a first call's import has its own limit; the test's budget pays for the call
        impl.spent += max(reply.seconds,
                          time.monotonic() - start - impl.sandbox.import_seconds)
        if reply.output_chars:
            impl.outputs.append((f"{self._module}.{self._func}", reply.output,
                                 reply.output_chars))
        if reply.ok:
            return reply.value
        if reply.kind in ("timeout", "idle") and impl.test not in strikes:
            impl.timed_out.setdefault((self._module, self._func), []).append(impl.test)
        raise_for(reply, f"{self._module}.{self._func}()", self._module,
                  impl.sandbox.limits.memory)


def raise_for(reply: Reply, call: str, module: str, memory: int):
    """Turn a failed :class:`Reply` into the exception the test sees."""
    kind = reply.kind
    if kind == "raised" and reply.error_type == "NotImplementedError":
        _fail(f"{call} is not implemented yet (it still raises NotImplementedError)")
    if kind == "raised":
        where = f" ({reply.where})" if reply.where else ""
        raise _student_exception(reply.error_type, reply.builtin,
                                 f"{call} raised {reply.error_type}: {reply.message}{where}")
    texts = {
        "nofile": f"the submission has no {module}.py, so its exercises cannot be graded",
        "import": reply.message,
        "start": f"the grader could not start a sandbox (not your fault; tell your instructor):"
                 f" {reply.message}",
        "missing": f"{module}.py has no function {call[len(module) + 1:-2]}() (was it renamed "
                   "or deleted?)",
        "notcallable": f"{call[:-2]} is a {reply.error_type}, not a function",
        "exit": f"{call} called sys.exit({reply.message}); a function should return its result",
        "memory": f"{call} ran out of memory (MemoryError; the limit is "
                  f"{memory / 1024 ** 3:g} GB of address space)",
        "unencodable": f"{call} returned {reply.message}: return numbers, strings, numpy arrays,"
                       " or lists, tuples and dicts of those",
        "toolarge": f"{call} returned more data than the grader accepts",
        "timeout": f"{call} {reply.message}: is there an endless loop, or a wait for input?",
        "idle": f"{call} {reply.message}: is it sleeping, or waiting for input, a lock or "
                "another process?",
        "crashed": f"{call} {reply.message}",
    }
    _fail(texts.get(kind, f"{call} failed ({kind}: {reply.message})"))

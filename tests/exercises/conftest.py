"""The hidden tests' view of the code they grade: ``impl.chNN.function(...)``.

``pytest tests/exercises --impl solutions`` (the default) grades the reference solutions,
``--impl exercises`` the generated stubs (every test must fail), and ``--impl PATH`` a submission:
a folder holding any of the ``chNN.py`` files, or a single ``chNN.py``.

A test asks for the chapter module it needs, ``impl.ch02``; a submission without that file fails
the chapter's tests with a message saying so, and other chapters are unaffected.

Here the code under test runs in the pytest process, which is what ``make test`` wants (fast,
debuggable). The grader (``cvlib grade``) runs the same tests with ``impl`` pointing at a
sandbox instead, so a hidden test must only call ``impl.chNN.function(...)`` with plain data
(numbers, strings, numpy arrays, lists/tuples/dicts of those) and judge the plain data returned.
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


class Impl:
    """Loads a chapter module (``ch02``) from the folder or file being graded, on first use."""

    def __init__(self, where: Path):
        self.where = where
        self._modules: dict = {}

    def _path(self, name: str) -> Path:
        if self.where.is_file():
            return self.where if self.where.stem == name else self.where.parent / f"__none__{name}"
        return self.where / f"{name}.py"

    def __getattr__(self, name: str):
        if not (name.startswith("ch") and name[2:].isdigit()):
            raise AttributeError(name)
        if name not in self._modules:
            path = self._path(name)
            if not path.exists():
                pytest.fail(f"the submission has no {name}.py, so its exercises cannot be graded",
                            pytrace=False)
            spec = importlib.util.spec_from_file_location(f"graded_{name}", path)
            module = importlib.util.module_from_spec(spec)
            try:
                spec.loader.exec_module(module)
            except Exception as exc:  # noqa: BLE001 - any import failure fails the test
                pytest.fail(f"{name}.py could not be imported: {type(exc).__name__}: {exc}",
                            pytrace=False)
            self._modules[name] = module
        return self._modules[name]


@pytest.fixture(scope="session")
def impl_path(request) -> Path:
    choice = request.config.getoption("--impl", default="solutions")
    if choice in ("solutions", "exercises"):
        return ROOT / choice
    path = Path(choice).resolve()
    if not path.exists():
        raise pytest.UsageError(f"--impl {choice}: no such file or folder")
    return path


class CurrentImpl:
    """``impl``: the in-process :class:`Impl` (``--impl``), or the grader's sandbox when grading.

    ``cvlib grade`` sets ``config.cvlib_grading_impl`` to a
    :class:`cvlib.grading.remote.RemoteImpl` for each submission in turn; every call through it
    runs in that submission's sandboxed worker process. The fixture is session-scoped (so that
    hypothesis tests may use it) and looks the current target up on every attribute access.
    """

    def __init__(self, config, local: Impl):
        self._config, self._local = config, local

    def __getattr__(self, name: str):
        remote = getattr(self._config, "cvlib_grading_impl", None)
        return getattr(remote if remote is not None else self._local, name)


@pytest.fixture(scope="session")
def impl(request, impl_path) -> CurrentImpl:
    return CurrentImpl(request.config, Impl(impl_path))

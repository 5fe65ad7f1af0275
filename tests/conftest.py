"""Shared test configuration: a headless matplotlib, and the exercise tests' ``--impl`` option."""
from __future__ import annotations

import matplotlib
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

# Property tests (tests/properties/): few examples, derandomised, by default, so `make test`
# stays within budget and gives the same result on every run; `--hypothesis-profile=long` for
# a longer local search (hypothesis' own pytest option).
_PROFILE = dict(deadline=None, database=None, print_blob=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.register_profile("quick", max_examples=12, derandomize=True, **_PROFILE)
settings.register_profile("long", max_examples=400, **_PROFILE)
settings.load_profile("quick")


def pytest_addoption(parser):
    parser.addoption(
        "--impl", default="solutions",
        help="what the hidden exercise tests grade: 'solutions' (default), 'exercises' (the "
             "generated stubs), or a PATH to a submission folder or a single chNN.py file")

# The grader's hostile corpus is data for the sandbox: pytest must never import it (not even for
# doctests, since `make test` collects with --doctest-modules).
collect_ignore_glob = ["grading/corpus/*"]

# Suites that start a browser, a JupyterLab or a JupyterHub run only when pytest is pointed at
# their folder (`make test-browser`, `make test-hub`), never as part of `pytest tests`.
_ON_REQUEST = ("browser", "hub")


def _asked_for(folder, config) -> bool:
    """Was pytest pointed at `folder` or at something inside it?"""
    from pathlib import Path
    for arg in config.args:
        path = Path(arg.split("::")[0]).resolve()
        if path == folder or folder in path.parents:
            return True
    return False


def pytest_ignore_collect(collection_path, config):
    from pathlib import Path
    here = Path(__file__).resolve().parent
    path = Path(collection_path).resolve()
    for name in _ON_REQUEST:
        folder = here / name
        if (path == folder or folder in path.parents) and not _asked_for(folder, config):
            return True
    return None


def pytest_collection_modifyitems(config, items):
    """In the student bundle (no solutions/), exercise registry entries cannot fully resolve.

    An exercise's entry names its solution and hidden tests, which ``cvlib release`` leaves out
    on purpose; the bundle's own test suite skips those claims instead of failing on them.
    """
    import pathlib

    import pytest
    root = pathlib.Path(__file__).resolve().parent.parent
    if (root / "solutions").exists():
        return
    skip = pytest.mark.skip(reason="student bundle: exercise entries point at solutions/ and "
                                   "hidden tests, which the bundle does not include")
    for item in items:
        if "test_every_registered_entry_resolves[ex-" in item.nodeid:
            item.add_marker(skip)

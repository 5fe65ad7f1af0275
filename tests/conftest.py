"""Shared test configuration: a headless matplotlib, and the exercise tests' ``--impl`` option."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")


def pytest_addoption(parser):
    parser.addoption(
        "--impl", default="solutions",
        help="what the hidden exercise tests grade: 'solutions' (default), 'exercises' (the "
             "generated stubs), or a PATH to a submission folder or a single chNN.py file")

# The grader's hostile corpus is data for the sandbox: pytest must never import it (not even for
# doctests, since `make test` collects with --doctest-modules).
collect_ignore_glob = ["grading/corpus/*"]

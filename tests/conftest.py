"""Shared test configuration: a headless matplotlib, and the exercise tests' ``--impl`` option."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")


def pytest_addoption(parser):
    parser.addoption(
        "--impl", default="solutions",
        help="what the hidden exercise tests grade: 'solutions' (default), 'exercises' (the "
             "generated stubs), or a PATH to a submission folder or a single chNN.py file")

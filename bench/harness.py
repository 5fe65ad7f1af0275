"""The benchmark harness: time cvlib and its peer on the same input, in the same run.

A *case* names a cvlib function and a peer (a scikit-image, scipy or OpenCV function that
computes the same thing), builds an input for a given size, and says how to measure agreement
(max abs difference, IoU, end-point error ...), so that a speed-up is never bought with a
different answer. For each size the harness reports the median time of repeated runs (warm-up
excluded), the ratio cvlib/peer and the agreement; over the sizes it fits the exponent of time
against pixel count, so that a quadratic surprise shows.
"""
from __future__ import annotations

import importlib
import math
import pkgutil
import statistics
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

SIZES = (256, 512, 1024)


@dataclass
class Case:
    """One benchmark: ``setup(n) -> inputs``; ``cvlib(inputs)`` and ``peer(inputs)`` compute the
    same thing; ``agree(a, b) -> float`` measures how close the answers are, in ``metric``."""
    name: str
    peer_name: str
    setup: Callable
    cvlib: Callable
    peer: Callable
    agree: Callable
    metric: str
    sizes: tuple = SIZES
    note: str = ""
    tags: tuple = field(default_factory=tuple)


def max_abs(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))


def iou(a, b) -> float:
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    union = np.count_nonzero(a | b)
    return 1.0 if union == 0 else np.count_nonzero(a & b) / union


def time_call(func, inputs, budget: float = 0.3, min_runs: int = 3, max_runs: int = 15):
    """Median seconds of repeated calls after one warm-up call; also returns the last result."""
    result = func(inputs)  # warm-up (imports, caches, numba compilation)
    times = []
    while len(times) < min_runs or (sum(times) < budget and len(times) < max_runs):
        start = time.perf_counter()
        result = func(inputs)
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def discover(only=None) -> list[Case]:
    """All cases in ``bench/cases/*.py`` (each module has a ``CASES`` list)."""
    from . import cases
    found = []
    for mod in pkgutil.iter_modules(cases.__path__):
        module = importlib.import_module(f"bench.cases.{mod.name}")
        found += list(getattr(module, "CASES", []))
    if only:
        found = [c for c in found if any(o in c.name for o in only)]
    return found


def run_case(case: Case, sizes=None, smoke: bool = False) -> list[dict]:
    records = []
    for n in (sizes or case.sizes):
        inputs = case.setup(n)
        if smoke:
            a, b = case.cvlib(inputs), case.peer(inputs)
            t_c = t_p = float("nan")
        else:
            t_c, a = time_call(case.cvlib, inputs)
            t_p, b = time_call(case.peer, inputs)
        records.append(dict(name=case.name, size=n, cvlib_s=t_c, peer=case.peer_name, peer_s=t_p,
                            ratio=t_c / t_p if t_p and not math.isnan(t_p) else float("nan"),
                            agreement=float(case.agree(a, b)), agreement_metric=case.metric,
                            note=case.note))
    return records


def exponent(records: list[dict]) -> float | None:
    """Least-squares slope of log(time) against log(pixels) over a case's sizes."""
    pts = [(r["size"] ** 2, r["cvlib_s"]) for r in records if r["cvlib_s"] and r["cvlib_s"] > 0]
    if len(pts) < 2:
        return None
    x = np.log([p for p, _ in pts])
    y = np.log([t for _, t in pts])
    return float(np.polyfit(x, y, 1)[0])

"""The benchmark harness: time cvlib and its peer on the same input, in the same run.

A *case* names a cvlib function and a peer (a scikit-image, scipy or OpenCV function that
computes the same thing), builds an input for a given size, and says how to measure agreement
(max abs difference, IoU, end-point error ...), so that a speed-up is never bought with a
different answer. Where the input has a ground truth (a synthetic scene), the case can also
score each answer against it (``error``), so that two methods that compute *different* things
(Horn-Schunck against Lucas-Kanade) are compared on accuracy as well as speed.

For each size the harness reports the median time of repeated runs (warm-up excluded; the two
functions are timed alternately so that a burst of load from other processes hits both), the
ratio cvlib/peer and the agreement; over the sizes it fits the exponent of time against pixel
count, so that a quadratic surprise shows. A case without a peer (split-and-merge, melting) is
timed for its growth alone.
"""
from __future__ import annotations

import importlib
import importlib.util
import math
import pkgutil
import statistics
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

SIZES = (256, 512, 1024)

#: Timing policy: at least MIN_RUNS timed calls of each function, more while both together
#: stay under BUDGET seconds (at most MAX_RUNS); a call slower than SLOW seconds is timed once.
BUDGET, MIN_RUNS, MAX_RUNS, SLOW = 2.0, 3, 25, 5.0
#: A call slower than this (seconds) is timed once, warm-up included, and the case stops growing.
MAX_CALL = 60.0


@dataclass
class Case:
    """One benchmark.

    ``setup(n) -> inputs`` builds the input of side ``n``; ``cvlib(inputs)`` and
    ``peer(inputs)`` compute the same thing; ``agree(a, b) -> float`` measures how close the two
    answers are, in ``metric``; ``tolerance`` is the agreement the case is expected to reach
    (``agree`` below it, or above it when ``higher_is_better``). ``error(result, inputs)``, if
    given, scores one answer against the input's ground truth in ``error_metric``. ``peer=None``
    makes a growth-only case. ``note`` says what differs between the two; ``plan`` why cvlib is
    slower and what to do about it (printed in RESULTS.md only when the case misses the target). ``requires`` names modules that must import for the case to run (a
    chapter that has not landed yet), ``smoke_size`` the side used by ``--smoke``.
    """
    name: str
    peer_name: str | None
    setup: Callable
    cvlib: Callable
    peer: Callable | None = None
    agree: Callable | None = None
    metric: str = ""
    sizes: tuple = SIZES
    note: str = ""
    plan: str = ""
    tolerance: float | None = None
    higher_is_better: bool = False
    error: Callable | None = None
    error_metric: str = ""
    requires: tuple = ()
    smoke_size: int = 32
    chapter: str = ""
    tags: tuple = field(default_factory=tuple)

    def available(self) -> bool:
        return all(importlib.util.find_spec(m) is not None for m in self.requires)

    def agrees(self, value: float) -> bool | None:
        if self.tolerance is None or value is None or math.isnan(value):
            return None
        return value >= self.tolerance if self.higher_is_better else value <= self.tolerance


# ---------------------------------------------------------------------------- agreement metrics

def max_abs(a, b) -> float:
    """Largest absolute difference (arrays of the same shape, or sequences of such arrays)."""
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return max(max_abs(x, y) for x, y in zip(a, b))
    return float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))


def rel_max_abs(a, b) -> float:
    """Largest absolute difference divided by the largest magnitude of ``b``."""
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return max(rel_max_abs(x, y) for x, y in zip(a, b))
    b = np.asarray(b, float)
    return max_abs(a, b) / max(float(np.max(np.abs(b))), 1e-300)


def iou(a, b) -> float:
    """Intersection over union of two binary masks (1 when both are empty)."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    union = np.count_nonzero(a | b)
    return 1.0 if union == 0 else np.count_nonzero(a & b) / union


def same_partition(a, b) -> float:
    """Fraction of pixels whose label agrees after matching labels one-to-one (1 = the same
    partition whatever the numbering)."""
    a, b = np.asarray(a).ravel(), np.asarray(b).ravel()
    pairs, counts = np.unique(np.stack([a, b]), axis=1, return_counts=True)
    # match labels greedily, largest overlaps first, each label of either image used once
    used_a, used_b, agree = set(), set(), 0
    for k in np.argsort(-counts, kind="stable"):
        la, lb = pairs[0, k], pairs[1, k]
        if la not in used_a and lb not in used_b:
            used_a.add(la)
            used_b.add(lb)
            agree += counts[k]
    return float(agree / a.size)


def mean_epe(a, b) -> float:
    """Mean end-point error between two flows ``(u, v)`` (pixels)."""
    return float(np.mean(np.hypot(np.asarray(a[0]) - b[0], np.asarray(a[1]) - b[1])))


def point_distance(a, b) -> float:
    """Largest distance from a point of either set to the nearest point of the other (the
    Hausdorff distance of two (N, k) point sets; 0 when both are empty, inf when one is)."""
    a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
    if a.size == 0 and b.size == 0:
        return 0.0
    if a.size == 0 or b.size == 0:
        return math.inf
    from scipy.spatial import cKDTree
    return float(max(cKDTree(b).query(a)[0].max(), cKDTree(a).query(b)[0].max()))


# -------------------------------------------------------------------------------------- timing

def time_call(func, inputs, budget: float = 0.3, min_runs: int = 3, max_runs: int = 15):
    """Median seconds of repeated calls after one warm-up call; also returns the last result."""
    result = func(inputs)  # warm-up (imports, caches, numba compilation)
    times = []
    while len(times) < min_runs or (sum(times) < budget and len(times) < max_runs):
        start = time.perf_counter()
        result = func(inputs)
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def _timed(func, inputs, cpu=None):
    start, start_cpu = time.perf_counter(), time.process_time()
    result = func(inputs)
    if cpu is not None:
        cpu.append(time.process_time() - start_cpu)
    return time.perf_counter() - start, result


def time_pair(f_a, f_b, inputs, budget=BUDGET, min_runs=MIN_RUNS, max_runs=MAX_RUNS,
              slow=SLOW, max_call=MAX_CALL):
    """Time two functions alternately on the same inputs (``f_b`` may be None).

    Returns ``(median_a, median_b, result_a, result_b, runs, first_a, cpu)``: wall-clock
    medians over the timed runs (the first, warm-up call of each is excluded; ``first_a`` is its
    time, which includes numba compilation or cache loading), the last results, the number of
    timed runs (0 when the first call took over `max_call` seconds and is reported alone), and
    the medians of the process CPU time of each (``cpu = (a, b)``: less
    disturbed by other processes' load, but it adds up the threads of a multi-threaded peer).
    """
    ca0, cb0 = [], []
    first_a, a = _timed(f_a, inputs, ca0)
    first_b, b = _timed(f_b, inputs, cb0) if f_b else (math.nan, None)
    if first_a > max_call:
        # over a minute: the first call is the measurement (runs = 0 says so); compilation
        # and caches are noise at this scale
        return first_a, first_b, a, b, 0, first_a, (ca0[0], cb0[0] if cb0 else math.nan)
    if max(first_a, first_b if f_b else 0.0) > slow:
        min_runs = 1
    ta, tb, ca, cb = [], [], [], []
    while len(ta) < min_runs or (sum(ta) + sum(tb) < budget and len(ta) < max_runs):
        t, a = _timed(f_a, inputs, ca)
        ta.append(t)
        if f_b:
            t, b = _timed(f_b, inputs, cb)
            tb.append(t)
    med = lambda x: statistics.median(x) if x else math.nan
    return med(ta), med(tb), a, b, len(ta), first_a, (med(ca), med(cb))


# ---------------------------------------------------------------------------------- discovery

def discover(only=None, include_unavailable: bool = False) -> list[Case]:
    """All cases in ``bench/cases/*.py`` (each module has a ``CASES`` list) whose ``requires``
    modules import (all of them with `include_unavailable`)."""
    from . import cases
    found = []
    for mod in pkgutil.iter_modules(cases.__path__):
        module = importlib.import_module(f"bench.cases.{mod.name}")
        found += list(getattr(module, "CASES", []))
    if only:
        found = [c for c in found if any(o in c.name for o in only)]
    if not include_unavailable:
        found = [c for c in found if c.available()]
    return found


def _nan_if_none(x):
    return math.nan if x is None else float(x)


def run_case(case: Case, sizes=None, smoke: bool = False, max_call: float = MAX_CALL,
             log=None) -> list[dict]:
    """Time `case` at each size; one record per size (see the module docstring)."""
    records = []
    for n in (sizes or case.sizes):
        inputs = case.setup(n)
        if smoke:
            a = case.cvlib(inputs)
            b = case.peer(inputs) if case.peer else None
            t_c = t_p = first = math.nan
            runs, cpu = 0, (math.nan, math.nan)
        else:
            t_c, t_p, a, b, runs, first, cpu = time_pair(case.cvlib, case.peer, inputs)
        agreement = case.agree(a, b) if (case.peer and case.agree) else None
        rec = dict(name=case.name, chapter=case.chapter, size=n, cvlib_s=t_c,
                   peer=case.peer_name, peer_s=t_p,
                   ratio=t_c / t_p if t_p and not math.isnan(t_p) else math.nan,
                   agreement=_nan_if_none(agreement), agreement_metric=case.metric,
                   agrees=case.agrees(_nan_if_none(agreement)), tolerance=case.tolerance,
                   runs=runs, cvlib_first_s=first, cvlib_cpu_s=cpu[0], peer_cpu_s=cpu[1],
                   cpu_ratio=cpu[0] / cpu[1] if cpu[1] and not math.isnan(cpu[1]) else math.nan,
                   note=case.note)
        if case.error:
            rec.update(error_metric=case.error_metric,
                       cvlib_error=float(case.error(a, inputs)),
                       peer_error=float(case.error(b, inputs)) if case.peer else math.nan)
        records.append(rec)
        if log:
            log(rec)
        if not smoke and t_c > max_call:
            break
    return records


def exponent(records: list[dict], key: str = "cvlib_s") -> float | None:
    """Least-squares slope of log(time) against log(pixels) over a case's sizes."""
    pts = [(r["size"] ** 2, r[key]) for r in records
           if r.get(key) and r[key] > 0 and not math.isnan(r[key])]
    if len(pts) < 2:
        return None
    x = np.log([p for p, _ in pts])
    y = np.log([t for _, t in pts])
    return float(np.polyfit(x, y, 1)[0])

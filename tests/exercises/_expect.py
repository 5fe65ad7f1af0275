"""Assertions for the hidden tests whose failure messages are written for the student.

A message says what was checked, in which case, and how the answer is off (wrong shape, wrong
type, not close), but never what the expected answer is. :func:`reference` memoises an expensive
expected value for the whole grading process.
"""
from __future__ import annotations

import functools

import numpy as np
import pytest


def _fail(msg: str):
    pytest.fail(msg, pytrace=False)


def number(value, case: str) -> float:
    """`value` must be a real number (Python or numpy scalar, or a 0-d array)."""
    if isinstance(value, (bool, np.bool_, str, bytes)) or value is None:
        _fail(f"{case}: expected a number, got {type(value).__name__}")
    try:
        out = float(np.asarray(value).item()) if np.ndim(value) == 0 else None
    except (TypeError, ValueError):
        out = None
    if out is None:
        _fail(f"{case}: expected a single number, got {type(value).__name__} "
              f"of shape {np.shape(value)}")
    return out


def array(value, case: str, shape=None, dtype_kind="biuf") -> np.ndarray:
    """`value` must be a numeric array (of `shape`, if given)."""
    try:
        arr = np.asarray(value)
    except Exception:  # noqa: BLE001
        _fail(f"{case}: expected an array, got {type(value).__name__}")
    if arr.dtype.kind not in dtype_kind:
        _fail(f"{case}: expected a numeric array, got dtype {arr.dtype}")
    if shape is not None and arr.shape != tuple(shape):
        _fail(f"{case}: expected an array of shape {tuple(shape)}, got shape {arr.shape}")
    return arr


def close(actual, expected, case: str, *, rtol=1e-9, atol=0.0):
    """`actual` must be close to `expected` (same shape); the message hides `expected`."""
    exp = np.asarray(expected, dtype=float)
    if exp.ndim == 0:
        got = number(actual, case)
    else:
        got = array(actual, case, shape=exp.shape)
    got = np.asarray(got, dtype=float)
    if not np.all(np.isfinite(got)):
        _fail(f"{case}: the result contains NaN or infinity")
    if not np.allclose(got, exp, rtol=rtol, atol=atol):
        err = np.max(np.abs(got - exp) / np.maximum(np.abs(exp), 1e-300)) if rtol else None
        size = f" (largest relative error {err:.2g})" if err is not None and exp.ndim == 0 else ""
        _fail(f"{case}: the result is not within tolerance (rtol={rtol:g}, atol={atol:g}) of the "
              f"expected value{size}")


def equal(actual, expected, case: str):
    """`actual` must equal `expected` exactly (strings, ints, tuples ...)."""
    if actual != expected:
        _fail(f"{case}: the result is not the expected answer (got {actual!r})")


def _frozen(value):
    if isinstance(value, np.ndarray):
        value.setflags(write=False)
    elif isinstance(value, tuple):
        for v in value:
            _frozen(v)
    return value


def reference(func):
    """Memoise a reference computation: a pure function of hashable plain arguments (numbers,
    tuples, strings; a value taken from a student's result is converted to float first).

    The grader runs the same hidden tests on every submission in one process, so an expected
    value that costs time (an optimisation, a brute force, a fine grid) is computed once, not
    once per submission. The arrays in the result (also inside tuples) are made read-only, so no
    test can change what the next test or the next submission gets.
    """
    @functools.lru_cache(maxsize=256)
    @functools.wraps(func)
    def memo(*args):
        return _frozen(func(*args))
    return memo

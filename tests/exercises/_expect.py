"""Assertions for the hidden tests whose failure messages are written for the student.

A message says what was checked, in which case, and how the answer is off (wrong shape, wrong
type, the size of the error, and the kind of mistake it looks like: transposed, negated, scaled,
shifted by one sample, wrong at the border, uint8 wrap-around, degrees for radians ...; see
:mod:`cvlib.checks._diagnose`), but never what the expected answer is. The acceptance policy
(CONTRIBUTING, "Acceptance policy") is applied here: numpy scalars and bools are accepted,
any sequence for a pair, float32 where its precision suffices, tolerances relative to scale. :func:`reference` memoises an expensive
expected value for the whole grading process.
"""
from __future__ import annotations

import functools

import numpy as np
import pytest

from cvlib.checks._diagnose import describe, kinds, transposed_shape  # noqa: F401 - shared


def fail(msg: str):
    """Fail the test with `msg` as the student's message (no traceback)."""
    pytest.fail(msg, pytrace=False)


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


def boolean(value, case: str) -> bool:
    """`value` must be a truth value: Python's bool, numpy's ``np.bool_`` or a 0-d bool array.

    Compare the result with ``bool(...)``, never with ``is False``: ``np.False_ is False`` is
    false, and a student who computed the answer with numpy is right.
    """
    if isinstance(value, (bool, np.bool_)) or (isinstance(value, np.ndarray) and value.ndim == 0
                                                and value.dtype == bool):
        return bool(value)
    _fail(f"{case}: expected True or False, got {type(value).__name__}")


def pair(value, case: str, n: int = 2) -> tuple:
    """`value` must be a sequence of `n` items (tuple, list or array): returns them as a tuple."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__len__"):
        _fail(f"{case}: expected a sequence of {n} values (a tuple such as (a, b), a list or an "
              f"array), got {type(value).__name__}")
    if len(value) != n:
        _fail(f"{case}: expected {n} values, got {len(value)}")
    return tuple(value)


def is_seq(value) -> bool:
    """True for any sequence (tuple, list, array, ...) - what a docstring's "pair" accepts."""
    return hasattr(value, "__len__") and hasattr(value, "__getitem__") and not isinstance(
        value, (str, bytes, dict))


_KIND_NAMES = {"b": "boolean", "i": "signed integer", "u": "unsigned integer", "f": "float",
               "c": "complex", "iu": "integer", "biu": "integer or boolean", "biuf": "numeric",
               "iuf": "numeric", "uif": "numeric", "fc": "float"}


def array(value, case: str, shape=None, dtype_kind="biuf", why: str = "") -> np.ndarray:
    """`value` must be a numeric array (of `shape`, and of a dtype kind in `dtype_kind`).

    `why` says why the dtype matters ("integer labels"); the message names the dtype needed.
    """
    try:
        arr = np.asarray(value)
    except Exception:  # noqa: BLE001
        _fail(f"{case}: expected an array, got {type(value).__name__}")
    if arr.dtype.kind not in dtype_kind:
        need = _KIND_NAMES.get(dtype_kind, f"dtype kind {dtype_kind!r}")
        article = "an" if need[0] in "aeiou" else "a"
        _fail(f"{case}: expected {article} {need} array{f' ({why})' if why else ''}, got dtype "
              f"{arr.dtype}")
    if shape is not None and arr.shape != tuple(shape):
        hint = " (it looks transposed)" if transposed_shape(arr.shape, shape) else ""
        _fail(f"{case}: expected an array of shape {tuple(shape)}, got shape {arr.shape}{hint}")
    return arr


# float32 carries about 7 significant digits; a computation in float32 is accepted at a relative
# tolerance of 1e-5 of the quantity's scale (many operations each lose half an ulp).
FLOAT32_RTOL = 1e-5


def close(actual, expected, case: str, *, rtol=1e-9, atol=0.0, scale=None, float64_why=""):
    """`actual` must be close to `expected` (same shape); the message hides `expected`.

    An element passes when ``|actual - expected| <= atol + rtol * max(|expected|, scale)``:
    `scale` is the quantity's scale (the size of the values it is computed from; by default
    1e-9 of the largest expected magnitude), so values that are zero by cancellation are judged
    relative to that scale, not to themselves. A float32 answer is accepted at
    ``max(rtol, FLOAT32_RTOL)`` and the largest expected magnitude as scale, unless
    `float64_why` says why float64 is needed (then the message says so).
    """
    exp = np.asarray(expected, dtype=float)
    if exp.ndim == 0:
        got = number(actual, case)
        single = np.asarray(actual).dtype == np.float32 if hasattr(actual, "dtype") else False
    else:
        got = array(actual, case, shape=exp.shape)
        single = got.dtype in (np.float32, np.float16)
    got = np.asarray(got, dtype=float)
    if not np.all(np.isfinite(got)):
        bad = np.count_nonzero(~np.isfinite(got))
        _fail(f"{case}: the result contains NaN or infinity ({bad} of {got.size} values)")
    mag = float(np.max(np.abs(exp))) if exp.size else 0.0
    sc = 1e-9 * mag if scale is None else float(scale)
    if single and not float64_why:
        rtol, sc = max(rtol, FLOAT32_RTOL), max(sc, mag)
    tol = atol + rtol * np.maximum(np.abs(exp), sc)
    if np.all(np.abs(got - exp) <= tol):
        return
    how = describe(got, exp, rtol=rtol, atol=atol, scale=sc)
    f64 = (f"; float64 is needed here ({float64_why}), the answer is {np.asarray(actual).dtype}"
           if single and float64_why else "")
    _fail(f"{case}: not within tolerance of the expected value (rtol={rtol:g}"
          f"{f', atol={atol:g}' if atol else ''}): {how}{f64}")


def equal(actual, expected, case: str):
    """`actual` must equal `expected` exactly (strings, ints, tuples ...)."""
    if actual != expected:
        _fail(f"{case}: the result is not the expected answer (got {actual!r})")


def require(condition, message: str):
    """Fail with `message` unless `condition` (a bool or numpy bool)."""
    if not bool(condition):
        _fail(message)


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

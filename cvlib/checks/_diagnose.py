"""What kind of mistake a wrong numeric answer looks like, without saying what the answer is.

Shared by the public self-checks (``cvlib.check``) and the instructor's hidden tests, so a student
reads the same diagnosis in both places. :func:`describe` compares an answer with the expected
one and returns a sentence about the size of the error (orders of magnitude only, never a value)
and the structures it recognises:

- looks transposed, or (x, y) / (row, col) swapped;
- negated; scaled by a constant factor; off by a constant;
- degrees where radians are expected (or the reverse);
- shifted by one sample along an axis;
- wrong only at the border;
- wrapped around or clipped like uint8 arithmetic.

Examples
--------
>>> import numpy as np
>>> x = np.linspace(0.0, 1.0, 12).reshape(3, 4)
>>> kinds(-x, x)
['negated']
>>> kinds(np.degrees(x), x)
['degrees where radians are expected']
"""
from __future__ import annotations

import numpy as np

# Each diagnosis: (name, test(got, exp, close) -> bool). Order matters: the first ones are the
# most specific, and a diagnosis is only reported if the plain comparison failed.


def _close_fn(rtol, atol, scale):
    def close(a, b):
        a, b = np.asarray(a, float), np.asarray(b, float)
        if a.shape != b.shape:
            return False
        tol = atol + rtol * np.maximum(np.abs(b), scale) + 1e-12 * scale
        return bool(np.all(np.abs(a - b) <= tol))
    return close


def _swap_last(a):
    return np.swapaxes(a, -1, -2)


def _transposed(got, exp, close):
    """Rows and columns exchanged (of every image of a stack, for more than 2 axes)."""
    return exp.ndim >= 2 and exp.shape[-1] == exp.shape[-2] and exp.shape[-1] > 1 and \
        not close(exp, _swap_last(exp)) and close(got, _swap_last(exp))


def transposed_shape(got_shape, exp_shape) -> bool:
    """Whether an array of `got_shape` has the last two axes of `exp_shape` exchanged."""
    got_shape, exp_shape = tuple(got_shape), tuple(exp_shape)
    return len(exp_shape) >= 2 and got_shape != exp_shape and \
        got_shape == exp_shape[:-2] + exp_shape[-2:][::-1]


def _xy_swapped(got, exp, close):
    if exp.ndim >= 1 and exp.shape[-1] == 2 and not close(exp, exp[..., ::-1]) \
            and close(got, exp[..., ::-1]):
        return True
    return exp.ndim >= 1 and exp.shape[0] == 2 and not close(exp, exp[::-1]) \
        and close(got, exp[::-1])


def _negated(got, exp, close):
    return not close(exp, -exp) and close(got, -exp)


def _factor(got, exp):
    den = float(np.sum(exp * exp))
    return float(np.sum(got * exp)) / den if den > 0 else None


def _scaled(got, exp, close):
    k = _factor(got, exp)
    return k is not None and abs(k) > 1e-9 and not np.isclose(abs(k), 1.0, rtol=1e-6) \
        and not np.isclose(k, 180 / np.pi) and not np.isclose(k, np.pi / 180) \
        and close(got, k * exp)


def _offset(got, exp, close):
    d = got - exp
    c = float(np.median(d))
    return exp.size > 1 and c != 0 and close(got - c, exp)


def _degrees(got, exp, close):
    return not close(exp, np.degrees(exp)) and close(got, np.degrees(exp))


def _radians(got, exp, close):
    return not close(exp, np.radians(exp)) and close(got, np.radians(exp))


def _shifted_axes(got, exp, close):
    out = []
    for axis in range(exp.ndim):
        n = exp.shape[axis]
        if n < 4:
            continue
        for step in (1, -1):
            inner = [slice(None)] * exp.ndim
            inner[axis] = slice(1, n - 1)
            inner = tuple(inner)
            rolled = np.roll(exp, step, axis=axis)
            if not close(exp[inner], rolled[inner]) and close(got[inner], rolled[inner]):
                out.append(axis)
    return out


def _shifted(got, exp, close):
    return bool(_shifted_axes(got, exp, close))


def _border(got, exp, close):
    if exp.ndim == 0 or min(exp.shape) < 5:
        return False
    width = 2
    inner = tuple(slice(width, n - width) for n in exp.shape)
    return close(got[inner], exp[inner]) and not close(got, exp)


def _uint8_wrapped(got, exp, close):
    return bool(np.any((exp < 0) | (exp > 255))) and close(got, np.mod(np.round(exp), 256))


def _uint8_clipped(got, exp, close):
    return bool(np.any((exp < 0) | (exp > 255))) and close(got, np.clip(exp, 0, 255))


_KINDS = [
    ("transposed", _transposed),
    ("(x, y) swapped", _xy_swapped),
    ("negated", _negated),
    ("degrees where radians are expected", _degrees),
    ("radians where degrees are expected", _radians),
    ("wrapped around like uint8 arithmetic", _uint8_wrapped),
    ("clipped to 0..255 like uint8", _uint8_clipped),
    ("scaled by a constant factor", _scaled),
    ("off by a constant", _offset),
    ("shifted by one sample", _shifted),
    ("wrong only at the border", _border),
]

_SENTENCES = {
    "transposed": "it looks transposed (rows and columns exchanged)",
    "(x, y) swapped": "it looks like the two coordinates are swapped ((x, y) for (row, col), "
                      "or the order of a pair)",
    "negated": "it has the wrong sign everywhere (a sign or a direction is reversed)",
    "degrees where radians are expected": "it looks like degrees where radians are expected",
    "radians where degrees are expected": "it looks like radians where degrees are expected",
    "wrapped around like uint8 arithmetic": "it wraps around like uint8 arithmetic (values "
                                            "taken modulo 256): compute in float",
    "clipped to 0..255 like uint8": "it is clipped to 0..255 like uint8 data: compute in float",
    "scaled by a constant factor": "it is off by one constant factor everywhere (a missing "
                                   "normalisation, a factor 2, a unit)",
    "off by a constant": "it is off by the same constant everywhere (an offset, a constant "
                         "of integration, an index origin)",
    "shifted by one sample": "it looks shifted by one sample (an off-by-one in an index or in "
                             "the origin of the sampling grid)",
    "wrong only at the border": "it is right inside and wrong only near the border (how the "
                                "edges of the array are handled)",
}


def kinds(got, expected, rtol=1e-6, atol=0.0, scale=None):
    """The names of the structures that explain why `got` differs from `expected` (same shape).

    Empty when none applies (or when `got` already matches). `scale` is the magnitude below
    which values count as zero (default: 1e-9 of the largest expected magnitude).
    """
    got = np.asarray(got, dtype=float)
    exp = np.asarray(expected, dtype=float)
    if got.shape != exp.shape:
        if transposed_shape(got.shape, exp.shape) and \
                np.allclose(got, _swap_last(exp), rtol=rtol, atol=atol):
            return ["transposed"]
        return []
    if not (np.all(np.isfinite(got)) and np.all(np.isfinite(exp))):
        return []
    mag = float(np.max(np.abs(exp))) if exp.size else 0.0
    if scale is None:
        scale = 1e-9 * mag
    close = _close_fn(rtol, atol, scale)
    if close(got, exp) or exp.size == 0:
        return []
    found = [name for name, test in _KINDS if exp.size > 1 or name in
             ("negated", "degrees where radians are expected", "radians where degrees are expected")
             if test(got, exp, close)]
    return found[:1] if found and found[0] in ("transposed", "(x, y) swapped") else found


def _magnitude(x):
    """An order of magnitude ("about 1e-3"), never the value itself."""
    if x == 0 or not np.isfinite(x):
        return f"{x:g}"
    return f"of order 1e{int(np.floor(np.log10(abs(x))))}"


def describe(got, expected, rtol=1e-6, atol=0.0, scale=None) -> str:
    """A sentence about how `got` (same shape as `expected`) is off, hiding `expected`."""
    got_a = np.asarray(got, dtype=float)
    exp = np.asarray(expected, dtype=float)
    names = kinds(got_a, exp, rtol, atol, scale)
    parts = []
    if got_a.shape == exp.shape and exp.size:
        err = np.abs(got_a - exp)
        tol = atol + rtol * np.abs(exp)
        wrong = err > tol
        # relative to the answer's own scale: an element expected to be 0 has no relative error
        mag = float(np.max(np.abs(exp)))
        rel = float(err.max()) / mag if mag > 0 else float("inf")
        relative = (f" and {_magnitude(rel)} relative to the largest expected magnitude"
                    if mag > 0 else "")
        if exp.size > 1:
            parts.append(f"{np.count_nonzero(wrong)} of {exp.size} values "
                         f"({np.mean(wrong):.0%}) are off; the largest error is "
                         f"{_magnitude(float(err.max()))} in absolute terms{relative}")
        elif mag > 0:
            parts.append(f"its relative error is {_magnitude(rel)}")
        else:
            parts.append(f"its error is {_magnitude(float(err.max()))}")
        if exp.size > 1 and np.ptp(got_a) == 0 and np.ptp(exp) > 0:
            parts.append("it is the same everywhere, where the answer varies")
    parts += [_SENTENCES[n] for n in names]
    return "; ".join(parts)


def assert_close(got, expected, what: str, rtol=1e-6, atol=0.0, scale=None):
    """For the public checks: raise AssertionError naming `what` and the kind of mistake.

    The check's own expected values are public (its inputs are not the hidden tests'), but the
    message still reports only the size and kind of the error, as the hidden tests do.
    """
    single = np.asarray(got).dtype in (np.float32, np.float16)
    g = np.asarray(got, dtype=float)
    e = np.asarray(expected, dtype=float)
    if single:  # the acceptance policy: float32 at 1e-5 of the quantity's scale
        rtol = max(rtol, 1e-5)
        scale = max(scale or 0.0, float(np.max(np.abs(e))) if e.size else 0.0)
    if g.shape != e.shape:
        hint = " (it looks transposed)" if transposed_shape(g.shape, e.shape) else ""
        raise AssertionError(f"{what}: expected shape {e.shape}, got {g.shape}{hint}")
    if not np.all(np.isfinite(g)):
        raise AssertionError(f"{what}: the result contains NaN or infinity")
    sc = 1e-9 * float(np.max(np.abs(e))) if scale is None and e.size else (scale or 0.0)
    if not np.all(np.abs(g - e) <= atol + rtol * np.maximum(np.abs(e), sc)):
        raise AssertionError(f"{what}: not the expected value: "
                             f"{describe(g, e, rtol=rtol, atol=atol, scale=sc)}")

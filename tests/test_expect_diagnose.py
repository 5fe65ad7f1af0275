"""The student's failure messages: each diagnosis fires on its kind of mistake and on no other.

`cvlib.checks._diagnose` names the structure of a wrong numeric answer; `tests/exercises/_expect`
builds the hidden tests' messages with it and applies the acceptance policy (numpy scalars and
bools, any sequence for a pair, float32 where its precision suffices). Expected values must
never appear in a message.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

from cvlib.checks._diagnose import assert_close, describe, kinds

sys.path.insert(0, str(Path(__file__).resolve().parent / "exercises"))
import _expect  # noqa: E402

RNG = np.random.default_rng(7)
# an ordinary answer: no symmetry, values of both signs, not periodic, some above 255
EXP = RNG.uniform(-3.0, 300.0, (9, 11))
ANGLES = RNG.uniform(0.1, 1.4, 20)
XY = RNG.uniform(-5, 5, (15, 2))
SQUARE = RNG.uniform(1, 2, (6, 6))


def _border_only(e):
    g = e.copy()
    g[0, :] += 1.0
    g[:, -1] -= 2.0
    return g


def _spiky(e):
    g = e.copy()
    g[4, 5] += 10.0
    g[2, 3] -= 7.0
    return g


CASES = {  # kind -> (wrong answer, expected)
    "transposed": (SQUARE.T, SQUARE),
    "(x, y) swapped": (XY[:, ::-1], XY),
    "negated": (-EXP, EXP),
    "degrees where radians are expected": (np.degrees(ANGLES), ANGLES),
    "radians where degrees are expected": (np.radians(np.degrees(ANGLES)) / 1.0,
                                           np.degrees(ANGLES)),
    "wrapped around like uint8 arithmetic": (np.mod(np.round(EXP), 256), np.round(EXP)),
    "clipped to 0..255 like uint8": (np.clip(EXP, 0, 255), EXP),
    "scaled by a constant factor": (0.5 * EXP, EXP),
    "off by a constant": (EXP + 1.5, EXP),
    "shifted by one sample": (np.roll(EXP, 1, axis=1), EXP),
    "wrong only at the border": (_border_only(EXP), EXP),
}


@pytest.mark.parametrize("kind", sorted(CASES))
def test_each_diagnosis_fires_on_its_kind_and_no_other(kind):
    got, exp = CASES[kind]
    assert kinds(got, exp) == [kind]


@pytest.mark.parametrize("wrong", [
    lambda e: e + RNG.normal(0, 5, e.shape),        # noise
    _spiky,                                         # two wrong pixels inside
    lambda e: np.sign(e) * np.abs(e) ** 1.01,       # a wrong formula
    lambda e: np.sqrt(np.abs(e)),                   # a forgotten square (or an extra root)
])
def test_no_diagnosis_for_unstructured_errors(wrong):
    assert kinds(wrong(EXP), EXP) == []


def test_no_diagnosis_for_a_right_answer():
    assert kinds(EXP * (1 + 1e-12), EXP) == []
    assert kinds(EXP.T.copy().T, EXP) == []


def test_transposed_shape_is_recognised():
    wide = RNG.uniform(0, 1, (3, 5))
    assert kinds(wide.T, wide) == ["transposed"]


def test_a_stack_of_transposed_images_is_recognised():
    stack = RNG.uniform(0, 1, (3, 6, 6))               # e.g. one accumulator per parameter
    assert kinds(np.swapaxes(stack, 1, 2), stack) == ["transposed"]
    wide = RNG.uniform(0, 1, (2, 4, 7))
    assert kinds(np.swapaxes(wide, 1, 2), wide) == ["transposed"]
    assert kinds(stack[::-1], stack) == []             # the images in another order: no


def test_describe_gives_sizes_not_values():
    exp = np.array([0.123456, 7.654321, 3.5])
    msg = describe(exp * 2, exp)
    assert "3 of 3 values (100%) are off" in msg
    assert "constant factor" in msg
    for v in exp:
        assert f"{v:g}" not in msg and f"{2 * v:g}" not in msg
    assert "of order 1e" in msg


def test_describe_a_constant_answer():
    assert "the same everywhere" in describe(np.zeros(5), np.arange(5.0))


def _message(func, *args, **kw):
    with pytest.raises(pytest.fail.Exception) as err:
        func(*args, **kw)
    return str(err.value)


def test_close_message_names_the_kind_and_hides_the_value():
    exp = np.array([1.25, -2.5, 3.75, 8.0])
    msg = _message(_expect.close, -exp, exp, "f(x)", rtol=1e-9)
    assert msg.startswith("f(x): not within tolerance")
    assert "wrong sign" in msg and "1.25" not in msg and "3.75" not in msg
    msg = _message(_expect.close, 2.0 * np.pi, np.pi, "g()", rtol=1e-9)
    assert "3.14" not in msg and "6.28" not in msg


def test_close_accepts_float32_where_its_precision_suffices():
    exp = np.linspace(0.1, 1.0, 50)
    _expect.close(exp.astype(np.float32), exp, "float32 answer", rtol=1e-12)
    _expect.close(np.float32(0.3), 0.3, "float32 scalar", rtol=1e-12)
    msg = _message(_expect.close, exp.astype(np.float32), exp, "needs float64", rtol=1e-12,
                   float64_why="the differences of nearly equal values")
    assert "float64 is needed here (the differences of nearly equal values)" in msg
    # float32 does not excuse a real error
    msg = _message(_expect.close, (exp * 1.01).astype(np.float32), exp, "wrong", rtol=1e-9)
    assert "constant factor" in msg


def test_close_scale_judges_cancelled_values_relative_to_the_scale():
    exp = np.array([1.0, 1e-17, -1.0])
    _expect.close(np.array([1.0, 3e-16, -1.0]), exp, "near zero", rtol=1e-9, scale=1.0)
    _message(_expect.close, np.array([1.0, 3e-16, -1.0]), exp, "near zero", rtol=1e-9)


def test_numpy_scalars_and_bools_are_accepted():
    assert _expect.boolean(np.False_, "b") is False
    assert _expect.boolean(np.array(True), "b") is True
    assert _expect.number(np.float32(2.5), "n") == 2.5
    assert "expected True or False, got int" in _message(_expect.boolean, 0, "b")
    assert "expected a number, got bool" in _message(_expect.number, True, "n")


def test_any_sequence_is_a_pair():
    assert _expect.pair([1, 2], "p") == (1, 2)
    assert _expect.pair(np.array([1.0, 2.0]), "p") == (1.0, 2.0)
    assert "expected a sequence of 2 values" in _message(_expect.pair, 3.0, "p")
    assert "expected 2 values, got 3" in _message(_expect.pair, (1, 2, 3), "p")


def test_wrong_dtype_says_which_and_why():
    msg = _message(_expect.array, np.ones(3), "labels", dtype_kind="iu", why="integer labels")
    assert "expected an integer array (integer labels), got dtype float64" in msg


def test_the_self_checks_accept_float32_where_its_precision_suffices():
    exp = np.linspace(0.5, 4.0, 9)
    assert_close(exp.astype(np.float32), exp, "a float32 answer", rtol=1e-12)
    with pytest.raises(AssertionError, match="constant factor"):
        assert_close((2 * exp).astype(np.float32), exp, "a float32 answer twice too big")

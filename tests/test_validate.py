"""cvlib._validate: every check names the parameter and echoes what arrived."""
import numpy as np
import pytest
from hypothesis import given, strategies as st

from cvlib import _validate as v


@pytest.mark.parametrize("value, kwargs, error, text", [
    (np.zeros((3, 4, 4)), {"ndim": 2}, ValueError, "`image` must be 2-D, got shape (3, 4, 4)"),
    (np.zeros((0, 4)), {}, ValueError, "`image` must not be empty, got shape (0, 4)"),
    ("camera", {}, TypeError, "`image` must be an array, got 'camera'"),
    (None, {}, TypeError, "`image` must be an array, got None"),
    (np.array([[1.0, np.nan]]), {}, ValueError, "`image` must be finite, got 1 NaN"),
    (np.array([[1.0, np.inf]]), {}, ValueError, "`image` must be finite"),
    (np.array(["a", "b"]), {}, TypeError, "`image` must have a numeric dtype"),
    ([[1, 2], [3]], {}, TypeError, "`image` must be an array"),
    (np.zeros((2, 2)), {"min_shape": (3, 3)}, ValueError, "at least (3, 3) in shape"),
    (np.zeros((2, 5)), {"shape": (None, 3)}, ValueError, "must have shape (N, 3), got shape (2, 5)"),
])
def test_as_array_rejects_bad_input_naming_the_parameter(value, kwargs, error, text):
    with pytest.raises(error) as info:
        v.as_array(value, "image", **kwargs)
    assert text in str(info.value)


def test_as_array_passes_good_input_through_without_copy():
    a = np.arange(12.0).reshape(3, 4)
    assert v.as_array(a, "a", ndim=2) is a
    assert v.as_image(a) is a  # already float64


def test_as_image_converts_to_float_and_checks_channels():
    out = v.as_image(np.full((2, 3), 7, dtype=np.uint8))
    assert out.dtype == np.float64 and out[0, 0] == 7.0
    with pytest.raises(ValueError, match="must have 3 channels"):
        v.as_image(np.zeros((4, 4, 2)), "rgb", ndim=3, channels=3)
    with pytest.raises(TypeError, match="numeric dtype"):
        v.as_image(np.zeros((2, 2), complex))


def test_as_points():
    assert v.as_points([1, 2]).shape == (1, 2)
    with pytest.raises(ValueError, match=r"`points` must have shape \(N, 2\), got shape \(4, 3\)"):
        v.as_points(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="at least 3 point"):
        v.as_points(np.zeros((2, 2)), min_count=3)


def test_same_shape():
    v.same_shape(("a", np.zeros(3)), ("b", np.ones(3)))
    with pytest.raises(ValueError, match="`a` and `b` must have the same shape, got"):
        v.same_shape(("a", np.zeros(3)), ("b", np.ones(4)))


@pytest.mark.parametrize("func, args, error, text", [
    (v.number, ("x", "f"), TypeError, "`f` must be a number, got 'x'"),
    (v.number, (True, "f"), TypeError, "must be a number"),
    (v.number, (float("nan"), "f"), ValueError, "`f` must be finite"),
    (v.number, (1j, "f"), TypeError, "must be a real number"),
    (v.integer, (2.0, "n"), TypeError, "`n` must be an integer, got 2.0"),
    (v.integer, (5, "n"), None, None),
    (v.positive, (0, "sigma"), ValueError, "`sigma` must be > 0, got 0.0"),
    (v.positive, (-1, "sigma"), ValueError, "must be > 0"),
    (v.in_range, (2, "p", 0, 1), ValueError, "`p` must be in [0, 1], got 2.0"),
    (v.in_range, (0, "p", 0, 1), None, None),
    (v.odd, (4, "size"), ValueError, "`size` must be odd, got 4"),
    (v.boolean, (1, "flag"), TypeError, "`flag` must be True or False, got 1"),
    (v.pair, ((1, 2, 3), "shape"), TypeError, "`shape` must be a pair"),
])
def test_scalar_checks(func, args, error, text):
    if error is None:
        func(*args)
        return
    with pytest.raises(error) as info:
        func(*args)
    assert text in str(info.value)


def test_in_range_open_ends():
    with pytest.raises(ValueError, match=r"in \(0, 1\)"):
        v.in_range(0, "p", 0, 1, lo_open=True, hi_open=True)
    assert v.in_range(0.5, "p", 0, 1, lo_open=True, hi_open=True) == 0.5


def test_choice_lists_the_options():
    with pytest.raises(ValueError, match="'roberts', 'sobel'; got 'x'"):
        v.choice("x", "operator", ("roberts", "sobel"))
    with pytest.raises(ValueError):
        v.choice([1], "operator", ("a",))  # unhashable input is still a clear ValueError


@given(st.integers(min_value=-10**6, max_value=10**6))
def test_integer_accepts_every_python_and_numpy_integer(n):
    assert v.integer(n, "n") == n
    assert v.integer(np.int64(n), "n") == n

"""Input validation for cvlib's public functions: the one place that checks what arrives.

Every public function validates its arguments once, at the boundary, with these helpers, so that
bad input produces an error that names the parameter and echoes what arrived::

    ValueError("`image` must be 2-D, got shape (3, 4, 4)")

instead of a traceback from deep inside numpy. Internal helpers trust their callers.

Conventions
-----------
* Arrays are returned as numpy arrays; ``as_image`` and ``as_float_array`` return float64.
* Booleans are accepted as images (a binary image), complex arrays only where asked for.
* ``TypeError`` means the kind of object is wrong (a string instead of an array, a float where an
  integer is needed); ``ValueError`` means the kind is right but the value is not (shape, range,
  NaN).
"""
from __future__ import annotations

import numbers
from collections.abc import Iterable, Sequence

import numpy as np

__all__ = [
    "as_array", "as_image", "as_float_array", "as_points", "same_shape", "number", "integer",
    "positive", "in_range", "choice", "odd", "boolean", "pair", "describe",
]


def describe(value) -> str:
    """A short description of `value` for error messages (shape and dtype for arrays)."""
    if isinstance(value, np.ndarray):
        return f"array of shape {value.shape} and dtype {value.dtype}"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _ndim_text(ndim) -> str:
    if isinstance(ndim, int):
        return f"{ndim}-D"
    return " or ".join(f"{n}-D" for n in ndim)


def as_array(value, name: str, *, ndim=None, shape=None, dtype_kind: str = "buifc",
             finite: bool = True, nonempty: bool = True, min_shape=None) -> np.ndarray:
    """Check that `value` is a numeric array and return it as an ndarray (no copy if possible).

    Parameters
    ----------
    value : array_like
        What the caller passed.
    name : str
        The parameter's name, used in error messages.
    ndim : int or tuple of int, optional
        Allowed numbers of dimensions.
    shape : tuple, optional
        Required shape; ``None`` entries match any length.
    dtype_kind : str
        Allowed numpy dtype kinds (``b`` bool, ``u``/``i`` integer, ``f`` float, ``c`` complex).
    finite : bool
        Reject NaN and infinity.
    nonempty : bool
        Reject arrays with a zero-length axis.
    min_shape : tuple of int, optional
        Minimum length of each axis (e.g. ``(3, 3)`` for a 3 x 3 operator).

    Examples
    --------
    >>> as_array([[1, 2], [3, 4]], "image", ndim=2).shape
    (2, 2)
    >>> as_array(np.zeros((3, 4, 4)), "image", ndim=2)
    Traceback (most recent call last):
    ...
    ValueError: `image` must be 2-D, got shape (3, 4, 4)
    """
    if isinstance(value, (str, bytes, dict, set)) or value is None:
        raise TypeError(f"`{name}` must be an array, got {describe(value)}")
    try:
        arr = np.asarray(value)
    except (ValueError, TypeError) as exc:  # ragged lists and the like
        raise TypeError(f"`{name}` must be an array, got {describe(value)} ({exc})") from None
    if arr.dtype.kind not in dtype_kind:
        kinds = {"b": "bool", "u": "unsigned integer", "i": "integer", "f": "float",
                 "c": "complex"}
        allowed = ", ".join(kinds[k] for k in dtype_kind if k in kinds)
        raise TypeError(f"`{name}` must have a numeric dtype ({allowed}), got dtype {arr.dtype}")
    if ndim is not None:
        allowed_ndim = (ndim,) if isinstance(ndim, int) else tuple(ndim)
        if arr.ndim not in allowed_ndim:
            raise ValueError(f"`{name}` must be {_ndim_text(ndim)}, got shape {arr.shape}")
    if shape is not None:
        if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
            want = "(" + ", ".join("N" if s is None else str(s) for s in shape) + \
                   ("," if len(shape) == 1 else "") + ")"
            raise ValueError(f"`{name}` must have shape {want}, got shape {arr.shape}")
    if nonempty and arr.size == 0:
        raise ValueError(f"`{name}` must not be empty, got shape {arr.shape}")
    if min_shape is not None:
        for axis, (need, have) in enumerate(zip(min_shape, arr.shape)):
            if have < need:
                raise ValueError(f"`{name}` must be at least {tuple(min_shape)} in shape, "
                                 f"got shape {arr.shape}")
    if finite and arr.dtype.kind in "fc" and not np.all(np.isfinite(arr)):
        bad = int(np.count_nonzero(~np.isfinite(arr)))
        raise ValueError(f"`{name}` must be finite, got {bad} NaN or infinite value(s)")
    return arr


def as_float_array(value, name: str, **kwargs) -> np.ndarray:
    """Like :func:`as_array`, but return float64 (complex input is rejected unless allowed)."""
    kwargs.setdefault("dtype_kind", "buif")
    arr = as_array(value, name, **kwargs)
    if arr.dtype.kind == "c":
        return arr.astype(np.complex128, copy=False)
    return arr.astype(np.float64, copy=False)


def as_image(value, name: str = "image", *, ndim=2, channels=None, min_shape=None,
             dtype_kind: str = "buif") -> np.ndarray:
    """Check a grey-level (2-D) or multi-channel (3-D, channel last) image; return float64.

    Images are indexed ``f[row, col]``: the book's x is the column and y the row.

    Parameters
    ----------
    channels : int, optional
        Required number of channels for a 3-D image (e.g. 3 for RGB).

    Examples
    --------
    >>> as_image(np.ones((4, 5), dtype=np.uint8)).dtype
    dtype('float64')
    >>> as_image(np.ones((4, 5)), "rgb", ndim=3, channels=3)
    Traceback (most recent call last):
    ...
    ValueError: `rgb` must be 3-D, got shape (4, 5)
    """
    arr = as_float_array(value, name, ndim=ndim, dtype_kind=dtype_kind, min_shape=min_shape)
    if channels is not None and arr.ndim == 3 and arr.shape[-1] != channels:
        raise ValueError(f"`{name}` must have {channels} channels (last axis), "
                         f"got shape {arr.shape}")
    return arr


def as_points(value, name: str = "points", *, dim: int = 2, min_count: int = 1) -> np.ndarray:
    """Check an ``(N, dim)`` array of points and return it as float64.

    A single point of shape ``(dim,)`` is accepted and returned as ``(1, dim)``.
    """
    arr = as_float_array(value, name, ndim=(1, 2), nonempty=min_count > 0)
    if arr.ndim == 1:
        arr = arr[None, :]
    if arr.shape[1] != dim:
        raise ValueError(f"`{name}` must have shape (N, {dim}), got shape {arr.shape}")
    if arr.shape[0] < min_count:
        raise ValueError(f"`{name}` must hold at least {min_count} point(s), "
                         f"got {arr.shape[0]}")
    return arr


def same_shape(*named_arrays: tuple[str, np.ndarray]) -> None:
    """Raise ValueError unless all the named arrays have the same shape.

    Examples
    --------
    >>> same_shape(("a", np.zeros((2, 3))), ("b", np.zeros((3, 2))))
    Traceback (most recent call last):
    ...
    ValueError: `a` and `b` must have the same shape, got (2, 3) and (3, 2)
    """
    first_name, first = named_arrays[0]
    for other_name, other in named_arrays[1:]:
        if np.shape(first) != np.shape(other):
            raise ValueError(f"`{first_name}` and `{other_name}` must have the same shape, "
                             f"got {np.shape(first)} and {np.shape(other)}")


def number(value, name: str, *, allow_complex: bool = False) -> float:
    """Check a finite real number (or complex, if allowed) and return it as float."""
    if isinstance(value, bool) or not isinstance(value, numbers.Number):
        if isinstance(value, np.ndarray) and value.ndim == 0:
            value = value.item()
        else:
            raise TypeError(f"`{name}` must be a number, got {describe(value)}")
    if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
        if not allow_complex:
            raise TypeError(f"`{name}` must be a real number, got {value!r}")
        if not np.isfinite(value):
            raise ValueError(f"`{name}` must be finite, got {value!r}")
        return complex(value)
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"`{name}` must be finite, got {value!r}")
    return value


def integer(value, name: str, *, min: int | None = None, max: int | None = None) -> int:
    """Check an integer (Python or numpy; not bool, not a float) within optional bounds.

    Examples
    --------
    >>> integer(3.5, "levels")
    Traceback (most recent call last):
    ...
    TypeError: `levels` must be an integer, got 3.5
    >>> integer(0, "levels", min=1)
    Traceback (most recent call last):
    ...
    ValueError: `levels` must be >= 1, got 0
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"`{name}` must be an integer, got {describe(value)}")
    value = int(value)
    if min is not None and value < min:
        raise ValueError(f"`{name}` must be >= {min}, got {value}")
    if max is not None and value > max:
        raise ValueError(f"`{name}` must be <= {max}, got {value}")
    return value


def positive(value, name: str, *, strict: bool = True) -> float:
    """Check a real number > 0 (or >= 0 with ``strict=False``)."""
    value = number(value, name)
    if strict and not value > 0:
        raise ValueError(f"`{name}` must be > 0, got {value!r}")
    if not strict and value < 0:
        raise ValueError(f"`{name}` must be >= 0, got {value!r}")
    return value


def in_range(value, name: str, lo=None, hi=None, *, lo_open: bool = False,
             hi_open: bool = False) -> float:
    """Check a real number in the interval [lo, hi] (ends open if asked).

    Examples
    --------
    >>> in_range(1.5, "alpha", 0, 1)
    Traceback (most recent call last):
    ...
    ValueError: `alpha` must be in [0, 1], got 1.5
    """
    value = number(value, name)
    bad_lo = lo is not None and (value <= lo if lo_open else value < lo)
    bad_hi = hi is not None and (value >= hi if hi_open else value > hi)
    if bad_lo or bad_hi:
        left = "(" if lo_open else "["
        right = ")" if hi_open else "]"
        lo_text = "-inf" if lo is None else f"{lo:g}"
        hi_text = "inf" if hi is None else f"{hi:g}"
        raise ValueError(f"`{name}` must be in {left}{lo_text}, {hi_text}{right}, got {value!r}")
    return value


def choice(value, name: str, options: Iterable):
    """Check that `value` is one of `options` (e.g. a method name).

    Examples
    --------
    >>> choice("sobbel", "operator", ("roberts", "prewitt", "sobel"))
    Traceback (most recent call last):
    ...
    ValueError: `operator` must be one of 'roberts', 'prewitt', 'sobel'; got 'sobbel'
    """
    options = tuple(options)
    try:
        ok = value in options
    except TypeError:
        ok = False
    if not ok:
        listed = ", ".join(repr(o) for o in options)
        raise ValueError(f"`{name}` must be one of {listed}; got {describe(value)}")
    return value


def odd(value, name: str, *, min: int = 1) -> int:
    """Check an odd integer >= `min` (window and mask sizes)."""
    value = integer(value, name, min=min)
    if value % 2 == 0:
        raise ValueError(f"`{name}` must be odd, got {value}")
    return value


def boolean(value, name: str) -> bool:
    """Check a bool (numpy bools accepted)."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"`{name}` must be True or False, got {describe(value)}")
    return bool(value)


def pair(value, name: str, kind=number) -> tuple:
    """Check a 2-sequence (e.g. a shape or a point) and validate each element with `kind`."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)) \
            or len(value) != 2:
        raise TypeError(f"`{name}` must be a pair of values, got {describe(value)}")
    return tuple(kind(v, f"{name}[{i}]") for i, v in enumerate(value))

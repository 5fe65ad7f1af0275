"""Values cross the sandbox boundary as plain data: round trips, refusals, strict decoding."""
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from cvlib.grading import protocol

scalars = st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20) | \
    st.complex_numbers() | st.binary(max_size=20)
arrays = hnp.arrays(hnp.scalar_dtypes(), hnp.array_shapes(min_dims=0, max_dims=3, max_side=4))
values = st.recursive(scalars | arrays, lambda inner: st.lists(inner, max_size=4)
                      | st.tuples(inner, inner)
                      | st.dictionaries(st.text(max_size=5) | st.integers(), inner, max_size=3),
                      max_leaves=12)


def _same(a, b):
    if isinstance(a, np.ndarray) or isinstance(a, np.generic):
        return (type(a) is type(b) and a.dtype == b.dtype and np.shape(a) == np.shape(b)
                and np.asarray(a).tobytes() == np.asarray(b).tobytes())  # bitwise: NaN, NaT
    if isinstance(a, float) and np.isnan(a):
        return isinstance(b, float) and np.isnan(b)
    if isinstance(a, complex):
        return isinstance(b, complex) and _same(a.real, b.real) and _same(a.imag, b.imag)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(map(_same, a, b))
    if isinstance(a, dict):
        return type(b) is dict and list(a) == list(b) and all(_same(a[k], b[k]) for k in a)
    return type(a) is type(b) and a == b


@settings(max_examples=200, deadline=None)
@given(values)
def test_round_trip_keeps_types_dtypes_shapes_and_values(value):
    header, blobs = protocol.encode(value)
    frame = protocol.pack({"value": header}, blobs)
    r, w = os.pipe()
    try:
        os.write(w, frame) if len(frame) < 60000 else pytest.skip("frame larger than a pipe")
        message, got = protocol.read_frame(r, 1 << 20)
    finally:
        os.close(r)
        os.close(w)
    assert _same(value, protocol.decode(message["value"], got))


@pytest.mark.parametrize("value, text", [
    (lambda x: x, "function"), (object(), "object object"), ({1, 2}, "set"),
    (np.array([None, 1], dtype=object), "dtype object"), (range(3), "range"),
])
def test_what_is_not_plain_data_is_refused(value, text):
    with pytest.raises(protocol.NotPlainData, match=text):
        protocol.encode(value)


@pytest.mark.parametrize("header, blobs", [
    ({"__pickle__": 0}, []), ({"__ndarray__": 3}, []), ({"a": 1, "b": 2}, []),
    ({"__ndarray__": 0}, [b"not an npy file"]), ({"__tuple__": "abc"}, []),
])
def test_decoding_is_strict(header, blobs):
    with pytest.raises(protocol.ProtocolError):
        protocol.decode(header, blobs)


def test_pickled_arrays_are_never_loaded():
    import io
    buf = io.BytesIO()  # an .npy file whose payload is a pickle
    np.save(buf, np.array([{"evil": 1}], dtype=object), allow_pickle=True)
    with pytest.raises(protocol.ProtocolError):
        protocol.decode({"__ndarray__": 0}, [buf.getvalue()])


@settings(max_examples=200, deadline=None)
@given(hnp.arrays(hnp.scalar_dtypes(), hnp.array_shapes(min_dims=0, max_dims=4, max_side=5)))
def test_the_fast_npy_reader_agrees_with_np_load(arr):
    import io
    data = protocol._npy(arr)
    fast, ref = protocol._load_npy(data), np.load(io.BytesIO(data), allow_pickle=False)
    assert _same(fast, ref) and fast.flags.writeable


@settings(max_examples=200, deadline=None)
@given(hnp.arrays(hnp.scalar_dtypes() | hnp.byte_string_dtypes() | hnp.unicode_string_dtypes(),
                  hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=5)),
       st.booleans())
def test_the_fast_npy_writer_writes_what_np_save_writes(arr, transpose):
    import io
    arr = arr.T if transpose else arr  # (a Fortran-ordered array goes through np.save)
    buf = io.BytesIO()
    np.save(buf, arr, allow_pickle=False)
    assert protocol._npy(arr) == buf.getvalue()


def _npy_bytes(header: bytes, body: bytes) -> bytes:
    header = header.ljust(118) + b"\n"
    return b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header + body


@pytest.mark.parametrize("header, body", [
    (b"{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }", bytes(16)),   # too short
    (b"{'descr': '<i3', 'fortran_order': False, 'shape': (2,), }", bytes(6)),    # no such dtype
    (b"{'descr': '|O', 'fortran_order': False, 'shape': (1,), }", bytes(8)),     # objects
    (b"{'descr': '<f8', 'fortran_order': False, 'shape': (99999999999, 99999999999), }",
     bytes(8)),
])
def test_malformed_npy_blobs_are_refused(header, body):
    with pytest.raises(protocol.ProtocolError):
        protocol.decode({"__ndarray__": 0}, [_npy_bytes(header, body)])


def test_oversized_frames_are_refused_before_reading_them():
    r, w = os.pipe()
    try:
        os.write(w, (10 ** 9).to_bytes(8, "big"))
        with pytest.raises(protocol.ProtocolError, match="more than the limit"):
            protocol.read_frame(r, 1000)
    finally:
        os.close(r)
        os.close(w)

"""How values cross between the grader and the sandboxed worker: plain data, never pickles.

A message is a JSON header plus binary blobs, framed by lengths::

    [4 bytes: total length] [4 bytes: header length] [header JSON] [blob 0] [blob 1] ...

Values are encoded by :func:`encode` into JSON with markers: numpy arrays and numpy scalars go
into blobs as ``.npy`` bytes (``np.save(..., allow_pickle=False)``), tuples, dicts, complex
numbers and non-finite floats are tagged. Only plain data can be encoded: ``None``, ``bool``,
``int``, ``float``, ``complex``, ``str``, ``bytes``, numpy arrays (not of dtype object) and numpy
scalars, and lists, tuples and dicts of those. Anything else raises :class:`NotPlainData`, whose
message says what arrived.

:func:`decode` is strict: it accepts only the markers :func:`encode` writes and loads arrays with
``allow_pickle=False``, so a hostile worker can at worst send wrong numbers, never code. This
module imports only the standard library and numpy because the worker imports it too.

Examples
--------
>>> import numpy as np
>>> header, blobs = encode({"x": (1, 2.5, np.arange(3))})
>>> value = decode(header, blobs)
>>> value["x"][0], value["x"][1], value["x"][2].tolist(), type(value["x"]).__name__
(1, 2.5, [0, 1, 2], 'tuple')
>>> encode(object())
Traceback (most recent call last):
...
cvlib.grading.protocol.NotPlainData: a object object, which is not plain data
"""
from __future__ import annotations

import io
import json
import math
import os
import re
import struct

import numpy as np

MAX_DEPTH = 64


class NotPlainData(TypeError):
    """A value that cannot cross the boundary (a function, a custom object, an object array)."""


class ProtocolError(ValueError):
    """A malformed or oversized message."""


def _npy(arr: np.ndarray) -> bytes:
    """.npy bytes of `arr`. A C-ordered array of booleans or numbers gets the header
    ``np.save`` writes (format 1.0, padded to 64 bytes), written here: ``np.save`` builds it
    through ``repr`` and checks, the larger part of a small call's cost. Anything else goes
    through ``np.save(allow_pickle=False)``."""
    if arr.dtype.kind in "biufc" and arr.dtype.fields is None and arr.flags.c_contiguous:
        header = (f"{{'descr': '{arr.dtype.str}', 'fortran_order': False, "
                  f"'shape': {tuple(int(n) for n in arr.shape)!r}, }}")
        pad = 64 - (10 + len(header) + 1) % 64
        if len(header) + pad + 1 < 65536:
            header = (header + " " * (pad % 64) + "\n").encode("latin1")
            return b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header + \
                arr.tobytes()
    buf = io.BytesIO()
    np.save(buf, arr, allow_pickle=False)
    return buf.getvalue()


# The header np.save writes for a C-ordered array of booleans or numbers (format 1.0).
_PLAIN_NPY = re.compile(rb"\{'descr': '([<>|][biufc][0-9]{1,2})', 'fortran_order': False, "
                        rb"'shape': \(((?:[0-9]{1,18}, ?)*(?:[0-9]{1,18})?)\), \} *\n")


def _load_npy(data: bytes) -> np.ndarray:
    """An array from .npy bytes: the header :func:`_npy` writes for a C-ordered numeric array
    is read directly (``np.load`` parses it with ``ast``, the larger part of a small call's
    cost); anything else, or any mismatch, goes through ``np.load(allow_pickle=False)``."""
    if data[:8] == b"\x93NUMPY\x01\x00":
        end = 10 + int.from_bytes(data[8:10], "little")
        m = _PLAIN_NPY.fullmatch(data, 10, end)
        try:
            dtype = np.dtype(m.group(1).decode("ascii")) if m else None
        except TypeError:  # not a dtype ('<i3'): np.load below refuses it
            dtype = None
        if dtype is not None:
            shape = tuple(int(x) for x in m.group(2).split(b",") if x.strip())
            if len(data) - end == math.prod(shape) * dtype.itemsize:
                return np.frombuffer(data, dtype, offset=end).reshape(shape).copy()
    return np.load(io.BytesIO(data), allow_pickle=False)


def encode(value):
    """``(header, blobs)``: `value` as JSON-able data and a list of ``bytes`` blobs."""
    blobs: list[bytes] = []

    def enc(v, depth):
        if depth > MAX_DEPTH:
            raise NotPlainData(f"a value nested more than {MAX_DEPTH} levels deep")
        if v is None or isinstance(v, (bool, str)):
            return v
        if isinstance(v, int) and not isinstance(v, np.integer):
            return v if abs(v) < 2 ** 63 else {"__bigint__": str(v)}
        if isinstance(v, float) and not isinstance(v, np.floating):
            return v if math.isfinite(v) else {"__float__": repr(v)}
        if isinstance(v, complex):
            return {"__complex__": [enc(v.real, depth + 1), enc(v.imag, depth + 1)]}
        if isinstance(v, (bytes, bytearray)):
            blobs.append(bytes(v))
            return {"__bytes__": len(blobs) - 1}
        if isinstance(v, np.ndarray) or isinstance(v, np.generic):
            arr = np.asarray(v)
            if arr.dtype.hasobject:
                raise NotPlainData("a numpy array of Python objects (dtype object), which is "
                                   "not plain data")
            blobs.append(_npy(arr))
            return {"__scalar__" if isinstance(v, np.generic) else "__ndarray__": len(blobs) - 1}
        if isinstance(v, list):
            return [enc(x, depth + 1) for x in v]
        if isinstance(v, tuple):
            return {"__tuple__": [enc(x, depth + 1) for x in v]}
        if isinstance(v, dict):
            return {"__dict__": [[enc(k, depth + 1), enc(x, depth + 1)] for k, x in v.items()]}
        raise NotPlainData(f"a {type(v).__name__} object, which is not plain data")

    return enc(value, 0), blobs


def decode(header, blobs: list[bytes]):
    """The value :func:`encode` encoded; raises :class:`ProtocolError` on anything else."""

    def blob(k):
        if not isinstance(k, int) or not 0 <= k < len(blobs):
            raise ProtocolError(f"bad blob reference {k!r}")
        return blobs[k]

    def dec(v, depth):
        if depth > MAX_DEPTH + 1:
            raise ProtocolError("value nested too deeply")
        if v is None or isinstance(v, (bool, int, float, str)):
            return v
        if isinstance(v, list):
            return [dec(x, depth + 1) for x in v]
        if not isinstance(v, dict) or len(v) != 1:
            raise ProtocolError(f"unexpected {type(v).__name__} in a message")
        (tag, body), = v.items()
        if tag == "__tuple__" and isinstance(body, list):
            return tuple(dec(x, depth + 1) for x in body)
        if tag == "__dict__" and isinstance(body, list):
            out = {}
            for pair in body:
                if not (isinstance(pair, list) and len(pair) == 2):
                    raise ProtocolError("bad dict entry")
                key = dec(pair[0], depth + 1)
                try:
                    out[key] = dec(pair[1], depth + 1)
                except TypeError:
                    raise ProtocolError("unhashable dict key") from None
            return out
        if tag in ("__ndarray__", "__scalar__"):
            try:
                arr = _load_npy(blob(body))
            except (ValueError, OSError, EOFError) as exc:
                raise ProtocolError(f"bad array data: {exc}") from None
            return arr[()] if tag == "__scalar__" else arr
        if tag == "__bytes__":
            return blob(body)
        if tag == "__float__" and body in ("nan", "inf", "-inf"):
            return float(body)
        if tag == "__bigint__" and isinstance(body, str):
            return int(body)
        if tag == "__complex__" and isinstance(body, list) and len(body) == 2:
            return complex(dec(body[0], depth + 1), dec(body[1], depth + 1))
        raise ProtocolError(f"unknown marker {tag!r}")

    return dec(header, 0)


# --- framing --------------------------------------------------------------------------------

def pack(message: dict, blobs: list[bytes] = ()) -> bytes:
    """One frame: a JSON `message` (already encoded values) and its blobs."""
    header = json.dumps({"m": message, "b": [len(b) for b in blobs]},
                        allow_nan=False).encode("utf-8")
    body = struct.pack(">I", len(header)) + header + b"".join(blobs)
    return struct.pack(">Q", len(body)) + body


def write_frame(fd: int, message: dict, blobs: list[bytes] = ()) -> None:
    """Write a whole frame to file descriptor `fd`."""
    view = memoryview(pack(message, blobs))
    while view:
        n = os.write(fd, view)
        view = view[n:]


def read_exact(fd: int, n: int, deadline_read=None) -> bytes:
    """Read exactly `n` bytes (``deadline_read(fd, n)`` may wrap the read with a timeout)."""
    chunks, got = [], 0
    while got < n:
        chunk = (deadline_read or os.read)(fd, min(n - got, 1 << 20))
        if not chunk:
            raise EOFError("the other side closed the connection")
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def read_frame(fd: int, max_bytes: int, deadline_read=None) -> tuple[dict, list[bytes]]:
    """Read one frame; refuse frames larger than `max_bytes` (:class:`ProtocolError`).

    The first read asks for up to 64 kB: the length and, for most messages, the whole frame
    in one system call. Each side sends one frame and then waits for the answer, so whatever
    comes beyond the announced length is refused."""
    head = (deadline_read or os.read)(fd, 1 << 16)
    if not head:
        raise EOFError("the other side closed the connection")
    if len(head) < 8:
        head += read_exact(fd, 8 - len(head), deadline_read)
    (size,) = struct.unpack(">Q", head[:8])
    if size > max_bytes:
        raise ProtocolError(f"a message of {size} bytes, more than the limit of {max_bytes}")
    if len(head) - 8 > size:
        raise ProtocolError("more data than the message announced")
    body = head[8:] if len(head) - 8 == size else \
        head[8:] + read_exact(fd, size - (len(head) - 8), deadline_read)
    (hlen,) = struct.unpack(">I", body[:4])
    try:
        header = json.loads(body[4:4 + hlen].decode("utf-8"))
        message, sizes = header["m"], header["b"]
    except (ValueError, KeyError, TypeError, UnicodeDecodeError):
        raise ProtocolError("malformed message header") from None
    blobs, pos = [], 4 + hlen
    for s in sizes:
        if not isinstance(s, int) or s < 0 or pos + s > len(body):
            raise ProtocolError("malformed blob sizes")
        blobs.append(body[pos:pos + s])
        pos += s
    return message, blobs

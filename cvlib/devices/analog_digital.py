"""Analog-to-digital conversion and video-rate processing (§2.3.1).

A uniform quantizer maps a voltage range onto 2^bits codes (8 to 12 bits in the book's day).
Digitizing a whole TV frame (about 525 lines x 300 samples in 1/30 s) needs some 4.7 million
conversions a second; a cheap interface instead grabs one point per line as the scan passes it,
one column per field, and needs seconds per frame. Frame averaging, small convolutions and
frame differencing are the classic "video-rate" operations.

Ballard & Brown §2.3.1 ("Analog-to-Digital Conversion").
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["adc", "dac", "sample_rate", "point_digitizer_time", "frame_average",
           "frame_difference"]


def _range(v_range):
    lo, hi = v.pair(v_range, "v_range")
    if hi <= lo:
        raise ValueError(f"`v_range` must be (low, high) with high > low, got {(lo, hi)}")
    return lo, hi


def adc(voltage, bits: int = 8, v_range=(0.0, 1.0)) -> np.ndarray:
    """Uniform A/D conversion: code = clip(floor((v - lo) / (hi - lo) 2^bits), 0, 2^bits - 1).

    Ballard & Brown §2.3.1 ("Analog-to-Digital Conversion").

    Examples
    --------
    >>> adc([0.0, 0.49, 0.5, 1.0], bits=1).tolist()
    [0, 0, 1, 1]
    """
    x = v.as_float_array(voltage, "voltage")
    bits = v.integer(bits, "bits", min=1, max=16)
    lo, hi = _range(v_range)
    codes = np.floor((x - lo) / (hi - lo) * 2 ** bits)
    return np.clip(codes, 0, 2 ** bits - 1).astype(np.int64)


def dac(codes, bits: int = 8, v_range=(0.0, 1.0)) -> np.ndarray:
    """The voltage a code stands for: the middle of its interval, lo + (code + 1/2) LSB.

    Within the range the round trip errs by at most half an LSB = (hi - lo) / 2^(bits+1).

    Ballard & Brown §2.3.1 ("Analog-to-Digital Conversion").

    Examples
    --------
    >>> dac([0, 1], bits=1).tolist()
    [0.25, 0.75]
    """
    c = v.as_array(codes, "codes", dtype_kind="iu")
    bits = v.integer(bits, "bits", min=1, max=16)
    lo, hi = _range(v_range)
    if c.min() < 0 or c.max() >= 2 ** bits:
        raise ValueError(f"`codes` must lie in [0, {2 ** bits - 1}] for {bits} bits")
    return lo + (c + 0.5) * (hi - lo) / 2 ** bits


def sample_rate(lines: int = 525, samples_per_line: int = 300, frame_rate: float = 30.0) -> float:
    """Conversions per second to digitize a whole frame in one frame time (about 4.7 MHz).

    Ballard & Brown §2.3.1 ("Analog-to-Digital Conversion").

    Examples
    --------
    >>> sample_rate()
    4725000.0
    """
    return float(v.integer(lines, "lines", min=1) * v.integer(samples_per_line,
                                                               "samples_per_line", min=1)
                 * v.positive(frame_rate, "frame_rate"))


def point_digitizer_time(n_cols: int = 300, field_rate: float = 60.0) -> float:
    """Seconds to digitize a frame one column per field (one sample per line as the scan
    passes): 300 / 60 = 5 s, the book's "a few seconds".

    Ballard & Brown §2.3.1 ("Analog-to-Digital Conversion").

    Examples
    --------
    >>> point_digitizer_time()
    5.0
    """
    return v.integer(n_cols, "n_cols", min=1) / v.positive(field_rate, "field_rate")


def frame_average(frames) -> np.ndarray:
    """Average of T frames (axis 0): uncorrelated noise falls as 1/sqrt(T).

    Ballard & Brown §2.3.1 (video-rate averaging).

    Parameters
    ----------
    frames : (T, N), (T, H, W) or (T, H, W, 3) array_like

    Examples
    --------
    >>> frame_average([[1.0, 2.0], [3.0, 4.0]]).tolist()
    [2.0, 3.0]
    """
    f = v.as_float_array(frames, "frames", ndim=(2, 3, 4))
    return f.mean(axis=0)


def frame_difference(a, b, threshold: float = 0.0) -> np.ndarray:
    """Where two frames differ by more than `threshold`: the video-rate motion detector.

    Ballard & Brown §2.3.1 (video-rate image subtraction).

    Examples
    --------
    >>> frame_difference([[0.0, 1.0]], [[0.0, 0.2]], 0.5).tolist()
    [[False, True]]
    """
    a = v.as_image(a, "a", ndim=(2, 3))
    b = v.as_image(b, "b", ndim=(2, 3))
    v.same_shape(("a", a), ("b", b))
    return np.abs(a - b) > v.positive(threshold, "threshold", strict=False)

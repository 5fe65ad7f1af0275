"""Television imaging (§2.3.1): frames and interlaced fields, and camera-tube behaviour.

A US frame has 525 lines, sent as two interlaced fields of alternate lines, 1/60 s each, so a
frame takes 1/30 s. Rows are 0-based here: field 0 holds rows 0, 2, 4, ... (263 of 525 lines),
field 1 rows 1, 3, 5, ... (262). A moving object is caught at two instants, so weaving the
fields of a moving scene gives "combing".

Tube models (teaching values, not from the book): photoconductive tubes (vidicon) keep part of
the previous frame (lag), y_t = (1 - lag) x_t + lag y_(t-1), with lag about 0.25 for a vidicon
and 0.03 for a plumbicon; storage tubes (orthicon, vidicon, iconoscope) integrate each pixel
for a whole frame, while the image dissector collects electrons from a pixel only while the
aperture dwells on it, so its photon noise falls as 1/sqrt(dwell).

Ballard & Brown §2.3.1 ("Television Imaging"), Figs. 2.19, 2.20 and 2.21.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from .. import _validate as v

__all__ = ["split_fields", "weave", "bob", "interlaced_capture", "tv_timing", "LAG",
           "vidicon_lag", "dissector_scan", "integration_time"]

#: Lag of photoconductive tubes (fraction of the previous frame kept): teaching values.
LAG = {"vidicon": 0.25, "plumbicon": 0.03}


def split_fields(frame):
    """The two fields of a frame: rows 0, 2, 4, ... and rows 1, 3, 5, ...

    Ballard & Brown §2.3.1 ("Television Imaging").

    Examples
    --------
    >>> [f.shape for f in split_fields(np.zeros((525, 4)))]
    [(263, 4), (262, 4)]
    """
    frame = v.as_image(frame, "frame", ndim=(2, 3), min_shape=(2, 1))
    return frame[0::2].copy(), frame[1::2].copy()


def weave(field0, field1) -> np.ndarray:
    """Interleave two fields back into a frame (field0 on even rows).

    Ballard & Brown §2.3.1 ("Television Imaging").

    Examples
    --------
    >>> weave([[0.0], [2.0]], [[1.0]]).ravel().tolist()
    [0.0, 1.0, 2.0]
    """
    a = v.as_image(field0, "field0", ndim=(2, 3))
    b = v.as_image(field1, "field1", ndim=(2, 3))
    if a.shape[1:] != b.shape[1:] or a.shape[0] - b.shape[0] not in (0, 1):
        raise ValueError(f"`field0` and `field1` must have equal line lengths and "
                         f"{b.shape[0]} or {b.shape[0] + 1} lines in field0, got {a.shape} "
                         f"and {b.shape}")
    out = np.empty((a.shape[0] + b.shape[0],) + a.shape[1:])
    out[0::2], out[1::2] = a, b
    return out


def bob(field, parity: int = 0, n_lines=None) -> np.ndarray:
    """Line-doubling ("bob") deinterlacing: each field line is repeated to fill the frame.

    Parameters
    ----------
    parity : {0, 1}
        Which rows the field holds (0: even rows).
    n_lines : int, optional
        Frame height; default twice the field's (minus one for an odd frame).

    Ballard & Brown §2.3.1 ("Television Imaging").

    Examples
    --------
    >>> bob([[1.0], [3.0]], 1, 4).ravel().tolist()
    [1.0, 1.0, 1.0, 3.0]
    """
    f = v.as_image(field, "field", ndim=(2, 3))
    v.choice(parity, "parity", (0, 1))
    n = 2 * f.shape[0] if n_lines is None else v.integer(n_lines, "n_lines", min=1)
    src = np.clip((np.arange(n) - parity) // 2, 0, f.shape[0] - 1)  # each line repeated below
    return f[src]


def interlaced_capture(scene, t0: float = 0.0, field_rate: float = 60.0) -> np.ndarray:
    """Capture a moving scene as a TV camera does: even rows at t0, odd rows 1/field_rate later.

    Parameters
    ----------
    scene : callable
        ``scene(t)`` returns the whole (M, N) image at time t (seconds).

    Ballard & Brown §2.3.1 ("Television Imaging").

    Examples
    --------
    >>> frame = interlaced_capture(lambda t: np.full((4, 1), t * 60))
    >>> frame.ravel().tolist()
    [0.0, 1.0, 0.0, 1.0]
    """
    if not callable(scene):
        raise TypeError(f"`scene` must be a function of time, got {v.describe(scene)}")
    t0 = v.number(t0, "t0")
    rate = v.positive(field_rate, "field_rate")
    a = v.as_image(scene(t0), "scene(t0)", ndim=(2, 3))
    b = v.as_image(scene(t0 + 1 / rate), "scene(t0 + 1/field_rate)", ndim=(2, 3))
    v.same_shape(("scene(t0)", a), ("scene(t0 + 1/field_rate)", b))
    return weave(a[0::2], b[1::2])


def tv_timing(n_lines: int = 525, field_rate: float = 60.0) -> dict:
    """Field and frame times, lines per field and line time of an interlaced raster.

    Ballard & Brown §2.3.1 ("Television Imaging": 525 lines, 1/60 s fields, 1/30 s frames).

    Examples
    --------
    >>> t = tv_timing()
    >>> t["frame_time"] == 1 / 30, t["lines_per_field"]
    (True, (263, 262))
    """
    n = v.integer(n_lines, "n_lines", min=2)
    rate = v.positive(field_rate, "field_rate")
    return {"field_time": 1 / rate, "frame_time": 2 / rate,
            "lines_per_field": ((n + 1) // 2, n // 2), "line_time": 2 / rate / n}


def vidicon_lag(frames, lag: float = LAG["vidicon"]) -> np.ndarray:
    """What a tube with persistence outputs for a sequence of frames (first-order lag).

    y_t = (1 - lag) x_t + lag y_(t-1), y_(-1) = 0: after a step to 1 the output is
    1 - lag^(k+1) at frame k, and a moving bright object leaves a fading trail.

    Parameters
    ----------
    frames : (T,), (T, N), (T, H, W) or (T, H, W, 3) array_like
    lag : float in [0, 1)

    Ballard & Brown §2.3.1 (vidicon persistence; the plumbicon's is negligible), Fig. 2.20.

    Examples
    --------
    >>> vidicon_lag(np.ones(3), 0.5).tolist()
    [0.5, 0.75, 0.875]
    """
    x = v.as_float_array(frames, "frames", ndim=(1, 2, 3, 4))
    lag = v.in_range(lag, "lag", 0, 1, hi_open=True)
    out = np.empty_like(x)
    prev = np.zeros(x.shape[1:])
    for t in range(x.shape[0]):          # a recursion over time: a loop is the readable form
        prev = (1 - lag) * x[t] + lag * prev
        out[t] = prev
    return out


def dissector_scan(img, dwell: float = 1.0, gain: float = 100.0, aperture_sigma: float = 0.0,
                   seed: int = 0) -> np.ndarray:
    """An image dissector's reading of an image: photon counts during the dwell on each pixel.

    counts ~ Poisson(gain x intensity x dwell), returned as counts / (gain x dwell) so the mean
    is the (aperture-blurred) intensity and the noise falls as 1/sqrt(dwell): four times the
    dwell doubles the signal-to-noise ratio.

    Ballard & Brown §2.3.1 (image dissector: the longer the dwell, the better the SNR), Fig. 2.21.

    Examples
    --------
    >>> out = dissector_scan(np.full((100, 100), 0.5), dwell=4.0)
    >>> bool(abs(out.mean() - 0.5) < 0.01)
    True
    """
    img = v.as_image(img, "img")
    if np.any(img < 0):
        raise ValueError("`img` must be >= 0 (a light intensity)")
    dwell = v.positive(dwell, "dwell")
    gain = v.positive(gain, "gain")
    sigma = v.positive(aperture_sigma, "aperture_sigma", strict=False)
    seen = ndimage.gaussian_filter(img, sigma, mode="nearest") if sigma > 0 else img
    counts = np.random.default_rng(seed).poisson(gain * seen * dwell)
    return counts / (gain * dwell)


def integration_time(kind: str, frame_time: float = 1 / 30, n_pixels: int = 525 * 300) -> float:
    """How long each pixel collects light: a whole frame in a storage tube, frame/n_pixels in a
    dissector that visits every pixel once per frame.

    Ballard & Brown §2.3.1 (storage tubes vs the non-storage image dissector), Figs. 2.19, 2.20 and 2.21.

    Examples
    --------
    >>> integration_time("dissector", 1.0, 100), integration_time("vidicon", 1.0, 100)
    (0.01, 1.0)
    """
    v.choice(kind, "kind", ("orthicon", "vidicon", "plumbicon", "iconoscope", "dissector"))
    t = v.positive(frame_time, "frame_time")
    n = v.integer(n_pixels, "n_pixels", min=1)
    return t / n if kind == "dissector" else t

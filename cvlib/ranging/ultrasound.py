"""Ultrasonic pulse-echo ranging (§2.3.2): one beam returns echoes from a whole column.

Model (speeds and coefficients are ours, not the book's): a tissue column is a sequence of
acoustic impedances Z_i at depth spacing dz. At each change of impedance a fraction
r_i = (Z_(i+1) - Z_i) / (Z_(i+1) + Z_i) of the pressure amplitude is reflected and the rest goes
on (intensity transmission 1 - r_i^2 each way, so r^2 + (1 - r^2) = 1: energy is conserved at
the interface); attenuation exp(-2 alpha z) covers the way down and back; an echo from depth z
returns after t = 2 z / v (v about 1540 m/s in soft tissue). Multiple reflections are ignored.
The received signal is the echo train convolved with the transmitted pulse; its envelope,
log-compressed, is one column of a B-mode image.

Ballard & Brown §2.3.2 ("Ultrasonic Ranging"), Fig. 2.27.
"""
from __future__ import annotations

import numpy as np
from scipy import signal

from .. import _validate as v

__all__ = ["SPEED_OF_SOUND", "reflection_coefficients", "echo_amplitudes", "pulse_echo",
           "bmode"]

SPEED_OF_SOUND = 1540.0  #: m/s in soft tissue


def reflection_coefficients(impedance) -> np.ndarray:
    """Pressure reflection coefficient at each interface, r_i = (Z_(i+1) - Z_i) / (Z_(i+1) + Z_i).

    Ballard & Brown §2.3.2 (sound is partly reflected and partly transmitted at each surface).

    Examples
    --------
    >>> reflection_coefficients([1.0, 3.0, 3.0]).tolist()
    [0.5, 0.0]
    """
    z = v.as_float_array(impedance, "impedance", ndim=1, min_shape=(2,))
    if np.any(z <= 0):
        raise ValueError("`impedance` must be > 0")
    return np.diff(z) / (z[1:] + z[:-1])


def echo_amplitudes(impedance, dz: float, alpha: float = 0.0):
    """Amplitude and depth of the echo from every interface of a column.

    The echo from interface i is r_i times the round-trip transmission through all the
    interfaces above it, prod (1 - r_j^2), times exp(-2 alpha z_i), z_i = (i + 1/2) dz.

    Returns
    -------
    depth : (L - 1,) ndarray
    amplitude : (L - 1,) ndarray

    Ballard & Brown §2.3.2 ("Ultrasonic Ranging").

    Examples
    --------
    >>> d, a = echo_amplitudes([1.0, 3.0, 1.0], 1.0)
    >>> d.tolist(), a.tolist()
    ([0.5, 1.5], [0.5, -0.375])
    """
    r = reflection_coefficients(impedance)
    dz = v.positive(dz, "dz")
    alpha = v.positive(alpha, "alpha", strict=False)
    depth = (np.arange(r.size) + 0.5) * dz
    through = np.concatenate([[1.0], np.cumprod(1 - r ** 2)[:-1]])
    return depth, r * through * np.exp(-2 * alpha * depth)


def pulse_echo(impedance, dz: float, v_sound: float = SPEED_OF_SOUND, alpha: float = 0.0,
               fc=None, bandwidth: float = 0.6):
    """The echo signal a transducer receives from one column of tissue.

    Parameters
    ----------
    impedance : (L,) array_like
        Acoustic impedance down the column (any unit, e.g. MRayl).
    dz : float
        Depth spacing (m).
    v_sound : float
        Speed of sound (m/s).
    alpha : float
        Amplitude attenuation (1/m).
    fc : float, optional
        Pulse centre frequency (Hz); default a quarter of the sampling rate v / (2 dz), i.e.
        a wavelength of 8 dz. The pulse is a Gaussian-modulated sinusoid
        (``scipy.signal.gausspulse``).
    bandwidth : float
        Fractional bandwidth of the pulse.

    Returns
    -------
    t : (L,) ndarray
        Sample times 2 z / v (one sample per depth step).
    echo : (L,) ndarray
        Received radio-frequency signal.

    Ballard & Brown §2.3.2 ("Ultrasonic Ranging").

    Examples
    --------
    >>> t, e = pulse_echo(np.r_[np.ones(50), 2 * np.ones(50)], 1e-4)
    >>> int(np.argmax(np.abs(e))), round(float(t[50]) * 1e6, 3)
    (50, 6.494)
    """
    depth, amp = echo_amplitudes(impedance, dz, alpha)
    vs = v.positive(v_sound, "v_sound")
    fs = vs / (2 * dz)                               # one sample per depth step
    fc = vs / (4 * dz) / 2 if fc is None else v.positive(fc, "fc")
    if fc >= fs / 2:
        raise ValueError(f"`fc` must be below the sampling rate's Nyquist {fs / 2:g} Hz, got {fc}")
    bw = v.in_range(bandwidth, "bandwidth", 0, 2, lo_open=True)
    n = depth.size + 1
    train = np.zeros(n)
    train[np.minimum(np.round(depth / dz + 0.5).astype(int), n - 1)] += amp
    half = int(np.ceil(4 * fs / (np.pi * fc * bw))) + 1
    tp = np.arange(-half, half + 1) / fs
    pulse = signal.gausspulse(tp, fc=fc, bw=bw)
    return np.arange(n) / fs, np.convolve(train, pulse, mode="same")


def bmode(impedance_img, dz: float, v_sound: float = SPEED_OF_SOUND, alpha: float = 0.0,
          fc=None, log_db: float = 40.0, speckle: float = 0.0, seed: int = 0) -> np.ndarray:
    """A B-mode ultrasound image: one pulse-echo beam per column, brightness = echo strength.

    Parameters
    ----------
    impedance_img : (M, N) array_like
        Impedance map; beams enter at the top (row 0) and travel down each column.
    log_db : float
        Dynamic range of the log compression (dB): envelopes below the peak by more are black.
    speckle : float
        Relative strength of random sub-resolution scatterers added to the impedance (the
        grain of real ultrasound images); 0 for none.

    Returns
    -------
    (M, N) ndarray in [0, 1]

    Notes
    -----
    Steps per column: echo amplitudes at the interfaces, convolution with the pulse, the
    envelope |hilbert(echo)|, then 20 log10(env / max) mapped from [-log_db, 0] to [0, 1].

    Ballard & Brown §2.3.2 ("Ultrasonic Ranging"), Fig. 2.27.

    Examples
    --------
    >>> img = bmode(np.r_[np.ones((20, 3)), 2 * np.ones((20, 3))], 1e-4)
    >>> img.shape, int(np.argmax(img[:, 1]))
    ((40, 3), 20)
    """
    z = v.as_image(impedance_img, "impedance_img", min_shape=(2, 1))
    log_db = v.positive(log_db, "log_db")
    speckle = v.positive(speckle, "speckle", strict=False)
    if speckle:
        z = z * (1 + speckle * np.random.default_rng(seed).normal(size=z.shape))
        z = np.clip(z, 1e-6, None)
    cols = [np.abs(signal.hilbert(pulse_echo(z[:, j], dz, v_sound, alpha, fc)[1]))
            for j in range(z.shape[1])]
    env = np.stack(cols, axis=1)[:z.shape[0]]
    peak = env.max()
    if peak == 0:
        return np.zeros_like(env)
    db = 20 * np.log10(np.maximum(env / peak, 1e-12))
    return np.clip(1 + db / log_db, 0, 1)

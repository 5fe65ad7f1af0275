"""Solid-state sensors (§2.3.1): CCD charge transfer and CID X-Y addressing.

CCD model (charge-transfer efficiency and blooming are teaching values, not from the book):
photo-charge is integrated in each well; read-out clocks every row one step **up** toward a
serial register above row 0, and the serial register is clocked out toward column 0, so with
perfect transfer the output stream is the image in raster order. Each transfer moves a fraction
``cte`` of a packet and leaves the rest behind, which trails into later pixels. Frame transfer
first shifts the whole image quickly into a masked storage area (light arriving during that
shift smears the columns), then reads the storage area line by line.

A CID keeps each charge at its own site and reads it by row/column address, in any order, with
no transfer losses.

Ballard & Brown §2.3.1 ("Charge transfer devices"), Figs. 2.22-2.24.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v

__all__ = ["three_phase_clock", "shift_register", "ccd_expose", "ccd_readout",
           "ccd_snapshots", "stream_to_image", "cid_read"]


def three_phase_clock(n_cells: int = 4, n_steps: int = 7):
    """Electrode potentials and the position of one charge packet under 3-phase clocking.

    Each cell has three electrodes (phases 1, 2, 3). A packet sits under the electrodes that
    are "high"; raising the next phase before lowering the current one drags the packet one
    electrode along, so six clock steps move it one cell (Fig. 2.22).

    Returns
    -------
    high : (n_steps, 3 n_cells) bool ndarray
        Which electrodes are high at each step.
    charge : (n_steps, 3 n_cells) ndarray
        Fraction of the packet under each electrode.

    Ballard & Brown §2.3.1, Fig. 2.22.

    Examples
    --------
    >>> high, charge = three_phase_clock(2, 7)
    >>> [int(np.argmax(c)) for c in charge[::2]]
    [0, 1, 2, 3]
    """
    n_cells = v.integer(n_cells, "n_cells", min=2)
    n_steps = v.integer(n_steps, "n_steps", min=1, max=6 * (n_cells - 1) + 1)
    phase = np.arange(3 * n_cells) % 3
    high = np.zeros((n_steps, 3 * n_cells), bool)
    charge = np.zeros((n_steps, 3 * n_cells))
    for k in range(n_steps):
        p = k // 2
        high[k] = (phase == p % 3) | ((k % 2 == 1) & (phase == (p + 1) % 3))
        under = [p, p + 1] if k % 2 else [p]      # the packet follows the high electrodes
        charge[k, under] = 1.0 / len(under)
    return high, charge


def shift_register(charges, cte: float = 1.0, n_out=None) -> np.ndarray:
    """Clock a 1-D CCD register out through its end (index 0 first).

    At each clock the packet at index 0 moves a fraction cte into the output and every other
    packet moves cte of itself one cell toward the output. With cte < 1 a single packet Q that
    needs n transfers arrives as Q cte^n, and the k-th later slot receives
    Q C(n + k - 1, k) cte^n (1 - cte)^k: the deferred-charge tail.

    Parameters
    ----------
    charges : (L,) array_like
    cte : float
        Charge-transfer efficiency in (0, 1].
    n_out : int, optional
        Clocks to run (default L: every packet clocked once to the output if cte = 1).

    Ballard & Brown §2.3.1 (CCD shift registers), Fig. 2.23.

    Examples
    --------
    >>> shift_register([1.0, 2.0, 3.0]).tolist()
    [1.0, 2.0, 3.0]
    """
    q = v.as_float_array(charges, "charges", ndim=1).copy()
    cte = v.in_range(cte, "cte", 0, 1, lo_open=True)
    n_out = q.size if n_out is None else v.integer(n_out, "n_out", min=1)
    out = np.empty(n_out)
    for t in range(n_out):                 # one clock per output sample
        moved = cte * q
        out[t] = moved[0]
        q -= moved
        q[:-1] += moved[1:]
    return out


def ccd_expose(irradiance, t: float, qe: float = 0.5, full_well=None, seed: int = 0):
    """Photo-charge (electrons) collected in each well: Poisson(qe x irradiance x t).

    Parameters
    ----------
    irradiance : (M, N) array_like
        Photons per pixel per unit time.
    qe : float
        Quantum efficiency.
    full_well : float, optional
        Capacity of a well; the excess spills equally up and down its column (blooming),
        repeatedly, and is lost at the ends.

    Ballard & Brown §2.3.1 (CTDs: low blooming).

    Examples
    --------
    >>> q = ccd_expose(np.array([[0.0], [1e4], [0.0]]), 1.0, qe=1.0, full_well=6000.0)
    >>> bool(q[1, 0] == 6000.0 and q[0, 0] > 1500)
    True
    """
    E = v.as_image(irradiance, "irradiance")
    if np.any(E < 0):
        raise ValueError("`irradiance` must be >= 0")
    t = v.positive(t, "t")
    qe = v.in_range(qe, "qe", 0, 1, lo_open=True)
    q = np.random.default_rng(seed).poisson(qe * E * t).astype(float)
    if full_well is None:
        return q
    cap = v.positive(full_well, "full_well")
    for _ in range(4 * q.shape[0]):
        excess = np.clip(q - cap, 0, None)
        if not excess.any():
            break
        q -= excess
        q[:-1] += excess[1:] / 2
        q[1:] += excess[:-1] / 2
    return np.minimum(q, cap)


def _parallel_step(array, cte):
    """One parallel clock: every row moves cte of its charge one row up; row 0 leaves."""
    moved = cte * array
    array -= moved
    array[:-1] += moved[1:]
    return moved[0]


def ccd_readout(charge, cte: float = 1.0, mode: str = "line", smear: float = 0.0,
                return_residual: bool = False):
    """Read a CCD out, line transfer or frame transfer, as a 1-D stream in raster order.

    Parameters
    ----------
    charge : (M, N) array_like
        Charge in each well after integration.
    cte : float
        Charge-transfer efficiency of every transfer (1: perfect).
    mode : {'line', 'frame'}
        'line': after each parallel clock the serial register is read out (N clocks).
        'frame': M fast parallel clocks move the image into a masked storage area of the same
        size, which is then read out as in 'line' mode.
    smear : float
        Frame transfer only: light falling during the fast shift, as the ratio of one row's
        shift time to the integration time; a packet from row i picks up
        smear x (charge of each row it passes under, rows 0..i-1).
    return_residual : bool
        Also return the charge left behind in the wells and registers.

    Returns
    -------
    stream : (M N,) ndarray
    residual : float, if asked
        stream.sum() + residual equals the charge (plus smear) that was read.

    Ballard & Brown §2.3.1 (line transfer and frame transfer), Fig. 2.23.

    Examples
    --------
    >>> img = np.arange(6.0).reshape(2, 3)
    >>> ccd_readout(img).tolist() == img.ravel().tolist()
    True
    """
    q = v.as_image(charge, "charge").copy()
    cte = v.in_range(cte, "cte", 0, 1, lo_open=True)
    v.choice(mode, "mode", ("line", "frame"))
    smear = v.positive(smear, "smear", strict=False)
    v.boolean(return_residual, "return_residual")
    m, n = q.shape
    if mode == "frame":
        if smear:
            q = q + smear * (np.cumsum(q, axis=0) - q)
        both = np.vstack([np.zeros_like(q), q])  # storage area above the image
        for _ in range(m):                       # fast shift into storage, same CTE
            _parallel_step(both, cte)
        store, image_left = both[:m], both[m:]
    else:
        store, image_left = q, np.zeros((0, n))
    stream = np.empty(m * n)
    serial = np.zeros(n)
    for row in range(m):                         # one line per parallel clock
        serial += _parallel_step(store, cte)
        for col in range(n):
            moved = cte * serial
            stream[row * n + col] = moved[0]
            serial -= moved
            serial[:-1] += moved[1:]
    if return_residual:
        return stream, float(store.sum() + serial.sum() + image_left.sum())
    return stream


def ccd_snapshots(charge, cte: float = 1.0):
    """The state of a line-transfer CCD after each line is read: for drawing Fig. 2.23.

    Returns
    -------
    list of dict
        One per parallel clock (plus the initial state): ``array`` (M, N) charge left in the
        wells, ``register`` (N,) the serial register just loaded (before it is clocked out),
        ``stream`` the output so far.

    Ballard & Brown §2.3.1, Fig. 2.23.

    Examples
    --------
    >>> snaps = ccd_snapshots(np.arange(4.0).reshape(2, 2))
    >>> [s["stream"].tolist() for s in snaps]
    [[], [0.0, 1.0], [0.0, 1.0, 2.0, 3.0]]
    """
    q = v.as_image(charge, "charge").copy()
    cte = v.in_range(cte, "cte", 0, 1, lo_open=True)
    m, n = q.shape
    out = [{"array": q.copy(), "register": np.zeros(n), "stream": np.zeros(0)}]
    stream, serial = [], np.zeros(n)
    for _ in range(m):
        serial += _parallel_step(q, cte)
        loaded = serial.copy()
        for _ in range(n):
            moved = cte * serial
            stream.append(moved[0])
            serial -= moved
            serial[:-1] += moved[1:]
        out.append({"array": q.copy(), "register": loaded, "stream": np.array(stream)})
    return out


def stream_to_image(stream, shape) -> np.ndarray:
    """Arrange a raster-order output stream as an image.

    Ballard & Brown §2.3.1, Fig. 2.23.

    Examples
    --------
    >>> stream_to_image([1.0, 2.0, 3.0, 4.0], (2, 2)).tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    """
    s = v.as_float_array(stream, "stream", ndim=1)
    rows, cols = v.pair(shape, "shape", kind=lambda x, n: v.integer(x, n, min=1))
    if s.size != rows * cols:
        raise ValueError(f"`stream` must hold {rows * cols} values for shape {(rows, cols)}, "
                         f"got {s.size}")
    return s.reshape(rows, cols)


def cid_read(charge, rows, cols, destructive: bool = False):
    """Read chosen sites of a CID by their row and column addresses, in any order.

    Charge stays where it was generated; reading senses it by injecting it into the substrate.
    Non-destructive reads leave it in place (it can be read again); a destructive read empties
    the sites read.

    Returns
    -------
    values : ndarray
    new_charge : (M, N) ndarray, only if `destructive`

    Ballard & Brown §2.3.1 (CIDs: X-Y addressing, no transfer losses), Fig. 2.24.

    Examples
    --------
    >>> q = np.arange(6.0).reshape(2, 3)
    >>> cid_read(q, [1, 0], [2, 0]).tolist()
    [5.0, 0.0]
    """
    q = v.as_image(charge, "charge")
    r = v.as_array(rows, "rows", dtype_kind="iu")
    c = v.as_array(cols, "cols", dtype_kind="iu")
    v.same_shape(("rows", r), ("cols", c))
    v.boolean(destructive, "destructive")
    if r.min() < 0 or r.max() >= q.shape[0] or c.min() < 0 or c.max() >= q.shape[1]:
        raise ValueError(f"`rows` and `cols` must address sites inside the {q.shape} array")
    values = q[r, c]
    if not destructive:
        return values
    new = q.copy()
    new[r, c] = 0.0
    return values, new

"""Tables 2.1 and 2.2 as computations: each Fourier property and pair checked on samples.

Table 2.1 lists the properties of the transform and, below them, which symmetry class of f
maps to which class of F; Table 2.2 lists transform pairs, and its continuation page is lost in
the scan. Every row is checked numerically here with :func:`cvlib.fourier.cft`, with the
printed errors corrected (the shift factor, one symmetry row, the Gaussian pair) and the lost
rows (comb, cos, sin) reconstructed.

Ballard & Brown §2.2.4, Tables 2.1 and 2.2.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from .transform import cft, grid
from ..imaging.signals import rect, step, tri

__all__ = ["Pair", "PAIRS", "pair_error", "SYMMETRY_ROWS", "symmetry_label",
           "transform_symmetry", "property_errors", "printed_errors"]


# --- Table 2.2: transform pairs ----------------------------------------------------------------

@dataclass(frozen=True)
class Pair:
    """One row of Table 2.2: f(x) <-> F(u), with its status in the printed book."""
    f_tex: str
    F_tex: str
    status: str                  # 'printed', 'corrected' or 'reconstructed'
    note: str = ""
    f: object = None             # callable for ordinary functions, None for distributions
    F: object = None


ALPHA = 1.5  #: the alpha used for the exponential and Gaussian rows
U0 = 0.25    #: the frequency used for the cos and sin rows
X0 = 2.0     #: the comb spacing

PAIRS = {
    "rect": Pair(r"\mathrm{rect}(x)", r"\mathrm{sinc}(u)=\frac{\sin\pi u}{\pi u}", "printed",
                 "rect = 1 for |x| < 1/2", rect, np.sinc),
    "triangle": Pair(r"\Lambda(x)=\max(1-|x|,0)", r"\mathrm{sinc}^2(u)", "printed", "",
                     tri, lambda u: np.sinc(u) ** 2),
    "exponential": Pair(r"e^{-\alpha|x|}", r"\frac{2\alpha}{\alpha^2+(2\pi u)^2}", "corrected",
                        "the spatial formula is lost in the scan",
                        lambda x: np.exp(-ALPHA * np.abs(x)),
                        lambda u: 2 * ALPHA / (ALPHA ** 2 + (2 * np.pi * u) ** 2)),
    "gaussian": Pair(r"e^{-\alpha x^2}", r"\sqrt{\pi/\alpha}\,e^{-\pi^2u^2/\alpha}", "corrected",
                     r"printed as (pi/alpha) exp(-pi u^2/alpha), which is wrong",
                     lambda x: np.exp(-ALPHA * x ** 2),
                     lambda u: np.sqrt(np.pi / ALPHA) * np.exp(-np.pi ** 2 * u ** 2 / ALPHA)),
    "impulse": Pair(r"\delta(x)", "1", "printed"),
    "step": Pair(r"\mathrm{step}(x)", r"\frac{1}{2}\delta(u)+\frac{1}{j2\pi u}", "printed",
                 "checked through the damped step exp(-eps x) step(x) <-> 1/(eps + j 2 pi u)"),
    "comb": Pair(r"\sum_n\delta(x-nx_0)", r"\frac{1}{x_0}\sum_n\delta(u-n/x_0)", "reconstructed",
                 "from the lost Table 2.2 (cont.); used in 2.2.6"),
    "cos": Pair(r"\cos 2\pi u_0x", r"\frac{1}{2}[\delta(u-u_0)+\delta(u+u_0)]", "reconstructed",
                "needed by Exercises 2.4 and 2.9"),
    "sin": Pair(r"\sin 2\pi u_0x", r"\frac{1}{2j}[\delta(u-u_0)-\delta(u+u_0)]",
                "reconstructed", "needed by Exercises 2.4 and 2.9"),
}


def _impulses(u, du, weights: dict):
    """A spectrum of impulses as the DFT sees it: weight / du at the nearest bins."""
    out = np.zeros(u.size, dtype=complex)
    for where, w in weights.items():
        out[np.argmin(np.abs(u - where))] += w / du
    return out


def pair_error(name: str, n: int = 8192, dx: float = 1 / 128) -> float:
    """The largest error between a Table 2.2 pair and the numerical transform of its samples.

    Ordinary functions are sampled (midpoint values at jumps) and transformed with
    :func:`cft`; the error is taken over all frequencies. Impulses are represented on the grid
    as 1/dx at one sample (so the DFT sees an impulse of weight w as w/du in one bin); the step
    is checked through its damped version exp(-eps x) step(x) <-> 1/(eps + j 2 pi u), whose
    eps -> 0 limit is the tabulated pair.

    Parameters
    ----------
    name : str
        A key of :data:`PAIRS`.
    n, dx : int, float
        Samples and spacing (the window is n dx long; periodic rows use whole periods).

    Ballard & Brown §2.2.4, Table 2.2 (and its lost continuation, reconstructed).

    Examples
    --------
    >>> pair_error("gaussian") < 1e-10
    True
    """
    v.choice(name, "name", PAIRS)
    n = v.integer(n, "n", min=16)
    dx = v.positive(dx, "dx")
    x = grid(n, dx)
    u = (np.arange(n) - n // 2) / (n * dx)
    du = 1 / (n * dx)
    pair = PAIRS[name]
    if pair.f is not None:
        _, F = cft(pair.f(x), dx)
        return float(np.max(np.abs(F - pair.F(u))))
    if name == "impulse":
        _, F = cft(np.where(np.arange(n) == n // 2, 1 / dx, 0.0), dx)
        return float(np.max(np.abs(F - 1)))
    if name == "step":
        eps = 32 / (n * dx)  # decays to e^-16 at the window edge
        _, F = cft(np.exp(-eps * np.clip(x, 0, None)) * step(x), dx)
        return float(np.max(np.abs(F - 1 / (eps + 2j * np.pi * u))))
    period = n * dx
    if name == "comb":
        m = int(round(X0 / dx))
        f = np.where((np.arange(n) - n // 2) % m == 0, 1 / dx, 0.0)
        spikes = np.arange(-n, n) / X0
        spikes = spikes[(spikes >= u.min()) & (spikes <= u.max())]
        expect = _impulses(u, du, {s: 1 / X0 for s in spikes})
    else:
        u0 = round(U0 * period) / period  # a whole number of periods in the window
        f = np.cos(2 * np.pi * u0 * x) if name == "cos" else np.sin(2 * np.pi * u0 * x)
        w = (0.5, 0.5) if name == "cos" else (0.5 / 1j, -0.5 / 1j)
        expect = _impulses(u, du, {u0: w[0], -u0: w[1]})
    _, F = cft(f, dx)
    return float(np.max(np.abs(F - expect)) * du)  # in units of impulse weight


# --- Table 2.1: symmetry classes ----------------------------------------------------------------

#: (spatial class, transform class as printed, transform class as it should read).
SYMMETRY_ROWS = [
    ("R", "RE, IO", "RE, IO"), ("I", "RO, IE", "RO, IE"), ("RE, IO", "R", "R"),
    ("RE, IE", "I", "CE"), ("RO, IE", None, "I"), ("RE", "RE", "RE"), ("RO", "IO", "IO"),
    ("IE", "IE", "IE"), ("IO", "RO", "RO"), ("CE", "CE", "CE"), ("CO", "CO", "CO"),
]


def symmetry_label(values, tol: float = 1e-9) -> str:
    """Classify a centred, odd-length sequence: R, I, RE, RO, IE, IO, 'RE, IO', CE, CO ...

    "E"/"O" mean even/odd about the centre sample; a part is zero if below ``tol`` times the
    largest magnitude. Returns the most specific label of Table 2.1's symmetry rows, or
    'complex' when none applies.

    Ballard & Brown §2.2.4, Table 2.1 (symmetry rows).

    Examples
    --------
    >>> symmetry_label([1.0, 2.0, 1.0])
    'RE'
    >>> symmetry_label([1j, 0, -1j])
    'IO'
    """
    a = v.as_float_array(values, "values", ndim=1, dtype_kind="buifc").astype(complex)
    if a.size % 2 == 0:
        raise ValueError(f"`values` must have odd length (a centre sample), got {a.size}")
    scale = tol * max(np.max(np.abs(a)), 1e-300)

    def kind(part):
        if np.max(np.abs(part)) <= scale:
            return "0"
        if np.max(np.abs(part - part[::-1])) <= scale:
            return "E"
        if np.max(np.abs(part + part[::-1])) <= scale:
            return "O"
        return "?"
    re, im = kind(a.real), kind(a.imag)
    table = {("?", "0"): "R", ("0", "?"): "I", ("E", "O"): "RE, IO", ("O", "E"): "RO, IE",
             ("E", "0"): "RE", ("O", "0"): "RO", ("0", "E"): "IE", ("0", "O"): "IO",
             ("E", "E"): "CE", ("O", "O"): "CO"}
    return table.get((re, im), "complex")


def transform_symmetry(label: str, n: int = 33, seed: int = 0) -> str:
    """Draw a random function of symmetry class `label` and classify its transform.

    Used to check the symmetry rows of Table 2.1: e.g. ``transform_symmetry("R")`` is
    ``'RE, IO'``. The printed row "RE, IE <-> I" is wrong: such a function is complex-even and
    so is its transform; the row meant is "RO, IE <-> I".

    Ballard & Brown §2.2.4, Table 2.1.

    Examples
    --------
    >>> transform_symmetry("RO, IE")
    'I'
    >>> transform_symmetry("RE, IE")
    'CE'
    """
    labels = {"R", "I", "RE, IO", "RO, IE", "RE", "RO", "IE", "IO", "CE", "CO", "RE, IE"}
    v.choice(label, "label", sorted(labels))
    n = v.odd(v.integer(n, "n", min=5), "n")
    rng = np.random.default_rng(seed)
    r, i = rng.normal(size=n), rng.normal(size=n)
    even = lambda a: (a + a[::-1]) / 2
    odd = lambda a: (a - a[::-1]) / 2
    parts = {"R": (r, 0), "I": (0, i), "RE, IO": (even(r), odd(i)), "RO, IE": (odd(r), even(i)),
             "RE": (even(r), 0), "RO": (odd(r), 0), "IE": (0, even(i)), "IO": (0, odd(i)),
             "CE": (even(r), even(i)), "RE, IE": (even(r), even(i)), "CO": (odd(r), odd(i))}
    re, im = parts[label]
    _, F = cft(re + 1j * np.asarray(im), 1.0)
    return symmetry_label(F)


def property_errors(n: int = 1024, dx: float = 1 / 32, seed: int = 0) -> list[tuple]:
    """Check each property of Table 2.1 numerically; rows of (number, property, max error).

    Smooth test functions (Gaussians, whose sampled transforms are exact to ~1e-12) for the
    continuous properties, random sequences for the ones that hold exactly for the DFT.
    The shifting row uses the corrected factor exp(-j 2 pi u x0); the printed
    exp(-2 pi j x0) has lost the u (see :func:`pair_error` for Table 2.2).

    Ballard & Brown §2.2.4, Table 2.1.

    Examples
    --------
    >>> max(err for _, _, err in property_errors()) < 1e-9
    True
    """
    n = v.integer(n, "n", min=64)
    dx = v.positive(dx, "dx")
    rng = np.random.default_rng(seed)
    x = grid(n, dx)
    u, _ = cft(np.zeros(n), dx)
    g = lambda s: np.exp(-np.pi * s ** 2)                              # e^{-pi x^2} <-> itself
    G = lambda s: np.exp(-np.pi * s ** 2)
    fr, gr = rng.normal(size=n) + 1j * rng.normal(size=n), rng.normal(size=n)
    c1, c2 = 2.0 - 1j, 0.5
    rows = []
    rows.append((1, "linearity", np.abs(cft(c1 * fr + c2 * gr, dx)[1]
                                        - (c1 * cft(fr, dx)[1] + c2 * cft(gr, dx)[1])).max()))
    a = -2.5
    rows.append((2, "scaling", np.abs(cft(g(a * x), dx)[1] - G(u / a) / abs(a)).max()))
    x0 = 0.37
    rows.append((3, "shifting", np.abs(cft(g(x - x0), dx)[1]
                                       - np.exp(-2j * np.pi * u * x0) * G(u)).max()))
    h = lambda s: np.exp(-np.pi * (s - x0) ** 2)                       # asymmetric f
    H = lambda s: np.exp(-2j * np.pi * s * x0) * G(s)
    rows.append((4, "symmetry", np.abs(cft(H(x), dx)[1] - h(-u)).max()))
    F = cft(fr, dx)[1]
    rows.append((5, "conjugation", np.abs(cft(np.conj(fr), dx)[1]
                                          - np.conj(F[(-np.arange(n) + 2 * (n // 2)) % n])).max()))
    conv = np.convolve(g(x), g(2 * x), mode="full")[n // 2: n // 2 + n] * dx
    rows.append((6, "convolution", np.abs(cft(conv, dx)[1] - G(u) * G(u / 2) / 2).max()))
    d2 = (4 * np.pi ** 2 * x ** 2 - 2 * np.pi) * g(x)                 # second derivative
    rows.append((7, "differentiation", np.abs(cft(d2, dx)[1] - (2j * np.pi * u) ** 2 * G(u)).max()))
    du = u[1] - u[0]
    rows.append((8, "Parseval", abs(np.sum(abs(fr) ** 2) * dx - np.sum(abs(F) ** 2) * du)
                 / (np.sum(abs(fr) ** 2) * dx)))
    return [(k, name, float(err)) for k, name, err in rows]


def printed_errors(n: int = 1024, dx: float = 1 / 32) -> dict:
    """How far the rows as printed are from the numerical transforms (for the errata).

    Returns the largest error of the printed shift factor exp(-2 pi j x0) F(u) (x0 = 0.37, the
    u is missing) and of the printed Gaussian pair (pi/alpha) exp(-pi u^2/alpha), and the class
    that a "RE, IE" function's transform really has (printed: "I").

    Ballard & Brown §2.2.4, Tables 2.1 and 2.2.

    Examples
    --------
    >>> printed_errors()["RE, IE transform"]
    'CE'
    """
    n = v.integer(n, "n", min=64)
    dx = v.positive(dx, "dx")
    x = grid(n, dx)
    u, F = cft(np.exp(-np.pi * (x - 0.37) ** 2), dx)
    shift_err = np.abs(F - np.exp(-2j * np.pi * 0.37) * np.exp(-np.pi * u ** 2)).max()
    a = ALPHA
    _, Fg = cft(np.exp(-a * x ** 2), dx)
    gauss_err = np.abs(Fg - np.pi / a * np.exp(-np.pi * u ** 2 / a)).max()
    return {"shift factor": float(shift_err), "gaussian pair": float(gauss_err),
            "RE, IE transform": transform_symmetry("RE, IE")}

"""Figures for §2.2.4: Fourier pairs computed from samples, spectra and filters.

Ballard & Brown §2.2.4, Tables 2.1 and 2.2, Fig. 2.5.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..fourier import transform as fourier, filters as fourier_filters, tables as fourier_tables
from . import subplots

__all__ = ["pair_panels", "impulse_pairs", "spectra", "transfer_functions"]


def pair_panels(names=("rect", "triangle", "exponential", "gaussian"), n: int = 4096,
                dx: float = 1 / 64, xlim: float = 3.0, ulim: float = 3.0):
    """Table 2.2 as computation: each function sampled (top) and its transform (bottom), the
    closed form as a line and the numerical transform of the samples as dots.

    Ballard & Brown §2.2.4, Table 2.2.
    """
    names = list(names)
    for name in names:
        v.choice(name, "names", fourier_tables.PAIRS)
        if fourier_tables.PAIRS[name].f is None:
            raise ValueError(f"`names` must hold ordinary functions; {name!r} is a distribution "
                             "(use impulse_pairs)")
    x = fourier.grid(n, dx)
    fig, axes = subplots(2, len(names), size=(3.0 * len(names), 5.0), squeeze=False)
    for k, name in enumerate(names):
        pair = fourier_tables.PAIRS[name]
        u, F = fourier.cft(pair.f(x), dx)
        keep, ukeep = np.abs(x) <= xlim, np.abs(u) <= ulim
        axes[0, k].plot(x[keep], pair.f(x[keep]), color="k")
        axes[0, k].set_title(f"${pair.f_tex}$" + (" (corrected)" if pair.status == "corrected"
                                                  else ""), fontsize=9)
        axes[1, k].plot(u[ukeep], pair.F(u[ukeep]), color="k", lw=1, label="closed form")
        step = max(1, ukeep.sum() // 60)
        axes[1, k].plot(u[ukeep][::step], F.real[ukeep][::step], ".", color="tab:red",
                        label="cft of samples")
        axes[1, k].set_title(f"${pair.F_tex}$", fontsize=9)
        axes[0, k].set_xlabel("x")
        axes[1, k].set_xlabel("u")
    axes[1, 0].legend(fontsize=8)
    return fig


def impulse_pairs(n: int = 256, dx: float = 0.25):
    """The pairs with impulses (delta, comb, cos, sin) as the DFT sees them: the samples, and
    the transform's impulse weights (value x du) as stems.

    Ballard & Brown §2.2.4, Table 2.2 and its lost continuation (reconstructed).
    """
    n = v.integer(n, "n", min=32)
    dx = v.positive(dx, "dx")
    x = fourier.grid(n, dx)
    period = n * dx
    u0 = round(fourier_tables.U0 * period) / period
    m = int(round(fourier_tables.X0 / dx))
    signals = {
        "impulse": np.where(np.arange(n) == n // 2, 1 / dx, 0.0),
        "comb": np.where((np.arange(n) - n // 2) % m == 0, 1 / dx, 0.0),
        "cos": np.cos(2 * np.pi * u0 * x),
        "sin": np.sin(2 * np.pi * u0 * x),
    }
    fig, axes = subplots(2, 4, size=(12, 5), squeeze=False)
    for k, (name, f) in enumerate(signals.items()):
        pair = fourier_tables.PAIRS[name]
        u, F = fourier.cft(f, dx)
        du = u[1] - u[0]
        axes[0, k].plot(x, f, color="k", lw=0.8)
        axes[0, k].set_title(f"${pair.f_tex}$", fontsize=9)
        part = (F.imag if name == "sin" else F.real) * du
        axes[1, k].axhline(0, color="0.6", lw=0.8)
        if name == "impulse":
            axes[1, k].plot(u, F.real, color="tab:blue")
            axes[1, k].set_ylim(0, 1.2)
        else:
            spikes = np.abs(part) > 1e-9
            axes[1, k].stem(u[spikes], part[spikes], basefmt=" ")
        axes[1, k].set_title(f"${pair.F_tex}$" + ("" if pair.status == "printed"
                                                  else " (reconstructed)"), fontsize=9)
        axes[1, k].set_xlim(-1.2, 1.2)
        axes[1, k].set_xlabel("u")
    axes[1, 0].set_ylabel("F(u)")
    axes[1, 1].set_ylabel("impulse weight (F du)")
    return fig


def spectra(images, titles=None, ncols=3):
    """Images above their log power spectra log(1 + |F|^2), DC at the centre (Fig. 2.5).

    Ballard & Brown §2.2.4, Fig. 2.5.
    """
    from . import images as show
    imgs = [v.as_image(im, f"images[{k}]") for k, im in enumerate(images)]
    specs = [fourier_filters.power_spectrum(im) for im in imgs]
    titles = list(titles) if titles is not None else [f"({chr(97 + k)})" for k in range(len(imgs))]
    spec_titles = [f"log(1 + |F|²) of {t[:3]}" if t.startswith("(") else f"log(1 + |F|²): {t}"
                   for t in titles]
    fig = show(imgs + specs, titles + spec_titles, ncols=ncols)
    for ax in fig.axes[len(imgs):2 * len(imgs)]:
        ax.images[0].set_cmap("magma")
    return fig


def transfer_functions(cutoff: float = 0.1, k: float = 3.0, order: int = 2):
    """Radial profiles of the low-pass kinds and of the high-emphasis filter 1 + k (1 - H_low).

    Ballard & Brown §2.2.4, Fig. 2.5.
    """
    rho = fourier_filters.radial_frequency((1, 512))[0, :257]
    fig, ax = subplots(size=(5.5, 3.6))
    for kind in fourier_filters.KINDS:
        h = fourier_filters.transfer_function((1, 512), cutoff, kind, order)[0, :257]
        ax.plot(rho, h, label=f"low-pass, {kind}")
    g = fourier_filters.transfer_function((1, 512), cutoff, "gaussian")[0, :257]
    ax.plot(rho, 1 + k * (1 - g), "k--", label=f"high emphasis, k = {k:g}")
    ax.axvline(cutoff, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("rho (cycles/pixel)")
    ax.set_ylabel("H(rho)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig

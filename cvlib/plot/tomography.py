"""Figures for §2.3.3: projection geometry, the Fourier slice theorem, the convolution filter.

Image coordinates as in :mod:`cvlib.tomography`: x = col - N//2 (right), y = N//2 - row (up).

Ballard & Brown §2.3.3, Figs. 2.28-2.30.
"""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import tomography
from . import subplots

__all__ = ["projection_geometry", "fourier_slice", "convolution_filter"]


def _to_rc(x, y, c):
    return c + np.asarray(x), c - np.asarray(y)      # plotting coords (col, row)


def projection_geometry(img, theta_deg: float = 30.0, ray_s: float = 20.0):
    """Fig. 2.28: the source line AA' and the detector line BB' on either side of the object,
    perpendicular to the rays at angle theta; one ray AB; and the projection g_theta(s) drawn
    along BB'.

    Ballard & Brown §2.3.3, Fig. 2.28.
    """
    f = v.as_image(img, "img")
    th = np.deg2rad(v.number(theta_deg, "theta_deg"))
    s0 = v.number(ray_s, "ray_s")
    n = f.shape[0]
    c = n // 2
    g = tomography.radon(f, [np.rad2deg(th)])[:, 0]
    e_s = np.array([np.cos(th), np.sin(th)])          # along the detector
    e_t = np.array([-np.sin(th), np.cos(th)])         # along the rays
    R = 0.75 * n
    fig, ax = subplots(size=(5.5, 5.5))
    ax.imshow(f, cmap="gray", extent=(-0.5, n - 0.5, n - 0.5, -0.5))
    s = np.arange(n) - c
    for side, name in ((-1, "A"), (1, "B")):
        ends = np.array([side * R * e_t + k * 0.5 * n * e_s for k in (-1, 1)])
        ax.plot(*_to_rc(ends[:, 0], ends[:, 1], c), color="tab:blue" if side < 0 else "tab:green",
                lw=2)
        ax.text(*_to_rc(*(ends[0] - 8 * e_s), c), name, fontsize=10)
        ax.text(*_to_rc(*(ends[1] + 8 * e_s), c), name + "'", fontsize=10)
    ray = np.array([s0 * e_s - R * e_t, s0 * e_s + R * e_t])
    ax.plot(*_to_rc(ray[:, 0], ray[:, 1], c), color="tab:red", lw=1)
    prof = (s[:, None] * e_s + (R + 3) * e_t + (g / max(g.max(), 1e-12) * 0.2 * n)[:, None] * e_t)
    ax.plot(*_to_rc(prof[:, 0], prof[:, 1], c), color="tab:orange", lw=1.5)
    ax.set_xlim(-0.5 * n, 1.5 * n)
    ax.set_ylim(1.5 * n, -0.5 * n)
    ax.set_title(f"projection at theta = {np.rad2deg(th):.0f} deg: ray sums along AB")
    ax.set_axis_off()
    return fig


def fourier_slice(img, theta_deg: float = 30.0):
    """Fig. 2.29: (a) the object with the projection axis x' at angle theta; (b) the log
    magnitude of its 2-D transform with the corresponding radial line; (c) the transform of the
    projection against the 2-D transform sampled along that line.

    Ballard & Brown §2.3.3, Eqs. (2.47)-(2.51), Fig. 2.29.
    """
    f = v.as_image(img, "img")
    th_deg = v.number(theta_deg, "theta_deg")
    th = np.deg2rad(th_deg)
    n = f.shape[0]
    c = n // 2
    omega, a, b = tomography.fourier_slice(f, th_deg)
    fig, (p, q, r) = subplots(1, 3, size=(13, 4.2))
    p.imshow(f, cmap="gray")
    t = np.array([-0.45 * n, 0.45 * n])
    p.plot(*_to_rc(t * np.cos(th), t * np.sin(th), c), color="tab:red", lw=1.5)
    p.text(*_to_rc(0.47 * n * np.cos(th), 0.47 * n * np.sin(th), c), "x'", color="tab:red")
    p.set_title(f"(a) projection axis x' at {th_deg:.0f} deg")
    p.set_axis_off()
    F = np.fft.fftshift(np.abs(np.fft.fft2(np.fft.ifftshift(f))))
    q.imshow(np.log1p(F), cmap="magma", extent=(-0.5, 0.5, -0.5, 0.5))   # v up
    q.plot(0.5 * np.array([-1, 1]) * np.cos(th), 0.5 * np.array([-1, 1]) * np.sin(th),
           color="cyan", lw=1)
    q.set_xlabel("u")
    q.set_ylabel("v")
    q.set_title("(b) log |F(u, v)| and the line at theta")
    keep = np.abs(omega) <= 0.25
    r.plot(omega[keep], np.abs(a[keep]), color="k", lw=2, alpha=0.5, label="|FT of projection|")
    r.plot(omega[keep], np.abs(b[keep]), "--", color="tab:red", lw=1, label="|F| along the line")
    r.set_yscale("log")
    r.set_xlabel("omega (cycles/pixel)")
    r.legend(fontsize=8)
    r.set_title("(c) the slice theorem")
    return fig


def convolution_filter(omega_m: float = 0.5, n_taps: int = 8):
    """Fig. 2.30: the filter |omega| inside the band and the book's extension, a constant minus
    a triangle; below, its spatial kernel w_m delta(x) - w_m^2 sinc^2(w_m x) with the sampled
    (Ram-Lak) taps.

    Ballard & Brown §2.3.3, Eqs. (2.52)-(2.55), Fig. 2.30.
    """
    wm = v.positive(omega_m, "omega_m")
    n_taps = v.integer(n_taps, "n_taps", min=1)
    w = np.linspace(-3 * wm, 3 * wm, 1201)
    fig, (a, b) = subplots(2, 1, size=(7, 6))
    a.plot(w, np.abs(w), color="0.6", ls="--", label="|omega| (needed only in the band)")
    a.plot(w, tomography.book_filter(w, wm), color="k", label="H = w_m - w_m Lambda(omega / w_m)")
    a.axvspan(-wm, wm, color="tab:blue", alpha=0.1)
    a.set_xlabel("omega")
    a.legend(fontsize=8)
    a.set_title("filter: a constant minus a triangular peak")
    tau = 1 / (2 * wm)
    x = np.linspace(-n_taps * tau, n_taps * tau, 801)
    b.plot(x, -wm ** 2 * np.sinc(wm * x) ** 2, color="k", label="-w_m^2 sinc^2(w_m x)  (+ w_m delta(x))")
    k = np.arange(-n_taps, n_taps + 1)
    b.stem(k * tau, tomography.book_filter_kernel(n_taps, tau), basefmt=" ",
           label="taps at spacing tau = 1/(2 w_m): Ram-Lak")
    b.set_xlabel("x")
    b.legend(fontsize=8)
    b.set_title("kernel h(x)")
    return fig

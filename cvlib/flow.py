"""Optical flow (§3.6): brightness constancy, normal flow, Horn-Schunck and its multiframe form.

Conventions
-----------
Flow ``(u, v)`` is the (column, row) velocity in pixels per frame: content at ``(x, y)`` in
frame t is at ``(x + u, y + v)`` in frame t + 1 (x = column, y = row, down). Intensities are not
rescaled; the smoothness weight ``lam`` is in intensity units (the defaults assume images in
[0, 1]; multiply lam by 255 for 0-255 data).

With the Horn-Schunck derivative estimates (``derivatives="hs"``, the default) every quantity
sits at the centre of a 2 x 2 x 2 cube of samples, ``(row + 1/2, col + 1/2, t + 1/2)``, and the
output is one pixel smaller in each direction, ``(H - 1, W - 1)``.

Compare: ``skimage.registration.optical_flow_tvl1 / optical_flow_ilk(f0, f1)`` return
``(v, u)`` (row first) with the same sign (``f1(x + flow) ~ f0(x)``).
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from . import _validate as v

__all__ = ["derivatives", "normal_flow", "horn_schunck", "horn_schunck_multiframe",
           "angular_error", "endpoint_error", "AVERAGING_KERNELS"]

#: The local-mean kernels for u_av, v_av: Horn & Schunck's 3 x 3 weights, or the 4-neighbour mean.
AVERAGING_KERNELS = {
    "hs": np.array([[1 / 12, 1 / 6, 1 / 12], [1 / 6, 0.0, 1 / 6], [1 / 12, 1 / 6, 1 / 12]]),
    "four": np.array([[0.0, 0.25, 0.0], [0.25, 0.0, 0.25], [0.0, 0.25, 0.0]]),
}


def _pair(f0, f1):
    f0 = v.as_image(f0, "f0", min_shape=(2, 2))
    f1 = v.as_image(f1, "f1", min_shape=(2, 2))
    v.same_shape(("f0", f0), ("f1", f1))
    return f0, f1


def _derivatives(f0, f1, method):
    if method == "hs":
        cube = np.stack([f0, f1])                       # [t, row, col]
        dx = np.diff(cube, axis=2)                      # along columns
        dy = np.diff(cube, axis=1)                      # along rows
        fx = dx[:, :-1, :] + dx[:, 1:, :]
        fy = dy[:, :, :-1] + dy[:, :, 1:]
        dt = f1 - f0
        ft = dt[:-1, :-1] + dt[:-1, 1:] + dt[1:, :-1] + dt[1:, 1:]
        return fx.sum(0) / 4.0, fy.sum(0) / 4.0, ft / 4.0
    fx = (np.gradient(f0, axis=1) + np.gradient(f1, axis=1)) / 2.0
    fy = (np.gradient(f0, axis=0) + np.gradient(f1, axis=0)) / 2.0
    return fx, fy, f1 - f0


def derivatives(f0, f1, method: str = "hs"):
    """Space and time derivatives ``(f_x, f_y, f_t)`` of a frame pair.

    Ballard & Brown §3.6.1, Eq. 3.53-3.56 (the measurable partial derivatives).

    Parameters
    ----------
    f0, f1 : (H, W) array_like
        Consecutive frames.
    method : {"hs", "central"}
        ``"hs"``: Horn & Schunck's estimates, each the mean of the four first differences
        along one axis of the 2 x 2 x 2 cube of samples; output ``(H - 1, W - 1)`` at the cube
        centres. ``"central"``: ``np.gradient`` averaged over the two frames and
        ``f_t = f1 - f0``, output ``(H, W)`` (biased low on fine detail: for a sinusoid of
        period P, np.gradient shrinks the slope by ``sin(w)/w``, w = 2 pi / P).

    Returns
    -------
    fx, fy, ft : ndarray

    Examples
    --------
    >>> ramp = np.add.outer(np.zeros(4), 2.0 * np.arange(5))      # f = 2 x
    >>> fx, fy, ft = derivatives(ramp, ramp - 2.0)                # moved right by 1 px
    >>> float(fx[0, 0]), float(fy[0, 0]), float(ft[0, 0])
    (2.0, 0.0, -2.0)
    """
    f0, f1 = _pair(f0, f1)
    method = v.choice(method, "method", ("hs", "central"))
    return _derivatives(f0, f1, method)


def normal_flow(f0, f1, eps: float = 1e-9, method: str = "hs"):
    """The flow component along the brightness gradient: all that one pixel can tell.

    Ballard & Brown §3.6.1, Eq. 3.57, Fig. 3.33 (the aperture problem).

    Parameters
    ----------
    f0, f1 : (H, W) array_like
    eps : float
        Pixels with ``|grad f|^2 <= eps`` get NaN (no gradient, no information).
    method : {"hs", "central"}
        Derivative estimates (see :func:`derivatives`).

    Returns
    -------
    un, vn : ndarray
        The normal-flow vector ``-f_t grad f / |grad f|^2``: its length is the book's
        ``-f_t / |grad f|`` and it points along ``grad f``.

    Notes
    -----
    Eq. 3.57, ``-f_t = grad f . (u, v)``, is one equation in two unknowns: it puts (u, v) on
    a line perpendicular to grad f in velocity space, and fixes only the component along
    grad f. The component along the edge is invisible locally.

    Examples
    --------
    >>> x = np.arange(8.0)
    >>> f0 = np.tile(np.sin(x / 2), (6, 1)); f1 = np.tile(np.sin((x - 0.2) / 2), (6, 1))
    >>> un, vn = normal_flow(f0, f1)
    >>> round(float(np.median(un)), 2), float(np.abs(vn).max())
    (0.2, 0.0)
    """
    f0, f1 = _pair(f0, f1)
    eps = v.positive(eps, "eps", strict=False)
    method = v.choice(method, "method", ("hs", "central"))
    fx, fy, ft = _derivatives(f0, f1, method)
    g2 = fx * fx + fy * fy
    ok = g2 > eps
    scale = np.where(ok, -ft / np.where(ok, g2, 1.0), np.nan)
    return scale * fx, scale * fy


def _hs_gains(fx, fy, lam2):
    """``f_x / D`` and ``f_y / D`` with ``D = lambda^2 + f_x^2 + f_y^2`` (Eq. 3.61-3.62): fixed
    for a frame pair, so computed once rather than in every sweep."""
    D = lam2 + fx * fx + fy * fy
    return fx / D, fy / D


def _hs_update(u, v_, fx, fy, ft, gains, kernel):
    """One Horn-Schunck (Jacobi) sweep: Eq. 3.61-3.62."""
    ua = ndi.correlate(u, kernel, mode="nearest")
    va = ndi.correlate(v_, kernel, mode="nearest")
    P = fx * ua + fy * va + ft
    return ua - gains[0] * P, va - gains[1] * P


def _hs_args(lam, avg, derivatives_):
    lam = v.positive(lam, "lam")
    avg = v.choice(avg, "avg", tuple(AVERAGING_KERNELS))
    derivatives_ = v.choice(derivatives_, "derivatives", ("hs", "central"))
    return lam, AVERAGING_KERNELS[avg], derivatives_


def horn_schunck(f0, f1, lam: float = 0.1, n_iter: int = 200, tol=None, avg: str = "hs",
                 derivatives: str = "hs", init=None):
    """Horn & Schunck's smooth optical flow between two frames: Algorithm 3.4.

    Ballard & Brown §3.6.2, Algorithm 3.4, Eq. 3.58-3.62 [Horn and Schunck 1980].

    Parameters
    ----------
    f0, f1 : (H, W) array_like
        Consecutive frames.
    lam : float
        Smoothness weight lambda (> 0), in intensity units.
    n_iter : int
        Number of sweeps.
    tol : float, optional
        Stop early when no flow component changes by more than `tol` in a sweep.
    avg : {"hs", "four"}
        Local-mean kernel for u_av and v_av (:data:`AVERAGING_KERNELS`).
    derivatives : {"hs", "central"}
        Derivative estimates (:func:`derivatives`); "hs" gives ``(H - 1, W - 1)`` outputs.
    init : (u0, v0), optional
        Starting flow (default zeros), shaped like the derivatives.

    Returns
    -------
    u, v : ndarray
        Column and row velocity (pixels per frame).

    Notes
    -----
    Steps: estimate f_x, f_y, f_t once; start from u = v = 0; then repeatedly, at every pixel
    at once,

        u <- u_av - f_x P / D,   v <- v_av - f_y P / D,
        P = f_x u_av + f_y v_av + f_t,   D = lambda^2 + f_x^2 + f_y^2   (Eq. 3.61-3.62).

    D does not change from sweep to sweep, so ``f_x / D`` and ``f_y / D`` are computed once
    (a quarter of the time of 200 sweeps, measured in bench/).

    Departures from the print: Eq. 3.58's smoothness term is a squared Laplacian; Horn &
    Schunck minimise the squared gradient ``|grad u|^2 + |grad v|^2`` over the whole image,
    whose Euler-Lagrange equations give exactly Eq. 3.59-3.60 with ``grad^2 u ~ k (u_av - u)``
    (the book's "write grad^2 u as u - u_av" loses the sign and the factor k = 3 of the HS
    kernel, both absorbed into lambda^2). The book calls the iteration Gauss-Seidel; as
    written (new values from old averages) it is Jacobi, which is what runs here. Borders
    replicate (``mode="nearest"``).

    Examples
    --------
    >>> from cvlib.data.moving_patterns import translating_pattern
    >>> frames = translating_pattern((40, 40), 2, velocity=(0.3, 0.2))
    >>> u, v = horn_schunck(frames[0], frames[1], n_iter=300)
    >>> round(float(u[5:-5, 5:-5].mean()), 2), round(float(v[5:-5, 5:-5].mean()), 2)
    (0.3, 0.2)
    """
    f0, f1 = _pair(f0, f1)
    lam, kernel, method = _hs_args(lam, avg, derivatives)
    n_iter = v.integer(n_iter, "n_iter", min=0)
    tol = None if tol is None else v.positive(tol, "tol")
    # Step 0: the derivatives f_x, f_y, f_t of the pair, and the starting flow
    fx, fy, ft = _derivatives(f0, f1, method)
    if init is None:
        u, v_ = np.zeros_like(fx), np.zeros_like(fx)
    else:
        u0, v0 = init
        u = v.as_float_array(u0, "init[0]", shape=fx.shape).copy()
        v_ = v.as_float_array(v0, "init[1]", shape=fx.shape).copy()
    # Steps 1-2: u, v from their neighbourhood means and the brightness constraint, repeated
    gains = _hs_gains(fx, fy, lam * lam)
    for _ in range(n_iter):
        u_old, v_old = u, v_
        u, v_ = _hs_update(u, v_, fx, fy, ft, gains, kernel)
        if tol is not None and max(np.abs(u - u_old).max(), np.abs(v_ - v_old).max()) < tol:
            break
    return u, v_


def horn_schunck_multiframe(frames, lam: float = 0.1, iters_per_frame: int = 1,
                            avg: str = "hs", derivatives: str = "hs",
                            return_all: bool = False):
    """Multiframe optical flow: a Horn-Schunck sweep per new frame, carried along: Algorithm 3.5.

    Ballard & Brown §3.6.2, Algorithm 3.5, Fig. 3.34.

    Parameters
    ----------
    frames : (T, H, W) array_like
        The sequence (T >= 2).
    lam, avg, derivatives
        As in :func:`horn_schunck`.
    iters_per_frame : int
        Sweeps per frame pair (the book: 1).
    return_all : bool
        Return the flow after every frame, ``(T - 1, ...)`` stacks, instead of the last one.

    Returns
    -------
    u, v : ndarray
        The flow after the last frame (or all of them).

    Notes
    -----
    Steps: start from u = v = 0 ("initialize all u(x, y, 0)": the book gives no values); for
    t = 1 ... T - 1, compute f_x, f_y, f_t from frames t - 1 and t and apply Eq. 3.61-3.62
    with u_av, v_av taken from the flow of the previous time step. The derivatives, and so P
    and D, change with t although the book does not index them. Over a sequence the sweeps
    accumulate, each on fresh data: for a steady motion, 32 frames give a better flow than 32
    sweeps on one pair.

    Examples
    --------
    >>> from cvlib.data.moving_patterns import translating_pattern
    >>> frames = translating_pattern((40, 40), 32, velocity=(0.3, 0.2))
    >>> u, v = horn_schunck_multiframe(frames)
    >>> round(float(u[5:-5, 5:-5].mean()), 2), round(float(v[5:-5, 5:-5].mean()), 2)
    (0.28, 0.19)
    """
    seq = v.as_float_array(frames, "frames", ndim=3, min_shape=(2, 2, 2))
    lam, kernel, method = _hs_args(lam, avg, derivatives)
    iters = v.integer(iters_per_frame, "iters_per_frame", min=1)
    v.boolean(return_all, "return_all")
    # Step 0: no flow yet; then, frame by frame, a few updates from the previous estimate
    u = v_ = None
    us, vs = [], []
    for t in range(1, len(seq)):
        fx, fy, ft = _derivatives(seq[t - 1], seq[t], method)
        if u is None:
            u, v_ = np.zeros_like(fx), np.zeros_like(fx)
        gains = _hs_gains(fx, fy, lam * lam)
        for _ in range(iters):
            u, v_ = _hs_update(u, v_, fx, fy, ft, gains, kernel)
        if return_all:
            us.append(u)
            vs.append(v_)
    if return_all:
        return np.stack(us), np.stack(vs)
    return u, v_


def _flows(u, v_, ut, vt):
    arrs = [v.as_float_array(a, n, ndim=None) for a, n in
            ((u, "u"), (v_, "v"), (ut, "u_true"), (vt, "v_true"))]
    v.same_shape(*zip(("u", "v", "u_true", "v_true"), arrs))
    return arrs


def angular_error(u, v_, u_true, v_true):
    """Angle between ``(u, v, 1)`` and ``(u_true, v_true, 1)`` in degrees (Barron et al.).

    Ballard & Brown §3.6.2 (accuracy of Algorithms 3.4-3.5; the standard flow error measure).

    Examples
    --------
    >>> round(float(angular_error(1.0, 0.0, 0.0, 0.0)), 9)
    45.0
    """
    u, v_, ut, vt = _flows(u, v_, u_true, v_true)
    num = u * ut + v_ * vt + 1.0
    den = np.sqrt((u * u + v_ * v_ + 1.0) * (ut * ut + vt * vt + 1.0))
    return np.degrees(np.arccos(np.clip(num / den, -1.0, 1.0)))


def endpoint_error(u, v_, u_true, v_true):
    """Length of the flow error vector, ``|(u, v) - (u_true, v_true)|`` (pixels per frame).

    Ballard & Brown §3.6.2.

    Examples
    --------
    >>> float(endpoint_error(3.0, 4.0, 0.0, 0.0))
    5.0
    """
    u, v_, ut, vt = _flows(u, v_, u_true, v_true)
    return np.hypot(u - ut, v_ - vt)

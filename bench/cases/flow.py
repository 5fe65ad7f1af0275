"""Optical flow (Ballard & Brown §3.6): Horn-Schunck (Algorithm 3.4) against scikit-image's
Lucas-Kanade (optical_flow_ilk) and TV-L1 (optical_flow_tvl1) on the same frame pair.

The methods differ, so agreement is not expected to be exact; each answer is also scored
against the true flow (a real texture photograph moved by an exact sub-pixel Fourier shift).
"""
import numpy as np

from bench.cases._images import gray
from bench.harness import Case, mean_epe

VELOCITY = (0.6, 0.3)       # (u, v): columns and rows per frame
MARGIN = 16                 # the Fourier shift wraps around: score the interior only


def _pair(n):
    from cvlib.data.moving_patterns import _fourier_shift
    from scipy import ndimage as ndi
    f0 = ndi.gaussian_filter(gray("gravel", n, top=1.0), 1.0)
    u, v = VELOCITY
    return f0, _fourier_shift(f0, v, u)


def _crop(flow):
    u, v = flow
    m = MARGIN
    return u[m:-m, m:-m], v[m:-m, m:-m]


def _same_grid(flow):
    """Horn-Schunck's flow sits at the centres of 2 x 2 cubes, (H - 1, W - 1): drop the last row
    and column of a full-size flow to compare on (nearly) the same grid."""
    u, v = flow
    return u[:-1, :-1], v[:-1, :-1]


def _cvlib_hs(frames):
    from cvlib.flow import horn_schunck
    return horn_schunck(*frames)                 # lam = 0.1, 200 sweeps: the book's defaults


def _ilk(frames):
    from skimage.registration import optical_flow_ilk
    v, u = optical_flow_ilk(*frames)
    return _same_grid((u, v))


def _tvl1(frames):
    from skimage.registration import optical_flow_tvl1
    v, u = optical_flow_tvl1(*frames)
    return _same_grid((u, v))


def _agree(a, b):
    return mean_epe(_crop(a), _crop(b))


def _error(flow, frames):
    u, v = _crop(flow)
    return float(np.mean(np.hypot(u - VELOCITY[0], v - VELOCITY[1])))


common = dict(agree=_agree, metric="mean EPE between them (px)", error=_error,
              error_metric="mean EPE vs truth (px)", chapter="3", smoke_size=48)
CASES = [
    Case("flow.horn_schunck", "skimage.registration.optical_flow_ilk", _pair, _cvlib_hs, _ilk,
         tolerance=0.1, note="different methods: Lucas-Kanade (7 px window, 10 warps)",
         plan="200 Jacobi sweeps, each two 3 x 3 correlations and five array operations (f_x/D, "
              "f_y/D are computed once); about 1.3-2x Lucas-Kanade depending on the load, with "
              "a similar error. The sweep count is the book's; tol= stops earlier.", **common),
    Case("flow.horn_schunck (vs TV-L1)", "skimage.registration.optical_flow_tvl1", _pair,
         _cvlib_hs, _tvl1, tolerance=0.1, note="different methods: TV-L1 with warping",
         **common),
]

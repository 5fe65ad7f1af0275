"""Chow-Kaneko's per-subimage fits for many subimages at once (§5.3).

:func:`cvlib.threshold.chow_kaneko` fits two normals to the histogram of every subimage; with
small, overlapping subimages that is thousands of fits, each a few milliseconds of Python
overhead around a 64-bin histogram. :func:`tile_thresholds` does the same steps on a stack of
subimages, one row each, with the arithmetic of the one-subimage functions (the binning of
``np.histogram``, the iterated 3-bin mean of :func:`~cvlib.threshold.valley`, the EM of
:func:`~cvlib.threshold.fit_two_gaussians` with its per-fit stopping rule, the crossing and the
bimodality test of :func:`~cvlib.threshold.gaussian_mixture_threshold`), so it gives the same
thresholds and decisions (tests/test_threshold.py compares it with
``gaussian_mixture_threshold`` called per subimage). Measured on the page of ch. 5
(191 x 384, 32² subimages at overlap 0.75: 945 fits): 3.6 s one by one, 0.15 s here.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi

from .. import _validate as v
from .mixture import _crossing, _normal
from .valleys import _otsu_of_counts


def _histograms(tiles: np.ndarray, nbins: int):
    """(counts, centers), each (K, nbins): ``np.histogram(row, nbins, (min, max))`` for each
    row of `tiles` (K, P); no row may be constant."""
    lo, hi = tiles.min(1), tiles.max(1)
    edges = np.linspace(lo, hi, nbins + 1, axis=1)                  # np.histogram's edges
    idx = ((tiles - lo[:, None]) / (hi - lo)[:, None] * nbins).astype(np.intp)
    idx[idx == nbins] -= 1
    rows = np.arange(len(tiles))[:, None]
    idx[tiles < edges[rows, idx]] -= 1                              # and its 1-ULP corrections
    idx[(tiles >= edges[rows, idx + 1]) & (idx != nbins - 1)] += 1
    counts = np.bincount((idx + rows * nbins).ravel(), minlength=len(tiles) * nbins)
    return counts.reshape(len(tiles), nbins).astype(np.float64), (edges[:, :-1] + edges[:, 1:]) / 2


def _maxima(h: np.ndarray) -> np.ndarray:
    """(K, B-1) bool: the local maxima of each row as ``valleys._local_maxima`` finds them (a
    plateau once, at its last bin): a falling step whose last non-flat step before rose."""
    d = np.sign(np.diff(h, axis=1))
    d1 = np.concatenate([np.ones((len(h), 1)), d], axis=1)          # rising before bin 0
    last = np.maximum.accumulate(np.where(d1 != 0, np.arange(d1.shape[1]), 0), axis=1)
    return (d == -1) & (np.take_along_axis(d1, last, axis=1)[:, :-1] == 1)


def _splits(h: np.ndarray, x: np.ndarray, max_iter: int = 10000) -> np.ndarray:
    """Per row, the initial split of ``fit_two_gaussians``: the valley after iterated 3-bin
    means (``valleys._valley_of_counts``), Otsu's threshold where there is none."""
    s = h.copy()
    active = np.ones(len(h), bool)
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if not len(idx):
            break
        s[idx] = ndi.uniform_filter1d(s[idx], 3, axis=1, mode="reflect")
        active[idx[_maxima(s[idx]).sum(1) < 3]] = False
    peaks = _maxima(s)
    split = np.empty(len(h))
    for k in range(len(h)):
        at = np.flatnonzero(peaks[k])
        if active[k] or len(at) != 2:                               # no valley: Otsu
            split[k] = _otsu_of_counts(h[k], x[k])
        else:
            split[k] = x[k, at[0] + np.argmin(s[k, at[0]:at[1] + 1])]
        if not 0 < h[k][x[k] <= split[k]].sum() < h[k].sum():       # an empty class: median
            t = float(x[k][np.searchsorted(np.cumsum(h[k]), h[k].sum() / 2)])
            split[k] = t if h[k][x[k] <= t].sum() < h[k].sum() else \
                float(x[k][x[k] < t].max(initial=x[k][0]))
    return split


def _em(h, x, split, n_iter: int, tol: float):
    """``fit_two_gaussians`` on every row: pi, mu, sigma (K, 2), mu ascending."""
    floor = 0.1 * np.median(np.diff(x, axis=1), axis=1)
    total = h.sum(1)
    side = np.stack([x <= split[:, None], x > split[:, None]], axis=1)     # (K, 2, B)
    w = h[:, None, :] * side
    ws = w.sum(2)
    pi = ws / total[:, None]
    mu = (w * x[:, None, :]).sum(2) / np.maximum(ws, 1e-300)
    sigma = np.maximum(np.sqrt((w * (x[:, None, :] - mu[..., None]) ** 2).sum(2)
                               / np.maximum(ws, 1e-300)), floor[:, None])
    out = [pi, mu, sigma]
    rows = np.arange(len(h))                    # the fits still running, compacted
    hh, xx, fl, tot = h[:, None, :], x[:, None, :], floor[:, None], total
    last = np.full(len(h), -np.inf)
    for _ in range(n_iter):
        dens = pi[..., None] * _normal(xx, mu[..., None], sigma[..., None])
        mix = np.maximum(dens.sum(1), 1e-300)[:, None, :]
        loglik = (hh * np.log(mix)).sum(2)[:, 0] / tot
        resp = dens / mix * hh                                                  # E-step
        nk = np.maximum(resp.sum(2), 1e-300)                                    # M-step
        pi = nk / tot[:, None]
        mu = (resp * xx).sum(2) / nk
        sigma = np.maximum(np.sqrt((resp * (xx - mu[..., None]) ** 2).sum(2) / nk), fl)
        done = np.abs(loglik - last) <= tol * np.abs(loglik)
        last = loglik
        if _ == n_iter - 1:
            done[:] = True                      # out of iterations: keep where it is
        if done.any():
            for o, p in zip(out, (pi, mu, sigma)):
                o[rows[done]] = p[done]
            keep = ~done
            rows, pi, mu, sigma, last = rows[keep], pi[keep], mu[keep], sigma[keep], last[keep]
            hh, xx, fl, tot = hh[keep], xx[keep], fl[keep], tot[keep]
            if not len(rows):
                break
    pi, mu, sigma = out
    order = np.argsort(mu, axis=1)
    return tuple(np.take_along_axis(p, order, axis=1) for p in (pi, mu, sigma))


def tile_thresholds(tiles, nbins: int, *, sep: float = 1.0, min_weight: float = 0.05,
                    valley_ratio: float = 0.8, n_iter: int = 200, tol: float = 1e-8):
    """``gaussian_mixture_threshold(tile, nbins)`` for each row of `tiles` (K, P), none
    constant: the thresholds t (K,) and the bimodality decisions (K,) bool."""
    sep = v.positive(sep, "sep", strict=False)          # as gaussian_mixture_threshold
    min_weight = v.in_range(min_weight, "min_weight", 0, 0.5)
    valley_ratio = v.positive(valley_ratio, "valley_ratio")
    n_iter = v.integer(n_iter, "n_iter", min=1)
    tol = v.positive(tol, "tol")
    h, x = _histograms(np.asarray(tiles, float), nbins)
    pi, mu, sigma = _em(h, x, _splits(h, x), n_iter, tol)

    def mixture(z):                             # (K, Z) densities of each row's mixture
        return (pi[:, :, None] * _normal(z[:, None, :], mu[:, :, None],
                                         sigma[:, :, None])).sum(1)
    cross = [_crossing(p, m, s) for p, m, s in zip(pi, mu, sigma)]
    t = np.array([np.nan if c is None else c for c in cross])
    none = np.flatnonzero(np.isnan(t))
    if len(none):                               # no crossing: the mixture's minimum
        grid = np.linspace(mu[none, 0], mu[none, 1], 513, axis=1)
        dens = (pi[none, :, None] * _normal(grid[:, None, :], mu[none, :, None],
                                            sigma[none, :, None])).sum(1)
        t[none] = grid[np.arange(len(none)), np.argmin(dens, axis=1)]
    at = mixture(np.stack([t, mu[:, 0], mu[:, 1]], axis=1))
    ratio = at[:, 0] / np.maximum(np.minimum(at[:, 1], at[:, 2]), 1e-300)
    measured = (mu[:, 1] - mu[:, 0]) / (sigma[:, 0] + sigma[:, 1])
    ok = ((measured >= sep) & (pi.min(1) >= min_weight) & (ratio <= valley_ratio)
          & ~np.isnan(np.array(cross, float)))
    return t, ok

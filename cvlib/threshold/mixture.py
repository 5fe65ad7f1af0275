"""Two normal densities fitted to a histogram, and the threshold where they cross (§5.3)."""
from __future__ import annotations

import numpy as np

from .. import _validate as v
from .valleys import _counts, _otsu_of_counts, _valley_of_counts

__all__ = ["fit_two_gaussians", "gaussian_mixture_threshold"]


def _normal(x, mu, sigma):
    return np.exp(-0.5 * ((x - mu) / sigma) ** 2) / (np.sqrt(2 * np.pi) * sigma)


def fit_two_gaussians(hist, bin_centers, *, n_iter: int = 200, tol: float = 1e-8,
                      split: float | None = None) -> dict:
    """Fit pi1 N(mu1, s1^2) + pi2 N(mu2, s2^2) to a histogram by expectation-maximisation.

    Ballard & Brown §5.3 (the two-normal model of [Chow and Kaneko 1972], Fig. 5.2).

    Parameters
    ----------
    hist, bin_centers : (B,) arrays
        Counts and the grey level of each bin.
    n_iter, tol
        At most `n_iter` EM steps; stop when the log-likelihood gains less than `tol`
        (relative).
    split : float, optional
        Grey level that splits the initial two classes (default: the :func:`valley` of the
        histogram, or Otsu's threshold when it has no valley).

    Returns
    -------
    dict
        ``pi``, ``mu``, ``sigma`` (arrays of 2, mu ascending) and ``loglik`` (per count).

    Notes
    -----
    Each count is a sample at its bin centre. E-step: responsibilities of the two components
    per bin; M-step: weighted proportions, means and standard deviations (floored at a tenth of
    a bin so a one-bin class cannot collapse).

    Examples
    --------
    >>> x = np.arange(256.0)
    >>> h = np.round(4000 * _normal(x, 80, 12) + 6000 * _normal(x, 160, 20))
    >>> np.round(fit_two_gaussians(h, x)["mu"], 1)
    array([ 80., 160.])
    """
    h = v.as_float_array(hist, "hist", ndim=1)
    x = v.as_float_array(bin_centers, "bin_centers", ndim=1)
    v.same_shape(("hist", h), ("bin_centers", x))
    if np.any(h < 0) or h.sum() <= 0:
        raise ValueError("`hist` must hold non-negative counts with a positive total")
    if np.count_nonzero(h) < 2:
        raise ValueError("`hist` must have at least two non-empty bins to fit two normals")
    n_iter = v.integer(n_iter, "n_iter", min=1)
    tol = v.positive(tol, "tol")
    floor = 0.1 * (np.median(np.diff(x)) if len(x) > 1 else 1.0)
    if split is None:
        try:
            split = _valley_of_counts(h, x)
        except ValueError:   # no valley: fall back to Otsu
            split = _otsu_of_counts(h, x)
    split = v.number(split, "split")
    if not 0 < h[x <= split].sum() < h.sum():          # an empty class: split at the median
        split = float(x[np.searchsorted(np.cumsum(h), h.sum() / 2)])
        split = split if h[x <= split].sum() < h.sum() else float(x[x < split].max(initial=x[0]))
    pi, mu, sigma = np.empty(2), np.empty(2), np.empty(2)
    for k, side in enumerate((x <= split, x > split)):
        w = h * side
        pi[k] = w.sum() / h.sum()
        mu[k] = (w * x).sum() / max(w.sum(), 1e-300)
        sigma[k] = max(np.sqrt((w * (x - mu[k]) ** 2).sum() / max(w.sum(), 1e-300)), floor)
    total, last = h.sum(), -np.inf
    for _ in range(n_iter):
        dens = pi[:, None] * _normal(x[None, :], mu[:, None], sigma[:, None])   # (2, B)
        mix = np.maximum(dens.sum(0), 1e-300)
        loglik = float((h * np.log(mix)).sum() / total)
        resp = dens / mix * h                                                   # E-step
        nk = np.maximum(resp.sum(1), 1e-300)                                    # M-step
        pi = nk / total
        mu = (resp * x).sum(1) / nk
        sigma = np.maximum(np.sqrt((resp * (x - mu[:, None]) ** 2).sum(1) / nk), floor)
        if abs(loglik - last) <= tol * abs(loglik):
            break
        last = loglik
    order = np.argsort(mu)
    return {"pi": pi[order], "mu": mu[order], "sigma": sigma[order], "loglik": loglik}




def _crossing(pi, mu, sigma) -> float | None:
    """Root in [mu1, mu2] of ln pi1 - ln s1 - (t-mu1)^2/2s1^2 = ln pi2 - ln s2 - (t-mu2)^2/2s2^2."""
    (p1, p2), (m1, m2), (s1, s2) = pi, mu, sigma
    a = 1 / (2 * s2 ** 2) - 1 / (2 * s1 ** 2)
    b = m1 / s1 ** 2 - m2 / s2 ** 2
    c = m2 ** 2 / (2 * s2 ** 2) - m1 ** 2 / (2 * s1 ** 2) + np.log(p1 * s2 / (p2 * s1))
    if abs(a) < 1e-12 * (abs(b) + abs(c) + 1e-300):
        roots = [-c / b] if b != 0 else []
    else:
        disc = b * b - 4 * a * c
        roots = [] if disc < 0 else [(-b - np.sqrt(disc)) / (2 * a), (-b + np.sqrt(disc)) / (2 * a)]
    inside = [float(t) for t in roots if m1 <= t <= m2]
    return min(inside, key=lambda t: abs(t - (m1 + m2) / 2)) if inside else None


def gaussian_mixture_threshold(f, nbins: int = 256, *, range=None, sep: float = 1.0,
                               min_weight: float = 0.05, valley_ratio: float = 0.8,
                               **fit_kw):
    """The threshold where two fitted normal densities cross, and whether f is bimodal.

    Ballard & Brown §5.3, Fig. 5.2 ([Chow and Kaneko 1972]).

    Parameters
    ----------
    f : array, or tuple (counts, bin_centers)
        Grey levels or their histogram.
    nbins, range
        The histogram (see :func:`histogram`).
    sep, min_weight, valley_ratio
        The bimodality test (the book gives none): ``|mu2 - mu1| / (s1 + s2) >= sep``,
        ``min(pi) >= min_weight``, and the mixture density at t at most `valley_ratio` times
        the lower of its values at mu1 and mu2.
    **fit_kw
        Passed to :func:`fit_two_gaussians`.

    Returns
    -------
    t : float
        The grey level in [mu1, mu2] where pi1 N(t; mu1, s1) = pi2 N(t; mu2, s2): the
        minimum-error threshold of the fitted model (object f > t).
    params : dict
        The fit, plus ``sep`` and ``valley_ratio`` as measured.
    is_bimodal : bool

    Notes
    -----
    Taking logs of the equal-density condition gives a quadratic in t,
    ln pi1 - ln s1 - (t - mu1)^2 / (2 s1^2) = ln pi2 - ln s2 - (t - mu2)^2 / (2 s2^2),
    linear when s1 = s2; the root between the means is kept. If there is none (one component
    swamps the other) t is the minimum of the mixture density between the means and the
    histogram is not bimodal.

    Examples
    --------
    >>> x = np.arange(256.0)
    >>> h = np.round(4000 * _normal(x, 80, 12) + 6000 * _normal(x, 160, 20))
    >>> t, params, ok = gaussian_mixture_threshold((h, x))
    >>> round(t, 1), ok
    (110.3, True)
    """
    sep = v.positive(sep, "sep", strict=False)
    min_weight = v.in_range(min_weight, "min_weight", 0, 0.5)
    valley_ratio = v.positive(valley_ratio, "valley_ratio")
    h, x = _counts(f, nbins, range)
    params = fit_two_gaussians(h, x, **fit_kw)
    pi, mu, sigma = params["pi"], params["mu"], params["sigma"]
    mixture = lambda t: float(np.sum(pi * _normal(t, mu, sigma)))
    t = _crossing(pi, mu, sigma)
    if t is None:
        grid = np.linspace(mu[0], mu[1], 513)
        t = float(grid[np.argmin([mixture(g) for g in grid])])
    measured_sep = float((mu[1] - mu[0]) / (sigma[0] + sigma[1]))
    ratio = mixture(t) / max(min(mixture(mu[0]), mixture(mu[1])), 1e-300)
    params = dict(params, sep=measured_sep, valley_ratio=float(ratio))
    ok = (measured_sep >= sep and pi.min() >= min_weight and ratio <= valley_ratio
          and _crossing(pi, mu, sigma) is not None)
    return t, params, bool(ok)

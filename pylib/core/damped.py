"""The fit of a damped oscillation, with uncertainties that know the residuals' correlation.

    a(t) = a0 exp(-beta t) cos(omega t + phase) + offset

:func:`fit_damped_oscillation` starts from a guess of the frequency (the periodogram's peak)
and of the decay (a grid search with the linear parameters solved exactly), refines it by
least squares (``scipy.optimize.curve_fit``) and returns a :class:`DampedFit`.  Its errors:

- ``sigma_*_cov``: the covariance of the fit scaled by the residual variance, i.e. as if the
  residuals were independent;
- ``sigma_*``: the same inflated by the square root of the statistical inefficiency
  g = max(1, 2 tau_int) of the residuals (:func:`pylib.core.stats.autocorrelation_time`):
  frames closer than the residuals' correlation time are not independent samples.  A
  misfit of the model (a decay that is not exponential, a second mode) shows up as
  correlated residuals and so as a larger error, not as a false precision.

:func:`oscillation_guess` is the starting point alone (also useful to tell an oscillation
from a monotonic drift: it returns None without two crossings of the median).
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from .stats import autocorrelation_time


def damped_cosine(t, a0, beta, omega, phase, offset):
    """a0 exp(-beta t) cos(omega t + phase) + offset."""
    t = np.asarray(t, dtype=float)
    return a0 * np.exp(-beta * t) * np.cos(omega * t + phase) + offset


@dataclass
class DampedFit:
    """The fitted parameters, their errors (module doc), the residual RMS and correlation."""
    a0: float
    beta: float
    omega: float
    phase: float
    offset: float
    sigma_a0: float
    sigma_beta: float
    sigma_omega: float
    sigma_phase: float
    sigma_offset: float
    sigma_a0_cov: float
    sigma_beta_cov: float
    sigma_omega_cov: float
    rms: float
    tau_int: float          # of the residuals, in samples
    inefficiency: float     # max(1, 2 tau_int)
    n: int
    t0: float               # time origin of the fit (the parameters refer to t - t0)
    cov: np.ndarray

    def __call__(self, t):
        return damped_cosine(np.asarray(t, dtype=float) - self.t0, self.a0, self.beta, self.omega,
                             self.phase, self.offset)

    @property
    def period(self) -> float:
        return 2.0 * math.pi / self.omega

    def as_dict(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "cov"}


def _projected_residual(tt, a, omega: float, beta: float):
    """The residual sum of squares of the best a0, phase and offset at ``omega``, ``beta``
    (linear least squares), and those (p, q, offset): a ~ e^{-beta t}(p cos + q sin) + offset."""
    e = np.exp(-beta * tt)
    basis = np.column_stack([e * np.cos(omega * tt), e * np.sin(omega * tt), np.ones_like(tt)])
    coef, *_ = np.linalg.lstsq(basis, a, rcond=None)
    r = a - basis @ coef
    return float(r @ r), coef


def oscillation_guess(t, a):
    """(omega, beta, offset) to start the fit from; None if ``a`` crosses its median fewer
    than twice (a monotonic drift, no oscillation).  omega: the peak of the periodogram
    (zero-padded), then omega and beta by a grid search of the residual with the amplitude,
    phase and offset solved linearly (robust to noise, unlike zero crossings)."""
    t = np.asarray(t, dtype=float)
    a = np.asarray(a, dtype=float)
    offset = float(np.median(a))
    d = a - offset
    s = np.signbit(d)
    if np.count_nonzero(s[1:] != s[:-1]) < 2:
        return None
    tt = t - t[0]
    span = float(tt[-1])
    if not span > 0:
        return None
    dt = span / (len(t) - 1)
    w_lo, w_hi = math.pi / span, math.pi / dt          # half a period in the window .. Nyquist
    grid = np.linspace(w_lo, w_hi, 16 * len(t))
    power = np.abs(np.exp(-1j * np.outer(grid, tt)) @ (d - d.mean())) ** 2
    w_peak = float(grid[int(np.argmax(power))])
    best = (np.inf, w_peak, 0.0)
    for omega in w_peak * np.linspace(0.7, 1.3, 31):
        for beta in omega * np.linspace(0.0, 0.6, 31):
            rss, _ = _projected_residual(tt, a, omega, beta)
            if rss < best[0]:
                best = (rss, omega, beta)
    _, coef = _projected_residual(tt, a, best[1], best[2])
    return float(best[1]), float(best[2]), float(coef[2])


def fit_damped_oscillation(t, a, t0: float | None = None, guess=None) -> DampedFit:
    """Least-squares fit of a damped cosine to ``a(t)`` (module doc); parameters refer to
    ``t - t0`` (default: the first time).  ``guess``: (omega, beta, offset) to start from.
    ValueError when the series does not oscillate or the fit does not converge."""
    t = np.asarray(t, dtype=float)
    a = np.asarray(a, dtype=float)
    ok = np.isfinite(t) & np.isfinite(a)
    t, a = t[ok], a[ok]
    if len(t) < 8:
        raise ValueError(f"a damped-oscillation fit needs at least 8 samples, got {len(t)}")
    t0 = float(t[0]) if t0 is None else float(t0)
    tt = t - t0
    g = guess or oscillation_guess(tt, a)
    if g is None:
        raise ValueError("the series does not oscillate (fewer than two crossings of its median)")
    omega, beta, offset = g
    # the amplitude and phase for that frequency and decay, by linear least squares
    _, (p, q, offset) = _projected_residual(tt, a, omega, beta)
    a0, phase = math.hypot(p, q), math.atan2(-q, p)
    p0 = [a0, beta, omega, phase, offset]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optimize.OptimizeWarning)
        try:
            popt, pcov = optimize.curve_fit(damped_cosine, tt, a, p0=p0, maxfev=20000)
        except RuntimeError as exc:
            raise ValueError(f"the damped-oscillation fit did not converge: {exc}") from None
    res = a - damped_cosine(tt, *popt)
    exact = float(np.sqrt(np.mean(res ** 2))) <= 1e-10 * float(np.max(np.abs(a - popt[4])))
    if not np.all(np.isfinite(pcov)):
        if not exact:
            raise ValueError("the damped-oscillation fit has no finite covariance (too few periods?)")
        pcov = np.zeros((5, 5))            # a noise-free signal: the fit is exact
    if popt[2] < 0:                       # cos(-w t + p) = cos(w t - p)
        popt[2], popt[3] = -popt[2], -popt[3]
    if popt[0] < 0:                       # the same curve with a positive amplitude
        popt[0], popt[3] = -popt[0], popt[3] + math.pi
    popt[3] = (popt[3] + math.pi) % (2 * math.pi) - math.pi
    tau = autocorrelation_time(res) if len(res) >= 4 and not exact else 0.5
    ineff = max(1.0, 2.0 * tau)
    sig = np.sqrt(np.maximum(np.diag(pcov), 0.0))
    inf = sig * math.sqrt(ineff)
    return DampedFit(float(popt[0]), float(popt[1]), float(popt[2]), float(popt[3]), float(popt[4]),
                     float(inf[0]), float(inf[1]), float(inf[2]), float(inf[3]), float(inf[4]),
                     float(sig[0]), float(sig[1]), float(sig[2]),
                     float(np.sqrt(np.mean(res ** 2))), float(tau), float(ineff), len(t), t0,
                     pcov * ineff)

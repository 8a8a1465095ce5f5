"""Time-averaged velocity profiles between two walls and their parabola fits.

Shared by :mod:`pylib.poiseuille` (flow along x between horizontal walls) and
:mod:`pylib.channel` (gravity flow along -y between vertical plates). The analytic
no-slip profile of a body-force-driven plane channel (thesis Sec. 4.2, Appendix A) is

    u(z) = G / (2 eta) (z - z_lo) (z_hi - z),     G = rho g (force per volume),

whose mean over the width 2r is G r^2 / (3 eta): Eq. 4.2, dp = 3 eta L v / r^2, with
dp / L = G.
"""
from __future__ import annotations

import math

import numpy as np

from . import io
from .analysis import DumpAnalysis, converged_mean


def binned_profile(z, u, z_lo: float, z_hi: float, nbins: int):
    """Mean, standard error and count of ``u`` in ``nbins`` bins of ``z`` over [z_lo, z_hi]."""
    edges = np.linspace(z_lo, z_hi, nbins + 1)
    idx = np.digitize(z, edges) - 1
    ok = (idx >= 0) & (idx < nbins)
    n = np.bincount(idx[ok], minlength=nbins).astype(float)
    s = np.bincount(idx[ok], weights=u[ok], minlength=nbins)
    s2 = np.bincount(idx[ok], weights=u[ok] ** 2, minlength=nbins)
    return _profile_from_sums(edges, n, s, s2)


def _profile_from_sums(edges, n, s, s2):
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(n > 0, s / np.maximum(n, 1), np.nan)
        var = np.where(n > 1, (s2 - n * mean ** 2) / np.maximum(n - 1, 1), np.nan)
        sem = np.sqrt(np.maximum(var, 0.0) / np.maximum(n, 1))
    return 0.5 * (edges[1:] + edges[:-1]), mean, sem, n


def noslip_parabola(z, z_lo: float, z_hi: float, G_over_eta: float):
    """Analytic no-slip profile G/(2 eta) (z - z_lo)(z_hi - z)."""
    z = np.asarray(z, dtype=float)
    return 0.5 * G_over_eta * (z - z_lo) * (z_hi - z)


def fit_parabola(z, u, z_lo: float, z_hi: float, sigma=None) -> dict:
    """Least-squares u = c2 s^2 + c1 s + c0 with s = z - (z_lo + z_hi)/2.

    Returns the coefficients and covariance, the velocity at each wall surface (the slip
    velocities) with errors, the roots (where the parabola vanishes) and the RMS residual.
    ``sigma`` (per-point errors) weights the fit; without it the covariance is scaled by
    the residual variance."""
    z = np.asarray(z, dtype=float)
    u = np.asarray(u, dtype=float)
    ok = np.isfinite(u) & np.isfinite(z)
    if sigma is not None:
        sigma = np.asarray(sigma, dtype=float)
        ok &= np.isfinite(sigma) & (sigma > 0)
    if ok.sum() < 4:
        raise io.EmptySelectionError(f"a parabola fit needs at least 4 filled bins, got {int(ok.sum())}")
    mid = 0.5 * (z_lo + z_hi)
    s = z[ok] - mid
    if sigma is not None and np.all(sigma[ok] > 0):
        coef, cov = np.polyfit(s, u[ok], 2, w=1.0 / sigma[ok], cov="unscaled")
    else:
        coef, cov = np.polyfit(s, u[ok], 2, cov=True)
    res = u[ok] - np.polyval(coef, s)
    out = {"coef": coef, "cov": cov, "mid": mid, "rms": float(np.sqrt(np.mean(res ** 2)))}
    for name, zw in (("lo", z_lo), ("hi", z_hi)):
        g = np.array([(zw - mid) ** 2, zw - mid, 1.0])
        out[f"u_{name}"] = float(np.polyval(coef, zw - mid))
        out[f"sigma_u_{name}"] = float(math.sqrt(max(g @ cov @ g, 0.0)))
    roots = _roots(coef)
    out["root_lo"], out["root_hi"] = roots[0] + mid, roots[1] + mid
    J = np.array([(np.array(_roots(coef + dc)) - np.array(roots)) / h
                  for dc, h in _steps(coef)]).T            # d(roots)/d(coef), 2 x 3
    rc = J @ cov @ J.T
    out["sigma_root_lo"], out["sigma_root_hi"] = (float(math.sqrt(max(v, 0.0))) for v in np.diag(rc))
    return out


def _roots(coef):
    c2, c1, c0 = coef
    disc = c1 * c1 - 4 * c2 * c0
    if c2 == 0 or disc < 0:
        return float("nan"), float("nan")
    r = sorted(((-c1 - math.sqrt(disc)) / (2 * c2), (-c1 + math.sqrt(disc)) / (2 * c2)))
    return r[0], r[1]


def _steps(coef):
    for k in range(3):
        h = 1e-6 * max(abs(coef[k]), 1e-30)
        dc = np.zeros(3)
        dc[k] = h
        yield dc, h


class WallFlowProfile(DumpAnalysis):
    """Time-averaged profile of one velocity component of the liquid across a channel.

    Subclasses set ``across`` (axis index the profile runs along), ``flow`` (velocity
    component index) and ``flow_sign`` (+1, or -1 to report downstream speed for a flow
    along a negative axis), and return the wall surfaces (z_lo, z_hi) from ``_walls()``.

    Frames with time < ``t_start`` are skipped (the start-up transient)."""
    needs_velocity = True
    columns = ()
    across = 1
    flow = 0
    flow_sign = 1.0

    def __init__(self, dump, t_start: float = 0.0, nbins: int = 40, n_last: int = 5,
                 rtol: float = 0.05, meta=None, **kwargs):
        super().__init__(dump, meta=meta, **kwargs)
        self.z_lo, self.z_hi = (float(v) for v in self._walls())
        self.G = float(self.meta_value("rho0")) * float(self.meta_value("g"))
        self.t_start, self.nbins, self.n_last, self.rtol = t_start, nbins, n_last, rtol

    def _prepare(self):
        self._n = np.zeros(self.nbins)
        self._s = np.zeros(self.nbins)
        self._s2 = np.zeros(self.nbins)
        self._t, self._umean = [], []

    def _analyse(self, frame):
        if not frame.time >= self.t_start:
            return
        liq = self.liquid(frame)
        z = liq.x[:, self.across]
        u = self.flow_sign * liq.v[:, self.flow]
        inside = (z >= self.z_lo) & (z <= self.z_hi)
        idx = np.clip(((z[inside] - self.z_lo) / (self.z_hi - self.z_lo) * self.nbins).astype(int),
                      0, self.nbins - 1)
        self._n += np.bincount(idx, minlength=self.nbins)
        self._s += np.bincount(idx, weights=u[inside], minlength=self.nbins)
        self._s2 += np.bincount(idx, weights=u[inside] ** 2, minlength=self.nbins)
        self._t.append(frame.time)
        self._umean.append(float(u[inside].mean()) if inside.any() else float("nan"))

    def _walls(self):
        raise NotImplementedError

    def _profile(self):
        if not self._t:
            raise io.EmptySelectionError(f"{self.dump_path}: no frame at t >= t_start = {self.t_start} s")
        edges = np.linspace(self.z_lo, self.z_hi, self.nbins + 1)
        z, u, sem, n = _profile_from_sums(edges, self._n, self._s, self._s2)
        self.results.z = z
        self.results.u = u
        self.results.u_sem = sem
        self.results.count = n
        self.results.t_series = np.asarray(self._t)
        self.results.u_mean_series = np.asarray(self._umean)
        return z, u, sem

    def steady_mean_velocity(self, n_last=None, rtol=None):
        """(mean, standard error) of the per-frame mean velocity over the last frames;
        :class:`pylib.io.NotConvergedError` if the flow is not steady."""
        return converged_mean(self.results.u_mean_series, n_last or self.n_last,
                              self.rtol if rtol is None else rtol, name="mean flow velocity")

    def _steady(self):
        try:
            mean, err = self.steady_mean_velocity()
            return mean, err, True, ""
        except io.NotConvergedError as exc:
            series = self.results.u_mean_series
            n = len(series)
            err = float(np.std(series, ddof=1) / math.sqrt(n)) if n > 1 else float("nan")
            return float(np.nanmean(series)), err, False, str(exc)

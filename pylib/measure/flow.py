"""Time-averaged velocity profiles between two walls and their parabola fits.

Shared by :mod:`pylib.measure.poiseuille` (flow along x between horizontal walls) and
:mod:`pylib.measure.channel` (gravity flow along -y between vertical plates); the
parabolas are fitted by :func:`pylib.core.fit.fit_parabola`. The analytic
no-slip profile of a body-force-driven plane channel (thesis Sec. 4.2, Appendix A) is

    u(z) = G / (2 eta) (z - z_lo) (z_hi - z),     G = rho g (force per volume),

whose mean over the width 2r is G r^2 / (3 eta): Eq. 4.2, dp = 3 eta L v / r^2, with
dp / L = G.
"""
from __future__ import annotations

import math

import numpy as np

from .. import io
from ..core.stats import converged_mean, profile_from_sums
from .base import DumpAnalysis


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
        self.G = self.meta_value("rho0", kind=float) * self.meta_value("g", kind=float)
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

    @classmethod
    def add_arguments(cls, p):
        p.add_argument("--t-start", type=float, default=0.0, help="leave out frames before this time (s)")
        p.add_argument("--nbins", type=int, default=40, help="profile bins across the channel")

    def _walls(self):
        raise NotImplementedError

    def not_converged(self):
        s = self.results.summary
        return None if s["steady"] else s["steady_note"]

    def _profile(self):
        if not self._t:
            raise io.EmptySelectionError(f"{self.dump_path}: no frame at t >= t_start = {self.t_start} s")
        edges = np.linspace(self.z_lo, self.z_hi, self.nbins + 1)
        z, u, sem, n = profile_from_sums(edges, self._n, self._s, self._s2)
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

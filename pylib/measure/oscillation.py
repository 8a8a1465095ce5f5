"""The oscillating 2D drop (validation, docs/validation.md): its n = 2 shape mode over time,
fitted as a damped oscillation, against the theory of :mod:`pylib.core.theory`.

Per frame :class:`DropOscillation` measures, about the centre of mass of the liquid,

- ``R``: the equal-area radius sqrt(sum(m / rho) / pi), and ``rho``: the mean density
  (mass over that area);
- ``a``: the amplitude of mode n of the free surface along the axis of the kick (meta.json
  ``chi``), from the Fourier coefficient (2/N) sum_k r(phi_k) e^{i n phi_k} = a e^{i n chi}
  of the surface radius r(phi) on N rays; r(phi_k) is the equal-area (Gibbs) surface of a
  strip one spacing wide along the ray (:func:`pylib.core.surface.strip_extent`, started
  ``depth`` spacings inside a provisional surface), so no outermost particle is picked and
  the lattice's phase does not bias it; ``a_perp`` is the component at 45 deg / n to it;
- ``a_moment``: the same amplitude from the area moment, a e^{i n chi} =
  integral z^n dA / (pi R^{n+1}) (z = x + i y; exact to first order in a / R), which uses
  every particle and no surface: an independent check of ``a``;
- ``amp_<m>``: |coefficient| of the surface's modes m = 3, 4 (4: the square lattice's trace).

After the frame loop ``a(t)`` (frames with ``t_start <= t <= t_stop``) is fitted with
a0 e^{-beta t} cos(omega t + phase) + c (:func:`pylib.core.damped.fit_damped_oscillation`:
errors from the covariance inflated by the residuals' correlation), and so is ``a_moment``.
The fit is repeated on the first and the second half of the window (``omega_half1``,
``omega_half2``): their difference shows a frequency that drifts with the amplitude or time.

The theory, at the run's mean R and rho, the surface tension ``gamma`` (meta ``gamma``, the
slab's value) and the viscosity ``eta`` (meta ``eta``, the Poiseuille value of the run's AV):
the exact linear normal mode (``omega_theory``, ``beta_theory``), Rayleigh's inviscid
``omega0`` and Lamb's weak damping ``beta_weak`` = 2 n (n - 1) nu / R^2; and the same fit
applied to the linear theory's response to the deck's kick (meta ``V0``) over the same
window (``omega_theory_kick``, ``beta_theory_kick``: within 0.1% and 1% of the mode, the
vortical transient being gone within a millisecond).  ``eta_implied`` is the
viscosity for which the exact mode (at meta ``gamma``) decays at the measured beta; ``gamma_implied``
is the surface tension for which the exact mode has the measured frequency (at the same
eta), ``gamma_implied_inviscid`` = rho R^3 (omega^2 + beta^2) / (n (n^2 - 1)).
"""
from __future__ import annotations

import math

import numpy as np
from scipy import optimize

from .. import io
from ..core import damped, surface, theory
from .base import DumpAnalysis

_KEYS = ("time", "step", "R", "rho", "a", "a_perp", "a_moment", "a_moment_perp", "amp_3", "amp_4")


def mode_amplitude_moment(xy, area, n: int, R: float) -> complex:
    """a e^{i n chi} of the shape mode n from the area moment about the origin of ``xy``."""
    z = xy[:, 0] + 1j * xy[:, 1]
    return complex((np.asarray(area) * z ** n).sum() / (math.pi * R ** (n + 1)))


def surface_radii(xy, area, phis, r_guess, L0: float, depth: float = 3.0) -> np.ndarray:
    """The equal-area surface radius along each ray ``phis`` (about the origin of ``xy``),
    each strip started ``depth`` spacings inside the provisional radii ``r_guess``."""
    xy = np.asarray(xy, dtype=float)
    area = np.asarray(area, dtype=float)
    r = np.hypot(xy[:, 0], xy[:, 1])
    phi_p = np.arctan2(xy[:, 1], xy[:, 0])
    out = np.empty(len(phis))
    for k, (phi, rg) in enumerate(zip(phis, r_guess)):
        dphi = np.angle(np.exp(1j * (phi_p - phi)))
        near = (np.abs(dphi) * np.maximum(r, L0) < 3.0 * L0) & (r > rg - (depth + 2.0) * L0)
        e = np.array([math.cos(phi), math.sin(phi)])
        start = max(rg - depth * L0, 0.0)
        out[k] = start + surface.strip_extent(xy[near], area[near], start * e, e, L0)
    return out


class DropOscillation(DumpAnalysis):
    """Shape-mode amplitude per frame, its damped-oscillation fit and the theory (module doc).

    Parameters: ``mode`` (n, default meta ``mode`` or 2), ``t_start``, ``t_stop`` (s, the
    fit window; None: to the end), ``n_rays`` (None: one per spacing of perimeter, at least
    32), ``depth`` (spacings), ``gamma``, ``eta`` (override meta.json).  meta.json keys
    read: ``L0``, ``liquid_types``, ``m0``, ``chi`` (deg, default 0), ``gamma``, ``eta``.

    ``results``: the per-frame columns of ``_KEYS`` and ``a_fit`` (the fitted curve);
    ``fit`` and ``fit_moment`` (:class:`pylib.core.damped.DampedFit`); ``summary``."""
    scene = "oscillation"
    help = "oscillating 2D drop: shape-mode amplitude, damped fit, omega and beta vs theory"
    columns = ("c_rho",)

    @classmethod
    def add_arguments(cls, p):
        p.add_argument("--t-start", type=float, default=0.0, help="start of the fit window (s)")
        p.add_argument("--t-stop", type=float, default=None, help="end of the fit window (s)")
        p.add_argument("--mode", type=int, default=None, help="shape mode n (default meta mode or 2)")
        p.add_argument("--gamma", type=float, default=None, help="surface tension for the theory (N/m; default meta gamma)")
        p.add_argument("--eta", type=float, default=None, help="viscosity for the theory (Pa s; default meta eta)")

    def __init__(self, dump, mode: int | None = None, t_start: float = 0.0, t_stop: float | None = None,
                 n_rays: int | None = None, depth: float = 3.0, gamma: float | None = None,
                 eta: float | None = None, meta=None, **kwargs):
        super().__init__(dump, meta=meta, **kwargs)
        self.mode = int(mode if mode is not None else self.meta_value("mode", 2, kind=int))
        self.chi = math.radians(self.meta_value("chi", 0.0, kind=float))
        self.t_start, self.t_stop, self.n_rays, self.depth = t_start, t_stop, n_rays, depth
        self.gamma = gamma if gamma is not None else self.meta_value("gamma", None, kind=float)
        self.eta = eta if eta is not None else self.meta_value("eta", None, kind=float)

    def _prepare(self):
        self._rows = {k: [] for k in _KEYS}

    def _analyse(self, frame):
        liq = self.liquid(frame)
        area = self.areas(liq)
        xy = liq.x[:, :2] - liq.x[:, :2].mean(axis=0)          # about the centre of mass
        A = float(area.sum())
        R = math.sqrt(A / math.pi)
        n, L0 = self.mode, self.L0
        rot = np.exp(-1j * n * self.chi)
        am = mode_amplitude_moment(xy, area, n, R) * rot
        nr = self.n_rays or max(32, int(round(2 * math.pi * R / L0)))
        phis = 2 * math.pi * np.arange(nr) / nr
        r_guess = R + np.real(am * np.exp(-1j * n * (phis - self.chi)))
        r = surface_radii(xy, area, phis, r_guess, L0, self.depth)
        coef = {m: 2.0 / nr * complex((r * np.exp(1j * m * phis)).sum()) for m in (n, 3, 4)}
        a = coef[n] * rot
        row = self._rows
        row["time"].append(frame.time)
        row["step"].append(frame.step)
        row["R"].append(R)
        row["rho"].append(float(len(area) * self.meta_value("m0", L0 * L0 * 1000.0, kind=float) / A))
        row["a"].append(a.real)
        row["a_perp"].append(a.imag)
        row["a_moment"].append(am.real)
        row["a_moment_perp"].append(am.imag)
        row["amp_3"].append(abs(coef[3]))
        row["amp_4"].append(abs(coef[4]))

    def window(self):
        """The frames of the fit window (boolean mask over the frames)."""
        t = self.results.time
        return (t >= self.t_start) & (t <= (self.t_stop if self.t_stop is not None else np.inf))

    def _fit(self, key, sel):
        try:
            return damped.fit_damped_oscillation(self.results.time[sel], self.results[key][sel], t0=0.0)
        except ValueError:
            return None

    def _conclude(self):
        r = self.results
        for k, v in self._rows.items():
            r[k] = np.asarray(v, dtype=float)
        sel = self.window()
        n = self.mode
        s = {"mode": n, "chi_deg": math.degrees(self.chi), "n_frames": int(sel.sum()),
             "t_start": self.t_start, "t_stop": self.t_stop if self.t_stop is not None else float(r.time[-1]),
             "R": float(r.R[sel].mean()), "R_std": float(r.R[sel].std()),
             "rho": float(r.rho[sel].mean()), "L0": self.L0, "gamma": self.gamma, "eta": self.eta}
        s["R_over_L0"] = s["R"] / self.L0
        fit = self._fit("a", sel)
        r.fit, r.fit_moment = fit, self._fit("a_moment", sel)
        r.a_fit = fit(r.time) if fit is not None else np.full_like(r.time, np.nan)
        s["fit_ok"] = fit is not None
        if fit is None:
            s["note"] = "a(t) does not oscillate in the window (no restoring force?) or the fit failed"
            s["a_max_over_R"] = float(np.nanmax(np.abs(r.a[sel]))) / s["R"] if sel.any() else float("nan")
            r.summary = s
            return
        s.update({k: v for k, v in fit.as_dict().items()})
        s["a0_over_R"] = fit.a0 / s["R"]
        s["periods"] = float((s["t_stop"] - self.t_start) / fit.period)
        if r.fit_moment is not None:
            s.update({"omega_moment": r.fit_moment.omega, "sigma_omega_moment": r.fit_moment.sigma_omega,
                      "beta_moment": r.fit_moment.beta, "sigma_beta_moment": r.fit_moment.sigma_beta})
        t_sel = r.time[sel]
        mid = 0.5 * (t_sel[0] + t_sel[-1])
        for tag, part in (("half1", sel & (r.time <= mid)), ("half2", sel & (r.time >= mid))):
            f = self._fit("a", part)
            s[f"omega_{tag}"] = f.omega if f else float("nan")
            s[f"sigma_omega_{tag}"] = f.sigma_omega if f else float("nan")
            s[f"beta_{tag}"] = f.beta if f else float("nan")
        s["amp_4_mean_over_R"] = float(r.amp_4[sel].mean()) / s["R"]
        s.update(self.theory(fit, s["R"], s["rho"]))
        r.summary = s

    def theory(self, fit, R: float, rho: float) -> dict:
        """The theory's numbers and the measured ones against them (module doc)."""
        n, out = self.mode, {}
        out["gamma_implied_inviscid"] = theory.implied_gamma(fit.omega, n, rho, R, fit.beta)
        out["sigma_gamma_implied_inviscid"] = out["gamma_implied_inviscid"] * 2 * (
            math.hypot(fit.omega * fit.sigma_omega, fit.beta * fit.sigma_beta) / (fit.omega ** 2 + fit.beta ** 2))
        if self.gamma is None:
            out["note_theory"] = "meta.json gamma is null: no comparison with theory"
            return out
        out["omega0"] = theory.rayleigh_omega(n, self.gamma, rho, R)
        out["omega_rel_err_inviscid"] = fit.omega / out["omega0"] - 1.0
        if self.eta is None:
            out["note_theory"] = "meta.json eta is null: inviscid comparison only"
            return out
        nu = self.eta / rho
        mode = theory.drop_mode(n, self.gamma, rho, R, nu)
        out.update(omega_theory=mode["omega"], beta_theory=mode["beta"], beta_weak=mode["beta_weak"],
                   Oh=mode["Oh"], nu=nu)
        out["omega_rel_err"] = fit.omega / mode["omega"] - 1.0
        out["sigma_omega_rel"] = fit.sigma_omega / mode["omega"]
        out["beta_rel_err"] = fit.beta / mode["beta"] - 1.0
        out["beta_rel_err_weak"] = fit.beta / mode["beta_weak"] - 1.0
        out["sigma_beta_rel"] = fit.sigma_beta / mode["beta"]
        out["eta_implied_weak"] = fit.beta * rho * R ** 2 / (2 * n * (n - 1))
        # the same fit on the linear theory's answer to the deck's kick over the same window
        V0 = self.meta_value("V0", None, kind=float)
        if V0:
            t = self.results.time[self.window()]
            try:
                kick = damped.fit_damped_oscillation(
                    t, theory.drop_kick_response(t, n, self.gamma, rho, R, nu, V0), t0=0.0)
                out.update(omega_theory_kick=kick.omega, beta_theory_kick=kick.beta,
                           a0_theory_kick=kick.a0)
            except ValueError:
                pass

        def beta_at(mu):
            return theory.drop_mode(n, self.gamma, rho, R, mu / rho)["beta"]
        try:        # the viscosity for which the exact mode decays at the measured rate
            e = optimize.brentq(lambda mu: beta_at(mu) - fit.beta, 0.1 * self.eta, 3 * self.eta, xtol=1e-9)
            de = 1e-4 * e
            out["eta_implied"] = e
            out["sigma_eta_implied"] = fit.sigma_beta / ((beta_at(e + de) - beta_at(e - de)) / (2 * de))
        except ValueError:
            out["eta_implied"] = None

        def omega_at(g):
            return theory.drop_mode(n, g, rho, R, nu)["omega"]
        try:
            g = optimize.brentq(lambda g: omega_at(g) - fit.omega, 0.05 * self.gamma, 20 * self.gamma, xtol=1e-9)
            dg = 1e-4 * g
            slope = (omega_at(g + dg) - omega_at(g - dg)) / (2 * dg)
            out["gamma_implied"] = g
            out["sigma_gamma_implied"] = fit.sigma_omega / slope
            out["gamma_rel_err"] = g / self.gamma - 1.0
        except ValueError:
            out["gamma_implied"] = None
        return out

    def not_converged(self):
        s = self.results.summary
        if not s.get("fit_ok"):
            return s["note"]
        if s["periods"] < 1.5:
            return f"the fit window holds {s['periods']:.2f} periods (< 1.5): run longer"
        return None

    def table(self) -> dict:
        """The per-frame columns (oscillation_timeseries.csv)."""
        return {**{k: self.results[k] for k in _KEYS}, "a_fit": self.results.a_fit}

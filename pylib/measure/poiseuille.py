"""Viscosity from body-force-driven Poiseuille flow (thesis Sec. 4.2) and from a shear wave.

The deck drives the liquid along +x with a body acceleration ``g`` between two walls
(no-slip planes ``y_wall_lo``, ``y_wall_hi``, periodic in x). With G = rho0 g and the
half-width r, Eq. 4.2 (dp = 3 eta L v / r^2, dp / L = G) gives

    eta_mean = rho0 g r^2 / (3 v_mean)            (v_mean: mean velocity of the liquid)

and the parabola u = G/(2 eta) (y - y_lo)(y_hi - y) gives, from its curvature c2,

    eta_curv = -rho0 g / (2 c2).

The two agree when the walls do not slip; a slip velocity u_s raises v_mean by u_s and
lowers eta_mean, but not eta_curv.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.fit import fit_linear, fit_parabola, noslip_parabola
from .flow import WallFlowProfile


class PoiseuilleViscosity(WallFlowProfile):
    """Time-averaged u_x(y) of the liquid (frames at t >= ``t_start``) and the viscosity.

    meta.json keys read: ``liquid_types``, ``y_wall_lo``, ``y_wall_hi``, ``g``, ``rho0``.

    ``results``: ``z`` (bin centres, m), ``u`` (mean u_x, m/s), ``u_sem``, ``count``,
    ``u_fit`` (fitted parabola), ``u_analytic`` (no-slip parabola with ``eta_mean``),
    ``t_series`` / ``u_mean_series`` (per-frame mean velocity), and ``summary`` with
    ``v_mean``, ``eta_mean`` (Eq. 4.2), ``eta_curv``, their errors, ``slip_lo``,
    ``slip_hi`` (fitted u at the wall surfaces), ``rms_fit``, ``rms_analytic`` (absolute and
    relative to the peak velocity) and ``steady``."""
    scene = "poiseuille"
    help = "body-force Poiseuille flow: viscosity (Eq. 4.2 and curvature)"
    across, flow, flow_sign = 1, 0, 1.0

    def _walls(self):
        return self.meta_value("y_wall_lo"), self.meta_value("y_wall_hi")

    def _conclude(self):
        z, u, sem = self._profile()
        v_mean, v_err, steady, note = self._steady()
        r = 0.5 * (self.z_hi - self.z_lo)
        eta_mean = self.G * r ** 2 / (3.0 * v_mean)                      # Eq. 4.2
        fit = fit_parabola(z, u, self.z_lo, self.z_hi)
        c2, sig_c2 = fit["coef"][0], math.sqrt(fit["cov"][0, 0])
        eta_curv = -self.G / (2.0 * c2)
        u_fit = np.polyval(fit["coef"], z - fit["mid"])
        u_an = noslip_parabola(z, self.z_lo, self.z_hi, self.G / eta_mean)
        peak = float(np.nanmax(np.abs(u)))
        rms_an = float(np.sqrt(np.nanmean((u - u_an) ** 2)))
        self.results.u_fit = u_fit
        self.results.u_analytic = u_an
        self.results.summary = {
            "v_mean": v_mean, "sigma_v_mean": v_err, "half_width": r, "G": self.G,
            "eta_mean": eta_mean, "sigma_eta_mean": abs(eta_mean * v_err / v_mean),
            "eta_curv": eta_curv, "sigma_eta_curv": abs(eta_curv * sig_c2 / c2),
            "slip_lo": fit["u_lo"], "sigma_slip_lo": fit["sigma_u_lo"],
            "slip_hi": fit["u_hi"], "sigma_slip_hi": fit["sigma_u_hi"],
            "rms_fit": fit["rms"], "rms_fit_rel": fit["rms"] / peak,
            "rms_analytic": rms_an, "rms_analytic_rel": rms_an / peak,
            "n_frames": len(self.results.t_series), "t_start": self.t_start,
            "steady": steady, "steady_note": note}


# -- shear wave --------------------------------------------------------------------------
def shear_wave_amplitude(y, vx, Ly: float, mode: int = 1) -> float:
    """Amplitude of the ``mode``-th Fourier mode of vx(y) in a box periodic in y (length Ly):
    |2 <vx exp(-i k y)>| with k = 2 pi mode / Ly (particles evenly spread in y)."""
    k = 2.0 * math.pi * mode / Ly
    return float(abs(2.0 * np.mean(np.asarray(vx) * np.exp(-1j * k * np.asarray(y)))))


def shear_wave_viscosity(t, amplitude, k: float) -> dict:
    """Kinematic viscosity from a decaying shear wave, A(t) = A0 exp(-nu k^2 t).

    Least squares on ln A = ln A0 - nu k^2 t. Returns ``nu``, ``sigma_nu``, ``A0``,
    ``sigma_A0`` (m^2/s, and the amplitude's units); the dynamic viscosity is rho nu."""
    t = np.asarray(t, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    ok = a > 0
    lin = fit_linear(t[ok], np.log(a[ok]))
    nu = -lin.slope / k ** 2
    A0 = math.exp(lin.intercept)
    return {"nu": nu, "sigma_nu": lin.sigma_slope / k ** 2, "A0": A0,
            "sigma_A0": A0 * lin.sigma_intercept, "n": int(ok.sum())}

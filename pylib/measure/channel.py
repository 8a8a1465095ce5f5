"""Gravity-driven flow between two vertical plates and its apparent slip (thesis Sec. 4.5).

The liquid falls along -y between plates whose surfaces are ``x_wall_lo`` and
``x_wall_hi`` (periodic in y). The downstream speed u = -v_y(x) is compared with the
no-slip parabola u = rho0 g / (2 eta) (x - x_lo)(x_hi - x) for the viscosity measured in
Poiseuille flow (meta ``eta``). The interfacial viscous force (Eq. 3.27-3.30, slip length
Ls in eta* = eta L0 / (L0 + 2 Ls)) makes the liquid slip; the *apparent* slip length is
the distance beyond each wall surface at which the fitted parabola vanishes:
Ls_lo = x_lo - root_lo, Ls_hi = root_hi - x_hi (errors by propagating the fit covariance).
``Ls_eta_meta`` is the same length from a one-parameter fit that keeps the curvature of
the no-slip parabola, u = G/(2 eta) ((w/2 + Ls)^2 - s^2), s = x - centre.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.fit import fit_parabola, noslip_parabola
from .flow import WallFlowProfile


class ChannelProfile(WallFlowProfile):
    """Time-averaged downstream speed u(x) = -v_y between the plates, parabola, slip length.

    meta.json keys read: ``liquid_types``, ``x_wall_lo``, ``x_wall_hi``, ``g``, ``rho0``,
    ``eta`` (may be null: the no-slip comparison is then skipped).

    ``results``: ``z`` (x bin centres), ``u``, ``u_sem``, ``count``, ``u_fit``,
    ``u_noslip``; ``summary`` with ``Ls_lo``, ``Ls_hi``, ``Ls`` (mean) and their
    ``sigma_``, ``Ls_eta_meta``, ``slip_lo``/``slip_hi`` (fitted u at the walls),
    ``eta_curv``, ``eta_meta``, ``rms_noslip`` (abs. and relative to the peak), ``rms_fit``."""
    scene = "channel"
    help = "gravity flow between plates: profile vs no-slip parabola, slip length"
    across, flow, flow_sign = 0, 1, -1.0

    def _walls(self):
        return self.meta_value("x_wall_lo"), self.meta_value("x_wall_hi")

    def _conclude(self):
        z, u, sem = self._profile()
        v_mean, v_err, steady, note = self._steady()
        fit = fit_parabola(z, u, self.z_lo, self.z_hi)
        c2, sig_c2 = fit["coef"][0], math.sqrt(fit["cov"][0, 0])
        eta_meta = self.meta.get("eta")
        u_fit = np.polyval(fit["coef"], z - fit["mid"])
        peak = float(np.nanmax(np.abs(u)))
        s = {"v_mean": v_mean, "sigma_v_mean": v_err, "G": self.G,
             "eta_curv": -self.G / (2 * c2), "sigma_eta_curv": abs(self.G / (2 * c2) * sig_c2 / c2),
             "slip_lo": fit["u_lo"], "sigma_slip_lo": fit["sigma_u_lo"],
             "slip_hi": fit["u_hi"], "sigma_slip_hi": fit["sigma_u_hi"],
             "Ls_lo": self.z_lo - fit["root_lo"], "sigma_Ls_lo": fit["sigma_root_lo"],
             "Ls_hi": fit["root_hi"] - self.z_hi, "sigma_Ls_hi": fit["sigma_root_hi"],
             "rms_fit": fit["rms"], "eta_meta": eta_meta, "steady": steady, "steady_note": note,
             "n_frames": len(self.results.t_series), "t_start": self.t_start}
        s["Ls"] = 0.5 * (s["Ls_lo"] + s["Ls_hi"])
        s["sigma_Ls"] = 0.5 * math.hypot(s["sigma_Ls_lo"], s["sigma_Ls_hi"])
        if eta_meta:
            u_ns = noslip_parabola(z, self.z_lo, self.z_hi, self.G / eta_meta)
            rms = float(np.sqrt(np.nanmean((u - u_ns) ** 2)))
            a = self.G / (2 * eta_meta)
            half = 0.5 * (self.z_hi - self.z_lo)
            ok = np.isfinite(u)
            c = float(np.mean(u[ok] / a + (z[ok] - fit["mid"]) ** 2))
            s.update({"rms_noslip": rms, "rms_noslip_rel": rms / peak,
                      "Ls_eta_meta": math.sqrt(max(c, 0.0)) - half})
        else:
            u_ns = np.full_like(z, np.nan)
            s.update({"rms_noslip": None, "rms_noslip_rel": None, "Ls_eta_meta": None,
                      "note": "meta.json eta is null: no no-slip comparison (run the Poiseuille "
                              "calibration first)"})
        self.results.u_fit = u_fit
        self.results.fit_coef, self.results.fit_mid = fit["coef"], fit["mid"]
        self.results.u_noslip = u_ns
        self.results.summary = s


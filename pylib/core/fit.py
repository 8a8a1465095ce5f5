"""Fits with uncertainties: the dynamic-contact-angle power laws and straight lines.

- Eq. 2.9 (thesis): ``|cos th_d - cos th_s| = A Ca^B``;
- Seebergh and Berg (thesis Sec. 5.3, ref. [44]): ``|cos th_d - cos th_s| / (1 + cos th_s) = A Ca^B``;
- a straight line with slope/intercept errors (gamma vs alpha1, Sec. 4.3, Fig. 4.7);
- the parabola of a body-force-driven channel flow (thesis Sec. 4.2, Appendix A),
  u(z) = G / (2 eta) (z - z_lo)(z_hi - z) with G = rho g, and a free parabola with its
  wall velocities and roots (the apparent slip lengths) and their errors.

Power laws are fitted as straight lines in log10 space (least squares on the logs,
i.e. multiplicative scatter); points with Ca <= 0 or y <= 0 cannot enter and are
counted in ``n_dropped``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..io import EmptySelectionError


@dataclass
class LinearFit:
    """y = slope x + intercept, 1-sigma errors from the residual scatter (or given sigmas)."""
    slope: float
    intercept: float
    sigma_slope: float
    sigma_intercept: float
    r2: float
    n: int
    cov: np.ndarray

    def __call__(self, x):
        return self.slope * np.asarray(x, dtype=float) + self.intercept

    def as_dict(self):
        return {"slope": self.slope, "intercept": self.intercept, "sigma_slope": self.sigma_slope,
                "sigma_intercept": self.sigma_intercept, "r2": self.r2, "n": self.n}


def fit_linear(x, y, sigma=None) -> LinearFit:
    """Weighted (``sigma`` given: absolute errors of y) or ordinary least-squares line.

    Without ``sigma`` the covariance is scaled by the residual variance (n - 2 dof)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if len(x) < 3:
        raise ValueError(f"a line with uncertainties needs at least 3 points, got {len(x)}")
    w = np.ones_like(x) if sigma is None else 1.0 / np.asarray(sigma, dtype=float) ** 2
    A = np.column_stack([x, np.ones_like(x)])
    AtWA = A.T @ (A * w[:, None])
    coef = np.linalg.solve(AtWA, A.T @ (w * y))
    res = y - A @ coef
    cov = np.linalg.inv(AtWA)
    if sigma is None:
        cov = cov * float(res @ res) / (len(x) - 2)
    ss_tot = float(((y - y.mean()) ** 2).sum())
    r2 = 1.0 - float(res @ res) / ss_tot if ss_tot > 0 else float("nan")
    return LinearFit(float(coef[0]), float(coef[1]), math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1]),
                     r2, len(x), cov)


@dataclass
class PowerLawFit:
    """y = A Ca^B fitted in log10 space; sigma_A from sigma(log10 A) by error propagation."""
    A: float
    B: float
    sigma_A: float
    sigma_B: float
    n: int
    n_dropped: int
    rms_log10: float      # RMS scatter of log10 y about the fit
    form: str = "eq2.9"

    def __call__(self, ca):
        return self.A * np.asarray(ca, dtype=float) ** self.B

    def as_dict(self):
        return {"A": self.A, "B": self.B, "sigma_A": self.sigma_A, "sigma_B": self.sigma_B,
                "n": self.n, "n_dropped": self.n_dropped, "rms_log10": self.rms_log10,
                "form": self.form}


def fit_power_law(ca, y, form: str = "power") -> PowerLawFit:
    """Fit ``y = A Ca^B`` by least squares on log10 y = log10 A + B log10 Ca."""
    ca = np.asarray(ca, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = (ca > 0) & (y > 0) & np.isfinite(ca) & np.isfinite(y)
    lx, ly = np.log10(ca[ok]), np.log10(y[ok])
    lin = fit_linear(lx, ly)
    A = 10.0 ** lin.intercept
    rms = float(np.sqrt(np.mean((ly - lin(lx)) ** 2)))
    return PowerLawFit(A, lin.slope, A * math.log(10) * lin.sigma_intercept, lin.sigma_slope,
                       int(ok.sum()), int((~ok).sum()), rms, form)


def cos_difference(theta_d, theta_s, form: str = "eq2.9") -> np.ndarray:
    """``|cos th_d - cos th_s|`` (Eq. 2.9) or divided by ``1 + cos th_s`` (``form='seebergh_berg'``);
    angles in degrees."""
    td = np.radians(np.asarray(theta_d, dtype=float))
    ts = math.radians(float(theta_s))
    y = np.abs(np.cos(td) - math.cos(ts))
    if form == "seebergh_berg":
        return y / (1.0 + math.cos(ts))
    if form != "eq2.9":
        raise ValueError(f"form must be 'eq2.9' or 'seebergh_berg', got {form!r}")
    return y


def fit_dynamic_angle(ca, theta_d, theta_s, form: str = "eq2.9") -> PowerLawFit:
    """Fit Eq. 2.9 (``form='eq2.9'``) or the Seebergh-Berg form to (Ca, theta_d) samples
    given the quasi-static angle ``theta_s`` (degrees). Ca may be signed; |Ca| is used."""
    return fit_power_law(np.abs(np.asarray(ca, dtype=float)), cos_difference(theta_d, theta_s, form),
                         form=form)


@dataclass
class CoxVoinovFit:
    """theta_d^3 - theta_s^3 = k Ca (angles in rad, Ca > 0 advancing, < 0 receding):
    k = 9 ln(L / L_s) in the Cox-Voinov law, with its standard error."""
    k: float
    k_err: float
    ln_L_over_Ls: float
    ln_L_over_Ls_err: float
    chi2_dof: float
    n: int

    def as_dict(self) -> dict:
        return dict(self.__dict__)

    def length_ratio(self) -> float:
        """L / L_s = exp(k / 9)."""
        return math.exp(self.ln_L_over_Ls)


def fit_cox_voinov(ca, theta_d, theta_s: float, theta_d_err=None) -> CoxVoinovFit:
    """Least-squares slope through the origin of ``theta_d^3 - theta_s^3`` (rad^3) against
    the signed ``ca`` (Cox 1986, Voinov 1976: theta_d^3 = theta_s^3 + 9 Ca ln(L/L_s)); angles
    in degrees.  ``theta_d_err`` (deg) weights each point by 1 / (3 theta_d^2 sigma)^2; the
    slope's error is scaled by sqrt(chi2/dof) when that exceeds 1 (scatter beyond the error
    bars, e.g. from a model error), so it never claims more than the points support."""
    x = np.asarray(ca, dtype=float)
    th = np.radians(np.asarray(theta_d, dtype=float))
    y = th ** 3 - math.radians(theta_s) ** 3
    if theta_d_err is None:
        sig = np.ones_like(y)
    else:
        sig = np.maximum(3.0 * th ** 2 * np.radians(np.asarray(theta_d_err, dtype=float)), 1e-12)
    ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(sig) & (x != 0)
    if ok.sum() < 2:
        raise EmptySelectionError(f"a Cox-Voinov fit needs at least 2 points with Ca != 0, got {int(ok.sum())}")
    x, y, w = x[ok], y[ok], 1.0 / sig[ok] ** 2
    k = float((w * x * y).sum() / (w * x * x).sum())
    n = int(ok.sum())
    chi2 = float((w * (y - k * x) ** 2).sum()) / max(n - 1, 1)
    k_err = math.sqrt(1.0 / (w * x * x).sum())
    if theta_d_err is None:
        k_err *= math.sqrt(chi2)          # unweighted: the error from the residual scatter
    else:
        k_err *= math.sqrt(max(chi2, 1.0))
    return CoxVoinovFit(k, k_err, k / 9.0, k_err / 9.0, chi2 if theta_d_err is not None else float("nan"), n)


# -- channel-flow parabolas ----------------------------------------------------------------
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
        raise EmptySelectionError(f"a parabola fit needs at least 4 filled bins, got {int(ok.sum())}")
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

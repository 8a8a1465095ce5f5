"""Fits with uncertainties: the dynamic-contact-angle power laws and straight lines.

- Eq. 2.9 (thesis): ``|cos th_d - cos th_s| = A Ca^B``;
- Seebergh and Berg (thesis Sec. 5.3, ref. [44]): ``|cos th_d - cos th_s| / (1 + cos th_s) = A Ca^B``;
- a straight line with slope/intercept errors (gamma vs alpha1, Sec. 4.3, Fig. 4.7).

Power laws are fitted as straight lines in log10 space (least squares on the logs,
i.e. multiplicative scatter); points with Ca <= 0 or y <= 0 cannot enter and are
counted in ``n_dropped``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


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

"""Parameter identification (thesis Chapter 4): the model constants for a target fluid.

    python -m pylib calibrate --gamma 0.28 --theta 85 --eta 0.04
    python -m pylib calibrate --collect            # rebuild the tables from the sweeps

The tables are measured, not assumed (docs/calibration.md):

- ``gamma_vs_alpha1.csv``: surface tension of the periodic slab (Kirkwood-Buff) against
  alpha1, sweep ``cal_gamma``; gamma is linear in alpha1 (Sec. 4.3, Fig. 4.7);
- ``theta_vs_alpha2.csv``: static angle of a sessile drop against alpha2 at alpha1 =
  5.42e-4 J, sweep ``cal_theta`` (Sec. 4.4, Fig. 4.9); the angle depends on alpha2/alpha1,
  so for another alpha1 the alpha2 found is scaled by alpha1 / 5.42e-4 J.  Only the rows
  without a precursor film (``film_fraction`` <= FILM_MAX) are inverted: past them the first
  liquid layer wets the plate completely and runs out over it while the cap's angle stays
  at ~65 deg, so a lower angle is refused with that reason (docs/calibration.md).  The
  earlier wall's table is ``theta_vs_alpha2_oldwall.csv`` (kept for the old studies' labels);
- ``eta_vs_av.csv``: viscosity from Poiseuille flow against the artificial-viscosity
  alpha, sweep ``cal_eta`` (Sec. 4.2): ``eta`` is the bulk viscosity from the curvature of
  the velocity profile (independent of wall slip); ``eta_eq42`` the thesis's Eq. 4.2 from
  the mean velocity, which assumes no slip and reads low where the wall slips.  eta(av)
  is close to linear; targets are interpolated.

All at L0 = 2.5e-5 m, h = 3 L0, c = 42 m/s and the other defaults of
``inputs/include/setup/model.lmp`` (the decks rescale alpha1, alpha2 and av with L0).
A target outside a table's measured range is an error unless ``--extrapolate``.
"""
from __future__ import annotations

import csv
import os

import numpy as np

from ..core import fit as fitting
from ..io import read_csv, write_csv
from ..report import plots

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLES = os.path.join(ROOT, "docs", "data", "calibration")
ALPHA1_REF = 5.42e-4
FILM_MAX = 0.02     # the largest share of the drop's particles in a precursor film of an invertible row
# the liquid-solid walls with a table of their own: the table's name, its sweep, the deck variables
WALLS = {
    "mirror": {"table": "theta_vs_alpha2.csv", "sweep": "cal_theta", "vars": ""},
    "rest": {"table": "theta_vs_alpha2_rest.csv", "sweep": "cal_theta_rest",
             "vars": "-var wallbc rest -var wallcore 1 -var wallcoreh 0.5"},
    # the same wall at L0 = 5e-5 m (a 0.6 mm disc, 40 ms: docs/calibration.md "Wetting")
    "rest_5e5": {"table": "theta_vs_alpha2_rest_5e5.csv", "sweep": "cal_theta_rest_5e5",
                 "vars": "-var wallbc rest -var wallcore 1 -var wallcoreh 0.5 -var L0 5e-5"},
    # the following wall with one pressure per solid type at L0 = 5e-5 m (a 0.6 mm disc, 120 ms,
    # the angle from 90 ms: docs/calibration.md "A wall that follows slowly")
    "follow_type_5e5": {"table": "theta_vs_alpha2_follow_type_5e5.csv", "sweep": "cal_theta_follow_type_5e5_long",
                        "vars": "-var wallbc follow_type -var walltau 2e-3 -var wallcore 1 -var wallcoreh 0.5 "
                                "-var L0 5e-5"},
    # the rest and the following wall with a core that reaches past the close standoff (h_c = 0.8 L0),
    # the decks' thin liquid (0.6 mm disc, 40 ms, the angle from 25 ms) at L0 = 5e-5 m:
    # docs/calibration.md "A core that reaches the standoff"
    "rest_core_5e5": {"table": "theta_vs_alpha2_rest_core_5e5.csv", "sweep": "cal_theta_rest_core_5e5_thin",
                      "vars": "-var wallbc rest -var wallcore 1 -var wallcoreh 0.8 -var L0 5e-5"},
    "follow_core_5e5": {"table": "theta_vs_alpha2_follow_core_5e5.csv", "sweep": "cal_theta_follow_core_5e5_thin",
                        "vars": "-var wallbc follow_type -var walltau 2e-3 -var wallcore 1 -var wallcoreh 0.8 "
                                "-var L0 5e-5"},
}


def wall_of(wall: str) -> dict:
    if wall not in WALLS:
        raise ValueError(f"wall {wall!r}: known walls are {', '.join(WALLS)}")
    return WALLS[wall]


class OutOfRangeError(ValueError):
    """A target lies outside the calibrated range of a table."""


def read_table(path: str) -> dict:
    """A calibration table (CSV with a header row) as column name -> float array."""
    table = read_csv(path)
    if not table or not len(next(iter(table.values()))):
        raise ValueError(f"{path}: empty table")
    return table


def _check(value, lo, hi, what, extrapolate):
    if not (lo <= value <= hi) and not extrapolate:
        raise OutOfRangeError(f"{what} = {value:g} is outside the calibrated range [{lo:g}, {hi:g}] "
                              "(measure more points with the calibration sweeps, or --extrapolate)")
    return not (lo <= value <= hi)


def alpha1_for(gamma: float, tables: str = TABLES, extrapolate: bool = False) -> dict:
    """alpha1 (J) for a surface tension gamma (N/m) from the linear fit of the slab table."""
    t = read_table(os.path.join(tables, "gamma_vs_alpha1.csv"))
    f = fitting.fit_linear(t["alpha1"], t["gamma"])
    out = _check(gamma, t["gamma"].min(), t["gamma"].max(), "gamma", extrapolate)
    a1 = (gamma - f.intercept) / f.slope
    return {"alpha1": a1, "fit_slope": f.slope, "fit_intercept": f.intercept, "extrapolated": out}


def alpha2_for(theta: float, alpha1: float = ALPHA1_REF, tables: str = TABLES,
               extrapolate: bool = False, wall: str = "mirror") -> dict:
    """alpha2 (J) for a static contact angle theta (deg); the table is at alpha1 = 5.42e-4 J
    and the angle depends on alpha2 / alpha1, so the result is scaled by alpha1 / 5.42e-4.
    Only the rows without a precursor film are inverted (module doc): an angle below theirs
    is refused with that reason (``extrapolate`` extends the end segment anyway).  ``wall``
    names the liquid-solid wall whose table is inverted (:data:`WALLS`: mirror, the default
    wall; rest, the rest-pressure wall with the core stop)."""
    t = read_table(os.path.join(tables, wall_of(wall)["table"]))
    usable = t["film_fraction"] <= FILM_MAX if "film_fraction" in t else np.ones(len(t["theta"]), bool)
    th, a2 = t["theta"][usable], t["alpha2"][usable]
    order = np.argsort(th)
    th, a2 = th[order], a2[order]
    if theta < th.min() and not usable.all() and not extrapolate:
        first = t["alpha2"][~usable].min()
        raise OutOfRangeError(
            f"theta = {theta:g} deg is below {th.min():.1f} deg, the lowest angle of the calibration "
            f"without a precursor film: from alpha2 = {first:g} J on the first liquid layer wets the "
            f"plate completely and runs out over it while the cap stays at "
            f"{t['theta'][~usable].min():.0f}-{t['theta'][~usable].max():.0f} deg "
            "(docs/calibration.md, 'precursor film'); --extrapolate extends the table anyway")
    out = _check(theta, th.min(), th.max(), "theta", extrapolate)
    value = interpolate(theta, th, a2)
    return {"alpha2": value * alpha1 / ALPHA1_REF, "alpha2_at_ref": value, "extrapolated": out}


def interpolate(x: float, xs, ys) -> float:
    """y at ``x`` on the piecewise-linear curve through (xs, ys) (any order), extended
    linearly beyond its ends by the end segments."""
    order = np.argsort(xs)
    xs, ys = np.asarray(xs)[order], np.asarray(ys)[order]
    if x < xs[0]:
        return float(ys[0] + (x - xs[0]) * (ys[1] - ys[0]) / (xs[1] - xs[0]))
    if x > xs[-1]:
        return float(ys[-1] + (x - xs[-1]) * (ys[-1] - ys[-2]) / (xs[-1] - xs[-2]))
    return float(np.interp(x, xs, ys))


def av_for(eta: float, tables: str = TABLES, extrapolate: bool = False) -> dict:
    """Artificial-viscosity alpha for a bulk viscosity eta (Pa s), interpolated in the table."""
    t = read_table(os.path.join(tables, "eta_vs_av.csv"))
    out = _check(eta, t["eta"].min(), t["eta"].max(), "eta", extrapolate)
    return {"av": interpolate(eta, t["eta"], t["av"]), "extrapolated": out}


def eta_for(av: float, tables: str = TABLES) -> float:
    """The calibrated viscosity (Pa s) of an artificial-viscosity alpha (inverse of av_for)."""
    t = read_table(os.path.join(tables, "eta_vs_av.csv"))
    return interpolate(av, t["av"], t["eta"])


# ------------------------------------------------------------------ collection

def sweep_results(sweeps: str, name: str) -> list:
    """The finished cases (status DONE) of sweep ``name`` under ``sweeps``, rows of its results.csv."""
    path = os.path.join(sweeps, name, "results.csv")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no results table; run 'python -m pylib sweep {name}' first "
                                "(or --collect-only)")
    with open(path) as fh:
        return [r for r in csv.DictReader(fh) if r.get("status") == "DONE"]



def collect(sweeps: str = os.path.join(ROOT, "runs", "sweeps"), out: str = TABLES) -> dict:
    """Build the three tables and their plots from the calibration sweeps' results."""
    os.makedirs(out, exist_ok=True)
    files = {}
    g = sorted(sweep_results(sweeps, "cal_gamma"), key=lambda r: float(r["alpha1"]))
    cols = {"alpha1": [float(r["alpha1"]) for r in g], "gamma": [float(r["gamma"]) for r in g],
            "gamma_err": [float(r["gamma_err"]) for r in g], "rho_bulk": [float(r["rho_bulk"]) for r in g]}
    files["gamma"] = write_csv(os.path.join(out, "gamma_vs_alpha1.csv"), cols, digits=6)
    f = fitting.fit_linear(np.array(cols["alpha1"]), np.array(cols["gamma"]))
    fig, ax = plots.figure()
    ax.errorbar(np.array(cols["alpha1"]) * 1e4, cols["gamma"], yerr=cols["gamma_err"], fmt="o", label="slab (Kirkwood-Buff)")
    xs = np.linspace(0, max(cols["alpha1"]) * 1.05, 50)
    ax.plot(xs * 1e4, f.slope * xs + f.intercept, "k--", lw=0.8,
            label=f"gamma = {f.slope:.4g} alpha1 {f.intercept:+.3g}")
    ax.axhline(0.28, color="C3", lw=0.6, ls=":", label="Table 3.1: 0.28 N/m")
    ax.set_xlabel("alpha1 [1e-4 J]")
    ax.set_ylabel("gamma [N/m]")
    ax.legend(fontsize=8)
    files["gamma_png"] = plots.save(fig, os.path.join(out, "gamma_vs_alpha1.png"))

    e = sorted(sweep_results(sweeps, "cal_eta"), key=lambda r: float(r["av"]))
    cols = {"av": [float(r["av"]) for r in e], "eta": [float(r["eta_curv"]) for r in e],
            "eta_err": [float(r["sigma_eta_curv"]) for r in e],
            "eta_eq42": [float(r["eta_mean"]) for r in e], "eta_eq42_err": [float(r["sigma_eta_mean"]) for r in e],
            "slip_lo": [float(r["slip_lo"]) for r in e], "slip_hi": [float(r["slip_hi"]) for r in e]}
    files["eta"] = write_csv(os.path.join(out, "eta_vs_av.csv"), cols, digits=6)
    fig, ax = plots.figure()
    ax.errorbar(cols["av"], cols["eta"], yerr=cols["eta_err"], fmt="o-", label="profile curvature (bulk)")
    ax.errorbar(cols["av"], cols["eta_eq42"], yerr=cols["eta_eq42_err"], fmt="s", mfc="none",
                label="Eq. 4.2 (mean velocity, assumes no slip)")
    for v in (0.013, 0.04, 0.185):
        ax.axhline(v, color="C3", lw=0.5, ls=":")
    ax.text(0.02, 0.042, "thesis 0.013, 0.04, 0.185 Pa s", color="C3", fontsize=7)
    ax.set_xlabel("artificial viscosity alpha")
    ax.set_ylabel("eta [Pa s]")
    ax.legend(fontsize=8)
    files["eta_png"] = plots.save(fig, os.path.join(out, "eta_vs_av.png"))

    files.update(collect_theta(sweeps, out))
    for wall in WALLS:
        if wall != "mirror" and os.path.exists(os.path.join(sweeps, WALLS[wall]["sweep"], "results.csv")):
            files.update({f"{k}_{wall}": v for k, v in collect_theta(sweeps, out, wall=wall).items()})
    return files


def row_value(r, key):
    """A sweep row's value, NaN where it has none (a thin drop has no circle angle)."""
    v = r.get(key)
    return float(v) if v not in (None, "") else float("nan")



def circle_or_area(r, key: str = "theta") -> float:
    """A sessile row's ``key`` (theta, theta_err, theta_std) of the circle, or of the area/base
    estimate (theta_area...) where the drop was too thin for a circle."""
    circle = np.isfinite(row_value(r, "theta"))
    return row_value(r, key if circle else key.replace("theta", "theta_area"))


def collect_theta(sweeps: str, out: str = TABLES, wall: str = "mirror") -> dict:
    """The sessile table of a wall (``theta_vs_alpha2.csv`` for the default wall, with the
    area/base estimate and the precursor film where the runs have them) and its plot, from its
    sweep (``cal_theta``, ``cal_theta_rest``).  A thin drop, which gets no circle angle, enters
    with its area/base angle (``method`` area, the error its frames' standard error)."""
    files = {}
    w = wall_of(wall)
    s = sorted(sweep_results(sweeps, w["sweep"]), key=lambda r: float(r["alpha2"]))
    s = [r for r in s if np.isfinite(row_value(r, "theta")) or np.isfinite(row_value(r, "theta_area"))]
    circle = [np.isfinite(row_value(r, "theta")) for r in s]
    cols = {"alpha2": [float(r["alpha2"]) for r in s],
            "theta": [circle_or_area(r, "theta") for r in s],
            "theta_err": [circle_or_area(r, "theta_err") for r in s],
            "theta_std": [circle_or_area(r, "theta_std") for r in s],
            "method_circle": [1.0 if c else 0.0 for c in circle]}
    # the area/base estimate, the precursor film and the paired share (pylib.measure.sessile), where the runs have them
    for k in ("theta_area", "film_fraction", "film_reach", "paired_fraction"):
        if all(r.get(k) not in (None, "") for r in s):
            cols[k] = [float(r[k]) for r in s]
    files["theta"] = write_csv(os.path.join(out, w["table"]), cols, digits=6)
    fig, ax = plots.figure()
    ax.errorbar(np.array(cols["alpha2"]) * 1e4, cols["theta"], yerr=cols["theta_std"], fmt="o-", label="sessile drop")
    if "theta_area" in cols:
        ax.plot(np.array(cols["alpha2"]) * 1e4, cols["theta_area"], "s--", ms=3, label="area/base estimate")
    ax.axvline(5.69, color="C3", lw=0.6, ls=":", label="Table 3.1 alpha2")
    ax.set_xlabel("alpha2 [1e-4 J]")
    ax.set_ylabel("static contact angle [deg]")
    ax.legend(fontsize=8, loc="lower left")
    if "film_fraction" in cols:
        twin = ax.twinx()
        twin.plot(np.array(cols["alpha2"]) * 1e4, 100 * np.array(cols["film_fraction"]), "^:", color="C2")
        twin.set_ylabel("precursor film [% of the particles]", color="C2")
    ax.set_title(f"wall: {wall}", fontsize=9)
    files["theta_png"] = plots.save(fig, os.path.join(out, w["table"].replace(".csv", ".png")))
    return files


def identify(gamma=None, theta=None, eta=None, tables: str = TABLES, extrapolate: bool = False,
             wall: str = "mirror") -> dict:
    """The model constants for target ``gamma`` (N/m), ``theta`` (deg), ``eta`` (Pa s):
    ``{'alpha1': ..., 'alpha2': ..., 'av': ...}`` for the targets given (alpha2 at the
    alpha1 found, else at the reference); :class:`OutOfRangeError` outside the tables."""
    out = {}
    alpha1 = ALPHA1_REF
    if gamma is not None:
        out["alpha1"] = alpha1_for(gamma, tables, extrapolate)
        alpha1 = out["alpha1"]["alpha1"]
    if theta is not None:
        out["alpha2"] = alpha2_for(theta, alpha1, tables, extrapolate, wall)
    if eta is not None:
        out["av"] = av_for(eta, tables, extrapolate)
    return out


def deck_variables(identified: dict, gamma=None, eta=None, wall: str = "mirror") -> str:
    """The ``-var`` options that give a deck the constants of :func:`identify` (and the wall
    its table was measured with)."""
    line = [wall_of(wall)["vars"]] if wall_of(wall)["vars"] and "alpha2" in identified else []
    if "alpha1" in identified:
        line.append(f"-var alpha1 {identified['alpha1']['alpha1']:.4g}")
    if "alpha2" in identified:
        line.append(f"-var alpha2 {identified['alpha2']['alpha2']:.4g}")
    if "av" in identified:
        line.append(f"-var av {identified['av']['av']:.4g} -var eta_cal {eta:g}")
    if gamma is not None:
        line.append(f"-var gamma_cal {gamma:g}")
    return " ".join(line)

"""The angle-vs-Ca table of a set of tube runs (the main job; thesis Figs. 5.3, 5.5).

For every run folder under a root (as the tube sweeps lay them out: the shared
equilibrium ``equil.dump`` in the root, one ``<direction>_U<U>_eta<eta*>`` folder per
run, each analysed by ``python -m pylib tube``), one row:

- ``theta_s``: the static angle, the meniscus angle averaged over the last third of the
  equilibration (both walls), with the liquid's noise floor at rest;
- ``theta_d``: the dynamic angle, averaged over the frames after ``t_start`` (default: the
  last third of the run), with the standard error of its mean from blocking and the
  steadiness verdict of the window (``steady`` / ``transient``: a transient is not a
  dynamic angle, and :func:`group_fits` leaves it out);
- ``v_t``: the mean contact-line speed over the same frames (slope of a straight-line fit
  of the contact-line height against time: unbiased by stick-slip noise), and
  ``Ca = eta |v_t| / gamma`` with eta, gamma from meta.json (docs/calibration.md);
  ``Ca_U`` the same from the substrate speed;
- ``cos_diff = |cos theta_d - cos theta_s|`` (Eq. 2.9); the liquid's noise while it moves;
- per eta*, the Cox-Voinov slope 9 ln(L/L_s) of theta_d^3 - theta_s^3 against the signed Ca
  (:func:`cox_voinov_fits`; ``tube_cox_voinov.png``).

Writes ``tube_table.csv``, ``tube_table.json`` and ``tube_angles_vs_ca.png`` (dynamic
angle against Ca, advancing and receding, with and without the IVF, the static angle
as a line) and ``tube_angles_vs_time.png`` beside them.
"""
from __future__ import annotations

import glob
import json
import math
import os

import numpy as np

from .. import io, report
from ..core.fit import fit_cox_voinov, fit_dynamic_angle
from ..io import read_csv, write_csv, write_json
from ..measure import analyse
from ..measure.tube import TubeMeniscus
from ..report import tube_table as table_plots


def static_angle(root: str) -> dict:
    """Meniscus angle at the end of the equilibration (``root/equil.dump``, its last third),
    with the blocked standard error, the steadiness verdict and the liquid's noise floor at
    rest (:class:`TubeMeniscus` summary)."""
    dump = os.path.join(root, "equil.dump")
    if not os.path.exists(dump):
        raise FileNotFoundError(f"{dump}: no equilibration dump; run the tube deck with -var out {root}")
    a = TubeMeniscus(dump).run()
    t = a.results.time
    s = a.results.summary
    return {"theta_s": s["theta_mean"], "theta_s_err": s["theta_mean_err"], "n": s["n_frames"],
            "steady": s["steady"], "theta_s_drift": s.get("theta_drift"),
            "noise_rms": s["noise_rms"], "noise_median": s["noise_median"],
            "column_vy": float(np.nanmean(a.results.v_column[t >= s["t_start"]])),
            "Ca_noise": s["Ca_noise"]}


def run_row(run_dir: str, t_start, theta_s: float) -> dict:
    """One table row from a run folder: the :class:`TubeMeniscus` summary over the window
    from ``t_start`` (None: the last third of the run)."""
    meta = io.read_meta(run_dir)
    a = analyse("tube", run_dir, t_start=t_start)
    report.write(a)
    s = a.results.summary
    if s["n_frames"] < 8:
        raise io.NotConvergedError(f"{run_dir}: {s['n_frames']} frames after t = {s['t_start']} s; run longer")
    theta_d = s["theta_mean"]
    return {"run": os.path.basename(run_dir), "direction": meta.get("direction"), "U": meta.get("U"),
            "etastar": meta.get("etastar"), "L0": meta.get("L0"), "eta": meta.get("eta"),
            "theta_s": theta_s, "theta_d": theta_d, "theta_d_err": s["theta_mean_err"],
            "theta_d_std": s["theta_mean_std"], "steady": s["steady"],
            "steady_strict": s.get("steady_strict", s["steady"]),
            "theta_drift": s.get("theta_drift", float("nan")), "theta_d_sys": s.get("theta_sys", float("nan")),
            "v_t": s["v_cl"], "Ca": s["Ca_mean"], "Ca_U": (meta.get("eta") or float("nan")) * meta["U"] / meta["gamma"]
            if meta.get("gamma") else float("nan"),
            "cos_diff": abs(math.cos(math.radians(theta_d)) - math.cos(math.radians(theta_s))),
            "noise_rms": s["noise_rms"], "column_minus_substrate": s["column_minus_substrate"],
            "n_frames": s["n_frames"], "t_start": s["t_start"],
            "seed": meta.get("seed") if meta.get("vnoise") else None}


def add_seed_spread(rows) -> list:
    """Each row gains ``theta_d_sd``, the seed-to-seed standard deviation of theta_d over the
    runs of its case (the same direction, U, eta*, L0 and eta; repeats differ only by their
    velocity-noise seed), NaN for a case run once, and ``n_seeds``; ``theta_d_unc`` is the larger
    of the blocked error and that spread, the one an "n sigma" claim should use."""
    key = ("direction", "U", "etastar", "L0", "eta")
    cases = {}
    for r in rows:
        cases.setdefault(tuple(r[k] for k in key), []).append(r["theta_d"])
    for r in rows:
        th = cases[tuple(r[k] for k in key)]
        r["n_seeds"] = len(th)
        r["theta_d_sd"] = float(np.std(th, ddof=1)) if len(th) > 1 else float("nan")
        r["theta_d_unc"] = float(np.nanmax([r["theta_d_err"], r["theta_d_sd"]]))
    return rows


def ivf_effects(rows) -> list:
    """The IVF's effect on the dynamic angle, theta_d(eta*) - theta_d(0), per direction and
    eta* > 0, from runs paired by seed (the same velocity noise with and without the IVF, see
    the tube deck's ``vnoise``/``seed``): the mean over the seeds, their standard deviation
    (the run-to-run spread) and its standard error; one seed gives no spread (NaN)."""
    by = {(r["direction"], r["etastar"], r.get("seed")): r["theta_d"] for r in rows}
    out = []
    for direction in ("advancing", "receding"):
        for eta in sorted({r["etastar"] for r in rows if r["etastar"]}):
            d = [by[(direction, eta, s)] - by[(direction, 0.0, s)] for (dd, e, s) in sorted(by, key=str)
                 if dd == direction and e == eta and (direction, 0.0, s) in by]
            if not d:
                continue
            std = float(np.std(d, ddof=1)) if len(d) > 1 else float("nan")
            out.append({"direction": direction, "etastar": eta, "n_seeds": len(d), "effect": float(np.mean(d)),
                        "effect_std": std, "effect_err": std / math.sqrt(len(d)) if len(d) > 1 else float("nan"),
                        "effects": d})
    return out


def tube_table(root: str, t_start: float = None, out: str = None) -> dict:
    """Build the table of every run under ``root``; returns the files written."""
    runs = sorted(d for d in glob.glob(os.path.join(root, "*_U*_eta*")) if os.path.isdir(d)
                  and os.path.exists(os.path.join(d, "tube.dump")))
    if not runs:
        raise FileNotFoundError(f"{root}: no tube run folders (<direction>_U<U>_eta<eta*>)")
    st = static_angle(root)
    rows = []
    for d in runs:
        rows.append(run_row(d, t_start, st["theta_s"]))
    add_seed_spread(rows)
    out = out or root
    os.makedirs(out, exist_ok=True)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    fits = group_fits(rows, st["theta_s"])
    cv = cox_voinov_fits(rows, st["theta_s"])
    files = {"csv": write_csv(os.path.join(out, "tube_table.csv"), cols),
             "json": write_json(os.path.join(out, "tube_table.json"),
                                {"static": st, "runs": rows, "fits": fits,
                                 "cox_voinov": cv, "ivf_effects": ivf_effects(rows)})}
    files["plot"] = table_plots.plot_angles_vs_ca(os.path.join(out, "tube_angles_vs_ca.png"), rows, st)
    files["fit_plot"] = table_plots.plot_fits(os.path.join(out, "tube_cosdiff_vs_ca.png"), rows, fits)
    files["cox_voinov_plot"] = table_plots.plot_cox_voinov(os.path.join(out, "tube_cox_voinov.png"), rows, cv,
                                                           st["theta_s"])
    tables = meniscus_tables(runs)
    files.update(table_plots.plot_pooled_histograms(out, pooled_frames(tables, rows), st["theta_s"]))
    files["time_plot"] = table_plots.plot_angles_vs_time(os.path.join(out, "tube_angles_vs_time.png"),
                                                         angle_series(tables))
    return files


def cox_voinov_fits(rows, theta_s: float) -> list:
    """Per eta* and per direction (and both directions together), the Cox-Voinov slope
    k = 9 ln(L/L_s) of theta_d^3 - theta_s^3 against the signed Ca (advancing > 0), over
    the steady runs, weighted by each run's error (blocked standard error and half the drift
    over its window, in quadrature)."""
    out = []
    for eta in sorted({r["etastar"] for r in rows}):
        for direction in ("advancing", "receding", "both"):
            g = [r for r in rows if r["etastar"] == eta and r.get("steady") != "transient"
                 and (direction == "both" or r["direction"] == direction)]
            if len(g) < 2 or not eta:
                continue
            sign = [1.0 if r["direction"] == "advancing" else -1.0 for r in g]
            err = [math.hypot(r["theta_d_err"], r.get("theta_d_sys") or 0.0) for r in g]
            try:
                f = fit_cox_voinov([s_ * r["Ca"] for s_, r in zip(sign, g)], [r["theta_d"] for r in g],
                                   theta_s, err).as_dict()
            except ValueError as e:
                f = {"error": str(e)}
            out.append(dict(f, etastar=eta, direction=direction, runs=[r["run"] for r in g]))
    return out


def group_fits(rows, theta_s: float) -> list:
    """Eq. 2.9 and Seebergh-Berg power laws, ``|cos th_d - cos th_s| (/(1 + cos th_s)) = A Ca^B``,
    over the run means of each (direction, eta*) group with at least 3 steady runs."""
    out = []
    for key in sorted({(r["direction"], r["etastar"]) for r in rows}):
        g = [r for r in rows if (r["direction"], r["etastar"]) == key and r.get("steady") != "transient"]
        if len(g) < 3:
            continue
        ca, th = [r["Ca"] for r in g], [r["theta_d"] for r in g]
        item = {"direction": key[0], "etastar": key[1], "n_runs": len(g)}
        for form in ("eq2.9", "seebergh_berg"):
            try:
                item[form] = fit_dynamic_angle(ca, th, theta_s, form).as_dict()
            except (ValueError, np.linalg.LinAlgError) as err:
                item[form] = {"error": str(err)}
        out.append(item)
    return out


def meniscus_tables(runs) -> dict:
    """Each run's per-frame meniscus table (``analysis/tube_meniscus.csv``), by folder name."""
    return {os.path.basename(d): read_csv(os.path.join(d, "analysis", "tube_meniscus.csv")) for d in runs}


def pooled_frames(tables: dict, rows) -> dict:
    """Every frame's (Ca, theta) after its run's t_start, pooled over the runs of each
    (direction, eta*) group with at least 2 runs: {(direction, eta*): (Ca, theta, n_runs)};
    ``tables`` from :func:`meniscus_tables`."""
    groups = {}
    for r in rows:
        groups.setdefault((r["direction"], r["etastar"]), []).append(r)
    pooled = {}
    for key, members in sorted(groups.items()):
        if len(members) < 2:
            continue
        ca, th = [], []
        for r in members:
            m = tables[r["run"]]
            keep = np.asarray(m["time"], float) >= r["t_start"]
            ca.append(np.asarray(m["Ca"], float)[keep])
            th.append(np.asarray(m["theta_mean"], float)[keep])
        pooled[key] = (np.concatenate(ca), np.concatenate(th), len(members))
    return pooled


def angle_series(tables: dict) -> list:
    """Every run's (folder name, time [s], both walls' mean angle [deg]), in folder order."""
    return [(name, np.asarray(m["time"], float), np.asarray(m["theta_mean"], float))
            for name, m in tables.items()]


def summary_line(files) -> str:
    d = json.load(open(files["json"]))
    parts = [f"{r['direction'][:3]} eta*={r['etastar']:g}: {r['theta_d']:.1f} deg at Ca {r['Ca']:.2g}"
             for r in d["runs"]]
    return f"tube table: static {d['static']['theta_s']:.1f} deg; " + "; ".join(parts)

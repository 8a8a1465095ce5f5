"""The slip length of the interfacial viscous force (thesis Eq. 3.29; docs/tube.md, "A slip
length that means something").

For every channel run under a root (gravity-driven flow between two plates,
``inputs/channel.in``, as the ``channel_slip`` sweep lays them out), one row: the spacing L0,
eta*, the bulk viscosity (meta.json ``eta``), the slip length measured from the steady profile
(:class:`pylib.measure.channel.ChannelProfile`: the distance beyond the wall surface at which the
fitted parabola vanishes, averaged over the two walls, with its error from the fit covariance),
Eq. 3.29's prediction Ls = (eta/eta* - 1) L0/2 and their ratio, the viscosity from the profile's
curvature and the steadiness of the flow.  Per spacing a straight-line fit of the measured Ls
against eta L0 / (2 eta*) gives its slope (1 for Eq. 3.29) and offset (-L0/2 for Eq. 3.29).
Writes ``slip_table.csv`` / ``.json`` and ``slip_vs_eq329.png``.
"""
from __future__ import annotations

import glob
import math
import os

import numpy as np

from .. import io, report
from ..io import write_csv, write_json
from ..measure import analyse
from ..report import plots


def eq329_slip(eta: float, etastar: float, L0: float) -> float:
    """Eq. 3.29 solved for the slip length: eta* = eta L0 / (L0 + 2 Ls)."""
    return (eta / etastar - 1.0) * L0 / 2.0


def run_row(run_dir: str, t_start: float) -> dict:
    meta = io.read_meta(run_dir)
    a = analyse("channel", run_dir, t_start=t_start)
    report.write(a)
    s = a.results.summary
    eta, es, L0 = meta["eta"], meta["etastar"], meta["L0"]
    pred = eq329_slip(eta, es, L0)
    return {"run": os.path.basename(run_dir), "L0": L0, "etastar": es, "eta": eta,
            "Ls": s["Ls"], "Ls_err": s["sigma_Ls"], "Ls_fixed_curvature": s.get("Ls_eta_meta"),
            "Ls_eq329": pred, "ratio": s["Ls"] / pred, "x_eq329": eta * L0 / (2.0 * es),
            "eta_curv": s["eta_curv"], "eta_curv_err": s["sigma_eta_curv"], "steady": s["steady"]}


def slip_table(root: str, t_start: float = 0.035, out: str = None) -> dict:
    """The table of every channel run under ``root``, the profiles averaged from ``t_start``
    (default 35 ms: the 1.2 mm channel's flow is steady by then at eta = 0.04 Pa s, and
    sooner for more viscous liquids); returns the files written."""
    runs = sorted(os.path.dirname(p) for p in glob.glob(os.path.join(root, "**", "channel.dump"), recursive=True))
    if not runs:
        raise FileNotFoundError(f"{root}: no channel runs (channel.dump)")
    rows = [run_row(d, 0.035 if t_start is None else t_start) for d in runs]
    fits = []
    for L0 in sorted({r["L0"] for r in rows}):
        g = [r for r in rows if r["L0"] == L0]
        if len(g) >= 2:
            x = np.array([r["x_eq329"] for r in g])
            y = np.array([r["Ls"] for r in g])
            w = 1.0 / np.array([max(r["Ls_err"], 1e-12) for r in g]) ** 2
            (slope, offset), cov = np.polyfit(x, y, 1, w=np.sqrt(w), cov="unscaled") if len(g) > 2 else (np.polyfit(x, y, 1), None)
            fits.append({"L0": L0, "slope": float(slope), "offset_L0": float(offset / L0),
                         "slope_err": float(math.sqrt(cov[0, 0])) if cov is not None else None,
                         "offset_err_L0": float(math.sqrt(cov[1, 1]) / L0) if cov is not None else None,
                         "n_runs": len(g)})
    out = out or root
    os.makedirs(out, exist_ok=True)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    files = {"csv": write_csv(os.path.join(out, "slip_table.csv"), cols),
             "json": write_json(os.path.join(out, "slip_table.json"), {"runs": rows, "fits": fits})}
    files["plot"] = plot_slip(os.path.join(out, "slip_vs_eq329.png"), rows)
    return files


def plot_slip(path: str, rows) -> str:
    fig, ax = plots.figure(size=(5.2, 4.0))
    for k, L0 in enumerate(sorted({r["L0"] for r in rows})):
        g = [r for r in rows if r["L0"] == L0]
        ax.errorbar([1e3 * r["Ls_eq329"] for r in g], [1e3 * r["Ls"] for r in g],
                    yerr=[1e3 * r["Ls_err"] for r in g], fmt="o", color=f"C{k}", label=f"L0 = {L0:g} m")
    top = 1.1e3 * max(max(r["Ls"], r["Ls_eq329"]) for r in rows)
    ax.plot([0, top], [0, top], "k--", lw=0.8, label="Eq. 3.29")
    ax.set_xlabel("Eq. 3.29: (eta/eta* - 1) L0/2 [mm]")
    ax.set_ylabel("measured slip length [mm]")
    ax.legend(fontsize=8)
    return plots.save(fig, path)


def summary_line(files: dict) -> str:
    import json
    d = json.load(open(files["json"]))
    fits = ", ".join(f"L0 {f['L0']:g}: slope {f['slope']:.2f}, offset {f['offset_L0']:+.2f} L0" for f in d["fits"])
    return f"slip table: {len(d['runs'])} runs; {fits}"

"""The IVF's slip length from Couette runs (docs/tube.md "The slip length from
a Couette flow").

For every Couette run under the roots (``inputs/couette.in``, the ``couette_slip`` and
``couette_checks`` sweeps), one row: the liquid (eta, meta.json), eta*, the spacing, the gap W,
the wall speed U, the seed, the slip length from the line's slope (both walls together) and each
wall's, the drag u'W/U, Eq. 3.29's Ls = (eta/eta* - 1) L0/2 and the window
(:class:`pylib.measure.couette.CouetteSlip`).  Runs that differ only by their seed form one
group, whose seed-to-seed standard deviation is given beside the blocked errors.  Writes
``<name>.csv`` / ``.json`` and ``<name>_vs_L0.png`` (name: couette_table by default).
"""
from __future__ import annotations

import glob
import os

import numpy as np

from .. import io, report
from ..io import write_csv, write_json
from ..measure import analyse
from ..report import plots

KEYS = ("eta", "etastar", "Ls_set", "L0", "W", "U")


def run_row(run_dir: str, **params) -> dict:
    meta = io.read_meta(run_dir)
    a = analyse("couette", run_dir, **params)
    report.write(a)
    s = a.results.summary
    row = {"run": os.path.relpath(run_dir), "eta": meta["eta"], "etastar": meta["etastar"], "L0": meta["L0"],
           "Ls_set": meta.get("Ls", -1.0), "W": s["W"], "U": s["U"], "vnoise": meta.get("vnoise", 0.0),
           "seed": meta.get("seed")}
    row.update({k: s[k] for k in ("Ls", "Ls_err", "Ls_lo", "Ls_lo_err", "Ls_hi", "Ls_hi_err", "drag",
                                  "drag_err", "Ls_eq329", "t_start", "t_end", "n_frames", "steady")})
    row["Ls_L0"] = s["Ls"] / meta["L0"]
    return row


def seed_groups(rows) -> list:
    """Rows that share eta, eta*, L0, W and U: mean, blocked error (the largest of the group) and
    seed-to-seed standard deviation of Ls (None for a single run)."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in KEYS), []).append(r)
    out = []
    for key, g in sorted(groups.items()):
        ls = np.array([r["Ls"] for r in g])
        out.append({**dict(zip(KEYS, key)), "n_runs": len(g), "Ls": float(ls.mean()),
                    "Ls_err": float(max(r["Ls_err"] for r in g)),
                    "Ls_sd": float(ls.std(ddof=1)) if len(g) > 1 else None,
                    "Ls_eq329": g[0]["Ls_eq329"], "drag": float(np.mean([r["drag"] for r in g])),
                    "steady": all(r["steady"] == "steady" for r in g)})
    return out


def couette_table(roots, out: str = ".", name: str = "couette_table", **params) -> dict:
    """The table of every Couette run under ``roots``; returns the files written."""
    runs = sorted({os.path.dirname(p) for root in roots
                   for p in glob.glob(os.path.join(root, "**", "couette.dump"), recursive=True)})
    if not runs:
        raise FileNotFoundError(f"{', '.join(roots)}: no Couette runs (couette.dump)")
    rows = [run_row(d, **params) for d in runs]
    groups = seed_groups(rows)
    os.makedirs(out, exist_ok=True)
    files = {"csv": write_csv(os.path.join(out, f"{name}.csv"), {k: [r[k] for r in rows] for k in rows[0]}),
             "json": write_json(os.path.join(out, f"{name}.json"), {"runs": rows, "groups": groups})}
    files["plot"] = plot_slip(os.path.join(out, f"{name}_vs_L0.png"), groups)
    return files


def plot_slip(path: str, groups) -> str:
    """Ls against L0 per liquid and IVF setting (eta with eta*, or with the slip length set by
    -var Ls), measured and by Eq. 3.29, for the gap and wall speed most groups share."""
    fig, ax = plots.figure(size=(5.6, 4.2))
    W, U = max({(g["W"], g["U"]) for g in groups}, key=lambda wu: sum((g["W"], g["U"]) == wu for g in groups))
    shown = [g for g in groups if (g["W"], g["U"]) == (W, U) and g["etastar"]]

    def setting(g):
        return (g["eta"], "Ls", g["Ls_set"]) if g["Ls_set"] >= 0 else (g["eta"], "eta*", g["etastar"])

    for k, key in enumerate(sorted({setting(g) for g in shown})):
        g = sorted((x for x in shown if setting(x) == key), key=lambda x: x["L0"])
        L0 = np.array([x["L0"] for x in g]) * 1e6
        err = [max(x["Ls_err"], x["Ls_sd"] or 0.0) * 1e6 for x in g]
        what = f"Ls = {key[2] * 1e6:g} um set" if key[1] == "Ls" else f"eta* {key[2]:g} Pa s"
        ax.errorbar(L0, [x["Ls"] * 1e6 for x in g], yerr=err, fmt="o-", color=f"C{k}",
                    label=f"eta {key[0]:g} Pa s, {what}")
        ax.plot(L0, [x["Ls_eq329"] * 1e6 for x in g], "--", color=f"C{k}", lw=0.8)
    ax.plot([], [], "k--", lw=0.8, label="Eq. 3.29 (dashed, same colour)")
    ax.set_title(f"Couette, W = {W * 1e3:g} mm, U = {U:g} m/s", fontsize=9)
    ax.set_xlabel("L0 [um]")
    ax.set_ylabel("slip length [um]")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.legend(fontsize=7)
    return plots.save(fig, path)


def summary_line(files: dict) -> str:
    import json
    d = json.load(open(files["json"]))
    parts = [f"eta {g['eta']:g} eta* {g['etastar']:.4g} L0 {g['L0']:g} W {g['W'] * 1e3:g} mm U {g['U']:g}: "
             f"Ls {g['Ls'] * 1e6:.3g} +- {g['Ls_err'] * 1e6:.2g} um"
             + (f" (sd {g['Ls_sd'] * 1e6:.2g} over {g['n_runs']})" if g["Ls_sd"] is not None else "")
             for g in d["groups"]]
    return "couette table:\n  " + "\n  ".join(parts)

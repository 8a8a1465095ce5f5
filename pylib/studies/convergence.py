"""The tube's angles against the spacing (docs/tube.md "A resolved slip in the
tube").

Each source is ``CASE=ROOT``: a tube sweep folder holding ``tube_table.json`` (``python -m pylib
tube-table ROOT``), all of its runs at one spacing, at one speed.  One row per (case, spacing):
the static angle, the advancing and the receding angle, each with its blocked error ``_err`` and
its seed-to-seed standard deviation ``_sd`` (NaN for a single seed).  Per case, with three
spacings halving, Richardson's extrapolation of each angle: the observed order
p = log2((f1 - f2)/(f2 - f3)) and f* = f3 + (f3 - f2)/(2^p - 1), its error |f* - f3| (the finest
run's discretisation error); with two spacings only the difference between them.  Writes
``<name>.csv`` and ``<name>.json``.
"""
from __future__ import annotations

import json
import math
import os

import numpy as np

from ..io import write_csv, write_json

ANGLES = ("theta_s", "theta_adv", "theta_rec")


def table_rows(case: str, root: str, speed: float | None = None) -> list:
    """The rows of one tube table: per spacing, the static, advancing and receding angles at
    ``speed`` (m/s; None: the table's only speed)."""
    with open(os.path.join(root, "tube_table.json")) as fh:
        d = json.load(fh)
    runs = [r for r in d["runs"] if r["etastar"]]
    speeds = sorted({r["U"] for r in runs})
    if speed is None:
        if len(speeds) != 1:
            raise ValueError(f"{root}: runs at {speeds} m/s; give the speed")
        speed = speeds[0]
    out = []
    for L0 in sorted({r["L0"] for r in runs}):
        row = {"case": case, "L0": L0, "U": speed, "theta_s": d["static"]["theta_s"],
               "theta_s_err": d["static"].get("theta_s_err", float("nan")), "theta_s_sd": float("nan")}
        for direction, name in (("advancing", "theta_adv"), ("receding", "theta_rec")):
            g = [r for r in runs if r["L0"] == L0 and r["U"] == speed and r["direction"] == direction]
            th = np.array([r["theta_d"] for r in g])
            row[name] = float(th.mean()) if len(th) else float("nan")
            row[f"{name}_err"] = float(max(r["theta_d_err"] for r in g)) if g else float("nan")
            row[f"{name}_sd"] = float(th.std(ddof=1)) if len(th) > 1 else float("nan")
        out.append(row)
    return out


def richardson(L0, values) -> dict:
    """Richardson's extrapolation of ``values`` at spacings ``L0`` (sorted coarse to fine,
    halving): three spacings give the observed order and the limit, two only the difference."""
    L0, f = np.asarray(L0, float), np.asarray(values, float)
    order = np.argsort(-L0)
    L0, f = L0[order], f[order]
    if len(f) < 2 or not np.all(np.isfinite(f)):
        return {"n_spacings": int(len(f))}
    out = {"n_spacings": int(len(f)), "finest": float(f[-1]), "last_change": float(f[-1] - f[-2])}
    if len(f) >= 3:
        f1, f2, f3 = f[-3:]
        ratio = (f1 - f2) / (f2 - f3) if f2 != f3 else float("inf")
        if ratio > 1.0 and math.isfinite(ratio) and np.allclose(L0[-3:-1] / L0[-2:], 2.0, rtol=1e-6):
            p = math.log2(ratio)
            limit = f3 + (f3 - f2) / (2.0 ** p - 1.0)
            out.update({"order": p, "limit": limit, "limit_err": abs(limit - f3)})
        else:
            out["note"] = "not converging monotonically over the three spacings: no extrapolation"
    return out


def convergence_table(sources, out: str = ".", name: str = "convergence", speed: float | None = None) -> dict:
    """``sources``: ``CASE=ROOT`` strings.  Returns the files written."""
    rows = []
    for src in sources:
        case, sep, root = src.partition("=")
        if not sep:
            raise ValueError(f"{src!r}: give CASE=ROOT")
        rows += table_rows(case, root, speed)
    extrapolated = []
    for case in sorted({r["case"] for r in rows}):
        g = sorted((r for r in rows if r["case"] == case), key=lambda r: -r["L0"])
        for a in ANGLES:
            extrapolated.append({"case": case, "angle": a, **richardson([r["L0"] for r in g], [r[a] for r in g])})
    os.makedirs(out, exist_ok=True)
    cols = ["L0", "case", "U"] + [f"{a}{s}" for a in ANGLES for s in ("", "_err", "_sd")]
    return {"csv": write_csv(os.path.join(out, f"{name}.csv"), {c: [r[c] for r in rows] for c in cols}),
            "json": write_json(os.path.join(out, f"{name}.json"), {"rows": rows, "extrapolated": extrapolated})}


def summary_line(files: dict) -> str:
    with open(files["json"]) as fh:
        d = json.load(fh)
    parts = []
    for e in d["extrapolated"]:
        if "limit" in e:
            parts.append(f"{e['case']} {e['angle']}: {e['limit']:.2f} +- {e['limit_err']:.2f} deg (order {e['order']:.2f})")
        elif "last_change" in e:
            parts.append(f"{e['case']} {e['angle']}: finest {e['finest']:.2f} deg, last halving {e['last_change']:+.2f}")
    return "convergence:\n  " + "\n  ".join(parts)

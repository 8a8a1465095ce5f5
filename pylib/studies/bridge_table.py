"""The table and plots of a set of bridge runs (thesis Figs. 6.6, 6.7).

For every run folder under a root (``<root>/**/<mode>_U<U>_floor<floor>/`` as
inputs/bridge.in and the bridge sweeps lay them out, each analysed by
``python -m pylib bridge``), one row from meta.json and ``analysis/bridge_summary.json``:
U, mode, alpha2top, alpha2bot, the wall (and the contact angles they give, from the sessile
calibration of the run's wall at its spacing, :func:`wall_table`, and of the earlier wall), the repeat's seed, the rupture mode at the 3 mm gap and at the end, rupture time and gap, omega (top,
bottom, satellites), the satellite sizes.  Writes ``bridge_table.csv`` / ``.json`` and
``bridge_repeats.csv`` (when cases were repeated with different seeds: omega (at the last
frame and at rupture) and the rupture gap averaged over the repeats, with their spread), ``bridge_rupture_map.png`` (rupture gap against U per wettability, the not-ruptured runs at
the top of the frame, open, and the runs whose liquid let go of a substrate as crosses: Fig. 6.6's information) and ``bridge_transfer.png`` (omega against
theta_bottom per U: Fig. 6.7).
"""
from __future__ import annotations

import glob
import json
import os

from .. import io, report
from ..io import write_csv, write_json
from ..measure import analyse
from ..report import plots
from .calibrate import TABLES, WALLS, interpolate, read_table


#: the sessile calibration of today's (energy-consistent) wall, and of the earlier one
CURRENT_WALL_TABLE, OLD_WALL_TABLE = "theta_vs_alpha2.csv", "theta_vs_alpha2_oldwall.csv"


def wall_table(meta: dict):
    """The sessile calibration table of a run's liquid-solid wall (calibrate.WALLS): the
    rest-pressure wall's at the run's spacing (its tables are at 2.5e-5 and 5e-5 m, with the core
    of h_c = 0.5 L0), the mirror's (CURRENT_WALL_TABLE) for the mirror, the following wall's with
    one pressure per type (with the core of 0.5 L0 at 5e-5 m), both with the core of 0.8 L0 at
    5e-5 m, None for a wall, core or spacing with no calibration (adami, follow: their angles
    are then NaN, not the mirror's)."""
    wall = meta.get("wallbc") or "mirror"
    coarse = float(meta.get("L0", 0.0)) > 3.75e-5
    core = float(meta.get("wallcoreh", 0.5)) if float(meta.get("wallcore", 1.0)) > 0.0 else 0.0
    if wall == "rest":
        if core == 0.8:    # measured at 5e-5 m only
            return WALLS["rest_core_5e5"]["table"] if coarse else None
        return WALLS["rest_5e5" if coarse else "rest"]["table"] if core == 0.5 else None
    if wall == "follow_type":    # measured at 5e-5 m only
        if core == 0.8:
            return WALLS["follow_core_5e5"]["table"] if coarse else None
        return WALLS["follow_type_5e5"]["table"] if coarse and core == 0.5 else None
    return CURRENT_WALL_TABLE if wall.startswith("mirror") else None


def angle_of(alpha2: float, table: str = CURRENT_WALL_TABLE) -> float:
    """The static angle (deg, circle fit) of alpha2 (J at L0ref) from a sessile calibration
    table of docs/data/calibration/ (default: today's wall, docs/calibration.md), linearly
    inter- and extrapolated as ``python -m pylib calibrate --extrapolate`` does; NaN without the
    table or the value."""
    if table is None:
        return float("nan")
    try:
        t = read_table(os.path.join(TABLES, table))
        ok = [i for i, th in enumerate(t["theta"]) if th == th]    # the runs that gave an angle
        return interpolate(float(alpha2), [t["alpha2"][i] for i in ok], [t["theta"][i] for i in ok])
    except (OSError, ValueError, TypeError, KeyError):
        return float("nan")


def repeats_summary(rows) -> list:
    """Per (U, mode, floor, alpha2top, alpha2bot): the runs' count, omega's mean and standard
    deviation over the repeats (different initial noise, -var seed) and the standard error of
    the mean; the rupture gap likewise."""
    groups = {}
    for r in rows:
        groups.setdefault((r["U"], r["mode"], r["floor"], r["alpha2top"], r["alpha2bot"]), []).append(r)
    out = []
    for key, rs in sorted(groups.items(), key=lambda kv: tuple(str(k) for k in kv[0])):
        row = dict(zip(("U", "mode", "floor", "alpha2top", "alpha2bot"), key))
        row.update(theta_top=rs[0]["theta_top"], theta_bottom=rs[0]["theta_bottom"], n=len(rs))
        for name in ("omega", "omega_at_rupture", "rupture_gap"):
            vals = [r[name] for r in rs if r[name] is not None]
            n = len(vals)
            mean = sum(vals) / n if n else None
            sd = (sum((v - mean) ** 2 for v in vals) / (n - 1)) ** 0.5 if n > 1 else None
            row.update({f"{name}_mean": mean, f"{name}_std": sd, f"{name}_sem": sd / n ** 0.5 if sd is not None else None,
                        f"{name}_n": n})
        out.append(row)
    return out


def bridge_rows(root: str) -> list:
    rows = []
    for d in sorted(glob.glob(os.path.join(root, "**", "*_U*_floor*"), recursive=True)):
        summ = os.path.join(d, "analysis", "bridge_summary.json")
        if not os.path.isdir(d) or not os.path.exists(os.path.join(d, "bridge.dump")):
            continue
        s = json.load(open(summ)) if os.path.exists(summ) else None
        if s is None or (s.get("rupture_time") is not None and "omega_at_rupture" not in s):
            report.write(analyse("bridge", d))    # none yet, or written before omega_at_rupture
            s = json.load(open(summ))
        m = io.read_meta(d)
        table = wall_table(m)
        rows.append({"run": os.path.relpath(d, root), "U": m.get("U"), "mode": m.get("mode"),
                     "floor": m.get("floor"), "alpha2top": m.get("alpha2top"), "alpha2bot": m.get("alpha2bot"),
                     "wall": m.get("wallbc", "mirror"),
                     "theta_top": angle_of(m.get("alpha2top"), table),
                     "theta_bottom": angle_of(m.get("alpha2bot"), table),
                     "theta_top_oldwall": angle_of(m.get("alpha2top"), OLD_WALL_TABLE),
                     "theta_bottom_oldwall": angle_of(m.get("alpha2bot"), OLD_WALL_TABLE),
                     "seed": m.get("seed"), "vnoise": m.get("vnoise"),
                     "mode_at_3mm": s.get("mode_at_gapmode"), "mode_end": s.get("mode"),
                     "rupture_time": s.get("rupture_time"), "rupture_gap": s.get("rupture_gap"),
                     "final_gap": s.get("final_gap"), "omega": s.get("omega"),
                     "omega_bottom": s.get("omega_bottom"), "omega_satellite": s.get("omega_satellite"),
                     "omega_at_rupture": s.get("omega_at_rupture"),
                     "satellites": ";".join(str(v) for v in s.get("satellite_sizes", []))})
    return rows


def bridge_table(root: str, out: str | None = None) -> dict:
    rows = bridge_rows(root)
    if not rows:
        raise FileNotFoundError(f"{root}: no bridge run folders (<mode>_U<U>_floor<floor>)")
    out = out or root
    os.makedirs(out, exist_ok=True)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    files = {"csv": write_csv(os.path.join(out, "bridge_table.csv"), cols),
             "json": write_json(os.path.join(out, "bridge_table.json"), {"runs": rows})}
    summary = repeats_summary(rows)
    if any(r["n"] > 1 for r in summary):
        scol = {k: [r[k] for r in summary] for k in summary[0]}
        files["repeats_csv"] = write_csv(os.path.join(out, "bridge_repeats.csv"), scol)
    files["rupture_map"] = plot_rupture_map(os.path.join(out, "bridge_rupture_map.png"), rows)
    if len({r["alpha2bot"] for r in rows}) > 1 and any(r["alpha2top"] != r["alpha2bot"] for r in rows):
        files["transfer"] = plot_transfer(os.path.join(out, "bridge_transfer.png"), rows)
    return files


def plot_rupture_map(path: str, rows) -> str:
    fig, ax = plots.figure(size=(5.5, 4.2))
    groups = sorted({(r["alpha2top"], r["alpha2bot"]) for r in rows})
    for k, g in enumerate(groups):
        sel = sorted((r for r in rows if (r["alpha2top"], r["alpha2bot"]) == g), key=lambda r: r["U"])
        th = sel[0]["theta_top"]
        # the calibrated angle where the wall has a calibration, else the alpha2
        known = th is not None and th == th
        if g[0] == g[1]:
            label = f"theta_s = {th:.0f} deg" if known else f"alpha2 {g[0]} J"
        else:
            label = f"alpha2 {g[0]} / {g[1]} J"
        U = [r["U"] * 100 for r in sel]
        gap = [(r["rupture_gap"] if r["rupture_gap"] is not None else r["final_gap"]) * 1e3 for r in sel]
        ax.plot(U, gap, "-", color=f"C{k}", lw=0.8)
        for u, gp, r in zip(U, gap, sel):
            broken = r["rupture_gap"] is not None
            detached = str(r.get("mode_end") or "").startswith("detached")
            ax.plot(u, gp, "x" if detached else ("o" if broken else "^"), color=f"C{k}",
                    mfc=f"C{k}" if broken else "none", label=label if r is sel[0] else None)
    ax.axhline(3.0, color="k", ls="--", lw=0.8, label="gap of the thesis's map (3 mm)")
    ax.set_xlabel("U [cm/s]")
    ax.set_ylabel("gap at rupture [mm] (open: not ruptured by then;\nx: the liquid let go of a substrate)")
    ax.legend(fontsize=7)
    return plots.save(fig, path)


def plot_transfer(path: str, rows) -> str:
    """omega against theta_bottom - theta_top per U: the mean over the repeats (line) and
    every run (dots)"""
    curves = []
    summary = repeats_summary(rows)
    for k, U in enumerate(sorted({r["U"] for r in rows})):
        sel = sorted((r for r in summary if r["U"] == U and r["omega_mean"] is not None),
                     key=lambda r: r["theta_bottom"])
        curves.append(([r["theta_bottom"] - r["theta_top"] for r in sel], [r["omega_mean"] for r in sel], "o-",
                       {"color": f"C{k}", "label": f"U = {U * 1e3:g} mm/s"}))
        runs = [r for r in rows if r["U"] == U and r["omega"] is not None]
        curves.append(([r["theta_bottom"] - r["theta_top"] for r in runs], [r["omega"] for r in runs], ".",
                       {"color": f"C{k}"}))
    return plots.lines(path, curves, "theta_bottom - theta_top [deg]", "transfer ratio omega (top / all)",
                       hline=0.5)


def summary_line(files) -> str:
    d = json.load(open(files["json"]))
    parts = [f"U={r['U']:g} {r['run'].split('/')[0]}: {r['mode_end']}"
             + (f" at {r['rupture_gap'] * 1e3:.2f} mm, omega {r['omega']:.2f}" if r["rupture_gap"] else "")
             for r in d["runs"]]
    return "bridge table: " + "; ".join(parts)

"""The sessile angle against alpha2 for several liquid-solid walls and windows, side by side
(docs/calibration.md "A wall that follows slowly").

Reads the ``results.csv`` of sweeps of sessile drops (or a calibration table's csv) (inputs/sessile.in: ``cal_theta_rest_5e5``,
``cal_theta_follow_5e5``, ``cal_theta_follow_5e5_long``, ...).  One row a case: the sweep, the
wall (``wallbc``), L0, alpha2, the window's start (``t_start``, from the sweep's analysis), the
angle (the circle's, or the area/base estimate of a drop too thin for a circle: ``method``), its
blocked error and its spread over the window, whether it drifts over the window (``steady``), the
precursor film's share and the paired share of the liquid.  Unlike the calibration tables
(pylib.studies.calibrate), a row that still drifts is kept and marked: the point of the table is
to show where a wall has a static angle and where it has none.  Writes ``NAME.csv`` and
``NAME.png`` (the angle against alpha2, one line per sweep, drifting rows hollow)."""
from __future__ import annotations

import csv
import os

import numpy as np

from ..io import write_csv
from ..report import plots
from .calibrate import circle_or_area, row_value, sweep_results

COLUMNS = ("alpha2", "L0", "t_start", "theta", "theta_err", "theta_std", "circle", "steady",
           "film_fraction", "paired_fraction")


def table_rows(path: str, wall: str = "") -> list:
    """The rows of a calibration table (pylib.studies.calibrate.collect_theta's csv) in the form of
    :func:`sweep_rows`: no window, steadiness or L0 (NaN)."""
    with open(path) as fh:
        table = list(csv.DictReader(fh))
    name = os.path.splitext(os.path.basename(path))[0]
    nan = float("nan")
    return sorted(({"sweep": name, "wall": wall, "alpha2": row_value(r, "alpha2"), "L0": nan, "t_start": nan,
                    "theta": row_value(r, "theta"), "theta_err": row_value(r, "theta_err"),
                    "theta_std": row_value(r, "theta_std"), "circle": row_value(r, "method_circle"),
                    "steady": nan, "film_fraction": row_value(r, "film_fraction"), "paired_fraction": nan}
                   for r in table), key=lambda row: row["alpha2"])


def sweep_rows(sweep_dir: str) -> list:
    """The finished sessile cases of one sweep folder (calibrate.sweep_results) as dicts of
    COLUMNS plus ``sweep`` and ``wall``; a calibration table's csv instead of a folder gives
    :func:`table_rows`."""
    if sweep_dir.endswith(".csv") and os.path.isfile(sweep_dir):
        return table_rows(sweep_dir)
    folder = os.path.normpath(sweep_dir)
    name = os.path.basename(folder)
    rows = [{"sweep": name, "wall": r.get("wallbc") or "mirror", "alpha2": row_value(r, "alpha2"),
             "L0": row_value(r, "L0"), "t_start": row_value(r, "t_start"),
             "theta": circle_or_area(r, "theta"), "theta_err": circle_or_area(r, "theta_err"),
             "theta_std": circle_or_area(r, "theta_std"),
             "circle": 1.0 if np.isfinite(row_value(r, "theta")) else 0.0,
             "steady": 1.0 if r.get("steady") == "steady" else 0.0,
             "film_fraction": row_value(r, "film_fraction"), "paired_fraction": row_value(r, "paired_fraction")}
            for r in sweep_results(os.path.dirname(folder), name)]
    return sorted(rows, key=lambda row: row["alpha2"])


def wall_angle_table(sweep_dirs, out: str = ".", name: str = "wall_angles") -> dict:
    """The rows of every sweep (:func:`sweep_rows`), written to ``NAME.csv`` with its plot."""
    rows = [row for d in sweep_dirs for row in sweep_rows(d)]
    if not rows:
        raise ValueError("no finished sessile case in " + ", ".join(sweep_dirs))
    os.makedirs(out, exist_ok=True)
    cols = {"sweep": [r["sweep"] for r in rows], "wall": [r["wall"] for r in rows]}
    cols.update({k: [r[k] for r in rows] for k in COLUMNS})
    files = {"csv": write_csv(os.path.join(out, name + ".csv"), cols, digits=6)}
    fig, ax = plots.figure()
    for k, sweep in enumerate(dict.fromkeys(cols["sweep"])):
        mine = [r for r in rows if r["sweep"] == sweep]
        a2 = np.array([r["alpha2"] for r in mine]) * 1e4
        th = np.array([r["theta"] for r in mine])
        steady = np.array([not r["steady"] == 0 for r in mine])    # NaN (a table): drawn as steady
        window = f" (from {mine[0]['t_start'] * 1e3:g} ms)" if np.isfinite(mine[0]["t_start"]) else ""
        ax.plot(a2, th, "-", color=f"C{k}", lw=0.8, label=sweep + window)
        ax.plot(a2[steady], th[steady], "o", color=f"C{k}", ms=4)
        ax.plot(a2[~steady], th[~steady], "o", mfc="none", color=f"C{k}", ms=5)
    ax.set_xlabel("alpha2 [1e-4 J]")
    ax.set_ylabel("sessile angle [deg] (hollow: drifts over its window)")
    ax.legend(fontsize=7)
    files["png"] = plots.save(fig, os.path.join(out, name + ".png"))
    return files


def summary_line(files: dict) -> str:
    return "wrote " + ", ".join(sorted(files.values()))


def main(argv=None) -> int:
    import argparse
    p = argparse.ArgumentParser(prog="python -m pylib.studies.wall_angles", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("sweeps", nargs="+", help="sweep folders of sessile drops")
    p.add_argument("--out", default=".")
    p.add_argument("--name", default="wall_angles")
    a = p.parse_args(argv)
    print(summary_line(wall_angle_table(a.sweeps, a.out, a.name)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

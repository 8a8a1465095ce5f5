"""capsph accuracy vs cost on the tube's angles: what each numerical knob buys and costs.

bench/accuracy.py measures the knobs on the slab's gamma; users report contact angles. This
runs the `tube_accuracy` sweep (pylib/sweep/definitions/tube_accuracy.json: the main job's
liquid and near no-slip IVF, advancing at U = 20 mm/s for 30 ms after a 15 ms
equilibration, one setting per case: spacing, kernel, sound speed, time step, delta-SPH) and
tabulates per setting

- the static angle theta_s (last third of the equilibration) and the advancing angle
  theta_adv (last third of the motion), each +- its blocked standard error, with the
  steadiness verdict (pylib.measure.tube);
- their differences from the finest setting (L0 = 2.5e-5 m, the thesis's spacing);
- the cost: the CPU time of the equilibration and the motion (LAMMPS's loop time x its CPU
  share x ranks, summed over the runs, so that other work on the machine does not count),
  and its ratio to the reference setting (L0 = 5e-5 m, the main job's).

    .venv/bin/python bench/accuracy_tube.py                 # runs the sweep (~35 min on one core), then the table
    .venv/bin/python bench/accuracy_tube.py --root DIR --collect-only

Writes docs/data/speed_accuracy_tube.csv, .md and docs/figures/speed_accuracy_tube.png.
"""
from __future__ import annotations

import argparse
import csv
import glob
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
FINEST = "L0half"
REFERENCE = "reference"


def cpu_seconds(log: str) -> float:
    """CPU time of every run in a LAMMPS log: loop time x CPU share x ranks."""
    text = open(log).read()
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs", text)
    shares = re.findall(r"([0-9.]+)% CPU use with (\d+) MPI tasks", text)
    return sum(float(t) * int(n) * (float(s[0]) / 100.0 if s else 1.0)
               for (t, n), s in zip(loops, shares + [None] * (len(loops) - len(shares))))


def setting_row(group: str) -> dict:
    from pylib.measure.tube import TubeMeniscus
    from pylib.studies.tube_table import static_angle
    case = glob.glob(os.path.join(group, "advancing_U*_eta*"))[0]
    done = json.load(open(os.path.join(case, "DONE")))
    st = static_angle(group)
    s = TubeMeniscus(os.path.join(case, "tube.dump")).run().results.summary
    logs = [os.path.join(group, "prepare", "log.lammps"), os.path.join(case, "log.lammps")]
    return {"setting": done["variables"].get("setting", os.path.basename(group)),
            "variables": {k: v for k, v in done["variables"].items() if k not in ("out", "setting")},
            "theta_s": st["theta_s"], "theta_s_err": st["theta_s_err"], "theta_s_steady": st["steady"],
            "theta_adv": s["theta_mean"], "theta_adv_err": s["theta_mean_err"], "theta_adv_steady": s["steady"],
            "theta_adv_drift": s.get("theta_drift", float("nan")), "Ca": s["Ca_mean"],
            "noise_rest": st["noise_rms"], "cpu_s": sum(cpu_seconds(l) for l in logs if os.path.exists(l))}


def table(root: str) -> list:
    rows = [setting_row(g) for g in sorted(glob.glob(os.path.join(root, "L0-*")))
            if glob.glob(os.path.join(g, "advancing_U*_eta*", "DONE"))]
    by = {r["setting"]: r for r in rows}
    fine, ref = by.get(FINEST), by.get(REFERENCE)
    for r in rows:
        for k in ("theta_s", "theta_adv"):
            r[f"{k}_vs_finest"] = r[k] - fine[k] if fine else float("nan")
        r["effect"] = r["theta_adv"] - r["theta_s"]
        r["cost_vs_reference"] = r["cpu_s"] / ref["cpu_s"] if ref else float("nan")
    return rows


def write(rows, data: str, figure: str):
    keys = ["setting", "theta_s", "theta_s_err", "theta_s_vs_finest", "theta_adv", "theta_adv_err",
            "theta_adv_steady", "theta_adv_drift", "theta_adv_vs_finest", "effect", "Ca", "noise_rest",
            "cpu_s", "cost_vs_reference"]
    os.makedirs(data, exist_ok=True)
    with open(os.path.join(data, "speed_accuracy_tube.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys + ["variables"], extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(dict(r, variables=json.dumps(r["variables"])))
    with open(os.path.join(data, "speed_accuracy_tube.md"), "w") as fh:
        fh.write("| setting | theta_s (deg) | vs finest | theta_adv at 20 mm/s (deg) | vs finest | "
                 "theta_adv - theta_s | Ca | CPU (s) | cost / reference |\n|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            tr = "" if r["theta_adv_steady"] == "steady" else f" ({r['theta_adv_steady']}, drift {r['theta_adv_drift']:+.2f})"
            fh.write(f"| {r['setting']} | {r['theta_s']:.2f} +- {r['theta_s_err']:.2f} | {r['theta_s_vs_finest']:+.2f} | "
                     f"{r['theta_adv']:.2f} +- {r['theta_adv_err']:.2f}{tr} | {r['theta_adv_vs_finest']:+.2f} | "
                     f"{r['effect']:+.2f} | {r['Ca']:.4f} | {r['cpu_s']:.0f} | {r['cost_vs_reference']:.2f} |\n")
    from pylib.report import plots
    fig, ax = plots.figure(size=(5.5, 4.2))
    for r in rows:
        for k, m in (("theta_s", "o"), ("theta_adv", "s")):
            y = max(abs(r[f"{k}_vs_finest"]), 0.01)
            ax.plot(r["cpu_s"], y, m, color="C0" if k == "theta_s" else "C3")
        ax.annotate(r["setting"], (r["cpu_s"], max(abs(r["theta_adv_vs_finest"]), 0.01)), fontsize=7,
                    xytext=(3, 3), textcoords="offset points")
    ax.plot([], [], "o", color="C0", label="static angle")
    ax.plot([], [], "s", color="C3", label="advancing angle, 20 mm/s")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time [s] (15 ms equilibration + 30 ms motion)")
    ax.set_ylabel("|angle - finest setting's| [deg] (0.01: none)")
    ax.legend(fontsize=7)
    os.makedirs(os.path.dirname(figure), exist_ok=True)
    plots.save(fig, figure)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--root", default=os.path.join(ROOT, "runs", "sweeps", "tube_accuracy"))
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--collect-only", action="store_true", help="only build the table from the runs there")
    p.add_argument("--data", default=os.path.join(ROOT, "docs", "data"))
    p.add_argument("--figure", default=os.path.join(ROOT, "docs", "figures", "speed_accuracy_tube.png"))
    a = p.parse_args(argv)
    if not a.collect_only:
        subprocess.run([sys.executable, "-m", "pylib", "sweep", "tube_accuracy", "--jobs", str(a.jobs),
                        "--root", a.root], cwd=ROOT, check=True)
    rows = table(a.root)
    if not rows:
        print(f"{a.root}: no finished settings")
        return 1
    write(rows, a.data, a.figure)
    print(f"wrote {a.data}/speed_accuracy_tube.csv, speed_accuracy_tube.md and {a.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

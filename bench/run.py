"""capsph benchmark: time per particle-step of LAMMPS's own SPH (sph/taitwater + fix sph)
against our sph/tait and the full capillary liquid model, on the same particles, the
same reach and the same steps, serial and with mpirun -np 2; medians of repeats.

    .venv/bin/python bench/run.py                 # the full table (a few minutes)
    .venv/bin/python bench/run.py --smoke         # a few steps, to check the harness

Writes bench/results.csv and bench/results.md (ratios measured side by side in one run;
absolute numbers depend on the machine).  Not a test: the machine is noisy.
"""
from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys

from tables import write_rows

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "bench", "box.lmp")
PLUGIN = os.path.join(ROOT, "build", "capsph.so")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")

# (label, model, reach in L0): equal reach pairs the baseline with each of our models
CASES = [
    ("taitwater (LAMMPS), reach 6 L0", "taitwater", 6.0),
    ("sph/tait wendland2, reach 6 L0", "tait", 6.0),
    ("taitwater (LAMMPS), reach 9 L0", "taitwater", 9.0),
    ("sph/tait gaussian, reach 9 L0", "taitgauss", 9.0),
    ("capillary model (tait+ipf+xsph+guard), reach 9 L0", "capillary", 9.0),
]


def run_once(model, reach, n, steps, nprocs):
    cmd = ["lmp", "-in", DECK, "-log", "none", "-var", "plugin", PLUGIN, "-var", "model", model,
           "-var", "reach", str(reach), "-var", "N", str(n), "-var", "steps", str(steps)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs)] + cmd
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=ENV).stdout
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)
    if len(loops) < 2:
        raise RuntimeError(f"no timing in the output of {' '.join(cmd)}:\n{out[-2000:]}")
    t, _, nsteps, natoms = loops[-1]
    neigh = re.findall(r"Total # of neighbors = (\d+)", out)
    pairs = int(neigh[-1]) if neigh else 0
    return float(t), int(nsteps), int(natoms), pairs


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--smoke", action="store_true", help="tiny box, few steps, one repeat")
    p.add_argument("--n", type=int, default=150, help="particles per side (150: 22500 particles)")
    p.add_argument("--steps", type=int, default=100)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--out", default=os.path.join(ROOT, "bench"))
    a = p.parse_args(argv)
    if a.smoke:
        a.n, a.steps, a.repeats = 40, 5, 1
    rows = []
    for nprocs in (1, 2):
        for label, model, reach in CASES:
            times = []
            for _ in range(a.repeats):
                t, nsteps, natoms, pairs = run_once(model, reach, a.n, a.steps, nprocs)
                times.append(t)
            t = statistics.median(times)
            rows.append({"ranks": nprocs, "case": label, "model": model, "reach_L0": reach,
                         "atoms": natoms, "steps": nsteps, "time_s": t,
                         "particle_steps_per_s": natoms * nsteps / t,
                         "ns_per_pair": 1e9 * t / (nsteps * pairs) if pairs else float("nan"),
                         "pairs": pairs, "repeats": len(times),
                         "spread": (max(times) - min(times)) / t})
            print(f"np {nprocs}  {label:55s} {rows[-1]['particle_steps_per_s']:12.4g} particle-steps/s", flush=True)
    # ratios against the baseline of equal reach, and parallel efficiency
    for r in rows:
        base = next(b for b in rows if b["model"] == "taitwater" and b["reach_L0"] == r["reach_L0"]
                    and b["ranks"] == r["ranks"])
        r["time_vs_baseline"] = r["time_s"] / base["time_s"]
        serial = next(s for s in rows if s["case"] == r["case"] and s["ranks"] == 1)
        r["parallel_efficiency"] = serial["time_s"] / (r["ranks"] * r["time_s"])
    os.makedirs(a.out, exist_ok=True)
    tag = "smoke_" if a.smoke else ""
    write_rows(os.path.join(a.out, f"{tag}results.csv"), os.path.join(a.out, f"{tag}results.md"), rows, [
        ("ranks", lambda r: f"{r['ranks']}"), ("case", lambda r: r["case"]),
        ("particle-steps/s", lambda r: f"{r['particle_steps_per_s']:.4g}"),
        ("ns per pair", lambda r: f"{r['ns_per_pair']:.3g}"),
        ("time vs LAMMPS sph/taitwater at equal reach", lambda r: f"{r['time_vs_baseline']:.2f}"),
        ("parallel efficiency", lambda r: f"{r['parallel_efficiency']:.2f}")],
        title=f"# capsph benchmark ({rows[0]['atoms']} particles, {a.steps} steps, median of {a.repeats})")
    print(f"wrote {os.path.join(a.out, tag + 'results.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

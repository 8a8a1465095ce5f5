"""capsph benchmark: time per particle-step of LAMMPS's own SPH (sph/taitwater + fix sph)
against our styles on the same particles, the same reach and the same steps, serial and
with mpirun -np 2.  Every case runs once per round, its serial and two-rank runs back to
back; the ratios (against the baseline, and the parallel efficiency) are taken within each
round, between runs seconds apart, and their medians over the rounds are reported, so that
the machine's drift between rounds does not enter them (a ratio of medians would mix rounds).

Three scenes:
  box     (bench/box.lmp)          a periodic 2D box of liquid: no surface, no walls;
  mix     (bench/tube_mix.lmp)     the tube's mix at L0 = 2.5e-5 m: liquid between two walls on
                                   a moving substrate, lattices + skins, gravity, the IVF on,
                                   from a fresh lattice: the meniscus forms (many list builds);
  settled (bench/tube_settled.lmp) the tube itself (inputs/tube.in) at L0 = 2.5e-5 m from its
                                   equilibrium, the substrate moving: the production regime.
                                   The equilibrium is written once (~2 min on one core) into
                                   bench/.settled/ and reused while the decks and the plugin
                                   are unchanged.

    .venv/bin/python bench/run.py                 # the full table, 5 rounds (~7 min)
    .venv/bin/python bench/run.py --smoke         # a few steps, to check the harness
    .venv/bin/python bench/run.py --plugin native=build/capsph.so --plugin v3=/tmp/b-v3/capsph.so
                                                  # several builds of the plugin side by side:
                                                  # each of our cases runs once per build and
                                                  # round, beside the same baseline run

Each row records the plugin's build target (the CAPSPH_ARCH its CMake wrote beside it, in
capsph_target.txt) and the CPU (model, clock, vector extensions) it ran on.

Writes bench/results.csv and bench/results.md (ratios measured side by side in one run;
absolute numbers depend on the machine and its load).  Not a test: the machine is noisy.
"""
from __future__ import annotations

import argparse
import glob
import hashlib
import math
import os
import platform
import re
import statistics
import subprocess
import sys

from tables import write_rows

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN = os.environ.get("CAPSPH_PLUGIN") or os.path.join(ROOT, "build", "capsph.so")   # scripts/test.sh --lammps sets it
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
DECKS = {"box": os.path.join(ROOT, "bench", "box.lmp"), "mix": os.path.join(ROOT, "bench", "tube_mix.lmp"),
         "settled": os.path.join(ROOT, "bench", "tube_settled.lmp")}
SETTLED_DIR = os.path.join(ROOT, "bench", ".settled")
#: steps per case as a multiple of --steps: the settled tube is small (8 648 particles), so
#: that its timed loop is long enough to time on two ranks (~3.5 s serial)
STEP_FACTOR = {"settled": 10}

# (label, scene, model, reach in L0): equal reach pairs the baseline with each of our models
CASES = [
    ("taitwater (LAMMPS), reach 6 L0", "box", "taitwater", 6.0),
    ("sph/tait wendland2, reach 6 L0", "box", "tait", 6.0),
    ("taitwater (LAMMPS), reach 9 L0", "box", "taitwater", 9.0),
    ("sph/tait gaussian, reach 9 L0", "box", "taitgauss", 9.0),
    ("liquid model, hybrid/overlay sph/tait + sph/ipf, reach 9 L0", "box", "capillary", 9.0),
    ("liquid model, sph/capillary (one pass), reach 9 L0", "box", "fused", 9.0),
    ("liquid model, sph/capillary with delta-SPH 0.1, reach 9 L0", "box", "fuseddelta", 9.0),
    ("tube mix: taitwater (LAMMPS), reach 9 L0", "mix", "taitwater", 9.0),
    ("tube mix: hybrid/overlay tait + ipf + wall + ivf", "mix", "hybrid", 9.0),
    ("tube mix: sph/capillary (one pass)", "mix", "capillary", 9.0),
    ("settled tube: taitwater (LAMMPS), reach 9 L0", "settled", "taitwater", 9.0),
    ("settled tube: sph/capillary (one pass)", "settled", "capillary", 9.0),
]


def settled_state(L0: float, tequil: float) -> str:
    """The tube's equilibrium at L0 (inputs/tube.in, stage 1 only), written once into
    bench/.settled/ and reused while the decks and the plugin it came from are unchanged (their
    digest is in the file's name); its path."""
    digest = hashlib.sha1()
    for part in [PLUGIN] + sorted(glob.glob(os.path.join(ROOT, "inputs", "include", "*", "*.lmp"))) + \
            [os.path.join(ROOT, "inputs", "tube.in")]:
        with open(part, "rb") as fh:
            digest.update(fh.read())
    path = os.path.join(SETTLED_DIR, f"tube_L{L0:g}_t{tequil:g}_{digest.hexdigest()[:10]}.restart")
    if os.path.exists(path):
        return path
    os.makedirs(SETTLED_DIR, exist_ok=True)
    print(f"writing the settled tube (inputs/tube.in, L0 = {L0:g} m, {tequil * 1e3:g} ms of equilibration) "
          f"into {path} ...", flush=True)
    cmd = ["lmp", "-in", os.path.join(ROOT, "inputs", "tube.in"), "-log", "none", "-var", "plugin", PLUGIN,
           "-var", "L0", str(L0), "-var", "tequil", str(tequil), "-var", "tdamp", str(2.0 * tequil / 3.0),
           "-var", "stop_after_equil", "yes", "-var", "out", SETTLED_DIR, "-var", "equil", path]
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=ENV)
    if out.returncode != 0 or not os.path.exists(path):
        raise RuntimeError(f"the settled tube was not written by {' '.join(cmd)}:\n{out.stdout[-2000:]}")
    return path


def build_target(plugin: str) -> str:
    """The -march level the plugin was compiled for (capsph_target.txt beside it, written by
    CMakeLists.txt: native, x86-64-v3, ..., or generic); "unknown" without the file."""
    path = os.path.join(os.path.dirname(os.path.abspath(plugin)), "capsph_target.txt")
    try:
        with open(path) as fh:
            return fh.read().strip() or "generic"
    except OSError:
        return "unknown"


def cpu_description() -> dict:
    """The CPU the bench runs on: its model name, nominal clock (MHz, as the kernel reports
    it) and widest vector extension (avx512f, avx2, sse4_2 ...)."""
    model, mhz, flags = platform.processor() or "unknown", float("nan"), set()
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                key, _, value = line.partition(":")
                key, value = key.strip(), value.strip()
                if key == "model name":
                    model = value
                elif key == "cpu MHz" and math.isnan(mhz):
                    mhz = float(value)
                elif key == "flags" and not flags:
                    flags = set(value.split())
    except OSError:
        pass
    vector = next((f for f in ("avx512f", "avx2", "avx", "sse4_2", "sse2") if f in flags), "unknown")
    return {"cpu": model, "cpu_mhz": mhz, "cpu_vector": vector, "cpu_fma": "fma" in flags,
            "cores": os.cpu_count()}


def parse_plugins(specs):
    """--plugin LABEL=PATH (or PATH, labelled by its build target) into [(label, path)]."""
    if not specs:
        return [(build_target(PLUGIN), PLUGIN)]
    out = []
    for spec in specs:
        label, sep, path = spec.partition("=")
        if not sep:
            label, path = build_target(spec), spec
        path = os.path.abspath(path)
        if not os.path.exists(path):
            raise SystemExit(f"bench/run.py: --plugin {spec}: no plugin at {path} (build one with "
                             f"cmake -DCAPSPH_ARCH=<target>, see the README)")
        out.append((label, path))
    if len({lab for lab, _ in out}) != len(out):
        raise SystemExit(f"bench/run.py: --plugin labels must differ: {[lab for lab, _ in out]}")
    return out


def run_once(scene, model, reach, size, steps, nprocs, plugin=PLUGIN):
    cmd = ["lmp", "-in", DECKS[scene], "-log", "none", "-var", "plugin", plugin, "-var", "model", model,
           "-var", "steps", str(steps)]
    if scene == "box":
        cmd += ["-var", "reach", str(reach), "-var", "N", str(size["N"])]
    elif scene == "mix":
        cmd += ["-var", "NX", str(size["NX"]), "-var", "NY", str(size["NY"])]
    else:
        cmd += ["-var", "settled", size["settled"], "-var", "L0", str(size["L0_settled"])]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs)] + cmd
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=ENV).stdout
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)
    if len(loops) < 2:
        raise RuntimeError(f"no timing in the output of {' '.join(cmd)}:\n{out[-2000:]}")
    t, _, nsteps, natoms = loops[-1]
    neigh = re.findall(r"Total # of neighbors = (\d+)", out)
    builds = re.findall(r"Neighbor list builds = (\d+)", out)
    pair = re.findall(r"^Pair +\| +[0-9.eE+-]+ +\| +([0-9.eE+-]+)", out, re.M)
    neighf = re.findall(r"^Neigh +\| +[0-9.eE+-]+ +\| +([0-9.eE+-]+)", out, re.M)
    return {"time": float(t), "steps": int(nsteps), "atoms": int(natoms),
            "pairs": int(neigh[-1]) if neigh else 0, "builds": int(builds[-1]) if builds else 0,
            "pair_time": float(pair[-1]) if pair else float("nan"),
            "neigh_time": float(neighf[-1]) if neighf else float("nan")}


def atoms_of(rows, scene: str) -> int:
    return next(r["atoms"] for r in rows if r["scene"] == scene)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--smoke", action="store_true", help="tiny scenes, few steps, one repeat")
    p.add_argument("--n", type=int, default=150, help="box: particles per side (150: 22500 particles)")
    p.add_argument("--nx", type=int, default=100, help="mix: liquid columns")
    p.add_argument("--ny", type=int, default=150, help="mix: liquid rows (100 x 150: 20192 particles)")
    p.add_argument("--steps", type=int, default=100)
    p.add_argument("--repeats", type=int, default=5, help="rounds (the ratios' medians are over them)")
    p.add_argument("--out", default=os.path.join(ROOT, "bench"))
    p.add_argument("--plugin", action="append", metavar="[LABEL=]PATH",
                   help="a build of the plugin to time (repeat for several, side by side); "
                        "default: build/capsph.so")
    p.add_argument("--models", nargs="+", metavar="MODEL",
                   help="only the cases of these models (e.g. taitwater fused capillary: the "
                        "baselines and the one-pass style); default: every case")
    a = p.parse_args(argv)
    plugins = parse_plugins(a.plugin)
    cases = [c for c in CASES if not a.models or c[2] in a.models]
    if not any(c[2] == "taitwater" for c in cases):
        raise SystemExit("bench/run.py: --models needs taitwater (every ratio is against it)")
    targets = {label: build_target(path) for label, path in plugins}
    cpu = cpu_description()
    if a.smoke:
        a.n, a.nx, a.ny, a.steps, a.repeats = 40, 20, 20, 5, 1
    L0s, tequil = (1e-4, 0.002) if a.smoke else (2.5e-5, 0.015)
    size = {"N": a.n, "NX": a.nx, "NY": a.ny, "L0_settled": L0s, "settled": settled_state(L0s, tequil)}
    print(f"CPU: {cpu['cpu']} ({cpu['cpu_mhz']:.0f} MHz, {cpu['cpu_vector']}, {cpu['cores']} cores); "
          f"plugins: {', '.join(f'{lab} ({targets[lab]})' for lab, _ in plugins)}", flush=True)
    # the runs: the baseline (LAMMPS's own style) once per round, each of our cases once per
    # plugin and round, serial and two ranks back to back
    runs = [(label, scene, model, reach, plugins[0][0] if model == "taitwater" else plab, ppath)
            for label, scene, model, reach in cases
            for plab, ppath in (plugins[:1] if model == "taitwater" else plugins)]
    samples = {}
    for rep in range(a.repeats):
        for label, scene, model, reach, plab, ppath in runs:
            for nprocs in (1, 2):
                r = run_once(scene, model, reach, size, a.steps * STEP_FACTOR.get(scene, 1), nprocs, ppath)
                samples.setdefault((nprocs, label, plab), []).append(r)
                print(f"round {rep + 1}  np {nprocs}  {plab:10s} {label:60s} {r['time']:8.3f} s", flush=True)
    rows = []
    for nprocs in (1, 2):
        for label, scene, model, reach, plab, _ in runs:
            rs = samples[(nprocs, label, plab)]
            times = [r["time"] for r in rs]
            t = statistics.median(times)
            r0 = rs[0]
            rows.append({"ranks": nprocs, "case": label, "scene": scene, "model": model, "reach_L0": reach,
                         "plugin": plab, "build_target": targets[plab], "atoms": r0["atoms"], "steps": r0["steps"],
                         "time_s": t, "particle_steps_per_s": r0["atoms"] * r0["steps"] / t,
                         "ns_per_pair": 1e9 * t / (r0["steps"] * r0["pairs"]) if r0["pairs"] else float("nan"),
                         "pairs": r0["pairs"], "neigh_builds": r0["builds"],
                         "pair_fraction": statistics.median(r["pair_time"] for r in rs) / t,
                         "neigh_fraction": statistics.median(r["neigh_time"] for r in rs) / t,
                         "repeats": len(times), "spread": (max(times) - min(times)) / t, **cpu})
    # hybrid/overlay prints no pair count (its sub-lists are skips of the master list): its
    # pairs are those of the one-pass style on the same particles and reach
    for r in rows:
        if not r["pairs"]:
            twin = [o for o in rows if o["scene"] == r["scene"] and o["reach_L0"] == r["reach_L0"]
                    and o["ranks"] == r["ranks"] and o["pairs"] and o["model"] != "taitwater"]
            if twin:
                r["pairs"] = twin[-1]["pairs"]
                r["ns_per_pair"] = 1e9 * r["time_s"] / (r["steps"] * r["pairs"])
    # ratios against the baseline of equal reach on the same scene, and parallel efficiency:
    # per round (runs seconds apart), then the median over the rounds
    for r in rows:
        base = next(b for b in rows if b["model"] == "taitwater" and b["reach_L0"] == r["reach_L0"]
                    and b["ranks"] == r["ranks"] and b["scene"] == r["scene"])
        mine = samples[(r["ranks"], r["case"], r["plugin"])]
        theirs = samples[(r["ranks"], base["case"], base["plugin"])]
        serial = samples[(1, r["case"], r["plugin"])]
        ratios = [m["time"] / b["time"] for m, b in zip(mine, theirs)]
        r["time_vs_baseline"] = statistics.median(ratios)
        r["ratio_range"] = f"{min(ratios):.2f}-{max(ratios):.2f}"
        effs = [s1["time"] / (r["ranks"] * m["time"]) for m, s1 in zip(mine, serial)]
        r["parallel_efficiency"] = statistics.median(effs)
        r["efficiency_range"] = f"{min(effs):.2f}-{max(effs):.2f}"
    os.makedirs(a.out, exist_ok=True)
    tag = "smoke_" if a.smoke else ""
    write_rows(os.path.join(a.out, f"{tag}results.csv"), os.path.join(a.out, f"{tag}results.md"), rows, [
        ("ranks", lambda r: f"{r['ranks']}"), ("case", lambda r: r["case"]),
        ("plugin (build target)", lambda r: "" if r["model"] == "taitwater" else f"{r['plugin']} ({r['build_target']})"),
        ("particle-steps/s", lambda r: f"{r['particle_steps_per_s']:.4g}"),
        ("ns per pair", lambda r: f"{r['ns_per_pair']:.3g}"),
        ("time vs LAMMPS sph/taitwater at equal reach", lambda r: f"{r['time_vs_baseline']:.2f}"),
        ("its range (rounds)", lambda r: r["ratio_range"] if r["model"] != "taitwater" else ""),
        ("parallel efficiency", lambda r: f"{r['parallel_efficiency']:.2f}"),
        ("efficiency range (rounds)", lambda r: r["efficiency_range"] if r["ranks"] > 1 else ""),
        ("list builds", lambda r: f"{r['neigh_builds']}"), ("spread", lambda r: f"{r['spread']:.2f}")],
        title=f"# capsph benchmark ({a.steps} steps, the settled tube {a.steps * STEP_FACTOR['settled']}; "
              f"median of {a.repeats} rounds; box {rows[0]['atoms']} "
              f"particles, tube mix {atoms_of(rows, 'mix')}, settled tube {atoms_of(rows, 'settled')}; "
              f"{cpu['cpu']}, {cpu['cpu_mhz']:.0f} MHz, {cpu['cpu_vector']}{' + fma' if cpu['cpu_fma'] else ''}, "
              f"{cpu['cores']} cores)")
    print(f"wrote {os.path.join(a.out, tag + 'results.md')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

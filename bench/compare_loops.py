"""Two builds of the plugin on the same particles: do they compute the same physics?

Runs the bench's scenes (bench/box.lmp: liquid only; bench/tube_mix.lmp: the tube's mix of
liquid, walls, skins, substrate, gravity and the IVF) with plugin A and with plugin B, writes
every particle's position and velocity at the end (17 digits), and compares them: byte-identical
files, or the largest position difference in spacings and velocity difference in m/s.  A
change that only reorders a sum (a vector loop's partial sums) moves the result by round-off,
which the liquid's chaos then grows: compare after a few steps (--steps, default 20) against
the 1e-12 L0 that round-off allows, and look at the growth with more steps.

    .venv/bin/python bench/compare_loops.py --a OLD/capsph.so --b build/capsph.so
    .venv/bin/python bench/compare_loops.py --a OLD/capsph.so --b build/capsph.so --steps 1 20 200
    .venv/bin/python bench/compare_loops.py --a OLD/capsph.so --b build/capsph.so --np 2 --newton off
    .venv/bin/python bench/compare_loops.py --a OLD/capsph.so --b build/capsph.so --scenes mix --var ipfC=2e-4

Prints one line per scene and step count and exits 1 if a difference exceeds --tol (L0).
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
#: scene: (deck, its size variables, the spacing L0 of its lattice)
SCENES = {"box": ("bench/box.lmp", {"N": 60, "reach": 9.0, "model": "fused"}, None),
          "mix": ("bench/tube_mix.lmp", {"NX": 40, "NY": 60, "model": "capillary"}, 2.5e-5)}


def run_scene(scene: str, plugin: str, steps: int, workdir: str, nprocs: int = 1, newton: str = "on",
              extra: dict = None) -> str:
    """The scene with ``plugin`` for ``steps`` steps; the path of its final dump."""
    deck, variables, _ = SCENES[scene]
    dump = os.path.join(workdir, f"{scene}_{steps}_{abs(hash(plugin))}_{nprocs}_{newton}.txt")
    wrapper = os.path.join(workdir, f"{scene}.lmp")
    with open(wrapper, "w") as fh:
        fh.write(f"include {os.path.join(ROOT, deck)}\n"
                 f"write_dump all custom {dump} id type x y z vx vy vz modify sort id "
                 f"format float %.17g\n")
    cmd = ["lmp", "-in", wrapper, "-log", "none", "-var", "plugin", os.path.abspath(plugin),
           "-var", "steps", str(steps), "-var", "newton", newton]
    for key, value in dict(variables, **(extra or {})).items():
        cmd += ["-var", key, str(value)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs)] + cmd
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=ENV)
    if out.returncode != 0 or not os.path.exists(dump):
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{out.stdout[-2000:]}{out.stderr[-2000:]}")
    return dump


def spacing_of(scene: str) -> float:
    """The lattice spacing: the table's L0, or the one the deck sets (``variable L0 equal ...``)."""
    L0 = SCENES[scene][2]
    if L0:
        return L0
    deck = open(os.path.join(ROOT, SCENES[scene][0])).read()
    for line in deck.splitlines():
        words = line.split()
        if len(words) >= 4 and words[:2] == ["variable", "L0"]:
            return float(words[3])
    raise ValueError(f"{scene}: no L0 in its deck")


def compare(dump_a: str, dump_b: str, L0: float) -> dict:
    """Byte identity, and the largest position (in L0) and velocity differences."""
    same = open(dump_a, "rb").read() == open(dump_b, "rb").read()
    a = np.loadtxt(dump_a, skiprows=9)
    b = np.loadtxt(dump_b, skiprows=9)
    if a.shape != b.shape or not np.array_equal(a[:, :2], b[:, :2]):
        raise ValueError(f"{dump_a} and {dump_b} hold different particles")
    return {"identical": same, "dx_L0": float(np.abs(a[:, 2:5] - b[:, 2:5]).max() / L0),
            "dv": float(np.abs(a[:, 5:8] - b[:, 5:8]).max()), "atoms": len(a)}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--a", required=True, help="the reference plugin (e.g. the old loop's build)")
    p.add_argument("--b", required=True, help="the plugin to check")
    p.add_argument("--steps", type=int, nargs="+", default=[20])
    p.add_argument("--scenes", nargs="+", default=list(SCENES), choices=list(SCENES))
    p.add_argument("--np", type=int, default=1, help="MPI ranks of both runs")
    p.add_argument("--newton", default="on", choices=["on", "off"], help="newton_pair of both runs")
    p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="a deck variable for both runs (the mix reads the model's, e.g. ipfC=2e-4)")
    p.add_argument("--tol", type=float, default=1e-12, help="largest position difference allowed (L0)")
    a = p.parse_args(argv)
    extra = dict(v.split("=", 1) for v in a.var)
    worst = 0.0
    with tempfile.TemporaryDirectory() as work:
        for scene in a.scenes:
            for steps in a.steps:
                da = run_scene(scene, a.a, steps, work, a.np, a.newton, extra)
                db = run_scene(scene, a.b, steps, work, a.np, a.newton, extra)
                c = compare(da, db, spacing_of(scene))
                worst = max(worst, c["dx_L0"])
                print(f"{scene:4s} {steps:5d} steps, {c['atoms']} atoms: "
                      f"{'byte-identical' if c['identical'] else 'differ'}; max |dx| = {c['dx_L0']:.3g} L0, "
                      f"max |dv| = {c['dv']:.3g} m/s", flush=True)
    if worst > a.tol:
        print(f"a position differs by {worst:.3g} L0 > --tol {a.tol:g} L0")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The first-layer force analysis (pylib.measure.wall_layer) against the plugin itself, and the
liquid-solid core of sph/capillary in a scene.

inputs/sessile.in at t = 0 (run 0, a 0.2 mm disc on the plate, L0 = 2.5e-5 m, the liquid at
rest), with a dump of the forces: for the particles of the first liquid layer the analysis's
sum of the terms (SPH pressure, the solid's mirrored pressure, the IPF from the liquid and the
solid, the wall force and the core from the skins) must equal the plugin's force on them
(fy, gravity taken off) to 1e-6 of the largest term; so with the rest-pressure wall (-var
wallbc rest), whose solid pushes with the liquid's rest pressure.  With the core on (-var wallcore 0.1
-var wallcoreh 1.2) the plugin's force changes by what the analysis says the core adds: the
core is neither ignored nor counted twice (the skins sit half a spacing off the plane, and
both take their pairs with z)."""
import json
import re

import numpy as np
import pytest

from lmp_run import ROOT, run_lmp
from pylib.measure.wall_layer import layer_forces

G = 9.8


def forces_at_start(tmp_path, **variables):
    text = open(f"{ROOT}/inputs/sessile.in").read()
    out = tmp_path / "_".join(f"{k}{v}" for k, v in variables.items()) if variables else tmp_path / "plain"
    out.mkdir()
    dump = f"dump forces all custom 1 {out}/forces.dump id type x y z fy c_rho\ndump_modify forces sort id format float %.17g\nrun 0\n"
    text, n = re.subn(r"^run \$\(v_steps-v_ndamp\)$", dump, text, flags=re.M)
    assert n == 1, "inputs/sessile.in: its last run line moved; update this test"
    # the forces are compared at the same positions with and without the core: the deck's start
    # gap, which would lift the disc clear of a core this long (setup/model.lmp), is set to 0
    model = "include inputs/include/setup/model.lmp\n"
    assert text.count(model) == 1, "inputs/sessile.in: its model include moved; update this test"
    text = text.replace(model, model + "variable startgap delete\nvariable startgap equal 0.0\n")
    run_lmp(text, dict(variables, R0=2e-4, steps=0, out=out, g=G))
    meta = json.load(open(out / "meta.json"))
    lines = open(out / "forces.dump").read().split("\n")
    count = int(lines[3])
    rows = np.array([[float(v) for v in line.split()] for line in lines[9:9 + count]])
    return meta, rows


def first_layer(meta, rows):
    types, x, fy, rho = rows[:, 1].astype(int), rows[:, 2:5], rows[:, 5], rows[:, 6]
    sel = np.flatnonzero((types == 1) & (x[:, 1] < 2.0 * meta["L0"]))
    f = layer_forces(x, types, rho, meta, sel, [1], meta["solid_types"], meta["skin_types"])
    return f, fy[sel] + meta["m0"] * G, sel


@pytest.mark.parametrize("core", [{}, {"wallcore": 0.1, "wallcoreh": 1.2},
                                  {"wallbc": "rest", "wallcore": 1.0, "wallcoreh": 0.5}])
def test_first_layer_forces_sum_to_the_plugins(tmp_path, core):
    meta, rows = forces_at_start(tmp_path, **core)
    f, fy, sel = first_layer(meta, rows)
    assert len(sel) >= 3
    scale = max(np.abs(f[k]).max() for k in f if k.startswith("F_") and k != "F_total")
    np.testing.assert_allclose(f["F_total"], fy, rtol=0, atol=1e-6 * scale)


def test_the_core_adds_what_the_analysis_says(tmp_path):
    meta0, rows0 = forces_at_start(tmp_path)
    meta1, rows1 = forces_at_start(tmp_path, wallcore=0.1, wallcoreh=1.2)
    f0, fy0, sel0 = first_layer(meta0, rows0)
    f1, fy1, sel1 = first_layer(meta1, rows1)
    assert np.array_equal(sel0, sel1)
    core = f1["F_wall"] - f0["F_wall"]
    assert core.min() > 0.05          # N per metre: a repulsion of the order of the adhesion
    np.testing.assert_allclose(fy1 - fy0, core, rtol=1e-6)

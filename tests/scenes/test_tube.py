"""The capillary tube on a reduced run (thesis Chapter 5; docs/tube.md): doubled spacing
L0 = 5e-5 m, a 6 ms equilibration shared by every case, 8 ms of substrate motion at
U = 0.05 m/s (0.4 mm of travel).  The lower speed is U = 0: the static angle theta_s of
the equilibrated meniscus.  Angles are the means over the second half of each run
(pylib.studies.tube_table), both walls averaged; their frame-to-frame scatter is ~1-3 deg.

What the full sweeps measured (docs/tube.md) and these tests assert:
- receding with eta* = 0.003 Pa s: the angle falls well below theta_s (by > 6 deg here);
- advancing > receding at the same speed, by > 10 deg;
- advancing with eta* = 0: within 6 deg of theta_s (no IVF: no speed dependence beyond
  the measurement noise, 6 deg being ~2-3 frame standard deviations).
The advancing angle with eta* = 0.003 rises only by a few degrees at these Ca (~7e-3):
docs/tube.md explains why; the test asserts only that it does not fall below theta_s - 3.
"""
import os
from concurrent.futures import ThreadPoolExecutor

import pytest

from lmp_run import run_lmp
from pylib.studies import tube_table

REDUCED = {"L0": 5e-5, "tequil": 0.006, "duration": 0.008, "nframes": 16, "U": 0.05}
CASES = [("receding", 0.003), ("advancing", 0.003), ("advancing", 0.0)]


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    out = tmp_path_factory.mktemp("tube")

    def case(direction, etastar):
        run_lmp("inputs/tube.in", dict(REDUCED, direction=direction, etastar=etastar, out=out),
                timeout=1200)

    case(*CASES[0])                    # writes the shared equilibrium restart
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda c: case(*c), CASES[1:]))
    files = tube_table.tube_table(str(out))
    assert os.path.getsize(files["plot"]) > 0
    import json
    data = json.load(open(files["json"]))
    rows = {(r["direction"], r["etastar"]): r for r in data["runs"]}
    return data["static"]["theta_s"], rows


def test_static_angle_is_the_calibrated_one(table):
    """alpha2 = 4.9e-4 J gives ~61 deg in the tube at this resolution (docs/tube.md)."""
    theta_s, _ = table
    assert 50.0 < theta_s < 72.0


def test_receding_angle_falls_with_speed_and_stays_below_advancing(table):
    theta_s, rows = table
    rec, adv = rows[("receding", 0.003)], rows[("advancing", 0.003)]
    assert rec["theta_d"] < theta_s - 6.0
    assert adv["theta_d"] > rec["theta_d"] + 10.0
    assert adv["theta_d"] > theta_s - 3.0
    assert rec["v_t"] < 0 < adv["v_t"]          # the contact line follows the substrate


def test_without_ivf_the_advancing_angle_stays_static(table):
    theta_s, rows = table
    assert rows[("advancing", 0.0)]["theta_d"] == pytest.approx(theta_s, abs=6.0)

"""The contact-line friction in the capillary tube on a reduced run (fix sph/clfriction,
docs/fix_sph_clfriction.md; docs/tube.md): the reduced tube of test_tube.py (L0 = 5e-5 m, the
viscous liquid, 8 ms equilibration, 15 ms at U = 0.04 m/s), with a free-slip wall (eta* = 0)
so that the friction is the only wall coupling, advancing and receding, zeta = 2 Pa s and 0.

Asserted, each against the same run with the friction off:
- without it advancing and receding stay at the same angle (free slip, test_tube.py);
- with it they split as the molecular-kinetic theory says: the advancing angle rises and the
  receding falls, each by delta cos theta = zeta_eff U / gamma with zeta_eff within a factor
  0.6-1.6 of zeta (measured 0.85-1.3 in the tube study, docs/tube.md), the two about equal
  (the linear law is symmetric): their ratio within 0.5-2.
"""
import math

import pytest

from tube_runs import reduced_tube

REDUCED = {"L0": 5e-5, "tequil": 0.008, "tdamp": 0.005, "duration": 0.015, "nframes": 30,
           "U": 0.04, "av": 0.9, "eta_cal": 0.177, "etastar": 0.0}
ZETA = 2.0
GAMMA = 0.28
CASES = [("advancing", 0.0), ("receding", 0.0), ("advancing", ZETA), ("receding", ZETA)]


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    data = reduced_tube(tmp_path_factory.mktemp("tube_clf"), REDUCED,
                        [{"direction": d, "zeta": z} for d, z in CASES])
    rows = {(r["direction"], ZETA if "zeta" in r["run"] else 0.0): r for r in data["runs"]}
    return data["static"], rows


def test_without_friction_the_free_slip_wall_gives_one_angle(table):
    _, rows = table
    adv, rec = rows[("advancing", 0.0)], rows[("receding", 0.0)]
    assert abs(adv["theta_d"] - rec["theta_d"]) < max(3 * math.hypot(adv["theta_d_err"], rec["theta_d_err"]), 1.0)


def test_friction_splits_the_angles_as_the_molecular_kinetic_theory_says(table):
    _, rows = table
    cos = lambda r: math.cos(math.radians(r["theta_d"]))
    predicted = ZETA * REDUCED["U"] / GAMMA                       # delta cos theta per direction
    up = cos(rows[("advancing", 0.0)]) - cos(rows[("advancing", ZETA)])
    down = cos(rows[("receding", ZETA)]) - cos(rows[("receding", 0.0)])
    assert 0.6 * predicted < up < 1.6 * predicted
    assert 0.6 * predicted < down < 1.6 * predicted
    assert 0.5 < up / down < 2.0

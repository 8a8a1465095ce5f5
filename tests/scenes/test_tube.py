"""The capillary tube on a reduced run (thesis Chapter 5; docs/tube.md): doubled spacing
L0 = 5e-5 m, the viscous liquid of the main job (eta = 0.177 Pa s), an 8 ms equilibration
(5 ms damped) shared by the four cases, 15 ms of substrate motion at U = 0.04 m/s (Ca =
0.025, 0.6 mm of travel after a 2 ms ramp), advancing and receding, with the interfacial
viscous force (eta* = 0.15 Pa s, near no-slip) and without it (free-slip wall).  Angles
are the means over the last third of each run with their blocked standard errors
(pylib.studies.tube_table).

The physics asserted, each against the same run with the IVF off (so that each test fails
when the IVF is switched off), with tolerances from the measured noise (3 combined standard
errors, and never below the run-to-run spread of ~1 deg):
- the IVF raises the advancing angle and lowers the receding one (Cox-Voinov: the viscous
  bending of the interface near a no-slip wall);
- without it the wall is free-slip: advancing and receding stay at the same angle;
- the column follows the substrate (the liquid's mean velocity within 0.1 U of U).
"""
import math

import pytest

from tube_runs import reduced_tube

REDUCED = {"L0": 5e-5, "tequil": 0.008, "tdamp": 0.005, "duration": 0.015, "nframes": 30,
           "U": 0.04, "av": 0.9, "eta_cal": 0.177}
CASES = [("advancing", 0.15), ("advancing", 0.0), ("receding", 0.15), ("receding", 0.0)]
SPREAD = 1.0      # deg: the run-to-run spread of the reduced angles (docs/tube.md)


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    data = reduced_tube(tmp_path_factory.mktemp("tube"), REDUCED,
                        [{"direction": d, "etastar": e} for d, e in CASES])
    return data["static"], {(r["direction"], r["etastar"]): r for r in data["runs"]}


def tolerance(a, b):
    return max(3.0 * math.hypot(a["theta_d_err"], b["theta_d_err"]), SPREAD)


def test_static_angle_and_the_liquid_at_rest(table):
    """alpha2 = 4.9e-4 J gives ~66 deg in this tube at this spacing; the liquid is quiet."""
    static, _ = table
    assert 58.0 < static["theta_s"] < 72.0
    assert static["noise_rms"] < 2e-3 and abs(static["column_vy"]) < 5e-4


def test_ivf_raises_the_advancing_angle(table):
    _, rows = table
    on, off = rows[("advancing", 0.15)], rows[("advancing", 0.0)]
    assert on["theta_d"] - off["theta_d"] > tolerance(on, off) + 2.0


def test_ivf_lowers_the_receding_angle(table):
    _, rows = table
    on, off = rows[("receding", 0.15)], rows[("receding", 0.0)]
    assert off["theta_d"] - on["theta_d"] > tolerance(on, off) + 2.0


def test_without_ivf_the_wall_is_free_slip(table):
    """Advancing and receding meniscus at the same angle without the IVF (the IVF's own
    effect, above, is several times larger)."""
    _, rows = table
    adv, rec = rows[("advancing", 0.0)], rows[("receding", 0.0)]
    assert abs(adv["theta_d"] - rec["theta_d"]) < tolerance(adv, rec) + 1.0


@pytest.mark.parametrize("case", CASES)
def test_column_follows_the_substrate(table, case):
    _, rows = table
    r = rows[case]
    assert abs(r["column_minus_substrate"]) < 0.1 * REDUCED["U"]
    assert math.copysign(1.0, r["v_t"]) == (1.0 if case[0] == "advancing" else -1.0)

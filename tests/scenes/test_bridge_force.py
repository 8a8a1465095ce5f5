"""The quasi-static capillary force of a 2D liquid bridge (issue 15, thesis Sec. 6.1): the top
substrate pulled slowly (U = 0.02 m/s, Ca = 0.003) from a 1 mm to a 2 mm gap, no rupture
(L0 = 5e-5 m, 10 ms equilibration; ~1 min).  The force per unit depth on the top substrate
(forces.txt) against the 2D bridge force with a circular meniscus of the measured contact
angle theta and contact half-width a in the gap H,

    F = 2 gamma sin(theta) + 2 gamma cos(theta) (2 a) / H

(the contact lines' pull plus the Laplace suction -2 gamma cos(theta) / H over the wetted
width; pylib.measure.bridge.eq210_force_2d).  Measured (docs/bridge.md): the formula is
1.7%, 5.7%, 7.8% and 9.5% below the measured force at 1.2, 1.4, 1.6 and 1.8 mm, the
difference growing as the neck forms and the meniscus departs from a circle; the same
stretch at half the speed gives the same force within 0.7% (quasi-static).  Without surface
tension (alpha1 = alpha2 = 0) there is no force and the test fails."""
import numpy as np
import pytest

from lmp_run import run_lmp
from pylib.io import read_csv
from pylib.measure import BridgeRupture
from pylib.measure.bridge import read_forces

SLOW = {"L0": 5e-5, "tequil": 0.01, "U": 0.02, "mode": "top", "gapmax": 2.0e-3, "gapmode": 2.0e-3,
        "nframes": 50, "alpha2": 4.9e-4}
TOLERANCE = 0.12        # the largest measured departure (9.5% at 1.8 mm) and the frame-to-frame scatter


@pytest.fixture(scope="module")
def stretch(tmp_path_factory):
    out = tmp_path_factory.mktemp("bridge_force")
    run_lmp("inputs/bridge.in", dict(SLOW, out=out), timeout=1200)
    run = out / "top_U0.02_flooryes"
    a = BridgeRupture(str(run / "bridge.dump")).run()
    return a.results, read_forces(str(run))


@pytest.mark.parametrize("gap", [1.2e-3, 1.5e-3, 1.8e-3])
def test_force_follows_the_2d_bridge_formula(stretch, gap):
    r, f = stretch
    assert r.summary["mode"] == "not ruptured"
    k = int(np.argmin(np.abs(r.gap - gap)))
    assert abs(r.gap[k] - gap) < 0.05e-3
    measured = -float(np.interp(r.time[k], f["time"], f["Fy_top"]))     # attraction > 0
    model = float(r.F_eq210_top[k])
    gamma = 0.28
    # the contact lines alone pull less than the whole: the Laplace suction is there
    assert measured > 2 * gamma * np.sin(np.radians(r.theta_top[k]))
    assert model == pytest.approx(measured, rel=TOLERANCE)

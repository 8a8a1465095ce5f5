"""Young's angle is one number (issue 22; docs/calibration.md "Young's angle: the sizes and the
approach"): one alpha2 gives one static angle on a plate and in a tube.

Reduced scenes at L0 = 5e-5 m, alpha2 = 4.9e-4 J, the tube's liquid (av 0.9, eta 0.177 Pa s), no
gravity (it lowers the drop's circle by 0.5-1.1 deg and the tube's by < 0.1 deg):
- the plate: a disc of 0.9 mm radius on a 7 mm plate, 40 ms (the first 8 damped), the angle
  from 30 ms on against the liquid's boundary line;
- the tube: 4.8 mm wide, a 0.9 mm column, approached from below (`-var alpha2_start 6e-4` for the
  damped 10 ms lifts the meniscus first; from above it creeps down for 50 ms and more), 30 ms, the
  angle from 20 ms on against the liquid's wall lines.  A narrower tube reads low: 2.4 mm by
  1.2-1.7 deg (the calibration page's table); the smaller drop reads high.
The plate and the tube run side by side (2 cores), ~2.5 min a wall.

- The rest-pressure wall (`-var wallbc rest -var wallcore 1 -var wallcoreh 0.5`): within 3 deg
  (measured 76.87 against 75.18 deg).
- Today's default wall, the mirror, whose first layer rests where it was formed: the same pair
  differs by far more (measured 75.75, with a 0.8 % film, against 69.65 deg), so the test fails
  there.  Its tube comes from above (from below its
  liquid climbs the walls as a film at 6e-4 J and the run goes unstable).
"""
from concurrent.futures import ThreadPoolExecutor

import pytest

from lmp_run import run_lmp
from pylib.measure import sessile, tube

SCENE = {"L0": 5e-5, "alpha2": 4.9e-4, "g": 0.0, "av": 0.9, "eta_cal": 0.177}
WALLS = {"rest": {"wallbc": "rest", "wallcore": 1.0, "wallcoreh": 0.5}, "mirror": {"wallbc": "mirror"}}
PLATE = {"R0": 9e-4, "Wp": 7e-3, "steps": 50000, "every": 500, "tdamp": 0.008}
TUBE = {"W": 4.8e-3, "Hliq": 9e-4, "tequil": 0.03, "stop_after_equil": "yes"}
# from below on the rest wall; the mirror cannot come from below: at alpha2 = 6e-4 J its liquid
# climbs the walls as a film and the run goes unstable (a particle at rho < 0 at 14.7 ms)
APPROACH = {"rest": {"alpha2_start": 6e-4}, "mirror": {}}


def plate_angle(out, wall):
    run_lmp("inputs/sessile.in", dict(SCENE, out=out, **PLATE, **WALLS[wall]), timeout=1200)
    return sessile.SessileContactAngle(str(out / "sessile.dump"), t_start=0.03).run().results.summary


def tube_angle(out, wall):
    # the tube deck takes the liquid's av and eta itself (its defaults are the tube's liquid)
    v = {k: SCENE[k] for k in ("L0", "alpha2", "g")}
    run_lmp("inputs/tube.in", dict(v, out=out, **TUBE, **WALLS[wall], **APPROACH[wall]), timeout=1200)
    m = tube.TubeMeniscus(str(out / "equil.dump"), t_start=0.02, wall_line="liquid")
    return m.run().results.summary


@pytest.fixture(scope="module")
def angles(tmp_path_factory):
    root = tmp_path_factory.mktemp("young")
    out = {}
    for wall in WALLS:
        with ThreadPoolExecutor(max_workers=2) as pool:
            p = pool.submit(plate_angle, root / f"plate_{wall}", wall)
            t = pool.submit(tube_angle, root / f"tube_{wall}", wall)
            out[wall] = (p.result(), t.result())
    return out


def test_one_alpha2_gives_one_angle_on_the_plate_and_in_the_tube(angles):
    plate, tube_ = angles["rest"]
    assert plate["film_fraction"] < 0.01, plate
    err = (plate["theta_err"] ** 2 + tube_["theta_mean_err"] ** 2) ** 0.5
    assert abs(plate["theta"] - tube_["theta_mean"]) < 3.0 + 2 * err, (plate["theta"], tube_["theta_mean"], err)


def test_the_mirror_wall_gives_two_angles(angles):
    """The same scenes on the default wall: the test above fails there."""
    plate, tube_ = angles["mirror"]
    assert abs(plate["theta"] - tube_["theta_mean"]) > 5.0, (plate["theta"], tube_["theta_mean"])


def test_alpha2_start_changes_only_the_damped_part(tmp_path):
    """-var alpha2_start (both decks): equal to alpha2 it is the plain run to every digit (the
    switch re-sets the IPF and core terms alone); another value changes the run."""
    from lmp_run import thermo_table
    base = dict(L0=5e-5, alpha2=4.9e-4, R0=6e-4, Wp=5e-3, steps=1000, every=250, tdamp=4e-4, **WALLS["rest"])
    ke = {}
    for a2s in (0.0, 4.9e-4, 6e-4):
        th = thermo_table(run_lmp("inputs/sessile.in", dict(base, alpha2_start=a2s, out=tmp_path / f"a{a2s}")))
        ke[a2s] = th["c_ke"][-1]
    assert ke[4.9e-4] == ke[0.0]
    assert ke[6e-4] != ke[0.0]

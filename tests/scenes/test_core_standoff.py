"""A core that reaches the standoff (issue 22; docs/calibration.md "A core that reaches the
standoff"): the liquid's first layer has one resting height above a solid, not two.

With the core of h_c = 0.5 L0 (reach 0.87 L0 in the plane from the skins, 0.37 L0 above the
surface) the adhesion pulls particles below the first layer (1.3 L0 above the surface) into a
second, close standoff at ~0.35 L0, where the core's tail and the solid's pressure hold them.
How many get there depends on the scene (17 % of the first layer under a 0.6 mm drop, 23 % in a
2.4 mm tube, 36 % in a 1.2 mm tube after it switched at 70 ms, its angle falling from ~72 to 55
deg), which is the size effect of the following wall.  With h_c = 0.8 L0 (the core up to
1.02 L0 above the surface) the close standoff is gone.

- The start: with a core that reaches past the lattice's first layer the decks start the liquid
  ``startgap`` spacings further out (inputs/include/setup/model.lmp): no liquid particle starts
  inside the core, and without the core (or with h_c = 0.5 L0) the start is today's.
- The mechanism: a 0.6 mm drop of the thin liquid at alpha2 = 4.9e-4 J, L0 = 5e-5 m, on the
  following wall with one pressure per type, 10 ms (its close layer forms in the damped
  landing, 4 ms, and stays: 18 particles at h_c = 0.5 L0 in the 40 ms run of the calibration,
  none at 0.8).  The test fails on today's core.
Two drops side by side, ~30 s.
"""
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from lmp_run import run_lmp
from pylib.io import dump

L0 = 5e-5
FOLLOW_TYPE = {"wallbc": "follow_type", "walltau": 2e-3, "wallcore": 1.0}
DROP = {"L0": L0, "alpha2": 4.9e-4, "R0": 6e-4, "Wp": 8e-3, "tdamp": 0.004, "every": 2500}


def heights(out, wallcoreh, steps):
    """The liquid's heights above the plate surface (L0) in every frame."""
    run_lmp("inputs/sessile.in", dict(DROP, out=out, steps=steps, wallcoreh=wallcoreh, **FOLLOW_TYPE), timeout=900)
    return [fr.x[fr.types == 1, 1] / L0 for fr in dump.frames(str(out / "sessile.dump"))]


@pytest.fixture(scope="module")
def drops(tmp_path_factory):
    root = tmp_path_factory.mktemp("core")
    with ThreadPoolExecutor(max_workers=2) as pool:
        jobs = {f: pool.submit(heights, root / f"core_{f}", f, 12500) for f in (0.5, 0.8)}
        return {f: j.result() for f, j in jobs.items()}


def test_the_liquid_starts_clear_of_the_core(drops):
    """The disc's lowest particle starts on the first lattice row above lift (1 L0) with the core
    of 0.5 L0, today's start (1.5 L0), and on the first above lift + startgap (1.52 L0) with the
    core of 0.8 L0 (2.5 L0), beyond the core's top (1.02 L0)."""
    assert drops[0.5][0].min() == pytest.approx(1.5, abs=0.01)
    top = np.sqrt(4 * 0.8 ** 2 - 0.25) - 0.5
    assert drops[0.8][0].min() == pytest.approx(2.5, abs=0.01) and drops[0.8][0].min() > top


def test_no_particle_rests_in_the_close_standoff(drops):
    """After the landing no liquid particle sits below 0.8 L0 with the core of 0.8 L0; with the
    core of 0.5 L0 a close layer forms (the test fails there)."""
    close = {f: [int((h < 0.8).sum()) for h in frames[2:]] for f, frames in drops.items()}
    assert max(close[0.8]) == 0, close[0.8]
    assert min(close[0.5]) >= 8, close[0.5]


def test_the_rise_deck_refuses_a_core_it_cannot_start_clear_of(tmp_path):
    out = run_lmp("inputs/capillary_rise.in", {"out": tmp_path, "wallcore": 1.0, "wallcoreh": 0.8}, check=False)
    assert "capillary_rise.in: the liquid-solid core -var wallcore 1.0 -var wallcoreh 0.8 reaches 1.02 L0" in out
    assert "give wallcoreh <= 0.55" in out


# ------------------------------------------------------------------ one angle on a plate and in a tube
# The rest-pressure wall at alpha2 = 4.9e-4 J, L0 = 5e-5 m, g = 0, the tube's liquid: a 0.9 mm
# drop (30 ms, the angle from 20 ms on) against a 2.4 mm tube approached from below (35 ms, the
# angle from 25 ms on).  With the core of 0.5 L0 the tube's walls take a close layer (29 % of
# their first layer at 50 ms against the drop's 18 %) and read 2.8 deg below the drop at these
# windows (3.25 at 50 ms, the same at 2.5e-5 m: the size effect of docs/calibration.md's third
# and fourth passes); with 0.8 L0 neither has a close layer and they agree within 0.5 deg
# (0.10 at 50 ms).  Four runs, two at a time, ~4 min.
REST = {"L0": L0, "alpha2": 4.9e-4, "g": 0.0, "wallbc": "rest", "wallcore": 1.0}
PLATE = {"R0": 9e-4, "Wp": 7e-3, "steps": 37500, "every": 500, "tdamp": 0.008, "av": 0.9, "eta_cal": 0.177}
TUBE = {"W": 2.4e-3, "Hliq": 9e-4, "tequil": 0.035, "alpha2_start": 6e-4, "stop_after_equil": "yes"}


def plate_and_tube(root, wallcoreh):
    from pylib.measure import sessile, tube
    v = dict(REST, wallcoreh=wallcoreh)
    run_lmp("inputs/sessile.in", dict(v, out=root / "plate", **PLATE), timeout=1200)
    run_lmp("inputs/tube.in", dict(v, out=root / "tube", **TUBE), timeout=1200)
    p = sessile.SessileContactAngle(str(root / "plate" / "sessile.dump"), t_start=0.02).run().results.summary
    t = tube.TubeMeniscus(str(root / "tube" / "equil.dump"), t_start=0.025, wall_line="liquid").run().results.summary
    return p["theta"], t["theta_mean"]


@pytest.fixture(scope="module")
def young_pairs(tmp_path_factory):
    root = tmp_path_factory.mktemp("young_core")
    with ThreadPoolExecutor(max_workers=2) as pool:
        jobs = {f: pool.submit(plate_and_tube, root / f"core_{f}", f) for f in (0.5, 0.8)}
        return {f: j.result() for f, j in jobs.items()}


def test_one_alpha2_gives_one_angle_on_a_plate_and_in_a_narrow_tube(young_pairs):
    plate, tube = young_pairs[0.8]
    assert abs(plate - tube) < 1.5, (plate, tube)


def test_with_the_short_core_the_narrow_tube_reads_low(young_pairs):
    """The same pair with the core of 0.5 L0: the test above fails there."""
    plate, tube = young_pairs[0.5]
    assert plate - tube > 2.0, (plate, tube)

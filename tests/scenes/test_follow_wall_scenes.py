"""The following wall (-var wallbc follow -var walltau 2e-3 -var wallcore 1 -var wallcoreh 0.5;
docs/calibration.md "A wall that follows slowly"): the rest-pressure wall whose pressure relaxes
to its liquid neighbours' average.  What it must keep of the rest wall, and what it must add.

- (Free slip without the IVF: tests/scenes/test_rest_wall.py, with the rest wall's bounds.)
- A stretched bridge keeps its substrates: a bridge that starts its stretch at ~81 deg (U = 0.1
  m/s, top substrate moving, to a 3.6 mm gap; the mode map's) stays on both substrates on the
  following wall (measured: not ruptured at 3.54 mm); on the rest wall (its P_w fixed above the
  stretched liquid's pressure) the same bridge lets go of both substrates (measured at 2.89 mm;
  docs/bridge.md, "On the rest-pressure wall"), so the test fails there.  With one pressure per
  solid type (`-var wallbc follow_type`) its 80 deg bridge (starting at 73 deg) holds likewise.
"""
from concurrent.futures import ThreadPoolExecutor

import pytest

from lmp_run import run_lmp
from pylib.measure import BridgeRupture

CORE = {"wallcore": 1.0, "wallcoreh": 0.5}
FOLLOW = {"wallbc": "follow", "walltau": 2e-3, **CORE}
FOLLOW_TYPE = {"wallbc": "follow_type", "walltau": 2e-3, **CORE}
REST = {"wallbc": "rest", **CORE}
# alpha2 for a bridge that starts its stretch at ~81 deg on each wall at L0 = 5e-5 m (the rest
# wall's 80 deg of calibrate --wall rest_5e5: 81.7 deg; the following wall's: 81.2 deg,
# docs/data/bridge/follow_wall)
# wall follow_type: its 80 deg of calibrate --wall follow_type_5e5 (the stretch starts at 73 deg)
BRIDGE_80 = {"rest": 4.801e-4, "follow": 3.77e-4, "follow_type": 4.42e-4}
BRIDGE = {"L0": 5e-5, "tequil": 0.015, "mode": "top", "U": 0.1, "gapmax": 3.6e-3, "nframes": 40}


def stretched_bridge(root, wall):
    out = root / wall
    walls = {"rest": REST, "follow": FOLLOW, "follow_type": FOLLOW_TYPE}
    run_lmp("inputs/bridge.in", dict(BRIDGE, out=out, alpha2=BRIDGE_80[wall], **walls[wall]), timeout=1800)
    return BridgeRupture(str(out / "top_U0.1_flooryes" / "bridge.dump")).run().results.summary


@pytest.fixture(scope="module")
def bridges(tmp_path_factory):
    root = tmp_path_factory.mktemp("bridges")
    with ThreadPoolExecutor(max_workers=2) as pool:    # three single-rank runs, two at a time
        jobs = {w: pool.submit(stretched_bridge, root, w) for w in BRIDGE_80}
        return {w: j.result() for w, j in jobs.items()}


@pytest.mark.parametrize("wall", ["follow", "follow_type"])
def test_a_stretched_bridge_keeps_its_substrates(bridges, wall):
    assert "detached" not in bridges[wall]["mode"], bridges[wall]["mode"]


def test_on_the_rest_wall_it_lets_go(bridges):
    """The same bridge on the rest wall: the test above fails there."""
    assert "detached" in bridges["rest"]["mode"], bridges["rest"]["mode"]

"""Capillary rise in a slot on a reduced run (docs/validation.md): w = 1 mm, g = 200 m/s2,
L0 = 5e-5 m (5962 particles), 10 ms from a flat start (~40 s per run on one core).

The full run (60 ms) ends within 1-2 % of Jurin's height at its own static angle; in 10 ms the
column is still rising (the approach takes ~20-30 ms, much slower than Lucas-Washburn's
3.5 ms, docs/validation.md), so this test asserts the direction and the size of the rise, with
tolerances from the measured runs:
- wetting plates (alpha2 = 5.3e-4 J): the liquid rises in the slot, its lifted area S is
  positive and the column has passed half of Jurin's height (measured: 0.77 of it at 10 ms,
  0.83 at 15 ms), with a static angle below 90 deg (measured 62.0 deg at 10 ms);
- the control without wetting (alpha2 = 3e-4 J, ~118 deg on a plate; alpha2 = 0 goes unstable
  in this scene: docs/validation.md): the slot's level falls below the pool's, S < 0
  (measured: h = -1.03 mm at 10 ms).
"""
import pytest

from lmp_run import run_lmp
from pylib.measure import analyse

REDUCED = {"L0": 5e-5, "duration": 0.010, "dtframe": 5e-4}


def rise(tmp_path_factory, name, **variables):
    out = tmp_path_factory.mktemp(name)
    run_lmp("inputs/capillary_rise.in", dict(REDUCED, out=out, **variables), timeout=600)
    return analyse("rise", str(out), t_eq=0.0075).results.summary


@pytest.fixture(scope="module")
def rises(tmp_path_factory):
    """The two runs side by side (one core each): the suite's time, not the runs', is the cost."""
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(max_workers=2) as pool:
        wet = pool.submit(rise, tmp_path_factory, "rise_wet")
        dry = pool.submit(rise, tmp_path_factory, "rise_dry", alpha2=3.0e-4)
        return wet.result(), dry.result()


@pytest.fixture(scope="module")
def wetting(rises):
    return rises[0]


@pytest.fixture(scope="module")
def non_wetting(rises):
    return rises[1]


def test_wetting_plates_lift_the_liquid_towards_jurin(wetting):
    s = wetting
    assert s["S"] > 0
    assert s["theta_static"] < 90.0
    assert 0.5 < s["h_final"] / s["h_jurin"] < 1.05


def test_without_wetting_the_slot_is_depressed(non_wetting):
    assert non_wetting["S"] < 0
    assert non_wetting["h_final"] < 0

"""The liquid bridge on a reduced deck (L0 = 5e-5 m, 2 ms equilibration, 10 ms stretch at
0.15 m/s): the density floor makes it rupture (Sec. 6.1), liquid is conserved, symmetric
wettability transfers half, the capillary force is attractive before rupture and ~0 after."""
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from lmp_run import run_lmp
from pylib.bridge import BridgeRupture

REDUCED = {"L0": 5e-5, "tequil": 0.002, "U": 0.15, "mode": "top", "nframes": 40}


@pytest.fixture(scope="module")
def bridges(tmp_path_factory):
    out = tmp_path_factory.mktemp("bridge")

    def stretch(floor):
        run_lmp("inputs/bridge.in", dict(REDUCED, floor=floor, out=out), timeout=1200)
        return BridgeRupture(str(out / f"top_U0.15_floor{floor}" / "bridge.dump")).run()

    with ThreadPoolExecutor(2) as pool:
        return dict(zip(("yes", "no"), pool.map(stretch, ("yes", "no"))))


def test_bridge_ruptures_with_the_floor_only(bridges):
    """Sec. 6.1: with the Tait EOS alone the stretched bridge does not break (negative
    pressure holds it); with the floor rho* = max(rho, rho0) it does, before the gap
    reaches 3 mm."""
    assert bridges["no"].results.summary["mode"] == "not ruptured"
    s = bridges["yes"].results.summary
    assert s["mode"] in ("ruptured", "droplet in the middle")
    assert s["rupture_time"] is not None and s["rupture_time"] < 2e-3 / 0.15


def test_liquid_is_conserved_and_symmetric_wetting_splits_it_evenly(bridges):
    """Every liquid particle is in the top part, the bottom part or a satellite; with the
    same alpha2 on both substrates the top keeps omega = 0.5 +- 0.2 (the top moves, so
    inertia biases it; the thesis's 'both moving' runs give 0.5 at high U)."""
    a = bridges["yes"]
    r = a.results
    total = r.n_top[-1] + r.n_bottom[-1] + r.n_free[-1] + r.n_bridge[-1]
    assert total == r.summary["n_liquid"]
    assert r.summary["n_liquid"] == int(np.sum(r.n_top[0] + r.n_bottom[0] + r.n_free[0] + r.n_bridge[0]))
    assert 0.3 < r.summary["omega"] < 0.7


def test_capillary_force_is_attractive_before_rupture_and_vanishes_after(bridges):
    """The summed reaction on the top substrate (forces.txt) pulls it down while the bridge
    holds (mean Fy_top < 0 over the first half of the stretch) and is ~0 once the top part
    is a drop hanging on it (|mean| after rupture < 10% of the before value)."""
    a = bridges["yes"]
    f = a.results.forces
    assert f is not None
    t, fy = np.asarray(f["time"]), np.asarray(f["Fy_top"])
    t_r = a.results.summary["rupture_time"]
    before = fy[(t > 0.1 * t_r) & (t < 0.6 * t_r)].mean()
    after = fy[t > t_r + 0.25 * (t.max() - t_r)]
    assert before < 0
    # after rupture only gravity and the hanging drop's weight remain (tiny)
    assert abs(after.mean()) < 0.1 * abs(before)

"""The rest-pressure wall (-var wallbc rest -var wallcore 1 -var wallcoreh 0.5;
docs/calibration.md "Wetting"): a wetting drop lowers its cap angle instead of growing a
precursor film, and its angle does not remember how the drop was laid on the plate.

inputs/sessile.in at L0 = 5e-5 m (a disc of 0.6 mm radius on a 5 mm plate, 8 ms, the first 2
ms damped; ~10 s a run), the angle against the liquid's boundary line over the last 3 ms:
- alpha2 = 6e-4 J: with the rest wall the cap reads <= 35 deg with no film (< 1% of the
  particles beyond the contact points); with today's default wall (the mirror) the same
  alpha2 grows a film of > 8% and a cap above 55 deg, so the test fails on the mirror;
- alpha2 = 4.9e-4 J, the disc laid on the plate (lift 0) or a spacing above it (lift 1): the
  rest wall's angles agree within 1.5 deg plus their errors (with the mirror the tube's
  liquid keeps its initial standoff, and the angle with it: 65.8 against 75.8 deg);
- the channel of the free-fall test: the rest wall exerts no tangential force."""
import pytest

from lmp_run import run_lmp
from pylib.measure import sessile

REDUCED = {"L0": 5e-5, "R0": 6e-4, "Wp": 5e-3, "steps": 10000, "every": 500, "tdamp": 0.002}
REST = {"wallbc": "rest", "wallcore": 1.0, "wallcoreh": 0.5}
# the following walls (docs/calibration.md "A wall that follows slowly"), for the free-slip test
FRICTIONLESS = {"rest": REST, "follow": dict(REST, wallbc="follow", walltau=2e-3),
                "follow_type": dict(REST, wallbc="follow_type", walltau=2e-3)}


def drop(tmp_path, name, **variables):
    out = tmp_path / name
    run_lmp("inputs/sessile.in", dict(REDUCED, out=out, **variables))
    return sessile.SessileContactAngle(str(out / "sessile.dump"), t_start=0.005).run().results.summary


def angle(s):
    return s["theta"] if s["theta"] == s["theta"] else s["theta_area"]


def test_a_wetting_drop_lowers_its_angle_without_a_film(tmp_path):
    rest = drop(tmp_path, "rest", alpha2=6e-4, **REST)
    mirror = drop(tmp_path, "mirror", alpha2=6e-4)
    assert angle(rest) <= 35.0 and rest["film_fraction"] < 0.01, rest
    assert mirror["film_fraction"] > 0.08 and angle(mirror) > 55.0, mirror


def test_the_angle_does_not_remember_how_the_drop_was_laid(tmp_path):
    laid = drop(tmp_path, "lift0", alpha2=4.9e-4, lift=0.0, **REST)
    dropped = drop(tmp_path, "lift1", alpha2=4.9e-4, lift=1.0, **REST)
    err = (laid.get("theta_err", 0.0) ** 2 + dropped.get("theta_err", 0.0) ** 2) ** 0.5
    assert abs(laid["theta"] - dropped["theta"]) < 1.5 + 2 * err, (laid["theta"], dropped["theta"], err)


@pytest.mark.parametrize("wall", sorted(FRICTIONLESS))
def test_the_rest_wall_is_frictionless_without_the_ivf(tmp_path, wall):
    """The 1.2 mm channel of tests/scenes/test_scenes.py with the rest wall and its core stop:
    with eta* = 0 the liquid falls freely for 10 ms (measured 1.004-1.053 of -g t, 1.008 at
    the end; the mirror: 1.004-1.046, 1.006); likewise on the following walls, per solid and per
    type."""
    import json

    import numpy as np

    from lmp_run import thermo_table
    out = tmp_path / "channel"
    v = dict(L0=5e-5, W=1.2e-3, Ly=5.0e-4, etastar=0.0, steps=12500, every=500, out=out, **FRICTIONLESS[wall])
    th = thermo_table(run_lmp("inputs/channel.in", v))
    t, vy = np.array(th["Time"]), np.array(th["c_vy"])
    ratio = vy[t > 0] / (-json.load(open(out / "meta.json"))["g"] * t[t > 0])
    assert np.all(ratio > 0.97) and np.all(ratio < 1.12), ratio
    assert ratio[-1] == pytest.approx(1.0, abs=0.05), ratio

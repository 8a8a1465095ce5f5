"""The stability window (docs/stability.md) on a small scene: liquid falling between two
plates (inputs/channel.in, L0 = 5e-5 m, 0.6 mm wide, 1500 steps = 1.2 ms), which has
every term of the model (SPH, IPF liquid-liquid and liquid-solid, wall force, IVF).

Inside the window a run stays bounded: no error, the density within 3% of rho0, no
particle lost, and the liquid never faster than free fall (the walls cannot push it
along) by more than the corrugation's stick-slip (12%).  Past a limit the guard says
which one, naming it, or stops the run."""
import numpy as np
import pytest

from lmp_run import LammpsError, run_lmp, thermo_table

BASE = {"L0": 5e-5, "W": 6e-4, "Ly": 1.0e-3, "steps": 1500, "every": 100}


def channel(tmp_path, **kw):
    out = tmp_path / "ch"
    text = run_lmp("inputs/channel.in", dict(BASE, out=out, **kw))
    return text, thermo_table(text)


@pytest.mark.parametrize("extreme", [
    {"av": 0.07},            # eta = 0.017 Pa s, the lowest calibrated viscosity
    {"av": 1.0},             # eta = 0.21 Pa s, past the thesis's 0.185
    {"etastar": 0.15},       # IVF number 2 eta* dt / m = 0.096 (dt = 8.0e-7 s), just inside 0.1
    {"alpha2": 0.0},         # no adhesion
    {"alpha2": 7e-4},        # complete wetting
    {"dtfac": 0.97},         # dt at the CFL limit 0.25 h / (c + |u|max) (3% for the flow)
], ids=lambda d: "-".join(f"{k}{v}" for k, v in d.items()))
def test_extreme_inside_the_window_stays_bounded(tmp_path, extreme):
    text, th = channel(tmp_path, **extreme)
    assert "WARNING: fix sph/guard" not in text
    rho = np.r_[th["c_rhomin"], th["c_rhomax"]]
    assert np.all(np.abs(rho / 1000.0 - 1.0) < 0.03), (rho.min(), rho.max())
    t, vy = np.array(th["Time"]), np.array(th["c_vy"])
    assert np.all(np.isfinite(vy))
    assert np.all(-vy[1:] <= 1.12 * 9.8 * t[1:])
    natoms = [int(l.split()[-2]) for l in text.splitlines() if l.startswith("Loop time")]
    assert len(set(natoms)) == 1                        # nobody lost


def test_ivf_past_its_explicit_limit_is_reported(tmp_path):
    """eta* = 0.25 Pa s: 2 eta* dt / m = 0.16 > 0.1 - the guard warns once, naming the IVF limit."""
    text, _ = channel(tmp_path, etastar=0.25, steps=200)
    warn = [l for l in text.splitlines() if l.startswith("WARNING: fix sph/guard")]
    assert len(warn) == 1 and "interfacial viscous force" in warn[0], warn


def test_ivf_far_past_its_limit_stops_the_run(tmp_path):
    """eta* = 5 Pa s: dt is 32x the IVF limit - the run stops at step 0 with the limit named."""
    with pytest.raises(LammpsError) as err:
        channel(tmp_path, etastar=5.0, steps=200)
    assert "fix sph/guard" in err.value.message and "interfacial viscous force" in err.value.message
    assert "step 0" in err.value.message


def test_dt_twice_the_limit_warns_and_names_the_cfl_limit(tmp_path):
    text, _ = channel(tmp_path, dtfac=2.0, steps=200)
    warn = [l for l in text.splitlines() if l.startswith("WARNING: fix sph/guard")]
    assert len(warn) == 1 and "CFL (Eq. 3.21)" in warn[0], warn

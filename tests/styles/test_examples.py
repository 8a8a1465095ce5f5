"""The example decks of inputs/examples/ (one per style, docs/<style>.md): each runs from
the repository root without an ERROR line, in a few seconds, and the number it prints
(its RESULT line) shows the physics the style is there for."""
import functools
import math
import os
import re

import numpy as np
import pytest

from lmp_run import ROOT, LammpsError, run_lmp

EXAMPLES = ["pair_sph_tait", "pair_sph_ipf", "pair_sph_wall", "pair_sph_ivf", "pair_sph_capillary",
            "fix_sph_xsph", "fix_sph_guard", "fix_sph_clfriction", "compute_sph_dtlimit"]
L0, RHO0 = 2.5e-5, 1000.0
H, M0 = 3.0 * L0, RHO0 * L0 * L0


def deck(name):
    return os.path.join("inputs", "examples", name + ".in")


def parse_result(output, name):
    """The 'RESULT <name>: key = value ...' line as {key: float or str}."""
    lines = [l for l in output.splitlines() if l.startswith(f"RESULT {name}:")]
    assert len(lines) == 1, f"{name}: expected one RESULT line"
    out = {}
    for key, val in re.findall(r"(\w+) = (\S+)", lines[0]):
        try:
            out[key] = float(val)
        except ValueError:
            out[key] = val
    return out


@functools.lru_cache(maxsize=None)
def run_example(name, **variables):
    out = run_lmp(deck(name), variables or None, timeout=120)
    return out, parse_result(out, name)


def run_with(name, variables):
    return run_lmp(deck(name), variables, timeout=120)


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_runs_without_error(name):
    out, res = run_example(name)
    assert not [l for l in out.splitlines() if l.startswith("ERROR")]
    assert res


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_runs_with_the_guard(name):
    """Issue 14: a user who copies an example gets a run that stops with a message when it goes
    unstable, not NaN output and exit 0: every example deck defines fix sph/guard."""
    text = open(os.path.join(ROOT, deck(name))).read()
    assert any("sph/guard" in line.split("#")[0] for line in text.splitlines())


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_writes_only_into_runs_examples(name):
    """Decks print their results; any file a deck writes goes to runs/examples/."""
    text = open(os.path.join(ROOT, deck(name))).read()
    for line in text.splitlines():
        code = line.split("#")[0].split()
        if not code:
            continue
        writes = code[0] in ("dump", "write_data", "write_restart", "write_dump", "log",
                             "restart") or "file" in code or "append" in code
        if writes:
            assert "runs/examples/" in line, f"{name}: writes outside runs/examples: {line}"


def test_tait_shear_wave_decays_at_the_artificial_viscosity():
    """The shear wave loses > 80% of its amplitude in 600 steps; the viscosity measured from
    the decay after the start-up transient is 0.2-1.0 x the 2D estimate alpha c h / 8
    (as in tests/styles/test_tait.py), and the total momentum stays zero (< 1e-15 kg m/s per m)."""
    _, r = run_example("pair_sph_tait")
    assert 0.0 < r["amp_ratio"] < 0.2
    assert 0.2 < r["nu_ratio"] < 1.0
    assert abs(r["px"]) < 1e-15


def test_ipf_square_rounds_and_lowers_its_energy():
    """The IPF energy falls by > 1% of its start, and the farthest particle comes in from the
    square's corner towards the radius of the circle of equal area (ratio sqrt(2/pi) = 0.80
    for the ideal shapes; 0.78-0.92 allows the capillary oscillation); the density stays
    within 5% of rho0."""
    _, r = run_example("pair_sph_ipf")
    assert r["pe"] < r["pe0"] - 0.01 * abs(r["pe0"])
    assert 0.78 < r["rmax_ratio"] < 0.92
    assert r["rhomax"] < 1.05 * RHO0


def test_capillary_drop_rounds_and_wets_the_plate():
    """The whole model in one pair style: a square of liquid on a plate with alpha2 = alpha1
    (wetting) lowers its IPF energy by > 3%, spreads (its base more than 1.5x wider), stays
    above the plate's face (the wall force on the skin), and the guard sees nothing wrong."""
    out, r = run_example("pair_sph_capillary")
    assert r["pe"] < r["pe0"] - 0.03 * abs(r["pe0"])
    assert r["base_ratio"] > 1.5
    assert r["ymin_L0"] > 0.0
    assert "past the stable limit" not in out


def wall_potential(q):
    """G(q) = int_q^2 Wt(s)/s ds (capsph_model.h), for the closest approach."""
    a = [32.0, 0.0, -56.0, 0.0, 70.0, -56.0, 17.5, -2.0]
    return a[0] * math.log(2.0 / q) + sum(a[k] * (2.0 ** k - q ** k) / k for k in range(1, 8))


def test_wall_bounces_particles_back_elastically():
    """Both particles come back at the speed they came with (to 1e-3); the one above a wall
    particle stops where its kinetic energy equals the wall potential, mu K/beta_w G(r/h_w)
    with mu = m (to 1%); the one above a gap between two wall particles gets closer."""
    _, r = run_example("pair_sph_wall")
    assert r["ratio1"] == pytest.approx(-1.0, abs=1e-3)
    assert r["ratio2"] == pytest.approx(-1.0, abs=1e-3)
    v0, K, hw = 5.0, 17.64, 0.5 * L0
    target = 0.5 * v0 ** 2 / K
    lo, hi = 1e-6, 2.0 - 1e-9                      # G decreases with q: bisection
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if wall_potential(mid) > target else (lo, mid)
    assert r["gap1"] == pytest.approx(lo * hw / L0, rel=0.01)
    assert 0.0 < r["gap2"] < r["gap1"]


def test_ivf_slows_the_sliding_particle_at_the_analytic_rate():
    """u(t) = u0 exp(-2 eta* t/m) with exactly one wall particle within L0: to 1e-3; the
    particle lost > 80% of its speed; the explicit IVF number 2 eta* dt/m is << 1."""
    _, r = run_example("pair_sph_ivf")
    assert r["u_ratio"] == pytest.approx(r["expected"], rel=1e-3)
    assert r["u_ratio"] < 0.2
    assert r["ivf_number"] < 0.01


def test_clfriction_gives_minus_zeta_u_per_contact_line():
    """two contact lines (the shares add up to 2 within 3e-4) and F = -2 zeta u within 5e-4"""
    _, r = run_example("fix_sph_clfriction")
    assert r["lines"] == pytest.approx(2.0, abs=1e-3)
    assert r["force"] == pytest.approx(r["expected"], rel=5e-4)


def test_xsph_keeps_sound_waves_bounded_and_momentum_zero():
    """No artificial viscosity: the kinetic energy never exceeds 3 x its start (it settles
    near 0.8 x as the noise shares its energy with compression), and the total momentum
    stays at round-off (< 1e-12 of m N |v| = 3.6e-7 kg m/s per m)."""
    _, r = run_example("fix_sph_xsph")
    assert r["ke_max_ratio"] < 3.0
    assert 0.5 < r["ke_end_ratio"] < 1.2
    assert abs(r["px"]) < 4e-19 and abs(r["py"]) < 4e-19


def test_lammps_fix_sph_blows_up_on_the_same_deck():
    """What the deck's comment promises for -var integrator sph: LAMMPS's fix sph, with the
    density half a step late, amplifies the same sound waves by > 1e4 or loses atoms."""
    try:
        out = run_with("fix_sph_xsph", {"integrator": "sph"})
    except LammpsError as err:
        assert "Lost atoms" in err.message or "Out of range" in err.message
        return
    assert parse_result(out, "fix_sph_xsph")["ke_max_ratio"] > 1e4


def test_guard_warns_once_then_adapts_dt():
    """dt = 1.2 x the limit: exactly one warning, naming the CFL limit, and the run goes on;
    with 'adapt yes' dt = 0.8 x the limit (to 1e-3) after every check (21 changes)."""
    out, r = run_example("fix_sph_guard")
    warnings = [l for l in out.splitlines() if "fix sph/guard" in l and "past the stable limit" in l]
    assert len(warnings) == 1 and "CFL (Eq. 3.21)" in warnings[0]
    assert 1.0 < r["dt_over_limit_1"] < 3.0
    assert r["dt_over_limit_2"] == pytest.approx(0.8, rel=1e-3)
    assert r["nadapt"] == 21


def test_guard_stops_a_run_far_past_the_limit():
    """-var dtfac 4 (past fatal = 3): the run stops at step 0 with the message of the guard."""
    with pytest.raises(LammpsError) as err:
        run_with("fix_sph_guard", {"dtfac": 4})
    msg = err.value.message
    assert "fix sph/guard: dt =" in msg and "4.00 times the stable limit" in msg
    assert "CFL (Eq. 3.21)" in msg and "at step 0" in msg


def test_dtlimit_entries_follow_the_equations():
    """Each printed limit against its formula (to the 6 printed digits): Eq. 3.21 with the
    printed |u|_max, Eq. 3.22 with the printed |a|_max, Eq. 3.23 with nu = alpha c h/8 (and
    with the nu given), the IVF limit 0.1 m/(2 eta*); dt_limit is their minimum, here CFL,
    and the deck's dt is within it."""
    _, r = run_example("compute_sph_dtlimit")
    c, av, es = 42.0, 0.114, 0.006
    rel = 2e-5
    assert r["dt_cfl"] == pytest.approx(0.25 * H / (c + r["umax"]), rel=rel)
    assert r["dt_force"] == pytest.approx(0.25 * np.sqrt(H / r["amax"]), rel=rel)
    assert r["dt_visc"] == pytest.approx(0.125 * H * H / (av * c * H / 8.0), rel=rel)
    assert r["dt_visc_nu"] == pytest.approx(0.125 * H * H / 4.0e-5, rel=rel)
    assert r["dt_ivf"] == pytest.approx(0.1 * M0 / (2.0 * es), rel=rel)
    assert r["ivf_number"] == pytest.approx(2.0 * es * r["dt"] / M0, rel=rel)
    lims = [r["dt_cfl"], r["dt_force"], r["dt_visc"], r["dt_ivf"]]
    assert r["dt_limit"] == pytest.approx(min(lims), rel=1e-12)
    assert r["limiting"] == "CFL"
    assert r["umax"] > 0.1                   # the patch started at 0.1 m/s and spread
    assert r["dt"] < r["dt_limit"]

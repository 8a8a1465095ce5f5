"""The oscillating 2D drop on a reduced run (docs/validation.md): R = 1 mm at L0 = 5e-5 m
(1264 particles), the deck's 5 ms melt, then the n = 2 kick (V0 = 0.1 m/s, a0/R ~ 0.08)
and 10 ms (two periods); ~20 s per run on one core.

Asserted, with tolerances from the measured scatter (docs/validation.md):
- the frequency is Rayleigh's omega^2 = 6 gamma / (rho R^3), corrected for viscosity (the
  exact linear mode of pylib.core.theory), at the calibrated gamma = 0.28 N/m within 7%.
  Measured at these parameters over 15 ms: -3.5% (three seeds: -3.5 .. -3.6%, the fit's
  error +-0.2%), -3.1% .. -4.2% over a0/R = 0.04 .. 0.16; before the melt was hot enough the
  lattice's anisotropy moved it by -5.6 .. +2.8% with the mode's orientation: the tolerance
  is twice the measured offset, which the gamma of this geometry (0.26 N/m, as the drop's
  Young-Laplace pressure, against the slab's 0.28) explains;
- it decays, at a rate within a factor 2 of the exact viscous mode (measured +20%);
- the control: with the surface tension switched off (alpha1 = 0, the liquid at rho0 so
  that it has no pressure either, no melt) the same kick finds no restoring force: the
  amplitude grows as V0 t, and no oscillation near the formula is fitted.
"""
import math

import pytest

from lmp_run import run_lmp
from pylib.measure import analyse

REDUCED = {"L0": 5e-5, "R": 1e-3, "V0": 0.1, "duration": 0.010, "dtframe": 5e-5}
OMEGA_TOL = 0.07


@pytest.fixture(scope="module")
def drop(tmp_path_factory):
    out = tmp_path_factory.mktemp("drop")
    run_lmp("inputs/oscillating_drop.in", dict(REDUCED, out=out), timeout=600)
    return analyse("oscillation", str(out)).results


@pytest.fixture(scope="module")
def no_tension(tmp_path_factory):
    out = tmp_path_factory.mktemp("drop_nogamma")
    run_lmp("inputs/oscillating_drop.in",
            dict(REDUCED, out=out, alpha1=0.0, rhoeq=1000.0, vnoise=0.0, tequil=0.001,
                 duration=0.005), timeout=600)
    return analyse("oscillation", str(out)).results


def test_frequency_is_rayleighs_at_the_calibrated_gamma(drop):
    s = drop.summary
    assert s["fit_ok"] and s["periods"] > 1.5
    assert s["sigma_omega"] < 0.01 * s["omega"]                    # the fit is sharp
    assert abs(s["omega"] / s["omega_theory"] - 1) < OMEGA_TOL, s["omega_rel_err"]
    # the implied gamma against the slab's 0.28 N/m, with the same tolerance (omega ~ sqrt(gamma))
    assert abs(s["gamma_implied"] / 0.28 - 1) < 2 * OMEGA_TOL
    # the surface and the area-moment amplitudes agree
    assert s["omega_moment"] == pytest.approx(s["omega"], rel=0.01)


def test_the_oscillation_decays_at_a_viscous_rate(drop):
    s = drop.summary
    assert s["beta"] > 5 * s["sigma_beta"]
    assert 0.5 < s["beta"] / s["beta_theory"] < 2.0


def test_without_surface_tension_there_is_no_oscillation(no_tension):
    r, s = no_tension, no_tension.summary
    # the kick's shear flow coasts: a(t) ~ V0 t, monotonic
    t_end = r.time[-1]
    assert r.a[-1] > 0.5 * REDUCED["V0"] * t_end
    omega0 = 2 * math.pi / 4.85e-3            # the formula's frequency at R = 1 mm, gamma = 0.28
    if s["fit_ok"]:                          # a fit may find a long "period": not the formula's
        assert abs(s["omega"] / omega0 - 1) > 0.5

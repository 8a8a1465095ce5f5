"""The mirror boundary of sph/tait conserves energy (MODEL.md Eq. 3.15-3.16 with solids in the
sums; docs/tube.md "The liquid's noise"): with the solid's share of the liquid's continuity
counted twice, the work of the mirrored pressure force equals the change of internal energy,
and the total energy of a liquid column in a closed tube can only fall (the artificial
viscosity dissipates).  The mirror in the momentum equation alone (`boundary mirror/momentum`,
the model before 2026-12) pumps energy into the near-wall liquid: the same run gains energy.
Measured on this scene (2 ms, 2500 steps): mirror, sum of the rises of E between thermo
outputs 0 (E falls by 9.6e-6 J/m); mirror/momentum, rises summing to 1.2e-4 J/m, kinetic
energy 1500x larger at the end.  `boundary adami` (the solid's pressure averaged from its liquid
neighbours) is not a pair potential: its total energy falls by 2.1e-5 J/m and recovers 9.1e-6
of it, while the liquid comes to rest (kinetic energy 2.1e-10 J/m at the end, the mirror's
2.0e-8).  `boundary follow` (the rest wall whose pressure relaxes to its neighbours' average)
counts the rest wall's potential at the current wall pressure: its energy falls by 1.07e-4 J/m
with no rise."""
import os

import numpy as np
import pytest

from lmp_run import ROOT, run_lmp, thermo_table

DECK = os.path.join(ROOT, "tests", "decks", "wall_energy.lmp")


def energy_series(boundary):
    th = thermo_table(run_lmp(DECK, {"boundary": boundary}))
    return np.array(th["v_etot"]), np.array(th["c_ke"])


@pytest.fixture(scope="module")
def runs():
    return {b: energy_series(b) for b in ("mirror", "mirror/momentum", "rest", "adami", "follow", "follow/type")}


def test_mirror_boundary_only_dissipates(runs):
    e, ke = runs["mirror"]
    rises = np.clip(np.diff(e), 0, None).sum()
    drop = e[0] - e[-1]
    assert drop > 0
    # round-off and the integrator's O(dt^2) error: rises below 1% of what the AV dissipated
    assert rises < 0.01 * drop, (rises, drop)


def test_rest_pressure_wall_only_dissipates(runs):
    """boundary rest: the solid pushes with the liquid's rest pressure, a pair potential (its
    energy is in pe), and stays out of the liquid's continuity: the energy may only fall."""
    e, ke = runs["rest"]
    rises = np.clip(np.diff(e), 0, None).sum()
    drop = e[0] - e[-1]
    assert drop > 0
    assert rises < 0.01 * drop, (rises, drop)


def test_momentum_only_mirror_pumps_energy(runs):
    """The same scene with the non-conservative mirror gains energy: the test above can fail."""
    e_new, ke_new = runs["mirror"]
    e_old, ke_old = runs["mirror/momentum"]
    assert np.clip(np.diff(e_old), 0, None).sum() > 10 * max(e_new[0] - e_new[-1], 0)
    assert ke_old[-1] > 50 * ke_new[-1]


def test_adami_wall_brings_the_liquid_to_rest(runs):
    """boundary adami has no energy to conserve (the solid's pressure follows the liquid's, with
    no potential behind it), so the test above does not apply; what it must not do is pump: the
    kinetic energy decays to far below the mirror's (measured 2.1e-10 against 2.0e-8 J/m) and
    does not grow back."""
    e, ke = runs["adami"]
    _, ke_mirror = runs["mirror"]
    assert ke[-1] < 0.1 * ke_mirror[-1], (ke[-1], ke_mirror[-1])
    assert ke[-1] < 1e-3 * ke.max(), (ke[-1], ke.max())
    assert e[-1] < e[0], (e[0], e[-1])


@pytest.mark.parametrize("wall", ["follow", "follow/type"])
def test_following_wall_only_dissipates_here(runs, wall):
    """boundary follow is the rest wall's potential with P_w relaxing (over tau = 2 ms) to its
    liquid neighbours' average, in the pair energy at the current P_w.  Not a conserved energy:
    a moving P_w changes U by dU/dP_w dP_w/dt, which a rising P_w could add; in this column the
    wall's pressures fall (the liquid's next to the solid is below the rest pressure) and the
    total energy only falls (measured: by 1.07e-4 J/m over 2 ms, the rest wall's 4.3e-5, no rise;
    with one pressure per solid type, follow/type, likewise)."""
    e, ke = runs[wall]
    rises = np.clip(np.diff(e), 0, None).sum()
    drop = e[0] - e[-1]
    assert drop > 0
    assert rises < 0.01 * drop, (rises, drop)

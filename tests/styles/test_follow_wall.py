"""boundary follow (capsph_model.h follow_wall_pressure): each solid's pressure, its density
through the Tait EOS, relaxes towards the Shepard average of its liquid neighbours' pressures
over tau; held without a liquid neighbour, not moved by the set-up force call; bad input is
refused with the command, the value and the fix.  The pair force of one state is checked
against the equations in test_styles_reference.py (tait_*_follow)."""
import numpy as np
import pytest

import config
import reference_model as ref
from lmp_run import LammpsError, read_dump_last, run_lmp

L0 = config.L0
H = 3.0 * L0
RHO0, C = 1000.0, 10.0
B = C * C * RHO0 / 7.0
DT = 1e-7
DECK = """
include inputs/include/setup/plugin.lmp
units si
dimension 2
atom_style sph
atom_modify map array
boundary p f p
{geometry}
set group liquid sph/rho {rho_liquid}
set group solid sph/rho {rho_solid}
{jitter}
pair_style sph/tait wendland2 {h} floor yes solid 2 {boundary}
pair_coeff 1 1 {rho0} {c} 0.0
pair_coeff 1 2 {rho0} {c} 0.0
pair_coeff 2 2 none
neigh_modify exclude type 2 2
neighbor 1e-6 bin
timestep {dt}
compute rho all property/atom rho
dump d all custom {every} {out}/state.dump id type x y c_rho
dump_modify d sort id format float %.17g
run {steps}
"""


P_DRY = 500.0    # the pressure a dry solid returns to (Pa)


def deck(tmp_path, steps=4, tau=4 * DT, rho_solid=1010.0, boundary=None, nprocs_tag=""):
    out = tmp_path / f"follow{nprocs_tag}"
    out.mkdir(exist_ok=True)
    # the liquid's densities vary along x so that each solid's average is its own
    jitter = "variable rl atom 1001.0+4.0*sin(x/{})\nset group liquid sph/rho v_rl".format(6 * L0)
    return DECK.format(geometry=config.slab_on_plate(ylo=-3e-4, yhi=3e-4), rho_liquid=1003.0,
                       rho_solid=rho_solid, jitter=jitter, h=H,
                       boundary=boundary or f"boundary follow {tau:g} {P_DRY:g}", rho0=RHO0, c=C, dt=DT,
                       steps=steps, every=max(steps, 1), out=out), out


def tait_p(rho):
    return B * ((np.maximum(rho, RHO0) / RHO0) ** 7 - 1.0)


def shepard_sums(x, rho, liquid, solid):
    """{solid index: (sum_f P_f W_wf, sum_f W_wf)} over the liquid within the support (2h)."""
    box = 5e-4
    out = {}
    for w in np.flatnonzero(solid):
        d = x[liquid] - x[w]
        d[:, 0] -= box * np.round(d[:, 0] / box)
        r = np.hypot(d[:, 0], d[:, 1])
        near = r < 2.0 * H
        if not near.any():
            continue
        W = ref.kernel_f_df("wendland2", r[near] / H)[0]
        out[w] = (float(np.sum(tait_p(rho[liquid][near]) * W)), float(np.sum(W)))
    return out


def shepard_pressure(x, rho, liquid, solid):
    """{solid index: sum_f P_f W_wf / sum_f W_wf} over the liquid within the support (2h)."""
    return {w: a / b for w, (a, b) in shepard_sums(x, rho, liquid, solid).items()}


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_solids_pressure_relaxes_towards_its_liquid_neighbours(tmp_path, nprocs):
    """No integrator: the liquid stands still, so each solid's P_n = Pbar + (P_0 - Pbar)(1 - dt/tau)^n
    after n steps (the set-up call does not relax); a solid with no liquid in reach relaxes to
    P_dry the same way."""
    steps = 4
    text, out = deck(tmp_path, steps=steps, nprocs_tag=str(nprocs))
    run_lmp(text, nprocs=nprocs)
    dump = read_dump_last(out / "state.dump")
    x = np.stack([dump["x"], dump["y"]], axis=1)
    rho = dump["c_rho"]
    liquid, solid = dump["type"] == 1, dump["type"] == 2
    pbar = shepard_pressure(x, rho, liquid, solid)
    assert len(pbar) > 10 and len(pbar) < solid.sum()    # some solids out of the liquid's reach
    P0 = tait_p(1010.0)
    for w in np.flatnonzero(solid):
        if w in pbar:
            expect = pbar[w] + (P0 - pbar[w]) * (1.0 - 0.25) ** steps
        else:
            expect = P_DRY + (P0 - P_DRY) * (1.0 - 0.25) ** steps
        assert tait_p(rho[w]) == pytest.approx(expect, rel=1e-9, abs=1e-9), w


@pytest.mark.parametrize("nprocs", [1, 2])
def test_one_pressure_per_type_relaxes_towards_the_average_over_its_pairs(tmp_path, nprocs):
    """boundary follow/type: every solid of the type relaxes alike, towards
    sum_w sum_f P_f W_wf / sum_w sum_f W_wf over all its liquid-solid pairs (every rank's)."""
    steps = 4
    text, out = deck(tmp_path, steps=steps, boundary=f"boundary follow/type {4 * DT:g} {P_DRY:g}",
                     nprocs_tag=f"type{nprocs}")
    run_lmp(text, nprocs=nprocs)
    dump = read_dump_last(out / "state.dump")
    x = np.stack([dump["x"], dump["y"]], axis=1)
    rho = dump["c_rho"]
    liquid, solid = dump["type"] == 1, dump["type"] == 2
    sums = np.array(list(shepard_sums(x, rho, liquid, solid).values()))
    pbar = sums[:, 0].sum() / sums[:, 1].sum()
    expect = pbar + (tait_p(1010.0) - pbar) * (1.0 - 0.25) ** steps
    np.testing.assert_allclose(tait_p(rho[solid]), expect, rtol=1e-9)


def test_the_set_up_call_keeps_the_state(tmp_path):
    text, out = deck(tmp_path, steps=0)
    run_lmp(text)
    dump = read_dump_last(out / "state.dump")
    np.testing.assert_array_equal(dump["c_rho"][dump["type"] == 2], 1010.0)


@pytest.mark.parametrize("boundary,words", [
    ("boundary follow", "boundary follow needs the relaxation time tau"),
    ("boundary follow fast 9300", "boundary follow needs the relaxation time tau"),
    ("boundary follow 1e-3", "and the pressure P_dry (Pa) a solid returns to without liquid"),
    ("boundary follow 0 9300", "boundary follow tau"),
    ("boundary follow -1e-3 9300", "boundary follow tau"),
    ("boundary follow 1e-3 -1", "boundary follow P_dry"),
])
def test_bad_relaxation_times_are_refused(tmp_path, boundary, words):
    text, _ = deck(tmp_path, steps=0, boundary=boundary)
    with pytest.raises(LammpsError) as err:
        run_lmp(text)
    assert words in err.value.message, err.value.message


def test_a_solid_without_a_density_is_refused_naming_the_fix(tmp_path):
    text, _ = deck(tmp_path, steps=0, rho_solid=0.0)
    with pytest.raises(LammpsError) as err:
        run_lmp(text)
    msg = err.value.message
    assert "boundary follow: solid atom" in msg and "set group <solids> sph/rho <rho_eq>" in msg, msg

"""Nothing silent (issue 14, the C++ parts): overlaps, undeclared or integrated solids, the
silent physics mistakes; and exact continuation across runs and restarts."""
import numpy as np
import pytest

import config
from lmp_run import DECK_2D, LammpsError, periodic_liquid_box, read_dump_last, run_lmp, thermo_table

L0 = 2.5e-5
SCENE = """
include inputs/include/setup/plugin.lmp
units {units}
dimension 2
atom_style sph
atom_modify map array
boundary p f p
{geometry}
set group all sph/rho 1000.0
pair_style sph/capillary wendland2 {h} floor yes {solid} {ps_extra}
pair_coeff 1 1 sph 1000.0 42.0 0.2 ipf 5.42e-4
pair_coeff 1 2 sph 1000.0 42.0 0.0 ipf 5.69e-4 ivf {ivfL0} etastar 0.003
pair_coeff 2 2 none
neigh_modify exclude type 2 2
neighbor 7.5e-6 bin
{fixes}
fix 2d all enforce2d
timestep 1e-7
thermo 5
run {steps}
"""
DEFAULT = dict(units="si", h=7.5e-5, solid="solid 2", ps_extra="", ivfL0=L0, extra_atoms="",
               fixes="fix integrate liquid sph/xsph psi 0.5 solid solid", steps=5)


def scene(**kw):
    v = dict(DEFAULT, **kw)
    v["geometry"] = config.slab_on_plate(extra=v.pop("extra_atoms"))
    return SCENE.format(**v)


def error_of(text):
    with pytest.raises(LammpsError) as err:
        run_lmp(text)
    return err.value.message


def warnings_of(text):
    return [l for l in run_lmp(text).splitlines() if l.startswith("WARNING")]


# ---------------------------------------------------------------- overlaps

def test_two_particles_on_one_site_stop_the_run_naming_both():
    msg = error_of(scene(extra_atoms="create_atoms 1 single 1.25e-5 1.25e-5 0.0 units box"))
    assert "overlap" in msg and "apart, closer than overlap 0.1 x L0 = 2.5e-06" in msg
    ids = [int(w) for w in msg.split("particles ")[1].split(" overlap")[0].split(" and ")]
    assert len(ids) == 2 and ids[0] != ids[1]
    assert "'overlap warn' makes this a warning" in msg


def test_overlap_warn_makes_it_a_warning():
    w = warnings_of(scene(extra_atoms="create_atoms 1 single 1.25e-5 1.25e-5 0.0 units box",
                          ps_extra="overlap warn", steps=0))
    assert any("overlap" in l and "apart" in l for l in w)


def test_liquid_on_a_solid_site_is_named_as_an_overlap():
    msg = error_of(scene(extra_atoms="create_atoms 1 single 1.25e-5 -1.25e-5 0.0 units box"))
    assert "overlap" in msg


def test_guard_names_the_overlap_when_forces_go_non_finite():
    """With 'overlap warn' a liquid particle on a solid site runs: the wall force at r = 0 is
    not finite, and the guard's stop names the overlapping pair as the cause."""
    text = scene(extra_atoms="create_atoms 1 single 1.25e-5 -1.25e-5 0.0 units box", ps_extra="overlap warn",
                 fixes="fix integrate liquid sph/xsph psi 0.5 solid solid\nfix guard liquid sph/guard 1",
                 steps=3).replace("pair_coeff 2 2 none", "pair_coeff 1 2 wall 17.64 1.0 1e-5\npair_coeff 2 2 none")
    msg = error_of(text)
    assert "fix sph/guard" in msg and "non-finite" in msg and "overlap" in msg


# ---------------------------------------------------------------- solids

def test_a_solid_type_integrated_as_liquid_is_an_error():
    msg = error_of(scene(fixes="fix integrate all sph/xsph psi 0.5"))
    assert "which pair_style sph/capillary declares solid" in msg and "type 2" in msg


def test_a_moved_solid_outside_the_solid_group_is_an_error():
    msg = error_of(scene(fixes="fix integrate liquid sph/xsph psi 0.5\nfix lift solid move linear 0.01 0 0"))
    assert "fix lift (move) moves" in msg and "not in the solid group" in msg and "solid <a group" in msg


def test_a_moved_type_not_declared_solid_warns():
    w = warnings_of(scene(solid="", fixes="group sub type 2\nfix integrate liquid sph/xsph psi 0.5 solid sub\n"
                                        "fix lift sub move linear 0.01 0 0"))
    assert any("does not declare solid" in l and "'solid' keyword" in l for l in w)


def test_a_solid_with_a_velocity_that_nothing_moves_warns():
    w = warnings_of(scene(fixes="velocity solid set 0.01 0 0 units box\n"
                                "fix integrate liquid sph/xsph psi 0.5"))
    assert any("have a velocity but no fix moves them" in l for l in w)


# ---------------------------------------------------------------- silent physics mistakes

def test_ivf_L0_must_be_the_liquid_spacing():
    msg = error_of(scene(ivfL0=3e-5))
    assert "L0 = 3e-05 differs from L0 of type 1" in msg and "2.5e-05" in msg


def test_smoothing_length_below_the_spacing():
    w = warnings_of(scene(h=2.0e-5, steps=0))
    assert any("h = 2e-05 is below the particle spacing L0 = 2.5e-05" in l for l in w)
    msg = error_of(scene(h=1.0e-5))
    assert "not larger than the particle spacing" in msg


def test_ipf_cutoff_below_the_spacing_warns():
    w = warnings_of(scene(ps_extra="ipf h2 0.1", steps=0))
    assert any("IPF cutoff" in l and "not larger than the particle spacing" in l for l in w)


SINGLE_IPF = DECK_2D + periodic_liquid_box(5e-4) + """pair_style sph/ipf 7.5e-5 h2 0.1
pair_coeff 1 1 5.42e-4
neighbor 7.5e-6 bin
run 0
"""


def test_single_ipf_style_with_no_pair_inside_its_cutoff_warns():
    out = run_lmp(SINGLE_IPF)
    assert "no pair of particles is within the cutoff" in out and "raise h2" in out


def test_units_other_than_si_warn():
    w = warnings_of(scene(steps=0, units="metal").replace("timestep 1e-7", "timestep 1e-3"))
    assert any("units metal" in l and "SI values" in l for l in w)


def test_guard_dtmin_above_dtmax_is_an_error():
    msg = error_of(scene(fixes="fix integrate liquid sph/xsph psi 0.5 solid solid\n"
                               "compute lim liquid sph/dtlimit\n"
                               "fix guard liquid sph/guard 5 dtlimit lim adapt yes dtmin 1e-6 dtmax 1e-7"))
    assert "dtmin = 1e-06 is larger than dtmax = 1e-07" in msg


def test_dtlimit_on_an_empty_group_says_so():
    msg = error_of(scene(fixes="fix integrate liquid sph/xsph psi 0.5 solid solid\ngroup none empty\n"
                               "compute lim none sph/dtlimit\nthermo_style custom step c_lim"))
    assert "group none is empty" in msg


def test_dtlimit_h_must_be_the_fluid_h():
    msg = error_of(scene(fixes="fix integrate liquid sph/xsph psi 0.5 solid solid\n"
                               "compute lim liquid sph/dtlimit h 5e-5\nthermo_style custom step c_lim"))
    assert "h = 5e-05 differs from h of pair_style sph/capillary (7.5e-05)" in msg


# ---------------------------------------------------------------- exact continuation

CONTINUE = DECK_2D + """atom_modify map array
boundary p f p
newton on
comm_modify vel yes
""" + config.slab_on_plate() + """set group all sph/rho 1000.0
set group liquid sph/rho 1010.0
velocity liquid create 1e-6 4928 dist gaussian
variable vx atom 0.02*sin(6.283*y/2.5e-4)
velocity liquid set v_vx NULL NULL units box
pair_style sph/capillary wendland2 7.5e-5 floor yes solid 2
pair_coeff 1 1 sph 1000.0 42.0 0.2 ipf 5.42e-4
pair_coeff 1 2 sph 1000.0 42.0 0.0 ipf 5.69e-4 ivf 2.5e-5 etastar 0.003
pair_coeff 2 2 none
neigh_modify exclude type 2 2
neighbor 7.5e-6 bin
neigh_modify every 1 delay 0 check yes
fix integrate liquid sph/xsph psi 0.5 solid solid
fix lift solid move linear 0.02 0.0 0.0 units box
fix gravity liquid gravity 9.8 vector 0 -1 0
fix 2d all enforce2d
timestep 4e-7
thermo 50
{runs}
write_dump all custom {out}/final.dump id x y vx vy modify format float %.17g
"""
RESTART = """run {n}
write_restart {out}/cont.restart
clear
include inputs/include/setup/plugin.lmp
read_restart {out}/cont.restart
neigh_modify exclude type 2 2
neighbor 7.5e-6 bin
neigh_modify every 1 delay 0 check yes
comm_modify vel yes
fix integrate liquid sph/xsph psi 0.5 solid solid
fix lift solid move linear 0.02 0.0 0.0 units box
fix gravity liquid gravity 9.8 vector 0 -1 0
fix 2d all enforce2d
timestep 4e-7
run {n}"""


def continued(tmp_path, runs, tag):
    out = tmp_path / tag
    out.mkdir()
    run_lmp(CONTINUE.format(runs=runs.format(out=out, n=200), out=out))
    return read_dump_last(out / "final.dump")


def test_run_n_twice_and_a_restart_follow_run_2n(tmp_path):
    """Issue 14 item 6: 'run N; run N' and write_restart / read_restart / run N give the
    trajectory of 'run 2N' to round-off (positions to 1e-12 L0 after 400 steps of a liquid
    shearing over a moving substrate with the IPF, the IVF, XSPH and gravity); without the
    continuation (continue no) the split run is off by far more."""
    one = continued(tmp_path, "run 400", "one")
    two = continued(tmp_path, "run 200\nrun 200", "two")
    rst = continued(tmp_path, RESTART, "rst")
    for other in (two, rst):
        for k in ("x", "y"):
            np.testing.assert_allclose(other[k], one[k], rtol=0, atol=1e-12 * L0)
    off = continued(tmp_path, "run 200\nunfix integrate\nfix integrate liquid sph/xsph psi 0.5 solid solid continue no\n"
                              "run 200", "off")
    assert np.abs(off["x"] - one["x"]).max() > 1e3 * np.abs(two["x"] - one["x"]).max() + 1e-12 * L0


def test_core_between_two_liquid_types_is_an_error():
    """The liquid-solid core (pair_coeff ... core A h_c) acts across the interface only."""
    text = scene().replace("pair_coeff 2 2 none", "pair_coeff 2 2 none\npair_coeff 1 1 core 1e-5 2e-5")
    msg = error_of(text)
    assert "core" in msg and "types 1 and 1 are both liquid" in msg, msg


def test_boundary_rest_needs_its_pressure_and_density():
    msg = error_of(scene(ps_extra="boundary rest 1.9e4"))
    assert "boundary rest needs the wall's pressure P_w (Pa) and density rho_w" in msg, msg
    msg = error_of(scene(ps_extra="boundary rest -5 1010"))
    assert "boundary rest P_w" in msg, msg


def test_boundary_adami_needs_its_body_acceleration():
    """boundary adami gx gy gz: the hydrostatic term's acceleration is never a silent 0."""
    for extra, bad in (("boundary adami", "''"), ("boundary adami 0 -9.8", "''"),
                       ("boundary adami 0 -9.8 delta 0.1", "'delta'")):
        msg = error_of(scene(ps_extra=extra))
        assert "boundary adami needs the body acceleration of its hydrostatic term" in msg, (extra, msg)
        assert f"got {bad}" in msg, (extra, msg)

"""compute sph/pressure (the dump column v_P of every scene, through inputs/include/physics/pressure.lmp):
the per-atom EOS pressure of Eq. 3.16 with the fluid's floor (Eq. 6.1), against the formula,
its B = c^2 rho0 / 7 as the global vector the meta.json takes, and (keyword virial) the
mechanical pressure from compute stress/atom (the drop's v_Ptot, inputs/droplet.in)."""
import numpy as np
import pytest

from lmp_run import DECK_2D, LammpsError, periodic_liquid_box, read_dump_last, run_lmp, thermo_table

DECK = DECK_2D + periodic_liquid_box(4e-4) + """variable r atom 990.0+0.05*x/2.5e-5*20.0
set group all sph/rho v_r
pair_style sph/tait wendland2 7.5e-5 floor {floor}
pair_coeff 1 1 1000.0 10.0 0.1
neighbor 2.5e-6 bin
include inputs/include/physics/pressure.lmp
compute tb all sph/pressure B
variable B equal c_tb
thermo_style custom step v_B
thermo_modify format float %.15g
dump d all custom 1 {out}/p.dump id c_rho v_P
dump_modify d format float %.15g
run 0
"""


@pytest.mark.parametrize("floor", ["no", "yes"])
def test_pressure_is_the_tait_eos_with_the_floor(tmp_path, floor):
    th = thermo_table(run_lmp(DECK.format(floor=floor, out=tmp_path)))
    B = 10.0 ** 2 * 1000.0 / 7.0
    assert th["v_B"][0] == pytest.approx(B, rel=1e-12)
    d = read_dump_last(tmp_path / "p.dump")
    rho = d["c_rho"]
    assert rho.min() < 1000.0 < rho.max()           # both sides of the floor
    rs = np.maximum(rho, 1000.0) if floor == "yes" else rho
    np.testing.assert_allclose(d["v_P"], B * ((rs / 1000.0) ** 7 - 1.0), rtol=1e-12, atol=1e-9)


VIRIAL_DECK = DECK_2D + periodic_liquid_box(4e-4) + """variable r atom 990.0+0.05*x/2.5e-5*20.0
set group all sph/rho v_r
velocity all create 1.0e20 4928 dist gaussian
pair_style sph/capillary wendland2 7.5e-5 ipf C 0.0 D 9.6e-4 h1 0.5 h2 1.5
pair_coeff 1 1 sph 1000.0 10.0 0.1 ipf 5.42e-4
neighbor 2.5e-6 bin
compute rho all property/atom rho
group half id <= 200
compute sa all stress/atom NULL pair
compute Pv half sph/pressure virial sa
fix x all sph/xsph psi 0.5
timestep 1e-7
dump p all custom 5 {out}/p.dump id c_Pv
dump_modify p format float %.15g
dump d all custom 10 {out}/v.dump id mass c_rho c_sa[1] c_sa[2]
dump_modify d format float %.15g
run 10
"""


def test_virial_pressure_is_minus_the_stress_trace_over_d_volumes(tmp_path):
    """keyword virial: P = -(s_xx + s_yy) rho / (2 m) per atom of the group from compute
    stress/atom (the drop's mechanical pressure, inputs/droplet.in), 0 outside the group, on
    the dump steps after the first too (the stress compute's per-atom virial is scheduled)"""
    # the stress compute is dumped on its own every 10 steps, this compute every 5: on steps 5
    # only this compute invokes it (and must schedule its per-atom virial); step 10 compares
    run_lmp(VIRIAL_DECK.format(out=tmp_path))
    d, p = read_dump_last(tmp_path / "v.dump"), read_dump_last(tmp_path / "p.dump")
    assert np.array_equal(d["id"], p["id"])
    want = -(d["c_sa[1]"] + d["c_sa[2]"]) * d["c_rho"] / (2.0 * d["mass"])
    inside = d["id"] <= 200
    assert np.abs(want[inside]).max() > 0.0
    np.testing.assert_allclose(p["c_Pv"][inside], want[inside], rtol=1e-12, atol=1e-9)
    assert np.all(p["c_Pv"][~inside] == 0.0)


@pytest.mark.parametrize("line, words", [
    ("compute Pv all sph/pressure virial nosuch", ["virial", "no compute with ID nosuch", "stress/atom"]),
    ("compute k all ke/atom\ncompute Pv all sph/pressure virial k", ["compute k is ke/atom", "stress/atom"]),
    ("compute Pv all sph/pressure virial", ["Illegal", "virial stress-ID"]),
    ("compute s2 half stress/atom NULL pair\ncompute Pv all sph/pressure virial s2",
     ["56 atoms of group all are not in the group half of compute s2"]),
])
def test_virial_pressure_errors(tmp_path, line, words):
    deck = VIRIAL_DECK.replace("compute Pv half sph/pressure virial sa", line)
    with pytest.raises(LammpsError) as e:
        run_lmp(deck.format(out=tmp_path))
    assert all(w in e.value.message for w in words), e.value.message

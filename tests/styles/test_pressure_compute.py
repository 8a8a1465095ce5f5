"""compute sph/pressure (the dump column v_P of every scene, through inputs/include/physics/pressure.lmp):
the per-atom EOS pressure of Eq. 3.16 with the fluid's floor (Eq. 6.1), against the formula,
and its B = c^2 rho0 / 7 as the global vector the meta.json takes."""
import numpy as np
import pytest

from lmp_run import DECK_2D, periodic_liquid_box, read_dump_last, run_lmp, thermo_table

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

"""pair_style sph/tait + fix sph/xsph: the SPH liquid on its own (foundation)."""
import numpy as np
import pytest

from lmp_run import DECK_2D, LammpsError, periodic_liquid_box, read_dump_last, run_lmp, thermo_table

SHEAR = "inputs/shear_wave.in"


def shear_decay(**variables):
    """Fit the amplitude of the shear wave to A0 exp(-nu k^2 t); returns nu and the fit residual."""
    v = {"steps": 2000, "every": 50, "N": 32}
    v.update(variables)
    out = run_lmp(SHEAR, v)
    th = thermo_table(out)
    t, a = np.array(th["Time"]), np.array(th["c_amp"])
    L = float(v["N"]) * 2.5e-5
    k = 2 * np.pi / L
    # skip the first acoustic transient; stop before the amplitude reaches the noise floor
    keep = (t > 1e-4) & (a > 1e-2 * a[0])
    assert keep.sum() >= 8
    slope, icpt = np.polyfit(t[keep], np.log(a[keep]), 1)
    resid = np.log(a[keep]) - (slope * t[keep] + icpt)
    return -slope / k ** 2, np.abs(resid).max(), np.array(th["v_px"]), a[0]


def test_shear_wave_decays_exponentially_with_viscosity_proportional_to_alpha_c():
    """The artificial viscosity (Eqs. 3.17-3.19) acts as a shear viscosity nu ~ alpha c h.
    Doubling alpha doubles nu, and alpha c is what counts (within 5%); the decay is
    exponential (log-residual < 2%); total momentum stays zero to round-off."""
    nu1, res1, px1, a0 = shear_decay(alpha=0.5, c=10.0)
    nu2, res2, _, _ = shear_decay(alpha=1.0, c=10.0)
    nu3, res3, _, _ = shear_decay(alpha=0.25, c=20.0)
    assert max(res1, res2, res3) < 0.02
    assert nu2 / nu1 == pytest.approx(2.0, rel=0.05)
    assert nu3 / nu1 == pytest.approx(1.0, rel=0.05)
    # the order of magnitude of MODEL.md's 2D estimate alpha c h / 8
    h = 3 * 2.5e-5
    assert 0.2 < nu1 / (0.5 * 10.0 * h / 8) < 1.0
    # momentum: zero initially; round-off only (scale m N U = 1e-5 kg m/s per metre)
    assert np.abs(px1).max() < 1e-15


NOISE_BOX = DECK_2D + periodic_liquid_box(8e-4, half_z=0.5e-5) + """comm_modify vel yes
set group all sph/rho 1000.0
pair_style sph/tait wendland2 7.5e-5
pair_coeff 1 1 1000.0 35.0 0.0
neighbor 7.5e-6 bin
neigh_modify every 1 delay 0 check yes
variable vxr atom 1e-3*normal(0.0,1.0,4928)
variable vyr atom 1e-3*normal(0.0,1.0,8291)
velocity all set v_vxr v_vyr 0.0 units box
${integrator}
fix 2d all enforce2d
compute ke all ke
thermo_style custom step c_ke
thermo_modify format float %.10g
thermo 100
timestep 4.3e-7
run 1000
"""


def test_acoustic_stability_without_viscosity():
    """A liquid at rest with 1 mm/s noise and no artificial viscosity: sound waves only.
    The energy-conserving semi-discrete equations must stay bounded: with fix sph/xsph
    the kinetic energy stays within a factor 3 of its start over 1000 steps at
    dt = 0.8 x 0.25 h/c.  LAMMPS's own fix sph, whose forces see rho half a step late,
    blows up by orders of magnitude on the same problem: the reason for our integrator."""
    ours = thermo_table(run_lmp(NOISE_BOX.replace("${integrator}", "fix i all sph/xsph psi 0.0")))
    ke = np.array(ours["c_ke"])
    assert ke.max() < 3 * ke[0]
    try:
        th = thermo_table(run_lmp(NOISE_BOX.replace("${integrator}", "fix i all sph")))
        assert max(th["c_ke"]) > 100 * th["c_ke"][0]
    except LammpsError as err:    # it may even lose atoms
        assert "Lost atoms" in err.message or "Out of range" in err.message


DIVERGENCE = """
include inputs/include/setup/plugin.lmp
units si
dimension ${dim}
atom_style sph
boundary f f f
region box block -12 12 -12 12 ${zlo} ${zhi} units box
create_box 1 box
lattice ${lat} 1.0
variable n equal 7.01
region patch block -${n} ${n} -${n} ${n} ${plo} ${phi} units box
create_atoms 1 region patch
mass 1 1.0
set group all sph/rho 1.0
pair_style sph/tait ${kernel} 2.0
pair_coeff 1 1 1.0 1.0 0.0
variable ux atom 1e-3*x
variable uy atom 1e-3*y
variable uz atom 1e-3*z*(${dim}-2)
velocity all set v_ux v_uy ${vz} units box
fix i all sph/xsph psi 0.0
compute drho all property/atom drho
dump d all custom 1 ${out}/div.dump id x y z c_drho
dump_modify d format float %.17g
run 0
"""


@pytest.mark.parametrize("kernel", ["gaussian", "wendland2", "cubic"])
@pytest.mark.parametrize("dim", [2, 3])
def test_continuity_rate_is_minus_rho_div_v(tmp_path, kernel, dim):
    """Eq. 3.15 on a lattice (spacing 1, h = 2) under a uniform expansion v = eps x:
    drho/dt = -rho div v = -dim eps rho for particles a full support away from the
    edges, to 0.5% -- which checks the 2D and 3D kernel normalisation (Eq. 3.7 corrected)."""
    lat = "sq" if dim == 2 else "sc"
    z = ("-0.5", "0.5") if dim == 2 else ("-12", "12")
    boundary = "f f p" if dim == 2 else "f f f"
    deck = DIVERGENCE.replace("boundary f f f", f"boundary {boundary}")
    p = ("-0.1", "0.1") if dim == 2 else ("-7.01", "7.01")
    run_lmp(deck, {"vz": "0.0" if dim == 2 else "v_uz", "dim": dim, "lat": lat, "kernel": kernel, "zlo": z[0], "zhi": z[1],
                   "plo": p[0], "phi": p[1], "out": tmp_path})
    d = read_dump_last(tmp_path / "div.dump")
    reach = {"gaussian": 6.0, "wendland2": 4.0, "cubic": 4.0}[kernel]
    inner = np.ones(len(d["x"]), bool)
    for c in ("x", "y", "z")[:dim]:
        inner &= np.abs(d[c]) <= 7 - reach
    assert inner.sum() >= 1
    np.testing.assert_allclose(d["c_drho"][inner], -dim * 1e-3, rtol=0.005)


BAD = """
include inputs/include/setup/plugin.lmp
units si
dimension 2
atom_style {astyle}
boundary p p p
region box block 0 1e-3 0 1e-3 -1e-5 1e-5 units box
create_box 2 box
mass * 1e-6
pair_style {pstyle}
pair_coeff {coeff}
{extra}
run 0
"""


@pytest.mark.parametrize("astyle,pstyle,coeff,extra,message", [
    ("atomic", "sph/tait wendland2 1e-4", "* * 1000 10 0.1", "", "requires atom_style sph"),
    ("sph", "sph/tait wendland2 -1e-4", "* * 1000 10 0.1", "", "h must be > 0"),
    ("sph", "sph/tait wendland2 1e-4", "* * 1000 -10 0.1", "", "sound speed c must be > 0"),
    ("sph", "sph/tait wendland2 1e-4", "* * 1000 10 -0.1", "", "alpha must be >= 0"),
    ("sph", "sph/tait spline5 1e-4", "* * 1000 10 0.1", "", "unknown kernel 'spline5'"),
    ("sph", "sph/tait wendland2 1e-4 flor yes", "* * 1000 10 0.1", "", "unknown keyword 'flor'"),
    ("sph", "sph/tait wendland2 1e-4 support 3", "* * 1000 10 0.1", "", "gaussian kernel only"),
    ("sph", "sph/tait gaussian 1e-4 support 1.5", "* * 1000 10 0.1", "", "use support >= 2"),
    ("sph", "sph/tait wendland2 1e-4", "1 1 1000 10 0.1", "pair_coeff 2 2 1000 10 0.1",
     "coefficients for type pair 1 2 are not set"),
    ("sph", "sph/tait wendland2 1e-4", "1 1 1000 10 0.1", "pair_coeff 1 2 900 10 0.1",
     "type 1 already has rho0 = 1000"),
    ("sph", "sph/tait wendland2 1e-4", "* * 1000 10 0.1", "fix i all sph/xsph psi 1.5",
     "psi must be in [0, 1]"),
    ("sph", "sph/tait wendland2 1e-4", "* * 1000 10 0.1", "fix i all sph/xsph psi 0.5 solid nope",
     "solid group 'nope' does not exist"),
])
def test_bad_input_is_a_clear_error(astyle, pstyle, coeff, extra, message):
    with pytest.raises(LammpsError) as err:
        run_lmp(BAD.format(astyle=astyle, pstyle=pstyle, coeff=coeff, extra=extra))
    assert message in err.value.message
    assert "sph" in err.value.message          # the message names the command

"""The options of issue 12 item 5 (all off by default), each against an independent numpy
formula written from its docs page: delta-SPH (Molteni & Colagrossi 2009) in sph/tait and
sph/capillary, the smooth normalised IVF (with its tangential variant) in sph/ivf and
sph/capillary, and the density reset of Eq. 6.1 (floor reset)."""
import math
import os

import numpy as np
import pytest

import config
import reference_model as ref
from lmp_run import DECK_2D, periodic_liquid_box, read_dump_last, run_lmp, thermo_table

L0, H, M = config.L0, config.H, config.M
RHO0, C, ALPHA = 1000.0, 10.0, 0.5
DECK = os.path.join(os.path.dirname(os.path.dirname(__file__)), "decks", "styles.lmp")


@pytest.fixture(scope="module")
def configuration(tmp_path_factory):
    return config.configuration_files(tmp_path_factory, "options")


def run_styles(d, data, tag, pair_style, coeffs):
    out = d / tag
    out.mkdir(exist_ok=True)
    styles = out / "styles.lmp"
    styles.write_text(f"pair_style {pair_style}\n" + "".join(f"pair_coeff {c}\n" for c in coeffs))
    run_lmp(DECK, {"data": data, "styles": styles, "restyles": styles, "newton": "on", "out": out,
                   "stage": "direct"})
    return read_dump_last(out / "forces.dump")


# ---------------------------------------------------------------- delta-SPH

def delta_rate(x, rho, types, box, d):
    """drho_i/dt += 2 d h c sum_j (rho_j - rho_i) (r_ji . grad_i W_ij) / (r^2 + 0.01 h^2) m_j/rho_j
    over liquid-liquid pairs, Wendland C2 in 2D, written as a vectorised sum over all pairs."""
    i, j, dv = ref.pairs(x, box)
    r = np.linalg.norm(dv, axis=1)
    liq = (types[i] == 1) & (types[j] == 1) & (r < 2 * H)
    i, j, dv, r = i[liq], j[liq], dv[liq], r[liq]
    q = r / H
    dWdr = 7 / (4 * np.pi * H ** 2) * (-5 * q * (1 - q / 2) ** 3) / H      # dW/dr
    # r_ji . grad_i W_ij = (x_j - x_i) . (dW/dr) r_ij / r = -r dW/dr
    proj = -r * dWdr
    psi = 2 * (rho[j] - rho[i]) * proj / (r ** 2 + 0.01 * H ** 2)
    mi, mj = np.array([M[t] for t in types[i]]), np.array([M[t] for t in types[j]])
    out = np.zeros(len(x))
    np.add.at(out, i, d * H * C * psi * mj / rho[j])
    np.add.at(out, j, d * H * C * (-psi) * mi / rho[i])
    return out


@pytest.mark.parametrize("style", ["sph/tait", "sph/capillary"])
def test_delta_sph_adds_the_molteni_colagrossi_term_and_conserves_volume_weighted_density(configuration, style):
    """drho(delta 0.1) - drho(delta 0) equals the numpy formula to 1e-9 of its largest value;
    solids take no part; sum_i (m_i/rho_i) drho_i of the term vanishes to round-off."""
    d, data, (x, v, rho, types) = configuration
    sph = "sph " if style == "sph/capillary" else ""
    coeffs = [f"1 1 {sph}{RHO0} {C} {ALPHA}", f"1 2 {sph}{RHO0} {C} 0.2", f"1 3 {sph}{RHO0} {C} 0.0",
              "2 2 none", "2 3 none", "3 3 none"]
    base = f"{style} wendland2 {H} solid 2*3"
    tag = style.replace("/", "_")
    d0 = run_styles(d, data, f"{tag}_d0", base, coeffs)["c_drho"]
    d1 = run_styles(d, data, f"{tag}_d1", base + " delta 0.1", coeffs)["c_drho"]
    box = (config.NX * L0, config.NY * L0)
    expected = delta_rate(x, rho, types, box, 0.1)
    assert np.abs(expected).max() > 0
    np.testing.assert_allclose(d1 - d0, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
    assert np.all(expected[types != 1] == 0)
    vol = np.array([M[t] for t in types]) / rho
    assert abs((vol * (d1 - d0)).sum()) < 1e-12 * (vol * np.abs(d1 - d0)).sum()


# ---------------------------------------------------------------- smooth IVF

def smooth_w(s):
    s = np.asarray(s, float)
    return np.where(s < 1, (1 - s) ** 4 * (1 + 4 * s), 0.0)


def contact_weight(f, d):
    """s_ref: the weight sum of a liquid particle d L0 above a flat square lattice of spacing
    L0 (half-space below, columns aligned), by brute force over a large patch."""
    n = np.arange(-12, 13)
    return float(sum(smooth_w(np.sqrt(n ** 2 + (d + m) ** 2) / f).sum() for m in range(0, 12)))


def test_smooth_ivf_contact_weight():
    """For f = 2.5, d = 1.5 in 2D only the first solid row and |n| <= 1 contribute."""
    s = smooth_w(1.5 / 2.5) + 2 * smooth_w(math.sqrt(1 + 1.5 ** 2) / 2.5)
    assert contact_weight(2.5, 1.5) == pytest.approx(s, rel=1e-12)
    assert s == pytest.approx(0.1340, abs=2e-4)


def ivf_reference(x, v, types, box, coeff, f=None, tangential=False, d=1.5, solid=(2, 3)):
    """F_i = -g w(r/(f L0)) / max(s_liquid, s_ref) (v_i - v_j) [or its part perpendicular to
    r_ij], g = 2 eta* (2D); s_liquid = the liquid particle's sum of w over its solids."""
    i, j, dd = ref.pairs(x, box)
    r = np.linalg.norm(dd, axis=1)
    F = np.zeros((len(x), 3))
    liquid = np.where(np.isin(types[i], solid), j, i)
    if f is not None:
        l0 = next(iter(coeff.values()))[0]
        w_all = smooth_w(r / (f * l0)) * (np.isin(types[i], solid) != np.isin(types[j], solid))
        s = np.zeros(len(x))
        np.add.at(s, liquid, w_all)
        sref = contact_weight(f, d)
    for (a, b), (l0, es) in coeff.items():
        sel = (types[i] == a) & (types[j] == b) | (types[i] == b) & (types[j] == a)
        if f is None:
            w = (r <= l0).astype(float)
        else:
            w = smooth_w(r / (f * l0)) / np.maximum(s[liquid], sref)
        dv = v[i] - v[j]
        if tangential:
            dv = dv - (np.sum(dv * dd, axis=1) / r ** 2)[:, None] * dd
        fv = -(2 * es * w * sel)[:, None] * dv
        np.add.at(F, i, fv)
        np.add.at(F, j, -fv)
    return F


@pytest.mark.parametrize("tangential", [False, True])
@pytest.mark.parametrize("style", ["sph/ivf", "sph/capillary"])
def test_smooth_ivf_matches_its_formula(configuration, style, tangential):
    d, data, (x, v, rho, types) = configuration
    opt = " smooth 2.0 contact 1.2" + (" tangential yes" if tangential else "")
    if style == "sph/ivf":
        # the smooth weight takes the liquid side of a pair from the fluid style's solid types:
        # a sph/tait without terms supplies them
        ps = f"hybrid/overlay sph/tait wendland2 {H} solid 2*3 sph/ivf"
        coeffs = ["* * sph/tait none", "1 1 sph/ivf none", f"1 2 sph/ivf {L0} etastar 0.003{opt}",
                  f"1 3 sph/ivf {L0} etastar 0.006{opt}", "2*3 2*3 sph/ivf none"]
    else:
        ps = f"sph/capillary wendland2 {H} solid 2*3"
        coeffs = ["1 1 none", f"1 2 ivf {L0} etastar 0.003{opt}", f"1 3 ivf {L0} etastar 0.006{opt}",
                  "2*3 2*3 none"]
    dump = run_styles(d, data, f"{style.replace('/', '_')}_smooth_{tangential}", ps, coeffs)
    box = (config.NX * L0, config.NY * L0)
    F = ivf_reference(x, v, types, box, {(1, 2): (L0, 0.003), (1, 3): (L0, 0.006)}, f=2.0,
                      tangential=tangential, d=1.2)
    scale = np.abs(F).max()
    assert scale > 0
    np.testing.assert_allclose(dump["fx"], F[:, 0], rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(dump["fy"], F[:, 1], rtol=0, atol=1e-10 * scale)


LATTICE = DECK_2D + """boundary p f p
{geometry}
set group all sph/rho 1000.0
velocity liquid set 0.1 0.0 0.0 units box
pair_style hybrid/overlay sph/tait wendland2 7.5e-5 solid 2 sph/ivf
pair_coeff * * sph/tait none
pair_coeff 1 1 sph/ivf none
pair_coeff 2 2 sph/ivf none
pair_coeff 1 2 sph/ivf 2.5e-5 etastar 0.003 {opt}
neigh_modify exclude type 2 2
neighbor 2.5e-6 bin
fix integrate liquid sph/xsph psi 0.0 solid solid
compute fl liquid reduce sum fx
thermo_style custom step c_fl
thermo_modify format float %.15g
run 0
"""


def contacts_per_column(f, d=1.5):
    """The smooth IVF's contacts of one liquid column over the ideal lattice (rows k = 1, 2, ...
    L0 above the last solid row): min(1, s(k)/s_ref) per row."""
    if f is None:
        return 1.0
    sref = contact_weight(f, d)
    return sum(min(1.0, contact_weight(f, k) / sref) for k in range(1, 8))


@pytest.mark.parametrize("opt,f", [("", None), ("smooth 2.0", 2.0), ("smooth 3.0", 3.0), ("smooth 2.5 contact 1.5", 2.5)])
def test_ivf_on_the_ideal_lattice_is_one_contact_per_column(opt, f):
    """A liquid lattice sliding at u over a flat solid lattice, first row L0 above the last solid
    row, columns aligned: the total IVF drag on the liquid is -2 eta* u per column for the hard
    step (one solid particle at exactly r = L0 per first-row particle; here r = L0 is exact) and
    for the smooth weight (the first row within the contact distance: one contact each; the
    rows beyond a fading share s(k)/s_ref, none for a reach of 2 L0)."""
    expected = contacts_per_column(f)
    ncol = 20
    text = LATTICE.format(geometry=config.slab_on_plate(lx=ncol * L0, ylo=-6e-4, yhi=6e-4), opt=opt)
    fl = thermo_table(run_lmp(text))["c_fl"][0]
    assert fl == pytest.approx(-2 * 0.003 * 0.1 * ncol * expected, rel=1e-9)


# ---------------------------------------------------------------- floor reset

FLOOR = DECK_2D + "atom_modify map array\n" + periodic_liquid_box(4e-4) + """set group all sph/rho 1000.0
variable r atom 1000.0-20.0*(x<2e-4)
set group all sph/rho v_r
pair_style sph/tait wendland2 7.5e-5 floor {floor}
pair_coeff 1 1 1000.0 10.0 0.1
neighbor 2.5e-6 bin
fix integrate all sph/xsph psi 0.0
fix 2d all enforce2d
compute rho all property/atom rho
compute rmin all reduce min c_rho
thermo_style custom step c_rmin
thermo_modify format float %.15g
timestep 1e-7
thermo 1
run {steps}
"""


def test_floor_reset_resets_the_density_itself_and_floor_yes_only_the_eos():
    """Half the box starts 2% below rho0.  With 'floor reset' (Eq. 6.1 as printed) fix sph/xsph
    learns the mode from the fluid style and no density is below rho0 at any step (it is reset
    where it is updated); with 'floor yes' (the EOS input floored) the deficit stays, rho_min
    evolving only by the continuity equation from 980."""
    reset = thermo_table(run_lmp(FLOOR.format(floor="reset", steps=20)))["c_rmin"]
    assert min(reset) >= 1000.0
    yes = thermo_table(run_lmp(FLOOR.format(floor="yes", steps=20)))["c_rmin"]
    assert yes[0] == pytest.approx(980.0) and max(yes) < 990.0

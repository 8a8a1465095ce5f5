"""Each style against the independent numpy implementation of MODEL.md's equations
(tests/support/reference_model.py), on a fixed mixed liquid/solid configuration:
forces, density rate, energy and virial; newton on and off; 1 and 2 MPI ranks;
after write_restart/read_restart and write_data/read_data (LAMMPS unittest idea)."""
import os

import numpy as np
import pytest

import config
import reference_model as ref
from lmp_run import ROOT, read_dump_last, run_lmp, thermo_table

H, L0 = config.H, config.L0
RHO0, C, ALPHA, BETA = 1000.0, 10.0, 0.5, 0.3
IPF = dict(a11=5.4e-4, a12=5.7e-4, a13=3.0e-4)
WALL = dict(K=1.0, b=1.0, hw=0.5 * L0)
CORE = dict(A12=5.7e-5, A13=2.0e-5, hc=0.9 * L0)       # the liquid-solid core of sph/capillary
IVF = dict(e12=0.003, eta13=0.04, ls13=1.0e-5)
ALL = ["2 2 none", "2 3 none", "3 3 none"]
# sph/tait keywords of the named variants (tait_<kernel>_<floor>_<variant>)
REST = (1500.0, 1010.0)     # boundary rest: the wall's pressure (Pa) and density
ADAMI_G = (300.0, -2000.0, 0.0)    # boundary adami: a body acceleration large enough to be seen
FOLLOW_RHO = {2: 1012.0, 3: 1006.0}    # boundary follow: the solids' densities, their wall pressures' state
TAIT_EXTRA = {"delta": "delta 0.1", "momentum": "boundary mirror/momentum", "fixed": "boundary fixed",
              "rest": f"boundary rest {REST[0]} {REST[1]}", "adami": "boundary adami %g %g %g" % ADAMI_G,
              "follow": "boundary follow 1e-3 2000.0", "followtype": "boundary follow/type 1e-3 2000.0"}
# lines after the coefficients of the named variants (the follow wall's state, set on the solids)
TAIT_SET = {k: [f"set type {t} sph/rho {r}" for t, r in FOLLOW_RHO.items()] for k in ("follow", "followtype")}


def set_lines(name):
    """The lines a style set needs after its coefficients (the follow wall's solid densities)."""
    return TAIT_SET.get("_".join(name.split("_")[3:]), []) if name.startswith("tait") else []


def styles_text(name):
    """(pair_style line, pair_coeff lines) for one style set."""
    if name.startswith("tait"):
        _, kernel, floor, *extra = name.split("_")
        ps = f"sph/tait {kernel} {H} floor {floor} solid 2*3 " + TAIT_EXTRA.get("_".join(extra), "")
        pc = [f"1 1 {RHO0} {C} {ALPHA} beta {BETA}", f"1 2 {RHO0} {C} 0.2", f"1 3 {RHO0} {C} 0.0"] + ALL
    elif name.startswith("ipf"):
        Cc = 0.0 if name == "ipf_C0" else 0.1
        ps = f"sph/ipf {H} C {Cc} D 0.05 h1 0.4 h2 1.5"
        pc = [f"1 1 {IPF['a11']}", f"1 2 {IPF['a12']}", f"1 3 {IPF['a13']}"] + ALL
    elif name == "wall":
        ps = "sph/wall"
        pc = ["1 1 none", f"1 2 {WALL['K']} {WALL['b']} {WALL['hw']}",
              f"1 3 {2 * WALL['K']} {WALL['b']} {WALL['hw']}"] + ALL
    elif name == "core":
        ps = f"sph/capillary wendland2 {H} solid 2*3"
        pc = ["1 1 none", f"1 2 core {CORE['A12']} {CORE['hc']}", f"1 3 core {CORE['A13']} {CORE['hc']}"] + ALL
    elif name == "ivf":
        ps = "sph/ivf"
        pc = ["1 1 none", f"1 2 {L0 * 1.2} etastar {IVF['e12']}",
              f"1 3 {L0 * 1.2} eta {IVF['eta13']} slip {IVF['ls13']}"] + ALL
    elif name == "ivf_smooth":
        # the smooth weight needs sph/tait's solid types: a tait with no active pair supplies them
        ps = f"hybrid/overlay sph/tait wendland2 {H} solid 2*3 sph/ivf"
        pc = ["* * sph/tait none", "1 1 sph/ivf none",
              f"1 2 sph/ivf {L0} etastar {IVF['e12']} smooth 2.5 contact 1.5 tangential yes",
              f"1 3 sph/ivf {L0} etastar {IVF['e12']} smooth 2.0 contact 1.0"] + [
              c.replace(" none", " sph/ivf none") for c in ALL]
    else:
        raise ValueError(name)
    return ps, pc


def reference(name, x, v, rho, types):
    """(forces, drho or None, energy, virial) from the numpy implementation."""
    box = (config.NX * L0, config.NY * L0)
    if name.startswith("tait"):
        _, kernel, floor, *extra = name.split("_")
        coeff = {(1, 1): (RHO0, C, ALPHA, BETA), (1, 2): (RHO0, C, 0.2, 0.0), (1, 3): (RHO0, C, 0.0, 0.0)}
        kw = {"delta": dict(delta=0.1), "momentum": dict(boundary="mirror/momentum"),
              "fixed": dict(boundary="fixed"), "rest": dict(boundary="rest", rest=REST),
              "adami": dict(boundary="adami", adami=np.array(ADAMI_G[:2])),
              "follow": dict(boundary="follow"),
              "followtype": dict(boundary="follow")}.get("_".join(extra), {})    # the same at set-up
        if "follow" in extra or "followtype" in extra:    # the state the deck's set lines give the solids
            rho = rho.copy()
            for t, r in FOLLOW_RHO.items():
                rho[types == t] = r
        f, drho, vir = ref.tait(x, v, rho, types, config.M, box, kernel, H, coeff, solid=(2, 3),
                                floor=(floor == "yes"), **kw)
        e = ref.rest_wall_energy(x, types, config.M, box, kernel, H, REST, (2, 3)) if "rest" in extra else 0.0
        if "follow" in extra or "followtype" in extra:    # the rest wall's potential at each solid's P_w
            B = C * C * RHO0 / 7.0
            rs = np.maximum(rho, RHO0) if floor == "yes" else rho
            pf = np.maximum(B * ((rs / RHO0) ** 7 - 1.0), 0.0) / rho ** 2
            e = ref.rest_wall_energy(x, types, config.M, box, kernel, H, None, (2, 3), pfac_solid=pf)
        return f, drho, e, vir
    if name.startswith("ipf"):
        Cc = 0.0 if name == "ipf_C0" else 0.1
        alpha = {(1, 1): IPF["a11"], (1, 2): IPF["a12"], (1, 3): IPF["a13"]}
        f, e, vir = ref.ipf(x, types, box, H, alpha, C=Cc, D=0.05, h1=0.4, h2=1.5)
        return f, None, e, vir
    if name == "wall":
        coeff = {(1, 2): (WALL["K"], WALL["b"], WALL["hw"]), (1, 3): (2 * WALL["K"], WALL["b"], WALL["hw"])}
        f, e, vir = ref.wall(x, types, config.M, box, coeff)
        return f, None, e, vir
    if name == "core":
        coeff = {(1, 2): (CORE["A12"], CORE["hc"]), (1, 3): (CORE["A13"], CORE["hc"])}
        f, e, vir = ref.core(x, types, box, coeff)
        return f, None, e, vir
    if name == "ivf_smooth":
        coeff = {(1, 2): (L0, IVF["e12"], 2.5, 1.5, True), (1, 3): (L0, IVF["e12"], 2.0, 1.0, False)}
        f, vir = ref.ivf(x, v, types, box, coeff, solid=(2, 3))
        return f, None, 0.0, vir
    if name == "ivf":
        e13 = IVF["eta13"] * 1.2 * L0 / (1.2 * L0 + 2 * IVF["ls13"])
        coeff = {(1, 2): (1.2 * L0, IVF["e12"]), (1, 3): (1.2 * L0, e13)}
        f, vir = ref.ivf(x, v, types, box, coeff)
        return f, None, 0.0, vir
    raise ValueError(name)


@pytest.fixture(scope="module")
def configuration(tmp_path_factory):
    return config.configuration_files(tmp_path_factory, "styles")


def run_style(d, data, name, newton="on", nprocs=1, stage="direct"):
    ps, pc = styles_text(name)
    out = d / f"{name}_{newton}_{nprocs}_{stage}"
    out.mkdir(exist_ok=True)
    styles = out / "styles.lmp"
    styles.write_text(f"pair_style {ps}\n" + "".join(f"pair_coeff {c}\n" for c in pc) +
                      "".join(f"{line}\n" for line in set_lines(name)))
    # write_data ... pair ij stores the coefficients of a single style: after
    # read_data only the pair_style (given before read_data) is needed again
    restyles = out / "restyles.lmp"
    restyles.write_text(f"pair_style {ps}\n")
    text = run_lmp(os.path.join(ROOT, "tests", "decks", "styles.lmp"),
                   {"data": data, "styles": styles, "restyles": restyles, "newton": newton,
                    "out": out, "stage": stage}, nprocs=nprocs)
    th = thermo_table(text)
    dump = read_dump_last(out / "forces.dump")
    vol = th["Volume"][0]
    vir = np.array([th[f"c_p[{k}]"][0] for k in range(1, 7)]) * vol
    return dump, th["c_pe"][0], vir


STYLE_NAMES = ["tait_wendland2_no", "tait_gaussian_no", "tait_cubic_yes", "tait_wendland2_yes",
               "tait_wendland2_yes_delta", "tait_wendland2_no_momentum", "tait_wendland2_yes_fixed",
               "tait_wendland2_yes_rest", "tait_cubic_no_rest", "tait_wendland2_yes_adami", "tait_cubic_no_adami",
               "tait_wendland2_yes_follow", "tait_cubic_no_follow", "tait_wendland2_yes_followtype", "ipf_C0", "ipf_core", "wall", "core", "ivf", "ivf_smooth"]


@pytest.mark.parametrize("name", STYLE_NAMES)
@pytest.mark.parametrize("newton,nprocs", [("on", 1), ("off", 1), ("on", 2), ("off", 2)])
def test_style_matches_equations(configuration, name, newton, nprocs):
    d, data, (x, v, rho, types) = configuration
    f_ref, drho_ref, e_ref, vir_ref = reference(name, x, v, rho, types)
    dump, pe, vir = run_style(d, data, name, newton, nprocs)
    f = np.stack([dump["fx"], dump["fy"], dump["fz"]], axis=1)
    fscale = np.abs(f_ref).max()
    assert fscale > 0
    # every force to 1e-9 of the largest (round-off of O(100) terms in a different order)
    np.testing.assert_allclose(f, f_ref, rtol=0, atol=1e-9 * fscale)
    if drho_ref is not None:
        np.testing.assert_allclose(dump["c_drho"], drho_ref, rtol=0, atol=1e-9 * np.abs(drho_ref).max())
    np.testing.assert_allclose(pe, e_ref, rtol=1e-9, atol=1e-18)
    np.testing.assert_allclose(vir, vir_ref, rtol=0, atol=1e-9 * np.abs(vir_ref).max())
    # Newton's third law: the forces of a pair style sum to zero
    assert np.abs(f.sum(axis=0)).max() < 1e-10 * fscale * len(f)


@pytest.mark.parametrize("name", ["tait_wendland2_yes", "tait_wendland2_yes_delta", "tait_wendland2_yes_rest",
                                  "tait_wendland2_yes_adami", "tait_wendland2_yes_follow",
                                  "ipf_core", "wall", "core", "ivf"])
@pytest.mark.parametrize("stage", ["restart", "data"])
def test_style_survives_restart_and_data_file(configuration, name, stage):
    """Coefficients come back from write_restart and from write_data (pair ij)."""
    d, data, _ = configuration
    f0, pe0, vir0 = run_style(d, data, name, "on", 1, "direct")
    f1, pe1, vir1 = run_style(d, data, name, "on", 1, stage)
    # to round-off of the largest value: current LAMMPS's read_data may hand the atoms to the
    # neighbour lists in another order, which moves a force that nearly cancels by 1e-16
    for k in ("fx", "fy", "c_drho"):
        np.testing.assert_allclose(f1[k], f0[k], rtol=1e-12, atol=1e-12 * np.abs(f0[k]).max())
    np.testing.assert_allclose(pe1, pe0, rtol=1e-12, atol=1e-30)

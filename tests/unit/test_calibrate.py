"""Parameter identification (pylib.studies.calibrate, python -m pylib calibrate) on the committed calibration tables, and the
slab surface-tension analysis on a synthetic series."""
import json
import os

import numpy as np
import pytest

from pylib import cli, io, report
from pylib.core.fit import fit_linear
from pylib.core.stats import block_error
from pylib.measure import SlabTension
from pylib.studies import calibrate


def test_tables_hold_the_thesis_facts():
    """The measured tables say what MODEL.md's calibration conditions require: gamma is
    linear in alpha1 (r^2 > 0.999) and close to 0.28 N/m at alpha1 = 5.42e-4 J (2%); the
    angle falls monotonically with alpha2 from hydrophobic (> 150 deg) to hydrophilic
    (< 45 deg on the earlier wall; today's wall, measured against the liquid's own boundary
    line: down to 72.7 deg without a precursor film, then a film takes more than a tenth of
    the drop while the cap stays above 63 deg; the table against the nominal plate surface,
    theta_vs_alpha2_nominal.csv, is the same set of runs read the earlier way); the
    viscosity rises monotonically with av and 0.04 Pa s lies inside."""
    g = calibrate.read_table(os.path.join(calibrate.TABLES, "gamma_vs_alpha1.csv"))
    f = fit_linear(g["alpha1"], g["gamma"])
    assert f.r2 > 0.999
    assert f.slope * 5.42e-4 + f.intercept == pytest.approx(0.28, rel=0.02)
    old = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2_oldwall.csv"))
    order = np.argsort(old["alpha2"])
    assert np.all(np.diff(old["theta"][order]) < 0)
    assert old["theta"].max() > 150 and old["theta"].min() < 45
    t = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2.csv"))
    clear = t["film_fraction"] <= calibrate.FILM_MAX
    order = np.argsort(t["alpha2"][clear])
    assert np.all(np.diff(t["theta"][clear][order]) < 0)
    assert t["theta"][clear].max() > 150 and t["theta"][clear].min() < 75
    film = t["alpha2"] >= 5.5e-4
    assert film.any() and np.all(t["film_fraction"][film] > 0.1) and np.all(~clear[film])
    assert np.all(t["theta"][film] > 63.0)
    nominal = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2_nominal.csv"))
    assert np.array_equal(nominal["alpha2"], t["alpha2"])
    # the liquid's boundary line brings the area/base estimate to the circle's on the drops
    # without a film (the nominal surface left them 10-13 deg apart)
    both = clear & (t["theta"] < 150)
    assert np.all(np.abs(t["theta_area"][both] - t["theta"][both]) < 2.5)
    assert np.all(np.abs(nominal["theta_area"][both] - nominal["theta"][both]) > 8.0)
    e = calibrate.read_table(os.path.join(calibrate.TABLES, "eta_vs_av.csv"))
    order = np.argsort(e["av"])
    assert np.all(np.diff(e["eta"][order]) > 0)
    assert e["eta"].min() < 0.04 < e["eta"].max()


def test_identification_inverts_the_tables():
    """What calibrate gives, put back into the tables, returns the target (interpolation),
    and the defaults of the decks come out for the thesis's fluid."""
    a1 = calibrate.alpha1_for(0.28)["alpha1"]
    assert a1 == pytest.approx(5.42e-4, rel=0.03)
    av = calibrate.av_for(0.04)["av"]
    assert calibrate.eta_for(av) == pytest.approx(0.04, rel=1e-9)
    assert av == pytest.approx(0.225, rel=0.03)       # inputs/include/setup/model.lmp
    a2 = calibrate.alpha2_for(85.0)["alpha2"]
    assert 4.35e-4 < a2 < 4.5e-4
    # another alpha1: the angle depends on alpha2/alpha1 only, so alpha2 scales with it
    assert calibrate.alpha2_for(85.0, alpha1=2 * 5.42e-4)["alpha2"] == pytest.approx(2 * a2, rel=1e-12)


def test_targets_outside_the_calibrated_range_are_refused():
    with pytest.raises(calibrate.OutOfRangeError, match="outside the calibrated range"):
        calibrate.alpha2_for(175.0)
    # below the film-free rows: refused with the reason, the lowest film-free angle and the
    # alpha2 where the film starts (docs/calibration.md)
    for theta in (65.0, 40.0, 5.0):
        with pytest.raises(calibrate.OutOfRangeError, match="precursor film") as err:
            calibrate.alpha2_for(theta)
        assert "72.7 deg" in str(err.value) and "0.000525 J" in str(err.value)
    assert calibrate.alpha2_for(65.0, extrapolate=True)["extrapolated"]
    with pytest.raises(calibrate.OutOfRangeError):
        calibrate.av_for(1.0)
    assert calibrate.av_for(1.0, extrapolate=True)["extrapolated"]
    assert cli.main(["calibrate", "--theta", "5"]) == 2


def test_slab_analysis_recovers_a_known_tension(tmp_path):
    """A synthetic gamma.txt (0.28 N/m + an oscillation + noise): the second-half mean is
    0.28 within 3 standard errors, and the block error is of the right size."""
    rng = np.random.default_rng(3)
    n = 200
    step = np.arange(n) * 100
    gamma = 0.28 + 0.002 * np.sin(step / 700.0) + rng.normal(0, 0.001, n)
    rho = 1010 + rng.normal(0, 0.1, n)
    with open(tmp_path / "gamma.txt", "w") as fh:
        fh.write("# Time-averaged data\n# TimeStep v_gamma v_rhobulk\n")
        for s, g_, r in zip(step, gamma, rho):
            fh.write(f"{s} {g_} {r}\n")
    io.write_meta(str(tmp_path), {"scene": "slab", "dt": 4e-7, "alpha1": 5.42e-4, "L0": 2.5e-5})
    a = SlabTension(str(tmp_path)).run()
    s = a.results.summary
    assert abs(s["gamma"] - 0.28) < 3 * s["gamma_err"] + 1e-4
    assert 1e-5 < s["gamma_err"] < 2e-3
    assert s["rho_bulk"] == pytest.approx(1010, abs=0.1)
    files = report.write(a)
    assert os.path.exists(files["plot"]) and json.load(open(files["summary"]))["gamma"] == pytest.approx(s["gamma"])
    # uncorrelated noise: the block error matches sigma / sqrt(n)
    x = rng.normal(0, 1, 10000)
    assert block_error(x, 10) == pytest.approx(0.01, rel=0.5)


def test_the_rest_wall_table_reaches_low_angles_without_a_film():
    """The rest-pressure wall with the core stop (docs/calibration.md, "Wetting"): its table
    falls monotonically from > 130 deg to < 20 deg with no precursor film, its circle and
    area/base estimates agree, and --theta 20 (refused on the default wall) gives its alpha2
    with the deck variables of that wall."""
    t = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2_rest.csv"))
    order = np.argsort(t["alpha2"])
    assert np.all(np.diff(t["theta"][order]) < 0)
    assert t["theta"].max() > 130 and t["theta"].min() < 20
    assert np.all(t["film_fraction"] <= 0.01)
    assert np.all(np.abs(t["theta_area"] - t["theta"]) < 2.5)
    a2 = calibrate.alpha2_for(20.0, wall="rest")["alpha2"]
    assert 6.1e-4 < a2 < 6.5e-4
    with pytest.raises(calibrate.OutOfRangeError, match="precursor film"):
        calibrate.alpha2_for(20.0)
    out = calibrate.identify(theta=20.0, wall="rest")
    line = calibrate.deck_variables(out, wall="rest")
    assert "-var wallbc rest -var wallcore 1 -var wallcoreh 0.5" in line and "-var alpha2 0.000" in line
    assert cli.main(["calibrate", "--theta", "20", "--wall", "rest"]) == 0
    with pytest.raises(ValueError, match="known walls"):
        calibrate.alpha2_for(20.0, wall="glass")


def test_the_rest_wall_at_the_second_spacing():
    """The rest wall's table at L0 = 5e-5 m (sweep cal_theta_rest_5e5): monotone from > 130 to
    < 20 deg without a film; the same alpha2 gives the 2.5e-5 m table's angle within 2 deg down to
    52 deg (measured: within 2.0), within 3.5 deg below (the thin drops: 30.1 against 26.9 deg at
    6e-4 J); --theta 20 --wall rest_5e5 names the spacing in its deck variables."""
    t = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2_rest_5e5.csv"))
    fine = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2_rest.csv"))
    order = np.argsort(t["alpha2"])
    assert np.all(np.diff(t["theta"][order]) < 0)
    assert t["theta"].max() > 130 and t["theta"].min() < 20
    assert np.all(t["film_fraction"] <= 0.01)
    for a2, th in zip(t["alpha2"], t["theta"]):
        if fine["alpha2"].min() <= a2 <= fine["alpha2"].max():
            ref = np.interp(a2, np.sort(fine["alpha2"]), fine["theta"][np.argsort(fine["alpha2"])])
            assert abs(th - ref) < (2.05 if th > 50 else 3.5), (a2, th, ref)
    line = calibrate.deck_variables(calibrate.identify(theta=20.0, wall="rest_5e5"), wall="rest_5e5")
    assert "-var L0 5e-5" in line and "-var alpha2 0.000" in line


def test_the_following_wall_with_one_pressure_per_type():
    """The following wall with one pressure per solid type at L0 = 5e-5 m (sweep
    cal_theta_follow_type_5e5_long: 120 ms, the angle from 90 ms; docs/calibration.md "A wall
    that follows slowly"): monotone from > 130 to < 20 deg, every row steady and without a film;
    --theta 20 gives its alpha2 with that wall's deck variables."""
    t = calibrate.read_table(os.path.join(calibrate.TABLES, "theta_vs_alpha2_follow_type_5e5.csv"))
    order = np.argsort(t["alpha2"])
    assert np.all(np.diff(t["theta"][order]) < 0)
    assert t["theta"].max() > 130 and t["theta"].min() < 20
    assert np.all(t["film_fraction"] <= 0.01)
    out = calibrate.identify(theta=20.0, wall="follow_type_5e5")
    assert 6.2e-4 < out["alpha2"]["alpha2"] < 6.6e-4
    line = calibrate.deck_variables(out, wall="follow_type_5e5")
    assert "-var wallbc follow_type -var walltau 2e-3" in line and "-var L0 5e-5" in line



@pytest.mark.parametrize("wall,top,band,words", [
    # the rest wall with the core of h_c = 0.8 L0 (sweep cal_theta_rest_core_5e5_thin; its drop of
    # 2e-4 J stays off the plate and is not in the table)
    ("rest_core_5e5", 125, (6.3e-4, 6.5e-4), "-var wallbc rest -var wallcore 1 -var wallcoreh 0.8 -var L0 5e-5"),
    # the following wall with one pressure per type and that core (cal_theta_follow_core_5e5_thin)
    ("follow_core_5e5", 130, (6.5e-4, 6.7e-4),
     "-var wallbc follow_type -var walltau 2e-3 -var wallcore 1 -var wallcoreh 0.8 -var L0 5e-5"),
])
def test_the_walls_with_a_core_that_reaches_the_standoff(wall, top, band, words):
    """The thin liquid's 0.6 mm drops at L0 = 5e-5 m, 40 ms, the angle from 25 ms
    (docs/calibration.md "A core that reaches the standoff"): monotone from above ``top`` to below
    15 deg without a film; --theta 20 gives an alpha2 in ``band`` with the wall's deck variables,
    core included."""
    t = calibrate.read_table(os.path.join(calibrate.TABLES, calibrate.WALLS[wall]["table"]))
    order = np.argsort(t["alpha2"])
    assert np.all(np.diff(t["theta"][order]) < 0)
    assert t["theta"].max() > top and t["theta"].min() < 15
    assert np.all(t["film_fraction"] <= 0.01)
    out = calibrate.identify(theta=20.0, wall=wall)
    assert band[0] < out["alpha2"]["alpha2"] < band[1]
    assert words in calibrate.deck_variables(out, wall=wall)

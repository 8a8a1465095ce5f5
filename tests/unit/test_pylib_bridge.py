"""pylib.measure.bridge: synthetic bridges (connected, two pieces, a satellite) and the 2D force model."""
import math
import os

import numpy as np
import pytest

from pylib import io, report
from pylib.measure import bridge

L0 = 2.5e-5
GAMMA = 0.28


def meta():
    return {"scene": "bridge", "L0": L0, "h": 3 * L0, "rho0": 1000.0, "c": 3.0, "B": 1285.7,
            "dt": 1e-6, "liquid_types": [1], "solid_types": [2, 3], "alpha1": 5.42e-4,
            "alpha2": 5.69e-4, "etastar": 0.0, "eta": 0.04, "gamma": GAMMA,
            "top_types": [3], "bottom_types": [2], "U": 0.1, "mode": "top"}


def substrate(y_surface, above: bool, half_width=60):
    xs = (np.arange(-half_width, half_width) + 0.5) * L0
    rows = [(y_surface + (k + 0.5) * L0) if above else (y_surface - (k + 0.5) * L0) for k in range(4)]
    return np.array([(x, y) for y in rows for x in xs])


def block(nx=40, ny=30):
    xs = (np.arange(nx) - nx / 2 + 0.5) * L0
    return np.array([(x, (j + 0.5) * L0) for j in range(ny) for x in xs])


def make_run(tmp_path, configs, forces=None):
    """meta.json + bridge.dump (+ forces.txt): configs are (liquid, top surface y) per frame;
    the bottom substrate surface is y = 0."""
    io.write_meta(str(tmp_path), meta())
    frames = []
    bot = substrate(0.0, above=False)
    for k, (liq, y_top) in enumerate(configs):
        top = substrate(y_top, above=True)
        xy = np.vstack([liq, bot, top])
        n = len(xy)
        frames.append({"step": 1000 * k, "pos": np.column_stack([xy, np.zeros(n)]),
                       "vel": np.zeros((n, 3)), "c_rho": np.full(n, 1000.0), "v_P": np.zeros(n),
                       "type": np.r_[np.ones(len(liq)), 2 * np.ones(len(bot)), 3 * np.ones(len(top))]})
    path = str(tmp_path / "bridge.dump")
    io.write_dump(path, frames, (-2e-3, -1e-3, -L0 / 2), (2e-3, 3e-3, L0 / 2), boundary="ff ff pp")
    if forces is not None:
        with open(tmp_path / "forces.txt", "w") as fh:
            fh.write("# Time-averaged data for fix fsub\n# TimeStep v_time c_ft[1] c_ft[2] c_fb[1] c_fb[2]\n")
            for row in forces:
                fh.write(" ".join(f"{v:.8g}" for v in row) + "\n")
    return path


STRAY = np.array([[1.5e-3, 0.5e-3]])   # one lone particle far from everything


def stretched_configs():
    b = block()                                        # 1200 particles, rows 0..29
    row = np.round(b[:, 1] / L0 - 0.5).astype(int)
    f0 = (np.vstack([b, STRAY]), 30 * L0)              # one bridge
    two = b.copy()
    two[row >= 12, 1] += 3 * L0                        # top 18 rows (720) follow the top substrate
    f1 = (np.vstack([two, STRAY]), 33 * L0)
    three = b.copy()
    three[(row >= 10) & (row < 15), 1] += 3 * L0       # 200-particle satellite in the middle
    three[row >= 15, 1] += 6 * L0                      # 600 on the top
    f2 = (np.vstack([three, STRAY]), 36 * L0)
    return f0, f1, f2


def test_connected_then_ruptured_with_satellite(tmp_path):
    f0, f1, f2 = stretched_configs()
    forces = [(0, 0.0, 0.0, -0.7, 0.0, 0.7), (1000, 1e-3, 0.0, -0.3, 0.0, 0.3), (2000, 2e-3, 0, 0, 0, 0)]
    a = bridge.BridgeRupture(make_run(tmp_path, [f0, f1, f2], forces)).run()
    r, s = a.results, a.results.summary
    assert list(r.connected) == [True, False, False]
    assert list(r.n_pieces) == [2, 3, 4]
    assert r.n_bridge[0] == 1200 and r.n_stray[0] == 1 and r.n_satellites[0] == 0
    assert r.neck_radius[0] == pytest.approx(20 * L0, abs=1e-3 * L0)   # 40 L0 wide block
    assert r.gap[0] == pytest.approx(30 * L0, rel=1e-6)
    assert (r.n_top[1], r.n_bottom[1], r.neck_radius[1]) == (720, 480, 0.0)
    assert (r.n_top[2], r.n_bottom[2], r.n_free[2], r.n_satellites[2]) == (600, 400, 201, 1)
    # liquid conservation: top + bottom + free (satellites + stray) + bridge = all liquid
    assert np.all(r.n_top + r.n_bottom + r.n_free + r.n_bridge == 1201)
    assert s["rupture_time"] == pytest.approx(1e-3) and s["rupture_step"] == 1000
    assert s["mode"] == "droplet in the middle"
    assert s["omega"] == pytest.approx(600 / 1201) and s["omega_bottom"] == pytest.approx(400 / 1201)
    assert s["omega_satellite"] == pytest.approx(201 / 1201) and s["satellite_sizes"] == [200]
    assert s["omega"] + s["omega_bottom"] + s["omega_satellite"] == pytest.approx(1.0)
    # at the first broken frame the satellite had not yet formed: 720 / 480
    assert s["omega_at_rupture"] == pytest.approx(720 / 1201)
    assert s["omega_bottom_at_rupture"] == pytest.approx(480 / 1201)
    assert np.allclose(r.forces["Fy_top"], [-0.7, -0.3, 0.0]) and np.allclose(r.forces["time"], [0, 1e-3, 2e-3])
    files = report.write(a, str(tmp_path / "out"))
    assert all(os.path.getsize(f) > 0 for f in files.values())
    assert "droplet in the middle" in report.summary_line(a)


def test_two_pieces_is_ruptured_with_transfer_ratio(tmp_path):
    f0, f1, _ = stretched_configs()
    s = bridge.BridgeRupture(make_run(tmp_path, [f0, f1])).run().results.summary
    assert s["mode"] == "ruptured"
    assert s["omega"] == pytest.approx(720 / 1201) and s["omega_bottom"] == pytest.approx(480 / 1201)
    assert s["omega_stray"] == pytest.approx(1 / 1201) and s["omega_satellite"] == pytest.approx(1 / 1201)


def test_not_ruptured_bridge(tmp_path):
    f0, _, _ = stretched_configs()
    s = bridge.BridgeRupture(make_run(tmp_path, [f0, f0])).run().results.summary
    assert s["mode"] == "not ruptured" and s["rupture_time"] is None and s["omega"] is None
    assert s["omega_at_rupture"] is None


def concave_bridge(r_n, R_m, H):
    """Lattice-filled 2D bridge whose sides are circular arcs (radius R_m, neck half-width r_n)."""
    pts = []
    for j in range(int(round(H / L0))):
        y = (j + 0.5) * L0
        half = r_n + R_m - math.sqrt(R_m ** 2 - (y - H / 2) ** 2)
        xs = (np.arange(-80, 80) + 0.5) * L0
        pts += [(x, y) for x in xs if abs(x) <= half]
    return np.array(pts)


def test_concave_bridge_neck_angle_and_force(tmp_path):
    r_n, R_m, H = 15 * L0, 30 * L0, 40 * L0
    a = bridge.BridgeRupture(make_run(tmp_path, [(concave_bridge(r_n, R_m, H), H)])).run()
    r = a.results
    theta = math.degrees(math.acos(H / 2 / R_m))               # 48.2 deg at both substrates
    assert r.connected[0]
    assert r.neck_radius[0] == pytest.approx(r_n, abs=0.6 * L0)
    assert r.neck_y[0] == pytest.approx(H / 2, abs=1.0 * L0)
    assert r.R_m[0] == pytest.approx(R_m, rel=0.08)
    assert r.theta_top[0] == pytest.approx(theta, abs=3.0)
    assert r.theta_bottom[0] == pytest.approx(theta, abs=3.0)
    exact = 2 * GAMMA * (1 + r_n / R_m)                        # the force through the neck
    assert r.F_model_top[0] == pytest.approx(exact, rel=0.05)
    assert r.F_model_bottom[0] == pytest.approx(exact, rel=0.05)
    assert r.F_eq210_top[0] == pytest.approx(exact, rel=0.08)


def test_force_formulas():
    # a circular 2D meniscus: the force at the contact equals the force through the neck
    r_n, R, H, g = 0.3e-3, 0.6e-3, 0.8e-3, 0.28
    a = r_n + R - math.sqrt(R ** 2 - H ** 2 / 4)
    theta = math.degrees(math.acos(H / (2 * R)))
    assert bridge.capillary_force_2d(a, g, R, theta) == pytest.approx(2 * g * (1 + r_n / R), rel=1e-12)
    assert bridge.eq210_force_2d(a, g, theta, H) == pytest.approx(2 * g * (1 + r_n / R), rel=1e-12)
    # Eq. 2.10 (3D): a cylinder (theta = 90) gives pi R1 gamma
    assert bridge.capillary_force_3d(1e-3, g, 90.0, 2e-3) == pytest.approx(math.pi * 1e-3 * g, rel=1e-12)


def test_bridge_table_collects_runs_and_maps_alpha2_to_angles(tmp_path):
    """bridge-table: one row per run folder from meta.json and the analysis summary; alpha2
    becomes the calibrated static angle (5.69e-4 J -> 64.9 deg with today's wall, read against the
    liquid's boundary line (65.8 against the nominal plate surface), 38.4 deg with
    the earlier one);
    the rupture map and transfer plots are written."""
    import json
    from pylib import io as pio
    from pylib.studies import bridge_table
    cases = [(0.03, 5.64e-4, 6.23e-4, 0.0032, 0.62), (0.1, 5.64e-4, 5.06e-4, None, None),
             (0.1, 5.64e-4, 6.23e-4, 0.0034, 0.51)]
    for k, (U, at, ab, gap, om) in enumerate(cases):
        d = tmp_path / f"g{k}" / f"both_U{U}_flooryes"
        (d / "analysis").mkdir(parents=True)
        (d / "bridge.dump").write_text("")
        pio.write_meta(str(d), {"U": U, "mode": "both", "floor": 1, "alpha2top": at, "alpha2bot": ab})
        json.dump({"mode": "ruptured" if gap else "not ruptured", "mode_at_gapmode": "not ruptured",
                   "rupture_gap": gap, "rupture_time": gap and gap / U, "final_gap": 4.5e-3,
                   "omega": om, "omega_bottom": om and 1 - om, "omega_satellite": om and 0.0,
                   "omega_at_rupture": om, "satellite_sizes": []}, open(d / "analysis" / "bridge_summary.json", "w"))
    files = bridge_table.bridge_table(str(tmp_path))
    rows = json.load(open(files["json"]))["runs"]
    assert len(rows) == 3
    # today's wall (docs/calibration.md): 5.69e-4 J -> 64.9 deg (65.8 against the nominal
    # surface, theta_vs_alpha2_nominal.csv); the earlier wall's table: 38.4
    assert bridge_table.angle_of(5.69e-4) == pytest.approx(64.92, abs=0.01)
    assert bridge_table.angle_of(5.69e-4, "theta_vs_alpha2_nominal.csv") == pytest.approx(65.80, abs=0.01)
    assert bridge_table.angle_of(5.69e-4, bridge_table.OLD_WALL_TABLE) == pytest.approx(38.42, abs=0.01)
    assert rows[0]["theta_top"] == pytest.approx(65.2, abs=0.1)      # 66.2 against the nominal surface
    assert rows[0]["theta_bottom"] == pytest.approx(63.75, abs=0.1)  # 64.8 against the nominal surface
    assert rows[0]["theta_top_oldwall"] == pytest.approx(40.1, abs=0.2)
    assert rows[0]["theta_bottom_oldwall"] == pytest.approx(20.1, abs=0.5)     # extrapolated end
    assert {r["mode_end"] for r in rows} == {"ruptured", "not ruptured"}
    assert os.path.getsize(files["rupture_map"]) > 0 and os.path.getsize(files["transfer"]) > 0


def test_bridge_table_averages_the_repeats(tmp_path):
    """runs that differ only by their seed are averaged: omega's mean, standard deviation and
    standard error over the repeats (bridge_repeats.csv)"""
    import json
    from pylib import io as pio
    from pylib.studies import bridge_table
    for seed, om in ((1, 0.48), (2, 0.50), (3, 0.52)):
        d = tmp_path / f"both_U0.1_flooryes_s{seed}"
        (d / "analysis").mkdir(parents=True)
        (d / "bridge.dump").write_text("")
        pio.write_meta(str(d), {"U": 0.1, "mode": "both", "floor": 1, "alpha2top": 5e-4, "alpha2bot": 5.69e-4,
                                "seed": seed, "vnoise": 0.001})
        json.dump({"mode": "ruptured", "mode_at_gapmode": "ruptured", "rupture_gap": 3e-3 + seed * 1e-4,
                   "rupture_time": 0.01, "final_gap": 4.5e-3, "omega": om, "omega_bottom": 1 - om,
                   "omega_satellite": 0.0, "omega_at_rupture": om + 0.01, "satellite_sizes": []},
                  open(d / "analysis" / "bridge_summary.json", "w"))
    files = bridge_table.bridge_table(str(tmp_path))
    from pylib.io import read_csv
    rep = read_csv(files["repeats_csv"])
    assert list(rep["n"]) == [3]
    assert rep["omega_mean"][0] == pytest.approx(0.50)
    assert rep["omega_std"][0] == pytest.approx(0.02)
    assert rep["omega_sem"][0] == pytest.approx(0.02 / 3 ** 0.5)
    assert rep["rupture_gap_mean"][0] == pytest.approx(3.2e-3)
    assert rep["omega_at_rupture_mean"][0] == pytest.approx(0.51)
    assert rep["omega_at_rupture_std"][0] == pytest.approx(0.02)


def test_bridge_table_reanalyses_a_summary_without_omega_at_rupture(tmp_path):
    """a bridge_summary.json written before omega_at_rupture existed is analysed again, not
    read with the value missing"""
    import json
    from pylib.studies import bridge_table
    f0, f1, f2 = stretched_configs()
    d = tmp_path / "both_U0.1_flooryes"
    d.mkdir()
    make_run(d, [f0, f1, f2])
    (d / "analysis").mkdir()
    json.dump({"mode": "ruptured", "rupture_time": 1e-3, "rupture_gap": 33 * L0, "final_gap": 36 * L0,
               "omega": 0.1, "omega_bottom": 0.9, "omega_satellite": 0.0, "satellite_sizes": []},
              open(d / "analysis" / "bridge_summary.json", "w"))
    rows = json.load(open(bridge_table.bridge_table(str(tmp_path))["json"]))["runs"]
    assert rows[0]["omega_at_rupture"] == pytest.approx(720 / 1201)
    assert rows[0]["omega"] == pytest.approx(600 / 1201)


def test_a_liquid_that_lets_go_of_a_substrate_is_detached_not_ruptured(tmp_path):
    """A bridge that leaves a substrate whole (the rest-pressure wall's stretched bridges,
    docs/bridge.md) is 'detached from the bottom' / 'from both substrates', not 'ruptured'
    nor 'droplet in the middle'."""
    f0, _, _ = stretched_configs()
    b = block()
    lifted = (np.vstack([b + [0.0, 3 * L0], STRAY]), 33 * L0)       # on the top, 3 L0 above the bottom
    s = bridge.BridgeRupture(make_run(tmp_path / "bottom", [f0, lifted])).run().results.summary
    assert s["mode"] == "detached from the bottom"
    assert s["omega"] == pytest.approx(1200 / 1201) and s["omega_bottom"] == 0.0
    floating = (np.vstack([b + [0.0, 3 * L0], STRAY]), 36 * L0)     # 3 L0 from either substrate
    s = bridge.BridgeRupture(make_run(tmp_path / "both", [f0, floating])).run().results.summary
    assert s["mode"] == "detached from both substrates"
    assert s["omega"] == 0.0 and s["omega_satellite"] == pytest.approx(1.0)
    hanging = (np.vstack([b, STRAY]), 33 * L0)                      # on the bottom, 3 L0 below the top
    s = bridge.BridgeRupture(make_run(tmp_path / "top", [f0, hanging])).run().results.summary
    assert s["mode"] == "detached from the top" and s["omega_bottom"] == pytest.approx(1200 / 1201)


@pytest.mark.parametrize("standoff", [0.0, 0.4, 0.8])
def test_the_neck_of_a_liquid_standing_off_its_substrates(tmp_path, standoff):
    """A bridge whose liquid stands up to 0.8 L0 off both substrates (still attached) has the
    block's neck and contact half-widths, not zero from the empty rows next to the solids."""
    b = block() + [0.0, standoff * L0]                               # 30 rows, the top 2 standoffs above
    run = make_run(tmp_path, [(b, (30 + 2 * standoff) * L0)])
    r = bridge.BridgeRupture(run).run().results
    assert bool(r.connected[0])
    assert r.neck_radius[0] == pytest.approx(20 * L0, abs=1e-3 * L0)
    assert r.a_bottom[0] == pytest.approx(20 * L0, abs=1e-3 * L0)
    assert r.a_top[0] == pytest.approx(20 * L0, abs=1e-3 * L0)


def test_the_bridge_table_reads_each_wall_s_own_calibration():
    from pylib.studies import bridge_table as bt
    assert bt.wall_table({"wallbc": "rest", "L0": 5e-5}) == "theta_vs_alpha2_rest_5e5.csv"
    assert bt.wall_table({"wallbc": "rest", "L0": 2.5e-5}) == "theta_vs_alpha2_rest.csv"
    assert bt.wall_table({"wallbc": "mirror", "L0": 5e-5}) == bt.CURRENT_WALL_TABLE
    assert bt.wall_table({}) == bt.CURRENT_WALL_TABLE
    assert bt.wall_table({"wallbc": "follow_type", "L0": 5e-5}) == "theta_vs_alpha2_follow_type_5e5.csv"
    assert bt.wall_table({"wallbc": "follow_type", "L0": 2.5e-5}) is None
    # the core is part of the wall: h_c = 0.8 L0 has its own tables, another h_c none
    core = {"wallbc": "follow_type", "wallcore": 1.0, "wallcoreh": 0.8}
    assert bt.wall_table(dict(core, L0=5e-5)) == "theta_vs_alpha2_follow_core_5e5.csv"
    assert bt.wall_table(dict(core, L0=2.5e-5)) is None
    assert bt.wall_table(dict(core, L0=5e-5, wallcoreh=0.7)) is None
    assert bt.wall_table({"wallbc": "rest", "L0": 5e-5, "wallcore": 1.0, "wallcoreh": 0.8}) == "theta_vs_alpha2_rest_core_5e5.csv"
    assert bt.wall_table({"wallbc": "rest", "L0": 5e-5, "wallcore": 1.0, "wallcoreh": 0.7}) is None
    # walls without a calibration get no angle, not the mirror's
    for wall in ("follow", "adami"):
        assert bt.wall_table({"wallbc": wall, "L0": 5e-5}) is None
        assert np.isnan(bt.angle_of(3.77e-4, bt.wall_table({"wallbc": wall})))
    # the alpha2 the rest-wall sweeps use for 60 deg (calibrate --theta 60 --wall rest_5e5)
    assert bt.angle_of(5.306e-4, bt.wall_table({"wallbc": "rest", "L0": 5e-5})) == pytest.approx(60.0, abs=0.1)

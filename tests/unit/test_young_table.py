"""pylib.studies.young_table: the Young table of the plate and tube sweeps, its extrapolation to
an infinite scene, the plate-tube pairs and the spacings, on synthetic results tables (angles
theta_inf + k / size with noise-free and noisy errors, both signs of k, sizes in either order,
several alpha2 and L0, the sweeps given in either order)."""
import json
import os

import numpy as np
import pytest

from pylib.io import write_csv
from pylib.studies import young_table


def results(path, scene, sizes, theta_inf, k, g=(9.8, 0.0), approach=(0.0, 6e-4), err=0.05, rng=None,
            L0=5e-5, alpha2=4.9e-4, av=0.9):
    size, theta, theta_err, steady = young_table.SCENES[scene]
    rows = []
    for s in sizes:
        for gg in g:
            for a in approach:
                noise = rng.normal(0, err) if rng is not None else 0.0
                rows.append({"case": f"{size}-{s}_g-{gg}_a-{a}", "status": "DONE", size: s, "g": gg,
                             "L0": L0, "alpha2": alpha2, "av": av,
                             "alpha2_start": a, theta: theta_inf + k / (1e3 * s) + noise, theta_err: err,
                             steady: "steady"})
    rows.append({**rows[0], "case": "failed", "status": "FAILED"})
    os.makedirs(path, exist_ok=True)
    write_csv(os.path.join(path, "results.csv"), {c: [r[c] for r in rows] for c in rows[0]})


@pytest.mark.parametrize("k_plate,k_tube", [(0.8, -6.0), (-2.0, 3.0), (0.0, 0.0)])
def test_the_limits_are_the_angle_at_infinite_size(tmp_path, k_plate, k_tube):
    results(tmp_path / "plate", "plate", [9e-4, 6e-4], 76.1, k_plate)
    results(tmp_path / "tube", "tube", [2.4e-3, 4.8e-3, 3.6e-3], 76.1, k_tube)
    files = young_table.young_table([str(tmp_path / "tube"), str(tmp_path / "plate")], str(tmp_path / "out"))
    d = json.load(open(files["json"]))
    assert len(d["rows"]) == 2 * 4 + 3 * 4             # the failed case is left out
    assert len(d["limits"]) == 2 * 2 * 2
    for m in d["limits"]:
        assert m["theta_inf"] == pytest.approx(76.1, abs=1e-6), m
        assert m["slope_deg_mm"] == pytest.approx(k_plate if m["scene"] == "plate" else k_tube, abs=1e-5)
    assert {r["approach"] for r in d["rows"]} == {"above", "below"}
    assert os.path.getsize(files["plot"]) > 0
    assert "infinite-size limits" in young_table.summary_line(files)


def test_noise_gives_an_error_that_covers_the_truth(tmp_path):
    rng = np.random.default_rng(3)
    misses = 0
    for trial in range(40):
        root = tmp_path / f"t{trial}"
        results(root / "plate", "plate", [6e-4, 9e-4, 1.2e-3], 70.0, 1.5, g=(9.8,), approach=(0.0,), err=0.2, rng=rng)
        results(root / "tube", "tube", [2.4e-3, 4.8e-3], 70.0, -4.0, g=(9.8,), approach=(0.0,), err=0.2, rng=rng)
        lim = young_table.extrapolate(young_table.scene_rows(str(root / "plate" / "results.csv")))[0]
        misses += abs(lim["theta_inf"] - 70.0) > 3 * lim["theta_inf_err"]
    assert misses <= 1


def test_a_missing_sweep_is_named(tmp_path):
    results(tmp_path / "plate", "plate", [9e-4, 6e-4], 76.0, 1.0)
    with pytest.raises(FileNotFoundError, match="no results"):
        young_table.young_table([str(tmp_path / "plate"), str(tmp_path / "nothing")], str(tmp_path / "out"))


@pytest.mark.parametrize("d_plate,d_tube", [(1.5, -0.7), (-3.0, 2.0)])
def test_pairs_and_spacings_over_alpha2_and_l0(tmp_path, d_plate, d_tube):
    """Three alpha2 at 5e-5 m and one at 2.5e-5 m: each (L0, alpha2, g) gives one pair, the largest
    plate against the largest tube; the approaches' spread enters the pair's error; the cases run
    at both spacings give their change."""
    truth = {3.75e-4: 110.0, 4.9e-4: 76.0, 6e-4: 30.0}
    for a2, th in truth.items():
        results(tmp_path / f"p{a2}", "plate", [6e-4, 9e-4], th + d_plate, 0.0, g=(0.0,), alpha2=a2)
        results(tmp_path / f"t{a2}", "tube", [2.4e-3, 4.8e-3], th + d_tube, 0.0, g=(0.0,), alpha2=a2)
    results(tmp_path / "pf", "plate", [9e-4], 76.0 + d_plate + 0.4, 0.0, g=(0.0,), approach=(0.0,), L0=2.5e-5)
    results(tmp_path / "tf", "tube", [4.8e-3], 76.0 + d_tube - 0.6, 0.0, g=(0.0,), approach=(6e-4,), L0=2.5e-5)
    roots = sorted(str(p) for p in tmp_path.iterdir())
    files = young_table.young_table(roots, str(tmp_path / "out"))
    d = json.load(open(files["json"]))
    assert len(d["pairs"]) == 4
    for q in d["pairs"]:
        assert (q["plate"]["size_mm"], q["tube"]["size_mm"]) == (pytest.approx(0.9), pytest.approx(4.8))
        shift = (0.4 + 0.6) if q["L0"] == 2.5e-5 else 0.0
        assert q["difference"] == pytest.approx(d_plate - d_tube + shift, abs=1e-6), q
        assert q["difference_err"] >= 0.05
    sp = {(s["scene"], s["approach"]): s for s in d["spacings"]}
    assert set(sp) == {("plate", "above"), ("tube", "below")}
    assert sp[("plate", "above")]["change"] == pytest.approx(0.4, abs=1e-6)
    assert sp[("tube", "below")]["L0"] == [5e-5, 2.5e-5]
    assert sp[("tube", "below")]["change"] == pytest.approx(-0.6, abs=1e-6)
    assert len(d["limits"]) == 3 * 2 * 2                  # the 2.5e-5 cases have one size each
    assert "plate - tube" in young_table.summary_line(files)


def test_the_approaches_spread_is_the_pairs_error(tmp_path):
    rows = [{"size_mm": 4.8, "theta": 75.0, "theta_err": 0.05, "approach": "above", "steady": "steady"},
            {"size_mm": 4.8, "theta": 76.0, "theta_err": 0.04, "approach": "below", "steady": "steady"},
            {"size_mm": 2.4, "theta": 60.0, "theta_err": 0.01, "approach": "above", "steady": "transient"}]
    top = young_table.largest(rows)
    assert (top["theta"], top["theta_err"], top["size_mm"], top["steady"]) == (75.5, 0.5, 4.8, True)


def test_a_table_that_is_neither_scene_or_lacks_l0_is_named(tmp_path):
    write_csv(str(tmp_path / "results.csv"), {"case": ["a"], "status": ["DONE"], "Wp": [1.0]})
    with pytest.raises(ValueError, match="not a plate"):
        young_table.scene_rows(str(tmp_path / "results.csv"))
    write_csv(str(tmp_path / "results.csv"), {"case": ["a"], "status": ["DONE"], "R0": [1.0], "g": [0.0],
                                             "alpha2_start": [0.0], "theta": [70.0]})
    with pytest.raises(ValueError, match="no column L0, alpha2"):
        young_table.scene_rows(str(tmp_path / "results.csv"))
    case = tmp_path / "case"
    case.mkdir()
    t = {"case": ["a"], "status": ["DONE"], "W": [4.8e-3], "g": [0.0], "alpha2_start": [0.0], "L0": [5e-5],
         "alpha2": [6e-4], "theta_mean": [30.0], "theta_mean_err": [0.1], "case_dir": [str(case)]}
    write_csv(str(tmp_path / "results.csv"), t)
    with pytest.raises(ValueError, match="case a has no av"):
        young_table.scene_rows(str(tmp_path / "results.csv"))
    (case / "meta.json").write_text('{"av": 0.225}')
    assert young_table.scene_rows(str(tmp_path / "results.csv"))[0]["av"] == 0.225      # from the case's meta


def test_a_later_folder_replaces_the_same_case_and_transients_are_flagged(tmp_path):
    results(tmp_path / "a", "plate", [9e-4], 35.0, 0.0, g=(0.0,), approach=(0.0,), alpha2=6e-4)
    results(tmp_path / "b", "plate", [9e-4], 30.0, 0.0, g=(0.0,), approach=(0.0,), alpha2=6e-4)
    results(tmp_path / "t", "tube", [4.8e-3], 29.0, 0.0, g=(0.0,), approach=(0.0,), alpha2=6e-4)
    t = young_table.read_csv(str(tmp_path / "t" / "results.csv"))
    t["steady"] = ["transient"] * len(t["case"])
    write_csv(str(tmp_path / "t" / "results.csv"), t)
    files = young_table.young_table([str(tmp_path / d) for d in ("a", "b", "t")], str(tmp_path / "out"), name="y")
    d = json.load(open(files["json"]))
    assert files["csv"].endswith("y.csv")
    assert [r["theta"] for r in d["rows"] if r["scene"] == "plate"] == [30.0]
    (q,) = d["pairs"]
    assert q["plate"]["steady"] and not q["tube"]["steady"]
    assert q["difference"] == pytest.approx(1.0)
    again = young_table.young_table([files["csv"]], str(tmp_path / "out2"))      # a table read back
    assert json.load(open(again["json"]))["pairs"] == d["pairs"]


def test_each_liquid_is_its_own_pair(tmp_path):
    """Two liquids (av) at one alpha2: two pairs, neither replacing the other."""
    for av, th in ((0.9, 29.5), (0.225, 26.0)):
        results(tmp_path / f"p{av}", "plate", [9e-4], th + 0.7, 0.0, g=(0.0,), approach=(0.0,), alpha2=6e-4, av=av)
        results(tmp_path / f"t{av}", "tube", [4.8e-3], th, 0.0, g=(0.0,), approach=(0.0,), alpha2=6e-4, av=av)
    files = young_table.young_table(sorted(str(p) for p in tmp_path.iterdir()), str(tmp_path / "out"))
    d = json.load(open(files["json"]))
    assert sorted((q["av"], round(q["difference"], 6)) for q in d["pairs"]) == [(0.225, 0.7), (0.9, 0.7)]
    assert len(d["rows"]) == 4


def test_each_wall_and_core_is_its_own_pair(tmp_path):
    """The same alpha2 on two cores of one wall: two pairs, told apart by the wall column."""
    for h, th in ((0.5, 73.6), (0.8, 79.4)):
        for scene, size in (("plate", 9e-4), ("tube", 2.4e-3)):
            d = tmp_path / f"{scene}{h}"
            results(d, scene, [size], th + (0.3 if scene == "plate" else 0.0), 0.0, g=(0.0,), approach=(0.0,), alpha2=4.9e-4)
            t = young_table.read_csv(str(d / "results.csv"))
            n = len(t["case"])
            t.update({"wallbc": ["rest"] * n, "wallcore": [1.0] * n, "wallcoreh": [h] * n})
            write_csv(str(d / "results.csv"), t)
    files = young_table.young_table(sorted(str(p) for p in tmp_path.iterdir()), str(tmp_path / "out"))
    d = json.load(open(files["json"]))
    assert sorted((q["wall"], round(q["difference"], 6)) for q in d["pairs"]) == [("rest h_c 0.5", 0.3), ("rest h_c 0.8", 0.3)]
    again = young_table.young_table([files["csv"]], str(tmp_path / "out2"))
    assert json.load(open(again["json"]))["pairs"] == d["pairs"]

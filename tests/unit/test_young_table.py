"""pylib.studies.young_table: the Young table of the plate and tube sweeps, and its extrapolation
to an infinite scene, on synthetic results tables (angles theta_inf + k / size with noise-free
and noisy errors, both signs of k, sizes in either order)."""
import json
import os

import numpy as np
import pytest

from pylib.io import write_csv
from pylib.studies import young_table


def results(path, scene, sizes, theta_inf, k, g=(9.8, 0.0), approach=(0.0, 6e-4), err=0.05, rng=None):
    size, theta, theta_err, steady = young_table.SCENES[scene]
    rows = []
    for s in sizes:
        for gg in g:
            for a in approach:
                noise = rng.normal(0, err) if rng is not None else 0.0
                rows.append({"case": f"{size}-{s}_g-{gg}_a-{a}", "status": "DONE", size: s, "g": gg,
                             "alpha2_start": a, theta: theta_inf + k / (1e3 * s) + noise, theta_err: err,
                             steady: "steady"})
    rows.append({**rows[0], "case": "failed", "status": "FAILED"})
    os.makedirs(path, exist_ok=True)
    write_csv(os.path.join(path, "results.csv"), {c: [r[c] for r in rows] for c in rows[0]})


@pytest.mark.parametrize("k_plate,k_tube", [(0.8, -6.0), (-2.0, 3.0), (0.0, 0.0)])
def test_the_limits_are_the_angle_at_infinite_size(tmp_path, k_plate, k_tube):
    results(tmp_path / "plate", "plate", [9e-4, 6e-4], 76.1, k_plate)
    results(tmp_path / "tube", "tube", [2.4e-3, 4.8e-3, 3.6e-3], 76.1, k_tube)
    files = young_table.young_table(str(tmp_path / "plate"), str(tmp_path / "tube"), str(tmp_path / "out"))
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
        lim = young_table.extrapolate(young_table.scene_rows(str(root / "plate" / "results.csv"), "plate"))[0]
        misses += abs(lim["theta_inf"] - 70.0) > 3 * lim["theta_inf_err"]
    assert misses <= 1


def test_a_missing_sweep_is_named(tmp_path):
    results(tmp_path / "plate", "plate", [9e-4, 6e-4], 76.0, 1.0)
    with pytest.raises(FileNotFoundError, match="no results"):
        young_table.young_table(str(tmp_path / "plate"), str(tmp_path / "nothing"), str(tmp_path / "out"))

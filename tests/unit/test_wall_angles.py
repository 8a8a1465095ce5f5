"""pylib.studies.wall_angles: the sessile angle against alpha2 of several walls and windows, on
synthetic sweep tables (the circle's angle where there is one, else the area/base estimate;
failed cases left out; drifting rows kept and marked) and a calibration table."""
import csv

import numpy as np
import pytest

from pylib.studies import wall_angles

FIELDS = ["case", "status", "wallbc", "L0", "alpha2", "t_start", "theta", "theta_err", "theta_std",
          "theta_area", "theta_area_err", "theta_area_std", "steady", "film_fraction", "paired_fraction"]


def write_sweep(folder, rows):
    folder.mkdir()
    with open(folder / "results.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})
    return str(folder)


def test_rows_take_the_circle_or_the_area_and_mark_drifting_cases(tmp_path):
    sweep = write_sweep(tmp_path / "follow", [
        dict(case="a", status="DONE", wallbc="follow", L0=5e-5, alpha2=4e-4, t_start=0.09, theta="",
             theta_area=22.0, theta_area_err=0.1, theta_area_std=0.5, steady="transient", film_fraction=0,
             paired_fraction=0.08),
        dict(case="b", status="DONE", wallbc="follow", L0=5e-5, alpha2=3e-4, t_start=0.09, theta=108.1,
             theta_err=0.01, theta_std=0.03, theta_area=108.7, steady="steady", film_fraction=0,
             paired_fraction=0.05),
        dict(case="c", status="FAILED", wallbc="follow", alpha2=5e-4)])
    rows = wall_angles.sweep_rows(sweep)
    assert [r["alpha2"] for r in rows] == [3e-4, 4e-4]    # sorted, the failed case left out
    assert rows[0]["theta"] == 108.1 and rows[0]["circle"] == 1.0 and rows[0]["steady"] == 1.0
    assert rows[1]["theta"] == 22.0 and rows[1]["circle"] == 0.0 and rows[1]["steady"] == 0.0
    assert rows[1]["theta_err"] == 0.1 and rows[1]["wall"] == "follow" and rows[1]["sweep"] == "follow"


def test_the_table_joins_sweeps_and_calibration_tables(tmp_path):
    sweep = write_sweep(tmp_path / "s", [dict(case="a", status="DONE", wallbc="follow", L0=5e-5,
                                              alpha2=3e-4, t_start=0.03, theta=108.0, theta_err=0.01,
                                              theta_std=0.03, steady="steady", film_fraction=0,
                                              paired_fraction=0.05)])
    table = tmp_path / "theta_vs_alpha2_rest_5e5.csv"
    table.write_text("alpha2,theta,theta_err,theta_std,method_circle,theta_area,film_fraction,film_reach\n"
                     "0.0003,127.4,0.016,0.08,1,129.9,0,0\n0.0006,30.1,0.1,0.5,0,30.1,0,0\n")
    files = wall_angles.wall_angle_table([str(table), sweep], str(tmp_path / "out"), "walls")
    with open(files["csv"]) as fh:
        out = list(csv.DictReader(fh))
    assert [r["sweep"] for r in out] == ["theta_vs_alpha2_rest_5e5"] * 2 + ["s"]
    assert np.isnan(float(out[0]["steady"])) and float(out[2]["steady"]) == 1.0
    assert float(out[1]["circle"]) == 0.0 and float(out[1]["theta"]) == 30.1
    assert (tmp_path / "out" / "walls.png").exists()


def test_no_table_is_a_clear_error(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(FileNotFoundError, match="no results table"):
        wall_angles.sweep_rows(str(tmp_path / "empty"))

"""The benchmark harnesses (bench/) in their smoke modes: a few steps each, and they
write their tables.  Timings are not asserted (the machine is noisy; bench/ reports
ratios measured side by side); the tables' physics columns are."""
import csv
import os
import math
import subprocess
import sys

import pytest

from lmp_run import MPI_ENV, ROOT


def test_benchmark_smoke_writes_its_table(tmp_path):
    import os
    env = dict(os.environ, **MPI_ENV)
    subprocess.run([sys.executable, "bench/run.py", "--smoke", "--out", str(tmp_path)], cwd=ROOT,
                   check=True, env=env, capture_output=True, timeout=600)
    rows = list(csv.DictReader(open(tmp_path / "smoke_results.csv")))
    assert len(rows) == 24                                      # 12 cases x (1, 2 ranks)
    assert {r["ranks"] for r in rows} == {"1", "2"}
    assert {r["scene"] for r in rows} == {"box", "mix", "settled"}
    for r in rows:
        assert float(r["particle_steps_per_s"]) > 0 and math.isfinite(float(r["time_vs_baseline"]))
    assert {int(r["atoms"]) for r in rows if r["scene"] == "box"} == {1600}
    # every model of a scene runs on the same particles and (at equal reach) the same pairs
    for scene in ("mix", "settled"):
        rs = [r for r in rows if r["scene"] == scene]
        assert len({r["atoms"] for r in rs}) == 1 and int(rs[0]["atoms"]) > 400, scene
    base = [r for r in rows if r["model"] == "taitwater"]
    assert all(float(r["time_vs_baseline"]) == 1.0 for r in base)
    assert (tmp_path / "smoke_results.md").read_text().count("\n| ") >= 24
    # each row says which build of the plugin ran, and on which CPU (issue: speed on every CPU)
    for r in rows:
        assert r["build_target"] and r["build_target"] != "unknown", r["build_target"]
        assert r["cpu"] and r["cpu_vector"] and r["plugin"]
        assert float(r["cpu_mhz"]) > 0 or r["cpu_mhz"] == "nan"


def test_accuracy_smoke_writes_its_table(tmp_path):
    subprocess.run([sys.executable, "bench/accuracy.py", "--smoke", "--out", str(tmp_path / "runs"),
                    "--data", str(tmp_path), "--figure", str(tmp_path / "pareto.png")], cwd=ROOT,
                   check=True, capture_output=True, timeout=600)
    rows = list(csv.DictReader(open(tmp_path / "speed_accuracy.csv")))
    assert len(rows) == 9 and not any(r["error"] for r in rows)
    # a slab of liquid always has a positive surface tension and a bulk near rho0
    assert all(float(r["gamma"]) > 0 for r in rows)
    assert all(abs(float(r["rho_bulk"]) / 1000.0 - 1) < 0.05 for r in rows)
    assert float(rows[0]["gamma_rel_error"]) == 0.0
    assert (tmp_path / "pareto.png").stat().st_size > 0


def test_tube_accuracy_counts_cpu_time_not_wall_time(tmp_path):
    """bench/accuracy_tube.py charges each run its loop time x CPU share x ranks."""
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import accuracy_tube
    log = tmp_path / "log.lammps"
    log.write_text("Loop time of 10.0 on 1 procs for 5 steps with 9 atoms\n\n50.0% CPU use with 1 MPI tasks x no OpenMP threads\n"
                   "Loop time of 4.0 on 2 procs for 5 steps with 9 atoms\n\n100.0% CPU use with 2 MPI tasks x no OpenMP threads\n")
    assert accuracy_tube.cpu_seconds(str(log)) == pytest.approx(5.0 + 8.0)

"""pylib.sweep: definitions, the runner on a tiny real deck (tests/decks/sweep_box.lmp),
restarts, failures, serialisation of shared folders, collection, CLI, mpi4py mode."""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

import pytest

from lmp_run import MPI_ENV, ROOT
from pylib import cli, sweep
from pylib.io import read_csv
from synthetic import make_droplet_run

DECK = "tests/decks/sweep_box.lmp"
needs_lmp = pytest.mark.skipif(shutil.which("lmp") is None or
                               not os.path.exists(os.path.join(ROOT, "build", "capsph.so")),
                               reason="lmp or build/capsph.so missing")


def box_definition(vx=(0.0, 0.01, 0.02), **extra):
    """Cases of the box deck sharing one out folder, differing in vx (like the tube in U)."""
    return {"name": "box", "deck": DECK, "base": {"N": 10, "steps": 20}, "grid": {"vx": list(vx)},
            "share_out_across": ["vx"], "result_dir": "{out}/box_N{N}_v{vx}",
            **extra}


def kinetic_energy(run_dir):
    """A stand-in analysis: the box's final kinetic energy (written by the deck)."""
    return {"ke": float(open(os.path.join(run_dir, "ke.txt")).read())}


# ------------------------------------------------------------------- definitions
def test_grid_crossed_with_cases_over_base(tmp_path):
    d = {"name": "g", "deck": DECK, "base": {"N": 10, "steps": 5},
         "cases": [{"N": 8}, {"N": 12, "psi": 0.3}],
         "grid": {"vx": [0.0, 0.1], "kernel": ["wendland2", "cubic", "gaussian"]}}
    s = sweep.sweep_from_dict(d, root=str(tmp_path))
    assert len(s.cases) == 2 * 2 * 3
    combos = {(c.variables["N"], c.variables["vx"], c.variables["kernel"]) for c in s.cases}
    assert len(combos) == 12 and {n for n, _, _ in combos} == {8, 12}
    assert all(c.variables["steps"] == 5 for c in s.cases)
    assert [c.variables.get("psi") for c in s.cases].count(0.3) == 6
    first = s.cases[0]
    assert first.name == "N-8_vx-0.0_kernel-wendland2"        # varying variables only, in order
    assert first.out == first.variables["out"] == os.path.join(str(tmp_path), first.name)
    assert len(s.groups) == 12                                # every case its own out


def test_shared_out_and_result_dir(tmp_path):
    d = box_definition(vx=(0.0, 0.5))
    d["grid"]["N"] = [6, 8]
    s = sweep.sweep_from_dict(d, root=str(tmp_path))
    assert len(s.cases) == 4 and len(s.groups) == 2           # one out per N, shared across vx
    c = next(c for c in s.cases if c.variables["N"] == 8 and c.variables["vx"] == 0.5)
    assert c.variables["out"] == os.path.join(str(tmp_path), "N-8")
    assert c.out == os.path.join(str(tmp_path), "N-8", "box_N8_v0.5")
    assert c.name == "N-8/box_N8_v0.5"


def test_result_dir_must_tell_cases_apart(tmp_path):
    d = box_definition(result_dir="{out}/box_N{N}")
    with pytest.raises(sweep.SweepError, match="share the case"):
        sweep.sweep_from_dict(d, root=str(tmp_path))


def test_placeholders_block_running_until_set(tmp_path):
    d = box_definition(vx=(0.0,), placeholders={"N_SMALL": None})
    d["cases"] = [{"N": "N_SMALL"}]
    s = sweep.sweep_from_dict(d, root=str(tmp_path))
    assert s.unset_placeholders == ("N_SMALL",)
    with pytest.raises(sweep.SweepError, match="N_SMALL"):
        sweep.run_sweep(s, quiet=True)
    filled = sweep.sweep_from_dict(d, root=str(tmp_path), overrides={"N_SMALL": 6, "steps": 3})
    assert filled.unset_placeholders == () and filled.cases[0].variables["N"] == 6
    assert filled.cases[0].variables["steps"] == 3
    with pytest.raises(sweep.SweepError, match="varies"):
        sweep.sweep_from_dict(d, root=str(tmp_path), overrides={"vx": 1.0})


def test_missing_deck_is_refused_before_anything_runs(tmp_path):
    s = sweep.sweep_from_dict({"name": "x", "deck": "inputs/no_such_deck.in", "grid": {"U": [1, 2]}},
                              root=str(tmp_path))
    with pytest.raises(sweep.SweepError, match="no deck inputs/no_such_deck.in"):
        sweep.run_sweep(s, quiet=True)
    assert not any(os.path.exists(c.out) for c in s.cases)


def test_builtin_sweeps_load_and_are_complete(tmp_path):
    names = sweep.builtin_sweeps()
    assert {"tube_ivf_onoff", "tube_etastar", "tube_viscosity_scaling", "tube_mesh",
            "bridge_floor", "bridge_mode_map", "bridge_transfer"} <= set(names)
    for name in names:
        s = sweep.load_sweep(name, root=str(tmp_path / name))
        assert s.expected_minutes_2cores > 0, name
        assert all(os.path.exists(os.path.join(ROOT, c.deck)) for c in s.cases), name
    onoff = sweep.load_sweep("tube_ivf_onoff", root=str(tmp_path))
    assert len(onoff.cases) == 12 and len(onoff.groups) == 1
    assert {c.variables["U"] for c in onoff.cases} == {0.0002, 0.002, 0.02}
    c = onoff.cases[0]                       # the folder inputs/tube.in writes the run into
    assert c.out == os.path.join(c.variables["out"], "advancing_U0.0002_eta0.003")
    scaling = sweep.load_sweep("tube_viscosity_scaling", root=str(tmp_path),
                               overrides={"AV_013": 0.1, "AV_040": 0.3, "AV_185": 1.2})
    assert len(scaling.groups) == 3
    for case in scaling.cases:
        v = case.variables
        assert v["etastar"] == pytest.approx(0.075 * v["eta_cal"])
    assert sweep.load_sweep("tube_mesh", root=str(tmp_path)).unset_placeholders == ()


def test_dry_run_lists_command_lines(tmp_path, capsys):
    path = tmp_path / "box.json"
    path.write_text(json.dumps(box_definition()))
    assert cli.main(["sweep", str(path), "--dry-run", "--nprocs", "2", "--root", str(tmp_path / "r")]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("sweep box: 3 cases in 1 group(s)")
    assert len(out) == 4 and "[pending first]" in out[1]
    assert f"mpirun -np 2" in out[2] and f"-in {DECK}" in out[2] and "-var vx 0.01" in out[2]
    assert not (tmp_path / "r").exists()


def test_summary_keys_that_repeat_a_variable():
    row = {"case": "c", "U": 0.02, "direction": "advancing"}
    sweep.add_summary(row, {"U": 0.02, "direction": "receding", "theta_mean": 61.0}, "tube")
    assert row == {"case": "c", "U": 0.02, "direction": "advancing", "tube.direction": "receding",
                   "theta_mean": 61.0}


# ------------------------------------------------------------------- scheduling
def cases_of_groups(sizes):
    """Cases named A1, A2, ... with out folder = the group letter."""
    return [sweep.Case(f"{g}{k}", DECK, {"out": g}, f"{g}/{k}")
            for g, n in sizes.items() for k in range(1, n + 1)]


@needs_lmp
def test_prepare_writes_the_shared_file_once_then_all_cases_run_together(tmp_path):
    """With "prepare", each group first runs its preparation alone (it writes the shared
    file and stops); no case then writes the shared file again, and a rerun skips it."""
    s = sweep.sweep_from_dict(box_definition(prepare={"stop_after_equil": "yes"}), root=str(tmp_path))
    summary = sweep.run_sweep(s, jobs=2, quiet=True)
    assert len(summary.done) == 3
    out = s.cases[0].variables["out"]
    assert os.path.exists(os.path.join(out, "prepare", "DONE"))
    assert os.path.exists(os.path.join(out, "equil.txt"))
    for c in s.cases:
        assert "equilibrated once" not in open(c.path("stdout.txt")).read()
    assert sweep.prepare_groups(s, s.cases, set(), 2, "lmp", None, True) == {s.cases[0].group}


def test_may_start_serialises_a_group_until_one_case_finished():
    a1, a2, b1 = cases_of_groups({"A": 2, "B": 1})
    assert sweep.may_start(a2, [], set()) and sweep.may_start(b1, [a1], set())
    assert not sweep.may_start(a2, [a1], set())
    assert sweep.may_start(a2, [a1], {"A"})


def test_mpi_rounds_run_group_leaders_first():
    cases = cases_of_groups({"A": 3, "B": 1, "C": 2})
    leaders, second_round = sweep.mpi_rounds(cases, finished_groups={"C"}, size=2)
    assert [c.name for c in leaders] == ["A1", "B1"]         # C has a finished case already
    shares = second_round({"A", "B", "C"})
    assert sorted(c.name for share in shares for c in share) == ["A2", "A3", "C1", "C2"]
    assert [len(share) for share in shares] == [2, 2]
    shares = second_round({"B", "C"})                        # A's first case failed
    a_ranks = {k for k, share in enumerate(shares) for c in share if c.group == "A"}
    assert len(a_ranks) == 1                                 # the rest of A stays on one rank


# ------------------------------------------------------------------- running
def done_record(case):
    return json.load(open(case.path("DONE")))


@needs_lmp
def test_runs_all_then_skips_and_serialises_the_shared_folder(tmp_path):
    s = sweep.sweep_from_dict(box_definition(), root=str(tmp_path))
    summary = sweep.run_sweep(s, jobs=2, quiet=True)
    assert len(summary.done) == 3 and not summary.failed, [r.error for r in summary.failed]
    records = [done_record(c) for c in s.cases]
    assert all(r["returncode"] == 0 and r["wall_time"] > 0 for r in records)
    for case in s.cases:                                   # the deck wrote where result_dir says
        assert os.path.exists(case.path("ke.txt")) and os.path.exists(case.path("log.lammps"))
        assert "Total wall time" in open(case.path("stdout.txt")).read()
    first, rest = records[0], records[1:]                  # the group's first case ran alone
    assert all(r["started"] >= first["finished"] for r in rest)
    assert os.path.exists(os.path.join(s.cases[0].variables["out"], "equil.txt"))

    t0 = time.time()
    again = sweep.run_sweep(sweep.sweep_from_dict(box_definition(), root=str(tmp_path)), quiet=True)
    assert len(again.skipped) == 3 and not again.done and time.time() - t0 < 2.0
    assert [done_record(c) for c in s.cases] == records    # untouched

    changed = sweep.sweep_from_dict(box_definition(), root=str(tmp_path), overrides={"steps": 10})
    with pytest.raises(sweep.SweepError, match="other variables"):
        sweep.run_sweep(changed, quiet=True)


@needs_lmp
def test_failing_case_is_reported_and_others_finish(tmp_path):
    d = box_definition(vx=(0.0, 0.01))
    d["cases"] = [{"kernel": "wendland2"}, {"kernel": "bogus"}]
    s = sweep.sweep_from_dict(d, root=str(tmp_path))
    summary = sweep.run_sweep(s, jobs=2, quiet=True)
    assert len(summary.done) == 2 and len(summary.failed) == 2
    for result in summary.failed:
        assert result.case.variables["kernel"] == "bogus"
        assert result.error.startswith("ERROR") and "bogus" in result.error
        record = json.load(open(result.case.path("FAILED")))
        assert record["status"] == "failed" and record["error"] == result.error
        assert not os.path.exists(result.case.path("DONE"))
    assert "FAILED" in summary.failed[0].line() and "2 failed" in summary.line()

    rows = {r["case"]: r for r in read_table(tmp_path / "results.csv")}
    assert len(rows) == 4
    assert {r["status"] for r in rows.values()} == {"DONE", "FAILED"}
    assert all("bogus" in r["error"] for r in rows.values() if r["status"] == "FAILED")

    rerun = sweep.run_sweep(s, jobs=2, retries=1, quiet=True)   # failed ones run again
    assert len(rerun.skipped) == 2 and len(rerun.failed) == 2
    assert all(r.attempts == 2 for r in rerun.failed)


def read_table(path):
    import csv
    with open(path) as fh:
        return list(csv.DictReader(fh))


@needs_lmp
def test_collect_builds_one_row_per_case(tmp_path):
    s = sweep.sweep_from_dict(box_definition(vx=(0.0, 0.01)), root=str(tmp_path))
    s.analysis = kinetic_energy
    sweep.run_sweep(s, jobs=2, quiet=True, collect_results=False)
    rows = sweep.collect(s)
    assert [r["case"] for r in rows] == [c.name for c in s.cases]
    assert all(r["status"] == "DONE" for r in rows)
    # the deck's kinetic energy is m0 N^2 vx^2 / 2 (unchanged by 20 steps of a uniform flow)
    m0 = 1000.0 * 2.5e-5 ** 2
    for row in rows:
        assert row["ke"] == pytest.approx(0.5 * m0 * 100 * row["vx"] ** 2, rel=1e-6, abs=1e-20)
    table = read_csv(str(tmp_path / "results.csv"))
    assert list(table["vx"]) == [0.0, 0.01] and "ke" in table
    assert json.load(open(tmp_path / "results.json"))["rows"][1]["case"] == rows[1]["case"]


def test_collect_runs_the_cli_analysis_of_each_case(tmp_path):
    """The 'droplet' analysis of pylib.cli on synthetic droplet folders marked DONE."""
    d = {"name": "drops", "deck": "inputs/droplet.in", "grid": {"gamma_true": [0.2, 0.3]},
         "analysis": "droplet"}
    s = sweep.sweep_from_dict(d, root=str(tmp_path))
    for case in s.cases:
        os.makedirs(case.out)
        make_droplet_run(pathlib.Path(case.out), gamma=case.variables["gamma_true"])
        sweep.write_status(case, {"status": "done", "wall_time": 1.0,
                                  "variables": case.lammps_variables()})
    missing = str(tmp_path / "missing")
    s.cases.append(sweep.Case("missing", d["deck"], {"gamma_true": 0.4, "out": missing}, missing))
    rows = sweep.collect(s)
    assert len(rows) == 3 and rows[2]["status"] == "PENDING" and "gamma_err" not in rows[2]
    for row in rows[:2]:
        assert row["status"] == "DONE" and row["gamma"] == pytest.approx(row["gamma_true"], rel=0.02)
        assert os.path.exists(os.path.join(row["case_dir"], "analysis", "droplet_summary.json"))
    cached = os.path.getmtime(sweep.analysis_cache_path(s.cases[0]))
    sweep.collect(s)                                         # re-collect reuses the summaries
    assert os.path.getmtime(sweep.analysis_cache_path(s.cases[0])) == cached
    table = read_csv(str(tmp_path / "results.csv"))
    assert table["gamma"][:2] == pytest.approx([0.2, 0.3], rel=0.02)


def test_analysis_dump_names_the_file_the_analysis_reads(tmp_path):
    """analysis_dump: each case's analysis reads that file of its folder (the tube's equil.dump
    of a stop_after_equil sweep), and a re-collect with another file is not served from the
    cache of the first."""
    d = {"name": "drops", "deck": "inputs/droplet.in", "grid": {"gamma_true": [0.2]},
         "analysis": "droplet", "analysis_dump": "other.dump"}
    s = sweep.sweep_from_dict(d, root=str(tmp_path))
    assert s.analysis_dump == "other.dump"
    case = s.cases[0]
    os.makedirs(case.out)
    make_droplet_run(pathlib.Path(case.out), gamma=0.2)
    os.rename(os.path.join(case.out, "droplet.dump"), os.path.join(case.out, "other.dump"))
    sweep.write_status(case, {"status": "done", "wall_time": 1.0, "variables": case.lammps_variables()})
    row = sweep.collect(s)[0]
    assert row["gamma"] == pytest.approx(0.2, rel=0.02), row
    s.analysis_dump = None                     # the scene's own dump: not there, so an error row
    assert "no dump" in sweep.collect(s)[0]["analysis_error"]


@needs_lmp
def test_cli_runs_and_collects(tmp_path, capsys):
    path = tmp_path / "box.json"
    path.write_text(json.dumps(box_definition(vx=(0.0, 0.01))))
    root = str(tmp_path / "r")
    assert cli.main(["sweep", str(path), "--root", root, "--jobs", "2", "--quiet",
                     "--set", "N=8"]) == 0
    out = capsys.readouterr().out
    assert "2 cases: 2 done, 0 skipped, 0 failed" in out
    assert os.path.exists(os.path.join(root, "box_N8_v0.01", "DONE"))
    assert cli.main(["sweep", str(path), "--root", root, "--collect-only", "--set", "N=8"]) == 0
    assert len(read_table(os.path.join(root, "results.csv"))) == 2


@needs_lmp
@pytest.mark.skipif(shutil.which("mpirun") is None, reason="mpirun missing")
def test_mpi4py_mode_runs_two_cases_on_two_ranks(tmp_path):
    pytest.importorskip("mpi4py")
    pytest.importorskip("lammps")
    path = tmp_path / "box.json"
    d = box_definition(vx=(0.0, 0.01))
    d.pop("share_out_across")
    d["result_dir"] = "{out}/box_N{N}_v{vx}"
    path.write_text(json.dumps(d))
    root = str(tmp_path / "r")
    p = subprocess.run(["mpirun", "-np", "2", sys.executable, "-m", "pylib", "sweep", str(path),
                        "--mode", "mpi4py", "--root", root], cwd=ROOT, capture_output=True,
                       text=True, timeout=120, env={**os.environ, **MPI_ENV})
    assert p.returncode == 0, p.stdout + p.stderr
    assert "2 done, 0 skipped, 0 failed" in p.stdout
    s = sweep.sweep_from_dict(d, root=root)
    assert len(s.groups) == 2
    # each rank reports its case; mpirun forwards the ranks' lines through one pipe, where a
    # loaded machine can splice them, so look for each rank's tag, not at line starts
    out = p.stdout + p.stderr
    assert all(f"[rank {k}]" in out for k in (0, 1)), out
    for case in s.cases:
        assert done_record(case)["status"] == "done"
        assert os.path.exists(case.path("ke.txt"))


def test_analysis_params_and_the_old_analysis_args(tmp_path):
    """analysis_params are keyword parameters of the measurement; the older command-line
    list is converted, with a DeprecationWarning that prints the new form; a parameter the
    measurement lacks is refused when the definition is loaded."""
    d = {"name": "t", "deck": "inputs/sessile.in", "grid": {"alpha2": [1e-4, 2e-4]}, "analysis": "sessile"}
    s = sweep.sweep_from_dict({**d, "analysis_params": {"t_start": 0.005}}, root=str(tmp_path))
    assert s.analysis_params == {"t_start": 0.005}
    with pytest.warns(DeprecationWarning, match='"analysis_params": {"t_start": 0.005}'):
        old = sweep.sweep_from_dict({**d, "analysis_args": ["--t-start", "0.005"]}, root=str(tmp_path))
    assert old.analysis_params == {"t_start": 0.005}
    with pytest.raises(sweep.SweepError, match="not parameters of sessile"):
        sweep.sweep_from_dict({**d, "analysis_params": {"window": 3}}, root=str(tmp_path))
    with pytest.raises(sweep.SweepError, match="not options"):
        sweep.sweep_from_dict({**d, "analysis_args": ["--no-such-option"]}, root=str(tmp_path))
    for name in sweep.builtin_sweeps():                  # the built-ins use the new form
        text = open(sweep.definition_path(name)).read()
        assert "analysis_args" not in text, name

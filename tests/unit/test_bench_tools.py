"""The bench's bookkeeping (bench/run.py, bench/compare_loops.py) without LAMMPS: which build a
plugin is, which CPU runs it, and how two runs' final states are compared."""
import importlib.util
import os
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "bench"))     # bench/run.py imports its sibling tables.py


def bench_module(name):
    """bench/<name>.py under a name of its own (bench/ is scripts, not a package)."""
    spec = importlib.util.spec_from_file_location(f"capsph_bench_{name}", os.path.join(ROOT, "bench", f"{name}.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


compare_loops = bench_module("compare_loops")
bench_run = bench_module("run")


def test_build_target_is_read_beside_the_plugin(tmp_path):
    plugin = tmp_path / "capsph.so"
    plugin.write_bytes(b"")
    assert bench_run.build_target(str(plugin)) == "unknown"     # an old build: no record
    (tmp_path / "capsph_target.txt").write_text("x86-64-v3\n")
    assert bench_run.build_target(str(plugin)) == "x86-64-v3"
    (tmp_path / "capsph_target.txt").write_text("\n")
    assert bench_run.build_target(str(plugin)) == "generic"


def test_plugins_are_labelled_and_checked(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    (a / "capsph.so").write_bytes(b"")
    (b / "capsph.so").write_bytes(b"")
    (b / "capsph_target.txt").write_text("native\n")
    got = bench_run.parse_plugins([f"old={a / 'capsph.so'}", str(b / "capsph.so")])
    assert got == [("old", str(a / "capsph.so")), ("native", str(b / "capsph.so"))]
    with pytest.raises(SystemExit, match="no plugin"):
        bench_run.parse_plugins([f"x={tmp_path / 'missing.so'}"])
    with pytest.raises(SystemExit, match="labels must differ"):
        bench_run.parse_plugins([f"x={a / 'capsph.so'}", f"x={b / 'capsph.so'}"])


def test_cpu_description_names_the_vector_extension():
    cpu = bench_run.cpu_description()
    assert cpu["cpu"] and cpu["cores"] >= 1
    assert cpu["cpu_vector"] in ("avx512f", "avx2", "avx", "sse4_2", "sse2", "unknown")


def write_dump(path, rows):
    header = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n" \
             "ITEM: ATOMS id type x y z vx vy vz\n".format(len(rows))
    with open(path, "w") as fh:
        fh.write(header)
        for r in rows:
            fh.write(" ".join(f"{v:.17g}" for v in r) + "\n")


def test_compare_reports_identity_and_the_largest_differences(tmp_path):
    rng = np.random.default_rng(3)
    L0 = 2.5e-5
    rows = np.column_stack([np.arange(1, 51), np.ones(50), rng.uniform(0, 1e-3, (50, 3)),
                            rng.normal(0, 1e-2, (50, 3))])
    write_dump(tmp_path / "a.txt", rows)
    write_dump(tmp_path / "b.txt", rows)
    same = compare_loops.compare(str(tmp_path / "a.txt"), str(tmp_path / "b.txt"), L0)
    assert same["identical"] and same["dx_L0"] == 0.0 and same["dv"] == 0.0 and same["atoms"] == 50
    moved = rows.copy()
    moved[7, 3] += 3e-3 * L0          # one particle's y by 3e-3 L0
    moved[20, 6] -= 2e-9              # one velocity by 2e-9 m/s
    write_dump(tmp_path / "c.txt", moved)
    diff = compare_loops.compare(str(tmp_path / "a.txt"), str(tmp_path / "c.txt"), L0)
    assert not diff["identical"]
    assert diff["dx_L0"] == pytest.approx(3e-3, rel=1e-6)
    assert diff["dv"] == pytest.approx(2e-9, rel=1e-6)
    other = rows.copy()
    other[0, 0] = 99                  # not the same particles
    write_dump(tmp_path / "d.txt", other)
    with pytest.raises(ValueError, match="different particles"):
        compare_loops.compare(str(tmp_path / "a.txt"), str(tmp_path / "d.txt"), L0)

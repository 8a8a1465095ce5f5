"""python -m pylib: sub-commands on synthetic run folders; numbers in the written files."""
import json
import subprocess
import sys

import numpy as np
import pytest

from pylib import cli, io

L0 = 2.5e-5
META = {"scene": "droplet", "L0": L0, "h": 3 * L0, "rho0": 1000.0, "c": 3.0, "B": 1285.7,
        "dt": 1e-6, "liquid_types": [1], "solid_types": [], "alpha1": 5.42e-4, "alpha2": 0.0,
        "etastar": 0.0, "eta": None, "gamma": None, "side": 2.6e-3}


def make_droplet_run(tmp_path, gamma=0.3, R=25 * L0, columns=None):
    """meta.json + droplet.dump: a lattice disc at bulk pressure gamma / R, 5 frames."""
    io.write_meta(str(tmp_path), META)
    k = np.arange(-30, 31) * L0
    X, Y = np.meshgrid(k, k)
    xy = np.column_stack([X.ravel(), Y.ravel()])
    xy = xy[np.hypot(*xy.T) <= R]
    n = len(xy)
    frames = [{"step": s, "pos": np.column_stack([xy, np.zeros(n)]), "vel": np.zeros((n, 3)),
               "c_rho": np.full(n, 1000.0), "v_P": np.full(n, gamma / R)} for s in range(0, 500, 100)]
    kw = {} if columns is None else {"columns": columns}
    io.write_dump(str(tmp_path / "droplet.dump"), frames, (-1e-3, -1e-3, -L0 / 2), (1e-3, 1e-3, L0 / 2),
                  boundary="ff ff pp", **kw)
    return tmp_path


def test_droplet_subcommand_writes_gamma(tmp_path, capsys):
    run = make_droplet_run(tmp_path)
    assert cli.main(["droplet", str(run), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("droplet: gamma = ")
    summary = json.load(open(run / "analysis" / "droplet_summary.json"))
    assert summary["gamma"] == pytest.approx(0.3, rel=0.02)
    assert (run / "analysis" / "droplet_profile.png").stat().st_size > 0


def test_missing_column_is_a_clean_error(tmp_path, capsys):
    run = make_droplet_run(tmp_path, columns=("id", "type", "x", "y", "z", "vx", "vy", "vz", "c_rho"))
    assert cli.main(["droplet", str(run), "--quiet", "--out", str(tmp_path / "o")]) == 2
    assert "lacks column(s) v_P" in capsys.readouterr().err


def test_module_entry_point_prints_the_summary(tmp_path):
    run = make_droplet_run(tmp_path, gamma=0.25)
    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-m", "pylib", "droplet", str(run), "--quiet"],
                         capture_output=True, text=True, cwd=str(root))
    assert out.returncode == 0, out.stderr
    gamma = float(out.stdout.split("gamma = ")[1].split()[0])
    assert gamma == pytest.approx(0.25, rel=0.02)
    helptext = subprocess.run([sys.executable, "-m", "pylib", "--help"], capture_output=True,
                              text=True, cwd=str(root)).stdout
    assert all(s in helptext for s in ("droplet", "poiseuille", "channel", "sessile", "tube", "bridge"))

"""python -m pylib: sub-commands on synthetic run folders; numbers in the written files."""
import json
import subprocess
import sys

import pytest

from lmp_run import ROOT
from pylib import cli
from synthetic import make_droplet_run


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
    out = subprocess.run([sys.executable, "-m", "pylib", "droplet", str(run), "--quiet"],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    gamma = float(out.stdout.split("gamma = ")[1].split()[0])
    assert gamma == pytest.approx(0.25, rel=0.02)
    helptext = subprocess.run([sys.executable, "-m", "pylib", "--help"], capture_output=True,
                              text=True, cwd=ROOT).stdout
    assert all(s in helptext for s in ("droplet", "poiseuille", "channel", "sessile", "tube", "bridge"))


def test_a_measurements_runtime_warning_is_passed_on_and_the_command_ends(tmp_path, monkeypatch):
    """A warning other than a DumpWarning raised inside the measurement is re-emitted once, and
    the sub-command returns (re-emitting it inside the recording block looped for ever)."""
    import warnings
    from pylib.measure import droplet

    original = droplet.DropletProfile._conclude

    def noisy(self):
        warnings.warn("a numerical warning from the analysis", RuntimeWarning)
        return original(self)
    monkeypatch.setattr(droplet.DropletProfile, "_conclude", noisy)
    run = make_droplet_run(tmp_path)
    with pytest.warns(RuntimeWarning, match="numerical warning") as record:
        assert cli.main(["droplet", str(run), "--quiet"]) == 0
    assert sum("numerical warning" in str(w.message) for w in record) == 1

"""Damaged files in the analysis command line (issue 14, item 4): each gives one line on
stderr and exit status 2 - or, for a dump cut inside its last frame, a warning that names
the frame, the analysis of the whole frames and a note in the summary file.  The damaged
files are made in tmp_path from a small synthetic droplet run (8 frames)."""
import json
import os

import pytest

from pylib import cli, io
from synthetic import L0, droplet_frames, make_droplet_run


@pytest.fixture
def run(tmp_path):
    return make_droplet_run(tmp_path, frames=droplet_frames(gamma=0.3, R=12 * L0, nframes=8))


def dump_text(run):
    return (run / "droplet.dump").read_text()


def write_dump(run, text):
    (run / "droplet.dump").write_bytes(text if isinstance(text, bytes) else text.encode())


def analyse(run, capsys):
    """Exit status, stdout and the stderr lines of 'python -m pylib droplet RUN'."""
    status = cli.main(["droplet", str(run), "--quiet"])
    out, err = capsys.readouterr()
    return status, out, [line for line in err.splitlines() if line.strip()]


def one_error(run, capsys, *words):
    status, out, err = analyse(run, capsys)
    assert status == 2 and len(err) == 1 and err[0].startswith("error: "), err
    assert all(w in err[0] for w in words), err[0]
    assert "Traceback" not in out
    return err[0]


@pytest.mark.parametrize("content,words", [
    ("", ("empty dump",)),
    (b"\x89\x00garbage\xff" * 300, ("not a LAMMPS text dump",)),
    ("hello\nworld\n" * 50, ("not a LAMMPS text dump",)),
])
def test_empty_or_garbage_dump(run, capsys, content, words):
    write_dump(run, content)
    one_error(run, capsys, "droplet.dump", *words)


def test_dump_cut_in_its_first_frame_or_header(run, capsys):
    text = dump_text(run)
    first = len(text) // 8
    write_dump(run, text[: first // 2])
    one_error(run, capsys, "not one whole frame")
    write_dump(run, text[:150])
    one_error(run, capsys, "cut inside the header")


@pytest.mark.parametrize("where", ["mid_frame", "mid_last_line", "in_next_header"])
def test_dump_cut_in_its_last_frame_is_read_without_it(run, capsys, where):
    """The incomplete last frame is named in a warning and in the summary JSON; the seven
    whole frames are analysed (exit 0, gamma as from the intact dump)."""
    assert analyse(run, capsys)[0] == 0
    intact = json.load(open(run / "analysis" / "droplet_summary.json"))
    text = dump_text(run)
    frames = text.split("ITEM: TIMESTEP")
    last = "ITEM: TIMESTEP" + frames[-1]
    kept = text[: len(text) - len(last)]
    cut = {"mid_frame": kept + last[: len(last) // 2], "mid_last_line": text[:-7],
           "in_next_header": text + "ITEM: TIMESTEP\n8"}[where]
    write_dump(run, cut)
    status, out, err = analyse(run, capsys)
    assert status == 0, err
    assert len(err) == 1 and err[0].startswith("warning: ") and "incomplete" in err[0]
    whole = 8 if where == "in_next_header" else 7
    assert f"{whole} whole frames read" in err[0]
    if where != "in_next_header":
        assert "step 700" in err[0]
    summary = json.load(open(run / "analysis" / "droplet_summary.json"))
    assert summary["n_frames"] == whole and "incomplete" in summary["dump_note"]
    assert summary["gamma"] == pytest.approx(intact["gamma"], rel=1e-12)
    assert out.startswith("droplet: gamma = ")


def test_unreadable_numbers_name_the_frame(run, capsys):
    lines = dump_text(run).split("\n")
    n = int(lines[3])
    lines[2 * (n + 9) + 9 + 4] = "5 1 abc def 0 0 0 0 1000 1"
    write_dump(run, "\n".join(lines))
    one_error(run, capsys, "frame 2 is unreadable")


@pytest.mark.parametrize("column", [2, 3, 5])
def test_nan_coordinates_or_velocities_name_the_frame_and_particle(run, capsys, column):
    lines = dump_text(run).split("\n")
    n = int(lines[3])
    row = 3 * (n + 9) + 9 + 16                        # frame 3, the 17th particle
    parts = lines[row].split()
    parts[column] = "nan"
    lines[row] = " ".join(parts)
    write_dump(run, "\n".join(lines))
    what = "coordinates" if column < 5 else "velocities"
    one_error(run, capsys, "frame 3 (step 300)", f"particle id {parts[0]}", f"non-finite {what}")


@pytest.mark.parametrize("content,words", [
    ('{"L0": 2.5e-5, "liquid_types": [1', ("meta.json", "not valid JSON", "line 1")),
    ("", ("meta.json", "empty")),
    ("[1, 2]", ("meta.json", "not a JSON object")),
])
def test_malformed_meta_json(run, capsys, content, words):
    (run / "meta.json").write_text(content)
    one_error(run, capsys, *words)


def test_meta_value_of_the_wrong_kind(run, capsys):
    meta = json.load(open(run / "meta.json"))
    meta["liquid_types"] = "water"
    (run / "meta.json").write_text(json.dumps(meta))
    one_error(run, capsys, "liquid_types", "not a list of particle types")


def test_missing_meta_json_or_dump(run, capsys):
    os.remove(run / "droplet.dump")
    one_error(run, capsys, "no dump")
    os.remove(run / "meta.json")
    write_dump(run, "x")
    assert cli.main(["droplet", str(run), "--quiet"]) == 2


def test_not_converged_result_writes_its_files_then_exits_2(tmp_path, capsys):
    frames = droplet_frames(gamma=0.3, R=12 * L0, nframes=8)
    for k, fr in enumerate(frames):
        fr["v_P"] = fr["v_P"] * (1 + 0.2 * k)          # a bulk pressure still rising
    run = make_droplet_run(tmp_path, frames=frames)
    status, out, err = analyse(run, capsys)
    assert status == 2 and len(err) == 1 and "not converged" in err[0] and "run longer" in err[0]
    assert "(NOT converged)" in out and "wrote" in out
    assert json.load(open(run / "analysis" / "droplet_summary.json"))["gamma_converged"] is False


def test_the_library_raises_the_same_errors(run):
    """What the command line reports is a pylib.io exception of the library (no exit codes)."""
    from pylib.measure import analyse as measure
    write_dump(run, "")
    with pytest.raises(io.DamagedFileError, match="empty dump"):
        measure("droplet", str(run))
    (run / "meta.json").write_text("{")
    with pytest.raises(io.DamagedFileError):
        io.read_meta(str(run))


def test_table_sub_commands_report_a_damaged_run_in_one_line(tmp_path, capsys):
    """tube-table reads the equilibration dump and each run's: an empty one is one line, exit 2."""
    (tmp_path / "equil.dump").write_text("")
    run = tmp_path / "advancing_U0.02_eta0.003"
    run.mkdir()
    (run / "tube.dump").write_text("ITEM: TIMESTEP\n")
    io.write_meta(str(tmp_path), {"L0": L0})
    assert cli.main(["tube-table", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "equil.dump" in err[0] and "empty dump" in err[0]

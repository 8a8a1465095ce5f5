"""pylib.measure.droplet on synthetic dumps: gamma = dP R (Eq. 4.3), roundness, profiles, errors."""
import math
import os

import numpy as np
import pytest

from pylib import io, report
from pylib.measure import droplet

L0 = 2.5e-5
COLS = ("id", "type", "x", "y", "z", "vx", "vy", "vz", "c_rho", "v_P", "v_Ptot")
META = {"scene": "droplet", "L0": L0, "h": 3 * L0, "rho0": 1000.0, "c": 3.0, "B": 1285.7,
        "dt": 1e-6, "liquid_types": [1], "solid_types": [], "alpha1": 5.42e-4, "alpha2": 0.0,
        "etastar": 0.0, "eta": None, "gamma": None, "side": 2.6e-3}


def make_run(tmp_path, frames, meta=META, columns=COLS):
    """A synthetic run folder: meta.json + droplet.dump in the LAMMPS custom-dump format."""
    io.write_meta(str(tmp_path), meta)
    path = str(tmp_path / "droplet.dump")
    io.write_dump(path, frames, lo=(-2e-3, -2e-3, -L0 / 2), hi=(2e-3, 2e-3, L0 / 2),
                  boundary="ff ff pp", columns=columns)
    return path


def lattice_disc(R, centre=(1e-4, -5e-5)):
    k = np.arange(-int(R / L0) - 1, int(R / L0) + 2) * L0
    X, Y = np.meshgrid(k, k)
    p = np.column_stack([X.ravel(), Y.ravel()])
    return p[np.hypot(*p.T) <= R] + centre


def drop_frame(step, xy, P_bulk, R, P_scale=1.0):
    r = np.hypot(*(xy - xy.mean(axis=0)).T)
    surface = r > R - 3 * L0
    P = np.where(surface, -200.0, P_bulk)        # a boundary-deficient rim, bulk at P_bulk
    rho = np.where(surface, 950.0, 1000.0)
    n = len(xy)
    return {"step": step, "pos": np.column_stack([xy, np.zeros(n)]), "vel": np.zeros((n, 3)),
            "c_rho": rho, "v_P": P, "v_Ptot": P_scale * P}


def test_gamma_from_young_laplace_roundness_and_profile(tmp_path):
    R, gamma = 30 * L0, 0.28
    xy = lattice_disc(R)
    frames = [drop_frame(s, xy, gamma / R, R, P_scale=2.0) for s in (0, 100, 200, 300, 400)]
    a = droplet.DropletProfile(make_run(tmp_path, frames), f_bulk=0.5).run()
    res = a.results
    assert res.R[-1] == pytest.approx(R, rel=0.01)                  # outermost particle centres
    assert res.summary["gamma"] == pytest.approx(gamma, rel=0.02)    # Eq. 4.3
    assert res.summary["gamma_converged"]
    assert res.roundness[-1] == pytest.approx(1.0, abs=0.02)
    assert res.rho_bulk[-1] == pytest.approx(1000.0, rel=1e-6)
    assert np.allclose(res.time, [0, 1e-4, 2e-4, 3e-4, 4e-4])       # step * dt from meta
    # the radial profile shows the bulk pressure inside and the rim outside
    r = res.profile_r
    assert np.nanmean(res.profile_P[-1][r < 0.5 * R]) == pytest.approx(gamma / R, rel=1e-6)
    assert np.nanmean(res.profile_rho[-1][(r > R - 2 * L0) & (r < R)]) == pytest.approx(950.0, rel=1e-3)
    # a named total-pressure column is used when asked
    b = droplet.DropletProfile(a.dump_path, pressure_column="v_Ptot").run()
    assert b.results.summary["gamma"] == pytest.approx(2 * gamma, rel=0.02)
    # a Universe built by io.universe works the same as the dump path
    c = droplet.DropletProfile(io.universe(a.dump_path)).run(start=2)
    assert len(c.results.gamma) == 3 and c.results.gamma[-1] == pytest.approx(res.gamma[-1], rel=1e-9)
    files = report.write(a, str(tmp_path / "out"))
    assert all(os.path.getsize(f) > 0 for f in files.values())
    assert "gamma" in report.summary_line(a)


def test_roundness_of_a_square_is_sqrt2():
    k = np.arange(52) * L0
    X, Y = np.meshgrid(k, k)
    sq = np.column_stack([X.ravel(), Y.ravel()])
    assert droplet.roundness(sq) == pytest.approx(math.sqrt(2), rel=1e-3)
    assert droplet.roundness(lattice_disc(40 * L0)) == pytest.approx(1.0, abs=0.02)


def test_not_converged_raises(tmp_path):
    R = 30 * L0
    xy = lattice_disc(R)
    frames = [drop_frame(s, xy, P, R) for s, P in zip(range(0, 500, 100), (300, 330, 360, 400, 450))]
    a = droplet.DropletProfile(make_run(tmp_path, frames), n_last=4, rtol=0.05).run()
    assert not a.results.summary["gamma_converged"]
    with pytest.raises(io.NotConvergedError):
        a.converged("gamma")
    mean, err = a.converged("gamma", n_last=1, rtol=0.05)            # one frame: trivially settled
    assert mean == pytest.approx(450 * R, rel=0.02)


def test_missing_column_and_empty_selection(tmp_path):
    R = 20 * L0
    frames = [drop_frame(0, lattice_disc(R), 100.0, R)]
    path = make_run(tmp_path, frames, columns=COLS[:-2])            # no v_P, no v_Ptot
    with pytest.raises(io.MissingColumnError, match="v_P"):
        droplet.DropletProfile(path)
    path = make_run(tmp_path, frames, meta=dict(META, liquid_types=[7]))
    with pytest.raises(io.EmptySelectionError):
        droplet.DropletProfile(path).run()


def test_kirkwood_buff_slab():
    # a slab with two interfaces: tangential pressure deficit (P_N - P_T) of 5e4 Pa over a
    # 2.8 um skin at each interface -> gamma = 0.14 N/m per interface
    Ly, skin, dP = 2e-3, 2.8e-6, 5e4
    y = np.linspace(0, Ly, 200001)
    PN = 800.0
    PT = np.where((np.abs(y - 0.5e-3) < skin / 2) | (np.abs(y - 1.5e-3) < skin / 2), PN - dP, PN)
    pxx, pyy = PT.mean(), PN
    assert droplet.kirkwood_buff_gamma(pxx, pyy, Ly) == pytest.approx(dP * skin, rel=1e-3)

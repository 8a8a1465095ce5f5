"""pylib.measure.poiseuille and pylib.measure.channel on synthetic velocity fields of known viscosity and slip."""
import math
import os

import numpy as np
import pytest

from pylib import io, report
from pylib.measure import channel, poiseuille

L0 = 2.5e-5
BASE = {"L0": L0, "h": 3 * L0, "rho0": 1000.0, "c": 3.0, "B": 1285.7, "dt": 1e-6,
        "liquid_types": [1], "solid_types": [2], "alpha1": 5.42e-4, "alpha2": 4e-4,
        "etastar": 0.0, "eta": 0.04, "gamma": 0.28}


def make_run(tmp_path, meta, frames, lo, hi):
    """A synthetic run folder: meta.json + <scene>.dump in the LAMMPS custom-dump format."""
    io.write_meta(str(tmp_path), meta)
    path = str(tmp_path / f"{meta['scene']}.dump")
    io.write_dump(path, frames, lo, hi)
    return path


def channel_particles(n_across, n_along, across_axis):
    """Liquid rows at (k + 1/2) L0 from the lower wall surface (z = 0), plus 3 wall rows each side."""
    a = (np.arange(-3, n_across + 3) + 0.5) * L0
    b = np.arange(n_along) * L0
    A, Bq = np.meshgrid(a, b)
    A, Bq = A.ravel(), Bq.ravel()
    types = np.where((A > 0) & (A < n_across * L0), 1, 2)
    pos = np.zeros((A.size, 3))
    pos[:, across_axis] = A
    pos[:, 1 - across_axis] = Bq
    return pos, types


def flow_frames(pos, types, across, comp, u_of_z, steps, noise, sign=1.0, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    for s in steps:
        v = np.zeros_like(pos)
        liq = types == 1
        v[liq, comp] = sign * (u_of_z(pos[liq, across]) + rng.normal(0, noise, liq.sum()))
        out.append({"step": s, "pos": pos, "vel": v, "type": types,
                    "c_rho": np.full(len(pos), 1000.0), "v_P": np.zeros(len(pos))})
    return out


def test_poiseuille_viscosity_from_mean_velocity_and_curvature(tmp_path):
    eta, g, n = 0.04, 200.0, 40
    W = n * L0
    G = 1000.0 * g
    slip = 0.0

    def u(z):
        return G / (2 * eta) * z * (W - z) + slip

    pos, types = channel_particles(n, 20, across_axis=1)
    frames = flow_frames(pos, types, 1, 0, u, range(0, 8000, 1000), noise=0.02 * u(W / 2))
    meta = dict(BASE, scene="poiseuille", y_wall_lo=0.0, y_wall_hi=W, g=g)
    path = make_run(tmp_path, meta, frames, (0, -4 * L0, -L0 / 2), (20 * L0, W + 4 * L0, L0 / 2))
    a = poiseuille.PoiseuilleViscosity(path, t_start=2e-3, nbins=20).run()
    s = a.results.summary
    assert s["n_frames"] == 6                                       # t = 2..7 ms
    assert s["eta_mean"] == pytest.approx(eta, rel=0.01)             # Eq. 4.2
    assert s["eta_curv"] == pytest.approx(eta, rel=0.02)
    assert abs(s["slip_lo"]) < 0.01 * u(W / 2) and abs(s["slip_hi"]) < 0.01 * u(W / 2)
    assert s["rms_analytic_rel"] < 0.01 and s["steady"]
    assert np.nanmax(np.abs(a.results.u - a.results.u_fit)) < 0.02 * u(W / 2)
    files = report.write(a, str(tmp_path / "out"))
    assert all(os.path.getsize(f) > 0 for f in files.values())


def test_poiseuille_slip_lowers_eq42_viscosity_not_curvature(tmp_path):
    eta, g, n = 0.04, 200.0, 40
    W, G = n * L0, 1000.0 * 200.0
    umax = G / (8 * eta) * W ** 2
    slip = 0.2 * umax
    pos, types = channel_particles(n, 10, across_axis=1)
    frames = flow_frames(pos, types, 1, 0, lambda z: G / (2 * eta) * z * (W - z) + slip,
                         range(0, 5000, 1000), noise=0.0)
    meta = dict(BASE, scene="poiseuille", y_wall_lo=0.0, y_wall_hi=W, g=g)
    path = make_run(tmp_path, meta, frames, (0, -4 * L0, -L0 / 2), (10 * L0, W + 4 * L0, L0 / 2))
    s = poiseuille.PoiseuilleViscosity(path, nbins=20).run().results.summary
    assert s["slip_lo"] == pytest.approx(slip, rel=0.01) and s["slip_hi"] == pytest.approx(slip, rel=0.01)
    assert s["eta_curv"] == pytest.approx(eta, rel=0.01)
    v_mean = 2 / 3 * umax + slip
    assert s["eta_mean"] == pytest.approx(G * (W / 2) ** 2 / (3 * v_mean), rel=0.01)


def test_poiseuille_unsteady_flow_is_flagged(tmp_path):
    n, W = 20, 20 * L0
    pos, types = channel_particles(n, 5, across_axis=1)
    frames = []
    for k, s in enumerate(range(0, 6000, 1000)):      # the flow is still accelerating
        frames += flow_frames(pos, types, 1, 0, lambda z, k=k: (1 + k) * 1e3 * z * (W - z), [s], 0.0)
    meta = dict(BASE, scene="poiseuille", y_wall_lo=0.0, y_wall_hi=W, g=10.0)
    path = make_run(tmp_path, meta, frames, (0, -4 * L0, -L0 / 2), (5 * L0, W + 4 * L0, L0 / 2))
    a = poiseuille.PoiseuilleViscosity(path, nbins=10).run()
    assert not a.results.summary["steady"]
    with pytest.raises(io.NotConvergedError):
        a.steady_mean_velocity()


def test_poiseuille_needs_velocities(tmp_path):
    meta = dict(BASE, scene="poiseuille", y_wall_lo=0.0, y_wall_hi=1e-3, g=10.0)
    io.write_meta(str(tmp_path), meta)
    path = str(tmp_path / "poiseuille.dump")
    io.write_dump(path, [{"step": 0, "pos": np.zeros((3, 3))}], (0, 0, 0), (1, 1, 1),
                  columns=("id", "type", "x", "y", "z", "c_rho", "v_P"))
    with pytest.raises(io.MissingColumnError, match="vx"):
        poiseuille.PoiseuilleViscosity(path)


def test_shear_wave_decay_gives_nu():
    Ly, nu, A0 = 1e-3, 4e-5, 1e-3
    k = 2 * math.pi / Ly
    y = (np.arange(400) + 0.5) * Ly / 400
    t = np.linspace(0, 2e-3, 15)
    rng = np.random.default_rng(1)
    amps = [poiseuille.shear_wave_amplitude(y, A0 * math.exp(-nu * k * k * ti) * np.sin(k * y + 0.3)
                                            + rng.normal(0, 1e-6, y.size), Ly) for ti in t]
    assert amps[0] == pytest.approx(A0, rel=1e-3)
    fit = poiseuille.shear_wave_viscosity(t, amps, k)
    assert fit["nu"] == pytest.approx(nu, rel=0.01)
    assert fit["A0"] == pytest.approx(A0, rel=0.01)


@pytest.mark.parametrize("Ls", [0.0, 3 * L0])
def test_channel_apparent_slip_length(tmp_path, Ls):
    eta, g, n = 0.04, 9.8e2, 48
    W, G = n * L0, 1000.0 * 9.8e2

    def u(x):   # a parabola that vanishes Ls beyond each wall surface
        return G / (2 * eta) * (x + Ls) * (W + Ls - x)

    pos, types = channel_particles(n, 10, across_axis=0)
    frames = flow_frames(pos, types, 0, 1, u, range(0, 5000, 1000), noise=0.01 * u(W / 2), sign=-1.0)
    meta = dict(BASE, scene="channel", x_wall_lo=0.0, x_wall_hi=W, g=9.8e2)
    path = make_run(tmp_path, meta, frames, (-4 * L0, 0, -L0 / 2), (W + 4 * L0, 10 * L0, L0 / 2))
    a = channel.ChannelProfile(path, nbins=24).run()
    s = a.results.summary
    assert s["Ls"] == pytest.approx(Ls, abs=0.3 * L0)
    assert abs(s["Ls_lo"] - Ls) < 4 * s["sigma_Ls_lo"] + 0.1 * L0
    assert 0 < s["sigma_Ls"] < 0.5 * L0
    assert s["Ls_eta_meta"] == pytest.approx(Ls, abs=0.1 * L0)
    assert s["eta_curv"] == pytest.approx(eta, rel=0.03)
    if Ls == 0.0:
        assert s["rms_noslip_rel"] < 0.01
    else:   # the no-slip parabola misses the slipping profile by about the slip velocity
        assert s["rms_noslip_rel"] > 0.05
        assert s["slip_lo"] == pytest.approx(u(0.0), rel=0.1)
    files = report.write(a, str(tmp_path / "out"))
    assert all(os.path.getsize(f) > 0 for f in files.values())

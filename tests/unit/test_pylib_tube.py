"""pylib.measure.tube: synthetic menisci of known angle in a tube, a moving meniscus, Ca, histogram."""
import math
import os

import numpy as np
import pytest

from pylib import io, report
from pylib.measure import tube
from pylib.report.tube import plot_dynamic_angle_histogram

L0 = 2.5e-5
NCOL = 54                      # 1.35 mm inner width
XL, XR = 0.0, NCOL * L0        # inner wall surfaces


def meta(**kw):
    m = {"scene": "tube", "L0": L0, "h": 3 * L0, "rho0": 1000.0, "c": 3.0, "B": 1285.7,
         "dt": 1e-6, "liquid_types": [1], "solid_types": [2, 3], "alpha1": 5.42e-4,
         "alpha2": 5.69e-4, "etastar": 0.003, "eta": 0.04, "gamma": 0.28,
         "x_wall_left": XL, "x_wall_right": XR, "substrate_type": 3, "U": 1e-2,
         "direction": "advancing", "skip_layers": 3}
    m.update(kw)
    return m


def circle_of(theta, y_wall):
    """Centre (x, y) and radius of the meniscus circle meeting both walls at ``theta`` (deg)
    with the contact line at ``y_wall``; None for a flat meniscus."""
    W = XR - XL
    c = math.cos(math.radians(theta))
    if abs(c) < 1e-9:
        return None
    R = W / (2 * abs(c))
    return 0.5 * (XL + XR), y_wall + math.copysign(math.sqrt(R ** 2 - (W / 2) ** 2), c), R


def column(theta, y_wall, noise=0.05, seed=0, depth=30, random_phase=False):
    """A jittered square lattice filling the liquid below the meniscus, ``depth`` rows deep
    (area L0^2 per particle: the surface is ~L0/2 beyond the outer centres); with
    ``random_phase`` the lattice is shifted by a random fraction of a spacing in x and y."""
    rng = np.random.default_rng(seed)
    dx, dy = rng.uniform(-0.5, 0.5, 2) * L0 if random_phase else (0.0, 0.0)
    xs = XL + (np.arange(-1, NCOL + 1) + 0.5) * L0 + dx
    xs = xs[(xs > XL) & (xs < XR)]
    ys = y_wall + (np.arange(-depth, 60) + 0.5) * L0 + dy
    X, Y = (a.ravel() for a in np.meshgrid(xs, ys))
    circ = circle_of(theta, y_wall)
    if circ is None:
        keep = Y <= y_wall
    else:
        xc, yc, R = circ
        d = np.hypot(X - xc, Y - yc)
        keep = (d >= R) & (Y < yc) if theta < 90 else (d <= R) | (Y < yc)
    keep &= Y > y_wall - depth * L0
    pts = np.column_stack([X[keep], Y[keep]])
    return pts + rng.normal(0, noise * L0, pts.shape)


def walls(y_top):
    """Three wall columns outside each wall surface and a 3-row substrate below the liquid."""
    ys = np.arange(-40, int(y_top / L0) + 20) * L0
    w = [(XL - (k + 0.5) * L0, y) for k in range(3) for y in ys]
    w += [(XR + (k + 0.5) * L0, y) for k in range(3) for y in ys]
    return np.array(w)


def make_run(tmp_path, liquids, steps_per_frame=1000, **kw):
    """meta.json + tube.dump (LAMMPS custom-dump text), one frame per liquid configuration."""
    io.write_meta(str(tmp_path), meta(**kw))
    w = walls(2e-3)
    frames = []
    for k, liq in enumerate(liquids):
        sub = np.array([(XL + (i + 0.5) * L0, liq[:, 1].min() - (j + 1) * L0)
                        for i in range(NCOL) for j in range(3)])
        xy = np.vstack([liq, w, sub])
        n = len(xy)
        vel = np.zeros((n, 3))
        vel[: len(liq), 1] = 1e-2
        frames.append({"step": steps_per_frame * k, "pos": np.column_stack([xy, np.zeros(n)]), "vel": vel,
                       "type": np.r_[np.ones(len(liq)), 2 * np.ones(len(w)), 3 * np.ones(len(sub))],
                       "c_rho": np.full(n, 1000.0), "v_P": np.zeros(n)})
    path = str(tmp_path / "tube.dump")
    io.write_dump(path, frames, (XL - 4 * L0, -1.5e-3, -L0 / 2), (XR + 4 * L0, 3e-3, L0 / 2))
    return path


@pytest.mark.parametrize("theta", [30.0, 60.0, 90.0, 110.0, 140.0])
def test_meniscus_angle_within_2_degrees(tmp_path, theta):
    a = tube.TubeMeniscus(make_run(tmp_path, [column(theta, 1e-3)])).run()
    r = a.results
    assert r.method[0] == "circle"
    assert r.theta_left[0] == pytest.approx(theta, abs=2.0)
    assert r.theta_right[0] == pytest.approx(theta, abs=2.0)
    assert r.theta_mean[0] == pytest.approx(theta, abs=2.0)
    assert r.h_cl[0] == pytest.approx(1e-3, abs=1.0 * L0)         # contact-line height
    if abs(theta - 90) <= 20:                  # the degree-2 polynomial, for flat-ish menisci
        assert r.theta_left_poly[0] == pytest.approx(theta, abs=2.0)


@pytest.mark.parametrize("theta", [15.0, 20.0, 30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 165.0])
@pytest.mark.parametrize("noise", [0.0, 0.2])
def test_meniscus_angle_unbiased_over_lattice_phases_down_to_low_angles(theta, noise):
    """16 menisci on lattices of random phase (and jitter): the mean angle within 1 deg of
    the true one down to 15 deg and up to 165 deg.  One frame scatters by the lattice: a
    meniscus flat over many columns sits anywhere within one spacing of its top particles,
    so in a 54-spacing tube a frame's angle has a standard deviation of 1-2 deg (below 2.5;
    the time averages of the tube analyses average it out)."""
    err = []
    for seed in range(16):
        liq = column(theta, 1e-3, noise=noise, seed=1000 + seed, random_phase=True)
        a = tube.meniscus(liq, L0 * L0, XL, XR, L0)
        assert a["method"] == "circle"
        err.append(a["theta_mean"] - theta)
    assert abs(np.mean(err)) < 1.0, err
    assert np.std(err) < 2.5, err


def test_polynomial_meniscus_angle_and_fallback():
    # a parabolic meniscus: the degree-2 fit is exact, angles from its slope at the walls
    x = np.linspace(XL + 3 * L0, XR - 3 * L0, 40)
    c = 0.4 / (XR - XL)                            # y = c (x - xm)^2, wetting (concave)
    xm = 0.5 * (XL + XR)
    out = tube.meniscus_angles(np.column_stack([x, 1e-3 + c * (x - xm) ** 2]), XL, XR, L0)
    slope = 2 * c * (XR - xm)                      # |dy/dx| at the walls
    expected = 90 - math.degrees(math.atan(slope))
    assert out["theta_left_poly"] == pytest.approx(expected, abs=0.05)
    assert out["theta_right_poly"] == pytest.approx(expected, abs=0.05)
    # a narrow bump no circle can place on both walls: the polynomial takes over
    bump = np.column_stack([x, 1e-3 + np.sqrt(np.maximum((8 * L0) ** 2 - (x - xm) ** 2, 0.0))])
    out = tube.meniscus_angles(bump[np.abs(x - xm) < 8 * L0], XL, XR, L0)
    assert out["method"] == "poly" and out["theta_left"] == out["theta_left_poly"]


def test_moving_meniscus_gives_contact_line_speed_and_ca(tmp_path):
    v, dt_frame = 5e-3, 1e-2                      # 5 mm/s, a frame every 10 ms: 2 L0 per frame
    heights = [0.8e-3 + v * k * dt_frame for k in range(8)]
    liquids = [column(60.0, h, seed=k) for k, h in enumerate(heights)]
    a = tube.TubeMeniscus(make_run(tmp_path, liquids, steps_per_frame=10000), theta_s=58.0,
                          window=5).run()
    r = a.results
    assert np.allclose(r.time, dt_frame * np.arange(8))
    assert np.allclose(r.v_t, v, rtol=0.05)                          # lattice noise ~0.1 L0 per frame
    assert np.allclose(r.Ca, 0.04 * r.v_t / 0.28, rtol=1e-12)         # Ca = eta v_t / gamma
    assert np.allclose(r.theta_mean, 60.0, atol=2.0)
    expected = abs(math.cos(math.radians(60.0)) - math.cos(math.radians(58.0)))
    assert np.allclose(r.cos_diff, expected, atol=0.03)
    assert r.summary["v_t"] == pytest.approx(v, rel=0.02)
    assert np.allclose(np.diff(r.substrate_y) / dt_frame, v, rtol=0.05)   # the substrate follows
    files = report.write(a, str(tmp_path / "out"))
    assert all(os.path.getsize(f) > 0 for f in files.values())
    assert {"meniscus", "summary", "angles_png", "velocity_png", "histogram_png"} <= set(files)
    assert "tube (advancing)" in report.summary_line(a)


def test_contact_line_speed_smooths_noise():
    rng = np.random.default_rng(2)
    t = np.sort(rng.uniform(0, 1e-2, 60))           # uneven frame times
    h = 1e-3 + 2e-3 * t + rng.normal(0, 2e-7, t.size)
    assert np.nanmedian(tube.contact_line_speed(t, h, window=2)) == pytest.approx(2e-3, rel=0.3)
    v = tube.contact_line_speed(t, h, window=15)
    assert np.all(np.abs(v - 2e-3) < 0.2 * 2e-3)


def test_dynamic_angle_histogram_and_fit(tmp_path):
    rng = np.random.default_rng(7)
    A, B, ts = 1.5, 0.53, 70.0
    ca = 10 ** rng.uniform(-5, -1.5, 2000)
    td = np.degrees(np.arccos(math.cos(math.radians(ts)) - A * ca ** B * 10 ** rng.normal(0, 0.04, ca.size)))
    H, xe, ye, fit = tube.dynamic_angle_histogram(ca, td, ts)
    assert H.max() == pytest.approx(1.0) and H.min() >= 0.0
    assert xe[0] == pytest.approx(-5, abs=0.01) and xe[-1] == pytest.approx(-1.5, abs=0.01)
    assert fit.B == pytest.approx(B, abs=0.02) and fit.A == pytest.approx(A, rel=0.1)
    path = plot_dynamic_angle_histogram(str(tmp_path / "h.png"), ca, td, ts, form="seebergh_berg")
    assert os.path.getsize(path) > 0


@pytest.mark.parametrize("skip", [2.0, 5.0, 7.0])
def test_skip_layers_option_overrides_the_runs_and_keeps_a_circle_right(tmp_path, skip):
    """``skip_layers`` (--skip-layers) overrides meta.json's 3: on a circular meniscus every
    choice reads the same angle (on a real one the spread over 2-7 is the method's
    uncertainty, docs/calibration.md "Young's angle")."""
    a = tube.TubeMeniscus(make_run(tmp_path, [column(60.0, 1e-3)]), skip_layers=skip).run()
    assert a.skip_layers == skip
    assert a.results.theta_mean[0] == pytest.approx(60.0, abs=2.0)
    with pytest.raises(ValueError, match="skip_layers"):
        tube.TubeMeniscus(make_run(tmp_path, [column(60.0, 1e-3)]), skip_layers=-1)


@pytest.mark.parametrize("theta", [60.0, 110.0])
def test_a_column_that_left_its_walls_is_flagged_not_measured_silently(tmp_path, theta):
    """A column 5 spacings off both walls (a non-wetting liquid that left them) gets
    steady = 'detached' and a note in the summary line; the same column on its walls does not."""
    on = column(theta, 1e-3)
    off = on[(on[:, 0] > XL + 5 * L0) & (on[:, 0] < XR - 5 * L0)]
    a = tube.TubeMeniscus(make_run(tmp_path / "on", [on, on]), t_start=0.0).run()
    assert a.results.summary["n_detached"] == 0 and a.results.summary["steady"] != "detached"
    assert a.results.wall_gap_left[0] == pytest.approx(0.5, abs=0.2)
    b = tube.TubeMeniscus(make_run(tmp_path / "off", [off, off]), t_start=0.0).run()
    s = b.results.summary
    assert s["n_detached"] == 2 and s["steady"] == "detached"
    assert "DETACHED" in report.summary_line(b) and "left the wall" in report.summary_line(b)

"""pylib.measure.tube over a window of frames: the blocked error of the dynamic angle, the
steadiness verdict (a relaxing angle is a transient, a fluctuating one is steady) and the
liquid's noise floor (rms and median speed about the column's mean, the column against the
substrate), on synthetic menisci of known angle and velocities of known spread."""
import math

import numpy as np
import pytest

from pylib import io
from pylib.measure import tube
from test_pylib_tube import L0, XL, XR, column, meta, walls


def run_of(tmp_path, angles, heights, v_liquid, v_sub, noise_v=0.0, seed=0):
    """A dump of one frame per (angle, height), 1 ms apart: liquid velocities v_liquid (vertical) plus a
    Gaussian noise of rms ``noise_v`` per component, the substrate moving at v_sub."""
    io.write_meta(str(tmp_path), meta())
    rng = np.random.default_rng(seed)
    w = walls(2e-3)
    liquids = [column(th, h, seed=seed + k, random_phase=True) for k, (th, h) in enumerate(zip(angles, heights))]
    nmax = max(len(liq) for liq in liquids)
    frames = []
    for k, liq in enumerate(liquids):
        sub = np.array([(XL + (i + 0.5) * L0, liq[:, 1].min() - (j + 1) * L0)
                        for i in range(int((XR - XL) / L0)) for j in range(3)])
        # a dump keeps its atom count and each id its type (the reader takes the types of the
        # first frame): the frames with fewer liquid particles put the rest in a small cluster
        # outside the tube, which the column's largest cluster leaves out
        pad = np.column_stack([np.full(nmax - len(liq), XL - 3.5 * L0), np.linspace(-1e-3, -0.5e-3, nmax - len(liq))])
        xy = np.vstack([liq, pad, w, sub])
        n = len(xy)
        vel = np.zeros((n, 3))
        nl = len(liq)
        vel[:nl, 1] = v_liquid
        vel[:nl, :2] += rng.normal(0.0, noise_v, (nl, 2))
        vel[n - len(sub):, 1] = v_sub
        frames.append({"step": 1000 * k, "pos": np.column_stack([xy, np.zeros(n)]), "vel": vel,
                       "type": np.r_[np.ones(nmax), 2 * np.ones(len(w)), 3 * np.ones(len(sub))],
                       "c_rho": np.full(n, 1000.0), "v_P": np.zeros(n)})
    path = str(tmp_path / "tube.dump")
    io.write_dump(path, frames, (XL - 4 * L0, -1.5e-3, -L0 / 2), (XR + 4 * L0, 3e-3, L0 / 2))
    return path


@pytest.mark.parametrize("noise_deg", [0.3, 1.0])
def test_fluctuating_angle_is_steady_with_its_error(tmp_path, noise_deg):
    rng = np.random.default_rng(3)
    n = 24
    angles = 60.0 + rng.normal(0.0, noise_deg, n)
    a = tube.TubeMeniscus(run_of(tmp_path, angles, [1e-3] * n, 0.0, 0.0), t_start=0.0).run()
    s = a.results.summary
    assert s["steady"] == "steady"
    assert s["theta_mean"] == pytest.approx(60.0, abs=max(4 * s["theta_mean_err"], 0.3))
    # independent frames: the blocked error is the plain one within a factor ~2
    plain = s["theta_mean_std"] / math.sqrt(s["n_frames"])
    assert 0.4 * plain < s["theta_mean_err"] < 2.5 * plain


def test_relaxing_angle_is_a_transient(tmp_path):
    n = 24
    t = np.arange(n)
    angles = 60.0 + 12.0 * np.exp(-t / 20.0)           # still 4-6 deg from its plateau
    a = tube.TubeMeniscus(run_of(tmp_path, angles, [1e-3] * n, 0.0, 0.0), t_start=0.0).run()
    s = a.results.summary
    assert s["steady"] == "transient"
    assert s["theta_drift"] < -2.0


@pytest.mark.parametrize("noise_v", [1e-3, 5e-3])
def test_noise_floor_of_the_liquid_and_column_against_substrate(tmp_path, noise_v):
    n = 6
    a = tube.TubeMeniscus(run_of(tmp_path, [60.0] * n, [1e-3] * n, 0.021, 0.02, noise_v=noise_v),
                          t_start=0.0).run()
    s = a.results.summary
    # the rms of a 2D Gaussian of per-component spread s is s sqrt(2); the median s sqrt(2 ln 2)
    assert s["noise_rms"] == pytest.approx(noise_v * math.sqrt(2.0), rel=0.05)
    assert s["noise_median"] == pytest.approx(noise_v * math.sqrt(2.0 * math.log(2.0)), rel=0.08)
    assert s["column_minus_substrate"] == pytest.approx(0.001, abs=0.2 * noise_v)
    assert s["Ca_noise"] == pytest.approx(0.04 * s["noise_rms"] / 0.28, rel=1e-9)

"""pylib.core.fit: recovery of known power laws (Eq. 2.9, Seebergh-Berg) and lines from noisy data."""
import math

import numpy as np
import pytest

from pylib.core import fit


def test_power_law_recovers_A_B_and_errors_are_honest():
    rng = np.random.default_rng(3)
    A, B = 1.8, 0.53
    ca = 10 ** rng.uniform(-6, -1, 400)
    y = A * ca ** B * 10 ** rng.normal(0, 0.05, ca.size)   # 0.05 dex scatter
    f = fit.fit_power_law(ca, y)
    assert f.B == pytest.approx(B, abs=0.02)
    assert f.A == pytest.approx(A, rel=0.1)
    assert abs(f.B - B) < 4 * f.sigma_B and abs(f.A - A) < 4 * f.sigma_A
    assert f.rms_log10 == pytest.approx(0.05, rel=0.15)


def test_dynamic_angle_eq29_and_seebergh_berg_from_angles():
    # synthetic advancing angles: cos(ts) - cos(td) = A Ca^B, ts = 70 deg
    rng = np.random.default_rng(4)
    A, B, ts = 1.2, 0.41, 70.0
    ca = 10 ** rng.uniform(-5, -2, 300)
    diff = A * ca ** B * (1 + rng.normal(0, 0.03, ca.size))
    td = np.degrees(np.arccos(math.cos(math.radians(ts)) - diff))
    f = fit.fit_dynamic_angle(ca, td, ts)
    assert f.B == pytest.approx(B, abs=0.02) and f.A == pytest.approx(A, rel=0.08)
    sb = fit.fit_dynamic_angle(-ca, td, ts, form="seebergh_berg")   # signed Ca is fine
    assert sb.B == pytest.approx(B, abs=0.02)
    assert sb.A == pytest.approx(A / (1 + math.cos(math.radians(ts))), rel=0.08)


def test_power_law_drops_nonpositive_points():
    ca = np.array([1e-5, 1e-4, 1e-3, 1e-2, 0.0, 1e-3])
    y = 2.0 * ca ** 0.5
    y[-1] = 0.0
    f = fit.fit_power_law(ca, y)
    assert f.n == 4 and f.n_dropped == 2
    assert f.B == pytest.approx(0.5, abs=1e-9) and f.A == pytest.approx(2.0, rel=1e-9)


def test_linear_fit_gamma_vs_alpha1():
    rng = np.random.default_rng(5)
    alpha1 = np.linspace(0.1e-4, 5.5e-4, 7)               # Table 4.1 range, J
    slope, icpt = 520.0, 0.002                             # N/m per J
    gamma = slope * alpha1 + icpt + rng.normal(0, 0.004, alpha1.size)
    f = fit.fit_linear(alpha1, gamma)
    assert f.slope == pytest.approx(slope, rel=0.05)
    assert abs(f.slope - slope) < 4 * f.sigma_slope
    assert abs(f.intercept - icpt) < 4 * f.sigma_intercept
    assert f.r2 > 0.99
    w = fit.fit_linear(alpha1, gamma, sigma=np.full(alpha1.size, 0.004))
    assert w.sigma_slope == pytest.approx(0.004 / math.sqrt(((alpha1 - alpha1.mean()) ** 2).sum()), rel=1e-6)

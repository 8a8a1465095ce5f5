"""The analytic results of the validation (pylib.core.theory) and the damped-oscillation fit
(pylib.core.damped) on synthetic signals with known answers."""
import math

import numpy as np
import pytest
from scipy import optimize, special

from pylib.core import damped, theory


# -- the oscillating drop -------------------------------------------------------------------
def test_rayleigh_and_weak_damping_formulas():
    # omega^2 = n (n^2 - 1) gamma / (rho R^3): 6 gamma / (rho R^3) for n = 2
    assert theory.rayleigh_omega(2, 0.28, 1000.0, 1e-3) == pytest.approx(math.sqrt(6 * 0.28 / 1e-6))
    assert theory.rayleigh_omega(3, 0.28, 1000.0, 1e-3) == pytest.approx(math.sqrt(24 * 0.28 / 1e-6))
    assert theory.weak_damping_rate(2, 4e-5, 1e-3) == pytest.approx(4 * 4e-5 / 1e-6)
    w = theory.rayleigh_omega(2, 0.28, 1000.0, 1e-3)
    assert theory.implied_gamma(w, 2, 1000.0, 1e-3) == pytest.approx(0.28)


def _det_independent(s, n, gamma, rho, R, mu):
    """The 2x2 boundary-condition determinant, dimensional, written afresh: u = grad phi +
    curl(psi z), phi = A r^n cos(n th), psi = B I_n(k r) sin(n th), k^2 = s rho / mu,
    p = -rho s phi; zero shear stress and normal stress = -gamma (n^2-1) zeta / R^2 at r = R,
    with s zeta = u_r."""
    k = np.sqrt(s * rho / mu + 0j)
    x = k * R
    I, Ip = special.iv(n, x), special.ivp(n, x)
    Ipp = special.ivp(n, x, 2)
    # shear: A and B coefficients of sigma_rtheta / mu
    sA = -2 * n * (n - 1) * R ** (n - 2)
    sB = -k * k * Ipp + k * Ip / R - n * n * I / R ** 2
    # normal stress times s
    du_A, du_B = n * (n - 1) * R ** (n - 2), n * (k * Ip / R - I / R ** 2)
    ur_A, ur_B = n * R ** (n - 1), n * I / R
    nA = rho * s * s * R ** n + 2 * mu * s * du_A + gamma * (n * n - 1) / R ** 2 * ur_A
    nB = 2 * mu * s * du_B + gamma * (n * n - 1) / R ** 2 * ur_B
    return sA * nB - sB * nA


@pytest.mark.parametrize("nu", [1e-6, 2e-5, 4e-5, 1e-4])
def test_exact_mode_is_a_root_of_an_independently_written_determinant(nu):
    gamma, rho, R = 0.28, 1000.0, 1e-3
    m = theory.drop_mode(2, gamma, rho, R, nu)
    s = complex(-m["beta"], m["omega"])
    scale = abs(_det_independent(s * 1.01, 2, gamma, rho, R, rho * nu))
    assert abs(_det_independent(s, 2, gamma, rho, R, rho * nu)) < 1e-6 * scale


def test_exact_mode_tends_to_rayleigh_and_lamb_for_small_viscosity():
    gamma, rho, R = 0.28, 1000.0, 1e-3
    prev = None
    for nu in (1e-7, 1e-8, 1e-9):
        m = theory.drop_mode(2, gamma, rho, R, nu)
        assert m["omega"] == pytest.approx(m["omega0"], rel=5e-3)
        err = abs(m["beta"] / m["beta_weak"] - 1)
        if prev is not None:
            assert err < prev                           # the boundary-layer correction shrinks
        prev = err
    assert prev < 0.02
    # at the liquid's Oh ~ 0.08 both fall below the weak-damping limits (boundary layer)
    m = theory.drop_mode(2, gamma, rho, R, 4e-5)
    assert m["omega"] < m["omega0"] and m["beta"] < m["beta_weak"]
    assert 0.05 < m["Oh"] < 0.1


def test_kick_response_inviscid_limit_and_late_normal_mode():
    gamma, rho, R, V0 = 0.28, 1000.0, 1e-3, 0.1
    w0 = theory.rayleigh_omega(2, gamma, rho, R)
    t = np.linspace(1e-5, 4 * 2 * math.pi / w0, 200)
    a = theory.drop_kick_response(t, 2, gamma, rho, R, 1e-9, V0)
    assert np.max(np.abs(a - V0 / w0 * np.sin(w0 * t))) < 1e-3 * V0 / w0
    nu = 4e-5
    m = theory.drop_mode(2, gamma, rho, R, nu)
    t = np.linspace(2e-3, 15e-3, 300)
    fit = damped.fit_damped_oscillation(t, theory.drop_kick_response(t, 2, gamma, rho, R, nu, V0))
    assert fit.omega == pytest.approx(m["omega"], rel=2e-3)
    assert fit.beta == pytest.approx(m["beta"], rel=2e-2)


def test_drop_mode_refuses_n_below_2():
    with pytest.raises(ValueError, match="n = 1"):
        theory.drop_mode(1, 0.28, 1000.0, 1e-3, 4e-5)


# -- the damped-oscillation fit ---------------------------------------------------------------
@pytest.mark.parametrize("omega", [300.0, 1300.0, 4000.0])
@pytest.mark.parametrize("damping", [0.0, 0.05, 0.15])      # beta / omega (the drop: ~0.13)
@pytest.mark.parametrize("noise", [0.0, 0.01, 0.05])
def test_fit_recovers_frequency_and_decay_within_its_error_bars(omega, damping, noise):
    beta = damping * omega
    rng = np.random.default_rng(int(omega + 100 * damping + 1000 * noise))
    periods = 3.0
    t = np.linspace(0, periods * 2 * math.pi / omega, 300)
    a = damped.damped_cosine(t, 1.0, beta, omega, 0.7, 0.02) + noise * rng.normal(size=t.size)
    f = damped.fit_damped_oscillation(t, a)
    if noise == 0:
        assert f.omega == pytest.approx(omega, rel=1e-6) and f.beta == pytest.approx(beta, abs=1e-4 * omega)
        return
    assert abs(f.omega - omega) < 4 * f.sigma_omega
    assert abs(f.beta - beta) < 4 * f.sigma_beta
    assert f.sigma_omega < 0.05 * omega


def test_fit_errors_grow_with_correlated_noise():
    """Noise correlated over ~10 samples: the error bars widen by sqrt(2 tau) and still hold."""
    rng = np.random.default_rng(3)
    omega, beta = 1300.0, 150.0
    t = np.linspace(0, 0.015, 300)
    hits = 0
    for _ in range(20):
        white = rng.normal(size=t.size + 30)
        red = np.convolve(white, np.ones(10) / math.sqrt(10), mode="valid")[:t.size]
        a = damped.damped_cosine(t, 1.0, beta, omega, 0.0, 0.0) + 0.02 * red
        f = damped.fit_damped_oscillation(t, a)
        assert f.inefficiency > 3
        hits += abs(f.omega - omega) < 2 * f.sigma_omega
    assert hits >= 16                               # ~95% coverage expected for 2 sigma


def test_a_monotonic_decay_is_not_an_oscillation():
    t = np.linspace(0, 0.01, 200)
    with pytest.raises(ValueError, match="does not oscillate"):
        damped.fit_damped_oscillation(t, np.exp(-t / 0.003))
    assert damped.oscillation_guess(t, np.exp(-t / 0.003)) is None
    with pytest.raises(ValueError, match="at least 8"):
        damped.fit_damped_oscillation(t[:5], np.sin(t[:5]))


# -- capillary rise ---------------------------------------------------------------------------
def test_jurin_and_washburn():
    gamma, theta, rho, g, w, eta = 0.28, 60.0, 1000.0, 100.0, 5e-4, 0.04
    h_eq = theory.jurin_height(gamma, theta, rho, g, w)
    assert h_eq == pytest.approx(2 * 0.28 * 0.5 / (1000 * 100 * 5e-4))
    assert theory.washburn_rate(h_eq, gamma, theta, rho, g, w, eta) == pytest.approx(0, abs=1e-12)
    # slip raises the mobility by (1 + 6 b / w)
    assert theory.slot_mobility(w, 1e-4) / theory.slot_mobility(w) == pytest.approx(1 + 6e-4 / w)
    tau = theory.washburn_tau(eta, h_eq, rho, g, w)
    t = np.linspace(0, 3 * tau, 50)
    h = theory.washburn_curve(t, 0.1 * h_eq, gamma, theta, rho, g, w, eta)
    # the closed form t(h) inverts the integrated curve
    assert theory.washburn_time(h[1:], 0.1 * h_eq, h_eq, tau) == pytest.approx(t[1:], rel=1e-5)
    assert np.all(np.diff(h) > 0) and h[-1] < h_eq
    # without gravity, h^2 - h0^2 = 2 m (2 gamma cos / w) t / eta (Washburn)
    drive = 2 * gamma * 0.5 / w
    t_early = np.linspace(0, 1e-3 * tau, 5)
    h_e = theory.washburn_curve(t_early, 0.1 * h_eq, gamma, theta, rho, 1e-9, w, eta)
    pred = np.sqrt((0.1 * h_eq) ** 2 + 2 * theory.slot_mobility(w) * drive * t_early / eta)
    assert h_e == pytest.approx(pred, rel=1e-3)
    # with the inertia term the late approach is the same equilibrium
    hi = theory.washburn_curve(np.linspace(0, 20 * tau, 400), 0.1 * h_eq, gamma, theta, rho, g, w, eta,
                               inertia=True)
    assert hi[-1] == pytest.approx(h_eq, rel=1e-3)

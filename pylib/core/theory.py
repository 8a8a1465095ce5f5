"""Analytic results the validation compares with (docs/validation.md), all 2D (per metre of depth).

**The oscillating drop.** A liquid disc of radius R, density rho, viscosity mu = rho nu and
surface tension gamma in vacuum, its surface perturbed as r = R + zeta e^{st} cos(n theta).

- Inviscid (Rayleigh, Lamb's *Hydrodynamics* Sec. 274 for the cylinder):
  omega_n^2 = n (n^2 - 1) gamma / (rho R^3), i.e. 6 gamma / (rho R^3) for n = 2.
- Weak damping (Lamb Sec. 355, the dissipation of the potential flow): the potential
  phi = A r^n cos(n theta) carries the kinetic energy (pi rho n / 2) A^2 R^{2n} per metre,
  the total energy being twice its mean; the dissipation mu \\oint d|u|^2/dr ds =
  4 pi mu n^2 (n - 1) A^2 R^{2n-2}.  Energy decays at 2 beta, so
  beta_n = 2 n (n - 1) nu / R^2 (4 nu / R^2 for n = 2; the 3D sphere has (n - 1)(2n + 1)).
- Exact linear normal modes (:func:`drop_mode`): u = grad phi + curl(psi z), with
  phi = A r^n cos(n theta) and psi = B I_n(k r) sin(n theta), k^2 = s / nu, pressure
  p = -rho s phi.  The free surface carries no shear, sigma_{r theta} = 0, and the normal
  stress balances the Laplace pressure of the perturbation,
  -p + 2 mu du_r/dr = -gamma (n^2 - 1) zeta / R^2, with s zeta = u_r (kinematic).  In units
  of R, rho, gamma (time sqrt(rho R^3 / gamma), Oh = mu / sqrt(rho gamma R), q^2 = s / Oh)
  the two conditions on (A, B / I_n(q)) are

      [ -2n(n-1)                               ,  -q^2 + 2 q r_n - 2 n^2               ]
      [ s^2 + 2 Oh s n(n-1) + n(n^2-1)         ,  2 Oh s n (q r_n - 1) + n (n^2 - 1)   ]

  with r_n = I_n'(q) / I_n(q); the determinant depends on q^2 only (no branch).  Its root
  near the weak-damping guess -beta + i omega is the mode; the inviscid and weak-damping
  limits above are its Oh -> 0 limits (tests/unit/test_validation_theory.py).

**Capillary rise in a slot** of width w between two plates (contact angle theta):

- Jurin in 2D, from the force balance on the lifted liquid (exact for a slot, whatever the
  meniscus shape): rho g A = 2 gamma cos(theta) per metre, A the area lifted above the
  level where the pressure is zero; the mean height is h_eq = A / w = 2 gamma cos(theta) /
  (rho g w) (:func:`jurin_height`).
- Lucas-Washburn with gravity, Poiseuille flow in the column of height h, Navier slip b
  on both walls (mean velocity -(G/eta)(w^2/12 + w b/2) under a gradient G):
  dh/dt = (w^2/12 + w b/2) / (eta h) (2 gamma cos(theta) / w - rho g h)
  (:func:`washburn_rate`, :func:`washburn_curve`; :func:`washburn_time` is its closed form
  t(h) = tau (-(h - h0)/h_eq - ln((h_eq - h)/(h_eq - h0))), tau = eta h_eq / (rho g m),
  m = w^2/12 + w b/2); with the column's inertia, d(rho h dh/dt)/dt adds to the balance
  (:func:`washburn_curve` with ``inertia=True``, Bosanquet's form).
"""
from __future__ import annotations

import math

import numpy as np
from scipy import integrate, optimize, special


# -- the oscillating drop ----------------------------------------------------------------
def rayleigh_omega(n: int, gamma: float, rho: float, R: float) -> float:
    """Inviscid angular frequency (rad/s) of mode ``n`` of a 2D drop."""
    return math.sqrt(n * (n * n - 1) * gamma / (rho * R ** 3))


def weak_damping_rate(n: int, nu: float, R: float) -> float:
    """Amplitude decay rate (1/s) of mode ``n`` of a 2D drop for weak damping, 2 n (n-1) nu / R^2."""
    return 2.0 * n * (n - 1) * nu / R ** 2


def implied_gamma(omega: float, n: int, rho: float, R: float, beta: float = 0.0) -> float:
    """The surface tension an oscillation at ``omega`` implies by the inviscid formula,
    gamma = rho R^3 omega0^2 / (n (n^2 - 1)), with omega0^2 = omega^2 + beta^2 (the
    undamped frequency of a damped oscillator) when ``beta`` is given."""
    return rho * R ** 3 * (omega ** 2 + beta ** 2) / (n * (n * n - 1))


def _mode_det(s: complex, n: int, oh: float) -> complex:
    q = np.sqrt(s / oh + 0j)
    if abs(q) < 1e-8:
        q = 1e-8 + 0j
    ratio = special.ive(n - 1, q) / special.ive(n, q) - n / q     # I_n'(q) / I_n(q)
    c12 = -q * q + 2.0 * q * ratio - 2.0 * n * n
    c21 = s * s + 2.0 * oh * s * n * (n - 1) + n * (n * n - 1)
    c22 = 2.0 * oh * s * n * (q * ratio - 1.0) + n * (n * n - 1)
    return -2.0 * n * (n - 1) * c22 - c12 * c21


def drop_mode(n: int, gamma: float, rho: float, R: float, nu: float) -> dict:
    """The exact linear mode ``n`` of a viscous 2D drop (module doc): ``omega`` (rad/s),
    ``beta`` (1/s, amplitude decay rate), the inviscid ``omega0``, the weak-damping
    ``beta_weak`` and the Ohnesorge number ``Oh``.  Raises ValueError when no oscillatory
    root is found near the weak-damping guess (overdamped)."""
    if n < 2:
        raise ValueError(f"mode n = {n}: the shape modes start at n = 2")
    tc = math.sqrt(rho * R ** 3 / gamma)
    oh = nu * rho / math.sqrt(rho * gamma * R)
    w0 = math.sqrt(n * (n * n - 1))
    bw = 2.0 * n * (n - 1) * oh
    out = {"omega0": w0 / tc, "beta_weak": bw / tc, "Oh": oh}
    if oh == 0:
        return dict(out, omega=w0 / tc, beta=0.0)

    def f(v):
        d = _mode_det(complex(v[0], v[1]), n, oh)
        return [d.real, d.imag]
    guess = [-bw, math.sqrt(max(w0 * w0 - bw * bw, 1e-6))]
    sol = optimize.root(f, guess, method="hybr", tol=1e-13)
    s = complex(*sol.x)
    if not sol.success or s.imag <= 0 or abs(_mode_det(s, n, oh)) > 1e-8 * (1 + abs(s) ** 3):
        raise ValueError(f"drop_mode: no oscillatory root near {guess} (Oh = {oh:.3g}): {sol.message}")
    return dict(out, omega=s.imag / tc, beta=-s.real / tc)


def _kick_transform(s, n: int, oh: float, a0: float):
    """Laplace transform of the amplitude (units of R, rho, gamma) after a potential kick
    phi0 = a0 r^n cos(n theta): zeta_hat = -n a0 (c12 + 2n(n-1)) / D (module doc)."""
    q = np.sqrt(s / oh)
    ratio = special.ive(n - 1, q) / special.ive(n, q) - n / q
    c12 = -q * q + 2.0 * q * ratio - 2.0 * n * n
    c21 = s * s + 2.0 * oh * s * n * (n - 1) + n * (n * n - 1)
    c22 = 2.0 * oh * s * n * (q * ratio - 1.0) + n * (n * n - 1)
    det = -2.0 * n * (n - 1) * c22 - c12 * c21
    return -n * a0 * (c12 + 2.0 * n * (n - 1)) / det


def drop_kick_response(t, n: int, gamma: float, rho: float, R: float, nu: float, V0: float,
                       M: int = 48) -> np.ndarray:
    """The amplitude a(t) (m) of mode n of a viscous 2D drop after the kick of the deck, the
    potential flow whose surface moves radially at V0 on the mode's axis at t = 0 (a(0) = 0):
    the linear initial-value problem (Prosperetti's, in 2D), whose Laplace transform
    :func:`_kick_transform` follows from the conditions of :func:`drop_mode` with the initial
    potential added to the pressure; inverted on the fixed Talbot contour (Abate & Valko
    2004, ``M`` nodes; ~1e-6 relative in double precision).  At late times it is the normal
    mode of :func:`drop_mode`; early on the kick also excites the vortical modes, which decay
    at ~ nu j_{n,k}^2 / R^2.  Inviscid: a = (V0 / omega0) sin(omega0 t)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    tc = math.sqrt(rho * R ** 3 / gamma)
    oh = nu * rho / math.sqrt(rho * gamma * R)
    a0 = V0 * tc / R / n                 # phi0 = a0 r^n cos(n theta): u_r(R) = n a0 = V0 (units)
    out = np.zeros(len(t))
    k = np.arange(1, M)
    th = k * math.pi / M
    cot = 1.0 / np.tan(th)
    for i, tt in enumerate(t / tc):
        if tt <= 0:
            continue
        r = 2.0 * M / (5.0 * tt)
        sk = r * th * (cot + 1j)
        sig = th + (th * cot - 1.0) * cot
        fk = np.array([_kick_transform(z, n, oh, a0) for z in sk])
        f0 = _kick_transform(complex(r), n, oh, a0).real
        out[i] = r / M * (0.5 * f0 * math.exp(r * tt) + np.sum((np.exp(tt * sk) * fk * (1 + 1j * sig)).real))
    return out * R


# -- capillary rise ------------------------------------------------------------------------
def jurin_height(gamma: float, theta_deg: float, rho: float, g: float, w: float) -> float:
    """Mean equilibrium height (m) of the liquid in a slot of width ``w``: 2 gamma cos(theta) / (rho g w)."""
    return 2.0 * gamma * math.cos(math.radians(theta_deg)) / (rho * g * w)


def slot_mobility(w: float, b: float = 0.0) -> float:
    """w^2/12 + w b/2: mean velocity of a slot flow per unit gradient, times eta (m^2)."""
    return w * w / 12.0 + 0.5 * w * b


def washburn_rate(h, gamma: float, theta_deg: float, rho: float, g: float, w: float, eta: float,
                  b: float = 0.0):
    """dh/dt (m/s) of the 2D Lucas-Washburn equation with gravity and Navier slip ``b``."""
    h = np.asarray(h, dtype=float)
    drive = 2.0 * gamma * math.cos(math.radians(theta_deg)) / w
    return slot_mobility(w, b) / (eta * h) * (drive - rho * g * h)


def washburn_time(h, h0: float, h_eq: float, tau: float):
    """Closed form of Lucas-Washburn with gravity: the time to rise from ``h0`` to ``h``,
    tau (-(h - h0)/h_eq - ln((h_eq - h)/(h_eq - h0))) with tau = eta h_eq / (rho g m)."""
    h = np.asarray(h, dtype=float)
    return tau * (-(h - h0) / h_eq - np.log((h_eq - h) / (h_eq - h0)))


def washburn_tau(eta: float, h_eq: float, rho: float, g: float, w: float, b: float = 0.0) -> float:
    """The time scale eta h_eq / (rho g (w^2/12 + w b/2)) of the approach to h_eq."""
    return eta * h_eq / (rho * g * slot_mobility(w, b))


def washburn_curve(t, h0: float, gamma: float, theta_deg: float, rho: float, g: float, w: float,
                   eta: float, b: float = 0.0, inertia: bool = False, v0: float = 0.0,
                   added_length: float = 0.0):
    """h(t) from Lucas-Washburn with gravity, starting at ``h0`` at ``t[0]``.

    ``inertia``: solve d/dt(rho (h + L) dh/dt) = 2 gamma cos(theta)/w - rho g h - eta h
    dh/dt / m instead (Bosanquet's form; L = ``added_length``, the liquid below the slot
    that moves with the column, ``v0`` the initial rate)."""
    t = np.asarray(t, dtype=float)
    drive = 2.0 * gamma * math.cos(math.radians(theta_deg)) / w
    m = slot_mobility(w, b)
    if not inertia:
        def rhs(_, y):
            return [m / (eta * max(y[0], 1e-12)) * (drive - rho * g * y[0])]
        y0 = [h0]
    else:
        def rhs(_, y):
            h, v = y
            acc = (drive - rho * g * h - eta * h * v / m - rho * v * v) / (rho * (h + added_length))
            return [v, acc]
        y0 = [h0, v0]
    sol = integrate.solve_ivp(rhs, (t[0], t[-1]), y0, t_eval=t, method="LSODA", rtol=1e-9, atol=1e-13)
    return sol.y[0]

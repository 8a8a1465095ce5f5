"""pylib.core.geometry on synthetic point sets: arcs of known radius and angle, known clusters."""
import math

import numpy as np
import pytest

from pylib.core import geometry as g

L0 = 2.5e-5


def arc(xc, yc, R, a0, a1, n, noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    t = np.linspace(a0, a1, n)
    p = np.column_stack([xc + R * np.cos(t), yc + R * np.sin(t)])
    return p + rng.normal(0.0, noise, p.shape)


def disc_lattice(R, spacing=L0, centre=(0.0, 0.0)):
    k = np.arange(-int(R / spacing) - 1, int(R / spacing) + 2)
    X, Y = np.meshgrid(k * spacing, k * spacing)
    p = np.column_stack([X.ravel(), Y.ravel()])
    return p[np.hypot(*p.T) <= R] + np.asarray(centre)


def test_circle_fit_recovers_centre_and_radius_with_uncertainty():
    # a 120-degree arc of radius 1 mm with 0.1 L0 noise
    p = arc(0.3e-3, -0.2e-3, 1e-3, 0.2, 0.2 + 2 * math.pi / 3, 200, noise=0.1 * L0)
    fit = g.fit_circle(p)
    assert fit.R == pytest.approx(1e-3, rel=2e-3)
    assert abs(fit.xc - 0.3e-3) < 4 * fit.sigma_xc + 1e-7
    assert abs(fit.yc + 0.2e-3) < 4 * fit.sigma_yc + 1e-7
    assert 0 < fit.sigma_R < 0.01 * fit.R             # a real, small uncertainty
    assert fit.rms == pytest.approx(0.1 * L0, rel=0.2)  # residuals are the noise


def test_circle_uncertainty_grows_with_noise():
    a = g.fit_circle(arc(0, 0, 1e-3, 0, 1.0, 100, noise=0.05 * L0, seed=1))
    b = g.fit_circle(arc(0, 0, 1e-3, 0, 1.0, 100, noise=0.5 * L0, seed=1))
    assert b.sigma_R / a.sigma_R == pytest.approx(10.0, rel=0.3)


@pytest.mark.parametrize("theta", [20.0, 60.0, 90.0, 120.0, 160.0])
def test_circle_plate_angle(theta):
    # circular cap on a plate y = 0 with contact angle theta: centre at yc = -R cos(theta)
    R = 1e-3
    yc = -R * math.cos(math.radians(theta))
    half = math.radians(theta)                     # cap spans angles pi/2 -+ theta
    p = arc(0.0, yc, R, math.pi / 2 - half + 0.05, math.pi / 2 + half - 0.05, 150, 0.05 * L0)
    fit = g.fit_circle(p)
    left = g.Wall("y", 0.0, normal=+1, wetted=+1)
    right = g.Wall("y", 0.0, normal=+1, wetted=-1)
    near_left = p[np.argmin(p[:, 0])]
    near_right = p[np.argmax(p[:, 0])]
    assert g.circle_wall_angle(fit, left, near_left) == pytest.approx(theta, abs=0.5)
    assert g.circle_wall_angle(fit, right, near_right) == pytest.approx(theta, abs=0.5)
    assert g.plate_angle(fit.yc, fit.R, 0.0) == pytest.approx(theta, abs=0.5)


@pytest.mark.parametrize("theta", [30.0, 60.0, 89.0, 110.0, 140.0])
def test_circle_and_polynomial_vertical_wall_angle(theta):
    # meniscus between walls x = -W/2 and W/2, liquid below; cos(theta) = W / 2R (Jurin)
    W = 1.36e-3
    R = W / (2 * abs(math.cos(math.radians(theta))))
    x = np.linspace(-W / 2, W / 2, 60)
    sign = 1.0 if theta < 90 else -1.0         # wetting: centre above, concave up
    y = sign * (R - np.sqrt(R ** 2 - x ** 2))  # contact points higher than the middle if wetting
    pts = np.column_stack([x, y])
    left = g.Wall("x", -W / 2, normal=+1, wetted=-1)
    right = g.Wall("x", W / 2, normal=-1, wetted=-1)
    fit = g.fit_circle(pts)
    assert g.circle_wall_angle(fit, left, pts[0]) == pytest.approx(theta, abs=0.2)
    assert g.circle_wall_angle(fit, right, pts[-1]) == pytest.approx(theta, abs=0.2)
    # the polynomial is the fallback for flat-ish menisci; a deep 30-degree arc is beyond it
    poly = g.fit_polynomial(x, y, deg=4)
    tol = 0.5 if abs(theta - 90.0) <= 30.0 else 5.0
    assert g.polynomial_wall_angle(poly, left) == pytest.approx(theta, abs=tol)
    assert g.polynomial_wall_angle(poly, right) == pytest.approx(theta, abs=tol)


def test_free_surface_of_a_disc_is_its_outer_ring():
    R = 30 * L0
    p = disc_lattice(R)
    mask = g.free_surface_mask(p, L0)
    r = np.hypot(*p.T)
    assert r[mask].min() > R - 2.0 * L0           # only the outer layer(s)
    # every angular sector of the rim carries surface particles
    ang = np.arctan2(p[mask, 1], p[mask, 0])
    assert len(np.unique(((ang + math.pi) // (2 * math.pi / 36)) % 36)) == 36
    # the outermost-per-angle pick sits within L0 of the true radius
    idx = g.outermost_per_angle(p, (0, 0), 72)
    assert np.all(r[idx] > R - L0)


def test_others_count_as_neighbours_at_a_wall():
    # a liquid block sitting on a wall: with the wall counted, its bottom row is not "surface"
    xs = np.arange(40) * L0
    liquid = np.array([(x, y) for x in xs for y in np.arange(1, 15) * L0])
    wall = np.array([(x, y) for x in xs for y in np.arange(-3, 1) * L0])
    bottom_inner = (np.isclose(liquid[:, 1], L0)) & (liquid[:, 0] > 5 * L0) & (liquid[:, 0] < 34 * L0)
    assert g.free_surface_mask(liquid, L0)[bottom_inner].all()
    assert not g.free_surface_mask(liquid, L0, others=wall)[bottom_inner].any()


def test_topmost_per_column_and_extreme_per_row():
    p = np.array([(x, y) for x in np.arange(10) * L0 for y in np.arange(5) * L0])
    top = g.topmost_per_column(p, -0.5 * L0, 9.5 * L0, L0)
    assert len(top) == 10 and np.allclose(p[top, 1], 4 * L0)
    left = g.extreme_per_row(p, -0.5 * L0, 4.5 * L0, L0, "left")
    right = g.extreme_per_row(p, -0.5 * L0, 4.5 * L0, L0, "right")
    assert np.allclose(p[left, 0], 0.0) and np.allclose(p[right, 0], 9 * L0)


def test_clusters_finds_known_pieces_in_size_order():
    a = disc_lattice(10 * L0, centre=(0, 0))
    b = disc_lattice(5 * L0, centre=(40 * L0, 0))
    c = disc_lattice(3 * L0, centre=(0, 40 * L0))
    touching = disc_lattice(3 * L0, centre=(0, 14.2 * L0))   # 1.2 L0 gap < link: joins a
    pts = np.vstack([c, a, b, touching])
    labels, sizes = g.clusters(pts, link=1.5 * L0)
    assert list(sizes) == [len(a) + len(touching), len(b), len(c)]
    assert len(set(labels[len(c):len(c) + len(a)])) == 1 and labels[len(c)] == 0
    assert np.all(labels[:len(c)] == 2)
    assert g.largest_cluster(pts, 1.5 * L0).sum() == len(a) + len(touching)
    # with a shorter link the touching disc is its own piece
    _, sizes_short = g.clusters(pts, link=1.1 * L0)
    assert len(sizes_short) == 4

"""An independent numpy implementation of the capsph pair styles (MODEL.md), O(N^2).

The style tests compare LAMMPS + the plugin against these functions, so that each
force, density rate, energy and virial is checked against the equations rather than
against numbers the plugin once produced.  Minimum-image periodicity in x and y.
"""
import numpy as np

SIGMA = {  # kernel normalisation sigma_d (W = sigma_d / h^d f(q))
    ("gaussian", 2): 1 / np.pi, ("gaussian", 3): np.pi ** -1.5,
    ("wendland2", 2): 7 / (4 * np.pi), ("wendland2", 3): 21 / (16 * np.pi),
    ("cubic", 2): 10 / (7 * np.pi), ("cubic", 3): 1 / np.pi,
}
SUPPORT = {"gaussian": 3.0, "wendland2": 2.0, "cubic": 2.0}


def kernel_f_df(kind, q):
    """f(q) and f'(q) of Eq. 3.7 (Gaussian) and the compact kernels."""
    q = np.asarray(q, float)
    if kind == "gaussian":
        f = np.exp(-q * q)
        return f, -2 * q * f
    if kind == "wendland2":
        a = np.clip(1 - q / 2, 0, None)
        return a ** 4 * (1 + 2 * q), -5 * q * a ** 3
    if kind == "cubic":
        f = np.where(q < 1, 1 - 1.5 * q ** 2 + 0.75 * q ** 3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
        df = np.where(q < 1, -3 * q + 2.25 * q ** 2, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
        return f, df
    raise ValueError(kind)


def spline_we(q):
    """Eq. 3.26: the dimensionless IPF spline and its derivative."""
    q = np.asarray(q, float)
    we = np.where(q <= 1, 1 - 1.5 * q ** 2 + 0.75 * q ** 3, np.where(q <= 2, 0.25 * (2 - q) ** 3, 0.0))
    dwe = np.where(q <= 1, -3 * q + 2.25 * q ** 2, np.where(q <= 2, -0.75 * (2 - q) ** 2, 0.0))
    return we, dwe


def mk_wt(q):
    """Monaghan-Kajtar Wt(q) = (1 + 2.5 q + 2 q^2)(2 - q)^5, q < 2."""
    q = np.asarray(q, float)
    return np.where(q < 2, (1 + 2.5 * q + 2 * q * q) * (2 - q) ** 5, 0.0)


def mk_potential(q):
    """G(q) = int_q^2 Wt(s)/s ds, by quadrature (independent of the plugin's closed form)."""
    from scipy.integrate import quad
    return np.array([quad(lambda s: float(mk_wt(s)) / s, qq, 2.0)[0] if qq < 2 else 0.0
                     for qq in np.atleast_1d(q)])


def pairs(x, box):
    """All i < j pairs with minimum-image separation vectors r_ij = x_i - x_j."""
    n = len(x)
    i, j = np.triu_indices(n, 1)
    d = x[i] - x[j]
    for k in range(2):
        if box is not None:
            L = box[k]
            d[:, k] -= L * np.round(d[:, k] / L)
    return i, j, d


def tait(x, v, rho, types, mass, box, kind, h, coeff, solid=(), floor=False, dim=2, boundary="mirror",
         wall_floor=True, delta=0.0, rest=None, adami=None):
    """sph/tait: forces, drho and virial.  coeff[(ti,tj)] = (rho0, c, alpha, beta) or None.

    boundary "mirror": a solid neighbour carries the liquid's pressure and counts twice in the
    liquid's continuity (energy-consistent); "mirror/momentum": the pressure mirror alone;
    "fixed": the solid's own pressure; "rest": rest = (P_w, rho_w), the pressure P_w / rho_w^2 on
    both sides of a liquid-solid pair and the solid outside the liquid's continuity; "adami":
    adami = g, each solid's pressure the Shepard average of its liquid neighbours' pressures plus
    g . sum rho_f r_wf W / sum W (Adami, Hu & Adams 2012), its density from the inverted Tait
    EOS, the solid in the liquid's continuity once; "follow": the solid's own P/rho^2 (from its
    density, the wall's state) on both sides of a liquid-solid pair and the solid outside the
    liquid's continuity (a set-up force call: no relaxation of the state).  delta:
    Molteni-Colagrossi density diffusion between liquid particles."""
    n = len(x)
    f = np.zeros((n, 3))
    drho = np.zeros(n)
    vir = np.zeros(6)
    rho0 = {}
    csound = {}
    for (a, b), cf in coeff.items():
        if cf is None:
            continue
        for t in (a, b):
            rho0[t], csound[t] = cf[0], cf[1]

    def pfac(k):
        t = types[k]
        if t not in rho0:
            return 0.0
        rs = max(rho[k], rho0[t]) if floor else rho[k]
        B = csound[t] ** 2 * rho0[t] / 7
        return B * ((rs / rho0[t]) ** 7 - 1) / rho[k] ** 2

    i, j, d = pairs(x, box)
    r = np.linalg.norm(d, axis=1)
    sig = SIGMA[(kind, dim)] / h ** dim
    pwall = adami_pressures(i, j, d, r, rho, types, coeff, solid, kind, h, sig, adami, floor) \
        if boundary == "adami" else {}
    for p in range(len(i)):
        a, b = i[p], j[p]
        key = (min(types[a], types[b]), max(types[a], types[b]))
        cf = coeff.get(key)
        if cf is None or r[p] >= SUPPORT[kind] * h:
            continue
        _, alpha, beta = cf[1], cf[2], cf[3]
        q = r[p] / h
        _, df = kernel_f_df(kind, q)
        fw = sig * df / h / r[p]                  # (dW/dr)/r
        pa, pb = pfac(a), pfac(b)
        sa, sb = types[a] in solid, types[b] in solid
        if boundary == "adami":
            pa, pb = pwall.get(a, pa), pwall.get(b, pb)
        if sa != sb:
            if boundary in ("mirror", "mirror/momentum"):
                if sb:
                    pb = pa
                else:
                    pa = pb
            elif boundary == "rest":
                pa = pb = rest[0] / rest[1] ** 2
            elif boundary == "follow":
                pa = pb = pa if sa else pb
            if wall_floor:          # walls push, never pull (Hughes & Graham 2010)
                pa, pb = max(pa, 0.0), max(pb, 0.0)
        dv = v[a] - v[b]
        vdotr = dv @ d[p]
        pi = 0.0
        if vdotr < 0:
            mu = h * vdotr / (r[p] ** 2 + 0.01 * h * h)
            cbar = 0.5 * (csound[types[a]] + csound[types[b]])
            pi = (-alpha * cbar * mu + beta * mu * mu) / (0.5 * (rho[a] + rho[b]))
        ma, mb = mass[types[a]], mass[types[b]]
        fpair = -ma * mb * (pa + pb + pi) * fw
        f[a] += fpair * d[p]
        f[b] -= fpair * d[p]
        share_a = 2.0 if (boundary == "mirror" and sb and not sa) else 1.0    # adami: 1
        share_b = 2.0 if (boundary == "mirror" and sa and not sb) else 1.0
        if boundary in ("rest", "follow") and sa != sb:
            share_a = share_b = 0.0
        drho[a] += share_a * mb * vdotr * fw
        drho[b] += share_b * ma * vdotr * fw
        if delta and not sa and not sb:
            # psi_ab = 2 (rho_b - rho_a) r_ba . grad_a W / (r^2 + 0.01 h^2), grad_a W = fw d
            cab = 0.5 * (csound[types[a]] + csound[types[b]])
            psi = 2.0 * (rho[b] - rho[a]) * (-(d[p] @ d[p]) * fw) / (r[p] ** 2 + 0.01 * h * h)
            drho[a] += delta * h * cab * psi * mb / rho[b]
            drho[b] -= delta * h * cab * psi * ma / rho[a]
        vir += fpair * np.array([d[p, 0] ** 2, d[p, 1] ** 2, d[p, 2] ** 2,
                                 d[p, 0] * d[p, 1], d[p, 0] * d[p, 2], d[p, 1] * d[p, 2]])
    return f, drho, vir


def adami_pressures(i, j, d, r, rho, types, coeff, solid, kind, h, sig, g, floor):
    """{solid index: P_w / rho_w^2} of the Adami wall, every solid with a liquid neighbour."""
    acc = {}    # solid -> [sum (P_f + rho_f g.r_wf) W, sum W, sum rho0_f W, sum B_f W]
    for p in range(len(i)):
        a, b = i[p], j[p]
        sa, sb = types[a] in solid, types[b] in solid
        key = (min(types[a], types[b]), max(types[a], types[b]))
        if sa == sb or coeff.get(key) is None or r[p] >= SUPPORT[kind] * h:
            continue
        w, fl, rwf = (a, b, d[p]) if sa else (b, a, -d[p])    # r_wf = x_w - x_f
        rho0, c = coeff[(types[fl], types[fl])][:2]
        B = c * c * rho0 / 7
        rs = max(rho[fl], rho0) if floor else rho[fl]
        P = B * ((rs / rho0) ** 7 - 1)
        W = sig * float(kernel_f_df(kind, r[p] / h)[0])
        acc.setdefault(w, np.zeros(4))
        acc[w] += [(P + rho[fl] * float(np.dot(g, rwf[:len(g)]))) * W, W, rho0 * W, B * W]
    out = {}
    for w, (spw, sw, srho0, sB) in acc.items():
        P = spw / sw
        rw = srho0 / sw * max(P / (sB / sw) + 1, 0.01) ** (1 / 7)
        out[w] = P / rw ** 2
    return out


def rest_wall_energy(x, types, mass, box, kind, h, rest, solid, dim=2, pfac_solid=None):
    """The potential of the rest-pressure wall: sum over liquid-solid pairs of
    2 m_i m_j (P_w / rho_w^2) W_ij; with pfac_solid (an array over the particles), the
    following wall's, each pair with its solid's own P_w / rho_w^2."""
    i, j, d = pairs(x, box)
    r = np.linalg.norm(d, axis=1)
    f, _ = kernel_f_df(kind, r / h)
    W = np.where(r < SUPPORT[kind] * h, SIGMA[(kind, dim)] / h ** dim * f, 0.0)
    cross = np.array([(types[a] in solid) != (types[b] in solid) for a, b in zip(i, j)])
    m = np.array([mass[types[a]] * mass[types[b]] for a, b in zip(i, j)])
    if pfac_solid is None:
        pw = rest[0] / rest[1] ** 2
    else:
        pw = np.array([pfac_solid[a] if types[a] in solid else pfac_solid[b] for a, b in zip(i, j)])
    return float(np.sum((2.0 * m * pw * W)[cross]))


def ipf(x, types, box, h, alpha, C=0.0, D=6e-4, h1=0.5, h2=1.5):
    """sph/ipf: forces, energy and virial.  alpha[(ti,tj)] in J (missing: no force)."""
    n = len(x)
    f = np.zeros((n, 3))
    e = 0.0
    vir = np.zeros(6)
    H1, H2 = h1 * h, h2 * h
    i, j, d = pairs(x, box)
    r = np.linalg.norm(d, axis=1)
    for p in range(len(i)):
        a, b = i[p], j[p]
        key = (min(types[a], types[b]), max(types[a], types[b]))
        al = alpha.get(key, 0.0)
        if al == 0.0:
            continue
        we1, dwe1 = spline_we(r[p] / H1) if C else (0.0, 0.0)
        we2, dwe2 = spline_we(r[p] / H2)
        u = al * (C * we1 - D * we2)
        dudr = al * (C * dwe1 / H1 - D * dwe2 / H2)
        fpair = -dudr / r[p]
        f[a] += fpair * d[p]
        f[b] -= fpair * d[p]
        e += u
        vir += fpair * np.array([d[p, 0] ** 2, d[p, 1] ** 2, d[p, 2] ** 2,
                                 d[p, 0] * d[p, 1], d[p, 0] * d[p, 2], d[p, 1] * d[p, 2]])
    return f, e, vir


def coefficient_pairs(x, types, box, coeff, within):
    """The pairs whose type pair has coefficients ``cf`` and ``within(r, cf)``: (a, b, r, d, cf)."""
    i, j, d = pairs(x, box)
    r = np.linalg.norm(d, axis=1)
    for p in range(len(i)):
        a, b = i[p], j[p]
        cf = coeff.get((min(types[a], types[b]), max(types[a], types[b])))
        if cf is not None and within(r[p], cf):
            yield a, b, r[p], d[p], cf


def wall(x, types, mass, box, coeff):
    """sph/wall: coeff[(ti,tj)] = (K, beta_w, h_w).  Forces, energy, virial."""
    n = len(x)
    f = np.zeros((n, 3))
    e = 0.0
    vir = np.zeros(6)
    for a, b, r, dd, (K, bw, hw) in coefficient_pairs(x, types, box, coeff, lambda r, cf: r < 2 * cf[2]):
        ma, mb = mass[types[a]], mass[types[b]]
        mu = 2 * ma * mb / (ma + mb)
        q = r / hw
        fpair = mu * K / bw * float(mk_wt(q)) / r ** 2
        f[a] += fpair * dd
        f[b] -= fpair * dd
        e += mu * K / bw * float(mk_potential(q)[0])
        vir += fpair * np.array([dd[0] ** 2, dd[1] ** 2, dd[2] ** 2, dd[0] * dd[1], dd[0] * dd[2], dd[1] * dd[2]])
    return f, e, vir


def core(x, types, box, coeff):
    """The liquid-solid core of sph/capillary: U = A We(r/h_c) (Eq. 3.25's repulsive part),
    coeff[(ti,tj)] = (A, h_c).  Forces, energy, virial."""
    n = len(x)
    f = np.zeros((n, 3))
    e = 0.0
    vir = np.zeros(6)
    for a, b, r, dd, (A, hc) in coefficient_pairs(x, types, box, coeff, lambda r, cf: r < 2 * cf[1]):
        we, dwe = spline_we(r / hc)
        fpair = -A * float(dwe) / hc / r
        f[a] += fpair * dd
        f[b] -= fpair * dd
        e += A * float(we)
        vir += fpair * np.array([dd[0] ** 2, dd[1] ** 2, dd[2] ** 2, dd[0] * dd[1], dd[0] * dd[2], dd[1] * dd[2]])
    return f, e, vir


def ivf_ideal_weight(f, d, dim=2):
    """The weight sum of a liquid particle at d L0 over a flat square lattice (spacing L0),
    by brute force over a large patch of the half-space (independent of the plugin's loop)."""
    k = np.arange(-8, 9)
    m = np.arange(0, 8)
    if dim == 2:
        n1, mm = np.meshgrid(k, m, indexing="ij")
        r = np.sqrt(n1 ** 2 + (d + mm) ** 2)
    else:
        n1, n2, mm = np.meshgrid(k, k, m, indexing="ij")
        r = np.sqrt(n1 ** 2 + n2 ** 2 + (d + mm) ** 2)
    q = r / f
    return float(np.where(q < 1, (1 - q) ** 4 * (1 + 4 * q), 0.0).sum())


def ivf(x, v, types, box, coeff, dim=2, solid=()):
    """sph/ivf: coeff[(ti,tj)] = (L0, eta*) for Eq. 3.30 (F_i = -(S/(L0/2)) eta* dv, r <= L0), or
    (L0, eta*, f, d, tangential) for the smooth weight w = (1-q)^4 (1+4q), q = r/(f L0),
    normalised by max(s_liquid, s_ideal(d)); tangential: dv minus its part along r."""
    n = len(x)
    f = np.zeros((n, 3))
    vir = np.zeros(6)
    i, j, d = pairs(x, box)
    r = np.linalg.norm(d, axis=1)

    def weight(p, cf):
        q = r[p] / (cf[2] * cf[0])
        return (1 - q) ** 4 * (1 + 4 * q) if q < 1 else 0.0
    wsum = np.zeros(n)
    for p in range(len(i)):
        a, b = i[p], j[p]
        cf = coeff.get((min(types[a], types[b]), max(types[a], types[b])))
        if cf is not None and len(cf) > 2:
            wsum[b if types[a] in solid else a] += weight(p, cf)
    for p in range(len(i)):
        a, b = i[p], j[p]
        key = (min(types[a], types[b]), max(types[a], types[b]))
        cf = coeff.get(key)
        if cf is None:
            continue
        L0, es = cf[0], cf[1]
        S = L0 if dim == 2 else L0 * L0
        dv = v[a] - v[b]
        if len(cf) > 2:
            if r[p] >= cf[2] * L0:
                continue
            liquid = b if types[a] in solid else a
            g = weight(p, cf) / max(wsum[liquid], ivf_ideal_weight(cf[2], cf[3], dim))
            if cf[4]:
                e = d[p] / r[p]
                dv = dv - (dv @ e) * e
        else:
            if r[p] > L0:
                continue
            g = 1.0
        fv = -S * es / (0.5 * L0) * g * dv
        f[a] += fv
        f[b] -= fv
        dd = d[p]
        vir += np.array([dd[0] * fv[0], dd[1] * fv[1], dd[2] * fv[2],
                         dd[0] * fv[1], dd[0] * fv[2], dd[1] * fv[2]])
    return f, vir


def xsph_sum(x, v, rho, mass, box, kind, h):
    """Eq. 3.20's XSPH sum, sum_j 2 m_j (v_j - v_i) W_ij / (rho_i + rho_j), per particle (the
    standard Monaghan sign, MODEL.md), for one liquid type."""
    i, j, d = pairs(x, box)
    r = np.linalg.norm(d[:, :2], axis=1)
    f, _ = kernel_f_df(kind, r / h)
    W = SIGMA[(kind, 2)] / h ** 2 * f * (r / h < SUPPORT[kind])
    out = np.zeros_like(v)
    w = (2.0 * W / (rho[i] + rho[j]))[:, None]
    np.add.at(out, i, mass[j][:, None] * w * (v[j] - v[i]))
    np.add.at(out, j, mass[i][:, None] * w * (v[i] - v[j]))
    return out

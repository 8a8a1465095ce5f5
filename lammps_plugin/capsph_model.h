/* capsph: the model's equations, one named inline function per equation of
   /work/shared/MODEL.md (thesis equation numbers).  Every style, compute and fix of
   the plugin calls these and writes no formula of its own; docs/README.md indexes
   equation -> function -> file.  Where MODEL.md corrects the thesis, the comment says so.

   Conventions of the pair loops: r_ij = x_i - x_j, v_ij = v_i - v_j, and every SPH
   kernel is W(r, h) = sigma_d / h^d f(q), q = r/h, so that
     W          = norm f(q),                 norm = sigma_d / h^d
     (dW/dr)/r  = norm / h^2 g(q),           g = f'(q)/q
     grad_i W_ij = ((dW/dr)/r) r_ij          ("fw" below). */
#ifndef CAPSPH_MODEL_H
#define CAPSPH_MODEL_H

#include <algorithm>
#include <cmath>
#include <cstring>

namespace CapsphModel {

/* ======================================================================
   Kernels (MODEL.md "Kernel", Eq. 3.7; Wendland C2; cubic spline)
   ====================================================================== */

enum KernelKind { GAUSSIAN = 0, WENDLAND2 = 1, CUBIC = 2 };

/* The M4 cubic spline, s(q) = 1 - 1.5 q^2 + 0.75 q^3 (q <= 1), 0.25 (2 - q)^3 (1 < q <= 2),
   0 beyond, and g = s'(q)/q (no division on the near branch).  It is both the cubic SPH
   kernel (Monaghan & Lattanzio) and the dimensionless IPF spline We of Eq. 3.26. */
// inv_qc = 1 / max(q, 1), given by a caller that has it from a shared reciprocal
inline void cubic_spline(double q, double qsq, double inv_qc, double &s, double &g)
{
  // written with selects only (no branch, no division by 0), so that loops vectorise
  const double a = q < 2.0 ? 2.0 - q : 0.0;
  const bool near = q <= 1.0;
  s = near ? 1.0 - 1.5 * qsq + 0.75 * qsq * q : 0.25 * a * a * a;
  g = near ? -3.0 + 2.25 * q : -0.75 * a * a * inv_qc;
}

inline void cubic_spline(double q, double qsq, double &s, double &g)
{
  cubic_spline(q, qsq, 1.0 / (q > 1.0 ? q : 1.0), s, g);
}

/* Gaussian, Eq. 3.7 corrected (MODEL.md): W = exp(-q^2) / (pi h^2) in 2D, / (pi^1.5 h^3) in 3D;
   the thesis prints 1/(h sqrt(pi)), the 1D factor.  Truncated at 3h by default (the cut loses
   1.2e-4 of the normalisation in 2D, 4.4e-4 in 3D).  f = exp(-q^2), g = -2 exp(-q^2). */
struct Gaussian {
  static double sigma(int dim) { return dim == 3 ? 1.0 / (M_PI * std::sqrt(M_PI)) : 1.0 / M_PI; }
  static double default_support() { return 3.0; }
  static inline void eval(double /*q*/, double qsq, double &f, double &g)
  {
    f = std::exp(-qsq);
    g = -2.0 * f;
  }
};

/* Wendland C2, support 2h: f = (1 - q/2)^4 (1 + 2q), g = f'(q)/q = -5 (1 - q/2)^3;
   sigma = 7/(4 pi) (2D), 21/(16 pi) (3D).  Polynomial in q: no pow, no division. */
struct Wendland2 {
  static double sigma(int dim) { return dim == 3 ? 21.0 / (16.0 * M_PI) : 7.0 / (4.0 * M_PI); }
  static double default_support() { return 2.0; }
  static inline void eval(double q, double /*qsq*/, double &f, double &g)
  {
    const double a = q < 2.0 ? 1.0 - 0.5 * q : 0.0;
    const double a3 = a * a * a;
    f = a3 * a * (1.0 + 2.0 * q);
    g = -5.0 * a3;
  }
};

/* Cubic spline (Monaghan & Lattanzio), support 2h; sigma = 10/(7 pi) (2D), 1/pi (3D). */
struct Cubic {
  static double sigma(int dim) { return dim == 3 ? 1.0 / M_PI : 10.0 / (7.0 * M_PI); }
  static double default_support() { return 2.0; }
  static inline void eval(double q, double qsq, double &f, double &g) { cubic_spline(q, qsq, f, g); }
};

inline int kernel_from_name(const char *name)
{
  if (strcmp(name, "gaussian") == 0) return GAUSSIAN;
  if (strcmp(name, "wendland2") == 0 || strcmp(name, "wendland") == 0) return WENDLAND2;
  if (strcmp(name, "cubic") == 0) return CUBIC;
  return -1;
}

inline const char *kernel_name(int kind)
{
  return kind == GAUSSIAN ? "gaussian" : (kind == WENDLAND2 ? "wendland2" : "cubic");
}

inline double kernel_sigma(int kind, int dim)
{
  return kind == GAUSSIAN ? Gaussian::sigma(dim) : (kind == WENDLAND2 ? Wendland2::sigma(dim) : Cubic::sigma(dim));
}

inline double kernel_default_support(int kind)
{
  return kind == GAUSSIAN ? Gaussian::default_support()
                          : (kind == WENDLAND2 ? Wendland2::default_support() : Cubic::default_support());
}

// norm = sigma_d / h^d: W = norm f(q), (dW/dr)/r = norm / h^2 g(q)
inline double kernel_norm(int kind, double h, int dim)
{
  return kernel_sigma(kind, dim) / (dim == 3 ? h * h * h : h * h);
}

/* ======================================================================
   Equation of state (Eq. 3.16 with the floor of Eq. 6.1)
   ====================================================================== */

// floor modes: none; the EOS input floored (rho* = max(rho, rho0)); the density reset (Eq. 6.1
// as printed: rho_i := rho0 when rho_i < rho0, applied by fix sph/xsph; the EOS is floored too)
enum FloorMode { FLOOR_NO = 0, FLOOR_EOS = 1, FLOOR_RESET = 2 };

// Eq. 3.16, B = c^2 rho0 / 7: the thesis prints c^2 rho0/eps with eps = 7 (MODEL.md)
inline double tait_B(double c, double rho0) { return c * c * rho0 / 7.0; }

// Eq. 3.16 + 6.1: P = B [(rho*/rho0)^7 - 1], rho* = max(rho, rho0) with a floor, else rho
inline double tait_pressure(double rho, double rho0, double B, int floor)
{
  const double rs = (floor != FLOOR_NO && rho < rho0) ? rho0 : rho;
  const double x = rs / rho0;
  const double x3 = x * x * x;
  return B * (x3 * x3 * x - 1.0);
}

// P / rho^2, the per-particle factor of the momentum equation (Eq. 3.31)
inline double tait_pfac(double rho, double rho0, double B, int floor)
{
  return tait_pressure(rho, rho0, B, floor) / (rho * rho);
}

// the mechanical (virial) pressure of a particle (thesis Sec. 4.3; MODEL.md "Scenes", the
// drop's Laplace test): P = -(s_xx + s_yy [+ s_zz]) / (d V), V = m / rho, s = the per-atom
// stress x volume of LAMMPS's compute stress/atom (pair part: SPH pressure forces + IPF)
inline double virial_pressure(double trace, int dim, double m, double rho) { return -trace * rho / (dim * m); }

// Eq. 6.1 as printed (floor reset): the density itself is reset to rho0 when below
inline double density_reset(double rho, double rho0) { return rho < rho0 ? rho0 : rho; }

/* ======================================================================
   Momentum, continuity, artificial viscosity, XSPH (Eqs. 3.15, 3.17-3.20, 3.31)
   ====================================================================== */

/* Eq. 3.19: mu_ij = h v_ij.r_ij / (r_ij^2 + 0.01 h^2); inv_den = 1 / (r_ij^2 + 0.01 h^2)
   (shared with delta_rate) */
inline double monaghan_mu(double h, double vdotr, double inv_den) { return h * vdotr * inv_den; }

/* Eqs. 3.17-3.18: Pi_ij = (-alpha cbar mu + beta mu^2) / rhobar for approaching pairs
   (v_ij.r_ij < 0), else 0, written without a branch (mu = 0 for receding pairs).
   alpha_cbar = alpha cbar_ij; inv_rhobar = 1 / rhobar_ij = 2 / (rho_i + rho_j). */
inline double monaghan_pi(double vdotr, double h, double inv_den, double alpha_cbar, double beta,
                          double inv_rhobar)
{
  const double mu = monaghan_mu(h, vdotr < 0.0 ? vdotr : 0.0, inv_den);
  return (-alpha_cbar * mu + beta * mu * mu) * inv_rhobar;
}

// Eq. 3.31, SPH part: f_i = fpair r_ij with fpair = -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) fw
inline double sph_fpair(double mi, double mj, double pfi, double pfj, double piij, double fw)
{
  return -mi * mj * (pfi + pfj + piij) * fw;
}

// Eq. 3.15: drho_i/dt += m_j v_ij . grad_i W_ij = m_j (v_ij . r_ij) fw
inline double continuity_rate(double mj, double vdotr, double fw) { return mj * vdotr * fw; }

/* The share of a solid neighbour j in a liquid particle i's continuity under the pressure
   mirror (P_j := P_i in the momentum equation): 2, as a mirror image of i would count, so that
   the work of the mirrored pressure force, 2 m_i m_j (P_i/rho_i^2) v_ij.grad_i W_ij, equals the
   change of i's internal energy; with a share of 1 (boundary mirror/momentum) the wall pumps
   energy into the liquid next to it (docs/tube.md: 100x the noise).  1 for every other pair. */
inline double mirror_continuity_share(bool mirror, bool i_liquid, bool j_solid)
{
  return (mirror && i_liquid && j_solid) ? 2.0 : 1.0;
}

/* The rest-pressure wall (boundary rest; docs/calibration.md "Wetting"): a solid neighbour
   pushes a liquid particle as the liquid at rest would, with the rest pressure P_w (and
   density rho_w) on both sides of the pair, whatever the particle's own pressure, and stays out
   of its continuity.  The pair force -m_i m_j (2 P_w/rho_w^2) grad_i W_ij then derives from the
   pair potential U = 2 m_i m_j (P_w/rho_w^2) W_ij: the wall is conservative, holds the first layer
   where the liquid's own pressure from inside balances it (one standoff, not one per history
   as the mirror's cushion of continuity gives) and, for the liquid at rest, cancels the truncation
   of its pressure sum at the wall as the mirror does.  Returns P_w / rho_w^2. */
inline double rest_wall_pfac(double P_w, double rho_w) { return P_w / (rho_w * rho_w); }
// U = 2 m_i m_j (P_w/rho_w^2) W_ij, the potential of the rest-pressure wall's pair force
inline double rest_wall_energy(double mi, double mj, double prest, double W) { return 2.0 * mi * mj * prest * W; }

/* The pressure-following wall (boundary adami; Adami, Hu & Adams 2012, J. Comput. Phys. 231,
   7057, their Eq. 27 with a wall at rest): a solid particle w carries the Shepard average of its
   liquid neighbours' pressures plus the hydrostatic part of the body acceleration g,
     P_w = [sum_f P_f W_wf + g . sum_f rho_f r_wf W_wf] / sum_f W_wf,   r_wf = x_w - x_f,
   0 without a liquid neighbour, and the density of the liquid's EOS at that pressure (Eq. 3.16
   inverted).  The pair then uses P_w / rho_w^2 on the solid's side (Eq. 3.31), and the solid
   counts once in the liquid's continuity (0 or 2 times the wall went unstable); that share keeps
   the memory of how a particle came to the wall (docs/calibration.md "Wetting"). */
inline double adami_wall_pressure(double sum_pw, double sum_grw, double sum_w)
{
  return sum_w > 0.0 ? (sum_pw + sum_grw) / sum_w : 0.0;
}
/* The following wall (boundary follow; docs/calibration.md "A wall that follows slowly"): the
   rest-pressure wall (rest_wall_pfac: the solid's P/rho^2 on both sides of the pair, the solid
   outside the liquid's continuity), whose pressure P_w is a state of each solid particle (its
   density, through Eq. 3.16) that relaxes towards the Shepard average of its liquid neighbours'
   pressures, Pbar = sum_f P_f W_wf / sum_f W_wf, over the time tau:
     dP_w/dt = (Pbar - P_w) / tau,   one step: P_w += min(dt / tau, 1) (Pbar - P_w),
   and towards P_dry (the rest wall's P_w) where no liquid is in the support, so that a solid
   the liquid has left forgets it (held, its lowered pressure made the dry solid more wetting
   than a fresh one and a frictionless bridge slid sideways onto it, growing: docs/calibration.md).
   Started at P_dry, tau -> infinity is the rest wall; tau -> 0 is a
   pressure-following wall without the solid in the continuity, which is unstable (a particle
   that comes to the wall expands, and its solids would push less at once). */
inline double follow_wall_pressure(double P_w, double Pbar, double dt_over_tau)
{
  return P_w + (dt_over_tau < 1.0 ? dt_over_tau : 1.0) * (Pbar - P_w);
}
// Eq. 3.16 inverted, rho = rho0 (P/B + 1)^(1/7), its argument kept above 0.01 (P > -0.99 B)
inline double tait_density(double P, double rho0, double B)
{
  return rho0 * std::pow(std::max(P / B + 1.0, 0.01), 1.0 / 7.0);
}

/* Eq. 3.20 in the standard Monaghan sign (MODEL.md corrects the thesis's v_i - v_j):
   xsph_i += m_j w (v_j - v_i),  w = 2 W_ij / (rho_i + rho_j) = W_ij / rhobar_ij */
inline double xsph_weight(double W, double inv_rhobar) { return W * inv_rhobar; }

/* Density diffusion (delta-SPH), Molteni & Colagrossi (2009):
     drho_i/dt += 2 delta h c_ij (rho_j - rho_i) (r_ji . grad_i W_ij) / (r_ij^2 + 0.01 h^2) m_j/rho_j
   with r_ji . grad_i W_ij = -fw r^2.  dhc = delta h c_ij, Vj = m_j / rho_j,
   inv_den = 1 / (r^2 + 0.01 h^2).  The pair's two terms satisfy V_i t_i + V_j t_j = 0:
   sum_i V_i drho_i is conserved (liquid-liquid pairs only). */
inline double delta_rate(double dhc, double rhoi, double rhoj, double Vj, double fw, double rsq,
                         double inv_den)
{
  return 2.0 * dhc * (rhoj - rhoi) * (-fw * rsq) * inv_den * Vj;
}

/* ======================================================================
   Inter-particle force (Eqs. 3.24-3.26), after Li et al. 2018
   ====================================================================== */

/* Eq. 3.24-3.25 for one pair of strength a: returns U(r) = a [C We(r/h1) - D We(r/h2)] and
   sets fpair = -(dU/dr)/r (F_ij = fpair r_ij).  We = cubic_spline, dimensionless (MODEL.md:
   no kernel normalisation inside U). */
inline double ipf_energy_force(double r, double a, double C, double D, double h1, double h2,
                               double &fpair)
{
  // both splines always (selects, no branch: the loops vectorise); with C = 0 the first adds 0
  double we1, g1, we2, g2;
  const double q1 = r / h1;
  cubic_spline(q1, q1 * q1, we1, g1);
  const double q2 = r / h2;
  cubic_spline(q2, q2 * q2, we2, g2);
  // dWe/dr / r = g / h^2
  fpair = -a * (C * g1 / (h1 * h1) - D * g2 / (h2 * h2));
  return a * (C * we1 - D * we2);
}

/* Eq. 3.24-3.25 with C = 0 (the attraction alone): fpair = a D g(q) / h2^2, q = r/h2,
   from q and q^2 (and 1/max(q, 1)); the energy -a D We(q) only when asked.  aD = a D,
   inv_h2sq = 1/h2^2. */
inline double ipf_attraction_fpair(double q, double qsq, double inv_qc, double aD, double inv_h2sq,
                                   double &evdwl, bool energy)
{
  double we, g;
  cubic_spline(q, qsq, inv_qc, we, g);
  if (energy) evdwl = -aD * we;
  return aD * g * inv_h2sq;
}

inline double ipf_attraction_fpair(double q, double qsq, double aD, double inv_h2sq, double &evdwl,
                                   bool energy)
{
  return ipf_attraction_fpair(q, qsq, 1.0 / (q > 1.0 ? q : 1.0), aD, inv_h2sq, evdwl, energy);
}

/* ======================================================================
   Interfacial viscous force (Eqs. 3.27-3.30)
   ====================================================================== */

// Eq. 3.29: eta* = eta L0 / (L0 + 2 Ls)
inline double ivf_etastar(double eta, double L0, double Ls) { return eta * L0 / (L0 + 2.0 * Ls); }

/* Eqs. 3.27, 3.30: the drag coefficient g = S eta* / (L0/2), S the contact area, L0 x 1 m in
   2D (g = 2 eta*, per metre of depth), L0^2 in 3D (g = 2 eta* L0); F_i = -g (v_i - v_j). */
inline double ivf_gamma(double etastar, double L0, int dim)
{
  const double area = dim == 3 ? L0 * L0 : L0;
  return area * etastar / (0.5 * L0);
}

/* The smooth IVF weight w(s) = (1 - s)^4 (1 + 4 s) for s = r / (f L0) < 1, else 0 (the
   Wendland C2 shape of 3D: smooth, compactly supported, w(0) = 1). */
inline double ivf_smooth_shape(double s)
{
  if (s >= 1.0) return 0.0;
  const double a = 1.0 - s;
  const double a2 = a * a;
  return a2 * a2 * (1.0 + 4.0 * s);
}

/* The smooth IVF's contact (MODEL.md, "Interfacial viscous force": one contact area per
   interfacial particle).  s_i = sum_{solid j} w(r_ij / (f L0)) is the weight sum of a liquid
   particle i; the pair's drag is g w / max(s_i, s_ref), so that a particle as close to the
   solid as the contact distance d L0, or closer, feels exactly one contact (the drag of
   Eq. 3.30 with one solid neighbour, however the solid's particles sit around it), and one
   further away a fraction s_i / s_ref < 1 that fades smoothly to 0 at f L0.  s_ref is the
   weight sum of a particle at d L0 above a flat square lattice of spacing L0 (columns
   aligned; solid rows at depths d + m, m >= 0, lateral offsets n in Z, or Z^2 in 3D):
     s_ref = sum_{m >= 0} sum_n w( sqrt(|n|^2 + (d + m)^2) / f )
   (every length in units of L0; finite: w = 0 beyond 1).  Eq. 3.30's step at exactly L0 sits
   where the lattice puts the first liquid column, and the energy-consistent mirror holds the
   first layer at 1.4 +- 0.1 L0 from the lattice (docs/tube.md): the step never reaches it. */
inline double ivf_contact_weight(double f, double d, int dim)
{
  const int nmax = (int) std::ceil(f) + 1;
  double sum = 0.0;
  for (int m = 0; d + m < f; m++)
    for (int n1 = -nmax; n1 <= nmax; n1++) {
      const int n2lo = dim == 3 ? -nmax : 0, n2hi = dim == 3 ? nmax : 0;
      for (int n2 = n2lo; n2 <= n2hi; n2++) {
        const double r = std::sqrt((double) (n1 * n1 + n2 * n2) + (d + m) * (d + m));
        sum += ivf_smooth_shape(r / f);
      }
    }
  return sum;
}

// the smooth drag factor of one pair: w / max(s_i, s_ref) (s_i: the liquid particle's sum)
inline double ivf_contact_share(double w, double s_liquid, double s_ref)
{
  return w / (s_liquid > s_ref ? s_liquid : s_ref);
}

/* Eq. 3.30 (tangential = false) or Eq. 3.28's tangential shear (tangential = true: the part of
   v_ij perpendicular to r_ij): F_i = -gw dv, gw = g (hard step) or g w / max(s_i, s_ref) (smooth). */
inline void ivf_force(double gw, double dvx, double dvy, double dvz, double delx, double dely,
                      double delz, double rsq, bool tangential, double &fx, double &fy, double &fz)
{
  if (tangential && rsq > 0.0) {
    const double s = (dvx * delx + dvy * dely + dvz * delz) / rsq;
    dvx -= s * delx;
    dvy -= s * dely;
    dvz -= s * delz;
  }
  fx = -gw * dvx;
  fy = -gw * dvy;
  fz = -gw * dvz;
}

/* ======================================================================
   Repulsive boundary force (MODEL.md, after Monaghan & Kajtar 2009)
   F_ij / m_i = (K / beta_w) (r_ij / r^2) Wt(r / h_w) 2 m_j / (m_i + m_j)
   ====================================================================== */

// Wt(q) = (1 + 2.5 q + 2 q^2)(2 - q)^5 for q < 2, else 0
inline double mk_wall(double q)
{
  if (q >= 2.0) return 0.0;
  const double a = 2.0 - q;
  const double a2 = a * a;
  return (1.0 + 2.5 * q + 2.0 * q * q) * a2 * a2 * a;
}

/* G(q) = integral_q^2 Wt(s)/s ds, so that F(r) = pre Wt(q)/r derives from U(r) = pre G(r/h_w).
   Wt(s) = 32 - 56 s^2 + 70 s^4 - 56 s^5 + 17.5 s^6 - 2 s^7 = sum_k a_k s^k, so
   G(q) = a_0 ln(2/q) + sum_{k>=1} a_k (2^k - q^k)/k. */
inline double mk_wall_potential(double q)
{
  if (q >= 2.0) return 0.0;
  static const double a[8] = {32.0, 0.0, -56.0, 0.0, 70.0, -56.0, 17.5, -2.0};
  double g = a[0] * std::log(2.0 / q);
  double qk = 1.0, tk = 1.0;
  for (int k = 1; k < 8; k++) {
    qk *= q;
    tk *= 2.0;
    g += a[k] * (tk - qk) / k;
  }
  return g;
}

// the prefactor pre = mu K / beta_w, mu = 2 m_i m_j / (m_i + m_j)
inline double wall_prefactor(double K, double beta_w, double mi, double mj)
{
  return 2.0 * mi * mj / (mi + mj) * K / beta_w;
}

// returns U(r) = pre G(r/h_w) (if energy) and sets fpair = F/r = pre Wt(q) / r^2
inline double wall_energy_force(double r, double rsq, double pre, double inv_hw, double &fpair,
                                bool energy)
{
  const double q = r * inv_hw;
  fpair = pre * mk_wall(q) / rsq;
  return energy ? pre * mk_wall_potential(q) : 0.0;
}

/* The liquid-solid core: the repulsive part of Eq. 3.25 for a liquid-solid pair, acting from
   the solid's skin (MODEL.md, "Repulsive boundary force": what holds the first layer must not
   depend on the pressure, conserve energy and exert no tangential force on a flat wall):
     U(r) = A We(r / h_c),   A = alpha2 C_w  (J),   We the spline of Eq. 3.26 (zero beyond 2 h_c)
   returns U (if energy) and sets fpair = -(dU/dr)/r = -A g(q) / h_c^2 (> 0: repulsive). */
inline double wall_core_energy_force(double r, double A, double inv_hc, double &fpair, bool energy)
{
  const double q = r * inv_hc;
  double we, g;
  cubic_spline(q, q * q, we, g);
  fpair = -A * g * inv_hc * inv_hc;
  return energy ? A * we : 0.0;
}

/* ======================================================================
   Contact-line friction (molecular-kinetic theory, Blake & Haynes 1969; not in the thesis:
   docs/fix_sph_clfriction.md).  Per unit length of contact line the liquid there feels
   F = -zeta v_cl (v_cl its speed along the solid), so that at steady motion the unbalanced
   Young force balances it:  gamma (cos theta_s - cos theta_d) = zeta v_cl   (MKT, linear).
   ====================================================================== */

/* The vapour fraction's volume kernel: the 2D Wendland C2 shape w(s) of the smooth IVF
   normalised over its reach R,  W(r) = 7 w(r/R) / (pi R^2)  (int_0^1 w(s) s ds = 1/14), so
   that sum_j V_j W_ij = 1 inside the liquid and phi_i = 1 - sum_j V_j W_ij is the fraction of
   the particle's neighbourhood that is vapour (0 in the bulk and at a wall, ~0.5 on a flat
   free surface). */
inline double clf_volume_kernel(double r, double R)
{
  return 7.0 * ivf_smooth_shape(r / R) / (M_PI * R * R);
}

// dW/dr of clf_volume_kernel: w'(s) = -20 s (1 - s)^3
inline double clf_volume_kernel_dr(double r, double R)
{
  const double s = r / R;
  if (s >= 1.0) return 0.0;
  const double a = 1.0 - s;
  return -140.0 * s * a * a * a / (M_PI * R * R * R);
}

/* The contact-line density of a liquid particle: with the smoothed colour gradients of the
   liquid and of the solid, G_l = sum_{liquid j} V_j grad_i W_ij and G_s likewise over the
   solid, delta_cl = |G_l x G_s|.  It vanishes in the bulk, along a wetted wall (G_l parallel
   to G_s) and on a free surface away from the solid (G_s = 0), and is largest where the free
   surface meets the solid; for two straight interfaces the plane integral of |grad C_l x
   grad C_s| is exactly 1 whatever the angle between them (the 2D delta-function identity). */
inline double clf_line_density(double glx, double gly, double gsx, double gsy)
{
  return std::fabs(glx * gsy - gly * gsx);
}

/* The weight of a neighbour's contact-line density in a particle's contact-line total Q_i:
   1 within half the reach, then falling smoothly to 0 at the reach (the shape of the smooth
   IVF), so that a share never jumps when a neighbour crosses the reach. */
inline double clf_cluster_weight(double s)
{
  return s <= 0.5 ? 1.0 : ivf_smooth_shape(2.0 * s - 1.0);
}

/* The friction's drag over one step, backward Euler together with the particle's other forces
   F_o:  F = -G/(1 + x) (dv + dt F_o / m),  x = G dt / m  (G in kg/s per metre of depth in 2D).
   At a steady state (dv constant) it gives F_o = G dv exactly - the force balance of the MKT
   law, whatever x - and with F_o = 0 dv falls by 1/(1 + x) per step, never overshooting: no
   time-step limit follows from zeta.  (The exact exponential decay of dv alone would, at
   x ~ 1, hold a steadily pushed particle with only (1 - e^-x)/x of the drag.)  Returns G/(1 + x). */
inline double clf_drag_coefficient(double G, double dt, double m)
{
  return G / (1.0 + G * dt / m);
}

/* ======================================================================
   Time-step limits (Eqs. 3.21-3.23 and the explicit IVF)
   ====================================================================== */

inline double dt_cfl(double h, double cmax, double umax) { return 0.25 * h / (cmax + umax); }    // Eq. 3.21
// the decks' step: factor x Eq. 3.21 for the liquid at rest (u = 0), (factor 0.25) h / c
inline double dt_cfl_rest(double h, double c, double factor) { return factor * 0.25 * h / c; }
inline double dt_force(double h, double amax) { return 0.25 * std::sqrt(h / amax); }             // Eq. 3.22
inline double dt_viscous(double h, double nu) { return 0.125 * h * h / nu; }                     // Eq. 3.23
// MODEL.md's rough 2D estimate of the AV's kinematic viscosity, nu ~ alpha c h / 8
/* The liquid's rest density: the SPH pressure that holds the IPF cohesion compresses the
   default liquid (alpha1 = 5.42e-4 J at L0ref, c = 42 m/s) by 1.04% at L0ref (slab, measured
   1010.4 kg/m3; docs/calibration.md), the excess ~ 1/L0 as the IPF strength a1 ~ L0 over L0^2.
   Decks start the liquid there, which spares the initial collapse. */
inline double rest_density(double rho0, double L0, double L0ref)
{
  // rounded as the decks' formula rho0*(1.0+0.0104/res) was (volatile: no fused multiply-add)
  volatile double factor = 1.0 + 0.0104 / (L0 / L0ref);
  return rho0 * factor;
}

inline double nu_estimate(double alpha, double c, double h) { return alpha * c * h / 8.0; }

/* Plane Poiseuille flow between no-slip walls a distance W apart, driven by a body force g per
   unit mass: u(y) = g y (W - y) / (2 nu), u_max = g W^2 / (8 nu); the force for a u_max. */
inline double poiseuille_body_force(double nu, double umax, double W) { return 8.0 * nu * umax / (W * W); }
// the IVF number g dt / m (2 eta* dt / m in 2D) and the limit that keeps it <= 0.1
inline double ivf_number(double g, double dt, double m) { return g * dt / m; }
inline double dt_ivf(double m, double g) { return 0.1 * m / g; }

/* ======================================================================
   Particle spacing of a type, L0 = (m / rho0)^(1/d)  (Table 3.1: m0 = rho0 L0^2 x 1 m in 2D)
   ====================================================================== */

inline double spacing_from_mass(double m, double rho0, int dim)
{
  return dim == 3 ? std::cbrt(m / rho0) : std::sqrt(m / rho0);
}

}    // namespace CapsphModel

#endif

/* capsph: kernel functions shared by the styles (MODEL.md, "Kernel", Eq. 3.7;
   "Inter-particle force", Eq. 3.26; "Repulsive boundary force").
   Every SPH kernel is W(r,h) = sigma_d / h^d * f(q), q = r/h, with support
   q <= support().  For the pair loops the styles need
     W          = norm * f(q)
     (dW/dr)/r  = norm / h^2 * f'(q)/q     (so grad_i W_ij = ((dW/dr)/r) * (x_i - x_j))
   where norm = sigma_d / h^d.  Styles never include each other; all they share
   lives here. */
#ifndef CAPSPH_KERNELS_H
#define CAPSPH_KERNELS_H

#include <cmath>
#include <cstring>

namespace CapsphKernel {

enum Kind { GAUSSIAN = 0, WENDLAND2 = 1, CUBIC = 2 };

/* Gaussian, Eq. 3.7 corrected: W = exp(-q^2) / (pi h^2) in 2D, / (pi^1.5 h^3) in 3D.
   The thesis prints 1/(h sqrt(pi)), the 1D factor (MODEL.md). Truncated at 3h by
   default; the truncation at 3h loses 1.2e-4 of the normalisation in 2D, 4.4e-4 in 3D. */
struct Gaussian {
  static double sigma(int dim) { return dim == 3 ? 1.0 / (M_PI * std::sqrt(M_PI)) : 1.0 / M_PI; }
  static double default_support() { return 3.0; }
  // from q^2: f and g = f'(q)/q = -2 exp(-q^2), one exp and no square root
  static inline void eval(double qsq, double &f, double &g)
  {
    f = std::exp(-qsq);
    g = -2.0 * f;
  }
};

/* Wendland C2, support 2h: f = (1 - q/2)^4 (1 + 2q); sigma = 7/(4 pi) (2D), 21/(16 pi) (3D) */
struct Wendland2 {
  static double sigma(int dim) { return dim == 3 ? 21.0 / (16.0 * M_PI) : 7.0 / (4.0 * M_PI); }
  static double default_support() { return 2.0; }
  // f'(q) = -5 q (1 - q/2)^3, so g = f'(q)/q = -5 (1 - q/2)^3
  static inline void eval(double qsq, double &f, double &g)
  {
    const double q = std::sqrt(qsq);
    if (q >= 2.0) {
      f = g = 0.0;
      return;
    }
    const double a = 1.0 - 0.5 * q;
    const double a3 = a * a * a;
    f = a3 * a * (1.0 + 2.0 * q);
    g = -5.0 * a3;
  }
};

/* Cubic spline (Monaghan & Lattanzio), support 2h; sigma = 10/(7 pi) (2D), 1/pi (3D) */
struct Cubic {
  static double sigma(int dim) { return dim == 3 ? 1.0 / M_PI : 10.0 / (7.0 * M_PI); }
  static double default_support() { return 2.0; }
  static inline void eval(double qsq, double &f, double &g)
  {
    const double q = std::sqrt(qsq);
    if (q < 1.0) {
      f = 1.0 - 1.5 * qsq + 0.75 * qsq * q;
      g = -3.0 + 2.25 * q;
    } else if (q < 2.0) {
      const double a = 2.0 - q;
      f = 0.25 * a * a * a;
      g = -0.75 * a * a / q;
    } else {
      f = g = 0.0;
    }
  }
};

inline int kind_from_name(const char *name)
{
  if (strcmp(name, "gaussian") == 0) return GAUSSIAN;
  if (strcmp(name, "wendland2") == 0 || strcmp(name, "wendland") == 0) return WENDLAND2;
  if (strcmp(name, "cubic") == 0) return CUBIC;
  return -1;
}

inline const char *name_of(int kind)
{
  return kind == GAUSSIAN ? "gaussian" : (kind == WENDLAND2 ? "wendland2" : "cubic");
}

inline double sigma_of(int kind, int dim)
{
  return kind == GAUSSIAN ? Gaussian::sigma(dim)
                          : (kind == WENDLAND2 ? Wendland2::sigma(dim) : Cubic::sigma(dim));
}

inline double default_support_of(int kind)
{
  return kind == GAUSSIAN ? Gaussian::default_support()
                          : (kind == WENDLAND2 ? Wendland2::default_support() : Cubic::default_support());
}

/* IPF spline We(q), Eq. 3.26, dimensionless (no normalisation inside U, MODEL.md):
   1 - 1.5 q^2 + 0.75 q^3 (q <= 1), 0.25 (2 - q)^3 (1 < q <= 2), 0 beyond.
   Returns We and dWe/dq. */
inline void ipf_spline(double q, double &we, double &dwe)
{
  if (q <= 1.0) {
    we = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    dwe = -3.0 * q + 2.25 * q * q;
  } else if (q <= 2.0) {
    const double a = 2.0 - q;
    we = 0.25 * a * a * a;
    dwe = -0.75 * a * a;
  } else {
    we = 0.0;
    dwe = 0.0;
  }
}

/* Monaghan & Kajtar (2009) wall function Wt(q) = (1 + 2.5 q + 2 q^2)(2 - q)^5, q < 2 */
inline double mk_wall(double q)
{
  if (q >= 2.0) return 0.0;
  const double a = 2.0 - q;
  const double a2 = a * a;
  return (1.0 + 2.5 * q + 2.0 * q * q) * a2 * a2 * a;
}

/* G(q) = integral_q^2 Wt(s)/s ds, so that the wall force F(r) = (mu K/beta) Wt(q)/r
   derives from the potential U(r) = (mu K/beta) G(r/h_w).  Expanded,
   Wt(s) = 32 - 56 s^2 + 70 s^4 - 56 s^5 + 17.5 s^6 - 2 s^7 = sum_k a_k s^k, and
   G(q) = a_0 ln(2/q) + sum_{k>=1} a_k (2^k - q^k)/k. */
inline double mk_wall_potential(double q)
{
  if (q >= 2.0) return 0.0;
  // coefficients of (1 + 2.5 s + 2 s^2)(2 - s)^5, lowest power first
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

}    // namespace CapsphKernel

#endif

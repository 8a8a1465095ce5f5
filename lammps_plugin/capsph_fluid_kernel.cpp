/* capsph: the force loop of the SPH fluid (pair_style sph/tait and sph/capillary).
   ONE pass over ONE half neighbour list, re-ordered once per rebuild into runs of one
   j type (CapsphFluidBase::sort_list), so that each run reads one coefficient set and
   the pair kind is data, never a branch.  Per pair, one square root and:
     continuity (Eq. 3.15), pressure + Monaghan viscosity (Eqs. 3.16-3.19, 3.31), the XSPH
     sum (Eq. 3.20), delta-SPH (Molteni & Colagrossi 2009), the IPF (Eqs. 3.24-3.26), the
     IVF (Eqs. 3.27-3.30) and the wall force (Monaghan & Kajtar 2009),
   every formula from capsph_model.h.  Each run is split at the build into contact pairs
   (within the IVF's or the wall's reach: every term, a plain loop), near pairs (SPH and
   IPF) and far pairs (IPF alone), the last two in chunks of an `omp simd` loop (gathers, the
   pair terms into a buffer) and a scalar loop that adds the j parts.  The loop is templated
   on the kernel, z or not, the IPF form (none, attraction, core), delta-SPH and the solid
   terms, so that a term that is off costs nothing.  Steps that tally per-atom energy or a
   pair virial take a plain loop over every pair with the same pair function. */

#include "capsph_fluid_base.h"

#include "capsph_api.h"
#include "capsph_model.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace CapsphModel;

/* a plugin built for any x86-64 (CMakeLists.txt: CAPSPH_ARCH empty) carries the fast loop for
   AVX-512, for AVX2 + FMA and for the baseline, and the loader picks the one the CPU runs */
#if defined(CAPSPH_DISPATCH)
#define CAPSPH_LOOP_TARGETS __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define CAPSPH_LOOP_TARGETS
#endif

namespace {

struct Consts {
  double h, ih, ihsq, norm, gnorm, eps_h2;      // kernel: q = r/h, W = norm f, fw = gnorm g
  double C, D, h1, h2, ih2, ih2sq;              // IPF globals
};

struct IAtom {
  double x, y, z, vx, vy, vz, rho, pf, V;       // V = m_i / rho_i (delta-SPH)
  double ws;                                    // smooth IVF: s_i (0 if unused)
};

struct PairOut {
  double fpair;               // central force / r: F_ij = fpair r_ij
  double fvx, fvy, fvz;       // the IVF (non-central)
  double drho_i, drho_j;      // continuity (+ delta-SPH) of i and j
  double wx;                  // XSPH weight w of Eq. 3.20 (0 for pairs with a solid)
  double evdwl;               // IPF + wall energy (ENERGY only)
};

// the IPF alone (IPF = 1 attraction, 2 with the core): fpair = -(dU/dr)/r, Eqs. 3.24-3.26
template <int IPF> inline double ipf_fpair(const Consts &k, double alpha, double rsq, double &e)
{
  const double r = std::sqrt(rsq);
  double fpair = 0.0;
  e = 0.0;
  if (IPF == 2) e = ipf_energy_force(r, alpha, k.C, k.D, k.h1, k.h2, fpair);
  else if (IPF == 1) fpair = ipf_attraction_fpair(r * k.ih2, rsq * k.ih2sq, alpha * k.D, k.ih2sq, e, true);
  return fpair;
}

/* every term of one pair, from capsph_model.h; all cutoffs are multipliers or vanish
   by themselves at the cutoff (compact splines), so the body has no branch */
template <class K, int IPF, bool DELTA, bool SOLID, bool ENERGY>
inline void fluid_pair(const Consts &k, const CapsphPairCoeff &c, const IAtom &a, double dx,
                       double dy, double dz, double rsq, double dvx, double dvy, double dvz,
                       double rhoj, double pfj, double wsj, PairOut &o)
{
  const double r = std::sqrt(rsq);
  // SPH: W and fw = (dW/dr)/r of the kernel, inside its support only
  double wf, wg;
  K::eval(r * k.ih, rsq * k.ihsq, wf, wg);
  const double in = rsq < c.cut_sph_sq ? 1.0 : 0.0;
  const double W = in * k.norm * wf;
  const double fw = in * k.gnorm * wg;
  const double vdotr = dvx * dx + dvy * dy + dvz * dz;
  // the pair's reciprocals from one division: 1/(r^2 + 0.01 h^2) (Eq. 3.19), 1/rhobar
  // (Eqs. 3.18, 3.20) and, for the IPF, 1/max(q2, 1) (Eq. 3.26)
  const double q2 = r * k.ih2;
  const double den = rsq + k.eps_h2, rsum = a.rho + rhoj, qc = IPF == 1 && q2 > 1.0 ? q2 : 1.0;
  const double rec = 1.0 / (den * rsum * qc);
  const double inv_den = rec * rsum * qc;
  const double inv_rhobar = 2.0 * rec * den * qc;
  const double inv_qc = rec * den * rsum;
  // the pressure terms the pair sees (liquid, mirrored into a solid, floored at a wall)
  const double pi_ = std::max(c.wii * a.pf + c.wij * pfj + c.prest, c.pmin);
  const double pj_ = std::max(c.wji * a.pf + c.wjj * pfj + c.prest, c.pmin);
  const double piij = monaghan_pi(vdotr, k.h, inv_den, c.ac, c.beta, inv_rhobar);
  double fpair = sph_fpair(c.mi, c.mj, pi_, pj_, piij, fw);
  o.drho_i = c.dsi * continuity_rate(c.mj, vdotr, fw);    // the mirror's solid counts twice
  o.drho_j = c.dsj * continuity_rate(c.mi, vdotr, fw);
  o.wx = c.xsph * xsph_weight(W, inv_rhobar);
  if (DELTA) {
    o.drho_i += delta_rate(c.dhc, a.rho, rhoj, c.mj / rhoj, fw, rsq, inv_den);
    o.drho_j += delta_rate(c.dhc, rhoj, a.rho, a.V, fw, rsq, inv_den);
  }
  // IPF (IPF = 0 none, 1 attraction alone, 2 with the core): zero beyond 2 h2
  // (2 max(h1, h2) with the core) by the spline itself
  // the rest and the following wall's potential at the P/rho^2 both sides see (pi_ = pj_)
  o.evdwl = ENERGY && (c.prest != 0.0 || c.follow != 0.0) ? rest_wall_energy(c.mi, c.mj, pi_, W) : 0.0;
  if (IPF == 2) {
    double fi;
    const double e = ipf_energy_force(r, c.alpha_ipf, k.C, k.D, k.h1, k.h2, fi);
    fpair += fi;
    if (ENERGY) o.evdwl += e;
  } else if (IPF == 1) {
    double e = 0.0;
    fpair += ipf_attraction_fpair(q2, rsq * k.ih2sq, inv_qc, c.alpha_ipf * k.D, k.ih2sq, e, ENERGY);
    if (ENERGY) o.evdwl += e;
  }
  o.fvx = o.fvy = o.fvz = 0.0;
  if (SOLID) {
    // IVF: the hard step r <= L0 of Eq. 3.30, or the smooth weight with one contact per
    // interfacial particle (w / max(s_liquid, s_ref), capsph_model.h)
    const double gw = c.inv_reach > 0.0
        ? c.gamma * ivf_contact_share(ivf_smooth_shape(r * c.inv_reach), c.liq_i != 0.0 ? a.ws : wsj, c.sref)
        : (rsq <= c.cut_ivf_sq ? c.gamma : 0.0);
    ivf_force(gw, dvx, dvy, dvz, dx, dy, dz, rsq, c.tangential != 0.0, o.fvx, o.fvy, o.fvz);
    // wall force: Wt vanishes at r = 2 h_w; pre = 0 for pairs without it
    double fwl;
    const double e = wall_energy_force(r, rsq, c.wall_pre, c.inv_hw, fwl, ENERGY && c.wall_pre != 0.0);
    fpair += c.wall_pre != 0.0 ? fwl : 0.0;
    if (ENERGY) o.evdwl += e;
    // the liquid-solid core (Eq. 3.25's repulsive part, from the skins): A = 0 for pairs without
    if (c.core_a != 0.0) {
      double fc;
      const double ec = wall_core_energy_force(r, c.core_a, c.inv_hc, fc, ENERGY);
      fpair += fc;
      if (ENERGY) o.evdwl += ec;
    }
  }
  o.fpair = fpair;
}

/* the pair parts of j from one chunk of a vector loop, added to j by the scalar loop after it
   (CHUNK pairs: the buffer stays in the L1 cache) */
constexpr int CHUNK = 64;
struct PairBuffer {
  alignas(64) double fx[CHUNK], fy[CHUNK], fz[CHUNK], drho[CHUNK], sx[CHUNK], sy[CHUNK], sz[CHUNK];
};

// the i sums of a pair loop, and the arrays the plain loops write
struct ISums {
  double fx = 0.0, fy = 0.0, fz = 0.0, drho = 0.0, sx = 0.0, sy = 0.0, sz = 0.0;
};
struct Arrays {
  const double *x, *v, *rho, *pf;
  double *f, *drho, *xs;    // xs = nullptr: no XSPH sum
  int nlocal, newton;
  const double *ws;         // smooth IVF weight sums (nullptr: none)
};

/* the j parts of one chunk (Newton's third law; not for a ghost j with newton off): the
   force, and for SPH pairs (SPH = true) the continuity rate and the XSPH sum */
template <int DIM, bool SPH>
inline void add_j_parts(const PairBuffer &buf, const int *jc, int n, const Arrays &A)
{
  for (int t = 0; t < n; t++) {
    const int j = jc[t];
    if (!A.newton && j >= A.nlocal) continue;
    A.f[3 * j] -= buf.fx[t];
    A.f[3 * j + 1] -= buf.fy[t];
    if (DIM == 3) A.f[3 * j + 2] -= buf.fz[t];
    if (!SPH) continue;
    A.drho[j] += buf.drho[t];
    if (A.xs) {
      A.xs[3 * j] += buf.sx[t];
      A.xs[3 * j + 1] += buf.sy[t];
      if (DIM == 3) A.xs[3 * j + 2] += buf.sz[t];
    }
  }
}

/* one pair with every term and z: the i sums, the j parts (Newton's third law; not for a
   ghost j with newton off); returns the pair's output (for per-pair tallies) */
template <class K, int IPF, bool DELTA, bool ENERGY>
inline PairOut full_pair(const Consts &k, const CapsphPairCoeff &c, const IAtom &a, int j, const Arrays &A,
                         ISums &si, double d[3])
{
  d[0] = a.x - A.x[3 * j];
  d[1] = a.y - A.x[3 * j + 1];
  d[2] = a.z - A.x[3 * j + 2];
  const double dvx = a.vx - A.v[3 * j], dvy = a.vy - A.v[3 * j + 1], dvz = a.vz - A.v[3 * j + 2];
  PairOut o;
  fluid_pair<K, IPF, DELTA, true, ENERGY>(k, c, a, d[0], d[1], d[2], d[0] * d[0] + d[1] * d[1] + d[2] * d[2],
                                          dvx, dvy, dvz, A.rho[j], A.pf[j], A.ws ? A.ws[j] : 0.0, o);
  const double fx = d[0] * o.fpair + o.fvx, fy = d[1] * o.fpair + o.fvy, fz = d[2] * o.fpair + o.fvz;
  si.fx += fx;
  si.fy += fy;
  si.fz += fz;
  si.drho += o.drho_i;
  si.sx -= c.mj * o.wx * dvx;
  si.sy -= c.mj * o.wx * dvy;
  si.sz -= c.mj * o.wx * dvz;
  if (!A.newton && j >= A.nlocal) return o;
  A.f[3 * j] -= fx;
  A.f[3 * j + 1] -= fy;
  A.f[3 * j + 2] -= fz;
  A.drho[j] += o.drho_j;
  if (A.xs) {
    A.xs[3 * j] += c.mi * o.wx * dvx;
    A.xs[3 * j + 1] += c.mi * o.wx * dvy;
    A.xs[3 * j + 2] += c.mi * o.wx * dvz;
  }
  return o;
}

}    // namespace

/* ---------------------------------------------------------------------- */

void CapsphFluidBase::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_arrays();
  if (pc_dirty) build_pair_table();
  if (neighbor->ago == 0 || sorted_inum != list->inum) sort_list();

  // P_i / rho_i^2 for local and ghost atoms (Eq. 3.16 + 6.1; ghost rho comes with atom_style sph)
  const double *rho = atom->rho;
  const int *type = atom->type;
  const double *typeset = table.t(t_typeset), *rho0 = table.t(t_rho0), *c = table.t(t_c);
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    const int t = type[i];
    pfac[i] = typeset[t] != 0.0 ? tait_pfac(rho[i], rho0[t], tait_B(c[t], rho0[t]), floor_mode) : 0.0;
  }
  if (xsph_flag) {
    const int n = force->newton_pair ? nall : atom->nlocal;
    for (int i = 0; i < n; i++) xsph[i][0] = xsph[i][1] = xsph[i][2] = 0.0;
  }
  if (any_smooth_ivf) ivf_weight_pass();
  if (any_adami) adami_wall_pressures();    // the solids' P/rho^2 (boundary adami)

  // the fast path adds the global energy by a pass of its own (the global virial comes from
  // fdotr); per-atom energy or virial, or a pair virial (newton off), take the tally path
  const int tally = eflag_atom || vflag_either;
  switch (kernel) {
    case GAUSSIAN: eval_kernel<Gaussian>(tally); break;
    case WENDLAND2: eval_kernel<Wendland2>(tally); break;
    default: eval_kernel<Cubic>(tally); break;
  }

  comm_stage = 0;
  if (xsph_flag && force->newton_pair) CapsphAPI::reverse_comm_pair(this, comm);
  if (vflag_fdotr) virial_fdotr_compute();
}

template <class K> void CapsphFluidBase::eval_kernel(int tally)
{
  bool ipf_any = false, solid_any = offplane;    // off-plane pairs take the contact loop
  for (const auto &q : pc) {
    ipf_any = ipf_any || q.alpha_ipf != 0.0;
    solid_any = solid_any || q.solid_terms;
  }
  const int ipf = ipf_any ? (ipf_C != 0.0 ? 2 : 1) : 0;
  if (tally) {
    if (ipf == 2) eval_tally<K, 2>();
    else eval_tally<K, 1>();
    return;
  }
  const int inum = list->inum;
  const bool dlt = delta > 0.0;
  // one instance per (z or not, IPF form, delta-SPH, solid terms anywhere); DIM = 2 drops z
  // (2D with every atom at one z), DIM = 3 keeps it (3D, or 2D with atoms off one z)
#define CAPSPH_EVAL(DIM, IPF)                                                    \
  do {                                                                           \
    if (dlt) {                                                                   \
      if (solid_any) eval_fast<K, DIM, IPF, true, true>(0, inum);                \
      else eval_fast<K, DIM, IPF, true, false>(0, inum);                         \
    } else {                                                                     \
      if (solid_any) eval_fast<K, DIM, IPF, false, true>(0, inum);               \
      else eval_fast<K, DIM, IPF, false, false>(0, inum);                        \
    }                                                                            \
  } while (0)
  if (!flat) {
    if (ipf == 2) CAPSPH_EVAL(3, 2);
    else if (ipf == 1) CAPSPH_EVAL(3, 1);
    else CAPSPH_EVAL(3, 0);
  } else {
    if (ipf == 2) CAPSPH_EVAL(2, 2);
    else if (ipf == 1) CAPSPH_EVAL(2, 1);
    else CAPSPH_EVAL(2, 0);
  }
#undef CAPSPH_EVAL
}

static Consts loop_consts(int kernel, double h, int dim, double C, double D, double h1f, double h2f)
{
  Consts k;
  k.h = h;
  k.ih = 1.0 / h;
  k.ihsq = k.ih * k.ih;
  k.norm = kernel_norm(kernel, h, dim);
  k.gnorm = k.norm * k.ihsq;
  k.eps_h2 = 0.01 * h * h;    // Eq. 3.19
  k.C = C;
  k.D = D;
  k.h1 = h1f * h;
  k.h2 = h2f * h;
  k.ih2 = 1.0 / k.h2;
  k.ih2sq = k.ih2 * k.ih2;
  return k;
}

/* ----------------------------------------------------------------------
   fast path: per run of one j type, its contact pairs (every term, a plain loop), its near
   pairs (SPH + IPF) and its far pairs (IPF alone) in omp-simd loops that add the j parts as
   they go; the i sums are reduced in registers
------------------------------------------------------------------------- */

template <class K, int DIM, int IPF, bool DELTA, bool SOLID>
CAPSPH_LOOP_TARGETS void CapsphFluidBase::eval_fast(int ii_begin, int ii_end)
{
  const double *const __restrict xx = atom->x[0];
  const double *const __restrict vv = atom->vest[0];
  double *const __restrict ff = atom->f[0];
  const double *const __restrict rho = atom->rho;
  double *const __restrict drho = atom->drho;
  const double *const __restrict pf = pfac;
  double *const __restrict xs = xsph[0];
  const int *const __restrict type = atom->type;
  const int *const __restrict ilist = list->ilist;
  const int *const __restrict js_all = jsorted.data();
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int do_xsph = xsph_flag;
  const int n1 = atom->ntypes + 1;
  const Consts k = loop_consts(kernel, h, domain->dimension, ipf_C, ipf_D, ipf_h1f, ipf_h2f);

  const Arrays arr = {xx, vv, rho, pf, ff, drho, do_xsph ? xs : nullptr, nlocal, newton_pair,
                      any_smooth_ivf ? ivf_wsum : nullptr};

  PairBuffer buf;
  for (int ii = ii_begin; ii < ii_end; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    IAtom a;
    a.x = xx[3 * i];
    a.y = xx[3 * i + 1];
    a.z = xx[3 * i + 2];
    a.vx = vv[3 * i];
    a.vy = vv[3 * i + 1];
    a.vz = vv[3 * i + 2];
    a.rho = rho[i];
    a.pf = pf[i];
    a.V = atom->mass[itype] / a.rho;
    a.ws = any_smooth_ivf ? ivf_wsum[i] : 0.0;
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0, sxi = 0.0, syi = 0.0, szi = 0.0;

    for (int s = segstart[ii]; s < segstart[ii + 1]; s++) {
      const int *sg = &seg[5 * s];    // jtype, then the contact, near and far pairs' bounds
      const CapsphPairCoeff c = pc[itype * n1 + sg[0]];
      const int *const __restrict js = js_all;

      // contact pairs (within the IVF's or the wall's reach, or types at different z): every
      // term, with z, a plain loop
      if (SOLID) {
        ISums ci;
        double d[3];
        for (int q = sg[1]; q < sg[2]; q++) full_pair<K, IPF, DELTA, false>(k, c, a, js[q], arr, ci, d);
        fxi += ci.fx;
        fyi += ci.fy;
        fzi += ci.fz;
        drhoi += ci.drho;
        sxi += ci.sx;
        syi += ci.sy;
        szi += ci.sz;
      }

      /* near pairs (within the SPH support): SPH and IPF; far pairs (beyond it until the next
         build): the IPF alone.  Each in chunks of two loops: an `omp simd` loop that gathers
         the j and computes the pairs into a buffer (a vector loop on any x86-64, since it
         stores nothing through j), then a scalar loop that adds the j parts (AVX2 and older
         have no scatter store, which kept the one-loop form scalar there) */
      for (int q0 = sg[2]; q0 < sg[3]; q0 += CHUNK) {
        const int n = std::min(CHUNK, sg[3] - q0);
        const int *const __restrict jc = js + q0;
#pragma omp simd reduction(+ : fxi, fyi, fzi, drhoi, sxi, syi, szi)
        for (int t = 0; t < n; t++) {
          const int j = jc[t];
          const double dx = a.x - xx[3 * j], dy = a.y - xx[3 * j + 1];
          const double dz = DIM == 3 ? a.z - xx[3 * j + 2] : 0.0;
          const double dvx = a.vx - vv[3 * j], dvy = a.vy - vv[3 * j + 1];
          const double dvz = DIM == 3 ? a.vz - vv[3 * j + 2] : 0.0;
          PairOut o;
          fluid_pair<K, IPF, DELTA, false, false>(k, c, a, dx, dy, dz, dx * dx + dy * dy + dz * dz, dvx, dvy,
                                                   dvz, rho[j], pf[j], 0.0, o);
          fxi += dx * o.fpair;
          fyi += dy * o.fpair;
          fzi += dz * o.fpair;
          drhoi += o.drho_i;
          const double wi = c.mj * o.wx;
          sxi -= wi * dvx;
          syi -= wi * dvy;
          szi -= wi * dvz;
          buf.fx[t] = dx * o.fpair;
          buf.fy[t] = dy * o.fpair;
          if (DIM == 3) buf.fz[t] = dz * o.fpair;
          buf.drho[t] = o.drho_j;
          buf.sx[t] = c.mi * o.wx * dvx;
          buf.sy[t] = c.mi * o.wx * dvy;
          if (DIM == 3) buf.sz[t] = c.mi * o.wx * dvz;
        }
        add_j_parts<DIM, true>(buf, jc, n, arr);
      }

      if (IPF == 0) continue;
      for (int q0 = sg[3]; q0 < sg[4]; q0 += CHUNK) {
        const int n = std::min(CHUNK, sg[4] - q0);
        const int *const __restrict jc = js + q0;
#pragma omp simd reduction(+ : fxi, fyi, fzi)
        for (int t = 0; t < n; t++) {
          const int j = jc[t];
          const double dx = a.x - xx[3 * j], dy = a.y - xx[3 * j + 1];
          const double dz = DIM == 3 ? a.z - xx[3 * j + 2] : 0.0;
          double e;
          const double fpair = ipf_fpair<IPF>(k, c.alpha_ipf, dx * dx + dy * dy + dz * dz, e);
          fxi += dx * fpair;
          fyi += dy * fpair;
          fzi += dz * fpair;
          buf.fx[t] = dx * fpair;
          buf.fy[t] = dy * fpair;
          if (DIM == 3) buf.fz[t] = dz * fpair;
        }
        add_j_parts<DIM, false>(buf, jc, n, arr);
      }
    }
    ff[3 * i] += fxi;
    ff[3 * i + 1] += fyi;
    if (DIM == 3 || SOLID) ff[3 * i + 2] += fzi;
    drho[i] += drhoi;
    if (do_xsph) {
      xs[3 * i] += sxi;
      xs[3 * i + 1] += syi;
      if (DIM == 3 || SOLID) xs[3 * i + 2] += szi;
    }
  }
  if (eflag_global) eng_vdwl += energy_pass<K, IPF>();
}

/* ----------------------------------------------------------------------
   the global energy (IPF, Eq. 3.24, and the wall potential) on the steps that ask for it:
   a pass of its own, so that the force loops carry no energy
------------------------------------------------------------------------- */

template <class K, int IPF> double CapsphFluidBase::energy_pass()
{
  const double *const xx = atom->x[0];
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  const int n1 = atom->ntypes + 1;
  const double eghost = force->newton_pair ? 1.0 : 0.5;
  const Consts k = loop_consts(kernel, h, domain->dimension, ipf_C, ipf_D, ipf_h1f, ipf_h2f);
  double esum = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double xi = xx[3 * i], yi = xx[3 * i + 1], zi = xx[3 * i + 2];
    for (int s = segstart[ii]; s < segstart[ii + 1]; s++) {
      const int *sg = &seg[5 * s];
      const CapsphPairCoeff &c = pc[type[i] * n1 + sg[0]];
      if (IPF != 0) {
#pragma omp simd reduction(+ : esum)
        for (int q = sg[1]; q < sg[4]; q++) {
          const int j = jsorted[q];
          const double dx = xi - xx[3 * j], dy = yi - xx[3 * j + 1], dz = zi - xx[3 * j + 2];
          double e;
          ipf_fpair<IPF>(k, c.alpha_ipf, dx * dx + dy * dy + dz * dz, e);
          esum += (j < nlocal ? 1.0 : eghost) * e;
        }
      }
      if (c.prest != 0.0 || c.follow != 0.0) {    // the rest or following wall's potential,
        for (int q = sg[1]; q < sg[3]; q++) {      // within the SPH support
          const int j = jsorted[q];
          const double dx = xi - xx[3 * j], dy = yi - xx[3 * j + 1], dz = zi - xx[3 * j + 2];
          const double rsq = dx * dx + dy * dy + dz * dz;
          if (rsq >= c.cut_sph_sq) continue;
          double wf, wg;
          K::eval(sqrt(rsq) * k.ih, rsq * k.ihsq, wf, wg);
          // the P/rho^2 both sides see, as fluid_pair forms it (follow: the solid's)
          const double pw = std::max(c.prest + c.follow * (c.adami > 0.0 ? pfac[j] : pfac[i]), c.pmin);
          esum += (j < nlocal ? 1.0 : eghost) * rest_wall_energy(c.mi, c.mj, pw, k.norm * wf);
        }
      }
      if (c.wall_pre == 0.0 && c.core_a == 0.0) continue;
      for (int q = sg[1]; q < sg[2]; q++) {    // the wall force and the core act on contact pairs only
        const int j = jsorted[q];
        const double dx = xi - xx[3 * j], dy = yi - xx[3 * j + 1], dz = zi - xx[3 * j + 2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        const double r = sqrt(rsq), wj = j < nlocal ? 1.0 : eghost;
        double fwl;
        if (c.wall_pre != 0.0) esum += wj * wall_energy_force(r, rsq, c.wall_pre, c.inv_hw, fwl, true);
        if (c.core_a != 0.0) esum += wj * wall_core_energy_force(r, c.core_a, c.inv_hc, fwl, true);
      }
    }
  }
  return esum;
}

/* ----------------------------------------------------------------------
   steps that tally energy or a per-pair virial: the same pair function, scalar,
   every term on (zero coefficients give zeros), ev_tally per pair
------------------------------------------------------------------------- */

template <class K, int IPF> void CapsphFluidBase::eval_tally()
{
  double **x = atom->x, **v = atom->vest, **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int n1 = atom->ntypes + 1;
  const Consts k = loop_consts(kernel, h, domain->dimension, ipf_C, ipf_D, ipf_h1f, ipf_h2f);
  const Arrays arr = {x[0], v[0], atom->rho, pfac, f[0], atom->drho, xsph_flag ? xsph[0] : nullptr,
                      nlocal, newton_pair, any_smooth_ivf ? ivf_wsum : nullptr};

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    const IAtom a = {x[i][0], x[i][1], x[i][2], v[i][0], v[i][1], v[i][2], atom->rho[i], pfac[i],
                     atom->mass[itype] / atom->rho[i], any_smooth_ivf ? ivf_wsum[i] : 0.0};
    ISums si;
    double d[3];
    for (int s = segstart[ii]; s < segstart[ii + 1]; s++) {
      const CapsphPairCoeff &c = pc[itype * n1 + seg[5 * s]];
      for (int q = seg[5 * s + 1]; q < seg[5 * s + 4]; q++) {
        const int j = jsorted[q];
        const PairOut o = full_pair<K, IPF, true, true>(k, c, a, j, arr, si, d);
        ev_tally(i, j, nlocal, newton_pair, o.evdwl, 0.0, o.fpair, d[0], d[1], d[2]);
        if (o.fvx != 0.0 || o.fvy != 0.0 || o.fvz != 0.0)
          ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, o.fvx, o.fvy, o.fvz, d[0], d[1], d[2]);
      }
    }
    f[i][0] += si.fx;
    f[i][1] += si.fy;
    f[i][2] += si.fz;
    atom->drho[i] += si.drho;
    if (xsph_flag) {
      xsph[i][0] += si.sx;
      xsph[i][1] += si.sy;
      xsph[i][2] += si.sz;
    }
  }
}

/* capsph: the SPH fluid shared by pair_style sph/tait and sph/capillary; see
   capsph_fluid_base.h, docs/pair_sph_tait.md and docs/pair_sph_capillary.md.
   The force loop itself is in capsph_fluid_kernel.cpp, the restart I/O in
   capsph_fluid_restart.cpp. */

#include "capsph_fluid_base.h"

#include "capsph_api.h"
#include "capsph_model.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CapsphModel;

CapsphFluidBase::CapsphFluidBase(LAMMPS *lmp, const char *style) :
    Pair(lmp), cmd_ps(std::string("pair_style ") + style), cmd_pc(std::string("pair_coeff (") + style + ")"),
    table(lmp, this), kernel(WENDLAND2), h(0.0), support(2.0), floor_mode(FLOOR_NO),
    boundary(BOUNDARY_MIRROR), wall_floor(1), delta(0.0), rest_P(0.0), rest_rho(0.0), overlap_frac(0.1), overlap_warn(0),
    L0_user(0.0), warned(0), ipf_C(0.0), ipf_D(0.0), ipf_h1f(0.5), ipf_h2f(1.5), xsph_flag(0),
    xsph(nullptr), pfac(nullptr), ivf_wsum(nullptr), any_smooth_ivf(0), adami_acc(nullptr), any_adami(0),
    comm_stage(0), nmax(0),
    pc_dirty(1), sorted_inum(-1), flat(0), offplane(0)
{
  restartinfo = 1;
  writedata = 1;
  comm_reverse = 5;    // the XSPH sums (3), the Adami wall's sums (5)
  comm_forward = 1;    // the smooth IVF's weight sums, the Adami wall's P/rho^2
  adami_g[0] = adami_g[1] = adami_g[2] = 0.0;
  t_typeset = table.add_type("typeset");
  t_rho0 = table.add_type("rho0");
  t_c = table.add_type("soundspeed");
  p_sph = table.add_pair("sph");
  p_alpha = table.add_pair("alpha");
  p_beta = table.add_pair("beta");
}

CapsphFluidBase::~CapsphFluidBase()
{
  memory->destroy(xsph);
  memory->destroy(pfac);
  memory->destroy(ivf_wsum);
  memory->destroy(adami_acc);
}

void CapsphFluidBase::allocate()
{
  table.allocate();
  solid.assign(atom->ntypes + 1, 0);
  apply_solid_spec();
  pc_dirty = 1;
}

void CapsphFluidBase::apply_solid_spec()
{
  if (!solid_types_restart.empty()) {
    solid.assign(atom->ntypes + 1, 0);
    for (int t : solid_types_restart)
      if (t <= atom->ntypes) solid[t] = 1;
    solid_types_restart.clear();
    return;
  }
  if (solid_spec.empty()) return;
  solid.assign(atom->ntypes + 1, 0);
  int lo, hi;
  utils::bounds(FLERR, solid_spec, 1, atom->ntypes, lo, hi, error);
  for (int i = lo; i <= hi; i++) solid[i] = 1;
}

/* ----------------------------------------------------------------------
   pair_style <style> <kernel> <h> [floor yes|no|reset] [support s] [solid types]
       [boundary mirror|mirror/momentum|fixed|rest P_w rho_w|adami gx gy gz|follow[/type] tau P_dry] [wallfloor yes|no] [delta d]
       [overlap f|warn|error] [L0 value] [style keywords]
------------------------------------------------------------------------- */

void CapsphFluidBase::settings_fluid(int narg, char **arg)
{
  const char *ps = cmd_ps.c_str();
  if (narg < 2) error->all(FLERR, "Illegal {} command: expected <kernel> <h> [keywords]", ps);
  kernel = kernel_from_name(arg[0]);
  if (kernel < 0) error->all(FLERR, "{}: unknown kernel '{}' (gaussian, wendland2, cubic)", ps, arg[0]);
  h = CapsphUtil::positive(FLERR, ps, "smoothing length h", arg[1], lmp, error);
  support = kernel_default_support(kernel);
  floor_mode = FLOOR_NO;
  boundary = BOUNDARY_MIRROR;
  rest_P = rest_rho = 0.0;
  follow_tau = follow_dry = 0.0;
  adami_g[0] = adami_g[1] = adami_g[2] = 0.0;
  wall_floor = 1;
  delta = 0.0;
  overlap_frac = 0.1;
  overlap_warn = 0;
  L0_user = 0.0;
  solid_spec.clear();
  solid_types_restart.clear();
  if (allocated) solid.assign(atom->ntypes + 1, 0);    // a re-issued pair_style replaces them
  pc_dirty = 1;

  int iarg = 2;
  while (iarg < narg) {
    const int used = settings_extra(narg, arg, iarg);
    if (used > 0) {
      iarg += used;
      continue;
    }
    const char *key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword '{}' needs a value", ps, key);
    const char *val = arg[iarg + 1];
    if (strcmp(key, "floor") == 0) {
      if (strcmp(val, "reset") == 0) floor_mode = FLOOR_RESET;
      else floor_mode = CapsphUtil::parse_bool(FLERR, ps, "floor", val, error) ? FLOOR_EOS : FLOOR_NO;
    } else if (strcmp(key, "support") == 0) {
      support = CapsphUtil::positive(FLERR, ps, "support", val, lmp, error);
      if (kernel != GAUSSIAN && support != kernel_default_support(kernel))
        error->all(FLERR, "{}: the {} kernel has compact support {}h; 'support' applies to the "
                   "gaussian kernel only", ps, kernel_name(kernel), kernel_default_support(kernel));
      if (support < 2.0)
        error->all(FLERR, "{}: gaussian support {}h truncates the kernel where it is still {:.1f}% "
                   "of its peak; use support >= 2", ps, support, 100.0 * exp(-support * support));
    } else if (strcmp(key, "solid") == 0) {
      solid_spec = val;    // resolved once the number of types is known
    } else if (strcmp(key, "wallfloor") == 0) {
      wall_floor = CapsphUtil::parse_bool(FLERR, ps, "wallfloor", val, error);
    } else if (strcmp(key, "boundary") == 0) {
      if (strcmp(val, "mirror") == 0) boundary = BOUNDARY_MIRROR;
      else if (strcmp(val, "mirror/momentum") == 0) boundary = BOUNDARY_MIRROR_MOMENTUM;
      else if (strcmp(val, "fixed") == 0) boundary = BOUNDARY_FIXED;
      else if (strcmp(val, "rest") == 0) {
        if (iarg + 4 > narg)
          error->all(FLERR, "{}: boundary rest needs the wall's pressure P_w (Pa) and density rho_w "
                     "(kg/m3): boundary rest <P_w> <rho_w>", ps);
        boundary = BOUNDARY_REST;
        rest_P = CapsphUtil::nonneg(FLERR, ps, "boundary rest P_w", arg[iarg + 2], lmp, error);
        rest_rho = CapsphUtil::positive(FLERR, ps, "boundary rest rho_w", arg[iarg + 3], lmp, error);
        iarg += 2;
      } else if (strcmp(val, "adami") == 0) {
        for (int d = 0; d < 3; d++)
          if (iarg + 3 + d > narg || !utils::is_double(arg[iarg + 2 + d]))
            error->all(FLERR, "{}: boundary adami needs the body acceleration of its hydrostatic term, "
                       "three numbers (m/s2; 0 0 0 without gravity): boundary adami <gx> <gy> <gz>, got '{}'",
                       ps, iarg + 3 + d > narg ? "" : arg[iarg + 2 + d]);
        boundary = BOUNDARY_ADAMI;
        for (int d = 0; d < 3; d++) adami_g[d] = utils::numeric(FLERR, arg[iarg + 2 + d], false, lmp);
        iarg += 3;
      } else if (strcmp(val, "follow") == 0 || strcmp(val, "follow/type") == 0) {
        for (int k = 0; k < 2; k++)
          if (iarg + 3 + k > narg || !utils::is_double(arg[iarg + 2 + k]))
            error->all(FLERR, "{}: boundary {} needs the relaxation time tau (s) of the solids' "
                       "pressure and the pressure P_dry (Pa) a solid returns to without liquid: "
                       "boundary {} <tau> <P_dry>, got '{}'", ps, val, val,
                       iarg + 3 + k > narg ? "" : arg[iarg + 2 + k]);
        boundary = strcmp(val, "follow") == 0 ? BOUNDARY_FOLLOW : BOUNDARY_FOLLOW_TYPE;
        follow_tau = CapsphUtil::positive(FLERR, ps, "boundary follow tau", arg[iarg + 2], lmp, error);
        follow_dry = CapsphUtil::nonneg(FLERR, ps, "boundary follow P_dry", arg[iarg + 3], lmp, error);
        iarg += 2;
      } else error->all(FLERR, "{}: boundary must be mirror, mirror/momentum, fixed, rest <P_w> <rho_w>, "
                        "adami <gx> <gy> <gz>, follow <tau> <P_dry> or follow/type <tau> <P_dry>, got '{}'",
                        ps, val);
    } else if (strcmp(key, "delta") == 0) {
      delta = CapsphUtil::nonneg(FLERR, ps, "delta-SPH coefficient delta", val, lmp, error);
    } else if (strcmp(key, "overlap") == 0) {
      if (strcmp(val, "warn") == 0) overlap_warn = 1;
      else if (strcmp(val, "error") == 0) overlap_warn = 0;
      else overlap_frac = CapsphUtil::nonneg(FLERR, ps, "overlap fraction", val, lmp, error);
    } else if (strcmp(key, "L0") == 0) {
      L0_user = CapsphUtil::positive(FLERR, ps, "particle spacing L0", val, lmp, error);
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", ps, key);
    }
    iarg += 2;
  }
  if (allocated) apply_solid_spec();
}

/* ----------------------------------------------------------------------
   'rho0 c alpha [beta b]': rho0 and c per type (set for I and J; a type given two
   values is an error: the model is one liquid), alpha and beta per pair
------------------------------------------------------------------------- */

int CapsphFluidBase::coeff_sph(int narg, char **arg, int iarg, double v[4])
{
  const char *pc_ = cmd_pc.c_str();
  if (iarg + 3 > narg) error->all(FLERR, "Incorrect args for {}: expected rho0 c alpha [beta b]", pc_);
  v[0] = CapsphUtil::positive(FLERR, pc_, "rho0", arg[iarg], lmp, error);
  v[1] = CapsphUtil::positive(FLERR, pc_, "sound speed c", arg[iarg + 1], lmp, error);
  v[2] = CapsphUtil::nonneg(FLERR, pc_, "artificial viscosity alpha", arg[iarg + 2], lmp, error);
  v[3] = 0.0;
  if (iarg + 4 < narg && strcmp(arg[iarg + 3], "beta") == 0) {
    v[3] = CapsphUtil::nonneg(FLERR, pc_, "artificial viscosity beta", arg[iarg + 4], lmp, error);
    return 5;
  }
  return 3;
}

void CapsphFluidBase::set_type(int i, double rho0_one, double c_one)
{
  double *typeset = table.t(t_typeset), *rho0 = table.t(t_rho0), *c = table.t(t_c);
  if (typeset[i] != 0.0 && (rho0[i] != rho0_one || c[i] != c_one))
    error->all(FLERR, "{}: type {} already has rho0 = {} and c = {}; got rho0 = {} and c = {}",
               cmd_pc, i, rho0[i], c[i], rho0_one, c_one);
  typeset[i] = 1.0;
  rho0[i] = rho0_one;
  c[i] = c_one;
}

void CapsphFluidBase::set_sph(int i, int j, const double v[4])
{
  set_type(i, v[0], v[1]);
  set_type(j, v[0], v[1]);
  table(p_sph, i, j) = 1.0;
  table(p_alpha, i, j) = v[2];
  table(p_beta, i, j) = v[3];
  pc_dirty = 1;
}

/* ---------------------------------------------------------------------- */

void CapsphFluidBase::init_style()
{
  if (!atom->rho_flag || !atom->vest_flag || !atom->drho)
    error->all(FLERR, "{} requires atom_style sph (per-atom rho, drho and vest)", cmd_ps);
  if (h <= 0.0) error->all(FLERR, "{}: h is not set", cmd_ps);
  apply_solid_spec();
  // the XSPH sum is computed when fix sph/xsph asks for it (psi > 0): typed lookup by style
  CapsphIntegrator *ig = CapsphCoupling::find_integrator(lmp);
  xsph_flag = (ig && ig->integrator_psi() > 0.0);
  CapsphAPI::request_pair_half(this, neighbor, instance_me);
  check_spacing();
  pc_dirty = 1;
  sorted_inum = -1;
}

/* h against the particle spacing (docs/pair_sph_tait.md): no neighbour in the support is an error,
   h < L0 a warning; units other than si a notice that the defaults are SI values */
void CapsphFluidBase::check_spacing()
{
  const bool tell = comm->me == 0 && !warned;
  warned = 1;
  if (tell && strcmp(update->unit_style, "si") != 0)
    error->warning(FLERR, "{}: units {}: the capsph defaults (wall K, IPF D, the calibration of "
                   "docs/calibration.md) are SI values; give every coefficient in these units",
                   cmd_ps, update->unit_style);
  for (int t = 1; t <= atom->ntypes; t++) {
    if (!fluid_has_eos(t) || fluid_solid(t) || !atom->mass_setflag[t]) continue;
    const double L0 = fluid_spacing(t);
    if (support * h <= L0)
      error->all(FLERR, "{}: the kernel support {}h = {} is not larger than the particle spacing "
                 "L0 = {} of type {} (L0 = (m/rho0)^(1/d) unless given): no neighbour lies in it; "
                 "the thesis uses h = 3 L0", cmd_ps, support, support * h, L0, t);
    if (tell && h < L0)
      error->warning(FLERR, "{}: h = {} is below the particle spacing L0 = {} of type {}: about {:.0f} "
                     "neighbours in the support; the thesis uses h = 3 L0", cmd_ps, h, L0, t,
                     (domain->dimension == 3 ? 4.19 * pow(support * h / L0, 3) : M_PI * pow(support * h / L0, 2)));
  }
}

double CapsphFluidBase::init_one_fluid(int i, int j)
{
  table.mirror(i, j);
  pc_dirty = 1;
  return table(p_sph, i, j) != 0.0 ? support * h : 0.0;
}

/* ----------------------------------------------------------------------
   the flat table of the loop: every ordered pair (itype, jtype), the pair kind
   written as multipliers (MODEL.md: solids in the sums, pressure mirrored or fixed,
   floored at 0 across the interface; XSPH and delta-SPH for liquid pairs only)
------------------------------------------------------------------------- */

void CapsphFluidBase::build_pair_table()
{
  const int n1 = atom->ntypes + 1;
  pc.assign((size_t) n1 * n1, CapsphPairCoeff());
  const double *c = table.t(t_c);
  for (int i = 1; i < n1; i++)
    for (int j = 1; j < n1; j++) {
      CapsphPairCoeff &q = pc[i * n1 + j];
      if (!setflag[i][j] && !setflag[j][i]) continue;
      q.mi = atom->mass[i];
      q.mj = atom->mass[j];
      const bool si = solid[i], sj = solid[j];
      if (table(p_sph, i, j) != 0.0) {
        q.cut_sph_sq = support * h * support * h;
        const double cbar = 0.5 * (c[i] + c[j]);
        q.ac = table(p_alpha, i, j) * cbar;
        q.beta = table(p_beta, i, j);
        q.wii = q.wjj = 1.0;
        q.pmin = -HUGE_VAL;
        const bool mirror = boundary == BOUNDARY_MIRROR || boundary == BOUNDARY_MIRROR_MOMENTUM;
        q.dsi = mirror_continuity_share(boundary == BOUNDARY_MIRROR, !si, sj);
        q.dsj = mirror_continuity_share(boundary == BOUNDARY_MIRROR, !sj, si);
        if (si != sj) {
          if (mirror) {    // the solid carries the liquid's P/rho^2
            if (sj) q.wjj = 0.0, q.wji = 1.0;
            else q.wii = 0.0, q.wij = 1.0;
          }
          if (boundary == BOUNDARY_REST) {    // the rest pressure on both sides, no continuity
            q.wii = q.wij = q.wji = q.wjj = 0.0;
            q.prest = rest_wall_pfac(rest_P, rest_rho);
            q.dsi = q.dsj = 0.0;
          }
          if (follows()) {                      // the solid's relaxed P/rho^2 on both sides, no
            q.dsi = q.dsj = 0.0;                // continuity (capsph_model.h follow_wall_pressure)
            if (sj) q.wii = 0.0, q.wij = 1.0, q.wji = 0.0, q.wjj = 1.0;
            else q.wii = 1.0, q.wij = 0.0, q.wji = 1.0, q.wjj = 0.0;
            q.adami = sj ? 1.0 : -1.0;          // the wall-pressure pass reads the pair
            q.follow = 1.0;
          }
          if (boundary == BOUNDARY_ADAMI) {    // each side its own P/rho^2 (the solid's from the
            q.dsi = q.dsj = 1.0;               // wall-pressure pass); the solid in the continuity once:
            q.adami = sj ? 1.0 : -1.0;         // with 0 or 2 the wall is unstable (docs/calibration.md)
          }
          if (wall_floor) q.pmin = 0.0;    // a wall pushes, never pulls (Hughes & Graham 2010)
        }
        if (!si && !sj) {
          q.xsph = 1.0;
          q.dhc = delta * h * cbar;
        }
      }
      q.liq_i = si ? 0.0 : 1.0;
      pair_terms(i, j, q);
      q.any = q.cut_sph_sq > 0.0 || q.alpha_ipf != 0.0 || q.cut_ivf_sq > 0.0 || q.wall_pre != 0.0 ||
          q.core_a != 0.0;
      q.solid_terms = q.cut_ivf_sq > 0.0 || q.wall_pre != 0.0 || q.core_a != 0.0;
      q.cut_contact = MAX(sqrt(q.cut_ivf_sq), q.wall_pre != 0.0 ? 2.0 / q.inv_hw : 0.0);
      q.cut_contact = MAX(q.cut_contact, q.core_a != 0.0 ? 2.0 / q.inv_hc : 0.0);
    }
  any_smooth_ivf = 0;
  any_adami = 0;
  for (const auto &q : pc) {
    any_smooth_ivf = any_smooth_ivf || q.sref > 0.0;
    any_adami = any_adami || q.adami != 0.0;
  }
  pc_dirty = 0;
  sorted_inum = -1;
}

/* ---------------------------------------------------------------------- */

void CapsphFluidBase::grow_arrays()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax) {
    nmax = atom->nmax;
    memory->destroy(pfac);
    memory->destroy(xsph);
    memory->destroy(ivf_wsum);
    memory->destroy(adami_acc);
    memory->create(pfac, nmax, "pair:pfac");
    memory->create(adami_acc, nmax, 5, "pair:adami_acc");
    memory->create(xsph, nmax, 3, "pair:xsph");
    memory->create(ivf_wsum, nmax, "pair:ivf_wsum");
  }
}

/* communication: the XSPH sums (reverse, comm_stage 0), the smooth IVF's weight sums
   (reverse, then forward, comm_stage 1) or the Adami wall's sums (reverse) and P/rho^2
   (forward, comm_stage 2) */
int CapsphFluidBase::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  const double *src = comm_stage == 2 ? pfac : ivf_wsum;
  for (int i = 0; i < n; i++) buf[i] = src[list_[i]];
  return n;
}

void CapsphFluidBase::unpack_forward_comm(int n, int first, double *buf)
{
  double *dst = comm_stage == 2 ? pfac : ivf_wsum;
  for (int i = 0; i < n; i++) dst[first + i] = buf[i];
}

int CapsphFluidBase::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == 1) {
    for (int i = first; i < first + n; i++) buf[m++] = ivf_wsum[i];
    return m;
  }
  if (comm_stage == 2) {
    for (int i = first; i < first + n; i++)
      for (int k = 0; k < 5; k++) buf[m++] = adami_acc[i][k];
    return m;
  }
  for (int i = first; i < first + n; i++) {
    buf[m++] = xsph[i][0];
    buf[m++] = xsph[i][1];
    buf[m++] = xsph[i][2];
  }
  return m;
}

void CapsphFluidBase::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  if (comm_stage == 1) {
    for (int i = 0; i < n; i++) ivf_wsum[list_[i]] += buf[m++];
    return;
  }
  if (comm_stage == 2) {
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 5; k++) adami_acc[list_[i]][k] += buf[m++];
    return;
  }
  for (int i = 0; i < n; i++) {
    const int j = list_[i];
    xsph[j][0] += buf[m++];
    xsph[j][1] += buf[m++];
    xsph[j][2] += buf[m++];
  }
}

double CapsphFluidBase::memory_usage()
{
  return Pair::memory_usage() + (double) nmax * 10 * sizeof(double) +
      (double) (jsorted.size() + seg.size() + segstart.size()) * sizeof(int);
}

/* ----------------------------------------------------------------------
   CapsphFluid
------------------------------------------------------------------------- */

bool CapsphFluidBase::fluid_has_eos(int t) const { return allocated && table.t(t_typeset)[t] != 0.0; }
double CapsphFluidBase::fluid_rho0(int t) const { return allocated ? table.t(t_rho0)[t] : 0.0; }
double CapsphFluidBase::fluid_soundspeed(int t) const { return allocated ? table.t(t_c)[t] : 0.0; }
bool CapsphFluidBase::fluid_solid(int t) const { return t < (int) solid.size() && solid[t]; }
double CapsphFluidBase::fluid_alpha(int i, int j) const
{
  return allocated && table(p_sph, i, j) != 0.0 ? table(p_alpha, i, j) : 0.0;
}

double CapsphFluidBase::fluid_spacing(int t) const
{
  if (L0_user > 0.0) return L0_user;
  if (!fluid_has_eos(t) || !atom->mass_setflag[t]) return 0.0;
  return spacing_from_mass(atom->mass[t], fluid_rho0(t), domain->dimension);
}

void *CapsphFluidBase::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "capsph/h") == 0) return (void *) &h;
  if (strcmp(str, "capsph/support") == 0) return (void *) &support;
  if (strcmp(str, "capsph/kernel") == 0) return (void *) &kernel;
  return table.extract(str, dim);    // rho0, soundspeed (dim 1); alpha, beta (dim 2)
}

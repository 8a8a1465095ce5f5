/* capsph: the SPH fluid shared by pair_style sph/tait and sph/capillary; see
   capsph_fluid_base.h, docs/pair_sph_tait.md and docs/pair_sph_capillary.md.
   The force loop itself is in capsph_fluid_kernel.cpp. */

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
    boundary(BOUNDARY_MIRROR), wall_floor(1), delta(0.0), overlap_frac(0.1), overlap_warn(0),
    L0_user(0.0), warned(0), ipf_C(0.0), ipf_D(0.0), ipf_h1f(0.5), ipf_h2f(1.5), xsph_flag(0),
    xsph(nullptr), pfac(nullptr), nmax(0), pc_dirty(1), sorted_inum(-1), flat(0), offplane(0)
{
  restartinfo = 1;
  writedata = 1;
  comm_reverse = 3;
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
       [boundary mirror|fixed] [wallfloor yes|no] [delta d] [overlap f|warn|error]
       [L0 value] [style keywords]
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
      else if (strcmp(val, "fixed") == 0) boundary = BOUNDARY_FIXED;
      else error->all(FLERR, "{}: boundary must be mirror or fixed, got '{}'", ps, val);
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

/* h against the particle spacing (issue 14): no neighbour in the support is an error,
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
        if (si != sj) {
          if (boundary == BOUNDARY_MIRROR) {    // the solid carries the liquid's P/rho^2
            if (sj) q.wjj = 0.0, q.wji = 1.0;
            else q.wii = 0.0, q.wij = 1.0;
          }
          if (wall_floor) q.pmin = 0.0;    // a wall pushes, never pulls (Hughes & Graham 2010)
        }
        if (!si && !sj) {
          q.xsph = 1.0;
          q.dhc = delta * h * cbar;
        }
      }
      pair_terms(i, j, q);
      q.any = q.cut_sph_sq > 0.0 || q.alpha_ipf != 0.0 || q.cut_ivf_sq > 0.0 || q.wall_pre != 0.0;
      q.solid_terms = q.cut_ivf_sq > 0.0 || q.wall_pre != 0.0;
      q.cut_contact = MAX(sqrt(q.cut_ivf_sq), q.wall_pre != 0.0 ? 2.0 / q.inv_hw : 0.0);
    }
  pc_dirty = 0;
  sorted_inum = -1;
}

/* the neighbour list re-ordered once per rebuild: per i, runs of one jtype, so that the loop
   reads one coefficient set per run (pairs with no term are dropped).  Each run is split by
   the distance at the build into its contact pairs (within the IVF's or the wall force's
   reach + a margin: every term), its near pairs (within the SPH support + the margin: SPH
   and IPF) and its far pairs (the IPF alone).  The margin is the skin at a build: LAMMPS
   builds again before any atom moves skin/2, so no pair crosses into a closer class before
   the next build; between builds (a re-sort after a coefficient change) twice the skin.
   In 2D the vector loops drop z when every atom of a type has the same z; the pairs of two
   types at different z (a 2D deck may put a lattice at z = L0/2) go with the contact pairs,
   which keep z. */
void CapsphFluidBase::sort_list()
{
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const int *type = atom->type;
  double **x = atom->x;
  const double *const xx = x[0];
  const int n1 = atom->ntypes + 1;
  bigint total = 0;
  for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]];
  if (total > MAXSMALLINT) error->one(FLERR, "{}: too many neighbours ({}) for the sorted list", cmd_ps, total);
  jsorted.resize(total);
  segstart.resize(inum + 1);
  seg.clear();

  // one z per type (2D): over all atoms of all ranks
  const int nall = atom->nlocal + atom->nghost;
  std::vector<double> zlo(n1, HUGE_VAL), zhi(n1, -HUGE_VAL), zlo_all(n1), zhi_all(n1);
  for (int i = 0; i < nall; i++) {
    zlo[type[i]] = MIN(zlo[type[i]], x[i][2]);
    zhi[type[i]] = MAX(zhi[type[i]], x[i][2]);
  }
  MPI_Allreduce(zlo.data(), zlo_all.data(), n1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(zhi.data(), zhi_all.data(), n1, MPI_DOUBLE, MPI_MAX, world);
  flat = domain->dimension == 2;
  for (int t = 1; t < n1; t++) flat = flat && !(zlo_all[t] < zhi_all[t]);
  offplane = 0;

  const double margin = neighbor->ago == 0 ? neighbor->skin : 2.0 * neighbor->skin;
  std::vector<double> nearsq(n1 * n1), contactsq(n1 * n1);
  std::vector<int> farkey(n1 * n1);    // the class of a pair beyond the near ones: far (2) or dropped (3)
  for (int it = 1; it < n1; it++)
    for (int jt = 1; jt < n1; jt++) {
      const CapsphPairCoeff &q = pc[it * n1 + jt];
      const double rn = q.cut_sph_sq > 0.0 ? sqrt(q.cut_sph_sq) + margin : 0.0;
      double rc = q.cut_contact > 0.0 ? q.cut_contact + margin : 0.0;
      if (flat && zlo_all[it] != zlo_all[jt] && zlo_all[it] < HUGE_VAL && zlo_all[jt] < HUGE_VAL && q.any) {
        rc = HUGE_VAL;    // types at different z: every pair with z, as contact pairs
        offplane = 1;
      }
      nearsq[it * n1 + jt] = q.any ? rn * rn : -1.0;
      contactsq[it * n1 + jt] = !q.any ? -1.0 : (rc < HUGE_VAL ? rc * rc : HUGE_VAL);
      farkey[it * n1 + jt] = q.any && q.alpha_ipf != 0.0 ? 2 : 3;
    }

  // per i: count the pairs of each (jtype, class), then place them: class 0 contact, 1 near,
  // 2 far (the IPF reaches it), 3 dropped (no term reaches it before the next build)
  std::vector<int> count(4 * n1), start(4 * n1);
  std::vector<int> key;
  int off = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    std::fill(count.begin(), count.end(), 0);
    key.resize(jnum);
    int *const kk = key.data();
    const double *const cs = &contactsq[itype * n1], *const ns = &nearsq[itype * n1];
    const int *const fk = &farkey[itype * n1];
    const double xi = xx[3 * i], yi = xx[3 * i + 1], zi = xx[3 * i + 2];
#pragma omp simd
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int t = type[j];
      const double dx = xi - xx[3 * j], dy = yi - xx[3 * j + 1], dz = zi - xx[3 * j + 2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      kk[jj] = 4 * t + (rsq < cs[t] ? 0 : (rsq < ns[t] ? 1 : fk[t]));
    }
    for (int jj = 0; jj < jnum; jj++) count[kk[jj]]++;
    segstart[ii] = (int) seg.size() / 5;
    for (int t = 1; t < n1; t++) {
      if (!(count[4 * t] + count[4 * t + 1] + count[4 * t + 2])) continue;
      seg.push_back(t);
      for (int c = 0; c < 3; c++) {
        seg.push_back(off);
        start[4 * t + c] = off;
        off += count[4 * t + c];
      }
      seg.push_back(off);
    }
    for (int jj = 0; jj < jnum; jj++)
      if ((key[jj] & 3) != 3) jsorted[start[key[jj]]++] = jlist[jj] & NEIGHMASK;
  }
  segstart[inum] = (int) seg.size() / 5;
  sorted_inum = inum;
}

/* ----------------------------------------------------------------------
   setup (every run, after the neighbour list is built): overlapping particles
   (issue 14): a pair with a term closer than overlap x L0 stops the run, naming both
------------------------------------------------------------------------- */

void CapsphFluidBase::setup() { check_overlaps(); }

void CapsphFluidBase::check_overlaps()
{
  tagint ids[2];
  double r, lim;
  if (!fluid_closest(ids, r, lim)) return;
  // particles that have never been integrated were placed so: a set-up mistake (an error
  // unless 'overlap warn'); after a run it is a pair the dynamics collapsed (a warning)
  CapsphIntegrator *ig = CapsphCoupling::find_integrator(lmp);
  const bool ran = ig && ig->integrator_has_run();
  std::string msg = fmt::format("{}: particles {} and {} overlap: {:.4g} apart, closer than overlap {} "
                                "x L0 = {:.4g}", cmd_ps, ids[0], ids[1], r, overlap_frac, lim);
  if (ran) {
    msg += " (a pair collapsed during an earlier run: MODEL.md, pairing)";
  } else {
    msg += " (two particles on one site; check the lattices and regions of create_atoms)";
    if (!overlap_warn) error->all(FLERR, msg + "; 'overlap warn' makes this a warning");
  }
  if (comm->me == 0) error->warning(FLERR, msg);
}

// the smaller positive spacing of a pair's two types (a type without an EOS has none)
static double pair_spacing(double a, double b)
{
  if (!(a > 0.0)) return b;
  if (!(b > 0.0)) return a;
  return MIN(a, b);
}

bool CapsphFluidBase::fluid_closest(tagint ids[2], double &r, double &limit)
{
  if (overlap_frac <= 0.0 || !list) return false;
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  struct { double s; int rank; } mine = {HUGE_VAL, comm->me}, all;    // r / (overlap L0)
  double info[4] = {0.0, 0.0, 0.0, 0.0};
  const int n1 = atom->ntypes + 1;
  std::vector<double> lim(n1 * n1);    // overlap x L0 of each type pair
  for (int ti = 1; ti < n1; ti++)
    for (int tj = 1; tj < n1; tj++) lim[ti * n1 + tj] = overlap_frac * pair_spacing(fluid_spacing(ti), fluid_spacing(tj));
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int ti = type[i], tj = type[j];
      const double l = lim[ti * n1 + tj];
      if (cutsq[ti][tj] <= 0.0 || !(l > 0.0)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double dsq = dx * dx + dy * dy + dz * dz;
      if (!(dsq < l * l)) continue;
      const double s = sqrt(dsq) / l;
      if (s < mine.s) {
        mine.s = s;
        info[0] = (double) MIN(tag[i], tag[j]);
        info[1] = (double) MAX(tag[i], tag[j]);
        info[2] = sqrt(dsq);
        info[3] = l;
      }
    }
  }
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (!(all.s < 1.0)) return false;
  MPI_Bcast(info, 4, MPI_DOUBLE, all.rank, world);
  ids[0] = (tagint) info[0];
  ids[1] = (tagint) info[1];
  r = info[2];
  limit = info[3];
  return true;
}

/* ---------------------------------------------------------------------- */

void CapsphFluidBase::grow_arrays()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax) {
    nmax = atom->nmax;
    memory->destroy(pfac);
    memory->destroy(xsph);
    memory->create(pfac, nmax, "pair:pfac");
    memory->create(xsph, nmax, 3, "pair:xsph");
  }
}

int CapsphFluidBase::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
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
  for (int i = 0; i < n; i++) {
    const int j = list_[i];
    xsph[j][0] += buf[m++];
    xsph[j][1] += buf[m++];
    xsph[j][2] += buf[m++];
  }
}

double CapsphFluidBase::memory_usage()
{
  return Pair::memory_usage() + (double) nmax * 4 * sizeof(double) +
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

/* ----------------------------------------------------------------------
   restart: the settings (the solid types among them: hybrid stores only settings),
   then the coefficient table
------------------------------------------------------------------------- */

void CapsphFluidBase::write_restart_settings(FILE *fp)
{
  const int ints[5] = {kernel, floor_mode, boundary, wall_floor, overlap_warn};
  const double dbl[5] = {h, support, delta, overlap_frac, L0_user};
  CapsphUtil::write_values(fp, ints, 5);
  CapsphUtil::write_values(fp, dbl, 5);
  const int n = atom->ntypes;
  fwrite(&n, sizeof(int), 1, fp);
  for (int i = 1; i <= n; i++) {
    const int flag = fluid_solid(i) ? 1 : 0;
    fwrite(&flag, sizeof(int), 1, fp);
  }
  write_restart_extra(fp);
}

void CapsphFluidBase::read_restart_settings(FILE *fp)
{
  const int me = comm->me;
  int ints[5];
  double dbl[5];
  CapsphUtil::read_values(fp, ints, 5, me, world, error);
  CapsphUtil::read_values(fp, dbl, 5, me, world, error);
  kernel = ints[0];
  floor_mode = ints[1];
  boundary = ints[2];
  wall_floor = ints[3];
  overlap_warn = ints[4];
  h = dbl[0];
  support = dbl[1];
  delta = dbl[2];
  overlap_frac = dbl[3];
  L0_user = dbl[4];
  int n = 0;
  CapsphUtil::read_values(fp, &n, 1, me, world, error);
  std::vector<int> flags(n + 1, 0);
  if (n > 0) CapsphUtil::read_values(fp, flags.data() + 1, n, me, world, error);
  solid_spec.clear();
  solid_types_restart.clear();
  for (int i = 1; i <= n; i++)
    if (flags[i]) solid_types_restart.push_back(i);    // re-applied by allocate()
  read_restart_extra(fp);
}

void CapsphFluidBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  table.write_restart(fp);
}

void CapsphFluidBase::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  table.read_restart(fp);    // allocates
  solid.assign(atom->ntypes + 1, 0);
  apply_solid_spec();
  pc_dirty = 1;
}

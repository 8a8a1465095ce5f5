/* capsph: pair_style sph/ivf, see pair_sph_ivf.h and docs/pair_sph_ivf.md

   pair_style sph/ivf
   pair_coeff I J <L0> etastar <eta*> [smooth f] [tangential yes|no]
   pair_coeff I J <L0> eta <eta> slip <Ls> [...]  eta* = eta L0 / (L0 + 2 Ls)   (Eq. 3.29)
   pair_coeff I J none

   F_i^vis = -S eta* (v_i - v_j) / (L0/2)   for r_ij <= L0, else 0            (Eq. 3.30)
   S is the liquid-solid contact area: L0 x 1 m in 2D (so F = -2 eta* dv per metre
   of depth), L0^2 in 3D.  'smooth f' replaces the hard step by A w(r/(f L0)), A normalised
   so that a liquid column over a flat lattice gets one contact in total
   (capsph_model.h: ivf_smooth_norm); 'tangential yes' acts on the part of v_i - v_j
   perpendicular to r_ij (Eq. 3.28).  Equal and opposite on j.  The velocity is vest.
   With every eta* = 0 no neighbour list is requested and compute() returns at once. */

#include "pair_sph_ivf.h"

#include "capsph_api.h"
#include "capsph_model.h"
#include "capsph_util.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CapsphModel;

static const char pcmd[] = "pair_coeff (sph/ivf)";

PairCapsphIVF::PairCapsphIVF(LAMMPS *lmp) : Pair(lmp), table(lmp, this), any_active(0)
{
  restartinfo = 1;
  single_enable = 0;
  writedata = 1;
  p_on = table.add_pair("ivf");
  p_L0 = table.add_pair("ivf_L0");
  p_etastar = table.add_pair("etastar");
  p_smooth = table.add_pair("ivf_smooth");
  p_tang = table.add_pair("ivf_tangential");
  p_gamma = table.add_pair("ivf_gamma");
}

void PairCapsphIVF::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "Illegal pair_style sph/ivf command: it takes no arguments, got '{}'", arg[0]);
}

void PairCapsphIVF::coeff(int narg, char **arg)
{
  const char usage[] = "expected I J L0 etastar <eta*> [smooth f] [tangential yes|no], "
                       "I J L0 eta <eta> slip <Ls> [...], or I J none";
  if (narg < 3) error->all(FLERR, "Incorrect args for {}: {}", pcmd, usage);
  double l0 = 0.0, es = 0.0, f = 0.0, tang = 0.0;
  int iarg = 3;
  if (narg == 3 && strcmp(arg[2], "none") == 0) {
    l0 = es = 0.0;
  } else if (narg >= 5 && strcmp(arg[3], "etastar") == 0) {
    l0 = CapsphUtil::positive(FLERR, pcmd, "L0", arg[2], lmp, error);
    es = CapsphUtil::nonneg(FLERR, pcmd, "eta*", arg[4], lmp, error);
    iarg = 5;
  } else if (narg >= 7 && strcmp(arg[3], "eta") == 0 && strcmp(arg[5], "slip") == 0) {
    l0 = CapsphUtil::positive(FLERR, pcmd, "L0", arg[2], lmp, error);
    const double eta = CapsphUtil::nonneg(FLERR, pcmd, "eta", arg[4], lmp, error);
    const double ls = CapsphUtil::nonneg(FLERR, pcmd, "slip length Ls", arg[6], lmp, error);
    es = ivf_etastar(eta, l0, ls);    // Eq. 3.29
    iarg = 7;
  } else {
    error->all(FLERR, "Incorrect args for {}: {}", pcmd, usage);
  }
  for (; narg > 3 && iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword '{}' needs a value", pcmd, arg[iarg]);
    if (strcmp(arg[iarg], "smooth") == 0) f = CapsphUtil::positive(FLERR, pcmd, "smooth reach factor", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "tangential") == 0) tang = CapsphUtil::parse_bool(FLERR, pcmd, "tangential", arg[iarg + 1], error);
    else error->all(FLERR, "Incorrect args for {}: unknown keyword '{}'; {}", pcmd, arg[iarg], usage);
  }
  table.for_pairs(arg[0], arg[1], pcmd, [&](int i, int j) {
    table(p_etastar, i, j) = es;
    table(p_L0, i, j) = l0;
    table(p_smooth, i, j) = f;
    table(p_tang, i, j) = tang;
    table(p_on, i, j) = es > 0.0;
  });
}

void PairCapsphIVF::init_style()
{
  if (!atom->vest_flag) error->all(FLERR, "pair_style sph/ivf requires atom_style sph (per-atom vest)");
  any_active = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && table(p_on, i, j) != 0.0) any_active = 1;
  // eta* = 0 everywhere: no neighbour list, nothing to compute (MODEL.md: it costs nothing)
  if (any_active) CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphIVF::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/ivf: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} L0 etastar <eta*>, or pair_coeff {} {} none)", i, j, i, j, i, j);
  const int on = table(p_on, i, j) != 0.0;
  const double L0 = table(p_L0, i, j), f = table(p_smooth, i, j);
  // the drag coefficient of Eqs. 3.27, 3.30, times the smooth normalisation A
  table(p_gamma, i, j) = on ? ivf_gamma(table(p_etastar, i, j), L0, domain->dimension) : 0.0;
  if (on && f > 0.0) table(p_gamma, i, j) *= ivf_smooth_norm(f, domain->dimension);
  table.mirror(i, j);
  // L0 is the liquid's spacing: it must agree with the fluid style's (typed lookup)
  CapsphFluid *fluid = CapsphCoupling::find_fluid(lmp);
  if (on && fluid) {
    const int liq = fluid->fluid_solid(i) ? j : i;
    const double spacing = fluid->fluid_spacing(liq);
    if (spacing > 0.0)
      CapsphCoupling::check_same(lmp, fmt::format("{} {} {}", pcmd, i, j), "L0", L0,
                                 fmt::format("type {} of {} (its L0, or (m/rho0)^(1/d))", liq, fluid->fluid_style()),
                                 spacing);
  }
  return on ? (f > 0.0 ? f * L0 : L0) : 0.0;
}

void PairCapsphIVF::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!any_active) return;

  double **x = atom->x;
  double **v = atom->vest;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double **gamma = table.p(p_gamma), **smooth = table.p(p_smooth), **L0 = table.p(p_L0), **tang = table.p(p_tang);

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq > cutsq[itype][jtype]) continue;    // Eq. 3.30: r <= L0 (or the smooth reach)
      double g = gamma[itype][jtype];
      if (smooth[itype][jtype] > 0.0) g *= ivf_smooth_shape(sqrt(rsq) / (smooth[itype][jtype] * L0[itype][jtype]));
      double fx, fy, fz;
      ivf_force(g, v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2], delx, dely, delz, rsq,
                tang[itype][jtype] != 0.0, fx, fy, fz);
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
      }
      if (evflag) ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

// the drag per contact (the smooth weight gives one contact per interfacial particle)
double PairCapsphIVF::ivf_gamma_max(int type) const
{
  double g = 0.0;
  for (int j = 1; allocated && j <= atom->ntypes; j++)
    if (table(p_on, type, j) != 0.0)
      g = MAX(g, ivf_gamma(table(p_etastar, type, j), table(p_L0, type, j), domain->dimension));
  return g;
}

double PairCapsphIVF::ivf_L0(int i, int j) const
{
  return allocated && table(p_on, i, j) != 0.0 ? table(p_L0, i, j) : 0.0;
}

void *PairCapsphIVF::extract(const char *str, int &dim) { return table.extract(str, dim); }

void PairCapsphIVF::write_restart(FILE *fp) { table.write_restart(fp); }
void PairCapsphIVF::read_restart(FILE *fp) { table.read_restart(fp); }

std::string PairCapsphIVF::row(int i, int j) const
{
  if (table(p_on, i, j) == 0.0) return "none";
  std::string s = fmt::format("{:.15g} etastar {:.15g}", table(p_L0, i, j), table(p_etastar, i, j));
  if (table(p_smooth, i, j) > 0.0) s += fmt::format(" smooth {:.15g}", table(p_smooth, i, j));
  if (table(p_tang, i, j) != 0.0) s += " tangential yes";
  return s;
}

void PairCapsphIVF::write_data(FILE *fp)
{
  table.write_data(fp, [&](int i, int j) { return row(i, j); });
}

void PairCapsphIVF::write_data_all(FILE *fp)
{
  table.write_data_all(fp, [&](int i, int j) { return row(i, j); });
}

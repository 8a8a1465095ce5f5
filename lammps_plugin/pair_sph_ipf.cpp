/* capsph: pair_style sph/ipf, see pair_sph_ipf.h and docs/pair_sph_ipf.md

   pair_style sph/ipf <h> [C c] [D d] [h1 f1] [h2 f2]
   pair_coeff I J <alpha>    |    pair_coeff I J none

   U(r) = alpha_ij [ C We(r/h1) - D We(r/h2) ]                      (Eq. 3.24)
   F_ij = -dU/dr r_ij/|r_ij|                                         (Eq. 3.25)
   We = the dimensionless cubic spline of Eq. 3.26, support 2 h1 resp. 2 h2
   (capsph_model.h: ipf_energy_force, ipf_attraction_fpair).
   Defaults C = 0, D = 9.6e-4, h1 = 0.5 h, h2 = 1.5 h: the no-core recipe of MODEL.md
   under which the liquid flows, with D calibrated so that alpha1 = 5.42e-4 J gives
   gamma = 0.28 N/m at h = 3 L0 (docs/calibration.md).  h must be the fluid's
   (pair_style sph/tait or sph/capillary): checked at init. */

#include "pair_sph_ipf.h"

#include "capsph_api.h"
#include "capsph_coupling.h"
#include "capsph_model.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CapsphModel;

static const char cmd[] = "pair_style sph/ipf";
static const char pcmd[] = "pair_coeff (sph/ipf)";

PairCapsphIPF::PairCapsphIPF(LAMMPS *lmp) :
    Pair(lmp), table(lmp, this), h(0.0), C(0.0), D(9.6e-4), h1f(0.5), h2f(1.5), cut_global(0.0), warned(0)
{
  restartinfo = 1;
  single_enable = 1;
  writedata = 1;
  p_on = table.add_pair("ipf");
  p_alpha = table.add_pair("ipf_alpha");
}

/* ---------------------------------------------------------------------- */

void PairCapsphIPF::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal {} command: expected <h> [C c] [D d] [h1 f] [h2 f]", cmd);
  h = CapsphUtil::positive(FLERR, cmd, "smoothing length h", arg[0], lmp, error);
  C = 0.0;
  D = 9.6e-4;
  h1f = 0.5;
  h2f = 1.5;
  for (int iarg = 1; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword '{}' needs a value", cmd, arg[iarg]);
    if (strcmp(arg[iarg], "C") == 0) C = CapsphUtil::nonneg(FLERR, cmd, "C", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "D") == 0) D = CapsphUtil::nonneg(FLERR, cmd, "D", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "h1") == 0)
      h1f = CapsphUtil::positive(FLERR, cmd, "h1 (in units of h)", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "h2") == 0)
      h2f = CapsphUtil::positive(FLERR, cmd, "h2 (in units of h)", arg[iarg + 1], lmp, error);
    else error->all(FLERR, "{}: unknown keyword '{}'", cmd, arg[iarg]);
  }
  if (C == 0.0 && D == 0.0) error->all(FLERR, "{}: C and D are both zero", cmd);
  cut_global = 2.0 * h * (C != 0.0 ? MAX(h1f, h2f) : h2f);
}

void PairCapsphIPF::coeff(int narg, char **arg)
{
  if (narg != 3) error->all(FLERR, "Incorrect args for {}: expected I J alpha, or I J none", pcmd);
  const bool none = strcmp(arg[2], "none") == 0;
  const double a = none ? 0.0 : CapsphUtil::nonneg(FLERR, pcmd, "alpha", arg[2], lmp, error);
  table.for_pairs(arg[0], arg[1], pcmd, [&](int i, int j) {
    table(p_alpha, i, j) = a;
    table(p_on, i, j) = a > 0.0;
  });
}

void PairCapsphIPF::init_style()
{
  if (h <= 0.0) error->all(FLERR, "{}: h is not set", cmd);
  // h is the fluid's smoothing length: typed lookup, both values in the message
  CapsphFluid *fluid = CapsphCoupling::find_fluid(lmp);
  if (fluid) CapsphCoupling::check_same(lmp, cmd, "h", h, fluid->fluid_style(), fluid->fluid_h());
  if (comm->me == 0 && !warned) {
    warned = 1;
    if (C == 0.0)
      error->warning(FLERR, "{}: C = 0 (no repulsive core) departs from the thesis; the SPH pressure "
                     "is the only short-range repulsion (MODEL.md)", cmd);
    if ((C != 0.0 && h1f > 0.5) || h2f > 0.5)
      error->warning(FLERR, "{}: h1 = {}h, h2 = {}h depart from the thesis's h1, h2 <= 0.5 h (MODEL.md)",
                     cmd, h1f, h2f);
  }
  CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

/* a cutoff below the spacing (docs/pair_sph_ipf.md): no pair inside it, the IPF is exactly zero */
void PairCapsphIPF::setup()
{
  double **x = atom->x;
  double rmin = HUGE_VAL;
  int inside = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (cutsq[atom->type[i]][atom->type[j]] <= 0.0) continue;
      rmin = MIN(rmin, rsq);
      if (rsq < cutsq[atom->type[i]][atom->type[j]]) inside = 1;
    }
  }
  int any;
  double rminall;
  MPI_Allreduce(&inside, &any, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&rmin, &rminall, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!any && atom->natoms > 1 && comm->me == 0)
    error->warning(FLERR, "{}: no pair of particles is within the cutoff {} ({}): the IPF is exactly "
                   "zero; raise h2 (h2 = 1.5 h, a cutoff of 9 L0 at h = 3 L0, is the scenes' value)", cmd,
                   cut_global, rminall < HUGE_VAL ? fmt::format("the closest pair with an alpha is {:.4g} "
                   "apart", sqrt(rminall)) : std::string("no pair with an alpha is even in the neighbour list"));
}

double PairCapsphIPF::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "{}: coefficients for type pair {} {} are not set (pair_coeff {} {} alpha, or "
               "pair_coeff {} {} none)", cmd, i, j, i, j, i, j);
  table.mirror(i, j);
  return table(p_on, i, j) != 0.0 ? cut_global : 0.0;
}

/* ---------------------------------------------------------------------- */

void PairCapsphIPF::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (C == 0.0) eval<false>();
  else eval<true>();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* One loop for both forms: CORE = false is the attraction alone (C = 0, the default) */
template <bool CORE> void PairCapsphIPF::eval()
{
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int eflag_any = eflag_either;
  const double h1 = h1f * h, h2 = h2f * h, ih2 = 1.0 / h2, ih2sq = ih2 * ih2;
  double **alpha = table.p(p_alpha);

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    const double *cutsqi = cutsq[itype];
    const double *alphai = alpha[itype];
    double fxi = 0.0, fyi = 0.0, fzi = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq >= cutsqi[jtype]) continue;

      double evdwl = 0.0, fpair;
      if (CORE) {
        evdwl = ipf_energy_force(sqrt(rsq), alphai[jtype], C, D, h1, h2, fpair);
      } else {
        const double q = sqrt(rsq) * ih2;
        fpair = ipf_attraction_fpair(q, rsq * ih2sq, alphai[jtype] * D, ih2sq, evdwl, eflag_any);
      }
      fxi += delx * fpair;
      fyi += dely * fpair;
      fzi += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (evflag) ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
    f[i][2] += fzi;
  }
}

double PairCapsphIPF::single(int, int, int itype, int jtype, double rsq, double, double, double &fforce)
{
  fforce = 0.0;
  if (table(p_on, itype, jtype) == 0.0 || rsq >= cutsq[itype][jtype]) return 0.0;
  return ipf_energy_force(sqrt(rsq), table(p_alpha, itype, jtype), C, D, h1f * h, h2f * h, fforce);
}

void *PairCapsphIPF::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "capsph/ipf_cut") == 0) return (void *) &cut_global;
  if (strcmp(str, "capsph/h") == 0) return (void *) &h;
  return table.extract(str, dim);    // capsph/ipf_alpha (dim 2)
}

/* ---------------------------------------------------------------------- */

void PairCapsphIPF::write_restart_settings(FILE *fp)
{
  CapsphUtil::write_settings(fp, {h, C, D, h1f, h2f});
}

void PairCapsphIPF::read_restart_settings(FILE *fp)
{
  CapsphUtil::read_settings(fp, {&h, &C, &D, &h1f, &h2f}, comm->me, world, error);
  cut_global = 2.0 * h * (C != 0.0 ? MAX(h1f, h2f) : h2f);
}

void PairCapsphIPF::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  table.write_restart(fp);
}

void PairCapsphIPF::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  table.read_restart(fp);
}

void PairCapsphIPF::write_data(FILE *fp)
{
  table.write_data(fp, [&](int i, int j) {
    return table(p_on, i, j) != 0.0 ? fmt::format("{:.15g}", table(p_alpha, i, j)) : std::string("none");
  });
}

void PairCapsphIPF::write_data_all(FILE *fp)
{
  table.write_data_all(fp, [&](int i, int j) {
    return table(p_on, i, j) != 0.0 ? fmt::format("{:.15g}", table(p_alpha, i, j)) : std::string("none");
  });
}

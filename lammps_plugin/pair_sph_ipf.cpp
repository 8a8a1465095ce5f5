/* capsph: pair_style sph/ipf, see pair_sph_ipf.h and docs/pair_sph_ipf.md

   pair_style sph/ipf <h> [C c] [D d] [h1 f1] [h2 f2]
   pair_coeff I J <alpha>    |    pair_coeff I J none

   U(r) = alpha_ij [ C We(r/h1) - D We(r/h2) ]                      (Eq. 3.24)
   F_ij = -dU/dr r_ij/|r_ij|                                         (Eq. 3.25)
   We = the dimensionless cubic spline of Eq. 3.26, support 2 h1 resp. 2 h2.
   Defaults C = 0, D = 9.6e-4, h1 = 0.5 h, h2 = 1.5 h: the no-core recipe of MODEL.md
   under which the liquid flows, with D calibrated so that alpha1 = 5.42e-4 J gives
   gamma = 0.28 N/m at h = 3 L0 (docs/calibration.md). */

#include "pair_sph_ipf.h"

#include "capsph_kernels.h"
#include "capsph_util.h"
#include "capsph_api.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char cmd[] = "pair_style sph/ipf";

PairCapsphIPF::PairCapsphIPF(LAMMPS *lmp) : Pair(lmp)
{
  restartinfo = 1;
  single_enable = 1;
  writedata = 1;
  h = 0.0;
  C = 0.0;
  D = 9.6e-4;
  h1f = 0.5;
  h2f = 1.5;
  h1 = h2 = cut_global = 0.0;
  alpha = nullptr;
  active = nullptr;
  warned = 0;
}

PairCapsphIPF::~PairCapsphIPF()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(alpha);
    memory->destroy(active);
  }
}

void PairCapsphIPF::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(alpha, n + 1, n + 1, "pair:alpha");
  memory->create(active, n + 1, n + 1, "pair:active");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = active[i][j] = 0;
      alpha[i][j] = 0.0;
    }
}

void PairCapsphIPF::derive()
{
  h1 = h1f * h;
  h2 = h2f * h;
  inv_h2sq = 1.0 / (h2 * h2);
  cut_global = 2.0 * h2;
  if (C != 0.0) cut_global = 2.0 * MAX(h1, h2);
}

/* ---------------------------------------------------------------------- */

void PairCapsphIPF::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal pair_style sph/ipf command: expected <h> [C c] [D d] [h1 f] [h2 f]");
  h = CapsphUtil::positive(FLERR, cmd, "smoothing length h", arg[0], lmp, error);
  C = 0.0;
  D = 9.6e-4;
  h1f = 0.5;
  h2f = 1.5;
  int iarg = 1;
  while (iarg < narg) {
    if (iarg + 2 > narg) error->all(FLERR, "pair_style sph/ipf: keyword '{}' needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "C") == 0)
      C = CapsphUtil::nonneg(FLERR, cmd, "C", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "D") == 0)
      D = CapsphUtil::nonneg(FLERR, cmd, "D", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "h1") == 0)
      h1f = CapsphUtil::positive(FLERR, cmd, "h1 (in units of h)", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "h2") == 0)
      h2f = CapsphUtil::positive(FLERR, cmd, "h2 (in units of h)", arg[iarg + 1], lmp, error);
    else
      error->all(FLERR, "pair_style sph/ipf: unknown keyword '{}'", arg[iarg]);
    iarg += 2;
  }
  if (C == 0.0 && D == 0.0) error->all(FLERR, "pair_style sph/ipf: C and D are both zero");
  derive();
}

/* ---------------------------------------------------------------------- */

void PairCapsphIPF::coeff(int narg, char **arg)
{
  if (narg != 3) error->all(FLERR, "Incorrect args for pair_coeff (sph/ipf): expected I J alpha, or I J none");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  int on = 1;
  double alpha_one = 0.0;
  if (strcmp(arg[2], "none") == 0) on = 0;
  else alpha_one = CapsphUtil::nonneg(FLERR, "pair_coeff (sph/ipf)", "alpha", arg[2], lmp, error);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      alpha[i][j] = alpha_one;
      active[i][j] = on && alpha_one > 0.0;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair_coeff (sph/ipf): no type pair I <= J");
}

void PairCapsphIPF::init_style()
{
  if (h <= 0.0) error->all(FLERR, "pair_style sph/ipf: h is not set");
  if (comm->me == 0 && !warned) {
    warned = 1;
    if (C == 0.0)
      error->warning(FLERR, "pair_style sph/ipf: C = 0 (no repulsive core) departs from the thesis; "
                     "the SPH pressure is the only short-range repulsion (MODEL.md)");
    if ((C != 0.0 && h1f > 0.5) || h2f > 0.5)
      error->warning(FLERR, "pair_style sph/ipf: h1 = {}h, h2 = {}h depart from the thesis's "
                     "h1, h2 <= 0.5 h (MODEL.md)", h1f, h2f);
  }
  CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphIPF::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/ipf: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} alpha, or pair_coeff {} {} none)", i, j, i, j, i, j);
  alpha[j][i] = alpha[i][j];
  active[j][i] = active[i][j];
  return active[i][j] ? cut_global : 0.0;
}

/* ----------------------------------------------------------------------
   U(r) and fpair = -(dU/dr)/r for one pair of strength a
------------------------------------------------------------------------- */

inline double PairCapsphIPF::energy_force(double r, double a, double &fpair) const
{
  double we1 = 0.0, dwe1 = 0.0, we2, dwe2;
  if (C != 0.0) CapsphKernel::ipf_spline(r / h1, we1, dwe1);
  CapsphKernel::ipf_spline(r / h2, we2, dwe2);
  const double dudr = a * (C * dwe1 / h1 - D * dwe2 / h2);
  fpair = -dudr / r;
  return a * (C * we1 - D * we2);
}

/* The attractive spline alone (C = 0, the default): F/r from dWe/q, with no
   division on the near branch (q <= 1: ~1/4 of the pairs in 2D).
   fpair = -(1/r) dU/dr = alpha D (dWe/dq / q) / h2^2 (Eq. 3.25). */
inline double PairCapsphIPF::attraction_fpair(double rsq, double a, double &evdwl, int eflag) const
{
  const double qsq = rsq * inv_h2sq;
  double dwe_over_q;
  if (qsq <= 1.0) {
    const double q = sqrt(qsq);
    dwe_over_q = -3.0 + 2.25 * q;
    if (eflag) evdwl = -a * D * (1.0 - 1.5 * qsq + 0.75 * qsq * q);
  } else {
    const double q = sqrt(qsq);
    const double b = 2.0 - q;
    dwe_over_q = -0.75 * b * b / q;
    if (eflag) evdwl = -a * D * 0.25 * b * b * b;
  }
  return a * D * dwe_over_q * inv_h2sq;
}

void PairCapsphIPF::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (C == 0.0) eval<false>();
  else eval<true>();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* One loop over the list for both forms: CORE = false is the attraction alone (C = 0,
   the default), evaluated by attraction_fpair without the repulsive spline. */
template <bool CORE> void PairCapsphIPF::eval()
{
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const int eflag_any = eflag_either;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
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
      if (CORE) evdwl = energy_force(sqrt(rsq), alphai[jtype], fpair);
      else fpair = attraction_fpair(rsq, alphai[jtype], evdwl, eflag_any);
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
  if (!active[itype][jtype] || rsq >= cutsq[itype][jtype]) return 0.0;
  return energy_force(sqrt(rsq), alpha[itype][jtype], fforce);
}

void *PairCapsphIPF::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "capsph/ipf_cut") == 0) return (void *) &cut_global;
  dim = 2;
  if (strcmp(str, "capsph/ipf_alpha") == 0) return (void *) alpha;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void PairCapsphIPF::write_restart_settings(FILE *fp)
{
  const double s[5] = {h, C, D, h1f, h2f};
  CapsphUtil::write_values(fp, s, 5);
}

void PairCapsphIPF::read_restart_settings(FILE *fp)
{
  double s[5];
  CapsphUtil::read_values(fp, s, 5, comm->me, world, error);
  h = s[0];
  C = s[1];
  D = s[2];
  h1f = s[3];
  h2f = s[4];
  derive();
}

void PairCapsphIPF::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&active[i][j], sizeof(int), 1, fp);
        fwrite(&alpha[i][j], sizeof(double), 1, fp);
      }
    }
}

void PairCapsphIPF::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      CapsphUtil::read_values(fp, &setflag[i][j], 1, me, world, error);
      if (setflag[i][j]) {
        CapsphUtil::read_values(fp, &active[i][j], 1, me, world, error);
        CapsphUtil::read_values(fp, &alpha[i][j], 1, me, world, error);
      }
    }
}

void PairCapsphIPF::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (active[i][i]) fprintf(fp, "%d %.15g\n", i, alpha[i][i]);
    else fprintf(fp, "%d none\n", i);
}

void PairCapsphIPF::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (active[i][j]) fprintf(fp, "%d %d %.15g\n", i, j, alpha[i][j]);
      else fprintf(fp, "%d %d none\n", i, j);
}

/* capsph: pair_style sph/ivf, see pair_sph_ivf.h and docs/pair_sph_ivf.md

   pair_style sph/ivf
   pair_coeff I J <L0> etastar <eta*>
   pair_coeff I J <L0> eta <eta> slip <Ls>       eta* = eta L0 / (L0 + 2 Ls)   (Eq. 3.29)
   pair_coeff I J none

   F_i^vis = -S eta* (v_i - v_j) / (L0/2)   for r_ij <= L0, else 0            (Eq. 3.30)
   S is the liquid-solid contact area: L0 x 1 m in 2D (so F = -2 eta* dv per metre
   of depth), L0^2 in 3D.  Equal and opposite on j, so the reaction on a substrate
   is part of the capillary force one sums over it.  The velocity is vest, the one
   fix sph/xsph (and fix sph) extrapolates to the time of the force computation.
   With every eta* = 0 no neighbour list is requested and compute() returns at once. */

#include "pair_sph_ivf.h"

#include "capsph_api.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

PairCapsphIVF::PairCapsphIVF(LAMMPS *lmp) : Pair(lmp)
{
  restartinfo = 1;
  single_enable = 0;
  writedata = 1;
  etastar = L0 = gamma = nullptr;
  active = nullptr;
  any_active = 0;
}

PairCapsphIVF::~PairCapsphIVF()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(etastar);
    memory->destroy(L0);
    memory->destroy(gamma);
    memory->destroy(active);
  }
}

void PairCapsphIVF::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(etastar, n + 1, n + 1, "pair:etastar");
  memory->create(L0, n + 1, n + 1, "pair:L0");
  memory->create(gamma, n + 1, n + 1, "pair:gamma");
  memory->create(active, n + 1, n + 1, "pair:active");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = active[i][j] = 0;
      etastar[i][j] = L0[i][j] = gamma[i][j] = 0.0;
    }
}

void PairCapsphIVF::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "Illegal pair_style sph/ivf command: it takes no arguments, got '{}'", arg[0]);
}

void PairCapsphIVF::coeff(int narg, char **arg)
{
  const char usage[] = "expected I J L0 etastar <eta*>, I J L0 eta <eta> slip <Ls>, or I J none";
  if (narg < 3) error->all(FLERR, "Incorrect args for pair_coeff (sph/ivf): {}", usage);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const std::string pc = "pair_coeff (sph/ivf)";

  double l0 = 0.0, es = 0.0;
  if (narg == 3 && strcmp(arg[2], "none") == 0) {
    l0 = es = 0.0;
  } else if (narg == 5 && strcmp(arg[3], "etastar") == 0) {
    l0 = CapsphUtil::positive(FLERR, pc, "L0", arg[2], lmp, error);
    es = CapsphUtil::nonneg(FLERR, pc, "eta*", arg[4], lmp, error);
  } else if (narg == 7 && strcmp(arg[3], "eta") == 0 && strcmp(arg[5], "slip") == 0) {
    l0 = CapsphUtil::positive(FLERR, pc, "L0", arg[2], lmp, error);
    const double eta = CapsphUtil::nonneg(FLERR, pc, "eta", arg[4], lmp, error);
    const double ls = CapsphUtil::nonneg(FLERR, pc, "slip length Ls", arg[6], lmp, error);
    es = eta * l0 / (l0 + 2.0 * ls);    // Eq. 3.29
  } else {
    error->all(FLERR, "Incorrect args for pair_coeff (sph/ivf): {}", usage);
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      etastar[i][j] = es;
      L0[i][j] = l0;
      active[i][j] = (es > 0.0);
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair_coeff (sph/ivf): no type pair I <= J");
}

void PairCapsphIVF::init_style()
{
  if (!atom->vest_flag)
    error->all(FLERR, "pair_style sph/ivf requires atom_style sph (per-atom vest)");
  any_active = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && active[i][j]) any_active = 1;
  // eta* = 0 everywhere: no neighbour list, nothing to compute (MODEL.md: it costs nothing)
  if (any_active) CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphIVF::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/ivf: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} L0 etastar <eta*>, or pair_coeff {} {} none)", i, j, i, j, i, j);
  // contact area S over the shear thickness L0/2 (Eq. 3.27): S = L0 (2D), L0^2 (3D)
  const double area = (domain->dimension == 3) ? L0[i][j] * L0[i][j] : L0[i][j];
  gamma[i][j] = active[i][j] ? area * etastar[i][j] / (0.5 * L0[i][j]) : 0.0;
  gamma[j][i] = gamma[i][j];
  etastar[j][i] = etastar[i][j];
  L0[j][i] = L0[i][j];
  active[j][i] = active[i][j];
  return active[i][j] ? L0[i][j] : 0.0;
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
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq > cutsq[itype][jtype]) continue;    // Eq. 3.30: r <= L0
      const double g = gamma[itype][jtype];
      const double fx = -g * (v[i][0] - v[j][0]);
      const double fy = -g * (v[i][1] - v[j][1]);
      const double fz = -g * (v[i][2] - v[j][2]);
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

void *PairCapsphIVF::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "capsph/ivf_gamma") == 0) return (void *) gamma;
  if (strcmp(str, "capsph/etastar") == 0) return (void *) etastar;
  return nullptr;
}

void PairCapsphIVF::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double s[2] = {L0[i][j], etastar[i][j]};
        CapsphUtil::write_values(fp, s, 2);
      }
    }
}

void PairCapsphIVF::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      CapsphUtil::read_values(fp, &setflag[i][j], 1, me, world, error);
      if (setflag[i][j]) {
        double s[2];
        CapsphUtil::read_values(fp, s, 2, me, world, error);
        L0[i][j] = s[0];
        etastar[i][j] = s[1];
        active[i][j] = (s[1] > 0.0);
      }
    }
}

void PairCapsphIVF::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (active[i][i]) fprintf(fp, "%d %.15g etastar %.15g\n", i, L0[i][i], etastar[i][i]);
    else fprintf(fp, "%d none\n", i);
}

void PairCapsphIVF::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (active[i][j]) fprintf(fp, "%d %d %.15g etastar %.15g\n", i, j, L0[i][j], etastar[i][j]);
      else fprintf(fp, "%d %d none\n", i, j);
}

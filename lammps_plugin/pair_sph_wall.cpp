/* capsph: pair_style sph/wall, see pair_sph_wall.h and docs/pair_sph_wall.md

   pair_style sph/wall [K <K>] [beta <beta_w>] [hw <h_w>]
   pair_coeff I J [<K> <beta_w> <h_w>]    |    pair_coeff I J none
   Defaults: K = 88.2 m^2/s^2 (0.05 c^2 at c = 42 m/s), beta_w = 1; h_w has no
   default (a length: the decks use 0.4 L0 on the skin rows); pair_coeff I J alone takes the values
   of the pair_style line.

   F_ij / m_i = (K / beta_w) (r_ij / r^2) Wt(r / h_w) 2 m_j / (m_i + m_j)
   Wt(q) = (1 + 2.5 q + 2 q^2)(2 - q)^5 for q < 2, else 0          (MODEL.md)
   The force is central and depends on r only, so it derives from the potential
   U(r) = mu (K / beta_w) G(r / h_w), G(q) = int_q^2 Wt(s)/s ds, mu = 2 m_i m_j/(m_i + m_j),
   which is tallied as energy.  Its only job is to keep liquid out of the wall. */

#include "pair_sph_wall.h"

#include "capsph_api.h"
#include "capsph_kernels.h"
#include "capsph_util.h"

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

PairCapsphWall::PairCapsphWall(LAMMPS *lmp) : Pair(lmp)
{
  restartinfo = 1;
  single_enable = 1;
  writedata = 1;
  K = betaw = hw = mu = nullptr;
  active = nullptr;
  K_default = 88.2;
  beta_default = 1.0;
  hw_default = 0.0;
}

PairCapsphWall::~PairCapsphWall()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(K);
    memory->destroy(betaw);
    memory->destroy(hw);
    memory->destroy(mu);
    memory->destroy(active);
  }
}

void PairCapsphWall::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(K, n + 1, n + 1, "pair:K");
  memory->create(betaw, n + 1, n + 1, "pair:betaw");
  memory->create(hw, n + 1, n + 1, "pair:hw");
  memory->create(mu, n + 1, n + 1, "pair:mu");
  memory->create(active, n + 1, n + 1, "pair:active");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = active[i][j] = 0;
      K[i][j] = betaw[i][j] = hw[i][j] = mu[i][j] = 0.0;
    }
}

void PairCapsphWall::settings(int narg, char **arg)
{
  const std::string ps = "pair_style sph/wall";
  K_default = 88.2;
  beta_default = 1.0;
  hw_default = 0.0;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "pair_style sph/wall: keyword '{}' needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "K") == 0) K_default = CapsphUtil::positive(FLERR, ps, "K", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "beta") == 0)
      beta_default = CapsphUtil::positive(FLERR, ps, "beta_w", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "hw") == 0)
      hw_default = CapsphUtil::positive(FLERR, ps, "h_w", arg[iarg + 1], lmp, error);
    else error->all(FLERR, "pair_style sph/wall: unknown keyword '{}'", arg[iarg]);
  }
}

void PairCapsphWall::coeff(int narg, char **arg)
{
  if (narg != 5 && narg != 2 && !(narg == 3 && strcmp(arg[2], "none") == 0))
    error->all(FLERR, "Incorrect args for pair_coeff (sph/wall): expected I J [K beta_w h_w], or I J none");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const std::string pc = "pair_coeff (sph/wall)";
  double k_one = K_default, b_one = beta_default, h_one = hw_default;
  const int on = (narg == 5 || narg == 2);
  if (narg == 2 && hw_default <= 0.0)
    error->all(FLERR, "pair_coeff (sph/wall) {} {}: no h_w; give pair_coeff I J K beta_w h_w, or "
               "pair_style sph/wall hw <h_w>", arg[0], arg[1]);
  if (narg == 5) {
    k_one = CapsphUtil::nonneg(FLERR, pc, "K", arg[2], lmp, error);
    b_one = CapsphUtil::positive(FLERR, pc, "beta_w", arg[3], lmp, error);
    h_one = CapsphUtil::positive(FLERR, pc, "h_w", arg[4], lmp, error);
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      K[i][j] = k_one;
      betaw[i][j] = b_one;
      hw[i][j] = h_one;
      active[i][j] = on && k_one > 0.0;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair_coeff (sph/wall): no type pair I <= J");
}

void PairCapsphWall::init_style()
{
  CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphWall::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/wall: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} K beta_w h_w, or pair_coeff {} {} none)", i, j, i, j, i, j);
  if (!atom->mass_setflag[i] || !atom->mass_setflag[j])
    error->all(FLERR, "pair_style sph/wall: the masses of types {} and {} must be set", i, j);
  const double mi = atom->mass[i], mj = atom->mass[j];
  mu[i][j] = mu[j][i] = 2.0 * mi * mj / (mi + mj);
  K[j][i] = K[i][j];
  betaw[j][i] = betaw[i][j];
  hw[j][i] = hw[i][j];
  active[j][i] = active[i][j];
  return active[i][j] ? 2.0 * hw[i][j] : 0.0;
}

/* U(r) and fpair = F/r for one pair: F = mu (K/beta_w) Wt(q) / r */
inline double PairCapsphWall::energy_force(int itype, int jtype, double rsq, double &fpair) const
{
  const double r = sqrt(rsq);
  const double q = r / hw[itype][jtype];
  const double pre = mu[itype][jtype] * K[itype][jtype] / betaw[itype][jtype];
  fpair = pre * CapsphKernel::mk_wall(q) / rsq;
  return pre * CapsphKernel::mk_wall_potential(q);
}

void PairCapsphWall::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  double **x = atom->x;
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
      if (rsq >= cutsq[itype][jtype]) continue;
      double fpair;
      const double evdwl = energy_force(itype, jtype, rsq, fpair);
      f[i][0] += delx * fpair;
      f[i][1] += dely * fpair;
      f[i][2] += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (evflag) ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

double PairCapsphWall::single(int, int, int itype, int jtype, double rsq, double, double, double &fforce)
{
  fforce = 0.0;
  if (!active[itype][jtype] || rsq >= cutsq[itype][jtype]) return 0.0;
  return energy_force(itype, jtype, rsq, fforce);
}

void PairCapsphWall::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&active[i][j], sizeof(int), 1, fp);
        const double s[3] = {K[i][j], betaw[i][j], hw[i][j]};
        CapsphUtil::write_values(fp, s, 3);
      }
    }
}

void PairCapsphWall::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      CapsphUtil::read_values(fp, &setflag[i][j], 1, me, world, error);
      if (setflag[i][j]) {
        CapsphUtil::read_values(fp, &active[i][j], 1, me, world, error);
        double s[3];
        CapsphUtil::read_values(fp, s, 3, me, world, error);
        K[i][j] = s[0];
        betaw[i][j] = s[1];
        hw[i][j] = s[2];
      }
    }
}

void PairCapsphWall::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (active[i][i]) fprintf(fp, "%d %.15g %.15g %.15g\n", i, K[i][i], betaw[i][i], hw[i][i]);
    else fprintf(fp, "%d none\n", i);
}

void PairCapsphWall::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (active[i][j]) fprintf(fp, "%d %d %.15g %.15g %.15g\n", i, j, K[i][j], betaw[i][j], hw[i][j]);
      else fprintf(fp, "%d %d none\n", i, j);
}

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
   which is tallied as energy (capsph_model.h: wall_energy_force, mk_wall_potential).
   Its only job is to keep liquid out of the wall. */

#include "pair_sph_wall.h"

#include "capsph_api.h"
#include "capsph_model.h"
#include "capsph_pair_loop.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CapsphModel;

static const char pcmd[] = "pair_coeff (sph/wall)";

PairCapsphWall::PairCapsphWall(LAMMPS *lmp) :
    Pair(lmp), table(lmp, this), K_default(88.2), beta_default(1.0), hw_default(0.0)
{
  restartinfo = 1;
  single_enable = 1;
  writedata = 1;
  p_on = table.add_pair("wall");
  p_K = table.add_pair("wall_K");
  p_beta = table.add_pair("wall_beta");
  p_hw = table.add_pair("wall_hw");
  p_pre = table.add_pair("wall_pre");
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
    error->all(FLERR, "Incorrect args for {}: expected I J [K beta_w h_w], or I J none", pcmd);
  double k_one = K_default, b_one = beta_default, h_one = hw_default;
  const int on = (narg == 5 || narg == 2);
  if (narg == 2 && hw_default <= 0.0)
    error->all(FLERR, "{} {} {}: no h_w; give pair_coeff I J K beta_w h_w, or pair_style sph/wall hw <h_w>",
               pcmd, arg[0], arg[1]);
  if (narg == 5) {
    k_one = CapsphUtil::nonneg(FLERR, pcmd, "K", arg[2], lmp, error);
    b_one = CapsphUtil::positive(FLERR, pcmd, "beta_w", arg[3], lmp, error);
    h_one = CapsphUtil::positive(FLERR, pcmd, "h_w", arg[4], lmp, error);
  }
  table.for_pairs(arg[0], arg[1], pcmd, [&](int i, int j) {
    table(p_K, i, j) = k_one;
    table(p_beta, i, j) = b_one;
    table(p_hw, i, j) = h_one;
    table(p_on, i, j) = on && k_one > 0.0;
  });
}

void PairCapsphWall::init_style()
{
  if (comm->me == 0 && strcmp(update->unit_style, "si") != 0)
    error->warning(FLERR, "pair_style sph/wall: units {}: the default K = 88.2 is in m^2/s^2 (units si); "
                   "give K in these units", update->unit_style);
  CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphWall::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/wall: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} K beta_w h_w, or pair_coeff {} {} none)", i, j, i, j, i, j);
  if (!atom->mass_setflag[i] || !atom->mass_setflag[j])
    error->all(FLERR, "pair_style sph/wall: the masses of types {} and {} must be set", i, j);
  table(p_pre, i, j) = table(p_on, i, j) != 0.0
      ? wall_prefactor(table(p_K, i, j), table(p_beta, i, j), atom->mass[i], atom->mass[j]) : 0.0;
  table.mirror(i, j);
  return table(p_on, i, j) != 0.0 ? 2.0 * table(p_hw, i, j) : 0.0;
}

/* U(r) and fpair = F/r for one pair: F = mu (K/beta_w) Wt(q) / r */
inline double PairCapsphWall::energy_force(int itype, int jtype, double rsq, double &fpair, bool energy) const
{
  return wall_energy_force(sqrt(rsq), rsq, table(p_pre, itype, jtype), 1.0 / table(p_hw, itype, jtype),
                           fpair, energy);
}

void PairCapsphWall::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  CapsphLoop::for_each_pair(list, x, type, cutsq, [&](int i, int j, int itype, int jtype, double delx,
                                                      double dely, double delz, double rsq) {
    double fpair;
    const double evdwl = energy_force(itype, jtype, rsq, fpair, eflag_either);
    CapsphLoop::add_pair_force(f, i, j, nlocal, newton_pair, delx * fpair, dely * fpair, delz * fpair);
    if (evflag) ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
  });
  if (vflag_fdotr) virial_fdotr_compute();
}

double PairCapsphWall::single(int, int, int itype, int jtype, double rsq, double, double, double &fforce)
{
  fforce = 0.0;
  if (table(p_on, itype, jtype) == 0.0 || rsq >= cutsq[itype][jtype]) return 0.0;
  return energy_force(itype, jtype, rsq, fforce, true);
}

void PairCapsphWall::write_restart(FILE *fp) { table.write_restart(fp); }
void PairCapsphWall::read_restart(FILE *fp) { table.read_restart(fp); }

std::string PairCapsphWall::row(int i, int j) const
{
  if (table(p_on, i, j) == 0.0) return "none";
  return fmt::format("{:.15g} {:.15g} {:.15g}", table(p_K, i, j), table(p_beta, i, j), table(p_hw, i, j));
}

void PairCapsphWall::write_data(FILE *fp)
{
  table.write_data(fp, [&](int i, int j) { return row(i, j); });
}

void PairCapsphWall::write_data_all(FILE *fp)
{
  table.write_data_all(fp, [&](int i, int j) { return row(i, j); });
}

/* capsph: the restart I/O of the SPH fluid shared by pair_style sph/tait and sph/capillary
   (capsph_fluid_base.h): the settings, the solid types and the coefficient table. */

#include "capsph_fluid_base.h"

#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "error.h"

#include <cstdio>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   restart: the settings (the solid types among them: hybrid stores only settings),
   then the coefficient table
------------------------------------------------------------------------- */

void CapsphFluidBase::write_restart_settings(FILE *fp)
{
  const int ints[5] = {kernel, floor_mode, boundary, wall_floor, overlap_warn};
  const double dbl[7] = {h, support, delta, overlap_frac, L0_user, rest_P, rest_rho};
  CapsphUtil::write_values(fp, ints, 5);
  CapsphUtil::write_values(fp, dbl, 7);
  if (boundary == BOUNDARY_ADAMI) CapsphUtil::write_values(fp, adami_g, 3);
  const double follow[2] = {follow_tau, follow_dry};
  if (follows()) CapsphUtil::write_values(fp, follow, 2);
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
  double dbl[7];
  CapsphUtil::read_values(fp, ints, 5, me, world, error);
  CapsphUtil::read_values(fp, dbl, 7, me, world, error);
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
  rest_P = dbl[5];
  rest_rho = dbl[6];
  if (boundary == BOUNDARY_ADAMI) CapsphUtil::read_values(fp, adami_g, 3, me, world, error);
  if (follows()) {
    double follow[2];
    CapsphUtil::read_values(fp, follow, 2, me, world, error);
    follow_tau = follow[0];
    follow_dry = follow[1];
  }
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

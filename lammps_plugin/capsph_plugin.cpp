/* capsph: the one registration file; every style the plugin adds is listed here. */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_sph_dtlimit.h"
#include "compute_sph_pressure.h"
#include "fix_sph_guard.h"
#include "fix_sph_xsph.h"
#include "pair_sph_capillary.h"
#include "pair_sph_ipf.h"
#include "pair_sph_ivf.h"
#include "pair_sph_tait.h"
#include "pair_sph_wall.h"

using namespace LAMMPS_NS;

static Pair *pair_sph_tait_creator(LAMMPS *lmp) { return new PairCapsphTait(lmp); }
static Pair *pair_sph_capillary_creator(LAMMPS *lmp) { return new PairCapsphCapillary(lmp); }
static Pair *pair_sph_ipf_creator(LAMMPS *lmp) { return new PairCapsphIPF(lmp); }
static Pair *pair_sph_ivf_creator(LAMMPS *lmp) { return new PairCapsphIVF(lmp); }
static Pair *pair_sph_wall_creator(LAMMPS *lmp) { return new PairCapsphWall(lmp); }
static Fix *fix_sph_xsph_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixCapsphXSPH(lmp, narg, arg);
}
static Fix *fix_sph_guard_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixCapsphGuard(lmp, narg, arg);
}
static Compute *compute_sph_dtlimit_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeCapsphDtLimit(lmp, narg, arg);
}
static Compute *compute_sph_pressure_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new ComputeCapsphPressure(lmp, narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "capsph developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "sph/tait";
  plugin.info = "capsph: SPH liquid, Tait EOS with floor, Monaghan viscosity (MODEL.md 3.15-3.19, 6.1)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_tait_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/capillary";
  plugin.info = "capsph: the whole capillary model in one pass (MODEL.md Eq. 3.31)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_capillary_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/ipf";
  plugin.info = "capsph: inter-particle force of Li et al. (MODEL.md 3.24-3.26)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_ipf_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/ivf";
  plugin.info = "capsph: liquid-solid interfacial viscous force (MODEL.md 3.27-3.30)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_ivf_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/wall";
  plugin.info = "capsph: repulsive boundary force after Monaghan & Kajtar 2009";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph_wall_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "sph/xsph";
  plugin.info = "capsph: SPH integrator with XSPH (MODEL.md 3.20)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sph_xsph_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/guard";
  plugin.info = "capsph: stability guard and adaptive time step (MODEL.md 3.21-3.23)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sph_guard_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/dtlimit";
  plugin.info = "capsph: stable time step limits (MODEL.md 3.21-3.23, IVF)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_sph_dtlimit_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/pressure";
  plugin.info = "capsph: per-atom EOS pressure with the floor (MODEL.md 3.16, 6.1)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_sph_pressure_creator;
  (*register_plugin)(&plugin, lmp);
}

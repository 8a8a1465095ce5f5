/* capsph: the one registration file; every style the plugin adds is listed here. */

#include "lammpsplugin.h"
#include "version.h"

#include "fix_sph_xsph.h"
#include "pair_sph_tait.h"

using namespace LAMMPS_NS;

static Pair *pair_sph_tait_creator(LAMMPS *lmp) { return new PairCapsphTait(lmp); }
static Fix *fix_sph_xsph_creator(LAMMPS *lmp, int narg, char **arg)
{
  return new FixCapsphXSPH(lmp, narg, arg);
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

  plugin.style = "fix";
  plugin.name = "sph/xsph";
  plugin.info = "capsph: SPH integrator with XSPH (MODEL.md 3.20)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_sph_xsph_creator;
  (*register_plugin)(&plugin, lmp);
}

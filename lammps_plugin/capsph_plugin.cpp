/* capsph: the one registration file; every style the plugin adds is listed here. */

#include "lammpsplugin.h"
#include "version.h"

#include "command_sph_checkvar.h"
#include "command_sph_model.h"
#include "compute_sph_dtlimit.h"
#include "compute_sph_pressure.h"
#include "fix_sph_clfriction.h"
#include "fix_sph_guard.h"
#include "fix_sph_xsph.h"
#include "pair_sph_capillary.h"
#include "pair_sph_ipf.h"
#include "pair_sph_ivf.h"
#include "pair_sph_tait.h"
#include "pair_sph_wall.h"

using namespace LAMMPS_NS;

namespace {
// one factory per kind of style: pair styles take (lmp), fixes and computes (lmp, narg, arg)
template <class T> Pair *make_pair(LAMMPS *lmp) { return new T(lmp); }
template <class T> Command *make_command(LAMMPS *lmp) { return new T(lmp); }
template <class T> Fix *make_fix(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }
template <class T> Compute *make_compute(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }

struct StyleEntry {
  const char *style, *name, *info;
  lammpsplugin_factory1 *v1;    // pair styles, commands
  lammpsplugin_factory2 *v2;    // fixes, computes
};

const StyleEntry STYLES[] = {
    {"pair", "sph/tait", "capsph: SPH liquid, Tait EOS with floor, Monaghan viscosity (MODEL.md 3.15-3.19, 6.1)",
     (lammpsplugin_factory1 *) &make_pair<PairCapsphTait>, nullptr},
    {"pair", "sph/capillary", "capsph: the whole capillary model in one pass (MODEL.md Eq. 3.31)",
     (lammpsplugin_factory1 *) &make_pair<PairCapsphCapillary>, nullptr},
    {"pair", "sph/ipf", "capsph: inter-particle force of Li et al. (MODEL.md 3.24-3.26)",
     (lammpsplugin_factory1 *) &make_pair<PairCapsphIPF>, nullptr},
    {"pair", "sph/ivf", "capsph: liquid-solid interfacial viscous force (MODEL.md 3.27-3.30)",
     (lammpsplugin_factory1 *) &make_pair<PairCapsphIVF>, nullptr},
    {"pair", "sph/wall", "capsph: repulsive boundary force after Monaghan & Kajtar 2009",
     (lammpsplugin_factory1 *) &make_pair<PairCapsphWall>, nullptr},
    {"fix", "sph/xsph", "capsph: SPH integrator with XSPH (MODEL.md 3.20)", nullptr,
     (lammpsplugin_factory2 *) &make_fix<FixCapsphXSPH>},
    {"fix", "sph/guard", "capsph: stability guard and adaptive time step (MODEL.md 3.21-3.23)", nullptr,
     (lammpsplugin_factory2 *) &make_fix<FixCapsphGuard>},
    {"fix", "sph/clfriction", "capsph: contact-line friction, molecular-kinetic theory (optional, not in the thesis)",
     nullptr, (lammpsplugin_factory2 *) &make_fix<FixCapsphCLFriction>},
    {"command", "sph/checkvar", "capsph: deck checks of -var values (a number) and names (read by the deck)",
     (lammpsplugin_factory1 *) &make_command<CommandCapsphCheckVar>, nullptr},
    {"command", "sph/model", "capsph: a deck variable from one of the model's equations (the CFL step, the rest density)",
     (lammpsplugin_factory1 *) &make_command<CommandCapsphModel>, nullptr},
    {"compute", "sph/dtlimit", "capsph: stable time step limits (MODEL.md 3.21-3.23, IVF)", nullptr,
     (lammpsplugin_factory2 *) &make_compute<ComputeCapsphDtLimit>},
    {"compute", "sph/pressure", "capsph: per-atom EOS pressure with the floor (MODEL.md 3.16, 6.1)", nullptr,
     (lammpsplugin_factory2 *) &make_compute<ComputeCapsphPressure>},
};
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  for (const StyleEntry &s : STYLES) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.author = "capsph developers";
    plugin.handle = handle;
    plugin.style = s.style;
    plugin.name = s.name;
    plugin.info = s.info;
    if (s.v1)
      plugin.creator.v1 = s.v1;
    else
      plugin.creator.v2 = s.v2;
    (*register_plugin)(&plugin, lmp);
  }
}

/* capsph: the command sph/model, see command_sph_model.h

   sph/model NAME timestep h c factor      NAME = factor x 0.25 h / c     (Eq. 3.21, the CFL
                                           step of the liquid at rest: dt_cfl_rest)
   sph/model NAME rest_density rho0 L0 L0ref   NAME = rho0 (1 + 0.0104 / (L0 / L0ref))
                                           (rest_density: the default liquid's measured rest
                                           density, docs/calibration.md)
   sph/model NAME etastar eta L0 Ls        NAME = eta L0 / (L0 + 2 Ls)   (Eq. 3.29: the
                                           interfacial viscosity of a slip length Ls)
   sph/model NAME poiseuille_force nu umax W   NAME = 8 nu umax / W^2  (the body force per unit
                                           mass of a plane Poiseuille flow of peak speed umax)

   NAME becomes an internal-style variable holding the number (read as v_NAME or ${NAME}),
   printed on the screen and in the log.  The arguments are numbers (a deck gives them as ${...} or $(...)). */

#include "command_sph_model.h"

#include "capsph_model.h"
#include "capsph_util.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "utils.h"
#include "variable.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace CapsphModel;

static const char mcmd[] = "sph/model";

void CommandCapsphModel::command(int narg, char **arg)
{
  const char usage[] = "expected 'sph/model NAME timestep h c factor', "
                       "'sph/model NAME rest_density rho0 L0 L0ref', 'sph/model NAME etastar eta L0 Ls' or "
                       "'sph/model NAME poiseuille_force nu umax W'";
  if (narg < 2) error->all(FLERR, "Illegal {} command: {}", mcmd, usage);
  const std::string name = arg[0], what = arg[1];
  double value = 0.0;
  std::string formula;
  if (what == "timestep" && narg == 5) {
    const double h = CapsphUtil::positive(FLERR, mcmd, "h", arg[2], lmp, error);
    const double c = CapsphUtil::positive(FLERR, mcmd, "c", arg[3], lmp, error);
    const double factor = CapsphUtil::positive(FLERR, mcmd, "factor", arg[4], lmp, error);
    // to the 15 digits that 'timestep ${dt}' passes on: v_dt is then the step the run takes
    value = std::stod(fmt::format("{:.15g}", dt_cfl_rest(h, c, factor)));
    formula = fmt::format("{} x 0.25 h/c (Eq. 3.21), h = {}, c = {}", factor, h, c);
  } else if (what == "rest_density" && narg == 5) {
    const double rho0 = CapsphUtil::positive(FLERR, mcmd, "rho0", arg[2], lmp, error);
    const double L0 = CapsphUtil::positive(FLERR, mcmd, "L0", arg[3], lmp, error);
    const double L0ref = CapsphUtil::positive(FLERR, mcmd, "L0ref", arg[4], lmp, error);
    value = rest_density(rho0, L0, L0ref);
    formula = fmt::format("rho0 (1 + 0.0104 / (L0/L0ref)), rho0 = {}, L0 = {}, L0ref = {}", rho0, L0, L0ref);
  } else if (what == "etastar" && narg == 5) {
    const double eta = CapsphUtil::positive(FLERR, mcmd, "eta", arg[2], lmp, error);
    const double L0 = CapsphUtil::positive(FLERR, mcmd, "L0", arg[3], lmp, error);
    const double Ls = CapsphUtil::nonneg(FLERR, mcmd, "slip length Ls", arg[4], lmp, error);
    value = ivf_etastar(eta, L0, Ls);
    formula = fmt::format("eta L0 / (L0 + 2 Ls) (Eq. 3.29), eta = {}, L0 = {}, Ls = {}", eta, L0, Ls);
  } else if (what == "poiseuille_force" && narg == 5) {
    const double nu = CapsphUtil::positive(FLERR, mcmd, "nu", arg[2], lmp, error);
    const double umax = CapsphUtil::nonneg(FLERR, mcmd, "umax", arg[3], lmp, error);
    const double W = CapsphUtil::positive(FLERR, mcmd, "W", arg[4], lmp, error);
    value = poiseuille_body_force(nu, umax, W);
    formula = fmt::format("8 nu umax / W^2 (plane Poiseuille), nu = {}, umax = {}, W = {}", nu, umax, W);
  } else {
    error->all(FLERR, "Illegal {} command '{}': {}", mcmd, what, usage);
  }
  // an internal-style variable holds the double itself (an equal-style one would re-parse a
  // printed number, which LAMMPS's formula reader does not always round back exactly)
  Variable *var = input->variable;
  if (var->find(name.c_str()) >= 0) var->set(fmt::format("{} delete", name));
  var->set(fmt::format("{} internal 0.0", name));
  var->internal_set(var->find(name.c_str()), value);
  if (comm->me == 0) utils::logmesg(lmp, "sph/model: {} = {:.10g} = {}\n", name, value, formula);
}

/* capsph: compute sph/dtlimit, see compute_sph_dtlimit.h and docs/compute_sph_dtlimit.md

   compute ID group sph/dtlimit [h <h>] [c <c>] [nu <nu>] [etastar <eta*> L0 <L0>]

   Over the atoms of the group (the liquid), every time it is invoked:
     dt_cfl   = 0.25 h / (c_max + |u|_max)                      (Eq. 3.21)
     dt_force = 0.25 sqrt(h / |a|_max),  a = f/m                (Eq. 3.22)
     dt_visc  = 0.125 h^2 / nu                                   (Eq. 3.23)
     dt_ivf   = 0.1 m_min / g_ivf, g_ivf = S eta* / (L0/2) the IVF drag coefficient,
                so that the IVF number g_ivf dt / m = 2 eta* dt / m (2D) stays <= 0.1
                (explicit update of Eq. 3.30 is accurate only while it is << 1)
   Scalar: dt_limit = the smallest.  Vector (8): dt_limit, dt_cfl, dt_force, dt_visc,
   dt_ivf, |u|_max, |a|_max, IVF number at the current dt.
   h, c come from the fluid style (sph/tait or sph/capillary), eta* from the IVF style
   (sph/ivf or sph/capillary), by typed lookup, unless given (a given h or L0 must agree
   with the fluid's); every formula is in capsph_model.h;
   nu (kinematic viscosity, m^2/s) should be the measured one (docs/calibration.md);
   without it the 2D estimate nu = alpha c h / 8 of MODEL.md is used. */

#include "compute_sph_dtlimit.h"

#include "capsph_coupling.h"
#include "capsph_model.h"
#include "capsph_util.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace CapsphModel;

static const char cmd[] = "compute sph/dtlimit";

ComputeCapsphDtLimit::ComputeCapsphDtLimit(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), limiting(0), h_user(-1.0), c_user(-1.0), nu_user(-1.0),
    gamma_user(-1.0), L0_user(-1.0), h(0.0), cmax(0.0), nu(0.0), gamma_ivf(0.0), mmin(0.0), nu_estimated(0)
{
  scalar_flag = vector_flag = 1;
  size_vector = 8;
  extscalar = extvector = 0;
  vector = new double[size_vector];
  double etastar = -1.0;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword '{}' needs a value", cmd, arg[iarg]);
    if (strcmp(arg[iarg], "h") == 0) h_user = CapsphUtil::positive(FLERR, cmd, "h", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "c") == 0) c_user = CapsphUtil::positive(FLERR, cmd, "c", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "nu") == 0) nu_user = CapsphUtil::positive(FLERR, cmd, "nu", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "etastar") == 0) etastar = CapsphUtil::nonneg(FLERR, cmd, "eta*", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "L0") == 0) L0_user = CapsphUtil::positive(FLERR, cmd, "L0", arg[iarg + 1], lmp, error);
    else error->all(FLERR, "{}: unknown keyword '{}'", cmd, arg[iarg]);
  }
  if ((etastar >= 0.0) != (L0_user > 0.0)) error->all(FLERR, "{}: 'etastar' and 'L0' go together", cmd);
  if (etastar >= 0.0) gamma_user = ivf_gamma(etastar, L0_user, domain->dimension);    // Eq. 3.30
}

ComputeCapsphDtLimit::~ComputeCapsphDtLimit() { delete[] vector; }

const char *ComputeCapsphDtLimit::limit_name(int i)
{
  static const char *names[] = {"dt_limit", "CFL (Eq. 3.21)", "force (Eq. 3.22)",
                                "viscous (Eq. 3.23)", "interfacial viscous force (2 eta* dt/m <= 0.1)"};
  return (i >= 0 && i <= 4) ? names[i] : "?";
}

void ComputeCapsphDtLimit::init()
{
  const int ntypes = atom->ntypes;
  // which types are in the group
  std::vector<int> here(ntypes + 1, 0), all(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) here[atom->type[i]] = 1;
  MPI_Allreduce(here.data(), all.data(), ntypes + 1, MPI_INT, MPI_MAX, world);
  if (group->count(igroup) == 0)
    error->all(FLERR, "{}: group {} is empty: there is no particle to take the limits over; give "
               "the compute the liquid group", cmd, group->names[igroup]);

  // the fluid and the IVF styles, typed; a given h or L0 must agree with the fluid's
  CapsphFluid *fluid = CapsphCoupling::find_fluid(lmp);
  CapsphIVF *ivf = CapsphCoupling::find_ivf(lmp);
  if (fluid && h_user > 0.0) CapsphCoupling::check_same(lmp, cmd, "h", h_user, fluid->fluid_style(), fluid->fluid_h());
  h = h_user > 0.0 ? h_user : (fluid ? fluid->fluid_h() : -1.0);
  if (h <= 0.0) error->all(FLERR, "{}: no fluid pair style (sph/tait, sph/capillary) to take h from; give 'h'", cmd);
  cmax = c_user;
  double amax = 0.0;
  gamma_ivf = gamma_user > 0.0 ? gamma_user : 0.0;
  mmin = 0.0;
  for (int t = 1; t <= ntypes; t++) {
    if (!all[t]) continue;
    if (fluid && L0_user > 0.0 && fluid->fluid_spacing(t) > 0.0 && !fluid->fluid_solid(t))
      CapsphCoupling::check_same(lmp, cmd, "L0", L0_user, fmt::format("type {} of {}", t, fluid->fluid_style()),
                                 fluid->fluid_spacing(t));
    if (c_user <= 0.0 && fluid && fluid->fluid_has_eos(t)) cmax = MAX(cmax, fluid->fluid_soundspeed(t));
    if (mmin == 0.0 || atom->mass[t] < mmin) mmin = atom->mass[t];
    if (ivf && gamma_user < 0.0) gamma_ivf = MAX(gamma_ivf, ivf->ivf_gamma_max(t));
    for (int s = 1; s <= ntypes && fluid; s++)
      if (all[s]) amax = MAX(amax, fluid->fluid_alpha(t, s));
  }
  if (cmax <= 0.0)
    error->all(FLERR, "{}: the types of group {} have no sound speed in a fluid pair style; give 'c'",
               cmd, group->names[igroup]);
  if (mmin <= 0.0) error->all(FLERR, "{}: group {} has no atoms with a mass", cmd, group->names[igroup]);
  nu_estimated = (nu_user <= 0.0);
  nu = nu_user > 0.0 ? nu_user : nu_estimate(amax, cmax, h);    // MODEL.md 2D estimate
}

void ComputeCapsphDtLimit::compute_vector()
{
  invoked_vector = update->ntimestep;
  double **v = atom->v;
  double **f = atom->f;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double loc[2] = {0.0, 0.0};    // max |u|^2, max |a|^2
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double u2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    const double im = 1.0 / mass[type[i]];
    const double a2 = (f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) * im * im;
    loc[0] = MAX(loc[0], u2);
    loc[1] = MAX(loc[1], a2);
  }
  double glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_MAX, world);
  const double umax = sqrt(glob[0]);
  const double amax = sqrt(glob[1]) * force->ftm2v;
  const double big = 1.0e300;

  vector[1] = dt_cfl(h, cmax, umax);                                   // Eq. 3.21
  vector[2] = amax > 0.0 ? dt_force(h, amax) : big;                    // Eq. 3.22
  vector[3] = nu > 0.0 ? dt_viscous(h, nu) : big;                      // Eq. 3.23
  vector[4] = gamma_ivf > 0.0 ? dt_ivf(mmin, gamma_ivf) : big;         // explicit IVF
  limiting = 1;
  for (int k = 2; k <= 4; k++)
    if (vector[k] < vector[limiting]) limiting = k;
  vector[0] = vector[limiting];
  vector[5] = umax;
  vector[6] = amax;
  vector[7] = ivf_number(gamma_ivf, update->dt, mmin);
}

double ComputeCapsphDtLimit::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  scalar = vector[0];
  return scalar;
}

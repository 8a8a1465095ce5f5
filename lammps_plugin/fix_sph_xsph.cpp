/* capsph: fix sph/xsph, see fix_sph_xsph.h and docs/fix_sph_xsph.md

   fix ID group sph/xsph psi <psi> [solid <group>]

   Integrates the liquid group with velocity Verlet, the density by the continuity
   rate drho (Eq. 3.15), vest = the velocity extrapolated to the time of the force
   computation (as LAMMPS's fix sph does), and moves particles with the XSPH velocity
       dr_i/dt = v_i + psi sum_j 2 m_j (v_j - v_i) W_ij / (rho_i + rho_j)     (Eq. 3.20)
   in the standard Monaghan sign (MODEL.md corrects the thesis's (v_i - v_j)).
   The sum is computed by pair_style sph/tait in its force loop (liquid pairs only).
   Solids are never integrated here: they are fixed, or moved by fix move; the
   'solid' group has its vest set to v after every integration so that the pair
   styles see the prescribed wall velocity.

   Density: LAMMPS's fix sph computes the forces at x(t+dt) with rho(t+dt/2), half a
   step behind; for sound waves that lag is a negative damping of rate ~ omega^2 dt/4,
   and without enough artificial viscosity a liquid at rest blows up from round-off
   (tests/test_tait.py::test_acoustic_stability_without_viscosity shows it).  Here, like vest, the
   density seen by the force computation is extrapolated to the time of x:
       rho_half = rho(t) + dt/2 drho(t),  rho = rho(t) + dt drho(t)   (initial_integrate)
       rho(t+dt) = rho_half + dt/2 drho(t+dt)                         (final_integrate)
   so the pressure is in phase with the positions. */

#include "fix_sph_xsph.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "pair.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixCapsphXSPH::FixCapsphXSPH(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), psi(0.0), dtv(0.0), dtf(0.0), dtr(0.0), solid_group(-1), solid_groupbit(0),
    xsph_ptr(nullptr), rho_half(nullptr)
{
  if (!atom->rho_flag || !atom->vest_flag || !atom->drho)
    error->all(FLERR, "fix sph/xsph requires atom_style sph (per-atom rho, drho and vest)");
  if (narg < 5 || strcmp(arg[3], "psi") != 0)
    error->all(FLERR, "Illegal fix sph/xsph command: expected fix ID group sph/xsph psi <psi> [solid <group>]");
  psi = utils::numeric(FLERR, arg[4], false, lmp);
  if (psi < 0.0 || psi > 1.0) error->all(FLERR, "fix sph/xsph: psi must be in [0, 1], got {}", arg[4]);

  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "solid") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "fix sph/xsph: keyword 'solid' needs a group ID");
      solid_group = group->find(arg[iarg + 1]);
      if (solid_group < 0) error->all(FLERR, "fix sph/xsph: solid group '{}' does not exist", arg[iarg + 1]);
      solid_groupbit = group->bitmask[solid_group];
      iarg += 2;
    } else {
      error->all(FLERR, "fix sph/xsph: unknown keyword '{}'", arg[iarg]);
    }
  }
  time_integrate = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

FixCapsphXSPH::~FixCapsphXSPH()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(rho_half);
}

int FixCapsphXSPH::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= POST_INTEGRATE;
  mask |= FINAL_INTEGRATE;
  mask |= PRE_FORCE;    // for setup_pre_force(); pre_force() itself does nothing
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixCapsphXSPH::init()
{
  if (solid_groupbit) {
    int overlap = 0, any;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & solid_groupbit)) overlap = 1;
    MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR, "fix sph/xsph: atoms of the solid group {} are also in the integrated group {}; "
                 "solids must not be integrated by the liquid fix", group->names[solid_group],
                 group->names[igroup]);
  }
  reset_dt();
  xsph_ptr = nullptr;
  if (psi > 0.0) {
    int dim;
    int *flag = force->pair ? (int *) force->pair->extract("capsph/xsph_flag", dim) : nullptr;
    void *p = force->pair ? force->pair->extract("capsph/xsph", dim) : nullptr;
    if (!flag || !p)
      error->all(FLERR, "fix sph/xsph with psi > 0 needs pair_style sph/tait (alone or in hybrid/overlay)");
    *flag = 1;    // pair_style sph/tait computes the XSPH sum from now on
    xsph_ptr = (double ***) p;
  }
}

void FixCapsphXSPH::copy_vest(int bits)
{
  double **v = atom->v;
  double **vest = atom->vest;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & bits) {
      vest[i][0] = v[i][0];
      vest[i][1] = v[i][1];
      vest[i][2] = v[i][2];
    }
}

void FixCapsphXSPH::setup_pre_force(int)
{
  copy_vest(groupbit | solid_groupbit);
  // ghosts were made before vest was set: bring their vest (and rho) up to date,
  // or the first force call sees stale velocities across subdomain and periodic faces
  comm->forward_comm();
}

/* ---------------------------------------------------------------------- */

void FixCapsphXSPH::initial_integrate(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **vest = atom->vest;
  double *rho = atom->rho;
  const double *drho = atom->drho;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double **xs = (xsph_ptr ? *xsph_ptr : nullptr);

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / mass[type[i]];
    // continuity (Eq. 3.15): half step kept, full-step estimate for the forces
    rho_half[i] = rho[i] + dtr * drho[i];
    rho[i] += 2.0 * dtr * drho[i];

    // velocity extrapolated to t + dt, for the velocity-dependent pair terms
    vest[i][0] = v[i][0] + 2.0 * dtfm * f[i][0];
    vest[i][1] = v[i][1] + 2.0 * dtfm * f[i][1];
    vest[i][2] = v[i][2] + 2.0 * dtfm * f[i][2];

    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];

    // Eq. 3.20: dr/dt = v + psi * XSPH sum (computed at the previous force call)
    if (xs) {
      x[i][0] += dtv * (v[i][0] + psi * xs[i][0]);
      x[i][1] += dtv * (v[i][1] + psi * xs[i][1]);
      x[i][2] += dtv * (v[i][2] + psi * xs[i][2]);
    } else {
      x[i][0] += dtv * v[i][0];
      x[i][1] += dtv * v[i][1];
      x[i][2] += dtv * v[i][2];
    }
  }
}

void FixCapsphXSPH::post_integrate()
{
  // after every fix's initial_integrate (fix move included): prescribed solids
  if (solid_groupbit) copy_vest(solid_groupbit);
}

void FixCapsphXSPH::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  double *rho = atom->rho;
  const double *drho = atom->drho;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / mass[type[i]];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    rho[i] = rho_half[i] + dtr * drho[i];
  }
}

void FixCapsphXSPH::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;    // velocity half step (force units)
  dtr = 0.5 * update->dt;                   // density half step
}

/* ---------------------------------------------------------------------- */

void FixCapsphXSPH::grow_arrays(int nmax)
{
  memory->grow(rho_half, nmax, "sph/xsph:rho_half");
}

void FixCapsphXSPH::copy_arrays(int i, int j, int)
{
  rho_half[j] = rho_half[i];
}

int FixCapsphXSPH::pack_exchange(int i, double *buf)
{
  buf[0] = rho_half[i];
  return 1;
}

int FixCapsphXSPH::unpack_exchange(int nlocal, double *buf)
{
  rho_half[nlocal] = buf[0];
  return 1;
}

double FixCapsphXSPH::memory_usage()
{
  return (double) atom->nmax * sizeof(double);
}

/* capsph: fix sph/xsph, see fix_sph_xsph.h and docs/fix_sph_xsph.md

   fix ID group sph/xsph psi <psi> [solid <group>] [continue yes|no]

   Integrates the liquid group with velocity Verlet, the density by the continuity
   rate drho (Eq. 3.15), vest = the velocity extrapolated to the time of the force
   computation (as LAMMPS's fix sph does), and moves particles with the XSPH velocity
       dr_i/dt = v_i + psi sum_j 2 m_j (v_j - v_i) W_ij / (rho_i + rho_j)     (Eq. 3.20)
   in the standard Monaghan sign (MODEL.md corrects the thesis's (v_i - v_j)).
   The sum is computed by the fluid pair style (sph/tait or sph/capillary) in its force
   loop, found by a typed lookup (capsph_coupling.h).  Solids are never integrated here:
   they are fixed, or moved by fix move; the 'solid' group has its vest set to v after
   every integration so that the pair styles see the prescribed wall velocity.

   Density: the forces see the density extrapolated to the time of x (in phase, like vest):
       rho_half = rho(t) + dt/2 drho(t),  rho = rho(t) + dt drho(t)   (initial_integrate)
       rho(t+dt) = rho_half + dt/2 drho(t+dt)                         (final_integrate)
   With the fluid's 'floor reset' (Eq. 6.1 as printed) each of these is reset to rho0
   where it falls below.

   Continuation: a run's setup recomputes the forces from the corrected rho and vest = v,
   where a continuous run used the predicted ones.  The per-atom force, drho and XSPH sum
   of the last force call of a run are kept (they migrate with the atoms and are written
   to restart files) and used by the first step of the next run instead of setup's, so
   that 'run N; run N' and write_restart / read_restart / run N follow 'run 2N'. */

#include "fix_sph_xsph.h"

#include "capsph_model.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char cmd[] = "fix sph/xsph";

FixCapsphXSPH::FixCapsphXSPH(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), psi(0.0), dtv(0.0), dtf(0.0), dtr(0.0), solid_group(-1), solid_groupbit(0),
    fluid(nullptr), floor_mode(0), continue_flag(1), rho_half(nullptr), saved(nullptr), in_run(0),
    use_saved(0), stepped(0)
{
  if (!atom->rho_flag || !atom->vest_flag || !atom->drho)
    error->all(FLERR, "{} requires atom_style sph (per-atom rho, drho and vest)", cmd);
  if (narg < 5 || strcmp(arg[3], "psi") != 0)
    error->all(FLERR, "Illegal {} command: expected fix ID group sph/xsph psi <psi> [solid <group>] "
               "[continue yes|no]", cmd);
  psi = utils::numeric(FLERR, arg[4], false, lmp);
  if (psi < 0.0 || psi > 1.0) error->all(FLERR, "{}: psi must be in [0, 1], got {}", cmd, arg[4]);

  for (int iarg = 5; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword '{}' needs a value", cmd, arg[iarg]);
    if (strcmp(arg[iarg], "solid") == 0) {
      solid_group = group->find(arg[iarg + 1]);
      if (solid_group < 0) error->all(FLERR, "{}: solid group '{}' does not exist", cmd, arg[iarg + 1]);
      solid_groupbit = group->bitmask[solid_group];
    } else if (strcmp(arg[iarg], "continue") == 0) {
      continue_flag = CapsphUtil::parse_bool(FLERR, cmd, "continue", arg[iarg + 1], error);
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", cmd, arg[iarg]);
    }
  }
  time_integrate = 1;
  restart_peratom = 1;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixCapsphXSPH::~FixCapsphXSPH()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(rho_half);
  memory->destroy(saved);
}

int FixCapsphXSPH::setmask()
{
  return INITIAL_INTEGRATE | POST_INTEGRATE | FINAL_INTEGRATE | PRE_FORCE | POST_RUN;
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
      error->all(FLERR, "{}: atoms of the solid group {} are also in the integrated group {}; "
                 "solids must not be integrated by the liquid fix", cmd, group->names[solid_group],
                 group->names[igroup]);
  }
  reset_dt();
  // the fluid style, typed: its XSPH sum, its floor mode, its solid types and rho0
  fluid = CapsphCoupling::find_fluid(lmp);
  if (psi > 0.0 && !fluid)
    error->all(FLERR, "{} with psi > 0 needs the fluid pair style sph/tait or sph/capillary (alone "
               "or in hybrid/overlay): it computes the XSPH sum", cmd);
  floor_mode = fluid ? fluid->fluid_floor() : CapsphModel::FLOOR_NO;
  check_solids();
}

/* ----------------------------------------------------------------------
   solids (docs/fix_sph_xsph.md): a solid type integrated as liquid; solid atoms moved by another
   fix (fix move) outside the 'solid' group (their vest would stay at rest: no IVF
   drag); a moved type the fluid does not declare solid; atoms nobody integrates that
   have a velocity.  Counted over all ranks; the message says what to add.
------------------------------------------------------------------------- */

void FixCapsphXSPH::check_solids()
{
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  int moved_bits = 0;
  for (int k = 0; k < modify->nfix; k++) {
    Fix *fx = modify->fix[k];
    if (fx == this || !(fx->time_integrate || strcmp(fx->style, "move") == 0)) continue;
    moved_bits |= fx->groupbit;
    // [0] solid-type atoms it moves outside the solid group, [1] non-solid atoms it moves, [2] a type
    int mine[3] = {0, 0, 0}, all[3];
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & fx->groupbit) || (mask[i] & groupbit)) continue;
      const bool s = fluid && fluid->fluid_solid(type[i]);
      if (s && !(mask[i] & solid_groupbit)) mine[0]++;
      if (!s) {
        mine[1]++;
        mine[2] = MAX(mine[2], type[i]);
      }
    }
    MPI_Allreduce(mine, all, 2, MPI_INT, MPI_SUM, world);
    MPI_Allreduce(&mine[2], &all[2], 1, MPI_INT, MPI_MAX, world);
    if (all[0] > 0)
      error->all(FLERR, "{}: fix {} ({}) moves {} atoms of solid types that are not in the solid group "
                 "of fix {}: the pair styles would see them at rest (vest not set, no IVF drag); add "
                 "them: fix {} {} sph/xsph psi {} solid <a group with group {}>", cmd, fx->id, fx->style,
                 all[0], id, id, group->names[igroup], psi, group->names[fx->igroup]);
    if (all[1] > 0 && fluid && comm->me == 0)
      error->warning(FLERR, "{}: fix {} ({}) moves {} atoms (e.g. type {}) that {} does not declare "
                     "solid: they enter the sums as liquid; add their types to its 'solid' keyword, "
                     "and their group to the 'solid' group of fix {}", cmd, fx->id, fx->style, all[1],
                     all[2], fluid->fluid_style(), id);
  }
  // a solid type inside the integrated group, and atoms nobody moves that have a velocity
  int mine[3] = {0, 0, 0}, all[3];
  for (int i = 0; i < nlocal; i++) {
    if ((mask[i] & groupbit) && fluid && fluid->fluid_solid(type[i])) {
      mine[0]++;
      mine[2] = MAX(mine[2], type[i]);
    }
    const double *v = atom->v[i];
    if (!(mask[i] & (groupbit | solid_groupbit | moved_bits)) && (v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0))
      mine[1]++;
  }
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&mine[2], &all[2], 1, MPI_INT, MPI_MAX, world);
  if (all[0] > 0)
    error->all(FLERR, "{}: group {} holds {} atoms of type {}, which {} declares solid: solids are "
               "not integrated by the liquid fix; give the fix the liquid only (e.g. group liquid "
               "type 1) and the solids with 'solid <group>'", cmd, group->names[igroup], all[0], all[2],
               fluid->fluid_style());
  if (all[1] > 0 && comm->me == 0)
    error->warning(FLERR, "{}: {} atoms outside group {} and its solid group have a velocity but no "
                   "fix moves them: they stay in place while the pair styles see vest = their last "
                   "v; put them in the 'solid' group of fix {} and move them with fix move", cmd,
                   all[1], group->names[igroup], id);
}

void FixCapsphXSPH::copy_vest(int bits)
{
  double **v = atom->v;
  double **vest = atom->vest;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & bits) {
      vest[i][0] = v[i][0];
      vest[i][1] = v[i][1];
      vest[i][2] = v[i][2];
    }
}

// Eq. 6.1 as printed (floor reset): rho_i := rho0 where rho_i < rho0
void FixCapsphXSPH::reset_density()
{
  if (floor_mode != CapsphModel::FLOOR_RESET) return;
  double *rho = atom->rho;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && fluid->fluid_has_eos(atom->type[i]))
      rho[i] = CapsphModel::density_reset(rho[i], fluid->fluid_rho0(atom->type[i]));
}

void FixCapsphXSPH::setup_pre_force(int)
{
  copy_vest(groupbit | solid_groupbit);
  reset_density();
  // ghosts were made before vest was set: bring their vest (and rho) up to date,
  // or the first force call sees stale velocities across subdomain and periodic faces
  comm->forward_comm();
}

// after setup's force call: its first step takes the last force call of the previous run
void FixCapsphXSPH::setup(int)
{
  in_run = 1;
  stepped = 0;
  use_saved = continue_flag;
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
  double **xs = fluid ? fluid->fluid_xsph() : nullptr;
  const double zero[3] = {0.0, 0.0, 0.0};
  const bool reset = floor_mode == CapsphModel::FLOOR_RESET;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const bool old = use_saved && saved[i][NSAVE - 1] != 0.0;
    const double *fi = old ? &saved[i][0] : f[i];
    const double drhoi = old ? saved[i][3] : drho[i];
    const double *xsi = old ? &saved[i][4] : (xs ? xs[i] : zero);
    const double dtfm = dtf / mass[type[i]];
    // continuity (Eq. 3.15): half step kept, full-step estimate for the forces
    rho_half[i] = rho[i] + dtr * drhoi;
    rho[i] += 2.0 * dtr * drhoi;
    if (reset) {
      const double r0 = fluid->fluid_rho0(type[i]);
      rho_half[i] = CapsphModel::density_reset(rho_half[i], r0);
      rho[i] = CapsphModel::density_reset(rho[i], r0);
    }
    for (int d = 0; d < 3; d++) {
      vest[i][d] = v[i][d] + 2.0 * dtfm * fi[d];    // the velocity at t + dt, for the pair terms
      v[i][d] += dtfm * fi[d];
      x[i][d] += dtv * (v[i][d] + psi * xsi[d]);    // Eq. 3.20 (the sum of the last force call)
    }
  }
  use_saved = 0;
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
  const bool reset = floor_mode == CapsphModel::FLOOR_RESET;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / mass[type[i]];
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    rho[i] = rho_half[i] + dtr * drho[i];
    if (reset) rho[i] = CapsphModel::density_reset(rho[i], fluid->fluid_rho0(type[i]));
  }
  stepped = 1;
}

// the last force call of a run: f, drho and the XSPH sum, kept for the next run's first step
void FixCapsphXSPH::save_last_force(double *dest, int i) const
{
  double **xs = fluid ? fluid->fluid_xsph() : nullptr;
  const bool mine = atom->mask[i] & groupbit;
  for (int d = 0; d < 3; d++) {
    dest[d] = atom->f[i][d];
    dest[4 + d] = xs ? xs[i][d] : 0.0;
  }
  dest[3] = atom->drho[i];
  dest[NSAVE - 1] = mine ? 1.0 : 0.0;
}

void FixCapsphXSPH::post_run()
{
  in_run = 0;
  if (!stepped) return;    // run 0: what was kept stays valid
  for (int i = 0; i < atom->nlocal; i++) save_last_force(saved[i], i);
}

bool FixCapsphXSPH::integrator_has_run()
{
  int mine = 0, all;
  for (int i = 0; i < atom->nlocal && !mine; i++) mine = saved[i][NSAVE - 1] != 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
  return all;
}

void FixCapsphXSPH::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;    // velocity half step (force units)
  dtr = 0.5 * update->dt;                   // density half step
}

/* ----------------------------------------------------------------------
   per-atom arrays: rho_half and the kept force call migrate with the atoms; the
   kept force call is written to restart files (during a run: the current one)
------------------------------------------------------------------------- */

void FixCapsphXSPH::grow_arrays(int nmax)
{
  memory->grow(rho_half, nmax, "sph/xsph:rho_half");
  memory->grow(saved, nmax, NSAVE, "sph/xsph:saved");
}

void FixCapsphXSPH::copy_arrays(int i, int j, int)
{
  rho_half[j] = rho_half[i];
  for (int k = 0; k < NSAVE; k++) saved[j][k] = saved[i][k];
}

void FixCapsphXSPH::set_arrays(int i)
{
  rho_half[i] = 0.0;
  for (int k = 0; k < NSAVE; k++) saved[i][k] = 0.0;    // not valid: setup's force is used
}

int FixCapsphXSPH::pack_exchange(int i, double *buf)
{
  buf[0] = rho_half[i];
  for (int k = 0; k < NSAVE; k++) buf[1 + k] = saved[i][k];
  return 1 + NSAVE;
}

int FixCapsphXSPH::unpack_exchange(int nlocal, double *buf)
{
  rho_half[nlocal] = buf[0];
  for (int k = 0; k < NSAVE; k++) saved[nlocal][k] = buf[1 + k];
  return 1 + NSAVE;
}

int FixCapsphXSPH::pack_restart(int i, double *buf)
{
  buf[0] = NSAVE + 1;
  if (in_run) save_last_force(buf + 1, i);
  else
    for (int k = 0; k < NSAVE; k++) buf[1 + k] = saved[i][k];
  return NSAVE + 1;
}

void FixCapsphXSPH::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NSAVE; k++) saved[nlocal][k] = extra[nlocal][m++];
}

int FixCapsphXSPH::size_restart(int) { return NSAVE + 1; }
int FixCapsphXSPH::maxsize_restart() { return NSAVE + 1; }

double FixCapsphXSPH::memory_usage() { return (double) atom->nmax * (1 + NSAVE) * sizeof(double); }

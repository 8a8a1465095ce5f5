/* capsph: fix sph/guard, see fix_sph_guard.h and docs/fix_sph_guard.md

   fix ID group sph/guard <N> [dtlimit <compute-ID>] [adapt yes|no] [safety s]
                              [fatal F] [dtmin t] [dtmax t] [rho lo hi] [rho0 value]
   (rho0, when given, overrides the per-type rho0 of the fluid style, sph/tait or
   sph/capillary, found by a typed lookup; dtmin <= dtmax)

   Every N steps, over the group (the liquid):
   - a non-finite position, velocity, force or density stops the run, naming the
     particle and the step;
   - a density outside [lo, hi] rho0 (default 0.5, 1.5) stops the run;
   - a particle about to leave the box through a non-periodic face (x + 2 dt v
     outside), or the loss of group atoms, stops the run;
   - with 'dtlimit': dt past the limit of compute sph/dtlimit warns once (naming
     the limit); past F times the limit (default 3) stops the run; with 'adapt yes'
     dt is set to safety x limit (default 0.8) every N steps, like fix dt/reset;
   - a stop on a non-finite state or force names an overlap (two particles closer than
     the fluid's overlap fraction x L0) as the likely cause when there is one.
   Scalar: the current dt.  Vector: dt, dt_limit, number of dt changes. */

#include "fix_sph_guard.h"

#include "compute_sph_dtlimit.h"

#include "capsph_coupling.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char cmd[] = "fix sph/guard";

FixCapsphGuard::FixCapsphGuard(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), id_dtlimit(nullptr), dtlimit(nullptr), adapt(0), safety(0.8), fatal(3.0),
    dtmin(0.0), dtmax(0.0), rho_lo(0.5), rho_hi(1.5), fluid(nullptr), rho0_user(-1.0), ngroup0(0),
    warned(0), nadapt(0), last_limit(0.0)
{
  if (narg < 4) error->all(FLERR, "Illegal fix sph/guard command: expected fix ID group sph/guard N [keywords]");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "fix sph/guard: N must be > 0, got {}", arg[3]);
  int iarg = 4;
  while (iarg < narg) {
    const char *key = arg[iarg];
    const int nval = (strcmp(key, "rho") == 0) ? 2 : 1;
    if (iarg + 1 + nval > narg) error->all(FLERR, "fix sph/guard: keyword '{}' needs {} value(s)", key, nval);
    const char *val = arg[iarg + 1];
    if (strcmp(key, "dtlimit") == 0) id_dtlimit = utils::strdup(val);
    else if (strcmp(key, "adapt") == 0) adapt = CapsphUtil::parse_bool(FLERR, cmd, key, val, error);
    else if (strcmp(key, "safety") == 0) safety = CapsphUtil::positive(FLERR, cmd, key, val, lmp, error);
    else if (strcmp(key, "fatal") == 0) fatal = CapsphUtil::positive(FLERR, cmd, key, val, lmp, error);
    else if (strcmp(key, "dtmin") == 0) dtmin = CapsphUtil::positive(FLERR, cmd, key, val, lmp, error);
    else if (strcmp(key, "dtmax") == 0) dtmax = CapsphUtil::positive(FLERR, cmd, key, val, lmp, error);
    else if (strcmp(key, "rho0") == 0) rho0_user = CapsphUtil::positive(FLERR, cmd, key, val, lmp, error);
    else if (strcmp(key, "rho") == 0) {
      rho_lo = CapsphUtil::nonneg(FLERR, cmd, "rho lo", val, lmp, error);
      rho_hi = CapsphUtil::positive(FLERR, cmd, "rho hi", arg[iarg + 2], lmp, error);
      if (rho_lo >= 1.0 || rho_hi <= 1.0) error->all(FLERR, "fix sph/guard: rho bounds must satisfy lo < 1 < hi (in units of rho0)");
    } else error->all(FLERR, "fix sph/guard: unknown keyword '{}'", key);
    iarg += 1 + nval;
  }
  if (dtmin > 0.0 && dtmax > 0.0 && dtmin > dtmax)
    error->all(FLERR, "{}: dtmin = {} is larger than dtmax = {}; give dtmin <= dtmax", cmd, dtmin, dtmax);
  if (safety > 1.0) error->all(FLERR, "fix sph/guard: safety must be <= 1, got {}", safety);
  if (fatal < 1.0) error->all(FLERR, "fix sph/guard: fatal must be >= 1, got {}", fatal);
  if (adapt && !id_dtlimit) error->all(FLERR, "fix sph/guard: 'adapt yes' needs 'dtlimit <compute-ID>'");
  scalar_flag = vector_flag = 1;
  size_vector = 3;
  global_freq = nevery;
  extscalar = extvector = 0;
}

FixCapsphGuard::~FixCapsphGuard() { delete[] id_dtlimit; }

int FixCapsphGuard::setmask() { return END_OF_STEP | PRE_EXCHANGE; }

void FixCapsphGuard::init()
{
  dtlimit = nullptr;
  if (id_dtlimit) {
    const int icompute = modify->find_compute(id_dtlimit);
    if (icompute < 0) error->all(FLERR, "fix sph/guard: compute {} does not exist", id_dtlimit);
    if (strcmp(modify->compute[icompute]->style, "sph/dtlimit") != 0)
      error->all(FLERR, "fix sph/guard: compute {} is not a compute sph/dtlimit", id_dtlimit);
    dtlimit = (ComputeCapsphDtLimit *) modify->compute[icompute];
  }
  fluid = CapsphCoupling::find_fluid(lmp);
  if (!fluid && rho0_user <= 0.0)
    error->all(FLERR, "fix sph/guard: no fluid pair style (sph/tait, sph/capillary) to take rho0 from; give 'rho0'");
}

void FixCapsphGuard::setup(int)
{
  ngroup0 = group->count(igroup);
  warned = 0;
  check(true);
}

void FixCapsphGuard::end_of_step() { check(false); }

/* ----------------------------------------------------------------------
   before atoms migrate (a reneighbouring step): a particle already outside a
   non-periodic face would be deleted by the exchange ("Lost atoms"); name it now.
   A cheap scan; the full check only when some rank has such a particle.
------------------------------------------------------------------------- */

void FixCapsphGuard::pre_exchange()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  int outside = 0;
  for (int i = 0; i < nlocal && !outside; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int d = 0; d < domain->dimension; d++)
      if (!domain->periodicity[d] && (x[i][d] < domain->boxlo[d] || x[i][d] > domain->boxhi[d] ||
                                      !std::isfinite(x[i][d])))
        outside = 1;
  }
  int any = 0;
  MPI_Allreduce(&outside, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) check(false, true);
}

/* ----------------------------------------------------------------------
   a collective stop: the owner of the offending particle (smallest ID) sends
   its numbers to everybody, so that every rank stops with the same message
------------------------------------------------------------------------- */

void FixCapsphGuard::report(int, double *info, const char *what)
{
  error->all(FLERR, "fix sph/guard: particle {} {} at step {} (x = {:.6g} {:.6g} {:.6g}, "
             "v = {:.6g} {:.6g} {:.6g}, rho = {:.6g}; dt = {:.4g})", (tagint) info[0], what,
             update->ntimestep, info[1], info[2], info[3], info[4], info[5], info[6], info[7], update->dt);
}

void FixCapsphGuard::check(bool at_setup, bool at_exchange)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;

  // kind of failure (0 = none): 1 non-finite state, 2 density, 3 leaving the box,
  // 4 non-finite force.  The state is checked over all particles before the forces,
  // so that the particle that went bad is named rather than a neighbour it poisoned.
  int kind = 0;
  tagint badtag = 0;
  int badi = -1;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (kind && tag[i] > tag[badi]) continue;    // keep the smallest ID of this rank
    int k = 0;
    bool finite = std::isfinite(rho[i]);
    for (int d = 0; d < 3; d++) finite = finite && std::isfinite(x[i][d]) && std::isfinite(v[i][d]);
    if (!finite) {
      k = 1;
    } else {
      const double r0 = rho0_user > 0.0 ? rho0_user : (fluid->fluid_has_eos(type[i]) ? fluid->fluid_rho0(type[i]) : 0.0);
      const bool dens = r0 > 0.0 && (rho[i] < rho_lo * r0 || rho[i] > rho_hi * r0);
      bool escaping = false, out = false;
      for (int d = 0; d < domain->dimension; d++) {
        if (domain->periodicity[d]) continue;
        const double xn = x[i][d] + 2.0 * dt * v[i][d];
        escaping = escaping || xn < domain->boxlo[d] || xn > domain->boxhi[d];
        out = out || x[i][d] < domain->boxlo[d] || x[i][d] > domain->boxhi[d];
      }
      // before an exchange, a particle already out of the box is the news (its density
      // went wrong on the way out); otherwise the density jump comes first
      if (at_exchange && out) k = 3;
      else if (dens) k = 2;
      else if (escaping) k = 3;
    }
    if (k) {
      kind = k;
      badi = i;
    }
  }
  for (int i = 0; i < nlocal && !kind; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(f[i][0]) || !std::isfinite(f[i][1]) || !std::isfinite(f[i][2])) {
      kind = 4;
      badi = i;
    }
  }
  if (kind) badtag = tag[badi];
  // state failures (1-3) before force failures (4), then the smallest ID, over all ranks
  double mine[2] = {kind ? (kind == 4 ? 1.0e200 : 0.0) + (double) badtag : 1.0e300, (double) comm->me};
  double best[2];
  MPI_Allreduce(mine, best, 1, MPI_2DOUBLE_PRECISION, MPI_MINLOC, world);
  if (best[0] < 1.0e300) {
    double info[9] = {0};
    const int owner = (int) best[1];
    if (comm->me == owner) {
      info[0] = (double) badtag;
      for (int d = 0; d < 3; d++) {
        info[1 + d] = x[badi][d];
        info[4 + d] = v[badi][d];
      }
      info[7] = rho[badi];
      info[8] = (double) kind;
    }
    MPI_Bcast(info, 9, MPI_DOUBLE, owner, world);
    const int k = (int) info[8];
    // a non-finite state or force: an overlap is the usual cause (docs/fix_sph_guard.md)
    std::string cause = "the run went unstable";
    if ((k == 1 || k == 4) && fluid) {
      tagint ids[2];
      double r, lim;
      if (fluid->fluid_closest(ids, r, lim))
        cause = fmt::format("particles {} and {} overlap: {:.4g} apart, closer than {} x L0 = {:.4g}; "
                            "two particles on one site give infinite forces", ids[0], ids[1], r,
                            fluid->fluid_overlap(), lim);
    }
    if (k == 1) report(k, info, fmt::format("has a non-finite position, velocity or density ({})", cause).c_str());
    else if (k == 4) report(k, info, fmt::format("has a non-finite force ({})", cause).c_str());
    else if (k == 2)
      report(k, info, fmt::format("has density outside the limit [{}, {}] rho0 (a density jump: "
                                  "the run went unstable: dt too large or c too small for the forces)",
                                  rho_lo, rho_hi).c_str());
    else if (at_exchange)
      report(k, info, "has left the box through a non-periodic face (a particle escaping: "
                      "check the wall force and the time step)");
    else report(k, info, "is about to leave the box through a non-periodic face (a particle escaping: "
                    "check the wall force and the time step)");
  }

  const bigint n = group->count(igroup);
  if (!at_setup && n != ngroup0)
    error->all(FLERR, "fix sph/guard: {} particles of group {} were lost before step {} "
               "(they left the box; check the wall force and the time step)", ngroup0 - n,
               group->names[igroup], update->ntimestep);
  if (dtlimit && !at_exchange) check_dt(at_setup);
}

void FixCapsphGuard::check_dt(bool at_setup)
{
  dtlimit->compute_vector();
  const double limit = dtlimit->vector[0];
  last_limit = limit;
  const char *which = ComputeCapsphDtLimit::limit_name(dtlimit->limiting);
  const double dt = update->dt;

  if (adapt) {
    double dtnew = safety * limit;
    if (dtmin > 0.0) dtnew = MAX(dtnew, dtmin);
    if (dtmax > 0.0) dtnew = MIN(dtnew, dtmax);
    if (dtnew != dt) {
      update->update_time();
      update->dt = dtnew;
      update->dt_default = 0;
      if (force->pair) force->pair->reset_dt();
      for (int i = 0; i < modify->nfix; i++) modify->fix[i]->reset_dt();
      nadapt++;
    }
    return;
  }
  if (dt > fatal * limit)
    error->all(FLERR, "fix sph/guard: dt = {:.4g} is {:.2f} times the stable limit {:.4g} set by the "
               "{} limit at step {}; reduce the timestep (or use 'adapt yes')", dt, dt / limit,
               limit, which, update->ntimestep);
  if (dt > limit && !warned) {
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR, "fix sph/guard: dt = {:.4g} is past the stable limit {:.4g} set by the {} "
                     "limit at step {} ({}); this is reported once", dt, limit, which,
                     update->ntimestep, at_setup ? "at the start of the run" : "during the run");
  }
}

double FixCapsphGuard::compute_scalar() { return update->dt; }

double FixCapsphGuard::compute_vector(int i)
{
  if (i == 0) return update->dt;
  if (i == 1) return last_limit;
  return (double) nadapt;
}

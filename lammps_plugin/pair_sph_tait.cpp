/* capsph: pair_style sph/tait, see pair_sph_tait.h and docs/pair_sph_tait.md */

#include "pair_sph_tait.h"

#include "capsph_api.h"
#include "capsph_kernels.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace CapsphKernel;

static const char cmd[] = "pair_style sph/tait";

/* ---------------------------------------------------------------------- */

PairCapsphTait::PairCapsphTait(LAMMPS *lmp) : Pair(lmp)
{
  restartinfo = 1;
  single_enable = 0;
  writedata = 1;
  comm_reverse = 3;
  kernel = WENDLAND2;
  h = 0.0;
  support = 2.0;
  floor_flag = 0;
  wall_floor = 1;
  boundary = BOUNDARY_MIRROR;
  delta = 0.0;
  solid = typeset = nullptr;
  rho0 = soundspeed = B = nullptr;
  alpha = beta = nullptr;
  active = nullptr;
  xsph_flag = 0;
  xsph = nullptr;
  pfac = nullptr;
  nmax = 0;
}

PairCapsphTait::~PairCapsphTait()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(solid);
    memory->destroy(typeset);
    memory->destroy(rho0);
    memory->destroy(soundspeed);
    memory->destroy(B);
    memory->destroy(alpha);
    memory->destroy(beta);
    memory->destroy(active);
  }
  memory->destroy(xsph);
  memory->destroy(pfac);
}

/* ---------------------------------------------------------------------- */

void PairCapsphTait::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(solid, n + 1, "pair:solid");
  memory->create(typeset, n + 1, "pair:typeset");
  memory->create(rho0, n + 1, "pair:rho0");
  memory->create(soundspeed, n + 1, "pair:soundspeed");
  memory->create(B, n + 1, "pair:B");
  memory->create(alpha, n + 1, n + 1, "pair:alpha");
  memory->create(beta, n + 1, n + 1, "pair:beta");
  memory->create(active, n + 1, n + 1, "pair:active");
  for (int i = 0; i <= n; i++) {
    solid[i] = typeset[i] = 0;
    rho0[i] = soundspeed[i] = B[i] = 0.0;
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = active[i][j] = 0;
      alpha[i][j] = beta[i][j] = 0.0;
    }
  }
  apply_solid_spec();
}

void PairCapsphTait::apply_solid_spec()
{
  if (!solid_types_restart.empty()) {
    for (int i = 0; i <= atom->ntypes; i++) solid[i] = 0;
    for (int t : solid_types_restart)
      if (t <= atom->ntypes) solid[t] = 1;
    solid_types_restart.clear();
    return;
  }
  if (solid_spec.empty()) return;
  for (int i = 0; i <= atom->ntypes; i++) solid[i] = 0;
  int lo, hi;
  utils::bounds(FLERR, solid_spec, 1, atom->ntypes, lo, hi, error);
  for (int i = lo; i <= hi; i++) solid[i] = 1;
}

/* ----------------------------------------------------------------------
   pair_style sph/tait <kernel> <h> [floor yes|no] [support s] [solid types]
                                    [boundary mirror|mirror/momentum|fixed] [wallfloor yes|no]
                                    [delta d]
------------------------------------------------------------------------- */

void PairCapsphTait::settings(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Illegal pair_style sph/tait command: expected <kernel> <h> [keywords]");
  kernel = kind_from_name(arg[0]);
  if (kernel < 0)
    error->all(FLERR, "pair_style sph/tait: unknown kernel '{}' (gaussian, wendland2, cubic)", arg[0]);
  h = CapsphUtil::positive(FLERR, cmd, "smoothing length h", arg[1], lmp, error);
  support = default_support_of(kernel);
  floor_flag = 0;
  boundary = BOUNDARY_MIRROR;
  delta = 0.0;

  solid_spec.clear();
  solid_types_restart.clear();
  if (allocated)    // a re-issued pair_style replaces the solid types of the previous one
    for (int i = 0; i <= atom->ntypes; i++) solid[i] = 0;

  int iarg = 2;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      error->all(FLERR, "pair_style sph/tait: keyword '{}' needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "floor") == 0) {
      floor_flag = CapsphUtil::parse_bool(FLERR, cmd, "floor", arg[iarg + 1], error);
    } else if (strcmp(arg[iarg], "support") == 0) {
      support = CapsphUtil::positive(FLERR, cmd, "support", arg[iarg + 1], lmp, error);
      if (kernel != GAUSSIAN && support != default_support_of(kernel))
        error->all(FLERR, "pair_style sph/tait: the {} kernel has compact support {}h; "
                   "'support' applies to the gaussian kernel only", name_of(kernel),
                   default_support_of(kernel));
      if (support < 2.0)
        error->all(FLERR, "pair_style sph/tait: gaussian support {}h truncates the kernel "
                   "where it is still {:.1f}% of its peak; use support >= 2", support,
                   100.0 * exp(-support * support));
    } else if (strcmp(arg[iarg], "solid") == 0) {
      solid_spec = arg[iarg + 1];    // resolved once the number of types is known
    } else if (strcmp(arg[iarg], "wallfloor") == 0) {
      wall_floor = CapsphUtil::parse_bool(FLERR, cmd, "wallfloor", arg[iarg + 1], error);
    } else if (strcmp(arg[iarg], "boundary") == 0) {
      if (strcmp(arg[iarg + 1], "mirror") == 0) boundary = BOUNDARY_MIRROR;
      else if (strcmp(arg[iarg + 1], "mirror/momentum") == 0) boundary = BOUNDARY_MIRROR_MOMENTUM;
      else if (strcmp(arg[iarg + 1], "fixed") == 0) boundary = BOUNDARY_FIXED;
      else error->all(FLERR, "pair_style sph/tait: boundary must be mirror, mirror/momentum or fixed, got '{}'", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "delta") == 0) {
      delta = CapsphUtil::nonneg(FLERR, cmd, "density diffusion delta", arg[iarg + 1], lmp, error);
      if (delta > 1.0)
        error->all(FLERR, "pair_style sph/tait: delta = {} is far above the usual 0.1 (Molteni & "
                   "Colagrossi 2009); use 0 <= delta <= 1", delta);
    } else {
      error->all(FLERR, "pair_style sph/tait: unknown keyword '{}'", arg[iarg]);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho0 c alpha [beta b]
   rho0 and c are per type: they are set for every type in I and J, and a type
   given two different values is an error (the model is a single liquid).
------------------------------------------------------------------------- */

void PairCapsphTait::set_type(int i, double rho0_one, double c_one)
{
  if (typeset[i] && (rho0[i] != rho0_one || soundspeed[i] != c_one))
    error->all(FLERR, "pair_coeff (sph/tait): type {} already has rho0 = {} and c = {}; "
               "got rho0 = {} and c = {}", i, rho0[i], soundspeed[i], rho0_one, c_one);
  typeset[i] = 1;
  rho0[i] = rho0_one;
  soundspeed[i] = c_one;
  B[i] = c_one * c_one * rho0_one / 7.0;    // Eq. 3.16, exponent 7 (MODEL.md)
}

void PairCapsphTait::coeff(int narg, char **arg)
{
  // pair_coeff I J none: the pair carries no SPH terms (e.g. solid-solid pairs,
  // which should also be excluded from the neighbour list with neigh_modify exclude)
  if (narg == 3 && strcmp(arg[2], "none") == 0) {
    if (!allocated) allocate();
    int ilo, ihi, jlo, jhi;
    utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
    utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i); j <= jhi; j++) {
        setflag[i][j] = 1;
        active[i][j] = 0;
      }
    return;
  }
  if (narg != 5 && narg != 7)
    error->all(FLERR, "Incorrect args for pair_coeff (sph/tait): expected I J rho0 c alpha [beta b]");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const std::string pc = "pair_coeff (sph/tait)";
  double rho0_one = CapsphUtil::positive(FLERR, pc, "rho0", arg[2], lmp, error);
  double c_one = CapsphUtil::positive(FLERR, pc, "sound speed c", arg[3], lmp, error);
  double alpha_one = CapsphUtil::nonneg(FLERR, pc, "artificial viscosity alpha", arg[4], lmp, error);
  double beta_one = 0.0;
  if (narg == 7) {
    if (strcmp(arg[5], "beta") != 0)
      error->all(FLERR, "pair_coeff (sph/tait): unknown keyword '{}' (expected beta)", arg[5]);
    beta_one = CapsphUtil::nonneg(FLERR, pc, "artificial viscosity beta", arg[6], lmp, error);
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      set_type(i, rho0_one, c_one);
      set_type(j, rho0_one, c_one);
      alpha[i][j] = alpha_one;
      beta[i][j] = beta_one;
      active[i][j] = 1;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair_coeff (sph/tait): no type pair I <= J");
}

/* ---------------------------------------------------------------------- */

void PairCapsphTait::init_style()
{
  if (!atom->rho_flag || !atom->vest_flag || !atom->drho)
    error->all(FLERR, "pair_style sph/tait requires atom_style sph (per-atom rho, drho and vest)");
  if (h <= 0.0) error->all(FLERR, "pair_style sph/tait: h is not set");
  apply_solid_spec();
  xsph_flag = 0;    // fix sph/xsph sets it again in its init(), which comes after this
  CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

/* ---------------------------------------------------------------------- */

double PairCapsphTait::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/tait: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} rho0 c alpha, or pair_coeff {} {} none)", i, j, i, j, i, j);
  alpha[j][i] = alpha[i][j];
  beta[j][i] = beta[i][j];
  active[j][i] = active[i][j];
  return active[i][j] ? support * h : 0.0;
}

/* ---------------------------------------------------------------------- */

void PairCapsphTait::grow_arrays()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax) {
    nmax = atom->nmax;
    memory->destroy(pfac);
    memory->destroy(xsph);
    memory->create(pfac, nmax, "pair:pfac");
    memory->create(xsph, nmax, 3, "pair:xsph");
  }
}

void PairCapsphTait::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_arrays();

  // P_i / rho_i^2 for local and ghost atoms (ghost rho is communicated by atom_style sph)
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    const int t = type[i];
    if (!typeset[t]) {
      pfac[i] = 0.0;
      continue;
    }
    // Eq. 3.16 with exponent 7 and the floor of Eq. 6.1: rho* = max(rho, rho0)
    const double rs = floor_flag ? MAX(rho[i], rho0[t]) : rho[i];
    const double x = rs / rho0[t];
    const double x3 = x * x * x;
    pfac[i] = B[t] * (x3 * x3 * x - 1.0) / (rho[i] * rho[i]);
  }
  if (xsph_flag) {
    const int n = force->newton_pair ? nall : atom->nlocal;
    for (int i = 0; i < n; i++) xsph[i][0] = xsph[i][1] = xsph[i][2] = 0.0;
  }

  switch (kernel) {
    case GAUSSIAN: eval<Gaussian>(); break;
    case WENDLAND2: eval<Wendland2>(); break;
    default: eval<Cubic>(); break;
  }

  if (xsph_flag && force->newton_pair) CapsphAPI::reverse_comm_pair(this, comm);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

template <class K> void PairCapsphTait::eval()
{
  const double *const *const x = atom->x;
  const double *const *const v = atom->vest;    // velocity at the time of x (fix sph scheme)
  double **f = atom->f;
  const double *rho = atom->rho;
  double *drho = atom->drho;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int mirror = (boundary != BOUNDARY_FIXED);
  // Energy consistency of the mirror: a solid neighbour j that carries P_i in the momentum
  // equation must also count twice in i's continuity (as a mirror image of i would), or the
  // work of the pressure force, 2 m_i m_j P_i/rho_i^2 v_i.gradW, exceeds the change of internal
  // energy, m_i m_j P_i/rho_i^2 v_i.gradW, and the wall pumps energy into the liquid
  // (docs/pair_sph_tait.md, docs/tube.md).
  const double wall_share = (boundary == BOUNDARY_MIRROR) ? 2.0 : 1.0;
  const double ddiff = 2.0 * delta * h;    // delta-SPH prefactor 2 delta h (x c_ij below)

  const double ihsq = 1.0 / (h * h);
  const double norm = K::sigma(domain->dimension) / pow(h, domain->dimension);    // sigma_d / h^d
  const double gnorm = norm * ihsq;
  const double eps_h2 = 0.01 * h * h;    // Eq. 3.19

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double vxi = v[i][0], vyi = v[i][1], vzi = v[i][2];
    const double mi = mass[itype];
    const double rhoi = rho[i];
    const int isolid = solid[itype];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *cutsqi = cutsq[itype];
    // the i sums stay in registers over the j loop
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0, sxi = 0.0, syi = 0.0, szi = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq >= cutsqi[jtype]) continue;

      double wf, wg;
      K::eval(rsq * ihsq, wf, wg);
      const double fw = gnorm * wg;    // (dW/dr)/r: grad_i W_ij = fw (x_i - x_j)
      const double mj = mass[jtype];
      const int jsolid = solid[jtype];

      // pressure terms; a solid neighbour carries the liquid's pressure (mirror)
      // or the pressure of its own, fixed, density.  Across the interface the pressure
      // is floored at 0 (Hughes & Graham 2010, the origin of Eq. 6.1): a wall pushes
      // liquid away but never pulls it in by a negative pressure
      double pi_ = pfac[i], pj_ = pfac[j];
      if (isolid != jsolid) {
        if (mirror) {
          if (jsolid) pj_ = pi_;
          else pi_ = pj_;
        }
        if (wall_floor) {
          pi_ = MAX(pi_, 0.0);
          pj_ = MAX(pj_, 0.0);
        }
      }

      const double dvx = vxi - v[j][0];
      const double dvy = vyi - v[j][1];
      const double dvz = vzi - v[j][2];
      const double vdotr = dvx * delx + dvy * dely + dvz * delz;

      // Monaghan artificial viscosity, Eqs. 3.18-3.19
      double piij = 0.0;
      if (vdotr < 0.0) {
        const double mu = h * vdotr / (rsq + eps_h2);
        const double cbar = 0.5 * (soundspeed[itype] + soundspeed[jtype]);
        const double rhobar = 0.5 * (rhoi + rho[j]);
        piij = (-alpha[itype][jtype] * cbar * mu + beta[itype][jtype] * mu * mu) / rhobar;
      }

      // momentum, Eq. 3.31: f_i = -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
      const double fpair = -mi * mj * (pi_ + pj_ + piij) * fw;
      fxi += delx * fpair;
      fyi += dely * fpair;
      fzi += delz * fpair;
      // continuity, Eq. 3.15 (the solid's share counted twice with the mirror, above)
      const double si = (jsolid && !isolid) ? wall_share : 1.0;
      const double sj = (isolid && !jsolid) ? wall_share : 1.0;
      drhoi += si * mj * vdotr * fw;
      // density diffusion, Molteni & Colagrossi (2009), liquid-liquid pairs:
      // drho_i/dt += 2 delta h c_ij sum_j (rho_j - rho_i) (r_ji . grad_i W_ij)/(r^2 + 0.01 h^2) m_j/rho_j,
      // r_ji . grad_i W_ij = -fw r^2
      double dflux = 0.0;
      if (delta > 0.0 && !isolid && !jsolid)
        dflux = ddiff * 0.5 * (soundspeed[itype] + soundspeed[jtype]) * (rho[j] - rhoi) * (-fw * rsq) /
            (rsq + eps_h2);
      drhoi += dflux * mj / rho[j];

      // XSPH sum, Eq. 3.20 in the standard form (v_j - v_i), liquid pairs only
      double wx = 0.0;
      if (xsph_flag && !isolid && !jsolid) {
        wx = 2.0 * norm * wf / (rhoi + rho[j]);
        sxi -= mj * wx * dvx;
        syi -= mj * wx * dvy;
        szi -= mj * wx * dvz;
      }

      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
        drho[j] += sj * mi * vdotr * fw - dflux * mi / rhoi;
        if (wx != 0.0) {
          xsph[j][0] += mi * wx * dvx;
          xsph[j][1] += mi * wx * dvy;
          xsph[j][2] += mi * wx * dvz;
        }
      }

      if (evflag) ev_tally(i, j, nlocal, newton_pair, 0.0, 0.0, fpair, delx, dely, delz);
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
    f[i][2] += fzi;
    drho[i] += drhoi;
    if (xsph_flag) {
      xsph[i][0] += sxi;
      xsph[i][1] += syi;
      xsph[i][2] += szi;
    }
  }
}

/* ---------------------------------------------------------------------- */

int PairCapsphTait::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const int last = first + n;
  for (int i = first; i < last; i++) {
    buf[m++] = xsph[i][0];
    buf[m++] = xsph[i][1];
    buf[m++] = xsph[i][2];
  }
  return m;
}

void PairCapsphTait::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    xsph[j][0] += buf[m++];
    xsph[j][1] += buf[m++];
    xsph[j][2] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void *PairCapsphTait::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "capsph/h") == 0) return (void *) &h;
  if (strcmp(str, "capsph/xsph_flag") == 0) return (void *) &xsph_flag;
  if (strcmp(str, "capsph/xsph") == 0) return (void *) &xsph;    // double *** (array may move)
  if (strcmp(str, "capsph/kernel") == 0) return (void *) &kernel;
  if (strcmp(str, "capsph/support") == 0) return (void *) &support;
  dim = 1;
  if (strcmp(str, "capsph/rho0") == 0) return (void *) rho0;
  if (strcmp(str, "capsph/soundspeed") == 0) return (void *) soundspeed;
  if (strcmp(str, "capsph/solid") == 0) return (void *) solid;
  dim = 2;
  if (strcmp(str, "capsph/alpha") == 0) return (void *) alpha;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void PairCapsphTait::write_restart_settings(FILE *fp)
{
  fwrite(&kernel, sizeof(int), 1, fp);
  fwrite(&h, sizeof(double), 1, fp);
  fwrite(&support, sizeof(double), 1, fp);
  fwrite(&floor_flag, sizeof(int), 1, fp);
  fwrite(&boundary, sizeof(int), 1, fp);
  fwrite(&wall_floor, sizeof(int), 1, fp);
  fwrite(&delta, sizeof(double), 1, fp);
  // the solid types are a setting: pair_style hybrid stores only its sub-styles' settings
  fwrite(&atom->ntypes, sizeof(int), 1, fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    const int flag = solid ? solid[i] : 0;
    fwrite(&flag, sizeof(int), 1, fp);
  }
}

void PairCapsphTait::read_restart_settings(FILE *fp)
{
  const int me = comm->me;
  CapsphUtil::read_values(fp, &kernel, 1, me, world, error);
  CapsphUtil::read_values(fp, &h, 1, me, world, error);
  CapsphUtil::read_values(fp, &support, 1, me, world, error);
  CapsphUtil::read_values(fp, &floor_flag, 1, me, world, error);
  CapsphUtil::read_values(fp, &boundary, 1, me, world, error);
  CapsphUtil::read_values(fp, &wall_floor, 1, me, world, error);
  CapsphUtil::read_values(fp, &delta, 1, me, world, error);
  int n = 0;
  CapsphUtil::read_values(fp, &n, 1, me, world, error);
  solid_spec.clear();
  std::vector<int> flags(n + 1, 0);
  if (n > 0) CapsphUtil::read_values(fp, flags.data() + 1, n, me, world, error);
  // keep them as a type list so that allocate() (called after this) re-applies them
  for (int i = 1; i <= n; i++)
    if (flags[i]) solid_types_restart.push_back(i);
}

void PairCapsphTait::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->ntypes;
  CapsphUtil::write_values(fp, typeset + 1, n);
  CapsphUtil::write_values(fp, rho0 + 1, n);
  CapsphUtil::write_values(fp, soundspeed + 1, n);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&active[i][j], sizeof(int), 1, fp);
        fwrite(&alpha[i][j], sizeof(double), 1, fp);
        fwrite(&beta[i][j], sizeof(double), 1, fp);
      }
    }
}

void PairCapsphTait::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->ntypes;
  const int me = comm->me;
  CapsphUtil::read_values(fp, typeset + 1, n, me, world, error);
  CapsphUtil::read_values(fp, rho0 + 1, n, me, world, error);
  CapsphUtil::read_values(fp, soundspeed + 1, n, me, world, error);
  for (int i = 1; i <= n; i++) B[i] = soundspeed[i] * soundspeed[i] * rho0[i] / 7.0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      CapsphUtil::read_values(fp, &setflag[i][j], 1, me, world, error);
      if (setflag[i][j]) {
        CapsphUtil::read_values(fp, &active[i][j], 1, me, world, error);
        CapsphUtil::read_values(fp, &alpha[i][j], 1, me, world, error);
        CapsphUtil::read_values(fp, &beta[i][j], 1, me, world, error);
      }
    }
}

void PairCapsphTait::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (!active[i][i])
      fprintf(fp, "%d none\n", i);
    else
      fprintf(fp, "%d %.15g %.15g %.15g beta %.15g\n", i, rho0[i], soundspeed[i], alpha[i][i], beta[i][i]);
}

void PairCapsphTait::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && !active[i][j])
        fprintf(fp, "%d %d none\n", i, j);
      else if (setflag[i][j])
        fprintf(fp, "%d %d %.15g %.15g %.15g beta %.15g\n", i, j, rho0[i], soundspeed[i], alpha[i][j], beta[i][j]);
}

double PairCapsphTait::memory_usage()
{
  return Pair::memory_usage() + (double) nmax * 4 * sizeof(double);
}

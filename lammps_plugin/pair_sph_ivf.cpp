/* capsph: pair_style sph/ivf, see pair_sph_ivf.h and docs/pair_sph_ivf.md

   pair_style sph/ivf
   pair_coeff I J <L0> etastar <eta*>
   pair_coeff I J <L0> eta <eta> slip <Ls>       eta* = eta L0 / (L0 + 2 Ls)   (Eq. 3.29)
   pair_coeff I J none
   ... [smooth <f>] [contact <d>] [tangential yes|no]      after either of the first two forms

   F_i^vis = -S eta* (v_i - v_j) / (L0/2)   for r_ij <= L0, else 0            (Eq. 3.30)
   S is the liquid-solid contact area: L0 x 1 m in 2D (so F = -2 eta* dv per metre
   of depth), L0^2 in 3D.  Equal and opposite on j, so the reaction on a substrate
   is part of the capillary force one sums over it.  The velocity is vest, the one
   fix sph/xsph (and fix sph) extrapolates to the time of the force computation.
   With every eta* = 0 no neighbour list is requested and compute() returns at once.

   smooth f (MODEL.md "Interfacial viscous force": a smooth weight normalised to one contact
   area per interfacial particle, instead of the step at r = L0 where the lattice puts the first
   liquid column, so that round-off decides whether it feels the force):
       w(r) = (1 - q)^4 (1 + 4 q),  q = r / (f L0) < 1
       s_i  = sum_{solid j} w(r_ij)                              (liquid i)
       F_i  = - sum_{solid j} S eta* / (L0/2) * w(r_ij) / max(s_i, s_ref) * dv_ij
   s_ref is the weight sum of a liquid particle at the contact distance d L0 (default 1.5) above
   a flat square lattice of spacing L0 (columns aligned): a particle that close or closer feels
   exactly one contact (the drag of Eq. 3.30 with one solid neighbour); further away the drag
   fades smoothly to zero at f L0 (default 2.5).  tangential yes: dv_ij is the part of v_i - v_j
   perpendicular to r_ij, the shear of Eq. 3.28 (the normal approach is the wall force's job).
   The liquid side of a pair is the one that sph/tait does not list as solid. */

#include "pair_sph_ivf.h"

#include "capsph_api.h"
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

using namespace LAMMPS_NS;

PairCapsphIVF::PairCapsphIVF(LAMMPS *lmp) : Pair(lmp)
{
  restartinfo = 1;
  single_enable = 0;
  writedata = 1;
  etastar = L0 = gamma = nullptr;
  reach = dcontact = wref = nullptr;
  active = tangential = nullptr;
  any_active = any_smooth = 0;
  wsum = nullptr;
  nmax = 0;
  solid = nullptr;
  comm_forward = comm_reverse = 1;
}

PairCapsphIVF::~PairCapsphIVF()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(etastar);
    memory->destroy(L0);
    memory->destroy(gamma);
    memory->destroy(active);
    memory->destroy(reach);
    memory->destroy(dcontact);
    memory->destroy(wref);
    memory->destroy(tangential);
  }
  memory->destroy(wsum);
}

void PairCapsphIVF::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(etastar, n + 1, n + 1, "pair:etastar");
  memory->create(L0, n + 1, n + 1, "pair:L0");
  memory->create(gamma, n + 1, n + 1, "pair:gamma");
  memory->create(active, n + 1, n + 1, "pair:active");
  memory->create(reach, n + 1, n + 1, "pair:reach");
  memory->create(dcontact, n + 1, n + 1, "pair:dcontact");
  memory->create(wref, n + 1, n + 1, "pair:wref");
  memory->create(tangential, n + 1, n + 1, "pair:tangential");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = active[i][j] = tangential[i][j] = 0;
      etastar[i][j] = L0[i][j] = gamma[i][j] = reach[i][j] = dcontact[i][j] = wref[i][j] = 0.0;
    }
}

void PairCapsphIVF::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "Illegal pair_style sph/ivf command: it takes no arguments, got '{}'", arg[0]);
}

void PairCapsphIVF::coeff(int narg, char **arg)
{
  const char usage[] = "expected I J L0 etastar <eta*>, I J L0 eta <eta> slip <Ls>, or I J none";
  if (narg < 3) error->all(FLERR, "Incorrect args for pair_coeff (sph/ivf): {}", usage);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const std::string pc = "pair_coeff (sph/ivf)";

  double l0 = 0.0, es = 0.0, f = 0.0, dc = 1.5;
  int tang = 0, iarg = 0;
  if (narg == 3 && strcmp(arg[2], "none") == 0) {
    l0 = es = 0.0;
    iarg = 3;
  } else if (narg >= 5 && strcmp(arg[3], "etastar") == 0) {
    l0 = CapsphUtil::positive(FLERR, pc, "L0", arg[2], lmp, error);
    es = CapsphUtil::nonneg(FLERR, pc, "eta*", arg[4], lmp, error);
    iarg = 5;
  } else if (narg >= 7 && strcmp(arg[3], "eta") == 0 && strcmp(arg[5], "slip") == 0) {
    l0 = CapsphUtil::positive(FLERR, pc, "L0", arg[2], lmp, error);
    const double eta = CapsphUtil::nonneg(FLERR, pc, "eta", arg[4], lmp, error);
    const double ls = CapsphUtil::nonneg(FLERR, pc, "slip length Ls", arg[6], lmp, error);
    es = eta * l0 / (l0 + 2.0 * ls);    // Eq. 3.29
    iarg = 7;
  } else {
    error->all(FLERR, "Incorrect args for pair_coeff (sph/ivf): {}", usage);
  }
  int smooth_given = 0;
  while (iarg < narg) {
    if (iarg + 2 > narg) error->all(FLERR, "pair_coeff (sph/ivf): keyword '{}' needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "smooth") == 0) {
      f = CapsphUtil::positive(FLERR, pc, "smooth reach (in L0)", arg[iarg + 1], lmp, error);
      smooth_given = 1;
    } else if (strcmp(arg[iarg], "contact") == 0) {
      dc = CapsphUtil::positive(FLERR, pc, "contact distance (in L0)", arg[iarg + 1], lmp, error);
    } else if (strcmp(arg[iarg], "tangential") == 0) {
      tang = CapsphUtil::parse_bool(FLERR, pc, "tangential", arg[iarg + 1], error);
    } else {
      error->all(FLERR, "pair_coeff (sph/ivf): unknown keyword '{}' (smooth, contact, tangential)", arg[iarg]);
    }
    iarg += 2;
  }
  if (smooth_given && dc >= f)
    error->all(FLERR, "pair_coeff (sph/ivf): contact distance {} L0 must be below the smooth reach {} L0 "
               "(the weight vanishes at the reach)", dc, f);
  if (!smooth_given && (dc != 1.5))
    error->all(FLERR, "pair_coeff (sph/ivf): 'contact' applies to the smooth weight only; add 'smooth <f>'");

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      etastar[i][j] = es;
      L0[i][j] = l0;
      reach[i][j] = f;
      dcontact[i][j] = dc;
      tangential[i][j] = tang;
      active[i][j] = (es > 0.0);
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair_coeff (sph/ivf): no type pair I <= J");
}

void PairCapsphIVF::init_style()
{
  if (!atom->vest_flag)
    error->all(FLERR, "pair_style sph/ivf requires atom_style sph (per-atom vest)");
  any_active = any_smooth = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && active[i][j]) {
        any_active = 1;
        if (reach[i][j] > 0.0) any_smooth = 1;
      }
  solid = nullptr;
  if (any_smooth) {
    int dim;
    solid = force->pair ? (int *) force->pair->extract("capsph/solid", dim) : nullptr;
    if (!solid)
      error->all(FLERR, "pair_style sph/ivf: the smooth weight needs the solid types of pair_style "
                 "sph/tait (in the same hybrid/overlay), to tell the liquid side of a pair");
  }
  // eta* = 0 everywhere: no neighbour list, nothing to compute (MODEL.md: it costs nothing)
  if (any_active) CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphIVF::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/ivf: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} L0 etastar <eta*>, or pair_coeff {} {} none)", i, j, i, j, i, j);
  // contact area S over the shear thickness L0/2 (Eq. 3.27): S = L0 (2D), L0^2 (3D)
  const double area = (domain->dimension == 3) ? L0[i][j] * L0[i][j] : L0[i][j];
  gamma[i][j] = active[i][j] ? area * etastar[i][j] / (0.5 * L0[i][j]) : 0.0;
  gamma[j][i] = gamma[i][j];
  etastar[j][i] = etastar[i][j];
  L0[j][i] = L0[i][j];
  active[j][i] = active[i][j];
  reach[j][i] = reach[i][j];
  dcontact[j][i] = dcontact[i][j];
  tangential[j][i] = tangential[i][j];
  wref[i][j] = wref[j][i] = reach[i][j] > 0.0 ? ideal_contact_weight(reach[i][j], dcontact[i][j], domain->dimension) : 0.0;
  if (!active[i][j]) return 0.0;
  return reach[i][j] > 0.0 ? reach[i][j] * L0[i][j] : L0[i][j];
}

/* smooth weight w(q) = (1 - q)^4 (1 + 4 q) for q = r/(f L0) < 1 */
static inline double ivf_weight(double q)
{
  if (q >= 1.0) return 0.0;
  const double a = 1.0 - q;
  const double a2 = a * a;
  return a2 * a2 * (1.0 + 4.0 * q);
}

/* the weight sum of a liquid particle at d L0 above a flat square lattice (spacing L0,
   columns aligned, half-space below): rows m = 0, 1, ... at (d + m) L0, offsets n L0 */
double PairCapsphIVF::ideal_contact_weight(double f, double d, int dim)
{
  double sum = 0.0;
  const int nmax = (int) ceil(f) + 1;
  for (int m = 0; d + m < f; m++)
    for (int n1 = -nmax; n1 <= nmax; n1++)
      for (int n2 = (dim == 3 ? -nmax : 0); n2 <= (dim == 3 ? nmax : 0); n2++) {
        const double r = sqrt((double) (n1 * n1 + n2 * n2) + (d + m) * (d + m));
        sum += ivf_weight(r / f);
      }
  return sum;
}

void PairCapsphIVF::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!any_active) return;
  if (any_smooth) eval<1>();
  else eval<0>();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* SMOOTH = 1: first the weight sums s_i of the liquid particles (local and ghost), then the
   forces; SMOOTH = 0: Eq. 3.30 alone, one pass */
template <int SMOOTH> void PairCapsphIVF::eval()
{
  double **x = atom->x;
  double **v = atom->vest;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  if (SMOOTH) {
    const int nall = atom->nlocal + atom->nghost;
    if (atom->nmax > nmax) {
      nmax = atom->nmax;
      memory->destroy(wsum);
      memory->create(wsum, nmax, "pair:ivf_wsum");
    }
    for (int i = 0; i < nall; i++) wsum[i] = 0.0;
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const int itype = type[i];
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const int jtype = type[j];
        if (reach[itype][jtype] <= 0.0) continue;
        const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
        const double rsq = delx * delx + dely * dely + delz * delz;
        if (rsq >= cutsq[itype][jtype]) continue;
        const double w = ivf_weight(sqrt(rsq) / (reach[itype][jtype] * L0[itype][jtype]));
        if (!solid[itype]) wsum[i] += w;    // the liquid side of the pair
        else if (newton_pair || j < nlocal) wsum[j] += w;
      }
    }
    if (newton_pair) CapsphAPI::reverse_comm_pair(this, comm);
    CapsphAPI::forward_comm_pair(this, comm);
  }

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (rsq > cutsq[itype][jtype]) continue;    // Eq. 3.30: r <= L0 (smooth: r < f L0)
      double g = gamma[itype][jtype];
      if (SMOOTH && reach[itype][jtype] > 0.0) {
        if (rsq >= cutsq[itype][jtype]) continue;
        const double w = ivf_weight(sqrt(rsq) / (reach[itype][jtype] * L0[itype][jtype]));
        const double sl = solid[itype] ? wsum[j] : wsum[i];    // the liquid particle's sum
        g *= w / MAX(sl, wref[itype][jtype]);
      }
      double dvx = v[i][0] - v[j][0], dvy = v[i][1] - v[j][1], dvz = v[i][2] - v[j][2];
      if (tangential[itype][jtype]) {    // Eq. 3.28: the shear, dv minus its part along r_ij
        const double dvr = (dvx * delx + dvy * dely + dvz * delz) / rsq;
        dvx -= dvr * delx;
        dvy -= dvr * dely;
        dvz -= dvr * delz;
      }
      const double fx = -g * dvx;
      const double fy = -g * dvy;
      const double fz = -g * dvz;
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
      }
      if (evflag) ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
    }
  }
}

int PairCapsphIVF::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int i = 0; i < n; i++) buf[i] = wsum[list[i]];
  return n;
}

void PairCapsphIVF::unpack_forward_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) wsum[first + i] = buf[i];
}

int PairCapsphIVF::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) buf[i] = wsum[first + i];
  return n;
}

void PairCapsphIVF::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int i = 0; i < n; i++) wsum[list[i]] += buf[i];
}

double PairCapsphIVF::memory_usage()
{
  return Pair::memory_usage() + (double) nmax * sizeof(double);
}

void *PairCapsphIVF::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "capsph/ivf_gamma") == 0) return (void *) gamma;
  if (strcmp(str, "capsph/etastar") == 0) return (void *) etastar;
  return nullptr;
}

void PairCapsphIVF::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double s[5] = {L0[i][j], etastar[i][j], reach[i][j], dcontact[i][j], (double) tangential[i][j]};
        CapsphUtil::write_values(fp, s, 5);
      }
    }
}

void PairCapsphIVF::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      CapsphUtil::read_values(fp, &setflag[i][j], 1, me, world, error);
      if (setflag[i][j]) {
        double s[5];
        CapsphUtil::read_values(fp, s, 5, me, world, error);
        L0[i][j] = s[0];
        etastar[i][j] = s[1];
        reach[i][j] = s[2];
        dcontact[i][j] = s[3];
        tangential[i][j] = (int) s[4];
        active[i][j] = (s[1] > 0.0);
      }
    }
}

void PairCapsphIVF::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    if (active[i][i]) fprintf(fp, "%d %.15g etastar %.15g%s\n", i, L0[i][i], etastar[i][i], options(i, i).c_str());
    else fprintf(fp, "%d none\n", i);
}

void PairCapsphIVF::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (active[i][j])
        fprintf(fp, "%d %d %.15g etastar %.15g%s\n", i, j, L0[i][j], etastar[i][j], options(i, j).c_str());
      else fprintf(fp, "%d %d none\n", i, j);
}

/* the optional keywords of a pair, as pair_coeff takes them (write_data) */
std::string PairCapsphIVF::options(int i, int j) const
{
  std::string o;
  if (reach[i][j] > 0.0) o += fmt::format(" smooth {:.15g} contact {:.15g}", reach[i][j], dcontact[i][j]);
  if (tangential[i][j]) o += " tangential yes";
  return o;
}

/* capsph: pair_style sph/ivf, see pair_sph_ivf.h and docs/pair_sph_ivf.md

   pair_style sph/ivf
   pair_coeff I J <L0> etastar <eta*> [smooth f [contact d]] [tangential yes|no]
   pair_coeff I J <L0> eta <eta> slip <Ls> [...]  eta* = eta L0 / (L0 + 2 Ls)   (Eq. 3.29)
   pair_coeff I J none

   F_i^vis = -S eta* (v_i - v_j) / (L0/2)   for r_ij <= L0, else 0            (Eq. 3.30)
   S is the liquid-solid contact area: L0 x 1 m in 2D (so F = -2 eta* dv per metre
   of depth), L0^2 in 3D.  'smooth f' replaces the hard step by w(r/(f L0)) / max(s_i, s_ref):
   a liquid particle within the contact distance d L0 (default 1.5) of the solid feels one
   contact, further ones a share that fades to 0 at f L0 (capsph_model.h: ivf_contact_weight,
   ivf_contact_share; s_i, the weight sum of the liquid particle, comes from a first pass and
   the communication of ghosts); 'tangential yes' acts on the part of v_i - v_j
   perpendicular to r_ij (Eq. 3.28).  Equal and opposite on j.  The velocity is vest.
   With every eta* = 0 no neighbour list is requested and compute() returns at once. */

#include "pair_sph_ivf.h"

#include "capsph_api.h"
#include "capsph_model.h"
#include "capsph_pair_loop.h"
#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "memory.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CapsphModel;

static const char pcmd[] = "pair_coeff (sph/ivf)";

PairCapsphIVF::PairCapsphIVF(LAMMPS *lmp) :
    Pair(lmp), table(lmp, this), any_active(0), any_smooth(0), fluid(nullptr), wsum(nullptr), nmax(0)
{
  restartinfo = 1;
  comm_forward = comm_reverse = 1;
  single_enable = 0;
  writedata = 1;
  p_on = table.add_pair("ivf");
  p_L0 = table.add_pair("ivf_L0");
  p_etastar = table.add_pair("etastar");
  p_smooth = table.add_pair("ivf_smooth");
  p_tang = table.add_pair("ivf_tangential");
  p_gamma = table.add_pair("ivf_gamma");
  p_contact = table.add_pair("ivf_contact");
  p_sref = table.add_pair("ivf_sref");
}

PairCapsphIVF::~PairCapsphIVF() { memory->destroy(wsum); }

void PairCapsphIVF::settings(int narg, char **arg)
{
  if (narg != 0) error->all(FLERR, "Illegal pair_style sph/ivf command: it takes no arguments, got '{}'", arg[0]);
}

void PairCapsphIVF::coeff(int narg, char **arg)
{
  const char usage[] = "expected I J L0 etastar <eta*> [smooth f [contact d]] [tangential yes|no], "
                       "I J L0 eta <eta> slip <Ls> [...], or I J none";
  if (narg < 3) error->all(FLERR, "Incorrect args for {}: {}", pcmd, usage);
  double l0 = 0.0, es = 0.0, f = 0.0, tang = 0.0, dc = 1.5;
  int iarg = 3;
  if (narg == 3 && strcmp(arg[2], "none") == 0) {
    l0 = es = 0.0;
  } else if (narg >= 5 && strcmp(arg[3], "etastar") == 0) {
    l0 = CapsphUtil::positive(FLERR, pcmd, "L0", arg[2], lmp, error);
    es = CapsphUtil::nonneg(FLERR, pcmd, "eta*", arg[4], lmp, error);
    iarg = 5;
  } else if (narg >= 7 && strcmp(arg[3], "eta") == 0 && strcmp(arg[5], "slip") == 0) {
    l0 = CapsphUtil::positive(FLERR, pcmd, "L0", arg[2], lmp, error);
    const double eta = CapsphUtil::nonneg(FLERR, pcmd, "eta", arg[4], lmp, error);
    const double ls = CapsphUtil::nonneg(FLERR, pcmd, "slip length Ls", arg[6], lmp, error);
    es = ivf_etastar(eta, l0, ls);    // Eq. 3.29
    iarg = 7;
  } else {
    error->all(FLERR, "Incorrect args for {}: {}", pcmd, usage);
  }
  for (; narg > 3 && iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "{}: keyword '{}' needs a value", pcmd, arg[iarg]);
    if (strcmp(arg[iarg], "smooth") == 0) f = CapsphUtil::positive(FLERR, pcmd, "smooth reach factor", arg[iarg + 1], lmp, error);
    else if (strcmp(arg[iarg], "tangential") == 0) tang = CapsphUtil::parse_bool(FLERR, pcmd, "tangential", arg[iarg + 1], error);
    else if (strcmp(arg[iarg], "contact") == 0) dc = CapsphUtil::positive(FLERR, pcmd, "contact distance (L0)", arg[iarg + 1], lmp, error);
    else error->all(FLERR, "Incorrect args for {}: unknown keyword '{}'; {}", pcmd, arg[iarg], usage);
  }
  if (f > 0.0 && dc >= f)
    error->all(FLERR, "{}: the contact distance {} L0 must be below the smooth reach {} L0 (the weight "
               "vanishes at the reach)", pcmd, dc, f);
  table.for_pairs(arg[0], arg[1], pcmd, [&](int i, int j) {
    table(p_contact, i, j) = dc;
    table(p_etastar, i, j) = es;
    table(p_L0, i, j) = l0;
    table(p_smooth, i, j) = f;
    table(p_tang, i, j) = tang;
    table(p_on, i, j) = es > 0.0;
  });
}

void PairCapsphIVF::init_style()
{
  if (!atom->vest_flag) error->all(FLERR, "pair_style sph/ivf requires atom_style sph (per-atom vest)");
  any_active = any_smooth = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && table(p_on, i, j) != 0.0) {
        any_active = 1;
        if (table(p_smooth, i, j) > 0.0) any_smooth = 1;
      }
  // the smooth weight is normalised by the liquid side's sum: the fluid says which side that is
  fluid = CapsphCoupling::find_fluid(lmp);
  if (any_smooth && !fluid)
    error->all(FLERR, "pair_style sph/ivf: the smooth weight needs the fluid style (sph/tait, in the same "
               "hybrid/overlay) to tell the liquid side of a pair from its solid types");
  // eta* = 0 everywhere: no neighbour list, nothing to compute (MODEL.md: it costs nothing)
  if (any_active) CapsphAPI::request_pair_half(this, neighbor, instance_me);
}

double PairCapsphIVF::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "pair_style sph/ivf: coefficients for type pair {} {} are not set "
               "(pair_coeff {} {} L0 etastar <eta*>, or pair_coeff {} {} none)", i, j, i, j, i, j);
  const int on = table(p_on, i, j) != 0.0;
  const double L0 = table(p_L0, i, j), f = table(p_smooth, i, j);
  // the drag coefficient of Eqs. 3.27, 3.30, and the smooth contact's weight sum s_ref
  table(p_gamma, i, j) = on ? ivf_gamma(table(p_etastar, i, j), L0, domain->dimension) : 0.0;
  table(p_sref, i, j) = on && f > 0.0 ? ivf_contact_weight(f, table(p_contact, i, j), domain->dimension) : 0.0;
  table.mirror(i, j);
  // L0 is the liquid's spacing: it must agree with the fluid style's (typed lookup)
  CapsphFluid *fluid = CapsphCoupling::find_fluid(lmp);
  if (on && fluid) {
    const int liq = fluid->fluid_solid(i) ? j : i;
    const double spacing = fluid->fluid_spacing(liq);
    if (spacing > 0.0)
      CapsphCoupling::check_same(lmp, fmt::format("{} {} {}", pcmd, i, j), "L0", L0,
                                 fmt::format("type {} of {} (its L0, or (m/rho0)^(1/d))", liq, fluid->fluid_style()),
                                 spacing);
  }
  return on ? (f > 0.0 ? f * L0 : L0) : 0.0;
}

void PairCapsphIVF::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!any_active) return;

  double **x = atom->x;
  double **v = atom->vest;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double **gamma = table.p(p_gamma), **smooth = table.p(p_smooth), **L0 = table.p(p_L0), **tang = table.p(p_tang);
  double **sref = table.p(p_sref);
  if (any_smooth) weight_sums();

  // Eq. 3.30: r <= L0 (or the smooth reach): the cutoff is inclusive
  CapsphLoop::for_each_pair<true>(list, x, type, cutsq, [&](int i, int j, int itype, int jtype, double delx,
                                                            double dely, double delz, double rsq) {
    double g = gamma[itype][jtype];
    if (smooth[itype][jtype] > 0.0) {
      const double w = ivf_smooth_shape(sqrt(rsq) / (smooth[itype][jtype] * L0[itype][jtype]));
      g *= ivf_contact_share(w, fluid->fluid_solid(itype) ? wsum[j] : wsum[i], sref[itype][jtype]);
    }
    double fx, fy, fz;
    ivf_force(g, v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2], delx, dely, delz, rsq,
              tang[itype][jtype] != 0.0, fx, fy, fz);
    CapsphLoop::add_pair_force(f, i, j, nlocal, newton_pair, fx, fy, fz);
    if (evflag) ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
  });
  if (vflag_fdotr) virial_fdotr_compute();
}

/* the smooth weight sums s_i of the liquid particles (local and ghost) over their solid
   neighbours: a first pass, the ghosts' parts summed into their owners, then sent back */
void PairCapsphIVF::weight_sums()
{
  double **x = atom->x;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  double **smooth = table.p(p_smooth), **L0 = table.p(p_L0);
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(wsum);
    memory->create(wsum, nmax, "pair:ivf_wsum");
  }
  for (int i = 0; i < nall; i++) wsum[i] = 0.0;
  CapsphLoop::for_each_pair<true>(list, x, type, cutsq, [&](int i, int j, int itype, int jtype, double,
                                                            double, double, double rsq) {
    if (smooth[itype][jtype] <= 0.0) return;
    const double w = ivf_smooth_shape(sqrt(rsq) / (smooth[itype][jtype] * L0[itype][jtype]));
    if (!fluid->fluid_solid(itype)) wsum[i] += w;    // the liquid side of the pair
    else if (newton_pair || j < nlocal) wsum[j] += w;
  });
  if (newton_pair) CapsphAPI::reverse_comm_pair(this, comm);
  CapsphAPI::forward_comm_pair(this, comm);
}

int PairCapsphIVF::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  for (int i = 0; i < n; i++) buf[i] = wsum[list_[i]];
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

void PairCapsphIVF::unpack_reverse_comm(int n, int *list_, double *buf)
{
  for (int i = 0; i < n; i++) wsum[list_[i]] += buf[i];
}

double PairCapsphIVF::memory_usage() { return Pair::memory_usage() + (double) nmax * sizeof(double); }

// the drag per contact (the smooth weight gives one contact per interfacial particle)
double PairCapsphIVF::ivf_gamma_max(int type) const
{
  double g = 0.0;
  for (int j = 1; allocated && j <= atom->ntypes; j++)
    if (table(p_on, type, j) != 0.0)
      g = MAX(g, ivf_gamma(table(p_etastar, type, j), table(p_L0, type, j), domain->dimension));
  return g;
}

double PairCapsphIVF::ivf_L0(int i, int j) const
{
  return allocated && table(p_on, i, j) != 0.0 ? table(p_L0, i, j) : 0.0;
}

void *PairCapsphIVF::extract(const char *str, int &dim) { return table.extract(str, dim); }

void PairCapsphIVF::write_restart(FILE *fp) { table.write_restart(fp); }
void PairCapsphIVF::read_restart(FILE *fp) { table.read_restart(fp); }

std::string PairCapsphIVF::row(int i, int j) const
{
  if (table(p_on, i, j) == 0.0) return "none";
  std::string s = fmt::format("{:.15g} etastar {:.15g}", table(p_L0, i, j), table(p_etastar, i, j));
  if (table(p_smooth, i, j) > 0.0)
    s += fmt::format(" smooth {:.15g} contact {:.15g}", table(p_smooth, i, j), table(p_contact, i, j));
  if (table(p_tang, i, j) != 0.0) s += " tangential yes";
  return s;
}

void PairCapsphIVF::write_data(FILE *fp)
{
  table.write_data(fp, [&](int i, int j) { return row(i, j); });
}

void PairCapsphIVF::write_data_all(FILE *fp)
{
  table.write_data_all(fp, [&](int i, int j) { return row(i, j); });
}

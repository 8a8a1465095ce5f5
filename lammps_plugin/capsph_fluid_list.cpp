/* capsph: the fluid's view of its neighbour list (see capsph_fluid_base.h): the list
   re-ordered by j type and pair class once per build (sort_list), and the overlap check
   of every run's setup (check_overlaps, fluid_closest). */

#include "capsph_fluid_base.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* the neighbour list re-ordered once per rebuild: per i, runs of one jtype, so that the loop
   reads one coefficient set per run (pairs with no term are dropped).  Each run is split by
   the distance at the build into its contact pairs (within the IVF's or the wall force's
   reach + a margin: every term), its near pairs (within the SPH support + the margin: SPH
   and IPF) and its far pairs (the IPF alone).  The margin is the skin at a build: LAMMPS
   builds again before any atom moves skin/2, so no pair crosses into a closer class before
   the next build; between builds (a re-sort after a coefficient change) twice the skin.
   In 2D the vector loops drop z when every atom of a type has the same z; the pairs of two
   types at different z (a 2D deck may put a lattice at z = L0/2) go with the contact pairs,
   which keep z. */
void CapsphFluidBase::sort_list()
{
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const int *type = atom->type;
  double **x = atom->x;
  const double *const xx = x[0];
  const int n1 = atom->ntypes + 1;
  bigint total = 0;
  for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]];
  if (total > MAXSMALLINT) error->one(FLERR, "{}: too many neighbours ({}) for the sorted list", cmd_ps, total);
  jsorted.resize(total);
  segstart.resize(inum + 1);
  seg.clear();

  // one z per type (2D): over all atoms of all ranks
  const int nall = atom->nlocal + atom->nghost;
  std::vector<double> zlo(n1, HUGE_VAL), zhi(n1, -HUGE_VAL), zlo_all(n1), zhi_all(n1);
  for (int i = 0; i < nall; i++) {
    zlo[type[i]] = MIN(zlo[type[i]], x[i][2]);
    zhi[type[i]] = MAX(zhi[type[i]], x[i][2]);
  }
  MPI_Allreduce(zlo.data(), zlo_all.data(), n1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(zhi.data(), zhi_all.data(), n1, MPI_DOUBLE, MPI_MAX, world);
  flat = domain->dimension == 2;
  for (int t = 1; t < n1; t++) flat = flat && !(zlo_all[t] < zhi_all[t]);
  offplane = 0;

  const double margin = neighbor->ago == 0 ? neighbor->skin : 2.0 * neighbor->skin;
  std::vector<double> nearsq(n1 * n1), contactsq(n1 * n1);
  std::vector<int> farkey(n1 * n1);    // the class of a pair beyond the near ones: far (2) or dropped (3)
  for (int it = 1; it < n1; it++)
    for (int jt = 1; jt < n1; jt++) {
      const CapsphPairCoeff &q = pc[it * n1 + jt];
      const double rn = q.cut_sph_sq > 0.0 ? sqrt(q.cut_sph_sq) + margin : 0.0;
      double rc = q.cut_contact > 0.0 ? q.cut_contact + margin : 0.0;
      if (flat && zlo_all[it] != zlo_all[jt] && zlo_all[it] < HUGE_VAL && zlo_all[jt] < HUGE_VAL && q.any) {
        rc = HUGE_VAL;    // types at different z: every pair with z, as contact pairs
        offplane = 1;
      }
      nearsq[it * n1 + jt] = q.any ? rn * rn : -1.0;
      contactsq[it * n1 + jt] = !q.any ? -1.0 : (rc < HUGE_VAL ? rc * rc : HUGE_VAL);
      farkey[it * n1 + jt] = q.any && q.alpha_ipf != 0.0 ? 2 : 3;
    }

  // per i: count the pairs of each (jtype, class), then place them: class 0 contact, 1 near,
  // 2 far (the IPF reaches it), 3 dropped (no term reaches it before the next build)
  std::vector<int> count(4 * n1), start(4 * n1);
  std::vector<int> key;
  int off = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    std::fill(count.begin(), count.end(), 0);
    key.resize(jnum);
    int *const kk = key.data();
    const double *const cs = &contactsq[itype * n1], *const ns = &nearsq[itype * n1];
    const int *const fk = &farkey[itype * n1];
    const double xi = xx[3 * i], yi = xx[3 * i + 1], zi = xx[3 * i + 2];
#pragma omp simd
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int t = type[j];
      const double dx = xi - xx[3 * j], dy = yi - xx[3 * j + 1], dz = zi - xx[3 * j + 2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      kk[jj] = 4 * t + (rsq < cs[t] ? 0 : (rsq < ns[t] ? 1 : fk[t]));
    }
    for (int jj = 0; jj < jnum; jj++) count[kk[jj]]++;
    segstart[ii] = (int) seg.size() / 5;
    for (int t = 1; t < n1; t++) {
      if (!(count[4 * t] + count[4 * t + 1] + count[4 * t + 2])) continue;
      seg.push_back(t);
      for (int c = 0; c < 3; c++) {
        seg.push_back(off);
        start[4 * t + c] = off;
        off += count[4 * t + c];
      }
      seg.push_back(off);
    }
    for (int jj = 0; jj < jnum; jj++)
      if ((key[jj] & 3) != 3) jsorted[start[key[jj]]++] = jlist[jj] & NEIGHMASK;
  }
  segstart[inum] = (int) seg.size() / 5;
  sorted_inum = inum;
}

/* ----------------------------------------------------------------------
   setup (every run, after the neighbour list is built): overlapping particles: a pair
   with a term closer than overlap x L0 stops the run, naming both
------------------------------------------------------------------------- */

void CapsphFluidBase::setup() { check_overlaps(); }

void CapsphFluidBase::check_overlaps()
{
  tagint ids[2];
  double r, lim;
  if (!fluid_closest(ids, r, lim)) return;
  // particles that have never been integrated were placed so: a set-up mistake (an error
  // unless 'overlap warn'); after a run it is a pair the dynamics collapsed (a warning)
  CapsphIntegrator *ig = CapsphCoupling::find_integrator(lmp);
  const bool ran = ig && ig->integrator_has_run();
  std::string msg = fmt::format("{}: particles {} and {} overlap: {:.4g} apart, closer than overlap {} "
                                "x L0 = {:.4g}", cmd_ps, ids[0], ids[1], r, overlap_frac, lim);
  if (ran) {
    msg += " (a pair collapsed during an earlier run: MODEL.md, pairing)";
  } else {
    msg += " (two particles on one site; check the lattices and regions of create_atoms)";
    if (!overlap_warn) error->all(FLERR, msg + "; 'overlap warn' makes this a warning");
  }
  if (comm->me == 0) error->warning(FLERR, msg);
}

// the smaller positive spacing of a pair's two types (a type without an EOS has none)
static double pair_spacing(double a, double b)
{
  if (!(a > 0.0)) return b;
  if (!(b > 0.0)) return a;
  return MIN(a, b);
}

bool CapsphFluidBase::fluid_closest(tagint ids[2], double &r, double &limit)
{
  if (overlap_frac <= 0.0 || !list) return false;
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  struct { double s; int rank; } mine = {HUGE_VAL, comm->me}, all;    // r / (overlap L0)
  double info[4] = {0.0, 0.0, 0.0, 0.0};
  const int n1 = atom->ntypes + 1;
  std::vector<double> lim(n1 * n1);    // overlap x L0 of each type pair
  for (int ti = 1; ti < n1; ti++)
    for (int tj = 1; tj < n1; tj++) lim[ti * n1 + tj] = overlap_frac * pair_spacing(fluid_spacing(ti), fluid_spacing(tj));
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int ti = type[i], tj = type[j];
      const double l = lim[ti * n1 + tj];
      if (cutsq[ti][tj] <= 0.0 || !(l > 0.0)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double dsq = dx * dx + dy * dy + dz * dz;
      if (!(dsq < l * l)) continue;
      const double s = sqrt(dsq) / l;
      if (s < mine.s) {
        mine.s = s;
        info[0] = (double) MIN(tag[i], tag[j]);
        info[1] = (double) MAX(tag[i], tag[j]);
        info[2] = sqrt(dsq);
        info[3] = l;
      }
    }
  }
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (!(all.s < 1.0)) return false;
  MPI_Bcast(info, 4, MPI_DOUBLE, all.rank, world);
  ids[0] = (tagint) info[0];
  ids[1] = (tagint) info[1];
  r = info[2];
  limit = info[3];
  return true;
}

/* capsph: the neighbour loop of the single pair styles, written once.

   for_each_pair visits every pair (i, j) of a pair style's neighbour list whose distance is
   within the type pair's cutoff - strictly below cutsq, or up to and including it with
   INCLUSIVE (Eq. 3.30's r <= L0) - and calls visit(i, j, itype, jtype, delx, dely, delz, rsq)
   with del = x_i - x_j.  add_pair_force applies an equal and opposite pair force (j's share
   only if newton_pair or j is local), as every LAMMPS pair style does.  The fused style
   (capsph_fluid_kernel.cpp) keeps its own, vectorised loop. */

#ifndef CAPSPH_PAIR_LOOP_H
#define CAPSPH_PAIR_LOOP_H

#include "neigh_list.h"
#include "neighbor.h"

namespace CapsphLoop {

template <bool INCLUSIVE = false, class Visit>
inline void for_each_pair(const LAMMPS_NS::NeighList *list, double **x, const int *type, double **cutsq,
                          Visit &&visit)
{
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = list->firstneigh[i];
    const double *cutsqi = cutsq[itype];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - x[j][0], dely = yi - x[j][1], delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      if (INCLUSIVE ? rsq > cutsqi[jtype] : rsq >= cutsqi[jtype]) continue;
      visit(i, j, itype, jtype, delx, dely, delz, rsq);
    }
  }
}

inline void add_pair_force(double **f, int i, int j, int nlocal, int newton_pair, double fx, double fy,
                           double fz)
{
  f[i][0] += fx;
  f[i][1] += fy;
  f[i][2] += fz;
  if (newton_pair || j < nlocal) {
    f[j][0] -= fx;
    f[j][1] -= fy;
    f[j][2] -= fz;
  }
}

}    // namespace CapsphLoop

#endif

/* capsph: the smooth IVF's contact weights (MODEL.md Eq. 3.30 with the smooth weight,
   docs/pair_sph_ivf.md) for the fused fluid (pair_style sph/capillary): a pass over the
   contact pairs of the sorted list (capsph_fluid_list.cpp) before the force loop
   (capsph_fluid_kernel.cpp) reads the sums. */

#include "capsph_fluid_base.h"

#include "capsph_api.h"
#include "capsph_model.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace CapsphModel;

/* ----------------------------------------------------------------------
   the smooth IVF's weight sums s_i of the liquid particles (local and ghost) over their
   solid neighbours, before the force loop needs them: the contact pairs only
------------------------------------------------------------------------- */

void CapsphFluidBase::ivf_weight_pass()
{
  const double *const xx = atom->x[0];
  const int *const type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const int n1 = atom->ntypes + 1;
  for (int i = 0; i < nall; i++) ivf_wsum[i] = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const double xi = xx[3 * i], yi = xx[3 * i + 1], zi = xx[3 * i + 2];
    for (int s = segstart[ii]; s < segstart[ii + 1]; s++) {
      const int *sg = &seg[5 * s];
      const CapsphPairCoeff &c = pc[type[i] * n1 + sg[0]];
      if (c.sref <= 0.0) continue;
      for (int q = sg[1]; q < sg[2]; q++) {
        const int j = jsorted[q];
        const double dx = xi - xx[3 * j], dy = yi - xx[3 * j + 1], dz = zi - xx[3 * j + 2];
        const double w = ivf_smooth_shape(std::sqrt(dx * dx + dy * dy + dz * dz) * c.inv_reach);
        if (c.liq_i != 0.0) ivf_wsum[i] += w;
        else if (newton_pair || j < nlocal) ivf_wsum[j] += w;
      }
    }
  }
  comm_stage = 1;
  if (newton_pair) CapsphAPI::reverse_comm_pair(this, comm);
  CapsphAPI::forward_comm_pair(this, comm);
  comm_stage = 0;
}

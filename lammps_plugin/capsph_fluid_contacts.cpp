/* capsph: the passes before the force loop (capsph_fluid_kernel.cpp) of the fused fluid, over
   the sorted list (capsph_fluid_list.cpp): the smooth IVF's contact weights (MODEL.md Eq. 3.30
   with the smooth weight, docs/pair_sph_ivf.md) and the solids' pressures of the Adami wall
   (boundary adami, capsph_model.h adami_wall_pressure) and of the following wall (boundary
   follow, capsph_model.h follow_wall_pressure). */

#include "capsph_fluid_base.h"

#include "capsph_api.h"
#include "capsph_model.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "error.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <vector>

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

/* ----------------------------------------------------------------------
   boundary adami: the solids' pressures from their liquid neighbours (capsph_model.h
   adami_wall_pressure), before the force loop reads them as the solids' P/rho^2: a pass over
   the liquid-solid pairs within the SPH support, the sums of ghost solids sent to their
   owners, then P_w / rho_w^2 sent to every ghost
------------------------------------------------------------------------- */

template <class K> void CapsphFluidBase::adami_pass()
{
  const double *const xx = atom->x[0];
  const double *const rho = atom->rho;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  const int n1 = atom->ntypes + 1;
  const double *rho0 = table.t(t_rho0), *c = table.t(t_c);
  const double norm = kernel_norm(kernel, h, domain->dimension), ih = 1.0 / h;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 5; k++) adami_acc[i][k] = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int s = segstart[ii]; s < segstart[ii + 1]; s++) {
      const int *sg = &seg[5 * s];
      const CapsphPairCoeff &q = pc[type[i] * n1 + sg[0]];
      if (q.adami == 0.0) continue;
      for (int p = sg[1]; p < sg[3]; p++) {
        const int j = jsorted[p];
        const int w = q.adami > 0.0 ? j : i, f = q.adami > 0.0 ? i : j;
        if (!newton_pair && w >= nlocal) continue;    // its owner's list has the pair
        const double dx = xx[3 * w] - xx[3 * f], dy = xx[3 * w + 1] - xx[3 * f + 1],
                     dz = xx[3 * w + 2] - xx[3 * f + 2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        if (rsq >= q.cut_sph_sq) continue;
        double wf, wg;
        K::eval(std::sqrt(rsq) * ih, rsq * ih * ih, wf, wg);
        const double W = norm * wf;
        const int tf = type[f];
        double *acc = adami_acc[w];
        acc[0] += pfac[f] * rho[f] * rho[f] * W;    // P_f W
        acc[1] += rho[f] * (adami_g[0] * dx + adami_g[1] * dy + adami_g[2] * dz) * W;
        acc[2] += W;
        acc[3] += rho0[tf] * W;
        acc[4] += tait_B(c[tf], rho0[tf]) * W;
      }
    }
  }
}

void CapsphFluidBase::adami_wall_pressures()
{
  switch (kernel) {
    case GAUSSIAN: adami_pass<Gaussian>(); break;
    case WENDLAND2: adami_pass<Wendland2>(); break;
    default: adami_pass<Cubic>(); break;
  }
  comm_stage = 2;
  if (force->newton_pair) CapsphAPI::reverse_comm_pair(this, comm);
  const int *type = atom->type;
  std::vector<double> type_sums;    // follow/type: per type, sum P_f W and sum W over every rank
  if (boundary == BOUNDARY_FOLLOW_TYPE) follow_type_sums(type_sums);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!solid[type[i]]) continue;
    const double *acc = adami_acc[i];
    if (boundary == BOUNDARY_FOLLOW) {
      follow_wall_update(i, acc);
      continue;
    }
    if (boundary == BOUNDARY_FOLLOW_TYPE) {    // every solid of a type relaxes alike (one state)
      const double acc_t[3] = {type_sums[2 * type[i]], 0.0, type_sums[2 * type[i] + 1]};
      follow_wall_update(i, acc_t);
      continue;
    }
    if (acc[2] <= 0.0) {
      pfac[i] = 0.0;    // no liquid neighbour: no pressure
      continue;
    }
    const double P = adami_wall_pressure(acc[0], acc[1], acc[2]);
    const double rw = tait_density(P, acc[3] / acc[2], acc[4] / acc[2]);
    pfac[i] = P / (rw * rw);
  }
  CapsphAPI::forward_comm_pair(this, comm);
  comm_stage = 0;
}

/* boundary follow/type: the sums of every local solid's Shepard sums per type, over the ranks
   ([2t] sum P_f W, [2t + 1] sum W) */
void CapsphFluidBase::follow_type_sums(std::vector<double> &sums)
{
  const int n1 = atom->ntypes + 1;
  std::vector<double> mine(2 * n1, 0.0);
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!solid[type[i]]) continue;
    mine[2 * type[i]] += adami_acc[i][0];
    mine[2 * type[i] + 1] += adami_acc[i][2];
  }
  sums.assign(2 * n1, 0.0);
  MPI_Allreduce(mine.data(), sums.data(), 2 * n1, MPI_DOUBLE, MPI_SUM, world);
}

/* boundary follow: solid i's pressure (its density through Eq. 3.16) relaxed one step towards its
   liquid neighbours' Shepard average, or towards P_dry without a liquid neighbour
   (capsph_model.h follow_wall_pressure); not in the set-up force call of a run (no time passes
   there); then its P/rho^2, which the pair uses on both sides */
void CapsphFluidBase::follow_wall_update(int i, const double *acc)
{
  double *rho = atom->rho;
  const int t = atom->type[i];
  if (table.t(t_typeset)[t] == 0.0) return;    // no EOS (a skin): no wall pressure
  if (!(rho[i] > 0.0))
    error->one(FLERR, "{} boundary follow: solid atom {} has density {}: the solids' density is the "
               "wall's pressure state; set it to the liquid's rest density first (set group <solids> "
               "sph/rho <rho_eq>)", cmd_ps, atom->tag[i], rho[i]);
  if (update->setupflag) return;    // pfac[i] is already P(rho_i)/rho_i^2
  const double rho0 = table.t(t_rho0)[t], B = tait_B(table.t(t_c)[t], rho0);
  const double P = tait_pressure(rho[i], rho0, B, floor_mode);
  const double Pbar = acc[2] > 0.0 ? acc[0] / acc[2] : follow_dry;
  const double Pnew = follow_wall_pressure(P, Pbar, update->dt / follow_tau);
  rho[i] = tait_density(Pnew, rho0, B);
  pfac[i] = tait_pfac(rho[i], rho0, B, floor_mode);
}

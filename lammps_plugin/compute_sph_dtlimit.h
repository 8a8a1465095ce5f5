/* capsph: compute sph/dtlimit - the stable time step of the capillary SPH model,
   Eqs. 3.21-3.23 of MODEL.md plus the explicit limit of the interfacial viscous force. */
#ifndef CAPSPH_COMPUTE_SPH_DTLIMIT_H
#define CAPSPH_COMPUTE_SPH_DTLIMIT_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeCapsphDtLimit : public Compute {
 public:
  ComputeCapsphDtLimit(class LAMMPS *, int, char **);
  ~ComputeCapsphDtLimit() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

  // names of the vector entries, for messages
  static const char *limit_name(int);
  int limiting;    // index (1..4) of the limit that sets dt_limit

 protected:
  double h_user, c_user, nu_user, gamma_user, L0_user;    // < 0: take from the pair styles
  double h, cmax, nu, gamma_ivf, mmin;
  int nu_estimated;
};

}    // namespace LAMMPS_NS

#endif

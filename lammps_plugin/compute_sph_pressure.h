/* capsph: compute sph/pressure - the per-atom EOS pressure of the fluid style
   (MODEL.md Eq. 3.16 with the floor of Eq. 6.1), or (keyword B) its Tait B as a global scalar,
   or (keyword virial) the per-atom mechanical pressure from a compute stress/atom. */
#ifndef CAPSPH_COMPUTE_SPH_PRESSURE_H
#define CAPSPH_COMPUTE_SPH_PRESSURE_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeCapsphPressure : public Compute {
 public:
  ComputeCapsphPressure(class LAMMPS *, int, char **);
  ~ComputeCapsphPressure() override;
  void init() override;
  double compute_scalar() override;
  void compute_peratom() override;
  double memory_usage() override;

 protected:
  int nmax;
  double *pressure;
  class CapsphFluid *fluid;
  char *id_stress;               // keyword virial: the compute stress/atom it reads
  class Compute *stress;
  bool tait_B(double &B);
  void virial_peratom();
};

}    // namespace LAMMPS_NS

#endif

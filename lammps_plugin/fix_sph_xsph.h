/* capsph: fix sph/xsph - velocity-Verlet integrator for SPH liquids with the XSPH
   position correction (MODEL.md Eq. 3.20, standard sign), after LAMMPS's fix sph. */
#ifndef CAPSPH_FIX_SPH_XSPH_H
#define CAPSPH_FIX_SPH_XSPH_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCapsphXSPH : public Fix {
 public:
  FixCapsphXSPH(class LAMMPS *, int, char **);
  ~FixCapsphXSPH() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void post_integrate() override;
  void final_integrate() override;
  void reset_dt() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

 protected:
  double psi;             // XSPH coefficient, 0 <= psi <= 1
  double dtv, dtf, dtr;
  int solid_group, solid_groupbit;    // prescribed solids: vest follows v
  double ***xsph_ptr;     // the pair style's per-atom XSPH sum (pointer to its array)
  double *rho_half;       // rho at t + dt/2 during a step (migrates with the atom)
  void copy_vest(int groupbit_);
};

}    // namespace LAMMPS_NS

#endif

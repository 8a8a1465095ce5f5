/* capsph: fix sph/xsph - velocity-Verlet integrator for SPH liquids with the XSPH
   position correction (MODEL.md Eq. 3.20, standard sign), after LAMMPS's fix sph;
   density in phase with the positions; the density reset of Eq. 6.1 (floor reset);
   exact continuation across runs and restarts. */
#ifndef CAPSPH_FIX_SPH_XSPH_H
#define CAPSPH_FIX_SPH_XSPH_H

#include "fix.h"

#include "capsph_coupling.h"

namespace LAMMPS_NS {

class FixCapsphXSPH : public Fix, public CapsphIntegrator {
 public:
  FixCapsphXSPH(class LAMMPS *, int, char **);
  ~FixCapsphXSPH() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_integrate() override;
  void final_integrate() override;
  void post_run() override;
  void reset_dt() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // CapsphIntegrator
  double integrator_psi() const override { return psi; }
  int integrator_group() const override { return igroup; }
  int integrator_solid_group() const override { return solid_group; }
  bool integrator_has_run() override;

 protected:
  double psi;             // XSPH coefficient, 0 <= psi <= 1
  double dtv, dtf, dtr;
  int solid_group, solid_groupbit;    // prescribed solids: vest follows v
  CapsphFluid *fluid;     // the fluid pair style (typed lookup at init)
  int floor_mode;         // the fluid's: FLOOR_RESET resets rho to rho0 where it is updated
  int continue_flag;      // use the last force call of the previous run in its first step
  double *rho_half;       // rho at t + dt/2 during a step (migrates with the atom)
  double **saved;         // per atom: f (3), drho, xsph (3), valid: the last force call of a run
  int in_run, use_saved, stepped;

  enum { NSAVE = 8 };
  void copy_vest(int bits);
  void reset_density();
  void save_last_force(double *dest, int i) const;
  void check_solids();
};

}    // namespace LAMMPS_NS

#endif

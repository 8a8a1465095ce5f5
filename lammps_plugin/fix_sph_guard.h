/* capsph: fix sph/guard - stops an unstable run with a message naming the particle,
   the step and the limit; warns once when dt is past the stable limit; optionally
   adapts dt to it (MODEL.md "Time step"). */
#ifndef CAPSPH_FIX_SPH_GUARD_H
#define CAPSPH_FIX_SPH_GUARD_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCapsphGuard : public Fix {
 public:
  FixCapsphGuard(class LAMMPS *, int, char **);
  ~FixCapsphGuard() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void pre_exchange() override;
  double compute_scalar() override;
  double compute_vector(int) override;

 protected:
  char *id_dtlimit;
  class ComputeCapsphDtLimit *dtlimit;
  int adapt;
  double safety, fatal, dtmin, dtmax;
  double rho_lo, rho_hi;    // allowed rho / rho0
  class CapsphFluid *fluid; // the fluid pair style (typed lookup), may be null
  double rho0_user;
  bigint ngroup0;           // group count at setup
  int warned;
  int nadapt;               // number of dt changes
  double last_limit;

  void check(bool at_setup, bool at_exchange = false);
  void check_dt(bool at_setup);
  void report(int, double *, const char *);
};

}    // namespace LAMMPS_NS

#endif

/* capsph: pair_style sph/tait - weakly compressible SPH liquid (MODEL.md Eqs. 3.15-3.20, 6.1):
   continuity, Tait EOS (exponent 7) with the density floor, symmetric pressure force and
   Monaghan artificial viscosity, the XSPH sum for fix sph/xsph, optional delta-SPH.  Solid
   types may join the sums with a boundary pressure.  It is the fluid of capsph_fluid_base
   with no IPF, IVF or wall term (pair_style sph/capillary adds them in the same loop). */
#ifndef CAPSPH_PAIR_SPH_TAIT_H
#define CAPSPH_PAIR_SPH_TAIT_H

#include "capsph_fluid_base.h"

namespace LAMMPS_NS {

class PairCapsphTait : public CapsphFluidBase {
 public:
  PairCapsphTait(class LAMMPS *lmp) : CapsphFluidBase(lmp, "sph/tait") {}
  void settings(int, char **) override;
  void coeff(int, char **) override;
  double init_one(int, int) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
};

}    // namespace LAMMPS_NS

#endif

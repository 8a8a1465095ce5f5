/* capsph: pair_style sph/ivf - interfacial viscous force between liquid and solid
   particles (MODEL.md Eqs. 3.27-3.30): F_i = -(S / (L0/2)) eta* (v_i - v_j), r <= L0. */
#ifndef CAPSPH_PAIR_SPH_IVF_H
#define CAPSPH_PAIR_SPH_IVF_H

#include "pair.h"

namespace LAMMPS_NS {

class PairCapsphIVF : public Pair {
 public:
  PairCapsphIVF(class LAMMPS *);
  ~PairCapsphIVF() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void *extract(const char *, int &) override;

 protected:
  double **etastar;    // per type pair interfacial viscosity eta* (Pa s)
  double **L0;         // per type pair particle spacing: the force acts for r <= L0
  double **gamma;      // drag coefficient: 2 eta* (2D, per metre of depth), 2 eta* L0 (3D)
  int **active;
  int any_active;      // 0: every eta* is zero, the style costs nothing

  void allocate();
};

}    // namespace LAMMPS_NS

#endif

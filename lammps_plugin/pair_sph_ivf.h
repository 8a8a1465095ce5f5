/* capsph: pair_style sph/ivf - interfacial viscous force between liquid and solid
   particles (MODEL.md Eqs. 3.27-3.30): F_i = -(S / (L0/2)) eta* (v_i - v_j), r <= L0;
   or, with 'smooth', a smooth weight of reach f L0 normalised to one contact area per
   interfacial particle, optionally on the tangential part of v_i - v_j (Eq. 3.28). */
#ifndef CAPSPH_PAIR_SPH_IVF_H
#define CAPSPH_PAIR_SPH_IVF_H

#include "pair.h"

#include <string>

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
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 protected:
  double **etastar;    // per type pair interfacial viscosity eta* (Pa s)
  double **L0;         // per type pair particle spacing: the force acts for r <= L0
  double **gamma;      // drag coefficient: 2 eta* (2D, per metre of depth), 2 eta* L0 (3D)
  int **active;
  int any_active;      // 0: every eta* is zero, the style costs nothing
  double **reach;      // smooth mode: reach of the weight in units of L0 (0: Eq. 3.30's step)
  double **dcontact;   // smooth mode: the contact distance (L0) at which one contact is complete
  double **wref;       // smooth mode: the weight sum of the ideal contact (normalisation)
  int **tangential;    // 1: only the part of v_i - v_j perpendicular to r_ij (Eq. 3.28)
  int any_smooth;
  double *wsum;        // per atom (local + ghost): sum of the smooth weights to solids
  int nmax;

  int *solid;          // per type, from pair_style sph/tait: the liquid side of a pair is not solid

  void allocate();
  template <int SMOOTH> void eval();
  std::string options(int, int) const;

 public:
  static double ideal_contact_weight(double f, double d, int dim);
};

}    // namespace LAMMPS_NS

#endif

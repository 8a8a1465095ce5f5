/* capsph: pair_style sph/ipf - inter-particle force of Li et al. 2018
   (MODEL.md Eqs. 3.24-3.26): U(r) = alpha_ij [C We(r, h1) - D We(r, h2)], F = -dU/dr. */
#ifndef CAPSPH_PAIR_SPH_IPF_H
#define CAPSPH_PAIR_SPH_IPF_H

#include "pair.h"

#include "capsph_pair_table.h"

namespace LAMMPS_NS {

class PairCapsphIPF : public Pair {
 public:
  PairCapsphIPF(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void setup() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void *extract(const char *, int &) override;

 protected:
  CapsphTable::Table table;
  int p_on, p_alpha;     // per type pair: on, strength alpha (J): alpha1 liquid-liquid, alpha2 liquid-solid
  double h;              // SPH smoothing length, the unit of h1 and h2
  double C, D;           // Eq. 3.24 constants (dimensionless)
  double h1f, h2f;       // h1 / h, h2 / h
  double cut_global;     // 2 h2, or 2 max(h1, h2) when C != 0
  int warned;            // departure warnings printed once

  template <bool CORE> void eval();
};

}    // namespace LAMMPS_NS

#endif

/* capsph: pair_style sph/wall - repulsive boundary force after Monaghan & Kajtar 2009
   (MODEL.md, "Repulsive boundary force"), for liquid-solid pairs. */
#ifndef CAPSPH_PAIR_SPH_WALL_H
#define CAPSPH_PAIR_SPH_WALL_H

#include "pair.h"

#include "capsph_pair_table.h"

namespace LAMMPS_NS {

class PairCapsphWall : public Pair {
 public:
  PairCapsphWall(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;

 protected:
  CapsphTable::Table table;
  int p_on, p_K, p_beta, p_hw, p_pre;    // per type pair: on, K (m^2/s^2), beta_w, h_w (m), mu K/beta_w
  double K_default, beta_default, hw_default;    // from the pair_style line

  inline double energy_force(int, int, double, double &, bool) const;
  std::string row(int i, int j) const;
};

}    // namespace LAMMPS_NS

#endif

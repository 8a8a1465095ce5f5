/* capsph: pair_style sph/wall - repulsive boundary force after Monaghan & Kajtar 2009
   (MODEL.md, "Repulsive boundary force"), for liquid-solid pairs. */
#ifndef CAPSPH_PAIR_SPH_WALL_H
#define CAPSPH_PAIR_SPH_WALL_H

#include "pair.h"

namespace LAMMPS_NS {

class PairCapsphWall : public Pair {
 public:
  PairCapsphWall(class LAMMPS *);
  ~PairCapsphWall() override;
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
  double **K, **betaw, **hw;    // per type pair: K (m^2/s^2), beta_w, h_w (m)
  double **mu;                  // 2 m_i m_j / (m_i + m_j)
  int **active;
  double K_default, beta_default, hw_default;    // from the pair_style line

  void allocate();
  inline double energy_force(int, int, double, double &) const;
};

}    // namespace LAMMPS_NS

#endif

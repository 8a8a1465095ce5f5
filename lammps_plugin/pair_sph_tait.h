/* capsph: pair_style sph/tait - weakly compressible SPH liquid (MODEL.md Eqs. 3.15-3.19, 6.1).
   Continuity density rate into drho, Tait EOS (exponent 7) with an optional density
   floor, symmetric pressure force and Monaghan artificial viscosity.  Solid types may
   join the sums with a boundary pressure; the XSPH sum (Eq. 3.20) is computed here on
   request of fix sph/xsph. */
#ifndef CAPSPH_PAIR_SPH_TAIT_H
#define CAPSPH_PAIR_SPH_TAIT_H

#include "pair.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairCapsphTait : public Pair {
 public:
  PairCapsphTait(class LAMMPS *);
  ~PairCapsphTait() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  void *extract(const char *, int &) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // mirror: P_j := P_i in the momentum equation and the solid's share of the liquid's
  // continuity counted twice (energy-consistent); mirror/momentum: the mirror in the momentum
  // equation only (before 2026-12; it pumps energy into near-wall liquid, docs/tube.md)
  enum { BOUNDARY_MIRROR = 0, BOUNDARY_FIXED = 1, BOUNDARY_MIRROR_MOMENTUM = 2 };

 protected:
  int kernel;           // CapsphKernel::Kind
  double h;             // smoothing length
  double support;       // kernel support in units of h
  int floor_flag;       // Eq. 6.1: rho* = max(rho, rho0) in the EOS
  int boundary;         // pressure of solid neighbours: mirror (P_j = P_i) or fixed (own rho)
  int wall_floor;       // liquid-solid pairs: pressure floored at 0 (walls never pull)
  double delta;         // density diffusion (Molteni & Colagrossi 2009), liquid-liquid pairs
  int *solid;           // per type: 1 if solid (wall / substrate)
  int *typeset;         // per type: 1 once rho0 and c are given
  double *rho0, *soundspeed, *B;    // per type, B = c^2 rho0 / 7 (Eq. 3.16)
  double **alpha, **beta;           // per type pair, Eq. 3.18
  int **active;                     // per type pair: 0 for 'pair_coeff I J none'

  int xsph_flag;     // 1 if fix sph/xsph asked for the XSPH sum
  double **xsph;     // per atom: sum_j 2 m_j (v_j - v_i) W_ij / (rho_i + rho_j), Eq. 3.20
  double *pfac;      // per atom (local + ghost): P_i / rho_i^2
  int nmax;

  std::string solid_spec;                // type range given by the 'solid' keyword
  std::vector<int> solid_types_restart;  // solid types read from a restart file

  void allocate();
  void apply_solid_spec();
  void grow_arrays();
  void set_type(int, double, double);
  template <class K> void eval();
};

}    // namespace LAMMPS_NS

#endif

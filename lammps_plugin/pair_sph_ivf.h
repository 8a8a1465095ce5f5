/* capsph: pair_style sph/ivf - interfacial viscous force between liquid and solid
   particles (MODEL.md Eqs. 3.27-3.30): F_i = -(S / (L0/2)) eta* (v_i - v_j), r <= L0,
   or the smooth weight normalised to one contact per interfacial particle. */
#ifndef CAPSPH_PAIR_SPH_IVF_H
#define CAPSPH_PAIR_SPH_IVF_H

#include "pair.h"

#include "capsph_coupling.h"
#include "capsph_pair_table.h"

namespace LAMMPS_NS {

class PairCapsphIVF : public Pair, public CapsphIVF {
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

  // CapsphIVF
  double ivf_gamma_max(int type) const override;
  double ivf_L0(int itype, int jtype) const override;

 protected:
  CapsphTable::Table table;
  int p_on, p_L0, p_etastar, p_smooth, p_tang, p_gamma;   // p_gamma: the drag coefficient (init_one)
  int p_contact, p_sref;   // smooth: the contact distance (L0) and its weight sum s_ref (init_one)
  int any_active;    // 0: every eta* is zero, the style costs nothing
  int any_smooth;    // some pair has the smooth weight: a weight pass before the forces
  CapsphFluid *fluid;
  double *wsum;      // per atom (local + ghost): the liquid particles' weight sums s_i
  int nmax;
  std::string row(int i, int j) const;
  void weight_sums();
};

}    // namespace LAMMPS_NS

#endif

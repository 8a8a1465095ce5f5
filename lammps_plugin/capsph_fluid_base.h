/* capsph: the SPH fluid shared by pair_style sph/tait and sph/capillary.
   Settings (kernel, h, floor, solids, boundary pressure, delta-SPH, overlap check, L0),
   the per-type EOS coefficients, the per-atom P/rho^2 and XSPH sum, the one force loop
   (capsph_fluid_kernel.cpp: continuity, pressure, artificial viscosity, XSPH, delta-SPH,
   and, for sph/capillary, the IPF, IVF and wall force in the same pass) and the typed
   CapsphFluid interface other styles find it by.  sph/tait is this fluid with no IPF,
   IVF or wall coefficients; sph/capillary adds them (pair_sph_capillary.cpp). */
#ifndef CAPSPH_FLUID_BASE_H
#define CAPSPH_FLUID_BASE_H

#include "pair.h"

#include "capsph_coupling.h"
#include "capsph_pair_table.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

/* The coefficients of one ordered type pair (itype, jtype), flat, as the loop reads them.
   The pair kind (liquid-liquid, liquid-solid, ...) is data: multipliers and cutoffs, never
   a branch in the loop.  A cutoff of 0 switches a term off for the pair. */
struct CapsphPairCoeff {
  // SPH, Eqs. 3.15-3.20, 3.31
  double cut_sph_sq;           // (support h)^2, or 0
  double mi, mj;               // masses of itype, jtype
  double ac, beta;             // alpha cbar_ij and beta of Eq. 3.18
  double wii, wij, wji, wjj;   // pressure terms seen by the pair (boundary mirror / fixed):
  double pmin;                 //   Pi' = max(wii Pi + wij Pj + prest, pmin), Pj' likewise
  double prest;                // boundary rest: the wall's fixed P/rho^2 on both sides (else 0)
  double adami;                // boundary adami or follow (the wall-pressure pass): +1 i liquid and
                               //   j solid, -1 the reverse, 0 none
  double follow;               // boundary follow, a liquid-solid pair: 1 (the rest wall's potential at
                               //   the solid's current P/rho^2 goes into the pair energy), else 0
  double xsph;                 // 1 for liquid-liquid pairs (Eq. 3.20), else 0
  double dhc;                  // delta h cbar_ij for liquid-liquid pairs (delta-SPH), else 0
  double dsi, dsj;             // shares of j in i's and of i in j's continuity (2: the mirror's solid)
  // IPF, Eqs. 3.24-3.26 (alpha_ij; C, D, h1, h2 are global)
  double alpha_ipf;
  // IVF, Eqs. 3.27-3.30: F_i = -gamma w (v_i - v_j) [or its tangential part]
  double cut_ivf_sq;           // L0^2 (hard step), (f L0)^2 (smooth), or 0
  double gamma;                // S eta* / (L0/2)
  double inv_reach;            // 0: hard step; 1/(f L0): smooth weight
  double sref;                 // smooth: the contact's weight sum s_ref (capsph_model.h)
  double liq_i;                // smooth: 1 if i is the liquid side of the pair, 0 if j is
  double tangential;           // 1: the part of v_ij perpendicular to r_ij
  // wall force (Monaghan & Kajtar 2009)
  double wall_pre, inv_hw;     // mu K / beta_w, 1 / h_w (pre = 0: off)
  // liquid-solid core (Eq. 3.25's repulsive part from the skins): U = core_a We(r / h_c)
  double core_a, inv_hc;       // A (J), 1 / h_c (A = 0: off)
  double cut_contact;          // reach of the IVF, the wall force and the core (0 if none)
  int any;                     // the pair carries some term
  int solid_terms;             // the pair carries the IVF, the wall force or the core
};

class CapsphFluidBase : public Pair, public CapsphFluid {
 public:
  CapsphFluidBase(class LAMMPS *, const char *style);
  ~CapsphFluidBase() override;
  void compute(int, int) override;
  void init_style() override;
  void setup() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

  // CapsphFluid
  const char *fluid_style() const override { return cmd_ps.c_str(); }
  double fluid_h() const override { return h; }
  int fluid_kernel() const override { return kernel; }
  double fluid_support() const override { return support; }
  int fluid_floor() const override { return floor_mode; }
  bool fluid_has_eos(int type) const override;
  double fluid_rho0(int type) const override;
  double fluid_soundspeed(int type) const override;
  bool fluid_solid(int type) const override;
  double fluid_alpha(int itype, int jtype) const override;
  double fluid_spacing(int type) const override;
  double fluid_overlap() const override { return overlap_frac; }
  double **fluid_xsph() const override { return xsph_flag ? xsph : nullptr; }
  bool fluid_closest(tagint ids[2], double &r, double &limit) override;

  // mirror: P_j := P_i and the solid's share of the liquid's continuity counted twice
  // (energy-consistent); mirror/momentum: the mirror in the momentum equation alone (the
  // model before 2026-12, which pumps energy into near-wall liquid); fixed: the solid's own P;
  // rest: the liquid's rest pressure on both sides of the pair and the solid outside the
  // liquid's continuity (a pair potential: capsph_model.h rest_wall_energy); adami: the solid
  // carries its liquid neighbours' Shepard-averaged pressure (Adami, Hu & Adams 2012) and counts
  // once in the liquid's continuity (capsph_model.h adami_wall_pressure); follow: the rest wall
  // whose pressure, the solid's own density, relaxes over tau towards its liquid neighbours'
  // averaged pressure (capsph_model.h follow_wall_pressure); follow/type: the same with one
  // pressure per solid type, relaxed towards the average over all its liquid-solid pairs
  enum { BOUNDARY_MIRROR = 0, BOUNDARY_FIXED = 1, BOUNDARY_MIRROR_MOMENTUM = 2, BOUNDARY_REST = 3,
         BOUNDARY_ADAMI = 4, BOUNDARY_FOLLOW = 5, BOUNDARY_FOLLOW_TYPE = 6 };
  bool follows() const { return boundary == BOUNDARY_FOLLOW || boundary == BOUNDARY_FOLLOW_TYPE; }

 protected:
  std::string cmd_ps, cmd_pc;    // "pair_style sph/tait", "pair_coeff (sph/tait)"
  CapsphTable::Table table;
  int t_typeset, t_rho0, t_c;    // type fields
  int p_sph, p_alpha, p_beta;    // pair fields of the SPH term

  // settings
  int kernel;
  double h, support;
  int floor_mode, boundary, wall_floor;
  double delta;                  // delta-SPH coefficient (0: off)
  double rest_P, rest_rho;       // boundary rest: the wall's pressure and density
  double adami_g[3];             // boundary adami: the body acceleration of its hydrostatic term
  double follow_tau;             // boundary follow: the relaxation time of the solids' pressure (s)
  double follow_dry;             // boundary follow: the pressure a solid relaxes to without liquid (Pa)
  double overlap_frac;           // setup check: pairs closer than this x L0
  int overlap_warn;              // 1: a warning instead of an error
  double L0_user;                // the spacing, if given (else (m/rho0)^(1/d) per type)
  std::vector<int> solid;        // per type
  std::string solid_spec;
  std::vector<int> solid_types_restart;
  int warned;

  // IPF globals (sph/capillary; sph/tait leaves them off)
  double ipf_C, ipf_D, ipf_h1f, ipf_h2f;

  // per atom
  int xsph_flag;
  double **xsph;
  double *pfac;
  double *ivf_wsum;              // smooth IVF: the liquid particles' weight sums s_i
  int any_smooth_ivf;            // some pair has the smooth IVF (a weight pass before the loop)
  double **adami_acc;            // boundary adami: per solid, sum P_f W, g.r rho_f W, W, rho0_f W, B_f W
  int any_adami;                 // some pair has boundary adami (a wall-pressure pass before the loop)
  int comm_stage;                // what the pair's communication carries: 0 XSPH sums, 1 s_i,
                                 // 2 the Adami sums (reverse) and P/rho^2 (forward)
  int nmax;

  // the loop's flat table and the neighbour list sorted by j type (per i: runs of one jtype)
  std::vector<CapsphPairCoeff> pc;    // [itype * (ntypes+1) + jtype]
  int pc_dirty;
  std::vector<int> jsorted, seg, segstart;    // seg: (jtype, begin, near, far, end); segstart per ii
  int sorted_inum;
  int flat;                      // 2D, every atom of a type at one z: the vector loops drop z
  int offplane;                  // flat, but two types with terms at different z

  // settings: <kernel> <h> [fluid keywords] [style keywords]; settings_extra() parses the
  // keywords of the style (returns the number of words used, 0 if not its keyword)
  void settings_fluid(int narg, char **arg);
  virtual int settings_extra(int, char **, int) { return 0; }
  // 'rho0 c alpha [beta b]' from arg[iarg]; returns the number of words used
  int coeff_sph(int narg, char **arg, int iarg, double v[4]);
  void set_sph(int i, int j, const double v[4]);
  void set_type(int i, double rho0_one, double c_one);
  // init_one's SPH part: mirror the coefficients, return the SPH cutoff of the pair
  double init_one_fluid(int i, int j);
  // the IPF, IVF and wall coefficients of a pair, for the flat table (sph/capillary)
  virtual void pair_terms(int, int, CapsphPairCoeff &) {}
  virtual void write_restart_extra(FILE *) {}
  virtual void read_restart_extra(FILE *) {}

  void allocate();
  void apply_solid_spec();
  void grow_arrays();
  void build_pair_table();
  void sort_list();
  void check_overlaps();
  void check_spacing();
  template <class K> void eval_kernel(int tally);
  template <class K, int DIM, int IPF, bool DELTA, bool SOLID> void eval_fast(int ii_begin, int ii_end);
  template <class K, int IPF> void eval_tally();
  template <class K, int IPF> double energy_pass();
  void ivf_weight_pass();
  template <class K> void adami_pass();
  void adami_wall_pressures();
  void follow_wall_update(int i, const double *acc);
  void follow_type_sums(std::vector<double> &sums);
};

}    // namespace LAMMPS_NS

#endif

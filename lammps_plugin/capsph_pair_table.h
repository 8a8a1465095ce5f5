/* capsph: the per-type and per-type-pair coefficients of a pair style, written once.
   Every capsph pair style declares its coefficient fields by name and leaves to this
   helper: allocating them with LAMMPS's setflag and cutsq, the I,J loop of pair_coeff,
   the init_one mirroring (J,I := I,J), the binary restart record, the data-file loops
   and extract("capsph/<name>").  The pair fields are LAMMPS 2D arrays ([i][j], the rows
   contiguous, so field[0][i*(ntypes+1)+j] is the flat form); fix adapt can change them
   through extract().  The styles' inner loops read flat tables built from them in
   init_one / init_style. */
#ifndef CAPSPH_PAIR_TABLE_H
#define CAPSPH_PAIR_TABLE_H

#include "capsph_util.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "pair.h"
#include "pointers.h"
#include "utils.h"

#include <cstdio>
#include <string>
#include <vector>

namespace CapsphTable {

class Table : protected LAMMPS_NS::Pointers {
 public:
  Table(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Pair *owner) : Pointers(lmp), pair(owner), n(0) {}
  ~Table() override { destroy(); }

  // declare the fields (before the first allocate()); returns their index
  int add_pair(const std::string &name)
  {
    pair_names.push_back(name);
    pair_fields.push_back(nullptr);
    return (int) pair_names.size() - 1;
  }
  int add_type(const std::string &name)
  {
    type_names.push_back(name);
    type_fields.push_back(nullptr);
    return (int) type_names.size() - 1;
  }

  // setflag, cutsq and every field, for the current number of types, zeroed
  void allocate()
  {
    destroy();
    n = atom->ntypes;
    pair->allocated = 1;
    memory->create(pair->setflag, n + 1, n + 1, "pair:setflag");
    memory->create(pair->cutsq, n + 1, n + 1, "pair:cutsq");
    for (auto &f : pair_fields) memory->create(f, n + 1, n + 1, "pair:capsph_coeff");
    for (auto &f : type_fields) memory->create(f, n + 1, "pair:capsph_type");
    for (int i = 0; i <= n; i++) {
      for (auto &f : type_fields) f[i] = 0.0;
      for (int j = 0; j <= n; j++) {
        pair->setflag[i][j] = 0;
        pair->cutsq[i][j] = 0.0;
        for (auto &f : pair_fields) f[i][j] = 0.0;
      }
    }
  }

  void destroy()
  {
    if (!pair->allocated || n == 0) return;
    memory->destroy(pair->setflag);
    memory->destroy(pair->cutsq);
    for (auto &f : pair_fields) memory->destroy(f);
    for (auto &f : type_fields) memory->destroy(f);
    pair->allocated = 0;
    n = 0;
  }

  int ntypes() const { return n; }
  double **p(int k) const { return pair_fields[k]; }
  double *t(int k) const { return type_fields[k]; }
  double &operator()(int k, int i, int j) const { return pair_fields[k][i][j]; }

  /* the I <= J pairs of a pair_coeff line (LAMMPS's asterisk ranges), fn(i, j) for each,
     setflag set; an error naming the command when no pair results */
  template <class F> void for_pairs(const char *argi, const char *argj, const std::string &cmd, F fn)
  {
    if (!pair->allocated) allocate();
    int ilo, ihi, jlo, jhi;
    LAMMPS_NS::utils::bounds(FLERR, argi, 1, n, ilo, ihi, error);
    LAMMPS_NS::utils::bounds(FLERR, argj, 1, n, jlo, jhi, error);
    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = (jlo > i ? jlo : i); j <= jhi; j++) {
        fn(i, j);
        pair->setflag[i][j] = 1;
        count++;
      }
    if (count == 0) error->all(FLERR, "Incorrect args for {}: no type pair I <= J in '{} {}'", cmd, argi, argj);
  }

  // init_one: the J,I entry of every pair field takes the I,J value
  void mirror(int i, int j) const
  {
    for (auto &f : pair_fields) f[j][i] = f[i][j];
  }

  /* restart record: the type fields, then for every I <= J its setflag and, if set, its
     pair fields.  read_restart() allocates first (the number of types is known). */
  void write_restart(FILE *fp) const
  {
    for (auto &f : type_fields) CapsphUtil::write_values(fp, f + 1, n);
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) {
        fwrite(&pair->setflag[i][j], sizeof(int), 1, fp);
        if (!pair->setflag[i][j]) continue;
        for (auto &f : pair_fields) fwrite(&f[i][j], sizeof(double), 1, fp);
      }
  }

  void read_restart(FILE *fp)
  {
    allocate();
    const int me = comm->me;
    for (auto &f : type_fields) CapsphUtil::read_values(fp, f + 1, n, me, world, error);
    std::vector<double> v(pair_fields.size());
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) {
        CapsphUtil::read_values(fp, &pair->setflag[i][j], 1, me, world, error);
        if (!pair->setflag[i][j] || v.empty()) continue;
        CapsphUtil::read_values(fp, v.data(), (int) v.size(), me, world, error);
        for (size_t k = 0; k < v.size(); k++) pair_fields[k][i][j] = v[k];
      }
  }

  /* data files: "i <row(i, i)>" for every type (Pair Coeffs), "i j <row(i, j)>" for every set
     I <= J (PairIJ Coeffs); row returns the coefficients as text */
  template <class F> void write_data(FILE *fp, F row) const
  {
    for (int i = 1; i <= n; i++) fprintf(fp, "%d %s\n", i, row(i, i).c_str());
  }
  template <class F> void write_data_all(FILE *fp, F row) const
  {
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++)
        if (pair->setflag[i][j]) fprintf(fp, "%d %d %s\n", i, j, row(i, j).c_str());
  }

  // extract("capsph/<name>"): a pair field (dim 2) or a type field (dim 1)
  void *extract(const char *str, int &dim) const
  {
    const std::string s(str);
    if (s.compare(0, 7, "capsph/") != 0) return nullptr;
    const std::string name = s.substr(7);
    for (size_t k = 0; k < pair_names.size(); k++)
      if (pair_names[k] == name) {
        dim = 2;
        return (void *) pair_fields[k];
      }
    for (size_t k = 0; k < type_names.size(); k++)
      if (type_names[k] == name) {
        dim = 1;
        return (void *) type_fields[k];
      }
    return nullptr;
  }

 private:
  LAMMPS_NS::Pair *pair;
  int n;
  std::vector<std::string> pair_names, type_names;
  std::vector<double **> pair_fields;
  std::vector<double *> type_fields;
};

}    // namespace CapsphTable

#endif

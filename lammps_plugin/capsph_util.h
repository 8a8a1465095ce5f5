/* capsph: small helpers the styles share (argument parsing, restart I/O).
   Styles never include each other; what they share lives in the capsph_*.h headers. */
#ifndef CAPSPH_UTIL_H
#define CAPSPH_UTIL_H

#include "error.h"
#include "utils.h"

#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <mpi.h>
#include <string>

namespace CapsphUtil {

// yes/no/on/off/true/false/1/0, or an error naming the command and keyword
inline bool parse_bool(const char *file, int line, const std::string &cmd, const std::string &key,
                       const char *value, LAMMPS_NS::Error *error)
{
  const std::string v(value);
  if (v == "yes" || v == "on" || v == "true" || v == "1") return true;
  if (v == "no" || v == "off" || v == "false" || v == "0") return false;
  error->all(file, line, "{}: keyword '{}' expects yes or no, got '{}'", cmd, key, v);
  return false;
}

// a non-negative number, or an error naming the command and the quantity
inline double nonneg(const char *file, int line, const std::string &cmd, const std::string &what,
                     const char *value, LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Error *error)
{
  double x = LAMMPS_NS::utils::numeric(file, line, value, false, lmp);
  if (!(x >= 0.0)) error->all(file, line, "{}: {} must be >= 0, got {}", cmd, what, value);
  return x;
}

// a strictly positive number, or an error naming the command and the quantity
inline double positive(const char *file, int line, const std::string &cmd, const std::string &what,
                       const char *value, LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Error *error)
{
  double x = LAMMPS_NS::utils::numeric(file, line, value, false, lmp);
  if (!(x > 0.0)) error->all(file, line, "{}: {} must be > 0, got {}", cmd, what, value);
  return x;
}

// restart I/O: proc 0 writes / reads n values, everybody receives them
inline void write_values(FILE *fp, const double *x, int n) { fwrite(x, sizeof(double), n, fp); }
inline void write_values(FILE *fp, const int *x, int n) { fwrite(x, sizeof(int), n, fp); }

inline void read_values(FILE *fp, double *x, int n, int me, MPI_Comm world, LAMMPS_NS::Error *error)
{
  if (me == 0) LAMMPS_NS::utils::sfread(FLERR, x, sizeof(double), n, fp, nullptr, error);
  MPI_Bcast(x, n, MPI_DOUBLE, 0, world);
}
inline void read_values(FILE *fp, int *x, int n, int me, MPI_Comm world, LAMMPS_NS::Error *error)
{
  if (me == 0) LAMMPS_NS::utils::sfread(FLERR, x, sizeof(int), n, fp, nullptr, error);
  MPI_Bcast(x, n, MPI_INT, 0, world);
}

// a restart record of named settings, in the order listed: write_settings(fp, {a, b}) and
// read_settings(fp, {&a, &b}, ...) (rank 0 reads, every rank gets the values)
inline void write_settings(FILE *fp, std::initializer_list<double> values)
{
  for (double v : values) write_values(fp, &v, 1);
}
inline void read_settings(FILE *fp, std::initializer_list<double *> targets, int me, MPI_Comm world,
                          LAMMPS_NS::Error *error)
{
  for (double *t : targets) read_values(fp, t, 1, me, world, error);
}

}    // namespace CapsphUtil

#endif

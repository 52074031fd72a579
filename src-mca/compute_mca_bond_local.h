/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mca/bond/local,ComputeMCABondLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_MCA_BOND_LOCAL_H
#define LMP_COMPUTE_MCA_BOND_LOCAL_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// one row per pair of automata that is bonded, broken (a crack) or in contact, each pair once
// over all ranks; columns chosen from id1 id2 state r r0 strain fn ft
// (doc/compute_mca_bond_local.rst)
class ComputeMCABondLocal : public Compute {
 public:
  ComputeMCABondLocal(class LAMMPS *, int, char **);
  ~ComputeMCABondLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

  // the state column
  enum RowState { ROW_BONDED = 1, ROW_BROKEN = 2, ROW_CONTACT = 3 };

 private:
  enum Value { ID1, ID2, STATE, DISTANCE, R0, STRAIN, FORCE_NORMAL, FORCE_SHEAR };
  std::vector<int> columns;    // Value of each column
  int nmax_rows = 0;
  double *vector = nullptr;
  double **array = nullptr;
  class PairMCA *pair = nullptr;

  int count_or_fill(bool fill);
  void grow(int rows);
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mca/atom,ComputeMCAAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_MCA_ATOM_H
#define LMP_COMPUTE_MCA_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// per-automaton: 1 bonds now, 2 bonds at creation, 3 damage = 1 - now/created,
//                4 mean volume strain xi, 5 pressure P = -chi xi
class ComputeMCAAtom : public Compute {
 public:
  ComputeMCAAtom(class LAMMPS *, int, char **);
  ~ComputeMCAAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **values;
};

}    // namespace LAMMPS_NS

#endif
#endif

/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(mca/fragment/atom,ComputeMCAFragmentAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_MCA_FRAGMENT_ATOM_H
#define LMP_COMPUTE_MCA_FRAGMENT_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// per automaton of the group: the smallest atom ID of its fragment, the connected component of
// intact MCA bonds between automata of the group (0 outside the group); global scalar: the
// number of fragments (single automata included)
class ComputeMCAFragmentAtom : public Compute {
 public:
  ComputeMCAFragmentAtom(class LAMMPS *, int, char **);
  ~ComputeMCAFragmentAtom() override;
  void init() override;
  void compute_peratom() override;
  double compute_scalar() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

 private:
  int nmax = 0;
  double *fragment = nullptr;    // per owned and ghost automaton
  bool sweep_bonds();
};

}    // namespace LAMMPS_NS

#endif
#endif

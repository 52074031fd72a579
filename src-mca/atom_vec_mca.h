/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_ATOM_VEC_MCA_H
#define LMP_ATOM_VEC_MCA_H

#include "atom_vec_sphere.h"

namespace LAMMPS_NS {

// atom_style mca: atom_style sphere + a per-automaton list of MCA bond entries.
// Each bond i-j is stored twice, once in the list of i and once in the list of j.
// Per entry: partner tag, state flag, undeformed distance r0, shear-angle history gamma (3).
class AtomVecMCA : public AtomVecSphere {
 public:
  // bits of an entry's state; an entry with none of them set is free
  enum EntryState {
    BONDED = 1,        // the pair is bonded (continuous medium)
    CONTACT = 2,       // unbonded pair in contact; gamma holds its tangential history
    WAS_BONDED = 4,    // the pair was bonded once (kept after a break: damage counts it)
    STATE_BITS = 7,    // all persistent bits
    SEEN = 8           // scratch bit of pair_style mca within one force evaluation
  };
  static constexpr int DEFAULT_MAXBOND = 32;
  static constexpr int MAX_MAXBOND = 512;

  AtomVecMCA(class LAMMPS *);
  ~AtomVecMCA() override;

  void process_args(int, char **) override;
  void grow_pointers() override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;

  // append a bond entry to local atom i; returns the entry index, or -1 when the list is full
  int add_bond(int i, tagint partner, int state, double r0, const double *gamma);
  // index of the entry of local atom i for partner, or -1
  int find_bond(int i, tagint partner) const;
  // drop the free entries (state 0) of local atom i, keeping the order of the others
  void compact(int i);
  int maxbond() const { return bond_capacity; }

  // per-atom: number of entries; per-entry arrays, row = local atom, column = entry
  int *nbond;
  tagint **partner;
  int **state;
  double **r0;
  double **gamma_x, **gamma_y, **gamma_z;

 private:
  int bond_capacity;    // columns of the per-entry arrays (atom_style mca maxbond N)
  void register_peratom();
  void unregister_peratom();
};

}    // namespace LAMMPS_NS

#endif

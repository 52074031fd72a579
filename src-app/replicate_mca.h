/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_REPLICATE_MCA_H
#define LMP_REPLICATE_MCA_H

#include "command.h"

#include <vector>

namespace LAMMPS_NS {

// replicate, as registered by lammps-mca.  Other atom styles go to LAMMPS's replicate; with
// atom_style mca (which LAMMPS's replicate cannot create) the automata are copied here:
// every copy keeps its bond lists, and a bond that crossed a periodic boundary of the old box
// goes to the partner's copy in the neighbouring cell, so the replicated body is one
// continuous bonded medium (orthogonal boxes)
class ReplicateMCA : public Command {
 public:
  ReplicateMCA(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  int nrep[3] = {1, 1, 1};
  // per local atom i and entry m (offset[i] + m): how many old boxes the partner's copy lies
  // beyond the automaton's own copy, along x, y, z
  std::vector<int> entry_offset;
  std::vector<int> partner_cell_shift;
  void parse(int, char **);
  void find_partner_shifts();
  static int answer_positions(int, char *, int &, int *&, char *&, void *);
  void copy_automata(tagint maxtag);
  void grow_box_and_migrate();
};

}    // namespace LAMMPS_NS

#endif

/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(mca_bonds,MCABonds);
// clang-format on
#else

#ifndef LMP_MCA_BONDS_H
#define LMP_MCA_BONDS_H

#include "command.h"

namespace LAMMPS_NS {

// mca_bonds create GROUP1 GROUP2 tol T [r0 current|contact]
// mca_bonds break GROUP1 GROUP2
class MCABonds : public Command {
 public:
  MCABonds(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  class NeighList *build_full_list();
  void check_reach(double tol, int groupbits);
};

}    // namespace LAMMPS_NS

#endif
#endif

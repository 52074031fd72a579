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
  class AtomVecMCA *avec = nullptr;
  int bit1 = 0, bit2 = 0;    // group bits of GROUP1 and GROUP2
  double tol = -1.0;         // create: bonding tolerance
  bool r0_current = true;    // create: r0 = current distance (else the radius sum)
  class PairMCA *pair = nullptr;
  // create, r0 current: bonds (this rank, each side) whose automata overlap by more than the
  // bond's breaking elongation eps_max r0, and the largest overlap / (R_i + R_j)
  bigint noverlapping = 0;
  double max_overlap = 0.0;
  // relative slack of "touching" (R_i + R_j)(1 + tol): positions on a lattice differ from
  // exact touching by round-off, which must not decide whether a pair is bonded (tol 0)
  static constexpr double TOUCH_ROUNDOFF = 1.0e-10;

  void parse_create(int narg, char **arg);
  int create_entry(int i, int j);
  int break_entry(int i, int j);
  class NeighList *build_full_list();
  void check_reach(double tol, int groupbits);
  void warn_overlapping_bonds();
};

}    // namespace LAMMPS_NS

#endif
#endif

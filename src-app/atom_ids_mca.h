/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifndef LMP_ATOM_IDS_MCA_H
#define LMP_ATOM_IDS_MCA_H

#include "command.h"

namespace LAMMPS_NS {

// delete_atoms and reset_atom_ids (2025: reset_atoms id), as registered by lammps-mca: LAMMPS's
// own command, and with atom_style mca the bond lists made to follow it - entries of deleted
// partners removed, partners renamed to their new IDs (AtomVecMCA::rename_partners)
class DeleteAtomsMCA : public Command {
 public:
  DeleteAtomsMCA(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

class ResetAtomIDsMCA : public Command {
 public:
  ResetAtomIDsMCA(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif

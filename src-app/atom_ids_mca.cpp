/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   delete_atoms and reset_atom_ids front ends for atom_style mca (see atom_ids_mca.h)
------------------------------------------------------------------------- */

#include "atom_ids_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "delete_atoms.h"
#include "mca_compat.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {

// LAMMPS's command, run between remember_ids() and rename_partners() with atom_style mca
template <typename LammpsCommand>
void run_renaming(LAMMPS *lmp, const char *name, int narg, char **arg)
{
  auto *avec = dynamic_cast<AtomVecMCA *>(lmp->atom->avec);
  if (avec) avec->remember_ids();
  LammpsCommand(lmp).command(narg, arg);
  if (!avec) return;
  const bigint removed = avec->rename_partners();
  if (lmp->comm->me == 0 && removed)
    utils::logmesg(lmp, "{}: removed {} MCA bond entries of deleted partners\n", name, removed);
}

}    // namespace

/* ---------------------------------------------------------------------- */

void DeleteAtomsMCA::command(int narg, char **arg)
{
  run_renaming<DeleteAtoms>(lmp, "delete_atoms", narg, arg);
}

/* ---------------------------------------------------------------------- */

void ResetAtomIDsMCA::command(int narg, char **arg)
{
  run_renaming<MCACompat::ResetAtomIDs>(lmp, "reset_atom_ids", narg, arg);
}

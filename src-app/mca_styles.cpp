/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#include "mca_styles.h"

#include "atom.h"
#include "atom_ids_mca.h"
#include "atom_vec_mca.h"
#include "compute_mca_atom.h"
#include "compute_mca_bond_local.h"
#include "compute_mca_fragment_atom.h"
#include "force.h"
#include "fix_lbe_d3q19.h"
#include "fix_mca_bonds.h"
#include "fix_mca_mesh.h"
#include "input.h"
#include "mca_compat.h"
#include "lammps.h"
#include "mca_bonds.h"
#include "modify.h"
#include "pair_mca.h"
#include "read_data_mca.h"
#include "replicate_mca.h"

using namespace LAMMPS_NS;

namespace {
template <typename T> AtomVec *make_avec(LAMMPS *lmp)
{
  return new T(lmp);
}
template <typename T> Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <typename T> Command *make_command(LAMMPS *lmp)
{
  return new T(lmp);
}
template <typename T> Pair *make_pair(LAMMPS *lmp)
{
  return new T(lmp);
}
template <typename T> Compute *make_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

// kind, name, info, then exactly one creator per entry
// clang-format off
const MCAStyles::Entry style_table[] = {
    {"atom", "mca", "MCA automata: sphere fields + bond lists",
     &make_avec<AtomVecMCA>, nullptr, nullptr, nullptr, nullptr},
    {"pair", "mca", "Movable Cellular Automata interaction",
     nullptr, nullptr, nullptr, &make_pair<PairMCA>, nullptr},
    {"fix", "mca/bonds", "data-file I/O of the MCA bond lists",
     nullptr, &make_fix<FixMCABonds>, nullptr, nullptr, nullptr},
    {"fix", "mca/mesh", "STL tool with the MCA contact law",
     nullptr, &make_fix<FixMCAMesh>, nullptr, nullptr, nullptr},
    {"fix", "lbe_d3q19", "D3Q19 lattice Boltzmann fluid",
     nullptr, &make_fix<FixLbeD3Q19>, nullptr, nullptr, nullptr},
    {"compute", "mca/atom", "bonds, damage, volume strain per automaton",
     nullptr, nullptr, nullptr, nullptr, &make_compute<ComputeMCAAtom>},
    {"compute", "mca/bond/local", "bonds, cracks and contacts as local rows (dump local)",
     nullptr, nullptr, nullptr, nullptr, &make_compute<ComputeMCABondLocal>},
    {"compute", "mca/fragment/atom", "fragment ID per automaton (components of intact bonds)",
     nullptr, nullptr, nullptr, nullptr, &make_compute<ComputeMCAFragmentAtom>},
    {"command", "mca_bonds", "create or break MCA bonds",
     nullptr, nullptr, &make_command<MCABonds>, nullptr, nullptr},
    {"command", "read_data", "read_data checked for atom_style mca",
     nullptr, nullptr, &make_command<ReadDataMCA>, nullptr, nullptr},
    {"command", "delete_atoms", "delete_atoms keeping the MCA bond lists",
     nullptr, nullptr, &make_command<DeleteAtomsMCA>, nullptr, nullptr},
    {"command", MCACompat::reset_atom_ids_command, "reset_atom_ids keeping the MCA bond lists",
     nullptr, nullptr, &make_command<ResetAtomIDsMCA>, nullptr, nullptr},
    {"command", "replicate", "replicate, also for atom_style mca (bonds across cells)",
     nullptr, nullptr, &make_command<ReplicateMCA>, nullptr, nullptr},
    {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr}};
// clang-format on
}    // namespace

const MCAStyles::Entry *MCAStyles::entries()
{
  return style_table;
}

/* ---------------------------------------------------------------------- */

void MCAStyles::register_all(LAMMPS *lmp)
{
  for (const Entry *e = style_table; e->name; e++) {
    if (e->avec_creator && lmp->atom) (*lmp->atom->avec_map)[e->name] = e->avec_creator;
    if (e->fix_creator && lmp->modify) (*lmp->modify->fix_map)[e->name] = e->fix_creator;
    if (e->pair_creator && lmp->force) (*lmp->force->pair_map)[e->name] = e->pair_creator;
    if (e->compute_creator && lmp->modify)
      (*lmp->modify->compute_map)[e->name] = e->compute_creator;
    if (e->command_creator && lmp->input) (*lmp->input->command_map)[e->name] = e->command_creator;
  }
}

/* ---------------------------------------------------------------------- */

bool MCAStyles::registered(LAMMPS *lmp)
{
  return lmp->atom && lmp->atom->avec_map->count("mca") && lmp->modify &&
         lmp->modify->fix_map->count("mca/bonds");
}

/* ----------------------------------------------------------------------
   C entry point for other front ends (Python's ctypes: the lammps_mca module): registers the
   styles in the LAMMPS instance of a library handle (lammps_open's, lammps.lammps().lmp), again
   after `clear`.  Returns 1 if they were registered now, 0 if they already were.
------------------------------------------------------------------------- */

extern "C" __attribute__((visibility("default"))) int lammps_mca_register(void *handle)
{
  auto *lmp = static_cast<LAMMPS *>(handle);
  if (MCAStyles::registered(lmp)) return 0;
  MCAStyles::register_all(lmp);
  return 1;
}

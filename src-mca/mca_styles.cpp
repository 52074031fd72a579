/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#include "mca_styles.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "fix_mca_bonds.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "read_data_mca.h"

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

const MCAStyles::Entry style_table[] = {{"atom", "mca", "MCA automata: sphere fields + bond lists",
                                         &make_avec<AtomVecMCA>, nullptr, nullptr},
                                        {"fix", "mca/bonds", "data-file I/O of the MCA bond lists",
                                         nullptr, &make_fix<FixMCABonds>, nullptr},
                                        {"command", "read_data",
                                         "read_data checked for atom_style mca", nullptr, nullptr,
                                         &make_command<ReadDataMCA>},
                                        {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr}};
} // namespace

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
    if (e->command_creator && lmp->input) (*lmp->input->command_map)[e->name] = e->command_creator;
  }
}

/* ---------------------------------------------------------------------- */

bool MCAStyles::registered(LAMMPS *lmp)
{
  return lmp->atom && lmp->atom->avec_map->count("mca") && lmp->modify &&
         lmp->modify->fix_map->count("mca/bonds");
}

/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   atom_style mca: the fields of atom_style sphere plus each automaton's list of
   MCA bond entries.  All per-entry arrays are registered with Atom::peratom as
   variable-length ("vary") arrays whose length per atom is mca_nbond, so the
   generic AtomVec machinery moves them with their atoms (exchange), writes and
   reads them in binary restart files and copies them when atoms are sorted.
------------------------------------------------------------------------- */

#include "atom_vec_mca.h"

#include "domain.h"
#include "error.h"
#include "fix_mca_bonds.h"
#include "modify.h"
#include "mca_compat.h"
#include "memory.h"
#include "utils.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;

// names of our Atom::peratom entries, in the order they are packed (count first)
#define MCA_FIELDS "mca_nbond mca_partner mca_state mca_r0 mca_gamma_x mca_gamma_y mca_gamma_z"

/* ---------------------------------------------------------------------- */

AtomVecMCA::AtomVecMCA(LAMMPS *lmp)
    : MCA_ATOMVEC_VIRTUAL_BASE(lmp) AtomVecSphere(lmp), nbond(nullptr), partner(nullptr),
      state(nullptr), r0(nullptr), gamma_x(nullptr), gamma_y(nullptr), gamma_z(nullptr),
      bond_capacity(DEFAULT_MAXBOND)
{
  register_peratom();

  // sphere's fields first, unchanged, so sphere data files, fix nve/sphere, set diameter work
  fields_grow = MCACompat::field_list("radius rmass omega torque " MCA_FIELDS);
  fields_copy = MCACompat::field_list("radius rmass omega " MCA_FIELDS);
  fields_exchange = MCACompat::field_list("radius rmass omega " MCA_FIELDS);
  fields_restart = MCACompat::field_list("radius rmass omega " MCA_FIELDS);
  fields_create = MCACompat::field_list("radius rmass omega mca_nbond");
}

/* ---------------------------------------------------------------------- */

AtomVecMCA::~AtomVecMCA()
{
  // AtomVec::~AtomVec() frees the arrays; drop our entries from Atom::peratom so that a
  // later atom style never finds addresses inside this deleted object
  unregister_peratom();
}

/* ----------------------------------------------------------------------
   add our per-atom arrays to the master list Atom::peratom
------------------------------------------------------------------------- */

void AtomVecMCA::register_peratom()
{
  const int tagtype = MCACompat::tagint_datatype;
  atom->add_peratom("mca_nbond", &nbond, Atom::INT, 0);
  atom->add_peratom_vary("mca_partner", &partner, tagtype, &bond_capacity, &nbond, 0);
  atom->add_peratom_vary("mca_state", &state, Atom::INT, &bond_capacity, &nbond, 0);
  atom->add_peratom_vary("mca_r0", &r0, Atom::DOUBLE, &bond_capacity, &nbond, 0);
  atom->add_peratom_vary("mca_gamma_x", &gamma_x, Atom::DOUBLE, &bond_capacity, &nbond, 0);
  atom->add_peratom_vary("mca_gamma_y", &gamma_y, Atom::DOUBLE, &bond_capacity, &nbond, 0);
  atom->add_peratom_vary("mca_gamma_z", &gamma_z, Atom::DOUBLE, &bond_capacity, &nbond, 0);
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::unregister_peratom()
{
  const void *ours[] = {&nbond, &partner, &state, &r0, &gamma_x, &gamma_y, &gamma_z};
  MCACompat::remove_peratom_if(atom, [&](const void *address) {
    for (const void *a : ours)
      if (a == address) return true;
    return false;
  });
}

/* ----------------------------------------------------------------------
   atom_style mca [maxbond N]
------------------------------------------------------------------------- */

void AtomVecMCA::process_args(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "maxbond") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "atom_style mca: keyword maxbond needs a value");
      bond_capacity = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (bond_capacity < 1 || bond_capacity > MAX_MAXBOND)
        error->all(FLERR, "atom_style mca: maxbond must be between 1 and {}, got {}", MAX_MAXBOND,
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "atom_style mca: unknown keyword '{}' (allowed: maxbond)", arg[iarg]);
    }
  }

  // bonds name their partners by atom ID, so IDs and an atom map are required
  if (atom->tag_enable == 0)
    error->all(FLERR, "atom_style mca requires atom IDs (atom_modify id yes)");
  atom->map_style = Atom::MAP_YES;

  // Comm sizes its exchange buffers from this: one atom with a full bond list
  // (length + x,v,tag,type,mask,image + radius,rmass,omega + nbond + 6 per entry)
  maxexchange = 1 + 10 + 5 + 1 + 6 * bond_capacity;

  AtomVecSphere::process_args(0, nullptr);    // static radii; calls setup_fields()

  // write_data/read_data of the bond lists go through fix mca/bonds: make sure one exists,
  // so that write_data never silently drops the bonds.  read_data can only hand sections to
  // fixes that exist before it creates the box; LAMMPS exempts fix property/atom by name from
  // its "fix before box" rule, we lift the rule for this one fix (it does not touch Domain).
  if (!MCACompat::first_fix_by_style(lmp, "^mca/bonds$")) {
    const int box_exist = domain->box_exist;
    domain->box_exist = 1;
    modify->add_fix(std::string(FixMCABonds::DEFAULT_ID) + " all mca/bonds");
    domain->box_exist = box_exist;
  }
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::grow_pointers()
{
  AtomVecSphere::grow_pointers();    // our arrays are registered by address: nothing to copy
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::create_atom_post(int ilocal)
{
  AtomVecSphere::create_atom_post(ilocal);
  nbond[ilocal] = 0;
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::data_atom_post(int ilocal)
{
  AtomVecSphere::data_atom_post(ilocal);
  nbond[ilocal] = 0;
}

/* ---------------------------------------------------------------------- */

int AtomVecMCA::add_bond(int i, tagint partner_tag, int bond_state, double bond_r0,
                         const double *bond_gamma)
{
  const int m = nbond[i];
  if (m >= bond_capacity) return -1;
  partner[i][m] = partner_tag;
  state[i][m] = bond_state;
  r0[i][m] = bond_r0;
  gamma_x[i][m] = bond_gamma ? bond_gamma[0] : 0.0;
  gamma_y[i][m] = bond_gamma ? bond_gamma[1] : 0.0;
  gamma_z[i][m] = bond_gamma ? bond_gamma[2] : 0.0;
  nbond[i] = m + 1;
  return m;
}

/* ---------------------------------------------------------------------- */

int AtomVecMCA::find_bond(int i, tagint partner_tag) const
{
  for (int m = 0; m < nbond[i]; m++)
    if (partner[i][m] == partner_tag) return m;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::compact(int i)
{
  int kept = 0;
  for (int m = 0; m < nbond[i]; m++) {
    if ((state[i][m] & STATE_BITS) == 0) continue;
    if (kept != m) {
      partner[i][kept] = partner[i][m];
      state[i][kept] = state[i][m];
      r0[i][kept] = r0[i][m];
      gamma_x[i][kept] = gamma_x[i][m];
      gamma_y[i][kept] = gamma_y[i][m];
      gamma_z[i][kept] = gamma_z[i][m];
    }
    kept++;
  }
  nbond[i] = kept;
}

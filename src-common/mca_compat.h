/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   The one place where differences between supported LAMMPS versions live.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_COMPAT_H
#define LMP_MCA_COMPAT_H

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "fix.h"
#include "modify.h"
#include "lammps.h"
#include "lmptype.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "utils.h"

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

// MCA_LAMMPS_VERSION (YYYYMMDD) is set by CMakeLists.txt from the header tree's version.h.
#ifndef MCA_LAMMPS_VERSION
#error "MCA_LAMMPS_VERSION must be defined by the build (see CMakeLists.txt)"
#endif
#if !((MCA_LAMMPS_VERSION >= 20210929 && MCA_LAMMPS_VERSION < 20220000) ||                         \
      MCA_LAMMPS_VERSION == 20250204)
#error "lammps-mca supports LAMMPS 29 Sep 2021 (Debian 12) and 4 Feb 2025 (Debian 13) only"
#endif

// 1 with the LAMMPS 2022+ API (checked against 4 Feb 2025), 0 with 29 Sep 2021
#define MCA_LAMMPS_NEW_API (MCA_LAMMPS_VERSION >= 20220000)

#if MCA_LAMMPS_NEW_API
#include "reset_atoms_id.h"
#else
#include "reset_atom_ids.h"
#endif

// AtomVecSphere derives from AtomVec *virtually* in 2025: a class derived from it must
// initialise AtomVec itself (": MCA_ATOMVEC_VIRTUAL_BASE(lmp) AtomVecSphere(lmp)");
// in 2021 AtomVec is an indirect, non-virtual base and must not be named there.
#if MCA_LAMMPS_NEW_API
#define MCA_ATOMVEC_VIRTUAL_BASE(lmp) AtomVec(lmp),
#else
#define MCA_ATOMVEC_VIRTUAL_BASE(lmp)
#endif

namespace LAMMPS_NS {
class Command;
class Compute;
class NeighList;
class Pair;

namespace MCACompat {

// Atom::peratom datatype code of a tagint (INT with -DLAMMPS_SMALLBIG, BIGINT with BIGBIG)
constexpr int tagint_datatype = std::is_same<tagint, int>::value ? Atom::INT : Atom::BIGINT;

// AtomVec field lists: "char *" in 2021, std::vector<std::string> in 2025
#if MCA_LAMMPS_NEW_API
inline std::vector<std::string> field_list(const char *names)
{
  return utils::split_words(names);
}
#else
inline char *field_list(const char *names)
{
  return const_cast<char *>(names);
}
#endif

// drop the Atom::peratom entries whose address satisfies mine(address)
// (2021: PerAtom *peratom + nperatom, name a new[]'ed char *; 2025: std::vector<PerAtom>)
template <typename Pred> void remove_peratom_if(Atom *atom, Pred mine)
{
#if MCA_LAMMPS_NEW_API
  auto &list = atom->peratom;
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const Atom::PerAtom &p) { return mine(p.address); }),
             list.end());
#else
  int kept = 0;
  for (int i = 0; i < atom->nperatom; i++) {
    if (mine(atom->peratom[i].address))
      delete[] atom->peratom[i].name;
    else
      atom->peratom[kept++] = atom->peratom[i];
  }
  atom->nperatom = kept;
#endif
}

// forward communication of a pair style's per-atom data
// (2021: Comm::forward_comm_pair(Pair *); 2025: overloaded Comm::forward_comm(Pair *, int size =
// 0))
inline void forward_comm_pair(Comm *comm, Pair *pair)
{
#if MCA_LAMMPS_NEW_API
  comm->forward_comm(pair);
#else
  comm->forward_comm_pair(pair);
#endif
}

// reverse communication of a fix's per-atom data (ghost contributions summed into owners)
// (2021: Comm::reverse_comm_fix(Fix *); 2025: overloaded Comm::reverse_comm(Fix *, int size = 0))
inline void reverse_comm_fix(Comm *comm, Fix *fix)
{
#if MCA_LAMMPS_NEW_API
  comm->reverse_comm(fix);
#else
  comm->reverse_comm_fix(fix);
#endif
}

// forward communication of a fix's per-atom data (owners to ghost copies)
// (2021: Comm::forward_comm_fix(Fix *); 2025: overloaded Comm::forward_comm(Fix *, int size = 0))
inline void forward_comm_fix(Comm *comm, Fix *fix)
{
#if MCA_LAMMPS_NEW_API
  comm->forward_comm(fix);
#else
  comm->forward_comm_fix(fix);
#endif
}

// forward communication of a compute's per-atom data (owners to ghost copies)
// (2021: Comm::forward_comm_compute(Compute *); 2025: Comm::forward_comm(Compute *, int = 0))
inline void forward_comm_compute(Comm *comm, Compute *compute)
{
#if MCA_LAMMPS_NEW_API
  comm->forward_comm(compute);
#else
  comm->forward_comm_compute(compute);
#endif
}

// half list with newton-off pairing whatever the newton setting, for a pair style
// (2021: request() + requests[i]->newton = 2; 2025: add_request(pair, NeighConst::REQ_NEWTON_OFF))
inline void request_half_newton_off(LAMMPS *lmp, Pair *pair, int instance_me)
{
#if MCA_LAMMPS_NEW_API
  (void)instance_me;
  lmp->neighbor->add_request(pair, NeighConst::REQ_NEWTON_OFF);
#else
  const int irequest = lmp->neighbor->request(pair, instance_me);
  lmp->neighbor->requests[irequest]->newton = 2;
#endif
}

// occasional full list for a command: request before lmp->init(), fetch the list after it,
// build it after Neighbor::build() (create_bonds does the same in both versions)
inline int request_occasional_full(LAMMPS *lmp, Command *cmd, const char *style)
{
#if MCA_LAMMPS_NEW_API
  lmp->neighbor->add_request(cmd, style, NeighConst::REQ_FULL);    // command => occasional
  return 0;
#else
  const int irequest = lmp->neighbor->request(cmd);
  NeighRequest *rq = lmp->neighbor->requests[irequest];
  rq->pair = 0;
  rq->command = 1;
  rq->half = 0;
  rq->full = 1;
  rq->occasional = 1;
  rq->command_style = style;
  return irequest;
#endif
}
inline NeighList *occasional_list(LAMMPS *lmp, Command *cmd, int irequest)
{
#if MCA_LAMMPS_NEW_API
  (void)irequest;
  return lmp->neighbor->find_list(cmd);
#else
  (void)cmd;
  return lmp->neighbor->lists[irequest];
#endif
}
inline void build_occasional(LAMMPS *lmp, NeighList *list)
{
#if MCA_LAMMPS_NEW_API
  lmp->neighbor->build_one(list);
#else
  lmp->neighbor->build_one(list, 1);
#endif
}

// first fix whose style matches the regex (2021: Modify::find_fix_by_style() -> index;
// 2025: get_fix_by_style() -> std::vector<Fix *>; nfix/fix[] are public in both)
inline Fix *first_fix_by_style(LAMMPS *lmp, const std::string &regex)
{
  for (int i = 0; i < lmp->modify->nfix; i++)
    if (utils::strmatch(lmp->modify->fix[i]->style, regex)) return lmp->modify->fix[i];
  return nullptr;
}

// the command that renumbers atom IDs: "reset_atom_ids" (2021, class ResetIDs); in 2025
// "reset_atoms id", which LAMMPS runs as the command RESET_ATOMS_ID (class ResetAtomsID)
#if MCA_LAMMPS_NEW_API
constexpr const char *reset_atom_ids_command = "RESET_ATOMS_ID";
using ResetAtomIDs = ResetAtomsID;
#else
constexpr const char *reset_atom_ids_command = "reset_atom_ids";
using ResetAtomIDs = ResetIDs;
#endif

}    // namespace MCACompat
}    // namespace LAMMPS_NS

#endif

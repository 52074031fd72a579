/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   The one place where differences between supported LAMMPS versions live.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_COMPAT_H
#define LMP_MCA_COMPAT_H

#include "atom.h"
#include "lmptype.h"

#include <type_traits>

// MCA_LAMMPS_VERSION (YYYYMMDD) is set by CMakeLists.txt from the header tree's version.h.
#ifndef MCA_LAMMPS_VERSION
#error "MCA_LAMMPS_VERSION must be defined by the build (see CMakeLists.txt)"
#endif
#if MCA_LAMMPS_VERSION < 20210929 || MCA_LAMMPS_VERSION >= 20220000
#error "lammps-mca currently supports the LAMMPS 29 Sep 2021 stable release (Debian 12) only"
#endif

namespace LAMMPS_NS {
namespace MCACompat {

// Atom::peratom datatype code of a tagint (INT with -DLAMMPS_SMALLBIG, BIGINT with BIGBIG)
constexpr int tagint_datatype = std::is_same<tagint, int>::value ? Atom::INT : Atom::BIGINT;

// AtomVec field lists: "char *" in LAMMPS 2021
inline char *field_list(const char *names)
{
  return const_cast<char *>(names);
}

}    // namespace MCACompat
}    // namespace LAMMPS_NS

#endif

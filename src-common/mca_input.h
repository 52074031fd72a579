/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   Numbers read from input scripts, material files and data files.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_INPUT_H
#define LMP_MCA_INPUT_H

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace MCAInput {

// a floating-point value read from user input.  LAMMPS's utils::numeric takes "1e999" as
// infinity; no value of this package may be infinite: the error names what was read (the
// command or file and keyword, as "what") and the text
inline double finite_number(const char *file, int line, const std::string &what,
                            const std::string &text, LAMMPS *lmp)
{
  const double value = utils::numeric(file, line, text.c_str(), false, lmp);
  if (!std::isfinite(value))
    lmp->error->all(file, line, "{} must be a finite number, got {}", what, text);
  return value;
}

}    // namespace MCAInput
}    // namespace LAMMPS_NS

#endif

/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   Numbers read from input scripts, material files and data files.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_INPUT_H
#define LMP_MCA_INPUT_H

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>

namespace LAMMPS_NS {
namespace MCAInput {

// a floating-point value read from user input.  The error names what was read ("what": the
// command or file and keyword) and the text.  LAMMPS's own utils::numeric names neither, takes
// "1e999" as infinity (2021) or refuses it as out of range (2025); no value of this package may
// be infinite, whatever the LAMMPS version
inline double finite_number(const char *file, int line, const std::string &what,
                            const std::string &text, LAMMPS *lmp)
{
  if (!utils::is_double(text))
    lmp->error->all(file, line, "{} must be a number, got '{}'", what, text);
  const double value = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(value))
    lmp->error->all(file, line, "{} must be a finite number, got {}", what, text);
  return value;
}

// an integer value read from user input, named as above
inline int integer(const char *file, int line, const std::string &what, const std::string &text,
                   LAMMPS *lmp)
{
  if (!utils::is_integer(text))
    lmp->error->all(file, line, "{} must be an integer, got '{}'", what, text);
  errno = 0;
  const long value = std::strtol(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value > INT_MAX || value < INT_MIN)
    lmp->error->all(file, line, "{} is out of the integer range, got {}", what, text);
  return static_cast<int>(value);
}

}    // namespace MCAInput
}    // namespace LAMMPS_NS

#endif

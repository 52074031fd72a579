/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   read_data front end for atom_style mca (see read_data_mca.h)
------------------------------------------------------------------------- */

#include "read_data_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_mca_bonds.h"
#include "mca_compat.h"
#include "modify.h"
#include "read_data.h"
#include "utils.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <vector>

using namespace LAMMPS_NS;

namespace {

bool ends_with(const std::string &s, const std::string &suffix)
{
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}    // namespace

/* ---------------------------------------------------------------------- */

void ReadDataMCA::command(int narg, char **arg)
{
  if (narg < 1 || !dynamic_cast<AtomVecMCA *>(atom->avec)) {
    ReadData(lmp).command(narg, arg);
    return;
  }
  const std::string file = arg[0];

  // proc 0 scans the file, everyone learns the verdict
  Scan found;
  if (comm->me == 0 && !ends_with(file, ".gz"))
    found = scan(file, atom->avec->size_data_atom, atom->avec->size_data_vel);
  int has_bonds = found.has_bonds ? 1 : 0;
  MPI_Bcast(&has_bonds, 1, MPI_INT, 0, world);
  int nproblem = int(found.problem.size());
  MPI_Bcast(&nproblem, 1, MPI_INT, 0, world);
  if (nproblem) error->all(FLERR, "read_data {}: {}", file, found.problem);

  // the bond section needs the data-file hooks of fix mca/bonds
  std::vector<char *> args(arg, arg + narg);
  Fix *bonds_fix = MCACompat::first_fix_by_style(lmp, "^mca/bonds$");
  bool named = false;
  for (int i = 1; i + 1 < narg; i++)
    if (strcmp(arg[i], "fix") == 0 && bonds_fix && strcmp(arg[i + 1], bonds_fix->id) == 0)
      named = true;
  std::string fix_id = bonds_fix ? bonds_fix->id : "";
  std::string header = FixMCABonds::HEADER_KEYWORD, section = FixMCABonds::SECTION_KEYWORD;
  std::string fix_kw = "fix";
  if (has_bonds && !named) {
    if (!bonds_fix)
      error->all(FLERR, "read_data {}: file has MCA bonds but fix mca/bonds was deleted", file);
    for (std::string *s : {&fix_kw, &fix_id, &header, &section}) args.push_back(&(*s)[0]);
  }
  ReadData(lmp).command(int(args.size()), args.data());
}

/* ----------------------------------------------------------------------
   the header counts, then every line of the Atoms, Velocities and MCA Bonds sections: as many
   lines as announced, each with the right number of values, Atoms and Velocities values of the
   right kind and range (LAMMPS's messages name neither the line nor the field).  The entries of
   MCA Bonds lines are checked by fix mca/bonds as they are read.
------------------------------------------------------------------------- */

namespace {

// first words of the section keywords of LAMMPS data files (a section ends at a blank line or
// at the next keyword)
bool is_section_keyword(const std::string &word)
{
  static const char *const names[] = {"Atoms",          "Velocities",   "Masses",
                                      "Ellipsoids",     "Lines",        "Triangles",
                                      "Bodies",         "Bonds",        "Angles",
                                      "Dihedrals",      "Impropers",    "Pair",
                                      "PairIJ",         "Bond",         "Angle",
                                      "Dihedral",       "Improper",     "BondBond",
                                      "BondBond13",     "BondAngle",    "MiddleBondTorsion",
                                      "EndBondTorsion", "AngleTorsion", "AngleAngleTorsion",
                                      "AngleAngle",     "MCA"};
  for (const char *name : names)
    if (word == name) return true;
  return false;
}

// the problem of value w (column name) of a data line, or "": kind 'i' integer in [lo, hi],
// 'p' finite number > 0, 'f' finite number
std::string value_problem(const std::string &w, const std::string &name, char kind,
                          long long lo = 0, long long hi = 0)
{
  if (kind == 'i') {
    if (!utils::is_integer(w)) return fmt::format("{} must be an integer, got '{}'", name, w);
    const long long v = std::strtoll(w.c_str(), nullptr, 10);
    if (v < lo || v > hi)
      return fmt::format("{} must be between {} and {}, got {}", name, lo, hi, w);
    return "";
  }
  if (!utils::is_double(w)) return fmt::format("{} must be a number, got '{}'", name, w);
  const double v = std::strtod(w.c_str(), nullptr);
  if (!std::isfinite(v)) return fmt::format("{} must be a finite number, got {}", name, w);
  if (kind == 'p' && !(v > 0.0)) return fmt::format("{} must be > 0, got {}", name, w);
  return "";
}

// the problem of line k of the Atoms (atom-ID atom-type diameter density x y z [ix iy iz]) or
// Velocities (atom-ID vx vy vz wx wy wz) section, or ""
std::string line_problem(bool atoms, const std::vector<std::string> &v, long long ntypes)
{
  static const char *const atom_names[] = {"atom-ID", "atom-type", "diameter", "density", "x",
                                           "y",       "z",         "ix",       "iy",      "iz"};
  static const char *const vel_names[] = {"atom-ID", "vx", "vy", "vz", "wx", "wy", "wz"};
  for (size_t c = 0; c < v.size(); c++) {
    std::string p;
    if (c == 0)
      p = value_problem(v[c], "atom-ID", 'i', 1, MAXTAGINT);
    else if (!atoms)
      p = value_problem(v[c], vel_names[c], 'f');
    else if (c == 1)
      p = value_problem(v[c], "atom-type", 'i', 1, ntypes);
    else if (c <= 3)
      p = value_problem(v[c], atom_names[c], 'p');    // diameter and density > 0
    else if (c <= 6)
      p = value_problem(v[c], atom_names[c], 'f');
    else
      p = value_problem(v[c], atom_names[c], 'i', -(1LL << 20), 1LL << 20);
    if (!p.empty()) return p;
  }
  return "";
}

}    // namespace

ReadDataMCA::Scan ReadDataMCA::scan(const std::string &file, int natoms_values, int nvel_values)
{
  Scan result;
  std::ifstream in(file);
  if (!in) return result;    // LAMMPS's read_data reports unreadable files

  std::string line, pending;    // pending: a line read ahead, to be looked at again
  auto next_line = [&](std::string &out) {
    if (pending.empty()) return bool(std::getline(in, out));
    out.swap(pending);
    pending.clear();
    return true;
  };
  // the lines of the section whose keyword was just read, up to a blank line after them or the
  // next section's keyword: each is handed to visit(k, words); returns their number
  auto for_each_line =
      [&](const std::function<bool(long long, const std::vector<std::string> &)> &visit) {
        long long count = 0;
        while (next_line(line)) {
          const std::string text = utils::trim(utils::trim_comment(line));
          if (text.empty()) {
            if (count > 0) break;
            continue;
          }
          const auto words = utils::split_words(text);
          if (is_section_keyword(words[0])) {
            pending = line;
            break;
          }
          if (!visit(++count, words)) break;
        }
        return count;
      };

  long long natoms = 0, ntypes = 0, nentries = 0;
  bool in_header = true;
  std::getline(in, line);    // title line
  while (next_line(line)) {
    const std::string text = utils::trim(utils::trim_comment(line));
    if (text.empty()) continue;
    const auto words = utils::split_words(text);
    if (in_header && !is_section_keyword(words[0])) {
      const std::string rest = text.substr(words[0].size());
      const std::string kind = utils::trim(rest);
      long long *count = kind == "atoms"                       ? &natoms
                         : kind == "atom types"                ? &ntypes
                         : kind == FixMCABonds::HEADER_KEYWORD ? &nentries
                                                               : nullptr;
      if (count) {
        if (!utils::is_integer(words[0]) || std::strtoll(words[0].c_str(), nullptr, 10) < 0) {
          result.problem = fmt::format("header line '{}': the number of {} must be an integer "
                                       ">= 0, got '{}'",
                                       text, kind, words[0]);
          return result;
        }
        *count = std::strtoll(words[0].c_str(), nullptr, 10);
        if (count == &nentries) result.has_bonds = true;
      }
      continue;
    }
    in_header = false;
    const std::string section = words[0] == "MCA" ? FixMCABonds::SECTION_KEYWORD : words[0];
    if (section == FixMCABonds::SECTION_KEYWORD) {
      // as many entry lines as the header announces (LAMMPS would read a further line as the
      // next section's keyword: "Unknown identifier in data file")
      const long long count =
          for_each_line([](long long, const std::vector<std::string> &) { return true; });
      if (count != nentries) {
        result.problem = fmt::format("the header announces {} mca bonds, the {} section has {} "
                                     "lines",
                                     nentries, FixMCABonds::SECTION_KEYWORD, count);
        return result;
      }
      continue;
    }
    if (section != "Atoms" && section != "Velocities") continue;

    const bool atoms = (section == "Atoms");
    const int nvalues = atoms ? natoms_values : nvel_values;
    const char *format =
        atoms ? "atom-ID atom-type diameter density x y z [ix iy iz]" : "atom-ID vx vy vz wx wy wz";
    size_t expected = 0;
    const long long count = for_each_line([&](long long k, const std::vector<std::string> &v) {
      const size_t n = v.size();
      const bool ok = (n == size_t(nvalues) || (atoms && n == size_t(nvalues) + 3)) &&
                      (expected == 0 || n == expected);
      if (expected == 0 && ok) expected = n;
      const std::string original = utils::trim(utils::trim_comment(line));
      if (!ok)
        result.problem =
            fmt::format("line {} of the {} section ('{}') has {} values, expected {} ({})", k,
                        section, original, n, expected > 0 ? expected : nvalues, format);
      else if (const std::string p = line_problem(atoms, v, ntypes); !p.empty())
        result.problem =
            fmt::format("line {} of the {} section ('{}'): {}", k, section, original, p);
      return result.problem.empty();
    });
    if (!result.problem.empty()) return result;
    if (count != natoms) {
      result.problem = fmt::format("the header announces {} atoms, the {} section has {} lines",
                                   natoms, section, count);
      return result;
    }
  }
  return result;
}

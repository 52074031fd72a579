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

#include <cstring>
#include <fstream>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// first word of a line without its comment, or ""
std::string first_word(const std::string &line)
{
  const auto words = utils::split_words(utils::trim_comment(line));
  return words.empty() ? std::string() : words[0];
}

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
   look for an "mca bonds" header line and for Atoms/Velocities lines whose number
   of values differs from the atom style's (natoms_values, + 3 with image flags)
------------------------------------------------------------------------- */

ReadDataMCA::Scan ReadDataMCA::scan(const std::string &file, int natoms_values, int nvel_values)
{
  Scan result;
  std::ifstream in(file);
  if (!in) return result;    // LAMMPS's read_data reports unreadable files

  std::string line;
  long long natoms = 0, nentries = 0;
  bool in_header = true;
  auto is_number = [](const std::string &w) {
    return !w.empty() && (isdigit(w[0]) || w[0] == '-' || w[0] == '+' || w[0] == '.');
  };
  std::getline(in, line);    // title line
  std::string pending;       // a line read ahead, to be looked at again
  auto next_line = [&](std::string &out) {
    if (pending.empty()) return bool(std::getline(in, out));
    out.swap(pending);
    pending.clear();
    return true;
  };
  while (next_line(line)) {
    const std::string text = utils::trim(utils::trim_comment(line));
    if (text.empty()) continue;
    const std::string word = first_word(text);
    if (in_header) {
      if (utils::strmatch(text, "^\\d+\\s+atoms$")) natoms = std::stoll(word);
      if (utils::strmatch(text, "^\\d+\\s+mca\\s+bonds$")) {
        result.has_bonds = true;
        nentries = std::stoll(word);
      }
      if (!is_number(word))
        in_header = false;
      else
        continue;
    }
    if (text == FixMCABonds::SECTION_KEYWORD ||
        utils::strmatch(text, std::string("^") + FixMCABonds::SECTION_KEYWORD + "\\s")) {
      // as many entry lines as the header announces (LAMMPS would read a further line as the
      // next section's keyword: "Unknown identifier in data file")
      long long count = 0;
      std::getline(in, line);    // blank line after the section keyword
      while (std::getline(in, line)) {
        const std::string entry = utils::trim(utils::trim_comment(line));
        if (entry.empty()) {
          if (count > 0) break;
          continue;
        }
        if (!is_number(first_word(entry))) {
          pending = line;    // the next section's keyword
          break;
        }
        count++;
      }
      if (count != nentries) {
        result.problem = fmt::format("the header announces {} mca bonds, the {} section has {} "
                                     "lines",
                                     nentries, FixMCABonds::SECTION_KEYWORD, count);
        return result;
      }
      continue;
    }
    if (word != "Atoms" && word != "Velocities") continue;

    const bool atoms = (word == "Atoms");
    const int nvalues = atoms ? natoms_values : nvel_values;
    const char *format =
        atoms ? "atom-ID atom-type diameter density x y z [ix iy iz]" : "atom-ID vx vy vz wx wy wz";
    std::getline(in, line);    // blank line after the section keyword
    int expected = -1;
    for (long long k = 1; k <= natoms && std::getline(in, line); k++) {
      const int n = int(utils::count_words(utils::trim_comment(line)));
      if (n == 0 || !is_number(first_word(line))) {
        result.problem = fmt::format("the header announces {} atoms, the {} section ends after "
                                     "{} lines",
                                     natoms, word, k - 1);
        return result;
      }
      bool ok = (n == nvalues) || (atoms && n == nvalues + 3);
      if (ok && expected < 0) expected = n;
      ok = ok && n == expected;
      if (!ok) {
        result.problem =
            fmt::format("line {} of the {} section ('{}') has {} values, expected {} ({})", k, word,
                        utils::trim(line), n, expected > 0 ? expected : nvalues, format);
        return result;
      }
    }
    // a line more than announced: LAMMPS would take it for the next section's keyword
    while (std::getline(in, line)) {
      const std::string next = utils::trim(utils::trim_comment(line));
      if (next.empty()) continue;
      if (is_number(first_word(next)))
        result.problem = fmt::format("the header announces {} atoms, the {} section has more "
                                     "lines ('{}')",
                                     natoms, word, next);
      pending = line;    // the next section's keyword
      break;
    }
    if (!result.problem.empty()) return result;
  }
  return result;
}

/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   pair_style mca coefficients: pair_style settings, pair_coeff keywords and material files,
   mixing, and the coefficients in restart and data files (doc/pair_mca.rst)
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "mca_input.h"
#include "memory.h"
#include "tokenizer.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

constexpr int NPARAM = sizeof(PairMCA::Coeffs) / sizeof(double);

// keyword -> member of PairMCA::Coeffs, with the allowed range of its value
struct Keyword {
  const char *name;
  double PairMCA::Coeffs::*member;
  bool strictly_positive;
};
const Keyword keywords[] = {{"k", &PairMCA::Coeffs::k, true},
                            {"eps_max", &PairMCA::Coeffs::eps_max, true},
                            {"chi", &PairMCA::Coeffs::chi, false},
                            {"eta", &PairMCA::Coeffs::eta, false},
                            {"g", &PairMCA::Coeffs::g, false},
                            {"mu", &PairMCA::Coeffs::mu, false},
                            {"eta_n", &PairMCA::Coeffs::eta_n, false},
                            {"break", &PairMCA::Coeffs::failure, false},
                            {"sigma_t", &PairMCA::Coeffs::sigma_t, true},
                            {"c", &PairMCA::Coeffs::cohesion, true},
                            {"phi", &PairMCA::Coeffs::phi, false},
                            {"sigma_c", &PairMCA::Coeffs::sigma_c, true},
                            {"bend", &PairMCA::Coeffs::bend, false},
                            {"twist", &PairMCA::Coeffs::twist, false},
                            {"mu_r", &PairMCA::Coeffs::mu_r, false}};
constexpr const char *KEYWORD_LIST =
    "k eps_max chi eta g mu eta_n break sigma_t c phi sigma_c bend twist mu_r";
const char *failure_names[] = {"strain", "bond", "stress", "mohr"};

const Keyword *find_keyword(const std::string &word)
{
  for (const Keyword &kw : keywords)
    if (word == kw.name) return &kw;
  return nullptr;
}

// one "key value" of pair_coeff or a material file, checked against its allowed range
struct CoeffUpdate {
  const Keyword *kw;
  double value;
};

// the value of keyword words[w]: break takes a criterion's name, the others a number in range
double keyword_value(const Keyword *kw, const std::vector<std::string> &words, size_t w,
                     const std::string &where, LAMMPS *lmp)
{
  if (kw->member == &PairMCA::Coeffs::failure) {
    for (int f = 0; f < 4; f++)
      if (words[w + 1] == failure_names[f]) return f;
    lmp->error->all(FLERR, "{}: break must be strain, bond, stress or mohr, got {}", where,
                    words[w + 1]);
  }
  const double value = MCAInput::finite_number(FLERR, where + ": " + words[w], words[w + 1], lmp);
  if (kw->strictly_positive ? !(value > 0.0) : !(value >= 0.0))
    lmp->error->all(FLERR, "{}: {} must be {} 0, got {}", where, words[w],
                    kw->strictly_positive ? ">" : ">=", words[w + 1]);
  if (kw->member == &PairMCA::Coeffs::phi && !(value < 90.0))
    lmp->error->all(FLERR, "{}: phi must be < 90 (degrees), got {}", where, words[w + 1]);
  return value;
}

std::vector<CoeffUpdate> parse_updates(const std::vector<std::string> &words, size_t first,
                                       const std::string &where, LAMMPS *lmp)
{
  std::vector<CoeffUpdate> updates;
  for (size_t w = first; w < words.size(); w += 2) {
    const Keyword *kw = find_keyword(words[w]);
    if (!kw)
      lmp->error->all(FLERR, "{}: unknown keyword '{}' (allowed: {})", where, words[w],
                      KEYWORD_LIST);
    if (w + 1 >= words.size())
      lmp->error->all(FLERR, "{}: keyword {} needs a value", where, words[w]);
    updates.push_back({kw, keyword_value(kw, words, w, where, lmp)});
  }
  return updates;
}

// the strengths a criterion needs are given, and no other
void check_failure(const PairMCA::Coeffs &c, const std::string &where, LAMMPS *lmp)
{
  const int f = int(c.failure);
  const char *name = failure_names[f];
  auto require = [&](double value, const char *keyword) {
    if (value <= 0.0) lmp->error->all(FLERR, "{}: break {} needs keyword {}", where, name, keyword);
  };
  auto refuse = [&](double value, const char *keyword, const char *owners) {
    if (value != 0.0)
      lmp->error->all(FLERR, "{}: keyword {} applies to break {} only (this pair: break {})", where,
                      keyword, owners, name);
  };
  if (f == PairMCA::FAIL_BOND) {
    require(c.sigma_t, "sigma_t");
    require(c.cohesion, "c");
    refuse(c.sigma_c, "sigma_c", "stress");
  } else if (f == PairMCA::FAIL_STRESS) {
    require(c.sigma_t, "sigma_t");
    require(c.sigma_c, "sigma_c");
    if (c.sigma_c < c.sigma_t)
      lmp->error->all(FLERR, "{}: break stress needs sigma_c >= sigma_t, got {} < {}", where,
                      c.sigma_c, c.sigma_t);
    refuse(c.cohesion, "c", "bond or mohr");
    refuse(c.phi, "phi", "bond or mohr");
  } else if (f == PairMCA::FAIL_MOHR) {
    require(c.sigma_t, "sigma_t");
    require(c.cohesion, "c");
    refuse(c.sigma_c, "sigma_c", "stress");
  } else {
    refuse(c.sigma_t, "sigma_t", "bond, stress or mohr");
    refuse(c.cohesion, "c", "bond or mohr");
    refuse(c.phi, "phi", "bond or mohr");
    refuse(c.sigma_c, "sigma_c", "stress");
  }
}

bool updates_have(const std::vector<CoeffUpdate> &updates, const char *name)
{
  for (const CoeffUpdate &u : updates)
    if (strcmp(u.kw->name, name) == 0) return true;
  return false;
}

void apply_updates(const std::vector<CoeffUpdate> &updates, PairMCA::Coeffs &c)
{
  for (const CoeffUpdate &u : updates) c.*(u.kw->member) = u.value;
}

// parse "key value key value ..." into c; k and eps_max are required
void parse_coeffs(const std::vector<std::string> &words, size_t first, PairMCA::Coeffs &c,
                  const std::string &where, LAMMPS *lmp)
{
  const std::vector<CoeffUpdate> updates = parse_updates(words, first, where, lmp);
  if (!updates_have(updates, "k")) lmp->error->all(FLERR, "{}: missing required keyword k", where);
  if (!updates_have(updates, "eps_max"))
    lmp->error->all(FLERR, "{}: missing required keyword eps_max", where);
  apply_updates(updates, c);
  check_failure(c, where, lmp);
}

}    // namespace

/* ----------------------------------------------------------------------
   pair_style mca [rebond no|yes] [solid_fraction F] [guard error|warn]
------------------------------------------------------------------------- */

// one of two words as the value of pair_style keyword arg[iarg]: 0 for first, 1 for second
int PairMCA::settings_choice(int iarg, int narg, char **arg, const char *first, const char *second)
{
  if (iarg + 2 > narg)
    error->all(FLERR, "pair_style mca: keyword {} needs {} or {}", arg[iarg], first, second);
  if (strcmp(arg[iarg + 1], first) == 0) return 0;
  if (strcmp(arg[iarg + 1], second) == 0) return 1;
  error->all(FLERR, "pair_style mca: {} must be {} or {}, got {}", arg[iarg], first, second,
             arg[iarg + 1]);
  return 0;
}

void PairMCA::settings(int narg, char **arg)
{
  rebond = 0;
  guard_warn = 0;
  solid_fraction = DEFAULT_SOLID_FRACTION;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "solid_fraction") == 0) {
      if (iarg + 2 > narg)
        error->all(FLERR, "pair_style mca: keyword solid_fraction needs a value");
      solid_fraction =
          MCAInput::finite_number(FLERR, "pair_style mca: solid_fraction", arg[iarg + 1], lmp);
      if (!(solid_fraction > 0.0 && solid_fraction <= 1.0))
        error->all(FLERR, "pair_style mca: solid_fraction must be > 0 and <= 1, got {}",
                   arg[iarg + 1]);
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "rebond") == 0) {
      rebond = settings_choice(iarg, narg, arg, "no", "yes");
    } else if (strcmp(arg[iarg], "guard") == 0) {
      guard_warn = settings_choice(iarg, narg, arg, "error", "warn");
    } else {
      error->all(FLERR,
                 "pair_style mca: unknown keyword '{}' (allowed: rebond solid_fraction guard)",
                 arg[iarg]);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J k K eps_max E [chi X] [eta X] [g X] [mu X] [eta_n X]
   pair_coeff * * file FILE MAT1 MAT2 ...
------------------------------------------------------------------------- */

void PairMCA::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  if (narg >= 3 && strcmp(arg[2], "file") == 0) {
    read_material_file(narg, arg);
    return;
  }
  if (narg < 4)
    error->all(FLERR,
               "pair_coeff mca: expected 'I J k K eps_max E [keyword value ...]', "
               "got {} arguments",
               narg);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  std::vector<std::string> words(arg, arg + narg);
  const std::vector<CoeffUpdate> updates = parse_updates(words, 2, "pair_coeff mca", lmp);
  const bool complete = updates_have(updates, "k") && updates_have(updates, "eps_max");
  // a pair given before keeps the coefficients not named again (pair_coeff 2 2 eps_max 0.05)
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      // a pair mixed from its two types (material file, pair_coeff I I and J J) takes its
      // mixed coefficients as the start: they are fixed from now on
      const bool mixable = i != j && given[i][i] && given[j][j];
      if (!given[i][j] && !complete && !mixable)
        error->all(FLERR,
                   "pair_coeff mca: types {} {} have no coefficients yet: missing required "
                   "keyword {}",
                   i, j, updates_have(updates, "k") ? "eps_max" : "k");
      Coeffs c = given[i][j] ? param[i][j] : mixable ? mixed_coeffs(i, j) : Coeffs{};
      apply_updates(updates, c);
      check_failure(c, fmt::format("pair_coeff mca {} {}", i, j), lmp);
      set_coeffs(i, i, j, j, c);
      count++;
    }
  if (count == 0) error->all(FLERR, "pair_coeff mca: no type pair in the given ranges");
}

/* ---------------------------------------------------------------------- */

void PairMCA::set_coeffs(int ilo, int ihi, int jlo, int jhi, const Coeffs &c)
{
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      param[i][j] = c;
      given[i][j] = setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "pair_coeff mca: no type pair in the given ranges");
}

/* ----------------------------------------------------------------------
   pair_coeff * * file FILE MAT1 ... MATn   (one material or NULL per atom type)
   file lines:  material NAME key value ...    and    mix NAME1 NAME2 key value ...
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   "UNITS: style" in the first line of a material file (LAMMPS's tag of potential files) must
   name the units of the input; a file without the tag is taken as it is
------------------------------------------------------------------------- */

void PairMCA::check_material_units(const std::string &text, const char *name)
{
  const std::string first = text.substr(0, text.find('\n'));
  const auto words = utils::split_words(first);
  for (size_t w = 0; w + 1 < words.size(); w++) {
    if (words[w] != "UNITS:") continue;
    if (words[w + 1] != update->unit_style)
      error->all(FLERR,
                 "pair_coeff mca file {}: its values are in units {} (the UNITS: tag of its "
                 "first line), this input uses units {}.  Use units {} or a file in units {}",
                 name, words[w + 1], update->unit_style, words[w + 1], update->unit_style);
    return;
  }
}

void PairMCA::read_material_file(int narg, char **arg)
{
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "pair_coeff mca file: type arguments must be '* *'");
  if (narg < 4)
    error->all(FLERR,
               "pair_coeff mca file: expected 'pair_coeff * * file FILE MAT1 ... MAT{}' "
               "(a file name, then one material name or NULL per atom type)",
               atom->ntypes);
  if (narg != 4 + atom->ntypes)
    error->all(FLERR,
               "pair_coeff mca file: expected one material name (or NULL) per atom type "
               "({} types), got {}",
               atom->ntypes, narg - 4);
  const std::string file = utils::get_potential_file_path(arg[3]);
  if (file.empty()) error->all(FLERR, "pair_coeff mca file: cannot open '{}'", arg[3]);

  // rank 0 reads the file, all ranks parse the same text
  std::string text;
  if (comm->me == 0) {
    FILE *fp = fopen(file.c_str(), "r");
    if (!fp) error->one(FLERR, "pair_coeff mca file: cannot open '{}'", file);
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
    fclose(fp);
  }
  int length = int(text.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  text.resize(length);
  MPI_Bcast(&text[0], length, MPI_CHAR, 0, world);

  check_material_units(text, arg[3]);
  std::map<std::string, Coeffs> materials;
  std::map<std::pair<std::string, std::string>, Coeffs> mixes;
  std::map<std::string, int> material_line;
  std::map<std::pair<std::string, std::string>, int> mix_line;
  int lineno = 0;
  for (const std::string &raw : Tokenizer(text, "\n").as_vector()) {
    lineno++;
    const auto words = utils::split_words(utils::trim_comment(raw));
    if (words.empty()) continue;
    const std::string where = fmt::format("pair_coeff mca file {} line {}", arg[3], lineno);
    Coeffs c;
    if (words[0] == "material" && words.size() >= 2) {
      // density and diameter document the material; they are set with 'set', not here
      std::vector<std::string> forces;
      for (size_t w = 2; w < words.size(); w += 2) {
        if (words[w] != "density" && words[w] != "diameter") {
          forces.push_back(words[w]);
          if (w + 1 < words.size()) forces.push_back(words[w + 1]);
          continue;
        }
        if (w + 1 >= words.size())
          error->all(FLERR, "{}: keyword {} needs a value", where, words[w]);
        const double v = MCAInput::finite_number(FLERR, where + ": " + words[w], words[w + 1], lmp);
        if (!(v > 0.0))
          error->all(FLERR, "{}: {} must be > 0, got {}", where, words[w], words[w + 1]);
      }
      if (material_line.count(words[1]))
        error->all(FLERR, "{}: material '{}' is defined again (first on line {})", where, words[1],
                   material_line[words[1]]);
      material_line[words[1]] = lineno;
      parse_coeffs(forces, 0, c, where, lmp);
      materials[words[1]] = c;
    } else if (words[0] == "mix" && words.size() >= 3) {
      if (mix_line.count({words[1], words[2]}))
        error->all(FLERR, "{}: mix {} {} is defined again (first on line {})", where, words[1],
                   words[2], mix_line[{words[1], words[2]}]);
      mix_line[{words[1], words[2]}] = mix_line[{words[2], words[1]}] = lineno;
      parse_coeffs(words, 3, c, where, lmp);
      mixes[{words[1], words[2]}] = c;
      mixes[{words[2], words[1]}] = c;
    } else {
      error->all(FLERR,
                 "{}: expected 'material NAME key value ...' or 'mix NAME1 NAME2 key "
                 "value ...', got '{}'",
                 where, utils::trim(raw));
    }
  }

  std::vector<std::string> names(arg + 4, arg + narg);
  for (int i = 1; i <= atom->ntypes; i++) {
    if (names[i - 1] == "NULL") continue;
    if (!materials.count(names[i - 1]))
      error->all(FLERR, "pair_coeff mca file: material '{}' (type {}) not in {}", names[i - 1], i,
                 arg[3]);
  }
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const std::string &a = names[i - 1], &b = names[j - 1];
      if (a == "NULL" || b == "NULL") continue;
      if (a == b)
        set_coeffs(i, i, j, j, materials[a]);
      else if (mixes.count({a, b}))
        set_coeffs(i, i, j, j, mixes[{a, b}]);
      else {
        // a type pair of two materials without a mix line uses the mixing rule of init_one
        param[i][i] = materials[a];
        param[j][j] = materials[b];
        given[i][i] = given[j][j] = setflag[i][i] = setflag[j][j] = 1;
        setflag[i][j] = 1;
        given[i][j] = 0;
      }
    }
}

/* ----------------------------------------------------------------------
   mixing for type pairs not given explicitly: geometric mean of k, chi, eta, g, mu, eta_n,
   the smaller eps_max; cutoff covers contacts (radius sum) and the longest bond of the types
------------------------------------------------------------------------- */

PairMCA::Coeffs PairMCA::mixed_coeffs(int i, int j) const
{
  const Coeffs &a = param[i][i], &b = param[j][j];
  Coeffs c = a;
  c.k = sqrt(a.k * b.k);
  c.eps_max = MIN(a.eps_max, b.eps_max);
  c.chi = sqrt(a.chi * b.chi);
  c.eta = sqrt(a.eta * b.eta);
  c.g = sqrt(a.g * b.g);
  c.mu = sqrt(a.mu * b.mu);
  c.eta_n = sqrt(a.eta_n * b.eta_n);
  // strengths: the weaker material's, with the same criterion on both sides
  if (a.failure != b.failure)
    error->all(FLERR,
               "pair_coeff mca: types {} and {} break by different criteria ({} and {}): give "
               "pair_coeff {} {} (or a mix line) explicitly",
               i, j, failure_names[int(a.failure)], failure_names[int(b.failure)], i, j);
  c.failure = a.failure;
  c.sigma_t = MIN(a.sigma_t, b.sigma_t);
  c.cohesion = MIN(a.cohesion, b.cohesion);
  c.phi = MIN(a.phi, b.phi);
  c.sigma_c = MIN(a.sigma_c, b.sigma_c);
  c.bend = sqrt(a.bend * b.bend);
  c.twist = sqrt(a.twist * b.twist);
  c.mu_r = sqrt(a.mu_r * b.mu_r);
  return c;
}

double PairMCA::init_one(int i, int j)
{
  if (!given[i][j]) {
    if (!given[i][i] || !given[j][j])
      error->all(FLERR,
                 "pair_coeff mca: coefficients for types {} {} not set (neither given "
                 "nor mixable from {} {} and {} {})",
                 i, j, i, i, j, j);
    param[i][j] = mixed_coeffs(i, j);
  }
  param[j][i] = param[i][j];
  const double phi = param[i][j].phi * MCA::PI / 180.0;
  friction[i * friction_stride + j] = friction[j * friction_stride + i] =
      FrictionAngle{tan(phi), cos(phi), sin(phi)};
  if (param[i][j].failure == FAIL_STRESS || param[i][j].failure == FAIL_MOHR)
    fail_by_stress = stress_requested = 1;
  if (param[i][j].failure == FAIL_MOHR) fail_by_mohr = 1;

  const double contact = type_maxrad[i] + type_maxrad[j];
  const double bond = MAX(type_maxr0[i], type_maxr0[j]) * (1.0 + param[i][j].eps_max);
  cut[i][j] = cut[j][i] = MAX(contact, bond);
  max_bond_cut = MAX(max_bond_cut, bond);
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairMCA::write_restart_settings(FILE *fp)
{
  fwrite(&rebond, sizeof(int), 1, fp);
  fwrite(&solid_fraction, sizeof(double), 1, fp);
  fwrite(&guard_warn, sizeof(int), 1, fp);
}

void PairMCA::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &rebond, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &solid_fraction, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &guard_warn, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&rebond, 1, MPI_INT, 0, world);
  MPI_Bcast(&guard_warn, 1, MPI_INT, 0, world);
  MPI_Bcast(&solid_fraction, 1, MPI_DOUBLE, 0, world);
}

void PairMCA::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&given[i][j], sizeof(int), 1, fp);
      if (given[i][j]) fwrite(&param[i][j], sizeof(Coeffs), 1, fp);
    }
}

void PairMCA::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &given[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&given[i][j], 1, MPI_INT, 0, world);
      setflag[i][j] = given[i][j];
      if (!given[i][j]) continue;
      if (comm->me == 0) utils::sfread(FLERR, &param[i][j], sizeof(Coeffs), 1, fp, nullptr, error);
      MPI_Bcast(&param[i][j], NPARAM, MPI_DOUBLE, 0, world);
    }
}

/* ----------------------------------------------------------------------
   data-file Pair Coeffs / PairIJ Coeffs in pair_coeff's keyword form
------------------------------------------------------------------------- */

static void write_coeff_line(FILE *fp, int i, int j, bool ij, const PairMCA::Coeffs &c)
{
  if (ij)
    fprintf(fp, "%d %d", i, j);
  else
    fprintf(fp, "%d", i);
  fprintf(fp, " k %.17g eps_max %.17g chi %.17g eta %.17g g %.17g mu %.17g eta_n %.17g", c.k,
          c.eps_max, c.chi, c.eta, c.g, c.mu, c.eta_n);
  if (c.failure == PairMCA::FAIL_BOND)
    fprintf(fp, " break bond sigma_t %.17g c %.17g phi %.17g", c.sigma_t, c.cohesion, c.phi);
  if (c.failure == PairMCA::FAIL_STRESS)
    fprintf(fp, " break stress sigma_t %.17g sigma_c %.17g", c.sigma_t, c.sigma_c);
  if (c.failure == PairMCA::FAIL_MOHR)
    fprintf(fp, " break mohr sigma_t %.17g c %.17g phi %.17g", c.sigma_t, c.cohesion, c.phi);
  if (c.bend != 0.0 || c.twist != 0.0 || c.mu_r != 0.0)
    fprintf(fp, " bend %.17g twist %.17g mu_r %.17g", c.bend, c.twist, c.mu_r);
  fprintf(fp, "\n");
}

void PairMCA::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) write_coeff_line(fp, i, i, false, param[i][i]);
}

void PairMCA::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) write_coeff_line(fp, i, j, true, param[i][j]);
}

/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   pair_style mca: see DESIGN.md sec. 1 and doc/pair_mca.rst.  Each force evaluation
   makes two passes over the neighbor pairs, as EAM does:
     1. bond states (break / re-bond) and the volume strain sums of every automaton,
        then P_i = -chi xi_i and a forward communication of P to the ghosts;
     2. forces and torques, shear-history integration, contact bookkeeping.
   The list is half with newton-off pairing: a pair across a sub-domain boundary is
   computed on both ranks, each applying forces to and updating the entries of its own
   automaton only, so no per-pair state has to be communicated.
------------------------------------------------------------------------- */

#include "pair_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "mca_force_terms.h"
#include "math_const.h"
#include "mca_compat.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "tokenizer.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <map>
#include <string>

using namespace LAMMPS_NS;
using MCA::Vec3;

namespace {

constexpr int NPARAM = 7;    // k eps_max chi eta g mu eta_n

// keyword -> member of PairMCA::Coeffs, with the allowed range of its value
struct Keyword {
  const char *name;
  double PairMCA::Coeffs::*member;
  bool strictly_positive;
};
const Keyword keywords[] = {
    {"k", &PairMCA::Coeffs::k, true},         {"eps_max", &PairMCA::Coeffs::eps_max, true},
    {"chi", &PairMCA::Coeffs::chi, false},    {"eta", &PairMCA::Coeffs::eta, false},
    {"g", &PairMCA::Coeffs::g, false},        {"mu", &PairMCA::Coeffs::mu, false},
    {"eta_n", &PairMCA::Coeffs::eta_n, false}};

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

std::vector<CoeffUpdate> parse_updates(const std::vector<std::string> &words, size_t first,
                                       const std::string &where, LAMMPS *lmp)
{
  std::vector<CoeffUpdate> updates;
  for (size_t w = first; w < words.size(); w += 2) {
    const Keyword *kw = find_keyword(words[w]);
    if (!kw)
      lmp->error->all(FLERR, "{}: unknown keyword '{}' (allowed: k eps_max chi eta g mu eta_n)",
                      where, words[w]);
    if (w + 1 >= words.size())
      lmp->error->all(FLERR, "{}: keyword {} needs a value", where, words[w]);
    const double value = utils::numeric(FLERR, words[w + 1].c_str(), false, lmp);
    if (kw->strictly_positive ? !(value > 0.0) : !(value >= 0.0))
      lmp->error->all(FLERR, "{}: {} must be {} 0, got {}", where, words[w],
                      kw->strictly_positive ? ">" : ">=", words[w + 1]);
    updates.push_back({kw, value});
  }
  return updates;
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
}

inline Vec3 vec(const double *a)
{
  return Vec3(a[0], a[1], a[2]);
}
inline void add_to(double *a, const Vec3 &b)
{
  a[0] += b[0];
  a[1] += b[1];
  a[2] += b[2];
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairMCA::PairMCA(LAMMPS *lmp)
    : Pair(lmp), strain_sum(nullptr), nbonded(nullptr), pressure(nullptr), nbreaks(0), rebond(0),
      param(nullptr), given(nullptr), cut(nullptr), type_maxrad(nullptr), type_maxr0(nullptr),
      max_bond_cut(0.0), nmax(0), maxpairs(0), pair_entry(nullptr)
{
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  comm_forward = 1;
  finitecutflag = 1;
  // forces go to owned automata only (newton-off pairing): f.r over ghosts would miss them
  no_virial_fdotr_compute = 1;
}

/* ---------------------------------------------------------------------- */

PairMCA::~PairMCA()
{
  memory->destroy(strain_sum);
  memory->destroy(nbonded);
  memory->destroy(pressure);
  memory->destroy(pair_entry);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(given);
    memory->destroy(cut);
    memory->sfree(param[0]);
    memory->sfree(param);
    delete[] type_maxrad;
    delete[] type_maxr0;
  }
}

/* ---------------------------------------------------------------------- */

void PairMCA::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(given, n, n, "pair:mca_given");
  memory->create(cut, n, n, "pair:mca_cut");
  param = (Coeffs **)memory->smalloc(n * sizeof(Coeffs *), "pair:mca_param");
  param[0] = (Coeffs *)memory->smalloc(n * n * sizeof(Coeffs), "pair:mca_param_data");
  for (int i = 1; i < n; i++) param[i] = param[0] + i * n;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = given[i][j] = 0;
      cut[i][j] = 0.0;
      param[i][j] = Coeffs{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    }
  type_maxrad = new double[n]();
  type_maxr0 = new double[n]();
}

/* ----------------------------------------------------------------------
   pair_style mca [rebond no|yes]
------------------------------------------------------------------------- */

void PairMCA::settings(int narg, char **arg)
{
  rebond = 0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "rebond") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "pair_style mca: keyword rebond needs yes or no");
      if (strcmp(arg[iarg + 1], "yes") == 0)
        rebond = 1;
      else if (strcmp(arg[iarg + 1], "no") == 0)
        rebond = 0;
      else
        error->all(FLERR, "pair_style mca: rebond must be yes or no, got {}", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "pair_style mca: unknown keyword '{}' (allowed: rebond)", arg[iarg]);
    }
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
      if (!given[i][j] && !complete)
        error->all(FLERR,
                   "pair_coeff mca: types {} {} have no coefficients yet: missing required "
                   "keyword {}",
                   i, j, updates_have(updates, "k") ? "eps_max" : "k");
      Coeffs c = given[i][j] ? param[i][j] : Coeffs{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      apply_updates(updates, c);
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

void PairMCA::read_material_file(int narg, char **arg)
{
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "pair_coeff mca file: type arguments must be '* *'");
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

  std::map<std::string, Coeffs> materials;
  std::map<std::pair<std::string, std::string>, Coeffs> mixes;
  int lineno = 0;
  for (const std::string &raw : Tokenizer(text, "\n").as_vector()) {
    lineno++;
    const auto words = utils::split_words(utils::trim_comment(raw));
    if (words.empty()) continue;
    const std::string where = fmt::format("pair_coeff mca file {} line {}", arg[3], lineno);
    Coeffs c{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    if (words[0] == "material" && words.size() >= 2) {
      // density and diameter document the material; they are set with 'set', not here
      std::vector<std::string> forces;
      for (size_t w = 2; w < words.size(); w += 2)
        if (words[w] != "density" && words[w] != "diameter") {
          forces.push_back(words[w]);
          if (w + 1 < words.size()) forces.push_back(words[w + 1]);
        }
      parse_coeffs(forces, 0, c, where, lmp);
      materials[words[1]] = c;
    } else if (words[0] == "mix" && words.size() >= 3) {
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

/* ---------------------------------------------------------------------- */

void PairMCA::init_style()
{
  if (!dynamic_cast<AtomVecMCA *>(atom->avec))
    error->all(FLERR, "pair_style mca requires atom_style mca");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair_style mca requires ghost velocities: use comm_modify vel yes");

  // half list, but with newton-off pairing whatever the newton setting (see file header)
  MCACompat::request_half_newton_off(lmp, this, instance_me);

  // largest radius and bond r0 per type set the cutoffs
  const int ntypes = atom->ntypes;
  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  std::vector<double> rad(ntypes + 1, 0.0), r0max(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rad[t] = MAX(rad[t], atom->radius[i]);
    for (int m = 0; m < av->nbond[i]; m++)
      if (av->state[i][m] & AtomVecMCA::BONDED) r0max[t] = MAX(r0max[t], av->r0[i][m]);
  }
  MPI_Allreduce(rad.data(), type_maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(r0max.data(), type_maxr0, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   mixing for type pairs not given explicitly: geometric mean of k, chi, eta, g, mu, eta_n,
   the smaller eps_max; cutoff covers contacts (radius sum) and the longest bond of the types
------------------------------------------------------------------------- */

double PairMCA::init_one(int i, int j)
{
  if (!given[i][j]) {
    if (!given[i][i] || !given[j][j])
      error->all(FLERR,
                 "pair_coeff mca: coefficients for types {} {} not set (neither given "
                 "nor mixable from {} {} and {} {})",
                 i, j, i, i, j, j);
    const Coeffs &a = param[i][i], &b = param[j][j];
    param[i][j].k = sqrt(a.k * b.k);
    param[i][j].eps_max = MIN(a.eps_max, b.eps_max);
    param[i][j].chi = sqrt(a.chi * b.chi);
    param[i][j].eta = sqrt(a.eta * b.eta);
    param[i][j].g = sqrt(a.g * b.g);
    param[i][j].mu = sqrt(a.mu * b.mu);
    param[i][j].eta_n = sqrt(a.eta_n * b.eta_n);
  }
  param[j][i] = param[i][j];

  const double contact = type_maxrad[i] + type_maxrad[j];
  const double bond = MAX(type_maxr0[i], type_maxr0[j]) * (1.0 + param[i][j].eps_max);
  cut[i][j] = cut[j][i] = MAX(contact, bond);
  max_bond_cut = MAX(max_bond_cut, bond);
  return cut[i][j];
}

/* ----------------------------------------------------------------------
   warn when dt is too large for the stiffest bond: normal mode w^2 = Z 2 k_eff / m,
   rotational w^2 = Z 5 k_t / m (k_t = 2 g / r0), viscous rates 2.5 eta / (m R) (rotation) and
   2 eta_n / m (normal dashpot, reduced mass m/2) (DESIGN sec. 1)
------------------------------------------------------------------------- */

void PairMCA::check_time_step()
{
  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  double rate2 = 0.0;    // largest w^2 of any local automaton
  for (int i = 0; i < atom->nlocal; i++) {
    const int it = atom->type[i];
    int z = 0;
    for (int m = 0; m < av->nbond[i]; m++) z += (av->state[i][m] & AtomVecMCA::BONDED) ? 1 : 0;
    z = MAX(z, 1);
    const Coeffs &c = param[it][it];
    const double R = atom->radius[i], m = atom->rmass[i], r0 = 2.0 * R;
    if (R <= 0.0 || m <= 0.0) continue;
    const double k_eff = c.k + 2.0 * c.chi * MCA::volume_scale(R) / (MCA::DIMENSION * r0 * r0);
    const double w_n2 = z * 2.0 * k_eff / m, w_rot2 = z * 5.0 * (2.0 * c.g / r0) / m;
    const double visc = z * MAX(2.5 * c.eta / (m * R), 2.0 * c.eta_n / m);
    rate2 = MAX(rate2, MAX(MAX(w_n2, w_rot2), visc * visc));
  }
  double rate2_all = 0.0;
  MPI_Allreduce(&rate2, &rate2_all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (rate2_all <= 0.0) return;
  const double dt_max = 0.1 * 2.0 * MathConst::MY_PI / sqrt(rate2_all);
  if (update->dt > dt_max && comm->me == 0)
    error->warning(FLERR,
                   "pair_style mca: timestep {} exceeds {:.4g} = 0.1 * 2 pi / w_max of the "
                   "stiffest automaton (w_max^2 = {:.4g})",
                   update->dt, dt_max, rate2_all);
}

/* ---------------------------------------------------------------------- */

void PairMCA::grow_peratom()
{
  const int n = atom->nmax;
  if (n <= nmax) return;
  nmax = n;
  memory->destroy(strain_sum);
  memory->destroy(nbonded);
  memory->destroy(pressure);
  memory->create(strain_sum, nmax, "pair:mca_strain_sum");
  memory->create(nbonded, nmax, "pair:mca_nbonded");
  memory->create(pressure, nmax, "pair:mca_pressure");
}

/* ---------------------------------------------------------------------- */

void PairMCA::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (update->setupflag) check_time_step();
  grow_peratom();

  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  // as LAMMPS's granular styles: the force evaluation of a run's setup does not advance the
  // shear histories, so a run split by a restart integrates them exactly like an unsplit one
  const double dt = update->setupflag ? 0.0 : update->dt;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  // entry index of every neighbor pair, looked up when the list is rebuilt and kept until the
  // next rebuild (atoms neither move between ranks nor get sorted in between); free entries
  // are dropped only then, so the indices stay valid; new contact entries are written back
  const bool relink = (neighbor->ago == 0);
  if (relink) {
    for (int i = 0; i < nlocal; i++) av->compact(i);
    int npairs = 0;
    for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
    if (2 * npairs > maxpairs) {
      maxpairs = 2 * npairs + 1024;
      memory->destroy(pair_entry);
      memory->create(pair_entry, maxpairs, "pair:mca_pair_entry");
    }
  }
  for (int i = 0; i < nlocal; i++) strain_sum[i] = 0.0, nbonded[i] = 0;

  // pass 1: bond states and volume strain sums (eq. for xi_i)
  int p = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++, p++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (relink) {
        pair_entry[2 * p] = av->find_bond(i, tag[j]);
        pair_entry[2 * p + 1] = (j < nlocal) ? av->find_bond(j, tag[i]) : -1;
      }
      const int mi = pair_entry[2 * p], mj = pair_entry[2 * p + 1];
      if (mi < 0 || !(av->state[i][mi] & (AtomVecMCA::BONDED | AtomVecMCA::WAS_BONDED))) continue;
      if (j < nlocal && mj < 0)
        error->one(FLERR, "pair_style mca: bond {}-{} is listed only on atom {}", tag[i], tag[j],
                   tag[i]);

      const double r = (vec(x[j]) - vec(x[i])).norm();
      const double r0 = av->r0[i][mi];
      const Coeffs &c = param[type[i]][type[j]];
      int &si = av->state[i][mi];
      const bool was_bonded = si & AtomVecMCA::BONDED;
      if (was_bonded && r > r0 * (1.0 + c.eps_max)) {
        // tension past r_max breaks the bond for good (unless rebond yes)
        si &= ~(AtomVecMCA::BONDED | AtomVecMCA::CONTACT);
        if (mj >= 0) av->state[j][mj] &= ~(AtomVecMCA::BONDED | AtomVecMCA::CONTACT);
        if (j < nlocal || tag[i] < tag[j]) nbreaks++;    // a boundary pair is seen on two ranks
      } else if (!was_bonded && rebond && r <= r0) {
        // rebond yes: a broken bond pressed back to its undeformed length re-forms
        si = (si | AtomVecMCA::BONDED) & ~AtomVecMCA::CONTACT;
        av->gamma_x[i][mi] = av->gamma_y[i][mi] = av->gamma_z[i][mi] = 0.0;
        if (mj >= 0) {
          av->state[j][mj] = (av->state[j][mj] | AtomVecMCA::BONDED) & ~AtomVecMCA::CONTACT;
          av->gamma_x[j][mj] = av->gamma_y[j][mj] = av->gamma_z[j][mj] = 0.0;
        }
      }
      if (!(si & AtomVecMCA::BONDED)) continue;
      const double strain = MCA::bond_strain(r, r0);
      si |= AtomVecMCA::SEEN;
      strain_sum[i] += strain;
      nbonded[i]++;
      if (mj >= 0) {
        av->state[j][mj] |= AtomVecMCA::SEEN;
        strain_sum[j] += strain;
        nbonded[j]++;
      }
    }
  }
  check_bonds_seen();

  // P_i = -chi xi_i and the volume energy of every owned automaton, then P to the ghosts
  for (int i = 0; i < nlocal; i++) {
    const double chi = param[type[i]][type[i]].chi;
    pressure[i] = MCA::automaton_pressure(chi, strain_sum[i], nbonded[i]);
    if (eflag && chi != 0.0) {
      const double e =
          MCA::volume_energy(chi, MCA::volume_scale(radius[i]), strain_sum[i], nbonded[i]);
      if (eflag_global) eng_vdwl += e;
      if (eflag_atom) eatom[i] += e;
    }
  }
  MCACompat::forward_comm_pair(comm, this);

  // pass 2: forces, torques, histories
  p = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++, p++) {
      const int j = jlist[jj] & NEIGHMASK;
      int mi = pair_entry[2 * p], mj = pair_entry[2 * p + 1];
      const bool owned_j = j < nlocal;
      const Vec3 del = vec(x[j]) - vec(x[i]);
      const double rsq = del.squaredNorm();
      const double radsum = radius[i] + radius[j];
      const bool bonded = mi >= 0 && (av->state[i][mi] & AtomVecMCA::BONDED);

      if (!bonded) {
        if (rsq >= radsum * radsum) {
          // apart: a contact that ends forgets its history; free entries are dropped at the next
          // list rebuild
          if (mi >= 0 && (av->state[i][mi] & AtomVecMCA::CONTACT)) {
            av->state[i][mi] &= ~AtomVecMCA::CONTACT;
            av->gamma_x[i][mi] = av->gamma_y[i][mi] = av->gamma_z[i][mi] = 0.0;
          }
          if (mj >= 0 && (av->state[j][mj] & AtomVecMCA::CONTACT)) {
            av->state[j][mj] &= ~AtomVecMCA::CONTACT;
            av->gamma_x[j][mj] = av->gamma_y[j][mj] = av->gamma_z[j][mj] = 0.0;
          }
          continue;
        }
        // touching: start a contact (new entry, or an old broken bond) with zero history
        for (int side = 0; side < (owned_j ? 2 : 1); side++) {
          const int a = side ? j : i;
          int &m = side ? mj : mi;
          if (m < 0) {
            m = av->add_bond(a, side ? tag[i] : tag[j], AtomVecMCA::CONTACT, radsum, nullptr);
            if (m < 0)
              error->one(FLERR,
                         "pair_style mca: atom {} has more than atom_style mca maxbond = {} "
                         "bonds and contacts; use a larger maxbond",
                         tag[a], av->maxbond());
          } else if (!(av->state[a][m] & AtomVecMCA::CONTACT)) {
            av->state[a][m] |= AtomVecMCA::CONTACT;
            av->gamma_x[a][m] = av->gamma_y[a][m] = av->gamma_z[a][m] = 0.0;
          }
        }
        pair_entry[2 * p] = mi;
        pair_entry[2 * p + 1] = mj;
      }

      const Coeffs &c = param[type[i]][type[j]];
      const double r = sqrt(rsq);
      const Vec3 n = del / r;
      const Vec3 dv = vec(v[j]) - vec(v[i]);
      const double q_i = r * radius[i] / radsum, q_j = r - q_i;

      // central forces: Hooke (bond) or repulsive contact, volume force, normal damping
      Vec3 f_normal;
      double evdwl = 0.0;
      if (bonded) {
        const double r0 = av->r0[i][mi];
        const double pa_i = pressure[i] * MCA::volume_scale(radius[i]);
        const double pa_j = pressure[j] * MCA::volume_scale(radius[j]);
        f_normal = MCA::hooke_force(c.k, r, r0, n) + MCA::volume_force(pa_i, pa_j, r0, n);
        if (eflag) evdwl = MCA::hooke_energy(c.k, r, r0);
      } else {
        f_normal = MCA::contact_force(c.k, r, radsum, n);
        if (eflag) evdwl = MCA::hooke_energy(c.k, r, radsum);
      }
      f_normal += MCA::normal_damping(c.eta_n, dv, n);

      // tangential: viscous + shear spring on the shear-angle history (kept in the tangent plane)
      const Vec3 dv_t =
          MCA::tangential_slip_velocity(dv, vec(omega[i]), vec(omega[j]), q_i, q_j, n);
      Vec3 gamma(av->gamma_x[i][mi], av->gamma_y[i][mi], av->gamma_z[i][mi]);
      MCA::rotate_history(gamma, n);
      const double r_ref = bonded ? av->r0[i][mi] : radsum;
      gamma += MCA::shear_angle_rate(r_ref, dv_t) * dt;
      const Vec3 f_viscous = MCA::viscous_force(c.eta, r, dv_t);
      Vec3 f_tangential = f_viscous + MCA::shear_force(c.g, gamma);
      if (!bonded) MCA::coulomb_cap(c.mu, f_normal.norm(), c.g, f_viscous, gamma, f_tangential);
      if (bonded && eflag) evdwl += MCA::shear_energy(c.g, r_ref, gamma);

      av->gamma_x[i][mi] = gamma[0];
      av->gamma_y[i][mi] = gamma[1];
      av->gamma_z[i][mi] = gamma[2];
      if (mj >= 0) {
        av->gamma_x[j][mj] = -gamma[0];
        av->gamma_y[j][mj] = -gamma[1];
        av->gamma_z[j][mj] = -gamma[2];
      }

      // forces and torques on the owned automata of the pair
      const Vec3 force = f_normal + f_tangential;
      add_to(f[i], force);
      add_to(torque[i], MCA::contact_torque(q_i, n, f_tangential));
      if (owned_j) {
        add_to(f[j], -force);
        add_to(torque[j], MCA::contact_torque(q_j, n, f_tangential));
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, 0, evdwl, 0.0, force[0], force[1], force[2], -del[0], -del[1],
                     -del[2]);
    }
  }
}

/* ----------------------------------------------------------------------
   every bonded entry of an owned automaton must have met its partner in pass 1
------------------------------------------------------------------------- */

void PairMCA::check_bonds_seen()
{
  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < av->nbond[i]; m++) {
      int &s = av->state[i][m];
      if ((s & AtomVecMCA::BONDED) && !(s & AtomVecMCA::SEEN)) {
        const int j = atom->map(av->partner[i][m]);
        double r = -1.0;
        if (j >= 0) {
          const int jc = domain->closest_image(i, j);
          r = (vec(atom->x[jc]) - vec(atom->x[i])).norm();
        }
        error->one(FLERR,
                   "pair_style mca: bonded partner {} of atom {} (distance {}) is not in the "
                   "neighbor list (bond cutoff {:.6g}); increase the neighbor skin or check the "
                   "bond data",
                   av->partner[i][m], atom->tag[i], r >= 0.0 ? fmt::format("{:.6g}", r) : "unknown",
                   max_bond_cut);
      }
      s &= ~AtomVecMCA::SEEN;
    }
}

/* ----------------------------------------------------------------------
   central force only (no history-dependent terms): Hooke of a bond or repulsive contact
------------------------------------------------------------------------- */

double PairMCA::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                       double /*factor_lj*/, double &fforce)
{
  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  const Coeffs &c = param[itype][jtype];
  const double r = sqrt(rsq), radsum = atom->radius[i] + atom->radius[j];
  const int m = (i < atom->nlocal) ? av->find_bond(i, atom->tag[j]) : -1;
  double reference = radsum;
  if (m >= 0 && (av->state[i][m] & AtomVecMCA::BONDED))
    reference = av->r0[i][m];
  else if (r >= radsum) {
    fforce = 0.0;
    return 0.0;
  }
  fforce = -c.k * (r - reference) / r;    // F_i = fforce * (x_i - x_j)
  return MCA::hooke_energy(c.k, r, reference);
}

/* ---------------------------------------------------------------------- */

int PairMCA::pack_forward_comm(int n, int *sendlist, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = pressure[sendlist[k]];
  return n;
}

void PairMCA::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) pressure[first + k] = buf[k];
}

/* ---------------------------------------------------------------------- */

void PairMCA::write_restart_settings(FILE *fp)
{
  fwrite(&rebond, sizeof(int), 1, fp);
}

void PairMCA::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &rebond, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&rebond, 1, MPI_INT, 0, world);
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
  fprintf(fp, " k %.17g eps_max %.17g chi %.17g eta %.17g g %.17g mu %.17g eta_n %.17g\n", c.k,
          c.eps_max, c.chi, c.eta, c.g, c.mu, c.eta_n);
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

/* ---------------------------------------------------------------------- */

void *PairMCA::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "mca_pressure") == 0) return (void *)pressure;
  if (strcmp(name, "mca_strain_sum") == 0) return (void *)strain_sum;
  if (strcmp(name, "mca_nbonded") == 0) return (void *)nbonded;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairMCA::memory_usage()
{
  return Pair::memory_usage() + double(nmax) * (2 * sizeof(double) + sizeof(int)) +
         double(maxpairs) * sizeof(int);
}

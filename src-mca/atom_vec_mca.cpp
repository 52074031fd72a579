/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   atom_style mca: the fields of atom_style sphere plus each automaton's list of
   MCA bond entries.  The entries of an atom form one row of 128-byte MCA::BondEntry
   structs, registered with Atom::peratom as a variable-length ("vary") array of
   doubles whose length per atom is mca_nword (16 per entry), so the generic AtomVec
   machinery moves them with their atoms (exchange), writes and reads them in binary
   restart files and copies them when atoms are sorted, bit for bit.
------------------------------------------------------------------------- */

#include "atom_vec_mca.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_mca_bonds.h"
#include "force.h"
#include "modify.h"
#include "math_const.h"
#include "mca_compat.h"
#include "mca_input.h"
#include "memory.h"
#include "pair_mca.h"
#include "utils.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

using namespace LAMMPS_NS;

// names of our Atom::peratom entries, in the order they are packed (counts first)
#define MCA_FIELDS "mca_nbond mca_nword mca_entry"
// moves with its atom within and between ranks, not written to restart or data files
#define MCA_ID_FIELD " mca_id_before"

/* ---------------------------------------------------------------------- */

AtomVecMCA::AtomVecMCA(LAMMPS *lmp)
    : MCA_ATOMVEC_VIRTUAL_BASE(lmp) AtomVecSphere(lmp), nbond(nullptr), nword(nullptr),
      id_before(nullptr), entry_words(nullptr), bond_capacity(DEFAULT_MAXBOND),
      word_capacity(WORDS * DEFAULT_MAXBOND + ROW_PADDING_WORDS)
{
  register_peratom();

  // sphere's fields first, unchanged, so sphere data files, fix nve/sphere, set diameter work
  fields_grow = MCACompat::field_list("radius rmass omega torque " MCA_FIELDS MCA_ID_FIELD);
  fields_copy = MCACompat::field_list("radius rmass omega " MCA_FIELDS MCA_ID_FIELD);
  fields_exchange = MCACompat::field_list("radius rmass omega " MCA_FIELDS MCA_ID_FIELD);
  fields_restart = MCACompat::field_list("radius rmass omega " MCA_FIELDS);
  fields_create = MCACompat::field_list("radius rmass omega mca_nbond mca_nword");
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
  atom->add_peratom("mca_nbond", &nbond, Atom::INT, 0);
  atom->add_peratom("mca_nword", &nword, Atom::INT, 0);
  atom->add_peratom("mca_id_before", &id_before, MCACompat::tagint_datatype, 0);
  atom->add_peratom_vary("mca_entry", &entry_words, Atom::DOUBLE, &word_capacity, &nword, 0);
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::unregister_peratom()
{
  const void *ours[] = {&nbond, &nword, &id_before, &entry_words};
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
      bond_capacity = MCAInput::integer(FLERR, "atom_style mca: maxbond", arg[iarg + 1], lmp);
      if (bond_capacity < 1 || bond_capacity > MAX_MAXBOND)
        error->all(FLERR, "atom_style mca: maxbond must be between 1 and {}, got {}", MAX_MAXBOND,
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "atom_style mca: unknown keyword '{}' (allowed: maxbond)", arg[iarg]);
    }
  }
  // one spare cache line per row: rows of 2^n lines would all start in the same cache set
  // (maxbond 32: 4 KiB apart), and the first entries of neighbouring automata evict each
  // other (bench/pair_cost.sh: 10 % of the pair time at maxbond 16 and 32)
  word_capacity = WORDS * bond_capacity + ROW_PADDING_WORDS;

  // bonds name their partners by atom ID, so IDs and an atom map are required
  if (atom->tag_enable == 0)
    error->all(FLERR, "atom_style mca requires atom IDs (atom_modify id yes)");
  atom->map_style = Atom::MAP_YES;

  // Comm sizes its exchange buffers from this: one atom with a full bond list
  // (length + x,v,tag,type,mask,image + radius,rmass,omega + nbond, nword, id_before + the
  // entries)
  maxexchange = 1 + 10 + 5 + 3 + word_capacity;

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

/* ----------------------------------------------------------------------
   at every init (run, minimize, write_data): after unfix MCA_BONDS the bond lists would have
   no data-file form and write_data would drop every bond, so the fix is defined again
------------------------------------------------------------------------- */

void AtomVecMCA::init()
{
  AtomVecSphere::init();
  advise_huge_pages(true);    // once per run: the rows copied by the grows since the last one
  if (MCACompat::first_fix_by_style(lmp, "^mca/bonds$")) return;
  if (comm->me == 0)
    error->warning(FLERR,
                   "atom_style mca: fix {} (mca/bonds) was removed; defined again, so that data "
                   "files keep the MCA bond lists",
                   FixMCABonds::DEFAULT_ID);
  modify->add_fix(std::string(FixMCABonds::DEFAULT_ID) + " all mca/bonds");
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::grow_pointers()
{
  AtomVecSphere::grow_pointers();    // our arrays are registered by address: nothing to copy
  advise_huge_pages(false);
}

/* ----------------------------------------------------------------------
   The rows are maxbond entries long (4 kB at the default 32) while an automaton uses ~12: with
   4 kB pages every automaton's list sits on pages of its own, and the pair loop, which looks
   up each pair in the list of its automaton, needs a TLB entry per automaton.  Transparent
   huge pages (2 MB, Linux: on request where the system's setting is "madvise", Debian's
   default) hold 250-1000 rows each: pair mca 5-10 % faster at maxbond 16 and 64 on 32,000
   automata (AMD EPYC VM).  Each grow asks for them (pages touched from then on); LAMMPS copies
   the rows into a grown array before that, so once per run (collapse) the rows already
   written are moved onto huge pages too (Linux >= 6.1).  Advice only: where not supported
   the kernel refuses it, harmlessly.
------------------------------------------------------------------------- */

#if defined(__linux__) && defined(MADV_HUGEPAGE)
#ifdef MADV_COLLAPSE
static constexpr int MADV_COLLAPSE_REQUEST = MADV_COLLAPSE;
#else
static constexpr int MADV_COLLAPSE_REQUEST = 25;    // Linux's value (asm-generic/mman-common.h)
#endif
#endif

void AtomVecMCA::advise_huge_pages(bool collapse)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!entry_words || !entry_words[0]) return;
  constexpr uintptr_t huge = uintptr_t(2) << 20;
  const uintptr_t data = reinterpret_cast<uintptr_t>(entry_words[0]);
  const uintptr_t begin = (data + huge - 1) & ~(huge - 1);
  const uintptr_t end = (data + sizeof(double) * size_t(atom->nmax) * word_capacity) & ~(huge - 1);
  if (end <= begin) return;
  void *region = reinterpret_cast<void *>(begin);
  madvise(region, end - begin, collapse ? MADV_COLLAPSE_REQUEST : MADV_HUGEPAGE);
#else
  (void)collapse;
#endif
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::create_atom_post(int ilocal)
{
  AtomVecSphere::create_atom_post(ilocal);
  set_count(ilocal, 0);
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::data_atom_post(int ilocal)
{
  AtomVecSphere::data_atom_post(ilocal);
  // LAMMPS reads 1e999 as infinity: an infinite diameter or density would pass its checks
  if (!std::isfinite(atom->radius[ilocal]) || !std::isfinite(atom->rmass[ilocal]))
    error->one(FLERR,
               "read_data: atom {} of the Atoms section: diameter and density must be finite "
               "numbers (got radius {}, mass {})",
               atom->tag[ilocal], atom->radius[ilocal], atom->rmass[ilocal]);
  set_count(ilocal, 0);
}

/* ----------------------------------------------------------------------
   data files: the Atoms section holds sphere's density, from which read_data computes the mass
   as density * (4 pi / 3 r^3).  Of the doubles next to mass / volume, the one that gives the
   mass back exactly is written (one exists for every mass made from a density by read_data or
   set), so a data file restores every mass bit for bit
------------------------------------------------------------------------- */

void AtomVecMCA::pack_data_pre(int ilocal)
{
  const double r = atom->radius[ilocal], mass = atom->rmass[ilocal];
  AtomVecSphere::pack_data_pre(ilocal);    // diameter and density in place of radius and mass
  if (r == 0.0) return;
  const double volume = 4.0 * MathConst::MY_PI / 3.0 * r * r * r;    // as read_data computes it
  double &density = atom->rmass[ilocal];
  double below = density, above = density;
  for (int ulp = 0; ulp <= 4; ulp++) {
    if (below * volume == mass) {
      density = below;
      return;
    }
    if (above * volume == mass) {
      density = above;
      return;
    }
    below = std::nextafter(below, 0.0);
    above = std::nextafter(above, HUGE_VAL);
  }
}

/* ----------------------------------------------------------------------
   restart files (also those written during a run): pair_style mca's lagging mirror entries
   are brought up to date before the first atom is packed
------------------------------------------------------------------------- */

void AtomVecMCA::pack_restart_pre(int ilocal)
{
  AtomVecSphere::pack_restart_pre(ilocal);
  if (ilocal != 0) return;
  PairMCA::store_pair_histories(force);
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::unpack_restart_init(int ilocal)
{
  AtomVecSphere::unpack_restart_init(ilocal);
  lists_unchecked = true;
}

/* ---------------------------------------------------------------------- */

int AtomVecMCA::add_entry(int i, tagint partner, int state, double r0)
{
  const int m = nbond[i];
  if (m >= bond_capacity) return -1;
  Entry &e = entries(i)[m];
  e.partner = partner;
  e.state = state;
  e.r0 = r0;
  e.reset_history();
  for (double &r : e.reserved) r = 0.0;
  set_count(i, m + 1);
  return m;
}

/* ---------------------------------------------------------------------- */

int AtomVecMCA::find_entry(int i, tagint partner) const
{
  const Entry *list = entries(i);
  for (int m = 0; m < nbond[i]; m++)
    if (list[m].partner == partner) return m;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::compact(int i)
{
  Entry *list = entries(i);
  int kept = 0;
  for (int m = 0; m < nbond[i]; m++) {
    if (list[m].is_free()) continue;
    if (kept != m) list[kept] = list[m];
    kept++;
  }
  set_count(i, kept);
}

/* ---------------------------------------------------------------------- */

void AtomVecMCA::remember_ids()
{
  for (int i = 0; i < atom->nlocal; i++) id_before[i] = atom->tag[i];
}

/* ----------------------------------------------------------------------
   after a command that deleted atoms or renumbered them: every atom's old -> new ID and
   every entry's question "what is partner p called now?" meet on the rank p % nprocs
------------------------------------------------------------------------- */

namespace {
struct RenameRecord {
  tagint old_id;    // an atom's ID before the command (the key)
  tagint new_id;    // atom record: its ID now; answer: the partner's ID now, 0 if it is gone
  int proc;         // question: the rank that asks
  int i, m;         // question: local atom and entry index there; atom record: m = -1
};
}    // namespace

bigint AtomVecMCA::rename_partners()
{
  std::vector<RenameRecord> records;
  std::vector<int> procs;
  const int nprocs = comm->nprocs;
  for (int i = 0; i < atom->nlocal; i++) {
    records.push_back({id_before[i], atom->tag[i], comm->me, i, -1});
    procs.push_back(static_cast<int>(id_before[i] % nprocs));
    for (int m = 0; m < nbond[i]; m++) {
      const tagint partner = entries(i)[m].partner;
      records.push_back({partner, 0, comm->me, i, m});
      procs.push_back(static_cast<int>(partner % nprocs));
    }
  }
  char *answers = nullptr;
  const int nanswers = comm->rendezvous(
      1, static_cast<int>(records.size()), reinterpret_cast<char *>(records.data()),
      sizeof(RenameRecord), 0, procs.data(), &AtomVecMCA::answer_renames, 0, answers,
      sizeof(RenameRecord), this);
  bigint removed = 0;
  const auto *a = reinterpret_cast<const RenameRecord *>(answers);
  for (int k = 0; k < nanswers; k++) {
    Entry &e = entries(a[k].i)[a[k].m];
    e.partner = a[k].new_id;
    if (a[k].new_id == 0) {
      e.state = 0;    // a free entry, dropped below
      removed++;
    }
  }
  memory->sfree(answers);
  if (removed)
    for (int i = 0; i < atom->nlocal; i++) compact(i);
  remember_ids();
  bigint removed_all = 0;
  MPI_Allreduce(&removed, &removed_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return removed_all;
}

/* ----------------------------------------------------------------------
   rendezvous callback: answer every question with the partner's new ID (0 if deleted)
------------------------------------------------------------------------- */

int AtomVecMCA::answer_renames(int n, char *inbuf, int &flag, int *&procs, char *&outbuf, void *ptr)
{
  auto *avec = static_cast<AtomVecMCA *>(ptr);
  auto *r = reinterpret_cast<RenameRecord *>(inbuf);
  std::unordered_map<tagint, tagint> now;
  int nquestions = 0;
  for (int k = 0; k < n; k++) {
    if (r[k].m < 0)
      now[r[k].old_id] = r[k].new_id;
    else
      nquestions++;
  }
  avec->memory->create(procs, MAX(1, nquestions), "mca:rename_procs");
  auto *out = static_cast<RenameRecord *>(
      avec->memory->smalloc(sizeof(RenameRecord) * MAX(1, nquestions), "mca:rename_answers"));
  int nout = 0;
  for (int k = 0; k < n; k++) {
    if (r[k].m < 0) continue;
    const auto found = now.find(r[k].old_id);
    out[nout] = r[k];
    out[nout].new_id = found == now.end() ? 0 : found->second;
    procs[nout++] = r[k].proc;
  }
  outbuf = reinterpret_cast<char *>(out);
  flag = 2;
  return nout;
}

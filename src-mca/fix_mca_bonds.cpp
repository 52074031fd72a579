/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   fix mca/bonds: data-file I/O of the atom_style mca bond lists.
   One line per bond entry (each bond i-j appears twice, once per atom):
     atom-ID partner-ID state r0 gamma_x gamma_y gamma_z rolling_x rolling_y rolling_z twist
   (lines of earlier versions without the last four values are read with zero rotations).
   Doubles are written with 17 significant digits, so a write_data/read_data
   round trip restores them bit for bit.
------------------------------------------------------------------------- */

#include "fix_mca_bonds.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "mca_input.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_mca.h"
#include "tokenizer.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// atom-ID partner-ID state r0 gamma_x gamma_y gamma_z rolling_x rolling_y rolling_z twist
constexpr int NCOLUMNS = 11;
constexpr int NCOLUMNS_SHEAR_ONLY = 7;    // the lines of lammps-mca before rolling histories
constexpr const char *COLUMN_NAMES =
    "atom-ID partner-ID state r0 gamma_x gamma_y gamma_z rolling_x rolling_y rolling_z twist";

// one entry sent to the rank of its pair (check_lists)
struct PairRecord {
  tagint lo, hi;    // the pair's atom IDs, lo < hi
  tagint owner;     // the atom whose entry this is
  int state;
  double r0, gamma[3], rolling[3], twist;
};

enum PairProblem { ONE_SIDED = 1, STATE_DIFFERS = 2, R0_DIFFERS = 3, HISTORY_DIFFERS = 4 };

// the two sides of a pair computed on two ranks agree to round-off only
constexpr double R0_TOLERANCE = 1e-9;         // relative
constexpr double HISTORY_TOLERANCE = 1e-6;    // relative to the larger side, above 1e-12 rad

bool mirrored(double a, double b, double sign)
{
  return std::fabs(a - sign * b) <=
         HISTORY_TOLERANCE * std::max(std::fabs(a), std::fabs(b)) + 1e-12;
}

int pair_problem(const PairRecord &a, const PairRecord &b)
{
  if (a.state != b.state) return STATE_DIFFERS;
  if (std::fabs(a.r0 - b.r0) > R0_TOLERANCE * std::max(a.r0, b.r0)) return R0_DIFFERS;
  // a pair neither bonded nor in contact keeps what its histories were when it parted, on each
  // side as last updated; a new contact starts them from zero
  if (!(a.state & (MCA::BondEntry::BONDED | MCA::BondEntry::CONTACT))) return 0;
  for (int d = 0; d < 3; d++)
    if (!mirrored(a.gamma[d], b.gamma[d], -1.0) || !mirrored(a.rolling[d], b.rolling[d], -1.0))
      return HISTORY_DIFFERS;
  if (!mirrored(a.twist, b.twist, 1.0)) return HISTORY_DIFFERS;
  return 0;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixMCABonds::FixMCABonds(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), nentries_header(0), nentries_written(-1), avec_mca(nullptr)
{
  if (narg != 3) error->all(FLERR, "fix mca/bonds: expected no arguments after the style name");
  avec_mca = dynamic_cast<AtomVecMCA *>(atom->avec);
  if (!avec_mca) error->all(FLERR, "fix mca/bonds requires atom_style mca");
  if (igroup != 0) error->all(FLERR, "fix mca/bonds must be defined for group all");
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, style) == 0 && strcmp(modify->fix[i]->id, id) != 0)
      error->all(FLERR, "fix mca/bonds: only one instance allowed, fix {} already exists",
                 modify->fix[i]->id);

  wd_header = 1;
  wd_section = 1;
}

/* ---------------------------------------------------------------------- */

int FixMCABonds::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_RUN;
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::mirror_histories()
{
  PairMCA::store_pair_histories(force);
}

/* ----------------------------------------------------------------------
   at the setup of a run, after the neighbor cutoff is known: the entries are per partner ID,
   so no automaton may meet two images of one partner in a periodic box
------------------------------------------------------------------------- */

void FixMCABonds::setup_pre_exchange()
{
  const char *axis = "xyz";
  for (int d = 0; d < 3; d++)
    if (domain->periodicity[d] && domain->prd[d] < 2.0 * neighbor->cutneighmax)
      error->all(FLERR,
                 "fix {}: the periodic box is {} long in {}, less than twice the neighbor cutoff "
                 "{} (the pair cutoff, which covers the longest MCA bond, plus the skin): an "
                 "automaton would meet two images of the same partner.  Use a larger box or "
                 "check the bond lengths r0",
                 id, domain->prd[d], axis[d], neighbor->cutneighmax);
  mirror_histories();
}

/* ----------------------------------------------------------------------
   write_data calls init() on all ranks before proc 0 writes the header
------------------------------------------------------------------------- */

void FixMCABonds::init()
{
  avec_mca = dynamic_cast<AtomVecMCA *>(atom->avec);
  if (!avec_mca) error->all(FLERR, "fix mca/bonds requires atom_style mca");
  // a fix before this one may reorder atoms in its pre_exchange while the entries of the
  // pairs it would mirror are still indexed by the old order
  for (int i = 0; i < modify->nfix && modify->fix[i] != this; i++)
    if (modify->fmask[i] & (PRE_EXCHANGE | MIN_PRE_EXCHANGE))
      error->all(FLERR,
                 "fix {} ({}) acts before fix {} in pre_exchange; fix mca/bonds must be the "
                 "first such fix (it is defined by atom_style mca: do not unfix and redefine it)",
                 modify->fix[i]->id, modify->fix[i]->style, id);
  int unchecked = avec_mca->lists_unchecked ? 1 : 0, unchecked_any = 0;
  MPI_Allreduce(&unchecked, &unchecked_any, 1, MPI_INT, MPI_MAX, world);
  if (unchecked_any) check_lists();
  nentries_written = count_entries();
}

/* ----------------------------------------------------------------------
   every pair's two entries, read from a data or restart file, meet on the rank of the pair's
   smaller atom ID: both present, the same state and r0, opposite shear and bending
   histories and the same twist (PairMCA::mirror_histories)
------------------------------------------------------------------------- */

void FixMCABonds::check_lists()
{
  const AtomVecMCA &av = *avec_mca;
  std::vector<PairRecord> records;
  std::vector<int> procs;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < av.nentries(i); m++) {
      const MCA::BondEntry &e = av.entries(i)[m];
      PairRecord r;
      r.lo = MIN(atom->tag[i], e.partner);
      r.hi = MAX(atom->tag[i], e.partner);
      r.owner = atom->tag[i];
      r.state = e.state;
      r.r0 = e.r0;
      for (int d = 0; d < 3; d++) {
        r.gamma[d] = e.gamma[d];
        r.rolling[d] = e.rolling[d];
      }
      r.twist = e.twist;
      records.push_back(r);
      procs.push_back(static_cast<int>(r.lo % comm->nprocs));
    }
  nproblems = 0;
  problem[0] = problem[1] = problem[2] = 0;
  char *outbuf = nullptr;
  comm->rendezvous(1, static_cast<int>(records.size()), reinterpret_cast<char *>(records.data()),
                   sizeof(PairRecord), 0, procs.data(), &FixMCABonds::check_pairs, 0, outbuf, 0,
                   this);
  bigint nproblems_all = 0;
  MPI_Allreduce(&nproblems, &nproblems_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nproblems_all == 0) {
    avec_mca->lists_unchecked = false;
    return;
  }
  // the problem of the pair with the smallest atom ID (the same for any rank count)
  tagint lo = nproblems ? MIN(problem[0], problem[1]) : MAXTAGINT, lo_all = 0;
  MPI_Allreduce(&lo, &lo_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  int me_with = lo == lo_all ? comm->me : comm->nprocs, first = 0;
  MPI_Allreduce(&me_with, &first, 1, MPI_INT, MPI_MIN, world);
  MPI_Bcast(problem, 3, MPI_LMP_TAGINT, first, world);
  const tagint a = problem[0], b = problem[1];
  std::string what;
  if (problem[2] == ONE_SIDED)
    what = fmt::format("atom {} lists partner {}, which does not list atom {} (no atom {}, or its "
                       "list lacks the pair)",
                       a, b, a, b);
  else
    what = fmt::format("the entries of atoms {} and {} for each other have different {}", a, b,
                       problem[2] == STATE_DIFFERS ? "states"
                       : problem[2] == R0_DIFFERS  ? "r0"
                                                   : "histories (shear and bending angles must be "
                                                     "opposite, twists equal)");
  error->all(FLERR,
             "fix {}: the MCA bond lists read from the data or restart file disagree in {} "
             "pair(s): {}.  Every pair is listed by both atoms with the same state and r0",
             id, nproblems_all, what);
}

/* ----------------------------------------------------------------------
   rendezvous callback: the records of this rank's pairs, sorted by pair and owner
------------------------------------------------------------------------- */

int FixMCABonds::check_pairs(int n, char *inbuf, int &flag, int *& /*procs*/, char *& /*outbuf*/,
                             void *ptr)
{
  auto *fix = static_cast<FixMCABonds *>(ptr);
  auto *r = reinterpret_cast<PairRecord *>(inbuf);
  std::sort(r, r + n, [](const PairRecord &a, const PairRecord &b) {
    return a.lo != b.lo ? a.lo < b.lo : a.hi != b.hi ? a.hi < b.hi : a.owner < b.owner;
  });
  auto report = [fix](tagint atom, tagint partner, int kind) {
    if (fix->nproblems++ == 0) {
      fix->problem[0] = atom;
      fix->problem[1] = partner;
      fix->problem[2] = kind;
    }
  };
  for (int k = 0; k < n;) {
    int same = 1;
    while (k + same < n && r[k + same].lo == r[k].lo && r[k + same].hi == r[k].hi) same++;
    const PairRecord &a = r[k];
    const tagint other = a.owner == a.lo ? a.hi : a.lo;
    if (same != 2 || r[k + 1].owner == a.owner)    // a repeated entry is refused when read
      report(a.owner, other, ONE_SIDED);
    else if (const int kind = pair_problem(a, r[k + 1]))
      report(a.lo, a.hi, kind);
    k += same;
  }
  flag = 0;
  return 0;
}

/* ---------------------------------------------------------------------- */

bigint FixMCABonds::count_entries()
{
  bigint local = 0, total = 0;
  for (int i = 0; i < atom->nlocal; i++) local += avec_mca->nentries(i);
  MPI_Allreduce(&local, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return total;
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::write_data_header(FILE *fp, int /*mth*/)
{
  if (nentries_written >= 0) {
    fprintf(fp, BIGINT_FORMAT " %s\n", nentries_written, HEADER_KEYWORD);
    return;
  }
  // no init since the lists were read (lmp -restart2data runs write_data noinit): the count,
  // a sum over all ranks, is known only in write_data_section_size; leave room for it
  count_offset = ftell(fp);
  fprintf(fp, "%*s %s\n", COUNT_WIDTH, "", HEADER_KEYWORD);
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::write_data_section_size(int /*mth*/, int &nx, int &ny)
{
  // the header was written from the count at init(); refuse to write a file that lies
  nentries_counted = count_entries();
  if (nentries_written >= 0 && nentries_counted != nentries_written)
    error->all(FLERR,
               "write_data: MCA bond entries changed since init (header says {}); "
               "do not use write_data noinit with atom_style mca",
               nentries_written);
  nx = 0;
  for (int i = 0; i < atom->nlocal; i++) nx += avec_mca->nentries(i);
  ny = NCOLUMNS;
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::write_data_section_pack(int /*mth*/, double **buf)
{
  mirror_histories();
  const AtomVecMCA &av = *avec_mca;
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < av.nentries(i); m++, n++) {
      const MCA::BondEntry &e = av.entries(i)[m];
      buf[n][0] = ubuf(atom->tag[i]).d;
      buf[n][1] = ubuf(e.partner).d;
      buf[n][2] = ubuf(e.state).d;
      buf[n][3] = e.r0;
      for (int d = 0; d < 3; d++) {
        buf[n][4 + d] = e.gamma[d];
        buf[n][7 + d] = e.rolling[d];
      }
      buf[n][10] = e.twist;
    }
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::write_data_section_keyword(int /*mth*/, FILE *fp)
{
  if (count_offset >= 0) {    // fill in the header's count (rank 0 writes the file)
    const long here = ftell(fp);
    fseek(fp, count_offset, SEEK_SET);
    fputs(fmt::format("{:<{}}", nentries_counted, COUNT_WIDTH).c_str(), fp);
    fseek(fp, here, SEEK_SET);
    count_offset = -1;
  }
  fprintf(fp, "\n%s # %s\n\n", SECTION_KEYWORD, COLUMN_NAMES);
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::write_data_section(int /*mth*/, FILE *fp, int n, double **buf, int /*index*/)
{
  for (int k = 0; k < n; k++)
    fprintf(fp,
            TAGINT_FORMAT " " TAGINT_FORMAT " %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
            (tagint)ubuf(buf[k][0]).i, (tagint)ubuf(buf[k][1]).i, (int)ubuf(buf[k][2]).i, buf[k][3],
            buf[k][4], buf[k][5], buf[k][6], buf[k][7], buf[k][8], buf[k][9], buf[k][10]);
}

/* ----------------------------------------------------------------------
   header line "N mca bonds"
------------------------------------------------------------------------- */

void FixMCABonds::read_data_header(char *line)
{
  ValueTokenizer words(utils::trim_comment(line));
  try {
    nentries_header = words.next_bigint();
  } catch (TokenizerException &e) {
    error->all(FLERR, "read_data: invalid '{}' header line '{}': {}", HEADER_KEYWORD,
               utils::trim(line), e.what());
  }
  if (nentries_header < 0)
    error->all(FLERR, "read_data: '{}' count must be >= 0, got {}", HEADER_KEYWORD,
               nentries_header);
}

/* ---------------------------------------------------------------------- */

bigint FixMCABonds::read_data_skip_lines(char * /*keyword*/)
{
  return nentries_header;
}

/* ----------------------------------------------------------------------
   n lines of the MCA Bonds section; every rank sees all lines and keeps the
   entries of its own atoms
------------------------------------------------------------------------- */

void FixMCABonds::read_data_section(char * /*keyword*/, int n, char *buf, tagint id_offset)
{
  avec_mca = dynamic_cast<AtomVecMCA *>(atom->avec);
  if (!avec_mca) error->all(FLERR, "read_data: MCA Bonds section requires atom_style mca");
  avec_mca->lists_unchecked = true;
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "read_data: MCA Bonds section requires an atom map");

  int nmatched = 0;
  tagint bad_tag[2] = {0, 0};    // first atom with a full list / with a repeated partner
  char *next = buf;
  for (int k = 0; k < n; k++) {
    char *eol = strchr(next, '\n');
    if (!eol) error->all(FLERR, "read_data: MCA Bonds section ended after {} of {} lines", k, n);
    *eol = '\0';
    read_entry(next, id_offset, nmatched, bad_tag);
    next = eol + 1;
  }

  int nmatched_all = 0;
  tagint bad_any[2] = {0, 0};
  MPI_Allreduce(&nmatched, &nmatched_all, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(bad_tag, bad_any, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  if (bad_any[0])
    error->all(FLERR,
               "read_data: atom {} has more MCA Bonds entries than atom_style mca maxbond = {}; "
               "use a larger maxbond (at most {})",
               bad_any[0], avec_mca->maxbond(), AtomVecMCA::MAX_MAXBOND);
  if (bad_any[1])
    error->all(FLERR, "read_data: atom {} lists the same MCA bond partner twice", bad_any[1]);
  if (nmatched_all != n)
    error->all(FLERR,
               "read_data: {} of {} MCA Bonds lines name an atom ID not in the system "
               "(the MCA Bonds section must follow the Atoms section)",
               n - nmatched_all, n);
}

/* ---------------------------------------------------------------------- */

void FixMCABonds::read_entry(const char *line, tagint id_offset, int &nmatched, tagint *bad_tag)
{
  const std::string text = utils::trim(utils::trim_comment(line));
  const std::vector<std::string> words = utils::split_words(text);
  const size_t count = words.size();
  if (count != NCOLUMNS && count != NCOLUMNS_SHEAR_ONLY)
    error->all(FLERR,
               "read_data: invalid MCA Bonds line '{}': {} values, expected {} '{}' (or the first "
               "{})",
               text, count, NCOLUMNS, COLUMN_NAMES, NCOLUMNS_SHEAR_ONLY);
  // column c by name: integers (IDs, state) and finite numbers (the rest)
  const std::vector<std::string> names = utils::split_words(COLUMN_NAMES);
  const std::string where = "read_data: MCA Bonds line '" + text + "': ";
  auto integer = [&](size_t c) {
    return MCAInput::integer(FLERR, where + names[c], words[c], lmp);
  };
  auto number = [&](size_t c) {
    return MCAInput::finite_number(FLERR, where + names[c], words[c], lmp);
  };
  const tagint itag = integer(0) + id_offset, jtag = integer(1) + id_offset;
  const int bond_state = integer(2);
  const double bond_r0 = number(3);
  double gamma[3], rolling[3] = {0.0, 0.0, 0.0}, twist = 0.0;
  for (int d = 0; d < 3; d++) gamma[d] = number(4 + d);
  if (count == NCOLUMNS) {
    for (int d = 0; d < 3; d++) rolling[d] = number(7 + d);
    twist = number(10);
  }
  if (itag <= 0 || jtag <= 0 || itag == jtag)
    error->all(FLERR, "read_data: MCA Bonds line '{}': atom IDs must be > 0 and distinct", text);
  if (bond_state < 0 || (bond_state & ~MCA::BondEntry::STATE_BITS))
    error->all(FLERR,
               "read_data: MCA Bonds line '{}': state must be a sum of the bits 1 bonded, 2 "
               "contact, 4 was bonded, 16 breaking",
               text);
  if (!(bond_r0 > 0.0)) error->all(FLERR, "read_data: MCA Bonds line '{}': r0 must be > 0", text);

  if (itag > atom->map_tag_max) return;    // no such atom (Atom::map() does not check)
  const int i = atom->map(itag);
  if (i < 0 || i >= atom->nlocal) return;
  nmatched++;
  if (avec_mca->find_entry(i, jtag) >= 0) {
    if (!bad_tag[1]) bad_tag[1] = itag;
    return;
  }
  const int m = avec_mca->add_entry(i, jtag, bond_state, bond_r0);
  if (m < 0) {
    if (!bad_tag[0]) bad_tag[0] = itag;
    return;
  }
  MCA::BondEntry &e = avec_mca->entry(i, m);
  for (int d = 0; d < 3; d++) {
    e.gamma[d] = gamma[d];
    e.rolling[d] = rolling[d];
  }
  e.twist = twist;
}

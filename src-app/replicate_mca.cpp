/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   replicate front end for atom_style mca (see replicate_mca.h)
------------------------------------------------------------------------- */

#include "replicate_mca.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "irregular.h"
#include "mca_input.h"
#include "memory.h"
#include "modify.h"
#include "replicate.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

using namespace LAMMPS_NS;

namespace {
// an automaton's unwrapped position, or a question for a partner's
struct PositionRecord {
  tagint id;       // the automaton (atom record) or the partner asked for (question)
  double xu[3];    // its unwrapped position (atom record, answer)
  int proc;        // question: the rank that asks
  int index;       // question: entry_offset[i] + m there; atom record: -1
};

imageint centred_image()
{
  return ((imageint)IMGMAX << IMG2BITS) | ((imageint)IMGMAX << IMGBITS) | IMGMAX;
}
}    // namespace

/* ---------------------------------------------------------------------- */

void ReplicateMCA::command(int narg, char **arg)
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  if (!avec) {
    Replicate(lmp).command(narg, arg);
    return;
  }
  parse(narg, arg);
  const bigint nrep_all = (bigint)nrep[0] * nrep[1] * nrep[2];
  tagint maxtag = 0, maxtag_local = 0;
  for (int i = 0; i < atom->nlocal; i++) maxtag_local = MAX(maxtag_local, atom->tag[i]);
  MPI_Allreduce(&maxtag_local, &maxtag, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if ((double)maxtag * nrep_all > (double)MAXTAGINT)
    error->all(FLERR, "replicate: {} copies of atom IDs up to {} exceed the largest atom ID {}",
               nrep_all, maxtag, MAXTAGINT);
  if (comm->me == 0) utils::logmesg(lmp, "Replicating atoms (atom_style mca) ...\n");

  find_partner_shifts();
  copy_automata(maxtag);
  grow_box_and_migrate();

  bigint nlocal = atom->nlocal, nentries = 0, natoms = 0, nentries_all = 0;
  for (int i = 0; i < atom->nlocal; i++) nentries += avec->nentries(i);
  MPI_Allreduce(&nlocal, &natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&nentries, &nentries_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (natoms != atom->natoms * nrep_all)
    error->all(FLERR, "replicate: {} atoms after replication, expected {}", natoms,
               atom->natoms * nrep_all);
  atom->natoms = natoms;
  avec->lists_unchecked = true;    // fix mca/bonds checks both sides of every pair at init
  if (comm->me == 0)
    utils::logmesg(lmp, "  {} atoms\n  {} MCA bond entries\n", atom->natoms, nentries_all);
}

/* ----------------------------------------------------------------------
   replicate nx ny nz [bbox]
------------------------------------------------------------------------- */

void ReplicateMCA::parse(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "replicate command before simulation box is defined");
  if (narg < 3) error->all(FLERR, "replicate: expected nx ny nz, got {} value(s)", narg);
  for (int iarg = 3; iarg < narg; iarg++)
    if (strcmp(arg[iarg], "bbox") != 0)    // bbox: LAMMPS's algorithm choice, no effect here
      error->all(FLERR, "replicate with atom_style mca: unknown keyword '{}' (allowed: bbox)",
                 arg[iarg]);
  for (int d = 0; d < 3; d++) {
    nrep[d] = MCAInput::integer(FLERR, fmt::format("replicate: n{}", "xyz"[d]), arg[d], lmp);
    if (nrep[d] < 1)
      error->all(FLERR, "replicate: the number of copies along {} must be >= 1, got {}", "xyz"[d],
                 arg[d]);
  }
  if (domain->dimension == 2 && nrep[2] != 1)
    error->all(FLERR, "replicate: a 2d simulation cannot be replicated along z (got {})", arg[2]);
  if (domain->triclinic)
    error->all(FLERR, "replicate with atom_style mca: triclinic boxes are not supported");
}

/* ----------------------------------------------------------------------
   a bond i-j crosses the periodic boundaries of the old box where the unwrapped positions
   differ by more than half a box: its copy from cell c of i goes to cell c + shift of j,
   shift = -round((xu_j - xu_i) / L).  The partners' positions come by a rendezvous on their ID.
------------------------------------------------------------------------- */

void ReplicateMCA::find_partner_shifts()
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  const int nlocal = atom->nlocal, nprocs = comm->nprocs;
  entry_offset.assign(nlocal + 1, 0);
  for (int i = 0; i < nlocal; i++) entry_offset[i + 1] = entry_offset[i] + avec->nentries(i);
  std::vector<PositionRecord> records;
  std::vector<int> procs;
  std::vector<double> xu(3 * nlocal);
  for (int i = 0; i < nlocal; i++) {
    domain->unmap(atom->x[i], atom->image[i], &xu[3 * i]);
    records.push_back({atom->tag[i], {xu[3 * i], xu[3 * i + 1], xu[3 * i + 2]}, comm->me, -1});
    procs.push_back(static_cast<int>(atom->tag[i] % nprocs));
    for (int m = 0; m < avec->nentries(i); m++) {
      const tagint partner = avec->entries(i)[m].partner;
      records.push_back({partner, {0.0, 0.0, 0.0}, comm->me, entry_offset[i] + m});
      procs.push_back(static_cast<int>(partner % nprocs));
    }
  }
  char *answers = nullptr;
  const int nanswers = comm->rendezvous(
      1, static_cast<int>(records.size()), reinterpret_cast<char *>(records.data()),
      sizeof(PositionRecord), 0, procs.data(), &ReplicateMCA::answer_positions, 0, answers,
      sizeof(PositionRecord), this);
  const auto *a = reinterpret_cast<const PositionRecord *>(answers);
  std::vector<double> partner_xu(3 * entry_offset[nlocal]);
  int missing = 0;
  for (int k = 0; k < nanswers; k++) {
    if (a[k].id == 0) missing = 1;
    for (int d = 0; d < 3; d++) partner_xu[3 * a[k].index + d] = a[k].xu[d];
  }
  memory->sfree(answers);
  int missing_any = 0;
  MPI_Allreduce(&missing, &missing_any, 1, MPI_INT, MPI_MAX, world);
  if (missing_any)
    error->all(FLERR, "replicate: an MCA bond entry names an atom that does not exist");

  partner_cell_shift.assign(3 * entry_offset[nlocal], 0);
  for (int i = 0; i < nlocal; i++)
    for (int k = entry_offset[i]; k < entry_offset[i + 1]; k++)
      for (int d = 0; d < 3; d++)
        if (domain->periodicity[d])
          partner_cell_shift[3 * k + d] = -static_cast<int>(
              std::lround((partner_xu[3 * k + d] - xu[3 * i + d]) / domain->prd[d]));
}

/* ----------------------------------------------------------------------
   rendezvous callback: answer every question with the partner's unwrapped position
   (id 0: no such atom)
------------------------------------------------------------------------- */

int ReplicateMCA::answer_positions(int n, char *inbuf, int &flag, int *&procs, char *&outbuf,
                                   void *ptr)
{
  auto *me = static_cast<ReplicateMCA *>(ptr);
  auto *r = reinterpret_cast<PositionRecord *>(inbuf);
  std::unordered_map<tagint, int> atom_record;
  int nquestions = 0;
  for (int k = 0; k < n; k++) {
    if (r[k].index < 0)
      atom_record[r[k].id] = k;
    else
      nquestions++;
  }
  me->memory->create(procs, MAX(1, nquestions), "replicate/mca:procs");
  auto *out = static_cast<PositionRecord *>(
      me->memory->smalloc(sizeof(PositionRecord) * MAX(1, nquestions), "replicate/mca:answers"));
  int nout = 0;
  for (int k = 0; k < n; k++) {
    if (r[k].index < 0) continue;
    out[nout] = r[k];
    const auto found = atom_record.find(r[k].id);
    if (found == atom_record.end())
      out[nout].id = 0;
    else
      for (int d = 0; d < 3; d++) out[nout].xu[d] = r[found->second].xu[d];
    procs[nout++] = r[k].proc;
  }
  outbuf = reinterpret_cast<char *>(out);
  flag = 2;
  return nout;
}

/* ----------------------------------------------------------------------
   every automaton copied into every cell c = (cx, cy, cz) of the new box, unwrapped, with
   atom ID tag + maxtag * (cx + nx (cy + ny cz)) and its partners' IDs in their cells
------------------------------------------------------------------------- */

void ReplicateMCA::copy_automata(tagint maxtag)
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  const int nlocal_old = atom->nlocal;
  atom->nghost = 0;
  int bufsize = atom->avec->maxexchange;
  for (int f = 0; f < modify->nfix; f++) bufsize += modify->fix[f]->maxexchange;
  std::vector<double> buf(bufsize + 64);
  const double *prd = domain->prd;
  auto cell_offset = [&](const int c[3]) {
    return maxtag * (c[0] + nrep[0] * (c[1] + (tagint)nrep[1] * c[2]));
  };
  for (int i = 0; i < nlocal_old; i++) {
    double xu[3];
    domain->unmap(atom->x[i], atom->image[i], xu);
    const tagint tag = atom->tag[i];
    std::vector<tagint> partners(avec->nentries(i));
    for (int m = 0; m < avec->nentries(i); m++) partners[m] = avec->entries(i)[m].partner;
    int c[3];
    for (c[2] = 0; c[2] < nrep[2]; c[2]++)
      for (c[1] = 0; c[1] < nrep[1]; c[1]++)
        for (c[0] = 0; c[0] < nrep[0]; c[0]++) {
          int j = i;    // cell 0 keeps the automaton itself, the others get copies
          if (c[0] || c[1] || c[2]) {
            atom->avec->pack_exchange(i, buf.data());
            atom->avec->unpack_exchange(buf.data());
            j = atom->nlocal - 1;
          }
          atom->tag[j] = tag + cell_offset(c);
          for (int d = 0; d < 3; d++) atom->x[j][d] = xu[d] + c[d] * prd[d];
          atom->image[j] = centred_image();
          for (int m = 0; m < avec->nentries(j); m++) {
            const int k = entry_offset[i] + m;
            int cp[3];
            for (int d = 0; d < 3; d++) {
              cp[d] = c[d] + partner_cell_shift[3 * k + d];
              cp[d] = ((cp[d] % nrep[d]) + nrep[d]) % nrep[d];
            }
            avec->entries(j)[m].partner = partners[m] + cell_offset(cp);
          }
        }
  }
}

/* ----------------------------------------------------------------------
   the box grows to nx ny nz old boxes; atoms go inside it and to the ranks that own them
------------------------------------------------------------------------- */

void ReplicateMCA::grow_box_and_migrate()
{
  for (int d = 0; d < 3; d++) domain->boxhi[d] = domain->boxlo[d] + nrep[d] * domain->prd[d];
  domain->set_initial_box();
  domain->set_global_box();
  comm->set_proc_grid();    // the processor grid of the new box's shape, as LAMMPS's replicate
  domain->set_local_box();
  for (int i = 0; i < atom->nlocal; i++) domain->remap(atom->x[i], atom->image[i]);
  domain->reset_box();
  // the atom map must cover the new IDs before Irregular clears and sets it
  atom->map_init();
  atom->map_set();
  Irregular irregular(lmp);
  irregular.migrate_atoms(1);
}

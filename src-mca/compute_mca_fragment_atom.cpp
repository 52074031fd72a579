/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   compute mca/fragment/atom: fragments of the bond graph (connected components of intact
   bonds), labelled by their smallest atom ID
------------------------------------------------------------------------- */

#include "compute_mca_fragment_atom.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "error.h"
#include "mca_compat.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeMCAFragmentAtom::ComputeMCAFragmentAtom(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "compute mca/fragment/atom: expected no arguments after the style");
  if (!dynamic_cast<AtomVecMCA *>(atom->avec))
    error->all(FLERR, "compute mca/fragment/atom requires atom_style mca");
  peratom_flag = 1;
  size_peratom_cols = 0;
  scalar_flag = 1;
  extscalar = 0;
  comm_forward = 1;
}

ComputeMCAFragmentAtom::~ComputeMCAFragmentAtom()
{
  memory->destroy(fragment);
}

void ComputeMCAFragmentAtom::init()
{
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "compute mca/fragment/atom requires an atom map (atom_modify map yes)");
}

/* ----------------------------------------------------------------------
   label propagation: every automaton of the group starts with its own ID and takes the
   smallest label among its bonded partners until no label changes anywhere; on each rank the
   sweeps repeat until nothing changes there, then the ghosts get their owners' labels.  Bonded
   partners are always within the ghost cutoff (a bond breaks before r0 (1 + eps_max)).
------------------------------------------------------------------------- */

void ComputeMCAFragmentAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(fragment);
    nmax = atom->nmax;
    memory->create(fragment, nmax, "mca/fragment/atom:fragment");
    vector_atom = fragment;
  }
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) fragment[i] = (atom->mask[i] & groupbit) ? atom->tag[i] : 0.0;
  int changed_anywhere = 1;
  while (changed_anywhere) {
    MCACompat::forward_comm_compute(comm, this);
    int changed = 0;
    while (sweep_bonds()) changed = 1;
    MPI_Allreduce(&changed, &changed_anywhere, 1, MPI_INT, MPI_MAX, world);
  }
}

// one sweep over the owned automata: true if a label got smaller
bool ComputeMCAFragmentAtom::sweep_bonds()
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  const int *mask = atom->mask;
  bool changed = false;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const MCA::BondEntry *list = avec->entries(i);
    for (int m = 0; m < avec->nentries(i); m++) {
      if (!list[m].bonded()) continue;
      const int j = atom->map(list[m].partner);
      if (j < 0)
        error->one(FLERR,
                   "compute mca/fragment/atom: bonded partner {} of atom {} is not on "
                   "this rank (the ghost cutoff is shorter than the bond)",
                   list[m].partner, atom->tag[i]);
      // all images of a ghost carry the same label: any of them will do
      if (!(mask[j] & groupbit) || fragment[j] >= fragment[i]) continue;
      fragment[i] = fragment[j];
      changed = true;
    }
  }
  return changed;
}

double ComputeMCAFragmentAtom::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (invoked_peratom != update->ntimestep) compute_peratom();
  bigint own = 0;    // fragments labelled by an automaton of this rank
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && fragment[i] == atom->tag[i]) own++;
  bigint all = 0;
  MPI_Allreduce(&own, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  scalar = all;
  return scalar;
}

/* ---------------------------------------------------------------------- */

int ComputeMCAFragmentAtom::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                              int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = fragment[list[k]];
  return n;
}

void ComputeMCAFragmentAtom::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) fragment[first + k] = buf[k];
}

double ComputeMCAFragmentAtom::memory_usage()
{
  return double(nmax) * sizeof(double);
}

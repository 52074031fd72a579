/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   mca_bonds: create MCA bonds between automata that touch (within a tolerance), or cut
   the bonds between two groups.  Works on an occasional full neighbor list, so every
   owned automaton sees all its partners (owned or ghost) and edits its own entries only:
   both entries of a bond are written by the owners of the two automata.
------------------------------------------------------------------------- */

#include "mca_bonds.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "mca_input.h"
#include "force.h"
#include "group.h"
#include "mca_compat.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "pair_mca.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   every pair of types present in the groups must have a neighbor cutoff that reaches the
   largest bonding distance (R_i + R_j)(1 + tol) of its automata
------------------------------------------------------------------------- */

void MCABonds::check_reach(double tol, int groupbits)
{
  const int ntypes = atom->ntypes;
  std::vector<double> maxrad(ntypes + 1, 0.0), maxrad_all(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbits)
      maxrad[atom->type[i]] = MAX(maxrad[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(maxrad.data(), maxrad_all.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  for (int it = 1; it <= ntypes; it++)
    for (int jt = it; jt <= ntypes; jt++) {
      if (maxrad_all[it] <= 0.0 || maxrad_all[jt] <= 0.0) continue;
      const double reach = (maxrad_all[it] + maxrad_all[jt]) * (1.0 + tol);
      const double cut = sqrt(neighbor->cutneighsq[it][jt]);
      if (reach > cut)
        error->all(FLERR,
                   "mca_bonds create: tol {} reaches {:.6g} for types {} {}, beyond their "
                   "neighbor cutoff {:.6g}; increase the neighbor skin to at least {:.6g}",
                   tol, reach, it, jt, cut, reach - cut + neighbor->skin);
    }
}

/* ---------------------------------------------------------------------- */

void MCABonds::command(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "mca_bonds: expected 'create GROUP1 GROUP2 tol T [r0 current|contact]' or "
                      "'break GROUP1 GROUP2'");
  if (!domain->box_exist) error->all(FLERR, "mca_bonds: simulation box must be defined first");
  avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  if (!avec) error->all(FLERR, "mca_bonds requires atom_style mca");
  pair = dynamic_cast<PairMCA *>(force->pair);
  if (!pair) error->all(FLERR, "mca_bonds requires pair_style mca (it sets eps_max and cutoffs)");

  const std::string mode = arg[0];
  const int g1 = group->find(arg[1]), g2 = group->find(arg[2]);
  if (g1 < 0) error->all(FLERR, "mca_bonds: group {} does not exist", arg[1]);
  if (g2 < 0) error->all(FLERR, "mca_bonds: group {} does not exist", arg[2]);
  bit1 = group->bitmask[g1];
  bit2 = group->bitmask[g2];

  if (mode == "create") {
    parse_create(narg, arg);
  } else if (mode == "break") {
    if (narg != 3) error->all(FLERR, "mca_bonds break: expected 'break GROUP1 GROUP2'");
  } else {
    error->all(FLERR, "mca_bonds: unknown mode '{}' (allowed: create break)", mode);
  }

  NeighList *list = build_full_list();
  if (mode == "create") {
    // under the strain criterion a bond made at (Ri + Rj)(1 + tol) must not be past its
    // breaking strain already; bonds that break by their strength (break bond|stress|mohr) may
    // reach farther than the contacts (an interaction range: more bonds per automaton)
    for (int it = 1; it <= atom->ntypes; it++)
      for (int jt = it; jt <= atom->ntypes; jt++)
        if (pair->coeffs(it, jt).failure == PairMCA::FAIL_STRAIN &&
            tol >= pair->coeffs(it, jt).eps_max)
          error->all(FLERR, "mca_bonds create: tol {} must be < eps_max {} of types {} {}", tol,
                     pair->coeffs(it, jt).eps_max, it, jt);
    check_reach(tol, bit1 | bit2);
  }

  bigint nchanged = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int *mask = atom->mask;
      const bool between =
          ((mask[i] & bit1) && (mask[j] & bit2)) || ((mask[i] & bit2) && (mask[j] & bit1));
      if (between) nchanged += (mode == "create") ? create_entry(i, j) : break_entry(i, j);
    }
  }

  bigint total = 0;
  MPI_Allreduce(&nchanged, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (mode == "create") warn_overlapping_bonds();
  if (comm->me == 0)
    utils::logmesg(lmp, "mca_bonds {}: {} bonds {}\n", mode, total / 2,
                   mode == "create" ? "created" : "broken");
}

/* ----------------------------------------------------------------------
   mca_bonds create ... tol T [r0 current|contact]
------------------------------------------------------------------------- */

void MCABonds::parse_create(int narg, char **arg)
{
  tol = -1.0;
  r0_current = true;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) error->all(FLERR, "mca_bonds create: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "tol") == 0) {
      tol = MCAInput::finite_number(FLERR, "mca_bonds create: tol", arg[iarg + 1], lmp);
      if (tol < 0.0) error->all(FLERR, "mca_bonds create: tol must be >= 0, got {}", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "r0") == 0) {
      if (strcmp(arg[iarg + 1], "current") == 0)
        r0_current = true;
      else if (strcmp(arg[iarg + 1], "contact") == 0)
        r0_current = false;
      else
        error->all(FLERR, "mca_bonds create: r0 must be current or contact, got {}", arg[iarg + 1]);
    } else {
      error->all(FLERR, "mca_bonds create: unknown keyword '{}' (allowed: tol r0)", arg[iarg]);
    }
  }
  if (tol < 0.0) error->all(FLERR, "mca_bonds create: missing required keyword tol");
}

/* ----------------------------------------------------------------------
   owned automaton i's side of pair i-j: a bond if the two touch within tol (an existing
   entry, a broken bond or a contact, becomes the bond); returns 1 if an entry was bonded
------------------------------------------------------------------------- */

int MCABonds::create_entry(int i, int j)
{
  const tagint *tag = atom->tag;
  const int m = avec->find_entry(i, tag[j]);
  if (m >= 0 && avec->entry(i, m).bonded()) return 0;
  double **x = atom->x;
  const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
  const double r = sqrt(dx * dx + dy * dy + dz * dz), radsum = atom->radius[i] + atom->radius[j];
  if (r > radsum * (1.0 + tol) * (1.0 + TOUCH_ROUNDOFF)) return 0;
  const int mi = (m >= 0) ? m : avec->add_entry(i, tag[j], 0, 0.0);
  if (mi < 0)
    error->one(FLERR,
               "mca_bonds create: atom {} would have more than atom_style mca maxbond "
               "= {} entries; use a larger maxbond",
               tag[i], avec->maxbond());
  avec->entry(i, mi).create_bond(r0_current ? r : radsum);
  const double eps_max = pair->coeffs(atom->type[i], atom->type[j]).eps_max;
  if (r0_current && radsum - r > eps_max * r) {
    noverlapping++;
    max_overlap = MAX(max_overlap, (radsum - r) / radsum);
  }
  return 1;
}

/* ----------------------------------------------------------------------
   r0 current keeps an overlap as the bond's rest length; when such a bond breaks, the contact
   law pushes its automata apart with the whole overlap - far more energy than the bond held
   at its breaking strain
------------------------------------------------------------------------- */

void MCABonds::warn_overlapping_bonds()
{
  bigint n = 0;
  double worst = 0.0;
  MPI_Allreduce(&noverlapping, &n, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&max_overlap, &worst, 1, MPI_DOUBLE, MPI_MAX, world);
  if (n == 0 || comm->me != 0) return;
  error->warning(FLERR,
                 "mca_bonds create: {} bonds join automata that overlap by more than the bond's "
                 "breaking elongation eps_max r0 (largest overlap {:.3g} % of R_i + R_j).  With "
                 "r0 current the overlap is the bond's rest length, and when such a bond breaks "
                 "the contact law releases it: the automata fly apart.  Relax the packing "
                 "first or use r0 contact",
                 n / 2, 100.0 * worst);
}

// owned automaton i's side of a bond i-j, broken; returns 1 if it was bonded
int MCABonds::break_entry(int i, int j)
{
  const int m = avec->find_entry(i, atom->tag[j]);
  if (m < 0 || !avec->entry(i, m).bonded()) return 0;
  avec->entry(i, m).break_bond();
  return 1;
}

/* ----------------------------------------------------------------------
   occasional full neighbor list over the pair cutoff (as create_bonds many does)
------------------------------------------------------------------------- */

NeighList *MCABonds::build_full_list()
{
  const int irequest = MCACompat::request_occasional_full(lmp, this, "mca_bonds");
  lmp->init();

  if (domain->triclinic) domain->x2lamda(atom->nlocal);
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  if (domain->triclinic) domain->lamda2x(atom->nlocal + atom->nghost);
  neighbor->build(1);
  NeighList *list = MCACompat::occasional_list(lmp, this, irequest);
  MCACompat::build_occasional(lmp, list);
  return list;
}

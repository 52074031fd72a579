/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
   compute mca/bond/local: the pairs of the MCA bond lists as local rows (dump local, OVITO)
------------------------------------------------------------------------- */

#include "compute_mca_bond_local.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "mca_force_terms.h"
#include "memory.h"
#include "pair_mca.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
struct ValueName {
  const char *name;
  int value;
};
constexpr const char *VALUE_NAMES = "id1 id2 state r r0 strain fn ft";
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeMCABondLocal::ComputeMCABondLocal(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg)
{
  if (!dynamic_cast<AtomVecMCA *>(atom->avec))
    error->all(FLERR, "compute mca/bond/local requires atom_style mca");
  if (narg < 4)
    error->all(FLERR, "compute mca/bond/local: expected one or more values of: {}", VALUE_NAMES);
  static const ValueName names[] = {{"id1", ID1},         {"id2", ID2},       {"state", STATE},
                                    {"r", DISTANCE},      {"r0", R0},         {"strain", STRAIN},
                                    {"fn", FORCE_NORMAL}, {"ft", FORCE_SHEAR}};
  for (int iarg = 3; iarg < narg; iarg++) {
    int found = -1;
    for (const ValueName &v : names)
      if (strcmp(arg[iarg], v.name) == 0) found = v.value;
    if (found < 0)
      error->all(FLERR, "compute mca/bond/local: unknown value '{}' (allowed: {})", arg[iarg],
                 VALUE_NAMES);
    columns.push_back(found);
  }
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = columns.size() == 1 ? 0 : columns.size();
}

ComputeMCABondLocal::~ComputeMCABondLocal()
{
  memory->destroy(vector);
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */

void ComputeMCABondLocal::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair);
  if (!pair) error->all(FLERR, "compute mca/bond/local requires pair_style mca");
}

/* ---------------------------------------------------------------------- */

void ComputeMCABondLocal::compute_local()
{
  invoked_local = update->ntimestep;
  if (!pair->pressure)
    error->all(FLERR, "compute mca/bond/local: pair_style mca has not computed forces yet "
                      "(invoke it after a run or run 0)");
  pair->store_pair_histories();    // the entries take the histories advanced since the list build
  size_local_rows = count_or_fill(false);
  grow(size_local_rows);
  count_or_fill(true);
}

/* ----------------------------------------------------------------------
   every entry of an owned automaton i in the group whose partner j (in the group) is known on
   this rank and has the larger ID: the pair once, on the rank that owns the smaller ID.  The
   forces are the elastic parts that the failure criteria see: normal (tension positive)
   k (r - r0) - (P_i A_i + P_j A_j) / r0 of a bond, min(0, k (r - R_i - R_j)) of a contact or a
   crack in contact; tangential |g Gamma| of a bond or a contact.  A broken pair whose automata
   have moved apart beyond the ghost cutoff is not listed (no partner on this rank).
------------------------------------------------------------------------- */

int ComputeMCABondLocal::count_or_fill(bool fill)
{
  auto *avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag;
  int rows = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const MCA::BondEntry *list = avec->entries(i);
    for (int m = 0; m < avec->nentries(i); m++) {
      const MCA::BondEntry &e = list[m];
      if (e.partner <= tag[i]) continue;
      if (!(e.bonded() || e.was_bonded() || e.in_contact())) continue;
      int j = atom->map(e.partner);
      if (j < 0) continue;
      j = domain->closest_image(i, j);
      if (!(mask[j] & groupbit)) continue;
      if (fill) {
        const double del[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double r = sqrt(del[0] * del[0] + del[1] * del[1] + del[2] * del[2]);
        const PairMCA::Coeffs &c = pair->coeffs(type[i], type[j]);
        const double radsum = radius[i] + radius[j];
        const int state = e.bonded() ? ROW_BONDED : e.was_bonded() ? ROW_BROKEN : ROW_CONTACT;
        double fn = 0.0, ft = 0.0;
        if (e.bonded()) {
          const double pa = pair->pressure[i] * MCA::volume_scale(radius[i]) +
                            pair->pressure[j] * MCA::volume_scale(radius[j]);
          fn = c.k * (r - e.r0) - pa / e.r0;
        } else if (r < radsum) {
          fn = c.k * (r - radsum);
        }
        if (e.bonded() || e.in_contact())
          ft = c.g *
               sqrt(e.gamma[0] * e.gamma[0] + e.gamma[1] * e.gamma[1] + e.gamma[2] * e.gamma[2]);
        const double r_ref = e.bonded() || e.was_bonded() ? e.r0 : radsum;
        for (size_t col = 0; col < columns.size(); col++) {
          double value = 0.0;
          switch (columns[col]) {
            case ID1:
              value = tag[i];
              break;
            case ID2:
              value = e.partner;
              break;
            case STATE:
              value = state;
              break;
            case DISTANCE:
              value = r;
              break;
            case R0:
              value = r_ref;
              break;
            case STRAIN:
              value = MCA::bond_strain(r, r_ref);
              break;
            case FORCE_NORMAL:
              value = fn;
              break;
            case FORCE_SHEAR:
              value = ft;
              break;
          }
          if (columns.size() == 1)
            vector[rows] = value;
          else
            array[rows][col] = value;
        }
      }
      rows++;
    }
  }
  return rows;
}

void ComputeMCABondLocal::grow(int rows)
{
  if (rows <= nmax_rows) return;
  nmax_rows = MAX(rows, 2 * nmax_rows);
  if (columns.size() == 1) {
    memory->destroy(vector);
    memory->create(vector, nmax_rows, "mca/bond/local:vector");
    vector_local = vector;
  } else {
    memory->destroy(array);
    memory->create(array, nmax_rows, (int)columns.size(), "mca/bond/local:array");
    array_local = array;
  }
}

double ComputeMCABondLocal::memory_usage()
{
  return double(nmax_rows) * columns.size() * sizeof(double);
}

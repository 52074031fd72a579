/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   pair_style mca: see doc/pair_mca.rst and doc/mca_theory.rst.  Each force evaluation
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
#include "fix_mca_bonds.h"
#include "force.h"
#include "mca_force_terms.h"
#include "math_const.h"
#include "mca_compat.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using MCA::Vec3;

namespace {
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
    : Pair(lmp), strain_sum(nullptr), nbonded(nullptr), pressure(nullptr), stress(nullptr),
      cluster_stress(nullptr), stress_requested(0), nbreaks(0), rebond(0),
      solid_fraction(DEFAULT_SOLID_FRACTION), param(nullptr), given(nullptr), cut(nullptr),
      type_maxrad(nullptr), type_maxr0(nullptr), max_bond_cut(0.0), nmax(0), maxlinks(0),
      links(nullptr)
{
  single_enable = 1;
  restartinfo = 1;
  writedata = 1;
  comm_forward = 6;    // pressure, or the stress tensor (break stress)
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
  memory->destroy(stress);
  memory->destroy(cluster_stress);
  memory->sfree(links);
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
      param[i][j] = Coeffs{};
    }
  type_maxrad = new double[n]();
  type_maxr0 = new double[n]();
  friction_stride = n;
  friction.assign(n * n, FrictionAngle{});
}

/* ---------------------------------------------------------------------- */

void PairMCA::init_style()
{
  stress_requested = 0;    // consumers of the automaton stresses set it in their init()
  fail_by_stress = 0;      // init_one sets both for type pairs with break stress|mohr
  envelopes_stale = true;
  fail_by_mohr = 0;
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
  check_automata();
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    rad[t] = MAX(rad[t], atom->radius[i]);
    for (int m = 0; m < av->nentries(i); m++)
      if (av->entry(i, m).bonded()) r0max[t] = MAX(r0max[t], av->entry(i, m).r0);
  }
  MPI_Allreduce(rad.data(), type_maxrad, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(r0max.data(), type_maxr0, ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   every automaton a sphere of finite diameter and mass (LAMMPS's set accepts diameter 1e999
   or 0; an infinite radius would give an infinite cutoff, a zero one no contact at all)
------------------------------------------------------------------------- */

void PairMCA::check_automata()
{
  tagint bad = 0;
  double bad_radius = 0.0, bad_mass = 0.0;
  for (int i = 0; i < atom->nlocal && !bad; i++) {
    const double r = atom->radius[i], m = atom->rmass[i];
    if (!(std::isfinite(r) && r > 0.0 && std::isfinite(m) && m > 0.0)) {
      bad = atom->tag[i];
      bad_radius = r;
      bad_mass = m;
    }
  }
  tagint first = bad ? bad : MAXTAGINT, first_all = MAXTAGINT;
  MPI_Allreduce(&first, &first_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first_all == MAXTAGINT) return;
  double values[2] = {bad == first_all ? bad_radius : 0.0, bad == first_all ? bad_mass : 0.0};
  double values_all[2];
  MPI_Allreduce(values, values_all, 2, MPI_DOUBLE, MPI_SUM, world);
  error->all(FLERR,
             "pair_style mca: atom {} has radius {} and mass {}: every automaton needs a finite "
             "diameter > 0 and a finite density > 0 (set diameter, set density, data file)",
             first_all, values_all[0], values_all[1]);
}

/* ----------------------------------------------------------------------
   warn when dt is too large for the stiffest bond: normal mode w^2 = Z 2 k_eff / m,
   rotational w^2 = Z 5 k_t / m (k_t = 2 g / r0), relative rotation w^2 = Z 2 k_spin / J
   (bending, twisting, rolling springs; J = 2/5 m R^2), viscous rates 2.5 eta / (m R) (rotation) and
   2 eta_n / m (normal dashpot, reduced mass m/2) (doc/mca_theory.rst, time step)
------------------------------------------------------------------------- */

void PairMCA::check_time_step()
{
  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  double rate2 = 0.0;    // largest w^2 of any local automaton
  for (int i = 0; i < atom->nlocal; i++) {
    const int it = atom->type[i];
    int z = 0;
    for (int m = 0; m < av->nentries(i); m++) z += av->entry(i, m).bonded() ? 1 : 0;
    z = MAX(z, 1);
    const Coeffs &c = param[it][it];
    const double R = atom->radius[i], m = atom->rmass[i], r0 = 2.0 * R;
    if (R <= 0.0 || m <= 0.0) continue;
    const double k_eff = c.k + 2.0 * c.chi * MCA::volume_scale(R) / (MCA::DIMENSION * r0 * r0);
    const double w_n2 = z * 2.0 * k_eff / m, w_rot2 = z * 5.0 * (2.0 * c.g / r0) / m;
    const double visc = z * MAX(2.5 * c.eta / (m * R), 2.0 * c.eta_n / m);
    // relative rotation springs against the spin inertia 2/5 m R^2 of both automata
    const double k_spin = MCA::bending_stiffness(c.bend, c.k, R * R) +
                          MCA::twisting_stiffness(c.twist, c.g, r0, R * R) +
                          MCA::rolling_stiffness(c.mu_r, c.k, 0.5 * R);
    const double w_spin2 = z * 2.0 * k_spin / (0.4 * m * R * R);
    rate2 = MAX(rate2, MAX(MAX(MAX(w_n2, w_rot2), w_spin2), visc * visc));
  }
  double rate2_all = 0.0;
  MPI_Allreduce(&rate2, &rate2_all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (rate2_all <= 0.0) return;
  const double w_max = sqrt(rate2_all), dt_accurate = 0.1 * 2.0 * MathConst::MY_PI / w_max;
  dt_stable = 2.0 / w_max;    // explicit (velocity Verlet) integration of w_max diverges above
  const double dt = update->dt;
  if (dt > dt_stable && !guard_warn)
    error->all(FLERR,
               "pair_style mca: timestep {} at step {} exceeds the stability limit {:.4g} = 2 / "
               "w_max of the stiffest automaton (w_max^2 = {:.4g}; 0.1 * 2 pi / w_max = {:.4g} "
               "is accurate): the bonded automata would blow up.  Use a smaller timestep, or "
               "pair_style mca guard warn to run on",
               dt, update->ntimestep, dt_stable, rate2_all, dt_accurate);
  if (dt > dt_accurate && !dt_warned && comm->me == 0) {
    error->warning(FLERR,
                   "pair_style mca: timestep {} exceeds {:.4g} = 0.1 * 2 pi / w_max of the "
                   "stiffest automaton (w_max^2 = {:.4g}){}",
                   dt, dt_accurate, rate2_all,
                   dt > dt_stable ? fmt::format(" and its stability limit 2 / w_max = {:.4g} "
                                                "(guard warn)",
                                                dt_stable)
                                  : "");
  }
  if (dt > dt_accurate) dt_warned = true;
}

/* ----------------------------------------------------------------------
   after the forces: a non-finite force or torque on an owned automaton means the run has
   blown up (or was given non-finite positions or velocities); stop it here, naming the atom,
   rather than let LAMMPS report "Non-numeric atom coords" steps later
------------------------------------------------------------------------- */

void PairMCA::check_finite_forces()
{
  const double *const *f = atom->f, *const *torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    const double sum = f[i][0] + f[i][1] + f[i][2] + torque[i][0] + torque[i][1] + torque[i][2];
    if (std::isfinite(sum)) continue;
    const std::string what = fmt::format(
        "pair_style mca: non-finite force or torque on atom {} at step {} (force {} {} {}, "
        "torque {} {} {}, velocity {} {} {}, angular velocity {} {} {}): the run has blown up",
        atom->tag[i], update->ntimestep, f[i][0], f[i][1], f[i][2], torque[i][0], torque[i][1],
        torque[i][2], atom->v[i][0], atom->v[i][1], atom->v[i][2], atom->omega[i][0],
        atom->omega[i][1], atom->omega[i][2]);
    const std::string hint = dt_stable > 0.0 ? fmt::format(" (timestep {}, stability limit {:.4g})",
                                                           update->dt, dt_stable)
                                             : "";
    if (!guard_warn) error->one(FLERR, "{}{}", what, hint);
    if (!blowup_warned) error->warning(FLERR, "{}{}; guard warn: the run goes on", what, hint);
    blowup_warned = true;
    return;
  }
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
  memory->destroy(stress);
  memory->destroy(cluster_stress);
  memory->create(strain_sum, nmax, "pair:mca_strain_sum");
  memory->create(nbonded, nmax, "pair:mca_nbonded");
  memory->create(pressure, nmax, "pair:mca_pressure");
  memory->create(stress, nmax, 6, "pair:mca_stress");
  memory->create(cluster_stress, nmax, 6, "pair:mca_cluster_stress");
}

/* ----------------------------------------------------------------------
   visit(i, j, p) for every pair of the neighbor list, p its index in list order
------------------------------------------------------------------------- */

template <typename Visit> void PairMCA::for_each_neighbor_pair(Visit &&visit)
{
  for_each_neighbor_pair(visit, [](int) {});
}

// the same, with done(i) after the last pair of i
template <typename Visit, typename Done>
void PairMCA::for_each_neighbor_pair(Visit &&visit, Done &&done)
{
  int p = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++, p++) visit(i, jlist[jj] & NEIGHMASK, p);
    done(i);
  }
}

/* ----------------------------------------------------------------------
   one force evaluation: entry links, pass 1 (bond states, strain sums), automaton
   pressures (+ forward comm), pass 2 (forces, torques, histories)
------------------------------------------------------------------------- */

void PairMCA::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (update->setupflag) dt_warned = blowup_warned = false;    // each guard warns once per run
  // the stable step shrinks where automata gain bonds or dt grows (fix dt/reset): checked at
  // every neighbor list build (the same step on every rank)
  if (update->setupflag || neighbor->ago == 0) check_time_step();
  grow_peratom();
  avec = dynamic_cast<AtomVecMCA *>(atom->avec);
  if (neighbor->ago == 0) link_entries();
  update_bond_states();
  // the pairs of a list stay in it until the next build, and only listed pairs re-form bonds:
  // a bonded partner can go missing only when the list is (re)built
  if (neighbor->ago == 0) check_bonds_seen();
  compute_pressures(eflag);
  MCACompat::forward_comm_pair(comm, this);
  // as LAMMPS's granular styles: the force evaluation of a run's setup does not advance the
  // shear histories, so a run split by a restart integrates them exactly like an unsplit one
  compute_forces(eflag, update->setupflag ? 0.0 : update->dt);
  histories_pending = true;
  check_finite_forces();
  if (fail_by_stress) break_by_stress();
}

/* ----------------------------------------------------------------------
   the link of every neighbor pair: entry index in i's list and (owned j) in j's list, looked
   up when the list is rebuilt and kept until the next rebuild (atoms neither move between
   ranks nor get sorted in between; free entries are dropped only here, so the indices stay
   valid), with the state, r0 and shear history of i's entry
------------------------------------------------------------------------- */

void PairMCA::set_link(PairLink &l, const Entry *e)
{
  l.state = e ? e->state : 0;
  l.r0 = e ? e->r0 : 0.0;
  for (int d = 0; d < 3; d++) l.gamma[d] = e ? e->gamma[d] : 0.0;
}

void PairMCA::link_entries()
{
  if (histories_pending)
    error->one(FLERR,
               "pair_style mca: atoms moved before the bond histories were stored (fix {} "
               "must exist and come before any other fix with a pre_exchange step)",
               FixMCABonds::DEFAULT_ID);
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) avec->compact(i);
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int npairs = 0;
  for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
  if (npairs > maxlinks) {
    maxlinks = npairs + 512;
    memory->sfree(links);
    links = (PairLink *)memory->smalloc(sizeof(PairLink) * maxlinks, "pair:mca_links");
  }
  const tagint *tag = atom->tag;
  for_each_neighbor_pair([&](int i, int j, int p) {
    PairLink &l = links[p];
    l.mi = avec->find_entry(i, tag[j]);
    l.mj = (j < nlocal) ? avec->find_entry(j, tag[i]) : -1;
    set_link(l, l.mi >= 0 ? &avec->entry(i, l.mi) : nullptr);
  });
}

/* ----------------------------------------------------------------------
   pass 1: bonds break past r0 (1 + eps_max) (or re-form at r <= r0 with rebond yes), and
   every owned automaton sums the strains (r - r0)/r0 of its bonds for xi_i
------------------------------------------------------------------------- */

void PairMCA::update_bond_states()
{
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) strain_sum[i] = 0.0, nbonded[i] = 0;

  for_each_neighbor_pair([&](int i, int j, int p) {
    PairLink &l = links[p];    // l.state is 0 where i has no entry
    if (!(l.state & (Entry::BONDED | Entry::WAS_BONDED))) return;
    if (j < nlocal && l.mj < 0)
      error->one(FLERR, "pair_style mca: bond {}-{} is listed only on atom {}", tag[i], tag[j],
                 tag[i]);
    const bool owned_j = l.mj >= 0;

    const double r = (vec(x[j]) - vec(x[i])).norm();
    const Coeffs &c = param[type[i]][type[j]];
    // a bond whose strength the last step's forces exceeded breaks now; not in a run's setup,
    // which repeats the last step's force evaluation
    const bool strength_exceeded = (l.state & Entry::BREAKING) && !update->setupflag;
    const bool bonded = l.state & Entry::BONDED;
    if (bonded && (strength_exceeded || r > l.r0 * (1.0 + c.eps_max))) {
      Entry &ei = avec->entry(i, l.mi);
      ei.break_bond();
      for (int d = 0; d < 3; d++) ei.gamma[d] = l.gamma[d];    // the history at the break
      if (owned_j) avec->entry(j, l.mj).break_bond();
      l.state = ei.state;
      if (j < nlocal || tag[i] < tag[j]) nbreaks++;    // a boundary pair is seen on two ranks
    } else if (!bonded && rebond && r <= l.r0) {
      Entry &ei = avec->entry(i, l.mi);
      ei.rebond();
      if (owned_j) avec->entry(j, l.mj).rebond();
      set_link(l, &ei);
    }
    if (!(l.state & Entry::BONDED)) return;
    const double strain = MCA::bond_strain(r, l.r0);
    strain_sum[i] += strain;
    nbonded[i]++;
    if (owned_j) {
      strain_sum[j] += strain;
      nbonded[j]++;
    }
  });
}

/* ----------------------------------------------------------------------
   every bonded entry of an owned automaton must have met its partner in pass 1: pass 1
   counted nbonded[i] bonded pairs of i, each pair once; fewer than i's bonded entries means a
   partner is missing from the neighbor list, which the slow path below names
------------------------------------------------------------------------- */

void PairMCA::check_bonds_seen()
{
  int missing = 0;
  for (int i = 0; i < atom->nlocal && !missing; i++) {
    int bonded = 0;
    const Entry *e = avec->entries(i);
    for (int m = 0; m < avec->nentries(i); m++) bonded += e[m].bonded();
    missing = bonded != nbonded[i];
  }
  if (missing) report_unseen_bond();
}

void PairMCA::report_unseen_bond()
{
  const int nlocal = atom->nlocal;
  for_each_neighbor_pair([&](int i, int j, int p) {
    const int mi = links[p].mi, mj = links[p].mj;
    if (mi >= 0 && avec->entry(i, mi).bonded()) avec->entry(i, mi).state |= Entry::SEEN;
    if (j < nlocal && mj >= 0 && avec->entry(j, mj).bonded())
      avec->entry(j, mj).state |= Entry::SEEN;
  });
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < avec->nentries(i); m++) {
      Entry &e = avec->entry(i, m);
      if (e.bonded() && !(e.state & Entry::SEEN)) {
        const int j = atom->map(e.partner);
        double r = -1.0;
        if (j >= 0) {
          const int jc = domain->closest_image(i, j);
          r = (vec(atom->x[jc]) - vec(atom->x[i])).norm();
        }
        error->one(FLERR,
                   "pair_style mca: bonded partner {} of atom {} (distance {}) is not in the "
                   "neighbor list (bond cutoff {:.6g}): it moved farther than the neighbor skin "
                   "since the last list build.  Increase the skin, check the bond data, or look "
                   "for a run that blew up (time step)",
                   e.partner, atom->tag[i], r >= 0.0 ? fmt::format("{:.6g}", r) : "unknown",
                   max_bond_cut);
      }
      e.state &= ~Entry::SEEN;
    }
}

/* ----------------------------------------------------------------------
   P_i = -chi xi_i and the volume energy E_vol,i of every owned automaton
------------------------------------------------------------------------- */

void PairMCA::compute_pressures(int eflag)
{
  const int *type = atom->type;
  const double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    const double chi = param[type[i]][type[i]].chi;
    pressure[i] = MCA::automaton_pressure(chi, strain_sum[i], nbonded[i]);
    if (eflag && chi != 0.0) {
      const double e =
          MCA::volume_energy(chi, MCA::volume_scale(radius[i]), strain_sum[i], nbonded[i]);
      if (eflag_global) eng_vdwl += e;
      if (eflag_atom) eatom[i] += e;
    }
  }
}

/* ----------------------------------------------------------------------
   unbonded pair: a contact that ends forgets its history (the free entry is dropped at the
   next list rebuild); one that starts gets an entry (new, or an old broken bond) with zero
   history on both owned sides.  Both owned sides carry the same state bits, so i's link
   stands for both.  Returns false if the pair is apart.
------------------------------------------------------------------------- */

bool PairMCA::track_contact(int i, int j, PairLink &l, bool touching)
{
  const tagint *tag = atom->tag;
  const bool in_contact = l.state & Entry::CONTACT;
  if (!touching) {
    if (!in_contact) return false;
    avec->entry(i, l.mi).end_contact();
    if (l.mj >= 0) avec->entry(j, l.mj).end_contact();
    set_link(l, &avec->entry(i, l.mi));
    return false;
  }
  if (in_contact) return true;
  const bool owned_j = j < atom->nlocal;
  for (int side = 0; side < (owned_j ? 2 : 1); side++) {
    const int a = side ? j : i;
    int &m = side ? l.mj : l.mi;
    if (m < 0) {
      m = avec->add_entry(a, side ? tag[i] : tag[j], Entry::CONTACT,
                          atom->radius[i] + atom->radius[j]);
      if (m < 0)
        error->one(FLERR,
                   "pair_style mca: atom {} has more than atom_style mca maxbond = {} bonds "
                   "and contacts; use a larger maxbond",
                   tag[a], avec->maxbond());
    } else {
      avec->entry(a, m).start_contact();
    }
  }
  set_link(l, &avec->entry(i, l.mi));
  return true;
}

/* ----------------------------------------------------------------------
   force and energy of one pair (the force on i; on j the opposite): central (bond Hooke +
   volume force, or repulsive contact), normal damping, tangential viscous + shear spring on
   the shear-angle history, Coulomb cap for contacts; advances the shear history in the
   pair's link l and the rotation histories in e (i's entry)
------------------------------------------------------------------------- */

inline PairMCA::PairForce PairMCA::pair_force(const Coeffs &c, const PairGeometry &g, bool bonded,
                                              PairLink &l, Entry &e, double dt, int eflag) const
{
  PairForce out;
  Vec3 f_normal;
  const double r_ref = bonded ? l.r0 : g.radsum;
  if (bonded) {
    f_normal = MCA::hooke_force(c.k, g.r, l.r0, g.n) + MCA::volume_force(g.pa_i, g.pa_j, l.r0, g.n);
    out.normal_elastic = f_normal.dot(g.n);
  } else {
    f_normal = MCA::contact_force(c.k, g.r, g.radsum, g.n);
  }
  if (eflag) out.energy = MCA::hooke_energy(c.k, g.r, r_ref);
  f_normal += MCA::normal_damping(c.eta_n, g.dv, g.n);

  Vec3 gamma(l.gamma[0], l.gamma[1], l.gamma[2]);
  MCA::rotate_history(gamma, g.n);
  gamma += MCA::shear_angle_rate(r_ref, g.dv_t) * dt;
  const Vec3 f_viscous = MCA::viscous_force(c.eta, g.r, g.dv_t);
  out.tangential = f_viscous + MCA::shear_force(c.g, gamma);
  if (!bonded) MCA::coulomb_cap(c.mu, f_normal.norm(), c.g, f_viscous, gamma, out.tangential);
  if (bonded && eflag) out.energy += MCA::shear_energy(c.g, r_ref, gamma);
  if (bonded) out.shear_elastic = MCA::shear_force(c.g, gamma);
  for (int d = 0; d < 3; d++) l.gamma[d] = gamma[d];
  out.total = f_normal + out.tangential;
  if (bonded && (c.bend > 0.0 || c.twist > 0.0)) bond_couple(c, g, e, dt, out);
  if (!bonded && c.mu_r > 0.0) rolling_couple(c, g, f_normal.norm(), e, dt, out);
  if (bonded && eflag) out.energy += out.couple_energy;
  return out;
}

/* ----------------------------------------------------------------------
   bending and twisting springs of a bond: the relative rotation theta = integral of
   w_j - w_i, its tangential part (kept in the tangent plane like the shear history) bent
   with k_b = bend k R^2 / 4 and its normal part twisted with k_t = twist (2 g / r0) R^2 / 2
   (R = min(R_i, R_j); bend = twist = 1: an elastic cylinder of radius R); couple k theta on
   i, the opposite on j; energy 1/2 k_b |theta_b|^2 + 1/2 k_t theta_t^2
------------------------------------------------------------------------- */

inline void PairMCA::bond_couple(const Coeffs &c, const PairGeometry &g, Entry &e, double dt,
                                 PairForce &out) const
{
  const double R2 = g.rmin * g.rmin;
  const double k_bend = MCA::bending_stiffness(c.bend, c.k, R2);
  const double k_twist = MCA::twisting_stiffness(c.twist, c.g, e.r0, R2);
  Vec3 bending(e.rolling[0], e.rolling[1], e.rolling[2]);
  MCA::rotate_history(bending, g.n);
  const double spin_n = g.dw.dot(g.n);
  bending += (g.dw - spin_n * g.n) * dt;
  e.twist += spin_n * dt;
  for (int d = 0; d < 3; d++) e.rolling[d] = bending[d];
  out.couple = k_bend * bending + k_twist * e.twist * g.n;
  out.coupled = true;
  out.bending = k_bend * bending.norm();
  out.twisting = k_twist * std::fabs(e.twist);
  out.couple_energy = 0.5 * k_bend * bending.squaredNorm() + 0.5 * k_twist * e.twist * e.twist;
}

/* ----------------------------------------------------------------------
   rolling friction of a contact (elastic-plastic spring, Ai et al. 2011): the tangential
   relative rotation theta_r (kept in the tangent plane) loads a spring k_r = 2.25 k mu_r^2 R*^2
   (R* = R_i R_j / (R_i + R_j)) up to |M_r| = mu_r R* |F_n|, where it slides
------------------------------------------------------------------------- */

inline void PairMCA::rolling_couple(const Coeffs &c, const PairGeometry &g, double fn, Entry &e,
                                    double dt, PairForce &out) const
{
  Vec3 rolling(e.rolling[0], e.rolling[1], e.rolling[2]);
  out.couple = MCA::rolling_friction_couple(c.mu_r, c.k, g.reff, fn, g.dw, g.n, dt, rolling);
  out.coupled = true;
  for (int d = 0; d < 3; d++) e.rolling[d] = rolling[d];
}

/* ----------------------------------------------------------------------
   Love-Weber stress of an automaton, one pair's share before the division by the volume:
   sym(c (x) F) with the contact point c = lever n and the force F on the automaton (on j the
   point -q_j n and the force -F: the same product), i.e. lever sym(n (x) F); compute_forces
   then multiplies the sum by 1 / V_i, V_i = (4/3) pi R^3 / solid_fraction
------------------------------------------------------------------------- */

inline void PairMCA::add_moments(double *sigma_i, double q_i, double *sigma_j, double q_j,
                                 const Vec3 &n, const Vec3 &force)
{
  const double s[6] = {n[0] * force[0],
                       n[1] * force[1],
                       n[2] * force[2],
                       0.5 * (n[0] * force[1] + n[1] * force[0]),
                       0.5 * (n[0] * force[2] + n[2] * force[0]),
                       0.5 * (n[1] * force[2] + n[2] * force[1])};
  for (int c = 0; c < 6; c++) sigma_i[c] += q_i * s[c];
  if (sigma_j)
    for (int c = 0; c < 6; c++) sigma_j[c] += q_j * s[c];
}

/* ----------------------------------------------------------------------
   break bond: the bond's elastic normal stress F_n / S reaches its tensile strength, or its
   shear stress |F_s| / S the Mohr-Coulomb strength c + sigma_n tan(phi) under the compressive
   normal stress sigma_n = max(0, -F_n / S); S = pi min(R_i, R_j)^2
------------------------------------------------------------------------- */

inline bool PairMCA::bond_strength_exceeded(const Coeffs &c, double tan_phi, const PairForce &pf,
                                            double rmin)
{
  // on the cross-section S = pi R^2 with second moments I = pi R^4 / 4 (bending) and J = 2 I
  // (twisting): sigma = F_n / S + M_b R / I, tau = |F_s| / S + M_t R / J, compared as forces
  // (times S): F_n + 4 M_b / R >= sigma_t S, |F_s| + 2 M_t / R >= c S + max(0, -sigma S) tan(phi)
  const double area = MCA::PI * rmin * rmin;
  double normal = pf.normal_elastic, twisting = 0.0;
  if (pf.bending > 0.0 || pf.twisting > 0.0) {
    normal += 4.0 * pf.bending / rmin;
    twisting = 2.0 * pf.twisting / rmin;
  }
  if (normal >= c.sigma_t * area) return true;
  // |F_s| >= strength - twisting, squared (no square root on the path of every bond)
  const double strength = c.cohesion * area + MAX(0.0, -normal) * tan_phi - twisting;
  return strength <= 0.0 || pf.shear_elastic.squaredNorm() >= strength * strength;
}

/* ----------------------------------------------------------------------
   torques of a pair: q_i n x F_t + M on i, q_j n x F_t - M on j (MCA::contact_torque and the
   couple M, where one acts), the cross product once; in scalars, not through an Eigen
   temporary (which costs a store-forwarding stall when the compiler loads its scalar-stored
   parts as a vector)
------------------------------------------------------------------------- */

inline void PairMCA::add_torques(double *torque_i, double *torque_j, const PairGeometry &g,
                                 const PairForce &pf)
{
  const Vec3 &n = g.n, &ft = pf.tangential;
  const double cross[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2],
                           n[0] * ft[1] - n[1] * ft[0]};
  if (!pf.coupled) {
    for (int d = 0; d < 3; d++) torque_i[d] += g.q_i * cross[d];
    if (torque_j)
      for (int d = 0; d < 3; d++) torque_j[d] += g.q_j * cross[d];
    return;
  }
  for (int d = 0; d < 3; d++) torque_i[d] += g.q_i * cross[d] + pf.couple[d];
  if (torque_j)
    for (int d = 0; d < 3; d++) torque_j[d] += g.q_j * cross[d] - pf.couple[d];
}

/* ----------------------------------------------------------------------
   pass 2: forces and torques on the owned automata of every pair, contact bookkeeping
------------------------------------------------------------------------- */

void PairMCA::compute_forces(int eflag, double dt)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  if (stress_requested)
    for (int i = 0; i < nlocal; i++)
      for (int c = 0; c < 6; c++) stress[i][c] = 0.0;
  bonded_pairs.clear();    // the pairs the stress criteria visit after the forces
  double moment_i[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};    // i's share of its stress, this i

  auto visit = [&](int i, int j, int p) {
    PairLink &l = links[p];
    PairGeometry g;
    const Vec3 del = vec(x[j]) - vec(x[i]);
    const double rsq = del.squaredNorm();
    g.radsum = radius[i] + radius[j];
    const bool bonded = l.state & Entry::BONDED;
    if (!bonded && !track_contact(i, j, l, rsq < g.radsum * g.radsum)) return;
    g.r = sqrt(rsq);
    g.n = del / g.r;
    g.dv = vec(v[j]) - vec(v[i]);
    g.q_i = g.r * radius[i] / g.radsum;
    g.q_j = g.r - g.q_i;
    g.dv_t = MCA::tangential_slip_velocity(g.dv, vec(omega[i]), vec(omega[j]), g.q_i, g.q_j, g.n);
    g.dw = vec(omega[j]) - vec(omega[i]);
    g.rmin = MIN(radius[i], radius[j]);
    g.reff = radius[i] * radius[j] / g.radsum;
    if (bonded) {
      g.pa_i = pressure[i] * MCA::volume_scale(radius[i]);
      g.pa_j = pressure[j] * MCA::volume_scale(radius[j]);
    }

    Entry &ei = avec->entry(i, l.mi);
    const Coeffs &c = param[type[i]][type[j]];
    // the histories advance in the link and i's entry only (both entries: store_pair_histories)
    const PairForce pf = pair_force(c, g, bonded, l, ei, dt, eflag);
    if (bonded && c.failure == FAIL_BOND &&
        bond_strength_exceeded(c, friction_of(type[i], type[j]).tan_phi, pf, g.rmin))
      mark_breaking(i, j, l);    // this step's force stands; it breaks at the next step
    if (bonded && fail_by_stress) bonded_pairs.push_back({i, j, p});

    add_to(f[i], pf.total);
    if (j < nlocal) add_to(f[j], -pf.total);
    add_torques(torque[i], j < nlocal ? torque[j] : nullptr, g, pf);
    if (stress_requested)
      add_moments(moment_i, g.q_i, j < nlocal ? stress[j] : nullptr, g.q_j, g.n, pf.total);
    if (evflag)
      ev_tally_xyz(i, j, nlocal, 0, pf.energy, 0.0, pf.total[0], pf.total[1], pf.total[2], -del[0],
                   -del[1], -del[2]);
  };
  for_each_neighbor_pair(visit, [&](int i) {
    if (!stress_requested) return;
    for (int c = 0; c < 6; c++) stress[i][c] += moment_i[c], moment_i[c] = 0.0;
  });
  if (stress_requested)
    for (int i = 0; i < nlocal; i++) {
      const double volume = 4.0 / 3.0 * MCA::PI * radius[i] * radius[i] * radius[i];
      const double s = solid_fraction / volume;
      for (int c = 0; c < 6; c++) stress[i][c] *= s;
    }
}

/* ----------------------------------------------------------------------
   i's entry of every pair takes the shear history of its link, and j's entry of an owned
   pair i's histories with the roles swapped; the rotation histories only where their springs
   act (elsewhere they stay as they were on both sides)
------------------------------------------------------------------------- */

void PairMCA::store_pair_histories()
{
  if (!histories_pending) return;
  histories_pending = false;
  const int *type = atom->type;
  for_each_neighbor_pair([&](int i, int j, int p) {
    const PairLink &l = links[p];
    // pass 2 advanced only bonds and contacts
    if (l.mi < 0 || !(l.state & (Entry::BONDED | Entry::CONTACT))) return;
    Entry &ei = avec->entry(i, l.mi);
    for (int d = 0; d < 3; d++) ei.gamma[d] = l.gamma[d];
    if (l.mj < 0) return;
    const Coeffs &c = param[type[i]][type[j]];
    const bool rotation = ei.bonded() ? (c.bend > 0.0 || c.twist > 0.0) : c.mu_r > 0.0;
    mirror_histories(ei, avec->entry(j, l.mj), rotation);
  });
}

void PairMCA::store_pair_histories(Force *force)
{
  if (auto *pair = dynamic_cast<PairMCA *>(force->pair)) pair->store_pair_histories();
}

// a bond whose strength this step's forces exceeded: both entries and the link
void PairMCA::mark_breaking(int i, int j, PairLink &l)
{
  avec->entry(i, l.mi).state |= Entry::BREAKING;
  if (l.mj >= 0) avec->entry(j, l.mj).state |= Entry::BREAKING;
  l.state |= Entry::BREAKING;
}

/* ----------------------------------------------------------------------
   break stress|mohr, after the forces of a step, on the pair's stress: the mean
   (sigma_i + sigma_j) / 2 of the two automata's stresses (the same on both ranks of a boundary
   pair).  stress: a bond breaks when the Drucker-Prager equivalent stress sigma_eq = (1 + a)/2
   sigma_vM + 3 (a - 1)/2 sigma_mean, a = sigma_c / sigma_t (equal to sigma_c in uniaxial
   compression and in uniaxial tension to sigma_t), reaches sigma_c.  mohr: when the largest
   principal stress reaches sigma_t or the Mohr circle of the largest and smallest ones touches
   the envelope tau = c - sigma_n tan(phi) (MCA::mohr_coulomb_exceeded).
------------------------------------------------------------------------- */

bool PairMCA::pair_stress_exceeded(const Coeffs &c, const double *pair_stress, double cos_phi,
                                   double sin_phi)
{
  if (c.failure == FAIL_STRESS) {
    const double a = c.sigma_c / c.sigma_t;
    const double equivalent = 0.5 * (1.0 + a) * MCA::von_mises_stress(pair_stress) +
                              1.5 * (a - 1.0) * MCA::mean_stress(pair_stress);
    return equivalent >= c.sigma_c;
  }
  // most pairs are far from the envelope: bounds from the invariants before the eigenvalues
  if (MCA::mohr_coulomb_surely_safe(MCA::mean_stress(pair_stress), MCA::deviator_J2(pair_stress),
                                    c.sigma_t, c.cohesion, cos_phi, sin_phi))
    return false;
  double s_max, s_min;
  MCA::principal_stress_range(pair_stress, s_max, s_min);
  return MCA::mohr_coulomb_exceeded(s_max, s_min, c.sigma_t, c.cohesion, cos_phi, sin_phi);
}

// cluster_stress of the owned automata, then of the ghosts (forward comm); needs the ghosts'
// stresses.  A pair with a ghost partner is listed on both ranks (newton-off pairing), so each
// rank adds what its owned automata need.
void PairMCA::average_over_clusters()
{
  const int nlocal = atom->nlocal;
  const double *radius = atom->radius;
  auto volume = [&](int i) { return radius[i] * radius[i] * radius[i]; };    // up to 4 pi / 3
  std::vector<double> weight(nlocal);
  for (int i = 0; i < nlocal; i++) {
    weight[i] = volume(i);
    for (int d = 0; d < 6; d++) cluster_stress[i][d] = weight[i] * stress[i][d];
  }
  // bonded_pairs comes in the list's order of i: i's sums are kept here until i changes
  double sum_i[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, weight_i = 0.0;
  const size_t npairs = bonded_pairs.size();
  for (size_t k = 0; k < npairs; k++) {
    const int i = bonded_pairs[k].i, j = bonded_pairs[k].j;
    const double vi = volume(i), vj = volume(j);
    for (int d = 0; d < 6; d++) sum_i[d] += vj * stress[j][d];
    weight_i += vj;
    if (j < nlocal) {
      for (int d = 0; d < 6; d++) cluster_stress[j][d] += vi * stress[i][d];
      weight[j] += vi;
    }
    if (k + 1 == npairs || bonded_pairs[k + 1].i != i) {
      for (int d = 0; d < 6; d++) cluster_stress[i][d] += sum_i[d], sum_i[d] = 0.0;
      weight[i] += weight_i;
      weight_i = 0.0;
    }
  }
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 6; d++) cluster_stress[i][d] /= weight[i];
  forward_stage = FORWARD_CLUSTER_STRESS;
  MCACompat::forward_comm_pair(comm, this);
  forward_stage = FORWARD_PRESSURE;
}

/* ----------------------------------------------------------------------
   The safe (unbroken) side of either envelope is convex in stress space: the largest
   principal stress and the Mohr-Coulomb function (1 + sin phi)/2 s_max - (1 - sin phi)/2 s_min
   are convex functions of the tensor, and so is the Drucker-Prager equivalent stress (a norm of
   the deviator plus the mean).  The mean of two tensors strictly inside is strictly inside: a
   pair whose two automata are each inside the pair's own envelope cannot break, and only the
   others need the pair's stress.  inside[i] holds that for every owned and ghost automaton
   (ghosts: from their communicated tensors, so every rank decides alike).
------------------------------------------------------------------------- */

void PairMCA::mark_automata_inside()
{
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  inside.assign(nall, 0);
  for (int i = 0; i < nall; i++) {
    const Coeffs &c = param[type[i]][type[i]];
    if (c.failure != FAIL_STRESS && c.failure != FAIL_MOHR) continue;
    const double *sigma = c.failure == FAIL_MOHR ? cluster_stress[i] : stress[i];
    const FrictionAngle &f = friction_of(type[i], type[i]);
    inside[i] = !pair_stress_exceeded(c, sigma, f.cos_phi, f.sin_phi);
  }
}

// type pairs whose criterion is that of both types' own pairs (same kind and parameters)
void PairMCA::find_shared_envelopes()
{
  const int n = atom->ntypes;
  shared_envelope.assign((n + 1) * (n + 1), 0);
  auto same = [](const Coeffs &a, const Coeffs &b) {
    return a.failure == b.failure && a.sigma_t == b.sigma_t && a.cohesion == b.cohesion &&
           a.phi == b.phi && a.sigma_c == b.sigma_c;
  };
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++)
      shared_envelope[i * (n + 1) + j] =
          same(param[i][j], param[i][i]) && same(param[i][j], param[j][j]);
  envelopes_stale = false;
}

void PairMCA::break_by_stress()
{
  forward_stage = FORWARD_STRESS;
  MCACompat::forward_comm_pair(comm, this);
  forward_stage = FORWARD_PRESSURE;
  if (fail_by_mohr) average_over_clusters();
  if (envelopes_stale) find_shared_envelopes();
  mark_automata_inside();
  const int *type = atom->type;
  const int stride = atom->ntypes + 1;
  for (const BondedPair &b : bonded_pairs) {
    const int i = b.i, j = b.j;
    const int shared = shared_envelope[type[i] * stride + type[j]];
    if (shared && inside[i] && inside[j]) continue;
    const Coeffs &c = param[type[i]][type[j]];
    if (c.failure != FAIL_STRESS && c.failure != FAIL_MOHR) continue;
    double **automaton_stress = c.failure == FAIL_MOHR ? cluster_stress : stress;
    double pair_stress[6];
    for (int d = 0; d < 6; d++)
      pair_stress[d] = 0.5 * (automaton_stress[i][d] + automaton_stress[j][d]);
    const FrictionAngle &f = friction_of(type[i], type[j]);
    if (!pair_stress_exceeded(c, pair_stress, f.cos_phi, f.sin_phi)) continue;
    mark_breaking(i, j, links[b.p]);    // breaks at the next force evaluation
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
  const int m = (i < atom->nlocal) ? av->find_entry(i, atom->tag[j]) : -1;
  double reference = radsum;
  if (m >= 0 && av->entry(i, m).bonded())
    reference = av->entry(i, m).r0;
  else if (r >= radsum) {
    fforce = 0.0;
    return 0.0;
  }
  fforce = -c.k * (r - reference) / r;    // F_i = fforce * (x_i - x_j)
  return MCA::hooke_energy(c.k, r, reference);
}

/* ---------------------------------------------------------------------- */

// the automata's pressures (every step) or stresses (break stress|mohr) to their ghost copies
int PairMCA::pack_forward_comm(int n, int *sendlist, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  if (forward_stage != FORWARD_PRESSURE) {
    double **tensor = forward_stage == FORWARD_STRESS ? stress : cluster_stress;
    int m = 0;
    for (int k = 0; k < n; k++)
      for (int d = 0; d < 6; d++) buf[m++] = tensor[sendlist[k]][d];
    return m;
  }
  for (int k = 0; k < n; k++) buf[k] = pressure[sendlist[k]];
  return n;
}

void PairMCA::unpack_forward_comm(int n, int first, double *buf)
{
  if (forward_stage != FORWARD_PRESSURE) {
    double **tensor = forward_stage == FORWARD_STRESS ? stress : cluster_stress;
    int m = 0;
    for (int i = first; i < first + n; i++)
      for (int d = 0; d < 6; d++) tensor[i][d] = buf[m++];
    return;
  }
  for (int k = 0; k < n; k++) pressure[first + k] = buf[k];
}

/* ---------------------------------------------------------------------- */

void *PairMCA::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "mca_pressure") == 0) return (void *)pressure;
  if (strcmp(name, "mca_strain_sum") == 0) return (void *)strain_sum;
  if (strcmp(name, "mca_nbonded") == 0) return (void *)nbonded;
  if (strcmp(name, "mca_stress") == 0) {
    dim = 2;
    return (void *)stress;
  }
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairMCA::memory_usage()
{
  return Pair::memory_usage() + double(nmax) * (14 * sizeof(double) + sizeof(int)) +
         double(maxlinks) * sizeof(PairLink);
}

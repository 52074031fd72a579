/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(mca,PairMCA);
// clang-format on
#else

#ifndef LMP_PAIR_MCA_H
#define LMP_PAIR_MCA_H

#include "mca_bond_entry.h"
#include "mca_force_terms.h"
#include "pair.h"

#include <string>

#include <vector>

namespace LAMMPS_NS {

// Movable Cellular Automata interaction (doc/pair_mca.rst, doc/mca_theory.rst): bonded pairs
// (Hooke force with breaking, many-body volume force, viscous and shear tangential forces) and
// unbonded contacts (repulsive Hooke, damping, Coulomb friction).  The per-pair state lives in
// the bond-entry lists of atom_style mca.  The neighbor list is half with newton-off pairing,
// so the owner of every automaton sees all its pairs and updates its own entries.
class PairMCA : public Pair {
 public:
  PairMCA(class LAMMPS *);
  ~PairMCA() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // per-atom volume state of owned and ghost automata (compute mca/atom reads them)
  double *strain_sum;    // sum over bonded partners of (r - r0)/r0
  int *nbonded;          // bonded partners M_i
  double *pressure;      // P_i = -chi xi_i
  // stress of each owned automaton from its pair forces, sigma_i = (1/V_i) sum_j sym(c_ij (x)
  // F_ij) (tension positive; c_ij the contact point from i's centre, V_i its volume share):
  // xx yy zz xy xz yz, computed by the force evaluations while stress_requested is set
  double **stress;
  // break mohr: each owned automaton's stress averaged with its bonded partners', weighted by
  // their volumes, sum_k V_k sigma_k / sum_k V_k over k = i and its partners (ghosts: forward
  // communicated); the pair's stress is the mean of the two automata's averages
  double **cluster_stress;
  int stress_requested;    // set by the consumers (compute mca/atom) in their init()
  bigint nbreaks;          // bonds broken here since the style was defined (sum over ranks: all)

  static constexpr double DEFAULT_SOLID_FRACTION = 0.64;

  // coefficients of one type pair (index [i][j] below)
  // failure criteria of bonds (Coeffs::failure)
  enum Failure { FAIL_STRAIN = 0, FAIL_BOND = 1, FAIL_STRESS = 2, FAIL_MOHR = 3 };
  // all doubles: written to restart files and broadcast as NPARAM doubles
  struct Coeffs {
    double k = 0.0, eps_max = 0.0, chi = 0.0, eta = 0.0, g = 0.0, mu = 0.0, eta_n = 0.0;
    double failure = FAIL_STRAIN;    // break strain|bond|stress|mohr
    double sigma_t = 0.0;     // tensile strength (bond: of the bond; stress, mohr: of the pair)
    double cohesion = 0.0;    // bond: shear strength at zero normal stress; mohr: the pair's c
    double phi = 0.0;         // bond, mohr: friction angle of the shear strength, degrees
    double sigma_c = 0.0;     // stress: uniaxial compressive strength
    double bend = 0.0;        // bond bending stiffness k_b = bend k R^2 / 4 (1: beam of radius R)
    double twist = 0.0;       // bond twisting stiffness k_t = twist (2 g / r0) R^2 / 2
    double mu_r = 0.0;        // rolling friction of contacts: |M_r| <= mu_r R* |F_n|
  };
  const Coeffs &coeffs(int itype, int jtype) const { return param[itype][jtype]; }
  double bond_cutoff() const { return max_bond_cut; }

  // Between two list builds a pair advances its shear history in its PairLink and its
  // rotation histories in the entry of the list's i side only; this writes them into i's
  // entry and (mirrored) into j's.  fix mca/bonds calls it before atoms move or are written
  // (pre_exchange, end of a run, restart and data files), and every reader of the histories
  // before it reads.
  void store_pair_histories();
  // the same for the pair style in use, if it is pair_style mca
  static void store_pair_histories(class Force *force);

 protected:
  int rebond;                // 1 = broken bonds re-form when pressed back to r <= r0
  int guard_warn = 0;        // pair_style mca guard warn: the guards warn instead of stopping
  double dt_stable = 0.0;    // 2 / w_max of the last time-step check (0: none)
  bool dt_warned = false, blowup_warned = false;    // this run has warned
  double solid_fraction;    // V_i = (4/3) pi R_i^3 / solid_fraction in the stress
  Coeffs **param;
  int **given;    // 1 = coefficients given explicitly for this type pair
  double **cut;
  double *type_maxrad;    // largest radius per type, over all atoms
  double *type_maxr0;     // largest bond r0 per type, over all entries
  double max_bond_cut;
  int nmax;
  // one neighbor pair from one list build to the next (index p in list order): where its
  // entries are, a copy of the state and r0 of i's entry, and its shear history, which pass 2
  // advances here - the pair loops read these 48 bytes per pair in order and leave the entry
  // rows (128 bytes per entry, one row per automaton) alone unless a state changes or a
  // rotation history is in use; store_pair_histories() writes the histories into the entries
  struct PairLink {
    int mi, mj;    // entry index in i's list, in j's list (owned j), or -1
    int state;     // the state bits of i's entry (every change is made to both)
    int unused;
    double r0;          // r0 of i's entry
    double gamma[3];    // shear-angle history of i's entry while the list lasts
  };
  int maxlinks;
  PairLink *links;
  bool histories_pending = false;    // the entries lag behind the links' histories (see above)
  // the friction angle phi of each type pair as the criteria use it, set by init_one
  struct FrictionAngle {
    double tan_phi = 0.0, cos_phi = 1.0, sin_phi = 0.0;
  };
  std::vector<FrictionAngle> friction;    // index itype * friction_stride + jtype
  int friction_stride = 0;                // ntypes + 1
  const FrictionAngle &friction_of(int itype, int jtype) const
  {
    return friction[itype * friction_stride + jtype];
  }

  using Entry = MCA::BondEntry;
  using Vec3 = MCA::Vec3;
  enum { FORWARD_PRESSURE, FORWARD_STRESS, FORWARD_CLUSTER_STRESS };
  class AtomVecMCA *avec = nullptr;    // the atom style, set at every compute()

  // what pass 2 knows of a pair: n from i to j, r, R_i + R_j, dv = v_j - v_i, the tangential
  // slip velocity, lever arms, P A of both automata (bonded pairs)
  // the relative spin dw = w_j - w_i and the smaller radius and R_i R_j / (R_i + R_j) (moments)
  struct PairGeometry {
    Vec3 n, dv, dv_t, dw;
    double r = 0.0, radsum = 0.0, q_i = 0.0, q_j = 0.0, pa_i = 0.0, pa_j = 0.0;
    double rmin = 0.0, reff = 0.0;
  };
  // force on i (on j the opposite), its tangential part (torques), pair energy; of a bond
  // also its elastic normal force (tension positive) and shear-spring force
  // and the couple of the relative rotation (bending/twisting springs of a bond, rolling
  // friction of a contact) on i (on j the opposite), with a bond's bending and twisting moments
  struct PairForce {
    Vec3 total, tangential, shear_elastic, couple = Vec3::Zero();
    bool coupled = false;    // couple set (a bending/twisting or rolling spring acts)
    double energy = 0.0, normal_elastic = 0.0, bending = 0.0, twisting = 0.0, couple_energy = 0.0;
  };

  void allocate();
  void grow_peratom();
  template <typename Visit> void for_each_neighbor_pair(Visit &&visit);
  template <typename Visit, typename Done> void for_each_neighbor_pair(Visit &&visit, Done &&done);
  void link_entries();
  void update_bond_states();
  void report_unseen_bond();
  void compute_pressures(int eflag);
  void compute_forces(int eflag, double dt);
  static inline void add_torques(double *torque_i, double *torque_j, const PairGeometry &g,
                                 const PairForce &pf);
  static inline void add_moments(double *sigma_i, double q_i, double *sigma_j, double q_j,
                                 const Vec3 &n, const Vec3 &force);
  // break bond: the largest normal or shear stress on the bond's cross-section (forces and
  // moments) reaches its strength
  static inline bool bond_strength_exceeded(const Coeffs &c, double tan_phi, const PairForce &pf,
                                            double rmin);
  // j's entry holds the histories of i's with the roles swapped: the opposite shear and
  // bending angles, the same twist (the integral of (w_j - w_i) . n_ij is that of
  // (w_i - w_j) . n_ji)
  static void mirror_histories(const Entry &from, Entry &to, bool rotation)
  {
    for (int d = 0; d < 3; d++) to.gamma[d] = -from.gamma[d];
    if (!rotation) return;
    for (int d = 0; d < 3; d++) to.rolling[d] = -from.rolling[d];
    to.twist = from.twist;
  }
  static bool pair_stress_exceeded(const Coeffs &c, const double *pair_stress, double cos_phi,
                                   double sin_phi);
  void average_over_clusters();
  void mark_automata_inside();
  void find_shared_envelopes();
  void break_by_stress();
  // the bonded pairs of this step's force evaluation (break stress|mohr), neighbor pair index p
  struct BondedPair {
    int i, j, p;
  };
  std::vector<BondedPair> bonded_pairs;
  std::vector<char> inside;                // per automaton: strictly inside its type's envelope
  std::vector<char> shared_envelope;       // per type pair: its criterion is both types' own
  bool envelopes_stale = true;             // coefficients changed since shared_envelope was made
  int fail_by_stress = 0;                  // 1 if any type pair uses break stress|mohr
  int fail_by_mohr = 0;                    // 1 if any type pair uses break mohr
  int forward_stage = FORWARD_PRESSURE;    // what the forward communication carries

  static void set_link(PairLink &l, const Entry *e);    // state, r0, history of e (or none)
  void mark_breaking(int i, int j, PairLink &l);
  bool track_contact(int i, int j, PairLink &l, bool touching);
  inline __attribute__((always_inline)) PairForce pair_force(const Coeffs &c, const PairGeometry &g,
                                                             bool bonded, PairLink &l, Entry &e,
                                                             double dt, int eflag) const;
  inline __attribute__((always_inline)) void bond_couple(const Coeffs &c, const PairGeometry &g,
                                                         Entry &e, double dt, PairForce &out) const;
  inline __attribute__((always_inline)) void rolling_couple(const Coeffs &c, const PairGeometry &g,
                                                            double fn, Entry &e, double dt,
                                                            PairForce &out) const;
  void set_coeffs(int ilo, int ihi, int jlo, int jhi, const Coeffs &c);
  void read_material_file(int narg, char **arg);
  void check_material_units(const std::string &text, const char *name);
  Coeffs mixed_coeffs(int i, int j) const;    // mixing rule of two types' own coefficients
  void check_automata();
  void check_time_step();
  void check_finite_forces();
  int settings_choice(int iarg, int narg, char **arg, const char *first, const char *second);
  void check_bonds_seen();
};

}    // namespace LAMMPS_NS

#endif
#endif

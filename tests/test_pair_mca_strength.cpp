/* ----------------------------------------------------------------------
   pair_style mca: the bond strength criteria (break bond, break stress), the bending and
   twisting springs of bonds and the rolling friction of contacts, against the formulas of
   doc/pair_mca.rst.  Pairs are driven by fix move (prescribed motion, no integration of the
   pair), so the load at every step is known exactly: a bond must break at the first step whose
   load reaches its strength (the break takes effect at the next force evaluation), never
   before.  Blocks of automata check energy (second order in dt) and angular momentum.
------------------------------------------------------------------------- */

#include "mca_test_lammps.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "compute.h"
#include "domain.h"
#include "force.h"
#include "input.h"
#include "math_const.h"
#include "modify.h"
#include "pair_mca.h"
#include "update.h"
#include "variable.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
using MCATest::num;

namespace {
constexpr double K = 100.0, DT = 1e-3, R = 0.5;
const double AREA = MY_PI * R * R, INERTIA = 0.25 * AREA * R * R;    // S, I of the bond
}    // namespace

class PairMCAStrength : public MCATest::LammpsTest {
 protected:
  AtomVecMCA *avec() { return dynamic_cast<AtomVecMCA *>(lmp->atom->avec); }

  // a bonded dimer along x at contact (r0 = 1), both atoms under fix move (atom 1 at rest,
  // atom 2 by `motion`), pair coefficients `coeffs`
  void make_driven_dimer(const std::string &coeffs, const std::string &motion, bool bond = true)
  {
    commands({"units lj", "atom_style mca", "boundary f f f", "comm_modify vel yes",
              "region box block -5 5 -5 5 -5 5", "create_box 1 box",
              "create_atoms 1 single 0 0 0 units box", "create_atoms 1 single 1 0 0 units box",
              "set atom * diameter 1.0 density 1.0", "pair_style mca", "pair_coeff 1 1 " + coeffs,
              "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes"});
    if (bond) command("mca_bonds create all all tol 0.01");
    commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0 units box",
              "fix drive two move " + motion + " units box", "timestep " + num(DT)});
  }
  // bonded entries of all atoms (2 per bond)
  long long bonded_entries()
  {
    long long n = 0;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int m = 0; m < avec()->nentries(i); m++) n += avec()->entries(i)[m].bonded() ? 1 : 0;
    return MCATest::sum_all(n);
  }
  // the step count after which the load of a bond driven from zero at a constant rate first
  // reaches the strength: load(n) = rate * n * DT
  static long first_step_reaching(double strength, double rate)
  {
    return long(std::ceil(strength / (rate * DT) - 1e-9));
  }
  // the bond must be intact after step n_reach (the load reaches the strength at that step's
  // force evaluation) and broken one step later
  void expect_break_at(long n_reach)
  {
    command("run " + std::to_string(n_reach) + " post no");
    EXPECT_EQ(bonded_entries(), 2) << "broken before its strength was reached";
    command("run 1 post no");
    EXPECT_EQ(bonded_entries(), 0) << "intact one step after its strength was reached";
  }
};

/* ----------------------------------------------------------------------
   break bond in tension: F_n = k (r - r0) reaches sigma_t S (chi = 0)
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, BondBreaksWhenTensileStressReachesStrength)
{
  const double sigma_t = 2.0, v = 0.01;
  make_driven_dimer("k 100 eps_max 0.5 break bond sigma_t 2 c 1e9", "linear " + num(v) + " 0 0");
  expect_break_at(first_step_reaching(sigma_t * AREA, K * v));
}

/* ----------------------------------------------------------------------
   break bond in shear: the shear spring g Gamma, Gamma = (2/r0) s for a slip s = v t, reaches
   c S (no normal stress: phi does not count); then under compression the strength rises by
   sigma_n tan(phi)
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, BondBreaksWhenShearStressReachesMohrCoulomb)
{
  const double g = 2000.0, c = 3.0, v = 0.01;
  make_driven_dimer("k 100 eps_max 0.5 g 2000 break bond sigma_t 1e9 c 3 phi 30",
                    "linear 0 " + num(v) + " 0");
  // shear force (2 g / r0) v t with r0 = 1; the pair turns by the slip (6e-4 rad at the
  // break), which shortens the tangential slip rate by a relative 2e-7, well inside the
  // 0.16 % by which the estimated step's load exceeds the strength
  expect_break_at(first_step_reaching(c * AREA, 2.0 * g * v));
}

TEST_F(PairMCAStrength, CompressionRaisesTheShearStrength)
{
  // a bond made at an overlap delta with r0 = R_i + R_j carries the compression k delta,
  // sigma_n = k delta / S; sheared at the same rate with phi = 0 and phi = 30 deg, it breaks
  // at slips in the ratio (c + sigma_n tan phi) / c (sigma_n changes by < 1 % over the slip:
  // tolerance 0.04, two steps of the ~60 to the break)
  const double c = 3.0, delta = 0.01, v = 0.01, tan_phi = std::tan(30.0 * MY_PI / 180.0);
  long steps_to_break[2] = {0, 0};
  for (int variant : {0, 1}) {
    if (variant) command("clear");
    commands({"units lj",
              "atom_style mca",
              "boundary f f f",
              "comm_modify vel yes",
              "region box block -5 5 -5 5 -5 5",
              "create_box 1 box",
              "create_atoms 1 single 0 0 0 units box",
              "create_atoms 1 single " + num(1.0 - delta) + " 0 0 units box",
              "set atom * diameter 1.0 density 1.0",
              "pair_style mca",
              std::string("pair_coeff 1 1 k 100 eps_max 0.5 g 2000 break bond sigma_t 1e9 c 3") +
                  (variant ? " phi 30" : ""),
              "neighbor 0.3 bin",
              "neigh_modify every 1 delay 0 check yes",
              "mca_bonds create all all tol 0.01 r0 contact",
              "group one id 1",
              "group two id 2",
              "fix hold one move linear 0 0 0 units box",
              "fix drive two move linear 0 " + num(v) + " 0 units box",
              "timestep " + num(DT),
              "run 0 post no"});
    while (bonded_entries() > 0 && steps_to_break[variant] < 1000) {
      command("run 1 post no");
      steps_to_break[variant]++;
    }
  }
  ASSERT_LT(steps_to_break[1], 1000);
  const double sigma_n = K * delta / AREA;
  EXPECT_NEAR(double(steps_to_break[1]) / steps_to_break[0], (c + sigma_n * tan_phi) / c, 0.04);
}

/* ----------------------------------------------------------------------
   bending: atom 2 spins in place about y at w, the bending angle is w t, the moment
   k_b w t with k_b = bend k R^2 / 4, the outer fibre's stress M R / I reaches sigma_t
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, BondBreaksWhenBendingStressReachesStrength)
{
  const double bend = 0.8, sigma_t = 2.0, w = 0.05;
  const double period = 2.0 * MY_PI / w;
  make_driven_dimer("k 100 eps_max 0.5 break bond sigma_t 2 c 1e9 bend 0.8",
                    "rotate 1 0 0 0 1 0 " + num(period));
  const double k_bend = bend * K * R * R / 4.0;
  expect_break_at(first_step_reaching(sigma_t * INERTIA / R, k_bend * w));
}

/* ----------------------------------------------------------------------
   the bending couple: k_b theta on the resting atom along the spin axis, the opposite on the
   spinning one (a pure couple: no force), energy 1/2 k_b theta^2 tallied as pair energy
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, BendingCoupleAndEnergy)
{
  const double bend = 0.8, twist = 0.5, w = 0.05, g = 20.0;
  const double period = 2.0 * MY_PI / w;
  for (int axis : {1, 0}) {    // y: bending, x (the bond axis): twisting
    if (axis == 0) command("clear");
    const std::string spin = axis == 1 ? "0 1 0" : "1 0 0";
    // bending alone (g = 0: the spinning atom's contact point slides, a shear spring would
    // join in); twisting needs g (k_t scales with the shear stiffness) and has no slip
    make_driven_dimer(axis == 1 ? "k 100 eps_max 0.5 bend 0.8" : "k 100 eps_max 0.5 g 20 twist 0.5",
                      "rotate 1 0 0 " + spin + " " + num(period));
    commands({"compute pe all pe", "thermo_style custom step c_pe", "run 100 post no"});
    const double theta = w * 100 * DT;
    const double k = axis == 1 ? bend * K * R * R / 4.0 : twist * (2.0 * g / 1.0) * R * R / 2.0;
    double local[4] = {0, 0, 0, 0}, torque[4];
    for (int i = 0; i < lmp->atom->nlocal; i++)
      if (lmp->atom->tag[i] == 1) {
        for (int d = 0; d < 3; d++) local[d] = lmp->atom->torque[i][d];
        local[3] =
            lmp->atom->f[i][0] * lmp->atom->f[i][0] + lmp->atom->f[i][1] * lmp->atom->f[i][1];
      }
    MPI_Allreduce(local, torque, 4, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    // the couple on the resting atom, along the spin axis; no force; the spring's energy
    EXPECT_NEAR(torque[axis], k * theta, 1e-12 * k * theta) << "axis " << axis;
    EXPECT_NEAR(torque[3], 0.0, 1e-24) << "axis " << axis;
    Compute *pe = lmp->modify->compute[lmp->modify->find_compute("pe")];
    EXPECT_NEAR(pe->compute_scalar(), 0.5 * k * theta * theta, 1e-9 * k * theta * theta)
        << "axis " << axis;
  }
}

/* ----------------------------------------------------------------------
   rolling friction: two unbonded spheres pressed together (overlap delta, F_n = k delta),
   one spinning about y: the couple k_r theta (k_r = 2.25 k mu_r^2 R*^2) until it reaches
   mu_r R* F_n, where it stays (R* = R/2)
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, RollingFrictionIsCappedAtMuRRFn)
{
  const double mu_r = 0.3, delta = 0.01, w = 0.05, reff = 0.25;
  const double period = 2.0 * MY_PI / w;
  commands(
      {"units lj", "atom_style mca", "boundary f f f", "comm_modify vel yes",
       "region box block -5 5 -5 5 -5 5", "create_box 1 box",
       "create_atoms 1 single 0 0 0 units box",
       "create_atoms 1 single " + num(1.0 - delta) + " 0 0 units box",
       "set atom * diameter 1.0 density 1.0", "pair_style mca",
       "pair_coeff 1 1 k 100 eps_max 0.5 mu_r 0.3", "neighbor 0.3 bin", "group one id 1",
       "group two id 2", "fix hold one move linear 0 0 0 units box",
       "fix drive two move rotate " + num(1.0 - delta) + " 0 0 0 1 0 " + num(period) + " units box",
       "timestep " + num(DT)});
  const double k_roll = 2.25 * K * mu_r * mu_r * reff * reff, cap = mu_r * reff * K * delta;
  auto couple_on_one = [&]() {
    double local = 0.0, global = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      if (lmp->atom->tag[i] == 1) local = lmp->atom->torque[i][1];
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return global;
  };
  const long n_elastic = 10;
  command("run " + std::to_string(n_elastic) + " post no");
  EXPECT_NEAR(couple_on_one(), k_roll * w * n_elastic * DT, 1e-12 * cap);    // elastic, below cap
  const long n_slide = long(2.0 * cap / (k_roll * w * DT));
  command("run " + std::to_string(n_slide) + " post no");
  EXPECT_NEAR(couple_on_one(), cap, 1e-12 * cap);    // sliding at the cap
}

/* ----------------------------------------------------------------------
   break stress: a periodic fcc crystal strained uniaxially (affine, change_box remap): every
   automaton has the same stress; the bonds are flagged to break exactly when the
   Drucker-Prager equivalent stress of the pair, (1 + a)/2 sigma_vM + 3 (a - 1)/2 sigma_mean,
   a = sigma_c / sigma_t, reaches sigma_c, and break at the next force evaluation
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, StressCriterionBreaksAtTheDruckerPragerSurface)
{
  const double sigma_t = 1e-3, sigma_c = 5e-3;
  commands({"units lj", "atom_style mca maxbond 24", "boundary p p p", "comm_modify vel yes",
            "lattice fcc 1.4142135623730951", "region box block 0 3 0 3 0 3", "create_box 1 box",
            "create_atoms 1 box", "set atom * diameter 1.0 density 1.0", "pair_style mca",
            "pair_coeff 1 1 k 100 eps_max 0.5 chi 20 break stress sigma_t " + num(sigma_t) +
                " sigma_c " + num(sigma_c),
            "neighbor 0.3 bin", "mca_bonds create all all tol 0.01", "compute mca all mca/atom",
            "thermo_style custom step pe", "timestep 1e-6", "fix nve all nve/sphere"});
  auto *pair = dynamic_cast<PairMCA *>(lmp->force->pair);
  const long long bonds = bonded_entries();
  ASSERT_GT(bonds, 0);
  const double a = sigma_c / sigma_t;
  bool crossed = false;
  for (int step = 1; step <= 40 && !crossed; step++) {
    command("change_box all x scale 1.00002 remap");
    command("run 0 post no");
    // the largest equivalent stress of any automaton (all equal to round-off)
    double local = -1e300, equivalent = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      const double *sigma = pair->stress[i];
      const double mean = (sigma[0] + sigma[1] + sigma[2]) / 3.0;
      const double dxx = sigma[0] - mean, dyy = sigma[1] - mean, dzz = sigma[2] - mean;
      const double vm =
          std::sqrt(1.5 * (dxx * dxx + dyy * dyy + dzz * dzz) +
                    3.0 * (sigma[3] * sigma[3] + sigma[4] * sigma[4] + sigma[5] * sigma[5]));
      local = std::max(local, 0.5 * (1.0 + a) * vm + 1.5 * (a - 1.0) * mean);
    }
    MPI_Allreduce(&local, &equivalent, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    long long flagged = 0;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int m = 0; m < avec()->nentries(i); m++) flagged += avec()->entries(i)[m].breaking();
    flagged = MCATest::sum_all(flagged);
    if (equivalent < sigma_c * (1.0 - 1e-9)) {
      EXPECT_EQ(flagged, 0) << "step " << step << ": sigma_eq " << equivalent;
    } else if (equivalent >= sigma_c * (1.0 + 1e-9)) {
      EXPECT_EQ(flagged, bonds) << "step " << step << ": sigma_eq " << equivalent;
      crossed = true;
    }
  }
  ASSERT_TRUE(crossed) << "the strain never reached the criterion";
  command("run 1 post no");
  EXPECT_EQ(bonded_entries(), 0);
}

/* ----------------------------------------------------------------------
   break mohr: the same crystal pulled in small steps (the tension cut-off: the largest
   principal stress reaches sigma_t) and squeezed (the Mohr circle of the largest and smallest
   principal stresses touches tau = c - sigma_n tan(phi)), each over several steps below the
   envelope first; the principal stresses from Eigen's eigensolver, not the style's closed form
------------------------------------------------------------------------- */

class PairMCAMohr : public PairMCAStrength, public ::testing::WithParamInterface<double> {};

TEST_P(PairMCAMohr, BondsBreakAtTheMohrCoulombEnvelope)
{
  const double scale = GetParam();    // per step: > 1 pulls, < 1 squeezes
  const double sigma_t = 1e-3, cohesion = 1.5e-3, phi = 10.0;
  const double phi_rad = phi * MCA::PI / 180.0;
  commands({"units lj", "atom_style mca maxbond 24", "boundary p p p", "comm_modify vel yes",
            "lattice fcc 1.4142135623730951", "region box block 0 3 0 3 0 3", "create_box 1 box",
            "create_atoms 1 box", "set atom * diameter 1.0 density 1.0", "pair_style mca",
            "pair_coeff 1 1 k 100 eps_max 0.5 chi 20 break mohr sigma_t " + num(sigma_t) + " c " +
                num(cohesion) + " phi " + num(phi),
            "neighbor 0.3 bin", "mca_bonds create all all tol 0.01", "compute mca all mca/atom",
            "thermo_style custom step pe", "timestep 1e-6", "fix nve all nve/sphere"});
  auto *pair = dynamic_cast<PairMCA *>(lmp->force->pair);
  const long long bonds = bonded_entries();
  ASSERT_GT(bonds, 0);
  bool crossed = false;
  for (int step = 1; step <= 150 && !crossed; step++) {
    command("change_box all x scale " + num(scale) + " remap");
    command("run 0 post no");
    // how far the most loaded automaton is past the envelope (all equal to round-off), as
    // the larger of s_max / sigma_t and tau_max / (c cos(phi) - sin(phi) sigma_mean)
    double local = -1e300, load = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      const double *s = pair->stress[i];
      Eigen::Matrix3d m;
      m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
      const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
      const double tension = ev[2] / sigma_t;
      const double shear =
          0.5 * (ev[2] - ev[0]) /
          (cohesion * std::cos(phi_rad) - std::sin(phi_rad) * 0.5 * (ev[2] + ev[0]));
      local = std::max(local, std::max(tension, shear));
    }
    MPI_Allreduce(&local, &load, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    long long flagged = 0;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int m = 0; m < avec()->nentries(i); m++) flagged += avec()->entries(i)[m].breaking();
    flagged = MCATest::sum_all(flagged);
    if (load < 1.0 - 1e-9) {
      EXPECT_EQ(flagged, 0) << "step " << step << ": load " << load;
    } else if (load >= 1.0 + 1e-9) {
      EXPECT_EQ(flagged, bonds) << "step " << step << ": load " << load;
      EXPECT_GT(step, 3) << "the envelope must be reached after steps below it";
      crossed = true;
    }
  }
  ASSERT_TRUE(crossed) << "the strain never reached the envelope";
  command("run 1 post no");
  EXPECT_EQ(bonded_entries(), 0);
}

INSTANTIATE_TEST_SUITE_P(PullAndSqueeze, PairMCAMohr, ::testing::Values(1.000001, 0.999999));

/* ----------------------------------------------------------------------
   break mohr judges a pair by its automata's cluster stresses: each automaton's stress
   averaged with its bonded partners', weighted by their volumes R^3.  A disordered block
   (polydisperse, displaced fcc sites), bonded, then displaced at random (the automata's
   stresses differ) on any rank count:
   cluster_stress of every owned automaton against that average recomputed here from the
   automata's stresses and bond lists (ghost partners' stresses are forward-communicated)
------------------------------------------------------------------------- */

TEST_F(PairMCAStrength, MohrClusterStressIsTheVolumeWeightedMeanOverBondedPartners)
{
  commands({"units lj", "atom_style mca maxbond 24", "boundary s s s", "comm_modify vel yes",
            "atom_modify map array", "lattice fcc 1.4142135623730951",
            "region box block 0 4 0 4 0 4", "create_box 1 box", "create_atoms 1 box",
            "variable dia atom 0.9+0.2*random(0,1,4711)", "set atom * diameter v_dia",
            "set atom * density 1.0", "displace_atoms all random 0.03 0.03 0.03 99 units box",
            "pair_style mca",
            "pair_coeff 1 1 k 100 eps_max 0.5 chi 20 break mohr sigma_t 1e9 c 1e9 phi 10",
            "neighbor 0.3 bin", "mca_bonds create all all tol 0.15",
            "displace_atoms all random 0.01 0.01 0.01 7 units box", "run 0 post no"});
  auto *pair = dynamic_cast<PairMCA *>(lmp->force->pair);
  auto *atom = lmp->atom;
  ASSERT_GT(bonded_entries(), 4 * atom->natoms);
  double largest_deviation = 0.0, worst = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    auto volume = [&](int k) { return std::pow(atom->radius[k], 3); };
    double sum[6], weight = volume(i);
    for (int d = 0; d < 6; d++) sum[d] = weight * pair->stress[i][d];
    for (int m = 0; m < avec()->nentries(i); m++) {
      const auto &e = avec()->entries(i)[m];
      if (!e.bonded()) continue;
      const int j = atom->map(e.partner);
      ASSERT_GE(j, 0) << "partner " << e.partner << " of atom " << atom->tag[i];
      for (int d = 0; d < 6; d++) sum[d] += volume(j) * pair->stress[j][d];
      weight += volume(j);
    }
    for (int d = 0; d < 6; d++) {
      const double scale = std::fabs(pair->stress[i][0]) + std::fabs(pair->stress[i][1]) +
                           std::fabs(pair->stress[i][2]);
      worst = std::max(worst, std::fabs(pair->cluster_stress[i][d] - sum[d] / weight) / scale);
      largest_deviation =
          std::max(largest_deviation, std::fabs(pair->stress[i][d] - sum[d] / weight) / scale);
    }
  }
  EXPECT_LT(worst, 1e-12);
  // the average differs from the automata's own stresses (else the test proves nothing)
  double any = 0.0;
  MPI_Allreduce(&largest_deviation, &any, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_GT(any, 0.1);
}

/* ----------------------------------------------------------------------
   undamped bonded block with bending and twisting springs, spinning: energy conserved to
   second order in dt (the fluctuation shrinks ~4x when dt halves), angular momentum
   (orbital + spin) to round-off (the couples are equal and opposite)
------------------------------------------------------------------------- */

class PairMCARotationBlock : public PairMCAStrength {
 protected:
  // max |E - E0| / E0 over the run, and the largest |L - L0| / |L0|
  std::pair<double, double> run_block(double dt, int nsteps)
  {
    command("clear");
    commands({"units lj",
              "atom_style mca maxbond 24",
              "boundary s s s",
              "comm_modify vel yes",
              "lattice fcc 1.4142135623730951",
              "region box block 0 3 0 3 0 3",
              "create_box 1 box",
              "create_atoms 1 box",
              "set atom * diameter 1.0 density 1.0",
              "pair_style mca",
              "pair_coeff 1 1 k 100 eps_max 0.5 chi 20 g 20 bend 1 twist 1",
              "neighbor 0.3 bin",
              "neigh_modify every 1 delay 0 check yes",
              "mca_bonds create all all tol 0.01",
              "velocity all create 0.01 4928459 loop geom mom yes rot yes",
              "variable wx atom 0.2*sin(12.3*x+2.1*y)",
              "variable wy atom 0.2*cos(7.7*y+z)",
              "variable wz atom 0.1*sin(3.3*z+x)",
              "set atom * omega v_wx v_wy v_wz",
              "fix nve all nve/sphere",
              "compute ke all ke",
              "compute rot all erotate/sphere",
              "compute pe all pe",
              "variable Lx equal angmom(all,x)",
              "variable Ly equal angmom(all,y)",
              "variable Lz equal angmom(all,z)",
              "variable e equal c_ke+c_rot+c_pe",
              "timestep " + num(dt),
              "thermo_style custom step v_e",
              "thermo 1",
              "run 0 post no"});
    const double e0 = energy();
    const std::array<double, 3> L0 = angular_momentum();
    double worst_e = 0.0, worst_L = 0.0;
    const int chunk = nsteps / 20;
    for (int c = 0; c < 20; c++) {
      command("run " + std::to_string(chunk) + " post no");
      worst_e = std::max(worst_e, std::fabs(energy() - e0) / e0);
      const std::array<double, 3> L = angular_momentum();
      const double norm0 = std::sqrt(L0[0] * L0[0] + L0[1] * L0[1] + L0[2] * L0[2]);
      for (int d = 0; d < 3; d++) worst_L = std::max(worst_L, std::fabs(L[d] - L0[d]) / norm0);
    }
    return {worst_e, worst_L};
  }
  double energy()
  {
    const int ivar = lmp->input->variable->find("e");
    return lmp->input->variable->compute_equal(ivar);
  }
  // orbital angular momentum about the centre of mass (group function angmom) + spins
  // 2/5 m R^2 w
  std::array<double, 3> angular_momentum()
  {
    double orbital[3];
    for (int d = 0; d < 3; d++) {
      const int ivar = lmp->input->variable->find(d == 0 ? "Lx" : d == 1 ? "Ly" : "Lz");
      orbital[d] = lmp->input->variable->compute_equal(ivar);
    }
    double spin[3] = {0, 0, 0}, total[3];
    Atom *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 3; d++)
        spin[d] += 0.4 * atom->rmass[i] * atom->radius[i] * atom->radius[i] * atom->omega[i][d];
    MPI_Allreduce(spin, total, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return {orbital[0] + total[0], orbital[1] + total[1], orbital[2] + total[2]};
  }
};

TEST_F(PairMCARotationBlock, BendingAndTwistingConserveEnergyAndAngularMomentum)
{
  const auto coarse = run_block(2e-3, 4000);
  const auto fine = run_block(1e-3, 8000);
  if (me == 0)
    printf("[ rotation ] energy error %.3g (dt) %.3g (dt/2), angular momentum %.3g %.3g\n",
           coarse.first, fine.first, coarse.second, fine.second);
  EXPECT_LT(coarse.first, 1e-3) << "energy fluctuation";
  const double order = coarse.first / fine.first;
  EXPECT_GT(order, 3.0) << "energy error must fall ~4x when dt halves (second order)";
  EXPECT_LT(order, 5.5);
  EXPECT_LT(coarse.second, 1e-11) << "angular momentum";
  EXPECT_LT(fine.second, 1e-11) << "angular momentum";
}

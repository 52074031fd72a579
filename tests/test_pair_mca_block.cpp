/* ----------------------------------------------------------------------
   pair_style mca on bonded blocks: conservation laws, elastic constants of the volume
   force against the exact lattice sums of its energy, and identical results across
   MPI rank counts, processor grids, newton settings, restarts and data files.
------------------------------------------------------------------------- */

#include "mca_test_lammps.h"

#include "atom.h"
#include "atom_vec_mca.h"
#include "compute.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "math_const.h"
#include "modify.h"
#include "pair_mca.h"
#include "update.h"

#include <algorithm>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
using MCATest::num;
using MCATest::sum_all;

namespace {

const double FCC_DENSITY = std::sqrt(2.0);    // lj lattice fcc: a = (4/rho)^(1/3) = sqrt(2), d = 1

// per-atom x, v, omega on every rank, row row_of_tag[tag] (default: tag - 1); the sum over
// ranks of their disjoint rows is exact
std::vector<double> gather_state(Atom *atom, const std::vector<int> &row_of_tag = {})
{
  std::vector<double> local(9 * atom->natoms, 0.0), all(local.size());
  for (int i = 0; i < atom->nlocal; i++) {
    const int row = row_of_tag.empty() ? atom->tag[i] - 1 : row_of_tag[atom->tag[i]];
    for (int k = 0; k < 3; k++) {
      local[9 * row + k] = atom->x[i][k];
      local[9 * row + 3 + k] = atom->v[i][k];
      local[9 * row + 6 + k] = atom->omega[i][k];
    }
  }
  MPI_Allreduce(local.data(), all.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

// largest difference of two states relative to the largest magnitude of each quantity
double max_relative_difference(const std::vector<double> &a, const std::vector<double> &b)
{
  double worst = 0.0;
  for (int q = 0; q < 9; q += 3) {
    double scale = 0.0, diff = 0.0;
    for (size_t r = 0; r < a.size(); r += 9)
      for (int k = q; k < q + 3; k++) {
        scale = std::max(scale, std::fabs(a[r + k]));
        diff = std::max(diff, std::fabs(a[r + k] - b[r + k]));
      }
    if (scale > 0.0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

}    // namespace

class MCABlock : public MCATest::LammpsTest {
 protected:
  // bonded fcc block of touching automata (d = 1), nx x ny x nz cells, free boundaries
  void make_block(int nx, int ny, int nz, const std::string &coeffs, const std::string &extra = "",
                  const std::string &boundary = "f f f")
  {
    commands(
        {"units lj", "atom_style mca maxbond 24", "boundary " + boundary, "comm_modify vel yes",
         extra, "lattice fcc " + num(FCC_DENSITY),
         "region box block -2 " + std::to_string(nx + 2) + " -2 " + std::to_string(ny + 2) +
             " -2 " + std::to_string(nz + 2),
         "create_box 1 box",
         "region solid block 0 " + num(nx - 0.01) + " 0 " + num(ny - 0.01) + " 0 " + num(nz - 0.01),
         "create_atoms 1 region solid", "set atom * diameter 1.0 density 1.0", "pair_style mca",
         "pair_coeff 1 1 " + coeffs, "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes",
         "mca_bonds create all all tol 0.01"});
  }

  // reproducible random spins, the same whatever the decomposition (seeded by atom ID)
  void random_spins(double scale)
  {
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      std::mt19937 gen(1234 + lmp->atom->tag[i]);
      std::uniform_real_distribution<double> u(-scale, scale);
      for (int k = 0; k < 3; k++) lmp->atom->omega[i][k] = u(gen);
    }
  }

  double scalar(const std::string &id)
  {
    return lmp->modify->compute[lmp->modify->find_compute(id)]->compute_scalar();
  }

  // total linear momentum and angular momentum (orbital + spin) about the origin
  void momenta(Eigen::Vector3d &p, Eigen::Vector3d &l, double &p_scale)
  {
    Atom *a = lmp->atom;
    double local[7] = {0, 0, 0, 0, 0, 0, 0}, all[7];
    for (int i = 0; i < a->nlocal; i++) {
      const double m = a->rmass[i], inertia = 0.4 * m * a->radius[i] * a->radius[i];
      const Eigen::Vector3d x(a->x[i][0], a->x[i][1], a->x[i][2]);
      const Eigen::Vector3d v(a->v[i][0], a->v[i][1], a->v[i][2]);
      const Eigen::Vector3d w(a->omega[i][0], a->omega[i][1], a->omega[i][2]);
      const Eigen::Vector3d li = m * x.cross(v) + inertia * w;
      for (int k = 0; k < 3; k++) local[k] += m * v[k], local[3 + k] += li[k];
      local[6] += m * v.norm();
    }
    MPI_Allreduce(local, all, 7, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    p = Eigen::Vector3d(all[0], all[1], all[2]);
    l = Eigen::Vector3d(all[3], all[4], all[5]);
    p_scale = all[6];
  }

  // 2 x 2 x 2 cells, random velocities and spins, energy computes; dt = fraction * 2 pi / w_max
  // with w_max^2 ~ Z 2 k_eff / m = 12 * 2 * 1052 / 0.524 (k = 1000, chi = 100)
  void start_small_block(const std::string &coeffs, double fraction)
  {
    make_block(2, 2, 2, coeffs);
    random_spins(0.2);
    const double dt = fraction * 2.0 * MY_PI / std::sqrt(12 * 2 * 1052.0 / (MY_PI / 6));
    commands({"velocity all create 0.02 87287 mom yes rot yes dist gaussian",
              "fix move all nve/sphere", "timestep " + num(dt), "compute ke all ke",
              "compute erot all erotate/sphere", "compute pe all pe", "thermo_style custom step pe",
              "run 0 post no"});
  }

  // total energy sampled every `every` steps over nsteps
  std::vector<double> energy_series(int nsteps, int every)
  {
    std::vector<double> e;
    for (int s = 0; s < nsteps; s += every) {
      command("run " + std::to_string(every) + " pre no post no");
      e.push_back(scalar("ke") + scalar("erot") + scalar("pe"));
    }
    return e;
  }
};

/* ----------------------------------------------------------------------
   modal damping of bonds: with eta_n = beta k and a tangential viscosity in the same ratio to
   the shear spring (eta / r0 = beta 2 g / r0) the damping matrix is beta times the stiffness
   matrix (chi = 0), so every normal mode rings down at zeta = beta omega / 2 (stiffness-
   proportional Rayleigh damping; doc/pair_mca.rst, damping).  Reference: that formula with the
   mode's measured frequency, for the first two longitudinal modes of a free bonded bar (their
   velocity shapes cos(m pi x / L) as initial condition); log decrement of the modal coordinate
   over 8 periods.  Measured to 1e-4 (0.01249 and 0.02491); tolerance 1 %: the excitation is
   not exactly the lattice's mode (lateral contraction, end planes), what remains of the other
   modes beats on the peaks.
------------------------------------------------------------------------- */

TEST_F(MCABlock, LongitudinalModesRingDownAtStiffnessProportionalDamping)
{
  const double beta = 0.004, k = 1000.0, g = 250.0, dt = 0.002;
  std::vector<double> zeta_of_mode, omega_of_mode;
  for (int mode : {1, 2}) {
    command("clear");
    make_block(16, 2, 2,
               "k 1000 eps_max 0.3 g 250 eta_n " + num(beta * k) + " eta " + num(beta * 2.0 * g));
    // 32 planes x = n h (h = a/2): the free-free chain's mode cos(m pi (x + h/2) / (32 h))
    const double h = std::sqrt(2.0) / 2.0, length = 32 * h;
    const std::string shape =
        "cos(PI*" + std::to_string(mode) + "*(X+" + num(h / 2) + ")/" + num(length) + ")";
    auto with = [&](const std::string &x) {
      std::string s = shape;
      s.replace(s.find('X'), 1, x);
      return s;
    };
    commands({"variable vx atom 0.01*" + with("x"), "velocity all set v_vx NULL NULL units box",
              "fix x0 all store/state 0 x", "variable q atom " + with("f_x0") + "*(x-f_x0)",
              "compute q all reduce sum v_q", "fix qt all vector 1 c_q", "fix move all nve/sphere",
              "timestep " + num(dt), "thermo 0"});
    // periods: about 1.5 (mode 1) and 0.75 (mode 2) time units
    command("run " + std::to_string(mode == 1 ? 7000 : 3500) + " post no");
    Fix *qt = lmp->modify->fix[lmp->modify->find_fix("qt")];
    std::vector<double> q(qt->size_vector);
    for (int s = 0; s < qt->size_vector; s++) q[s] = qt->compute_vector(s);
    std::vector<double> t_peak, ln_peak;
    for (size_t s = 1; s + 1 < q.size(); s++)
      if (q[s] > 0.0 && q[s] > q[s - 1] && q[s] >= q[s + 1]) {
        t_peak.push_back(s * dt);
        ln_peak.push_back(std::log(q[s]));
      }
    ASSERT_GE(t_peak.size(), 8u) << "mode " << mode;
    // least squares ln(peak) = a + slope t over the peaks after the first (other modes decay)
    double n = 0, st = 0, sl = 0, stt = 0, stl = 0;
    for (size_t p = 1; p < t_peak.size(); p++) {
      n++, st += t_peak[p], sl += ln_peak[p], stt += t_peak[p] * t_peak[p];
      stl += t_peak[p] * ln_peak[p];
    }
    const double slope = (n * stl - st * sl) / (n * stt - st * st);
    const double omega_d = 2.0 * MY_PI * (t_peak.size() - 2) / (t_peak.back() - t_peak[1]);
    const double omega = std::sqrt(omega_d * omega_d + slope * slope);
    zeta_of_mode.push_back(-slope / omega);
    omega_of_mode.push_back(omega);
    EXPECT_NEAR(-slope / omega, 0.5 * beta * omega, 0.01 * 0.5 * beta * omega) << "mode " << mode;
  }
  // the damping ratio grows with the frequency (not a constant loss factor)
  EXPECT_GT(omega_of_mode[1], 1.8 * omega_of_mode[0]);
  EXPECT_NEAR(zeta_of_mode[1] / zeta_of_mode[0], omega_of_mode[1] / omega_of_mode[0],
              0.02 * omega_of_mode[1] / omega_of_mode[0]);
  if (me == 0)
    printf("  modal damping: omega %.4g %.4g, zeta %.5g %.5g (beta omega/2 %.5g %.5g)\n",
           omega_of_mode[0], omega_of_mode[1], zeta_of_mode[0], zeta_of_mode[1],
           0.5 * beta * omega_of_mode[0], 0.5 * beta * omega_of_mode[1]);
}

/* ----------------------------------------------------------------------
   undamped bonded block (Hooke + volume + shear springs): total energy, linear and
   angular momentum conserved.  Reference: Noether; tolerance for energy is the issue's
   1e-4 relative drift over 1e5 steps, momenta to accumulated round-off.
------------------------------------------------------------------------- */

TEST_F(MCABlock, UndampedBlockConservesEnergyAndMomenta)
{
  // dt = 0.005 * 2 pi / w_max keeps the bounded velocity-Verlet fluctuation, (w dt)^2 / 8 ~ 1e-4,
  // below the drift tolerance
  start_small_block("k 1000 eps_max 0.3 chi 100 g 200", 0.005);
  ASSERT_GT(lmp->atom->natoms, 30);
  Eigen::Vector3d p0, l0, p1, l1;
  double ps0, ps1;
  momenta(p0, l0, ps0);

  const auto e = energy_series(100000, 1000);
  const double e0 = e.front();
  // drift: mean of the last tenth minus mean of the first tenth (removes the bounded
  // O((w dt)^2) fluctuation of velocity Verlet)
  const size_t tenth = e.size() / 10;
  double first = 0.0, last = 0.0;
  for (size_t s = 0; s < tenth; s++) first += e[s] / tenth, last += e[e.size() - 1 - s] / tenth;
  EXPECT_LT(std::fabs(last - first), 1e-4 * std::fabs(e0));

  momenta(p1, l1, ps1);
  EXPECT_LT((p1 - p0).norm(), 1e-11 * ps0);
  EXPECT_LT((l1 - l0).norm(), 1e-10 * l0.norm());
  EXPECT_EQ(static_cast<PairMCA *>(lmp->force->pair)->nbreaks, 0) << "no bond may break here";
}

/* ----------------------------------------------------------------------
   with viscous and normal damping the total energy does not increase (beyond the
   integrator's bounded fluctuation, measured on the undamped twin of the run)
------------------------------------------------------------------------- */

TEST_F(MCABlock, DampedBlockNeverGainsEnergy)
{
  start_small_block("k 1000 eps_max 0.3 chi 100 g 200 eta 0.5 eta_n 2.0", 0.01);
  const double e0 = scalar("ke") + scalar("erot") + scalar("pe");
  const auto e = energy_series(20000, 20);
  // the undamped run fluctuates by < 1e-3 e0 at this dt (velocity Verlet, (w dt)^2 / 8)
  double highest = e0;
  for (double value : e) {
    EXPECT_LE(value, highest + 1e-3 * e0);
    highest = std::max(highest, value);
  }
  EXPECT_LT(e.back(), 0.5 * e0) << "damping must dissipate";
}

/* ----------------------------------------------------------------------
   elastic response of a periodic fcc crystal of bonded automata under uniaxial strain.
   Reference: stress = derivative of the pair energies at affine strain, summed exactly over
   the 12 fcc bonds of an automaton: Hooke 1/2 k (r - r0)^2 per bond, volume energy
   1/2 chi D M A xi^2 per automaton (A = 2 pi R^3), doc/mca_theory.rst.  Tolerance 1e-3:
   the strain (1e-5) makes the neglected nonlinear terms ~1e-5 relative.
------------------------------------------------------------------------- */

TEST_F(MCABlock, UniaxialStrainStressMatchesLatticeSums)
{
  // 12 nearest-neighbour directions of fcc
  std::vector<Eigen::Vector3d> bonds;
  for (int a = 0; a < 3; a++)
    for (int sa : {-1, 1})
      for (int sb : {-1, 1}) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[a] = sa;
        n[(a + 1) % 3] = sb;
        bonds.push_back(n.normalized());
      }
  const double k = 100.0, r0 = 1.0, radius = 0.5, strain = 1e-5;
  const double v_atom = std::pow(std::sqrt(2.0), 3) / 4.0, area = 2.0 * MY_PI * std::pow(radius, 3);

  for (double chi : {0.0, 50.0, 200.0}) {
    if (chi > 0.0) command("clear");
    commands({"units lj", "atom_style mca maxbond 24", "boundary p p p", "comm_modify vel yes",
              "lattice fcc " + num(FCC_DENSITY), "region box block 0 4 0 4 0 4", "create_box 1 box",
              "create_atoms 1 box", "set atom * diameter 1.0 density 1.0", "pair_style mca",
              "pair_coeff 1 1 k 100 eps_max 0.1 chi " + num(chi), "neighbor 0.3 bin",
              "mca_bonds create all all tol 0.01",
              "change_box all x scale " + num(1.0 + strain) + " remap",
              "compute p all pressure NULL virial", "thermo_style custom step pxx",
              "run 0 post no"});
    Compute *p = lmp->modify->compute[lmp->modify->find_compute("p")];
    p->compute_vector();

    // expected stress sigma_ab = (1/V) dE/d eps_ab per automaton, eps = strain e_x e_x
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero(), nn = Eigen::Matrix3d::Zero();
    double strain_sum = 0.0;
    for (const auto &n : bonds) {
      const double bond_strain = strain * n[0] * n[0];    // (r - r0)/r0 to first order
      sigma += 0.5 * k * r0 * r0 * bond_strain * n * n.transpose();
      strain_sum += bond_strain;
      nn += n * n.transpose();
    }
    const double xi = strain_sum / (3.0 * bonds.size());
    sigma += chi * area * xi * nn;    // d/d eps of 1/2 chi D M A xi^2
    sigma /= v_atom;
    // LAMMPS pressure is minus the stress
    EXPECT_NEAR(-p->vector[0], sigma(0, 0), 1e-3 * std::fabs(sigma(0, 0))) << "chi " << chi;
    EXPECT_NEAR(-p->vector[1], sigma(1, 1), 1e-3 * std::fabs(sigma(1, 1))) << "chi " << chi;
    EXPECT_NEAR(-p->vector[2], sigma(2, 2), 1e-3 * std::fabs(sigma(2, 2))) << "chi " << chi;
    if (me == 0)
      printf("[ fcc      ] k %g chi %g: sigma_xx/eps %.6g sigma_yy/eps %.6g lateral ratio %.4f\n",
             k, chi, -p->vector[0] / strain, -p->vector[1] / strain,
             p->vector[1] / (p->vector[0] + p->vector[1]));
  }
}

/* ----------------------------------------------------------------------
   automaton stresses (compute mca/atom) of a periodic fcc crystal under a triaxial strain,
   spinning (tangential viscous forces): the volume-weighted sum sum_i V_i sigma_i is the pair
   virial -W of LAMMPS (sum over pairs of (x_j - x_i) (x) F_i) when V_i = (4/3) pi R^3 / phi
   with phi the crystal's solid fraction: exact up to round-off (1e-10 relative) on the
   diagonal, where the symmetrisation of c (x) F changes nothing
------------------------------------------------------------------------- */

TEST_F(MCABlock, AutomatonStressesSumToTheVirial)
{
  const double v_atom = std::pow(std::sqrt(2.0), 3) / 4.0;
  const double phi = 4.0 / 3.0 * MY_PI * 0.125 / v_atom;
  commands({"units lj",
            "atom_style mca maxbond 24",
            "boundary p p p",
            "comm_modify vel yes",
            "lattice fcc " + num(FCC_DENSITY),
            "region box block 0 4 0 4 0 4",
            "create_box 1 box",
            "create_atoms 1 box",
            "set atom * diameter 1.0 density 1.0",
            "pair_style mca solid_fraction " + num(phi),
            "pair_coeff 1 1 k 100 eps_max 0.1 chi 50 eta 0.3 g 20 eta_n 0.2",
            "neighbor 0.3 bin",
            "mca_bonds create all all tol 0.01",
            "change_box all x scale 1.0001 y scale 0.9998 z scale 1.0003 remap",
            "velocity all create 0.01 4928459 loop geom",
            "set atom * omega 0.3 -0.2 0.1",
            "compute mca all mca/atom",
            "compute p all pressure NULL virial",
            "thermo_style custom step pxx",
            "run 0 post no"});
  Compute *p = lmp->modify->compute[lmp->modify->find_compute("p")];
  p->compute_vector();
  Compute *c = lmp->modify->compute[lmp->modify->find_compute("mca")];
  c->compute_peratom();
  auto *pair = dynamic_cast<PairMCA *>(lmp->force->pair);
  double local[6] = {0, 0, 0, 0, 0, 0}, sum[6];
  long long bad_columns = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const double *row = c->array_atom[i];
    for (int d = 0; d < 6; d++) {
      local[d] += v_atom * pair->stress[i][d];
      bad_columns += row[5 + d] != pair->stress[i][d];
    }
    const double mean = (row[5] + row[6] + row[7]) / 3.0;
    bad_columns += std::fabs(row[11] - mean) > 1e-14 * (1.0 + std::fabs(mean));
    bad_columns += !(row[12] >= 0.0);
  }
  MPI_Allreduce(local, sum, 6, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(MCATest::sum_all(bad_columns), 0);
  const double volume = lmp->domain->xprd * lmp->domain->yprd * lmp->domain->zprd;
  for (int d = 0; d < 3; d++) {
    const double virial_stress = -p->vector[d];
    EXPECT_NEAR(sum[d] / volume, virial_stress, 1e-10 * std::fabs(virial_stress))
        << "component " << d;
  }
  EXPECT_NE(sum[0], sum[1]);    // the strain is triaxial: a test that can fail
}

/* ----------------------------------------------------------------------
   a bonded bar pulled apart at its ends: bonds break near the middle, across sub-domain
   boundaries.  The state after the run must not depend on the decomposition (1, 2, 4 ranks,
   processor grids), on newton, or on splitting the run by restart or data files.
   Tolerance 1e-10 relative (round-off of different summation orders, grown over the run).
------------------------------------------------------------------------- */

class MCAPulledBar : public MCABlock {
 protected:
  static constexpr int NSTEPS = 3000;
  std::string coeffs = "k 1000 eps_max 0.02 chi 50 g 100 eta 0.2 eta_n 0.5 mu 0.5";

  // stretched from the start: v_x grows linearly from -3 to +3 along the bar (plus a small
  // thermal noise); the bar cracks and its fragments fly apart (shrink-wrapped boundaries)
  void setup_bar(const std::string &extra)
  {
    make_block(6, 3, 3, coeffs, extra, "s s s");
    commands({"velocity all create 0.001 4928459 loop geom", "variable vpull atom 3.0*(x-4.2)/4.2",
              "velocity all set v_vpull NULL NULL sum yes units box"});
    fixes();
  }
  void fixes() { commands({"fix move all nve/sphere", "timestep 0.002", "thermo 1000"}); }

  long long broken_bonds()
  {
    auto *av = dynamic_cast<AtomVecMCA *>(lmp->atom->avec);
    long long n = 0;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int m = 0; m < av->nentries(i); m++)
        n += av->entries(i)[m].was_bonded() && !av->entries(i)[m].bonded();
    return sum_all(n) / 2;
  }

  // create_atoms numbers atoms in an order that depends on the decomposition: compare atoms
  // by their initial lattice site (row = rank of the site among all sites) instead of by ID
  std::vector<int> row_of_tag;
  void number_by_site()
  {
    Atom *atom = lmp->atom;
    const double half = std::sqrt(2.0) / 2.0;    // fcc sites are on a grid of a/2
    std::vector<double> site(atom->natoms + 1, 0.0), all(site.size());
    for (int i = 0; i < atom->nlocal; i++) {
      const long ix = lround(atom->x[i][0] / half), iy = lround(atom->x[i][1] / half),
                 iz = lround(atom->x[i][2] / half);
      site[atom->tag[i]] = double(ix + 1000 * (iy + 1000 * iz));
    }
    MPI_Allreduce(site.data(), all.data(), int(site.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    std::vector<double> sorted(all.begin() + 1, all.end());
    std::sort(sorted.begin(), sorted.end());
    row_of_tag.assign(all.size(), 0);
    for (size_t t = 1; t < all.size(); t++)
      row_of_tag[t] = int(std::lower_bound(sorted.begin(), sorted.end(), all[t]) - sorted.begin());
  }

  std::vector<double> run_bar(const std::string &extra)
  {
    setup_bar(extra);
    number_by_site();
    command("run " + std::to_string(NSTEPS) + " post no");
    return gather_state(lmp->atom, row_of_tag);
  }
};

// the article's strain criterion, and a bar whose bonds break by their strength (tension,
// shear, with bending and twisting moments) and whose fragments roll with rolling friction
const char *STRAIN_BAR = "k 1000 eps_max 0.02 chi 50 g 100 eta 0.2 eta_n 0.5 mu 0.5";
const char *STRENGTH_BAR = "k 1000 eps_max 0.3 chi 50 g 100 eta 0.2 eta_n 0.5 mu 0.5 "
                           "break bond sigma_t 15 c 20 phi 20 bend 1 twist 1 mu_r 0.1";
// bonds that break by the Mohr-Coulomb envelope of the pair's stress (forward-communicated
// automaton stresses)
const char *MOHR_BAR = "k 1000 eps_max 0.3 chi 50 g 100 eta 0.2 eta_n 0.5 mu 0.5 "
                       "break mohr sigma_t 8 c 10 phi 20";

TEST_F(MCAPulledBar, SameResultOnAnyRankCount)
{
  for (const std::string material : {"strain", "strength", "mohr"}) {
    coeffs = material == "strain" ? STRAIN_BAR : material == "mohr" ? MOHR_BAR : STRENGTH_BAR;
    command("clear");
    const auto state = run_bar("");
    const long long broken = broken_bonds();
    ASSERT_GT(broken, 10) << "the bar must crack for this test (" << material << ")";
    const std::string ref = "mca_pulled_bar_" + material + ".reference";    // the 1-rank run's
    if (nprocs == 1) {
      if (me == 0) {
        std::ofstream out(ref, std::ios::binary);
        out.write(reinterpret_cast<const char *>(&broken), sizeof(broken));
        out.write(reinterpret_cast<const char *>(state.data()), state.size() * sizeof(double));
      }
      continue;
    }
    std::ifstream in(ref, std::ios::binary);
    ASSERT_TRUE(in.good()) << "run the 1-rank case first (ctest does: fixture mca_pulled_bar)";
    long long broken_ref = 0;
    std::vector<double> state_ref(state.size());
    in.read(reinterpret_cast<char *>(&broken_ref), sizeof(broken_ref));
    in.read(reinterpret_cast<char *>(state_ref.data()), state_ref.size() * sizeof(double));
    EXPECT_EQ(broken, broken_ref) << material;
    // rank counts sum the forces in other orders; the strength bar's fragments (rolling with
    // friction, bonds breaking at thresholds of moments) amplify that round-off faster than the
    // strain bar's: measured 7-8e-10 on 2 and 4 ranks (the Mohr-Coulomb bar 0.5-3e-10),
    // against 1-2e-11 for the strain bar
    const double tolerance = material == "strain" ? 1e-10 : 1e-8;
    EXPECT_LT(max_relative_difference(state, state_ref), tolerance) << material;
    if (me == 0)
      std::cout << "[ bar      ] " << material << " max relative difference "
                << max_relative_difference(state, state_ref) << std::endl;
  }
}

TEST_F(MCAPulledBar, SameResultOnOtherProcessorGrids)
{
  if (nprocs == 1) GTEST_SKIP() << "needs several ranks";
  const auto state = run_bar("");
  const long long broken = broken_bonds();
  for (const char *grid : {"processors 1 * *", "processors * 1 1", "processors * * 1"}) {
    command("clear");
    const auto other = run_bar(grid);
    EXPECT_EQ(broken_bonds(), broken) << grid;
    EXPECT_LT(max_relative_difference(state, other), 1e-10) << grid;
  }
}

// pair_style mca advances a pair's histories in the entry of the neighbor list's i side and
// fix MCA_BONDS mirrors them into the other entry before atoms move or are written: after a
// run both entries of every pair on a rank hold the same state, r0 and mirrored histories
// (bit for bit: the mirror only flips signs)
TEST_F(MCAPulledBar, BothEntriesOfEveryPairAgreeAfterARun)
{
  coeffs = STRENGTH_BAR;
  setup_bar("");
  command("run " + std::to_string(NSTEPS / 2) + " post no");
  Atom *atom = lmp->atom;
  auto *av = dynamic_cast<AtomVecMCA *>(atom->avec);
  long long bonds = 0, contacts = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < av->nentries(i); m++) {
      const auto &ei = av->entry(i, m);
      const int j = atom->map(ei.partner);
      if (j < 0 || j >= atom->nlocal || !(ei.bonded() || ei.in_contact())) continue;
      const int mj = av->find_entry(j, atom->tag[i]);
      ASSERT_GE(mj, 0) << atom->tag[i] << "-" << ei.partner;
      const auto &ej = av->entry(j, mj);
      ASSERT_EQ(ei.state, ej.state);
      ASSERT_EQ(ei.r0, ej.r0);
      for (int d = 0; d < 3; d++) {
        ASSERT_EQ(ei.gamma[d], -ej.gamma[d]) << atom->tag[i] << "-" << ei.partner;
        ASSERT_EQ(ei.rolling[d], -ej.rolling[d]) << atom->tag[i] << "-" << ei.partner;
      }
      ASSERT_EQ(ei.twist, ej.twist);
      (ei.bonded() ? bonds : contacts)++;
    }
  // the bar is half broken by now: both kinds of pair were checked (each twice)
  EXPECT_GT(sum_all(bonds), 100);
  EXPECT_GT(sum_all(contacts), 10);
}

// a restart file written during a run (restart N) carries current histories in both entries
// of every pair: a run continued from it matches the unsplit run (undamped, as below)
TEST_F(MCAPulledBar, RestartWrittenDuringARunContinuesIt)
{
  coeffs = "k 1000 eps_max 0.3 chi 50 g 100 mu 0.5 break bond sigma_t 15 c 20 phi 20 bend 1 "
           "twist 1 mu_r 0.1";
  setup_bar("");
  command("run " + std::to_string(NSTEPS) + " post no");
  const auto reference = gather_state(lmp->atom);
  const long long broken = broken_bonds();
  ASSERT_GT(broken, 10);
  command("clear");
  setup_bar("");
  const std::string base = scratch("midrun");
  const int half = NSTEPS / 2 + 7;    // not a multiple of the neighbor checks' pattern
  commands({"restart " + std::to_string(half) + " " + base + ".*",
            "run " + std::to_string(NSTEPS / 2 + 300) + " post no"});
  const std::string file = base + "." + std::to_string(half);
  command("clear");
  commands({"read_restart " + file, "comm_modify vel yes", "neighbor 0.3 bin",
            "neigh_modify every 1 delay 0 check yes"});
  fixes();
  command("run " + std::to_string(NSTEPS - half) + " post no");
  EXPECT_EQ(broken_bonds(), broken);
  // as the restart variant of RunSplitByRestartOrDataFileMatchesUnsplit (stale mirror
  // entries give ~1e-2)
  EXPECT_LT(max_relative_difference(reference, gather_state(lmp->atom)), 1e-8);
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) std::remove(file.c_str());
}

TEST_F(MCAPulledBar, NewtonOnAndOffIdentical)
{
  const auto on = run_bar("newton on");
  command("clear");
  const auto off = run_bar("newton off");
  // the pair list pairs like newton off either way: identical to the last bit
  EXPECT_EQ(on, off);
}

// Each `run` starts with a setup that re-evaluates forces with full-step velocities, while
// velocity Verlet evaluates them at half-step velocities within a run (as for LAMMPS's granular
// styles).  So with velocity-dependent (damping) forces a split run is compared with the same
// split made by two run commands; without damping it must match the unsplit run.
TEST_F(MCAPulledBar, RunSplitByRestartOrDataFileMatchesUnsplit)
{
  for (int variant : {0, 1, 2, 3}) {
    // 0: undamped, 1: damped (split by two runs), 2: undamped with the strength criterion,
    // bending/twisting springs and rolling friction (their histories through the files),
    // 3: undamped, bonds breaking by the Mohr-Coulomb envelope of the pair's stress
    const bool damped = variant == 1;
    // round-off of the different summation order after the files (re-neighboring) grows to
    // ~1e-11 over the run; the strength thresholds and the rolling-friction cap of variant 2
    // amplify it (measured 6e-10): 1e-8 (lost rotation histories give 3e-2 to 2e-1)
    const double tolerance = variant >= 2 ? 1e-8 : 1e-10;
    coeffs = variant == 1   ? "k 1000 eps_max 0.02 chi 50 g 100 eta 0.2 eta_n 0.5 mu 0.5"
             : variant == 0 ? "k 1000 eps_max 0.02 chi 50 g 100 mu 0.5"
             : variant == 2 ? "k 1000 eps_max 0.3 chi 50 g 100 mu 0.5 break bond sigma_t 15 c 20 "
                              "phi 20 bend 1 twist 1 mu_r 0.1"
                            : "k 1000 eps_max 0.3 chi 50 g 100 mu 0.5 break mohr sigma_t 8 c 10 "
                              "phi 20";
    command("clear");
    setup_bar("");
    if (damped) {
      command("run " + std::to_string(NSTEPS / 2) + " post no");
      command("run " + std::to_string(NSTEPS - NSTEPS / 2) + " post no");
    } else {
      command("run " + std::to_string(NSTEPS) + " post no");
    }
    const auto reference = gather_state(lmp->atom);
    const long long broken = broken_bonds();
    ASSERT_GT(broken, 10);
    for (const std::string how : {"restart", "data"}) {
      command("clear");
      setup_bar("");
      const std::string file = scratch(how);
      command("run " + std::to_string(NSTEPS / 2) + " post no");
      command((how == "restart" ? "write_restart " : "write_data ") + file);
      command("clear");
      if (how == "restart") {
        commands({"read_restart " + file, "comm_modify vel yes"});
      } else {
        commands({"units lj", "atom_style mca maxbond 24", "boundary s s s", "comm_modify vel yes",
                  "pair_style mca", "read_data " + file});
      }
      commands({"neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes"});
      fixes();
      command("run " + std::to_string(NSTEPS - NSTEPS / 2) + " post no");
      EXPECT_EQ(broken_bonds(), broken) << how << (damped ? " damped" : "");
      EXPECT_LT(max_relative_difference(reference, gather_state(lmp->atom)), tolerance)
          << how << " variant " << variant;
      MPI_Barrier(MPI_COMM_WORLD);
      if (me == 0) std::remove(file.c_str());
    }
  }
}

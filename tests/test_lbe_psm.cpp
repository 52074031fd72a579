/* ----------------------------------------------------------------------
   fix lbe_d3q19 couple psm: partially saturated cells (Noble & Torczynski 1998)
   References: the sphere volume for the cell overlaps; momentum bookkeeping of the node
   correction (exact); drag on a simple cubic array of fixed spheres vs Zick & Homsy (1982);
   Darcy flow through random packings vs Kozeny-Carman; ten Cate's settling sphere; momentum
   of fluid + automata conserved; the same state on 1, 2 and 4 ranks; restarts; Archimedes'
   buoyancy from the fluid's gravity (pressure yes) at any tau, and a settling sphere given its
   full weight and the fluid gravity against one given its net weight.
------------------------------------------------------------------------- */

#include "lbe_psm.h"
#include "lbe_coupling_test.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <vector>

using namespace LAMMPS_NS;
using MCATest::num;
using MCATest::PI;

// fluid with spheres (lattice units), couple psm
class LbePsm : public LbeCouplingTest {};

/* ----------------------------------------------------------------------
   the kernels alone
------------------------------------------------------------------------- */

// the covered fractions of all cells add up to the sphere's volume: the sub-cell rule's error
// on the cut cells (~1/k each) largely cancels over the surface
TEST(PsmKernel, CellFractionsAddUpToTheSphereVolume)
{
  for (double R : {2.7, 5.3, 8.1}) {
    const double centre[3] = {0.31, -0.17, 0.44};
    double sum = 0.0;
    const int reach = int(R) + 2;
    for (int i = -reach; i <= reach; i++)
      for (int j = -reach; j <= reach; j++)
        for (int k = -reach; k <= reach; k++) {
          const double d[3] = {i - centre[0], j - centre[1], k - centre[2]};
          sum += D3Q19::cell_solid_fraction(d, R, 6);
        }
    const double volume = 4.0 / 3.0 * PI * R * R * R;
    EXPECT_NEAR(sum / volume, 1.0, 0.01) << "R = " << R;
  }
}

// map_solids counts the sub-cells by columns (SphereCellCounts): the same count as
// cell_solid_fraction's cell-by-cell test, bit for bit, for any radius, sub-cell number and
// block (also one clipped by a sub-domain's edge, as for ghost automata)
TEST(PsmKernel, ColumnCountsEqualTheCellByCellTest)
{
  D3Q19::SphereCellCounts counts;
  long cells = 0, cut = 0;
  auto compare = [&](const double *centre, double R, int k, const int *first, const int *last) {
    counts.count(centre, R, k, first, last);
    for (int gz = first[2]; gz <= last[2]; gz++)
      for (int gy = first[1]; gy <= last[1]; gy++)
        for (int gx = first[0]; gx <= last[0]; gx++) {
          const double offset[3] = {gx + 0.5 - centre[0], gy + 0.5 - centre[1],
                                    gz + 0.5 - centre[2]};
          const double eps = D3Q19::cell_solid_fraction(offset, R, k);
          const int inside = counts.at(gx - first[0], gy - first[1], gz - first[2]);
          ASSERT_EQ(inside / double(k * k * k), eps)
              << "R = " << R << " k = " << k << " cell " << gx << " " << gy << " " << gz;
          cells++;
          cut += eps > 0.0 && eps < 1.0;
        }
  };
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 400; trial++) {
    const double R = 0.2 + 6.0 * uniform(random);
    const int k = 1 + trial % 8;
    double centre[3];
    int first[3], last[3];
    for (int d = 0; d < 3; d++) {
      centre[d] = 10.0 * uniform(random) - 5.0;
      first[d] = int(std::floor(centre[d] - R));
      last[d] = int(std::ceil(centre[d] + R)) - 1;
      if (trial % 3 == 0) first[d] += int(R * uniform(random));    // clipped block
      if (trial % 5 == 0) last[d] -= int(R * uniform(random));
    }
    compare(centre, R, k, first, last);
  }
  // spheres through sub-cell centres (the chord ends on a sub-cell: ties of the strict test),
  // and one ulp either side
  for (int k : {2, 3, 6}) {
    const double centre[3] = {0.0, 0.0, 0.0}, h = 1.0 / k;
    for (int a = 0; a < 3 * k; a += 2) {
      const double p[3] = {(a + 0.5) * h, (a / 2 + 0.5) * h, 0.5 * h};
      const double R0 = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      for (double R : {std::nextafter(R0, 0.0), R0, std::nextafter(R0, 10.0)}) {
        int first[3], last[3];
        for (int d = 0; d < 3; d++) {
          first[d] = int(std::floor(-R));
          last[d] = int(std::ceil(R)) - 1;
        }
        compare(centre, R, k, first, last);
      }
    }
  }
  EXPECT_GT(cut, cells / 10);    // the cases do exercise cut cells
}

// the node correction keeps the mass and gives the fluid exactly B rho (u_s - u)
TEST(PsmKernel, CorrectionExchangesMomentumTowardsTheSolid)
{
  constexpr int Q = D3Q19::Q;
  double f[Q], out[Q];
  const double u0[3] = {0.02, -0.01, 0.03};
  for (int q = 0; q < Q; q++) {
    f[q] = D3Q19::equilibrium(q, 1.05, u0) * (1.0 + 0.03 * std::sin(q + 1.0));
    out[q] = 0.0;
  }
  double rho, j[3];
  D3Q19::moments(f, rho, j);
  const double us[3] = {-0.01, 0.005, 0.0};
  double fin_storage[Q][1], out_storage[Q][1];
  const double *fin[Q];
  double *fout[Q];
  for (int q = 0; q < Q; q++) {
    fin_storage[q][0] = f[q];
    out_storage[q][0] = out[q];
    fin[q] = fin_storage[q];
    fout[q] = out_storage[q];
  }
  for (auto relax : {D3Q19::bgk(0.9), D3Q19::trt(0.9, 3.0 / 16.0)}) {
    for (int q = 0; q < Q; q++) out_storage[q][0] = 0.0;
    const double B = D3Q19::psm_weight(0.6, 0.9);
    double momentum[3];
    D3Q19::psm_correct(fin, fout, 0, relax, B, us, momentum);
    double mass = 0.0, p[3] = {0.0, 0.0, 0.0};
    for (int q = 0; q < Q; q++) {
      mass += out_storage[q][0];
      for (int d = 0; d < 3; d++) p[d] += D3Q19::c[q][d] * out_storage[q][0];
    }
    EXPECT_NEAR(mass, 0.0, 1e-16);
    for (int d = 0; d < 3; d++) {
      EXPECT_NEAR(p[d], momentum[d], 1e-17);
      EXPECT_NEAR(momentum[d], B * (rho * us[d] - j[d]), 1e-16);
    }
  }
  EXPECT_DOUBLE_EQ(D3Q19::psm_weight(0.0, 0.8), 0.0);
  EXPECT_DOUBLE_EQ(D3Q19::psm_weight(1.0, 0.8), 1.0);
}

// Zick & Homsy (1982), simple cubic array: K = F / (6 pi mu a U), U the superficial velocity;
// PSM with a/dx = 6-7.5 and tau = 1: within 10 % (issue 5; measured -7 % at both fractions,
// the known underestimate of PSM at this resolution)
TEST_F(LbePsm, DragOnCubicArrayMatchesZickHomsy)
{
  if (nprocs > 1) GTEST_SKIP() << "analytic case on one rank (decomposition tested below)";
  MCA_PHYSICS_ONLY("steady states of the fixed-sphere path of LbePsmFree");
  struct Case {
    double c, K;
  };
  const int L = 24;
  const double g = 1e-6, nu = 1.0 / 6.0;    // tau = 1
  for (Case cs : {Case{0.064, 2.810}, Case{0.125, 4.292}}) {
    const double a = L * std::cbrt(3.0 * cs.c / (4.0 * PI));
    // the body force stands for Zick & Homsy's mean pressure gradient, which acts on the
    // spheres too (pressure no: the spheres take all of it, not the drag of gravity alone)
    make_box(L, {{L / 2.0, L / 2.0, L / 2.0, 2 * a}},
             "nu " + num(nu) + " force " + num(g) + " 0 0 couple psm pressure no");
    // the flow relaxes with a time constant of ~350 steps (c = 0.064)
    command("run 3000 post no");
    const double U1 = mean_velocity_x();
    command("run 500 post no");
    const double U = mean_velocity_x();
    ASSERT_NEAR(U / U1, 1.0, 1e-3) << "not steady";
    // steady state: the spheres take all the momentum the body force puts in (rho g V)
    const double F = vector(6);
    EXPECT_NEAR(F / (g * L * L * L), 1.0, 0.01);
    const double K = F / (6.0 * PI * nu * a * U);
    EXPECT_NEAR(K / cs.K, 1.0, 0.10) << "c = " << cs.c << ": K = " << K;
    std::printf("[ info ] c = %.3f a = %.2f dx: K = %.3f, Zick & Homsy %.3f (%+.1f %%)\n", cs.c, a,
                K, cs.K, 100.0 * (K / cs.K - 1.0));
    command("clear");
  }
}

// the drag's dependence on tau (couple psm's default collision, TRT): simple cubic array at
// c = 0.064, a = 7.95 dx (L = 32), tau = 0.6, 1, 1.5: K within 5 % of its mean over the three
// (measured 2.755, 2.715, 2.670: 3.1 % max - min), and each within 10 % of
// Zick & Homsy (measured -1.9 % to -5.0 %).  The spread falls as ~1/a^2 (TRT, the same c: 11 %
// at a = 4 dx, 5.4 % at 6 dx, 3.1 % at 8 dx); BGK gives 14.8 % at 6 dx (2.78, 2.62, 2.40), Lambda
// from 1/16 to 1/2 changes TRT's by < 0.5 %: the rest comes from the weight B(eps, tau) of the
// cut cells.  The flow starts from rest; K converges faster than U: checked steady to 5e-3 over
// the last sixth of the run (then within ~0.5 % of the steady K)
TEST_F(LbePsm, DragVariesLessThanFivePercentOverTau)
{
  if (nprocs > 1) GTEST_SKIP() << "analytic case on one rank (decomposition tested below)";
  MCA_PHYSICS_ONLY("three steady states of DragOnCubicArrayMatchesZickHomsy's code path");
  const int L = 32;
  const double g = 1e-6, c = 0.064, K_zh = 2.810;
  const double a = L * std::cbrt(3.0 * c / (4.0 * PI));
  std::vector<double> Ks;
  for (double tau : {0.6, 1.0, 1.5}) {
    const double nu = (tau - 0.5) / 3.0;
    const int steps = int(std::lround(12000 * (1.0 / 30.0) / nu));
    make_box(L, {{L / 2.0, L / 2.0, L / 2.0, 2 * a}},
             "nu " + num(nu) + " force " + num(g) + " 0 0 couple psm pressure no");
    command("run " + std::to_string(steps * 5 / 6) + " post no");
    const double K1 = vector(6) / (6.0 * PI * nu * a * mean_velocity_x());
    command("run " + std::to_string(steps - steps * 5 / 6) + " post no");
    const double K = vector(6) / (6.0 * PI * nu * a * mean_velocity_x());
    ASSERT_NEAR(K1 / K, 1.0, 5e-3) << "not steady, tau = " << tau;
    EXPECT_NEAR(K / K_zh, 1.0, 0.10) << "tau = " << tau;
    std::printf("[ info ] psm, cubic array c = %.3f a = %.2f dx, tau = %.1f (TRT): K = %.4f, "
                "Zick & Homsy %.3f (%+.1f %%)\n",
                c, a, tau, K, K_zh, 100.0 * (K / K_zh - 1.0));
    Ks.push_back(K);
    command("clear");
  }
  const auto range = std::minmax_element(Ks.begin(), Ks.end());
  const double mean = (Ks[0] + Ks[1] + Ks[2]) / 3.0;
  EXPECT_LT((*range.second - *range.first) / mean, 0.05);
}

// Darcy flow through fixed random packings (porosity 0.5 and 0.6, resolved: D = 6 and 9 dx, the
// same packing scaled): PSM's partially saturated cells leak in the narrow pores of a dense
// random packing (2 dx throats at D = 6, porosity 0.5), so its permeability is far above
// Kozeny-Carman's at these resolutions (measured 5.9 x and 3.2 x at porosity 0.5, 3.3 x and 2.1 x
// at 0.6) and converges at second order in D: the excess k / k_KC - 1 must shrink by
// (9/6)^2 = 2.25 (20 %: the two resolutions are not yet asymptotic; measured 2.07 and 2.18);
// extrapolated to D -> infinity (Richardson) it must be within 25 % of Kozeny-Carman (measured
// 1.08 and 1.06; couple drag gives 1.23-1.25 on random packings of these porosities,
// DarcyThroughARandomPackingMatchesErgun).  Cubic arrays, with wide straight channels, are within
// 10 % at D = 12-15 dx (DragOnCubicArrayMatchesZickHomsy); dense random beds need D >~ 25 dx for
// 25 %: use couple drag for them.
TEST_F(LbePsm, DarcyThroughARandomPackingConvergesAtSecondOrder)
{
  if (nprocs > 1) GTEST_SKIP() << "convergence case on one rank";
  MCA_PHYSICS_ONLY("a convergence series of fixed packings");
  const double nu = 1.0 / 6.0, g = 1e-6;    // tau = 1
  for (double phi : {0.5, 0.4}) {
    double excess[2], eps = 0.0;
    const double diameters[2] = {6.0, 9.0};
    for (int r = 0; r < 2; r++) {
      const double D = diameters[r];
      eps = make_random_packing(4.0, phi, D, 8123,
                                "nu " + num(nu) + " force " + num(g) + " 0 0 couple psm",
                                0.5 * D + 0.7);
      command("run " + std::to_string(int(10 * D * D)) + " post no");    // pore time ~ D^2 / nu
      const double k1 = permeability(nu, g);
      command("run 100 post no");
      const double k = permeability(nu, g);
      ASSERT_NEAR(k1 / k, 1.0, 2e-3) << "not steady";
      const double kozeny = eps * eps * eps * D * D / (180.0 * (1.0 - eps) * (1.0 - eps));
      excess[r] = k / kozeny - 1.0;
      std::printf("[ info ] psm random packing, D = %.0f dx, eps = %.3f: k = %.4g, "
                  "Kozeny-Carman %.4g (x %.2f)\n",
                  D, eps, k, kozeny, k / kozeny);
      command("clear");
    }
    EXPECT_GT(excess[1], 0.0) << "eps = " << eps;
    EXPECT_NEAR(excess[0] / excess[1], 2.25, 0.2 * 2.25) << "second order in D, eps = " << eps;
    // Richardson extrapolation to D -> infinity (second order): the resolved limit
    const double limit = 1.0 + (81.0 * excess[1] - 36.0 * excess[0]) / 45.0;
    EXPECT_NEAR(limit, 1.0, 0.25) << "extrapolated k / k_KC, eps = " << eps;
    std::printf("[ info ] psm random packing, eps = %.3f, extrapolated to D -> infinity: %.3f x "
                "Kozeny-Carman\n",
                eps, limit);
  }
}

/* ----------------------------------------------------------------------
   gravity on the fluid (pressure yes): the lattice's pressure is hydrostatic through a
   covered node too, so the node correction passes no buoyancy on; the covered share of the
   node's body force is the buoyancy's reaction, and the automata get -min(eps, 1) rho g.
   The gravity is ramped up over 2000 steps (half a cosine): a sudden start rings the column's
   acoustic mode, which decays over ~10^4 steps at tau = 0.6.
------------------------------------------------------------------------- */

class LbePsmGravity : public LbePsm {
 protected:
  static constexpr double g = 1e-5;
  // closed column (periodic in x and y), one sphere R = 4 dx off the lattice's symmetry
  void make_column(int height, double z, double tau, const std::string &couple_args,
                   bool fluid_gravity, const std::string &weight = "")
  {
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p f",
              "region box block 0 20 0 20 0 " + std::to_string(height), "create_box 1 box",
              "create_atoms 1 single 10.3 9.8 " + num(z) + " units box",
              "set atom 1 diameter 8.0 density 3.0", "comm_modify vel yes cutoff 6", "timestep 1.0",
              "variable ramp equal step/" + std::to_string(RAMP),
              "variable g equal " + num(g) + "*0.5*(1-cos(PI*(v_ramp*(v_ramp<1)+(v_ramp>=1))))",
              "variable gfluid equal -v_g"});
    if (!weight.empty())
      commands({"fix weight all addforce 0 0 " + weight, "fix move all nve/sphere"});
    command("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu " + num((tau - 0.5) / 3.0) +
            (fluid_gravity ? " force 0 0 v_gfluid" : "") + " wall zlo wall zhi couple psm " +
            couple_args);
  }
  static constexpr int RAMP = 2000;
  double archimedes() const { return g * 4.0 / 3.0 * PI * 64.0; }    // rho0 g V, R = 4
  double sphere_vz()
  {
    double vz = 0.0, sum = 0.0;
    if (lmp->atom->nlocal) vz = lmp->atom->v[0][2];
    MPI_Allreduce(&vz, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return sum;
  }
};

// a fixed sphere in a closed column gets rho0 g V: within 1 %, the error of the sphere's volume
// in the cell fractions (K = 6, R = 4; measured +0.043 %), the same at tau 0.6, 1, 1.5 to 1e-4
// (measured 3e-6), and the fluid stays at rest (Mach < 1e-8; measured 3e-11: with the
// correction driving j / rho instead of u* to the solid's velocity the fluid inside moved at
// g dt/2, Mach 8.7e-6, and the sphere got a spurious 4 % of Archimedes on top).  Without
// buoyancy (pressure no) the sphere gets nothing of it (< 1e-3: measured 1e-6).
TEST_F(LbePsmGravity, FixedSphereGetsArchimedesBuoyancyAtAnyTau)
{
  MCA_PHYSICS_ONLY("three steady states of FullWeightWithFluidGravity's code path");
  std::vector<double> lift;
  for (double tau : {0.6, 1.0, 1.5}) {
    make_column(24, 12.2, tau, "", true);
    command("run " + std::to_string(2 * RAMP) + " post no");
    const double F = vector(8);
    EXPECT_NEAR(F / archimedes(), 1.0, 0.01) << "tau = " << tau;
    EXPECT_LT(vector(5), 1e-8) << "spurious current, tau = " << tau;
    lift.push_back(F / archimedes());
    if (me == 0)
      std::printf("[ info ] psm, fixed sphere R = 4 dx, tau = %.1f: buoyancy %.6f x rho g V, "
                  "Mach %.2g\n",
                  tau, F / archimedes(), vector(5));
    command("clear");
  }
  const auto spread = std::minmax_element(lift.begin(), lift.end());
  EXPECT_LT(*spread.second - *spread.first, 1e-4);
  make_column(24, 12.2, 1.0, "pressure no", true);
  command("run " + std::to_string(2 * RAMP) + " post no");
  EXPECT_LT(std::fabs(vector(8)) / archimedes(), 1e-3) << "pressure no";
}

// the two ways of giving a settling sphere its weight agree: its full weight m g with gravity on
// the fluid (pressure yes) and its net weight (m - rho V) g with none.  Density ratio 3, Re
// ~0.01; the gravity of both ramped over 500 steps.  Velocity at 2000 steps (~terminal) within
// 1 % (measured +0.43 %: the lattice fluid's hydrostatic compression, 3 g H = 1.4e-3, and the
// sphere's volume in the cell fractions differ between the two); with pressure no and fluid gravity
// the sphere would settle 1.5 x faster, under its full weight
TEST_F(LbePsmGravity, FullWeightWithFluidGravitySettlesAsNetWeight)
{
  double v[2];
  for (int full = 0; full < 2; full++) {
    make_column(48, 34.2, 1.0, "", full == 1, full ? "v_wfull" : "v_wnet");
    commands({"variable ramp equal step/500", "variable wfull equal -v_g*mass(all)",
              "variable wnet equal -v_g*(mass(all)-4/3*PI*64)", "run 2000 post no"});
    v[full] = sphere_vz();
    command("clear");
  }
  EXPECT_LT(v[0], 0.0);
  EXPECT_NEAR(v[1] / v[0], 1.0, 0.01);
  if (me == 0)
    std::printf("[ info ] psm, settling sphere: full weight + fluid gravity %.6g, net weight "
                "%.6g (%+.2f %%)\n",
                v[1], v[0], 100.0 * (v[1] / v[0] - 1.0));
}

/* ----------------------------------------------------------------------
   two free spheres moving through fluid at rest in a periodic box
------------------------------------------------------------------------- */

class LbePsmFree : public LbePsm {
 protected:
  void make_free(const std::string &extra = "")
  {
    // ghost cutoff just above the minimum R + dx/2 + skin/2 = 3.65
    make_box(16, {{4.3, 8.0, 8.1, 6.0}, {12.2, 7.6, 8.0, 5.0}}, "nu 0.1 couple psm", extra, 3.66);
    commands({"velocity all set 0.01 0.002 -0.001", "velocity all set 0.004 0 0.003 units box",
              "group one id 1", "velocity one set 0.012 -0.003 0 units box",
              "fix move all nve/sphere"});
  }
  // positions, velocities, spins and hydrodynamic forces of both spheres, by atom ID
  std::vector<double> sphere_state()
  {
    std::vector<double> local(2 * 12, 0.0), all(local.size());
    Atom *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; i++) {
      double *row = &local[12 * (atom->tag[i] - 1)];
      for (int d = 0; d < 3; d++) {
        row[d] = atom->x[i][d];
        row[3 + d] = atom->v[i][d];
        row[6 + d] = atom->omega[i][d];
        row[9 + d] = fluid()->array_atom[i][d];
      }
    }
    MPI_Allreduce(local.data(), all.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  }
};

// Velocity Verlet with the fluid step in post_force (nevery 1, dt 1): after step s the spheres
// hold P0 + F_1 + ... + F_{s-1} + F_s / 2, the fluid (the pre-collision momentum the fix
// reports) P0_fluid - F_1 - ... - F_{s-1}: P_spheres + P_fluid - F_s / 2 = P0 to round-off
TEST_F(LbePsmFree, MomentumOfFluidAndSpheresIsConserved)
{
  make_free();
  command("run 0 post no");
  const auto p0 = sphere_momentum();
  for (int block = 0; block < 4; block++) {
    command("run 50 post no");
    const auto ps = sphere_momentum();
    for (int d = 0; d < 3; d++) {
      const double total = ps[d] + vector(1 + d) - 0.5 * vector(6 + d);
      EXPECT_NEAR(total, p0[d], 1e-13 * std::fabs(p0[0])) << "component " << d;
    }
  }
  // and the exchange is not trivial: the fluid carries a good part of the momentum by now
  EXPECT_GT(vector(1), 0.05 * p0[0]);
}

TEST_F(LbePsmFree, SameStateOnAnyRankCount)
{
  make_free();
  command("run 200 post no");
  // sums of the same node contributions in another order: round-off only
  MCATest::check_against_one_rank(sphere_state(), "lbe_psm_free.reference", nprocs, me, 1e-12);
}

TEST_F(LbePsmFree, RestartContinuesBitForBit)
{
  const std::string file = scratch("restart");
  make_free();
  command("run 100 post no");
  command("write_restart " + file);
  command("run 100 post no");
  const auto continuous = sphere_state();
  commands({"clear", "read_restart " + file, "comm_modify vel yes cutoff 3.66", "timestep 1.0",
            "fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1 couple psm", "fix move all nve/sphere",
            "run 100 post no"});
  EXPECT_EQ(sphere_state(), continuous);
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) {
    std::remove(file.c_str());
    std::remove((file + ".lbe").c_str());    // the fluid's file
  }
}

/* ----------------------------------------------------------------------
   ten Cate et al. (2002): a sphere (d = 15 mm, rho_s = 1120 kg/m^3) settling from rest in a
   closed 100 x 100 x 160 mm box of silicone oil; the net weight (rho_s - rho_f) V g acts on
   the sphere, the fluid carries no body force.  d = 7.5 dx; measured terminal velocities
   0.060 m/s (E2, Re 4.1) and 0.091 m/s (E3, Re 11.6): the largest settling speed within 10 %
   (issue 5).  Runs on 2 ranks: the box is split through the sphere's centre, so half of its
   cells are covered by its ghost copy and reach it by reverse communication.
------------------------------------------------------------------------- */

TEST_F(LbePsm, SettlingSphereReachesTenCateTerminalVelocity)
{
  if (nprocs != 2) GTEST_SKIP() << "runs on 2 ranks";
  struct Fluid {
    const char *name;
    double rho, mu, tau, measured;
  };
  for (Fluid fl : {Fluid{"E2", 965, 0.212, 0.7, 0.060}, Fluid{"E3", 962, 0.113, 0.6, 0.091}}) {
    const double dx = 0.002, nu = fl.mu / fl.rho;
    const double dt = (fl.tau - 0.5) * dx * dx / (3.0 * nu);
    const double weight = -(1120.0 - fl.rho) * 4.0 / 3.0 * PI * std::pow(0.0075, 3) * 9.81;
    commands({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
              "region box block 0 0.1 0 0.1 0 0.16", "create_box 1 box",
              "create_atoms 1 single 0.05 0.05 0.12 units box",
              "set atom 1 diameter 0.015 density 1120", "comm_modify vel yes cutoff 0.02",
              "timestep " + num(dt), "fix weight all addforce 0 0 " + num(weight),
              "fix move all nve/sphere",
              "fix lb all lbe_d3q19 dx 0.002 rho " + num(fl.rho) + " nu " + num(nu) +
                  " couple psm wall xlo wall xhi wall ylo wall yhi wall zlo wall zhi"});
    const int steps = int(std::lround(0.9 / dt)), chunk = 20;
    double fastest = 0.0;
    for (int s = 0; s < steps; s += chunk) {
      command("run " + std::to_string(chunk) + " post no");
      double vz = 0.0, sum = 0.0;
      if (lmp->atom->nlocal) vz = lmp->atom->v[0][2];
      MPI_Allreduce(&vz, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
      fastest = std::max(fastest, -sum);
    }
    EXPECT_NEAR(fastest / fl.measured, 1.0, 0.10) << fl.name;
    if (me == 0)
      std::printf("[ info ] ten Cate %s: %.4f m/s, measured %.3f (%+.1f %%)\n", fl.name, fastest,
                  fl.measured, 100.0 * (fastest / fl.measured - 1.0));
    command("clear");
  }
}

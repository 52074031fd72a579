/* ----------------------------------------------------------------------
   fix lbe_d3q19 couple drag: unresolved automata (smaller than a cell).  References:
   momentum of fluid + automata conserved; a grain settling in water at the drag law's
   terminal velocity; Darcy permeability of fixed beds vs Ergun and Kozeny-Carman; seepage
   through a bed layer; Archimedes in a hydrostatic column; the fluid volume a moving layer
   displaces; the same state on 1, 2 and 4 ranks; restarts.
------------------------------------------------------------------------- */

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

/* ----------------------------------------------------------------------
   couple drag: automata smaller than a cell (d = 0.6 dx), random positions, no pair style
------------------------------------------------------------------------- */

class LbeDragCoupling : public LbeCouplingTest {
 protected:
  // n_spheres of diameter d at reproducible random positions in a periodic L^3 box
  void make_cloud(int L, int n_spheres, double d, const std::string &fix_args, double density = 3.0)
  {
    const std::string l = std::to_string(L);
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
              "region box block 0 " + l + " 0 " + l + " 0 " + l, "create_box 1 box",
              "create_atoms 1 random " + std::to_string(n_spheres) + " 4821 NULL",
              "set type 1 diameter " + num(d), "set type 1 density " + num(density),
              "comm_modify vel yes cutoff 1.16", "timestep 1.0",    // minimum: dx + skin/2
              "fix lb all lbe_d3q19 dx 1.0 rho 1.0 " + fix_args});
  }

  // a dense bed (porosity 0.51) of light automata on a jittered simple cubic lattice,
  // d = 0.6 dx, rho_s / rho_f = 3, in a periodic box, driven by a body force 1e-6 on the
  // fluid; tau - 1/2 sets the drag coefficient in lattice units.  before: fixes defined first
  void make_dense_bed(double tau, int nevery, const std::vector<std::string> &before,
                      const std::string &fix_extra)
  {
    const double nu = (tau - 0.5) / (3.0 * nevery);    // dx = 1, dt_f = nevery
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
              "lattice sc " + num(13.0 * 13.0 * 13.0 / 512.0),
              "region box block 0 8 0 8 0 8 units box", "create_box 1 box", "create_atoms 1 box",
              "displace_atoms all random 0.1 0.1 0.1 9132 units box", "set type 1 diameter 0.6",
              "set type 1 density 3.0", "comm_modify vel yes cutoff 2.0", "timestep 1.0"});
    commands(before);
    command("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu " + num(nu) + " nevery " +
            std::to_string(nevery) + " force 1e-6 0 0 couple drag " + fix_extra);
  }
};

// exact-difference forcing of the drag: the reported fluid momentum (u*: pre-collision + F/2)
// plus that of the automata (Verlet: + F/2 of the current step) is constant.  Density 50: the
// automata's response time m / (3 pi mu d) = 10 fluid steps (the drag on them is explicit)
TEST_F(LbeDragCoupling, MomentumOfFluidAndAutomataIsConserved)
{
  make_cloud(8, 60, 0.6, "nu 0.1 couple drag", 50.0);
  commands({"velocity all create 1e-3 8812 mom no loop geom", "fix move all nve/sphere",
            "run 0 post no"});
  const auto p0 = sphere_momentum();
  const double scale = std::fabs(p0[0]) + std::fabs(p0[1]) + std::fabs(p0[2]);
  for (int block = 0; block < 4; block++) {
    command("run 50 post no");
    const auto ps = sphere_momentum();
    for (int d = 0; d < 3; d++)
      EXPECT_NEAR(ps[d] + vector(1 + d), p0[d], 1e-13 * scale) << "component " << d;
  }
  const auto ps = sphere_momentum();
  EXPECT_LT(std::fabs(ps[0]), 0.9 * std::fabs(p0[0])) << "no momentum went to the fluid";
}

// A 2 mm sand grain (rho_s = 2650 kg/m^3) settling in water (rho_f = 1000 kg/m^3, the drag
// law's viscosity 1e-3 Pa s) in SI units: its velocity relative to the fluid must reach the
// terminal velocity of the drag law, Schiller-Naumann's (Wen & Yu at porosity 1),
// (rho_s - rho_f) g d^2 / (18 mu) = w (1 + 0.15 Re^0.687), Re = rho_f d w / mu, within 2 %: the
// automaton's own volume lowers its node porosity by up to 0.42 % (d = 0.2 dx), which the
// swarm factor eps^-2.65 turns into a velocity up to 0.7 % slower; the lattice's viscosity
// (tau = 1, ~1e4 x the drag law's) keeps the fluid the grain drags along to ~1e-5 of w; the
// grain relaxes in m / (C V) = 0.045 s, 1/11 of the run.  Pressure-gradient force off, the
// grain's weight its submerged weight; an upward body force on the fluid balances it (no net
// momentum).  nevery 5 and 50 (fluid steps 1e-4 and 1e-3 s), on every rank count
TEST_F(LbeDragCoupling, SettlingGrainReachesTheDragLawsTerminalVelocityInWater)
{
  const double d = 0.002, rho_s = 2650.0, rho_f = 1000.0, mu = 1e-3, dx = 0.01, L = 0.06;
  const double dt = 2e-5, g_sub = 9.81 * (1.0 - rho_f / rho_s);
  const double m = rho_s * PI / 6.0 * d * d * d;
  // terminal velocity of the drag law by bisection
  const double stokes = (rho_s - rho_f) * 9.81 * d * d / (18.0 * mu);
  double lo = 0.0, hi = stokes;
  for (int it = 0; it < 200; it++) {
    const double w = 0.5 * (lo + hi);
    (w * (1.0 + 0.15 * std::pow(rho_f * d * w / mu, 0.687)) < stokes ? lo : hi) = w;
  }
  const double w_terminal = 0.5 * (lo + hi);
  for (int nevery : {5, 50}) {
    const double dt_f = nevery * dt, nu = (1.0 - 0.5) / 3.0 * dx * dx / dt_f;
    const double balance = m * g_sub / (rho_f * (L * L * L - m / rho_s));
    commands({"units si", "atom_style sphere", "atom_modify map array", "boundary p p p",
              "region box block 0 " + num(L) + " 0 " + num(L) + " 0 " + num(L) + " units box",
              "create_box 1 box", "create_atoms 1 single 0.0313 0.0287 0.05 units box",
              "set atom 1 diameter " + num(d) + " density " + num(rho_s), "neighbor 0.001 bin",
              "comm_modify vel yes cutoff 0.012", "timestep " + num(dt), "fix move all nve/sphere",
              "fix fall all gravity " + num(g_sub) + " vector 0 0 -1",
              "fix lb all lbe_d3q19 dx " + num(dx) + " rho " + num(rho_f) + " nu " + num(nu) +
                  " nevery " + std::to_string(nevery) + " force 0 0 " + num(balance) +
                  " couple drag pressure no drag_viscosity " + num(mu)});
    command("run 20000 post no");    // 0.4 s: 9 relaxation times
    double w_sum = 0.0;
    const int samples = 10;
    for (int k = 0; k < samples; k++) {
      command("run 500 post no");
      const double v_grain = sphere_momentum()[2] / m;
      w_sum += vector(3) / vector(0) - v_grain;    // grain relative to the fluid's mean
    }
    const double w = w_sum / samples;
    if (me == 0)
      std::printf("[ info ] settling grain in water, nevery %d: w %.6g m/s, drag law %.6g m/s "
                  "(Re %.1f, Stokes %.4g m/s)\n",
                  nevery, w, w_terminal, rho_f * d * w_terminal / mu, stokes);
    EXPECT_NEAR(w / w_terminal, 1.0, 0.02) << "nevery " << nevery;
    EXPECT_LT(w / w_terminal, 1.0 + 1e-3) << "the swarm factor only slows the grain";
    command("clear");
  }
}

// Darcy flow through a fixed bed (low Reynolds number): automata on a simple cubic lattice of
// spacing L/m with random displacements of up to 0.1 dx (uniform porosity on the lattice
// scale, as in a packing; fully random positions add Poisson porosity fluctuations).  The
// drag law is Ergun's, so the permeability mu U / (rho g) from the superficial velocity U must
// be Ergun's eps^3 d^2 / (150 (1 - eps)^2) within 5 % (trilinear porosity of the jittered bed)
// and within 25 % of Kozeny-Carman's eps^3 d^2 / (180 (1 - eps)^2) (Ergun is 1.2 x KC)
TEST_F(LbeDragCoupling, DarcyPermeabilityOfAFixedBed)
{
  if (nprocs > 1) GTEST_SKIP() << "analytic case on one rank";
  const int L = 8;
  const double d = 0.6, nu = 0.1, g = 1e-7;
  for (int m : {14, 13}) {
    const double a = double(L) / m;
    const std::string l = std::to_string(L);
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
              "lattice sc " + num(1.0 / (a * a * a)),
              "region box block 0 " + l + " 0 " + l + " 0 " + l + " units box", "create_box 1 box",
              "create_atoms 1 box",
              "displace_atoms all random 0.1 0.1 0.1 "
              "9132 units box",
              "set type 1 diameter " + num(d), "set type 1 density 3.0",
              "comm_modify vel yes cutoff 2.0", "timestep 1.0",
              "fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu " + num(nu) + " force " + num(g) +
                  " 0 0 couple drag"});
    const double eps = 1.0 - double(m) * m * m * (PI / 6.0 * d * d * d) / (L * L * L);
    command("run 400 post no");
    // superficial velocity: the lattice velocity u* (eps times the interstitial one)
    const double U = mean_velocity_x();
    const double k = nu * U / g;    // mu U / (rho g) with rho = 1
    const double ergun = eps * eps * eps * d * d / (150.0 * (1.0 - eps) * (1.0 - eps));
    const double kozeny = ergun * 150.0 / 180.0;
    EXPECT_NEAR(k / ergun, 1.0, 0.05) << "eps = " << eps;
    EXPECT_NEAR(k / kozeny, 1.0, 0.25) << "eps = " << eps;
    // steady: the bed takes all the momentum the body force gives the fluid's volume fraction
    EXPECT_NEAR(vector(6) / (eps * g * L * L * L), 1.0, 1e-3);
    std::printf("[ info ] drag, eps = %.3f: k = %.4g, Ergun %.4g (%+.1f %%), Kozeny-Carman %.4g "
                "(%+.1f %%)\n",
                eps, k, ergun, 100 * (k / ergun - 1), kozeny, 100 * (k / kozeny - 1));
    command("clear");
  }
}

// drag_viscosity mu_d = S rho nu: the drag law's viscosity S times the fluid's, so the
// permeability of the same fixed bed is the unscaled one over S (Darcy regime).  What does not
// scale is the lattice's viscous stress between cells of different porosity, which resists the
// flow as nu / (beta dx^2) of the drag does: 0.5 % at S = 1 in this bed (beta = 19 in lattice
// units), nothing at large S, so k S rises with S by ~1 % (measured +0.56 % at S = 20, +1.12 %
// at 500): tolerance 2 %, and k S not falling with S.  The inertial Ergun term (Re ~ 1e-4) is
// below 1e-4.  Also k S within 5 % of Ergun's (as above)
TEST_F(LbeDragCoupling, DragViscosityDividesThePermeability)
{
  if (nprocs > 1) GTEST_SKIP() << "analytic case on one rank";
  const double d = 0.6, nu = 0.1, g = 1e-7, a = 8.0 / 13;
  std::vector<double> k;
  for (double scale : {1.0, 20.0, 500.0}) {
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
              "lattice sc " + num(1.0 / (a * a * a)), "region box block 0 8 0 8 0 8 units box",
              "create_box 1 box", "create_atoms 1 box",
              "displace_atoms all random 0.1 0.1 0.1 9132 units box", "set type 1 diameter 0.6",
              "set type 1 density 3.0", "comm_modify vel yes cutoff 2.0", "timestep 1.0",
              "fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu " + num(nu) + " force " + num(g) +
                  " 0 0 couple drag drag_viscosity " + num(scale * nu)});
    command("run 400 post no");
    k.push_back(nu * mean_velocity_x() / g * scale);    // k S
    // steady: the bed takes all the momentum the body force gives the fluid's volume fraction
    const double eps = 1.0 - 13.0 * 13 * 13 * (PI / 6.0 * d * d * d) / 512.0;
    EXPECT_NEAR(vector(6) / (eps * g * 512.0), 1.0, 1e-3)
        << "drag_viscosity " << scale << " rho nu";
    const double ergun = eps * eps * eps * d * d / (150.0 * (1.0 - eps) * (1.0 - eps));
    EXPECT_NEAR(k.back() / ergun, 1.0, 0.05) << "drag_viscosity " << scale << " rho nu";
    std::printf("[ info ] drag_viscosity %g rho nu: k S = %.6g (Ergun %.6g)\n", scale, k.back(),
                ergun);
    command("clear");
  }
  EXPECT_NEAR(k[1] / k[0], 1.0, 0.02);
  EXPECT_NEAR(k[2] / k[0], 1.0, 0.02);
  EXPECT_GE(k[1], k[0]);
  EXPECT_GE(k[2], k[1]);
}

// implicit yes (default): free automata in a dense bed, with a response time m / (C V_p) of
// 0.03-0.1 fluid steps, driven by a body force on the fluid.  The explicit exchange (implicit
// no) diverges there: at nevery 4 its Mach number after 100 steps is > 100 x the implicit one
// (measured 0.049 against 1e-4; at nevery 1 the automata are lost within 60 steps).  Implicit:
// stable for tau 0.55-1.5 and nevery 1 and 4, and
//  - the momentum of fluid and automata is what the body force gave the fluid's volume,
//    eps rho0 g V per fluid step: with the reported fluid momentum holding half of the last
//    fluid step's impulses and the automata half an MD step of their new force, P = (n_f - 1/2)
//    eps rho0 g V dt_f - F_h dt_f (N - 1) / (2 N) (F_h their hydrodynamic force, N = nevery),
//    to round-off (1e-9 relative);
//  - the automata move with the fluid: the slip m a / (C V_p) is 1e-4 of the velocity, so the
//    fluid's momentum per volume of fluid equals rho0 times the automata's velocity; tolerance
//    3 % (measured -1.1 % to +0.3 %: the trilinear porosity and velocity of the jittered bed)
TEST_F(LbeDragCoupling, ImplicitDragKeepsADenseBedOfLightAutomataStable)
{
  const double g = 1e-6;
  for (int nevery : {1, 4}) {
    for (double tau : {0.55, 1.0, 1.5}) {
      make_dense_bed(tau, nevery, {"fix move all nve/sphere"}, "");
      const int steps = 800, fluid_steps = steps / nevery;
      command("run " + std::to_string(steps) + " post no");
      const double solid = lmp->atom->natoms * PI / 6.0 * 0.6 * 0.6 * 0.6;
      const double volume = 512.0, eps = 1.0 - solid / volume, mass_s = 3.0 * solid;
      const auto ps = sphere_momentum();
      const double expected = (fluid_steps - 0.5) * eps * g * volume * nevery -
                              vector(6) * nevery * (nevery - 1) / (2.0 * nevery);
      EXPECT_NEAR((ps[0] + vector(1)) / expected, 1.0, 1e-9)
          << "tau " << tau << " nevery " << nevery;
      const double v_solid = ps[0] / mass_s, u_fluid = vector(1) / (eps * volume);
      EXPECT_NEAR(u_fluid / v_solid, 1.0, 0.03) << "tau " << tau << " nevery " << nevery;
      if (me == 0)
        std::printf("[ info ] dense free bed, tau %.2f nevery %d: momentum %.12g (expected %.12g), "
                    "fluid / automata velocity %.4f, Mach %.2e\n",
                    tau, nevery, ps[0] + vector(1), expected, u_fluid / v_solid, vector(5));
      command("clear");
    }
  }
  // the same bed with the explicit exchange: growing within 100 steps
  double mach[2];
  for (int implicit : {0, 1}) {
    make_dense_bed(1.0, 4, {"fix move all nve/sphere"},
                   std::string("guard warn implicit ") + (implicit ? "yes" : "no"));
    command("run 100 post no");
    mach[implicit] = vector(5);
    command("clear");
  }
  EXPECT_GT(mach[0], 100.0 * mach[1]) << "explicit " << mach[0] << ", implicit " << mach[1];
}

// implicit yes, automata held in place by their other forces: each tethered to its site by a
// spring (fix spring/self, damped by fix viscous, both before fix lbe_d3q19 so that the implicit
// solve sees them) in Darcy flow.  An automaton that keeps its velocity gets the fixed bed's
// drag c (u* - v) in total, but its response term is spread over its 8 nodes by the weights
// alone, not like the flow: the steady permeability exceeds that of the same bed not
// integrated at all (explicit exchange, no motion) by an amount that grows with C V_p dt_f / m
// (measured +1.2 % at tau 0.55, where C V_p dt_f / m ~ 2; +10 % at tau 1, +20 % at 1.5; +0.3 %
// for a single automaton at tau 1).  Reference: the fixed bed within 2 % at tau 0.55, and
// Ergun within 5 % as in the fixed-bed test.  (The explicit exchange on the tethered bed
// diverges.)
TEST_F(LbeDragCoupling, ImplicitDragOnTetheredAutomataKeepsTheFixedBedPermeability)
{
  if (nprocs > 1) GTEST_SKIP() << "steady state on one rank";
  const double g = 1e-6, tau = 0.55, nu = (tau - 0.5) / 3.0;
  double k[2];
  for (int tethered : {0, 1}) {
    const std::vector<std::string> held = {
        "fix move all nve/sphere", "fix tether all spring/self 0.1", "fix damp all viscous 0.05"};
    make_dense_bed(tau, 1, tethered ? held : std::vector<std::string>{}, "");
    command("run 1500 post no");    // steady after 1000 steps (drag-dominated)
    k[tethered] = permeability(nu, g);
    command("clear");
  }
  const double eps = 1.0 - 2197 * PI / 6.0 * 0.216 / 512.0;
  const double ergun = eps * eps * eps * 0.36 / (150.0 * (1.0 - eps) * (1.0 - eps));
  EXPECT_NEAR(k[1] / k[0], 1.0, 0.02);
  EXPECT_NEAR(k[1] / ergun, 1.0, 0.05);
  if (me == 0)
    std::printf(
        "[ info ] tethered bed, tau 0.55: k = %.5g, fixed bed %.5g (%+.2f %%), Ergun %.5g\n", k[1],
        k[0], 100 * (k[1] / k[0] - 1), ergun);
}

// Seepage through a bed layer with free fluid above (periodic column, drive g along z over
// its whole height H, bed of height L_b): model A momentum balance (fluid pressure force
// -eps grad p, body force on eps) gives the Darcy flux of the effective head gradient
// rho g H / L_b through the bed, q = k_Ergun rho g H / (mu L_b), with q the superficial
// velocity, which is the lattice velocity u* (uniform along z: div(rho u*) = 0).  Tolerance
// 10 %: 5 % as in the fixed-bed test plus the one-cell trilinear smearing of each of the bed's
// two faces (2 of 16 cells, the drag law being convex in eps); measured +6.0 %.  Reading u*
// as the interstitial velocity (as before) would give eps q = 0.62 q.
TEST_F(LbeDragCoupling, SeepageThroughABedLayerMatchesErgun)
{
  if (nprocs > 1) GTEST_SKIP() << "analytic case on one rank";
  MCA_PHYSICS_ONLY("a steady state of DarcyPermeabilityOfAFixedBed's code path");
  const int L = 4, H = 32, Lb = 16, m = 6;
  const double d = 0.6, nu = 0.05, g = 1e-7, a = double(L) / m;
  commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
            "lattice sc " + num(1.0 / (a * a * a)), "region box block 0 4 0 4 0 32 units box",
            "create_box 1 box", "region bed block 0 4 0 4 0 " + num(Lb - 0.01) + " units box",
            "create_atoms 1 region bed", "displace_atoms all random 0.1 0.1 0.1 9132 units box",
            "set type 1 diameter " + num(d), "set type 1 density 3.0",
            "comm_modify vel yes cutoff 2.0", "timestep 1.0",
            "fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu " + num(nu) + " force 0 0 " + num(g) +
                " couple drag"});
  const bigint spheres = lmp->atom->natoms;
  const double eps = 1.0 - double(spheres) * (PI / 6.0 * d * d * d) / (L * L * Lb);
  auto flux = [&]() {
    FixLbeD3Q19 *lb = fluid();
    double local = 0.0, sum = 0.0;
    for (int k = 0; k < lb->n[2]; k++)
      for (int j = 0; j < lb->n[1]; j++)
        for (int i = 0; i < lb->n[0]; i++) local += lb->velocity(i, j, k)[2];
    MPI_Allreduce(&local, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return sum / (L * L * H);
  };
  command("run 2400 post no");    // pressure diffusion through the bed: ~300 steps
  const double q1 = flux();
  command("run 300 post no");
  const double q = flux();
  EXPECT_NEAR(q1 / q, 1.0, 1e-3) << "steady";
  const double ergun = eps * eps * eps * d * d / (150.0 * (1.0 - eps) * (1.0 - eps));
  const double expected = ergun * g * H / (nu * Lb);
  EXPECT_NEAR(q / expected, 1.0, 0.10) << "eps = " << eps;
  std::printf("[ info ] seepage through a bed layer, eps = %.3f: q = %.5g, Ergun %.5g (%+.1f %%)\n",
              eps, q, expected, 100.0 * (q / expected - 1.0));
}

// Darcy flow through a fixed random packing in couple drag (D = 0.5 dx, ~4 automata per cell,
// porosities 0.5 and 0.6): the permeability is that of the drag law's Ergun term, within 6 %
// (measured +3 to +4 %: the cell-scale porosity fluctuations of a random packing, Ergun's
// resistance being convex in eps; the jittered lattice of DarcyPermeabilityOfAFixedBed has
// none), and so 1.2 x Kozeny-Carman's (Ergun's 150 vs KC's 180): within 30 % of KC.  With
// dx = 1.5 d (examples/seepage) the fluctuations are larger: 1.28 x Ergun.
TEST_F(LbeDragCoupling, DarcyThroughARandomPackingMatchesErgun)
{
  if (nprocs > 1) GTEST_SKIP() << "analytic case on one rank";
  MCA_PHYSICS_ONLY("steady states of DarcyPermeabilityOfAFixedBed's code path");
  const double nu = 0.1, g = 1e-7, d = 0.5;
  for (double phi : {0.5, 0.4}) {
    const double eps = make_random_packing(
        20.0, phi, d, 5519, "nu " + num(nu) + " force " + num(g) + " 0 0 couple drag", 1.2);
    command("run 800 post no");
    const double k1 = permeability(nu, g);
    command("run 100 post no");
    const double k = permeability(nu, g);
    ASSERT_NEAR(k1 / k, 1.0, 1e-3) << "not steady";
    const double ergun = eps * eps * eps * d * d / (150.0 * (1.0 - eps) * (1.0 - eps));
    const double kozeny = ergun * 150.0 / 180.0;
    EXPECT_NEAR(k / ergun, 1.0, 0.06) << "eps = " << eps;
    EXPECT_NEAR(k / kozeny, 1.0, 0.30) << "eps = " << eps;
    std::printf("[ info ] drag random packing, eps = %.3f: k = %.4g, Ergun %.4g (%+.1f %%), "
                "Kozeny-Carman %.4g (%+.1f %%)\n",
                eps, k, ergun, 100 * (k / ergun - 1), kozeny, 100 * (k / kozeny - 1));
    command("clear");
  }
}

// Archimedes: fixed automata in a closed column of fluid under gravity (walls below and above,
// automata down to the bottom wall).  The fluid's body force acts on its volume fraction eps
// and the automata get -V_p grad p with the reaction on their nodes, so the hydrostatic state
// has grad p = rho0 g on every node whatever the packing (fix_lbe_d3q19_drag.cpp): each
// automaton gets the buoyancy rho0 g V_p.  Tolerance 1 %: the density varies by
// g H / c_s^2 = 5e-4 over the column and the acoustic transient decays to < 1e-4 in 3000
// steps (nu k^2 t = 12 for the slowest mode).  Without the pressure force the automata get
// only the drag of a spurious circulation.
TEST_F(LbeDragCoupling, HydrostaticColumnGivesArchimedesBuoyancy)
{
  const double g = 1e-5, d = 0.6;
  for (const char *pressure : {"yes", "no"}) {
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p f",
              "region box block 0 8 0 8 0 16", "create_box 1 box",
              "region bed block 0 8 0 8 0.05 8", "create_atoms 1 random 150 9317 bed",
              "set type 1 diameter " + num(d), "set type 1 density 3.0",
              "comm_modify vel yes cutoff 1.66", "timestep 1.0",
              std::string("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1 force 0 0 ") + num(-g) +
                  " wall zlo wall zhi couple drag pressure " + pressure,
              "run 3000 post no"});
    const double volume = 150 * PI / 6.0 * d * d * d, archimedes = g * volume;
    double worst = 0.0, local_worst = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      const double fz = fluid()->array_atom[i][2], vp = PI / 6.0 * d * d * d;
      local_worst = std::max(local_worst, std::fabs(fz / (g * vp) - 1.0));
    }
    MPI_Allreduce(&local_worst, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    // pore pressure at each automaton (per-atom columns 7, 8): gauge p - p0 and its excess
    // over the hydrostatic line through p0 at mid-height, rho0 g (8 - z) for gravity -g along
    // z; at rest the excess is zero.  Tolerance 1e-3 rho0 g H: the lattice density profile is
    // exponential, not linear, by (g H / c_s^2)^2 ~ 2e-7, and the acoustic transient is < 1e-4.
    // Automata within half a cell of the wall take the first node's value (an error of up to
    // rho0 g dx / 2 = 0.03 rho0 g H here): they are left out
    double gauge_error = 0.0, excess = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) {
      const double *h = fluid()->array_atom[i], z = lmp->atom->x[i][2];
      if (z < 0.5) continue;
      gauge_error = std::max(gauge_error, std::fabs(h[6] - g * (8.0 - z)));
      excess = std::max(excess, std::fabs(h[7]));
    }
    double errors[2] = {gauge_error, excess}, worst_errors[2];
    MPI_Allreduce(errors, worst_errors, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    if (std::string(pressure) == "yes") {
      EXPECT_LT(worst_errors[0], 1e-3 * g * 16.0) << "gauge pore pressure against rho0 g (8 - z)";
      EXPECT_LT(worst_errors[1], 1e-3 * g * 16.0) << "excess pore pressure at rest";
      EXPECT_NEAR(vector(8) / archimedes, 1.0, 0.01);
      EXPECT_LT(worst, 0.01) << "largest deviation of one automaton from rho g V_p";
      EXPECT_LT(vector(5), 1e-8) << "fluid at rest (Mach; measured 2e-10)";
    } else {
      // eps rho0 g alone is no gradient where eps varies sideways: it stirs a circulation
      // through the bed whose drag is all the automata get (measured 0.12 rho g V, Mach 1e-6)
      EXPECT_LT(vector(8) / archimedes, 0.5) << "drag alone is not Archimedes";
      EXPECT_GT(vector(5), 1e-7) << "eps-weighted gravity stirs the fluid";
    }
    if (me == 0)
      std::printf("[ info ] hydrostatic column, pressure %s: buoyancy %.6g = %.5f rho g V, "
                  "worst automaton %.2e, Mach %.2e, pore pressure error %.2e rho0 g H\n",
                  pressure, vector(8), vector(8) / archimedes, worst, vector(5),
                  worst_errors[0] / (g * 16.0));
    command("clear");
  }
}

// a bed layer driven down at constant speed v_s (fix move) in a box closed by walls: the
// automata displace the fluid volume they enter (the fluid's continuity with d eps/dt), so the
// volume flux of the mixture, u* + (1 - eps) v_s, is zero through every horizontal plane and
// the fluid's momentum is -rho0 v_s V_solid whatever the layer's porosity profile (measured
// +0.7 to +1.1 % over 2000-4000 steps; tolerance 3 %: the lattice fluid is weakly compressible
// and the density drop across the layer, ~1.5 %, shifts a little mass).  Without the term
// (displace no) the fluid is not pushed out: its momentum is < 5 % of that (measured 0.4-1 %)
TEST_F(LbeDragCoupling, LayerMovingTowardsAWallExpelsItsVolumeOfFluid)
{
  const double v_s = 2e-4, d = 0.8;
  const int n_automata = 400;
  const double expelled = v_s * n_automata * PI / 6.0 * d * d * d;    // -rho0 v_s V_solid
  for (const char *displace : {"yes", "no"}) {
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p f",
              "region box block 0 8 0 8 0 24", "create_box 1 box",
              "region layer block 0 8 0 8 9 15",
              "create_atoms 1 random " + std::to_string(n_automata) + " 9317 layer",
              "set type 1 diameter " + num(d), "set type 1 density 3.0",
              "comm_modify vel yes cutoff 1.66", "timestep 1.0",
              std::string("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1 wall zlo wall zhi couple "
                          "drag displace ") +
                  displace,
              "fix move all move linear 0 0 " + num(-v_s), "run 2000 post no"});
    const double mass = vector(0);
    double momentum = 0.0;    // mean over the next 2000 steps (acoustic and Darcy transients)
    const int chunks = 200;
    for (int c = 0; c < chunks; c++) {
      command("run 10 post no");
      momentum += vector(3) / chunks;
    }
    EXPECT_NEAR(vector(0) / mass, 1.0, 1e-11) << "lattice mass (round-off of 2000 steps)";
    if (std::string(displace) == "yes")
      EXPECT_NEAR(momentum / expelled, 1.0, 0.03);
    else
      EXPECT_LT(std::fabs(momentum / expelled), 0.05);
    if (me == 0)
      std::printf("[ info ] layer moving towards a wall, displace %s: fluid momentum %.5g = %.4f "
                  "rho0 v_s V_solid\n",
                  displace, momentum, momentum / expelled);
    command("clear");
  }
}

// positions, velocities and hydrodynamic forces of the cloud after 100 steps are the same on
// 1, 2 and 4 ranks (node halos exchanged forward and in reverse); create_atoms random gives
// the same positions on any rank count but numbers them differently, so atoms are compared
// in the order of their initial positions
TEST_F(LbeDragCoupling, SameStateOnAnyRankCount)
{
  make_cloud(8, 60, 0.6, "nu 0.1 force 1e-5 0 0 couple drag", 50.0);
  Atom *atom = lmp->atom;
  auto by_id = [&](int width, const std::function<void(int, double *)> &fill) {
    std::vector<double> local(60 * width, 0.0), all(local.size());
    for (int i = 0; i < atom->nlocal; i++) fill(i, &local[width * (atom->tag[i] - 1)]);
    MPI_Allreduce(local.data(), all.data(), int(all.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  };
  const auto x0 = by_id(3, [&](int i, double *row) {
    for (int d = 0; d < 3; d++) row[d] = atom->x[i][d];
  });
  std::vector<int> order(60);
  for (int m = 0; m < 60; m++) order[m] = m;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::lexicographical_compare(&x0[3 * a], &x0[3 * a + 3], &x0[3 * b], &x0[3 * b + 3]);
  });
  commands({"velocity all set 0.001 -0.002 0.0005", "fix move all nve/sphere", "run 100 post no"});
  const auto by_tag = by_id(9, [&](int i, double *row) {
    for (int d = 0; d < 3; d++) {
      row[d] = atom->x[i][d];
      row[3 + d] = atom->v[i][d];
      row[6 + d] = fluid()->array_atom[i][d];
    }
  });
  std::vector<double> state;
  for (int m : order) state.insert(state.end(), &by_tag[9 * m], &by_tag[9 * m + 9]);
  MCATest::check_against_one_rank(state, "lbe_drag_cloud.reference", nprocs, me, 1e-12);
}

// a restarted coupled run continues bit for bit: fluid populations (global restart data) and
// each automaton's hydrodynamic force (per-atom restart data, acting until the next fluid step)
TEST_F(LbeDragCoupling, RestartContinuesBitForBit)
{
  const std::string file = scratch("restart");
  const std::string fix = "fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1 nevery 2 force 1e-5 0 0 "
                          "couple drag";
  make_cloud(8, 60, 0.6, "nu 0.1 nevery 2 force 1e-5 0 0 couple drag", 50.0);
  commands({"velocity all set 0.001 -0.002 0.0005", "fix move all nve/sphere", "run 51 post no",
            "write_restart " + file, "run 51 post no"});
  auto state = [&]() {
    std::vector<double> local(60 * 6, 0.0), all(local.size());
    Atom *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 3; d++) {
        local[6 * (atom->tag[i] - 1) + d] = atom->v[i][d];
        local[6 * (atom->tag[i] - 1) + 3 + d] = fluid()->array_atom[i][d];
      }
    MPI_Allreduce(local.data(), all.data(), int(all.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  };
  const auto continuous = state();
  commands({"clear", "read_restart " + file, "comm_modify vel yes cutoff 1.16", "timestep 1.0", fix,
            "fix move all nve/sphere", "run 51 post no"});
  EXPECT_EQ(state(), continuous);
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) {
    std::remove(file.c_str());
    std::remove((file + ".lbe").c_str());    // the fluid's file
  }
}

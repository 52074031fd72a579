/* ----------------------------------------------------------------------
   fix lbe_d3q19 couple drag: a dense bed of unresolved automata held up by the fluid alone
   (fluidised) for 1e5 MD steps.  References: the drag law's flux at the bed's porosity
   (Ergun/Gidaspow), momentum of fluid + automata conserved to round-off, on 1, 2 and 4 ranks.
   Long (1e5 steps per case): in the full tier.
------------------------------------------------------------------------- */

#include "lbe_coupling_test.h"

#include <algorithm>
#include <cstdio>
#include <string>

using MCATest::num;
using MCATest::PI;

class LbeFluidisedBed : public LbeCouplingTest {};

// 512 automata (d = 0.48 dx, rho_s / rho_f = 3: with dx = 5 mm grains of 2.4 mm) on a jittered
// simple cubic lattice of spacing dx/2 (commensurate with the lattice: every node has the same
// porosity, 0.537) in a periodic 4^3 box, under their weight (gravity g_s along -z) and an
// upward body force on the fluid that balances it (no net external force; the pressure-gradient
// force off, so the drag alone holds the bed).  A weak soft repulsion between neighbours keeps
// the bed's structure (without contacts the automata cluster, as in a real fluidised bed, and
// the fluid channels through the looser regions: 1.3-1.7 x the flux).  At tau = 0.6 and 1.0,
// nevery 1 and 50:
//  - the bed stays stable: the fix's guard stops the run at a lattice Mach number above 0.2
//    at any fluid step (the start's transient peaks at 0.12 at nevery 50, before the bed has
//    taken up the fluid's first impulse), and the largest Mach number of the second half's
//    snapshots (every 5000 steps) is below twice the first half's after the transient (no
//    growth: snapshots scatter by up to 30 % at nevery 1 where the Mach number is 6e-4, an
//    unstable exchange grows 100 x within 100 steps; 0.044 at nevery 50 is mostly the whole
//    system's drift from the start's half fluid step of weight impulse);
//  - its superficial flux relative to the automata, averaged over the second half (the bed's
//    dynamics are chaotic: snapshots scatter, and differ between rank counts after 1e5 steps),
//    is the drag law's at its porosity, weight / beta, within 5 % at tau 0.6 and 15 % at
//    tau 1.0 (the implicit response spread over the nodes by the weights alone grows with
//    C V_p dt_f / m, i.e. with tau: +10 % at tau 1 in test_lbe_drag's tethered bed; measured
//    on 1, 2, 4 ranks +0.7 % to +2.4 % at tau 0.6, +4.6 % to +10.2 % at tau 1.0);
//  - the momentum of fluid and automata (the automata's share of the hydrodynamic force not
//    yet integrated over the fluid step counted, as in test_lbe_drag's dense free bed) is
//    constant to round-off, 1e-10 of the weight's impulse, between the run's two halves
//    (measured 1.5e-13 at nevery 50, 1.3e-11 at nevery 1).
TEST_F(LbeFluidisedBed, DenseBedUnderUpwardFlowStaysStableFor1e5Steps)
{
  MCA_PHYSICS_ONLY("1e5 MD steps of test_lbe_drag's dense-bed code path");
  const int n_automata = 512, block_steps = 5000, blocks = 20;
  const double q0 = 1e-4, d = 0.48, rho_s = 3.0, volume = 64.0;
  const double v_s = n_automata * PI / 6.0 * d * d * d, m_s = rho_s * v_s;
  const double eps = 1.0 - v_s / volume;
  for (int nevery : {50, 1}) {
    // Gidaspow (Ergun's viscous term): drag per bed volume beta w, w the relative velocity,
    // beta = 150 (1 - eps)^2 mu / (eps d^2); per MD step nu = (tau - 1/2) / (3 nevery)
    const auto beta = [&](double tau) {
      return 150.0 * (1.0 - eps) * (1.0 - eps) * (tau - 0.5) / (3.0 * nevery) / (eps * d * d);
    };
    // the weight per bed volume (1 - eps) rho_s g_s that needs a relative superficial flux q0
    // at tau = 0.6, beta q0 / eps: the same forces at every tau
    const double g_s = beta(0.6) * q0 / eps / ((1.0 - eps) * rho_s);
    for (double tau : {0.6, 1.0}) {
      const double q_expected = eps * (1.0 - eps) * rho_s * g_s / beta(tau);
      const double nu = (tau - 0.5) / (3.0 * nevery);
      // ghost cutoff: the drag's minimum, dx + skin / 2 (in so small a box the ghosts
      // outnumber the automata and cost most of the coupling's time)
      commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
                "lattice sc 8.0", "region box block 0 4 0 4 0 4 units box", "create_box 1 box",
                "create_atoms 1 box", "displace_atoms all random 0.01 0.01 0.01 9132 units box",
                "set type 1 diameter " + num(d), "set type 1 density " + num(rho_s),
                "pair_style soft 0.5", "pair_coeff * * 4e-4", "neighbor 0.1 bin",
                "comm_modify vel yes cutoff 1.06", "timestep 1.0", "fix move all nve/sphere",
                "fix fall all gravity " + num(g_s) + " vector 0 0 -1"});
      ASSERT_EQ(lmp->atom->natoms, n_automata);
      command("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu " + num(nu) + " nevery " +
              std::to_string(nevery) + " force 0 0 " + num(m_s * g_s / (volume - v_s)) +
              " mach_max 0.2 couple drag pressure no");
      const auto momentum = [&]() {
        return sphere_momentum()[2] + vector(3) + vector(8) * (nevery - 1) / 2.0;
      };
      // superficial flux relative to the automata: eps (u_fluid - v_bed)
      const auto flux = [&]() {
        return eps * (vector(3) / (eps * volume) - sphere_momentum()[2] / m_s);
      };
      // 20 blocks of 5000 steps: the first two the start's transient, blocks 2-9 the first
      // half's reference, blocks 10-19 the second half
      double mach_first = 0.0, mach_second = 0.0, q_mean = 0.0, p_half = 0.0;
      for (int block = 0; block < blocks; block++) {
        if (block == blocks / 2) p_half = momentum();
        command("run " + std::to_string(block_steps) + " post no");
        if (block < blocks / 2) {
          if (block >= 2) mach_first = std::max(mach_first, vector(5));
        } else {
          mach_second = std::max(mach_second, vector(5));
          q_mean += flux() / (blocks / 2);
        }
      }
      const double drift = (momentum() - p_half) / (m_s * g_s * (blocks / 2) * block_steps);
      if (me == 0)
        std::printf("[ info ] fluidised bed, tau %.1f nevery %d: flux through the bed %.4g x the "
                    "drag law's, momentum drift %.3g of the weight's impulse, largest Mach %.3e in "
                    "the first half, %.3e in the second\n",
                    tau, nevery, q_mean / q_expected, drift, mach_first, mach_second);
      const char *where = tau < 0.8 ? "tau 0.6" : "tau 1.0";
      EXPECT_NEAR(q_mean / q_expected, 1.0, tau < 0.8 ? 0.05 : 0.15)
          << where << " nevery " << nevery;
      EXPECT_LT(mach_second, 2.0 * mach_first) << where << " nevery " << nevery;
      EXPECT_NEAR(drift, 0.0, 1e-10) << where << " nevery " << nevery;
      command("clear");
    }
  }
}

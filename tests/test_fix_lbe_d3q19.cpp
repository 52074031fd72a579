/* ----------------------------------------------------------------------
   fix lbe_d3q19: lattice Boltzmann fluid against analytic solutions (doc/lbe_theory.rst),
   conservation laws, decomposition independence and restart.
------------------------------------------------------------------------- */

#include "mca_test_lammps.h"

#include "domain.h"
#include "fix_lbe_d3q19.h"
#include "lbe_d3q19_lattice.h"
#include "modify.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

using namespace LAMMPS_NS;
using MCATest::num;

namespace {
constexpr double PI = 3.14159265358979323846;
}    // namespace

/* ----------------------------------------------------------------------
   the node kernel alone: EDM forcing adds exactly F to the momentum and keeps the mass
------------------------------------------------------------------------- */

TEST(D3Q19Kernel, ExactDifferenceForcingAddsExactlyTheForce)
{
  double f[D3Q19::Q];
  const double u0[3] = {0.02, -0.01, 0.005};
  for (int q = 0; q < D3Q19::Q; q++) f[q] = D3Q19::equilibrium(q, 1.1, u0) * (1.0 + 0.01 * q);
  double rho, j[3];
  D3Q19::moments(f, rho, j);
  const double u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
  const double force[3] = {1e-4, 2e-4, -3e-4};
  const double du[3] = {force[0] / rho, force[1] / rho, force[2] / rho};
  for (auto relax : {D3Q19::bgk(0.8), D3Q19::trt(0.8, 3.0 / 16.0)}) {
    double g[D3Q19::Q];
    std::copy(f, f + D3Q19::Q, g);
    D3Q19::collide(g, rho, u, du, relax);
    double rho2, j2[3];
    D3Q19::moments(g, rho2, j2);
    EXPECT_NEAR(rho2, rho, 1e-15);
    for (int d = 0; d < 3; d++) EXPECT_NEAR(j2[d], j[d] + force[d], 1e-16);
  }
}

/* ----------------------------------------------------------------------
   the row kernel the fix runs is the node kernel above, node by node (to round-off), for
   BGK and TRT, with a body acceleration, with and without a per-node force
------------------------------------------------------------------------- */

TEST(D3Q19Kernel, RowKernelEqualsNodeKernel)
{
  constexpr int Q = D3Q19::Q, NX = 13;    // odd length: vector body and remainder both run
  std::vector<double> fin(Q * NX), fout(Q * NX), rho(NX), ustar(3 * NX), force(3 * NX);
  for (int i = 0; i < NX; i++) {
    const double u0[3] = {0.03 * std::sin(i), -0.02 * std::cos(2.0 * i), 0.01 * i / NX};
    for (int q = 0; q < Q; q++)
      fin[q * NX + i] =
          D3Q19::equilibrium(q, 1.0 + 0.01 * i, u0) * (1.0 + 0.02 * std::sin(3.0 * q + i));
    for (int d = 0; d < 3; d++) force[d * NX + i] = 1e-4 * std::cos(i + 2.0 * d);
  }
  const double accel[3] = {2e-5, 0.0, -1e-5}, scale = 0.5;
  D3Q19::Row row;
  row.nx = NX;
  for (int q = 0; q < Q; q++) row.fin[q] = &fin[q * NX], row.fout[q] = &fout[q * NX];
  for (int d = 0; d < 3; d++) row.force[d] = &force[d * NX], row.ustar[d] = &ustar[d * NX];
  row.rho = rho.data();
  // with per-node forces, and without (row.force null: the pure fluid's kernel)
  for (bool node_force : {true, false})
    for (auto relax : {D3Q19::bgk(0.7), D3Q19::trt(1.3, 3.0 / 16.0)}) {
      for (int d = 0; d < 3; d++) row.force[d] = node_force ? &force[d * NX] : nullptr;
      D3Q19::collide_row(row, accel, scale, relax);
      for (int i = 0; i < NX; i++) {
        double f[Q], r, j[3], u[3], du[3];
        for (int q = 0; q < Q; q++) f[q] = fin[q * NX + i];
        D3Q19::moments(f, r, j);
        for (int d = 0; d < 3; d++) {
          const double total_force = r * accel[d] + (node_force ? scale * force[d * NX + i] : 0.0);
          u[d] = j[d] / r;
          du[d] = total_force / r;
          EXPECT_NEAR(ustar[d * NX + i], (j[d] + 0.5 * total_force) / r, 1e-15);
        }
        EXPECT_NEAR(rho[i], r, 1e-15);
        D3Q19::collide(f, r, u, du, relax);
        // same algebra, other evaluation order: a few ulp of populations below 1
        for (int q = 0; q < Q; q++) EXPECT_NEAR(fout[q * NX + i], f[q], 1e-15) << "q " << q;
      }
    }
}

/* ----------------------------------------------------------------------
   the write-back of a row: stream_copy() writes exactly the n values, to line-aligned and
   unaligned destinations alike (streaming stores only on whole aligned lines); lattice arrays
   start on a cache line, large ones on a 2 MB huge page
------------------------------------------------------------------------- */

TEST(D3Q19Kernel, StreamingWriteBackCopiesExactly)
{
  constexpr int L = D3Q19::LINE;
  std::vector<double> src(4 * L + 3);
  for (size_t i = 0; i < src.size(); i++) src[i] = 1.0 + 0.25 * double(i);
  D3Q19::LineVector dst(8 * L);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(dst.data()) % (L * sizeof(double)), 0u);
  for (int shift : {0, 1, 3, L}) {
    for (int n = 0; n <= int(src.size()); n++) {
      std::fill(dst.begin(), dst.end(), -1.0);
      D3Q19::stream_copy(dst.data() + shift, src.data(), n);
      D3Q19::store_fence();
      for (int i = 0; i < int(dst.size()); i++) {
        const bool inside = i >= shift && i < shift + n;
        ASSERT_EQ(dst[i], inside ? src[i - shift] : -1.0) << "shift " << shift << " n " << n;
      }
    }
  }
  D3Q19::LineVector large(size_t(1) << 20);    // 8 MB
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % (size_t(2) << 20), 0u);
}

class FixLbe : public MCATest::LammpsTest {
 protected:
  FixLbeD3Q19 *fluid()
  {
    return dynamic_cast<FixLbeD3Q19 *>(lmp->modify->fix[lmp->modify->find_fix("lb")]);
  }

  // an empty LAMMPS box of nx x ny x nz lattice cells (dx = 1, dt = 1)
  void make_box(int nx, int ny, int nz, const std::string &boundary, const std::string &fix_args,
                const std::string &extra = "")
  {
    commands({"units lj", "atom_style atomic", "boundary " + boundary, extra,
              "region box block 0 " + std::to_string(nx) + " 0 " + std::to_string(ny) + " 0 " +
                  std::to_string(nz),
              "create_box 1 box", "mass 1 1.0", "timestep 1.0",
              "fix lb all lbe_d3q19 dx 1.0 rho 1.0 " + fix_args});
  }

  // velocity component d of every node by global index, identical on every rank
  std::vector<double> global_velocity(int d)
  {
    FixLbeD3Q19 *lb = fluid();
    const int *N = lb->global_cells;
    std::vector<double> local(size_t(N[0]) * N[1] * N[2], 0.0), all(local.size());
    for (int k = 0; k < lb->n[2]; k++)
      for (int j = 0; j < lb->n[1]; j++)
        for (int i = 0; i < lb->n[0]; i++)
          local[(size_t(lb->lo[2] + k) * N[1] + lb->lo[1] + j) * N[0] + lb->lo[0] + i] =
              lb->velocity(i, j, k)[d];
    MPI_Allreduce(local.data(), all.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return all;
  }

  // mean over x, y of u_x at each z layer
  std::vector<double> profile_x_over_z()
  {
    const auto u = global_velocity(0);
    const int *N = fluid()->global_cells;
    std::vector<double> prof(N[2], 0.0);
    for (int k = 0; k < N[2]; k++)
      for (int j = 0; j < N[1]; j++)
        for (int i = 0; i < N[0]; i++) prof[k] += u[(size_t(k) * N[1] + j) * N[0] + i];
    for (double &p : prof) p /= double(N[0]) * N[1];
    return prof;
  }
};

/* ----------------------------------------------------------------------
   plane Poiseuille between halfway bounce-back walls at z = 0 and z = H = N dx, driven by a
   body acceleration g: u(z) = g z (H - z) / (2 nu), mean g H^2 / (12 nu) (the mean over the
   N cell-centre nodes of the exact parabola is that times 1 + 1/(2 N^2)).
   BGK at tau = 1: mean within 1 %, profile error falling at second order (fixed tau);
   TRT (Lambda = 3/16): the walls are exactly halfway, nodes on the parabola to 1e-9.
------------------------------------------------------------------------- */

TEST_F(FixLbe, PoiseuilleMeanVelocityAndSecondOrderConvergence)
{
  // physics against the analytic solution: once, on one rank (decomposition independence is
  // FixLbeDecomposition's subject; thousands of tiny halo exchanges crawl when oversubscribed)
  if (nprocs > 1) GTEST_SKIP() << "serial physics test";
  const double nu = 1.0 / 6.0, g = 1e-6;    // tau = 1/2 + 3 nu = 1
  std::vector<double> errors;
  for (int N : {8, 16, 32}) {
    for (const char *collision : {"bgk", "trt"}) {
      command("clear");
      make_box(2, 2, N, "p p f",
               "nu " + num(nu) + " force " + num(g) + " 0 0 wall zlo wall zhi collision " +
                   collision);
      // steady state: the slowest mode decays as exp(-nu (pi/H)^2 t): 40 e-folds
      const int steps = int(40.0 * N * N / (nu * PI * PI));
      command("run " + std::to_string(steps) + " post no");
      const auto prof = profile_x_over_z();
      double mean = 0.0, err2 = 0.0, norm2 = 0.0;
      for (int k = 0; k < N; k++) {
        const double z = k + 0.5, exact = g * z * (N - z) / (2.0 * nu);
        mean += prof[k] / N;
        err2 += (prof[k] - exact) * (prof[k] - exact);
        norm2 += exact * exact;
      }
      const double mean_exact = g * N * N / (12.0 * nu);
      if (std::string(collision) == "bgk") {
        // N = 8 is there for the convergence order; it is 1.6 % off (0.8 % from the node
        // average, the rest the BGK wall slip at tau = 1)
        if (N >= 16) {
          EXPECT_NEAR(mean, mean_exact, 0.01 * mean_exact) << "N = " << N;
        }
        errors.push_back(std::sqrt(err2 / norm2));
      } else {
        EXPECT_NEAR(mean, mean_exact * (1.0 + 0.5 / (N * N)), 1e-9 * mean_exact) << "N = " << N;
        EXPECT_LT(std::sqrt(err2 / norm2), 1e-9) << "TRT, N = " << N;
      }
    }
  }
  // observed order of the BGK profile error between successive refinements
  for (size_t r = 1; r < errors.size(); r++) {
    const double order = std::log(errors[r - 1] / errors[r]) / std::log(2.0);
    EXPECT_GT(order, 1.8) << "errors " << errors[r - 1] << " -> " << errors[r];
  }
}

/* ----------------------------------------------------------------------
   Couette flow, wall zhi moving at U: the linear profile u(z) = U z / H is exact for any
   tau with halfway bounce-back (BGK), to round-off once steady
------------------------------------------------------------------------- */

TEST_F(FixLbe, CouetteProfileIsExactForAnyTau)
{
  // physics against the analytic solution: once, on one rank (decomposition independence is
  // FixLbeDecomposition's subject; thousands of tiny halo exchanges crawl when oversubscribed)
  if (nprocs > 1) GTEST_SKIP() << "serial physics test";
  const int N = 8;
  const double U = 0.01;
  for (double nu : {0.05, 0.3}) {
    command("clear");
    make_box(2, 2, N, "p p f", "nu " + num(nu) + " wall zlo wall zhi velocity " + num(U) + " 0 0");
    command("run " + std::to_string(int(60.0 * N * N / (nu * PI * PI))) + " post no");
    const auto prof = profile_x_over_z();
    for (int k = 0; k < N; k++) EXPECT_NEAR(prof[k], U * (k + 0.5) / N, 1e-12) << "nu " << nu;
    // wall shear stress rho nu dU/dz from the profile equals rho nu U / H
    EXPECT_NEAR(nu * (prof[N - 1] - prof[0]) / (N - 1), nu * U / N, 1e-13);
  }
}

/* ----------------------------------------------------------------------
   2-D Taylor-Green vortex (uniform in z): kinetic energy decays as exp(-4 nu k^2 t)
------------------------------------------------------------------------- */

TEST_F(FixLbe, TaylorGreenDecayConfirmsViscosity)
{
  // physics against the analytic solution: once, on one rank (decomposition independence is
  // FixLbeDecomposition's subject; thousands of tiny halo exchanges crawl when oversubscribed)
  if (nprocs > 1) GTEST_SKIP() << "serial physics test";
  const int N = 32;
  const double nu = 0.1, U = 0.01, k = 2.0 * PI / N;
  make_box(N, N, 2, "p p p", "nu " + num(nu));
  fluid()->initialize([&](const double *x, double &rho, double *u) {
    rho = 1.0;
    u[0] = U * std::sin(k * x[0]) * std::cos(k * x[1]);
    u[1] = -U * std::cos(k * x[0]) * std::sin(k * x[1]);
    u[2] = 0.0;
  });
  command("run 0 post no");
  const double e0 = fluid()->compute_vector(4);
  const int steps = 200;
  command("run " + std::to_string(steps) + " post no");
  const double e1 = fluid()->compute_vector(4);
  // decay rate from the energy ratio vs 4 nu k^2 (1 %); the reported u* is at half steps
  const double rate = std::log(e0 / e1) / steps;
  EXPECT_NEAR(rate, 4.0 * nu * k * k, 0.01 * 4.0 * nu * k * k);
}

/* ----------------------------------------------------------------------
   mass to round-off in a closed box; in a periodic box the momentum grows by exactly the
   body-force impulse (EDM).  The reported u* of fluid step n is the half-step velocity of its
   collision: streamed momentum (n - 1 impulses) + F/2, so P = (n - 1/2) F V
------------------------------------------------------------------------- */

TEST_F(FixLbe, MassConservedAndMomentumEqualsImpulse)
{
  make_box(6, 5, 4, "f f f",
           "nu 0.1 wall xlo wall xhi wall ylo wall yhi wall zlo wall zhi velocity 0.02 0.01 0");
  command("run 0 post no");
  const double m0 = fluid()->compute_vector(0);
  ASSERT_GT(m0, 0.0);
  command("run 500 post no");
  EXPECT_NEAR(fluid()->compute_vector(0), m0, 1e-13 * m0);

  command("clear");
  const double g[3] = {1e-6, -2e-6, 5e-7};
  make_box(6, 5, 4, "p p p", "nu 0.1 force " + num(g[0]) + " " + num(g[1]) + " " + num(g[2]));
  const int steps = 300;
  command("run " + std::to_string(steps) + " post no");
  const double mass = fluid()->compute_vector(0);
  for (int d = 0; d < 3; d++)
    EXPECT_NEAR(fluid()->compute_vector(1 + d), (steps - 0.5) * g[d] * mass,
                1e-10 * std::fabs(steps * g[d] * mass));

  // a force ramped by an equal-style variable, a = c s at MD step s (evaluated every fluid
  // step): impulses c (1 + ... + N - 1) plus c N / 2 of the last step, P = c N^2 / 2 M
  command("clear");
  const double c = 1e-9;
  make_box(6, 5, 4, "p p p", "nu 0.1 force 0 v_ramp 0", "variable ramp equal " + num(c) + "*step");
  command("run " + std::to_string(steps) + " post no");
  EXPECT_NEAR(fluid()->compute_vector(2), 0.5 * c * steps * steps * mass,
              1e-10 * c * steps * steps * mass);
  EXPECT_EQ(fluid()->compute_vector(1), 0.0);
}

/* ----------------------------------------------------------------------
   the same fields on any decomposition; restart continues bit for bit
------------------------------------------------------------------------- */

class FixLbeDecomposition : public FixLbe {
 protected:
  std::vector<double> run_vortex(const std::string &grid, int steps)
  {
    make_box(12, 10, 8, "p p f", "nu 0.1 force 1e-6 0 0 wall zlo wall zhi velocity 0 0.01 0", grid);
    fluid()->initialize([&](const double *x, double &rho, double *u) {
      rho = 1.0 + 0.001 * std::sin(x[0]);
      u[0] = 0.01 * std::sin(2 * PI * x[1] / 10);
      u[1] = 0.01 * std::cos(2 * PI * x[0] / 12);
      u[2] = 0.0;
    });
    command("run " + std::to_string(steps) + " post no");
    auto ux = global_velocity(0), uy = global_velocity(1), uz = global_velocity(2);
    ux.insert(ux.end(), uy.begin(), uy.end());
    ux.insert(ux.end(), uz.begin(), uz.end());
    return ux;
  }
};

TEST_F(FixLbeDecomposition, SameFieldsOnAnyRankCountAndGrid)
{
  const auto state = run_vortex("", 200);
  // velocities ~1e-2: the tolerance is 1e-14 absolute
  MCATest::check_against_one_rank(state, "lbe_vortex.reference", nprocs, me, 1e-14);
  if (nprocs == 1) return;
  for (const char *grid : {"processors 1 * *", "processors * 1 *", "processors * * 1"}) {
    command("clear");
    const auto other = run_vortex(grid, 200);
    for (size_t m = 0; m < state.size(); m++) ASSERT_NEAR(other[m], state[m], 1e-14) << grid;
  }
}

// written after an even and an odd number of fluid steps: the populations stream in place,
// and an odd count leaves them pushed to the neighbours' slots (on one rank in x, the x halo's
// share still to be moved into the rows), which the restart writes in the usual order
TEST_F(FixLbeDecomposition, RestartContinuesBitForBit)
{
  const std::string file = scratch("restart");
  for (int before : {100, 101}) {
    command("clear");
    run_vortex("", before);
    command("write_restart " + file);
    command("run 100 post no");
    const auto continuous = global_velocity(0);
    commands({"clear", "read_restart " + file, "timestep 1.0",
              "fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1 force 1e-6 0 0 wall zlo wall zhi "
              "velocity 0 0.01 0",
              "run 100 post no"});
    EXPECT_EQ(global_velocity(0), continuous) << "restart after " << before << " steps";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) {
    std::remove(file.c_str());
    std::remove((file + ".lbe").c_str());    // the fluid's file
  }
}

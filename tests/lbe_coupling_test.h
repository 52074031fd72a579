/* -*- c++ -*- ----------------------------------------------------------
   fix lbe_d3q19 with automata (couple psm and couple drag tests): a LAMMPS instance with
   spheres in a periodic box of lattice units, random packings, permeabilities, momenta
------------------------------------------------------------------------- */

#ifndef MCA_TEST_LBE_COUPLING_H
#define MCA_TEST_LBE_COUPLING_H

#include "mca_test_lammps.h"

#include "atom.h"
#include "fix_lbe_d3q19.h"
#include "modify.h"

#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace MCATest {
constexpr double PI = 3.14159265358979323846;
}    // namespace MCATest

// The sanitized build checks memory and undefined behaviour, ~10x slower: a case that only runs
// a code path of the shorter cases to a physical result (steady states, convergence series) is
// left to the plain and LAMMPS 2025 builds there.
#ifdef __SANITIZE_ADDRESS__
#define MCA_PHYSICS_ONLY(what)                                                                     \
  GTEST_SKIP() << "physics only (" what "): the plain and LAMMPS 2025 builds run it"
#else
#define MCA_PHYSICS_ONLY(what) static_cast<void>(0)
#endif

/* ----------------------------------------------------------------------
   fluid with spheres (atom_style sphere, lattice units: dx = dt = 1, rho = 1)
------------------------------------------------------------------------- */

class LbeCouplingTest : public MCATest::LammpsTest {
 protected:
  using FixLbeD3Q19 = LAMMPS_NS::FixLbeD3Q19;

  FixLbeD3Q19 *fluid()
  {
    return dynamic_cast<FixLbeD3Q19 *>(lmp->modify->fix[lmp->modify->find_fix("lb")]);
  }

  // periodic L^3 box, spheres given as (x y z diameter), fix lb with fix_args
  void make_box(int L, const std::vector<std::array<double, 4>> &spheres,
                const std::string &fix_args, const std::string &extra = "", double cutoff = 0.0)
  {
    if (cutoff == 0.0) cutoff = L / 2.0 - 0.01;
    const std::string l = std::to_string(L);
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p", extra,
              "region box block 0 " + l + " 0 " + l + " 0 " + l, "create_box 1 box",
              "comm_modify vel yes cutoff " + MCATest::num(cutoff), "timestep 1.0"});
    for (const auto &s : spheres)
      command("create_atoms 1 single " + MCATest::num(s[0]) + " " + MCATest::num(s[1]) + " " +
              MCATest::num(s[2]) + " units box");
    for (size_t m = 0; m < spheres.size(); m++)
      command("set atom " + std::to_string(m + 1) + " diameter " + MCATest::num(spheres[m][3]) +
              " density 3.0");
    command("fix lb all lbe_d3q19 dx 1.0 rho 1.0 " + fix_args);
  }

  // superficial velocity: mean of u_x over every node of the box
  double mean_velocity_x()
  {
    FixLbeD3Q19 *lb = fluid();
    double local = 0.0;
    for (int k = 0; k < lb->n[2]; k++)
      for (int j = 0; j < lb->n[1]; j++)
        for (int i = 0; i < lb->n[0]; i++) local += lb->velocity(i, j, k)[0];
    double sum = 0.0;
    MPI_Allreduce(&local, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    const int *N = lb->global_cells;
    return sum / (double(N[0]) * N[1] * N[2]);
  }

  double vector(int i) { return fluid()->compute_vector(i); }

  // fixed random packing at volume fraction ~phi in a periodic cube of box_d diameters: random
  // insertion of unit spheres, overlaps removed by minimising a soft repulsion, then the whole
  // packing scaled to diameter D (box_d * D an integer number of dx = 1); returns the porosity
  double make_random_packing(double box_d, double phi, double D, int seed,
                             const std::string &fix_args, double cutoff)
  {
    const long n_spheres = std::lround(phi * box_d * box_d * box_d / (MCATest::PI / 6.0));
    commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
              "region box block 0 " + MCATest::num(box_d) + " 0 " + MCATest::num(box_d) + " 0 " +
                  MCATest::num(box_d),
              "create_box 1 box",
              "create_atoms 1 random " + std::to_string(n_spheres) + " " + std::to_string(seed) +
                  " NULL",
              "set type 1 diameter 1.0", "set type 1 density 1.0", "pair_style soft 1.0",
              "pair_coeff * * 10.0", "neighbor 0.3 bin", "minimize 0 1e-12 20000 200000",
              "pair_style none",
              "change_box all x scale " + MCATest::num(D) + " y scale " + MCATest::num(D) +
                  " z scale " + MCATest::num(D) + " remap",
              "set type 1 diameter " + MCATest::num(D),
              "comm_modify vel yes cutoff " + MCATest::num(cutoff), "timestep 1.0",
              "fix lb all lbe_d3q19 dx 1.0 rho 1.0 " + fix_args});
    return 1.0 - double(lmp->atom->natoms) * MCATest::PI / 6.0 / (box_d * box_d * box_d);
  }

  // permeability mu U / (rho g) from the superficial velocity of a flow driven by force g 0 0
  double permeability(double nu, double g)
  {
    return nu * vector(1) / vector(0) / g;    // mean u* = total momentum / mass
  }

  // momentum of the spheres / automata (x y z), summed over ranks
  std::array<double, 3> sphere_momentum()
  {
    double local[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < lmp->atom->nlocal; i++)
      for (int d = 0; d < 3; d++) local[d] += lmp->atom->rmass[i] * lmp->atom->v[i][d];
    std::array<double, 3> sum;
    MPI_Allreduce(local, sum.data(), 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return sum;
  }
};

#endif

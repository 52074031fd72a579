/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann pore fluid
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(lbe_d3q19,FixLbeD3Q19);
// clang-format on
#else

#ifndef LMP_FIX_LBE_D3Q19_H
#define LMP_FIX_LBE_D3Q19_H

#include "fix.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// D3Q19 BGK/TRT lattice Boltzmann fluid on the LAMMPS box (DESIGN.md sec. 2): fluid nodes at
// cell centres, each rank owning the nodes whose centres lie in its sub-domain; pull streaming
// fused with collision and Kupershtokh's exact-difference forcing; halfway bounce-back walls on
// non-periodic box faces.  One fluid step every nevery MD steps.
class FixLbeD3Q19 : public Fix {
 public:
  FixLbeD3Q19(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // lattice geometry and the local block of nodes (without halo)
  int global_cells[3];    // nodes per dimension
  int lo[3], n[3];        // first global node index and node count of this rank
  double dx, dt_fluid;    // lattice spacing, fluid time step
  double tau;             // BGK relaxation time (lattice units)

  // fluid state of a local node (i, j, k in 0..n-1): density and half-step velocity u*
  // in physical units
  double density(int i, int j, int k) const;
  std::array<double, 3> velocity(int i, int j, int k) const;
  // set every local node to equilibrium at the given density/velocity field (physical units)
  void initialize(const std::function<void(const double *x, double &rho, double *u)> &field);
  // advance the fluid by one step (what end_of_step does every nevery steps)
  void step();
  // per-node external force density (coupling input, physical units force/volume), zero by
  // default; component d of local node m at node_force[d * nodes + m]
  std::vector<double> node_force;

 private:
  double rho0, nu, body_accel[3];
  int vtk_every = 0;    // write VTK every this many fluid steps (0: never)
  std::string vtk_prefix;
  bigint fluid_steps = 0;    // fluid steps done by this fix instance
  int collision_trt;
  std::array<int, 6> wall;                        // 1 if face (xlo, xhi, ylo, ...) is a wall
  std::array<std::array<double, 3>, 6> wall_u;    // wall velocities (physical)
  int stride[3], ncell;                           // with one halo layer per side
  std::vector<double> f, fnew;                    // populations, SoA: f[q * ncell + cell]
  std::vector<double> rho_node, u_node;    // output fields (lattice units): u_node[d * nodes + m]
  std::vector<double> row_buffer;          // one row of pulled populations and kernel scratch
  double sublo_seen[3], subhi_seen[3];
  double totals[6];    // mass, momentum x y z, kinetic energy, Mach

  int cell(int i, int j, int k) const { return (k + 1) * stride[2] + (j + 1) * stride[1] + i + 1; }
  void setup_lattice();
  void exchange_halo();
  void stream_collide();
  void bounce_back(double *fin, int i, int j, int k) const;
  void update_totals();
  void reduce_totals(const double *partial, double umax2);
  void gather_global(std::vector<double> &global);
  void write_vtk();
};

}    // namespace LAMMPS_NS

#endif
#endif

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
#include "lbe_d3q19_lattice.h"
#include "lbe_psm.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// D3Q19 BGK/TRT lattice Boltzmann fluid on the LAMMPS box (DESIGN.md sec. 2): fluid nodes at
// cell centres, each rank owning the nodes whose centres lie in its sub-domain; pull streaming
// fused with collision and Kupershtokh's exact-difference forcing; halfway bounce-back walls on
// non-periodic box faces.  One fluid step every nevery MD steps, taken in post_force.
// couple psm: the automata of the fix group are moving solids in partially saturated cells
// (Noble & Torczynski 1998, fix_lbe_d3q19_psm.cpp); the hydrodynamic force and torque of a
// fluid step act on them until the next fluid step.
class FixLbeD3Q19 : public Fix {
 public:
  FixLbeD3Q19(class LAMMPS *, int, char **);
  ~FixLbeD3Q19() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // per-atom hydrodynamic force and torque (couple psm): migrate, restart, reverse comm
  void grow_arrays(int) override;
  void set_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;
  int pack_reverse_comm(int, int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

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
  // advance the fluid by one step (what post_force does every nevery steps)
  void step();
  // per-node external force density (coupling input, physical units force/volume) of
  // couple drag, which sets it every fluid step; component d of local node m at
  // node_force[d * nodes + m]; empty and not read in the other modes
  std::vector<double> node_force;

 private:
  double rho0, nu, body_accel[3];
  std::string body_var[3];    // equal-style variables giving body_accel (v_name), or empty
  int body_ivar[3] = {-1, -1, -1};
  void evaluate_body_force();
  int vtk_every = 0;    // write VTK every this many fluid steps (0: never)
  std::string vtk_prefix;
  bigint fluid_steps = 0;    // fluid steps done by this fix instance
  bigint fluid_steps_at_setup = 0;
  double time_fluid = 0.0, time_coupling = 0.0;    // this run, seconds
  int collision_trt;
  std::array<int, 6> wall;                        // 1 if face (xlo, xhi, ylo, ...) is a wall
  std::array<std::array<double, 3>, 6> wall_u;    // wall velocities (physical)
  int stride[3], ncell;         // one halo layer per side; x rows padded to whole cache lines
  D3Q19::LineVector f, fnew;    // populations, SoA: f[q * ncell + cell]
  D3Q19::LineVector rho_node, u_node;    // output fields (lattice units): u_node[d * nodes + m]
  double totals[9];    // mass, momentum x y z, kinetic energy, Mach, hydrodynamic force x y z

  // couple psm: cells covered by automata, rebuilt every fluid step
  enum { COUPLE_NONE, COUPLE_PSM, COUPLE_DRAG };
  static constexpr double POROSITY_MIN = 0.1;    // drag law porosity floor
  int couple = COUPLE_NONE;
  int psm_subcells = 6;        // sub-cells per direction for the cell-sphere overlap
  double **hydro = nullptr;    // per atom (local + ghost): force x y z, torque x y z
  int hydro_rows = 0;          // rows allocated
  struct Cover {
    std::uint32_t node;    // local node covered (a rank holds fewer than 2^32 nodes: init)
    int atom;              // local or ghost index of the automaton
    double eps;            // volume fraction of the cell inside it
  };
  struct SolidNode {
    size_t node;
    int first, count;    // its entries in covers
    double eps_sum;      // covered fraction, summed over its covers (not capped)
    double B;            // Noble-Torczynski weight
    double us[3];        // solid velocity at the node (lattice units)
  };
  std::vector<Cover> covers;            // grouped by node
  std::vector<Cover> covers_by_atom;    // as found, automaton by automaton
  std::vector<size_t> node_first_cover;
  D3Q19::SphereCellCounts sphere_counts;
  std::vector<SolidNode> solid_nodes;
  void map_solids();
  void node_position(size_t node, double *x) const;
  void correct_solid_nodes(const D3Q19::Row &, D3Q19::Relaxation, size_t node0, size_t &next);
  void apply_hydro();
  void check_coupling();
  // couple drag (fix_lbe_d3q19_drag.cpp)
  int drag_pressure = 1;    // couple drag: pressure-gradient force -V_p grad p on automata
  int drag_displace = 0;    // couple drag: fluid volume displaced by the automata (-d eps/dt)
  std::string drag_only_keyword;                // pressure or displace given (couple drag only)
  std::vector<double> drag_cv;                  // C V_p per atom (local + ghost)
  std::vector<double> drag_fp;                  // -V_p grad p per atom, 3 each
  std::vector<double> drag_interp;              // eps, u*, grad rho at atoms, 7 each
  std::vector<double> drag_eps, drag_cv_sum;    // per owned node
  std::vector<double> drag_beta, drag_vbar, drag_out;    // per owned node (kernel in/out)
  std::vector<double> drag_source;    // per owned node: mass displaced in (lattice units)
  // each automaton's interpolation stencil of this fluid step (local + ghost; nodes -1 where
  // not owned, all -1 where it touches none of this rank's nodes): built once, used 4 times
  struct DragStencil {
    long nodes[8];
    double weights[8];
    double rates[8];    // d weight / dt from the automaton's velocity
    bool touches;       // in the group and near enough to this rank's nodes (drag_stencil)
  };
  std::vector<DragStencil> drag_stencils;
  void couple_drag_setup();
  void couple_drag_forces();
  void check_drag_response();
  bool drag_stencil(int i, long *nodes, double *weights, int gradient_dim = -1,
                    double *rates = nullptr) const;
  // what the per-atom communication carries
  enum { STAGE_HYDRO, STAGE_INTERPOLATE, STAGE_DRAG_COEFFICIENT };
  static constexpr int INTERP_WIDTH = 7;    // eps, u* x y z, grad rho x y z
  int comm_stage = STAGE_HYDRO;
  std::vector<double> row_buffer;    // one row: pulled and post-collision populations, fields
  std::vector<double> halo_send, halo_recv;    // halo exchange buffers
  double sublo_seen[3], subhi_seen[3];

  int cell(int i, int j, int k) const
  {
    return (k + 1) * stride[2] + (j + 1) * stride[1] + i + D3Q19::LINE;
  }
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

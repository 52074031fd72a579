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
#include "lbe_units.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class LbeCoupling;

// D3Q19 BGK/TRT lattice Boltzmann fluid on the LAMMPS box (doc/fix_lbe_d3q19.rst,
// doc/lbe_theory.rst): fluid nodes at cell centres, each rank owning the nodes whose centres
// lie in its sub-domain; pull streaming fused with collision and Kupershtokh's
// exact-difference forcing; halfway bounce-back walls on non-periodic box faces.  One fluid
// step every nevery MD steps, taken in post_force.  The fix keeps the lattice, the halo
// exchange, the walls and the output; a coupling to the automata of the fix group (couple
// psm: lbe_coupling_psm.h, couple drag: lbe_coupling_drag.h) maps them onto the lattice and
// gives them the hydrodynamic force and torque of a fluid step, which act until the next one.
class FixLbeD3Q19 : public Fix {
 public:
  FixLbeD3Q19(class LAMMPS *, int, char **);
  ~FixLbeD3Q19() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  // per-atom hydrodynamic force and torque (couplings): migrate, restart; the per-atom
  // communication of the coupling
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
  LbeUnits units;         // dx, fluid time step, rho0 and the conversions
  bool guard_warns() const { return guard_warn != 0; }    // guard warn: warnings, no errors
  double tau;                                             // BGK relaxation time (lattice units)

  // fluid state of a local node (i, j, k in 0..n-1): density and half-step velocity u*
  // in physical units
  double density(int i, int j, int k) const;
  std::array<double, 3> velocity(int i, int j, int k) const;
  // set every local node to equilibrium at the given density/velocity field (physical units)
  void initialize(const std::function<void(const double *x, double &rho, double *u)> &field);
  // advance the fluid by one step (what post_force does every nevery steps)
  void step();
  void check_box();
  // after each fluid step: the fluid finite and its lattice Mach number below mach_max
  void check_fluid();

  // what the couplings read and write (lattice units unless said otherwise)
  size_t nodes() const { return rho_node.size(); }
  size_t node_index(int i, int j, int k) const { return (size_t(k) * n[1] + j) * n[0] + i; }
  void node_position(size_t node, double *x) const;    // centre of an owned node (physical)
  const D3Q19::LineVector &node_density() const { return rho_node; }
  // u* of the last fluid step, component d of node m at [d * nodes() + m]
  const D3Q19::LineVector &node_velocity() const { return u_node; }
  double viscosity() const { return nu; }
  const double *body_acceleration() const { return body_accel; }
  bool has_walls() const;
  // per-node external force density (physical units force/volume) the collision applies,
  // component d of node m at node_force[d * nodes() + m]; sized by a coupling that sets it
  std::vector<double> node_force;
  // per atom (local + ghost): hydrodynamic force x y z and torque x y z of the last fluid
  // step, then (couple drag) the pore pressure at the automaton's centre - gauge p - p0 and
  // the excess over the hydrostatic pressure of the body force
  static constexpr int HYDRO_COLS = 8;
  double **hydro = nullptr;

 private:
  double rho0 = 0.0, nu = 0.0, body_accel[3] = {0.0, 0.0, 0.0};
  std::string body_var[3];    // equal-style variables giving body_accel (v_name), or empty
  int body_ivar[3] = {-1, -1, -1};
  int vtk_every = 0;    // write VTK every this many fluid steps (0: never)
  std::string vtk_prefix;
  int vtk_due = 0;                          // a fluid step of this MD step is to be written
  int vtk_collection_started = 0;           // PREFIX.pvd read back (rank 0)
  std::vector<std::string> vtk_datasets;    // its DataSet lines (rank 0)
  bigint fluid_steps = 0;                   // fluid steps done by this fix instance
  bigint fluid_steps_at_setup = 0;
  double time_fluid = 0.0, time_coupling = 0.0;    // this run, seconds
  int collision_trt = -1;     // 1: TRT, 0: BGK; -1 until chosen (default: TRT with psm, else BGK)
  double mach_max = 1.0;      // a larger lattice Mach number stops the run (guard error)
  int guard_warn = 0;         // guard warn: a warning instead (once per run)
  int mach_warned = 0;        // this run has warned about a Mach number above 0.1 sqrt(3)
  int guard_warned = 0;       // this run has warned about a non-finite or too fast fluid
  int box_warned = 0;         // this run has warned about a changed box (guard warn)
  std::array<int, 6> wall;    // 1 if face (xlo, xhi, ylo, ...) is a wall
  std::array<std::array<double, 3>, 6> wall_u;    // wall velocities (physical)
  int stride[3], ncell;    // one halo layer per side; x rows start on cache lines
  // populations, SoA f[q * ncell + cell], one array streamed in place (AA pattern,
  // doc/lbe_theory.rst): streamed = 0, the post-collision N*_q of node x in slot qbar of x;
  // streamed = 1, the pre-collision N_q of node x (pushed there) in slot q of x
  D3Q19::LineVector f;
  int streamed = 0;
  // x periodic and this rank alone in x: the x halo is copied inside the in-place step's row
  // loop (the row in cache), not by exchange_halo
  int fold_x = 0;
  std::vector<std::pair<size_t, double>> wall_pushes;    // (index in f, N*) of a pull-push step
  D3Q19::LineVector rho_node, u_node;    // output fields (lattice units): u_node[d * nodes + m]
  double totals[9];    // mass, momentum x y z, kinetic energy, Mach, hydrodynamic force x y z
  double sublo_seen[3], subhi_seen[3];    // the sub-domain the lattice was laid out on
  std::vector<double> row_buffer;         // one row: pulled and post-collision populations, fields
  std::vector<double> halo_send, halo_recv;    // halo exchange buffers

  // couple none|psm|drag and the options of the modes
  std::string couple_mode = "none";
  int psm_subcells = 6;           // couple psm: sub-cells per direction for the cell-sphere overlap
  int couple_pressure = 1;        // the fluid's pressure on the automata: drag -V_p grad p, psm the
                                  // hydrostatic part (buoyancy of the body force)
  int drag_displace = 0;          // couple drag: fluid volume displaced by the automata (-d eps/dt)
  int drag_implicit = 1;          // couple drag: free automata respond in the fluid's implicit drag
  double drag_viscosity = 0.0;    // couple drag: the drag law's viscosity (0: rho nu)
  std::string drag_only_keyword;    // a couple-drag-only keyword given (for the check)
  std::string psm_only_keyword;     // a psm-only keyword given (for the check)
  bool pressure_given = false;      // keyword pressure given (needs a coupling)
  std::unique_ptr<LbeCoupling> coupling;
  int hydro_rows = 0;    // rows of hydro allocated

  // fix lbe_d3q19 arguments, by group of keywords; each returns the arguments it used
  void parse_arguments(int narg, char **arg);
  int parse_fluid_keyword(int iarg, int narg, char **arg);
  int parse_wall_keyword(int iarg, int narg, char **arg);
  int parse_coupling_keyword(int iarg, int narg, char **arg);
  int parse_output_keyword(int iarg, int narg, char **arg);
  void check_arguments();
  void create_coupling();
  void evaluate_body_force();
  void apply_hydro();

  int cell(int i, int j, int k) const
  {
    return D3Q19::LINE + (k + 1) * stride[2] + (j + 1) * stride[1] + i;
  }
  int offset(int q) const
  {
    return D3Q19::c[q][0] * stride[0] + D3Q19::c[q][1] * stride[1] + D3Q19::c[q][2] * stride[2];
  }
  void setup_lattice();
  void exchange_halo(bool reverse, bool skip_x);
  void fill_x_halo(int j, int k);
  void set_local_state();
  template <typename Visit> void for_wall_nodes(int j, int k, Visit &&visit) const;
  void return_x_halo(int j, int k);
  void stream_collide();
  void gather_row(D3Q19::Row &row, int j, int k, double *wall_buffer) const;
  double *destination(int q, int j, int k);
  void push_row_into_walls(const D3Q19::Row &row, int j, int k);
  bool wall_row(int j, int k) const;
  bool wall_x_lo() const;
  bool wall_x_hi() const;
  int wall_crossed(const int *g, int q) const;
  void bounce_back(double *fin, int i, int j, int k) const;
  void push_into_walls(const D3Q19::Row &row, int i, int j, int k);
  void store_wall_pushes();
  double post_collision(int i, int j, int k, int q) const;
  void sum_hydro_force();
  void update_totals();
  void reduce_totals(const double *partial, double umax2);
  // restart: the fluid in a file of its own (MPI-IO, global node order)
  MPI_Datatype file_block_type() const;
  void pack_nodes(std::vector<double> &mine) const;
  void unpack_node(int i, int j, int k, const double *v);
  void write_fluid_file(const std::string &name);
  void read_fluid_file(const std::string &name);
  void write_vtk();
  void write_vtk_fluid(const std::string &base);
  void write_vtk_automata(const std::string &base);
  void write_vtk_collection(const std::string &base);
};

}    // namespace LAMMPS_NS

#endif
#endif

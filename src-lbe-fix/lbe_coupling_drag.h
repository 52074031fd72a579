/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann
   couple drag: unresolved coupling for automata smaller than a lattice cell, each spread onto
   the 8 nodes around it with trilinear weights w (doc/lbe_theory.rst).  Every rank works on
   the nodes it owns, with all copies (owned and ghost, periodic images included) of the
   automata near them, so that results do not depend on the rank count; per-atom partial sums
   go to the owners by reverse communication.  Every fluid step:
     1. porosity eps = 1 - sum w V_p / dx^3 on the owned nodes (displace yes: and the fluid
        mass the automata displace into them, rho0 dt_f sum V_p v . grad w / dx^3, added at
        rest after the collision);
     2. eps and u* (last fluid step) interpolated to each automaton (partial sums reversed),
        and its drag coefficient C V_p from the drag law (lbe_drag.h: F = C V_p (u - v)),
        forward-communicated to its ghost copies;
     3. each node collects beta = sum w C V_p / dx^3 and the beta-weighted solid velocity
        vbar; the collision applies the drag -beta (u* / eps - vbar) implicitly
        (lbe_d3q19_collision.h), so dense packings (beta dt >> rho) stay stable.  implicit yes
        (default): an automaton that a per-atom integrator moves takes part in the implicit
        solve with its own response.  The fluid's drag is taken at its mid-step velocity u*;
        the automaton's mid-step velocity is v* = v + (J + F dt_f) / (2 m) (J the drag
        impulse of the fluid step dt_f, F its other forces of this step, the pressure-gradient
        force included), so J = c (u* - v*), c = C V_p dt_f, gives J = c' (u* - v_pred) with
        c' = 2 m c / (2 m + c) and v_pred = v + F dt_f / (2 m): the node gets w c' / dt_f and
        v_pred instead of w C V_p and v.  Exact in steady states (J = c (u* - v) when the
        automaton keeps its velocity), and the impulse never exceeds 2 m |u* - v_pred|: the
        slip of light automata is damped instead of overshooting;
     4. the drag each node applied is shared by its automata in proportion to w C V_p
        (partial sums reversed): the automata receive exactly the momentum the fluid lost.
   The lattice velocity u* is the superficial (Darcy) velocity, eps times the interstitial one
   the drag law needs: the lattice's continuity equation div(rho u*) = 0 is then that of the
   fluid in a fixed bed, and rho u* its momentum per volume of mixture (Anderson & Jackson's
   two-phase equations with the fluid's pressure force -eps grad p).
   The fluid's body force acts on its volume fraction: node_force = (eps - 1) rho0 g.  With
   `pressure yes` (default) each automaton also feels the pressure-gradient force
   F_p = -V_p grad p (p = c_s^2 rho, gradient of the trilinear interpolant of the last fluid
   step), and its nodes the reaction -w F_p / dx^3.  Hydrostatics then balances exactly on any
   packing: grad p = G solves grad p = eps rho0 g + (1 - eps) G for G = rho0 g on every node
   (the same weights w give eps and spread F_p), so the automata get Archimedes' buoyancy.
------------------------------------------------------------------------- */

#ifndef LMP_LBE_COUPLING_DRAG_H
#define LMP_LBE_COUPLING_DRAG_H

#include "lbe_coupling.h"

#include <vector>

namespace LAMMPS_NS {

class LbeCouplingDrag : public LbeCoupling {
 public:
  LbeCouplingDrag(LAMMPS *lmp, FixLbeD3Q19 &fix, bool pressure, bool displace, bool implicit,
                  double drag_viscosity);
  const char *name() const override { return "drag"; }
  int comm_forward_size() const override { return 7; }
  int comm_reverse_size() const override { return INTERP_WIDTH; }
  void check_setup() override;
  void map(bool first) override;
  void prepare_row(D3Q19::Row &, size_t node0) override;
  void forces() override;
  double memory_usage() const override;
  int pack_reverse_comm(int count, int first, double *buf) override;
  void unpack_reverse_comm(int count, int *list, double *buf) override;
  int pack_forward_comm(int count, int *list, double *buf) override;
  void unpack_forward_comm(int count, int first, double *buf) override;

 private:
  static constexpr double POROSITY_MIN = 0.1;    // drag law porosity floor
  static constexpr int INTERP_WIDTH = 8;         // eps, u* x y z, grad rho x y z, rho
  bool pressure;                                 // pressure-gradient force on the automata
  bool displace;                                 // fluid volume displaced by the automata
  bool implicit;                                 // free automata in the implicit drag solve
  double drag_viscosity;     // the drag law's viscosity (0: the fluid's; the soil's permeability)
  int free_bits = 0;         // group bits of the per-atom time integrators (implicit yes)
  int held_bits = 0;         // group bits of fixes that prescribe or hold the motion
  std::vector<double> cv;    // C V_p per atom (local + ghost); implicit: c' / dt_f
  std::vector<double> fp;    // -V_p grad p per atom, 3 each
  std::vector<double> dv;    // implicit: F dt_f / (2 m) per atom, 3 each (v_pred = v + dv)
  std::vector<double> interp;                  // eps, u*, grad rho at atoms, 7 each
  std::vector<double> eps_node, cv_sum;        // per owned node
  std::vector<double> beta, vbar, drag_out;    // per owned node (kernel in/out)
  std::vector<double> source;                  // per owned node: mass displaced in (lattice units)
  // each automaton's interpolation stencil of this fluid step (local + ghost; nodes -1 where
  // not owned, all -1 where it touches none of this rank's nodes): built once, used 4 times
  struct Stencil {
    long nodes[8];
    double weights[8];
    double rates[8];      // d weight / dt from the automaton's velocity
    double axis[3][2];    // the weights per dimension (weights = their products)
    bool same_cell[3];    // the gradient along d takes these nodes (not next to a wall)
    bool touches;         // in the group and near enough to this rank's nodes
  };
  std::vector<Stencil> stencils;
  // what the per-atom communication carries now
  enum { STAGE_HYDRO, STAGE_INTERPOLATE, STAGE_DRAG_COEFFICIENT };
  int comm_stage = STAGE_HYDRO;

  bool stencil(int i, long *nodes, double *weights, int gradient_dim = -1, double *rates = nullptr,
               Stencil *value = nullptr) const;
  double density_gradient(const Stencil &st, int i, int d) const;
  void build_stencils();
  void porosity();
  void interpolate();
  void drag_coefficients(bool first);
  void node_drag_inputs();
  void find_free_automata();
  bool responds(int i) const;
  void pore_pressure(int i, double rho);
  void check_response();
  void check_cell_filling();
  double min_raw_porosity = 1.0;    // this rank's lowest node porosity before the clamp at 0
};

}    // namespace LAMMPS_NS

#endif

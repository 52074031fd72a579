/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann
   couple psm: resolved coupling of the fluid to the automata of the fix group by partially
   saturated cells (Noble & Torczynski 1998; doc/lbe_theory.rst).  Every fluid step:
     1. map: the cells each automaton (owned or ghost) covers, with the covered volume
        fraction eps (lbe_psm.h), and per cell the total fraction, the weight B(eps, tau)
        and the eps-weighted solid velocity v + w x (x_cell - X);
     2. finish_row: the collision of a covered node is corrected by B (Omega^fluid +
        Omega^s); the momentum this gives the fluid is taken from the covering automata,
        shared by their eps, as a force (and torque about their centres);
     3. forces: ghost automata's shares are reverse-communicated to their owners.
   The force acts on the automata at every MD step until the next fluid step, so over a fluid
   step the automata receive exactly the impulse the fluid lost.
   With pressure yes the body force of the fluid is gravity: each covered node's share
   min(eps, 1) of it is the reaction of the buoyancy its automata get from the fluid around
   them, -min(eps, 1) rho a per node (the lattice's pressure field is hydrostatic through the
   solid, so the node correction passes no buoyancy on; doc/fix_lbe_d3q19.rst).
------------------------------------------------------------------------- */

#ifndef LMP_LBE_COUPLING_PSM_H
#define LMP_LBE_COUPLING_PSM_H

#include "lbe_coupling.h"
#include "lbe_psm.h"

#include <cstdint>
#include <vector>

namespace LAMMPS_NS {

class LbeCouplingPSM : public LbeCoupling {
 public:
  LbeCouplingPSM(LAMMPS *lmp, FixLbeD3Q19 &fix, int subcells, bool buoyancy);
  const char *name() const override { return "psm"; }
  void check_setup() override;
  void map(bool first) override;
  void finish_row(const D3Q19::Row &, D3Q19::Relaxation, size_t node0) override;
  bool reads_pre_collision() const override { return true; }
  void forces() override;
  double memory_usage() const override;

 private:
  int subcells;     // sub-cells per direction for the cell-sphere overlap
  bool buoyancy;    // the body force is gravity: the automata get its hydrostatic buoyancy
  struct Cover {
    std::uint32_t node;    // local node covered (a rank holds fewer than 2^32 nodes: checked)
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
  std::vector<SolidNode> solid_nodes;    // sorted by node, as the rows run
  size_t next_solid = 0;                 // first solid node of the next row

  void cover_cells(int i);
  void group_covers_by_node();
  SolidNode solid_node(size_t &m) const;
  void add_to_covers(const SolidNode &s, const double *momentum, double force_scale);
};

}    // namespace LAMMPS_NS

#endif

/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann
   How fix lbe_d3q19 couples its fluid to the automata of its group: one class per mode
   (couple psm: lbe_coupling_psm.h, couple drag: lbe_coupling_drag.h) behind this interface.
   Per fluid step the fix calls
     map()                   the automata onto the lattice, per-node inputs of the collision
     prepare_row(), finish_row()   around the collision of each lattice row
     forces()                the hydrodynamic force and torque of every owned automaton of the
                             group into fix.hydro (ghost shares reverse-communicated)
   The per-atom force array, its migration and restart belong to the fix; the coupling owns
   what its per-atom communication carries (pack_*_comm are called through the fix).
------------------------------------------------------------------------- */

#ifndef LMP_LBE_COUPLING_H
#define LMP_LBE_COUPLING_H

#include "lbe_d3q19_collision.h"
#include "pointers.h"

#include <cstddef>

namespace LAMMPS_NS {

class FixLbeD3Q19;

class LbeCoupling : protected Pointers {
 public:
  LbeCoupling(LAMMPS *lmp, FixLbeD3Q19 &fix) : Pointers(lmp), fix(fix) {}
  ~LbeCoupling() override = default;

  virtual const char *name() const = 0;
  // doubles per atom the coupling's per-atom communication carries at most
  virtual int comm_forward_size() const { return 0; }
  virtual int comm_reverse_size() const { return 6; }
  // at setup (the neighbor cutoffs are known only then): can every node an automaton touches
  // be reached through its ghost copies?
  virtual void check_setup() = 0;
  // before the collision; first: the first fluid step of a run
  virtual void map(bool first) = 0;
  // the coupling's per-node inputs of the collision of the row starting at node node0
  virtual void prepare_row(D3Q19::Row &, size_t /*node0*/) {}
  // after the fluid collision of a row (the post-collision populations still in row.fout)
  virtual void finish_row(const D3Q19::Row &, D3Q19::Relaxation, size_t /*node0*/) {}
  // finish_row reads the row's pre-collision populations row.fin: the collision must not
  // overwrite them (the fix collides into a row buffer instead of into its populations)
  virtual bool reads_pre_collision() const { return false; }
  // after the collision of all rows: hydro of the owned automata
  virtual void forces() = 0;
  virtual double memory_usage() const { return 0.0; }

  // per-atom communication, called by the fix's pack/unpack_*_comm; by default the ghost
  // shares of fix.hydro summed into their owners
  virtual int pack_reverse_comm(int count, int first, double *buf);
  virtual void unpack_reverse_comm(int count, int *list, double *buf);
  virtual int pack_forward_comm(int, int *, double *) { return 0; }
  virtual void unpack_forward_comm(int, int, double *) {}

 protected:
  FixLbeD3Q19 &fix;
  // zero fix.hydro of all local and ghost atoms
  void clear_hydro();
  // the largest radius of an automaton of the fix group, over all ranks
  double max_group_radius() const;
};

}    // namespace LAMMPS_NS

#endif

/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(mca/mesh,FixMCAMesh);
// clang-format on
#else

#ifndef LMP_FIX_MCA_MESH_H
#define LMP_FIX_MCA_MESH_H

#include "fix.h"
#include "mca_mesh.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// A rigid triangle mesh (an STL tool) acting on the automata of the group with pair_style
// mca's unbonded contact law of pair_coeff T, type(i) (doc/fix_mca_mesh.rst):
//   fix ID group mca/mesh file F.stl type T [scale S] [offset dx dy dz]
//       [move linear vx vy vz | move variable v_vx v_vy v_vz] [move rotate px py pz ax ay az
//        period P] [origin x y z] [vtk N file*.vtk]
// Every rank holds the whole mesh and moves it; the triangles near its sub-domain are binned
// each step.  One contact per automaton and mesh patch: a contact on an edge or vertex counts
// only where no triangle sharing it is nearer, and contacts at the same point count once.
// Per automaton up to MAX_CONTACTS contacts keep their tangential and rolling histories
// (migrate with the automaton, restart files).  Global vector: force on the mesh and its
// torque about `origin`.
class FixMCAMesh : public Fix {
 public:
  FixMCAMesh(class LAMMPS *, int, char **);
  ~FixMCAMesh() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  int image(int *&, double **&) override;
  double memory_usage() override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;

  static constexpr int MAX_CONTACTS = 8;
  // per contact: its normal (from the automaton to the mesh), shear-angle history gamma and
  // rolling angle, as pair_style mca's entries keep them
  static constexpr int SLOT = 9;
  static constexpr int HISTORY_COLS = 1 + MAX_CONTACTS * SLOT;    // count, then the slots

 private:
  using Vec3 = MCA::Vec3;
  enum Translation { MOVE_NONE, MOVE_LINEAR, MOVE_VARIABLE };

  std::string stl_file;
  int mesh_type;
  MCA::TriangleMesh mesh;        // reference position (scaled and offset)
  std::vector<Vec3> vertices;    // current position
  // the motion: a translation and a rotation about an axis that moves with it, either or both
  Translation translation = MOVE_NONE;
  bool rotating = false;
  Vec3 velocity = Vec3::Zero();    // move linear; move variable: of the current step
  std::string velocity_var[3];     // move variable: equal-style variable names ("" = 0)
  int velocity_ivar[3] = {-1, -1, -1};
  Vec3 axis_point = Vec3::Zero(), axis = Vec3::UnitZ();
  double period = 0.0;
  Vec3 origin = Vec3::Zero();        // torque reference point (moves with the mesh)
  Vec3 origin_now = Vec3::Zero();    // ... where it is now
  double reference_scale = 1.0;      // STL coordinates x scale + offset: the mesh at time 0
  Vec3 reference_offset = Vec3::Zero();

  // the motion's state: time since the fix was defined, integrated displacement, last step
  double elapsed = 0.0;
  Vec3 displacement = Vec3::Zero();
  bigint last_step;

  int vtk_every = 0;
  std::string vtk_file;
  bigint vtk_last = -1;

  double **history = nullptr;    // per atom: HISTORY_COLS values
  int grown = 0;                 // rows of history allocated
  // dump image ... fix ID type: the triangles as LAMMPS draws them (kind, type, 3 vertices)
  std::vector<int> image_kind;
  std::vector<double> image_values;
  std::vector<double *> image_rows;

  // force and torque on the mesh from this rank's automata; the global sum
  double mesh_load_local[6] = {0, 0, 0, 0, 0, 0};
  double mesh_load[6] = {0, 0, 0, 0, 0, 0};
  bool load_summed = false;

  // triangles near this rank's automata, binned (CSR): bin_start[b] .. bin_start[b + 1]
  Vec3 bin_lo = Vec3::Zero();
  double bin_size = 1.0;
  int nbin[3] = {1, 1, 1};
  std::vector<int> bin_start, bin_triangles;
  std::vector<std::vector<int>> vertex_triangles;    // triangles of each vertex

  class PairMCA *pair = nullptr;

  void parse_arguments(int narg, char **arg);
  int parse_move(int iarg, int narg, char **arg);
  void read_mesh();
  void advance_motion();
  void place_mesh();
  Vec3 surface_velocity(const Vec3 &x) const;
  Vec3 mesh_spin() const;
  void bin_mesh();
  int bin_of(const Vec3 &x) const;

  struct Contact {
    int triangle, feature;
    Vec3 point;
    double distance;
  };
  void find_contacts(const Vec3 &x, double radius, std::vector<Contact> &found) const;
  bool feature_is_nearest(const Contact &c, const std::vector<Contact> &all) const;
  void apply_contacts(int i, const std::vector<Contact> &contacts, double dt);
  void write_vtk();
};

}    // namespace LAMMPS_NS

#endif
#endif

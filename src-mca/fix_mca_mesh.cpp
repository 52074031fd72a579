/* ----------------------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   fix mca/mesh: a rigid STL tool acting on the automata with pair_style mca's unbonded
   contact law (doc/fix_mca_mesh.rst).  The mesh is treated as a contact partner whose
   surface passes through the nearest point of the mesh: pair_style mca's contact of the
   automaton (radius R) with an automaton of the same radius behind that point, so that
   r = d + R, R_i + R_j = 2R (d the distance from the centre to the point): normal force
   k (d - R) + damping eta_n, shear spring on the slip with reference length 2R, viscous
   tangential force eta / r, Coulomb cap mu |F_n|, rolling friction with R* = R.
------------------------------------------------------------------------- */

#include "fix_mca_mesh.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "mca_force_terms.h"
#include "mca_input.h"
#include "memory.h"
#include "modify.h"
#include "pair_mca.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr double FEATURE_TOLERANCE = 1e-9;       // relative to the radius: the same contact point
constexpr double SAME_CONTACT_COSINE = 0.866;    // a contact keeps its history within 30 degrees
constexpr long MAX_BINS = 1L << 21;
}    // namespace

/* ---------------------------------------------------------------------- */

FixMCAMesh::FixMCAMesh(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "fix mca/mesh requires atoms with radius, omega and torque (atom_style mca)");
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = HISTORY_COLS;

  parse_arguments(narg, arg);
  read_mesh();
  last_step = update->ntimestep;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) history[i][0] = 0.0;
  place_mesh();
}

FixMCAMesh::~FixMCAMesh()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
}

int FixMCAMesh::setmask()
{
  return POST_FORCE;
}

/* ----------------------------------------------------------------------
   fix ID group mca/mesh file F type T [scale S] [offset dx dy dz] [move ...] [origin x y z]
   [vtk N file]
------------------------------------------------------------------------- */

void FixMCAMesh::parse_arguments(int narg, char **arg)
{
  auto number = [&](int iarg, const std::string &what) {
    return MCAInput::finite_number(FLERR, "fix mca/mesh: " + what, arg[iarg], lmp);
  };
  auto need = [&](int iarg, int count, const char *keyword, const char *values) {
    if (iarg + count >= narg)
      error->all(FLERR, "fix mca/mesh: keyword {} needs {}", keyword, values);
  };
  double scale = 1.0;
  Vec3 offset = Vec3::Zero();
  mesh_type = 0;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "file") {
      need(iarg, 1, "file", "a file name");
      stl_file = arg[iarg + 1];
      iarg += 2;
    } else if (key == "type") {
      need(iarg, 1, "type", "an atom type");
      mesh_type = MCAInput::integer(FLERR, "fix mca/mesh: type", arg[iarg + 1], lmp);
      if (mesh_type < 1 || mesh_type > atom->ntypes)
        error->all(FLERR, "fix mca/mesh: type must be between 1 and {} (the atom types), got {}",
                   atom->ntypes, arg[iarg + 1]);
      iarg += 2;
    } else if (key == "scale") {
      need(iarg, 1, "scale", "a factor");
      scale = number(iarg + 1, "scale");
      if (scale <= 0.0) error->all(FLERR, "fix mca/mesh: scale must be > 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "offset") {
      need(iarg, 3, "offset", "dx dy dz");
      for (int d = 0; d < 3; d++) offset[d] = number(iarg + 1 + d, "offset");
      iarg += 4;
    } else if (key == "origin") {
      need(iarg, 3, "origin", "x y z");
      for (int d = 0; d < 3; d++) origin[d] = number(iarg + 1 + d, "origin");
      iarg += 4;
    } else if (key == "move") {
      iarg = parse_move(iarg, narg, arg);
    } else if (key == "vtk") {
      need(iarg, 2, "vtk", "N and a file name with '*'");
      vtk_every = MCAInput::integer(FLERR, "fix mca/mesh: vtk N", arg[iarg + 1], lmp);
      if (vtk_every < 1)
        error->all(FLERR, "fix mca/mesh: vtk N must be >= 1, got {}", arg[iarg + 1]);
      vtk_file = arg[iarg + 2];
      if (vtk_file.find('*') == std::string::npos)
        error->all(FLERR, "fix mca/mesh: vtk file name must contain '*' (the time step), got {}",
                   vtk_file);
      iarg += 3;
    } else {
      error->all(FLERR,
                 "fix mca/mesh: unknown keyword '{}' (allowed: file type scale offset move "
                 "origin vtk)",
                 key);
    }
  }
  if (stl_file.empty()) error->all(FLERR, "fix mca/mesh: keyword file (the STL file) is required");
  if (mesh_type == 0)
    error->all(FLERR, "fix mca/mesh: keyword type (the contact coefficients' type) is required");
  reference_scale = scale;
  reference_offset = offset;
}

// move linear vx vy vz | move variable v_vx v_vy v_vz | move rotate px py pz ax ay az period P;
// one translation and one rotation may be combined (the rotation axis moves with the mesh)
int FixMCAMesh::parse_move(int iarg, int narg, char **arg)
{
  if (iarg + 1 >= narg)
    error->all(FLERR, "fix mca/mesh: keyword move needs linear, variable or rotate");
  const std::string kind = arg[iarg + 1];
  auto need = [&](int count, const char *values) {
    if (iarg + 1 + count >= narg) error->all(FLERR, "fix mca/mesh: move {} needs {}", kind, values);
  };
  auto number = [&](int k, const std::string &what) {
    return MCAInput::finite_number(FLERR, "fix mca/mesh: move " + kind + " " + what, arg[k], lmp);
  };
  if ((kind == "linear" || kind == "variable") && translation != MOVE_NONE)
    error->all(FLERR,
               "fix mca/mesh: move {} after another translation (one move linear or "
               "variable and one move rotate may be combined)",
               kind);
  if (kind == "rotate" && rotating) error->all(FLERR, "fix mca/mesh: move rotate given twice");
  if (kind == "linear") {
    need(3, "vx vy vz");
    translation = MOVE_LINEAR;
    for (int d = 0; d < 3; d++) velocity[d] = number(iarg + 2 + d, "velocity");
    return iarg + 5;
  }
  if (kind == "variable") {
    need(3, "three equal-style variables v_name (or NULL)");
    translation = MOVE_VARIABLE;
    for (int d = 0; d < 3; d++) {
      const std::string name = arg[iarg + 2 + d];
      if (name == "NULL") continue;
      if (name.compare(0, 2, "v_") != 0 || name.size() == 2)
        error->all(FLERR, "fix mca/mesh: move variable needs v_name or NULL, got {}", name);
      velocity_var[d] = name.substr(2);
    }
    return iarg + 5;
  }
  if (kind == "rotate") {
    need(8, "px py pz ax ay az period P");
    rotating = true;
    for (int d = 0; d < 3; d++) axis_point[d] = number(iarg + 2 + d, "point");
    for (int d = 0; d < 3; d++) axis[d] = number(iarg + 5 + d, "axis");
    if (axis.norm() == 0.0) error->all(FLERR, "fix mca/mesh: move rotate axis must not be zero");
    axis.normalize();
    if (strcmp(arg[iarg + 8], "period") != 0)
      error->all(FLERR, "fix mca/mesh: move rotate expects 'period P' after the axis, got {}",
                 arg[iarg + 8]);
    period = number(iarg + 9, "period");
    if (period <= 0.0)
      error->all(FLERR, "fix mca/mesh: move rotate period must be > 0, got {}", arg[iarg + 9]);
    return iarg + 10;
  }
  error->all(FLERR, "fix mca/mesh: move must be linear, variable or rotate, got {}", kind);
  return narg;
}

/* ----------------------------------------------------------------------
   rank 0 reads the STL file; every rank gets the whole mesh (vertices, triangles)
------------------------------------------------------------------------- */

void FixMCAMesh::read_mesh()
{
  std::string problem;
  if (comm->me == 0) problem = MCA::read_stl(stl_file, mesh);
  int length = static_cast<int>(problem.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  problem.resize(length);
  MPI_Bcast(&problem[0], length, MPI_CHAR, 0, world);
  if (length) error->all(FLERR, "fix mca/mesh: {}", problem);

  int counts[3] = {static_cast<int>(mesh.vertices.size()), static_cast<int>(mesh.triangles.size()),
                   mesh.degenerate};
  MPI_Bcast(counts, 3, MPI_INT, 0, world);
  mesh.vertices.resize(counts[0]);
  mesh.triangles.resize(counts[1]);
  mesh.degenerate = counts[2];
  MPI_Bcast(mesh.vertices.data(), 3 * counts[0], MPI_DOUBLE, 0, world);
  MPI_Bcast(mesh.triangles.data(), 3 * counts[1], MPI_INT, 0, world);
  for (auto &v : mesh.vertices) v = reference_scale * v + reference_offset;

  vertex_triangles.assign(mesh.vertices.size(), {});
  for (int t = 0; t < counts[1]; t++)
    for (int v : mesh.triangles[t]) vertex_triangles[v].push_back(t);
  if (comm->me == 0) {
    utils::logmesg(lmp, "fix mca/mesh: {} triangles, {} vertices from {}\n", counts[1], counts[0],
                   stl_file);
    if (mesh.degenerate)
      error->warning(FLERR, "fix mca/mesh: {} triangles of zero area in {} left out",
                     mesh.degenerate, stl_file);
  }
}

/* ---------------------------------------------------------------------- */

void FixMCAMesh::init()
{
  pair = dynamic_cast<PairMCA *>(force->pair);
  if (!pair)
    error->all(FLERR, "fix mca/mesh requires pair_style mca (the mesh uses its contact law)");
  if (mesh_type > atom->ntypes)
    error->all(FLERR, "fix mca/mesh: type {} is larger than the number of atom types {}", mesh_type,
               atom->ntypes);
  for (int d = 0; d < 3; d++) {
    if (velocity_var[d].empty()) continue;
    velocity_ivar[d] = input->variable->find(velocity_var[d].c_str());
    if (velocity_ivar[d] < 0)
      error->all(FLERR, "fix mca/mesh: move variable: variable {} does not exist", velocity_var[d]);
    if (!input->variable->equalstyle(velocity_ivar[d]))
      error->all(FLERR, "fix mca/mesh: move variable: variable {} is not equal-style",
                 velocity_var[d]);
  }
}

void FixMCAMesh::setup(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   the mesh's motion: time since the fix was defined (restart files keep it); move variable
   integrates the velocity of each step over it
------------------------------------------------------------------------- */

void FixMCAMesh::advance_motion()
{
  const bigint now = update->ntimestep;
  const double step = now > last_step ? (now - last_step) * update->dt : 0.0;
  last_step = now;
  elapsed += step;
  if (translation != MOVE_VARIABLE) return;
  modify->clearstep_compute();
  for (int d = 0; d < 3; d++)
    velocity[d] = velocity_ivar[d] < 0 ? 0.0 : input->variable->compute_equal(velocity_ivar[d]);
  modify->addstep_compute(now + 1);
  displacement += velocity * step;
}

void FixMCAMesh::place_mesh()
{
  // rotated about the axis through axis_point, then translated (the axis moves with the mesh)
  if (translation == MOVE_LINEAR) displacement = velocity * elapsed;
  const Eigen::AngleAxisd turn(rotating ? 2.0 * MCA::PI * elapsed / period : 0.0, axis);
  vertices.resize(mesh.vertices.size());
  for (size_t v = 0; v < vertices.size(); v++)
    vertices[v] = axis_point + turn * (mesh.vertices[v] - axis_point) + displacement;
  origin_now = axis_point + turn * (origin - axis_point) + displacement;
}

// velocity of the mesh's material point at x: the translation's plus Omega x (x - axis now)
FixMCAMesh::Vec3 FixMCAMesh::surface_velocity(const Vec3 &x) const
{
  Vec3 u = translation == MOVE_NONE ? Vec3::Zero() : velocity;
  if (rotating) u += mesh_spin().cross(x - (axis_point + displacement));
  return u;
}

FixMCAMesh::Vec3 FixMCAMesh::mesh_spin() const
{
  return rotating ? Vec3(axis * (2.0 * MCA::PI / period)) : Vec3::Zero();
}

/* ----------------------------------------------------------------------
   bin the triangles that come within reach of this rank's automata (reach: their largest
   radius; the box of their centres, widened by reach): a triangle goes into every bin its box
   widened by reach overlaps, so each automaton finds all triangles it can touch in its own bin
------------------------------------------------------------------------- */

void FixMCAMesh::bin_mesh()
{
  double **x = atom->x;
  const int *mask = atom->mask;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double reach = 0.0;    // the largest radius of this rank's automata of the group
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      reach = std::max(reach, atom->radius[i]);
      for (int d = 0; d < 3; d++) {
        lo[d] = std::min(lo[d], x[i][d]);
        hi[d] = std::max(hi[d], x[i][d]);
      }
    }
  bin_start.assign(2, 0);
  nbin[0] = nbin[1] = nbin[2] = 1;
  bin_triangles.clear();
  if (reach <= 0.0 || lo[0] > hi[0]) return;

  bin_lo = lo;
  const Vec3 extent = hi - lo;
  bin_size = 2.0 * reach;
  const double volume =
      std::max(extent[0], bin_size) * std::max(extent[1], bin_size) * std::max(extent[2], bin_size);
  bin_size = std::max(bin_size, std::cbrt(volume / MAX_BINS));
  long nbins = 1;
  for (int d = 0; d < 3; d++) {
    nbin[d] = std::max(1, static_cast<int>(std::ceil(extent[d] / bin_size)) + 1);
    nbins *= nbin[d];
  }

  // two passes over the triangles near the automata: count per bin, then fill
  std::vector<std::array<int, 6>> ranges;
  std::vector<int> near;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); t++) {
    Vec3 tlo = vertices[mesh.triangles[t][0]], thi = tlo;
    for (int k = 1; k < 3; k++) {
      tlo = tlo.cwiseMin(vertices[mesh.triangles[t][k]]);
      thi = thi.cwiseMax(vertices[mesh.triangles[t][k]]);
    }
    std::array<int, 6> range;
    bool inside = true;
    for (int d = 0; d < 3; d++) {
      const double first = std::floor((tlo[d] - reach - bin_lo[d]) / bin_size);
      const double last = std::floor((thi[d] + reach - bin_lo[d]) / bin_size);
      if (last < 0.0 || first > nbin[d] - 1) inside = false;
      range[d] = static_cast<int>(std::max(0.0, first));
      range[3 + d] = static_cast<int>(std::min(double(nbin[d] - 1), last));
    }
    if (!inside) continue;
    near.push_back(t);
    ranges.push_back(range);
  }
  bin_start.assign(nbins + 1, 0);
  for (const auto &r : ranges)
    for (int k = r[2]; k <= r[5]; k++)
      for (int j = r[1]; j <= r[4]; j++)
        for (int i = r[0]; i <= r[3]; i++) bin_start[1 + i + nbin[0] * (j + nbin[1] * k)]++;
  for (long b = 0; b < nbins; b++) bin_start[b + 1] += bin_start[b];
  bin_triangles.resize(bin_start[nbins]);
  std::vector<int> fill(bin_start.begin(), bin_start.end() - 1);
  for (size_t n = 0; n < near.size(); n++) {
    const auto &r = ranges[n];
    for (int k = r[2]; k <= r[5]; k++)
      for (int j = r[1]; j <= r[4]; j++)
        for (int i = r[0]; i <= r[3]; i++)
          bin_triangles[fill[i + nbin[0] * (j + nbin[1] * k)]++] = near[n];
  }
}

int FixMCAMesh::bin_of(const Vec3 &x) const
{
  int b[3];
  for (int d = 0; d < 3; d++)
    b[d] = std::min(nbin[d] - 1, std::max(0, static_cast<int>((x[d] - bin_lo[d]) / bin_size)));
  return b[0] + nbin[0] * (b[1] + nbin[1] * b[2]);
}

/* ----------------------------------------------------------------------
   the contacts of a sphere (centre x, radius) with the mesh: the nearest point of each
   triangle closer than the radius; a point on an edge or vertex counts only where no
   triangle sharing that feature is nearer (otherwise it lies inside another triangle's
   contact), and points found on several triangles (a shared edge or vertex) count once.
   The triangles of a bin are in increasing order, so the result is the same on any rank.
------------------------------------------------------------------------- */

void FixMCAMesh::find_contacts(const Vec3 &x, double radius, std::vector<Contact> &found) const
{
  std::vector<Contact> all;
  const int b = bin_of(x);
  for (int n = bin_start[b]; n < bin_start[b + 1]; n++) {
    const int t = bin_triangles[n];
    const auto &tri = mesh.triangles[t];
    Contact c;
    c.triangle = t;
    c.point = MCA::closest_point_on_triangle(x, vertices[tri[0]], vertices[tri[1]],
                                             vertices[tri[2]], c.feature);
    c.distance = (c.point - x).norm();
    if (c.distance < radius && c.distance > 0.0) all.push_back(c);
  }
  found.clear();
  const double same = FEATURE_TOLERANCE * radius;
  for (const Contact &c : all) {
    if (c.feature != MCA::FACE && !feature_is_nearest(c, all)) continue;
    bool duplicate = false;
    for (const Contact &kept : found)
      if ((kept.point - c.point).norm() <= same) duplicate = true;
    if (!duplicate) found.push_back(c);
  }
}

bool FixMCAMesh::feature_is_nearest(const Contact &c, const std::vector<Contact> &all) const
{
  const auto local = MCA::feature_vertices(c.feature);
  const auto &tri = mesh.triangles[c.triangle];
  const int first = tri[local[0]], second = local[1] < 0 ? -1 : tri[local[1]];
  // strictly nearer: next to an edge the distances differ only at second order in the offset
  // (a margin would keep both the face and the edge contact there); equal distances are the
  // same point, merged by the caller
  for (const Contact &other : all) {
    if (other.triangle == c.triangle || other.distance >= c.distance) continue;
    const auto &o = mesh.triangles[other.triangle];
    const bool has_first = o[0] == first || o[1] == first || o[2] == first;
    const bool has_second = second < 0 || o[0] == second || o[1] == second || o[2] == second;
    if (has_first && has_second) return false;
  }
  return true;
}

/* ----------------------------------------------------------------------
   forces of the contacts of automaton i; each contact takes the history of the previous
   step's contact whose normal is nearest to its own (within 30 degrees)
------------------------------------------------------------------------- */

void FixMCAMesh::apply_contacts(int i, const std::vector<Contact> &contacts, double dt)
{
  if (static_cast<int>(contacts.size()) > MAX_CONTACTS)
    error->one(FLERR, "fix mca/mesh: automaton {} touches {} mesh patches (at most {})",
               atom->tag[i], contacts.size(), MAX_CONTACTS);
  const PairMCA::Coeffs &c = pair->coeffs(mesh_type, atom->type[i]);
  const double R = atom->radius[i];
  const Vec3 x(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
  const Vec3 v(atom->v[i][0], atom->v[i][1], atom->v[i][2]);
  const Vec3 w(atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]);
  const Vec3 spin = mesh_spin();
  double *old = history[i];
  const int nold = std::min(std::max(static_cast<int>(old[0]), 0), int(MAX_CONTACTS));
  bool taken[MAX_CONTACTS] = {false};
  double slots[MAX_CONTACTS * SLOT];

  Vec3 force_sum = Vec3::Zero(), torque_sum = Vec3::Zero();
  for (size_t k = 0; k < contacts.size(); k++) {
    const Contact &ct = contacts[k];
    const Vec3 n = (ct.point - x) / ct.distance;
    int best = -1;
    double best_cos = SAME_CONTACT_COSINE;
    for (int s = 0; s < nold; s++) {
      const double cosine = n.dot(Vec3(old + 1 + SLOT * s));
      if (!taken[s] && cosine > best_cos) {
        best = s;
        best_cos = cosine;
      }
    }
    Vec3 gamma = Vec3::Zero(), rolling = Vec3::Zero();
    if (best >= 0) {
      taken[best] = true;
      gamma = Vec3(old + 1 + SLOT * best + 3);
      rolling = Vec3(old + 1 + SLOT * best + 6);
    }

    // the pair contact with an automaton of radius R behind the point: r = d + R, radsum = 2R
    const double r = ct.distance + R, radsum = 2.0 * R;
    const Vec3 dv = surface_velocity(ct.point) - v;
    const Vec3 dv_t = MCA::tangential_slip_velocity(dv, w, Vec3::Zero(), ct.distance, 0.0, n);
    const Vec3 f_normal =
        MCA::contact_force(c.k, r, radsum, n) + MCA::normal_damping(c.eta_n, dv, n);
    MCA::rotate_history(gamma, n);
    gamma += MCA::shear_angle_rate(radsum, dv_t) * dt;
    const Vec3 f_viscous = MCA::viscous_force(c.eta, r, dv_t);
    Vec3 f_tangential = f_viscous + MCA::shear_force(c.g, gamma);
    MCA::coulomb_cap(c.mu, f_normal.norm(), c.g, f_viscous, gamma, f_tangential);
    const Vec3 total = f_normal + f_tangential;

    // rolling friction (pair_style mca's, with R* = R of a sphere on a plane)
    Vec3 couple = Vec3::Zero();
    if (c.mu_r > 0.0)
      couple =
          MCA::rolling_friction_couple(c.mu_r, c.k, R, f_normal.norm(), spin - w, n, dt, rolling);
    const Vec3 torque = MCA::contact_torque(ct.distance, n, f_tangential) + couple;
    force_sum += total;
    torque_sum += torque;
    // the mesh gets the opposite force at the contact point and the opposite couple
    const Vec3 arm = ct.point - origin_now;
    const Vec3 mesh_torque = arm.cross(-total) - couple;
    for (int d = 0; d < 3; d++) {
      mesh_load_local[d] -= total[d];
      mesh_load_local[3 + d] += mesh_torque[d];
    }
    double *slot = slots + SLOT * k;
    for (int d = 0; d < 3; d++) {
      slot[d] = n[d];
      slot[3 + d] = gamma[d];
      slot[6 + d] = rolling[d];
    }
  }
  for (int d = 0; d < 3; d++) {
    atom->f[i][d] += force_sum[d];
    atom->torque[i][d] += torque_sum[d];
  }
  old[0] = static_cast<double>(contacts.size());
  std::copy(slots, slots + SLOT * contacts.size(), old + 1);
}

/* ---------------------------------------------------------------------- */

void FixMCAMesh::post_force(int /*vflag*/)
{
  advance_motion();
  place_mesh();
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  bin_mesh();

  const double dt = update->setupflag ? 0.0 : update->dt;
  std::fill(mesh_load_local, mesh_load_local + 6, 0.0);
  std::vector<Contact> contacts;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const Vec3 x(atom->x[i][0], atom->x[i][1], atom->x[i][2]);
    find_contacts(x, atom->radius[i], contacts);
    if (contacts.empty() && history[i][0] == 0.0) continue;
    apply_contacts(i, contacts, dt);
  }
  load_summed = false;
  if (vtk_every && update->ntimestep % vtk_every == 0 && update->ntimestep != vtk_last) write_vtk();
}

double FixMCAMesh::compute_vector(int n)
{
  if (!load_summed) {
    MPI_Allreduce(mesh_load_local, mesh_load, 6, MPI_DOUBLE, MPI_SUM, world);
    load_summed = true;
  }
  return mesh_load[n];
}

/* ----------------------------------------------------------------------
   dump image ... fix ID type T1 T2: the mesh drawn with the automata (as triangles of the
   colour of type T, edges of width T2); processor 0 hands over the whole mesh, the other
   processors nothing (the image merges them)
------------------------------------------------------------------------- */

int FixMCAMesh::image(int *&kind, double **&values)
{
  constexpr int TRIANGLE = 2;    // LAMMPS dump image's object kinds: sphere, line, triangle
  const int n = comm->me == 0 ? static_cast<int>(mesh.triangles.size()) : 0;
  image_kind.assign(n, TRIANGLE);
  image_values.resize(10 * static_cast<size_t>(n));
  image_rows.resize(n);
  for (int t = 0; t < n; t++) {
    double *row = &image_values[10 * static_cast<size_t>(t)];
    row[0] = mesh_type;
    for (int k = 0; k < 3; k++)
      for (int d = 0; d < 3; d++) row[1 + 3 * k + d] = vertices[mesh.triangles[t][k]][d];
    image_rows[t] = row;
  }
  kind = image_kind.data();
  values = image_rows.data();
  return n;
}

/* ----------------------------------------------------------------------
   the mesh at its current position as a legacy VTK polydata file (ParaView, OVITO)
------------------------------------------------------------------------- */

void FixMCAMesh::write_vtk()
{
  vtk_last = update->ntimestep;
  if (comm->me != 0) return;
  std::string name = vtk_file;
  name.replace(name.find('*'), 1, std::to_string(update->ntimestep));
  FILE *fp = fopen(name.c_str(), "w");
  if (!fp) error->one(FLERR, "fix mca/mesh: cannot open vtk file {}", name);
  fprintf(fp, "# vtk DataFile Version 3.0\nfix %s mca/mesh %s step %lld\nASCII\n", id,
          stl_file.c_str(), static_cast<long long>(update->ntimestep));
  fprintf(fp, "DATASET POLYDATA\nPOINTS %zu double\n", vertices.size());
  for (const Vec3 &v : vertices) fprintf(fp, "%.10g %.10g %.10g\n", v[0], v[1], v[2]);
  fprintf(fp, "POLYGONS %zu %zu\n", mesh.triangles.size(), 4 * mesh.triangles.size());
  for (const auto &t : mesh.triangles) fprintf(fp, "3 %d %d %d\n", t[0], t[1], t[2]);
  fclose(fp);
}

double FixMCAMesh::memory_usage()
{
  return static_cast<double>(atom->nmax) * HISTORY_COLS * sizeof(double) +
         (mesh.vertices.size() * 2 * sizeof(Vec3)) + mesh.triangles.size() * 3 * sizeof(int) +
         (bin_start.size() + bin_triangles.size()) * sizeof(int);
}

/* ----------------------------------------------------------------------
   restart: the motion's state (time, displacement, step); per atom its contact histories
------------------------------------------------------------------------- */

void FixMCAMesh::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double state[5] = {elapsed, displacement[0], displacement[1], displacement[2],
                           static_cast<double>(last_step)};
  const int size = sizeof(state);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(state, sizeof(double), 5, fp);
}

void FixMCAMesh::restart(char *buf)
{
  double state[5];
  std::memcpy(state, buf, sizeof(state));
  elapsed = state[0];
  displacement = Vec3(state[1], state[2], state[3]);
  last_step = static_cast<bigint>(state[4]);
  place_mesh();
}

void FixMCAMesh::grow_arrays(int nmax)
{
  const int before = history ? grown : 0;
  memory->grow(history, nmax, HISTORY_COLS, "mca/mesh:history");
  for (int i = before; i < nmax; i++) history[i][0] = 0.0;    // rows never filled: no contacts
  grown = std::max(before, nmax);
}

void FixMCAMesh::set_arrays(int i)
{
  history[i][0] = 0.0;
}

void FixMCAMesh::copy_arrays(int i, int j, int /*delflag*/)
{
  const int used = 1 + SLOT * static_cast<int>(history[i][0]);
  std::copy(history[i], history[i] + used, history[j]);
}

int FixMCAMesh::pack_exchange(int i, double *buf)
{
  const int used = 1 + SLOT * static_cast<int>(history[i][0]);
  std::copy(history[i], history[i] + used, buf);
  return used;
}

int FixMCAMesh::unpack_exchange(int nlocal, double *buf)
{
  const int used = 1 + SLOT * static_cast<int>(buf[0]);
  std::copy(buf, buf + used, history[nlocal]);
  return used;
}

int FixMCAMesh::pack_restart(int i, double *buf)
{
  const int used = 1 + SLOT * static_cast<int>(history[i][0]);
  buf[0] = 1 + used;    // LAMMPS convention: the count of values, itself included
  std::copy(history[i], history[i] + used, buf + 1);
  return 1 + used;
}

void FixMCAMesh::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;    // skip the values of the fixes stored before this one
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int used = std::min(static_cast<int>(extra[nlocal][m]) - 1, int(HISTORY_COLS));
  std::copy(extra[nlocal] + m + 1, extra[nlocal] + m + 1 + used, history[nlocal]);
}

int FixMCAMesh::maxsize_restart()
{
  return 1 + HISTORY_COLS;
}

int FixMCAMesh::size_restart(int i)
{
  return 2 + SLOT * static_cast<int>(history[i][0]);
}

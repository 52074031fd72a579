/* ----------------------------------------------------------------------
   fix mca/mesh: an STL tool with pair_style mca's contact law, against the analytic linear
   spring-dashpot bounce, statics, conservation laws of moving meshes, rank counts and
   restart files (doc/fix_mca_mesh.rst).
------------------------------------------------------------------------- */

#include "atom.h"
#include "fix.h"
#include "mca_mesh.h"
#include "mca_test_lammps.h"
#include "modify.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

using namespace LAMMPS_NS;
using MCATest::num;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double RADIUS = 0.5;       // diameter 1
constexpr double MASS = PI / 6.0;    // density 1
constexpr double INERTIA = 0.4 * MASS * RADIUS * RADIUS;
constexpr double K = 1000.0;

using Triangle = std::array<double, 9>;

void write_ascii_stl(const std::string &file, const std::vector<Triangle> &triangles)
{
  std::ofstream out(file);
  out.precision(17);
  out << "solid test\n";
  for (const auto &t : triangles) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; k++)
      out << "   vertex " << t[3 * k] << " " << t[3 * k + 1] << " " << t[3 * k + 2] << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}

void write_binary_stl(const std::string &file, const std::vector<Triangle> &triangles)
{
  std::ofstream out(file, std::ios::binary);
  char header[80] = "solid binary test file";    // a binary file may start with 'solid' too
  out.write(header, 80);
  const uint32_t count = static_cast<uint32_t>(triangles.size());
  out.write(reinterpret_cast<const char *>(&count), 4);
  for (const auto &t : triangles) {
    float values[12] = {0, 0, 0};
    for (int m = 0; m < 9; m++) values[3 + m] = static_cast<float>(t[m]);
    out.write(reinterpret_cast<const char *>(values), 48);
    const uint16_t attribute = 0;
    out.write(reinterpret_cast<const char *>(&attribute), 2);
  }
}

// a square plate |x|, |y| <= h at height z, two triangles sharing the diagonal x = y
std::vector<Triangle> plate(double h, double z = 0.0)
{
  return {Triangle{-h, -h, z, h, -h, z, h, h, z}, Triangle{-h, -h, z, h, h, z, -h, h, z}};
}

// six triangles around a vertex at the origin (a fan in the plane z = 0)
std::vector<Triangle> fan(double rim)
{
  std::vector<Triangle> out;
  for (int s = 0; s < 6; s++) {
    const double a = s * PI / 3.0, b = ((s + 1) % 6) * PI / 3.0;    // the same rim vertex
    out.push_back(Triangle{0, 0, 0, rim * cos(a), rim * sin(a), 0, rim * cos(b), rim * sin(b), 0});
  }
  return out;
}

// two slopes z = slope |x| meeting along the y axis (slope < 0: a ridge, > 0: a valley)
std::vector<Triangle> fold(double slope, double h)
{
  const double z = slope * h;
  return {Triangle{0, -h, 0, h, -h, z, h, h, z}, Triangle{0, -h, 0, h, h, z, 0, h, 0},
          Triangle{0, -h, 0, 0, h, 0, -h, h, z}, Triangle{0, -h, 0, -h, h, z, -h, -h, z}};
}

// the linear spring-dashpot bounce: contact time pi / omega_d and restitution
// exp(-zeta omega_0 t_c) of a sphere of mass m on a fixed wall
struct Bounce {
  double contact_time, restitution;
};
Bounce linear_dashpot(double k, double eta_n, double m)
{
  const double w0 = std::sqrt(k / m), zeta = eta_n / (2.0 * std::sqrt(k * m));
  const double tc = PI / (w0 * std::sqrt(1.0 - zeta * zeta));
  return {tc, std::exp(-zeta * w0 * tc)};
}

}    // namespace

class FixMCAMeshTest : public MCATest::LammpsTest {
 protected:
  // one automaton of diameter 1 at (x, y, z) above a mesh read from `stl`
  void make_sphere(double x, double y, double z, const std::string &coeffs)
  {
    commands({"units lj", "atom_style mca", "boundary f f f", "comm_modify vel yes",
              "region box block -3 3 -3 3 -2 3", "create_box 1 box",
              "create_atoms 1 single " + num(x) + " " + num(y) + " " + num(z) + " units box",
              "set atom * diameter 1.0 density 1.0", "pair_style mca", "pair_coeff 1 1 " + coeffs,
              "neighbor 0.3 bin"});
  }
  std::string stl(const std::vector<Triangle> &triangles, bool binary = false)
  {
    const std::string file = scratch(binary ? "bin.stl" : "stl");
    if (me == 0) (binary ? write_binary_stl : write_ascii_stl)(file, triangles);
    MPI_Barrier(MPI_COMM_WORLD);
    return file;
  }
  // x, v, omega of an atom (whichever rank owns it)
  std::array<double, 9> state_of(tagint id)
  {
    std::array<double, 9> local{}, global{};
    const int i = lmp->atom->map(id);
    if (i >= 0 && i < lmp->atom->nlocal)
      for (int d = 0; d < 3; d++) {
        local[d] = lmp->atom->x[i][d];
        local[3 + d] = lmp->atom->v[i][d];
        local[6 + d] = lmp->atom->omega[i][d];
      }
    MPI_Allreduce(local.data(), global.data(), 9, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return global;
  }
  double mesh_value(const std::string &fix, int k)
  {
    return lmp->modify->fix[lmp->modify->find_fix(fix)]->compute_vector(k);
  }

  // drop the automaton at (x, y) from height z0 with speed 1 on the mesh and measure the
  // bounce from its free flight afterwards: leaving at height z_touch with e v0, at time T it
  // is at z_touch + e v0 (T - t_touch - t_c); t_touch = z0 - z_touch
  Bounce drop(double x, double y, double z0, double z_touch, const std::string &coeffs,
              const std::string &file, double dt)
  {
    make_sphere(x, y, z0, coeffs);
    const int steps = static_cast<int>(std::lround(0.3 / dt));
    commands({"fix tool all mca/mesh file " + file + " type 1", "fix nve all nve/sphere",
              "velocity all set 0 0 -1", "timestep " + num(dt), "run " + std::to_string(steps)});
    const auto s = state_of(1);
    const double e = s[5], T = steps * dt;
    return {T - (z0 - z_touch) - (s[2] - z_touch) / e, e};
  }
};

/* ----------------------------------------------------------------------
   the closest-point routine against points whose answer is known by construction
------------------------------------------------------------------------- */

TEST(MCAMeshGeometry, ClosestPointsAndFeaturesOfATriangle)
{
  using MCA::Vec3;
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  struct Case {
    Vec3 p, expected;
    int feature;
  };
  const Case cases[] = {{Vec3(0.5, 0.5, 1), Vec3(0.5, 0.5, 0), MCA::FACE},
                        {Vec3(-1, -1, 3), a, MCA::VERTEX_A},
                        {Vec3(3, -1, 0), b, MCA::VERTEX_B},
                        {Vec3(-0.5, 3, 0), c, MCA::VERTEX_C},
                        {Vec3(1, -1, 1), Vec3(1, 0, 0), MCA::EDGE_AB},
                        {Vec3(2, 2, 0), Vec3(1, 1, 0), MCA::EDGE_BC},
                        {Vec3(-1, 1.5, -2), Vec3(0, 1.5, 0), MCA::EDGE_CA}};
  for (const Case &k : cases) {
    int feature = -1;
    const Vec3 q = MCA::closest_point_on_triangle(k.p, a, b, c, feature);
    EXPECT_EQ(feature, k.feature) << k.p.transpose();
    EXPECT_LT((q - k.expected).norm(), 1e-15) << k.p.transpose();
  }
}

TEST(MCAMeshGeometry, StlFilesShareVerticesAndRejectBadFiles)
{
  int rank = 0;    // every rank reads its own files
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::string base = "tmp.mesh_geometry.r" + std::to_string(rank);
  MCA::TriangleMesh ascii, binary;
  write_ascii_stl(base + ".stl", fan(2.0));
  write_binary_stl(base + ".bin.stl", fan(2.0));
  EXPECT_EQ(MCA::read_stl(base + ".stl", ascii), "");
  EXPECT_EQ(MCA::read_stl(base + ".bin.stl", binary), "");
  // the fan: 6 triangles on 7 shared vertices (centre + rim), from either format
  EXPECT_EQ(ascii.triangles.size(), 6u);
  EXPECT_EQ(ascii.vertices.size(), 7u);
  EXPECT_EQ(binary.triangles.size(), 6u);
  EXPECT_EQ(binary.vertices.size(), 7u);
  std::ofstream(base + ".bad.stl") << "solid x\n facet normal 0 0 1\n outer loop\n"
                                      "  vertex 0 0 0\n  vertex 1 0\n";
  MCA::TriangleMesh bad;
  EXPECT_NE(MCA::read_stl(base + ".bad.stl", bad).find("without three numbers"), std::string::npos);
  EXPECT_NE(MCA::read_stl("tmp.no_such_file.stl", bad).find("cannot open"), std::string::npos);
}

/* ----------------------------------------------------------------------
   a sphere dropped on a flat plate bounces like the linear spring-dashpot of pair_style mca's
   contact (k, eta_n) on a fixed wall: contact time and restitution.  Tolerance 1e-3: the
   onset and end of contact fall between steps (dt = t_c / 720), the Verlet error is
   (omega dt)^2 ~ 2e-5.  Wherever it lands - inside a triangle, on the shared edge of the
   plate, on the vertex shared by six triangles of a fan, on an edge of the fan, from a
   binary STL file - it is one contact: the same bounce to round-off (two contacts would
   shorten the contact by sqrt(2))
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, BounceOnAPlateIsTheLinearSpringDashpotWherEverItLands)
{
  const double eta_n = 0.2 * std::sqrt(K * MASS);    // zeta = 0.1
  const std::string coeffs = "k " + num(K) + " eps_max 0.01 eta_n " + num(eta_n) + " mu 0.5 g 10";
  const Bounce expected = linear_dashpot(K, eta_n, MASS);
  const double dt = 1e-4;

  const Bounce inside = drop(0.3, -0.4, 0.6, RADIUS, coeffs, stl(plate(2.0)), dt);
  EXPECT_NEAR(inside.contact_time, expected.contact_time, 1e-3 * expected.contact_time);
  EXPECT_NEAR(inside.restitution, expected.restitution, 1e-3 * expected.restitution);

  struct Landing {
    double x, y;
    std::vector<Triangle> mesh;
    bool binary;
    const char *where;
  };
  const Landing landings[] = {{0.3, 0.3, plate(2.0), false, "shared edge of the plate"},
                              {0.3 + 1e-6, 0.3, plate(2.0), false, "next to the shared edge"},
                              {1e-6, -1e-6, fan(2.0), false, "next to the fan's vertex"},
                              {0.0, 0.0, fan(2.0), false, "vertex of six triangles"},
                              {1.0, 0.0, fan(2.0), false, "edge of the fan"},
                              {0.3, -0.4, plate(2.0), true, "binary STL"}};
  for (const Landing &l : landings) {
    command("clear");
    const Bounce b = drop(l.x, l.y, 0.6, RADIUS, coeffs, stl(l.mesh, l.binary), dt);
    EXPECT_NEAR(b.contact_time, inside.contact_time, 1e-9 * inside.contact_time) << l.where;
    EXPECT_NEAR(b.restitution, inside.restitution, 1e-9) << l.where;
  }
}

/* ----------------------------------------------------------------------
   non-flat meshes: on a convex ridge the sphere touches the shared edge (one point contact:
   the plate's bounce), in a 90-degree valley it touches both slopes (two contacts whose
   vertical stiffness 2 k cos^2(45) = k again gives the plate's bounce, starting at height
   R sqrt(2)); one contact in the valley would give a contact time sqrt(2) longer.
   Frictionless, so that the slopes' tangential forces do not enter.
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, RidgeGivesOneContactAndValleyTwo)
{
  const double eta_n = 0.2 * std::sqrt(K * MASS);
  const std::string coeffs = "k " + num(K) + " eps_max 0.01 eta_n " + num(eta_n);
  const Bounce expected = linear_dashpot(K, eta_n, MASS);
  const double dt = 1e-4;

  const Bounce ridge = drop(0.0, 0.2, 0.6, RADIUS, coeffs, stl(fold(-0.5, 2.0)), dt);
  EXPECT_NEAR(ridge.contact_time, expected.contact_time, 1e-3 * expected.contact_time);
  EXPECT_NEAR(ridge.restitution, expected.restitution, 1e-3 * expected.restitution);
  EXPECT_NEAR(mesh_value("tool", 0), 0.0, 1e-12);

  command("clear");
  const double touch = RADIUS * std::sqrt(2.0);
  const Bounce valley = drop(0.0, 0.2, 0.8, touch, coeffs, stl(fold(1.0, 2.0)), dt);
  EXPECT_NEAR(valley.contact_time, expected.contact_time, 1e-3 * expected.contact_time);
  EXPECT_NEAR(valley.restitution, expected.restitution, 1e-3 * expected.restitution);
  const auto s = state_of(1);
  EXPECT_NEAR(s[3], 0.0, 1e-12);    // the slopes' horizontal forces cancel
}

/* ----------------------------------------------------------------------
   statics: a sphere at rest on the plate under gravity loads the mesh with its weight, at
   the contact point (torque about the origin r x F); tolerance 1e-6 (the damped approach,
   exp(-zeta w0 t) ~ 1e-19, leaves round-off only)
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, RestingSphereLoadsTheMeshWithItsWeight)
{
  const double eta_n = 1.0 * std::sqrt(K * MASS), gravity = 9.81;    // zeta = 0.5
  make_sphere(0.7, -0.4, 0.5, "k " + num(K) + " eps_max 0.01 eta_n " + num(eta_n) + " mu 0.5 g 10");
  commands({"fix tool all mca/mesh file " + stl(plate(2.0)) + " type 1", "fix nve all nve/sphere",
            "fix down all gravity " + num(gravity) + " vector 0 0 -1", "timestep 1e-4",
            "run 20000"});
  const double weight = MASS * gravity;
  EXPECT_NEAR(mesh_value("tool", 2), -weight, 1e-6 * weight);
  EXPECT_NEAR(mesh_value("tool", 0), 0.0, 1e-9 * weight);
  // torque of -W z at (0.7, -0.4, 0) about the origin: (-W y, W x, 0)... with y = -0.4
  EXPECT_NEAR(mesh_value("tool", 3), -weight * -0.4, 1e-6 * weight);
  EXPECT_NEAR(mesh_value("tool", 4), weight * 0.7, 1e-6 * weight);
  EXPECT_NEAR(mesh_value("tool", 5), 0.0, 1e-9 * weight);
  EXPECT_NEAR(state_of(1)[2], RADIUS - weight / K, 1e-6 * weight / K);
}

/* ----------------------------------------------------------------------
   a moving mesh: a plate sliding at V under a sphere at rest (gravity, friction) brings it
   to rolling without slip.  Friction acts at the contact point and the normal force and the
   weight pass through it, so the angular momentum about the contact line, m d v + I w
   (d = R - W/k the centre's height), stays 0: rolling (v - w d = V) gives
   v = V / (1 + m d^2 / I).  Tolerance 1e-3 (the tangential spring's oscillation, damped by
   eta, and dt)
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, PlateMovingUnderASphereBringsItToRolling)
{
  const double V = 0.5, gravity = 9.81, weight = MASS * gravity, d = RADIUS - weight / K;
  make_sphere(0.0, 0.0, d, "k " + num(K) + " eps_max 0.01 eta_n 10 mu 0.4 g 200 eta 2");
  commands(
      {"fix tool all mca/mesh file " + stl(plate(2.9)) + " type 1 move linear " + num(V) + " 0 0",
       "fix nve all nve/sphere", "fix down all gravity " + num(gravity) + " vector 0 0 -1",
       "timestep 1e-4", "run 20000"});
  const auto s = state_of(1);
  const double expected = V / (1.0 + MASS * d * d / INERTIA);
  EXPECT_NEAR(s[3], expected, 1e-3 * expected);
  EXPECT_NEAR(s[7], -MASS * d * s[3] / INERTIA, 1e-3 * std::fabs(s[7]));
  EXPECT_NEAR(s[3] - s[7] * d, V, 1e-3 * V);    // rolls on the plate
}

/* ----------------------------------------------------------------------
   a rotating mesh: a paddle turning about z hits a sphere at rest (frictionless, elastic).
   What the sphere gains the mesh loses: the momentum to round-off (Verlet's impulse is the
   sum of the forces times dt), the angular momentum about the axis to O(dt^2) (tolerance
   1e-4).  The paddle's surface meets the sphere at about Omega rho = 1.1: an elastic hit on
   a wall that fast sends it off at about twice that (> 1.5 checked: a paddle at rest, or
   one whose surface velocity were missing, leaves it at rest).
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, RotatingPaddleConservesMomentumAndAngularMomentum)
{
  const double period = 4.0 * PI, dt = 1e-4;    // Omega = 0.5
  const int steps = 6000;
  const std::vector<Triangle> paddle = {Triangle{0.5, 0, -1, 3, 0, -1, 3, 0, 1},
                                        Triangle{0.5, 0, -1, 3, 0, 1, 0.5, 0, 1}};
  make_sphere(2.0, 0.8, 0.0, "k " + num(K) + " eps_max 0.01");
  commands({"fix tool all mca/mesh file " + stl(paddle) +
                " type 1 move rotate 0 0 0 0 0 1 period " + num(period),
            "fix nve all nve/sphere", "timestep " + num(dt),
            "fix load all ave/time 1 " + std::to_string(steps) + " " + std::to_string(steps) +
                " f_tool[1] f_tool[2] f_tool[3] f_tool[6]",
            "run " + std::to_string(steps)});
  const auto s = state_of(1);
  const double T = steps * dt;
  EXPECT_NEAR(mesh_value("load", 0) * T, -MASS * s[3], 1e-9);
  EXPECT_NEAR(mesh_value("load", 1) * T, -MASS * s[4], 1e-9);
  EXPECT_NEAR(mesh_value("load", 2) * T, 0.0, 1e-12);
  const double Lz = MASS * (s[0] * s[4] - s[1] * s[3]) + INERTIA * s[8];
  ASSERT_GT(Lz, 1.0);
  EXPECT_NEAR(mesh_value("load", 3) * T, -Lz, 1e-4 * Lz);
  EXPECT_GT(std::hypot(s[3], s[4]), 1.5);
}

/* ----------------------------------------------------------------------
   after one period of `move rotate` (and after `move linear` for a time t, and half a period
   of both) the mesh written as VTK is the STL file's mesh turned by 2 pi (moved by V t;
   turned by pi about the moving axis and moved), to the 10 digits printed
------------------------------------------------------------------------- */

namespace {
std::vector<std::array<double, 3>> vtk_points(const std::string &file)
{
  std::ifstream in(file);
  std::string word;
  while (in >> word && word != "POINTS") {
  }
  size_t n = 0;
  in >> n >> word;
  std::vector<std::array<double, 3>> points(n);
  for (auto &p : points) in >> p[0] >> p[1] >> p[2];
  return points;
}
}    // namespace

TEST_F(FixMCAMeshTest, MeshFilesFollowTheMotion)
{
  const std::vector<Triangle> paddle = {Triangle{0.5, 0, -1, 2, 0, -1, 2, 0, 1}};
  const std::string file = stl(paddle);
  make_sphere(0.0, 0.0, 2.4, "k " + num(K) + " eps_max 0.01");    // out of the paddle's reach
  commands({"fix turn all mca/mesh file " + file +
                " type 1 scale 1.5 offset 0 0 0.1 move rotate 0 0 0 0 0 1 period 0.5 vtk 2500 " +
                scratch("turn.*.vtk"),
            "fix slide all mca/mesh file " + file + " type 1 move linear 0.1 -0.2 0 vtk 5000 " +
                scratch("slide.*.vtk"),
            "fix both all mca/mesh file " + file +
                " type 1 move linear 0.1 -0.2 0 move rotate 0 0 0 0 0 1 period 1 vtk 5000 " +
                scratch("both.*.vtk"),
            "fix nve all nve/sphere", "timestep 1e-4", "run 5000"});
  if (me != 0) return;
  const auto start = vtk_points(scratch("turn.0.vtk")), half = vtk_points(scratch("turn.2500.vtk"));
  const auto end = vtk_points(scratch("turn.5000.vtk")),
             slid = vtk_points(scratch("slide.5000.vtk"));
  const auto both = vtk_points(scratch("both.5000.vtk"));
  ASSERT_EQ(both.size(), 3u);
  ASSERT_EQ(start.size(), 3u);
  ASSERT_EQ(end.size(), 3u);
  ASSERT_EQ(slid.size(), 3u);
  for (int v = 0; v < 3; v++)
    for (int d = 0; d < 3; d++) {
      const double reference = 1.5 * paddle[0][3 * v + d] + (d == 2 ? 0.1 : 0.0);
      EXPECT_NEAR(start[v][d], reference, 1e-9);
      EXPECT_NEAR(end[v][d], reference, 1e-9);    // one period
      // half a period: (x, y) -> (-x, -y)
      EXPECT_NEAR(half[v][d], d == 2 ? reference : -reference, 1e-9);
      const double moved = paddle[0][3 * v + d] + 0.5 * (d == 0 ? 0.1 : d == 1 ? -0.2 : 0.0);
      EXPECT_NEAR(slid[v][d], moved, 1e-9);
      // half a turn about the axis through the moving point: (x, y) -> (-x, -y), then moved
      const double turned = d == 2 ? paddle[0][3 * v + d] : -paddle[0][3 * v + d];
      EXPECT_NEAR(both[v][d], turned + 0.5 * (d == 0 ? 0.1 : d == 1 ? -0.2 : 0.0), 1e-9);
    }
}

/* ----------------------------------------------------------------------
   many automata on a sliding, rising plate, rolling across the sub-domains while in contact
   (their contact histories migrate with them): the same on 1, 2 and 4 ranks to round-off
   (the mesh force is a sum over ranks: 1e-10); and a run continued from a restart file
   (motion state, per-atom histories) continues the uninterrupted run to round-off
------------------------------------------------------------------------- */

class FixMCAMeshRanks : public FixMCAMeshTest {
 protected:
  void make_row()
  {
    const double gravity = 9.81, d = RADIUS - MASS * gravity / K;
    commands({"units lj", "atom_style mca", "boundary f f f", "comm_modify vel yes",
              "processors * 1 1", "region box block -3 3 -3 3 -1 3", "create_box 1 box"});
    for (int n = 0; n < 8; n++)
      command("create_atoms 1 single " + num(-2.2 + 0.6 * n) + " " + num(0.3 * (n % 3) - 0.3) +
              " " + num(d) + " units box");
    commands({"set atom * diameter 0.5 density 1.0", "set atom 3 diameter 1.0", "pair_style mca",
              "pair_coeff 1 1 k 1000 eps_max 0.01 eta_n 5 mu 0.4 g 200 eta 1", "neighbor 0.3 bin",
              "neigh_modify every 1 delay 0 check yes", "atom_modify sort 0 0.0",
              "fix tool all mca/mesh file " + stl(plate(20.0)) + " type 1 move linear 3 0.2 0.05",
              "fix nve all nve/sphere", "fix down all gravity 9.81 vector 0 0 -1",
              "timestep 1e-4"});
  }
  std::vector<double> row_state()
  {
    std::vector<double> out;
    for (tagint id = 1; id <= 8; id++) {
      const auto s = state_of(id);
      out.insert(out.end(), s.begin(), s.end());
    }
    for (int k = 0; k < 6; k++) out.push_back(mesh_value("tool", k));
    return out;
  }
};

TEST_F(FixMCAMeshRanks, RowOnASlidingPlateIsTheSameOnAnyRankCount)
{
  make_row();
  command("run 10000");
  const auto s = row_state();
  // automaton 4 rolled from x = -0.4 across the sub-domain boundary at x = 0 (2 and 4 ranks)
  EXPECT_GT(state_of(4)[0], 0.1);
  MCATest::check_against_one_rank(s, "tmp.mesh_row.ref", nprocs, me, 1e-10);
}

TEST_F(FixMCAMeshRanks, RestartContinuesTheRun)
{
  make_row();
  commands({"run 5000", "write_restart " + scratch("restart"), "run 5000"});
  const auto uninterrupted = row_state();
  command("clear");
  commands({"processors * 1 1", "read_restart " + scratch("restart"), "comm_modify vel yes",
            "pair_style mca", "pair_coeff 1 1 k 1000 eps_max 0.01 eta_n 5 mu 0.4 g 200 eta 1",
            "neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes", "atom_modify sort 0 0.0",
            "fix tool all mca/mesh file " + scratch("stl") + " type 1 move linear 3 0.2 0.05",
            "fix nve all nve/sphere", "fix down all gravity 9.81 vector 0 0 -1", "timestep 1e-4",
            "run 5000"});
  const auto continued = row_state();
  ASSERT_EQ(continued.size(), uninterrupted.size());
  for (size_t m = 0; m < continued.size(); m++)
    EXPECT_NEAR(continued[m], uninterrupted[m], 1e-10 * (1.0 + std::fabs(uninterrupted[m])))
        << "value " << m;
}

/* ----------------------------------------------------------------------
   the rotating mesh's surface velocity (Omega x r) and the contact's tangential history: a
   ball rolling without slip on a turntable keeps its speed and its velocity turns at
   Omega I / (I + m d^2) (m dv/dt = F, I dw/dt = d n x F and rolling v + d w x n = Omega x r
   give dv/dt = I / (I + m d^2) Omega x v; 2 Omega / 7 for d = R; here d = R - W/k, the
   contact point's distance, +1.5 %).  The ball starts at rest, slips for ~0.06 s (mu g),
   then rolls; compared between t = 1 and 3 (Omega t = 2 rad).  Tolerance 1e-3: the
   tangential spring's compliance and dt
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, BallRollingOnATurntableCirclesAtTheRollingRate)
{
  const double gravity = 9.81, d = RADIUS - MASS * gravity / K, omega = 1.0;
  make_sphere(1.0, 0.0, d, "k " + num(K) + " eps_max 0.01 eta_n 10 mu 0.5 g 200 eta 2");
  commands({"fix tool all mca/mesh file " + stl(plate(2.9)) +
                " type 1 move rotate 0 0 0 0 0 1 period " + num(2.0 * PI / omega),
            "fix nve all nve/sphere", "fix down all gravity " + num(gravity) + " vector 0 0 -1",
            "timestep 1e-4", "run 10000"});
  const auto a = state_of(1);
  command("run 20000");
  const auto b = state_of(1);
  const double speed_a = std::hypot(a[3], a[4]), speed_b = std::hypot(b[3], b[4]);
  ASSERT_GT(speed_a, 0.1);
  EXPECT_NEAR(speed_b, speed_a, 1e-3 * speed_a);
  const double turned = std::atan2(a[3] * b[4] - a[4] * b[3], a[3] * b[3] + a[4] * b[4]);
  const double rate = omega * INERTIA / (INERTIA + MASS * d * d);
  EXPECT_NEAR(turned, rate * 2.0, 1e-3 * rate * 2.0);

  // the same turntable carried along at V (move rotate + move linear: the axis moves with it),
  // the ball starting with the table's velocity: the same motion relative to the table
  // (Galilean invariance of the contact law; the axis' motion enters the surface velocity)
  command("clear");
  const double V = 0.3;
  make_sphere(1.0, 0.0, d, "k " + num(K) + " eps_max 0.01 eta_n 10 mu 0.5 g 200 eta 2");
  commands(
      {"fix tool all mca/mesh file " + stl(plate(2.9)) + " type 1 move rotate 0 0 0 0 0 1 period " +
           num(2.0 * PI / omega) + " move linear " + num(V) + " 0 0",
       "velocity all set " + num(V) + " 0 0", "fix nve all nve/sphere",
       "fix down all gravity " + num(gravity) + " vector 0 0 -1", "timestep 1e-4", "run 10000"});
  const auto c = state_of(1);
  command("run 20000");
  const auto e = state_of(1);
  for (int m : {3, 4}) {
    EXPECT_NEAR(c[m] - (m == 3 ? V : 0.0), a[m], 1e-6 * speed_a) << "velocity " << m;
    EXPECT_NEAR(e[m] - (m == 3 ? V : 0.0), b[m], 1e-6 * speed_a) << "velocity " << m;
  }
  EXPECT_NEAR(e[0] - V * 3.0, b[0], 1e-6);    // position relative to the table's axis
}

/* ----------------------------------------------------------------------
   peer code: LAMMPS's fix wall/gran on a plane with the granular Hooke model (the linear
   spring-dashpot with history), the same sphere and impact.  Mapping: hooke kn = k and
   damping mass_velocity eta_n0 = eta_n / m (its dashpot is m eta_n0 v_n for a wall),
   tangential linear_history kt = g / R (the mesh's shear spring 2g/(2R) on the slip) with
   mu, no tangential damping (eta 0, x_gamma,t 0).  (Not the classic `wall/gran hooke/history`:
   in LAMMPS 4 Feb 2025 it scales the tangential spring by the contact radius, unlike pair
   gran/hooke/history and LAMMPS 29 Sep 2021; corrected later in LAMMPS, PR 5007.)  Oblique impacts
with spin, sticking (kt = 2/7 kn: the tangential and normal periods equal) and sliding (mu 0.1). The
normal law is the same: v_z to 1e-9.  The lever arm of the tangential force is the contact point's
distance R - delta here and R in LAMMPS: the changes of v_x and w_y agree to the largest delta/R
(5e-4 here): tolerance 2e-3 of the change.
------------------------------------------------------------------------- */

TEST_F(FixMCAMeshTest, ObliqueImpactsAgreeWithLammpsWallGranHooke)
{
  const double k = 1e5, eta_n = 0.2 * std::sqrt(k * MASS), g = 2.0 / 7.0 * k * RADIUS;
  const double dt = 2e-6, contact_time = PI * std::sqrt(MASS / k);
  struct Impact {
    double vx, vz, wy, mu;
    const char *what;
  };
  const Impact impacts[] = {{0.02, -0.1, 0.1, 0.5, "sticking"}, {0.1, -0.1, -0.3, 0.1, "sliding"}};
  for (const Impact &im : impacts) {
    // from 1e-4 above the plane to well after the contact
    const int steps = static_cast<int>((1e-4 / -im.vz + 1.5 * contact_time) / dt);
    std::array<double, 9> result[2];
    for (int code = 0; code < 2; code++) {
      command("clear");
      const std::string velocity = "velocity all set " + num(im.vx) + " 0 " + num(im.vz);
      const std::string spin = "set atom 1 omega 0 " + num(im.wy) + " 0";
      if (code == 0) {
        make_sphere(0.0, 0.0, 0.5001,
                    "k " + num(k) + " eps_max 0.01 eta_n " + num(eta_n) + " g " + num(g) + " mu " +
                        num(im.mu));
        command("fix wall all mca/mesh file " + stl(plate(2.0)) + " type 1");
      } else {
        commands({"units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
                  "comm_modify vel yes", "region box block -3 3 -3 3 -2 3", "create_box 1 box",
                  "create_atoms 1 single 0 0 0.5001 units box",
                  "set atom * diameter 1.0 density 1.0",
                  "fix wall all wall/gran granular hooke " + num(k) + " " + num(eta_n / MASS) +
                      " tangential linear_history " + num(g / RADIUS) + " 0 " + num(im.mu) +
                      " damping mass_velocity zplane 0 NULL"});
      }
      commands({velocity, spin, "fix nve all nve/sphere", "timestep " + num(dt),
                "run " + std::to_string(steps)});
      result[code] = state_of(1);
    }
    const auto &mesh = result[0], &wall = result[1];
    EXPECT_NEAR(mesh[5], wall[5], 1e-9) << im.what;
    EXPECT_NEAR(mesh[3], wall[3], 2e-3 * std::fabs(wall[3] - im.vx)) << im.what;
    EXPECT_NEAR(mesh[7], wall[7], 2e-3 * std::fabs(wall[7] - im.wy)) << im.what;
    EXPECT_GT(std::fabs(wall[3] - im.vx), 0.1 * std::fabs(im.vx)) << im.what;    // friction acted
    EXPECT_GT(mesh[5], 0.5 * -im.vz) << im.what;                                 // it bounced
  }
}

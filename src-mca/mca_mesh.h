/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: Movable Cellular Automata for LAMMPS

   Triangle meshes for fix mca/mesh (doc/fix_mca_mesh.rst): reading STL files (ASCII and
   binary) into shared vertices, the point of a triangle nearest to an automaton's centre and
   the feature (face, edge, vertex) it lies on.  Plain data and free functions, so that unit
   tests can call them alone.
------------------------------------------------------------------------- */

#ifndef LMP_MCA_MESH_H
#define LMP_MCA_MESH_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace MCA {

using Vec3 = Eigen::Vector3d;

// a triangle mesh with shared vertices: triangles that touch along an edge or at a vertex
// name the same vertex indices, so that contacts on shared features are recognised
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  int degenerate = 0;    // zero-area triangles of the file, left out
};

// where on a triangle (a, b, c) the nearest point lies
enum TriangleFeature { FACE = 0, EDGE_AB, EDGE_BC, EDGE_CA, VERTEX_A, VERTEX_B, VERTEX_C };

// the local vertex numbers (0-2) of a feature's end points; -1 where there is none
inline std::array<int, 2> feature_vertices(int feature)
{
  switch (feature) {
    case EDGE_AB:
      return {0, 1};
    case EDGE_BC:
      return {1, 2};
    case EDGE_CA:
      return {2, 0};
    case VERTEX_A:
      return {0, -1};
    case VERTEX_B:
      return {1, -1};
    case VERTEX_C:
      return {2, -1};
    default:
      return {-1, -1};
  }
}

// the point of triangle (a, b, c) nearest to p and the feature it lies on: p's projection
// on the plane when it falls inside, otherwise the nearest point of the edges, found from
// the signs of p's projections on the edge directions (the Voronoi regions of vertices,
// edges and face; Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5)
inline Vec3 closest_point_on_triangle(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c,
                                      int &feature)
{
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 ap = p - a;
  const double ab_ap = ab.dot(ap), ac_ap = ac.dot(ap);
  if (ab_ap <= 0.0 && ac_ap <= 0.0) {
    feature = VERTEX_A;
    return a;
  }
  const Vec3 bp = p - b;
  const double ab_bp = ab.dot(bp), ac_bp = ac.dot(bp);
  if (ab_bp >= 0.0 && ac_bp <= ab_bp) {
    feature = VERTEX_B;
    return b;
  }
  // barycentric weight of c (area of (a, b, p) projected): p beyond edge ab if <= 0
  const double area_c = ab_ap * ac_bp - ab_bp * ac_ap;
  if (area_c <= 0.0 && ab_ap >= 0.0 && ab_bp <= 0.0) {
    feature = EDGE_AB;
    return a + (ab_ap / (ab_ap - ab_bp)) * ab;
  }
  const Vec3 cp = p - c;
  const double ab_cp = ab.dot(cp), ac_cp = ac.dot(cp);
  if (ac_cp >= 0.0 && ab_cp <= ac_cp) {
    feature = VERTEX_C;
    return c;
  }
  const double area_b = ab_cp * ac_ap - ab_ap * ac_cp;
  if (area_b <= 0.0 && ac_ap >= 0.0 && ac_cp <= 0.0) {
    feature = EDGE_CA;
    return a + (ac_ap / (ac_ap - ac_cp)) * ac;
  }
  const double area_a = ab_bp * ac_cp - ab_cp * ac_bp;
  if (area_a <= 0.0 && (ac_bp - ab_bp) >= 0.0 && (ab_cp - ac_cp) >= 0.0) {
    feature = EDGE_BC;
    const double t = (ac_bp - ab_bp) / ((ac_bp - ab_bp) + (ab_cp - ac_cp));
    return b + t * (c - b);
  }
  feature = FACE;
  const double total = area_a + area_b + area_c;
  return a + ab * (area_b / total) + ac * (area_c / total);
}

/* ----------------------------------------------------------------------
   STL files: binary (80-byte header, uint32 count, 50 bytes per triangle: normal, three
   vertices as float32, uint16 attribute) when the size is exactly 84 + 50 n, otherwise ASCII
   (`vertex x y z` lines, three per facet).  Vertices with identical coordinates are merged.
   Returns an empty string, or what is wrong with the file.
------------------------------------------------------------------------- */

namespace detail {
// the index of vertex v in the mesh, added when new
inline int shared_vertex(TriangleMesh &mesh, std::map<std::array<double, 3>, int> &index,
                         const std::array<double, 3> &v)
{
  auto found = index.find(v);
  if (found != index.end()) return found->second;
  const int id = static_cast<int>(mesh.vertices.size());
  index.emplace(v, id);
  mesh.vertices.emplace_back(v[0], v[1], v[2]);
  return id;
}

inline void add_triangle(TriangleMesh &mesh, std::map<std::array<double, 3>, int> &index,
                         const std::array<std::array<double, 3>, 3> &corner)
{
  std::array<int, 3> ids;
  for (int k = 0; k < 3; k++) ids[k] = shared_vertex(mesh, index, corner[k]);
  const Vec3 &a = mesh.vertices[ids[0]], &b = mesh.vertices[ids[1]], &c = mesh.vertices[ids[2]];
  const double area2 = (b - a).cross(c - a).norm();
  const double scale = std::max((b - a).squaredNorm(), (c - a).squaredNorm());
  if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2] || !(area2 > 1e-12 * scale)) {
    mesh.degenerate++;
    return;
  }
  mesh.triangles.push_back(ids);
}
}    // namespace detail

inline std::string read_stl(const std::string &file, TriangleMesh &mesh)
{
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot open file " + file;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::map<std::array<double, 3>, int> index;
  std::array<std::array<double, 3>, 3> corner;

  if (bytes.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<uint64_t>(count)) {
      for (uint32_t t = 0; t < count; t++) {
        const char *facet = bytes.data() + 84 + 50 * static_cast<size_t>(t) + 12;
        for (int k = 0; k < 3; k++)
          for (int d = 0; d < 3; d++) {
            float value;
            std::memcpy(&value, facet + 12 * k + 4 * d, 4);
            corner[k][d] = value;
          }
        detail::add_triangle(mesh, index, corner);
      }
      if (mesh.triangles.empty())
        return "binary STL file " + file + " has no triangle of non-zero area";
      return "";
    }
  }

  std::istringstream text(bytes);
  std::string word;
  if (!(text >> word) || word != "solid")
    return "file " + file +
           " is neither a binary STL file (84 + 50 n bytes) nor ASCII STL "
           "(starting with 'solid')";
  int nvertex = 0, line_facet = 0;
  while (text >> word) {
    if (word == "facet") line_facet++;
    if (word != "vertex") continue;
    auto &v = corner[nvertex % 3];
    for (int d = 0; d < 3; d++)
      if (!(text >> v[d]))
        return "ASCII STL file " + file + ": facet " + std::to_string(line_facet) +
               " has a vertex without three numbers";
    if (++nvertex % 3 == 0) detail::add_triangle(mesh, index, corner);
  }
  if (nvertex % 3 != 0)
    return "ASCII STL file " + file + ": " + std::to_string(nvertex) +
           " vertices, not a multiple of 3";
  if (mesh.triangles.empty()) return "ASCII STL file " + file + " has no triangle of non-zero area";
  return "";
}

}    // namespace MCA
}    // namespace LAMMPS_NS

#endif

/* ----------------------------------------------------------------------
   lammps-mca: fix lbe_d3q19, output: node values in physical units, the fluid in restart
   files, VTK image data for ParaView
------------------------------------------------------------------------- */

#include "fix_lbe_d3q19.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "lbe_coupling.h"
#include "update.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <unistd.h>

using namespace LAMMPS_NS;
using D3Q19::Q;

namespace {
constexpr double RESTART_MAGIC = 19.0319;    // tags a restart block with the fluid inside
}

/* ---------------------------------------------------------------------- */

double FixLbeD3Q19::density(int i, int j, int k) const
{
  return rho_node[node_index(i, j, k)] * rho0;
}

std::array<double, 3> FixLbeD3Q19::velocity(int i, int j, int k) const
{
  const size_t node = node_index(i, j, k), nodes = rho_node.size();
  const double s = units.speed();
  return {u_node[node] * s, u_node[nodes + node] * s, u_node[2 * nodes + node] * s};
}

/* ----------------------------------------------------------------------
   restart: the fluid goes to a file of its own next to the restart file, NAME.lbe, written
   and read by every rank with MPI-IO in global node order (each rank its own block: the
   memory for I/O does not grow with the rank count, and any decomposition reads it); the
   restart file holds the lattice size and the name.  Restart files of earlier versions, with
   the fluid inside (gathered on rank 0), are still read.
     NAME.lbe: 5 doubles (LBE_FILE_MAGIC, nx, ny, nz, values per node), then per node
     (x fastest, z slowest) the Q post-collision populations N*_q of the last fluid step, rho
     and u* (lattice units)
------------------------------------------------------------------------- */

namespace {
constexpr double LBE_FILE_MAGIC = 19.0320;    // tags a fluid file (and its restart block)
constexpr int PER_NODE = Q + 4;               // populations, rho, u*
constexpr int FILE_HEADER = 5;

// the file rank 0 writes the restart to (Linux: /proc/self/fd), "" if unknown
std::string restart_file_name(FILE *fp)
{
  if (!fp) return "";
  char link[64], path[4096];
  snprintf(link, sizeof(link), "/proc/self/fd/%d", fileno(fp));
  const ssize_t len = readlink(link, path, sizeof(path) - 1);
  if (len <= 0) return "";
  path[len] = '\0';
  return path;
}
}    // namespace

// this rank's block of the global node array in file order (subarray of nz x ny x nx*PER_NODE)
MPI_Datatype FixLbeD3Q19::file_block_type() const
{
  const int sizes[3] = {global_cells[2], global_cells[1], global_cells[0] * PER_NODE};
  const int subsizes[3] = {n[2], n[1], n[0] * PER_NODE};
  const int starts[3] = {lo[2], lo[1], lo[0] * PER_NODE};
  MPI_Datatype block;
  MPI_Type_create_subarray(3, sizes, subsizes, starts, MPI_ORDER_C, MPI_DOUBLE, &block);
  MPI_Type_commit(&block);
  return block;
}

void FixLbeD3Q19::pack_nodes(std::vector<double> &mine) const
{
  mine.clear();
  mine.reserve(size_t(PER_NODE) * rho_node.size());
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        const size_t node = node_index(i, j, k);
        for (int q = 0; q < Q; q++) mine.push_back(post_collision(i, j, k, q));
        mine.push_back(rho_node[node]);
        for (int d = 0; d < 3; d++) mine.push_back(u_node[d * rho_node.size() + node]);
      }
}

// node values of (i, j, k) from v (PER_NODE values); the populations as those after a
// fluid step of the pull-push kind (streamed = 0)
void FixLbeD3Q19::unpack_node(int i, int j, int k, const double *v)
{
  const int c = cell(i, j, k);
  const size_t node = node_index(i, j, k);
  for (int q = 0; q < Q; q++) f[size_t(D3Q19::opposite(q)) * ncell + c] = v[q];
  rho_node[node] = v[Q];
  for (int d = 0; d < 3; d++) u_node[d * rho_node.size() + node] = v[Q + 1 + d];
}

void FixLbeD3Q19::write_restart(FILE *fp)
{
  std::string name = restart_file_name(fp);
  if (!name.empty()) name += ".lbe";
  int length = int(name.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  if (length == 0)
    error->all(FLERR, "fix lbe_d3q19: cannot find the name of the restart file being written "
                      "(needs Linux's /proc/self/fd) to write the fluid next to it");
  name.resize(length);
  MPI_Bcast(&name[0], length, MPI_CHAR, 0, world);
  write_fluid_file(name);
  if (comm->me != 0) return;
  // the block in the restart file: header, then the file name (its characters as doubles)
  std::vector<double> block = {LBE_FILE_MAGIC,          double(global_cells[0]),
                               double(global_cells[1]), double(global_cells[2]),
                               double(collision_trt),   double(length)};
  for (char ch : name) block.push_back(double(static_cast<unsigned char>(ch)));
  const int size = int(block.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(block.data(), sizeof(double), block.size(), fp);
}

void FixLbeD3Q19::write_fluid_file(const std::string &name)
{
  MPI_File file;
  if (MPI_File_open(world, name.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY, MPI_INFO_NULL, &file) !=
      MPI_SUCCESS)
    error->all(FLERR, "fix lbe_d3q19: cannot open {} to write the fluid of the restart", name);
  MPI_File_set_size(file, 0);
  if (comm->me == 0) {
    const double header[FILE_HEADER] = {LBE_FILE_MAGIC, double(global_cells[0]),
                                        double(global_cells[1]), double(global_cells[2]),
                                        double(PER_NODE)};
    MPI_File_write_at(file, 0, header, FILE_HEADER, MPI_DOUBLE, MPI_STATUS_IGNORE);
  }
  std::vector<double> mine;
  pack_nodes(mine);
  MPI_Datatype block = file_block_type();
  MPI_File_set_view(file, FILE_HEADER * sizeof(double), MPI_DOUBLE, block, "native", MPI_INFO_NULL);
  const int status =
      MPI_File_write_all(file, mine.data(), int(mine.size()), MPI_DOUBLE, MPI_STATUS_IGNORE);
  MPI_Type_free(&block);
  MPI_File_close(&file);
  int failed = status != MPI_SUCCESS, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) error->all(FLERR, "fix lbe_d3q19: writing the fluid to {} failed", name);
}

// the fluid file of a restart: where it was written (its absolute path), else (moved together
// with the restart file) in the current directory
void FixLbeD3Q19::read_fluid_file(const std::string &written)
{
  MPI_File file;
  std::string name = written;
  if (MPI_File_open(world, name.c_str(), MPI_MODE_RDONLY, MPI_INFO_NULL, &file) != MPI_SUCCESS) {
    name = written.substr(written.find_last_of('/') + 1);
    if (MPI_File_open(world, name.c_str(), MPI_MODE_RDONLY, MPI_INFO_NULL, &file) != MPI_SUCCESS)
      error->all(FLERR,
                 "fix lbe_d3q19: cannot open the fluid file {} of the restart, nor {} in the "
                 "current directory (it is written next to the restart file, whose name it "
                 "carries; keep the two together)",
                 written, name);
  }
  double header[FILE_HEADER] = {0.0};
  MPI_File_read_at_all(file, 0, header, FILE_HEADER, MPI_DOUBLE, MPI_STATUS_IGNORE);
  MPI_Offset bytes = 0;
  MPI_File_get_size(file, &bytes);
  const double expected =
      (FILE_HEADER + double(PER_NODE) * global_cells[0] * global_cells[1] * global_cells[2]) *
      sizeof(double);
  if (header[0] != LBE_FILE_MAGIC || int(header[4]) != PER_NODE || double(bytes) != expected) {
    MPI_File_close(&file);
    error->all(FLERR,
               "fix lbe_d3q19: {} is not the fluid file of this restart ({} bytes, {} "
               "expected for {} x {} x {} nodes)",
               name, (long long)bytes, expected, global_cells[0], global_cells[1], global_cells[2]);
  }
  std::vector<double> mine(size_t(PER_NODE) * n[0] * n[1] * n[2]);
  MPI_Datatype block = file_block_type();
  MPI_File_set_view(file, FILE_HEADER * sizeof(double), MPI_DOUBLE, block, "native", MPI_INFO_NULL);
  MPI_File_read_all(file, mine.data(), int(mine.size()), MPI_DOUBLE, MPI_STATUS_IGNORE);
  MPI_Type_free(&block);
  MPI_File_close(&file);
  size_t m = 0;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++, m += PER_NODE) unpack_node(i, j, k, &mine[m]);
  set_local_state();
}

void FixLbeD3Q19::restart(char *buf)
{
  const auto *values = reinterpret_cast<const double *>(buf);
  if (values[0] != LBE_FILE_MAGIC && values[0] != RESTART_MAGIC)
    error->all(FLERR, "fix lbe_d3q19: restart file does not hold lbe_d3q19 fluid data");
  for (int d = 0; d < 3; d++)
    if (int(values[1 + d]) != global_cells[d])
      error->all(FLERR, "fix lbe_d3q19: restart file has {} x {} x {} nodes, this fix {} x {} x {}",
                 int(values[1]), int(values[2]), int(values[3]), global_cells[0], global_cells[1],
                 global_cells[2]);
  if (int(values[4]) != collision_trt && comm->me == 0)
    error->warning(FLERR,
                   "fix lbe_d3q19: the fluid of the restart ran with {}, this fix collides with {} "
                   "(couple psm's default is trt; name collision to keep the restart's)",
                   values[4] != 0.0 ? "trt" : "bgk", collision_trt ? "trt" : "bgk");
  if (values[0] == LBE_FILE_MAGIC) {
    std::string name(size_t(values[5]), ' ');
    for (size_t c = 0; c < name.size(); c++) name[c] = char(int(values[6 + c]));
    read_fluid_file(name);
    return;
  }
  // earlier versions: every node's values in the restart file itself
  const double *global = values + 5;
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        const size_t gnode =
            (size_t(lo[2] + k) * global_cells[1] + lo[1] + j) * global_cells[0] + lo[0] + i;
        unpack_node(i, j, k, global + PER_NODE * gnode);
      }
  set_local_state();
}

/* ---------------------------------------------------------------------- */

double FixLbeD3Q19::memory_usage()
{
  return double(f.size() + rho_node.size() + u_node.size() + node_force.size() + row_buffer.size() +
                halo_send.size() + halo_recv.size()) *
             sizeof(double) +
         double(wall_pushes.capacity()) * sizeof(wall_pushes[0]) +
         double(hydro_rows) * HYDRO_COLS * sizeof(double) +
         (coupling ? coupling->memory_usage() : 0.0);
}

/* ----------------------------------------------------------------------
   VTK output for ParaView, every vtk_every fluid steps, PREFIX.STEP.*:
   - the fluid: XML image data, one piece per rank (PREFIX.STEP.RANK.vti) and the parallel
     header PREFIX.STEP.pvti, cell data density and velocity u* in physical units;
   - the automata of the fix's group: XML poly data (points with vertices), one piece per rank
     (PREFIX.STEP.automata.RANK.vtp) and PREFIX.STEP.automata.pvtp, point data id, type, radius,
     velocity and the fix's per-atom values (hydrodynamic force, pore pressures);
   - the collection PREFIX.pvd: every output so far at its time step, the fluid as part 0
     and the automata as part 1 (ParaView opens both, in step, from this one file)
------------------------------------------------------------------------- */

namespace {
// "first[0] first[0]+count[0] ..." of a VTK extent
std::string vtk_extent(const int *first, const int *count)
{
  return fmt::format("{} {} {} {} {} {}", first[0], first[0] + count[0], first[1],
                     first[1] + count[1], first[2], first[2] + count[2]);
}

std::string file_stem(const std::string &path)
{
  return path.substr(path.find_last_of('/') + 1);
}
}    // namespace

void FixLbeD3Q19::write_vtk()
{
  const std::string base = vtk_prefix + "." + std::to_string(update->ntimestep);
  write_vtk_fluid(base);
  write_vtk_automata(base);
  if (comm->me == 0) write_vtk_collection(base);
}

void FixLbeD3Q19::write_vtk_fluid(const std::string &base)
{
  const int zero[3] = {0, 0, 0};
  const std::string whole = vtk_extent(zero, global_cells);
  const std::string geometry =
      fmt::format("Origin=\"{} {} {}\" Spacing=\"{} {} {}\"", domain->boxlo[0], domain->boxlo[1],
                  domain->boxlo[2], units.dx, units.dx, units.dx);
  const std::string piece_file = base + "." + std::to_string(comm->me) + ".vti";
  FILE *fp = fopen(piece_file.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", piece_file);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n");
  fprintf(fp, "<ImageData WholeExtent=\"%s\" %s>\n<Piece Extent=\"%s\">\n<CellData>\n",
          whole.c_str(), geometry.c_str(), vtk_extent(lo, n).c_str());
  fprintf(fp, "<DataArray type=\"Float64\" Name=\"density\" format=\"ascii\">\n");
  for (size_t node = 0; node < rho_node.size(); node++)
    fprintf(fp, "%.10g\n", rho_node[node] * rho0);
  fprintf(fp, "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" "
              "NumberOfComponents=\"3\" format=\"ascii\">\n");
  const double speed = units.speed();
  for (size_t node = 0; node < rho_node.size(); node++)
    fprintf(fp, "%.10g %.10g %.10g\n", u_node[node] * speed, u_node[rho_node.size() + node] * speed,
            u_node[2 * rho_node.size() + node] * speed);
  fprintf(fp, "</DataArray>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
  fclose(fp);

  int block[6] = {lo[0], lo[1], lo[2], n[0], n[1], n[2]};
  std::vector<int> blocks(6 * comm->nprocs);
  MPI_Gather(block, 6, MPI_INT, blocks.data(), 6, MPI_INT, 0, world);
  if (comm->me != 0) return;
  const std::string header = base + ".pvti";
  fp = fopen(header.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", header);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"0.1\">\n");
  fprintf(fp, "<PImageData WholeExtent=\"%s\" GhostLevel=\"0\" %s>\n<PCellData>\n", whole.c_str(),
          geometry.c_str());
  fprintf(fp, "<PDataArray type=\"Float64\" Name=\"density\"/>\n<PDataArray type=\"Float64\" "
              "Name=\"velocity\" NumberOfComponents=\"3\"/>\n</PCellData>\n");
  const std::string stem = file_stem(base);
  for (int p = 0; p < comm->nprocs; p++)
    fprintf(fp, "<Piece Extent=\"%s\" Source=\"%s.%d.vti\"/>\n",
            vtk_extent(&blocks[6 * p], &blocks[6 * p + 3]).c_str(), stem.c_str(), p);
  fprintf(fp, "</PImageData>\n</VTKFile>\n");
  fclose(fp);
}

// the point data arrays of the automata: name, components, value of local atom i
namespace {
struct AutomatonField {
  const char *name, *type;
  int components;
  std::function<void(int, double *)> value;
};
}    // namespace

void FixLbeD3Q19::write_vtk_automata(const std::string &base)
{
  const int nlocal = atom->nlocal;
  std::vector<int> mine;
  for (int i = 0; i < nlocal; i++)
    if (atom->mask[i] & groupbit) mine.push_back(i);
  const double *const *x = atom->x, *const *v = atom->v;
  std::vector<AutomatonField> fields = {
      {"id", "Int64", 1, [&](int i, double *out) { out[0] = double(atom->tag[i]); }},
      {"type", "Int32", 1, [&](int i, double *out) { out[0] = atom->type[i]; }},
      {"velocity", "Float64", 3, [&](int i, double *out) { std::copy(v[i], v[i] + 3, out); }}};
  if (atom->radius)
    fields.insert(fields.begin() + 2,
                  {"radius", "Float64", 1, [&](int i, double *out) { out[0] = atom->radius[i]; }});
  if (hydro) {    // the per-atom array of a coupling (couple psm or drag)
    fields.push_back({"hydro_force", "Float64", 3,
                      [&](int i, double *out) { std::copy(hydro[i], hydro[i] + 3, out); }});
    fields.push_back({"hydro_torque", "Float64", 3,
                      [&](int i, double *out) { std::copy(hydro[i] + 3, hydro[i] + 6, out); }});
    fields.push_back(
        {"pore_pressure", "Float64", 1, [&](int i, double *out) { out[0] = hydro[i][6]; }});
    fields.push_back(
        {"excess_pore_pressure", "Float64", 1, [&](int i, double *out) { out[0] = hydro[i][7]; }});
  }

  const std::string piece_file = base + ".automata." + std::to_string(comm->me) + ".vtp";
  FILE *fp = fopen(piece_file.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", piece_file);
  const size_t count = mine.size();
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n");
  fprintf(fp, "<PolyData>\n<Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\">\n<PointData>\n",
          count, count);
  double value[3];
  for (const auto &field : fields) {
    fprintf(fp, "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"ascii\">\n",
            field.type, field.name, field.components);
    for (int i : mine) {
      field.value(i, value);
      const bool integer = field.type[0] == 'I';    // ids and types: every digit
      for (int c = 0; c < field.components; c++)
        fprintf(fp, integer ? "%.0f%c" : "%.10g%c", value[c],
                c + 1 < field.components ? ' ' : '\n');
    }
    fprintf(fp, "</DataArray>\n");
  }
  fprintf(fp, "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
              "format=\"ascii\">\n");
  for (int i : mine) fprintf(fp, "%.15g %.15g %.15g\n", x[i][0], x[i][1], x[i][2]);
  fprintf(fp, "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
              "format=\"ascii\">\n");
  for (size_t p = 0; p < count; p++) fprintf(fp, "%zu\n", p);
  fprintf(fp, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (size_t p = 0; p < count; p++) fprintf(fp, "%zu\n", p + 1);
  fprintf(fp, "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n");
  fclose(fp);
  if (comm->me != 0) return;

  const std::string header = base + ".automata.pvtp";
  fp = fopen(header.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", header);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"0.1\">\n"
              "<PPolyData GhostLevel=\"0\">\n<PPointData>\n");
  for (const auto &field : fields)
    fprintf(fp, "<PDataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\"/>\n", field.type,
            field.name, field.components);
  fprintf(fp, "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
              "</PPoints>\n");
  const std::string stem = file_stem(base);
  for (int p = 0; p < comm->nprocs; p++)
    fprintf(fp, "<Piece Source=\"%s.automata.%d.vtp\"/>\n", stem.c_str(), p);
  fprintf(fp, "</PPolyData>\n</VTKFile>\n");
  fclose(fp);
}

// rank 0: PREFIX.pvd with every output of the run so far; the first output of this fix keeps
// the entries of an existing PREFIX.pvd from earlier steps (a run continued from a restart)
void FixLbeD3Q19::write_vtk_collection(const std::string &base)
{
  const std::string name = vtk_prefix + ".pvd", stem = file_stem(vtk_prefix);
  if (!vtk_collection_started) {
    vtk_collection_started = 1;
    FILE *old = fopen(name.c_str(), "r");
    if (old) {
      char line[4096];
      const std::string key = "file=\"" + stem + ".";
      while (fgets(line, sizeof(line), old)) {
        const std::string entry(line);
        const size_t at = entry.find(key);
        if (entry.find("<DataSet") == std::string::npos || at == std::string::npos) continue;
        const bigint step = std::strtoll(entry.c_str() + at + key.size(), nullptr, 10);
        if (step < update->ntimestep) vtk_datasets.push_back(entry);
      }
      fclose(old);
    }
  }
  // ParaView's time axis: the step number (monotone through restarts; LAMMPS before 2023 starts
  // the simulation time from 0 at read_restart)
  const std::string here = file_stem(base);
  for (int part = 0; part < 2; part++)
    vtk_datasets.push_back(fmt::format("<DataSet timestep=\"{}\" part=\"{}\" file=\"{}{}\"/>\n",
                                       update->ntimestep, part, here,
                                       part ? ".automata.pvtp" : ".pvti"));
  FILE *fp = fopen(name.c_str(), "w");
  if (!fp) error->one(FLERR, "fix lbe_d3q19: cannot write VTK file {}", name);
  fprintf(fp, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
              "<Collection>\n");
  for (const auto &entry : vtk_datasets) fputs(entry.c_str(), fp);
  fprintf(fp, "</Collection>\n</VTKFile>\n");
  fclose(fp);
}

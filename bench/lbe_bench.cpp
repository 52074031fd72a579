/* ----------------------------------------------------------------------
   lammps-mca benchmark: MLUPS of fix lbe_d3q19 on a periodic N^3 box, next to a
   STREAM-like triad bandwidth measured in the same run on the same ranks.
   Cost model of the fused stream-collide step of the fluid alone, per node update, in doubles:
   19 population reads, 19 population writes, density and u* written (4).  The populations
   stream in place in one array (AA pattern): each step writes back the 19 values it read, into
   lines in cache (no write-allocate read); density and u* are streaming stores: 42 doubles =
   336 bytes.  The triad is measured with streaming stores too (2 reads + 1 write = 24 bytes
   per element).  Without streaming stores (not x86-64) the 4 field writes also read their
   lines: 46 doubles = 368 bytes.  The lattice memory per node is the fix's (memory_usage:
   one population array with its halo, the fields, the buffers) over the nodes.
   The fluid step is timed three times and the fastest counts, as the best of ten for the
   triad: on a shared machine the least disturbed run is the one that measures the code.  With
   P > 1 ranks rank 0 also times the box alone, alternating with the P-rank runs (a machine's
   speed drifts between separate jobs), and the parallel efficiency is printed.
   Usage: mpirun -np P lbe_bench [N=128] [steps=20] [processor grid, default "* * *"]
------------------------------------------------------------------------- */

#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "lbe_d3q19_lattice.h"
#include "mca_styles.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

// one triad pass a = b + 3 c; streaming: with non-temporal stores (as the fluid step writes)
static void triad(double *a, const double *b, const double *c, size_t n, bool streaming)
{
#if defined(__SSE2__)
  if (streaming) {
    const __m128d three = _mm_set1_pd(3.0);
    for (size_t i = 0; i < n; i += 2)
      _mm_stream_pd(a + i, _mm_add_pd(_mm_load_pd(b + i), _mm_mul_pd(three, _mm_load_pd(c + i))));
    _mm_sfence();
    return;
  }
#endif
  for (size_t i = 0; i < n; i++) a[i] = b[i] + 3.0 * c[i];
}

// triad bandwidth of all ranks together: streaming stores (2 reads + 1 write per element),
// or ordinary stores counted with their write-allocate read (what codes without streaming
// stores move: 2 reads + 1 write + 1 read)
static double triad_bandwidth(MPI_Comm comm, bool streaming)
{
  // 3 arrays of 32 M doubles per rank (768 MB): far beyond any cache
  const size_t n = size_t(32) << 20;
  LAMMPS_NS::D3Q19::LineVector a(n, 1.0), b(n, 2.0), c(n, 0.5);
  double best = 1e30;
  for (int rep = 0; rep < 5; rep++) {
    MPI_Barrier(comm);
    const double t0 = MPI_Wtime();
    triad(a.data(), b.data(), c.data(), n, streaming);
    const double dt = MPI_Wtime() - t0;
    double slowest = 0.0;
    MPI_Allreduce(&dt, &slowest, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (slowest < best) best = slowest;
  }
  int nprocs = 1;
  MPI_Comm_size(comm, &nprocs);
  volatile double sink = a[n / 2];
  (void)sink;
  return (streaming ? 3.0 : 4.0) * sizeof(double) * n * nprocs / best;
}

// a periodic N^3 fluid on the ranks of comm (processor grid: "* * *" or e.g. "1 2 1"), one
// step run
static LAMMPS *make_fluid(MPI_Comm comm, int N, const std::string &grid)
{
  const char *args[] = {"lbe_bench", "-log", "none", "-screen", "none", "-nocite"};
  auto *lmp = new LAMMPS(6, const_cast<char **>(args), comm);
  MCAStyles::register_all(lmp);
  const std::string n = std::to_string(N);
  for (const std::string &line :
       {std::string("units lj"), std::string("atom_style atomic"), std::string("boundary p p p"),
        "processors " + grid, "region box block 0 " + n + " 0 " + n + " 0 " + n,
        std::string("create_box 1 box"), std::string("mass 1 1.0"), std::string("timestep 1.0"),
        std::string("fix lb all lbe_d3q19 dx 1.0 rho 1.0 nu 0.1"), std::string("run 1")})
    lmp->input->one(line);
  return lmp;
}

// seconds for `steps` fluid steps on all ranks of comm
static double time_run(LAMMPS *lmp, MPI_Comm comm, int steps)
{
  MPI_Barrier(comm);
  const double t0 = MPI_Wtime();
  lmp->input->one("run " + std::to_string(steps) + " pre no post no");
  MPI_Barrier(comm);
  return MPI_Wtime() - t0;
}

// lattice memory of the fix lb on all ranks of comm, bytes per node of the N^3 lattice
static double memory_per_node(LAMMPS *lmp, MPI_Comm comm, int N)
{
  const double mine = lmp->modify->fix[lmp->modify->find_fix("lb")]->memory_usage();
  double all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, comm);
  return all / (double(N) * N * N);
}

static void report(const char *what, int N, int steps, double seconds, int ranks, double bandwidth,
                   double bytes_per_node)
{
  const bool streaming = LAMMPS_NS::D3Q19::STREAMING_STORES;
  const double mlups = double(N) * N * N * steps / seconds / 1e6;
  const double bytes = streaming ? 336.0 : 368.0, roofline = bandwidth / bytes / 1e6;
  printf("%s: %.2f MLUPS (%.2f per rank); triad (%s) %.2f GB/s; %g B per node update -> roofline "
         "%.1f MLUPS; fraction %.0f %%; lattice memory %.0f B per node\n",
         what, mlups, mlups / ranks, streaming ? "streaming stores" : "with write-allocate",
         bandwidth / 1e9, bytes, roofline, 100.0 * mlups / roofline, bytes_per_node);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const int N = argc > 1 ? atoi(argv[1]) : 128;
  const int steps = argc > 2 ? atoi(argv[2]) : 20;
  const std::string grid = argc > 3 ? argv[3] : "* * *";
  int me = 0, nprocs = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  // with several ranks, rank 0 also runs the same box alone (the others idle), alternating
  // with the run of all ranks, so that both see the same state of a shared machine
  const bool compare = nprocs > 1;
  MPI_Comm solo = MPI_COMM_NULL;
  if (compare) MPI_Comm_split(MPI_COMM_WORLD, me == 0 ? 0 : MPI_UNDEFINED, 0, &solo);
  LAMMPS *all = make_fluid(MPI_COMM_WORLD, N, grid);
  LAMMPS *alone = solo != MPI_COMM_NULL ? make_fluid(solo, N, "* * *") : nullptr;
  // best of three timed runs each, as for the triads (the same rule on both sides)
  double best_all = 1e30, best_alone = 1e30;
  for (int rep = 0; rep < 3; rep++) {
    if (compare) {
      MPI_Barrier(MPI_COMM_WORLD);
      if (alone) best_alone = std::min(best_alone, time_run(alone, solo, steps));
      MPI_Barrier(MPI_COMM_WORLD);
    }
    best_all = std::min(best_all, time_run(all, MPI_COMM_WORLD, steps));
  }
  const double memory_all = memory_per_node(all, MPI_COMM_WORLD, N);
  const double memory_alone = alone ? memory_per_node(alone, solo, N) : 0.0;
  delete alone;
  delete all;

  const bool streaming = LAMMPS_NS::D3Q19::STREAMING_STORES;
  double bandwidth_all = 0.0, bandwidth_alone = 0.0;
  for (int rep = 0; rep < 2; rep++) {
    if (compare) {
      MPI_Barrier(MPI_COMM_WORLD);
      if (solo != MPI_COMM_NULL)
        bandwidth_alone = std::max(bandwidth_alone, triad_bandwidth(solo, streaming));
      MPI_Barrier(MPI_COMM_WORLD);
    }
    bandwidth_all = std::max(bandwidth_all, triad_bandwidth(MPI_COMM_WORLD, streaming));
  }
  const double bandwidth_allocate = triad_bandwidth(MPI_COMM_WORLD, false);
  if (solo != MPI_COMM_NULL) MPI_Comm_free(&solo);
  if (me == 0) {
    printf("lbe_d3q19 %d^3 periodic, %d steps, processors %s, best of 3 timed runs%s\n", N, steps,
           grid.c_str(), compare ? " (1 rank and all ranks alternately)" : "");
    if (compare) report("1 rank ", N, steps, best_alone, 1, bandwidth_alone, memory_alone);
    const std::string what = std::to_string(nprocs) + (nprocs > 1 ? " ranks" : " rank ");
    report(what.c_str(), N, steps, best_all, nprocs, bandwidth_all, memory_all);
    if (compare)
      printf("parallel efficiency on %d ranks: %.0f %% (MLUPS / (%d x MLUPS of 1 rank))\n", nprocs,
             100.0 * best_alone / (nprocs * best_all), nprocs);
    printf("triad bandwidth (with write-allocate) %.2f GB/s (ordinary stores, %d ranks)\n",
           bandwidth_allocate / 1e9, nprocs);
  }
  MPI_Finalize();
  return 0;
}
